//! The Co-Simulation driver of a model on the adaptive solver `usm_solver`
//! (ROS34PW2), written once for every model: the solver built from the
//! experiment's tolerance, one communication step integrated under a work
//! budget with its accepted steps reported (FMI 3.0's intermediate update),
//! the discard at the last accepted point with a message naming the step
//! that fits, and the steady-state hold's rule.
//!
//! Invariants (tested in `shell/tests/cosim_driver.rs` on Dahlquist's
//! equation): a step that stops early leaves the states and quadratures at
//! the last accepted point, at the time it names, inside the step; the
//! budget bounds the attempts of one call whatever its length; a hold is
//! set only at a point within [`STEADY_TOLERANCE`] of a stable
//! equilibrium, and kept only while the right-hand side is time-invariant
//! and the inputs the same.
#![forbid(unsafe_code)]
use crate::Failure;
use usm_solver::{Integrator, Quadrature, Rhs, SolverError};

/// Distance from an equilibrium, in units of the solver tolerance, below
/// which a model may hold its states at it (no integration while its
/// inputs stay the same): the solver's rule ([`Integrator::is_steady`]),
/// shared with physics crates' own steppers (USMDrive's), which cannot see
/// the shell.
pub use usm_solver::STEADY_TOLERANCE;

/// The solver for `rtol` and the states' nominals, or why `rtol` cannot be
/// honoured. Not clamped: a result computed at another tolerance than the
/// one asked for would be reported as if it met it.
pub fn solver_for<const N: usize>(rtol: f64, nominal: [f64; N]) -> Result<Integrator<N>, String> {
    let solver = Integrator::new(rtol, nominal);
    if solver.rtol() != rtol {
        return Err(format!("tolerance {rtol:e} is outside what the solver can honour in double precision ({:e} is the nearest it can)", solver.rtol()));
    }
    Ok(solver)
}

/// Whether a restored `solver` is the one [`solver_for`] builds for `rtol`
/// and `nominal` (its step size and Jacobian aside, which only steer).
pub fn check_solver<const N: usize>(
    solver: &Integrator<N>,
    rtol: f64,
    nominal: [f64; N],
) -> Result<(), String> {
    let expected = Integrator::new(rtol, nominal);
    let s = solver;
    if s.rtol() != rtol || s.atol() != expected.atol() || s.nominal() != expected.nominal() {
        return Err(format!(
            "solver rtol = {:e}, nominal = {:?}, atol = {:?}, but the experiment and the model give rtol = {rtol:e}, nominal = {:?}, atol = {:?}",
            s.rtol(),
            s.nominal(),
            s.atol(),
            expected.nominal(),
            expected.atol()
        ));
    }
    Ok(())
}

/// One communication step [t0, t1] for [`integrate`]: its span, the
/// largest solver step in it and the work budget, whatever the span's
/// length: `budget` solver step attempts and `work` work units (one per
/// evaluation and Jacobian, plus what the right-hand side reports,
/// `usm_solver::Rhs::work`; `u64::MAX`: attempts only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPlan {
    pub t0: f64,
    pub t1: f64,
    pub max_step: f64,
    pub budget: u64,
    pub work: u64,
}

/// Where and why a step stopped before its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stopped {
    pub plan: StepPlan,
    pub error: SolverError,
}

impl Stopped {
    /// The last accepted point, where the states were left.
    pub fn t(&self) -> f64 {
        match self.error {
            SolverError::NonFinite { t }
            | SolverError::StepTooSmall { t, .. }
            | SolverError::TooManySteps { t } => t,
        }
    }

    /// fmi2Discard naming the last accepted point and, for a spent budget,
    /// the communication step that fits in it (what this one covered);
    /// `detail` says what the model knows of another stop.
    pub fn discard(&self, detail: impl FnOnce(&SolverError) -> Option<String>) -> Failure {
        let StepPlan {
            t0,
            t1,
            budget,
            work,
            ..
        } = self.plan;
        let t = self.t();
        let units = if work == u64::MAX {
            String::new()
        } else {
            format!(" or {work} work units — solver evaluations and the contact evaluations inside them —")
        };
        let why = match self.error {
            SolverError::TooManySteps { .. } => format!(
                "the work budget of {budget} solver steps{units} per doStep is spent (steps of at most {:e} s, as much as it covered of this one, fit in it at these inputs)",
                crate::step_that_fits(t - t0)
            ),
            other => detail(&other).unwrap_or_else(|| other.to_string()),
        };
        Failure::Discard(format!(
            "{why}; stopped at t = {t} s of [{t0}, {t1}] s (fmi2LastSuccessfulTime): retry from a saved FMU state with a shorter communication step"
        ))
    }
}

/// Integrates `x` (and the quadratures `q`, if given) over the step of
/// `plan`, telling `reached` the accepted points inside it. On a stop, `x`
/// and `q` hold the last accepted point, [`Stopped::t`].
pub fn integrate<const N: usize, const M: usize, F: Quadrature<N, M>>(
    solver: &mut Integrator<N>,
    rhs: &mut F,
    plan: StepPlan,
    x: &mut [f64; N],
    q: Option<&mut [f64; M]>,
    reached: &mut dyn FnMut(f64),
) -> Result<(), Stopped> {
    solver.set_max_step(plan.max_step);
    solver.set_max_steps(plan.budget);
    solver.set_max_work(plan.work);
    let (t0, t1) = (plan.t0, plan.t1);
    match q {
        Some(q) => solver.advance_with_quadrature_reporting(rhs, t0, x, q, t1, reached),
        None => solver.advance_reporting(rhs, t0, x, t1, reached),
    }
    .map_err(|error| Stopped { plan, error })
}

/// Whether the states `x` at `t`, after a step from `x0` that left them
/// practically unchanged, sit within [`STEADY_TOLERANCE`] of a stable
/// equilibrium of `rhs` (which must not depend on time): then they may be
/// held while the inputs stay.
pub fn settled<const N: usize, F: Rhs<N>>(
    solver: &mut Integrator<N>,
    rhs: &mut F,
    x0: &[f64; N],
    x: &[f64; N],
    t: f64,
) -> bool {
    solver.is_steady(rhs, t, x0, x)
}

/// Whether a restored hold still stands: `x` within [`STEADY_TOLERANCE`]
/// of a stable equilibrium of `rhs`, checked on a copy of the solver so
/// that the restored state stays as it was.
pub fn still_settled<const N: usize, F: Rhs<N>>(
    solver: &Integrator<N>,
    rhs: &mut F,
    t: f64,
    x: &[f64; N],
) -> bool {
    solver
        .clone()
        .equilibrium_distance(rhs, t, x)
        .is_some_and(|d| d <= STEADY_TOLERANCE)
}

/// The hold kept for this step only if the right-hand side is
/// time-invariant (no input follows derivatives) and the inputs are the
/// held ones (`same`, to the model's rounding rule); else released.
pub fn keep_hold<I>(held: &mut Option<I>, time_invariant: bool, same: impl Fn(&I) -> bool) {
    if !time_invariant || !held.as_ref().is_some_and(same) {
        *held = None;
    }
}
