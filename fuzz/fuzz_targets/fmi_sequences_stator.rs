//! libFuzzer target: random FMI 2.0 call sequences on USMStator (`fmu.rs`).
#![no_main]

include!("fmu.rs");
fuzz_fmu!(usm_stator, fmi2);
