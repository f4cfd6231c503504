//! libFuzzer target: the input bytes choose one FMI call sequence of
//! USMContact (interface, calls, hostile values, FMU-state edits); the
//! generator panics, and libFuzzer reports a crash, when a property of
//! `fuzz/generator.rs` is violated. Release build: a call may take at most
//! 1 s of wall time.
#![no_main]

#[path = "../generator.rs"]
mod generator;
#[path = "../standard.rs"]
mod standard;

use libfuzzer_sys::fuzz_target;
use std::time::Duration;

fuzz_target!(|data: &[u8]| {
    let mut stats = generator::Stats::default();
    let mut src = generator::Bytes::new(data);
    generator::Driver::run(&mut src, 200, Duration::from_secs(1), &mut stats);
    // The slow calls, for the record (pack/fuzz's log): the slowest of a run
    // is the largest of these.
    if stats.max_call > Duration::from_millis(20) {
        eprintln!("slow call: {:?} {}", stats.max_call, stats.max_call_what);
    }
});
