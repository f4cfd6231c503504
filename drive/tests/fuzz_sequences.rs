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
use generator::{run_seeds, Fmu};
use std::time::Duration;

/// Fewer than the other FMUs' 3000 (the new tests together stay near 40 s in a
/// debug build): a step of formulation 1 beyond 0.45 ms
/// spends the solver's whole work budget (20 000 attempts, seconds in a
/// debug build) before its fmi2Discard.
const SEQUENCES: u64 = 200;
const CALLS: usize = 40;
/// A hang detector, not a benchmark.
const MAX_CALL: Duration = Duration::from_secs(20);
/// Steps are cut to 1 ms to keep a debug build's run short; the long run
/// takes every length.
const MAX_STEP: f64 = 1e-3;

fn usm_drive(max_step: f64) -> Fmu {
    use usm_drive::fmi;
    Fmu {
        api: fmi2_shell::fmi2_functions!(linked_api),
        desc: &usm_drive::model::vars::DESCRIPTION,
        max_step,
        input_derivatives_bounded: false,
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

/// The long seeded run (`FUZZ_SECONDS=600 cargo test --release -p usm_drive
/// --test fuzz_sequences -- --ignored --nocapture long_run`), every step
/// length; see `generator::long_run_from_env`.
#[test]
#[ignore = "a long run"]
fn long_run() {
    generator::long_run_from_env(&usm_drive(f64::INFINITY));
}
