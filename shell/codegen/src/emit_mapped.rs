//! The mappings a model crate's build.rs declares ([`crate::Build`]) from
//! its generated `Parameters` onto its physics' own types, so that two
//! FMUs that share a physics (USMStator and USMDrive the stator's) map
//! their variables onto it through one generated piece of code each,
//! checked by the compiler, instead of restating the mapping by hand:
//!
//! - an **indexed family** ([`crate::Build::family`]): the Real parameters
//!   whose names end in a decimal index, `m1, k1, ..., R_L1` and `m2, k2,
//!   ..., R_L2`, onto one struct per index. `Parameters::NAME()` returns
//!   `[TYPE; n]`, entry i − 1 the struct literal `TYPE { stem: self.stem_i,
//!   ... }` with every stem of the family as a field in lower case (`C_p1` →
//!   `c_p`, `R_L2` → `r_l`): a stem the struct lacks, or a field the XML
//!   lacks, does not compile;
//! - a **selector's twin** ([`crate::Build::selector`]): `impl From<Selector>
//!   for TYPE`, each item onto the variant of the same name (`square` →
//!   `TYPE::Square`): an item without its variant does not compile;
//! - a **record** ([`crate::Build::record`]): named Real parameters (or
//!   inputs) onto one struct, `Parameters::NAME() -> TYPE` (`Inputs::`),
//!   each name in lower case a field (`cN_k` → `cn_k`), or a field that
//!   is another record of the same struct, `wave=sinusoidal()` (a record
//!   of records: USMContact's `Inputs::drive()`);
//! - the **computed variables as fields** ([`crate::Build::computed_record`]):
//!   `Computed::NAME(self, &TYPE) -> Result<f64, OwnNAME>`, the computed variable
//!   `stemN_suffix` the entry N − 1 of the array field `stem_suffix` in
//!   lower case (`w1_hat` → `w_hat[0]`, `v_s2` → `v_s[1]`), any other name
//!   in lower case a field (`P_in` → `p_in`, `dE_dt` → `de_dt`); for the
//!   ones the model computes itself, named in build.rs, their item of the
//!   generated enum `OwnNAME` (camel case), matched by the model; a record whose
//!   fields do not all follow that rule names the others' fields
//!   ([`crate::Build::computed_record_with`]: `kx_0` → `kx0`); the rates
//!   of the integrals ([`crate::Build::integral_rates`]): the rate `P_s` (or
//!   `p_s`) of the integral `E_s` as `field[integral::E_s]`, an array of
//!   the record indexed by the generated index of the integrals.
use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::emit_typed::{camel, computed_variables};
use crate::{Causality, Description, VarType, Variable};

/// `m1` → (`m`, 1), `R_L2` → (`R_L`, 2); None without an index ≥ 1 after a
/// stem that does not itself end in a digit.
fn indexed(name: &str) -> Option<(&str, usize)> {
    let stem = name.trim_end_matches(|c: char| c.is_ascii_digit());
    let index = name[stem.len()..].parse().ok().filter(|&i| i >= 1)?;
    (!stem.is_empty() && !name[stem.len()..].starts_with('0')).then_some((stem, index))
}

/// The indexed Real parameters of `d` as (stem, index → variable), or why
/// they are no family: each index from 1 to n must have every stem.
fn family(d: &Description) -> Result<(Vec<&str>, Vec<Vec<&Variable>>), String> {
    let mut by_stem: BTreeMap<&str, BTreeMap<usize, &Variable>> = BTreeMap::new();
    let parameters = d
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter);
    for v in parameters.filter(|v| v.ty == VarType::Real && v.items.is_empty()) {
        if let Some((stem, i)) = indexed(&v.ident) {
            by_stem.entry(stem).or_default().insert(i, v);
        }
    }
    let n = by_stem.values().map(|m| m.len()).max().unwrap_or(0);
    if n < 2 {
        return Err("no indexed family: fewer than two Real parameters stem1, stem2".into());
    }
    // the stems in the XML's order of index 1
    let mut stems: Vec<&str> = by_stem.keys().copied().collect();
    stems.sort_by_key(|s| by_stem[s].values().next().map(|v| v.vr));
    let mut per_index = Vec::new();
    for i in 1..=n {
        let row = stems.iter().map(|s| {
            by_stem[s].get(&i).copied().ok_or_else(|| {
                format!(
                    "the indexed family has {s}1 but no {s}{i} (every stem needs indices 1 to {n})"
                )
            })
        });
        per_index.push(row.collect::<Result<Vec<_>, _>>()?);
    }
    Ok((stems, per_index))
}

/// `Parameters::method() -> [ty; n]`, one struct per index of the family.
pub fn emit_family(c: &mut String, d: &Description, method: &str, ty: &str) -> Result<(), String> {
    let (stems, per_index) = family(d)?;
    let literal = |row: &Vec<&Variable>| {
        let fields: String = stems
            .iter()
            .zip(row)
            .map(|(s, v)| format!("{}: self.{}, ", s.to_ascii_lowercase(), v.field()))
            .collect();
        format!("{ty} {{ {fields}}}")
    };
    let entries: Vec<String> = per_index.iter().map(literal).collect();
    let names: Vec<String> = stems.iter().map(|s| format!("`{s}i`")).collect();
    let _ = writeln!(
        c,
        "\nimpl Parameters {{\n\
         \x20   /// The indexed family {names} of modelDescription.xml, entry i − 1 the\n\
         \x20   /// parameters of index i as a `{ty}` (declared in build.rs).\n\
         \x20   pub fn {method}(&self) -> [{ty}; {n}] {{ [{entries}] }}\n}}",
        names = names.join(", "),
        n = per_index.len(),
        entries = entries.join(", ")
    );
    Ok(())
}

/// `impl From<Selector> for ty`, each item onto its variant of the same name.
pub fn emit_selector(c: &mut String, d: &Description, name: &str, ty: &str) -> Result<(), String> {
    let v = d
        .variables
        .iter()
        .find(|v| v.name == name && !v.items.is_empty())
        .ok_or_else(|| format!("{name} is no selector (an Integer parameter naming its items)"))?;
    let own = camel(&v.ident);
    let arms: String = v
        .items
        .iter()
        .map(|(_, item)| format!("{own}::{0} => {ty}::{0}, ", camel(item)))
        .collect();
    let _ = writeln!(
        c,
        "\nimpl From<{own}> for {ty} {{\n\
         \x20   /// `{name}`'s item as the physics' `{ty}` (declared in build.rs).\n\
         \x20   fn from(s: {own}) -> Self {{ match s {{ {arms}}} }}\n}}"
    );
    Ok(())
}

/// `Parameters::method() -> ty` (or `Inputs::`, if the variables are
/// inputs): the struct literal `ty { name: self.name, ... }` of the Real
/// variables `names`, each in lower case a field, or `field=method()`: the
/// field from another record of the same struct (the compiler checks it).
pub fn emit_record(
    c: &mut String,
    d: &Description,
    method: &str,
    ty: &str,
    names: &[String],
) -> Result<(), String> {
    let mut of = None;
    let mut fields = String::new();
    for name in names {
        if let Some((field, nested)) = name.split_once('=') {
            if !nested.ends_with("()") || !is_ident(field) || !is_ident(&nested[..nested.len() - 2])
            {
                return Err(format!("record {method}: {name} is no field=record()"));
            }
            let _ = write!(fields, "{field}: self.{nested}, ");
            continue;
        }
        let v = d
            .variables
            .iter()
            .find(|v| &v.name == name)
            .ok_or_else(|| format!("record {method}: no variable {name}"))?;
        let record = match v.causality {
            Causality::Parameter => "Parameters",
            Causality::Input => "Inputs",
            _ => {
                return Err(format!(
                    "record {method}: {name} is neither a parameter nor an input"
                ))
            }
        };
        if v.ty != VarType::Real || !v.items.is_empty() {
            return Err(format!("record {method}: {name} is not a Real"));
        }
        if of.is_some_and(|r| r != record) {
            return Err(format!(
                "record {method}: {name} is not of {}",
                of.unwrap_or(record)
            ));
        }
        of = Some(record);
        let _ = write!(fields, "{0}: self.{0}, ", v.field());
    }
    let record = of.ok_or_else(|| format!("record {method}: no variables"))?;
    let _ = writeln!(
        c,
        "\nimpl {record} {{\n\
         \x20   /// {names} of modelDescription.xml as a `{ty}` (declared in build.rs).\n\
         \x20   pub fn {method}(&self) -> {ty} {{ {ty} {{ {fields}}} }}\n}}",
        names = names.join(", ")
    );
    Ok(())
}

/// A Rust identifier of ASCII letters, digits and underscores.
fn is_ident(s: &str) -> bool {
    s.chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `w1_hat` → `w_hat[0]`, `v_s2` → `v_s[1]`, `P_in` → `p_in`: the field of
/// a record that holds the computed variable `ident` (the first decimal
/// index after a stem is the array's, from 1).
pub fn record_field(ident: &str) -> String {
    let lower = ident.to_ascii_lowercase();
    let Some(at) = lower.find(|c: char| c.is_ascii_digit()) else {
        return lower;
    };
    let digits = lower[at..]
        .find(|c: char| !c.is_ascii_digit())
        .map_or(lower.len(), |n| at + n);
    match lower[at..digits].parse::<usize>() {
        Ok(i) if i >= 1 && at > 0 && !lower[at..].starts_with('0') => {
            format!("{}{}[{}]", &lower[..at], &lower[digits..], i - 1)
        }
        _ => lower,
    }
}

/// A computed record declared in build.rs ([`crate::Build::computed_record_with`]).
#[derive(Clone, Debug, Default)]
pub struct ComputedRecord {
    pub method: String,
    pub ty: String,
    /// (variable, field) where the field is not [`record_field`]'s.
    pub fields: Vec<(String, String)>,
    /// The variables the model computes itself.
    pub except: Vec<String>,
}

/// `Computed::method(self, &ty) -> Result<f64, Own…>`: each computed
/// variable as its field of `ty` (the one declared, else [`record_field`]),
/// and for those of `except` their item of the generated enum `Own` +
/// camel(method) (`of_outputs` → `OwnOfOutputs`), which the model matches
/// exhaustively: a variable it computes itself cannot be forgotten.
pub fn emit_computed_record(
    c: &mut String,
    d: &Description,
    r: &ComputedRecord,
) -> Result<(), String> {
    let (method, ty, except) = (&r.method, &r.ty, &r.except);
    let vars = computed_variables(d);
    let declared = r.fields.iter().map(|(n, _)| n).chain(except);
    if let Some(name) = declared
        .clone()
        .find(|n| !vars.iter().any(|v| &v.name == *n))
    {
        return Err(format!(
            "computed record {method}: {name} is no computed variable"
        ));
    }
    if let Some((name, _)) = r.fields.iter().find(|(n, _)| except.contains(n)) {
        return Err(format!(
            "computed record {method}: {name} is both a field and computed by the model"
        ));
    }
    let own = format!("Own{}", camel(method));
    let (mut arms, mut items) = (String::new(), String::new());
    for v in vars {
        if except.contains(&v.name) {
            let _ = write!(arms, "Computed::{0} => return Err({own}::{0}), ", v.ident);
            let _ = write!(items, "{}, ", v.ident);
            continue;
        }
        let field = r.fields.iter().find(|(n, _)| n == &v.name);
        let field = field.map_or_else(|| record_field(&v.ident), |(_, f)| f.clone());
        let _ = write!(arms, "Computed::{} => e.{field}, ", v.ident);
    }
    let _ = writeln!(
        c,
        "
/// The computed variables that are no field of a `{ty}`: the model computes them itself.
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum {own} {{ {items}}}

impl Computed {{
             /// This variable as its field of a `{ty}` (declared in build.rs), or
             /// which of the model's own it is.
             #[inline]
             pub fn {method}(self, e: &{ty}) -> Result<f64, {own}> {{ Ok(match self {{ {arms}}}) }}
}}"
    );
    Ok(())
}

/// The computed variable whose rate integral `E_s` gives: `P_s` or `p_s`
/// (None for an integral of no computed variable: a jump, E_retune say).
fn rate_of<'a>(vars: &[&'a Variable], integral: &Variable) -> Result<Option<&'a Variable>, String> {
    let Some(stem) = integral.name.strip_prefix("E_") else {
        return Ok(None);
    };
    let mut rates = vars.iter().filter(|v| {
        v.name
            .strip_prefix("P_")
            .or_else(|| v.name.strip_prefix("p_"))
            == Some(stem)
    });
    match (rates.next(), rates.next()) {
        (Some(_), Some(_)) => Err(format!(
            "integral rates: both P_{stem} and p_{stem} would be the rate of {}",
            integral.name
        )),
        (rate, _) => Ok(rate.copied()),
    }
}

/// `r` with the fields [`crate::Build::integral_rates`] declares for its
/// method: each rate of an integral `E_s` as `field[integral::E_s]`
/// (a field declared by name stays the declared one).
pub fn with_integral_rates(
    d: &Description,
    r: &ComputedRecord,
    rates: &[(String, String)],
) -> Result<ComputedRecord, String> {
    let mut r = r.clone();
    let vars = computed_variables(d);
    for (_, field) in rates.iter().filter(|(m, _)| m == &r.method) {
        for integral in crate::emit::integrals(d) {
            let Some(rate) = rate_of(&vars, integral)? else {
                continue;
            };
            let declared = r.fields.iter().any(|(n, _)| n == &rate.name);
            if !declared && !r.except.contains(&rate.name) {
                let entry = format!("{field}[integral::{}]", integral.ident);
                r.fields.push((rate.name.clone(), entry));
            }
        }
    }
    Ok(r)
}

/// Every [`crate::Build::integral_rates`] names a declared computed record.
pub fn check_integral_rates(
    records: &[ComputedRecord],
    rates: &[(String, String)],
) -> Result<(), String> {
    match rates
        .iter()
        .find(|(m, _)| !records.iter().any(|r| &r.method == m))
    {
        Some((m, _)) => Err(format!("integral rates of {m}: no computed record {m}")),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::{indexed, record_field};

    #[test]
    fn a_computed_variable_is_its_field_or_an_entry_of_an_array_field() {
        for (ident, field) in [
            ("w1", "w[0]"),
            ("w2_dot", "w_dot[1]"),
            ("i1_hat", "i_hat[0]"),
            ("v_s2", "v_s[1]"),
            ("phi_i1", "phi_i[0]"),
            ("P_in", "p_in"),
            ("dE_dt", "de_dt"),
            ("phi_m", "phi_m"),
            ("x0", "x0"),
        ] {
            assert_eq!(record_field(ident), field, "{ident}");
        }
    }

    #[test]
    fn indices_follow_a_stem() {
        assert_eq!(indexed("m1"), Some(("m", 1)));
        assert_eq!(indexed("R_L2"), Some(("R_L", 2)));
        assert_eq!(indexed("alpha12"), Some(("alpha", 12)));
        for name in ["k_drift", "w1_hat", "V_ratio", "12", "m0", "m01"] {
            assert_eq!(indexed(name), None, "{name}");
        }
    }
}
