//! The FMI 3.0.2 calling sequences, transcribed for the tests from the
//! standard's state descriptions ("Allowed Function Calls" of §2.3 common
//! states, §3.2 Model Exchange, §4.2 Co-Simulation), not from the shell's
//! `fmi3::machine`, so the two can be compared.
//!
//! One string per function and interface, one character per state,
//! restricted to the states an instance of this FMU can be in (no clocks,
//! no structural parameters, no Event Mode in Co-Simulation):
//! - Model Exchange: Instantiated, Initialization Mode, Event Mode,
//!   Continuous-Time Mode, Terminated, Terminated after fmi3Error;
//! - Co-Simulation: Instantiated, Initialization Mode, Step Mode, Step
//!   Mode after a discarded step, Terminated, Terminated after fmi3Error,
//!   Intermediate Update Mode (§4.2.2 "Allowed Function Calls": Get of the
//!   intermediate variables, fmi3GetOutputDerivatives and the variable
//!   dependencies; Set only with intermediateVariableSetRequested, which
//!   this FMU never requests).
//!
//! `x` allowed, `.` not. An fmi3Error sends the FMU to Terminated (§2.3,
//! super state FMU State Setable), so the last column repeats Terminated.
//! The step discarded keeps FMI 2.0's stepFailed rules (read, FMU state,
//! terminate, reset). Get in Instantiated: "get variable start values".

pub const TABLE: &[(&str, &str, &str)] = &[
    ("fmi3GetVersion", "......", "......."),
    ("fmi3SetDebugLogging", "xxxxxx", "xxxxxx."),
    ("fmi3InstantiateModelExchange", "......", "......."),
    ("fmi3InstantiateCoSimulation", "......", "......."),
    ("fmi3InstantiateScheduledExecution", "......", "......."),
    ("fmi3FreeInstance", "xxxxxx", "xxxxxx."),
    ("fmi3EnterInitializationMode", "x.....", "x......"),
    ("fmi3ExitInitializationMode", ".x....", ".x....."),
    ("fmi3EnterEventMode", "...x..", "......."),
    ("fmi3Terminate", "..xx..", "..xx..."),
    ("fmi3Reset", "xxxxxx", "xxxxxx."),
    ("fmi3GetFloat32", "xxxxxx", "xxxxxxx"),
    ("fmi3GetFloat64", "xxxxxx", "xxxxxxx"),
    ("fmi3GetInt8", "xxxxxx", "xxxxxxx"),
    ("fmi3GetUInt8", "xxxxxx", "xxxxxxx"),
    ("fmi3GetInt16", "xxxxxx", "xxxxxxx"),
    ("fmi3GetUInt16", "xxxxxx", "xxxxxxx"),
    ("fmi3GetInt32", "xxxxxx", "xxxxxxx"),
    ("fmi3GetUInt32", "xxxxxx", "xxxxxxx"),
    ("fmi3GetInt64", "xxxxxx", "xxxxxxx"),
    ("fmi3GetUInt64", "xxxxxx", "xxxxxxx"),
    ("fmi3GetBoolean", "xxxxxx", "xxxxxxx"),
    ("fmi3GetString", "xxxxxx", "xxxxxxx"),
    ("fmi3GetBinary", "xxxxxx", "xxxxxxx"),
    ("fmi3GetClock", "xxxxxx", "xxxxxxx"),
    ("fmi3SetFloat32", "xxxx..", "xxx...."),
    ("fmi3SetFloat64", "xxxx..", "xxx...."),
    ("fmi3SetInt8", "xxx...", "xxx...."),
    ("fmi3SetUInt8", "xxx...", "xxx...."),
    ("fmi3SetInt16", "xxx...", "xxx...."),
    ("fmi3SetUInt16", "xxx...", "xxx...."),
    ("fmi3SetInt32", "xxx...", "xxx...."),
    ("fmi3SetUInt32", "xxx...", "xxx...."),
    ("fmi3SetInt64", "xxx...", "xxx...."),
    ("fmi3SetUInt64", "xxx...", "xxx...."),
    ("fmi3SetBoolean", "xxx...", "xxx...."),
    ("fmi3SetString", "xxx...", "xxx...."),
    ("fmi3SetBinary", "xxx...", "xxx...."),
    ("fmi3SetClock", "xxx...", "xxx...."),
    ("fmi3GetNumberOfVariableDependencies", "xxxxxx", "xxxxxxx"),
    ("fmi3GetVariableDependencies", "xxxxxx", "xxxxxxx"),
    ("fmi3GetFMUState", "xxxxxx", "xxxxxx."),
    ("fmi3SetFMUState", "xxxxxx", "xxxxxx."),
    ("fmi3FreeFMUState", "xxxxxx", "xxxxxx."),
    ("fmi3SerializedFMUStateSize", "xxxxxx", "xxxxxx."),
    ("fmi3SerializeFMUState", "xxxxxx", "xxxxxx."),
    ("fmi3DeserializeFMUState", "xxxxxx", "xxxxxx."),
    ("fmi3GetDirectionalDerivative", ".xxxxx", ".xxxxx."),
    ("fmi3GetAdjointDerivative", ".xxxxx", ".xxxxx."),
    ("fmi3EnterConfigurationMode", "......", "......."),
    ("fmi3ExitConfigurationMode", "......", "......."),
    ("fmi3GetIntervalDecimal", "......", "......."),
    ("fmi3GetIntervalFraction", "......", "......."),
    ("fmi3GetShiftDecimal", "......", "......."),
    ("fmi3GetShiftFraction", "......", "......."),
    ("fmi3SetIntervalDecimal", "......", "......."),
    ("fmi3SetIntervalFraction", "......", "......."),
    ("fmi3SetShiftDecimal", "......", "......."),
    ("fmi3SetShiftFraction", "......", "......."),
    // Model Exchange only.
    ("fmi3EvaluateDiscreteStates", "..xx..", "......."),
    ("fmi3UpdateDiscreteStates", "..x...", "......."),
    ("fmi3EnterContinuousTimeMode", "..x...", "......."),
    ("fmi3CompletedIntegratorStep", "...x..", "......."),
    ("fmi3SetTime", "...x..", "......."),
    ("fmi3SetContinuousStates", "...x..", "......."),
    ("fmi3GetContinuousStateDerivatives", ".xxxxx", "......."),
    ("fmi3GetEventIndicators", ".xxxxx", "......."),
    ("fmi3GetContinuousStates", ".xxxxx", "......."),
    ("fmi3GetNominalsOfContinuousStates", "xxxxxx", "......."),
    ("fmi3GetNumberOfEventIndicators", "xxxxxx", "......."),
    ("fmi3GetNumberOfContinuousStates", "xxxxxx", "......."),
    // Co-Simulation only.
    ("fmi3EnterStepMode", "......", "......."),
    ("fmi3GetOutputDerivatives", "......", "..xxxxx"),
    ("fmi3DoStep", "......", "..x...."),
    ("fmi3ActivateModelPartition", "......", "......."),
];
