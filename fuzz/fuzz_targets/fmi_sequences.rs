//! libFuzzer target: the input bytes choose one FMI call sequence of
//! USMContact (interface, calls, hostile values, FMU-state edits); the
//! generator panics, and libFuzzer reports a crash, when a property of
//! `fuzz/generator/mod.rs` is violated. Release build: a call may take at most
//! 1 s of wall time.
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

fn fmu() -> &'static generator::Fmu {
    static FMU: OnceLock<generator::Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        use usm_contact::fmi;
        generator::Fmu {
            api: fmi2_shell::fmi2_functions!(linked_api),
            desc: &usm_contact::model::vars::DESCRIPTION,
            max_step: f64::INFINITY,
            input_derivatives_bounded: true,
            at_bounds_accepted: true,
        }
    })
}

fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
