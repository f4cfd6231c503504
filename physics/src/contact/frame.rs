//! The §2 wave frame of one instant (docs/contact-model.md §2; eq. 3–5):
//! the directions of the modal motion ([`Directions`]: ŵ, R, φ, β through
//! their sines and cosines), the frame the closed form works in (`Frame`,
//! with ψ = φ + β, v̂_h, v_R) and the paper's frame (4), (5) (kx_c, d_sp).

use super::ModalMotion;
use crate::params::ContactParams;
use std::f64::consts::FRAC_PI_2;

/// Paper frame (4), (5) from sin ψ, cos ψ: (kx_c, d_sp), kx_c ∈ (−π/2, π/2],
/// with the cos ψ = 0 rule of §2.
#[inline]
fn paper_frame(s_psi: f64, c_psi: f64) -> (f64, f64) {
    let (kx_c, d_sp) = if c_psi > 0.0 {
        ((s_psi / c_psi).atan(), -1.0)
    } else if c_psi < 0.0 {
        ((s_psi / c_psi).atan(), 1.0)
    } else if s_psi < 0.0 {
        (FRAC_PI_2, 1.0) // ψ ≡ −π/2
    } else {
        (FRAC_PI_2, -1.0) // ψ ≡ π/2
    };
    // atan of a huge ratio can round to −π/2; the same wave with kx_c = π/2.
    if kx_c <= -FRAC_PI_2 {
        (FRAC_PI_2, -d_sp)
    } else {
        (kx_c, d_sp)
    }
}

/// The §2 wave frame of one instant, eq. (3)–(5).
#[derive(Clone, Copy)]
pub(super) struct Frame {
    pub(super) w_hat: f64,
    pub(super) r: f64,
    pub(super) s_phi: f64,
    pub(super) c_phi: f64,
    pub(super) s_beta: f64,
    pub(super) c_beta: f64,
    pub(super) s_psi: f64,
    pub(super) c_psi: f64,
    pub(super) v_hat: f64,
    pub(super) v_r: f64,
    pub(super) kx_c: f64,
    pub(super) d_sp: f64,
}

#[inline(always)]
pub(super) fn frame(p: &ContactParams, m: &ModalMotion, omega_r: f64) -> Frame {
    let k = p.k();
    let Directions {
        w_hat,
        r,
        s_phi,
        c_phi,
        s_beta,
        c_beta,
    } = directions(m);
    let s_psi = s_phi * c_beta + c_phi * s_beta;
    let c_psi = c_phi * c_beta - s_phi * s_beta;
    let (kx_c, d_sp) = if r > 0.0 {
        paper_frame(s_psi, c_psi)
    } else {
        (0.0, 0.0)
    };
    Frame {
        w_hat,
        r,
        s_phi,
        c_phi,
        s_beta,
        c_beta,
        s_psi,
        c_psi,
        v_hat: p.a * k * r,
        v_r: omega_r * p.r_w,
        kx_c,
        d_sp,
    }
}

/// The directions of a modal motion (§2, as [`evaluate`] forms them): ŵ,
/// R = |(ẇ1, ẇ2)|, (sin φ, cos φ) = (w1, w2)/ŵ and (sin β, cos β) =
/// (ẇ2, ẇ1)/R, each (0, 1) where ŵ or R is 0.
///
/// [`evaluate`]: super::evaluate
#[derive(Debug, Clone, Copy)]
pub struct Directions {
    pub w_hat: f64,
    pub r: f64,
    pub s_phi: f64,
    pub c_phi: f64,
    pub s_beta: f64,
    pub c_beta: f64,
}

/// [`Directions`] of `m`, by division (the §2 frame of [`evaluate`]).
///
/// [`evaluate`]: super::evaluate
#[inline(always)]
pub fn directions(m: &ModalMotion) -> Directions {
    let w_hat = (m.w1 * m.w1 + m.w2 * m.w2).sqrt();
    let r = (m.w1_dot * m.w1_dot + m.w2_dot * m.w2_dot).sqrt();
    let (s_phi, c_phi) = if w_hat > 0.0 {
        (m.w1 / w_hat, m.w2 / w_hat)
    } else {
        (0.0, 1.0)
    };
    let (s_beta, c_beta) = if r > 0.0 {
        (m.w2_dot / r, m.w1_dot / r)
    } else {
        (0.0, 1.0)
    };
    Directions {
        w_hat,
        r,
        s_phi,
        c_phi,
        s_beta,
        c_beta,
    }
}

/// [`Directions`] of `m` whose ŵ and R are known (the mirror instant of
/// the period average has those of its partner; [`loads`]' case 1): two
/// reciprocals for the four quotients, to rounding [`directions`].
///
/// [`loads`]: super::loads
#[inline(always)]
pub fn directions_with(m: &ModalMotion, w_hat: f64, r: f64) -> Directions {
    let (iw, ir) = (1.0 / w_hat, 1.0 / r);
    let (s_phi, c_phi) = if w_hat > 0.0 {
        (m.w1 * iw, m.w2 * iw)
    } else {
        (0.0, 1.0)
    };
    let (s_beta, c_beta) = if r > 0.0 {
        (m.w2_dot * ir, m.w1_dot * ir)
    } else {
        (0.0, 1.0)
    };
    Directions {
        w_hat,
        r,
        s_phi,
        c_phi,
        s_beta,
        c_beta,
    }
}

impl Directions {
    /// (F_d1, F_d2) from their wave-frame components ([`Loads::f_n`]).
    ///
    /// [`Loads::f_n`]: super::Loads::f_n
    #[inline(always)]
    pub fn modal_forces(&self, f_n: f64, f_a: f64, f_b: f64) -> (f64, f64) {
        (
            f_n * self.s_phi + f_a * self.c_beta + f_b * self.s_beta,
            f_n * self.c_phi + f_a * self.s_beta - f_b * self.c_beta,
        )
    }
}
