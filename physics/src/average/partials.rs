//! The partial derivatives of the period averages (docs/contact-model.md
//! §7, "Partial derivatives of the averages"), integrated at the average's
//! own nodes: [`averaged_force_partials`] (⟨F_Rz⟩, ⟨M_R⟩ and their 2 × 2
//! Jacobian in w_R, ω_R, for the Co-Simulation solver) and
//! [`period_average_jacobian`] (all eight averages in w_R, ω_R, ŵ1, ŵ2, φm,
//! f_s, for fmi2GetDirectionalDerivative).

use super::{
    amplitude_ripple, averaged_of, folded_row, integrate_period, regime, sample_row, Averaged,
    Mirror, Regime,
};
use crate::contact::{directions, wave_parts, ModalMotion};
use crate::jacobian::{contact_jacobian, force_partials, Out};
use crate::{excitation::Sinusoidal, params::ContactParams};
use std::f64::consts::PI;

/// ⟨F_Rz⟩, ⟨M_R⟩ and their partial derivatives with respect to the frozen
/// states, for the Co-Simulation solver's Jacobian in contact_mode = 2.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AveragedForces {
    pub f_rz: f64,
    pub m_r: f64,
    /// `d[0]` = ∂⟨F_Rz⟩/∂(w_R, ω_R), `d[1]` = ∂⟨M_R⟩/∂(w_R, ω_R).
    pub d: [[f64; 2]; 2],
    /// Contact evaluations used.
    pub evaluations: usize,
}

/// ⟨F_Rz⟩, ⟨M_R⟩ and ∂(⟨F_Rz⟩, ⟨M_R⟩)/∂(w_R, ω_R) in one pass: the period
/// average of the pointwise closed forms ([`force_partials`]) at the nodes
/// (and with the pieces and rules) of [`period_average`].
///
/// Why that is the derivative of the average: w_R and ω_R move the kink
/// instants t_k, and d/dp ∫ f = ∫ ∂f/∂p + Σ_k J_k ∂t_k/∂p, where J_k is the
/// jump of the integrand at t_k. Every kind of kink is a point where
/// the integrand is continuous: at lift-off and at the onset of full
/// contact δ = 0 at the zone's ends, so q ∈ [0, π] and every output move
/// continuously; at a stick-point birth the new pair appears at the one
/// point of tangency, splitting no finite interval; a stick point crossing
/// a zone edge meets δ = 0 there; the self-locking blend λ = min(a k R /
/// v_lock, 1) is continuous at the band edges. So the boundary terms vanish
/// and the pointwise partials are integrated alone. Where those are
/// unbounded (∂M_R/∂ω_R ∝ 1/sin α at a stick-point birth, an integrable
/// inverse square root) the pieces' end map t ∝ u² removes the singularity,
/// as it does for the values' square roots. The derivatives carry no error
/// estimate of their own; tests/averaged_model.rs checks them against
/// central differences of [`period_average`], kinked periods included.
///
/// [`period_average`]: super::period_average
pub fn averaged_force_partials(
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> AveragedForces {
    let rip = match regime(exc, w_r) {
        Regime::LiftedOff => return AveragedForces::default(),
        Regime::Constant => {
            let (c, d) = force_partials(p, &exc.at(0.0), w_r, omega_r);
            return AveragedForces {
                f_rz: c.f_rz,
                m_r: c.m_r,
                d,
                evaluations: 1,
            };
        }
        Regime::Varying(rip) => rip,
    };
    let node = |m: &ModalMotion, s1, c1, mirror: Mirror| {
        let (c, d) = force_partials(p, m, w_r, omega_r);
        let outs = [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2, c.kx0];
        let dir = directions(m);
        let parts = wave_parts(p, &dir, w_r, &c);
        // F_Rz and M_R are even about the mirror axis for every (w_R,
        // ω_R), hence so are their partials: the mirror doubles them.
        let k = if mirror.is_some() { 2.0 } else { 1.0 };
        let mut out = [0.0; 13];
        out[..9].copy_from_slice(&folded_row(outs, parts, (dir.w_hat, dir.r), s1, c1, mirror));
        out[9..].copy_from_slice(&[d[0][0], d[0][1], d[1][0], d[1][1]].map(|v| k * v));
        out
    };
    let (v, evaluations, _) = integrate_period(p, exc, rip, (w_r, omega_r), true, node);
    AveragedForces {
        f_rz: v[0],
        m_r: v[1],
        d: [[v[9], v[10]], [v[11], v[12]]],
        evaluations,
    }
}

/// The variables of [`AveragedJacobian::d`]: the frozen states and the
/// excitation's continuous inputs.
pub struct AvgVar;
impl AvgVar {
    pub const W_R: usize = 0;
    pub const OMEGA_R: usize = 1;
    pub const W1_HAT: usize = 2;
    pub const W2_HAT: usize = 3;
    pub const PHI_M: usize = 4;
    pub const F_S: usize = 5;
}

/// The averages of [`period_average`] with their partial derivatives.
///
/// [`period_average`]: super::period_average
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AveragedJacobian {
    pub avg: Averaged,
    /// ∂/∂[`AvgVar`] of f_rz, m_r, p_t, p_n, f_d1_cos, f_d1_sin, f_d2_cos,
    /// f_d2_sin (the fields of [`Averaged`], in that order); SI units.
    pub d: [[f64; 6]; 8],
    pub evaluations: usize,
}

/// Entries integrated by [`period_average_jacobian`]: 9 values, 8 × 6
/// partials.
const NJ: usize = 9 + 48;

/// [`period_average`] and the partial derivatives of all eight averages
/// with respect to w_R, ω_R, ŵ1, ŵ2, φm and f_s, in one pass: the pointwise
/// [`contact_jacobian`] at each node, chained through the motion of §7
/// (∂m/∂ŵ1, ∂ŵ2, ∂φm at the fixed phase ω_s t, and ∂ẇ/∂f_s = ẇ/f_s since
/// the phase, not the time, is the variable of the average). The kinks
/// move with all six and contribute nothing, for the reasons given at
/// [`averaged_force_partials`]. For fmi2GetDirectionalDerivative.
///
/// [`period_average`]: super::period_average
pub fn period_average_jacobian(
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> AveragedJacobian {
    let rip = match regime(exc, w_r) {
        Regime::LiftedOff => return AveragedJacobian::default(),
        // The values are constant, their derivatives along ŵ2 or φm are not
        // (the wave stops being ideal): integrated like any other period.
        Regime::Constant => amplitude_ripple(exc),
        Regime::Varying(rip) => rip,
    };
    let ws = exc.omega_s();
    let (w1h, w2h) = (exc.w1_hat, exc.w2_hat);
    let (sp, cp) = exc.phi_m.sin_cos();
    let tau = 2.0 * PI;
    let node = |m: &ModalMotion, s1: f64, c1: f64, _: Mirror| {
        let cj = contact_jacobian(p, m, w_r, omega_r);
        let c = &cj.value;
        let (s2, c2) = (s1 * cp + c1 * sp, c1 * cp - s1 * sp);
        let dirs = [
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, s1, 0.0, ws * c1, 0.0],
            [0.0, 0.0, 0.0, s2, 0.0, ws * c2],
            [0.0, 0.0, 0.0, w2h * c2, 0.0, -w2h * ws * s2],
            [0.0, 0.0, 0.0, 0.0, tau * w1h * c1, tau * w2h * c2],
        ];
        let mut out = [0.0; NJ];
        out[..9].copy_from_slice(&sample_row(
            [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2, c.kx0],
            s1,
            c1,
        ));
        for (k, dv) in dirs.iter().enumerate() {
            let d = cj.along(dv);
            let rows = [
                d[Out::F_RZ],
                d[Out::M_R],
                d[Out::P_T],
                d[Out::P_N],
                2.0 * d[Out::F_D1] * c1,
                2.0 * d[Out::F_D1] * s1,
                2.0 * d[Out::F_D2] * c1,
                2.0 * d[Out::F_D2] * s1,
            ];
            for (o, r) in rows.into_iter().enumerate() {
                out[9 + 6 * o + k] = r;
            }
        }
        out
    };
    let (v, evaluations, _) = integrate_period(p, exc, rip, (w_r, omega_r), false, node);
    AveragedJacobian {
        avg: averaged_of(&v),
        d: std::array::from_fn(|o| std::array::from_fn(|k| v[9 + 6 * o + k])),
        evaluations,
    }
}
