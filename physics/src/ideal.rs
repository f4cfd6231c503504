//! Normalised ideal-wave results (13), (14) and F_Rz(q)
//! (docs/contact-model.md §8): the first oracle.
//!
//! Ideal wave: ŵ1 = ŵ2 = ŵ, |φm| = 90°, so ŵ, ψ and the contact are constant.
//! `v = v_R / v̂_h` is the rotor speed taken positive in the driving direction,
//! `q = k x0` the half contact length in wave phase (0 lift-off, π full contact).
//!
//! The paper's (13), (14) hold for case 1 (`cos q ≤ v ≤ 1`). The range rules of
//! §8 extend them to every `v` with one substitution: the half width of the
//! driving zone `θ = acos v` is clamped to the contact, `θ = min(acos v, q)`,
//! and `θ = 0` for `v > 1` (whole contact brakes, case 5a), `θ = q` for
//! `v < cos q` (whole contact drives, case 4).
use super::params::ContactParams;
use super::PhysicsError;
use std::f64::consts::PI;

/// g(q) = sin q − q cos q: the shape of F_Rz(q) (9); increasing on [0, π]
/// (g' = q sin q), g(0) = 0, g(π/2) = 1, g(π) = π.
#[inline]
pub fn g(q: f64) -> f64 {
    // Series near 0: sin q − q cos q = q³/3 − q⁵/30 + q⁷/840; the closed form
    // loses all relative precision there (eps/q²).
    if q.abs() < 1e-2 {
        let q2 = q * q;
        q * q2 * (1.0 / 3.0 - q2 * (1.0 / 30.0 - q2 / 840.0))
    } else {
        q.sin() - q * q.cos()
    }
}

/// Half width θ of the driving zone (wave phase) by the range rules of §8.
#[inline]
pub fn drive_half_width(v: f64, q: f64) -> f64 {
    v.clamp(-1.0, 1.0).acos().min(q)
}

/// The bracket of (13): `2 sin θ − 2 θ cos q − sin q + q cos q`, θ from
/// [`drive_half_width`]. It is (driving − braking) contact force in units of
/// 2n(c_N/k)ŵ, so the torque is ±μ R_w 2n(c_N/k)ŵ × bracket.
#[inline]
pub fn bracket(v: f64, q: f64) -> f64 {
    let th = drive_half_width(v, q);
    2.0 * th.sin() - 2.0 * th * q.cos() - g(q)
}

/// P_m / P̂ (13), P̂ = μ n c_N a ω_s ŵ², over the whole range of v (§8).
#[inline]
pub fn power_norm(v: f64, q: f64) -> f64 {
    2.0 * v * bracket(v, q)
}

/// p_t / P̂: the denominator of (14),
/// `2θ − q + sin 2θ + ½ sin 2q − 4 cos q sin θ`.
#[inline]
pub fn p_t_norm(v: f64, q: f64) -> f64 {
    let th = drive_half_width(v, q);
    2.0 * th - q + (2.0 * th).sin() + 0.5 * (2.0 * q).sin() - 4.0 * q.cos() * th.sin()
}

/// η_S/R (14) = (P_m/P̂) / (p_t/P̂). Meaningful in motoring (0 < v, P_m > 0);
/// elsewhere it is the bare ratio. 0 where p_t = 0 (q = 0).
#[inline]
pub fn efficiency(v: f64, q: f64) -> f64 {
    let d = p_t_norm(v, q);
    if d == 0.0 {
        0.0
    } else {
        power_norm(v, q) / d
    }
}

/// Driving torque in the driving direction over its Coulomb limit,
/// M_R/(μ F_Rz R_w) = bracket / g(q), in [−1, 1] (+1: whole contact drives).
#[inline]
pub fn torque_norm(v: f64, q: f64) -> f64 {
    let gq = g(q);
    if gq == 0.0 {
        0.0
    } else {
        bracket(v, q) / gq
    }
}

/// P̂ = μ n c_N a ω_s ŵ² (13), W.
#[inline]
pub fn p_hat(p: &ContactParams, omega_s: f64, w_hat: f64) -> f64 {
    p.mu * p.n * p.c_n() * p.a * omega_s * w_hat * w_hat
}

/// v̂_h = a k ω_s ŵ (14): crest speed of the surface points, m/s.
#[inline]
pub fn v_h_hat(p: &ContactParams, omega_s: f64, w_hat: f64) -> f64 {
    p.a * p.k() * omega_s * w_hat
}

/// F_Rz(q) = 2n(c_N/k) ŵ (sin q − q cos q) (9) with w_R = ŵ cos q, N.
#[inline]
pub fn f_rz_of_q(p: &ContactParams, w_hat: f64, q: f64) -> f64 {
    2.0 * p.n * p.cn_k * w_hat * g(q.clamp(0.0, PI))
}

/// F_Rz (9) for a constant amplitude ŵ ≥ 0 and any w_R, including full
/// contact (w_R ≤ −ŵ: F_Rz = −2π n (c_N/k) w_R) and lift-off (0). N.
pub fn f_rz_of_w_r(p: &ContactParams, w_hat: f64, w_r: f64) -> f64 {
    let w_hat = w_hat.abs();
    if w_r >= w_hat {
        0.0
    } else if w_r <= -w_hat {
        -2.0 * PI * p.n * p.cn_k * w_r
    } else {
        f_rz_of_q(p, w_hat, kx0(w_hat, w_r))
    }
}

/// k x0 for a constant amplitude: acos(w_R/ŵ), π in full contact, 0 lifted off.
#[inline]
pub fn kx0(w_hat: f64, w_r: f64) -> f64 {
    let w_hat = w_hat.abs();
    if w_r >= w_hat {
        0.0
    } else if w_r <= -w_hat {
        PI
    } else {
        (w_r / w_hat).acos()
    }
}

/// Inverse of g on [0, π]: q with sin q − q cos q = y, for 0 ≤ y ≤ π.
/// Safeguarded Newton (g' = q sin q) inside a shrinking bisection bracket.
pub fn q_of_g(y: f64) -> Result<f64, PhysicsError> {
    if !y.is_finite() || !(0.0..=PI * (1.0 + 1e-15)).contains(&y) {
        return Err(PhysicsError::OutOfRange("sin q - q cos q", y));
    }
    if y >= PI {
        return Ok(PI);
    }
    if y == 0.0 {
        return Ok(0.0);
    }
    let (mut lo, mut hi) = (0.0_f64, PI);
    // Start from the small-q inverse (q³/3 = y), good up to q ≈ 1.
    let mut q = (3.0 * y).cbrt().min(PI * 0.99);
    for _ in 0..200 {
        let r = g(q) - y;
        if r == 0.0 {
            return Ok(q);
        }
        if r > 0.0 {
            hi = q;
        } else {
            lo = q;
        }
        let d = q * q.sin();
        let mut next = if d > 0.0 { q - r / d } else { f64::NAN };
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - q).abs() <= 4.0 * f64::EPSILON * q.max(1e-300)
            || hi - lo <= 4.0 * f64::EPSILON * hi
        {
            return Ok(next);
        }
        q = next;
    }
    Err(PhysicsError::NoConvergence("q(F_N)", format!("y = {y}")))
}

/// q = k x0 at which F_Rz(q) = F_N for an ideal wave of amplitude ŵ (9).
/// Err(OutOfRange) if F_N < 0, non-finite, or beyond full contact
/// (F_N > 2π n (c_N/k) ŵ: the contact is then the whole wavelength, q = π and
/// w_R < −ŵ; use [`f_rz_of_w_r`]).
pub fn q_of_f_n(p: &ContactParams, w_hat: f64, f_n: f64) -> Result<f64, PhysicsError> {
    if !f_n.is_finite() || f_n < 0.0 {
        return Err(PhysicsError::OutOfRange("F_N", f_n));
    }
    let scale = 2.0 * p.n * p.cn_k * w_hat.abs();
    if !(scale.is_finite() && scale > 0.0) {
        return Err(PhysicsError::OutOfRange("w_hat", w_hat));
    }
    let y = f_n / scale;
    if y > PI {
        return Err(PhysicsError::OutOfRange("F_N", f_n));
    }
    q_of_g(y)
}

/// Mechanical output of the ideal wave in SI, by (13), (14): for amplitude ŵ,
/// half contact length q, feeding ω_s and speed ratio v. Returns
/// (|M_R| in the driving direction (N·m), P_m (W), p_t (W), η).
pub fn ideal_point(
    p: &ContactParams,
    omega_s: f64,
    w_hat: f64,
    q: f64,
    v: f64,
) -> (f64, f64, f64, f64) {
    let ph = p_hat(p, omega_s, w_hat);
    let torque = p.mu * p.r_w * 2.0 * p.n * p.cn_k * w_hat * bracket(v, q);
    (
        torque,
        ph * power_norm(v, q),
        ph * p_t_norm(v, q),
        efficiency(v, q),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g_series_and_closed_form_agree() {
        for &q in &[0.0099_f64, 0.01, 0.0101] {
            let closed = q.sin() - q * q.cos();
            // The closed form itself is only good to eps/q² ≈ 2e-12 here.
            assert!((g(q) - closed).abs() <= 1e-10 * closed);
        }
        assert!((g(PI / 2.0) - 1.0).abs() < 1e-15);
        assert!((g(PI) - PI).abs() < 1e-15);
    }

    #[test]
    fn q_of_g_inverts() {
        for i in 0..=1000 {
            let q = PI * i as f64 / 1000.0;
            let back = q_of_g(g(q)).unwrap_or(f64::NAN);
            // Near π, g is flat (g' = q sin q → 0): q is ill-conditioned there.
            let tol = if q > 3.1 { 1e-6 } else { 1e-9 };
            assert!((back - q).abs() <= tol, "q = {q}, back = {back}");
        }
        assert!(q_of_g(-1.0).is_err());
        assert!(q_of_g(f64::NAN).is_err());
        assert!(q_of_g(4.0).is_err());
    }

    #[test]
    fn range_rules_are_continuous() {
        // At v = cos q (case 1 → case 4) and at v = 1 (case 1 → 5a); at v = 1
        // the driving zone opens like acos v ≈ √(2(1 − v)).
        for &q in &[0.3, 1.0, PI / 2.0, 2.2, 3.0] {
            let c: f64 = q.cos();
            for &v0 in &[c, 1.0] {
                let a = power_norm(v0 - 1e-14, q);
                let b = power_norm(v0 + 1e-14, q);
                assert!((a - b).abs() < 1e-5, "q = {q}, v = {v0}: {a} vs {b}");
            }
        }
        // All braking: torque −1, all driving: +1.
        assert!((torque_norm(1.5, 1.0) + 1.0).abs() < 1e-14);
        assert!((torque_norm(0.1, 1.0) - 1.0).abs() < 1e-14);
        assert!((torque_norm(-2.0, 2.5) - 1.0).abs() < 1e-14);
    }
}
