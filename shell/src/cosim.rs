//! The Co-Simulation driver of a model on the adaptive solver `usm_solver`
//! (ROS34PW2), written once for every model: the solver built from the
//! experiment's tolerance, one communication step integrated under a work
//! budget with its accepted steps reported (FMI 3.0's intermediate update),
//! the discard at the last accepted point with a message naming the step
//! that fits, the steady-state hold's rule, and the whole communication
//! step of a model that answers [`SolverStep`] ([`do_step`]).
//!
//! Invariants (tested in `shell/tests/cosim_driver.rs` on Dahlquist's
//! equation): a step that stops early leaves the states and quadratures at
//! the last accepted point, at the time it names, inside the step; the
//! budget bounds the attempts of one call whatever its length; a hold is
//! set only at a point within [`STEADY_TOLERANCE`] of a stable
//! equilibrium, and kept only while the right-hand side is time-invariant
//! and the inputs the same; [`step_or_hold`] integrates as [`integrate`] does,
//! bit for bit, takes no solver step while a hold stands, and sets one only
//! after a step that settled under a right-hand side constant in time; the
//! quadratures of a hold ([`ConstantRates`]) grow by their rates times the
//! step, the rates evaluated once per key and a failed evaluation leaving
//! them as they were. And of a whole step of a [`SolverStep`] model
//! ([`do_step`], tested in `shell/tests/solver_step.rs`): it is
//! [`step_or_hold`]'s bit for bit and the model reaches its end; a stop
//! leaves the model at the last accepted point, as if the step had been
//! taken whole to there, with the discard's words; a step the model refuses
//! leaves it as it was; a held step takes no solver step and grows only
//! quadratures that are integrated; a restored hold stands only where it
//! still holds, the solver untouched.
#![forbid(unsafe_code)]
use crate::state_check::before_initialisation;
use crate::{CallResult, Category, Experiment, Failure, Interface, Logger, Mode};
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
    solver
        .check_made_with(rtol, nominal)
        .map_err(|e| format!("{e} (the experiment's tolerance and the model's nominals)"))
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
///
/// Not inlined: the solver's loop stays one function of its own whichever
/// caller (a model's step or [`step_or_hold`]) it is reached from, so that
/// its inlining does not move with the caller's code (inlined into
/// `step_or_hold`, USMContact's step cost 1.7 % more instructions).
#[inline(never)]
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

/// Relative change of an input below which a steady-state hold stays
/// (about 4500 units in the last place: rounding, not a change of the
/// operating point; the states' error it allows is ~1e-12 relative, far
/// below any solver tolerance).
pub const HOLD_ROUNDING: f64 = 1e-12;

/// Whether the inputs `now` are the `held` ones to rounding: each within
/// [`HOLD_ROUNDING`] of it, relative (the generated `Inputs::same_to_rounding`
/// over their slots). A master that passes another FMU's outputs (a stator
/// model in steady state) changes them in their last bits every step; that
/// must not release a hold, while any real change, or a drift that adds up
/// past it, does. The exact equality first decides the common case (the
/// same values set again) in one pass; it is the rounding test's answer
/// there (`a == b` passes it, ±0 included; a NaN fails both).
#[inline]
pub fn same_to_rounding(now: &[f64], held: &[f64]) -> bool {
    now == held
        || (now.len() == held.len()
            && now
                .iter()
                .zip(held)
                .all(|(a, b)| (a - b).abs() <= HOLD_ROUNDING * a.abs().max(b.abs())))
}

/// The hold kept for this step only if the right-hand side is
/// time-invariant (no input follows derivatives) and the inputs are the
/// held ones (`same`, to the model's rounding rule); else released.
pub fn keep_hold<I>(held: &mut Option<I>, time_invariant: bool, same: impl Fn(&I) -> bool) {
    if !time_invariant || !held.as_ref().is_some_and(same) {
        *held = None;
    }
}

/// One communication step of a model that may hold its states at a steady
/// state ([`step_or_hold`]): the step's plan and length, the inputs a hold
/// set now would be under, and the model's two rules of a hold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldStep<I> {
    pub plan: StepPlan,
    /// The communication step size h (`plan.t1 = plan.t0 + h`); no work
    /// unless it is positive.
    pub h: f64,
    /// The inputs now: a hold set after this step is under them.
    pub inputs: I,
    /// The right-hand side does not follow time through the inputs (no
    /// input follows derivatives): else no hold is kept or set.
    pub time_invariant: bool,
    /// The right-hand side does not follow time of itself either (no
    /// carrier ripple): else no hold is set, however still the states.
    pub constant_rhs: bool,
}

/// What [`step_or_hold`] did over a step that did not stop early.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Integrated to the end of the step; `settled` if the states were
    /// found at a stable equilibrium there and a hold was set.
    Integrated { settled: bool },
    /// The states were held, not integrated: the model grows its
    /// quadratures at their constant rates ([`ConstantRates`]).
    Held,
    /// h = 0: nothing to do.
    Empty,
}

/// One communication step with the steady-state hold's rule around
/// [`integrate`]: the hold kept only if time-invariant and the inputs the
/// held ones (`same`, [`keep_hold`]); without a hold, `x` and `q` integrated
/// over the plan on a right-hand side from `rhs`, and a hold set at the
/// inputs of the step if the states settled ([`settled`], only with
/// `constant_rhs` and `time_invariant`); with one, nothing integrated.
/// On a stop, `x` and `q` hold the last accepted point ([`Stopped::t`]).
pub fn step_or_hold<const N: usize, const M: usize, F: Quadrature<N, M>, I: Copy>(
    solver: &mut Integrator<N>,
    hold: &mut Option<I>,
    step: &HoldStep<I>,
    same: impl Fn(&I) -> bool,
    mut rhs: impl FnMut() -> F,
    (x, q): (&mut [f64; N], Option<&mut [f64; M]>),
    reached: &mut dyn FnMut(f64),
) -> Result<Outcome, Stopped> {
    keep_hold(hold, step.time_invariant, same);
    if step.h <= 0.0 {
        return Ok(Outcome::Empty);
    }
    if hold.is_some() {
        return Ok(Outcome::Held);
    }
    let x0 = *x;
    integrate(solver, &mut rhs(), step.plan, x, q, reached)?;
    let settled = step.constant_rhs
        && step.time_invariant
        && settled(solver, &mut rhs(), &x0, x, step.plan.t1);
    if settled {
        *hold = Some(step.inputs);
    }
    Ok(Outcome::Integrated { settled })
}

/// Quadratures growing at constant rates over a held steady state (the
/// states, the inputs and the right-hand side constant): by the rates times
/// the step, exactly, with no integration. The rates are kept with the key
/// they were evaluated at (e.g. the held inputs and states) and evaluated
/// again only when it changes.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantRates<K, const M: usize>(Option<(K, [f64; M])>);

impl<K, const M: usize> Default for ConstantRates<K, M> {
    fn default() -> Self {
        ConstantRates(None)
    }
}

impl<K: PartialEq, const M: usize> ConstantRates<K, M> {
    /// `q` grown by h times the rates at `key` (from `rates` unless kept).
    pub fn grow<E>(
        &mut self,
        key: K,
        q: &mut [f64; M],
        h: f64,
        rates: impl FnOnce() -> Result<[f64; M], E>,
    ) -> Result<(), E> {
        let p = match &self.0 {
            Some((k, p)) if *k == key => *p,
            _ => {
                let p = rates()?;
                self.0 = Some((key, p));
                p
            }
        };
        for (qk, pk) in q.iter_mut().zip(p) {
            *qk += pk * h;
        }
        Ok(())
    }
}

/// A restored state's solver as its mode requires: the one a model starts
/// with (`start_rtol`) before initialisation, else the one
/// fmi2ExitInitializationMode built from the experiment's tolerance
/// (`start_rtol` where it gives none) and the nominals ([`check_solver`]).
pub fn check_solver_in<const N: usize>(
    solver: &Integrator<N>,
    exp: &Experiment,
    mode: Mode,
    start_rtol: f64,
    nominal: [f64; N],
) -> Result<(), String> {
    let rtol = if before_initialisation(mode) {
        start_rtol
    } else {
        exp.tolerance.unwrap_or(start_rtol)
    };
    check_solver(solver, rtol, nominal)
}

/// Whether a Co-Simulation step after initialisation can have moved a
/// restored field (`what`, for the message) off its initial value
/// (`initial`: it is there): where none can have, `Ok(false)` (nothing more
/// to check) if it is there, else the error, `why` saying what it is
/// before a step.
pub fn moved_by_a_step(
    what: &str,
    initial: bool,
    (mode, interface): (Mode, Interface),
    why: &str,
) -> Result<bool, String> {
    if interface == Interface::CoSimulation && !before_initialisation(mode) {
        return Ok(true);
    }
    match initial {
        true => Ok(false),
        false => Err(format!("{what} in {mode:?}: {why}")),
    }
}

/// A restored hold (the model's field `name`, `held` if set) stands only
/// where a Co-Simulation step after initialisation can have set it.
pub fn check_hold_in(
    name: &str,
    held: bool,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    if held && (interface != Interface::CoSimulation || before_initialisation(mode)) {
        return Err(format!(
            "{name} is set in {mode:?}: only a Co-Simulation step sets a steady-state hold"
        ));
    }
    Ok(())
}

/// The inputs a model's outputs are evaluated at while a hold stands: the
/// held ones where the inputs now are the same to rounding (`same`) but
/// not bit for bit, and none follows derivatives, so that the outputs stay
/// as constant as the held states (a master passing another FMU's outputs
/// moves them in their last bits every step); `None`: the inputs as they are.
pub fn held_inputs<I: PartialEq>(
    now: &I,
    held: Option<I>,
    time_invariant: bool,
    same: impl Fn(&I) -> bool,
) -> Option<I> {
    held.filter(|h| h != now && time_invariant && same(h))
}

/// `f` of a model's variables `vars` at the inputs [`held_inputs`] gives:
/// their inputs (`inputs` of them) swapped for the held ones for the call
/// and back after it, or as they are (`same(now, held)`: the model's
/// rounding rule; `time_invariant`: no input follows derivatives).
pub fn at_held_inputs<V, I: Copy + PartialEq, R>(
    vars: &mut V,
    inputs: fn(&mut V) -> &mut I,
    (held, time_invariant): (Option<I>, bool),
    same: fn(&I, &I) -> bool,
    f: impl FnOnce(&V) -> R,
) -> R {
    let now = *inputs(vars);
    match held_inputs(&now, held, time_invariant, |h| same(&now, h)) {
        Some(held) => {
            *inputs(vars) = held;
            let r = f(vars);
            *inputs(vars) = now;
            r
        }
        None => f(vars),
    }
}

/// Whether a restored hold (`held`) still stands: the inputs the held ones
/// (`same`), a right-hand side constant in time (`constant`: no ripple, no
/// input along derivatives), and the states `x` at `t` still settled on a
/// right-hand side from `rhs` ([`still_settled`], the solver untouched).
pub fn hold_stands<const N: usize, F: Rhs<N>, I>(
    solver: &Integrator<N>,
    held: Option<&I>,
    same: impl Fn(&I) -> bool,
    constant: bool,
    rhs: impl FnOnce() -> F,
    (t, x): (f64, &[f64; N]),
) -> bool {
    held.is_some_and(same) && constant && still_settled(solver, &mut rhs(), t, x)
}

/// What a [`SolverStep`] model's right-hand side is read from over one
/// step (its variables, with what it fixed for the step, e.g. a carrier's
/// phase law), borrowed beside its solver and hold ([`SolverStep::parts`]).
pub trait StepSource<const N: usize, const M: usize, I> {
    /// The right-hand side with its quadratures, for the solver.
    type Rhs: Quadrature<N, M>;

    /// A right-hand side over the step (asked for again for the settled
    /// test after it).
    fn rhs(&self) -> Self::Rhs;

    /// Whether the inputs now are the `held` ones, to the model's rounding
    /// rule ([`keep_hold`]).
    fn same(&self, held: &I) -> bool;
}

/// What one step of a [`SolverStep`] model works on, borrowed apart from
/// the model ([`SolverStep::parts`]).
pub struct StepParts<'a, const N: usize, const M: usize, I, S> {
    pub solver: &'a mut Integrator<N>,
    pub hold: &'a mut Option<I>,
    /// The source of the step's right-hand side.
    pub source: S,
    /// The solver's states now.
    pub x: [f64; N],
    /// The quadratures now, `Some` where the step integrates them.
    pub q: Option<[f64; M]>,
}

/// A model whose Co-Simulation step is one [`step_or_hold`] of `N` solver
/// states and `M` quadratures (its energies, say): the model answers its
/// physics (the plan and rules of a step, its right-hand side, the states
/// that follow in closed form, the quadratures' rates over a hold, its
/// words), [`do_step`] does the rest once for every such model.
pub trait SolverStep<const N: usize, const M: usize> {
    /// The inputs a steady-state hold is set under.
    type Inputs: Copy;
    /// [`StepSource`] of one step.
    type Source<'a>: StepSource<N, M, Self::Inputs>
    where
        Self: 'a;

    /// Before the step from `t0` of length `h`: the model's refusals
    /// (inputs it cannot step under), what it moves at a communication
    /// point, then the step's plan and its rules of a hold.
    fn begin_step(&mut self, t0: f64, h: f64) -> CallResult<HoldStep<Self::Inputs>>;

    /// The solver, the hold, the step's source and the states and
    /// quadratures now, borrowed apart.
    fn parts(&mut self) -> StepParts<'_, N, M, Self::Inputs, Self::Source<'_>>;

    /// The states `x` and the quadratures `q` (if integrated) reached at
    /// `t`, the end of the step or its last accepted point: written with
    /// the time and whatever follows them in closed form, caches dropped.
    fn reach(&mut self, t: f64, x: &[f64; N], q: Option<&[f64; M]>);

    /// Over a held step of length `h` (the states not integrated), the
    /// quadratures `q` grown at their constant rates ([`ConstantRates`]).
    fn grow_held(&mut self, q: &mut [f64; M], h: f64) -> CallResult;

    /// The log line's words on the states at which a hold was set.
    fn settled_words(&self, x: &[f64; N]) -> String;

    /// What the model knows of a stop other than a spent budget
    /// ([`Stopped::discard`]); the default: the solver's own words.
    fn stop_words(&self, _error: &SolverError) -> Option<String> {
        None
    }

    /// Whether the hold of a restored state still stands at its time `t`
    /// ([`hold_stands`]: the inputs the held ones, `constant` — a
    /// right-hand side constant in time now —, and the states still
    /// settled), the solver untouched and the Jacobian taken by differences
    /// ([`ByDifferences`]), whatever the right-hand side knows.
    fn restored_hold_stands(&mut self, t: f64, constant: bool) -> bool {
        let p = self.parts();
        let source = &p.source;
        hold_stands(
            p.solver,
            p.hold.as_ref(),
            |held| source.same(held),
            constant,
            || ByDifferences(source.rhs()),
            (t, &p.x),
        )
    }
}

/// A right-hand side's f alone: the solver takes its Jacobian by
/// differences, and every other property is the solver's default (as for
/// a plain function).
pub struct ByDifferences<R>(pub R);

impl<const N: usize, R: Rhs<N>> Rhs<N> for ByDifferences<R> {
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        self.0.f(t, x)
    }
}

/// One communication step of a [`SolverStep`] model from `t0`, of length
/// `h`: [`SolverStep::begin_step`] (a refusal there leaves the model as it
/// was), then [`step_or_hold`] on its solver, hold and right-hand side with
/// the model's accepted points told to `reached`; the model
/// [`reach`](SolverStep::reach)es the end of the step, or on a stop its
/// last accepted point, and the step ends with [`Stopped::discard`]
/// there; over a held step the quadratures grow at their constant rates
/// ([`SolverStep::grow_held`], only where they are integrated); a hold set
/// is logged (category Events).
pub fn do_step<const N: usize, const M: usize, S: SolverStep<N, M>>(
    model: &mut S,
    t0: f64,
    h: f64,
    log: &Logger,
    reached: &mut dyn FnMut(f64),
) -> CallResult<Outcome> {
    let step = model.begin_step(t0, h)?;
    let (outcome, x, mut q) = {
        let StepParts {
            solver,
            hold,
            source,
            mut x,
            mut q,
        } = model.parts();
        let outcome = step_or_hold(
            solver,
            hold,
            &step,
            |held| source.same(held),
            || source.rhs(),
            (&mut x, q.as_mut()),
            reached,
        );
        (outcome, x, q)
    };
    let t1 = step.plan.t1;
    let outcome = match outcome {
        Err(stop) => {
            model.reach(stop.t(), &x, q.as_ref());
            return Err(stop.discard(|e| model.stop_words(e)));
        }
        Ok(outcome) => outcome,
    };
    match outcome {
        Outcome::Integrated { settled: true } => log.log(
            Category::Events,
            &format!(
                "steady state at t = {t1} s: {}, held while the inputs are",
                model.settled_words(&x)
            ),
        ),
        Outcome::Held => {
            if let Some(q) = q.as_mut() {
                model.grow_held(q, h)?;
            }
        }
        _ => {}
    }
    model.reach(t1, &x, q.as_ref());
    Ok(outcome)
}
