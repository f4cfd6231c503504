//! Derivatives of every FMI version, checked once: the directional
//! derivative (FMI 2.0 fmi2GetDirectionalDerivative, FMI 3.0
//! fmi3GetDirectionalDerivative), the adjoint derivative built from it
//! (FMI 3.0 fmi3GetAdjointDerivative), and the outputs' time derivatives
//! (fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives). Safe code:
//! the ABIs turn the C arrays into the slices used here.
#![forbid(unsafe_code)]

use crate::variables::unknown_reference;
use crate::{
    CallResult, Causality, Failure, Model, ModelDescription, Num, VarType, Variability, Variable,
};

/// The argument names of one version's directional-derivative function,
/// for messages.
pub struct ArgNames {
    pub unknowns: &'static str,
    pub knowns: &'static str,
    pub seed: &'static str,
    pub result: &'static str,
}

fn info<M: Model>(vr: u32) -> CallResult<&'static crate::VarInfo> {
    let d = M::description();
    d.variables
        .get(vr as usize)
        .ok_or_else(|| Failure::Error(unknown_reference(vr, d.variables.len())))
}

/// The unknowns are state derivatives or outputs, the knowns continuous
/// states or continuous Real inputs; anything else is refused with a
/// message that names the variable, before the model is asked.
fn check_references<M: Model>(unknown: &[u32], known: &[u32], n: &ArgNames) -> CallResult {
    let d = M::description();
    for &vr in unknown {
        let v = info::<M>(vr)?;
        if !(d.derivatives.contains(&vr) || v.causality == Causality::Output) {
            return Err(Failure::Error(format!(
                "{} {vr} ({}) is neither a state derivative nor an output",
                n.unknowns, v.name
            )));
        }
    }
    for &vr in known {
        let v = info::<M>(vr)?;
        let input = v.causality == Causality::Input
            && v.variability == Variability::Continuous
            && v.ty == VarType::Real;
        if !(d.states.contains(&vr) || input) {
            return Err(Failure::Error(format!(
                "{} {vr} ({}) is neither a continuous state nor a continuous Real input",
                n.knowns, v.name
            )));
        }
    }
    Ok(())
}

fn check_seeds<M: Model>(refs: &[u32], seed: &[f64], what: &str) -> CallResult {
    for (&vr, dv) in refs.iter().zip(seed) {
        if !dv.is_finite() {
            return Err(Failure::Error(format!(
                "{what} for {} = {} is not finite (seeds must be finite)",
                info::<M>(vr)?.name,
                Num(*dv)
            )));
        }
    }
    Ok(())
}

/// `result[i]` = Σ_j ∂(unknown i)/∂(known j) · `seed[j]`, checked before
/// (the kinds of unknowns and knowns, finite seeds) and after (finite
/// results).
pub fn directional<M: Model>(
    model: &mut M,
    unknown: &[u32],
    known: &[u32],
    seed: &[f64],
    result: &mut [f64],
    n: &ArgNames,
) -> CallResult {
    check_references::<M>(unknown, known, n)?;
    check_seeds::<M>(known, seed, n.seed)?;
    model
        .directional_derivative(unknown, known, seed, result)
        .map_err(Failure::Error)?;
    finite::<M>(unknown, result, n.result)
}

/// FMI 3.0's adjoint: `result[j]` = Σ_i `seed[i]` · ∂(unknown i)/∂(known j),
/// the transpose of the Jacobian the directional derivative gives, built
/// from it column by column (a unit seed per known), each sum in the order
/// of the unknowns: exact to the rounding of that sum, and bit for bit the
/// Jacobian's entry for a unit seed.
pub fn adjoint<M: Model>(
    model: &mut M,
    unknown: &[u32],
    known: &[u32],
    seed: &[f64],
    result: &mut [f64],
    n: &ArgNames,
) -> CallResult {
    check_references::<M>(unknown, known, n)?;
    check_seeds::<M>(unknown, seed, n.seed)?;
    let mut column = vec![0.0; unknown.len()];
    for (j, slot) in result.iter_mut().enumerate() {
        model
            .directional_derivative(unknown, &known[j..=j], &[1.0], &mut column)
            .map_err(Failure::Error)?;
        finite::<M>(unknown, &column, n.result)?;
        *slot = seed.iter().zip(&column).map(|(s, c)| s * c).sum();
    }
    finite::<M>(known, result, n.result)
}

/// No infinity or NaN leaves with OK: the first non-finite result, named
/// (the result is linear in the seeds, so the message says so).
fn finite<M: Model>(refs: &[u32], values: &[f64], what: &str) -> CallResult {
    let Some((k, d)) = values.iter().enumerate().find(|(_, d)| !d.is_finite()) else {
        return Ok(());
    };
    let vr = refs[k];
    let name = M::description().variables[vr as usize].name;
    Err(Failure::Error(format!(
        "{what}[{k}] (the derivative of {name}, value reference {vr}) = {}: a result must be finite; it is linear in the seeds, so smaller seeds may give a finite one, else the states or inputs are beyond what the model can differentiate",
        Num(*d)
    )))
}

/// The variable of `vr` if it is a Real of causality `want` and continuous
/// variability, for the input and output derivatives.
pub fn derivative_var<M: Model>(vr: u32, want: Causality) -> CallResult<M::Var> {
    let v = M::Var::from_vr(vr)
        .ok_or_else(|| Failure::Error(unknown_reference(vr, M::description().variables.len())))?;
    let info = v.info();
    let ok = info.causality == want
        && info.ty == VarType::Real
        && info.variability == Variability::Continuous;
    if ok {
        Ok(v)
    } else {
        let want = if want == Causality::Input {
            "input"
        } else {
            "output"
        };
        Err(Failure::Error(format!(
            "{} (value reference {vr}: {:?}, {:?}, {:?}) is not a continuous Real {want}: only those have time derivatives here",
            info.name, info.ty, info.causality, info.variability
        )))
    }
}

/// What the time derivative of order `order` of the variable `vr` is asked
/// of a model as: the n-th derivative of a continuous state (an output
/// such as USMContact's ω_R) is the (n − 1)-th of its state derivative,
/// `Some((der, n − 1))` — for n = 1 the derivative's own value, order 0;
/// `None`: not a state, the variable's own derivative. So no model writes
/// that rule; the derivative is the one its `derivatives` give, bit for bit.
pub fn through_state_derivative(d: &ModelDescription, vr: u32, order: i32) -> Option<(u32, i32)> {
    let k = d.states.iter().position(|&s| s == vr)?;
    Some((*d.derivatives.get(k)?, order - 1))
}

/// The `order`-th derivative of output `v` (value reference `vr`) from the
/// model, a state's through its derivative ([`through_state_derivative`]).
fn output_derivative<M: Model>(model: &mut M, v: M::Var, vr: u32, order: i32) -> CallResult<f64> {
    let Some((der, n)) = through_state_derivative(M::description(), vr, order) else {
        return Ok(model.output_derivative(v, order)?);
    };
    let der = M::Var::from_vr(der)
        .ok_or_else(|| Failure::Error(unknown_reference(der, M::description().variables.len())))?;
    Ok(match n {
        0 => model.get(der)?.as_f64(),
        n => model.output_derivative(der, n)?,
    })
}

/// The outputs' time derivatives at the current time; 0 for an order above
/// maxOutputDerivativeOrder, as the standard says.
pub fn output_derivatives<M: Model>(
    model: &mut M,
    vrs: &[u32],
    orders: &[i32],
    out: &mut [f64],
) -> CallResult {
    for ((&r, &k), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
        let v = derivative_var::<M>(r, Causality::Output)?;
        let name = v.info().name;
        if k < 1 {
            return Err(Failure::Error(format!(
                "order {k} for {name}: the order must be at least 1"
            )));
        }
        let d = if k > M::MAX_OUTPUT_DERIVATIVE_ORDER {
            0.0
        } else {
            output_derivative(model, v, r, k)?
        };
        if !d.is_finite() {
            return Err(Failure::Error(format!(
                "derivative {k} of {name} = {}: a result must be finite",
                Num(d)
            )));
        }
        *slot = d;
    }
    Ok(())
}

/// dⁿ/dtⁿ at t = 0 (n = `order`, 1 or 2) of `at(δt)`, a model's output
/// δt away along its own motion, by the central difference of step `dt`:
/// (at(dt) − at(−dt)) / 2dt, or (at(dt) − 2 at(0) + at(−dt)) / dt² (both
/// exact for a quadratic), for a model whose outputs' time derivatives
/// have no closed form. Choosing `dt` is the model's: it knows the time
/// scale of its outputs.
pub fn central_difference(order: i32, dt: f64, at: impl Fn(f64) -> f64) -> f64 {
    if order == 1 {
        (at(dt) - at(-dt)) / (2.0 * dt)
    } else {
        (at(dt) - 2.0 * at(0.0) + at(-dt)) / (dt * dt)
    }
}

/// The states δt along a model's own motion from `x`, its states moving at
/// `dx` and accelerating at `ddx`: x + (δt ẋ + ½ δt² ẍ), exact to
/// O(δt³), what a model's outputs at shifted times
/// ([`central_difference`] of them: [`along_motion`]) are evaluated at.
pub fn moved<const N: usize>(x: &[f64; N], dx: &[f64; N], ddx: &[f64; N], dt: f64) -> [f64; N] {
    std::array::from_fn(|k| x[k] + (dt * dx[k] + 0.5 * dt * dt * ddx[k]))
}

/// dⁿ/dtⁿ (n = `order`, 1 or 2) of a model's output along its own motion,
/// for a model that gives only its output at a shifted time:
/// [`central_difference`] of `output_at(δt, x_δt)`, the output at t + δt
/// with the states [`moved`] there (the inputs, if they follow
/// derivatives, are the model's to move by δt).
pub fn along_motion<const N: usize>(
    order: i32,
    dt: f64,
    (x, dx, ddx): (&[f64; N], &[f64; N], &[f64; N]),
    output_at: impl Fn(f64, &[f64; N]) -> f64,
) -> f64 {
    central_difference(order, dt, |d| output_at(d, &moved(x, dx, ddx, d)))
}
