//! Amplitude and phase estimates of the instantaneous formulation's
//! signals, what USMStator outputs as i_hat, u_hat, w_hat and phi_m in
//! formulation 1: each signal x with its derivative over ω as a
//! quadrature pair, x̂ = hypot(x, ẋ/ω) (exact for a sinusoid at the
//! carrier), the modes' phasors W = (w sin θ + (ẇ/ω) cos θ) + j(w cos θ −
//! (ẇ/ω) sin θ) for φm, and those of i and u alike for the current's phase
//! against the voltage. For a model that composes the stator (the drive).
use crate::complex::C64;
use crate::envelope::{self, W_C, W_S};
use crate::instantaneous::{self as inst, idx, I_L, U_C, W, W_DOT};
use crate::params::StatorParams;

/// The estimates of both phases.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Estimates {
    /// Terminal voltage u = u_C + R_s(i − αẇ) of each phase, V.
    pub u: [f64; 2],
    pub i_hat: [f64; 2],
    pub u_hat: [f64; 2],
    pub w_hat: [f64; 2],
    /// arg W2 − arg W1 of the quadrature phasors, in (−π, π], rad.
    pub phi_m: f64,
    /// arg I − arg U of each phase's quadrature phasors ([`current_phase`]), rad.
    pub phi_i: [f64; 2],
}

/// The phase of a current phasor against its voltage's, arg I − arg U in
/// (−π, π] (> 0: the current leads, a capacitive load); 0 where either
/// vanishes (no phase to speak of).
pub fn current_phase(i: C64, u: C64) -> f64 {
    ratio_phase(current_ratio(i, u))
}

/// I U*, the phasor whose argument is [`current_phase`]: what a caller
/// keeps to take the phase (an `atan2`) only when it is read.
#[inline]
pub fn current_ratio(i: C64, u: C64) -> C64 {
    i * u.conj()
}

/// [`current_phase`] of its [`current_ratio`]: the argument, 0 for the
/// zero phasor.
#[inline]
pub fn ratio_phase(ratio: C64) -> f64 {
    if ratio.re == 0.0 && ratio.im == 0.0 {
        return 0.0;
    }
    ratio.arg()
}

/// The quadrature phasor X = (x sin θ + (ẋ/ω) cos θ) + j(x cos θ − (ẋ/ω) sin θ)
/// of a signal x = Im{X e^{jθ}} from its value and rate at θ (`sin_cos` = sin θ, cos θ).
pub fn quadrature(x: f64, x_dot: f64, omega: f64, sin_cos: (f64, f64)) -> C64 {
    let (sn, cs) = sin_cos;
    C64::new(x * sn + x_dot / omega * cs, x * cs - x_dot / omega * sn)
}

/// The estimates at state `x` (instantaneous, θ at index 8) with the
/// phases' source voltages `v_s` and modal forces `f_d`, carrier ω.
pub fn instantaneous(
    p: &StatorParams,
    x: &[f64; inst::N],
    v_s: [f64; 2],
    f_d: [f64; 2],
    omega: f64,
) -> Estimates {
    let (sn, cs) = x[inst::THETA].sin_cos();
    let mut e = Estimates::default();
    let mut phasors = [0.0; envelope::N];
    for q in 0..2 {
        let ph = &p.phase[q];
        let d = inst::phase_rhs(ph, x, q, v_s[q], f_d[q]);
        let [i, u_c, w, wd] = [I_L, U_C, W, W_DOT].map(|k| x[idx(q, k)]);
        let u = u_c + ph.r_s * (i - ph.alpha * wd);
        let du = d[1] + ph.r_s * (d[0] - ph.alpha * d[3]);
        e.u[q] = u;
        e.i_hat[q] = i.hypot(d[0] / omega);
        e.u_hat[q] = u.hypot(du / omega);
        e.w_hat[q] = w.hypot(wd / omega);
        let quad = |x, x_dot| quadrature(x, x_dot, omega, (sn, cs));
        e.phi_i[q] = current_phase(quad(i, d[0]), quad(u, du));
        phasors[envelope::idx(q, W_S)] = w * sn + wd / omega * cs;
        phasors[envelope::idx(q, W_C)] = w * cs - wd / omega * sn;
    }
    e.phi_m = envelope::modal_amplitudes(&phasors).phi_m;
    e
}
