//! libFuzzer target: random FMI 2.0 call sequences on USMDrive (`fmu.rs`).
#![no_main]

include!("fmu.rs");
fuzz_fmu!(usm_drive, fmi2);
