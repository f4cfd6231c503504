//! Build-time reader of an FMI 2.0 `modelDescription.xml`, the single source
//! of truth for an FMU's variables. A model crate's build.rs calls [`build`];
//! it parses the XML into typed data ([`parse()`]), checks it ([`validate()`]),
//! and writes `$OUT_DIR/variables.rs` ([`emit()`]): the `Var` enum (one variant
//! per ScalarVariable, named as in the XML), the variable table of
//! `fmi2_shell`, the GUID, the state and derivative indices with a
//! compile-time check of their pairing, and the state nominals; and the
//! typed side (module `emit_typed`): a Rust enum per selector (its items read from
//! its description), the `Parameters` and `Inputs` structs with one field per
//! parameter and per input, their start values, get and set by `Var`, and
//! the inputs' slots, and the one getter and setter dispatch by where the
//! description places a variable (module `emit_access`: `Var::value`,
//! `Var::set_described`), the instance record on them (module
//! `emit_record`: `Record<O>`, parameters, inputs, input derivatives where
//! canInterpolateInputs, the model's own fields `O` flattened beside them,
//! start values, states, time, integrals, with `fmi2_shell::InstanceRecord`);
//! and the directional derivatives (module
//! `emit_directional`): the rows of ModelStructure (`UNKNOWNS`,
//! `INTEGRALS`), `Direction`, and `directional_rows`, the one dispatch of
//! fmi2GetDirectionalDerivative onto a model's rows. A build.rs may declare
//! more with [`Build`]: the mappings of the generated `Parameters` onto the
//! physics' own types (module `emit_mapped`: an indexed family `m1, m2, ...`
//! onto one struct per index, a selector onto the physics' enum, named
//! variables onto one struct), and the state maps of a union state vector
//! (module `emit_state_map`: per item of a selector, its formulation's
//! states in the physics' order as an `fmi2_shell::StateMap`), the
//! computed variables that are the rates of integrals as entries of an
//! array indexed by the generated `integral::` index
//! ([`Build::integral_rates`]), and the validation rules as data (module
//! `emit_rules`: `RULES`, checked by the shell's `fmi2_shell::rules`).

mod emit;
mod emit_access;
mod emit_directional;
mod emit_mapped;
mod emit_record;
mod emit_rules;
mod emit_state_map;
mod emit_typed;
mod parse;
mod validate;

pub use emit::emit;
pub use parse::parse;
pub use validate::validate;

use std::path::{Path, PathBuf};

pub use fmi2_types::{Causality, Initial, VarType, Variability};

/// One ScalarVariable.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    /// `name` as a Rust identifier: `der(w_R)` → `der_w_R`.
    pub ident: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
    /// 1-based index of the state this is the derivative of.
    pub derivative_of: Option<usize>,
    pub description: String,
    /// The items of a selector (an Integer whose description names every
    /// value from min to max as `k = item_name`), in value order.
    pub items: Vec<(i32, String)>,
}

impl Variable {
    /// The field of this parameter or input in the generated `Parameters`
    /// or `Inputs`: its name in lower case (`cN_k` → `cn_k`, `F_N` → `f_n`).
    pub fn field(&self) -> String {
        self.ident.to_ascii_lowercase()
    }
}

/// One `<Unknown>` of ModelStructure (indices 1-based, as in the XML).
#[derive(Clone, Debug)]
pub struct Unknown {
    pub index: usize,
    /// Whether the `dependencies` attribute is there (absent: the unknown
    /// may depend on every known).
    pub listed: bool,
    pub dependencies: Vec<usize>,
    /// Whether the XML gives `dependencies` (absent: it depends on every
    /// known; present and empty: on none).
    pub dependencies_given: bool,
    /// `dependenciesKind`, one per dependency (None: not given, every one
    /// "dependent"): dependent, constant, fixed, tunable or discrete.
    pub kinds: Option<Vec<String>>,
}

/// What a model crate needs of modelDescription.xml.
#[derive(Clone, Debug)]
pub struct Description {
    pub fmi_version: String,
    pub guid: String,
    pub model_name: String,
    /// The `modelIdentifier`s of `<ModelExchange>` and `<CoSimulation>`.
    pub model_identifiers: Vec<String>,
    pub n_event_indicators: usize,
    pub default_tolerance: Option<f64>,
    /// `<CoSimulation maxOutputDerivativeOrder>` (default 0).
    pub max_output_derivative_order: usize,
    /// `<CoSimulation canInterpolateInputs>` (default false).
    pub can_interpolate_inputs: bool,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

impl Description {
    /// (derivative, state) as 0-based variable indices, in the order of the
    /// derivatives in ModelVariables: the order of the state vector.
    pub fn state_pairs(&self) -> Vec<(usize, usize)> {
        self.variables
            .iter()
            .enumerate()
            .filter_map(|(i, v)| v.derivative_of.map(|s| (i, s - 1)))
            .collect()
    }
}

/// Reads `xml_path` (relative to the crate's manifest directory), checks it
/// and writes `$OUT_DIR/variables.rs`. On any error, prints it and exits
/// with status 1, so the build fails naming the XML's mistake.
pub fn build(xml_path: &str) {
    Build::new(xml_path).run();
}

/// [`build`] with mappings of the generated `Parameters` onto the
/// physics' types, declared by the model crate's build.rs:
/// `Build::new("modelDescription.xml").family("phase", "crate::PhaseParams").run()`.
#[derive(Clone, Debug, Default)]
pub struct Build {
    xml_path: String,
    /// (method, type) of [`Build::family`].
    families: Vec<(String, String)>,
    /// (selector's name in the XML, type) of [`Build::selector`].
    selectors: Vec<(String, String)>,
    /// (method, type, variables) of [`Build::record`].
    records: Vec<(String, String, Vec<String>)>,
    /// The declarations of [`Build::computed_record`] and
    /// [`Build::computed_record_with`].
    computed_records: Vec<emit_mapped::ComputedRecord>,
    /// The declarations of [`Build::state_map`].
    state_maps: Vec<emit_state_map::Declared>,
    /// The declarations of [`Build::requires`] and [`Build::grows`].
    rules: Vec<emit_rules::Declared>,
    /// The declarations of [`Build::integral_rates`]: (method, array field).
    integral_rates: Vec<(String, String)>,
    /// The Boolean parameter of [`Build::integrated_when`].
    integrated_when: Option<String>,
    /// The XML names of [`Build::unknowns_in_order`].
    unknown_order: Option<Vec<String>>,
    /// The XML names of [`Build::integrals_in_order`].
    integral_order: Option<Vec<String>>,
}

impl Build {
    pub fn new(xml_path: &str) -> Self {
        Build {
            xml_path: xml_path.into(),
            ..Build::default()
        }
    }

    /// `Parameters::method() -> [ty; n]`: the Real parameters named
    /// `stem1 ... stemn` (every stem with every index), index i as the struct
    /// literal `ty { stem: self.stemi, ... }`, each stem in lower case a field.
    pub fn family(mut self, method: &str, ty: &str) -> Self {
        self.families.push((method.into(), ty.into()));
        self
    }

    /// `impl From<Selector> for ty`: the selector `name`'s items onto the
    /// variants of `ty` of the same names in CamelCase.
    pub fn selector(mut self, name: &str, ty: &str) -> Self {
        self.selectors.push((name.into(), ty.into()));
        self
    }

    /// `Parameters::method() -> ty` (`Inputs::` for inputs): the Real
    /// parameters (or inputs) `names` as the struct literal
    /// `ty { name: self.name, ... }`, each name in lower case a field; a
    /// name `field=method()` gives `field: self.method()`, another record
    /// of the same struct (`"wave=sinusoidal()"`).
    pub fn record(mut self, method: &str, ty: &str, names: &[&str]) -> Self {
        let names = names.iter().map(|n| n.to_string()).collect();
        self.records.push((method.into(), ty.into(), names));
        self
    }

    /// `Computed::method(self, &ty) -> Result<f64, OwnMethod>`: each
    /// computed output or local as its field of `ty` (`w1_hat` → `w_hat[0]`,
    /// `P_in` → `p_in`); for `except`, the names the model computes itself,
    /// their item of the generated enum `Own` + the method in camel case,
    /// which the model matches exhaustively.
    pub fn computed_record(self, method: &str, ty: &str, except: &[&str]) -> Self {
        self.computed_record_with(method, ty, &[], except)
    }

    /// [`Build::computed_record`] onto a record whose fields do not all
    /// follow the naming rule: `fields` gives (variable, field of `ty`) for
    /// those that do not (`("kx_0", "kx0")`), each a computed variable.
    pub fn computed_record_with(
        mut self,
        method: &str,
        ty: &str,
        fields: &[(&str, &str)],
        except: &[&str],
    ) -> Self {
        let own = |names: &[&str]| names.iter().map(|n| n.to_string()).collect();
        self.computed_records.push(emit_mapped::ComputedRecord {
            method: method.into(),
            ty: ty.into(),
            fields: fields
                .iter()
                .map(|(n, f)| (n.to_string(), f.to_string()))
                .collect(),
            except: own(except),
        });
        self
    }

    /// `pub const name: fmi2_shell::StateMap<n>`: the FMU states `states`
    /// (names as in the XML) in the physics' order, the formulation the
    /// selector `selector` names `item`; with every item of the selector
    /// declared, `Selector::state_map(self)` returns each item's map.
    pub fn state_map(mut self, selector: &str, item: &str, name: &str, states: &[&str]) -> Self {
        self.state_maps.push(emit_state_map::Declared {
            selector: selector.into(),
            item: item.into(),
            name: name.into(),
            states: states.iter().map(|s| s.to_string()).collect(),
        });
        self
    }

    /// A rule of the parameters (`fmi2_shell::Rule::Requires`): with the
    /// parameter `when` at `item`, the parameter `needs` must be at
    /// `needed` (a selector's items by name, an Integer's or Boolean's value
    /// as a number: "1"); `why` completes the shell's standard message
    /// "`when` = k (item) needs `needs` = j (needed): `why`".
    pub fn requires(
        mut self,
        (when, item): (&str, &str),
        (needs, needed): (&str, &str),
        why: &str,
    ) -> Self {
        self.rules.push(emit_rules::Declared::Requires {
            when: (when.into(), item.into()),
            needs: (needs.into(), needed.into()),
            why: why.into(),
        });
        self
    }

    /// The integrals `names` only grow (a ledger's losses,
    /// `fmi2_shell::Rule::Grows`): a restored state with one negative
    /// beyond rounding is refused by the shell.
    pub fn grows(mut self, names: &[&str]) -> Self {
        let rules = names
            .iter()
            .map(|n| emit_rules::Declared::Grows(n.to_string()));
        self.rules.extend(rules);
        self
    }

    /// For each item of the selector `selector` with a [`Build::state_map`],
    /// the states outside its map are not stepped in Co-Simulation
    /// (`fmi2_shell::Rule::Unstepped`): a restored state from initialisation
    /// on with one off its start is refused by the shell.
    pub fn unstepped_in_co_simulation(mut self, selector: &str) -> Self {
        self.rules
            .push(emit_rules::Declared::Unstepped(selector.into()));
        self
    }

    /// The computed variables that are the rates of the description's
    /// integrals as entries of the array `field` of the record of
    /// [`Build::computed_record`] `method`, indexed by the generated
    /// `integral::E_s`: the rate of the integral `E_s` is the computed
    /// variable `P_s` (or `p_s`), `e.field[integral::E_s]` (USMDrive's
    /// powers by ledger term, `P_copper` → `powers[integral::E_copper]`).
    pub fn integral_rates(mut self, method: &str, field: &str) -> Self {
        self.integral_rates.push((method.into(), field.into()));
        self
    }

    /// Writes `$OUT_DIR/variables.rs`, or prints the error and exits with 1.
    pub fn run(&self) {
        let xml_path = &self.xml_path;
        println!("cargo:rerun-if-changed={xml_path}");
        let result = env_path("CARGO_MANIFEST_DIR").and_then(|manifest| {
            let out = env_path("OUT_DIR")?.join("variables.rs");
            self.generate_file(&manifest.join(xml_path), &out)
        });
        if let Err(e) = result {
            eprintln!("{xml_path}: {e}");
            std::process::exit(1);
        }
    }

    /// The description's integrals are integrated (in Co-Simulation) only
    /// while the Boolean parameter `name` is true (USMContact's
    /// `integrate_energies`): the generated record's `state_view_in`, the
    /// trait's default `state_view`, says so to the shell's checks.
    pub fn integrated_when(mut self, name: &str) -> Self {
        self.integrated_when = Some(name.into());
        self
    }

    /// The directional rows (`UNKNOWNS`: the state derivatives, then the
    /// outputs that depend on a known) are the physics' `names` (XML names)
    /// in this order, else the build fails: a reordered ModelStructure
    /// never reaches a model that indexes the physics' rows by them.
    pub fn unknowns_in_order(mut self, names: &[&str]) -> Self {
        self.unknown_order = Some(names.iter().map(|&n| n.into()).collect());
        self
    }

    /// The integrals (`INTEGRALS`, `integral::`) are the physics' `names`
    /// (XML names) in this order, the order its rates are written in, else
    /// the build fails (USMContact's energies and `Evaluated::powers`).
    pub fn integrals_in_order(mut self, names: &[&str]) -> Self {
        self.integral_order = Some(names.iter().map(|&n| n.into()).collect());
        self
    }

    /// parse → validate → emit with the mappings, from `xml` to `out`.
    pub fn generate_file(&self, xml: &Path, out: &Path) -> Result<(), String> {
        let text = std::fs::read_to_string(xml).map_err(|e| format!("{}: {e}", xml.display()))?;
        let d = parse(&text)?;
        validate(&d)?;
        let when = self.integrated_when.as_deref();
        if let Some(name) = when {
            emit_record::check_integrated_when(&d, name)?;
        }
        let orders = (
            self.unknown_order.as_deref(),
            self.integral_order.as_deref(),
        );
        emit_directional::check_order(&d, orders)?;
        let mut code = emit::emit_with(&d, when);
        for (method, ty) in &self.families {
            emit_mapped::emit_family(&mut code, &d, method, ty)?;
        }
        for (name, ty) in &self.selectors {
            emit_mapped::emit_selector(&mut code, &d, name, ty)?;
        }
        for (method, ty, names) in &self.records {
            emit_mapped::emit_record(&mut code, &d, method, ty, names)?;
        }
        for record in &self.computed_records {
            let record = emit_mapped::with_integral_rates(&d, record, &self.integral_rates)?;
            emit_mapped::emit_computed_record(&mut code, &d, &record)?;
        }
        emit_mapped::check_integral_rates(&self.computed_records, &self.integral_rates)?;
        emit_rules::emit_rules(&mut code, &d, &self.rules, &self.state_maps)?;
        emit_state_map::emit_state_maps(&mut code, &d, &self.state_maps)?;
        std::fs::write(out, code).map_err(|e| format!("{}: {e}", out.display()))
    }
}

fn env_path(name: &str) -> Result<PathBuf, String> {
    std::env::var(name)
        .map(PathBuf::from)
        .map_err(|_| format!("cargo did not set {name}"))
}

/// parse → validate → emit, from the file `xml` to the file `out`.
pub fn generate_file(xml: &Path, out: &Path) -> Result<(), String> {
    Build::default().generate_file(xml, out)
}
