//! The fuzzer's generator (fuzz/generator/mod.rs) as an ordinary test, on
//! USMContact: a few thousand random FMI call sequences from a seeded PRNG,
//! driven through the exported C functions in process, each call checked
//! against the properties listed in the generator (no panic, no non-finite
//! value with fmi2OK, statuses as the standard's table allows, bounded time
//! per call, FMU states that survive their own round trip and refuse bit
//! flips). Seeded: one seed replays its sequence call for call; a run of
//! many seeds in one process need not repeat bit for bit (a freed FMU
//! state's address reused by the allocator changes what the driver keeps:
//! docs/reliability.md). The same through the binary's FMI 3.0 functions
//! (fuzz/generator/fmi3/), from the same seeds.
//! USMStator's run is stator/tests/fuzz_sequences.rs (one FMU crate per
//! binary: both export the same C names).

#[path = "common/fmi_api.rs"]
mod fmi_api;
#[path = "../fuzz/generator/mod.rs"]
mod generator;
#[path = "../fuzz/standard.rs"]
mod standard;

use fmi_api::{linked_api, Api};
use generator::fmi3::{linked_api3, Fmu3};
use generator::{run_seeds, Fmu};
use std::time::Duration;

/// Sequences per run and calls per sequence: about 100 000 calls, a few
/// seconds in a debug build.
const SEQUENCES: u64 = 3000;
/// The FMI 3.0 sequences.
const SEQUENCES3: u64 = 1000;
const CALLS: usize = 40;
/// A hang detector, not a benchmark: generous for an unoptimised build on a
/// loaded machine (the fuzzer holds release builds to 1 s).
const MAX_CALL: Duration = Duration::from_secs(10);

fn usm_contact() -> Fmu {
    use usm_contact::fmi;
    Fmu {
        api: fmi2_shell::fmi2_functions!(linked_api),
        desc: &usm_contact::model::vars::DESCRIPTION,
        max_step: f64::INFINITY,
        input_derivatives_bounded: true,
        at_bounds_accepted: true,
    }
}

/// The same binary's FMI 3.0 functions.
fn usm_contact3() -> Fmu3 {
    use usm_contact::fmi3 as fmi;
    Fmu3 {
        api: fmi2_shell::fmi3_functions!(linked_api3),
        desc: &usm_contact::model::vars::DESCRIPTION,
        max_step: f64::INFINITY,
        at_bounds_accepted: true,
    }
}

#[test]
fn random_call_sequences_keep_the_properties() {
    let stats = run_seeds(&usm_contact(), 0x5eed_0000, SEQUENCES, CALLS, MAX_CALL);
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES);
    // The generator must reach the interesting places, or it tests nothing.
    // USMContact's solver has a work budget per doStep: long stiff steps
    // are discarded (and fmi2LastSuccessfulTime checked).
    assert!(stats.steps_discarded > 0, "no fmi2DoStep was discarded");
    stats.assert_coverage();
    // USMContact interpolates its inputs and gives directional derivatives
    // (canInterpolateInputs, providesDirectionalDerivative).
    assert!(
        stats.overrun_steps > 0,
        "no step carried an input past its bound"
    );
    assert!(stats.extreme_seeds_ok > 0, "no extreme seed answered");
}

/// The long seeded run: `pack/fuzz SECONDS contact` where cargo-fuzz is not
/// installed (`FUZZ_SECONDS=600 cargo test --release --test fuzz_sequences
/// -- --ignored --nocapture long_run`); see `generator::long_run_from_env`.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS contact"]
fn long_run() {
    generator::long_run_from_env(&usm_contact());
}

#[test]
fn random_fmi3_call_sequences_keep_the_properties() {
    let stats = run_seeds(&usm_contact3(), 0x5eed_0000, SEQUENCES3, CALLS, MAX_CALL);
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES3);
    assert!(stats.steps_discarded > 0, "no fmi3DoStep was discarded");
    stats.assert_coverage();
    assert!(stats.extreme_seeds_ok > 0, "no extreme seed answered");
}

/// The long seeded run through FMI 3.0: `pack/fuzz SECONDS contact 3`.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS contact 3"]
fn long_run_fmi3() {
    generator::long_run_from_env(&usm_contact3());
}
