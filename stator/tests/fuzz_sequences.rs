//! The fuzzer's generator (../fuzz/generator/mod.rs) on USMStator: random FMI
//! call sequences from a seeded PRNG through the exported C functions in
//! process, with the properties and the seeds of USMContact's run
//! (../tests/fuzz_sequences.rs): no panic, no non-finite value with fmi2OK,
//! statuses as the standard's table allows, bounded time per call, FMU
//! states that survive their own round trip and refuse bit flips and
//! hand edits that break an invariant. Its own test binary: USMStator and
//! USMContact export the same C names, so one binary links one of them.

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

/// As USMContact's run: about 100 000 calls.
const SEQUENCES: u64 = 3000;
/// The FMI 3.0 sequences.
const SEQUENCES3: u64 = 1000;
const CALLS: usize = 40;
/// A hang detector, not a benchmark (the fuzzer holds release builds to 1 s).
const MAX_CALL: Duration = Duration::from_secs(10);

/// Every step length is tried: the generator's first run (with no limit
/// in the model) found fmi2DoStep(1e-5, 292) taking 76 s in a debug build,
/// since the square wave's doStep walks every switching instant; the model
/// now refuses steps beyond `usm_stator::model::MAX_SWITCHINGS` half
/// periods with fmi2Discard (`a_long_square_wave_step_returns_in_bounded_time`).
/// Steps are cut to 0.1 s here only to keep a debug build's run short (a
/// step of the whole budget takes a second there); the fuzz target takes
/// every length.
const MAX_STEP: f64 = 0.1;

fn usm_stator() -> Fmu {
    usm_stator_cut_to(MAX_STEP)
}

fn usm_stator_cut_to(max_step: f64) -> Fmu {
    use usm_stator::fmi;
    Fmu {
        api: fmi2_shell::fmi2_functions!(linked_api),
        desc: &usm_stator::model::vars::DESCRIPTION,
        max_step,
        input_derivatives_bounded: true,
        at_bounds_accepted: true,
    }
}

/// The same binary's FMI 3.0 functions, steps cut as [`usm_stator_cut_to`].
fn usm_stator3(max_step: f64) -> Fmu3 {
    use usm_stator::fmi3 as fmi;
    Fmu3 {
        api: fmi2_shell::fmi3_functions!(linked_api3),
        desc: &usm_stator::model::vars::DESCRIPTION,
        max_step,
        at_bounds_accepted: true,
    }
}

#[test]
fn random_call_sequences_keep_the_properties() {
    let stats = run_seeds(&usm_stator(), 0x5eed_0000, SEQUENCES, CALLS, MAX_CALL);
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES);
    // The generator must reach the interesting places, or it tests nothing.
    // USMStator's Co-Simulation step is an exact propagation with the
    // inputs held (matrix exponentials): it discards only square-wave steps
    // beyond its switching budget, and long steps must succeed.
    stats.assert_coverage();
}

/// USMContact's property for USMStator: a doStep returns in bounded time.
/// The square wave at f_s = 1 MHz over a 1000 s step would walk 2·10⁹
/// switching instants per phase: refused with fmi2Discard before any work,
/// the time where it was (fmi2LastSuccessfulTime), and a step within the
/// budget then succeeds from there.
#[test]
fn a_long_square_wave_step_returns_in_bounded_time() {
    use fmi2_shell::fmi2::*;
    let fmu = usm_stator();
    let a = &fmu.api;
    let f_s = fmu
        .desc
        .variables
        .iter()
        .position(|v| v.name == "f_s")
        .expect("f_s") as u32;
    let cb = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(fmu.desc.guid).expect("GUID");
    // SAFETY: valid strings and callbacks that outlive the instance.
    let c = unsafe {
        (a.fmi2Instantiate)(
            c"budget".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            c"".as_ptr(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    // SAFETY: our live instance and one-element arrays.
    unsafe {
        assert_eq!((a.fmi2SetReal)(c, &f_s, 1, &1e6), fmi2Status_fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(c), fmi2Status_fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(c), fmi2Status_fmi2OK);
    }
    // exactly the budget, at 1 MHz
    let h = usm_stator::model::MAX_SWITCHINGS / 2e6;
    // SAFETY: our live instance.
    let within = unsafe { (a.fmi2DoStep)(c, 0.0, h, 1) };
    let t = std::time::Instant::now();
    // SAFETY: our live instance.
    let s = unsafe { (a.fmi2DoStep)(c, h, 1e3, 1) };
    let dt = t.elapsed();
    let mut last = f64::NAN;
    // SAFETY: our live instance and a valid out pointer.
    let q = unsafe { (a.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) };
    // SAFETY: our live instance.
    unsafe { (a.fmi2FreeInstance)(c) };
    assert_eq!(within, fmi2Status_fmi2OK, "a step of exactly the budget");
    assert_eq!(
        s, fmi2Status_fmi2Discard,
        "fmi2DoStep(h, 1000 s) returned {s}"
    );
    assert!(dt < MAX_CALL, "a 1000 s step took {dt:?}");
    assert_eq!((q, last), (fmi2Status_fmi2OK, h));
}

/// The long seeded run: `pack/fuzz SECONDS stator` where cargo-fuzz is not
/// installed (`FUZZ_SECONDS=600 cargo test --release -p usm_stator --test
/// fuzz_sequences -- --ignored --nocapture long_run`), every step length
/// as in the fuzz target; see `generator::long_run_from_env`.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS stator"]
fn long_run() {
    generator::long_run_from_env(&usm_stator_cut_to(f64::INFINITY));
}

#[test]
fn random_fmi3_call_sequences_keep_the_properties() {
    let fmu = usm_stator3(MAX_STEP);
    let stats = run_seeds(&fmu, 0x5eed_0000, SEQUENCES3, CALLS, MAX_CALL);
    eprintln!("{stats:#?}");
    assert_eq!(stats.sequences, SEQUENCES3);
    stats.assert_coverage();
}

/// The long seeded run through FMI 3.0: `pack/fuzz SECONDS stator 3`,
/// every step length.
#[test]
#[ignore = "a long run: pack/fuzz SECONDS stator 3"]
fn long_run_fmi3() {
    generator::long_run_from_env(&usm_stator3(f64::INFINITY));
}
