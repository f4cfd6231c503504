//! libFuzzer target: as `fmi_sequences.rs`, through USMContact's FMI 3.0
//! functions (the same binary exports fmi2* and fmi3*): the input bytes
//! choose one fmi3 call sequence; a violated property of
//! `fuzz/generator/fmi3/mod.rs` is a crash. Release build: a call may take
//! at most 1 s of wall time.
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
        use usm_contact::fmi3 as fmi;
        Fmu3 {
            api: fmi2_shell::fmi3_functions!(linked_api3),
            desc: &usm_contact::model::vars::DESCRIPTION,
            max_step: f64::INFINITY,
            at_bounds_accepted: true,
        }
    })
}

fuzz_target!(|data: &[u8]| generator::fuzz_one(fmu(), data));
