//! The FMI 3.0 state machine of Model Exchange and Co-Simulation as one
//! table (FMI 3.0.2 §2.3 common states, §3.2 Model Exchange, §4.2
//! Co-Simulation): for every exported FMI 3.0 function, the modes it may be
//! called in. The guard reads it; nothing else decides whether a call is
//! allowed.
//!
//! The modes are the shell's [`Mode`]s, shared with FMI 2.0 and captured in
//! FMU states: FMI 3.0's Step Mode is [`Mode::StepComplete`]; a step that
//! ended with fmi3Discard leaves Step Mode for [`Mode::StepFailed`] (the
//! step did not reach its end: only reading, the FMU state, terminating and
//! resetting remain, as in FMI 2.0's stepFailed). FMI 3.0 sends an FMU that
//! returned fmi3Error to Terminated (§2.3 "FMU State Setable"): the
//! shell's [`Mode::Error`] therefore has the row of Terminated. This FMU has
//! no clocks, no structural parameters and no event mode in Co-Simulation
//! (hasEventMode = false, eventModeUsed refused), so Configuration,
//! Reconfiguration, Clock Activation and Co-Simulation's Event Mode are
//! never entered. Intermediate Update Mode ([`Mode::IntermediateUpdate`],
//! §4.2.2) is entered by the shell only, inside fmi3DoStep while the
//! importer's fmi3IntermediateUpdateCallback runs: there the importer may
//! get the intermediate variables it required (the outputs) and their
//! derivatives, and read the variable dependencies; nothing else, not even
//! fmi3FreeInstance or the FMU state functions.
#![forbid(unsafe_code)]

use crate::machine::Mode::{self, *};
use crate::machine::{modes, Interface, Modes, NONE};

/// Every mode of Model Exchange.
const ME_ALL: Modes = modes(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// Every mode of Co-Simulation this FMU reaches.
const CS_ALL: Modes = modes(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
/// Model Exchange: where values can be read (Get, and the derivatives).
const ME_READ: Modes = modes(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// Co-Simulation: where values can be read.
const CS_READ: Modes = modes(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);

macro_rules! function_enum {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every exported FMI 3.0 function, named as in fmi3Functions.h.
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Function { $($f),* }

        impl Function {
            pub const ALL: &'static [Function] = &[$(Function::$f),*];

            /// The C name, for log messages.
            pub fn name(self) -> &'static str {
                match self { $(Function::$f => stringify!($f)),* }
            }
        }
    };
}

crate::fmi3_functions!(function_enum);

/// A function's row: the modes of Model Exchange and of Co-Simulation it
/// may be called in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rule {
    pub me: Modes,
    pub cs: Modes,
}

const fn both(me: Modes, cs: Modes) -> Rule {
    Rule { me, cs }
}

/// The table, row by row. A Set*'s per-variable conditions are decided by
/// [`crate::machine::settable_in`] within the modes given here.
#[inline]
pub fn rule(f: Function) -> Rule {
    use Function::*;
    let m = |l: &[Mode]| modes(l);
    let read = both(ME_READ, CS_READ);
    match f {
        // No instance: the guard never sees them.
        fmi3GetVersion
        | fmi3InstantiateModelExchange
        | fmi3InstantiateCoSimulation
        | fmi3InstantiateScheduledExecution => both(NONE, NONE),
        // Super state FMU State Setable (§2.3).
        fmi3SetDebugLogging | fmi3FreeInstance | fmi3Reset => both(ME_ALL, CS_ALL),
        fmi3GetFMUState | fmi3SetFMUState | fmi3FreeFMUState => both(ME_ALL, CS_ALL),
        fmi3SerializedFMUStateSize | fmi3SerializeFMUState | fmi3DeserializeFMUState => {
            both(ME_ALL, CS_ALL)
        }
        // From the model description: the same in every mode.
        fmi3GetNumberOfVariableDependencies | fmi3GetVariableDependencies => {
            both(ME_ALL, CS_ALL.union(m(&[IntermediateUpdate])))
        }
        fmi3EnterInitializationMode => both(m(&[Instantiated]), m(&[Instantiated])),
        fmi3ExitInitializationMode => both(m(&[InitializationMode]), m(&[InitializationMode])),
        // Super state Initialized.
        fmi3Terminate => both(
            m(&[EventMode, ContinuousTimeMode]),
            m(&[StepComplete, StepFailed]),
        ),
        // Instantiated: "get variable start values" (§2.3.2); Intermediate
        // Update Mode: the required intermediate variables only (checked
        // per variable by crate::fmi3::intermediate).
        fmi3GetFloat32 | fmi3GetFloat64 | fmi3GetInt8 | fmi3GetUInt8 | fmi3GetInt16
        | fmi3GetUInt16 | fmi3GetInt32 | fmi3GetUInt32 | fmi3GetInt64 | fmi3GetUInt64
        | fmi3GetBoolean | fmi3GetString | fmi3GetBinary | fmi3GetClock => both(
            ME_READ.union(m(&[Instantiated])),
            CS_READ.union(m(&[Instantiated, IntermediateUpdate])),
        ),
        fmi3SetFloat32 | fmi3SetFloat64 => both(
            m(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ]),
            m(&[Instantiated, InitializationMode, StepComplete]),
        ),
        fmi3SetInt8 | fmi3SetUInt8 | fmi3SetInt16 | fmi3SetUInt16 | fmi3SetInt32
        | fmi3SetUInt32 | fmi3SetInt64 | fmi3SetUInt64 | fmi3SetBoolean | fmi3SetString
        | fmi3SetBinary | fmi3SetClock => both(
            m(&[Instantiated, InitializationMode, EventMode]),
            m(&[Instantiated, InitializationMode, StepComplete]),
        ),
        fmi3GetDirectionalDerivative | fmi3GetAdjointDerivative => read,
        // No structural parameters, no clocks.
        fmi3EnterConfigurationMode | fmi3ExitConfigurationMode => both(NONE, NONE),
        fmi3GetIntervalDecimal
        | fmi3GetIntervalFraction
        | fmi3GetShiftDecimal
        | fmi3GetShiftFraction
        | fmi3SetIntervalDecimal
        | fmi3SetIntervalFraction
        | fmi3SetShiftDecimal
        | fmi3SetShiftFraction => both(NONE, NONE),
        // Model Exchange.
        fmi3EnterEventMode => both(m(&[ContinuousTimeMode]), NONE),
        fmi3UpdateDiscreteStates | fmi3EnterContinuousTimeMode => both(m(&[EventMode]), NONE),
        fmi3EvaluateDiscreteStates => both(m(&[EventMode, ContinuousTimeMode]), NONE),
        fmi3CompletedIntegratorStep | fmi3SetTime | fmi3SetContinuousStates => {
            both(m(&[ContinuousTimeMode]), NONE)
        }
        fmi3GetContinuousStateDerivatives | fmi3GetEventIndicators | fmi3GetContinuousStates => {
            both(ME_READ, NONE)
        }
        fmi3GetNominalsOfContinuousStates
        | fmi3GetNumberOfEventIndicators
        | fmi3GetNumberOfContinuousStates => both(ME_ALL, NONE),
        // Co-Simulation (Event Mode is never entered: no fmi3EnterStepMode).
        fmi3EnterStepMode => both(NONE, NONE),
        fmi3GetOutputDerivatives => both(
            NONE,
            m(&[
                StepComplete,
                StepFailed,
                Terminated,
                Error,
                IntermediateUpdate,
            ]),
        ),
        fmi3DoStep => both(NONE, m(&[StepComplete])),
        // Scheduled Execution only, which this FMU does not offer.
        fmi3ActivateModelPartition => both(NONE, NONE),
    }
}

/// The modes `f` may be called in with an instance of `interface` (the hot
/// path of every call: inlined, no allocation).
#[inline]
pub fn allowed(f: Function, interface: Interface) -> Modes {
    let r = rule(f);
    match interface {
        Interface::ModelExchange => r.me,
        Interface::CoSimulation => r.cs,
    }
}

impl crate::guard::Entry for Function {
    fn name(self) -> &'static str {
        Function::name(self)
    }

    #[inline]
    fn allowed_now(self, mode: Mode, interface: Interface) -> bool {
        allowed(self, interface).contains(mode)
    }

    #[cold]
    fn refusal(self, mode: Mode, interface: Interface) -> Option<String> {
        let here = allowed(self, interface);
        if here.contains(mode) {
            return None;
        }
        let other = match interface {
            Interface::ModelExchange => Interface::CoSimulation,
            Interface::CoSimulation => Interface::ModelExchange,
        };
        let name = self.name();
        if here == NONE && allowed(self, other) != NONE {
            return Some(format!(
                "{name} is a {other:?} function, but this instance was instantiated for {interface:?}"
            ));
        }
        if here == NONE {
            return Some(format!("{name} is not supported by this FMU (no clocks, no structural parameters, no Event Mode in Co-Simulation, no Scheduled Execution)"));
        }
        Some(format!(
            "{name} is not allowed in {} (allowed in {:?})",
            mode_name(mode),
            here.list().into_iter().map(mode_name).collect::<Vec<_>>()
        ))
    }
}

/// The FMI 3.0 name of a mode, for messages.
pub fn mode_name(m: Mode) -> &'static str {
    match m {
        Instantiated => "Instantiated",
        InitializationMode => "Initialization Mode",
        EventMode => "Event Mode",
        ContinuousTimeMode => "Continuous-Time Mode",
        StepComplete => "Step Mode",
        StepFailed => "Step Mode after a discarded step",
        Terminated => "Terminated",
        Error => "Terminated (after fmi3Error)",
        IntermediateUpdate => "Intermediate Update Mode",
    }
}
