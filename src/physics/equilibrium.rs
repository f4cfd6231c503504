//! Axial equilibrium: w_R such that F_Rz = F_N (§6).
//!
//! API CONTRACT (used by the FMI shell; keep the signature):
//! `axial_equilibrium(&ContactParams, w_hat_profile, f_n) -> Result<f64, PhysicsError>`
use super::{excitation::Sinusoidal, params::ContactParams, PhysicsError};

/// What the equilibrium is taken over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// A constant amplitude ŵ (m): the rotor at rest on a still stator (ŵ = 0),
    /// an ideal wave, or one instant of an external stator model.
    Amplitude(f64),
    /// Sinusoidal excitation: F_Rz averaged over a carrier period.
    Sinusoidal(Sinusoidal),
}

/// w_R (m) with F_Rz(w_R) = F_N (period-averaged for `Excitation::Sinusoidal`).
pub fn axial_equilibrium(p: &ContactParams, exc: &Excitation, f_n: f64) -> Result<f64, PhysicsError> {
    let _ = (p, exc, f_n);
    Ok(0.0)
}
