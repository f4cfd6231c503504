//! The runs: the seeded one of `cargo test`, the long seeded one of
//! `pack/fuzz`, and one libFuzzer input.

use std::time::{Duration, Instant};

use super::{Bytes, Driver, Fmi, Prng, Stats};

/// The deterministic tests' run: `sequences` sequences of at most `calls`
/// calls each, from the seeds `seed0..seed0 + sequences`.
pub fn run_seeds<F: Fmi>(
    fmu: &F,
    seed0: u64,
    sequences: u64,
    calls: usize,
    max_call: Duration,
) -> Stats {
    let mut stats = Stats::default();
    for seed in seed0..seed0 + sequences {
        let mut src = Prng::new(seed, 1 << 16);
        Driver::run(fmu, &mut src, calls, max_call, &mut stats);
    }
    stats
}

/// What a long seeded run found: the run's counts and, per property
/// violated, its first line, how often, and the first seed (replay it with
/// `run_seeds(fmu, seed, 1, calls, ..)`, which panics with the sequence).
#[derive(Debug, Default)]
pub struct LongRun {
    pub stats: Stats,
    pub findings: std::collections::BTreeMap<String, (u64, u64)>,
}

/// The seeded runner for a long run (where cargo-fuzz is not installed):
/// sequences from the seeds `seed0, seed0 + 1, ...` for `duration` of wall
/// time, a violated property recorded (its message, the seed) and the run
/// going on with the next seed.
pub fn run_for<F: Fmi>(
    fmu: &F,
    seed0: u64,
    duration: Duration,
    calls: usize,
    max_call: Duration,
) -> LongRun {
    let mut run = LongRun::default();
    let start = Instant::now();
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut seed = seed0;
    while start.elapsed() < duration {
        // A copy: a sequence that panics takes its copy with it, and the
        // run's counts so far stay (they were all lost before).
        let mut stats = run.stats.clone();
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let mut src = Prng::new(seed, 1 << 16);
            Driver::run(fmu, &mut src, calls, max_call, &mut stats);
            stats
        }));
        match caught {
            Ok(s) => run.stats = s,
            Err(payload) => {
                let msg = payload
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                let first = msg.lines().next().unwrap_or("").to_string();
                run.findings.entry(first).or_insert((0, seed)).0 += 1;
                // The sequence's own counts are lost with it; count the sequence.
                run.stats.sequences += 1;
            }
        }
        seed += 1;
    }
    std::panic::set_hook(hook);
    run
}

/// The long seeded run of `pack/fuzz SECONDS FMU` (an ignored test of
/// each FMU, in release where cargo-fuzz is not installed): `FUZZ_SECONDS` of wall time (default 600) from
/// the seed `FUZZ_SEED0` (default 0x10_0000, past the seeds of the short
/// run), 200 calls per sequence; prints the counts and the findings, then
/// fails if there was one. `FUZZ_REPLAY=seed` replays one sequence instead
/// and panics with its calls if it violates a property (`FUZZ_TRACE=1`
/// prints the calls of every sequence, violating or not).
pub fn long_run_from_env<F: Fmi>(fmu: &F) {
    let var = |k: &str| std::env::var(k).ok().and_then(|s| s.parse::<u64>().ok());
    // 1 s per call as the fuzz targets (release); an unoptimised build
    // gets 10 s, as the short seeded run; FUZZ_MAX_CALL_S overrides.
    let default_max = if cfg!(debug_assertions) { 10 } else { 1 };
    let max_call = Duration::from_secs(var("FUZZ_MAX_CALL_S").unwrap_or(default_max));
    if let Some(seed) = var("FUZZ_REPLAY") {
        let stats = run_seeds(fmu, seed, 1, 200, max_call);
        eprintln!("seed {seed} replayed: no property violated\n{stats:#?}");
        return;
    }
    let (seconds, seed0) = (
        var("FUZZ_SECONDS").unwrap_or(600),
        var("FUZZ_SEED0").unwrap_or(0x10_0000),
    );
    let run = run_for(fmu, seed0, Duration::from_secs(seconds), 200, max_call);
    eprintln!(
        "{} for {seconds} s from seed {seed0}:\n{:#?}",
        label(fmu),
        run.stats
    );
    eprintln!(
        "{}: sequences {}, calls {}, findings {} (distinct {})",
        label(fmu),
        run.stats.sequences,
        run.stats.calls,
        run.findings.values().map(|f| f.0).sum::<u64>(),
        run.findings.len()
    );
    for (what, (n, seed)) in &run.findings {
        eprintln!("  {n} x {what}\n    replay: FUZZ_REPLAY={seed}");
    }
    assert!(
        run.findings.is_empty(),
        "the long run found {} violations",
        run.findings.len()
    );
}

/// One libFuzzer input: one sequence of at most 200 calls, each held to
/// 1 s (a release build); the slow calls are printed for the record
/// (pack/fuzz's log: the slowest of a run is the largest of these).
pub fn fuzz_one<F: Fmi>(fmu: &F, data: &[u8]) {
    let mut stats = Stats::default();
    let mut src = Bytes::new(data);
    Driver::run(fmu, &mut src, 200, Duration::from_secs(1), &mut stats);
    if stats.max_call > Duration::from_millis(20) {
        eprintln!("slow call: {:?} {}", stats.max_call, stats.max_call_what);
    }
}

/// The model and the FMI version, for the reports.
fn label<F: Fmi>(fmu: &F) -> String {
    format!("{} {}", fmu.desc().model_name, F::VERSION)
}
