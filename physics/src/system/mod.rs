//! The contact driving the rotor as one right-hand side of (9), (10): the
//! choice between the contact laws (§11), the contact modes (instantaneous
//! or period-averaged, §8) and the excitations (the sinusoidal wave of §7
//! or a stator model's modal motion), the powers the energies integrate,
//! the Jacobian a W-method needs, and the modal motion's change along a
//! change of the inputs (§7). An FMU's model maps its variables onto
//! [`System`] and [`Drive`] and asks here.
mod course;
mod directional;
pub use course::{Course, DriveCourse};
pub use directional::{FIRST_ENVELOPE, N_ROWS};

use crate::average::{averaged_force_partials, period_average_report, AvgVar};
use crate::compliant::CompliantAveraged;
use crate::compliant::Layer;
use crate::equilibrium::Excitation;
use crate::excitation::Carrier;
use crate::jacobian::rhs_jacobian;
use crate::law::{
    compliant_evaluate, period_average_counted, period_average_jacobian_counted, Law,
    COMPLIANT_IDEAL_UNITS, JACOBIAN_NODE_UNITS,
};
use crate::{contact, rotor_rhs, ContactParams, Envelope, ModalMotion, RotorParams};
use crate::{PhysicsError, RotorState, Sinusoidal};

/// The rotor's states of (9), (10): w_R, ẇ_R, ω_R ([`RotorState`] order).
pub type Rotor = [f64; 3];

/// The powers (p_n, p_t, M_R ω_R, M_L ω_R), W: what the energies E_n, E_t,
/// E_m, E_load integrate.
pub type Powers = [f64; 4];

/// How the contact is evaluated in time (§8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The forces at each instant, rippling with the carrier.
    Instantaneous,
    /// Their means over a carrier period.
    PeriodAveraged,
}

/// Where the stator's modal motion comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The sinusoidal travelling wave of §7, at the carrier phase θ.
    Sinusoidal,
    /// A stator model's modal motion, as given.
    ModalInputs,
}

/// The contact and the rotor: law, mode, source and parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct System {
    pub law: Law,
    pub mode: Mode,
    pub source: Source,
    pub contact: ContactParams,
    pub rotor: RotorParams,
}

/// What drives the system at one instant (or, as a direction, its change):
/// the wave (ŵ1, ŵ2, φm, f_s), the modal motion of a stator model, the
/// axial force F_N and the load torque M_L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    pub wave: Sinusoidal,
    pub modal: ModalMotion,
    pub f_n: f64,
    pub m_l: f64,
}

/// [`System::ripples`] from the mode, the source and the wave alone (a
/// model's step plan asks it every step, without building the system).
pub fn ripples(mode: Mode, source: Source, wave: &Sinusoidal) -> bool {
    source == Source::Sinusoidal && mode == Mode::Instantaneous && !wave.is_ideal()
}

/// ∂f/∂x and ∂f/∂t of (9), (10) for a W-method.
pub type RhsJacobian = ([[f64; 3]; 3], [f64; 3]);

const W_R: usize = RotorState::W_R;
const OMEGA_R: usize = RotorState::OMEGA_R;
/// The carrier phase θ's index in the states (w_R, ẇ_R, ω_R, θ).
const THETA: usize = 3;

impl System {
    /// Whether the right-hand side under `d` ripples with the carrier: the
    /// instantaneous contact under a sinusoidal wave that is not ideal.
    /// Otherwise it is constant in time while `d` is (θ and f_s are the
    /// ripple's phase and rate, not its presence).
    pub fn ripples(&self, d: &Drive) -> bool {
        ripples(self.mode, self.source, &d.wave)
    }

    /// The stator's modal motion under `d` at carrier phase θ.
    pub fn modal(&self, d: &Drive, theta: f64) -> ModalMotion {
        match self.source {
            Source::Sinusoidal => d.wave.carrier().at_phase(theta),
            Source::ModalInputs => d.modal,
        }
    }

    /// (9), (10) and the powers, [`Powers`] order, under `d` at carrier
    /// phase θ (`carrier`: `d.wave`'s, computed once by the caller).
    #[inline]
    pub fn rhs_powers(
        &self,
        d: &Drive,
        carrier: &Carrier,
        theta: f64,
        x: &Rotor,
    ) -> (Rotor, Powers) {
        let (dx, pw, _) = self.rhs_powers_work(d, carrier, theta, x);
        (dx, pw)
    }

    /// [`Self::rhs_powers`] and its work units beyond one evaluation, for
    /// a solver's budget on what a step costs (`law::JACOBIAN_NODE_UNITS`):
    /// the period average's contact evaluations, the compliant law's charge;
    /// the instantaneous rigid contact's closed form, 0.
    #[inline]
    pub fn rhs_powers_work(
        &self,
        d: &Drive,
        carrier: &Carrier,
        theta: f64,
        x: &Rotor,
    ) -> (Rotor, Powers, u64) {
        let (w_r, omega_r) = (x[W_R], x[OMEGA_R]);
        if let Law::Compliant(layer) = self.law {
            let ([f_rz, m_r, p_t, p_n], work) = self.compliant_forces_work(&layer, d, theta, x);
            let dx = rotor_rhs(&self.rotor, x, f_rz, m_r, d.f_n, d.m_l);
            return (dx, [p_n, p_t, m_r * omega_r, d.m_l * omega_r], work);
        }
        let mut work = 0;
        let (f_rz, m_r, p_t, p_n) = match (self.mode, self.source) {
            (Mode::Instantaneous, Source::Sinusoidal) => {
                contact::forces_and_powers(&self.contact, &carrier.at_phase(theta), w_r, omega_r)
            }
            (Mode::Instantaneous, Source::ModalInputs) => {
                contact::forces_and_powers(&self.contact, &d.modal, w_r, omega_r)
            }
            (Mode::PeriodAveraged, _) => {
                let r = period_average_report(&self.contact, &d.wave, w_r, omega_r);
                work = r.evaluations as u64;
                (r.avg.f_rz, r.avg.m_r, r.avg.p_t, r.avg.p_n)
            }
        };
        let dx = rotor_rhs(&self.rotor, x, f_rz, m_r, d.f_n, d.m_l);
        (dx, [p_n, p_t, m_r * omega_r, d.m_l * omega_r], work)
    }

    /// (9), (10) alone: [`Self::rhs_powers`] without the powers (the hot path).
    #[inline]
    pub fn rhs(&self, d: &Drive, carrier: &Carrier, theta: f64, x: &Rotor) -> Rotor {
        self.rhs_work(d, carrier, theta, x).0
    }

    /// [`Self::rhs`] and its work units ([`Self::rhs_powers_work`]).
    #[inline]
    pub fn rhs_work(&self, d: &Drive, carrier: &Carrier, theta: f64, x: &Rotor) -> (Rotor, u64) {
        let (w_r, omega_r) = (x[W_R], x[OMEGA_R]);
        if let Law::Compliant(layer) = self.law {
            let ([f_rz, m_r, ..], work) = self.compliant_forces_work(&layer, d, theta, x);
            return (rotor_rhs(&self.rotor, x, f_rz, m_r, d.f_n, d.m_l), work);
        }
        let mut work = 0;
        let (f_rz, m_r) = match (self.mode, self.source) {
            (Mode::Instantaneous, Source::Sinusoidal) => {
                contact::forces(&self.contact, &carrier.at_phase(theta), w_r, omega_r)
            }
            (Mode::Instantaneous, Source::ModalInputs) => {
                contact::forces(&self.contact, &d.modal, w_r, omega_r)
            }
            (Mode::PeriodAveraged, _) => {
                let r = period_average_report(&self.contact, &d.wave, w_r, omega_r);
                work = r.evaluations as u64;
                (r.avg.f_rz, r.avg.m_r)
            }
        };
        (rotor_rhs(&self.rotor, x, f_rz, m_r, d.f_n, d.m_l), work)
    }

    /// (F_Rz, M_R, p_t, p_n) of the compliant law under `d` at carrier
    /// phase θ and states `x`: the period averages (period-averaged mode)
    /// or the instantaneous field (the ideal wave only). Not a number where
    /// the law has no answer (modal inputs, a non-ideal wave in the
    /// instantaneous mode, what `compliant` refuses), so that a solver
    /// stops there.
    pub fn compliant_forces(&self, layer: &Layer, d: &Drive, theta: f64, x: &Rotor) -> [f64; 4] {
        self.compliant_forces_work(layer, d, theta, x).0
    }

    /// [`Self::compliant_forces`] and its work units
    /// (`law::period_average_counted`; the ideal wave's instantaneous field
    /// is its closed form, `law::COMPLIANT_IDEAL_UNITS`).
    fn compliant_forces_work(
        &self,
        layer: &Layer,
        d: &Drive,
        theta: f64,
        x: &Rotor,
    ) -> ([f64; 4], u64) {
        let (w_r, omega_r) = (x[W_R], x[OMEGA_R]);
        let (p, exc) = (self.contact, d.wave);
        match self.mode {
            _ if self.source != Source::Sinusoidal => ([f64::NAN; 4], 0),
            Mode::PeriodAveraged => {
                let (a, work) =
                    period_average_counted(&Law::Compliant(*layer), &p, &exc, w_r, omega_r);
                let f = a.map_or([f64::NAN; 4], |a| {
                    [a.avg.f_rz, a.avg.m_r, a.avg.p_t, a.avg.p_n]
                });
                (f, work)
            }
            Mode::Instantaneous if exc.is_ideal() => {
                let f = compliant_evaluate(layer, &p, &exc, theta, w_r, omega_r)
                    .map_or([f64::NAN; 4], |c| [c.f_rz, c.m_r, c.p_t, c.p_n]);
                (f, COMPLIANT_IDEAL_UNITS)
            }
            Mode::Instantaneous => ([f64::NAN; 4], 0),
        }
    }

    /// ∂f/∂x and ∂f/∂t of (9), (10) under `d` changing at `rate`, at
    /// carrier phase θ moving at θ̇: the instantaneous rigid contact's
    /// closed form (`jacobian::rhs_jacobian`), else [`Self::averaged_jacobian`]
    /// (the compliant law's instantaneous forces, the ideal wave only, are
    /// its averages: its field is steady in the wave frame).
    pub fn jacobian(
        &self,
        d: &Drive,
        rate: &Drive,
        theta: f64,
        theta_dot: f64,
        x: &Rotor,
    ) -> Option<RhsJacobian> {
        self.jacobian_work(d, rate, theta, theta_dot, x).0
    }

    /// [`Self::jacobian`] and its work units (those of
    /// [`Self::averaged_jacobian_work`]; the instantaneous rigid contact's
    /// closed form, 0).
    pub fn jacobian_work(
        &self,
        d: &Drive,
        rate: &Drive,
        theta: f64,
        theta_dot: f64,
        x: &Rotor,
    ) -> (Option<RhsJacobian>, u64) {
        if self.mode == Mode::PeriodAveraged || self.law != Law::Rigid {
            return self.averaged_jacobian_work(d, rate, x);
        }
        let (m, m_rate) = match self.source {
            Source::ModalInputs => (d.modal, rate.modal),
            Source::Sinusoidal => (
                d.wave.carrier().at_phase(theta),
                sinusoidal_direction(&d.wave, theta, &rate.wave, theta_dot),
            ),
        };
        let (_, rj, mut dfdt) = rhs_jacobian(&self.contact, &self.rotor, &m, &m_rate, x);
        for (k, dt) in dfdt.iter_mut().enumerate() {
            *dt += rj.df_dfn[k] * rate.f_n + rj.df_dml[k] * rate.m_l;
        }
        (Some((rj.dfdx, dfdt)), 0)
    }

    /// The Jacobian with the period-averaged contact: ∂⟨F_Rz⟩, ∂⟨M_R⟩ in
    /// closed form (`average`), through (9), (10); ∂f/∂t from the inputs'
    /// `rate` alone (the average does not depend on the phase). Only while
    /// ŵ1, ŵ2, φm or f_s change are their partials needed (the 6-variable
    /// average, about three times the cost); the compliant law then takes
    /// its own partials (`law::period_average_jacobian_with`, differences of
    /// its averages), none where it has no answer.
    ///
    /// The compliant law with the wave held takes the rigid law's
    /// closed-form partials: ROS34PW2 is a W-method (any Jacobian keeps its
    /// order), and they are exact where it matters, ∂F_Rz (the stiff axial
    /// mode: the pressure is the same for both laws); ∂M_R is the rigid
    /// slope, within a factor of about 2 of the compliant one, which only
    /// the slow rotary mode sees. The compliant partials cost 10 averages
    /// (0.1-0.2 ms each for a non-ideal wave), which made a start-up 3-5
    /// times slower.
    pub fn averaged_jacobian(&self, d: &Drive, rate: &Drive, x: &Rotor) -> Option<RhsJacobian> {
        self.averaged_jacobian_work(d, rate, x).0
    }

    /// [`Self::averaged_jacobian`] and its work units: its nodes at
    /// `law::JACOBIAN_NODE_UNITS` each, or those of
    /// `law::period_average_jacobian_counted`.
    pub fn averaged_jacobian_work(
        &self,
        d: &Drive,
        rate: &Drive,
        x: &Rotor,
    ) -> (Option<RhsJacobian>, u64) {
        let (exc, (w_r, omega_r)) = (d.wave, (x[W_R], x[OMEGA_R]));
        let w = &rate.wave;
        let exc_rates = [w.w1_hat, w.w2_hat, w.phi_m, w.f_s];
        if exc_rates == [0.0; 4] {
            let a = averaged_force_partials(&self.contact, &exc, w_r, omega_r);
            let work = JACOBIAN_NODE_UNITS * a.evaluations as u64;
            return (Some(self.averaged_rhs_jacobian(rate, a.d, None)), work);
        }
        let (aj, work) =
            period_average_jacobian_counted(&self.law, &self.contact, &exc, w_r, omega_r);
        let Ok(aj) = aj else {
            return (None, work);
        };
        let cols = [AvgVar::W1_HAT, AvgVar::W2_HAT, AvgVar::PHI_M, AvgVar::F_S];
        let rates = [0, 1].map(|row| -> f64 {
            cols.iter()
                .zip(&exc_rates)
                .map(|(&c, u)| aj.d[row][c] * u)
                .sum()
        });
        let part = [
            [aj.d[0][AvgVar::W_R], aj.d[0][AvgVar::OMEGA_R]],
            [aj.d[1][AvgVar::W_R], aj.d[1][AvgVar::OMEGA_R]],
        ];
        (
            Some(self.averaged_rhs_jacobian(rate, part, Some(rates))),
            work,
        )
    }

    /// (9), (10)'s Jacobian from ∂⟨F_Rz⟩, ∂⟨M_R⟩/∂(w_R, ω_R) (`part`) and
    /// their rates along the wave's change (`wave_rates`, none while the
    /// wave is held).
    fn averaged_rhs_jacobian(
        &self,
        rate: &Drive,
        part: [[f64; 2]; 2],
        wave_rates: Option<[f64; 2]>,
    ) -> RhsJacobian {
        let r = &self.rotor;
        let mut dfdt = [0.0, -rate.f_n / r.m_r, -rate.m_l / r.j];
        if let Some(rates) = wave_rates {
            for (row, den) in [(0, r.m_r), (1, r.j)] {
                dfdt[row + 1] += rates[row] / den;
            }
        }
        let dfdx = [
            [0.0, 1.0, 0.0],
            [part[0][0] / r.m_r, -r.d_z / r.m_r, part[0][1] / r.m_r],
            [part[1][0] / r.j, 0.0, part[1][1] / r.j],
        ];
        (dfdx, dfdt)
    }
}

/// The change of the sinusoidal modal motion (§7) at carrier phase θ,
/// w1 = ŵ1 sin θ, w2 = ŵ2 sin(θ + φm), ẇ1 = ŵ1 ω_s cos θ,
/// ẇ2 = ŵ2 ω_s cos(θ + φm) with ω_s = 2π f_s, along a change `dw` of the
/// wave (ŵ1, ŵ2, φm, f_s) and `d_theta` of θ. With the wave's rates and
/// θ̇ = 2π f_s it is the motion's time derivative.
pub fn sinusoidal_direction(
    w: &Sinusoidal,
    theta: f64,
    dw: &Sinusoidal,
    d_theta: f64,
) -> ModalMotion {
    let tau = std::f64::consts::TAU;
    let (s1, c1) = theta.sin_cos();
    let (s2, c2) = (theta + w.phi_m).sin_cos();
    let (ws, d_ws) = (tau * w.f_s, tau * dw.f_s);
    let (a1, a2, d_phi) = (dw.w1_hat, dw.w2_hat, dw.phi_m);
    let d_theta2 = d_theta + d_phi;
    ModalMotion {
        w1: a1 * s1 + w.w1_hat * d_theta * c1,
        w2: a2 * s2 + w.w2_hat * d_theta2 * c2,
        w1_dot: (a1 * ws + w.w1_hat * d_ws) * c1 - w.w1_hat * ws * d_theta * s1,
        w2_dot: (a2 * ws + w.w2_hat * d_ws) * c2 - w.w2_hat * ws * d_theta2 * s2,
    }
}

/// Everything the system computes at one instant: the outputs of the
/// contact (§5, (8), (11), (12)), its diagnostics, and the state
/// derivatives (w_R, ẇ_R, ω_R, θ).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Evaluated {
    pub m_r: f64,
    pub f_rz: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1: f64,
    pub f_d2: f64,
    pub kx0: f64,
    pub kx_c: f64,
    pub d_sp: f64,
    pub w_hat: f64,
    pub v_h_hat: f64,
    /// The friction loss p_t − M_R ω_R, W.
    pub friction_loss: f64,
    /// The share of the contact length that sticks (0 with the rigid law).
    pub stick_fraction: f64,
    pub dx: [f64; 4],
    /// The envelope of the modal forces, when it was computed.
    pub envelope: Option<Envelope>,
}

impl System {
    /// The outputs and state derivatives under `d` at the states `x` (w_R,
    /// ẇ_R, ω_R, θ). The rigid law's geometry (k x_c, d_sp, ŵ, v̂_h, the
    /// same for both laws), the compliant law's field at θ in the
    /// instantaneous mode, or, in the period-averaged mode, `averaged`
    /// (the caller's period average of these arguments, which it may keep):
    /// the averages drive the rotor, the stator sees the fundamentals of
    /// the modal forces at θ. Errors: what the compliant law refuses.
    pub fn evaluate(
        &self,
        d: &Drive,
        x: &[f64; 4],
        averaged: Option<CompliantAveraged>,
    ) -> Result<Evaluated, PhysicsError> {
        let theta = x[THETA];
        let (w_r, omega_r) = (x[W_R], x[OMEGA_R]);
        let c = crate::evaluate(&self.contact, &self.modal(d, theta), w_r, omega_r);
        let mut e = Evaluated {
            m_r: c.m_r,
            f_rz: c.f_rz,
            p_t: c.p_t,
            p_n: c.p_n,
            f_d1: c.f_d1,
            f_d2: c.f_d2,
            kx0: c.kx0,
            kx_c: c.kx_c,
            d_sp: c.d_sp,
            w_hat: c.w_hat,
            v_h_hat: c.v_h_hat,
            friction_loss: c.p_t - c.m_r * omega_r,
            stick_fraction: 0.0,
            dx: [0.0; 4],
            envelope: None,
        };
        if let (Law::Compliant(layer), Mode::Instantaneous) = (self.law, self.mode) {
            let c = compliant_evaluate(&layer, &self.contact, &d.wave, theta, w_r, omega_r)?;
            (e.f_rz, e.m_r, e.p_t, e.p_n) = (c.f_rz, c.m_r, c.p_t, c.p_n);
            (e.f_d1, e.f_d2, e.kx0) = (c.f_d1, c.f_d2, c.kx0);
            (e.friction_loss, e.stick_fraction) = (c.friction_loss, c.stick_fraction);
        }
        if let Some(CompliantAveraged {
            avg: a,
            friction_loss,
            stick_fraction,
        }) = averaged
        {
            (e.friction_loss, e.stick_fraction) = (friction_loss, stick_fraction);
            e.envelope = Some(a.envelope(d.wave.phi_m));
            let (s, co) = theta.sin_cos();
            (e.m_r, e.f_rz, e.p_t, e.p_n) = (a.m_r, a.f_rz, a.p_t, a.p_n);
            e.f_d1 = a.f_d1_cos * co + a.f_d1_sin * s;
            e.f_d2 = a.f_d2_cos * co + a.f_d2_sin * s;
        }
        let r = rotor_rhs(
            &self.rotor,
            &[x[0], x[1], x[2]],
            e.f_rz,
            e.m_r,
            d.f_n,
            d.m_l,
        );
        e.dx[..3].copy_from_slice(&r);
        e.dx[THETA] = d.wave.omega_s();
        Ok(e)
    }

    /// The axial equilibrium w_R of (9) (ẇ_R = 0) under `d`: for the ideal
    /// wave's amplitude, the non-ideal wave's period average, or the
    /// amplitude √(w1² + w2²) of a stator model's modal motion.
    pub fn axial_equilibrium(&self, d: &Drive) -> Result<f64, PhysicsError> {
        let exc = match self.source {
            Source::Sinusoidal if d.wave.is_ideal() => Excitation::Amplitude(d.wave.w1_hat),
            Source::Sinusoidal => Excitation::Sinusoidal(d.wave),
            Source::ModalInputs => Excitation::Amplitude(d.modal.w1.hypot(d.modal.w2)),
        };
        crate::axial_equilibrium(&self.contact, &exc, d.f_n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A non-ideal wave (ŵ2 ≠ ŵ1, φm ≠ 90°) at 40 kHz, F_N = 300 N.
    fn drive() -> Drive {
        let wave = Sinusoidal {
            w1_hat: 1.1e-6,
            w2_hat: 0.9e-6,
            phi_m: 1.4,
            f_s: 40e3,
        };
        let modal = wave.carrier().at_phase(0.7);
        Drive {
            wave,
            modal,
            f_n: 300.0,
            m_l: 0.05,
        }
    }

    fn system(mode: Mode, source: Source) -> System {
        System {
            law: Law::Rigid,
            mode,
            source,
            contact: ContactParams::default(),
            rotor: RotorParams::default(),
        }
    }

    /// A state in contact, the rotor turning.
    const X: Rotor = [-1.0e-6, 1e-4, 8.0];

    #[test]
    fn the_rhs_is_the_first_half_of_rhs_powers_bit_for_bit() {
        let d = drive();
        for mode in [Mode::Instantaneous, Mode::PeriodAveraged] {
            for source in [Source::Sinusoidal, Source::ModalInputs] {
                let s = system(mode, source);
                let (f, p) = s.rhs_powers(&d, &d.wave.carrier(), 0.3, &X);
                assert_eq!(
                    f,
                    s.rhs(&d, &d.wave.carrier(), 0.3, &X),
                    "{mode:?} {source:?}"
                );
                // M_R ω_R and M_L ω_R: the rotor's J ω̇_R ω_R = (M_R − M_L) ω_R (10).
                let j = s.rotor.j;
                assert!((j * f[2] * X[2] - (p[2] - p[3])).abs() <= 1e-12 * p[2].abs().max(1.0));
            }
        }
    }

    #[test]
    fn the_sinusoidal_direction_is_the_carriers_time_derivative() {
        let w = drive().wave;
        let theta = 0.7;
        let dt = 1e-11;
        let omega_s = std::f64::consts::TAU * w.f_s;
        let (a, b) = (
            w.carrier().at_phase(theta + omega_s * dt),
            w.carrier().at_phase(theta - omega_s * dt),
        );
        let zero = Sinusoidal {
            w1_hat: 0.0,
            w2_hat: 0.0,
            phi_m: 0.0,
            f_s: 0.0,
        };
        let m = sinusoidal_direction(&w, theta, &zero, omega_s);
        let fd = [
            (a.w1 - b.w1),
            (a.w2 - b.w2),
            (a.w1_dot - b.w1_dot),
            (a.w2_dot - b.w2_dot),
        ]
        .map(|x| x / (2.0 * dt));
        for (got, want) in [m.w1, m.w2, m.w1_dot, m.w2_dot].iter().zip(fd) {
            assert!(
                (got - want).abs() <= 1e-6 * want.abs().max(1e-3),
                "{got} vs {want}"
            );
        }
    }

    #[test]
    fn the_instantaneous_jacobian_matches_differences_of_the_rhs() {
        let d = drive();
        let zero_rate = Drive {
            wave: Sinusoidal {
                f_s: 0.0,
                w1_hat: 0.0,
                w2_hat: 0.0,
                phi_m: 0.0,
            },
            modal: ModalMotion::default(),
            f_n: 0.0,
            m_l: 0.0,
        };
        let s = system(Mode::Instantaneous, Source::ModalInputs);
        let (dfdx, dfdt) = s
            .jacobian(&d, &zero_rate, 0.0, 0.0, &X)
            .expect("closed form");
        assert_eq!(dfdt, [0.0; 3], "nothing moves in time");
        // In contact: the axial stiffness and the torque's dependence on w_R act.
        assert!(dfdx[1][0] < 0.0 && dfdx[2][0] != 0.0, "{dfdx:?}");
        let c = d.wave.carrier();
        for (k, h) in [(0, 1e-12), (1, 1e-6), (2, 1e-5)] {
            let (mut xp, mut xm) = (X, X);
            xp[k] += h;
            xm[k] -= h;
            let (fp, fm) = (s.rhs(&d, &c, 0.0, &xp), s.rhs(&d, &c, 0.0, &xm));
            for r in 0..3 {
                let fd = (fp[r] - fm[r]) / (2.0 * h);
                let tol = 1e-5 * fd.abs().max(dfdx[r][k].abs()) + 1e-9;
                assert!(
                    (dfdx[r][k] - fd).abs() <= tol,
                    "df{r}/dx{k}: {} vs {fd}",
                    dfdx[r][k]
                );
            }
        }
    }

    #[test]
    fn the_compliant_law_has_no_answer_with_modal_inputs() {
        let mut s = system(Mode::Instantaneous, Source::ModalInputs);
        let layer = Layer { ct_k: 1.0 };
        s.law = Law::Compliant(layer);
        let d = drive();
        assert!(s
            .compliant_forces(&layer, &d, 0.0, &X)
            .iter()
            .all(|f| f.is_nan()));
        assert!(s
            .rhs(&d, &d.wave.carrier(), 0.0, &X)
            .iter()
            .any(|f| f.is_nan()));
    }
}
