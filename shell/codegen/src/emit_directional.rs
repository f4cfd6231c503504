//! [`Description`] → the directional-derivative half of `variables.rs`:
//! the rows behind fmi2GetDirectionalDerivative as the description lists
//! them, and the one dispatch of a call onto them, so that a model gives
//! only its physics' partial derivatives.
//!
//! - `UNKNOWNS`: the rows, the state derivatives (in state order) then the
//!   outputs that depend on a known; `INTEGRALS`: the outputs whose
//!   dependencies are empty, whose directional derivatives are 0;
//! - `Direction`: a direction in the continuous states and the inputs;
//! - `Wanted` and `directional_rows`: a call's knowns and seeds become a
//!   `Direction`; an output that is a continuous state is answered by its
//!   own seed, an integral by 0, and every other unknown by the model's
//!   rows, asked for once, and only for the rows the call wants.
use std::fmt::Write as _;

use crate::{Description, Variable};

/// The unknowns of fmi2GetDirectionalDerivative in the order of their
/// rows: the state derivatives, then the outputs that depend on a known;
/// the outputs whose ModelStructure dependencies are empty (`dependencies=""`:
/// `INTEGRALS`, the integrated energies, say), whose directional derivatives
/// are 0; and `Direction`, a direction in the states and inputs.
pub fn directional(c: &mut String, d: &Description) {
    let var = |u: &crate::Unknown| &d.variables[u.index - 1];
    let constant = |u: &&crate::Unknown| u.dependencies_given && u.dependencies.is_empty();
    let rows = rows(d);
    let zero: Vec<&Variable> = d.outputs.iter().filter(constant).map(var).collect();
    let n = rows.len();
    let names = |vs: &[&Variable]| -> String {
        vs.iter()
            .map(|v| format!("Var::{}", v.ident))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let arms: String = rows
        .iter()
        .enumerate()
        .map(|(k, v)| format!("Var::{} => {k}, ", v.ident))
        .collect();
    let zero_arms: String = zero
        .iter()
        .enumerate()
        .map(|(k, v)| format!("Var::{} => {k}, ", v.ident))
        .collect();
    let _ = writeln!(
        c,
        "\n/// The unknowns of fmi2GetDirectionalDerivative that depend on a known, in\n\
         /// the order of their rows: the state derivatives, then those outputs.\n\
         pub const UNKNOWNS: [Var; {n}] = [{rows}];\n\
         /// Number of [`UNKNOWNS`].\npub const N_UNKNOWNS: usize = {n};\n\n\
         /// The outputs whose ModelStructure dependencies are empty (`dependencies=\"\"`):\n\
         /// integrals over a run (a ledger's energies), not functions of the present\n\
         /// states and inputs, so their directional derivatives are 0. In the XML's order.\n\
         pub const INTEGRALS: [Var; {nz}] = [{integrals}];\n\
         /// Number of [`INTEGRALS`].\npub const N_INTEGRALS: usize = {nz};\n\n\
         impl Var {{\n\
         \x20   /// The row of this variable in [`UNKNOWNS`], if it is one.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn unknown_row(self) -> Option<usize> {{ Some(match self {{ {arms}_ => return None }}) }}\n\
         \x20   /// The index of this output in [`INTEGRALS`], if it is one.\n\
         \x20   #[allow(unreachable_patterns, unreachable_code)]\n\
         \x20   pub fn integral(self) -> Option<usize> {{ Some(match self {{ {zero_arms}_ => return None }}) }}\n}}\n\n\
         /// A direction in the continuous states and the inputs, for fmi2GetDirectionalDerivative.\n\
         #[derive(Debug, Clone, Copy, PartialEq)]\n\
         pub struct Direction {{\n    pub dx: [f64; N_STATES],\n    pub du: [f64; N_INPUTS],\n}}\n\n\
         impl Default for Direction {{\n\
         \x20   fn default() -> Self {{ Direction {{ dx: [0.0; N_STATES], du: [0.0; N_INPUTS] }} }}\n}}\n\n\
         impl Direction {{\n\
         \x20   /// Adds `dv` along the known `v`; `Err` names `v` if it is neither a\n\
         \x20   /// continuous state nor an input.\n\
         \x20   pub fn add(&mut self, v: Var, dv: f64) -> Result<(), String> {{\n\
         \x20       if let Some(k) = v.state() {{ self.dx[k] += dv }}\n\
         \x20       else if let Some(k) = Inputs::slot(v) {{ self.du[k] += dv }}\n\
         \x20       else {{ return Err(format!(\"{{}} is neither a continuous state nor a continuous input: it cannot be a known of fmi2GetDirectionalDerivative\", v.info().name)) }}\n\
         \x20       Ok(())\n    }}\n}}",
        rows = names(&rows),
        nz = zero.len(),
        integrals = names(&zero),
    );
    c.push_str(DISPATCH);
}

/// The same for every model: `Wanted` and `directional_rows` (they name
/// only generated items, so the text does not depend on the description).
const DISPATCH: &str = r#"
/// The rows of [`UNKNOWNS`] one fmi2GetDirectionalDerivative asks the model
/// for ([`directional_rows`]): neither the outputs that are continuous
/// states nor the [`INTEGRALS`], which the description alone answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wanted(pub [bool; N_UNKNOWNS]);

#[allow(dead_code)]
impl Wanted {
    /// Whether the row of `v` is asked for.
    pub fn contains(&self, v: Var) -> bool {
        v.unknown_row().is_some_and(|r| self.0[r])
    }
    /// Whether a state derivative's row is asked for (the rows
    /// `0..N_STATES` of [`UNKNOWNS`], in state order).
    pub fn any_derivative(&self) -> bool {
        self.0[..N_STATES].contains(&true)
    }
    /// The asked rows of the outputs the model computes, with their row.
    pub fn computed(&self) -> impl Iterator<Item = (usize, Computed)> + '_ {
        UNKNOWNS
            .iter()
            .enumerate()
            .filter(|&(r, _)| self.0[r])
            .filter_map(|(r, v)| Some((r, v.computed()?)))
    }
}

#[allow(dead_code)]
impl Direction {
    /// The step ε of central differences along this direction: `relative`
    /// over its largest component in units of its variable's scale (a
    /// state's nominal, an input's magnitude at `u`, at least 1); 1 along
    /// no direction.
    pub fn difference_step(&self, u: &[f64; N_INPUTS], relative: f64) -> f64 {
        let ratio_x = (0..N_STATES).map(|k| self.dx[k].abs() / STATE_NOMINALS[k]);
        let ratio_u = (0..N_INPUTS).map(|k| self.du[k].abs() / u[k].abs().max(1.0));
        let largest = ratio_x.chain(ratio_u).fold(0.0, f64::max);
        if largest > 0.0 {
            relative / largest
        } else {
            1.0
        }
    }
    /// The states `x` and inputs `u` moved by `step` along this direction.
    pub fn displaced(
        &self,
        x: &[f64; N_STATES],
        u: &[f64; N_INPUTS],
        step: f64,
    ) -> ([f64; N_STATES], [f64; N_INPUTS]) {
        let x = std::array::from_fn(|k| x[k] + step * self.dx[k]);
        (x, std::array::from_fn(|k| u[k] + step * self.du[k]))
    }
}

// The state derivatives are the first rows, in state order.
const _: () = {
    let mut k = 0;
    while k < N_STATES {
        assert!(UNKNOWNS[k] as usize == DERIVATIVES[k] as usize);
        k += 1;
    }
};

/// fmi2GetDirectionalDerivative on the rows of [`UNKNOWNS`]: `result[i]` =
/// the change of `unknown[i]` along the direction of the knowns (each
/// `seed[j]` added along `known[j]`: a known named twice counts twice). An
/// output that is a continuous state is its own seed (∂x/∂x = 1), an entry
/// of [`INTEGRALS`] 0, and every other unknown its row of
/// `rows(direction, wanted)`, which is called once, only if a row is
/// wanted, and may leave the rows not wanted 0. The shell has checked the
/// references' kinds, the lengths and that the seeds are finite.
#[allow(dead_code)]
pub fn directional_rows(
    unknown: &[u32],
    known: &[u32],
    seed: &[f64],
    result: &mut [f64],
    rows: impl FnOnce(&Direction, &Wanted) -> Result<[f64; N_UNKNOWNS], String>,
) -> Result<(), String> {
    let var = |vr: u32| {
        Var::ALL
            .get(vr as usize)
            .copied()
            .ok_or_else(|| format!("value reference {vr} is not a variable"))
    };
    let mut d = Direction::default();
    for (&vr, &dv) in known.iter().zip(seed) {
        d.add(var(vr)?, dv)?;
    }
    let mut wanted = Wanted([false; N_UNKNOWNS]);
    for &vr in unknown {
        let v = var(vr)?;
        if v.state().is_none() && v.integral().is_none() {
            let r = v.unknown_row().ok_or_else(|| {
                format!(
                    "{} is neither a state derivative nor an output: it cannot be an unknown of fmi2GetDirectionalDerivative",
                    v.info().name
                )
            })?;
            wanted.0[r] = true;
        }
    }
    let values = if wanted.0.contains(&true) {
        rows(&d, &wanted)?
    } else {
        [0.0; N_UNKNOWNS]
    };
    for (out, &vr) in result.iter_mut().zip(unknown) {
        let v = var(vr)?;
        *out = match (v.state(), v.unknown_row()) {
            (Some(k), _) => d.dx[k],
            (None, Some(r)) => values[r],
            _ => 0.0,
        };
    }
    Ok(())
}
"#;

/// The rows of `UNKNOWNS`: the state derivatives, then the outputs that
/// depend on a known.
fn rows(d: &Description) -> Vec<&Variable> {
    let var = |u: &crate::Unknown| &d.variables[u.index - 1];
    let constant = |u: &&crate::Unknown| u.dependencies_given && u.dependencies.is_empty();
    (d.derivatives.iter())
        .chain(d.outputs.iter().filter(|u| !constant(u)))
        .map(var)
        .collect()
}

/// [`crate::Build::unknowns_in_order`] and [`crate::Build::integrals_in_order`]:
/// the directional rows (`UNKNOWNS`) and the integrals (`INTEGRALS`) by XML
/// name are the `expected` ones (the physics' order), else the error that
/// names both.
pub fn check_order(
    d: &Description,
    (rows, integrals): (Option<&[String]>, Option<&[String]>),
) -> Result<(), String> {
    let names = |vs: Vec<&Variable>| vs.iter().map(|v| v.name.clone()).collect::<Vec<_>>();
    let declared = [
        (
            "the ModelStructure's unknowns that depend on a known",
            rows,
            names(self::rows(d)),
        ),
        (
            "the integrals",
            integrals,
            names(crate::emit::integrals(d).collect()),
        ),
    ];
    for (what, expected, xml) in declared {
        if let Some(expected) = expected.filter(|e| *e != xml.as_slice()) {
            return Err(format!(
                "{what} are [{}], not the physics' in order [{}]",
                xml.join(", "),
                expected.join(", ")
            ));
        }
    }
    Ok(())
}
