//! libFuzzer target: as `fmi3_sequences.rs`, on USMDrive's FMI 3.0
//! functions, every step length (`FUZZ_MAX_STEP=0.01` cuts them).
#![no_main]

#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;
#[path = "../generator/mod.rs"]
mod generator;
#[path = "../standard.rs"]
mod standard;

use generator::fmi3::{linked_api3, Fmu3};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

fn fmu() -> &'static Fmu3 {
    static FMU: OnceLock<Fmu3> = OnceLock::new();
    FMU.get_or_init(|| {
        use usm_drive::fmi3 as fmi;
        let max_step = std::env::var("FUZZ_MAX_STEP")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::INFINITY);
        Fmu3 {
            api: fmi2_shell::fmi3_functions!(linked_api3),
            desc: &usm_drive::model::vars::DESCRIPTION,
            max_step,
            at_bounds_accepted: true,
        }
    })
}

fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
