//! The physics of a rotary travelling-wave ultrasonic motor's piezoelectric
//! stator with its two-phase resonant inverter: plain Rust, no FMI, no
//! `unsafe` — the USMStator FMU (crate `usm_stator`, stator/) and any other
//! FMU that needs the stator link it.
//!
//! Two orthogonal bending modes (the sine and cosine modes of the paper's
//! (1), (2)) are modal oscillators driven by the ceramic through a force factor
//! α; each phase's ceramic (clamped capacitance C_p) is fed by a voltage source
//! through the series inductance L of the resonant circuit.
//!
//! - [`instantaneous`]: every carrier period resolved; the contact's modal
//!   forces F_d1, F_d2 enter the modal equations directly.
//! - [`envelope`]: carrier-free phasor model; the contact enters through its
//!   fundamental-harmonic coefficients.
//! - [`exact`]: exact propagation of both over an interval with held inputs
//!   (matrix exponentials), what the FMU's Co-Simulation steps with.
//! - [`outputs`]: what the stator shows at one instant, in either
//!   formulation; [`switching`]: the square wave's switching instants.
//! - [`propagate`]: one Co-Simulation step by [`exact`] and [`ledger`],
//!   its transitions cached.
//! - [`formulated`]: either formulation's state and inputs as one value,
//!   asked for its outputs, stored energy, longest exact step, eigenvalues
//!   and step (an FMU whose user picks the formulation matches once).
//! - [`ledger`]: the integrals of every power over such a step, exact too
//!   (the FMU's integrated energies).
//!
//! Parameters and their derivation: [`params`], docs/stator.md.
#![forbid(unsafe_code)]

pub mod complex;
pub mod envelope;
pub mod estimates;
pub mod exact;
pub mod formulated;
pub mod instantaneous;
pub mod ledger;
pub mod outputs;
pub mod params;
pub mod propagate;
pub mod source;
pub mod stability;
pub mod switching;

pub use params::{PhaseParams, StatorDesign, StatorParams, Waveform};
pub use source::Drive;
