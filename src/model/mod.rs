//! USMContact as a model of the generic FMI shell (`fmi2_shell::Model`;
//! docs/architecture.md, "A model: physics only").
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

/// One USMContact instance's model: everything that decides its future.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UsmContact {
    pub vars: Variables,
    /// Co-Simulation's solver.
    pub solver: Integrator<N_ROTOR>,
    /// The inputs of a steady-state hold (docs/coupling.md, "The
    /// steady-state hold"): while they stay, a doStep leaves the states.
    pub steady_under: Option<Inputs>,
    /// In Initialization Mode the states follow the parameters and inputs.
    initializing: bool,
    /// What the variables compute now.
    #[serde(skip)]
    cache: Derived<Option<Evaluated>>,
    #[serde(skip)]
    average: Derived<AverageMemo>,
    /// A held step's constant powers (`step.rs`: `grow_held`).
    #[serde(skip)]
    held_powers: Derived<cosim::ConstantRates<(Inputs, Rotor), { variables::N_ENERGY }>>,
}

/// `f` at the held inputs while those now equal them to rounding
/// ([`Inputs::same_to_rounding`]; docs/coupling.md, "The steady-state hold").
fn at_held_inputs<R>(
    vars: &mut Variables,
    held: Option<Inputs>,
    f: impl FnOnce(&Variables) -> R,
) -> R {
    let held = (held, !vars.rates.active);
    cosim::at_held_inputs(vars, |v| &mut v.inputs, held, Inputs::same_to_rounding, f)
}

impl UsmContact {
    /// In Initialization Mode the states follow the axial equilibrium, so
    /// every read sees what exit would give.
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

    /// [`Self::evaluated`], the envelope added if `v` is one of its outputs
    /// (instantaneously it costs a period average: only when read).
    fn evaluated_with(&mut self, v: Var) -> Result<Evaluated, String> {
        let mut e = self.evaluated()?;
        if e.envelope.is_none() && ENVELOPE.contains(&v) {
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

    /// The evaluation dropped; the memo stays (keyed on its arguments).
    fn invalidate(&mut self) {
        self.cache = Derived(None);
    }

    fn get(&mut self, v: Var) -> Result<Value, String> {
        // Parameters and inputs stay readable under a refused combination.
        if let Some(value) = self.vars.held_value(v) {
            return Ok(value);
        }
        let e = self.evaluated_with(v)?;
        Ok(self.vars.get(v, &e))
    }

    /// A new f_s re-anchors θ at the next step; an input derivative ends a hold.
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

    /// The shell's `cosim::do_step` on this model's answers (`step.rs`).
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        cosim::do_step(self, t0, h, log, reached).map(|_| ())
    }

    /// Modal inputs' w, ẇ extrapolated quadratically follow the carrier to O(h³).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 2;

    /// dⁿ/dtⁿ of output `v` now (n = `order`, 1 or 2) along the model's own
    /// motion (docs/coupling.md, "Input and output derivatives", with δ, ẍ
    /// and their errors; ω_R's are the shell's, through der(ω_R)): d/dt of
    /// F_Rz, M_R, p_t, F_d1, F_d2 the physics' closed form where it has one
    /// ([`Variables::contact_rates`]), else central differences
    /// ([`along_motion`]) at t ± δ, the states moved by ±δ ẋ + ½δ² ẍ.
    fn output_derivative(&mut self, v: Var, order: i32) -> Result<f64, String> {
        use crate::physics::jacobian::Out;
        let e = self.evaluated()?;
        let slot = match v {
            Var::F_Rz => Some(Out::F_RZ),
            Var::M_R => Some(Out::M_R),
            Var::p_t => Some(Out::P_T),
            Var::F_d1 => Some(Out::F_D1),
            Var::F_d2 => Some(Out::F_D2),
            _ => None,
        };
        let closed = slot.filter(|_| order == 1);
        if let Some(rate) = closed.and_then(|k| Some(self.vars.contact_rates(&e.dx)?[k])) {
            return Ok(rate);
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

    /// The forward Euler limit for Model Exchange importers (docs/importers.md,
    /// "Model Exchange with explicit fixed-step solvers"): h* = min −2 Re λ / |λ|²
    /// over the eigenvalues of (9), (10)'s Jacobian (h* ≈ d_Z/k_c).
    fn explicit_step_limit(&mut self) -> Option<f64> {
        self.refresh_initial_state().ok()?;
        let v = &self.vars;
        let law =
            crate::physics::excitation::PhaseLaw::held(v.x[state::theta], v.time, v.inputs.f_s);
        let eigenvalues = v.course(law).eigenvalues(v.time, &v.rotor_states())?;
        fmi2_shell::stability::forward_euler_limit(eigenvalues)
    }

    /// [`Variables::directional`] (the envelope's only if wanted); in
    /// Initialization Mode at the equilibrium as it stands (F_N's not followed).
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

    /// The fields' checks (`validate.rs`), the caches dropped, the hold
    /// re-derived; the solver kept (docs/reliability.md, "FMU states").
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
