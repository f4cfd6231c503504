//! The state maps a model crate's build.rs declares
//! ([`crate::Build::state_map`]): a model whose state vector is the union of
//! several formulations' (one selector's items) names, per item, the FMU
//! states of that formulation in its physics' order. Generated:
//! `pub const NAME: fmi2_shell::StateMap<n>` per map, and
//! `Selector::state_map(self) -> &'static fmi2_shell::StateMap<n>`, the
//! map of each item. A name that is no state, a state named twice in one
//! map, an item without its map (or with two), and maps of different
//! lengths are refused at build time, by name.
use std::collections::BTreeSet;
use std::fmt::Write as _;

use crate::emit_typed::camel;
use crate::Description;

/// One [`crate::Build::state_map`]: the selector, its item, the constant's
/// name and the state names in the physics' order.
#[derive(Clone, Debug)]
pub struct Declared {
    pub selector: String,
    pub item: String,
    pub name: String,
    pub states: Vec<String>,
}

/// The state identifiers (`state::NAME`) of `m`'s names, or why not.
fn idents(d: &Description, m: &Declared) -> Result<Vec<String>, String> {
    let states: Vec<usize> = d.state_pairs().iter().map(|&(_, s)| s).collect();
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for name in &m.states {
        let v = d
            .variables
            .iter()
            .position(|v| &v.name == name)
            .filter(|i| states.contains(i))
            .map(|i| &d.variables[i])
            .ok_or_else(|| format!("state map {}: {name} is no continuous state", m.name))?;
        if !seen.insert(name) {
            return Err(format!("state map {}: {name} is named twice", m.name));
        }
        out.push(format!("state::{}", v.ident));
    }
    Ok(out)
}

/// The constants of `maps`, then each selector's `state_map()`.
pub fn emit_state_maps(c: &mut String, d: &Description, maps: &[Declared]) -> Result<(), String> {
    for m in maps {
        let ids = idents(d, m)?;
        let _ = writeln!(
            c,
            "\n/// The FMU states of {selector} = {item} in its physics' order: {names} (declared in build.rs).\n\
             pub const {name}: fmi2_shell::StateMap<{n}> = fmi2_shell::StateMap([{ids}]);",
            selector = m.selector,
            item = m.item,
            names = m.states.join(", "),
            name = m.name,
            n = ids.len(),
            ids = ids.join(", ")
        );
    }
    let selectors: BTreeSet<&str> = maps.iter().map(|m| m.selector.as_str()).collect();
    for selector in selectors {
        emit_dispatch(c, d, selector, maps)?;
    }
    Ok(())
}

/// `Selector::state_map(self)`: every item of `selector` with its one map.
fn emit_dispatch(
    c: &mut String,
    d: &Description,
    selector: &str,
    maps: &[Declared],
) -> Result<(), String> {
    let v = d
        .variables
        .iter()
        .find(|v| v.name == selector && !v.items.is_empty())
        .ok_or_else(|| format!("state maps of {selector}: it is no selector"))?;
    let own = camel(&v.ident);
    let mut arms = String::new();
    let mut n = None;
    for (_, item) in &v.items {
        let of: Vec<&Declared> = maps
            .iter()
            .filter(|m| m.selector == selector && &m.item == item)
            .collect();
        let [m] = of[..] else {
            return Err(format!(
                "state maps of {selector}: {} for the item {item} (one each)",
                of.len()
            ));
        };
        if n.is_some_and(|n| n != m.states.len()) {
            return Err(format!(
                "state maps of {selector}: {} has {} states, the others {}",
                m.name,
                m.states.len(),
                n.unwrap_or(0)
            ));
        }
        n = Some(m.states.len());
        let _ = write!(arms, "{own}::{} => &{}, ", camel(item), m.name);
    }
    if let Some(m) = maps
        .iter()
        .find(|m| m.selector == selector && !v.items.iter().any(|(_, i)| *i == m.item))
    {
        return Err(format!(
            "state map {}: {selector} has no item {}",
            m.name, m.item
        ));
    }
    let _ = writeln!(
        c,
        "\nimpl {own} {{\n\
         \x20   /// The FMU states of this {selector} in its physics' order (declared in build.rs).\n\
         \x20   pub fn state_map(self) -> &'static fmi2_shell::StateMap<{n}> {{ match self {{ {arms}}} }}\n}}",
        n = n.unwrap_or(0)
    );
    Ok(())
}
