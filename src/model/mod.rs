//! USMContact as a model of the generic FMI shell (`fmi2_shell::Model`):
//! its caches, the axial equilibrium of Initialization Mode, the output
//! derivatives; its answers to the Co-Simulation step in `step.rs`.
#![forbid(unsafe_code)]
use fmi2_shell::{cosim, sensitivity::along_motion};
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

/// The envelope's outputs, computed only when read.
const ENVELOPE: [Var; 4] = [Var::F_d1_sin, Var::F_d1_cos, Var::F_d2_sin, Var::F_d2_cos];

fn is_envelope(v: Var) -> bool {
    ENVELOPE.contains(&v)
}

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
    /// What the variables compute at the current time, states and inputs.
    #[serde(skip)]
    cache: Derived<Option<Evaluated>>,
    #[serde(skip)]
    average: Derived<AverageMemo>,
    /// The powers of a held step (`step.rs`: `grow_held`) at the states
    /// and held inputs they were evaluated at: constant while the hold lasts.
    #[serde(skip)]
    held_powers: Derived<cosim::ConstantRates<(Inputs, Rotor), { variables::N_ENERGY }>>,
}

/// `f` of the variables at the inputs the steady hold was set at while
/// those now equal them to rounding ([`Inputs::same_to_rounding`]), so the
/// outputs stay as constant as the held states (docs/coupling.md, "The
/// steady-state hold").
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
        let (vars, memo, held) = (&mut self.vars, &mut self.average.0, self.steady_under);
        self.cache
            .get_or_try_fill(|| at_held_inputs(vars, held, |v| v.evaluate_memo(memo)))
    }

    /// [`Self::evaluated`], with the envelope of the modal forces computed
    /// if `v` is one of its outputs and it is not there yet: with the
    /// instantaneous contact it costs a period average, only when read.
    fn evaluated_with(&mut self, v: Var) -> Result<Evaluated, String> {
        let mut e = self.evaluated()?;
        if e.envelope.is_none() && is_envelope(v) {
            let (vars, memo, held) = (&mut self.vars, &mut self.average.0, self.steady_under);
            e.envelope = Some(at_held_inputs(vars, held, |v| v.envelope_memo(memo))?);
            self.cache = Derived(Some(e));
        }
        Ok(e)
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
        self.solver = cosim::solver_for(rtol, self.vars.rotor_nominals())?;
        // θ = ω_s t since t = 0 (initial_state): the held-f_s law from (0, 0).
        (self.vars.anchor, self.vars.anchor_stale) = ((0.0, 0.0), false);
        self.initializing = false;
        // The energies count from the end of initialisation.
        self.vars.energy = [0.0; variables::N_ENERGY];
        let x = &self.vars.x;
        let (w, w_dot, omega) = (x[state::w_R], x[state::w_R_dot], x[state::omega_R]);
        log.initialised(format_args!(
            "w_R = {w:e} m, w_R_dot = {w_dot:e} m/s, omega_R = {omega} rad/s, solver rtol = {rtol:e}"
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

    /// The shell's `cosim::do_step` on this model's answers (`step.rs`),
    /// the solver's accepted steps reported (FMI 3.0's intermediate update).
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

    /// dⁿ/dtⁿ of output `v` now (n = `order`, 1 or 2) along the model's own
    /// motion (docs/coupling.md, "Input and output derivatives", with δ, ẍ
    /// and their errors; ω_R's are the shell's, through der(ω_R)): d/dt of
    /// F_Rz, M_R, p_t, F_d1, F_d2 exact for the instantaneous rigid contact,
    /// else central differences ([`along_motion`]) at t ± δ, the states
    /// moved by ±δ ẋ + ½δ² ẍ.
    fn output_derivative(&mut self, v: Var, order: i32) -> Result<f64, String> {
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

    /// [`Variables::directional`] through the generated dispatch
    /// (`vars::directional_rows`), the envelope's rows (differences) only if
    /// one is wanted; in Initialization Mode at the axial equilibrium as it
    /// stands (its own dependence on F_N not followed).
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
            v.directional(d, ENVELOPE.iter().any(|&u| wanted.contains(u)))
        })
    }

    /// The fields' checks (`validate.rs`), the caches dropped, the steady
    /// hold re-derived (`cosim::SolverStep::restored_hold_stands`); the
    /// solver's step size and Jacobian kept, so a restored run continues bit
    /// for bit (docs/reliability.md, "FMU states").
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
