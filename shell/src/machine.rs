//! The FMI 2.0 state machine of both interfaces as one table: for every
//! exported function, the modes it may be called in and the interface it
//! belongs to. The single entry guard of [`crate::abi`] reads it; nothing
//! else decides whether a call is allowed, and only the shell changes modes.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

/// Which interface the importer instantiated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

/// The states of the FMI 2.0 state machine (Model Exchange and
/// Co-Simulation together; each interface uses its own subset).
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
    /// FMI 3.0's Intermediate Update Mode (§4.2): inside the importer's
    /// fmi3IntermediateUpdateCallback during an fmi3DoStep. The shell
    /// enters and leaves it; an FMU state is never taken in it.
    IntermediateUpdate,
}

use Mode::*;

impl Mode {
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// Whether this mode exists in `interface`'s state machine.
    pub fn belongs_to(self, interface: Interface) -> bool {
        let only = match interface {
            Interface::ModelExchange => modes(&[EventMode, ContinuousTimeMode]),
            Interface::CoSimulation => modes(&[StepComplete, StepFailed, IntermediateUpdate]),
        };
        let common = modes(&[Instantiated, InitializationMode, Terminated, Error]);
        common.union(only).contains(self)
    }
}

/// A set of modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Modes(u16);

impl Modes {
    #[inline]
    pub const fn contains(self, m: Mode) -> bool {
        self.0 & m.bit() != 0
    }

    pub(crate) const fn union(self, other: Modes) -> Modes {
        Modes(self.0 | other.0)
    }

    /// The modes of the set, for messages.
    pub fn list(self) -> Vec<Mode> {
        ALL_MODES
            .iter()
            .copied()
            .filter(|&m| self.contains(m))
            .collect()
    }
}

const ALL_MODES: [Mode; 9] = [
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    IntermediateUpdate,
];

pub(crate) const fn modes(list: &[Mode]) -> Modes {
    let mut bits = 0;
    let mut i = 0;
    while i < list.len() {
        bits |= list[i].bit();
        i += 1;
    }
    Modes(bits)
}

/// Every mode of both interfaces.
pub const ANY: Modes = modes(&ALL_MODES);
pub const NONE: Modes = modes(&[]);
/// The modes of Model Exchange, in the standard's column order (§3.2.3).
const ME_ALL: Modes = modes(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// The modes of Co-Simulation this FMU reaches (§4.2.4); stepInProgress and
/// stepCanceled need an asynchronous step (canRunAsynchronuously = false).
const CS_ALL: Modes = modes(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
/// ME: where variables, states and derivatives can be read (Get*, §3.2.3:
/// Initialization Mode under footnote 2, Error under footnote 7).
const ME_READ: Modes = modes(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
/// CS: where variables can be read (§4.2.4: Initialization Mode under
/// footnote 2, stepFailed under 8, Error under 7).
const CS_READ: Modes = modes(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);

macro_rules! function_enum {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every exported FMI 2.0 function, named as in fmi2Functions.h.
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

crate::fmi2_functions!(function_enum);

/// Where a function may be called: its row of the standard's table for
/// each interface (an empty set: not a function of that interface, or never
/// callable with an instance of this FMU).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rule {
    pub me: Modes,
    pub cs: Modes,
}

const fn both(me: Modes, cs: Modes) -> Rule {
    Rule { me, cs }
}

/// The state-machine table: FMI 2.0.4 §3.2.3 (Model Exchange) and §4.2.4
/// (Co-Simulation), row by row. A footnote that depends on the variable
/// (every Set*) is decided per variable by [`settable_in`] inside the modes
/// given here.
#[inline]
pub fn rule(f: Function) -> Rule {
    use Function::*;
    let m = |l: &[Mode]| modes(l);
    match f {
        fmi2GetTypesPlatform | fmi2GetVersion => both(ANY, ANY),
        // No instance exists yet: the guard never sees it.
        fmi2Instantiate => both(NONE, NONE),
        fmi2SetDebugLogging | fmi2FreeInstance | fmi2Reset => both(ME_ALL, CS_ALL),
        fmi2SetupExperiment | fmi2EnterInitializationMode => {
            both(m(&[Instantiated]), m(&[Instantiated]))
        }
        fmi2ExitInitializationMode => both(m(&[InitializationMode]), m(&[InitializationMode])),
        fmi2Terminate => both(
            m(&[EventMode, ContinuousTimeMode]),
            m(&[StepComplete, StepFailed]),
        ),
        // Footnote 2 (Initialization Mode) allows only outputs and the
        // InitialUnknowns there; this FMU is deliberately more lenient and
        // lets every variable be read: libcosim (OSP) reads all variables
        // right after fmi2EnterInitializationMode and aborts the process
        // on fmi2Error, and nothing read there is unfinished (the model
        // recomputes its initial state from the current parameters and
        // inputs for every read), so nothing the footnote guards against
        // can happen.
        fmi2GetReal | fmi2GetInteger | fmi2GetBoolean | fmi2GetString => both(ME_READ, CS_READ),
        fmi2SetReal => both(
            m(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
            ]),
            m(&[Instantiated, InitializationMode, StepComplete]),
        ),
        fmi2SetInteger | fmi2SetBoolean | fmi2SetString => both(
            m(&[Instantiated, InitializationMode, EventMode]),
            m(&[Instantiated, InitializationMode, StepComplete]),
        ),
        fmi2GetFMUstate | fmi2SetFMUstate | fmi2FreeFMUstate => both(ME_ALL, CS_ALL),
        fmi2SerializedFMUstateSize | fmi2SerializeFMUstate | fmi2DeSerializeFMUstate => {
            both(ME_ALL, CS_ALL)
        }
        fmi2GetDirectionalDerivative => both(ME_READ, CS_READ),
        fmi2EnterEventMode => both(m(&[EventMode, ContinuousTimeMode]), NONE),
        fmi2NewDiscreteStates | fmi2EnterContinuousTimeMode => both(m(&[EventMode]), NONE),
        fmi2CompletedIntegratorStep | fmi2SetContinuousStates => {
            both(m(&[ContinuousTimeMode]), NONE)
        }
        // 2.0.1+ footnote 8: in Event Mode only for a purely discrete-time
        // FMU, which this one (it has continuous states) is not.
        fmi2SetTime => both(m(&[ContinuousTimeMode]), NONE),
        fmi2GetEventIndicators | fmi2GetContinuousStates | fmi2GetDerivatives => {
            both(ME_READ, NONE)
        }
        // Allowed in Initialization Mode from 2.0.3 on.
        fmi2GetNominalsOfContinuousStates => both(ME_ALL, NONE),
        fmi2SetRealInputDerivatives => {
            both(NONE, m(&[Instantiated, InitializationMode, StepComplete]))
        }
        fmi2GetRealOutputDerivatives => {
            both(NONE, m(&[StepComplete, StepFailed, Terminated, Error]))
        }
        fmi2DoStep => both(NONE, m(&[StepComplete])),
        // Only in stepInProgress, which a synchronous FMU never enters.
        fmi2CancelStep => both(NONE, NONE),
        fmi2GetStatus | fmi2GetRealStatus | fmi2GetIntegerStatus | fmi2GetBooleanStatus
        | fmi2GetStringStatus => both(NONE, m(&[StepComplete, StepFailed, Terminated])),
    }
}

/// The modes `f` may be called in with an instance of `interface`.
#[inline]
pub fn allowed(f: Function, interface: Interface) -> Modes {
    let r = rule(f);
    match interface {
        Interface::ModelExchange => r.me,
        Interface::CoSimulation => r.cs,
    }
}

/// Whether `f` may be called in `mode` of `interface` (the hot path of
/// every call: inlined, no allocation).
#[inline]
pub fn allowed_now(f: Function, mode: Mode, interface: Interface) -> bool {
    allowed(f, interface).contains(mode)
}

/// Why `f` may not be called in `mode` of `interface`, if it may not.
#[cold]
pub fn refusal(f: Function, mode: Mode, interface: Interface) -> Option<String> {
    let here = allowed(f, interface);
    if here.contains(mode) {
        return None;
    }
    let other = match interface {
        Interface::ModelExchange => Interface::CoSimulation,
        Interface::CoSimulation => Interface::ModelExchange,
    };
    if here == NONE && allowed(f, other) != NONE {
        return Some(format!(
            "{} is a {other:?} function, but this instance was instantiated for {interface:?}",
            f.name()
        ));
    }
    Some(format!(
        "{} is not allowed in {mode:?} (allowed in {:?})",
        f.name(),
        here.list()
    ))
}

/// Whether a variable of this kind may be set in `mode` (the modes of the
/// Set* row already checked): the footnotes of §3.2.3 and §4.2.4.
/// - Instantiated (1): variability != constant and initial = exact or
///   approx. Deliberately more lenient for inputs (no initial attribute, so
///   excluded since 2.0.1): FMI 2.0 itself, FMPy's `simulate_fmu` and most
///   importers set input start values before fmi2EnterInitializationMode,
///   and the value is the same as if set just after it (footnote 3).
/// - Initialization Mode (3): variability != constant and initial = exact,
///   or causality = input.
/// - Event Mode (4) and stepComplete (6): inputs, and tunable parameters.
/// - Continuous-Time Mode (5, fmi2SetReal only): continuous inputs. (The
///   AsciiDoc edition of 2.0.1+ adds continuous-time states, the released
///   Word/PDF text does not; states here change through
///   fmi2SetContinuousStates, whose values the importer's solver owns.)
pub fn settable_in(info: &crate::VarInfo, mode: Mode) -> bool {
    use crate::{Causality as C, Initial as I, Variability as V};
    let input = info.causality == C::Input;
    let not_constant = info.variability != V::Constant;
    match mode {
        Instantiated => input || (not_constant && matches!(info.initial, I::Exact | I::Approx)),
        InitializationMode => input || (not_constant && info.initial == I::Exact),
        EventMode | StepComplete => {
            input || (info.causality == C::Parameter && info.variability == V::Tunable)
        }
        ContinuousTimeMode => input && info.variability == V::Continuous,
        StepFailed | Terminated | Error | IntermediateUpdate => false,
    }
}

impl crate::guard::Entry for Function {
    fn name(self) -> &'static str {
        Function::name(self)
    }
    #[inline]
    fn allowed_now(self, mode: Mode, interface: Interface) -> bool {
        allowed_now(self, mode, interface)
    }
    fn refusal(self, mode: Mode, interface: Interface) -> Option<String> {
        refusal(self, mode, interface)
    }
}
