//! A generic FMI 2.0 and FMI 3.0 shell, Model Exchange and Co-Simulation.
//!
//! The shell owns everything an FMU does for any model: the C ABIs ([`abi`]
//! for FMI 2.0 with the [`export_fmi2!`] macro that gives a model its 44
//! exported functions, [`fmi3`] for FMI 3.0 with [`export_fmi3!`]; with
//! [`guard`] and [`fmu_state`], which both share, the only `unsafe` code of
//! the project), one state-machine table per version ([`machine`],
//! [`fmi3::machine`]), the value checks of the variable table, FMU state capture,
//! serialisation and validation, and logging through the importer's
//! callback ([`logger`]). A model plugs in through the [`Model`] trait, and
//! its variable table comes from its own modelDescription.xml through the
//! build-time generator `fmi2_codegen`. The shell knows nothing of what the
//! model computes.
#![deny(unsafe_op_in_unsafe_fn)]

/// Calls macro `$m` with every FMI 2.0 function this FMU exports, each with
/// its fmi-sys function-pointer type: `name: TYPE, ...`. One list for the
/// compile-time signature check and for importers (tests, drivers).
#[macro_export]
macro_rules! fmi2_functions {
    ($m:ident) => {
        $m! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE, fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE, fmi2Instantiate: fmi2InstantiateTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE, fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE, fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE, fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE, fmi2GetInteger: fmi2GetIntegerTYPE, fmi2GetBoolean: fmi2GetBooleanTYPE, fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE, fmi2SetInteger: fmi2SetIntegerTYPE, fmi2SetBoolean: fmi2SetBooleanTYPE, fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE, fmi2SetFMUstate: fmi2SetFMUstateTYPE, fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE, fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE, fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2EnterEventMode: fmi2EnterEventModeTYPE, fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
    fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE, fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
    fmi2SetTime: fmi2SetTimeTYPE, fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
    fmi2GetDerivatives: fmi2GetDerivativesTYPE, fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
    fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE, fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE, fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE, fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE, fmi2GetRealStatus: fmi2GetRealStatusTYPE, fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE, fmi2GetStringStatus: fmi2GetStringStatusTYPE,
        }
    };
}

pub mod abi;
pub mod cosim;
pub mod exact_step;
pub mod fmi3;
pub mod fmu_state;
pub mod guard;
pub mod inputs;
pub mod instance;
pub mod logger;
pub mod machine;
/// Keyed caches of derived data: the crate `usm_memo` (memo/), which a
/// physics crate can use without FMI.
pub use usm_memo as memo;
mod number;
pub mod record;
pub mod rules;
pub mod sensitivity;
pub mod stability;
pub mod state_check;
pub mod state_map;
mod variables;

pub use inputs::{InputRates, Polynomial};
pub use instance::{Experiment, Instance, Snapshot};
pub use logger::{Category, Logger};
pub use machine::{Interface, Mode};
pub use number::{step_that_fits, Num};
pub use record::{Described, InstanceRecord};
pub use rules::Rule;
pub use state_check::StateView;
pub use state_map::StateMap;
pub use variables::{
    Causality, DependencyKind, Initial, ModelDescription, Unknown, Value, VarInfo, VarType,
    Variability, Variable,
};

/// Re-exported for the code [`export_fmi2!`] expands to.
pub use fmi_sys::fmi2;

/// Why a call failed: the message goes to the log, the status to the importer.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// fmi2Error: the instance goes to the Error mode.
    Error(String),
    /// fmi2Discard: the call did not do what was asked (a step that stopped
    /// early); the instance can still be asked where it stopped.
    Discard(String),
    /// fmi2Warning: the call did what was asked, but the importer should
    /// know something (a tolerated misuse, for instance); the mode stays.
    Warning(String),
}

impl From<String> for Failure {
    fn from(msg: String) -> Self {
        Failure::Error(msg)
    }
}

pub type CallResult<T = ()> = Result<T, Failure>;

/// What a model derives from its FMU state (caches of evaluations,
/// propagators): marked `#[serde(skip)]` where it is a field, and equal
/// whatever it holds, so it never makes two FMU states differ.
#[derive(Debug, Clone, Copy, Default)]
pub struct Derived<T>(pub T);

impl<T> PartialEq for Derived<T> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<T: Copy> Derived<Option<T>> {
    /// The value derived, made by `make` (and kept) if there is none yet:
    /// a lazily filled evaluation cache, emptied by setting it to `None`.
    /// A failed `make` keeps none.
    pub fn get_or_try_fill<E>(&mut self, make: impl FnOnce() -> Result<T, E>) -> Result<T, E> {
        match self.0 {
            Some(v) => Ok(v),
            None => Ok(*self.0.insert(make()?)),
        }
    }
}

/// Whether a model takes input derivatives (`MAX_INPUT_DERIVATIVE_ORDER`
/// above 0) exactly where its description says canInterpolateInputs: the
/// compile-time check `export_fmi2!` makes for its model.
pub const fn input_orders_agree<M: Model>() -> bool {
    (M::MAX_INPUT_DERIVATIVE_ORDER > 0) == M::DESCRIPTION.can_interpolate_inputs
}

/// A model's time and continuous states (in the order of the description's
/// states), borrowed mutably from it ([`Model::state_mut`]).
#[derive(Debug)]
pub struct StateMut<'a> {
    /// The model's time.
    pub time: &'a mut f64,
    /// Its continuous states.
    pub x: &'a mut [f64],
}

/// A model of the shell: what it computes, and its own Co-Simulation policy.
///
/// The shell calls these only in the modes the FMI 2.0 state machine allows,
/// with value references already checked against the variable table, values
/// already checked for type, finiteness and min/max, and array lengths
/// already checked against the number of states. Everything that the FMU
/// state must capture lives in the model value itself (it is cloned and
/// serialised with serde), nothing of the importer's.
pub trait Model:
    Clone
    + PartialEq
    + std::fmt::Debug
    + serde::Serialize
    + serde::de::DeserializeOwned
    + Send
    + 'static
{
    /// The generated variable enum of modelDescription.xml.
    type Var: Variable;

    /// The generated description of modelDescription.xml (its
    /// `vars::DESCRIPTION`).
    const DESCRIPTION: &'static ModelDescription;

    /// [`DESCRIPTION`](Self::DESCRIPTION), for generic code.
    fn description() -> &'static ModelDescription {
        Self::DESCRIPTION
    }

    /// Every variable at its start value.
    fn from_start_values() -> Self;

    /// The model's time (the independent variable).
    fn time(&self) -> f64;

    /// The model's time and continuous states, borrowed mutably: where the
    /// defaults of [`set_time`](Self::set_time),
    /// [`continuous_states`](Self::continuous_states) and
    /// [`set_continuous_states`](Self::set_continuous_states) read and write.
    fn state_mut(&mut self) -> StateMut<'_>;

    /// Drops what the model derived from its variables (its caches), after
    /// its time, states or a variable moved. The defaults above call it
    /// after they write; the default: nothing derived.
    fn invalidate(&mut self) {}

    /// Model Exchange fmi2SetTime, and fmi2SetupExperiment's start time.
    /// The default: the time of [`state_mut`](Self::state_mut), then
    /// [`invalidate`](Self::invalidate).
    fn set_time(&mut self, t: f64) {
        *self.state_mut().time = t;
        self.invalidate();
    }

    /// Checks of `value` for `v` beyond the variable table's type, finiteness
    /// and min/max (a physical bound the XML cannot say, for instance). The
    /// default: none, the description says every bound.
    fn check(_v: Self::Var, _value: Value) -> Result<(), String> {
        Ok(())
    }

    /// The rules of its variables beyond each one's min/max, declared once
    /// as data (its generated `vars::RULES`) and checked by the shell
    /// ([`rules`]: a combination of parameters at
    /// fmi2ExitInitializationMode, before [`exit_initialization`](Self::exit_initialization),
    /// and in a restored state; a loss that only grows). The default: none.
    const RULES: &'static [Rule] = &[];

    /// The instance record of the description (the generated
    /// `vars::Record`: parameters, inputs, input derivatives, start values,
    /// states, time, integrals), if the model holds one: the defaults of
    /// [`get`](Self::get), [`set`](Self::set) and
    /// [`state_view`](Self::state_view) stand on it. Written with
    /// [`time`](Self::time) and [`state_mut`](Self::state_mut) by
    /// [`record_access!`]; the default, `None`: the model writes those
    /// itself.
    fn record(&self) -> Option<&dyn InstanceRecord<Var = Self::Var>> {
        None
    }

    /// [`record`](Self::record), mutably.
    fn record_mut(&mut self) -> Option<&mut dyn InstanceRecord<Var = Self::Var>> {
        None
    }

    /// The value of `v` now. The default: a parameter's or an input's field
    /// of the [`record`](Self::record); a model overrides it for what it
    /// computes (asking the record first, which needs no evaluation).
    fn get(&mut self, v: Self::Var) -> Result<Value, String> {
        self.record()
            .and_then(|r| r.held_value(v))
            .ok_or_else(|| format!("{}: the model computes no value for it", v.info().name))
    }

    /// Sets `v` to a value that passed every check; the shell has decided
    /// that `v` may be set in the current mode. The default: where the
    /// description places it in the [`record`](Self::record_mut)
    /// ([`InstanceRecord::set_described`]), then the model's own
    /// consequences, [`after_set`](Self::after_set).
    fn set(&mut self, v: Self::Var, value: Value) {
        if let Some(record) = self.record_mut() {
            let described = record.set_described(v, value);
            self.after_set(v, described);
        }
    }

    /// What the default [`set`](Self::set) does after the record set `v`
    /// (`described`: what it set). The default: the caches dropped
    /// ([`invalidate`](Self::invalidate)).
    fn after_set(&mut self, _v: Self::Var, _described: Described) {
        self.invalidate();
    }

    /// fmi2EnterInitializationMode, with the experiment's set-up. The
    /// default: the model's time at the experiment's start
    /// ([`set_time`](Self::set_time)), nothing else.
    fn enter_initialization(&mut self, exp: &Experiment) -> Result<(), String> {
        self.set_time(exp.start_time);
        Ok(())
    }

    /// fmi2ExitInitializationMode: consistency checks, the solver set up.
    fn exit_initialization(&mut self, exp: &Experiment, log: &Logger) -> Result<(), String>;

    /// The continuous states (`x.len()` is the number of states). The
    /// default: those of [`state_mut`](Self::state_mut), as they stand.
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(self.state_mut().x);
        Ok(())
    }

    /// Model Exchange: new finite states from the importer's solver. The
    /// default: into [`state_mut`](Self::state_mut), then
    /// [`invalidate`](Self::invalidate).
    fn set_continuous_states(&mut self, x: &[f64]) {
        self.state_mut().x.copy_from_slice(x);
        self.invalidate();
    }

    /// Model Exchange: the state derivatives at the current time, states and inputs.
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String>;

    /// Nominal values of the states. The default: the `nominal` of each
    /// state in modelDescription.xml (1 where it gives none).
    fn nominals(&self, out: &mut [f64]) {
        let md = Self::description();
        for (o, &vr) in out.iter_mut().zip(md.states) {
            *o = md.variables[vr as usize].nominal.unwrap_or(1.0);
        }
    }

    /// Co-Simulation: integrates from `t0` (the model's time) to `t0 + h`.
    /// The default: [`do_step_reporting`](Self::do_step_reporting) with
    /// its internal points unheard; a model whose step reports nothing
    /// cheaper writes its own (and its `do_step_reporting` from it).
    fn do_step(&mut self, t0: f64, h: f64, log: &Logger) -> CallResult {
        self.do_step_reporting(t0, h, log, &mut |_| {})
    }

    /// Co-Simulation with an importer that watches inside the step (FMI
    /// 3.0's intermediate update): [`do_step`](Self::do_step), the same
    /// numbers, and `reached(t)` at each internal point t of the step, in
    /// increasing order inside (t0, t0 + h): an accepted step of the
    /// model's solver, a switching instant. That is all a model does; the
    /// shell makes the values the importer reads at t (those of the same
    /// model stepped with communication points at each reported point up
    /// to t, so exactly where an early return leaves it). Every model
    /// writes it (no internal points: its `do_step`), so that the two
    /// defaults never call each other.
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult;

    /// Model Exchange fmi2NewDiscreteStates: updates the discrete states at
    /// the current (event) time and returns the next time event, if any
    /// (a time after the current one). The default: a continuous model
    /// with no discrete states and no time events.
    fn new_discrete_states(&mut self) -> Option<f64> {
        None
    }

    /// The states, their start values and the integrals of this FMU state
    /// in `interface`, for the shell's generic checks from the description
    /// ([`state_check`]), which run before [`validate`](Self::validate).
    /// The default: those of the [`record`](Self::record), integrated where
    /// the description's model integrates them
    /// ([`InstanceRecord::state_view_in`]);
    /// `None` without a record: the model checks them itself.
    fn state_view(&self, interface: Interface) -> Option<StateView<'_>> {
        self.record().map(|r| r.state_view_in(interface))
    }

    /// The model's part of the one validation of an FMU state that
    /// fmi2SetFMUstate and fmi2DeSerializeFMUstate share
    /// ([`Instance::validate`]): checks every field of its own in its range
    /// and consistent with the others, the experiment, the mode and the
    /// `interface`, with a message naming the first field that fails, its
    /// value and the rule; then rebuilds what is derived (caches, anything
    /// held from an earlier step) instead of trusting it. The shell has
    /// checked the GUID, the version, the mode against the interface, the
    /// experiment, the time, every parameter and input through the
    /// setters' checks and, if the model gives its [`state_view`](Self::state_view),
    /// its states and integrals ([`state_check`]), if it holds a
    /// [`record`](Self::record), the record's input derivatives
    /// ([`InstanceRecord::check_input_rates`]), and dropped the
    /// model's caches ([`invalidate`](Self::invalidate)). A state this FMU
    /// produced must always pass.
    fn validate(
        &mut self,
        exp: &Experiment,
        mode: Mode,
        interface: Interface,
    ) -> Result<(), String>;

    /// Model Exchange: forward Euler's stability limit at the current time,
    /// states and inputs, s: h* = min −2 Re λ / |λ|² over the eigenvalues λ
    /// of ∂f/∂x with Re λ < 0 ([`stability::forward_euler_limit`]). The
    /// shell asks for it only while the importer takes forward Euler steps,
    /// once per window of steps, and warns when they exceed it and the
    /// states diverge ([`stability`]). The default, `None`: not known, no
    /// warning.
    fn explicit_step_limit(&mut self) -> Option<f64> {
        None
    }

    /// Co-Simulation: the highest order of input derivatives the model
    /// uses; 0 refuses fmi2SetRealInputDerivatives. Above 0 exactly where
    /// the description says canInterpolateInputs (checked at compile time
    /// by `export_fmi2!`, [`input_orders_agree`]).
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 0;

    /// Co-Simulation: maxOutputDerivativeOrder of the model description.
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = Self::DESCRIPTION.max_output_derivative_order;

    /// fmi2SetRealInputDerivatives: the `order`-th time derivative of the
    /// continuous Real input `v` at the beginning of the communication
    /// step. The shell has checked `v`, the order (1 to
    /// `MAX_INPUT_DERIVATIVE_ORDER`) and that `value` is finite. The
    /// default: into the [`record`](Self::record_mut)'s input derivatives
    /// at its time, then [`after_set`](Self::after_set) with
    /// [`Described::InputDerivative`]; nothing without a record.
    fn set_input_derivative(&mut self, v: Self::Var, order: i32, value: f64) {
        let Some(record) = self.record_mut() else {
            return;
        };
        if let Some(k) = record.set_input_derivative(v, order as usize, value) {
            self.after_set(v, Described::InputDerivative(k));
        }
    }

    /// Co-Simulation: the continuous Real input `v` along its derivatives,
    /// as the model will use it in the next step (None: the input is
    /// held). Before every step the shell checks its extreme values over
    /// the step against the bounds ([`inputs::check_step`]). The default:
    /// the [`record`](Self::record)'s ([`InstanceRecord::input_polynomial`]),
    /// None without one.
    fn input_polynomial(&self, v: Self::Var) -> Option<inputs::Polynomial> {
        self.record().and_then(|r| r.input_polynomial(v))
    }

    /// fmi2GetRealOutputDerivatives: the `order`-th time derivative of the
    /// Real output `v` at the current time (1 ≤ order ≤
    /// `MAX_OUTPUT_DERIVATIVE_ORDER`; the shell answers 0 above it).
    fn output_derivative(&mut self, _v: Self::Var, _order: i32) -> Result<f64, String> {
        Ok(0.0)
    }

    /// fmi2GetDirectionalDerivative: `dv_unknown[i]` = Σ_j ∂(unknown i)/∂(known j)
    /// · `dv_known[j]` at the current time, states and inputs. The shell has
    /// checked that every value reference is one of the variable table, that
    /// each unknown is a state derivative or an output and each known a
    /// continuous state or a continuous Real input, that the lengths agree
    /// and that `dv_known` is finite. The default refuses: the model then
    /// declares providesDirectionalDerivative = false.
    fn directional_derivative(
        &mut self,
        _unknown: &[u32],
        _known: &[u32],
        _dv_known: &[f64],
        _dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        Err("not provided (providesDirectionalDerivative = false)".into())
    }
}
