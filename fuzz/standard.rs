//! The FMI 2.0.4 calling-sequence tables, transcribed for the tests from
//! the standard (§3.2.3 Model Exchange, §4.2.4 Co-Simulation), not from the
//! FMU's own `fmi2_shell::machine`, so the two can be compared.
//!
//! One string per function and interface, one character per state in the
//! standard's column order, restricted to the states an instance of this
//! FMU can be in (start/end, fatal, stepInProgress and stepCanceled are
//! never reached: no asynchronous steps, no fmi2Fatal):
//! - Model Exchange: instantiated, Initialization Mode, Event Mode,
//!   Continuous-Time Mode, terminated, error;
//! - Co-Simulation: instantiated, Initialization Mode, stepComplete,
//!   stepFailed, terminated, error.
//!
//! `x` allowed; a digit: allowed under that footnote; `.` not allowed.
//! Footnote 8 of Model Exchange (fmi2SetTime in Event Mode, 2.0.1+) holds
//! only for a purely discrete-time FMU, which this one is not, so
//! [`allowed`] reads it as not allowed; every other footnote allows the
//! call (for some variables, or with values for debugging only).
#![allow(dead_code)]

/// (function, Model Exchange row, Co-Simulation row).
pub const TABLE: &[(&str, &str, &str)] = &[
    ("fmi2GetTypesPlatform", "xxxxxx", "xxxxxx"),
    ("fmi2GetVersion", "xxxxxx", "xxxxxx"),
    ("fmi2SetDebugLogging", "xxxxxx", "xxxxxx"),
    ("fmi2Instantiate", "......", "......"),
    ("fmi2FreeInstance", "xxxxxx", "xxxxxx"),
    ("fmi2SetupExperiment", "x.....", "x....."),
    ("fmi2EnterInitializationMode", "x.....", "x....."),
    ("fmi2ExitInitializationMode", ".x....", ".x...."),
    ("fmi2Terminate", "..xx..", "..xx.."),
    ("fmi2Reset", "xxxxxx", "xxxxxx"),
    ("fmi2GetReal", ".2xxx7", ".2x8x7"),
    ("fmi2GetInteger", ".2xxx7", ".2x8x7"),
    ("fmi2GetBoolean", ".2xxx7", ".2x8x7"),
    ("fmi2GetString", ".2xxx7", ".2x8x7"),
    ("fmi2SetReal", "1345..", "136..."),
    ("fmi2SetInteger", "134...", "136..."),
    ("fmi2SetBoolean", "134...", "136..."),
    ("fmi2SetString", "134...", "136..."),
    ("fmi2GetFMUstate", "xxxxx7", "xxx8x7"),
    ("fmi2SetFMUstate", "xxxxxx", "xxxxxx"),
    ("fmi2FreeFMUstate", "xxxxxx", "xxxxxx"),
    ("fmi2SerializedFMUstateSize", "xxxxxx", "xxxxxx"),
    ("fmi2SerializeFMUstate", "xxxxxx", "xxxxxx"),
    ("fmi2DeSerializeFMUstate", "xxxxxx", "xxxxxx"),
    ("fmi2GetDirectionalDerivative", ".xxxx7", ".xx8x7"),
    // Model Exchange only.
    ("fmi2EnterEventMode", "..xx..", "......"),
    ("fmi2NewDiscreteStates", "..x...", "......"),
    ("fmi2EnterContinuousTimeMode", "..x...", "......"),
    ("fmi2CompletedIntegratorStep", "...x..", "......"),
    ("fmi2SetTime", "..8x..", "......"),
    ("fmi2SetContinuousStates", "...x..", "......"),
    ("fmi2GetEventIndicators", ".xxxx7", "......"),
    ("fmi2GetContinuousStates", ".xxxx7", "......"),
    ("fmi2GetDerivatives", ".xxxx7", "......"),
    // 2.0.3+: also in Initialization Mode.
    ("fmi2GetNominalsOfContinuousStates", "xxxxx7", "......"),
    // Co-Simulation only.
    ("fmi2SetRealInputDerivatives", "......", "xxx..."),
    ("fmi2GetRealOutputDerivatives", "......", "..x8x7"),
    ("fmi2DoStep", "......", "..x..."),
    // Only in stepInProgress.
    ("fmi2CancelStep", "......", "......"),
    ("fmi2GetStatus", "......", "..xxx."),
    ("fmi2GetRealStatus", "......", "..xxx."),
    ("fmi2GetIntegerStatus", "......", "..xxx."),
    ("fmi2GetBooleanStatus", "......", "..xxx."),
    ("fmi2GetStringStatus", "......", "..xxx."),
];

/// The states of the columns, as this module names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    Initialization,
    /// Model Exchange Event Mode, Co-Simulation stepComplete.
    EventOrStepComplete,
    /// Model Exchange Continuous-Time Mode, Co-Simulation stepFailed.
    ContinuousOrStepFailed,
    Terminated,
    Error,
}

impl State {
    pub const ALL: [State; 6] = [
        State::Instantiated,
        State::Initialization,
        State::EventOrStepComplete,
        State::ContinuousOrStepFailed,
        State::Terminated,
        State::Error,
    ];
}

/// Whether the standard allows `function` in `state` (`me`: Model
/// Exchange, else Co-Simulation). Unknown names panic.
pub fn allowed(function: &str, me: bool, state: State) -> bool {
    let (_, m, c) = TABLE
        .iter()
        .find(|(f, _, _)| *f == function)
        .unwrap_or_else(|| panic!("{function} is not in the table"));
    let row = if me { m } else { c };
    let cell = row.as_bytes()[state as usize];
    match cell {
        b'.' => false,
        b'8' if me => false,
        _ => true,
    }
}
