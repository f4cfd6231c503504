//! libFuzzer target: random FMI 3.0 call sequences on USMContact (`fmu.rs`).
#![no_main]

include!("fmu.rs");
fuzz_fmu!(usm_contact, fmi3);
