//! USMStator as a model of the generic FMI shell (`fmi2_shell::Model`):
//! the variables ([`variables`]), the switching events of the square wave
//! in Model Exchange, and Co-Simulation by exact propagation
//! ([`crate::exact`]): with the inputs held over a communication step the
//! stator is linear and time-invariant between switching instants, so a
//! step is a product of matrix exponentials, cached while ω and the step
//! length stay the same. Safe code; the shell does the C ABI.
#![forbid(unsafe_code)]
use fmi2_shell::stability::forward_euler_limit;
use fmi2_shell::{
    exact_step, step_that_fits, CallResult, Derived, Described, Experiment, Failure, Interface,
    Logger, Mode, ModelDescription, Rule, Value,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

mod directional;
mod validate;
pub mod variables;
pub mod vars;

use crate::exact;
use crate::params::StatorParams;
use crate::propagate::Transitions;
pub use variables::{get_output, Evaluated, Formulation, Inputs, Variables};
use vars::{state, Var, N_STATES};

/// Most half periods of the square wave (per phase, each one exact
/// propagation) one Co-Simulation step may cross; beyond, fmi2Discard at its
/// start before any work (the bound's why and measurement: docs/stator.md,
/// "Limits of the FMU").
pub const MAX_SWITCHINGS: f64 = 50_000.0;

/// Derived data, recomputed bit for bit from the FMU state (a `Derived`).
#[derive(Debug, Clone, Default)]
struct Cache {
    evaluated: Option<Evaluated>,
    /// [`Variables::params`], built once per change of a parameter or k_drift.
    params: Option<StatorParams>,
    transitions: Transitions,
}

/// One USMStator instance's model: everything that decides its future.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UsmStator {
    pub vars: Variables,
    #[serde(skip)]
    cache: Derived<Cache>,
}

impl UsmStator {
    /// The variables and what the physics shows at the current (t, x),
    /// evaluated once, borrowed together (a getter reads both).
    fn with_evaluated(&mut self) -> (&Variables, &Evaluated) {
        let (vars, cache) = (&self.vars, &mut self.cache.0);
        let p = cache.params.get_or_insert_with(|| vars.params());
        let e = cache.evaluated.get_or_insert_with(|| vars.evaluate_with(p));
        (vars, e)
    }

    /// [`MAX_SWITCHINGS`] for the square wave of the instantaneous
    /// formulation (the fundamental and the envelope cost the same for any h).
    fn within_switching_budget(&self, h: f64) -> CallResult {
        if !self.vars.switches() {
            return Ok(());
        }
        let omega = self.vars.inputs.drive().omega();
        let what = "half periods of the square wave (each an exact propagation)";
        let (half_periods, fits) = (h * omega / PI, MAX_SWITCHINGS * PI / omega);
        exact_step::within_bound(h, half_periods, MAX_SWITCHINGS, what, fits)
    }

    /// Why a step from the current state ended with `name` not finite: the
    /// exponentials were refused beyond [`exact::MAX_EXPONENT_NORM`] (NaN;
    /// `max` the longest step within it at the current parameters, inputs
    /// and, envelope: the contact's gain, states), or the inputs drive the
    /// stator without bound.
    fn unbounded_step(&self, name: &str, h: f64) -> Failure {
        let v = &self.vars;
        let max = v.formulated().max_exponent_step(&v.params());
        let taken = "the step was not taken (fmi2LastSuccessfulTime = its start, state unchanged)";
        if h > max {
            let gain = match v.params.formulation {
                Formulation::Envelope => " (the envelope's contact gain, coefficient/|W| at the step's start, counts: coefficients held at a vanishing amplitude make it unbounded)",
                Formulation::Instantaneous => "",
            };
            return Failure::Discard(format!(
                "a step of {h} s would exponentiate the stator's propagation beyond the balanced norm {:e} (the squarings' rounding would pass 1e-4 of an undamped oscillation); {taken}: use steps of at most {:e} s at these parameters and inputs{gain}",
                exact::MAX_EXPONENT_NORM,
                step_that_fits(max)
            ));
        }
        Failure::Discard(format!(
            "{name} is not finite at the end of a step of {h} s: the inputs drive the stator without bound (a contact coefficient F_d*_cos > 0 feeds the modes energy); {taken}"
        ))
    }
}

impl fmi2_shell::Model for UsmStator {
    type Var = Var;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;
    const RULES: &'static [Rule] = &vars::RULES;

    fmi2_shell::record_access!(vars);

    /// Every variable at its start value, the levels those of θ.
    fn from_start_values() -> Self {
        let (vars, cache) = (Variables::from_start_values(), Derived::default());
        let mut m = UsmStator { vars, cache };
        m.vars.update_levels();
        m
    }

    /// The evaluation at (t, x) and the stator's parameters dropped; the
    /// propagators stay (cached while ω and the step length stay the same).
    fn invalidate(&mut self) {
        (self.cache.0.evaluated, self.cache.0.params) = (None, None);
    }

    fn get(&mut self, v: Var) -> Result<Value, String> {
        if let Some(value) = self.vars.held_value(v) {
            return Ok(value);
        }
        let (vars, e) = self.with_evaluated();
        let gain = vars.params.sensor_gain;
        Ok(vars.value(v, &e.dx, |c| get_output(c, &e.out, gain)))
    }

    /// The current half period follows θ and the phase shift; the stator
    /// stays unless a parameter or k_drift moved (not the fed-back forces).
    fn after_set(&mut self, v: Var, described: Described) {
        if matches!(v, Var::phase_shift | Var::theta) {
            self.vars.update_levels();
        }
        self.cache.0.evaluated = None;
        if v == Var::k_drift || matches!(described, Described::Parameter | Described::Other) {
            self.cache.0.params = None;
        }
    }

    fn exit_initialization(&mut self, _: &Experiment, log: &Logger) -> Result<(), String> {
        let v = &mut self.vars;
        v.update_levels();
        // E at initialisation: a change of f_s before the first step is a
        // retuning too (E_retune)
        v.own.e_end = Some(v.formulated().stored_energy(&v.params()));
        let (p, u, theta) = (&v.params, &v.inputs, v.x[state::theta]);
        log.initialised(format_args!(
            "formulation {:?}, waveform {:?}, f_s = {} Hz, V_dc = {} V, theta = {theta} rad",
            p.formulation, p.waveform, u.f_s, u.v_dc
        ));
        self.invalidate();
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&self.with_evaluated().1.dx);
        Ok(())
    }

    /// Exact propagation from `t0` to `t0 + h` with the inputs held.
    fn do_step(&mut self, t0: f64, h: f64, _log: &Logger) -> CallResult {
        // refused: the step's start is where it stopped (the shell lets t0
        // differ from the model's time by rounding)
        self.within_switching_budget(h)
            .inspect_err(|_| self.vars.time = t0)?;
        let v = &self.vars; // what a step moves, to undo a refused one
        let before = (v.x, v.energy, v.own.e_end);
        if h > 0.0 {
            // by exact propagation, its energies and E_retune's jump since
            // the last step into the ledger (`Formulated::step`)
            let (v, c) = (&mut self.vars, &mut self.cache.0);
            let p = c.params.get_or_insert_with(|| v.params());
            let mut f = v.formulated();
            f.step(&mut c.transitions, p, (&mut v.energy, &mut v.own.e_end), h);
            v.set_formulated(&f);
        }
        // the exponentials refuse beyond exact::MAX_EXPONENT_NORM with NaN:
        // checked on the result, so a step costs no norm beforehand
        let (x, energy) = (&self.vars.x, &self.vars.energy);
        if let Some(name) = exact_step::first_non_finite(&vars::DESCRIPTION, x, energy) {
            let v = &mut self.vars;
            (v.x, v.energy, v.own.e_end, v.time) = (before.0, before.1, before.2, t0);
            self.invalidate();
            return Err(self.unbounded_step(name, h));
        }
        self.vars.time = t0 + h;
        self.vars.update_levels();
        self.cache.0.evaluated = None; // the stator stays
        Ok(())
    }

    /// The square wave's switching instants inside the step are its
    /// internal points (FMI 3.0's intermediate update).
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        if self.within_switching_budget(h).is_err() {
            return self.do_step(t0, h, log); // refused, before any instant is listed
        }
        let (v, end) = (&self.vars, t0 + h);
        let p = self.cache.0.params.get_or_insert_with(|| v.params());
        let instants = v.formulated().switching_instants(p, v.time, end);
        self.do_step(t0, h, log)?;
        instants.into_iter().for_each(reached);
        Ok(())
    }

    /// On the generated dispatch (`directional_rows`): the state
    /// derivatives' rows exact, the computed outputs' by central differences
    /// (`directional::rows`).
    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        let v = &self.vars;
        vars::directional_rows(unknown, known, dv_known, dv_unknown, |d, wanted| {
            Ok(directional::rows(v, d, wanted))
        })
    }

    /// The forward Euler limit for Model Exchange importers (docs/importers.md,
    /// "Model Exchange with explicit fixed-step solvers"; the shell warns with
    /// it): h* = min −2 Re λ / |λ|² over the eigenvalues λ of the formulation's
    /// exact Jacobian at the current point (`Formulated::eigenvalues`; the
    /// other formulation's states, at rest, have eigenvalue 0).
    fn explicit_step_limit(&mut self) -> Option<f64> {
        let v = &self.vars;
        forward_euler_limit(v.formulated().eigenvalues(&v.params()))
    }

    /// The square wave's switching instants are time events: the level
    /// after the current instant, and the next instant.
    fn new_discrete_states(&mut self) -> Option<f64> {
        let v = &self.vars;
        let next = v.formulated().next_switching(&v.params(), v.time)?;
        self.vars.update_levels();
        self.invalidate();
        Some(next)
    }

    /// The model's own fields of a restored or deserialised state
    /// (`validate.rs`); the shell has dropped the evaluation (`invalidate`).
    fn validate(&mut self, _: &Experiment, mode: Mode, interface: Interface) -> Result<(), String> {
        validate::check_levels(&self.vars, mode, interface)?;
        validate::check_e_end(&self.vars, mode)
    }
}

const _: () = assert!(N_STATES == 17);
#[cfg(test)]
mod tests;
