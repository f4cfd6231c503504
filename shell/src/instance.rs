//! One FMU instance of any [`Model`]: the mode, the experiment, variable
//! access with its checks, the Model Exchange and Co-Simulation operations
//! the shell can do itself, and the FMU state. Safe code: [`crate::abi`]
//! turns the C pointers into the slices and values used here.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

use crate::logger::{Category, Logger};
use crate::machine::{self, Function, Interface, Mode};
use crate::{CallResult, Failure, Model, Value, Variable};

fn err<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Failure::Error(msg.into()))
}

/// What fmi2SetupExperiment said.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    pub tolerance: Option<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

impl Experiment {
    /// The checks of fmi2SetupExperiment, also applied to deserialised states.
    fn check(&self) -> Result<(), String> {
        let Experiment {
            tolerance,
            start_time,
            stop_time,
        } = *self;
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0 && *t < 1.0)) {
            return Err(format!("tolerance = {tol} must be in (0, 1)"));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return Err(format!(
                "stopTime = {stop} must be finite and not before startTime = {start_time}"
            ));
        }
        Ok(())
    }
}

/// Everything that decides an instance's future, nothing of the importer's
/// (logger, name): what an FMU state captures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(bound(deserialize = "M: Model"))]
pub struct Snapshot<M> {
    /// Format version of the serialised state.
    pub version: u32,
    pub guid: String,
    pub interface: Interface,
    pub mode: Mode,
    pub experiment: Experiment,
    pub model: M,
}

/// Format version of serialised FMU states.
pub const SNAPSHOT_VERSION: u32 = 2;

impl<M: Model> Snapshot<M> {
    /// A freshly instantiated FMU: every variable at its start value.
    pub fn new(interface: Interface) -> Self {
        Snapshot {
            version: SNAPSHOT_VERSION,
            guid: M::description().guid.to_string(),
            interface,
            mode: Mode::Instantiated,
            experiment: Experiment {
                tolerance: None,
                start_time: 0.0,
                stop_time: None,
            },
            model: M::from_start_values(),
        }
    }
}

pub struct Instance<M: Model> {
    pub log: Logger,
    s: Snapshot<M>,
}

impl<M: Model> Instance<M> {
    pub fn new(interface: Interface, log: Logger) -> Self {
        Instance {
            log,
            s: Snapshot::new(interface),
        }
    }

    pub fn mode(&self) -> Mode {
        self.s.mode
    }

    pub fn interface(&self) -> Interface {
        self.s.interface
    }

    pub fn model(&self) -> &M {
        &self.s.model
    }

    /// For the ABI functions that only forward to the model (the input and
    /// output derivatives of Co-Simulation).
    pub fn model_mut(&mut self) -> &mut M {
        &mut self.s.model
    }

    /// Refuses a call that the state-machine table does not allow now.
    #[inline]
    pub fn allow(&self, f: Function) -> CallResult {
        if machine::allowed(f, self.s.mode, self.s.interface) {
            return Ok(());
        }
        match machine::refusal(f, self.s.mode, self.s.interface) {
            Some(msg) => err(msg),
            None => Ok(()),
        }
    }

    /// Moves to the Error mode after a failed call (fmi2Error).
    pub fn fail(&mut self) {
        self.s.mode = Mode::Error;
    }

    fn var(vr: u32) -> CallResult<M::Var> {
        M::Var::from_vr(vr).ok_or_else(|| Failure::Error(format!("unknown value reference {vr}")))
    }

    fn n_states() -> usize {
        M::description().n_states
    }

    fn check_states_len(n: usize) -> CallResult {
        if n == Self::n_states() {
            Ok(())
        } else {
            err(format!(
                "nx = {n} but the model has {} states",
                Self::n_states()
            ))
        }
    }

    // ---- common functions ----------------------------------------------

    pub fn setup_experiment(&mut self, exp: Experiment) -> CallResult {
        exp.check()?;
        self.s.experiment = exp;
        self.s.model.set_time(exp.start_time);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.s.mode = Mode::InitializationMode;
        self.s.model.enter_initialization(&self.s.experiment)?;
        let t = self.s.experiment.start_time;
        self.log.log(
            Category::Events,
            &format!("entered Initialization Mode at t = {t}"),
        );
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.s
            .model
            .exit_initialization(&self.s.experiment, &self.log)?;
        self.s.mode = match self.s.interface {
            Interface::ModelExchange => Mode::EventMode,
            Interface::CoSimulation => Mode::StepComplete,
        };
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.s.mode = Mode::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) {
        self.s = Snapshot::new(self.s.interface);
        self.log.log(Category::Events, "reset to the start values");
    }

    /// Reads the variables `vrs` into `out` through `convert`, which refuses
    /// a variable of another type. A Real that is not finite is an error
    /// naming the variable: no NaN or infinity leaves with fmi2OK.
    pub fn get<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(&'static crate::VarInfo, Value) -> CallResult<T>,
    ) -> CallResult {
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = Self::var(*vr)?;
            let value = self.s.model.get(v)?;
            if let Value::Real(x) = value {
                if !x.is_finite() {
                    return err(format!(
                        "{} = {x} at t = {}: the states or inputs are out of the model's range",
                        v.info().name,
                        self.s.model.time()
                    ));
                }
            }
            *slot = convert(v.info(), value)?;
        }
        Ok(())
    }

    /// Whether `v` may be set now, with the reason if not.
    fn settable(&self, v: M::Var) -> CallResult {
        use crate::{Causality, Variability};
        let (info, mode) = (v.info(), self.s.mode);
        if machine::settable_in(info, mode) {
            return Ok(());
        }
        let name = info.name;
        if (info.causality, info.variability) == (Causality::Parameter, Variability::Fixed) {
            err(format!("{name} is a fixed parameter: it can be set only before fmi2ExitInitializationMode (now {mode:?})"))
        } else if info.is_state {
            err(format!("{name} is a state: set its start value before fmi2ExitInitializationMode, or use fmi2SetContinuousStates (Model Exchange)"))
        } else {
            err(format!(
                "{name} ({:?}, {:?}) cannot be set in {mode:?}",
                info.causality, info.variability
            ))
        }
    }

    /// Sets the variables `vrs` to `values`: all are checked before any is
    /// applied, so a refused call changes nothing.
    pub fn set(&mut self, vrs: &[u32], values: &[Value]) -> CallResult {
        for (vr, value) in vrs.iter().zip(values) {
            let v = Self::var(*vr)?;
            self.settable(v)?;
            v.info().check(*value)?;
            M::check(v, *value)?;
        }
        for (vr, value) in vrs.iter().zip(values) {
            self.s.model.set(Self::var(*vr)?, *value);
        }
        Ok(())
    }

    // ---- Model Exchange ------------------------------------------------

    pub fn enter_event_mode(&mut self) -> CallResult {
        self.s.mode = Mode::EventMode;
        Ok(())
    }

    /// fmi2NewDiscreteStates: the model's discrete update, and its next
    /// time event.
    pub fn new_discrete_states(&mut self) -> Option<f64> {
        self.s.model.new_discrete_states()
    }

    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.s.mode = Mode::ContinuousTimeMode;
        Ok(())
    }

    pub fn set_time(&mut self, t: f64) -> CallResult {
        if !t.is_finite() {
            return err(format!("time = {t} is not finite"));
        }
        self.s.model.set_time(t);
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_states_len(x.len())?;
        if let Some((i, xi)) = x.iter().enumerate().find(|(_, xi)| !xi.is_finite()) {
            let name = M::description().variables[M::description().states[i] as usize].name;
            return err(format!("state {name} = {xi} is not finite"));
        }
        self.s.model.set_continuous_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        Ok(self.s.model.continuous_states(out)?)
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        self.s.model.derivatives(out)?;
        if let Some((i, d)) = out.iter().enumerate().find(|(_, d)| !d.is_finite()) {
            let md = M::description();
            return err(format!(
                "{} = {d} at t = {}: states or inputs out of the model's range",
                md.variables[md.derivatives[i] as usize].name,
                self.s.model.time()
            ));
        }
        Ok(())
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        self.s.model.nominals(out);
        Ok(())
    }

    pub fn check_event_indicators(&self, ni: usize) -> CallResult {
        let n = M::description().n_event_indicators;
        if ni == n {
            Ok(())
        } else {
            err(format!("ni = {ni}, but the model has {n} event indicators"))
        }
    }

    // ---- Co-Simulation -------------------------------------------------

    /// Checks the communication point against the model's time, then lets
    /// the model integrate with its own policy.
    pub fn do_step(&mut self, t0: f64, h: f64) -> CallResult {
        if !(t0.is_finite() && h.is_finite() && h >= 0.0) {
            return err(format!("currentCommunicationPoint = {t0}, communicationStepSize = {h}: need finite values and h >= 0"));
        }
        let t_fmu = self.s.model.time();
        if (t0 - t_fmu).abs() > 1e-9 * (1.0 + t_fmu.abs()) {
            return err(format!(
                "currentCommunicationPoint = {t0} s is not the FMU's time {t_fmu} s"
            ));
        }
        self.s.model.do_step(t0, h, &self.log)
    }

    /// fmi2LastSuccessfulTime: the model's time, where the last step ended.
    pub fn last_successful_time(&self) -> f64 {
        self.s.model.time()
    }

    // ---- FMU state -----------------------------------------------------

    pub fn snapshot(&self) -> Snapshot<M> {
        self.s.clone()
    }

    pub fn restore(&mut self, s: &Snapshot<M>) -> CallResult {
        Self::check_identity(s)?;
        if s.interface != self.s.interface {
            return err(format!(
                "FMU state of a {:?} instance given to a {:?} instance",
                s.interface, self.s.interface
            ));
        }
        self.s = s.clone();
        Ok(())
    }

    fn check_identity(s: &Snapshot<M>) -> CallResult {
        let guid = M::description().guid;
        if s.guid != guid || s.version != SNAPSHOT_VERSION {
            return err(format!("FMU state of version {} for GUID {} does not fit this FMU (version {SNAPSHOT_VERSION}, GUID {guid})", s.version, s.guid));
        }
        Ok(())
    }

    pub fn serialize(s: &Snapshot<M>) -> CallResult<Vec<u8>> {
        serde_json::to_vec(s)
            .map_err(|e| Failure::Error(format!("cannot serialise the FMU state: {e}")))
    }

    /// Bytes → a state that no setter sequence could not have produced is
    /// refused: identity, mode of the interface, experiment, every parameter
    /// and input through the setters' checks, then the model's invariants.
    pub fn deserialize(bytes: &[u8]) -> CallResult<Snapshot<M>> {
        let mut s: Snapshot<M> = serde_json::from_slice(bytes).map_err(|e| {
            Failure::Error(format!(
                "the bytes are not a serialised {} FMU state: {e}",
                M::description().model_name
            ))
        })?;
        Self::check_identity(&s)?;
        let bad = |m: String| Failure::Error(format!("serialised FMU state: {m}"));
        if !s.mode.belongs_to(s.interface) {
            return Err(bad(format!(
                "mode {:?} is not a mode of {:?}",
                s.mode, s.interface
            )));
        }
        s.experiment.check().map_err(bad)?;
        Self::check_settable_values(&mut s.model).map_err(bad)?;
        s.model.validate().map_err(bad)?;
        Ok(s)
    }

    /// Every parameter, input and state start value as the setters check it.
    fn check_settable_values(model: &mut M) -> Result<(), String> {
        use crate::Causality;
        for vr in 0..M::description().variables.len() as u32 {
            let Some(v) = M::Var::from_vr(vr) else {
                continue;
            };
            if matches!(v.info().causality, Causality::Parameter | Causality::Input) {
                let value = model.get(v)?;
                v.info().check(value)?;
                M::check(v, value)?;
            }
        }
        Ok(())
    }
}
