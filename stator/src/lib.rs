//! Piezoelectric stator of a rotary travelling-wave ultrasonic motor with its
//! two-phase resonant inverter: plain physics for a companion FMU of the
//! USMContact contact model (Maas, Ide, Grotstollen). No FMI here.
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
//!
//! Parameters and their derivation: [`params`], docs/stator.md.
pub mod complex;
pub mod envelope;
pub mod exact;
pub mod instantaneous;
pub mod params;
pub mod source;

pub use params::{PhaseParams, StatorDesign, StatorParams, Waveform};
pub use source::Drive;
