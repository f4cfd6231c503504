// What every fuzz target shares, included by each (`include!("fmu.rs")`):
// the generator with the modules it reads, and `fuzz_fmu!(CRATE, fmi2|fmi3)`,
// the target of one FMU crate through one FMI version (one FMU crate per
// binary: they export the same C names). The input bytes choose one call
// sequence (instance, calls, hostile values, FMU-state edits); a violated
// property of `fuzz/generator/mod.rs` panics, which libFuzzer reports as a
// crash. Release build: a call may take at most 1 s of wall time. Every
// step length is asked for (the FMUs bound a doStep's work and end a step
// too long in Discard); `FUZZ_MAX_STEP=0.01` cuts the steps, e.g. to compare.

#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;
#[path = "../generator/mod.rs"]
mod generator;
#[path = "../standard.rs"]
mod standard;

/// `FUZZ_MAX_STEP`, or every step length.
fn max_step() -> f64 {
    std::env::var("FUZZ_MAX_STEP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(f64::INFINITY)
}

/// The libFuzzer target of FMU crate `$fmu` through FMI 2.0 or 3.0.
macro_rules! fuzz_fmu {
    ($fmu:ident, fmi2) => {
        fn fmu() -> &'static generator::Fmu {
            static FMU: std::sync::OnceLock<generator::Fmu> = std::sync::OnceLock::new();
            FMU.get_or_init(|| {
                use fmi_api::{linked_api, Api};
                use $fmu::fmi;
                generator::Fmu {
                    api: fmi2_shell::fmi2_functions!(linked_api),
                    desc: &$fmu::model::vars::DESCRIPTION,
                    max_step: max_step(),
                    input_derivatives_bounded: true,
                    at_bounds_accepted: true,
                }
            })
        }
        libfuzzer_sys::fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
    };
    ($fmu:ident, fmi3) => {
        fn fmu() -> &'static generator::fmi3::Fmu3 {
            static FMU: std::sync::OnceLock<generator::fmi3::Fmu3> = std::sync::OnceLock::new();
            FMU.get_or_init(|| {
                use generator::fmi3::linked_api3;
                use $fmu::fmi3 as fmi;
                generator::fmi3::Fmu3 {
                    api: fmi2_shell::fmi3_functions!(linked_api3),
                    desc: &$fmu::model::vars::DESCRIPTION,
                    max_step: max_step(),
                    at_bounds_accepted: true,
                }
            })
        }
        libfuzzer_sys::fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
    };
}
