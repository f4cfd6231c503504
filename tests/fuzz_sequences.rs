//! The fuzzer's generator (fuzz/generator.rs) as an ordinary test: a few
//! thousand random FMI call sequences from a seeded PRNG, driven through the
//! exported C functions in process, each call checked against the
//! properties listed in the generator (no panic, no non-finite value with
//! fmi2OK, statuses as the standard's table allows, bounded time per call,
//! FMU states that survive their own round trip and refuse bit flips).
//! Deterministic: the same seeds give the same sequences.

#[path = "../fuzz/generator.rs"]
mod generator;
#[path = "../fuzz/standard.rs"]
mod standard;

use generator::{Driver, Prng, Stats};
use std::time::Duration;

/// Sequences per run and calls per sequence: about 100 000 calls, a few
/// seconds in a debug build.
const SEQUENCES: u64 = 3000;
const CALLS: usize = 40;
/// A hang detector, not a benchmark: generous for an unoptimised build on a
/// loaded machine (the fuzzer holds release builds to 1 s).
const MAX_CALL: Duration = Duration::from_secs(10);

#[test]
fn random_call_sequences_keep_the_properties() {
    let mut stats = Stats::default();
    for seed in 0..SEQUENCES {
        let mut src = Prng::new(0x5eed_0000 + seed, 1 << 16);
        Driver::run(&mut src, CALLS, MAX_CALL, &mut stats);
    }
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES);
    // The generator must reach the interesting places, or it tests nothing.
    assert!(stats.discards > 0, "no fmi2Discard was provoked");
    assert!(stats.refused_by_table > 0, "no call outside the table");
    assert!(stats.bit_flips_refused > 0, "no bit flip tried");
    assert!(
        stats.edits_accepted + stats.edits_refused > 0,
        "no hand-edited state tried"
    );
}
