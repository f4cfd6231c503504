//! The period average's integrand: the contact's integrated outputs
//! (docs/contact-model.md §3–§5, §7 "Quadrature"): [`Loads`], the closed
//! form of [`evaluate`](super::evaluate) inlined into the average's loop
//! with a shorter path for case 1 ([`loads`]), and the modal forces in the
//! wave's frame ([`wave_parts`]), which the folded average turns into the
//! mirror instant's (F_d1, F_d2).

use super::{
    contact, directions, directions_with, integrals_to_outputs, self_locking_blend, stick_point,
    Contact, Directions, Frame, ModalMotion, Wave,
};
use crate::params::ContactParams;

/// The outputs a period average integrates (SI units, as in [`Contact`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Loads {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1: f64,
    pub f_d2: f64,
    /// k·x0, rad.
    pub kx0: f64,
    /// (F_d1, F_d2) in the wave's frame (N), [`Directions::modal_forces`]:
    /// `f_n` along the wave position (sin φ, cos φ) (−n c_N/k times the
    /// pressure moment ∫δ cos θ), `f_a`, `f_b` along the surface velocity
    /// (cos β, sin β) and across it (sin β, −cos β) (the friction sums
    /// over cos(θ+ψ), sin(θ+ψ)). They depend on the motion through ŵ, R and
    /// ψ alone, `f_b` odd and the others even in sin ψ.
    pub f_n: f64,
    pub f_a: f64,
    pub f_b: f64,
    /// ŵ and R = |(ẇ1, ẇ2)| of the motion (m, m/s): the mirror instant of
    /// a folded period average has the same ([`directions_with`]).
    pub w_hat: f64,
    pub r: f64,
}

/// [`evaluate`]'s integrated outputs, inlined into a loop over many
/// instants (the period average), with a shorter path for the common case 1
/// (both stick points inside a partial contact, B D B).
///
/// In case 1 the signed sums depend on the stick points θ_l = −kx_c − α,
/// θ_r = −kx_c + α only through their sines and cosines (which need no
/// angle) and through θ_r − θ_l = 2α: kx_c, the one atan of the frame, is
/// not needed. Case 1 itself is l ≥ −q and θ_r ≤ q, i.e. α + |kx_c| ≤ q with
/// α + |kx_c| ∈ (0, 3π/2) and q ∈ (0, π): sin(α + |kx_c|) ≥ 0 and
/// cos(α + |kx_c|) ≥ cos q, both products of known sines and cosines. Near
/// that boundary (within 1e-12), and in every other case, the general
/// closed form runs as it is.
///
/// [`evaluate`]: super::evaluate
#[inline(always)]
pub fn loads(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Loads {
    if let Some(l) = case1_loads(p, m, w_r, omega_r) {
        return l;
    }
    let c = contact(p, m, w_r, omega_r);
    let d = directions(m);
    let [f_n, f_a, f_b] = wave_parts(p, &d, w_r, &c);
    Loads {
        f_rz: c.f_rz,
        m_r: c.m_r,
        p_t: c.p_t,
        p_n: c.p_n,
        f_d1: c.f_d1,
        f_d2: c.f_d2,
        kx0: c.kx0,
        f_n,
        f_a,
        f_b,
        w_hat: d.w_hat,
        r: d.r,
    }
}

/// [`Loads::f_n`], `f_a`, `f_b` of the contact `c` at a motion with
/// directions `d`: f_n
/// from the pressure moment n1 = ŵ(q + sin q cos q) − 2 w_R sin q (0
/// without contact), the friction parts by projecting the rest of
/// (F_d1, F_d2) on (cos β, sin β) and (sin β, −cos β).
#[inline(always)]
pub fn wave_parts(p: &ContactParams, d: &Directions, w_r: f64, c: &Contact) -> [f64; 3] {
    let n1 = if w_r < d.w_hat {
        let cq = (w_r / d.w_hat).clamp(-1.0, 1.0);
        let sq = ((1.0 - cq) * (1.0 + cq)).sqrt();
        d.w_hat * (c.kx0 + sq * cq) - 2.0 * w_r * sq
    } else {
        0.0
    };
    let f_n = -p.n * p.cn_k * n1;
    let (g1, g2) = (c.f_d1 - f_n * d.s_phi, c.f_d2 - f_n * d.c_phi);
    [
        f_n,
        g1 * d.c_beta + g2 * d.s_beta,
        g1 * d.s_beta - g2 * d.c_beta,
    ]
}

/// [`loads`] in case 1 with a clear margin, else None.
// `!(x < y)` is deliberate: a NaN must take the general path.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn case1_loads(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Option<Loads> {
    // Margin on the sine and cosine tests: ties go to the general path.
    const MARGIN: f64 = 1e-12;
    let w_hat = (m.w1 * m.w1 + m.w2 * m.w2).sqrt();
    let r = (m.w1_dot * m.w1_dot + m.w2_dot * m.w2_dot).sqrt();
    // Partial contact and surface motion only.
    if !(w_r < w_hat && w_r > -w_hat && r > 0.0) {
        return None;
    }
    // Two reciprocals for the six quotients (to rounding the same); the
    // compiler shares them with `directions_with`'s.
    let (iw, ir) = (1.0 / w_hat, 1.0 / r);
    let Directions {
        s_phi,
        c_phi,
        s_beta,
        c_beta,
        ..
    } = directions_with(m, w_hat, r);
    let s_psi = s_phi * c_beta + c_phi * s_beta;
    let c_psi = c_phi * c_beta - s_phi * s_beta;
    // d_sp of `paper_frame` (cos ψ = 0 is left to the general path).
    let d_sp = if c_psi > 0.0 {
        -1.0
    } else if c_psi < 0.0 {
        1.0
    } else {
        return None;
    };
    let ak = p.a * p.k();
    let v_hat = ak * r;
    let v_r = omega_r * p.r_w;
    let cp = d_sp * v_r / ak * ir;
    if !(cp.abs() < 1.0) {
        return None;
    }
    let sa = ((1.0 - cp) * (1.0 + cp)).sqrt();
    // sin, cos of kx_c ∈ (−π/2, π/2) (cos kx_c > 0 here).
    let (s_k, c_k) = (-d_sp * s_psi, -d_sp * c_psi);
    let cq = (w_r * iw).clamp(-1.0, 1.0);
    let sin_sum = sa * c_k + cp * s_k.abs();
    let cos_sum = cp * c_k - sa * s_k.abs();
    if !(sin_sum > MARGIN && cos_sum > cq + MARGIN) {
        return None;
    }
    let (q, sq) = (cq.acos(), ((1.0 - cq) * (1.0 + cq)).sqrt());
    let alpha = cp.acos();
    let f = Frame {
        w_hat,
        r,
        s_phi,
        c_phi,
        s_beta,
        c_beta,
        s_psi,
        c_psi,
        v_hat,
        v_r,
        kx_c: f64::NAN, // not needed in case 1
        d_sp,
    };
    let wave = Wave {
        w_hat,
        w_r,
        s_psi,
        c_psi,
    };
    // The stick points shifted by +kx_c (θ = ∓α): only their difference
    // enters the sums, and their sines and cosines are those of θ itself.
    let stick = |th: f64, sv: f64| stick_point(th, sv, cp, s_k, c_k, d_sp);
    let z0 = 2.0 * (w_hat * sq - w_r * q);
    let n1 = w_hat * (q + sq * cq) - 2.0 * w_r * sq;
    // B D B: first = last = −1, θ_l enters D (−1 before it), θ_r leaves (+1).
    let g_hi = wave.anti(&wave.at(q, sq, cq));
    let g_lo = wave.anti(&wave.at(-q, -sq, cq));
    let g_l = wave.anti(&stick(-alpha, -sa));
    let g_r = wave.anti(&stick(alpha, sa));
    let mut t = [0.0; 3];
    for i in 0..3 {
        t[i] = d_sp * (g_lo[i] - g_hi[i] + 2.0 * (g_r[i] - g_l[i]));
    }
    self_locking_blend(p, &f, z0, n1, &mut t);
    let mut out = Contact::default();
    integrals_to_outputs(p, &f, z0, n1, &t, &mut out);
    let kk = p.n * p.cn_k;
    let akmu = ak * p.mu;
    Some(Loads {
        f_rz: out.f_rz,
        m_r: out.m_r,
        p_t: out.p_t,
        p_n: out.p_n,
        f_d1: out.f_d1,
        f_d2: out.f_d2,
        kx0: q,
        f_n: -kk * n1,
        f_a: kk * akmu * t[1],
        f_b: kk * akmu * t[2],
        w_hat,
        r,
    })
}
