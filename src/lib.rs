//! USMContact: the stator/rotor interface of rotary travelling-wave
//! ultrasonic motors (Maas, Ide, Grotstollen) as an FMI 2.0 FMU.
//!
//! Three rooms, kept apart:
//! - [`physics`]: contact mechanics, excitation, rotor dynamics — plain Rust;
//! - [`solver`]: the adaptive integrator Co-Simulation runs on;
//! - [`fmi`]: the FMI 2.0 C ABI, state machine, value references, logging —
//!   the only module with `unsafe`.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod fmi;
pub mod physics;
pub mod solver;
