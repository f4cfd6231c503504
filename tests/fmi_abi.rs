//! Integration tests of USMContact's FMI 2.0 C ABI, driven through the built
//! cdylib (loaded with libloading, functions looked up by name with the
//! fmi-sys function-pointer types), with the importer's logger captured.
//!
//! - `instantiate`: fmi2Instantiate's checks, GUID, NULLs, '%' in strings
//! - `pointers`: NULL/foreign components and arrays, unknown references, types
//! - `state_machine`: calls in the wrong state, Error mode, fmi2Reset
//! - `values`: NaN/±Inf and physically impossible values, nothing clamped
//! - `logging`: categories, fmi2SetDebugLogging
//! - `compliant`: contact_law = 2, the physics' outputs bit for bit, its refusals
//! - `directional`: fmi2GetDirectionalDerivative against differences, its refusals
//! - `dynamics`: Model Exchange (RK4 written here) and Co-Simulation runs
//! - `fmu_state`: Get/Set/Free FMUstate, (de)serialisation, garbage bytes
//! - `parallel`: many instances in threads stay independent
//! - `standard_table`: every function in every state against the standard's
//!   tables (fuzz/standard.rs), every variable against the footnotes
//! - `ranges`: every parameter and input at the ends of its range, the
//!   values that once passed (w2_hat = 1e300) refused
//! - `reliability`: bounded doSteps, non-finite results, FMU-state checks,
//!   the fmusim FreeFMUstate misuse, non-UTF-8 instance names

#[path = "common/fmu_state.rs"]
mod fmu_state_bytes;
#[path = "fmi_abi/harness.rs"]
mod harness;

#[path = "fmi_abi/compliant.rs"]
mod compliant;
#[path = "fmi_abi/derivatives.rs"]
mod derivatives;
#[path = "fmi_abi/directional.rs"]
mod directional;
#[path = "fmi_abi/dynamics.rs"]
mod dynamics;
#[path = "fmi_abi/fmu_state.rs"]
mod fmu_state;
#[path = "fmi_abi/instantiate.rs"]
mod instantiate;
#[path = "fmi_abi/logging.rs"]
mod logging;
#[path = "fmi_abi/parallel.rs"]
mod parallel;
#[path = "fmi_abi/pointers.rs"]
mod pointers;
#[path = "fmi_abi/ranges.rs"]
mod ranges;
#[path = "fmi_abi/reliability.rs"]
mod reliability;
#[path = "../fuzz/standard.rs"]
mod standard;
#[path = "fmi_abi/standard_table.rs"]
mod standard_table;
#[path = "fmi_abi/state_machine.rs"]
mod state_machine;
#[path = "fmi_abi/values.rs"]
mod values;
