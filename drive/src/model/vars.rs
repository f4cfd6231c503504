//! The variable table of drive/modelDescription.xml, generated at build
//! time by `fmi2_codegen` (see build.rs): `Var`, the state and derivative
//! indices, the nominals, the GUID and the shell's `DESCRIPTION`.
#![forbid(unsafe_code)]
#![allow(clippy::approx_constant)] // start values written as in modelDescription.xml

include!(concat!(env!("OUT_DIR"), "/variables.rs"));
