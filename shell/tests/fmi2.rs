//! The shell tested on its own, through the exported C functions of its
//! test model, Dahlquist's equation (tests/dahlquist/): a bug in the shell
//! fails here, not only in a model's tests.
//!
//! - `dynamics`: Model Exchange and Co-Simulation against the closed form
//! - `state_machine`: every function in every state against the standard's
//!   tables (fuzz/standard.rs), and the Set* footnotes per variable
//! - `guards`: NULL component and arrays, wrong lengths, unknown references,
//!   wrong types, out-of-range and non-finite values
//! - `fmu_state`: get/set/free and serialise/deserialise round trips
//! - `logging`: categories, fmi2SetDebugLogging, the function's name
//! - `threads`: separate instances in threads
//! - `misuse`: the shell's misuse cases (docs/reliability.md; foreign pointers, fmusim's
//!   fmi2FreeFMUstate, the stop time, messages, non-finite results)
//!
//! Panics inside a model are tested in tests/faults.rs, with a model of its
//! own (one model exports per test binary).

mod common;
mod dahlquist;

/// The test model's 44 functions under their C names.
pub mod fmi {
    fmi2_shell::export_fmi2!(crate::dahlquist::Dahlquist);
}

/// The exported functions, as an importer sees them.
pub fn api() -> &'static common::Api {
    static API: std::sync::OnceLock<common::Api> = std::sync::OnceLock::new();
    API.get_or_init(|| fmi2_shell::fmi2_functions!(linked_api))
}

use common::linked_api;

#[path = "fmi2/dynamics.rs"]
mod dynamics;
#[path = "fmi2/explicit.rs"]
mod explicit;
#[path = "fmi2/fmu_state.rs"]
mod fmu_state;
#[path = "fmi2/guards.rs"]
mod guards;
#[path = "fmi2/logging.rs"]
mod logging;
#[path = "fmi2/misuse.rs"]
mod misuse;
#[path = "../../fuzz/standard.rs"]
mod standard;
#[path = "fmi2/state_machine.rs"]
mod state_machine;
#[path = "fmi2/threads.rs"]
mod threads;
