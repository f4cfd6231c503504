//! Sinusoidal excitation of the two modes (§7).
use super::contact::ModalMotion;
use serde::{Deserialize, Serialize};

/// w1 = ŵ1 sin(ω_s t), w2 = ŵ2 sin(ω_s t + φm), ω_s = 2π f_s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sinusoidal {
    /// ŵ1, amplitude of the sine mode, m.
    pub w1_hat: f64,
    /// ŵ2, amplitude of the cosine mode, m.
    pub w2_hat: f64,
    /// φm, temporal phase of mode 2 against mode 1, rad.
    pub phi_m: f64,
    /// f_s, feeding frequency, Hz.
    pub f_s: f64,
}

impl Sinusoidal {
    /// ω_s = 2π f_s, rad/s.
    #[inline]
    pub fn omega_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.f_s
    }

    /// Modal motion at time t, s.
    #[inline]
    pub fn at(&self, t: f64) -> ModalMotion {
        let ws = self.omega_s();
        let (s1, c1) = (ws * t).sin_cos();
        let (s2, c2) = (ws * t + self.phi_m).sin_cos();
        ModalMotion {
            w1: self.w1_hat * s1,
            w2: self.w2_hat * s2,
            w1_dot: self.w1_hat * ws * c1,
            w2_dot: self.w2_hat * ws * c2,
        }
    }

    /// Ideal wave: equal amplitudes and |φm| = 90°, so ŵ, ψ and the contact are
    /// constant in time.
    pub fn is_ideal(&self) -> bool {
        let half_pi = std::f64::consts::FRAC_PI_2;
        self.w1_hat == self.w2_hat && ((self.phi_m.abs() - half_pi).abs() <= 1e-12)
    }
}
