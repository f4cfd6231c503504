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
            Interface::CoSimulation => modes(&[StepComplete, StepFailed]),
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

    const fn union(self, other: Modes) -> Modes {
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

const ALL_MODES: [Mode; 8] = [
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];

const fn modes(list: &[Mode]) -> Modes {
    let mut bits = 0;
    let mut i = 0;
    while i < list.len() {
        bits |= list[i].bit();
        i += 1;
    }
    Modes(bits)
}

/// Every mode: the FMU state functions and fmi2Reset work in all of them.
pub const ANY: Modes = modes(&ALL_MODES);
/// Every mode but Instantiated: where variables can be read.
const READABLE: Modes = modes(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
/// Where some variable may be set (which one, the variable's causality and
/// variability decide: [`settable_in`]).
const SETTABLE: Modes = modes(&[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
]);
const TERMINABLE: Modes = modes(&[
    EventMode,
    ContinuousTimeMode,
    StepComplete,
    StepFailed,
    Error,
]);
const ME_READABLE: Modes = modes(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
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

/// Where a function may be called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rule {
    pub modes: Modes,
    /// `None`: both interfaces.
    pub interface: Option<Interface>,
}

const fn both(modes: Modes) -> Rule {
    Rule {
        modes,
        interface: None,
    }
}

const fn me(modes: Modes) -> Rule {
    Rule {
        modes,
        interface: Some(Interface::ModelExchange),
    }
}

const fn cs(modes: Modes) -> Rule {
    Rule {
        modes,
        interface: Some(Interface::CoSimulation),
    }
}

/// The state-machine table.
#[inline]
pub fn rule(f: Function) -> Rule {
    use Function::*;
    match f {
        fmi2GetTypesPlatform | fmi2GetVersion | fmi2Instantiate | fmi2FreeInstance => both(ANY),
        fmi2SetDebugLogging | fmi2Reset => both(ANY),
        fmi2SetupExperiment | fmi2EnterInitializationMode => both(modes(&[Instantiated])),
        fmi2ExitInitializationMode => both(modes(&[InitializationMode])),
        fmi2Terminate => both(TERMINABLE),
        fmi2GetReal | fmi2GetInteger | fmi2GetBoolean | fmi2GetString => both(READABLE),
        fmi2SetReal | fmi2SetInteger | fmi2SetBoolean | fmi2SetString => both(SETTABLE),
        fmi2GetFMUstate | fmi2SetFMUstate | fmi2FreeFMUstate => both(ANY),
        fmi2SerializedFMUstateSize | fmi2SerializeFMUstate | fmi2DeSerializeFMUstate => both(ANY),
        fmi2GetDirectionalDerivative => both(ANY),
        fmi2EnterEventMode | fmi2SetTime | fmi2SetContinuousStates => {
            me(modes(&[EventMode, ContinuousTimeMode]))
        }
        fmi2NewDiscreteStates | fmi2EnterContinuousTimeMode => me(modes(&[EventMode])),
        fmi2CompletedIntegratorStep => me(modes(&[ContinuousTimeMode])),
        fmi2GetDerivatives | fmi2GetEventIndicators | fmi2GetContinuousStates => me(ME_READABLE),
        fmi2GetNominalsOfContinuousStates => me(ANY),
        fmi2SetRealInputDerivatives | fmi2GetRealOutputDerivatives | fmi2CancelStep => both(ANY),
        fmi2DoStep => cs(modes(&[StepComplete])),
        fmi2GetStatus | fmi2GetRealStatus | fmi2GetIntegerStatus | fmi2GetBooleanStatus
        | fmi2GetStringStatus => cs(READABLE),
    }
}

/// Whether `f` may be called in `mode` of `interface` (the hot path of
/// every call: inlined, no allocation).
#[inline]
pub fn allowed(f: Function, mode: Mode, interface: Interface) -> bool {
    let r = rule(f);
    r.modes.contains(mode) && r.interface.is_none_or(|i| i == interface)
}

/// Why `f` may not be called in `mode` of `interface`, if it may not.
#[cold]
pub fn refusal(f: Function, mode: Mode, interface: Interface) -> Option<String> {
    let r = rule(f);
    if !r.modes.contains(mode) {
        return Some(format!(
            "{} is not allowed in {mode:?} (allowed in {:?})",
            f.name(),
            r.modes.list()
        ));
    }
    match r.interface {
        Some(i) if i != interface => Some(format!(
            "{} is a {i:?} function, but this instance was instantiated for {interface:?}",
            f.name()
        )),
        _ => None,
    }
}

/// Whether a variable of this kind may be set in `mode` (FMI 2.0's table of
/// causality, variability and initial against the state machine).
pub fn settable_in(info: &crate::VarInfo, mode: Mode) -> bool {
    use crate::{Causality as C, Initial as I, Variability as V};
    let allowed = match (info.causality, info.variability) {
        (C::Input, _) => SETTABLE,
        (C::Parameter, V::Fixed) => modes(&[Instantiated, InitializationMode]),
        (C::Parameter, V::Tunable) => {
            modes(&[Instantiated, InitializationMode, EventMode, StepComplete])
        }
        _ if info.is_state && matches!(info.initial, I::Exact | I::Approx) => {
            modes(&[Instantiated, InitializationMode])
        }
        _ => modes(&[]),
    };
    allowed.contains(mode)
}
