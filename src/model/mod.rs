//! USMContact as a model of the generic FMI shell (`fmi2_shell::Model`):
//! the variables ([`variables`]), what is cached between calls, the
//! initialisation at axial equilibrium, and the model's own Co-Simulation
//! policy — the step cap over the carrier ripple, the per-doStep work budget
//! and what the steady-state hold holds (the step and the hold's rules are
//! `fmi2_shell::cosim::step_or_hold`'s). Safe code; the shell does the C ABI.
#![forbid(unsafe_code)]
use fmi2_shell::{
    CallResult, Category, Derived, Experiment, Failure, Interface, Logger, Mode, Model as _,
    ModelDescription, Value,
};
use serde::{Deserialize, Serialize};

pub mod directional;
pub mod law;
pub mod rhs;
mod validate;
pub mod variables;
pub mod vars;

use crate::solver::Integrator;
pub use rhs::RotorRhs;
pub use variables::{
    AverageMemo, ContactLaw, ContactMode, Evaluated, Excitation, InputRates, Inputs, Parameters,
    Rotor, Variables, N_ROTOR, PHASE_SPAN,
};
use vars::{state, Var, DEFAULT_TOLERANCE};

/// Distance from an equilibrium (in units of the solver tolerance) below
/// which Co-Simulation holds the states at it; see `UsmContact::steady_under`.
pub use fmi2_shell::cosim::STEADY_TOLERANCE;
use fmi2_shell::cosim::{self, StepPlan};
use fmi2_shell::sensitivity::along_motion;

fn is_envelope(v: Var) -> bool {
    matches!(
        v,
        Var::F_d1_sin | Var::F_d1_cos | Var::F_d2_sin | Var::F_d2_cos
    )
}

/// The work budget of one doStep, in solver step attempts, whatever its
/// length: beyond it the step ends with fmi2Discard at the last accepted
/// point. Each attempt costs 4 to 8 contact evaluations; 20 000 attempts keep
/// a doStep well under a second on a slow machine (see the README's
/// Reliability section) and still cover about 800 carrier periods with the
/// ripple resolved (about 25 attempts per period at the default tolerance),
/// 18 ms at 45 kHz.
pub const STEP_BUDGET: u64 = 20_000;

/// The work budget of one doStep in work units (`solver::Rhs::work`: one
/// per evaluation and Jacobian, plus the period averages' contact
/// evaluations and the compliant law's charge, `physics::law`), as
/// USMDrive's (`usm_drive_physics::step::WORK_BUDGET`): at most about
/// half a second in release where each evaluation is a quadrature.
pub const WORK_BUDGET: u64 = 2_500_000;

/// What the variables compute at the current time, states and inputs.
type Cache = Derived<Option<Evaluated>>;

/// One USMContact instance's model: everything that decides its future.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UsmContact {
    pub vars: Variables,
    /// The Co-Simulation solver, set up at fmi2ExitInitializationMode.
    pub solver: Integrator<N_ROTOR>,
    /// Set when Co-Simulation found the states at a stable equilibrium under
    /// these inputs (time-invariant right-hand side only): while the inputs
    /// stay the same, a doStep leaves the states where they are.
    pub steady_under: Option<Inputs>,
    /// In Initialization Mode the states follow the parameters and inputs.
    initializing: bool,
    #[serde(skip)]
    cache: Cache,
    #[serde(skip)]
    average: Derived<AverageMemo>,
    /// The powers of [`Self::hold_energies`] at the states and held inputs
    /// they were evaluated at: constant while the hold lasts.
    #[serde(skip)]
    held_powers: Derived<cosim::ConstantRates<(Inputs, Rotor), { variables::N_ENERGY }>>,
}

/// `f` of the variables, with the inputs the steady hold was set at
/// (`held`, see `UsmContact::steady_under`) while it holds (the inputs equal
/// to those to rounding, see [`Inputs::same_to_rounding`]): the held states
/// are the equilibrium of those inputs, and the outputs stay as constant as
/// the states. A stator coupled under a Jacobi schedule moves its outputs in
/// their last bits every step; outputs that followed them would move the
/// stator's modal forces in theirs, and the stator would recompute its
/// transition matrices every step.
fn at_held_inputs<R>(
    vars: &mut Variables,
    held: Option<Inputs>,
    f: impl FnOnce(&Variables) -> R,
) -> R {
    let now = vars.inputs;
    let same = |held: &Inputs| now.same_to_rounding(held);
    match cosim::held_inputs(&now, held, !vars.rates.active, same) {
        Some(held) => {
            vars.inputs = held;
            let r = f(vars);
            vars.inputs = now;
            r
        }
        None => f(vars),
    }
}

/// `rhs` as a plain function, whose Jacobian the solver takes by
/// differences (the steady hold's restored test has always done so).
fn without_jacobian(mut rhs: RotorRhs<'_>) -> impl FnMut(f64, &Rotor) -> Rotor + '_ {
    use crate::solver::Rhs;
    move |t, x| rhs.f(t, x)
}

impl UsmContact {
    /// In Initialization Mode the states follow the parameters and inputs
    /// (axial equilibrium), so every read sees the values exit would give.
    fn refresh_initial_state(&mut self) -> Result<(), String> {
        if self.initializing {
            let x = self.vars.initial_state()?;
            if x != self.vars.x {
                self.vars.x = x;
                self.invalidate();
            }
        }
        Ok(())
    }

    fn evaluated(&mut self) -> Result<Evaluated, String> {
        self.refresh_initial_state()?;
        if let Some(e) = self.cache.0 {
            return Ok(e);
        }
        let memo = &mut self.average.0;
        let e = at_held_inputs(&mut self.vars, self.steady_under, |v| v.evaluate_memo(memo))?;
        self.cache = Derived(Some(e));
        Ok(e)
    }

    /// [`Self::evaluated`], with the envelope of the modal forces computed
    /// if `v` is one of its outputs and it is not there yet: with the
    /// instantaneous contact it costs a period average, only when read.
    fn evaluated_with(&mut self, v: Var) -> Result<Evaluated, String> {
        let mut e = self.evaluated()?;
        if e.envelope.is_none() && is_envelope(v) {
            let memo = &mut self.average.0;
            e.envelope = Some(at_held_inputs(&mut self.vars, self.steady_under, |v| {
                v.envelope_memo(memo)
            })?);
            self.cache = Derived(Some(e));
        }
        Ok(e)
    }

    /// dⁿ/dtⁿ of output `v` now (n = `order`, 1 or 2) along the model's
    /// own motion. Exact: d/dt of ω_R (its state derivative) and, with the
    /// instantaneous contact, d/dt of F_Rz, M_R, p_t, F_d1, F_d2 (the
    /// contact's partial derivatives along the motion). The rest (second
    /// derivatives, the period-averaged contact, the envelope) is a central
    /// difference of the model's own evaluation along its motion
    /// ([`along_motion`]): t ± δ, the states moved by ±δ ẋ + ½δ² ẍ, the inputs along
    /// their derivatives. ẍ: w_R from ẅ_R, θ from ḟ_s, ω_R (second order
    /// only) from a first difference of der(ω_R); ẇ_R, which no output
    /// depends on, without. δ = 1e-4/ω_s for the first derivative
    /// (3.5e-10 s at 45 kHz; error about 1e-8 of the carrier's rate),
    /// 1e-3/ω_s for the second (rounding about 1e-7 of ω_s² times the output).
    fn output_rate(&mut self, v: Var, order: i32) -> Result<f64, String> {
        let e = self.evaluated()?;
        // ω_R is a state: its derivatives are those of der(ω_R), one order lower.
        let (v, order) = match (v, order) {
            (Var::omega_R, 1) => return Ok(e.dx[state::omega_R]),
            (Var::omega_R, _) => (Var::der_omega_R, 1),
            _ => (v, order),
        };
        // The closed form is the rigid law's; the compliant law's rates are
        // differences like the averaged contact's.
        if order == 1
            && self.vars.params.contact_mode == ContactMode::Instantaneous
            && self.vars.params.contact_law == ContactLaw::Rigid
        {
            use crate::physics::jacobian::Out;
            let slot = match v {
                Var::F_Rz => Some(Out::F_RZ),
                Var::M_R => Some(Out::M_R),
                Var::p_t => Some(Out::P_T),
                Var::F_d1 => Some(Out::F_D1),
                Var::F_d2 => Some(Out::F_D2),
                _ => None,
            };
            if let Some(k) = slot {
                return Ok(self.vars.contact_rates(&e.dx)[k]);
            }
        }
        let omega_s = self.vars.inputs_now().sinusoidal().omega_s().max(1.0);
        let mut acc = [0.0; vars::N_STATES];
        acc[state::w_R] = e.dx[state::w_R_dot];
        acc[state::theta] =
            std::f64::consts::TAU * self.vars.rates.rate(vars::input::f_s, self.vars.time);
        let dt = (if order == 1 { 1e-4 } else { 1e-3 }) / omega_s;
        let x = &self.vars.x;
        if order == 2 {
            let der = |d, x: &_| self.vars.shifted(Var::der_omega_R, d, x);
            acc[state::omega_R] = along_motion(1, dt, (x, &e.dx, &acc), der);
        }
        Ok(along_motion(order, dt, (x, &e.dx, &acc), |d, x| {
            self.vars.shifted(v, d, x)
        }))
    }

    /// The plan of a doStep: a step over a rippling right-hand side is at
    /// most an eighth of the (shortest) carrier period in the step, so it
    /// cannot alias over the ripple; the number of attempts is the fixed
    /// [`STEP_BUDGET`], so the work of one call is bounded whatever f_s and
    /// h are.
    fn step_plan(&self, t0: f64, h: f64, ripples: bool) -> StepPlan {
        let max_step = if ripples {
            // The fastest carrier over the step, if f_s changes within it.
            let f_s = if self.vars.rates.active {
                self.vars.phase_law().max_f_s(t0, t0 + h)
            } else {
                self.vars.inputs.f_s
            };
            0.125 / f_s
        } else {
            f64::INFINITY
        };
        let (t1, budget) = (t0 + h, STEP_BUDGET);
        StepPlan {
            t0,
            t1,
            max_step,
            budget,
            work: WORK_BUDGET,
        }
    }

    /// Whether `steady_under` of a deserialised state still holds: the same
    /// inputs, a right-hand side constant in time, and the states within
    /// [`STEADY_TOLERANCE`] of a stable equilibrium ([`cosim::hold_stands`]).
    fn steady_hold_holds(&self) -> bool {
        let v = &self.vars;
        cosim::hold_stands(
            &self.solver,
            self.steady_under.as_ref(),
            |held| v.inputs.same_to_rounding(held),
            !v.ripples() && !v.rates.active,
            || without_jacobian(v.course(v.phase_law())),
            (v.time, &v.rotor_states()),
        )
    }

    /// Over a held steady state the powers are constant (the states, the
    /// inputs and the right-hand side are): the energies grow by the
    /// powers times the step, exactly, with no integration.
    ///
    /// The powers are evaluated at the carrier phase θ = 0, not at the
    /// current θ: a hold needs a right-hand side constant in time, so θ
    /// changes them only in their last bits (the ideal wave's
    /// ŵ² (sin² θ + cos² θ)), but those bits would make the cache depend on
    /// the θ at which it was filled, which no FMU state holds. At θ = 0
    /// they are a function of the serialised state alone (the held inputs,
    /// the rotor's states and the parameters), so a deserialised state,
    /// whose cache is empty, integrates the same bits as the one in memory.
    fn hold_energies(&mut self, h: f64) -> Result<(), Failure> {
        let x = self.vars.rotor_states();
        let held = self.steady_under.unwrap_or(self.vars.inputs);
        let (vars, memo, mut energy) = (&self.vars, &mut self.average.0, self.vars.energy);
        let grown = self.held_powers.0.grow((held, x), &mut energy, h, || {
            let mut at_zero = vars.clone();
            at_zero.x[state::theta] = 0.0;
            let e = at_held_inputs(&mut at_zero, Some(held), |v| v.evaluate_memo(memo))
                .map_err(Failure::Error)?;
            Ok(e.powers(x[state::omega_R], held.m_l))
        });
        self.vars.energy = energy;
        grown
    }

    /// Re-anchors the held-f_s phase law θ = θ_a + ω_s (t − t_a) at `t0`,
    /// with θ reduced modulo 2π, when f_s changed (the old law no longer
    /// holds), when f_s follows its derivatives (the law starts from θ(t0)
    /// each step), or when θ − θ_a has grown past [`PHASE_SPAN`]. A run
    /// with f_s held keeps θ = ω_s t bit for bit up to that span.
    fn anchor_phase(&mut self, t0: f64) {
        let v = &mut self.vars;
        let th = v.x[state::theta];
        if v.anchor_stale
            || v.rates.d[vars::input::f_s] != [0.0; 2]
            || (th - v.anchor.0).abs() > PHASE_SPAN
        {
            let reduced = th.rem_euclid(std::f64::consts::TAU);
            v.x[state::theta] = reduced;
            v.anchor = (reduced, t0);
            v.anchor_stale = false;
            self.invalidate();
        }
    }
}

impl fmi2_shell::Model for UsmContact {
    type Var = Var;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;
    /// contact_mode = 2 needs excitation = 1 (build.rs).
    const RULES: &'static [fmi2_shell::Rule] = &vars::RULES;

    fn from_start_values() -> Self {
        let vars = Variables::from_start_values();
        UsmContact {
            solver: Integrator::new(DEFAULT_TOLERANCE, vars.rotor_nominals()),
            vars,
            steady_under: None,
            initializing: false,
            cache: Derived(None),
            average: Derived(None),
            held_powers: Derived(cosim::ConstantRates::default()),
        }
    }

    fmi2_shell::record_access!(vars);

    /// The evaluation at (t, x) dropped; the period average's memo stays
    /// (keyed on its exact arguments).
    fn invalidate(&mut self) {
        self.cache = Derived(None);
    }

    fn get(&mut self, v: Var) -> Result<Value, String> {
        // A parameter or input needs no evaluation (which a refused
        // combination of them would fail: they stay readable).
        if let Some(value) = self.vars.held_value(v) {
            return Ok(value);
        }
        let e = self.evaluated_with(v)?;
        Ok(self.vars.get(v, &e))
    }

    /// After the record's set (an input's derivatives dropped, a state's
    /// start resetting the states): a new f_s re-anchors the carrier phase
    /// at the next step.
    fn after_set(&mut self, v: Var, _described: fmi2_shell::Described) {
        self.vars.anchor_stale |= v == Var::f_s;
        self.invalidate();
    }

    fn enter_initialization(&mut self, exp: &Experiment) -> Result<(), String> {
        self.vars.time = exp.start_time;
        self.initializing = true;
        self.invalidate();
        self.refresh_initial_state()
    }

    fn exit_initialization(&mut self, exp: &Experiment, log: &Logger) -> Result<(), String> {
        self.vars.check_law_now()?;
        self.refresh_initial_state()?;
        let rtol = exp.tolerance.unwrap_or(DEFAULT_TOLERANCE);
        let solver = cosim::solver_for(rtol, self.vars.rotor_nominals())?;
        // θ = ω_s t since t = 0 (initial_state): the held-f_s law from (0, 0).
        self.vars.anchor = (0.0, 0.0);
        self.vars.anchor_stale = false;
        self.solver = solver;
        self.initializing = false;
        // The energies count from the end of initialisation.
        self.vars.energy = [0.0; variables::N_ENERGY];
        let x = self.vars.x;
        log.initialised(format_args!(
            "w_R = {:e} m, w_R_dot = {:e} m/s, omega_R = {} rad/s, solver rtol = {rtol:e}",
            x[state::w_R],
            x[state::w_R_dot],
            x[state::omega_R]
        ));
        Ok(())
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        self.refresh_initial_state()?;
        x.copy_from_slice(&self.vars.x);
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&self.evaluated()?.dx);
        Ok(())
    }

    /// Integrates from `t0` to `t0 + h` with the inputs held, or along
    /// their derivatives if set, unless the states are held at a steady
    /// state of these inputs. The rotor's states go to the solver; the
    /// carrier phase θ follows its closed form over the step. A solver that
    /// stops early (work budget spent, non-finite right-hand side, step too
    /// small) ends the step with fmi2Discard, the states and time at its
    /// last accepted point, which fmi2LastSuccessfulTime then reports.
    fn do_step(&mut self, t0: f64, h: f64, log: &Logger) -> CallResult {
        self.do_step_reporting(t0, h, log, &mut |_| {})
    }

    /// The same, the solver's accepted steps reported to the shell (FMI
    /// 3.0's intermediate update).
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        // Inputs set since the last step may leave what the law accepts.
        self.vars.check_law_now().map_err(Failure::Error)?;
        self.anchor_phase(t0);
        let law = self.vars.phase_law();
        // Inputs may have changed the regime since the last step.
        let ripples = self.vars.ripples();
        let plan = self.step_plan(t0, h, ripples);
        let inputs = self.vars.inputs;
        let step = cosim::HoldStep {
            plan,
            h,
            inputs,
            // Inputs that follow derivatives are not time-invariant: no hold.
            time_invariant: !self.vars.rates.active,
            constant_rhs: !ripples,
        };
        let (mut x, mut energy) = (self.vars.rotor_states(), self.vars.energy);
        let quadrature = self.vars.params.integrate_energies.then_some(&mut energy);
        let v = &self.vars;
        let outcome = cosim::step_or_hold(
            &mut self.solver,
            &mut self.steady_under,
            &step,
            |held| inputs.same_to_rounding(held),
            || v.course(law),
            (&mut x, quadrature),
            reached,
        );
        self.vars.x[..N_ROTOR].copy_from_slice(&x);
        self.vars.energy = energy;
        self.invalidate();
        match outcome {
            Err(stop) => {
                self.vars.time = stop.t();
                self.vars.x[state::theta] = law.theta(stop.t());
                let compliant = self.vars.params.contact_law == ContactLaw::Compliant;
                return Err(stop.discard(|e| compliant.then(|| format!(
                    "{e} (the compliant layer, contact_law = 2, has no answer at a trial state of the step: docs/contact-model.md section 11.8)"
                ))));
            }
            Ok(cosim::Outcome::Integrated { settled: true }) => log.log(
                Category::Events,
                &format!(
                    "steady state at t = {} s: omega_R = {} rad/s, held while the inputs are",
                    plan.t1,
                    x[state::omega_R]
                ),
            ),
            Ok(cosim::Outcome::Held) if self.vars.params.integrate_energies => {
                self.hold_energies(h)?;
            }
            Ok(_) => {}
        }
        self.vars.x[state::theta] = law.theta(plan.t1);
        self.vars.time = plan.t1;
        self.invalidate();
        Ok(())
    }

    /// Second order pays: with the modal inputs a quadratic extrapolation
    /// of w, ẇ over the step follows the carrier to O(h³).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 2;

    fn set_input_derivative(&mut self, v: Var, order: i32, value: f64) {
        if let Some(k) = Inputs::slot(v) {
            let t = self.vars.time;
            self.vars.rates.set(k, order as usize, value, t);
            self.steady_under = None;
            self.invalidate();
        }
    }

    fn input_polynomial(&self, v: Var) -> Option<fmi2_shell::Polynomial> {
        self.vars.inputs.polynomial(&self.vars.rates, v)
    }

    fn output_derivative(&mut self, v: Var, order: i32) -> Result<f64, String> {
        self.output_rate(v, order)
    }

    /// The forward Euler limit for Model Exchange importers (issue 23, item
    /// 7; the shell warns with it): h* = min −2 Re λ / |λ|² over the
    /// eigenvalues of the rotor's exact Jacobian of (9), (10) at the current
    /// time, states and inputs (`Course::eigenvalues`: h* ≈ d_Z/k_c).
    fn explicit_step_limit(&mut self) -> Option<f64> {
        self.refresh_initial_state().ok()?;
        let v = &self.vars;
        let law =
            crate::physics::excitation::PhaseLaw::held(v.x[state::theta], v.time, v.inputs.f_s);
        let eigenvalues = v.course(law).eigenvalues(v.time, &v.rotor_states())?;
        fmi2_shell::stability::forward_euler_limit(eigenvalues)
    }

    /// The closed forms of [`Variables::directional`] (differences for the
    /// period average and the envelope, asked for only if an envelope row
    /// is wanted), at the values the states and inputs have now, through the
    /// generated dispatch (`vars::directional_rows`: the direction, ω_R's own
    /// seed, the energies' 0); in Initialization Mode the states are taken
    /// as they are (the axial equilibrium's own dependence on F_N is not
    /// followed).
    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        self.refresh_initial_state()?;
        let v = &self.vars;
        vars::directional_rows(unknown, known, dv_known, dv_unknown, |d, wanted| {
            let envelope = vars::UNKNOWNS
                .iter()
                .any(|&u| is_envelope(u) && wanted.contains(u));
            v.directional(d, envelope)
        })
    }

    /// The states, their start values and the energies (the XML's
    /// integrals), integrated in Co-Simulation when `integrate_energies`.
    fn state_view(&self, interface: Interface) -> Option<fmi2_shell::StateView<'_>> {
        let integrating =
            interface == Interface::CoSimulation && self.vars.params.integrate_energies;
        let integrated_where = "in Co-Simulation with integrate_energies = true";
        Some(self.vars.state_view(integrating, integrated_where))
    }

    /// Checks every field of a restored or deserialised state and their
    /// consistency (`validate.rs`: `check_fields`), then rebuilds the derived
    /// data: the caches dropped, the steady-state hold re-derived (dropped
    /// unless it still holds). The solver's step size and Jacobian are
    /// kept, so a restored run continues bit for bit; they only steer the
    /// step control of a W-method, whose results meet the tolerance with any
    /// finite Jacobian.
    fn validate(
        &mut self,
        exp: &Experiment,
        mode: Mode,
        interface: Interface,
    ) -> Result<(), String> {
        validate::check_fields(self, exp, mode, interface)?;
        self.invalidate();
        if !self.steady_hold_holds() {
            self.steady_under = None;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
