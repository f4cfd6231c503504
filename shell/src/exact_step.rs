//! The Co-Simulation policy of a model that steps without a solver (an
//! exact propagation, as USMStator's): written once here, beside the
//! solver-driven one of [`crate::cosim`].
//!
//! - [`within_bound`]: the work of one doStep known before it is done (the
//!   pieces of a propagation split at switching instants) bounded per
//!   call: beyond the bound the step is refused with fmi2Discard at its
//!   start, before any work, naming the step that fits;
//! - [`first_non_finite`]: the first state or integral a step left not
//!   finite, by name, for the model to keep the state it had and discard.
//!
//! Tested in `shell/tests/exact_step.rs`.
#![forbid(unsafe_code)]
use crate::{step_that_fits, CallResult, Failure, ModelDescription};

/// `Ok` if a step of `h` s whose work is `units` (of what `what` says, in
/// the message: "half periods of the square wave") stays within `max`;
/// else fmi2Discard before any work, at the step's start, naming `fits`,
/// the longest step within the bound, rounded down so that it passes
/// ([`step_that_fits`]).
pub fn within_bound(h: f64, units: f64, max: f64, what: &str, fits: f64) -> CallResult {
    if units <= max {
        return Ok(());
    }
    Err(Failure::Discard(format!(
        "a step of {h} s crosses {units:.3e} {what}, more than the {max:.0} one doStep may; the step was not taken (fmi2LastSuccessfulTime = its start): use steps of at most {:e} s",
        step_that_fits(fits)
    )))
}

/// The name of the first of the states `x` (in the description's state
/// order) and the integrals `q` (in its `integrals` order) that is not
/// finite; None if all are.
#[inline]
pub fn first_non_finite(d: &ModelDescription, x: &[f64], q: &[f64]) -> Option<&'static str> {
    // every step asks: the plain test first, the names only for a failure
    if x.iter().chain(q).all(|v| v.is_finite()) {
        return None;
    }
    let vrs = d.states.iter().zip(x).chain(d.integrals.iter().zip(q));
    let (&vr, _) = vrs.into_iter().find(|(_, v)| !v.is_finite())?;
    Some(d.variables[vr as usize].name)
}
