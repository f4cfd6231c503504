//! Co-Simulation steps of the coupled drive with error control: the
//! solver of `usm_solver` over the 11 solver states
//! ([`crate::SOLVER_STATES`]) with the exact Jacobian of
//! [`crate::jacobian`], φ_R and the ledger's energies as quadratures of the
//! same steps, θ in closed form (θ0 + ω(t − t0) for the held f_s). The
//! method by formulation ([`method`]): the envelope's ROS34PW2 (L-stable,
//! for its stiff start-up), formulation 1's two-stage Gauss–Legendre
//! collocation, whose quadratic stored energies (the stator's, ½Jω_R²,
//! ½m_R ẇ_R²) balance their integrated powers on its stages to the Newton
//! tolerance, so that the carrier-resolved ledger closes whatever the
//! tolerance (ROS34PW2's damping of the 45 kHz oscillation was an energy
//! loss of about 100× the tolerance, tests/stepping.rs).
//!
//! Formulation 1 with the square wave: the switching instants of both
//! phases are step boundaries (as USMStator's exact propagation splits at
//! them); between two the levels are held, so the right-hand side is
//! smooth where the solver integrates it. A step is bounded in work, by
//! what it costs, whatever h: at most [`WORK_BUDGET`] work units (the
//! solver's evaluations and Jacobians, and the contact evaluations of the
//! period averages inside them, `Rhs::work`) and [`STEP_BUDGET`] solver
//! attempts per [`Stepper::advance`].
use crate::ledger::{self, NQ};
use crate::{
    jacobian, levels_at, nominals, rhs_powers_work, state, DriveParams, Formulation, Inputs, State,
    N, N_SOLVER, SOLVER_STATES,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use usm_solver::{Integrator, Jacobian, Method, Quadrature, Rhs, SolverError, Stats};
use usm_stator_physics::{exact, Waveform};

/// Solver attempts (accepted or rejected) one [`Stepper::advance`] may
/// take: beyond it the step stops at its last accepted point with
/// [`StepError`]. 20 000 as USMContact's doStep: it bounds the steps whose
/// right-hand side is cheap (formulation 1, the ideal wave's closed form).
pub const STEP_BUDGET: u64 = 20_000;

/// Work units one [`Stepper::advance`] may spend (`usm_solver`'s
/// `Integrator::set_max_work`: one per evaluation and per Jacobian, plus
/// the period averages' contact evaluations, `law::JACOBIAN_NODE_UNITS`):
/// beyond it the step stops at its last accepted point with [`StepError`].
/// A unit costs at most about 0.2 µs in release, so a step at most about
/// half a second on an idle core (docs/reliability.md); the rated start-up
/// at 1e-8 spends about 20 000 units a millisecond.
pub const WORK_BUDGET: u64 = 2_500_000;

/// Quadratures of a step: φ_R, then the ledger's NQ energies.
const NQUAD: usize = 1 + NQ;

/// Why a step stopped early; the state is that of `t`, its last accepted
/// point (fmi2LastSuccessfulTime).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepError {
    pub t: f64,
    pub cause: SolverError,
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.cause {
            SolverError::TooManySteps { .. } => write!(
                f,
                "the work budget of one step ({WORK_BUDGET} work units — solver evaluations and the period averages' contact evaluations — or {STEP_BUDGET} solver steps) is spent; stopped at t = {} s",
                self.t
            ),
            other => write!(f, "{other}; stopped at t = {} s", self.t),
        }
    }
}

impl std::error::Error for StepError {}

/// The solver and its memory across steps (step size, Jacobian, a held
/// steady state): part of the FMU state, serialisable, so a restored run
/// continues bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stepper {
    solver: Integrator<N_SOLVER>,
    /// The steady state the envelope formulation holds, if any.
    #[serde(default)]
    hold: Option<Hold>,
}

/// A steady state of the envelope formulation, held (the solver's rule,
/// [`Integrator::is_steady`], as USMContact's Co-Simulation holds one):
/// with the inputs held its right-hand side is constant in time, and the
/// solver states were found within [`usm_solver::STEADY_TOLERANCE`] of the
/// tolerance from a stable equilibrium. While held, a step moves no
/// solver state; φ_R and the energies grow by their constant rates times
/// the step, θ by ω_s h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Hold {
    /// The solver states held.
    y: [f64; N_SOLVER],
    /// The inputs under which they were last found steady.
    inputs: Inputs,
    /// The effective parameters they were found steady with (the model
    /// layer derives some from its inputs, e.g. the stiffness drifted by
    /// USMDrive's k_drift): the held key is everything the right-hand side
    /// receives, so a change of either re-examines the hold.
    params: DriveParams,
    /// dφ_R/dt and the ledger's powers there.
    rates: [f64; NQUAD],
}

/// The solver's method for formulation `f`: Gauss–Legendre collocation for
/// the carrier-resolved formulation 1, where it closes the ledger (module
/// docs) and, being of order 4 with the step capped at an eighth of a
/// period, costs fewer evaluations at equal accuracy; ROS34PW2 for the
/// envelope, whose start-up is stiff (the 10 kHz axial contact mode, the
/// still stator's self-locking creep) and wants L-stability.
pub fn method(f: Formulation) -> Method {
    match f {
        Formulation::Instantaneous => Method::GaussLegendre2,
        Formulation::Envelope => Method::Ros34pw2,
    }
}

/// The solver states' nominals.
fn solver_nominals(f: Formulation) -> [f64; N_SOLVER] {
    let n = nominals(f);
    SOLVER_STATES.map(|k| n[k])
}

impl Stepper {
    /// A solver with relative tolerance `tol` (absolute tolerances `tol`
    /// times each state's nominal); a tolerance the solver cannot honour in
    /// double precision (outside [1e-13, 0.1], or NaN) is refused, not clamped.
    ///
    /// The envelope's ledger closes to about 0.2·tol of the input over the
    /// rated start-up (the stator's quadratic stored energy against its
    /// integrated powers): a run that needs it to 1e-8 steps at 1e-8
    /// (tests/startup.rs). Formulation 1's closes to about 1e-13 at any
    /// tolerance (the module docs).
    pub fn new(tol: f64, f: Formulation) -> Result<Stepper, String> {
        let solver = Integrator::new(tol, solver_nominals(f)).with_method(method(f));
        if solver.rtol() != tol {
            return Err(format!(
                "tolerance {tol:e} is outside what the solver can honour ({:e} is the nearest)",
                solver.rtol()
            ));
        }
        Ok(Stepper { solver, hold: None })
    }

    /// The steady state held, if any.
    pub fn hold(&self) -> Option<&Hold> {
        self.hold.as_ref()
    }

    /// After a restored or deserialised state: keeps the hold only if it
    /// still holds at `s` (the same solver states, within the steady
    /// tolerance of a stable equilibrium under the inputs it was found at,
    /// checked on a copy of the solver so that the stepper stays as it was
    /// serialised), as USMContact re-derives its own. A genuine hold passes
    /// (the same computation on the same cached Jacobian), so a restored
    /// run continues bit for bit.
    pub fn recheck_hold(&mut self, p: &DriveParams, s: &State, t: f64) {
        let Some(hold) = self.hold else { return };
        let y = SOLVER_STATES.map(|k| s.x[k]);
        let mut piece = Piece::new(&hold.params, &hold.inputs, s, t);
        let still = p.formulation == Formulation::Envelope
            && y == hold.y
            && self
                .solver
                .clone()
                .equilibrium_distance(&mut piece, t, &y)
                .is_some_and(|d| d <= usm_solver::STEADY_TOLERANCE);
        if !still {
            self.hold = None;
        }
    }

    pub fn tolerance(&self) -> f64 {
        self.solver.rtol()
    }

    /// Refuses a stepper that [`Stepper::new`] at tolerance `tol` for
    /// formulation `f` and later steps could not have produced (a tampered
    /// or corrupted FMU state): the solver's own checks, and its tolerance
    /// and nominals those of `new`.
    pub fn validate(&self, tol: f64, f: Formulation) -> Result<(), String> {
        self.solver.validate()?;
        if let Some(hold) = &self.hold {
            let finite = hold.y.iter().chain(&hold.rates).all(|v| v.is_finite());
            if f != Formulation::Envelope || !finite {
                return Err(format!(
                    "a steady-state hold in formulation {f:?} with states {:?} and rates {:?} (only the envelope holds, at finite values)",
                    hold.y, hold.rates
                ));
            }
        }
        self.solver
            .check_made_with(tol, solver_nominals(f))
            .map_err(|e| format!("{e} (tolerance {tol:e}, formulation {f:?})"))
    }

    /// The solver's work counters since [`Stepper::new`].
    pub fn stats(&self) -> Stats {
        self.solver.stats()
    }

    /// Advances `s` from `t0` by `h` with the inputs held: the states, θ,
    /// φ_R and the energies; the square wave's levels after the step; the
    /// stored energy at its end. A step whose start differs in stored
    /// energy from the last one's end (a new f_s in formulation 2) books
    /// the difference as E_retune first. On error the state is that of
    /// the error's t.
    pub fn advance(
        &mut self,
        p: &DriveParams,
        u: &Inputs,
        s: &mut State,
        t0: f64,
        h: f64,
    ) -> Result<(), StepError> {
        self.advance_reporting(p, u, s, t0, h, &mut |_| {})
    }

    /// [`Stepper::advance`], the same numbers, and `reached(t)` at each
    /// internal point of the step in increasing order inside (t0, t0 + h)
    /// (FMI 3.0's intermediate update): the solver's accepted steps and,
    /// formulation 1 with the square wave, the switching instants it
    /// splits at. A held steady state has none: nothing is integrated.
    pub fn advance_reporting(
        &mut self,
        p: &DriveParams,
        u: &Inputs,
        s: &mut State,
        t0: f64,
        h: f64,
        reached: &mut dyn FnMut(f64),
    ) -> Result<(), StepError> {
        if let Some(end) = s.e_end {
            s.energy[ledger::E_RETUNE] += ledger::stored(p, u, &s.x).total() - end;
        }
        if h > 0.0 && self.holds(p, u, s, t0) {
            self.advance_held(p, u, s, h);
            return Ok(());
        }
        let y0 = SOLVER_STATES.map(|k| s.x[k]);
        self.integrate_step(p, u, s, (t0, h), reached)?;
        if p.formulation == Formulation::Envelope && h > 0.0 {
            self.detect_steady_state(p, u, s, &y0, t0 + h);
        }
        Ok(())
    }

    /// Whether the held steady state (if any) still holds at `s` under `u`:
    /// the same solver states, and the same inputs and parameters, or ones under which
    /// the states are still within the steady tolerance of the
    /// equilibrium (the Newton step with the cached Jacobian, which found
    /// it attracting: a controller's traffic moves the inputs in their
    /// last digits every step). Drops the hold otherwise.
    fn holds(&mut self, p: &DriveParams, u: &Inputs, s: &State, t: f64) -> bool {
        let Some(hold) = self.hold else {
            return false;
        };
        let y = SOLVER_STATES.map(|k| s.x[k]);
        if p.formulation != Formulation::Envelope || y != hold.y {
            self.hold = None;
            return false;
        }
        if *u == hold.inputs && *p == hold.params {
            return true;
        }
        let (f0, rates) = Piece::new(p, u, s, t).f_and_g(t, &y);
        let still = self
            .solver
            .newton_distance(&f0, &y)
            .is_some_and(|d| d <= usm_solver::STEADY_TOLERANCE);
        self.hold = still.then_some(Hold {
            y,
            inputs: *u,
            params: *p,
            rates,
        });
        still
    }

    /// A held step: φ_R and the energies by their rates times h, θ by
    /// ω_s h, the solver states as they are.
    fn advance_held(&mut self, p: &DriveParams, u: &Inputs, s: &mut State, h: f64) {
        let Some(hold) = self.hold else { return };
        s.x[state::PHI_R] += hold.rates[0] * h;
        for (e, r) in s.energy[..NQ].iter_mut().zip(&hold.rates[1..]) {
            *e += r * h;
        }
        s.x[state::THETA] += u.drive().omega() * h;
        s.update_levels(u);
        s.e_end = Some(ledger::stored(p, u, &s.x).total());
    }

    /// After an integrated envelope step from `y0`: holds the state if it
    /// is steady ([`Integrator::is_steady`]).
    fn detect_steady_state(
        &mut self,
        p: &DriveParams,
        u: &Inputs,
        s: &State,
        y0: &[f64; N_SOLVER],
        t1: f64,
    ) {
        let y = SOLVER_STATES.map(|k| s.x[k]);
        let mut piece = Piece::new(p, u, s, t1);
        if self.solver.is_steady(&mut piece, t1, y0, &y) {
            let rates = piece.f_and_g(t1, &y).1;
            self.hold = Some(Hold {
                y,
                inputs: *u,
                params: *p,
                rates,
            });
        }
    }

    /// [`Stepper::advance`]'s integration with error control.
    fn integrate_step(
        &mut self,
        p: &DriveParams,
        u: &Inputs,
        s: &mut State,
        (t0, h): (f64, f64),
        reached: &mut dyn FnMut(f64),
    ) -> Result<(), StepError> {
        self.hold = None;
        // (a stepper serialised before the choice carries ROS34PW2)
        self.solver.set_method(method(p.formulation));
        let omega = u.drive().omega();
        let theta0 = s.x[state::THETA];
        let budget = self.solver.stats().steps + self.solver.stats().rejected + STEP_BUDGET;
        let work_budget = self.solver.stats().work + WORK_BUDGET;
        self.solver.set_max_step(match p.formulation {
            // the carrier-resolved states: at most an eighth of a period a step
            Formulation::Instantaneous => 0.125 / u.f_s,
            Formulation::Envelope => f64::INFINITY,
        });
        let switches =
            p.formulation == Formulation::Instantaneous && p.stator.waveform == Waveform::Square;
        let t1 = t0 + h;
        let mut t = t0;
        while t < t1 {
            let end = match next_switch(u, s.x[state::THETA], t).min(t1) {
                // the next instant, unless rounding left none ahead of t
                // (never seen: it would take |t| beyond 1e4 times the period / eps)
                e if switches && e > t => e,
                _ => t1,
            };
            let done = self.solver.stats().steps + self.solver.stats().rejected;
            self.solver.set_max_steps(budget.saturating_sub(done));
            let spent = self.solver.stats().work;
            self.solver.set_max_work(work_budget.saturating_sub(spent));
            let piece = Piece {
                p,
                u,
                level: s.level,
                theta: (theta0, t0, omega),
                work: 0,
            };
            let r = self.integrate(piece, s, (t, end), reached);
            if let Err(cause) = r {
                let t_err = match cause {
                    SolverError::NonFinite { t }
                    | SolverError::StepTooSmall { t, .. }
                    | SolverError::TooManySteps { t } => t,
                };
                s.x[state::THETA] = theta0 + omega * (t_err - t0);
                s.update_levels(u);
                return Err(StepError { t: t_err, cause });
            }
            s.x[state::THETA] = theta0 + omega * (end - t0);
            // the level after a switching instant the piece ended on
            s.level = levels_at(&u.drive(), s.x[state::THETA]);
            if end < t1 {
                reached(end);
            }
            t = end;
        }
        s.x[state::THETA] = theta0 + omega * h;
        s.update_levels(u);
        s.e_end = Some(ledger::stored(p, u, &s.x).total());
        Ok(())
    }

    /// One smooth piece [t, end] of a step.
    fn integrate(
        &mut self,
        mut f: Piece,
        s: &mut State,
        (t, end): (f64, f64),
        reached: &mut dyn FnMut(f64),
    ) -> Result<(), SolverError> {
        let mut y = SOLVER_STATES.map(|k| s.x[k]);
        let mut q = [0.0; NQUAD];
        q[0] = s.x[state::PHI_R];
        q[1..].copy_from_slice(&s.energy[..NQ]);
        let r = self
            .solver
            .advance_with_quadrature_reporting(&mut f, t, &mut y, &mut q, end, reached);
        for (k, v) in SOLVER_STATES.iter().zip(y) {
            s.x[*k] = v;
        }
        s.x[state::PHI_R] = q[0];
        s.energy[..NQ].copy_from_slice(&q[1..]);
        r
    }
}

/// The time of the next switching instant of either phase after the
/// carrier phase θ at time t (USMStator's `next_switch_time`): a step
/// boundary here, a time event in Model Exchange.
pub fn next_switch(u: &Inputs, theta: f64, t: f64) -> f64 {
    let d = u.drive();
    let to = |p: usize| {
        let th = d.phase_of(theta, p);
        ((exact::half_period(th) + 1.0) * PI - th) / d.omega()
    };
    t + to(0).min(to(1))
}

/// The right-hand side over one smooth piece of a step, for the solver.
struct Piece<'a> {
    p: &'a DriveParams,
    u: &'a Inputs,
    level: [f64; 2],
    /// θ = θ0 + ω (t − t0): (θ0, t0, ω).
    theta: (f64, f64, f64),
    /// The work units its evaluations reported ([`Rhs::work`]).
    work: u64,
}

impl<'a> Piece<'a> {
    /// The right-hand side at the state `s` with θ = θ(`t`) (a whole piece
    /// from `t` on, or one point).
    fn new(p: &'a DriveParams, u: &'a Inputs, s: &State, t: f64) -> Piece<'a> {
        Piece {
            p,
            u,
            level: s.level,
            theta: (s.x[state::THETA], t, u.drive().omega()),
            work: 0,
        }
    }

    /// The drive's state vector at time t from the solver's states.
    fn state_at(&self, t: f64, y: &[f64; N_SOLVER]) -> [f64; N] {
        let (theta0, t0, omega) = self.theta;
        let mut x = [0.0; N];
        for (k, v) in SOLVER_STATES.iter().zip(y) {
            x[*k] = *v;
        }
        x[state::THETA] = theta0 + omega * (t - t0);
        x
    }
}

impl Rhs<N_SOLVER> for Piece<'_> {
    fn f(&mut self, t: f64, y: &[f64; N_SOLVER]) -> [f64; N_SOLVER] {
        self.f_and_g(t, y).0
    }

    /// The exact Jacobian's solver block; ∂f/∂t = ∂f/∂θ · ω (the
    /// fundamental source; 0 for the envelope and the square wave).
    fn jacobian(&mut self, t: f64, y: &[f64; N_SOLVER]) -> Option<Jacobian<N_SOLVER>> {
        let x = self.state_at(t, y);
        let (j, work) = jacobian::jacobian_work(self.p, self.u, &x);
        self.work += work;
        let omega = self.theta.2;
        Some(Jacobian {
            dfdx: SOLVER_STATES.map(|r| SOLVER_STATES.map(|c| j[r][c])),
            dfdt: SOLVER_STATES.map(|r| j[r][state::THETA] * omega),
        })
    }

    /// The Jacobian is kept over accepted steps (a W-method's order holds
    /// with a stale one; two rejections in a row refresh it). Formulation
    /// 1: the contact's costs about one evaluation, yet with the steps at
    /// about 1/200 of a carrier period it barely moves from one step to the
    /// next: kept 8 steps (the solver's default) instead of fresh at every
    /// step, the first ms from rest takes the same steps and 18 % fewer
    /// instructions at 1e-8 (901 → 735 million) and at 1e-6 (196 → 160),
    /// `cost_profile -- inst TOL` under callgrind. The envelope's costs
    /// about 25 right-hand sides (the period average's): kept 32 steps.
    /// Over the rated start-up at 1e-8 (`--example cost_profile`) that
    /// takes 516 → 134 Jacobians for 4 109 → 4 203 steps (62 → 34
    /// rejected), 4.8 % fewer instructions in the stepper (callgrind); 128
    /// would take 36 for 4 485 steps, and 1 146 instead of 905 at 1e-6.
    /// The W-method's other freedom: within a step, the factorised
    /// I − h_w γ W is kept while h stays within 10 % of h_w (W' = (h_w/h) W,
    /// `usm_solver::ros34pw2::step_factored`), instead of factorised at
    /// every attempt. Callgrind (the stepper's inclusive count, against
    /// a factorisation at every attempt): the 1 s envelope run at 1e-8
    /// (`--example cost_profile 1e-8`) 404.1 → 354.3 million instructions
    /// (−12.3 %), formulation 1 over 2 ms from rest (`--example inst_window
    /// TOL`) at 1e-8 1 434 → 967 (−32.6 %), at 1.5e-3 30.7 → 25.7 (−16.3 %);
    /// the same steps within 0.1 % (the envelope's rejections 38 → 50), the
    /// ledger's residuals unchanged to two digits (5 ms: 7.72e-9 → 7.76e-9
    /// of the input). 30 %: more rejections (101) for no further gain.
    fn factor_reuse(&self) -> f64 {
        0.1
    }

    fn max_jacobian_age(&self) -> u32 {
        match self.p.formulation {
            Formulation::Instantaneous => usm_solver::MAX_JAC_AGE,
            Formulation::Envelope => 4 * usm_solver::MAX_JAC_AGE,
        }
    }

    /// The contact evaluations of the period averages in its evaluations
    /// and Jacobians so far (formulation 1: none beyond the calls).
    fn work(&self) -> u64 {
        self.work
    }
}

impl Quadrature<N_SOLVER, NQUAD> for Piece<'_> {
    fn f_and_g(&mut self, t: f64, y: &[f64; N_SOLVER]) -> ([f64; N_SOLVER], [f64; NQUAD]) {
        let x = self.state_at(t, y);
        let (dx, pw, work) = rhs_powers_work(self.p, self.u, &self.level, &x);
        self.work += work;
        let mut g = [0.0; NQUAD];
        g[0] = dx[state::PHI_R];
        g[1..].copy_from_slice(&pw);
        (SOLVER_STATES.map(|k| dx[k]), g)
    }
}
