//! The rules a modelDescription.xml must follow for the shell and the
//! generated code to be right: each a short check with a message that says
//! what to change in the XML.
use crate::{Causality, Description, Initial, Unknown, VarType, Variability};

type R = Result<(), String>;

/// Every rule, in order; the first broken one is reported.
pub fn validate(d: &Description) -> R {
    header(d)?;
    value_references(d)?;
    start_values(d)?;
    derivatives(d)?;
    outputs_listed(d)?;
    derivatives_listed(d)?;
    selectors(d)?;
    fields(d)?;
    for (section, list) in [
        ("Outputs", &d.outputs),
        ("Derivatives", &d.derivatives),
        ("InitialUnknowns", &d.initial_unknowns),
    ] {
        unknowns_in_range(d, section, list)?;
    }
    Ok(())
}

fn header(d: &Description) -> R {
    if d.fmi_version != "2.0" {
        return Err(format!("fmiVersion is \"{}\", must be 2.0", d.fmi_version));
    }
    if d.model_identifiers.windows(2).any(|w| w[0] != w[1]) {
        return Err(format!(
            "ModelExchange and CoSimulation must share one modelIdentifier, found {:?}",
            d.model_identifiers
        ));
    }
    // The tolerance an importer is told to use is also the solver's default.
    match d.default_tolerance {
        None => Err(
            "DefaultExperiment needs a tolerance: it is also the Co-Simulation solver's default"
                .into(),
        ),
        Some(t) if !(t > 0.0 && t < 1.0) => {
            Err(format!("DefaultExperiment tolerance {t} must be in (0, 1)"))
        }
        Some(_) => Ok(()),
    }
}

/// Value references equal the 0-based position, so a lookup is a bounds
/// check and the XML reads in order.
fn value_references(d: &Description) -> R {
    for (i, v) in d.variables.iter().enumerate() {
        if v.vr as usize != i {
            return Err(format!(
                "variable {} has valueReference {} but is number {i} (0-based): keep them in order",
                v.name, v.vr
            ));
        }
        if v.name == "time" && v.causality != Causality::Independent {
            return Err("time must be the independent variable".into());
        }
    }
    Ok(())
}

fn start_values(d: &Description) -> R {
    for v in &d.variables {
        let needs = matches!(v.causality, Causality::Parameter | Causality::Input);
        if needs && v.start.is_none() {
            return Err(format!(
                "variable {}: parameters and inputs need a start value",
                v.name
            ));
        }
        if v.initial == Initial::Calculated && v.start.is_some() {
            return Err(format!(
                "variable {}: initial=\"calculated\" must not have a start value",
                v.name
            ));
        }
    }
    Ok(())
}

fn derivatives(d: &Description) -> R {
    for v in &d.variables {
        let Some(s) = v.derivative_of else { continue };
        let state = s
            .checked_sub(1)
            .and_then(|i| d.variables.get(i))
            .ok_or(format!("{}: derivative index {s} out of range", v.name))?;
        if state.ty != VarType::Real || state.variability != Variability::Continuous {
            return Err(format!(
                "{}: derivative of {}, which is not a continuous Real",
                v.name, state.name
            ));
        }
    }
    Ok(())
}

/// A selector's description names every value from its min to its max
/// once, in order, each with its own name: the generated enum's variants.
fn selectors(d: &Description) -> R {
    for v in d.variables.iter().filter(|v| !v.items.is_empty()) {
        let (Some(min), Some(max)) = (v.min, v.max) else {
            return Err(format!(
                "{}: a selector (its description names items) needs min and max",
                v.name
            ));
        };
        let values: Vec<f64> = v.items.iter().map(|(k, _)| f64::from(*k)).collect();
        let wanted: Vec<f64> = (min as i32..=max as i32).map(f64::from).collect();
        let mut names: Vec<&String> = v.items.iter().map(|(_, n)| n).collect();
        names.sort();
        names.dedup();
        if values != wanted || names.len() != values.len() {
            return Err(format!(
                "{}: its description names the items {:?}, but min..max is {min}..{max}: name each value once, in order, as `k = item_name`",
                v.name, v.items
            ));
        }
    }
    Ok(())
}

/// The fields of the generated `Parameters` and `Inputs`: unique, not a
/// Rust keyword; inputs Real (their slots are f64).
fn fields(d: &Description) -> R {
    const KEYWORDS: [&str; 12] = [
        "as", "fn", "if", "in", "let", "loop", "match", "mod", "ref", "self", "type", "use",
    ];
    let mut seen: Vec<String> = Vec::new();
    for v in &d.variables {
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let f = v.field();
        if seen.contains(&f) || KEYWORDS.contains(&f.as_str()) {
            return Err(format!(
                "{}: its field `{f}` (the name in lower case) is taken or a keyword: rename the variable",
                v.name
            ));
        }
        if v.causality == Causality::Input && v.ty != VarType::Real {
            return Err(format!(
                "{}: the generated Inputs hold Real inputs only",
                v.name
            ));
        }
        seen.push(f);
    }
    Ok(())
}

fn indices(list: &[Unknown]) -> Vec<usize> {
    list.iter().map(|u| u.index - 1).collect()
}

fn outputs_listed(d: &Description) -> R {
    let declared: Vec<usize> = (0..d.variables.len())
        .filter(|&i| d.variables[i].causality == Causality::Output)
        .collect();
    let listed = indices(&d.outputs);
    if listed != declared {
        return Err(format!(
            "ModelStructure/Outputs {listed:?} must list exactly the outputs {declared:?} in order"
        ));
    }
    Ok(())
}

/// The Derivatives section in the order of ModelVariables: that order is
/// the state vector's, for the importer and for the generated indices.
fn derivatives_listed(d: &Description) -> R {
    let declared: Vec<usize> = d.state_pairs().iter().map(|&(der, _)| der).collect();
    let listed = indices(&d.derivatives);
    if listed != declared {
        return Err(format!(
            "ModelStructure/Derivatives {listed:?} must list exactly the derivatives {declared:?} in order"
        ));
    }
    Ok(())
}

/// `dependenciesKind` (FMI 2.0.4 §2.2.8): only with `dependencies`, one
/// per dependency, each one of the five kinds; the InitialUnknowns take
/// dependent and constant only (fixed, tunable and discrete factors are
/// not known before initialisation ends).
fn kinds_valid(section: &str, u: &Unknown) -> R {
    let Some(kinds) = &u.kinds else {
        return Ok(());
    };
    let at = |m: String| {
        Err(format!(
            "{section}: index {}: dependenciesKind {m}",
            u.index
        ))
    };
    if !u.dependencies_given || kinds.len() != u.dependencies.len() {
        return at(format!(
            "has {} entries for {} dependencies",
            kinds.len(),
            u.dependencies.len()
        ));
    }
    let allowed: &[&str] = match section {
        "InitialUnknowns" => &["dependent", "constant"],
        _ => &["dependent", "constant", "fixed", "tunable", "discrete"],
    };
    match kinds.iter().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => at(format!("{k:?} is not one of {allowed:?}")),
        None => Ok(()),
    }
}

/// Indices in range; dependencies only on knowns (inputs, states, time,
/// parameters).
fn unknowns_in_range(d: &Description, section: &str, list: &[Unknown]) -> R {
    let n = d.variables.len();
    let states: Vec<usize> = d.state_pairs().iter().map(|&(_, s)| s).collect();
    for u in list {
        if u.index == 0 || u.index > n {
            return Err(format!("{section}: index {} out of range", u.index));
        }
        kinds_valid(section, u)?;
        for &dep in &u.dependencies {
            let dv = dep
                .checked_sub(1)
                .and_then(|i| d.variables.get(i))
                .ok_or(format!("{section}: dependency {dep} out of range"))?;
            let known = matches!(
                dv.causality,
                Causality::Input | Causality::Independent | Causality::Parameter
            ) || states.contains(&(dep - 1));
            if !known {
                return Err(format!(
                    "{section}: index {} depends on {}, which is not a state or input",
                    u.index, dv.name
                ));
            }
        }
    }
    Ok(())
}
