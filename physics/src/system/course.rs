//! (9), (10) over a stretch of time, for the adaptive solver `usm_solver`:
//! the [`System`] driven by a [`Drive`] that is held or follows a course in
//! time (an FMU's inputs along their derivatives), with the carrier phase
//! along its closed-form law θ(t) ([`PhaseLaw`]); its Jacobian ∂f/∂x, and
//! ∂f/∂t along the phase law and the drive's rates; the powers its
//! quadrature integrates; the carrier period over which its error estimate
//! repeats while it ripples.
use super::{Drive, Powers, Rotor, System};
use crate::excitation::{Carrier, PhaseLaw};
use usm_solver::{Jacobian, Quadrature, Rhs};

/// The drive over a stretch of time.
pub trait DriveCourse {
    /// Whether it changes in time; if not, the drive is held at the value
    /// [`Course::new`] is given.
    fn varies(&self) -> bool;
    /// The drive at time t.
    fn at(&self, t: f64) -> Drive;
    /// Its time derivative at t (zero where it is held).
    fn rate(&self, t: f64) -> Drive;
}

/// [`System`] under a [`DriveCourse`] with the carrier phase along `law`.
///
/// The Jacobian is re-evaluated at the solver's default age: taking it at
/// every step (a true Rosenbrock method) was measured on the non-ideal
/// start-up: the same steps and rejections to the count, 1/3 slower (the
/// steps are bounded by accuracy on the ripple, which the Jacobian's age
/// does not change).
pub struct Course<C> {
    system: System,
    course: C,
    law: PhaseLaw,
    /// The drive, for a course that does not vary, and its carrier.
    held: Drive,
    carrier: Carrier,
    /// [`System::ripples`] under the held drive: the error estimate
    /// repeats with the carrier.
    ripples: bool,
    /// The work units its evaluations reported ([`Rhs::work`]: the period
    /// averages' contact evaluations, the compliant passages').
    work: u64,
}

impl<C: DriveCourse> Course<C> {
    /// `held`: the drive as last set, the course's value where it does not
    /// vary and the one whose wave decides whether the right-hand side
    /// ripples (as the caller's step plan decides it).
    pub fn new(system: System, held: Drive, course: C, law: PhaseLaw) -> Self {
        Course {
            system,
            law,
            held,
            carrier: held.wave.carrier(),
            ripples: system.ripples(&held),
            course,
            work: 0,
        }
    }
}

impl<C: DriveCourse> Course<C> {
    /// The eigenvalues λ = (Re, Im) of the exact Jacobian
    /// ∂(ẇ_R, ẅ_R, ω̇_R)/∂(w_R, ẇ_R, ω_R) of (9), (10) at (t, x), for an
    /// explicit solver's stability limit h* = min −2 Re λ / |λ|² (θ̇ = ω_s
    /// depends on no state: its eigenvalue is 0 and sets no limit). The
    /// axial contact mode m_R s² + d_Z s + k_c decides it, k_c = −∂F_Rz/∂w_R:
    /// h* ≈ d_Z/k_c, 4.65 µs at USMContact's defaults (F_N = 400 N); the
    /// rotational mode alone would allow about 0.5 ms. `None` where the
    /// Jacobian is not defined ([`Rhs::jacobian`]).
    pub fn eigenvalues(&mut self, t: f64, x: &Rotor) -> Option<[(f64, f64); 3]> {
        let j = self.jacobian(t, x)?.dfdx;
        let l = nalgebra::Matrix3::from_fn(|r, c| j[r][c]).complex_eigenvalues();
        Some(std::array::from_fn(|k| (l[k].re, l[k].im)))
    }
}

impl<C: DriveCourse> Quadrature<3, 4> for Course<C> {
    #[inline]
    fn f_and_g(&mut self, t: f64, x: &Rotor) -> (Rotor, Powers) {
        let theta = self.law.theta(t);
        let (dx, pw, work) = if self.course.varies() {
            let d = self.course.at(t);
            self.system.rhs_powers_work(&d, &d.wave.carrier(), theta, x)
        } else {
            self.system
                .rhs_powers_work(&self.held, &self.carrier, theta, x)
        };
        self.work += work;
        (dx, pw)
    }
}

impl<C: DriveCourse> Rhs<3> for Course<C> {
    #[inline]
    fn f(&mut self, t: f64, x: &Rotor) -> Rotor {
        let theta = self.law.theta(t);
        let (dx, work) = if self.course.varies() {
            let d = self.course.at(t);
            self.system.rhs_work(&d, &d.wave.carrier(), theta, x)
        } else {
            self.system.rhs_work(&self.held, &self.carrier, theta, x)
        };
        self.work += work;
        dx
    }

    fn jacobian(&mut self, t: f64, x: &Rotor) -> Option<Jacobian<3>> {
        let (d, rate) = (self.course.at(t), self.course.rate(t));
        let (theta, theta_dot) = (self.law.theta(t), std::f64::consts::TAU * self.law.f_s(t));
        let (j, work) = self.system.jacobian_work(&d, &rate, theta, theta_dot, x);
        self.work += work;
        let (dfdx, dfdt) = j?;
        Some(Jacobian { dfdx, dfdt })
    }

    /// The carrier period while the right-hand side ripples with it.
    fn error_period(&self, t: f64) -> Option<f64> {
        (self.ripples && self.law.f_s(t) > 0.0).then(|| 1.0 / self.law.f_s(t))
    }

    fn work(&self) -> u64 {
        self.work
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::Law;
    use crate::system::{Mode, Source};
    use crate::{ContactParams, ModalMotion, RotorParams, Sinusoidal};

    /// F_N and M_L ramping at `RATE` from t = 0 under a held non-ideal wave.
    struct Ramp(Drive);
    const RATE: [f64; 2] = [2e5, 3.0];

    impl DriveCourse for Ramp {
        fn varies(&self) -> bool {
            true
        }
        fn at(&self, t: f64) -> Drive {
            Drive {
                f_n: self.0.f_n + RATE[0] * t,
                m_l: self.0.m_l + RATE[1] * t,
                ..self.0
            }
        }
        fn rate(&self, _t: f64) -> Drive {
            let wave = Sinusoidal {
                w1_hat: 0.0,
                w2_hat: 0.0,
                phi_m: 0.0,
                f_s: 0.0,
            };
            let modal = ModalMotion::default();
            let [f_n, m_l] = RATE;
            Drive {
                wave,
                modal,
                f_n,
                m_l,
            }
        }
    }

    fn course(phi_m: f64) -> Course<Ramp> {
        let wave = Sinusoidal {
            w1_hat: 1.1e-6,
            w2_hat: 1.1e-6,
            phi_m,
            f_s: 40e3,
        };
        let held = Drive {
            wave,
            modal: ModalMotion::default(),
            f_n: 300.0,
            m_l: 0.05,
        };
        let system = System {
            law: Law::Rigid,
            mode: Mode::Instantaneous,
            source: Source::Sinusoidal,
            contact: ContactParams::default(),
            rotor: RotorParams::default(),
        };
        Course::new(system, held, Ramp(held), PhaseLaw::held(0.2, 0.0, wave.f_s))
    }

    const X: Rotor = [-1.0e-6, 1e-4, 8.0];

    #[test]
    fn f_is_the_systems_rhs_at_the_drive_and_phase_of_t() {
        let mut c = course(1.2);
        let t = 3e-6;
        let d = c.course.at(t);
        let want = c.system.rhs(&d, &d.wave.carrier(), c.law.theta(t), &X);
        assert_eq!(c.f(t, &X), want);
        assert_eq!(c.f_and_g(t, &X).0, want, "the quadrature's f is f");
    }

    #[test]
    fn df_dt_follows_the_carrier_phase_and_the_drives_rates() {
        let mut c = course(1.2);
        let (t, h) = (3e-6, 1e-10);
        let dfdt = c.jacobian(t, &X).expect("closed form").dfdt;
        let (fp, fm) = (c.f(t + h, &X), c.f(t - h, &X));
        for r in 0..3 {
            let fd = (fp[r] - fm[r]) / (2.0 * h);
            assert!(
                (dfdt[r] - fd).abs() <= 1e-5 * fd.abs().max(1e-3),
                "df{r}/dt: {} vs {fd}",
                dfdt[r]
            );
        }
    }

    /// The eigenvalues against the Jacobian's invariants: their sum is its
    /// trace, the sum of their pairwise products the sum of its principal
    /// 2×2 minors, their product its determinant; to 1e-6 of the spectral
    /// radius ρ to the invariant's power (the Schur decomposition's
    /// eigenvalues are good to about 1e-7 ρ here, where ∂ω̇_R/∂w_R is 5 ρ²
    /// and its column of ω_R is zero: the exact eigenvalue 0 comes out as
    /// 4.6e-3 for ρ = 7e4).
    #[test]
    fn the_eigenvalues_are_the_jacobians() {
        let mut c = course(1.2);
        let t = 3e-6;
        let j = c.jacobian(t, &X).expect("closed form").dfdx;
        let l = c.eigenvalues(t, &X).expect("closed form");
        let mul = |(a, b): (f64, f64), (c, d): (f64, f64)| (a * c - b * d, a * d + b * c);
        let add = |(a, b): (f64, f64), (c, d): (f64, f64)| (a + c, b + d);
        let minor = |a: usize, b: usize| j[a][a] * j[b][b] - j[a][b] * j[b][a];
        let invariants = [
            j[0][0] + j[1][1] + j[2][2],
            minor(0, 1) + minor(0, 2) + minor(1, 2),
            (0..3).map(|k| j[0][k] * cofactor(&j, k)).sum::<f64>(),
        ];
        let of_eigenvalues = [
            add(add(l[0], l[1]), l[2]),
            add(add(mul(l[0], l[1]), mul(l[0], l[2])), mul(l[1], l[2])),
            mul(mul(l[0], l[1]), l[2]),
        ];
        let rho = l.iter().map(|&(re, im)| re.hypot(im)).fold(0.0, f64::max);
        for (k, (z, want)) in of_eigenvalues.iter().zip(invariants).enumerate() {
            let tol = 1e-6 * rho.powi(k as i32 + 1);
            assert!(
                (z.0 - want).abs() <= tol && z.1.abs() <= tol,
                "invariant {k}: {z:?} vs {want:e} ({l:?})"
            );
        }
        assert!(
            l.iter().any(|&(re, _)| re < 0.0),
            "the contact damps: {l:?}"
        );
    }

    /// The signed cofactor of j[0][k] (expansion along the first row).
    fn cofactor(j: &[[f64; 3]; 3], k: usize) -> f64 {
        let (a, b) = ((k + 1) % 3, (k + 2) % 3);
        j[1][a] * j[2][b] - j[1][b] * j[2][a]
    }

    #[test]
    fn the_error_repeats_with_the_carrier_only_while_it_ripples() {
        assert_eq!(course(1.2).error_period(0.0), Some(1.0 / 40e3));
        let ideal = course(std::f64::consts::FRAC_PI_2);
        assert_eq!(ideal.error_period(0.0), None, "the ideal wave is steady");
    }
}
