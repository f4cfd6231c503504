//! USMContact as a model of the generic FMI shell (`fmi2_shell::Model`):
//! the variables ([`variables`]), what is cached between calls, the
//! initialisation at axial equilibrium and the output derivatives; its
//! answers to the shell's Co-Simulation step are in `step.rs`. Safe code;
//! the shell does the C ABI.
#![forbid(unsafe_code)]
use fmi2_shell::{
    CallResult, Derived, Experiment, Interface, Logger, Mode, Model as _, ModelDescription, Value,
};
use serde::{Deserialize, Serialize};

pub mod directional;
pub mod law;
pub mod rhs;
mod step;
mod validate;
pub mod variables;
pub mod vars;

use crate::solver::Integrator;
pub use rhs::RotorRhs;
pub use step::{STEP_BUDGET, WORK_BUDGET};
pub use variables::{
    AverageMemo, ContactLaw, ContactMode, Evaluated, Excitation, InputRates, Inputs, Parameters,
    Rotor, Variables, N_ROTOR, PHASE_SPAN,
};
use vars::{state, Var, DEFAULT_TOLERANCE};

use fmi2_shell::cosim;

/// Distance from an equilibrium (in units of the solver tolerance) below
/// which Co-Simulation holds the states at it; see `UsmContact::steady_under`.
pub use fmi2_shell::cosim::STEADY_TOLERANCE;
use fmi2_shell::sensitivity::along_motion;

fn is_envelope(v: Var) -> bool {
    matches!(
        v,
        Var::F_d1_sin | Var::F_d1_cos | Var::F_d2_sin | Var::F_d2_cos
    )
}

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
    /// The powers of a held step (`step.rs`: `grow_held`) at the states
    /// and held inputs they were evaluated at: constant while the hold lasts.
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
    let held = (held, !vars.rates.active);
    cosim::at_held_inputs(vars, |v| &mut v.inputs, held, Inputs::same_to_rounding, f)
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
    /// own motion (docs/coupling.md, "Input and output derivatives"; those
    /// of ω_R, a state, are der(ω_R)'s one order lower, the shell's
    /// `sensitivity::through_state_derivative`): exact with the
    /// instantaneous rigid contact for d/dt of F_Rz,
    /// M_R, p_t, F_d1, F_d2; else central differences ([`along_motion`]) at
    /// t ± δ, the states moved by ±δ ẋ + ½δ² ẍ (ẍ: w_R's ẅ_R, θ's 2π ḟ_s,
    /// ω_R's a first difference of der(ω_R) for the second order; ẇ_R, which
    /// no output depends on, none), δ = 1e-4/ω_s or 1e-3/ω_s (its error there).
    fn output_rate(&mut self, v: Var, order: i32) -> Result<f64, String> {
        let e = self.evaluated()?;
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
}

impl fmi2_shell::Model for UsmContact {
    type Var = Var;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;
    /// contact_mode = 2 and contact_law = 2 need excitation = 1 (build.rs).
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
    /// at the next step; an input derivative ends a steady-state hold.
    fn after_set(&mut self, v: Var, described: fmi2_shell::Described) {
        match described {
            fmi2_shell::Described::InputDerivative(_) => self.steady_under = None,
            _ => self.vars.anchor_stale |= v == Var::f_s,
        }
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

    /// The shell's `cosim::do_step` on this model's answers (`step.rs`).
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
        cosim::do_step(self, t0, h, log, reached).map(|_| ())
    }

    /// Second order pays: with the modal inputs a quadratic extrapolation
    /// of w, ẇ over the step follows the carrier to O(h³).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 2;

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

    /// Checks every field of a restored or deserialised state and their
    /// consistency (`validate.rs`: `check_fields`), then rebuilds the derived
    /// data: the caches dropped, the steady-state hold re-derived (dropped
    /// unless it still holds, `cosim::SolverStep::restored_hold_stands`).
    /// The solver's step size and Jacobian are kept, so a restored run
    /// continues bit for bit; they only steer the step control of a
    /// W-method, whose results meet the tolerance with any finite Jacobian.
    fn validate(
        &mut self,
        exp: &Experiment,
        mode: Mode,
        interface: Interface,
    ) -> Result<(), String> {
        validate::check_fields(self, exp, mode, interface)?;
        self.invalidate();
        // A hold stands only under a right-hand side constant in time.
        let constant = !self.vars.ripples() && !self.vars.rates.active;
        if !cosim::SolverStep::restored_hold_stands(self, self.vars.time, constant) {
            self.steady_under = None;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
