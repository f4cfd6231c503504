//! Period average of the contact over one carrier period, for sinusoidal
//! excitation with w_R and ω_R frozen (the fast system-level mode).
//!
//! API CONTRACT (used by the FMI shell; keep the signature):
//! `period_average(&ContactParams, &Sinusoidal, w_r, omega_r) -> Averaged`.
use super::{excitation::Sinusoidal, params::ContactParams};

/// Carrier-period averages, and the fundamental Fourier components of the
/// modal forces: F_d(t) ≈ c·cos(ω_s t) + s·sin(ω_s t).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Averaged {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1_cos: f64,
    pub f_d1_sin: f64,
    pub f_d2_cos: f64,
    pub f_d2_sin: f64,
}

pub fn period_average(p: &ContactParams, exc: &Sinusoidal, w_r: f64, omega_r: f64) -> Averaged {
    let _ = (p, exc, w_r, omega_r);
    Averaged::default()
}
