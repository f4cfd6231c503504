//! One FMU instance of any [`Model`]: the mode, the experiment, variable
//! access with its checks, the Model Exchange and Co-Simulation operations
//! the shell can do itself, and the FMU state. Safe code: [`crate::abi`]
//! turns the C pointers into the slices and values used here.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

use crate::guard::Entry;
use crate::logger::{Category, Logger};
use crate::machine::{self, Interface, Mode};
use crate::variables::unknown_reference;
use crate::{CallResult, Failure, Model, Num, Value, Variable};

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

/// The largest |time| accepted: at 1e12 s (about 31 700 years) one unit in
/// the last place of a double is 1.2e-4 s, so no dynamics is resolved
/// beyond it, and DBL_MAX would overflow the first step (t + h = inf).
pub const MAX_TIME: f64 = 1e12;

/// How far past the stop time, relative to it, a Co-Simulation step may
/// end: FMPy's simulate_fmu takes a communication point within a relative
/// 1e-9 of the stop time (math.isclose) as the stop time and steps to it
/// unclamped (start + n · interval, which can end 1e-9 past the stop time
/// for an interval that does not divide the span, and ends at
/// 0.30000000000000004 for 0.3 in steps of 0.1); the same 1e-9 the shell
/// allows between currentCommunicationPoint and its own time. Anything
/// further is a step past the stop time.
pub const STOP_TIME_MARGIN: f64 = 1e-9;

impl Experiment {
    /// FMI 2.0.4 §2.1.6: with a stop time defined, "if the environment
    /// tries to compute past stopTime the FMU has to return fmi2Error". A
    /// Co-Simulation step may end past it by rounding only: a relative
    /// [`STOP_TIME_MARGIN`] of the stop time (or of the experiment's span,
    /// for a stop time at 0). Model Exchange time is the importer's
    /// (fmi2SetTime): integrators evaluate past the stop time and
    /// interpolate back, so it is not checked there.
    pub fn check_step_end(&self, t0: f64, h: f64) -> CallResult {
        let Some(stop) = self.stop_time else {
            return Ok(());
        };
        let margin = STOP_TIME_MARGIN * stop.abs().max(stop - self.start_time);
        if t0 + h <= stop + margin {
            return Ok(());
        }
        err(format!(
            "the step would end at t = {} s (currentCommunicationPoint {} + communicationStepSize {}), past stopTime = {} s of fmi2SetupExperiment by more than the rounding margin of {} s: FMI 2.0.4 section 2.1.6 requires fmi2Error; a last step of at most {} s ends at the stop time",
            Num(t0 + h),
            Num(t0),
            Num(h),
            Num(stop),
            Num(margin),
            Num(stop - t0)
        ))
    }

    /// The checks of fmi2SetupExperiment, also applied to deserialised states.
    fn check(&self) -> Result<(), String> {
        let Experiment {
            tolerance,
            start_time,
            stop_time,
        } = *self;
        if !(start_time.is_finite() && start_time.abs() <= MAX_TIME) {
            return Err(format!(
                "startTime = {} s is not a finite time within +-{MAX_TIME:e} s (beyond it a double cannot resolve a millisecond)",
                Num(start_time)
            ));
        }
        if let Some(tol) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0 && *t < 1.0)) {
            return Err(format!("tolerance = {} must be in (0, 1)", Num(tol)));
        }
        if let Some(stop) =
            stop_time.filter(|s| !(s.is_finite() && *s >= start_time && *s <= MAX_TIME))
        {
            return Err(format!(
                "stopTime = {} s must be finite, not before startTime = {} s and at most {MAX_TIME:e} s",
                Num(stop),
                Num(start_time)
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

/// Format version of serialised FMU states (3: framed with a CRC-32).
pub const SNAPSHOT_VERSION: u32 = 3;

/// The frame of a serialised FMU state: this header, the CRC-32 of the
/// JSON payload as 8 hex digits, a newline, then the payload.
const FRAME: &[u8] = b"fmi2_shell FMU state crc32=";
const FRAME_LEN: usize = FRAME.len() + 9;

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), bit by bit: a
/// state is a few kB, so no table is worth its space. It detects every
/// single-bit and every burst error of up to 32 bits.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = (crc >> 1) ^ (0xEDB8_8320 & (crc & 1).wrapping_neg());
        }
    }
    !crc
}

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
    /// The importer's Model Exchange steps, watched for forward Euler above
    /// the model's explicit limit (the importer's, not the model's: not in
    /// the FMU state).
    monitor: crate::stability::Monitor,
}

impl<M: Model> Instance<M> {
    pub fn new(interface: Interface, log: Logger) -> Self {
        Instance {
            log,
            s: Snapshot::new(interface),
            monitor: Default::default(),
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
    pub fn allow<F: Entry>(&self, f: F) -> CallResult {
        if f.allowed_now(self.s.mode, self.s.interface) {
            return Ok(());
        }
        match f.refusal(self.s.mode, self.s.interface) {
            Some(msg) => err(msg),
            None => Ok(()),
        }
    }

    /// Enters or leaves FMI 3.0's Intermediate Update Mode (the shell's
    /// fmi3DoStep only).
    pub(crate) fn set_intermediate_update(&mut self, inside: bool) {
        self.s.mode = if inside {
            Mode::IntermediateUpdate
        } else {
            Mode::StepComplete
        };
    }

    /// Moves to the Error mode after a failed call (fmi2Error).
    pub fn fail(&mut self) {
        self.s.mode = Mode::Error;
    }

    fn var(vr: u32) -> CallResult<M::Var> {
        M::Var::from_vr(vr)
            .ok_or_else(|| Failure::Error(unknown_reference(vr, M::description().variables.len())))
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
            &format!("entered Initialization Mode at t = {}", Num(t)),
        );
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        crate::rules::check_parameters(&mut self.s.model)?;
        self.s
            .model
            .exit_initialization(&self.s.experiment, &self.log)?;
        self.check_finite().map_err(|m| {
            Failure::Error(format!(
                "{m}: the parameters or inputs are outside what the model can compute"
            ))
        })?;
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
        self.monitor.reset();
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
                        "{} = {} at t = {}: a result must be finite; the states or inputs are out of the model's range",
                        v.info().name,
                        Num(x),
                        Num(self.s.model.time())
                    ));
                }
            }
            *slot = convert(v.info(), value)?;
        }
        Ok(())
    }

    /// The first Real variable that is not finite now, as a message naming it.
    fn check_finite(&mut self) -> Result<(), String> {
        let md = M::description();
        for (vr, info) in md.variables.iter().enumerate() {
            let Some(v) = M::Var::from_vr(vr as u32) else {
                continue;
            };
            if let Value::Real(x) = self.s.model.get(v)? {
                if !x.is_finite() {
                    return Err(format!(
                        "{} = {} at t = {} (every value must be finite)",
                        info.name,
                        Num(x),
                        Num(self.s.model.time())
                    ));
                }
            }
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
            err(format!("{name} is a state (initial = {:?}): set its start value in Instantiated (initial = exact: or in Initialization Mode), or use fmi2SetContinuousStates in Continuous-Time Mode (Model Exchange); now {mode:?}", info.initial))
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
            check_value::<M>(v, *value)?;
        }
        for (vr, value) in vrs.iter().zip(values) {
            self.s.model.set(Self::var(*vr)?, *value);
        }
        Ok(())
    }

    /// [`Instance::set`] from an iterator of values: small batches stay
    /// on the stack (setting inputs every step must not allocate).
    pub fn set_values(&mut self, vrs: &[u32], values: impl Iterator<Item = Value>) -> CallResult {
        const STACK: usize = 16;
        if vrs.len() <= STACK {
            let mut buf = [Value::Real(0.0); STACK];
            let mut n = 0;
            for (slot, v) in buf.iter_mut().zip(values) {
                *slot = v;
                n += 1;
            }
            self.set(vrs, &buf[..n])
        } else {
            let vals: Vec<Value> = values.collect();
            self.set(vrs, &vals)
        }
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
            return err(format!("time = {} is not finite", Num(t)));
        }
        self.s.model.set_time(t);
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> CallResult {
        Self::check_states_len(x.len())?;
        if let Some((i, xi)) = x.iter().enumerate().find(|(_, xi)| !xi.is_finite()) {
            let name = M::description().variables[M::description().states[i] as usize].name;
            return err(format!(
                "x[{i}] (state {name}) = {} is not finite",
                Num(*xi)
            ));
        }
        self.s.model.set_continuous_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        self.s.model.continuous_states(out)?;
        if let Some((i, xi)) = out.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            let md = M::description();
            return err(format!(
                "x[{i}] (state {}) = {}: a result must be finite; the parameters or inputs are outside what the model can compute",
                md.variables[md.states[i] as usize].name,
                Num(*xi)
            ));
        }
        Ok(())
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        self.s.model.derivatives(out)?;
        if let Some((i, d)) = out.iter().enumerate().find(|(_, d)| !d.is_finite()) {
            let md = M::description();
            return err(format!(
                "derivatives[{i}] ({}) = {} at t = {}: a result must be finite; the states or inputs are out of the model's range",
                md.variables[md.derivatives[i] as usize].name,
                Num(*d),
                Num(self.s.model.time())
            ));
        }
        if self.s.mode == Mode::ContinuousTimeMode {
            self.monitor.observe(&mut self.s.model, out, &self.log);
        }
        Ok(())
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        Self::check_states_len(out.len())?;
        self.s.model.nominals(out);
        if let Some((i, n)) = out.iter().enumerate().find(|(_, n)| !n.is_finite()) {
            let md = M::description();
            return err(format!(
                "the nominal of state {} = {}: a nominal must be finite",
                md.variables[md.states[i] as usize].name,
                Num(*n)
            ));
        }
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

    /// Checks the communication point against the model's time, the
    /// step's end against the stop time and the inputs along their
    /// derivatives against their bounds ([`crate::inputs::check_step`]:
    /// fmi2Discard before any work), then lets the model integrate with
    /// its own policy.
    ///
    /// A step the model cannot finish (its work budget spent, a state that
    /// would not be finite) ends in fmi2Discard with the model's time at the
    /// last point its states hold, within [t0, t0 + h] (t0 if it refused
    /// before any work): fmi2LastSuccessfulTime reports it, the instance is
    /// in StepFailed, and the importer retries from an FMU state it saved. A
    /// model that left its time outside the step is a fault of the model,
    /// turned into fmi2Error.
    pub fn do_step(&mut self, t0: f64, h: f64) -> CallResult {
        self.do_step_with(t0, h, None)
    }

    /// [`do_step`](Self::do_step), the model telling `reached` its internal
    /// points ([`Model::do_step_reporting`]) if given.
    pub fn do_step_with(
        &mut self,
        t0: f64,
        h: f64,
        reached: Option<&mut dyn FnMut(f64)>,
    ) -> CallResult {
        if !(t0.is_finite() && h.is_finite() && h >= 0.0) {
            return err(format!(
                "currentCommunicationPoint = {}, communicationStepSize = {}: both must be finite, and the step size >= 0",
                Num(t0),
                Num(h)
            ));
        }
        let t_fmu = self.s.model.time();
        if (t0 - t_fmu).abs() > 1e-9 * (1.0 + t_fmu.abs()) {
            return err(format!(
                "currentCommunicationPoint = {} s is not the FMU's time {} s (where the last step ended, to a relative 1e-9)",
                Num(t0),
                Num(t_fmu)
            ));
        }
        if !(t0 + h).is_finite() || (t0 + h).abs() > MAX_TIME {
            return err(format!(
                "the step would end at t = {} s, beyond +-{MAX_TIME:e} s (beyond it a double cannot resolve a millisecond)",
                Num(t0 + h)
            ));
        }
        self.s.experiment.check_step_end(t0, h)?;
        let result = crate::inputs::check_step(&self.s.model, t0, h);
        // The model keeps its states finite (its solver refuses a
        // non-finite right-hand side); outputs are checked where they are
        // computed, when read (`get`): evaluating them here would cost a
        // full evaluation per step that an importer not reading them never
        // asked for.
        let result = result.and_then(|()| match reached {
            Some(r) => self.s.model.do_step_reporting(t0, h, &self.log, r),
            None => self.s.model.do_step(t0, h, &self.log),
        });
        if matches!(result, Err(Failure::Discard(_))) {
            let t = self.s.model.time();
            if !(t >= t0.min(t_fmu) && t <= t0 + h) {
                return err(format!(
                    "the model discarded the step [{}, {}] s but left its time at {} s, outside it",
                    Num(t0),
                    Num(t0 + h),
                    Num(t)
                ));
            }
            self.s.mode = Mode::StepFailed;
        }
        result
    }

    /// fmi2LastSuccessfulTime: the model's time, where the last step ended.
    pub fn last_successful_time(&self) -> f64 {
        self.s.model.time()
    }

    // ---- FMU state -----------------------------------------------------

    pub fn snapshot(&self) -> Snapshot<M> {
        self.s.clone()
    }

    /// fmi2SetFMUstate: the state passes the same validation as a
    /// deserialised one ([`Self::validate`]) before it is taken, so a
    /// refused state changes nothing.
    pub fn restore(&mut self, s: &Snapshot<M>) -> CallResult {
        let mut s = s.clone();
        Self::validate(&mut s, self.s.interface)?;
        self.s = s;
        Ok(())
    }

    /// The one validation of an FMU state, shared by fmi2SetFMUstate and
    /// fmi2DeSerializeFMUstate: a state that no call sequence of this FMU
    /// could have produced is refused, with a message naming the first
    /// field that fails, its value and the rule. The shell's generic part:
    /// identity (format version, GUID), the interface of the instance `into`
    /// which it goes, the mode a mode of that interface, the experiment as
    /// fmi2SetupExperiment checks it, the time within the experiment, every
    /// parameter and input through the setters' checks, the states and
    /// integrals from the description ([`crate::state_check`]); then the model's
    /// own fields and their consistency ([`Model::validate`], which also
    /// rebuilds what is derived).
    pub fn validate(s: &mut Snapshot<M>, into: Interface) -> CallResult {
        let bad = |m: String| Failure::Error(format!("FMU state refused: {m}"));
        Self::check_identity(s)?;
        if s.interface != into {
            return Err(bad(format!(
                "interface = {:?}, but this instance is {into:?} (a state of one interface cannot go into the other)",
                s.interface
            )));
        }
        if !s.mode.belongs_to(s.interface) || s.mode == Mode::IntermediateUpdate {
            return Err(bad(format!(
                "mode = {:?} is not a mode of {:?}",
                s.mode, s.interface
            )));
        }
        s.experiment
            .check()
            .map_err(|m| bad(format!("experiment: {m}")))?;
        Self::check_time(s).map_err(bad)?;
        Self::check_settable_values(&mut s.model).map_err(bad)?;
        if let Some(view) = s.model.state_view(s.interface) {
            crate::state_check::check(M::description(), &view, s.mode, s.interface)
                .and_then(|()| crate::rules::check_integrals(M::DESCRIPTION, M::RULES, &view))
                .map_err(|m| bad(format!("{m} (mode {:?})", s.mode)))?;
        }
        if !crate::state_check::before_initialisation(s.mode) {
            crate::rules::check_parameters(&mut s.model)
                .map_err(|m| bad(format!("{m} (mode {:?})", s.mode)))?;
        }
        if let Some(record) = s.model.record() {
            record
                .check_input_rates(s.interface)
                .map_err(|m| bad(format!("{m} (mode {:?})", s.mode)))?;
        }
        crate::rules::check_unstepped(&mut s.model, s.mode, s.interface)
            .map_err(|m| bad(format!("{m} (mode {:?})", s.mode)))?;
        s.model.invalidate();
        s.model
            .validate(&s.experiment, s.mode, s.interface)
            .map_err(|m| bad(format!("{m} (mode {:?})", s.mode)))
    }

    fn check_identity(s: &Snapshot<M>) -> CallResult {
        let guid = M::description().guid;
        if s.guid != guid || s.version != SNAPSHOT_VERSION {
            return err(format!("FMU state of version {} for GUID {} does not fit this FMU (version {SNAPSHOT_VERSION}, GUID {guid})", s.version, s.guid));
        }
        Ok(())
    }

    /// The frame (header, CRC-32 of the payload) followed by the JSON payload.
    pub fn serialize(s: &Snapshot<M>) -> CallResult<Vec<u8>> {
        let payload = serde_json::to_vec(s)
            .map_err(|e| Failure::Error(format!("cannot serialise the FMU state: {e}")))?;
        let mut bytes = Vec::with_capacity(FRAME_LEN + payload.len());
        bytes.extend_from_slice(FRAME);
        bytes.extend_from_slice(format!("{:08x}\n", crc32(&payload)).as_bytes());
        bytes.extend_from_slice(&payload);
        Ok(bytes)
    }

    /// The payload of a framed state whose CRC-32 matches.
    fn unframe(bytes: &[u8]) -> Result<&[u8], String> {
        let (head, payload) = bytes
            .split_at_checked(FRAME_LEN)
            .filter(|(h, _)| h.starts_with(FRAME) && h[FRAME_LEN - 1] == b'\n')
            .ok_or("no fmi2_shell FMU state header (made by another FMU or version?)")?;
        // Exactly as written (lowercase): from_str_radix alone would also
        // take 'A' for 'a', letting a flipped bit of the header pass.
        let digits = &head[FRAME.len()..FRAME_LEN - 1];
        let stored = std::str::from_utf8(digits)
            .ok()
            .filter(|_| {
                digits
                    .iter()
                    .all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f'))
            })
            .and_then(|h| u32::from_str_radix(h, 16).ok())
            .ok_or("the header's checksum is not 8 lowercase hex digits")?;
        let actual = crc32(payload);
        if stored != actual {
            return Err(format!("checksum mismatch (stored {stored:08x}, computed {actual:08x}): the bytes were corrupted"));
        }
        Ok(payload)
    }

    /// Bytes → a state: the frame and its CRC-32 (corruption), then the one
    /// validation of its content ([`Self::validate`], for the interface it
    /// says).
    pub fn deserialize(bytes: &[u8]) -> CallResult<Snapshot<M>> {
        Self::deserialize_into(bytes, None)
    }

    /// [`Self::deserialize`] for an instance of interface `into` (the
    /// state's own when `None`): fmi2DeSerializeFMUstate refuses a state of
    /// the other interface in the same validation as fmi2SetFMUstate does.
    pub fn deserialize_into(bytes: &[u8], into: Option<Interface>) -> CallResult<Snapshot<M>> {
        let bad = |m: String| Failure::Error(format!("serialised FMU state: {m}"));
        let payload = Self::unframe(bytes).map_err(bad)?;
        let mut s: Snapshot<M> = serde_json::from_slice(payload).map_err(|e| {
            Failure::Error(format!(
                "the bytes are not a serialised {} FMU state: {e}",
                M::description().model_name
            ))
        })?;
        let interface = into.unwrap_or(s.interface);
        Self::validate(&mut s, interface)?;
        Ok(s)
    }

    /// Times in order: before initialisation the model is at startTime
    /// (fmi2SetupExperiment put it there); in Co-Simulation it only moves
    /// forward from there. (Model Exchange time is the importer's, set with
    /// fmi2SetTime: only its range is checked.)
    fn check_time(s: &Snapshot<M>) -> Result<(), String> {
        let (t, t0) = (s.model.time(), s.experiment.start_time);
        if !(t.is_finite() && t.abs() <= MAX_TIME) {
            return Err(format!(
                "time = {} s is not within +-{MAX_TIME:e} s",
                Num(t)
            ));
        }
        let before_init = matches!(s.mode, Mode::Instantiated | Mode::InitializationMode);
        if before_init && t != t0 {
            return Err(format!(
                "time = {} s in {:?}, but startTime = {} s (the time before initialisation)",
                Num(t),
                s.mode,
                Num(t0)
            ));
        }
        if s.interface == Interface::CoSimulation && t < t0 {
            return Err(format!(
                "time = {} s is before startTime = {} s (Co-Simulation time only moves forward)",
                Num(t),
                Num(t0)
            ));
        }
        if s.interface == Interface::CoSimulation && s.experiment.check_step_end(t, 0.0).is_err() {
            return Err(format!(
                "time = {} s is past stopTime = {} s (a Co-Simulation step cannot end past it, beyond the rounding margin)",
                Num(t),
                Num(s.experiment.stop_time.unwrap_or(f64::INFINITY))
            ));
        }
        Ok(())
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
                check_value::<M>(v, value)?;
            }
        }
        Ok(())
    }
}

/// Whether `value` may be given to `v`: the variable table's type,
/// finiteness and min/max, then the model's own rule ([`Model::check`]).
/// The one check of a value set (fmi2SetReal..., a restored FMU state) and
/// of an input along its derivatives within a step ([`crate::inputs`]).
pub fn check_value<M: Model>(v: M::Var, value: Value) -> Result<(), String> {
    v.info().check(value)?;
    M::check(v, value)
}
