//! The fuzzer's generator (../../fuzz/generator/mod.rs) on USMDrive: random
//! FMI call sequences from a seeded PRNG through the exported C functions in
//! process, with the properties of USMContact's and USMStator's runs: no
//! panic, no non-finite value with fmi2OK, statuses as the standard's table
//! allows, bounded time per call, FMU states that survive their own round
//! trip and refuse bit flips and hand edits that break an invariant. Its own
//! test binary (the FMUs export the same C names).

#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;
#[path = "../../fuzz/generator/mod.rs"]
mod generator;
#[path = "../../fuzz/standard.rs"]
mod standard;

use fmi_api::{linked_api, Api};
use generator::fmi3::{linked_api3, Fmu3};
use generator::{run_seeds, Fmu};
use std::time::Duration;

/// Fewer than the other FMUs' 3000 (the new tests together stay near 40 s in a
/// debug build): a step of formulation 1 beyond 0.45 ms
/// spends the solver's whole work budget (20 000 attempts, seconds in a
/// debug build) before its fmi2Discard.
const SEQUENCES: u64 = 200;
/// The FMI 3.0 sequences, as few for the same reason.
const SEQUENCES3: u64 = 100;
const CALLS: usize = 40;
/// A hang detector, not a benchmark.
const MAX_CALL: Duration = Duration::from_secs(20);
/// Steps of up to 1 ms, as the other FMUs': a doStep's work is bounded by
/// what it costs (`usm_drive_physics::step::WORK_BUDGET`, docs/reliability.md,
/// "Bounded doStep"), so the fuzzer's far-off stators (phase 2's C_p = 1e-5 F, whose 1 ms
/// envelope step took 2.1 s in release before,
/// `cargo run --release -p usm_drive_physics --example hostile_step`) end
/// in fmi2Discard within the budget. The long run (`pack/fuzz SECONDS
/// drive`) takes every length.
const MAX_STEP: f64 = 1e-3;

fn usm_drive(max_step: f64) -> Fmu {
    use usm_drive::fmi;
    Fmu {
        api: fmi2_shell::fmi2_functions!(linked_api),
        desc: &usm_drive::model::vars::DESCRIPTION,
        max_step,
        input_derivatives_bounded: true,
        at_bounds_accepted: true,
    }
}

/// The same binary's FMI 3.0 functions, steps cut as [`usm_drive`].
fn usm_drive3(max_step: f64) -> Fmu3 {
    use usm_drive::fmi3 as fmi;
    Fmu3 {
        api: fmi2_shell::fmi3_functions!(linked_api3),
        desc: &usm_drive::model::vars::DESCRIPTION,
        max_step,
        at_bounds_accepted: true,
    }
}

#[test]
fn random_call_sequences_keep_the_properties() {
    let stats = run_seeds(
        &usm_drive(MAX_STEP),
        0x5eed_0000,
        SEQUENCES,
        CALLS,
        MAX_CALL,
    );
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES);
}

/// The long seeded run: `pack/fuzz SECONDS drive` (`FUZZ_SEEDED=1` where
/// cargo-fuzz is installed), every step length; see
/// `generator::long_run_from_env`.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS drive"]
fn long_run() {
    generator::long_run_from_env(&usm_drive(f64::INFINITY));
}

#[test]
fn random_fmi3_call_sequences_keep_the_properties() {
    let fmu = usm_drive3(MAX_STEP);
    let stats = run_seeds(&fmu, 0x5eed_0000, SEQUENCES3, CALLS, MAX_CALL);
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES3);
}

/// The long seeded run through FMI 3.0: `pack/fuzz SECONDS drive 3`,
/// every step length.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS drive 3"]
fn long_run_fmi3() {
    generator::long_run_from_env(&usm_drive3(f64::INFINITY));
}
