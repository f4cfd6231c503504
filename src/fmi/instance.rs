//! One FMU instance: the FMI 2.0 state machine, variable access, and the
//! Model Exchange and Co-Simulation operations. Safe code: [`super::abi`]
//! turns C pointers into the slices and values used here.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

use super::logger::{Category, Logger};
use super::model::{Evaluated, Inputs, Model, Value};
use super::vars::{
    Causality, Initial, Var, Variability, DEFAULT_TOLERANCE, DERIVATIVES, GUID, N_STATES, STATES,
};
use crate::solver::Integrator;

/// Which interface the importer instantiated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// The states of the FMI 2.0 state machine (ME and CS together).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

use Mode::*;

/// Modes in which the FMU state can be got, set and serialised.
pub const STATEFUL: &[Mode] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// Modes in which the variables can be read: all of those but Instantiated.
pub const READABLE: &[Mode] = STATEFUL.split_at(1).1;
/// Modes in which `fmi2Terminate` is allowed.
pub const TERMINABLE: &[Mode] = &[
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Error,
];

/// Why a call failed: the message goes to the log, the status to the importer.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// fmi2Error: the instance goes to the Error mode.
    Error(String),
    /// fmi2Discard: nothing happened, the instance stays where it was.
    Discard(String),
}

pub type CallResult<T = ()> = Result<T, Failure>;

fn err<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Failure::Error(msg.into()))
}

/// The part of an instance that an FMU state captures: everything that
/// decides its future, nothing of the importer's (logger, name).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Format version of the serialised state.
    pub version: u32,
    pub guid: String,
    pub interface: Interface,
    pub mode: Mode,
    pub model: Model,
    pub solver: Integrator,
    pub tolerance: Option<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Set when Co-Simulation found the states at a stable equilibrium under
    /// these inputs (time-invariant right-hand side only): while the inputs
    /// stay the same, a doStep leaves the states where they are.
    pub steady_under: Option<Inputs>,
}

pub const SNAPSHOT_VERSION: u32 = 1;

impl Snapshot {
    /// A freshly instantiated FMU: every variable at its start value.
    pub fn new(interface: Interface) -> Self {
        let model = Model::from_start_values();
        let solver = Integrator::new(DEFAULT_TOLERANCE, model.nominals());
        Snapshot {
            version: SNAPSHOT_VERSION,
            guid: GUID.to_string(),
            interface,
            mode: Instantiated,
            model,
            solver,
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
            steady_under: None,
        }
    }
}

/// Distance from an equilibrium (in units of the solver tolerance) below
/// which Co-Simulation holds the states at it; see `Snapshot::steady_under`.
pub const STEADY_TOLERANCE: f64 = 1e-3;

/// Solver steps allowed in one doStep whatever its length.
const MIN_SOLVER_STEPS: u64 = 1_000_000;

pub struct Instance {
    pub log: Logger,
    pub s: Snapshot,
    /// What `s.model` computes at its current time, states and inputs.
    cache: Option<Evaluated>,
}

impl Instance {
    pub fn new(interface: Interface, log: Logger) -> Self {
        Instance {
            log,
            s: Snapshot::new(interface),
            cache: None,
        }
    }

    pub fn mode(&self) -> Mode {
        self.s.mode
    }

    pub fn interface(&self) -> Interface {
        self.s.interface
    }

    /// Refuses a call in a mode the FMI 2.0 state machine does not allow it in.
    pub fn require(&self, function: &str, allowed: &[Mode]) -> CallResult {
        if allowed.contains(&self.s.mode) {
            Ok(())
        } else {
            err(format!(
                "{function} is not allowed in {:?} (allowed in {allowed:?})",
                self.s.mode
            ))
        }
    }

    /// Refuses a call that belongs to the other interface.
    pub fn require_interface(&self, function: &str, interface: Interface) -> CallResult {
        if self.s.interface == interface {
            Ok(())
        } else {
            err(format!("{function} is a {interface:?} function, but this instance was instantiated for {:?}", self.s.interface))
        }
    }

    /// Moves to the Error mode after a failed call (fmi2Error).
    pub fn fail(&mut self) {
        self.s.mode = Error;
    }

    fn invalidate(&mut self) {
        self.cache = None;
    }

    /// In Initialization Mode the states follow the parameters and inputs
    /// (axial equilibrium), so every read sees the values exit would give.
    fn refresh_initial_state(&mut self) -> CallResult {
        if self.s.mode == InitializationMode {
            let x = self.s.model.initial_state().map_err(Failure::Error)?;
            if x != self.s.model.x {
                self.s.model.x = x;
                self.invalidate();
            }
        }
        Ok(())
    }

    fn evaluated(&mut self) -> CallResult<Evaluated> {
        self.refresh_initial_state()?;
        if let Some(e) = self.cache {
            return Ok(e);
        }
        let e = self.s.model.evaluate();
        self.cache = Some(e);
        Ok(e)
    }

    fn var(vr: u32) -> CallResult<Var> {
        Var::from_vr(vr).ok_or_else(|| Failure::Error(format!("unknown value reference {vr}")))
    }

    // ---- common functions ----------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        if !start_time.is_finite() {
            return err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0 && tol < 1.0) {
                return err(format!("tolerance = {tol} must be in (0, 1)"));
            }
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return err(format!(
                    "stopTime = {stop} must be finite and not before startTime = {start_time}"
                ));
            }
        }
        self.s.tolerance = tolerance;
        self.s.start_time = start_time;
        self.s.stop_time = stop_time;
        self.s.model.time = start_time;
        self.invalidate();
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.s.mode = InitializationMode;
        self.s.model.time = self.s.start_time;
        self.invalidate();
        self.refresh_initial_state()?;
        self.log.log(
            Category::Events,
            &format!("entered Initialization Mode at t = {}", self.s.start_time),
        );
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.s.model.check_consistency().map_err(Failure::Error)?;
        self.refresh_initial_state()?;
        let rtol = self.s.tolerance.unwrap_or(DEFAULT_TOLERANCE);
        self.s.solver = Integrator::new(rtol, self.s.model.nominals());
        if self.s.solver.rtol() != rtol {
            self.log.warning(&format!("fmi2ExitInitializationMode: tolerance {rtol:e} is outside the solver's range; using {:e}", self.s.solver.rtol()));
        }
        self.s.mode = match self.s.interface {
            Interface::ModelExchange => EventMode,
            Interface::CoSimulation => StepComplete,
        };
        let x = self.s.model.x;
        self.log.log(Category::Events, &format!("initialised: w_R = {:e} m, w_R_dot = {:e} m/s, omega_R = {} rad/s, solver rtol = {rtol:e}", x[0], x[1], x[2]));
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.s.mode = Terminated;
        Ok(())
    }

    pub fn reset(&mut self) {
        self.s = Snapshot::new(self.s.interface);
        self.invalidate();
        self.log.log(Category::Events, "reset to the start values");
    }

    /// Reads the variables `vrs` into `out` through `convert`, which refuses a
    /// variable of another type.
    pub fn get<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(Var, Value) -> CallResult<T>,
    ) -> CallResult {
        let e = self.evaluated()?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = Self::var(*vr)?;
            *slot = convert(v, self.s.model.get(v, &e))?;
        }
        Ok(())
    }

    /// Whether `v` may be set in the current mode (FMI 2.0, §2.2.7 table of
    /// causality/variability/initial against the state machine).
    fn settable(&self, v: Var) -> CallResult {
        let info = v.info();
        let mode = self.s.mode;
        let ok = match (info.causality, info.variability) {
            (Causality::Input, _) => matches!(
                mode,
                Instantiated | InitializationMode | EventMode | ContinuousTimeMode | StepComplete
            ),
            (Causality::Parameter, Variability::Fixed) => {
                matches!(mode, Instantiated | InitializationMode)
            }
            (Causality::Parameter, Variability::Tunable) => matches!(
                mode,
                Instantiated | InitializationMode | EventMode | StepComplete
            ),
            _ if Model::is_state(v) && matches!(info.initial, Initial::Exact | Initial::Approx) => {
                matches!(mode, Instantiated | InitializationMode)
            }
            _ => false,
        };
        if ok {
            Ok(())
        } else if info.variability == Variability::Fixed && info.causality == Causality::Parameter {
            err(format!("{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode (now {mode:?})", info.name))
        } else if Model::is_state(v) {
            err(format!("{} is a state: set its start value before fmi2ExitInitializationMode, or use fmi2SetContinuousStates (Model Exchange)", info.name))
        } else {
            err(format!(
                "{} ({:?}, {:?}) cannot be set in {mode:?}",
                info.name, info.causality, info.variability
            ))
        }
    }

    /// Sets the variables `vrs` to `values`: all are checked before any is
    /// applied, so a refused call changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: &[Value]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = Self::var(*vr)?;
            self.settable(v)?;
            Model::check(v, *value).map_err(Failure::Error)?;
        }
        for (vr, value) in vrs.iter().zip(values) {
            let v = Self::var(*vr)?;
            self.s.model.set(v, *value).map_err(Failure::Error)?;
        }
        if !vrs.is_empty() {
            self.invalidate();
        }
        Ok(())
    }

    // ---- Model Exchange ------------------------------------------------

    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return err(format!("time = {t} is not finite"));
        }
        self.s.model.time = t;
        self.invalidate();
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        if x.len() != N_STATES {
            return err(format!(
                "nx = {} but the model has {N_STATES} states",
                x.len()
            ));
        }
        if let Some((i, xi)) = x.iter().enumerate().find(|(_, xi)| !xi.is_finite()) {
            return err(format!(
                "state {} = {xi} is not finite",
                STATES[i].info().name
            ));
        }
        self.s.model.x.copy_from_slice(x);
        self.invalidate();
        Ok(())
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        if out.len() != N_STATES {
            return err(format!(
                "nx = {} but the model has {N_STATES} states",
                out.len()
            ));
        }
        self.refresh_initial_state()?;
        out.copy_from_slice(&self.s.model.x);
        Ok(())
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        if out.len() != N_STATES {
            return err(format!(
                "nx = {} but the model has {N_STATES} states",
                out.len()
            ));
        }
        let e = self.evaluated()?;
        if let Some((i, d)) = e.dx.iter().enumerate().find(|(_, d)| !d.is_finite()) {
            return err(format!(
                "{} = {d} at t = {}: states or inputs out of the model's range",
                DERIVATIVES[i].info().name,
                self.s.model.time
            ));
        }
        out.copy_from_slice(&e.dx);
        Ok(())
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        if out.len() != N_STATES {
            return err(format!(
                "nx = {} but the model has {N_STATES} states",
                out.len()
            ));
        }
        out.copy_from_slice(&self.s.model.nominals());
        Ok(())
    }

    // ---- Co-Simulation -------------------------------------------------

    /// Integrates from `t0` (the master's communication point, which must be
    /// the FMU's time) to t0 + h, inputs held constant.
    pub fn do_step(&mut self, t0: f64, h: f64) -> CallResult {
        if !(t0.is_finite() && h.is_finite() && h >= 0.0) {
            return err(format!("currentCommunicationPoint = {t0}, communicationStepSize = {h}: need finite values and h >= 0"));
        }
        let t_fmu = self.s.model.time;
        if (t0 - t_fmu).abs() > 1e-9 * (1.0 + t_fmu.abs()) {
            return err(format!(
                "currentCommunicationPoint = {t0} s is not the FMU's time {t_fmu} s"
            ));
        }
        let t1 = t0 + h;
        // Inputs may have changed the regime since the last step: a step
        // over a rippling right-hand side is at most an eighth of the carrier
        // period, so it cannot alias over the ripple.
        // The cap on solver steps per doStep guards against a stalled solver,
        // not against long communication steps: with a resolved ripple it
        // grows with the carrier periods in the step (about 25 steps per
        // period at the default tolerance, so 2000 leaves ample room).
        let ripples = self.s.model.ripples();
        if ripples {
            let periods = h * self.s.model.f_s;
            self.s.solver.set_max_step(0.125 / self.s.model.f_s);
            self.s
                .solver
                .set_max_steps(MIN_SOLVER_STEPS.saturating_add((2000.0 * periods) as u64));
        } else {
            self.s.solver.set_max_step(f64::INFINITY);
            self.s.solver.set_max_steps(MIN_SOLVER_STEPS);
        }
        if self.s.steady_under != Some(self.s.model.inputs) {
            self.s.steady_under = None;
        }
        if h > 0.0 && self.s.steady_under.is_none() {
            let x0 = self.s.model.x;
            let mut x = x0;
            let model = &self.s.model;
            let result = self.s.solver.advance(&mut model.rhs(), t0, &mut x, t1);
            if let Err(e) = result {
                self.s.mode = StepFailed;
                self.invalidate();
                return err(format!(
                    "the solver failed between t = {t0} s and {t1} s: {e}"
                ));
            }
            self.s.model.x = x;
            // A state that a whole step left practically unchanged may sit at a
            // stable equilibrium of a time-invariant right-hand side; if it is
            // within 1e-3 of the tolerance of one, it stays there while the
            // inputs do, and later steps need no integration.
            if !ripples && self.s.solver.distance(&x0, &x) <= STEADY_TOLERANCE {
                let model = &self.s.model;
                let d = self.s.solver.equilibrium_distance(&mut model.rhs(), t1, &x);
                if d.is_some_and(|d| d <= STEADY_TOLERANCE) {
                    self.s.steady_under = Some(self.s.model.inputs);
                    self.log.log(Category::Events, &format!("steady state at t = {t1} s: omega_R = {} rad/s, held while the inputs are", x[2]));
                }
            }
        }
        self.s.model.time = t1;
        self.invalidate();
        Ok(())
    }

    // ---- FMU state -----------------------------------------------------

    pub fn snapshot(&self) -> Snapshot {
        self.s.clone()
    }

    pub fn restore(&mut self, s: &Snapshot) -> CallResult {
        if s.guid != GUID || s.version != SNAPSHOT_VERSION {
            return err(format!("FMU state of version {} for GUID {} does not fit this FMU (version {SNAPSHOT_VERSION}, GUID {GUID})", s.version, s.guid));
        }
        if s.interface != self.s.interface {
            return err(format!(
                "FMU state of a {:?} instance given to a {:?} instance",
                s.interface, self.s.interface
            ));
        }
        self.s = s.clone();
        self.invalidate();
        Ok(())
    }

    pub fn serialize(s: &Snapshot) -> CallResult<Vec<u8>> {
        serde_json::to_vec(s)
            .map_err(|e| Failure::Error(format!("cannot serialise the FMU state: {e}")))
    }

    pub fn deserialize(bytes: &[u8]) -> CallResult<Snapshot> {
        let s: Snapshot = serde_json::from_slice(bytes).map_err(|e| {
            Failure::Error(format!(
                "the bytes are not a serialised USMContact FMU state: {e}"
            ))
        })?;
        if s.guid != GUID || s.version != SNAPSHOT_VERSION {
            return err(format!("serialised FMU state of version {} for GUID {} does not fit this FMU (version {SNAPSHOT_VERSION}, GUID {GUID})", s.version, s.guid));
        }
        // Well-formed JSON can still carry values no setter would accept.
        let e = Evaluated::default();
        for v in Var::ALL {
            if matches!(v.info().causality, Causality::Parameter | Causality::Input) {
                Model::check(v, s.model.get(v, &e))
                    .map_err(|m| Failure::Error(format!("serialised FMU state: {m}")))?;
            }
        }
        if let Some(x) = s
            .model
            .x
            .iter()
            .chain(&s.model.start_x)
            .chain([&s.model.time])
            .find(|x| !x.is_finite())
        {
            return err(format!("serialised FMU state: a state or the time is {x}"));
        }
        if let Some(tol) = s
            .tolerance
            .filter(|t| !(t.is_finite() && *t > 0.0 && *t < 1.0))
        {
            return err(format!("serialised FMU state: tolerance = {tol}"));
        }
        s.model.check_consistency().map_err(Failure::Error)?;
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance() -> Instance {
        Instance::new(Interface::CoSimulation, Logger::disabled())
    }

    #[test]
    fn serialised_state_round_trips() {
        let i = instance();
        let bytes = Instance::serialize(&i.snapshot()).unwrap_or_default();
        assert_eq!(Instance::deserialize(&bytes), Ok(i.snapshot()));
    }

    #[test]
    fn deserialising_refuses_garbage_and_impossible_values() {
        let i = instance();
        let json = String::from_utf8(Instance::serialize(&i.snapshot()).unwrap_or_default())
            .unwrap_or_default();
        assert!(json.contains("\"m_r\":0.1"), "{json}");
        for bad in [
            json.replace("\"m_r\":0.1", "\"m_r\":-0.1"),
            json.replace("\"version\":1", "\"version\":2"),
            json[..json.len() / 2].to_string(),
            "\u{0}\u{ff}garbage".into(),
            String::new(),
        ] {
            assert!(
                matches!(
                    Instance::deserialize(bad.as_bytes()),
                    Err(Failure::Error(_))
                ),
                "accepted {bad:.80}"
            );
        }
    }

    #[test]
    fn a_refused_set_changes_nothing() {
        let mut i = instance();
        let before = i.snapshot();
        // F_N valid, n impossible: neither may be applied.
        let r = i.set(
            &[Var::F_N.vr(), Var::n.vr()],
            &[Value::Real(300.0), Value::Real(0.5)],
        );
        assert!(matches!(r, Err(Failure::Error(m)) if m.contains("n = 0.5")));
        assert_eq!(i.snapshot(), before);
    }

    #[test]
    fn fixed_parameters_are_frozen_after_initialisation() {
        let mut i = instance();
        assert_eq!(i.set(&[Var::mu.vr()], &[Value::Real(0.2)]), Ok(()));
        i.enter_initialization_mode().unwrap_or_default();
        i.exit_initialization_mode().unwrap_or_default();
        assert_eq!(i.mode(), Mode::StepComplete);
        assert!(
            matches!(i.set(&[Var::mu.vr()], &[Value::Real(0.3)]), Err(Failure::Error(m)) if m.contains("mu is a fixed parameter"))
        );
        assert_eq!(i.set(&[Var::M_L.vr()], &[Value::Real(0.3)]), Ok(()));
    }
}

#[cfg(test)]
mod steady_hold_tests {
    use super::*;
    use crate::physics::steady::{steady_state, Operating};

    /// Co-Simulation in period-averaged mode at φm = −60°, M_L = 0.5 N·m,
    /// 1 ms steps for `ms` ms.
    fn run(ms: u32) -> Instance {
        let mut i = Instance::new(Interface::CoSimulation, Logger::disabled());
        let set = [
            (Var::contact_mode, Value::Integer(2)),
            (Var::phi_m, Value::Real(-60f64.to_radians())),
            (Var::M_L, Value::Real(0.5)),
        ];
        for (v, x) in set {
            assert_eq!(i.set(&[v.vr()], &[x]), Ok(()));
        }
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(i.exit_initialization_mode(), Ok(()));
        for k in 0..ms {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        i
    }

    #[test]
    fn a_steady_state_is_held_where_the_core_puts_it() {
        let mut i = run(40);
        assert!(i.s.steady_under.is_some(), "no steady state found in 40 ms");
        let exc = i.s.model.sinusoidal();
        let want = steady_state(&i.s.model.contact, &exc, 400.0, Operating::Torque(0.5))
            .map(|s| s.omega_r)
            .unwrap_or(f64::NAN);
        let got = i.s.model.x[2];
        // The hold may leave the state 1e-3 tolerance off the equilibrium;
        // the steady solver is good to about 1e-8.
        assert!(
            (got - want).abs() <= 2.0 * DEFAULT_TOLERANCE * want.abs(),
            "omega_R {got} vs steady {want}"
        );
        // Held: further steps take no solver step and leave the state.
        let (x, steps) = (i.s.model.x, i.s.solver.stats().steps);
        assert_eq!(i.do_step(0.04, 1e-3), Ok(()));
        assert_eq!((i.s.model.x, i.s.solver.stats().steps), (x, steps));
        assert_eq!(i.s.model.time, 0.041);
    }

    #[test]
    fn a_changed_input_releases_the_hold() {
        let mut i = run(40);
        let omega_before = i.s.model.x[2];
        assert_eq!(i.set(&[Var::M_L.vr()], &[Value::Real(1.0)]), Ok(()));
        for k in 40..80 {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        let exc = i.s.model.sinusoidal();
        let want = steady_state(&i.s.model.contact, &exc, 400.0, Operating::Torque(1.0))
            .map(|s| s.omega_r)
            .unwrap_or(f64::NAN);
        let got = i.s.model.x[2];
        assert!(
            got < omega_before - 0.1,
            "the heavier load did not slow the rotor: {got} vs {omega_before}"
        );
        assert!(
            (got - want).abs() <= 2.0 * DEFAULT_TOLERANCE * want.abs(),
            "omega_R {got} vs steady {want}"
        );
    }

    #[test]
    fn a_rippling_right_hand_side_is_never_held() {
        let mut i = Instance::new(Interface::CoSimulation, Logger::disabled());
        assert_eq!(
            i.set(&[Var::phi_m.vr()], &[Value::Real(-60f64.to_radians())]),
            Ok(())
        );
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(i.exit_initialization_mode(), Ok(()));
        for k in 0..10 {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        assert!(i.s.steady_under.is_none());
    }
}
