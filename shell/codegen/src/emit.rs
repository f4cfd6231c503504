//! [`Description`] → the Rust source of `variables.rs`. The generated code
//! uses the types of `fmi2_shell::variables`.
use std::fmt::Write as _;

use crate::{Causality, Description, VarType, Variable};

/// The whole generated file of a description whose integrals are
/// integrated in Co-Simulation (what [`crate::Build`] adds aside).
pub fn emit(d: &Description) -> String {
    emit_with(d, None)
}

/// [`emit`], the integrals integrated in Co-Simulation only where the
/// Boolean parameter `integrated_when` is true, if given
/// ([`crate::Build::integrated_when`], checked by the caller).
pub fn emit_with(d: &Description, integrated_when: Option<&str>) -> String {
    let mut c = String::new();
    header(&mut c, d);
    var_enum(&mut c, d);
    states(&mut c, d);
    table(&mut c, d);
    crate::emit_typed::emit_typed(&mut c, d);
    crate::emit_record::emit_record(&mut c, d, integrated_when);
    c
}

fn opt(v: Option<f64>) -> String {
    match v {
        Some(x) => format!("Some({x:?}_f64)"),
        None => "None".into(),
    }
}

fn list<T>(items: impl Iterator<Item = T>, f: impl Fn(T) -> String) -> String {
    items.map(f).collect::<Vec<_>>().join(", ")
}

fn header(c: &mut String, d: &Description) {
    let _ = writeln!(
        c,
        "// Generated from modelDescription.xml by fmi2_codegen: do not edit.\n\
         /// GUID of modelDescription.xml; fmi2Instantiate refuses any other.\n\
         pub const GUID: &str = {:?};\n\
         /// DefaultExperiment's tolerance: the solver's when fmi2SetupExperiment gives none.\n\
         pub const DEFAULT_TOLERANCE: f64 = {:?};\n\
         /// `<CoSimulation maxOutputDerivativeOrder>`: the model's `Model::MAX_OUTPUT_DERIVATIVE_ORDER`.\n\
         pub const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = {};\n\
         /// `<CoSimulation canInterpolateInputs>`: whether the model takes input derivatives.\n\
         pub const CAN_INTERPOLATE_INPUTS: bool = {};",
        d.guid,
        d.default_tolerance.unwrap_or(1e-4),
        d.max_output_derivative_order,
        d.can_interpolate_inputs
    );
}

fn var_enum(c: &mut String, d: &Description) {
    let _ = writeln!(
        c,
        "\n/// One variant per ScalarVariable, named as in the XML (`der(x)` → `der_x`).\n\
         #[allow(non_camel_case_types)]\n\
         #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]\n\
         #[repr(u32)]\npub enum Var {{"
    );
    for v in &d.variables {
        let doc = v.description.replace('\n', " ");
        let _ = writeln!(c, "    /// {doc}\n    {} = {},", v.ident, v.vr);
    }
    let all = list(d.variables.iter(), |v| format!("Var::{}", v.ident));
    let _ = writeln!(
        c,
        "}}\n\nimpl Var {{\n    pub const ALL: [Var; {n}] = [{all}];\n\
         \x20   pub fn vr(self) -> u32 {{ self as u32 }}\n\
         \x20   pub fn info(self) -> &'static fmi2_shell::VarInfo {{ &VARIABLES[self as usize] }}\n}}\n\n\
         impl fmi2_shell::Variable for Var {{\n\
         \x20   fn from_vr(vr: u32) -> Option<Var> {{ Self::ALL.get(vr as usize).copied() }}\n\
         \x20   fn info(self) -> &'static fmi2_shell::VarInfo {{ &VARIABLES[self as usize] }}\n}}",
        n = d.variables.len()
    );
}

/// `STATES`, `DERIVATIVES`, the index modules `state` and `derivative`
/// (`x[state::w_R]`), the nominals, and a compile-time check that the i-th
/// derivative belongs to the i-th state.
fn states(c: &mut String, d: &Description) {
    let pairs = d.state_pairs();
    let v = |i: usize| &d.variables[i];
    let n = pairs.len();
    let _ = writeln!(
        c,
        "\n/// Number of continuous states.\npub const N_STATES: usize = {n};\n\
         /// The states in the order of the state vector, and their derivatives.\n\
         pub const STATES: [Var; {n}] = [{}];\n\
         pub const DERIVATIVES: [Var; {n}] = [{}];\n\
         /// Nominal values of the states (for absolute tolerances).\n\
         pub const STATE_NOMINALS: [f64; {n}] = [{}];",
        list(pairs.iter(), |&(_, s)| format!("Var::{}", v(s).ident)),
        list(pairs.iter(), |&(der, _)| format!("Var::{}", v(der).ident)),
        list(pairs.iter(), |&(_, s)| format!(
            "{:?}_f64",
            v(s).nominal.unwrap_or(1.0)
        )),
    );
    index_module(
        c,
        "state",
        "Index of each state in the state vector.",
        pairs.iter().map(|&(_, s)| v(s)),
    );
    index_module(
        c,
        "derivative",
        "Index of each derivative in the derivative vector.",
        pairs.iter().map(|&(der, _)| v(der)),
    );
    index_module(
        c,
        "integral",
        "Index of each integral (`INTEGRALS`, the outputs with `dependencies=\"\"`).",
        integrals(d),
    );
    let arms = |of: &dyn Fn(&(usize, usize)) -> usize| -> String {
        pairs
            .iter()
            .enumerate()
            .map(|(k, p)| format!("Var::{} => {k}, ", v(of(p)).ident))
            .collect()
    };
    let _ = writeln!(
        c,
        "\nimpl Var {{\n\
         \x20   /// The index of this state in the state vector, if it is one.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn state(self) -> Option<usize> {{ Some(match self {{ {}_ => return None }}) }}\n\
         \x20   /// The index of this derivative in the derivative vector, if it is one.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn derivative(self) -> Option<usize> {{ Some(match self {{ {}_ => return None }}) }}\n}}",
        arms(&|p| p.1),
        arms(&|p| p.0)
    );
    for &(der, s) in &pairs {
        let _ = writeln!(
            c,
            "const _: () = assert!(state::{} == derivative::{});",
            v(s).ident,
            v(der).ident
        );
    }
}

/// The integrals (outputs with `dependencies=""`), in the XML's order.
pub fn integrals(d: &Description) -> impl Iterator<Item = &Variable> {
    d.outputs
        .iter()
        .filter(|u| u.dependencies_given && u.dependencies.is_empty())
        .map(|u| &d.variables[u.index - 1])
}

fn index_module<'a>(
    c: &mut String,
    name: &str,
    doc: &str,
    vars: impl Iterator<Item = &'a Variable>,
) {
    let _ = writeln!(
        c,
        "\n/// {doc}\n#[allow(non_upper_case_globals, dead_code)]\npub mod {name} {{"
    );
    for (i, v) in vars.enumerate() {
        let _ = writeln!(c, "    pub const {}: usize = {i};", v.ident);
    }
    let _ = writeln!(c, "}}");
}

fn table(c: &mut String, d: &Description) {
    let states: Vec<usize> = d.state_pairs().iter().map(|&(_, s)| s).collect();
    let _ = writeln!(
        c,
        "\n/// What modelDescription.xml says of each variable, by value reference.\n\
         pub static VARIABLES: [fmi2_shell::VarInfo; {}] = [",
        d.variables.len()
    );
    for (i, v) in d.variables.iter().enumerate() {
        let _ = writeln!(
            c,
            "    fmi2_shell::VarInfo {{ name: {:?}, ty: fmi2_shell::VarType::{:?}, \
             causality: fmi2_shell::Causality::{:?}, variability: fmi2_shell::Variability::{:?}, \
             initial: fmi2_shell::Initial::{:?}, is_state: {}, start: {}, min: {}, max: {}, nominal: {} }},",
            v.name,
            v.ty,
            v.causality,
            v.variability,
            v.initial,
            states.contains(&i),
            opt(v.start),
            opt(v.min),
            opt(v.max),
            opt(v.nominal)
        );
    }
    let _ = writeln!(
        c,
        "];\n\n/// The model description as the shell reads it.\n\
         pub static DESCRIPTION: fmi2_shell::ModelDescription = fmi2_shell::ModelDescription {{\n\
         \x20   guid: GUID,\n    model_name: {:?},\n    variables: &VARIABLES,\n\
         \x20   n_states: N_STATES,\n\
         \x20   states: &[{st}],\n    derivatives: &[{der}],\n    n_event_indicators: {},\n\
         \x20   log_categories: &[{cats}],\n\
         \x20   unknowns: &[{unknowns}],\n    initial_unknowns: &[{initial}],\n    integrals: &[{integrals}],\n\
         \x20   real_inputs: &[{real_inputs}],\n\
         \x20   max_output_derivative_order: MAX_OUTPUT_DERIVATIVE_ORDER,\n\
         \x20   can_interpolate_inputs: CAN_INTERPOLATE_INPUTS,\n}};\n\
         /// `<LogCategories>` must be the shell's categories, in its order.\n\
         const _: () = assert!(fmi2_shell::logger::same_categories(&[{cats}]));",
        d.model_name,
        d.n_event_indicators,
        cats = list(d.log_categories.iter(), |s| format!("{s:?}")),
        st = list(d.state_pairs().iter(), |&(_, s)| s.to_string()),
        der = list(d.state_pairs().iter(), |&(der, _)| der.to_string()),
        unknowns = unknowns(d, d.outputs.iter().chain(&d.derivatives)),
        initial = unknowns(d, d.initial_unknowns.iter()),
        integrals = list(
            d.outputs
                .iter()
                .filter(|u| u.dependencies_given && u.dependencies.is_empty()),
            |u| d.variables[u.index - 1].vr.to_string()
        ),
        real_inputs = list(
            d.variables
                .iter()
                .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real),
            |v| v.vr.to_string()
        ),
    );
}

/// `dependent` -> `Dependent` (a kind checked by validate.rs).
fn capitalised(k: &str) -> String {
    let mut c = k.chars();
    c.next()
        .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
        .unwrap_or_default()
}

/// `<ModelStructure>` unknowns as `fmi2_shell::Unknown`s, by value reference.
fn unknowns<'a>(d: &Description, items: impl Iterator<Item = &'a crate::Unknown>) -> String {
    let vr = |index: usize| d.variables[index - 1].vr;
    list(items, |u| {
        let deps = if u.listed {
            format!(
                "Some(&[{}])",
                u.dependencies
                    .iter()
                    .map(|&i| vr(i).to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        } else {
            "None".into()
        };
        let kinds = match &u.kinds {
            Some(k) => format!(
                "Some(&[{}])",
                list(k.iter(), |k| format!(
                    "fmi2_shell::DependencyKind::{}",
                    capitalised(k)
                ))
            ),
            None => "None".into(),
        };
        format!(
            "fmi2_shell::Unknown {{ vr: {}, dependencies: {deps}, kinds: {kinds} }}",
            vr(u.index)
        )
    })
}
