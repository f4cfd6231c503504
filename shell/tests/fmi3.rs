//! The shell's FMI 3.0 ABI tested on its own, through the exported C
//! functions of the test model, Dahlquist's equation (tests/dahlquist/):
//!
//! - `state_machine`: the table against the standard's (tests/fmi3/standard.rs),
//!   and calls through the ABI in the modes they are refused in
//! - `guards`: NULL instance and arrays, lengths, types, instantiation
//! - `dynamics`: Model Exchange and Co-Simulation against the closed form
//! - `fmu_state`: round trips that continue bit for bit
//! - `derivatives`: the adjoint is the transpose of the directional
//!   derivative, bit for bit; the dependencies of the description
//! - `intermediate`: the intermediate update callback and early return

mod dahlquist;

/// The test model's FMI 3.0 functions under their C names.
pub mod fmi {
    fmi2_shell::export_fmi3!(crate::dahlquist::Dahlquist);
}

#[path = "fmi3/harness.rs"]
mod harness;
#[path = "fmi3/intermediate.rs"]
mod intermediate;
#[path = "fmi3/standard.rs"]
mod standard;
#[path = "fmi3/tests.rs"]
mod tests;
