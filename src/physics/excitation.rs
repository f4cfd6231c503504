//! Sinusoidal excitation of the two modes (docs/contact-model.md §7).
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
        self.carrier().at(t)
    }

    /// The same excitation prepared for many instants.
    pub fn carrier(&self) -> Carrier {
        let (sin_phi, cos_phi) = self.phi_m.sin_cos();
        Carrier {
            w1_hat: self.w1_hat,
            w2_hat: self.w2_hat,
            omega_s: self.omega_s(),
            sin_phi,
            cos_phi,
        }
    }

    /// Ideal wave: equal amplitudes and |φm| = 90°, so ŵ, ψ and the contact are
    /// constant in time.
    pub fn is_ideal(&self) -> bool {
        let half_pi = std::f64::consts::FRAC_PI_2;
        self.w1_hat == self.w2_hat && ((self.phi_m.abs() - half_pi).abs() <= 1e-12)
    }
}

/// A [`Sinusoidal`] excitation with its phase rotation by φm precomputed:
/// one `sin_cos` per instant instead of two, in the solver's hot path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Carrier {
    w1_hat: f64,
    w2_hat: f64,
    omega_s: f64,
    sin_phi: f64,
    cos_phi: f64,
}

impl Carrier {
    /// Modal motion at time t, s: sin(ω_s t + φm) and cos(ω_s t + φm) by
    /// the addition theorems.
    #[inline]
    pub fn at(&self, t: f64) -> ModalMotion {
        let ws = self.omega_s;
        let (s1, c1) = (ws * t).sin_cos();
        let s2 = s1 * self.cos_phi + c1 * self.sin_phi;
        let c2 = c1 * self.cos_phi - s1 * self.sin_phi;
        ModalMotion {
            w1: self.w1_hat * s1,
            w2: self.w2_hat * s2,
            w1_dot: self.w1_hat * ws * c1,
            w2_dot: self.w2_hat * ws * c2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn carrier_is_the_excitation_of_section_7() {
        let e = Sinusoidal {
            w1_hat: 0.98e-6,
            w2_hat: 0.7e-6,
            phi_m: -1.1,
            f_s: 45e3,
        };
        let ws = e.omega_s();
        for k in 0..100 {
            let t = k as f64 * 1.37e-6;
            let m = e.at(t);
            let want = [
                e.w1_hat * (ws * t).sin(),
                e.w2_hat * (ws * t + e.phi_m).sin(),
                e.w1_hat * ws * (ws * t).cos(),
                e.w2_hat * ws * (ws * t + e.phi_m).cos(),
            ];
            for (got, want, scale) in [
                (m.w1, want[0], e.w1_hat),
                (m.w2, want[1], e.w2_hat),
                (m.w1_dot, want[2], e.w1_hat * ws),
                (m.w2_dot, want[3], e.w2_hat * ws),
            ] {
                assert!(
                    (got - want).abs() <= 1e-14 * scale,
                    "t = {t}: {got} vs {want}"
                );
            }
        }
    }
}
