//! Sinusoidal excitation of the two modes (docs/contact-model.md §7), and
//! the carrier phase θ that it runs on.
use super::contact::ModalMotion;
use serde::{Deserialize, Serialize};

/// w1 = ŵ1 sin θ, w2 = ŵ2 sin(θ + φm), θ̇ = ω_s = 2π f_s; for a held f_s
/// from θ(0) = 0, θ = ω_s t.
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
    /// Modal motion at time t, s, for θ = ω_s t.
    #[inline]
    pub fn at(&self, t: f64) -> ModalMotion {
        self.at_phase(self.omega_s * t)
    }

    /// Modal motion at the carrier phase θ, rad, turning at θ̇ = ω_s:
    /// sin(θ + φm) and cos(θ + φm) by the addition theorems. The velocities
    /// take the carrier's rate only: ŵ1, ŵ2, φm are envelopes, slow
    /// against the carrier, and are treated as constant here.
    #[inline]
    pub fn at_phase(&self, theta: f64) -> ModalMotion {
        let ws = self.omega_s;
        let (s1, c1) = theta.sin_cos();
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

/// θ(t) = θ(t0) + ∫ 2π f_s dt for a feeding frequency that is a polynomial
/// of at most second order over an interval, f_s(t) = f0 + f1 u + ½ f2 u²
/// with u = t − t_ref (an input with its derivatives, set at t_ref). Exact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhaseLaw {
    /// θ at `t0`, rad.
    pub theta0: f64,
    pub t0: f64,
    /// Where the polynomial of f_s is anchored, s.
    pub t_ref: f64,
    /// f0, f1, f2: f_s and its first two time derivatives at t_ref.
    pub f: [f64; 3],
}

impl PhaseLaw {
    /// A held f_s from θ(t0) = θ0.
    pub fn held(theta0: f64, t0: f64, f_s: f64) -> Self {
        PhaseLaw {
            theta0,
            t0,
            t_ref: t0,
            f: [f_s, 0.0, 0.0],
        }
    }

    fn is_held(&self) -> bool {
        self.f[1] == 0.0 && self.f[2] == 0.0
    }

    /// ∫ f_s from t_ref to t_ref + u.
    fn cycles(&self, u: f64) -> f64 {
        u * (self.f[0] + u * (0.5 * self.f[1] + u * self.f[2] / 6.0))
    }

    /// θ(t), rad. A held f_s gives θ0 + ω_s (t − t0), which for θ0 = 0,
    /// t0 = 0 is bit for bit ω_s t.
    #[inline]
    pub fn theta(&self, t: f64) -> f64 {
        if self.is_held() {
            return self.theta0 + 2.0 * std::f64::consts::PI * self.f[0] * (t - self.t0);
        }
        let c = self.cycles(t - self.t_ref) - self.cycles(self.t0 - self.t_ref);
        self.theta0 + 2.0 * std::f64::consts::PI * c
    }

    /// f_s(t), Hz.
    #[inline]
    pub fn f_s(&self, t: f64) -> f64 {
        let u = t - self.t_ref;
        self.f[0] + u * (self.f[1] + 0.5 * u * self.f[2])
    }

    /// The largest f_s over [t0, t1], Hz: at an end, or at the vertex of
    /// the parabola if it lies inside.
    pub fn max_f_s(&self, t0: f64, t1: f64) -> f64 {
        let [_, f1, f2] = self.f;
        let mut f = self.f_s(t0).max(self.f_s(t1));
        if f2 != 0.0 {
            let tv = self.t_ref - f1 / f2;
            if tv > t0 && tv < t1 {
                f = f.max(self.f_s(tv));
            }
        }
        f
    }

    /// The longest solver step that resolves the carrier's ripple over
    /// [t0, t1], s: an eighth of the shortest carrier period 1/f_s in it,
    /// so that no step can alias over the ripple.
    pub fn ripple_step(&self, t0: f64, t1: f64) -> f64 {
        0.125 / self.max_f_s(t0, t1)
    }

    /// Where a held-f_s law θ = θ_a + ω_s (t − t_a) is anchored anew at a
    /// communication point: at θ reduced modulo 2π when `due` (f_s
    /// changed, or follows its derivatives, so the law starts from θ
    /// there), or when θ has moved more than `span` from θ_a, so that
    /// ω_s (t − t_a), and its rounding, stays bounded; `None`: the anchor
    /// stands, and θ = θ_a + ω_s (t − t_a) goes on bit for bit.
    pub fn reanchored(theta: f64, theta_a: f64, due: bool, span: f64) -> Option<f64> {
        (due || (theta - theta_a).abs() > span).then(|| theta.rem_euclid(std::f64::consts::TAU))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ripple_step_is_an_eighth_of_the_shortest_period_in_the_step() {
        let held = PhaseLaw::held(0.3, 1e-3, 45e3);
        assert_eq!(held.ripple_step(1e-3, 2e-3), 0.125 / 45e3);
        // f_s = 45 kHz + 1 MHz/s (t - t_ref): fastest at the step's end.
        let ramp = PhaseLaw {
            f: [45e3, 1e6, 0.0],
            ..held
        };
        assert_eq!(ramp.ripple_step(1e-3, 2e-3), 0.125 / (45e3 + 1e6 * 1e-3));
        // A parabola with its vertex inside the step: fastest there.
        let arch = PhaseLaw {
            f: [45e3, 1e6, -1e9],
            ..held
        };
        let vertex = 45e3 + 0.5 * 1e6 * 1e-3;
        assert!((arch.ripple_step(1e-3, 3e-3) - 0.125 / vertex).abs() < 1e-18);
    }

    #[test]
    fn the_anchor_moves_only_when_due_or_past_its_span_to_theta_modulo_two_pi() {
        let tau = std::f64::consts::TAU;
        assert_eq!(PhaseLaw::reanchored(10.0, 0.0, false, 100.0), None);
        let th = PhaseLaw::reanchored(10.0, 0.0, true, 100.0).expect("due");
        assert_eq!(th, 10.0 - tau);
        let th = PhaseLaw::reanchored(-1.0, 200.0, false, 100.0).expect("past the span");
        assert_eq!(th, tau - 1.0);
        assert!((0.0..tau).contains(&th));
    }

    #[test]
    fn phase_law_integrates_a_quadratic_frequency_exactly() {
        let law = PhaseLaw {
            theta0: 1.3,
            t0: 2e-3,
            t_ref: 1.5e-3,
            f: [45e3, -2e6, 3e9],
        };
        // Simpson's rule is exact for the quadratic f_s.
        let t = 2.4e-3;
        let m = 0.5 * (law.t0 + t);
        let want = law.theta0
            + 2.0 * std::f64::consts::PI * (t - law.t0) / 6.0
                * (law.f_s(law.t0) + 4.0 * law.f_s(m) + law.f_s(t));
        assert!(
            (law.theta(t) - want).abs() <= 1e-12 * want.abs(),
            "{} vs {want}",
            law.theta(t)
        );
        assert_eq!(law.theta(law.t0), law.theta0);
        let held = PhaseLaw::held(0.0, 0.0, 45e3);
        let ws = Sinusoidal {
            w1_hat: 1.0,
            w2_hat: 1.0,
            phi_m: 0.0,
            f_s: 45e3,
        }
        .omega_s();
        assert_eq!(held.theta(1.234e-3).to_bits(), (ws * 1.234e-3).to_bits());
    }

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
