//! libFuzzer target: as `fmi_sequences.rs`, on USMDrive (the third
//! FMU on the same shell): the input bytes choose one FMI call sequence; a
//! violated property of `fuzz/generator/mod.rs` is a crash. Release build: a
//! call may take at most 1 s of wall time.
#![no_main]

#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;
#[path = "../generator/mod.rs"]
mod generator;
#[path = "../standard.rs"]
mod standard;

use fmi_api::{linked_api, Api};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

/// USMDrive under the same generator as USMContact, every step length
/// (the solver's work budget ends a step too long for formulation 1 in
/// fmi2Discard); `FUZZ_MAX_STEP=0.001` cuts the steps, e.g. to compare.
fn fmu() -> &'static generator::Fmu {
    static FMU: OnceLock<generator::Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        use usm_drive::fmi;
        let max_step = std::env::var("FUZZ_MAX_STEP")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::INFINITY);
        generator::Fmu {
            api: fmi2_shell::fmi2_functions!(linked_api),
            desc: &usm_drive::model::vars::DESCRIPTION,
            max_step,
            input_derivatives_bounded: true,
            at_bounds_accepted: true,
        }
    })
}

fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
