//! The states the compliant layer's tests share: the excitation at the
//! project's defaults, its axial equilibrium, and the reference's
//! resolution and layer stiffnesses per build.
#![allow(dead_code)] // each test binary uses its part
use usm_contact_physics::{axial_equilibrium, ContactParams, Excitation, Sinusoidal};

/// Mode 1's amplitude and the carrier frequency of the defaults.
pub const W: f64 = 0.98e-6;
pub const F_S: f64 = 45e3;

/// Coarse reference resolution (elements; steps per period 3 more, so that
/// at ω_R = 0 the elements do not all sample the same phases).
pub fn base() -> usize {
    if cfg!(debug_assertions) {
        300
    } else {
        1000
    }
}

/// The layer stiffnesses (c_T/c_N) of the accuracy tables: the three of
/// docs/contact-model.md §11.4 in release, the middle one in debug builds (the
/// reference is slow there).
pub fn ratios() -> &'static [f64] {
    if cfg!(debug_assertions) {
        &[0.3]
    } else {
        &[1.0, 0.3, 0.1]
    }
}

/// The sinusoidal excitation with mode 2's amplitude `w2` and phase `phi_m`.
pub fn exc(w2: f64, phi_m: f64) -> Sinusoidal {
    Sinusoidal {
        w1_hat: W,
        w2_hat: w2,
        phi_m,
        f_s: F_S,
    }
}

/// The axial equilibrium w_R under `f_n`.
pub fn w_r_at(p: &ContactParams, e: &Sinusoidal, f_n: f64) -> f64 {
    axial_equilibrium(p, &Excitation::Sinusoidal(*e), f_n).unwrap()
}
