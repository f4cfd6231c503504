//! The validation rules a build.rs declares ([`crate::Build::requires`],
//! [`crate::Build::grows`]) as `pub const RULES: [fmi2_shell::Rule; n]`,
//! which a model hands the shell as `Model::RULES` (`fmi2_shell::rules`
//! checks them with its standard messages). Every name and item is
//! checked against the description here, so a rule on a variable or an
//! item that is not there fails the build.
use std::fmt::Write as _;

use crate::{Causality, Description, Variable};

/// A rule as build.rs declares it, by names.
#[derive(Clone, Debug)]
pub enum Declared {
    /// (parameter, item) needs (parameter, item), why.
    Requires {
        when: (String, String),
        needs: (String, String),
        why: String,
    },
    /// An integral that only grows.
    Grows(String),
    /// Per item of this selector with a state map, the states outside its
    /// map stay at their starts in Co-Simulation.
    Unstepped(String),
}

fn variable<'a>(d: &'a Description, name: &str) -> Result<&'a Variable, String> {
    d.variables
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| format!("rule: no variable {name}"))
}

/// `fmi2_shell::rules::Item` of parameter `name` at `item`: a selector's
/// item by its name, or an Integer's or Boolean's value as a number.
fn item(d: &Description, (name, item): &(String, String)) -> Result<String, String> {
    let v = variable(d, name)?;
    if v.causality != Causality::Parameter {
        return Err(format!("rule: {name} is no parameter"));
    }
    let (value, shown) = match v.items.iter().find(|(_, i)| i == item) {
        Some((k, _)) => (*k, item.as_str()),
        None if v.items.is_empty() => (
            item.parse::<i32>()
                .map_err(|_| format!("rule: {name}'s value {item} is no integer"))?,
            "",
        ),
        None => return Err(format!("rule: {name} has no item {item}")),
    };
    Ok(format!(
        "fmi2_shell::rules::Item {{ vr: {}, value: {value}, item: {shown:?} }}",
        v.vr
    ))
}

/// One `Rule::Unstepped` per state map of `selector`: the states outside it.
fn unstepped(
    d: &Description,
    selector: &str,
    maps: &[crate::emit_state_map::Declared],
) -> Result<Vec<String>, String> {
    let of: Vec<_> = maps.iter().filter(|m| m.selector == selector).collect();
    if of.is_empty() {
        return Err(format!(
            "rule: {selector} has no state maps (Build::state_map)"
        ));
    }
    let states: Vec<&Variable> = d
        .state_pairs()
        .iter()
        .map(|&(_, s)| &d.variables[s])
        .collect();
    let mut rules = Vec::new();
    for m in of {
        let when = item(d, &(selector.to_string(), m.item.clone()))?;
        let outside: Vec<String> = states
            .iter()
            .filter(|v| !m.states.contains(&v.name))
            .map(|v| format!("state::{}", v.ident))
            .collect();
        rules.push(format!(
            "fmi2_shell::Rule::Unstepped {{ when: {when}, states: &[{}] }}",
            outside.join(", ")
        ));
    }
    Ok(rules)
}

/// `pub const RULES`, the declared rules in their order (empty if none).
pub fn emit_rules(
    c: &mut String,
    d: &Description,
    rules: &[Declared],
    maps: &[crate::emit_state_map::Declared],
) -> Result<(), String> {
    let mut entries = Vec::new();
    for r in rules {
        if let Declared::Unstepped(selector) = r {
            entries.extend(unstepped(d, selector, maps)?);
            continue;
        }
        entries.push(match r {
            Declared::Requires { when, needs, why } => format!(
                "fmi2_shell::Rule::Requires {{ when: {}, needs: {}, why: {why:?} }}",
                item(d, when)?,
                item(d, needs)?
            ),
            Declared::Grows(name) => {
                let v = variable(d, name)?;
                let integral = d.outputs.iter().any(|u| {
                    u.index == v.vr as usize + 1
                        && u.dependencies_given
                        && u.dependencies.is_empty()
                });
                if !integral {
                    return Err(format!(
                        "rule: {name} is no integral (an output with dependencies=\"\")"
                    ));
                }
                format!("fmi2_shell::Rule::Grows({})", v.vr)
            }
            Declared::Unstepped(_) => continue,
        });
    }
    let _ = writeln!(
        c,
        "\n/// The rules of the variables beyond their min/max (declared in build.rs),\n\
         /// checked by the shell (`fmi2_shell::rules`) as the model's `Model::RULES`.\n\
         #[allow(dead_code)]\n\
         pub const RULES: [fmi2_shell::Rule; {}] = [{}];",
        entries.len(),
        entries.join(", ")
    );
    Ok(())
}
