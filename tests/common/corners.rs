//! The corners of an FMU's documented ranges (docs/reliability.md, "Bounded
//! doStep"), from its generated variable table: each Real parameter and
//! continuous input at each end of its range with the others at their start
//! values, then all at their minima and all at their maxima. Shared by the
//! FMUs' range tests
//! (stator/tests/ranges.rs, drive/tests/ranges.rs).
#![allow(dead_code)]

use fmi2_shell::{Causality, ModelDescription, VarType};

/// One corner: the (name, value) pairs set before initialisation.
pub type Corner = Vec<(&'static str, f64)>;

/// The Real parameters and continuous inputs, by name, with their ranges
/// and start values: (name, min, max, start). A variable without a min,
/// max or start fails here: every one needs a range (docs/reliability.md,
/// "Bounded doStep").
pub fn ranged(desc: &'static ModelDescription) -> Vec<(&'static str, f64, f64, f64)> {
    desc.variables
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .map(|v| {
            let (lo, hi) = (
                v.min.unwrap_or_else(|| panic!("{}: no min", v.name)),
                v.max.unwrap_or_else(|| panic!("{}: no max", v.name)),
            );
            (v.name, lo, hi, v.start.expect("a start"))
        })
        .collect()
}

/// Each ranged variable at each end with the others at their start
/// values, then all at their minima and all at their maxima, labelled.
pub fn corners(desc: &'static ModelDescription) -> Vec<(String, Corner)> {
    let vars = ranged(desc);
    let mut out = Vec::new();
    for &(name, lo, hi, _) in &vars {
        out.push((format!("{name} = {lo:e}"), vec![(name, lo)]));
        out.push((format!("{name} = {hi:e}"), vec![(name, hi)]));
    }
    out.push((
        "all at min".into(),
        vars.iter().map(|v| (v.0, v.1)).collect(),
    ));
    out.push((
        "all at max".into(),
        vars.iter().map(|v| (v.0, v.2)).collect(),
    ));
    out
}
