//! Axial equilibrium: w_R such that F_Rz = F_N (docs/contact-model.md §6).
//!
//! F_Rz (9) depends on the wave only through ŵ (the pressure ignores slip), so
//! it is taken here in closed form, [`f_rz_of_w_r`], and for sinusoidal
//! excitation averaged over the period with the same quadrature as
//! [`period_average`](super::average::period_average). F_Rz is
//! non-increasing in w_R with dF_Rz/dw_R = −2n(c_N/k)·k x0 (Leibniz: the
//! overlap vanishes at the contact edge), which a safeguarded Newton uses.
// `!(x > y)` is deliberate: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
use super::average::{amplitude_range, amplitude_ripple, integrate_unit};
use super::ideal::{f_rz_of_w_r, kx0, q_of_g};
use super::{excitation::Sinusoidal, params::ContactParams, PhysicsError};
use std::f64::consts::PI;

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
///
/// F_N = 0 gives the edge of lift-off, w_R = ŵ (ŵ_max over the period).
/// F_N < 0 or non-finite, or a non-finite amplitude: `Err(OutOfRange)`.
pub fn axial_equilibrium(
    p: &ContactParams,
    exc: &Excitation,
    f_n: f64,
) -> Result<f64, PhysicsError> {
    if !f_n.is_finite() || f_n < 0.0 {
        return Err(PhysicsError::OutOfRange("F_N", f_n));
    }
    check_params(p)?;
    match exc {
        Excitation::Amplitude(w_hat) => {
            if !w_hat.is_finite() {
                return Err(PhysicsError::OutOfRange("w_hat", *w_hat));
            }
            Ok(equilibrium_constant(p, w_hat.abs(), f_n)?)
        }
        Excitation::Sinusoidal(s) => {
            for (name, v) in [
                ("w1_hat", s.w1_hat),
                ("w2_hat", s.w2_hat),
                ("phi_m", s.phi_m),
            ] {
                if !v.is_finite() {
                    return Err(PhysicsError::OutOfRange(name, v));
                }
            }
            let (w_min, w_max) = amplitude_range(s);
            // Constant ŵ (ideal wave, or a still stator): closed form.
            if w_max - w_min <= 1e-14 * w_max || s.is_ideal() {
                return equilibrium_constant(p, w_max, f_n);
            }
            equilibrium_sinusoidal(p, s, f_n)
        }
    }
}

fn check_params(p: &ContactParams) -> Result<(), PhysicsError> {
    for (name, v) in [("n", p.n), ("c_N/k", p.cn_k)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(PhysicsError::OutOfRange(name, v));
        }
    }
    Ok(())
}

/// Constant amplitude: full contact `w_R = −F_N k / (2π n c_N)` (§6) once
/// F_N ≥ 2π n (c_N/k) ŵ, else w_R = ŵ cos q with q from (9).
fn equilibrium_constant(p: &ContactParams, w_hat: f64, f_n: f64) -> Result<f64, PhysicsError> {
    if f_n == 0.0 {
        return Ok(w_hat);
    }
    let full = 2.0 * PI * p.n * p.cn_k * w_hat;
    if f_n >= full {
        return Ok(-f_n / (2.0 * PI * p.n * p.cn_k));
    }
    let q = q_of_g(f_n / (2.0 * p.n * p.cn_k * w_hat))?;
    Ok(w_hat * q.cos())
}

/// ⟨F_Rz⟩ over the carrier period at frozen w_R (closed form in ŵ(t)), and
/// ⟨k x0⟩. Independent of ω_R and of f_s. Returns (⟨F_Rz⟩ N, ⟨k x0⟩ rad).
pub fn mean_axial_force(p: &ContactParams, exc: &Sinusoidal, w_r: f64) -> (f64, f64) {
    let (a, h, gamma) = amplitude_ripple(exc);
    let (w_min, w_max) = amplitude_range(exc);
    if w_r >= w_max {
        return (0.0, 0.0);
    }
    if w_max - w_min <= 1e-14 * w_max || exc.is_ideal() {
        return (f_rz_of_w_r(p, w_max, w_r), kx0(w_max, w_r));
    }
    // Cuts where ŵ(t) = |w_R|: lift-off or onset of full contact.
    let mut cuts = [0.0_f64; 2];
    let mut nc = 0;
    let lvl = w_r * w_r;
    if w_r != 0.0 && h > 0.0 {
        let c = (a - lvl) / h;
        if c > -1.0 && c < 1.0 {
            let ac = c.acos();
            for root in [ac - gamma, -ac - gamma] {
                let x = (root / (2.0 * PI)).rem_euclid(1.0);
                if x.is_finite() {
                    cuts[nc] = if x >= 1.0 { 0.0 } else { x };
                    nc += 1;
                }
            }
        }
    }
    let cuts = &mut cuts[..nc];
    cuts.sort_unstable_by(|x, y| x.total_cmp(y));
    let mut f = |x: f64| -> [f64; 2] {
        let w = (a - h * (2.0 * PI * x + gamma).cos()).max(0.0).sqrt();
        [f_rz_of_w_r(p, w, w_r), kx0(w, w_r)]
    };
    let scales = [2.0 * PI * p.n * p.cn_k * (w_max + (-w_r).max(0.0)), PI];
    let (v, _) = integrate_unit(cuts, &mut f, &scales, 1e-10);
    (v[0], v[1])
}

/// Safeguarded Newton on ⟨F_Rz⟩(w_R) = F_N inside a bisection bracket.
fn equilibrium_sinusoidal(
    p: &ContactParams,
    s: &Sinusoidal,
    f_n: f64,
) -> Result<f64, PhysicsError> {
    let (_, w_max) = amplitude_range(s);
    if f_n == 0.0 {
        return Ok(w_max);
    }
    let c_full = 2.0 * PI * p.n * p.cn_k;
    // ⟨F_Rz⟩(hi) = 0 < F_N; at lo every instant is in full contact and
    // ⟨F_Rz⟩(lo) = −c_full·lo ≥ F_N.
    let mut hi = w_max;
    let mut lo = -w_max - f_n / c_full;
    // Start from the constant-amplitude answer at the rms amplitude.
    let (a, _, _) = amplitude_ripple(s);
    let mut w = equilibrium_constant(p, a.sqrt(), f_n).unwrap_or(0.5 * (lo + hi));
    if !(w > lo && w < hi) {
        w = 0.5 * (lo + hi);
    }
    let scale = w_max + f_n / c_full;
    for _ in 0..100 {
        let (f, kx0_mean) = mean_axial_force(p, s, w);
        let r = f - f_n;
        if r.abs() <= 1e-10 * f_n {
            return Ok(w);
        }
        if r > 0.0 {
            lo = w;
        } else {
            hi = w;
        }
        let slope = -2.0 * p.n * p.cn_k * kx0_mean;
        let mut next = if slope < 0.0 { w - r / slope } else { f64::NAN };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (hi - lo) <= 1e-15 * scale {
            return Ok(next);
        }
        w = next;
    }
    Err(PhysicsError::NoConvergence(
        "axial equilibrium",
        format!("F_N = {f_n}, bracket [{lo}, {hi}]"),
    ))
}
