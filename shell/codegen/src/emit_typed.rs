//! [`Description`] → the typed half of `variables.rs`: what a model would
//! otherwise restate by hand from its modelDescription.xml.
//!
//! - one `enum` per selector (an Integer parameter whose description names
//!   its items, `1 = sinusoidal: ...; 2 = modal_inputs: ...`), named after
//!   the variable in CamelCase (`contact_mode` → `ContactMode`), its
//!   variants after the items (`modal_inputs` → `ModalInputs`), with the
//!   item's value as discriminant;
//! - `Parameters`: one field per parameter, in the order of the XML, named
//!   by [`Variable::field`], typed f64, i32, bool or the selector's enum;
//!   `from_start_values`, `get` and `set` by `Var`;
//! - `Inputs`: the same for the inputs (Real only), with their slots:
//!   `N_INPUTS`, `INPUTS`, the index module `input` (`u[input::f_s]`),
//!   `Inputs::slot`, `to_array` and `from_array`, `same_to_rounding` (the
//!   steady hold's rule, `fmi2_shell::cosim`), and the inputs along
//!   their Co-Simulation derivatives (the shell's `InputRates`): `at` and
//!   `polynomial`.
use std::fmt::Write as _;

use crate::{Causality, Description, VarType, Variable};

/// The typed structs of `d`.
pub fn emit_typed(c: &mut String, d: &Description) {
    for v in d.variables.iter().filter(|v| !v.items.is_empty()) {
        selector(c, v);
    }
    let parameters: Vec<&Variable> = of(d, Causality::Parameter);
    let inputs: Vec<&Variable> = of(d, Causality::Input);
    record(
        c,
        "Parameters",
        "The parameters of modelDescription.xml, one field each, in its order.",
        &parameters,
    );
    record(
        c,
        "Inputs",
        "The inputs of modelDescription.xml, held as the importer set them, one field each, in its order.",
        &inputs,
    );
    input_slots(c, &inputs);
    crate::emit_directional::directional(c, d);
    computed(c, d);
    standard_value(c, d);
    crate::emit_access::emit_access(c, d);
}

/// `Var::standard_value`: the value of every variable whose place the
/// description alone gives (the independent variable, a state, a state
/// derivative, an integral), so that a model's getter matches only what it
/// computes.
fn standard_value(c: &mut String, d: &Description) {
    let time = d
        .variables
        .iter()
        .find(|v| v.causality == Causality::Independent)
        .map_or("None".to_string(), |v| {
            format!("(self == Var::{}).then_some(time)", v.name)
        });
    let _ = write!(
        c,
        "\nimpl Var {{\n\
         \x20   /// This variable's value if it is the independent variable, a state, a state\n\
         \x20   /// derivative or an integral ([`INTEGRALS`]): from the model's `time`, states `x`,\n\
         \x20   /// their derivatives `dx` and integrals `q`; `None` for the others.\n\
         \x20   #[allow(dead_code)]\n\
         \x20   pub fn standard_value(self, time: f64, x: &[f64], dx: &[f64], q: &[f64]) -> Option<f64> {{\n\
         \x20       if let Some(k) = self.state() {{ return Some(x[k]); }}\n\
         \x20       if let Some(k) = self.derivative() {{ return Some(dx[k]); }}\n\
         \x20       if let Some(k) = self.integral() {{ return Some(q[k]); }}\n\
         \x20       {time}\n\
         \x20   }}\n}}\n"
    );
}

/// The variables of `Computed`, in the XML's order.
pub fn computed_variables(d: &Description) -> Vec<&Variable> {
    let states: Vec<usize> = d.state_pairs().iter().map(|&(_, s)| s).collect();
    let integral = |i: usize| {
        d.outputs
            .iter()
            .any(|u| u.index == i + 1 && u.dependencies_given && u.dependencies.is_empty())
    };
    d.variables
        .iter()
        .enumerate()
        .filter(|&(i, v)| {
            !matches!(
                v.causality,
                Causality::Independent | Causality::Parameter | Causality::Input
            ) && !states.contains(&i)
                && v.derivative_of.is_none()
                && !integral(i)
        })
        .map(|(_, v)| v)
        .collect()
}

/// `Computed`: the variables a model computes itself — every one that is
/// not time, a parameter, an input, a state, a derivative or an integral
/// (the outputs and locals it evaluates) — so its match over them is
/// exhaustive: a new output without code does not compile.
fn computed(c: &mut String, d: &Description) {
    let vars = computed_variables(d);
    let _ = writeln!(
        c,
        "\n/// The outputs and locals the model computes (not time, parameters, inputs,\n\
         /// states, derivatives or integrals).\n\
         #[allow(non_camel_case_types)]\n\
         #[derive(Clone, Copy, Debug, PartialEq, Eq)]\npub enum Computed {{"
    );
    for v in &vars {
        let _ = writeln!(c, "    /// {}\n    {},", doc(&v.description), v.ident);
    }
    let arms: String = vars
        .iter()
        .map(|v| format!("Var::{0} => Computed::{0}, ", v.ident))
        .collect();
    let _ = writeln!(
        c,
        "}}\n\nimpl Var {{\n\
         \x20   /// This variable as one the model computes, if it is one.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn computed(self) -> Option<Computed> {{ Some(match self {{ {arms}_ => return None }}) }}\n}}"
    );
}

fn of(d: &Description, causality: Causality) -> Vec<&Variable> {
    d.variables
        .iter()
        .filter(|v| v.causality == causality)
        .collect()
}

/// `contact_mode` → `ContactMode`.
pub fn camel(name: &str) -> String {
    name.split('_')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let mut cs = p.chars();
            cs.next()
                .map(|f| f.to_ascii_uppercase().to_string() + cs.as_str())
                .unwrap_or_default()
        })
        .collect()
}

fn doc(text: &str) -> String {
    text.replace('\n', " ")
}

fn selector(c: &mut String, v: &Variable) {
    let ty = camel(&v.ident);
    let _ = writeln!(
        c,
        "\n/// `{}`: {}\n#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]\npub enum {ty} {{",
        v.name,
        doc(&v.description)
    );
    for (value, item) in &v.items {
        let _ = writeln!(
            c,
            "    /// `{value} = {item}`\n    {} = {value},",
            camel(item)
        );
    }
    let arms: String = v
        .items
        .iter()
        .map(|(value, item)| format!("{value} => Some({ty}::{}), ", camel(item)))
        .collect();
    let _ = writeln!(
        c,
        "}}\n\nimpl {ty} {{\n\
         \x20   /// The item of value `item`, if it is one.\n\
         \x20   pub fn from_item(item: i32) -> Option<{ty}> {{ match item {{ {arms}_ => None }} }}\n\
         \x20   /// The item's value, as fmi2GetInteger gives it.\n\
         \x20   pub fn item(self) -> i32 {{ self as i32 }}\n}}"
    );
}

/// The Rust type of `v`'s field.
fn field_type(v: &Variable) -> String {
    match v.ty {
        _ if !v.items.is_empty() => camel(&v.ident),
        VarType::Real => "f64".into(),
        VarType::Integer | VarType::Enumeration => "i32".into(),
        VarType::Boolean => "bool".into(),
    }
}

/// The start value of `v` as a Rust expression of its field's type.
fn start(v: &Variable) -> String {
    let x = v.start.unwrap_or(0.0);
    match v.ty {
        _ if !v.items.is_empty() => {
            let item = v.items.iter().find(|(value, _)| f64::from(*value) == x);
            let name = item.map_or_else(String::new, |(_, n)| camel(n));
            format!("{}::{name}", camel(&v.ident))
        }
        VarType::Real => format!("{x:?}_f64"),
        VarType::Integer | VarType::Enumeration => format!("{}", x as i32),
        VarType::Boolean => format!("{}", x != 0.0),
    }
}

/// `Value::...` of the field `f` of `v`.
fn to_value(v: &Variable, f: &str) -> String {
    match v.ty {
        _ if !v.items.is_empty() => format!("Value::Integer(self.{f}.item())"),
        VarType::Real => format!("Value::Real(self.{f})"),
        VarType::Integer | VarType::Enumeration => format!("Value::Integer(self.{f})"),
        VarType::Boolean => format!("Value::Boolean(self.{f})"),
    }
}

/// The assignment of a checked `value` to the field `f` of `v`. A
/// selector's value is one of its items (the shell checked min and max); an
/// impossible one leaves the field as it was.
fn from_value(v: &Variable, f: &str) -> String {
    match v.ty {
        _ if !v.items.is_empty() => format!(
            "if let Some(item) = {}::from_item(value.as_f64() as i32) {{ self.{f} = item }}",
            camel(&v.ident)
        ),
        VarType::Real => format!("self.{f} = value.as_f64()"),
        VarType::Integer | VarType::Enumeration => format!("self.{f} = value.as_f64() as i32"),
        VarType::Boolean => format!("self.{f} = value.as_f64() != 0.0"),
    }
}

fn record(c: &mut String, name: &str, what: &str, vars: &[&Variable]) {
    let _ = writeln!(
        c,
        "\n/// {what}\n#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]\npub struct {name} {{"
    );
    for v in vars {
        let _ = writeln!(
            c,
            "    /// `{}`: {}\n    pub {}: {},",
            v.name,
            doc(&v.description),
            v.field(),
            field_type(v)
        );
    }
    let starts: String = vars
        .iter()
        .map(|v| format!("{}: {}, ", v.field(), start(v)))
        .collect();
    let gets: String = vars
        .iter()
        .map(|v| format!("Var::{} => {}, ", v.ident, to_value(v, &v.field())))
        .collect();
    let sets: String = vars
        .iter()
        .map(|v| format!("Var::{} => {{ {} }} ", v.ident, from_value(v, &v.field())))
        .collect();
    let _ = writeln!(
        c,
        "}}\n\nimpl {name} {{\n\
         \x20   /// Every field at its start value in modelDescription.xml.\n\
         \x20   pub fn from_start_values() -> Self {{ {name} {{ {starts}}} }}\n\
         \x20   /// The value of `v`, if it is one of these.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn get(&self, v: Var) -> Option<fmi2_shell::Value> {{ use fmi2_shell::Value; Some(match v {{ {gets}_ => return None }}) }}\n\
         \x20   /// Sets `v` to a value the shell checked; false if `v` is not one of these.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn set(&mut self, v: Var, value: fmi2_shell::Value) -> bool {{ match v {{ {sets}_ => return false }} true }}\n}}\n\n\
         impl Default for {name} {{ fn default() -> Self {{ Self::from_start_values() }} }}"
    );
}

fn input_slots(c: &mut String, inputs: &[&Variable]) {
    let n = inputs.len();
    let list = |f: &dyn Fn(&Variable) -> String| -> String {
        inputs.iter().map(|v| f(v)).collect::<Vec<_>>().join(", ")
    };
    let _ = writeln!(
        c,
        "\n/// Number of inputs: the length of [`Inputs::to_array`].\npub const N_INPUTS: usize = {n};\n\
         /// The inputs in the order of their slots (the XML's).\n\
         pub const INPUTS: [Var; {n}] = [{}];\n\n\
         /// The slot of each input in [`Inputs::to_array`].\n\
         #[allow(non_upper_case_globals, dead_code)]\npub mod input {{",
        list(&|v| format!("Var::{}", v.ident))
    );
    for (k, v) in inputs.iter().enumerate() {
        let _ = writeln!(c, "    pub const {}: usize = {k};", v.ident);
    }
    let fields = list(&|v| v.field());
    let selfs = list(&|v| format!("self.{}", v.field()));
    let slots: String = inputs
        .iter()
        .enumerate()
        .map(|(k, v)| format!("Var::{} => {k}, ", v.ident))
        .collect();
    let values: String = inputs
        .iter()
        .enumerate()
        .map(|(k, v)| format!("Var::{} => ({k}, self.{}), ", v.ident, v.field()))
        .collect();
    let _ = writeln!(
        c,
        "}}\n\nimpl Inputs {{\n\
         \x20   /// The slot of `v` in [`Inputs::to_array`], if it is an input.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn slot(v: Var) -> Option<usize> {{ Some(match v {{ {slots}_ => return None }}) }}\n\
         \x20   /// The inputs by slot.\n\
         \x20   pub fn to_array(&self) -> [f64; N_INPUTS] {{ [{selfs}] }}\n\
         \x20   /// The inputs of `a`, by slot.\n\
         \x20   pub fn from_array(a: [f64; N_INPUTS]) -> Self {{ let [{fields}] = a; Inputs {{ {fields} }} }}\n\
         \x20   /// Whether these inputs are the `held` ones to rounding (`fmi2_shell::cosim::same_to_rounding`: the steady hold's rule).\n\
         \x20   #[allow(dead_code)]\n\
         \x20   pub fn same_to_rounding(&self, held: &Self) -> bool {{ fmi2_shell::cosim::same_to_rounding(&self.to_array(), &held.to_array()) }}\n\
         \x20   /// These inputs at time `t` along their Co-Simulation derivatives `r`\n\
         \x20   /// (the shell's `InputRates`); these themselves while none is set.\n\
         \x20   #[allow(dead_code)]\n\
         \x20   #[inline]\n\
         \x20   pub fn at(&self, r: &fmi2_shell::InputRates<N_INPUTS>, t: f64) -> Self {{ if !r.active {{ return *self; }} Inputs::from_array(r.at(self.to_array(), t)) }}\n\
         \x20   /// Input `v` along its derivatives `r` (a model's `input_polynomial`); None if `v` is not an input.\n\
         \x20   #[allow(dead_code)]\n\
         \x20   #[inline]\n\
         \x20   pub fn polynomial(&self, r: &fmi2_shell::InputRates<N_INPUTS>, v: Var) -> Option<fmi2_shell::Polynomial> {{ let (k, u) = match v {{ {values}_ => return None }}; Some(r.polynomial(k, u)) }}\n}}"
    );
}
