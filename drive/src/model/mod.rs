//! USMDrive as a model of the generic FMI shell (`fmi2_shell::Model`): the
//! variables ([`variables`]) onto the drive's physics (`usm_drive_physics`),
//! Model Exchange (the physics' right-hand side, its exact Jacobian for the
//! directional derivatives, the square wave's switching instants as time
//! events) and Co-Simulation (the physics' stepper, ROS34PW2 with error
//! control, its work budget answered by fmi2Discard). Safe code, no
//! physics: everything computed is the physics crate's.
#![forbid(unsafe_code)]
use fmi2_shell::stability::forward_euler_limit;
use fmi2_shell::{step_that_fits, CallResult, Derived, Experiment, Failure};
use fmi2_shell::{Described, Interface, Logger, Mode, Model as _, ModelDescription, Value};
use serde::{Deserialize, Serialize};

mod directional;
mod validate;
pub mod variables;
pub mod vars;

use crate::jacobian::eigenvalues;
use crate::ledger;
use crate::{levels_at, outputs, rhs, step, DriveParams, Outputs, State, Stepper, N};
use fmi2_shell::StateMap;
use variables::drive_params;
use vars::{state, Record, Var, DEFAULT_TOLERANCE, N_STATES};

/// The Co-Simulation solver's tolerance for `formulation`: the
/// experiment's (the DefaultExperiment's without one), in the envelope at
/// most the ledger's (`usm_drive_physics::ledger::solver_tolerance`).
pub fn solver_tolerance(exp: &Experiment, formulation: crate::Formulation) -> f64 {
    ledger::solver_tolerance(exp.tolerance.unwrap_or(DEFAULT_TOLERANCE), formulation)
}

/// What the current time, states and inputs give (derived, not state).
#[derive(Debug, Clone, Default)]
struct Cache {
    outputs: Option<(Outputs, f64)>,
    dx: Option<[f64; N]>,
}

/// The model's own fields beside the generated record.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Own {
    /// The square wave's levels (discrete states, formulation 1).
    pub level: [f64; 2],
    /// The stored energy at the last step's end (from initialisation on).
    pub e_end: Option<f64>,
    /// The Co-Simulation stepper, set up at fmi2ExitInitializationMode.
    pub stepper: Option<Stepper>,
    /// In Initialization Mode the axial states follow F_N (equilibrium_start).
    pub initializing: bool,
}

/// One USMDrive instance's model: everything that decides its future. The
/// record's states `x` are both formulations' stator states and the
/// rotor's (`vars::state`); the other formulation's stay at their start;
/// its integrals are the ledger's energies (`usm_drive_physics::ledger`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UsmDrive {
    #[serde(flatten)]
    pub vars: Record<Own>,
    #[serde(skip)]
    cache: Derived<Cache>,
}

impl UsmDrive {
    pub fn drive_params(&self) -> DriveParams {
        drive_params(&self.vars.params, &self.vars.inputs)
    }

    pub fn drive_inputs(&self) -> crate::Inputs {
        self.vars.inputs.physics()
    }

    /// The chosen formulation's FMU states in the physics' order.
    pub fn map(&self) -> &'static StateMap<N> {
        self.vars.params.formulation.state_map()
    }

    /// The physics' state vector of the chosen formulation.
    pub fn physics_x(&self) -> [f64; N] {
        self.map().gather(&self.vars.x)
    }

    /// The physics' state: the vector, the levels, the ledger.
    pub fn physics_state(&self) -> State {
        let own = &self.vars.own;
        State {
            x: self.physics_x(),
            level: own.level,
            energy: self.vars.energy,
            e_end: own.e_end,
        }
    }

    fn store(&mut self, s: &State) {
        self.map().scatter(&mut self.vars.x, &s.x);
        (self.vars.own.level, self.vars.energy) = (s.level, s.energy);
        self.vars.own.e_end = s.e_end;
        self.invalidate();
    }

    fn update_levels(&mut self) {
        self.vars.own.level = levels_at(&self.drive_inputs().drive(), self.vars.x[state::theta]);
    }

    /// The states from their start values; with equilibrium_start the
    /// rotor at axial equilibrium on the still stator (the physics'
    /// `State::at_rest`), at rest axially.
    fn initial_states(&mut self) -> Result<(), String> {
        self.vars.x = self.vars.start_x;
        if self.vars.params.equilibrium_start {
            let rest = State::at_rest(&self.drive_params(), &self.drive_inputs())?;
            self.vars.x[state::w_R] = rest.x[usm_drive_physics::state::W_R];
            self.vars.x[state::w_R_dot] = 0.0;
        }
        self.update_levels();
        self.invalidate();
        Ok(())
    }

    /// The derivatives of the physics' states (the FMU's through [`UsmDrive::map`]).
    fn physics_dx(&mut self) -> [f64; N] {
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        let (level, cache) = (&self.vars.own.level, &mut self.cache.0);
        *cache.dx.get_or_insert_with(|| rhs(&p, &u, level, &x))
    }

    /// The outputs and the stored energy.
    fn outputs(&mut self) -> (Outputs, f64) {
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        let (level, cache) = (&self.vars.own.level, &mut self.cache.0);
        *cache
            .outputs
            .get_or_insert_with(|| outputs::with_stored(&p, &u, level, &x))
    }

    /// A step the stepper refused: the state is left as it was.
    fn refused(&self, t0: f64, h: f64, e: &step::StepError) -> Failure {
        let reached = e.t - t0;
        let advice = if reached > 0.0 {
            format!(": use steps of at most {:e} s", step_that_fits(reached))
        } else {
            String::new()
        };
        Failure::Discard(format!(
            "the step of {h} s from t = {t0} s was not taken (state unchanged, fmi2LastSuccessfulTime = its start): {e}; the solver reached {reached:e} s of it{advice}"
        ))
    }
}

impl fmi2_shell::Model for UsmDrive {
    type Var = Var;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;

    const RULES: &'static [fmi2_shell::Rule] = &vars::RULES;

    fmi2_shell::record_access!(vars);

    fn from_start_values() -> Self {
        let vars = Record::from_start_values();
        let mut m = UsmDrive {
            vars,
            cache: Derived::default(),
        };
        m.update_levels();
        m
    }

    /// The caches of the current point.
    fn invalidate(&mut self) {
        self.cache.0 = Cache::default();
    }

    /// Where the description places `v` (the record), a derivative of the
    /// physics' right-hand side, a computed one of its outputs.
    fn get(&mut self, v: Var) -> Result<Value, String> {
        if let Some(value) = self.vars.held_value(v) {
            return Ok(value);
        }
        let dx = match v.derivative() {
            Some(_) => self.map().spread(&self.physics_dx()),
            None => [0.0; N_STATES],
        };
        let (o, e) = match v.computed() {
            Some(_) => self.outputs(),
            None => (Outputs::default(), 0.0),
        };
        let gain = self.vars.params.sensor_gain;
        Ok(self
            .vars
            .value(v, &dx, |c| variables::output(c, &o, e, gain)))
    }

    /// After the record set `v`: in Initialization Mode the axial
    /// equilibrium follows F_N and the parameters (a failure shows at
    /// fmi2ExitInitializationMode); the levels follow θ and Δ (USMStator's
    /// rule; in Model Exchange nothing else moves them between time events).
    fn after_set(&mut self, v: Var, _described: Described) {
        if self.vars.own.initializing {
            let _ = self.initial_states();
        }
        if matches!(v, Var::phase_shift | Var::theta) {
            self.update_levels();
        }
        self.invalidate();
    }

    fn enter_initialization(&mut self, exp: &Experiment) -> Result<(), String> {
        self.vars.time = exp.start_time;
        self.vars.own.initializing = true;
        let _ = self.initial_states();
        Ok(())
    }

    fn exit_initialization(&mut self, exp: &Experiment, log: &Logger) -> Result<(), String> {
        self.initial_states()?;
        self.vars.own.initializing = false;
        let p = self.drive_params();
        p.check_start(&self.drive_inputs(), &self.physics_x())?;
        self.vars.own.stepper = Some(Stepper::new(
            solver_tolerance(exp, p.formulation),
            p.formulation,
        )?);
        // E at initialisation: a change of f_s before the first step is a
        // retuning too (E_retune)
        self.vars.own.e_end = Some(self.outputs().1);
        log.initialised(format_args!(
            "formulation {:?}, waveform {:?}, contact law {:?}, f_s = {} Hz, V_dc = {} V, F_N = {} N, w_R = {:e} m, solver tolerance {:e}",
                p.formulation, p.stator.waveform, p.law, self.vars.inputs.f_s, self.vars.inputs.v_dc, self.vars.inputs.f_n, self.vars.x[state::w_R], solver_tolerance(exp, p.formulation)
        ));
        Ok(())
    }

    /// The physics' right-hand side; the other formulation's states 0.
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&self.map().spread::<N_STATES>(&self.physics_dx()));
        Ok(())
    }

    /// The physics' stepper from `t0` to `t0 + h`, the inputs held; beyond
    /// its work budget or on a solver failure fmi2Discard, nothing changed.
    /// The stepper's internal points reported to the shell (FMI
    /// 3.0's intermediate update): its solver's accepted steps and the
    /// square wave's switching instants (`Stepper::advance_reporting`); a
    /// held steady state has none.
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        _log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        let (p, u) = (self.drive_params(), self.drive_inputs());
        let mut s = self.physics_state();
        let stepper =
            self.vars.own.stepper.as_mut().ok_or_else(|| {
                Failure::Error("no solver before fmi2ExitInitializationMode".into())
            })?;
        let saved = stepper.clone();
        if let Err(e) = stepper.advance_reporting(&p, &u, &mut s, t0, h, reached) {
            *stepper = saved;
            self.vars.time = t0;
            return Err(self.refused(t0, h, &e));
        }
        self.store(&s);
        self.vars.time = t0 + h;
        Ok(())
    }

    /// h* over the eigenvalues of the physics' exact Jacobian at the
    /// current point: the forward Euler limit for Model Exchange importers
    /// (docs/importers.md, "Model Exchange with explicit fixed-step
    /// solvers"; the shell warns with it).
    fn explicit_step_limit(&mut self) -> Option<f64> {
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        forward_euler_limit(eigenvalues(&p, &u, &x))
    }

    /// The square wave's switching instants are time events: the level
    /// after the current instant, and the next instant.
    fn new_discrete_states(&mut self) -> Option<f64> {
        if !self.drive_params().switches() {
            return None;
        }
        self.update_levels();
        self.invalidate();
        let theta = self.vars.x[state::theta];
        Some(step::next_switch(
            &self.drive_inputs(),
            theta,
            self.vars.time,
        ))
    }

    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        vars::directional_rows(unknown, known, dv_known, dv_unknown, |d, wanted| {
            self.directional_rows(d, wanted)
        })
    }

    /// Checks a restored or deserialised state by the model's own rules
    /// (`validate.rs`; the shell has checked the states and energies from
    /// `state_view`, and dropped the caches); the stepper's steady-state
    /// hold is kept only if it still holds.
    fn validate(
        &mut self,
        exp: &Experiment,
        mode: Mode,
        interface: Interface,
    ) -> Result<(), String> {
        validate::check_fields(self, exp, mode, interface)?;
        let (p, s, t) = (self.drive_params(), self.physics_state(), self.vars.time);
        if let Some(stepper) = self.vars.own.stepper.as_mut() {
            stepper.recheck_hold(&p, &s, t);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
