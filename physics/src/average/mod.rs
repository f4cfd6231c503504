//! Period average of the contact over one carrier period, for sinusoidal
//! excitation with w_R and ω_R frozen (the fast system-level mode).
//!
//! # What is known of the integrand, and how it is used (docs/contact-model.md §7)
//!
//! - Half-period symmetry: t → t + T_s/2 negates (w1, w2, ẇ1, ẇ2), which
//!   leaves ŵ, R and ψ, hence F_Rz, M_R, p_t, p_n, k x0, unchanged and negates
//!   F_d1, F_d2 (odd harmonics only). F_d·cos ω_s t and F_d·sin ω_s t then have
//!   period T_s/2 as well: every output is integrated over one half period.
//! - Mirror symmetry: about the extrema x_a of ŵ² (and R²), the reflection
//!   x → 2x_a − x keeps ŵ, R and cos ψ (ŵR cos ψ = ŵ1 ŵ2 ω_s sin φm is
//!   constant) and negates sin ψ (ŵR sin ψ = ½ dŵ²/dt), for any amplitudes
//!   and φm. Time reversal alone would flip the surface speed against v_R;
//!   together with the mirror about the crest (k x_c → −k x_c) it does not:
//!   the contact zone, the pressure and the slip distribution are reflected
//!   about the crest, so F_Rz, M_R, p_t, k x0 and the wave-frame components
//!   f_n, f_a of (F_d1, F_d2) are even, p_n and f_b odd (`Loads::f_n`). A
//!   kinked period is integrated over [x_a, x_a + ½] only, each node giving
//!   the mirror instant's row too, from the same contact evaluation and
//!   that instant's own directions (`integrate_folded`); the trapezoid of a
//!   kink-free period evaluates half of its nodes. ⟨p_n⟩ is then 0
//!   exactly, as it must be at frozen w_R.
//! - Kinks at known instants. ŵ²(t) and R²(t)/ω_s² = ẇ1² + ẇ2² are
//!   `A ∓ h cos(2ω_s t + γ)` ([`amplitude_ripple`]), so lift-off (ŵ = w_R),
//!   onset of full contact (ŵ = −w_R), the birth of a pair of stick points
//!   (a k R = |v_R|) and the edges of the self-locking band (a k R = v_lock)
//!   are found in closed form. A stick point crossing a contact edge (slip
//!   zero at k x = ±q) is a root of a cubic in cos(2ω_s t + γ)
//!   (`edge_crossings`), also found exactly, none missed.
//! - Without any such instant (the common case at the rated point, e.g.
//!   φm = −60°, F_N = 400 N: partial contact throughout, no stick-point
//!   birth) the integrand is periodic and analytic: the trapezoid rule,
//!   spectrally accurate for it, with nested doubling from 12 nodes
//!   (`periodic_trapezoid`). The same closed forms place the integrand's
//!   complex singularities (`strip_sources`), which gives the rate at which
//!   the error falls: T_24 is accepted from |T_24 − T_12| alone. With the
//!   grid laid from a mirror axis the nodes pair with their mirrors: 13
//!   evaluations for T_24 there (24 unfolded, 32 with the rate observed
//!   over three levels).
//! - Each evaluation is `contact::loads`: the closed form of
//!   `contact::evaluate` inlined into the loop, with sin ω_s t, cos ω_s t by
//!   rotation along the trapezoid's nodes (one `sin_cos` and a polynomial
//!   per node on a Gauss piece, `sin_cos_near`) and, in case 1 (the rated
//!   point's case at every instant), without the atan of the frame.
//! - With kinks, every output is an analytic function of t between them,
//!   and each cut knows its `Kink`: a square root on one side only
//!   (lift-off and full contact: the partial-contact side; a stick-point
//!   birth: the side with stick points), analytic on both (edge
//!   crossings), or other. A piece end where this piece has the square
//!   root is mapped (t ∝ u² there, `Map`): the √ and ^{3/2} behaviour
//!   becomes analytic in u; the other ends keep s′ = 1. A piece end that
//!   is a cut but unmapped (an edge crossing, or the analytic side of a
//!   square root) with a cut whose square root reaches this piece less
//!   than the piece's length beyond it has the map anchored at that
//!   branch point instead (`Known::anchored`): the expression continues
//!   through the unmapped cut, and a branch point 1e-6 of the half period
//!   outside the piece would make its Gauss rule converge algebraically,
//!   which the error estimate below cannot see.
//! - The levels without a real root are complex singularities at a known
//!   real part and distance σ (`singular_sites`). A piece that holds one
//!   with σ small against its length is split at its real part, and every
//!   piece starts with the smallest Gauss–Legendre rule (10, 14, 20, 24,
//!   30, 40, 80 nodes) that the Bernstein ellipse through the nearest
//!   singularity says converges (`first_order`). The error is estimated
//!   without extra evaluations from the last two discrete Legendre
//!   coefficients of the samples: for geometric convergence the Gauss error
//!   is about their square over the integrand's size, with a margin of ρ²
//!   (ρ the rate). A piece whose estimate fails is re-done with a rule of
//!   at least 1.6× the nodes, or halved when its observed decay says a
//!   larger rule would not do. Fixed-size arrays: no heap. The bench's
//!   non-ideal case: 34 evaluations folded (10 + 24 on the half between
//!   the axes), 58 unfolded (10 + 24 + 24), 110 before the split and the
//!   one-sided maps. [`averaged_force_partials`] folds as well (the
//!   partials of F_Rz and M_R are even); [`period_average_jacobian`] does
//!   not (the motion's derivatives along ŵ1, ŵ2, φm, f_s do not map onto
//!   the mirror's): it integrates the whole half period, with the pieces
//!   of before.
//! - The partial derivatives of the averages ([`period_average_jacobian`],
//!   [`averaged_force_partials`]) ride along at the same nodes: the
//!   integrand is continuous at every kink, so the moving kink instants add
//!   no boundary terms.
//! - Ideal wave (`Sinusoidal::is_ideal`): the contact is constant and the
//!   modal reactions rotate rigidly with the wave: one evaluation.
//!
//! Accuracy (tests/envelope.rs, against an independent adaptive quadrature
//! over the full period): every output within 3.0e-2 of (1e-9 relative +
//! 1e-12 of its natural scale) in random configurations, within 2.4e-2 of
//! it in periods with a singularity brought near the real axis, within
//! 3.9e-2 of it in random kink-free periods, the tolerance here being
//! `REL_TOL` = 1e-10 on conservative estimates; within 0.15 of it over
//! 1000 random configurations (`sweep_1000`). The first method
//! (adaptive G7/K15 with its pessimistic |K15 − G7| estimate, all pieces
//! bisected, edge crossings searched by sampling) needed 90–150 evaluations
//! at the rated point and a tolerance of 3e-7.
//!
//! # Files
//!
//! - this one: the public averages ([`period_average`],
//!   [`period_average_report`], [`AverageReport`]), the regimes of a period,
//!   the integrand's rows, the ripple of ŵ² and R² ([`amplitude_ripple`]),
//!   and `integrate_period`, which puts the pieces below together
//!   (docs/contact-model.md §7, "What is averaged", "Quadrature");
//! - `partials.rs`: the averages' partial derivatives,
//!   [`period_average_jacobian`] and [`averaged_force_partials`] (§7,
//!   "Partial derivatives of the averages");
//! - `kinks.rs`: the kink instants in closed form (level crossings, the
//!   edge crossings' cubic and its roots), the complex singularities and
//!   the trapezoid's strip of analyticity (§7, "Quadrature");
//! - `gauss.rs`: the Gauss–Legendre rules, the end maps of a piece and one
//!   piece with its Legendre-tail error estimate; the rules' nodes, weights
//!   and tail rows are data, `tables/gauss_legendre.txt`, written by
//!   `tables/gauss_legendre.py` and turned into consts by physics/build.rs;
//! - `trapezoid.rs`: the periodic trapezoid of a kink-free period;
//! - `pieces.rs`: what is known of the integrand, and the initial pieces
//!   it gives (of the whole half period, or of the folded one);
//! - `integrate.rs`: the adaptive integration over the pieces, unfolded
//!   and folded at a mirror axis;
//! - `tests.rs`: the unit tests of the kink instants (the integration
//!   itself is tested against an independent quadrature in
//!   tests/envelope.rs and tests/averaged_model.rs).

// `!(x > y)` is deliberate: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Component loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]

mod gauss;
mod integrate;
mod kinks;
mod partials;
mod pieces;
#[cfg(test)]
mod tests;
mod trapezoid;

pub(crate) use integrate::integrate_unit;
pub use partials::{
    averaged_force_partials, period_average_jacobian, AveragedForces, AveragedJacobian, AvgVar,
};

use super::contact::{directions_with, evaluate, loads, ModalMotion};
use super::{excitation::Sinusoidal, params::ContactParams};
use integrate::{integrate_cut, integrate_folded, mirror_axis};
use kinks::{kink_instants, singular_sites, strip_sources, Kink, MAX_SITES};
use pieces::Known;
use std::f64::consts::PI;
use trapezoid::periodic_trapezoid;

/// Carrier-period averages, and the fundamental Fourier components of the
/// modal forces on the carrier phase θ1 = ω_s t of mode 1, for BOTH modes:
/// F_d1(t) ≈ `f_d1_cos`·cos ω_s t + `f_d1_sin`·sin ω_s t, and the same for F_d2
/// (for F_d2 on its own mode's phase θ2 = ω_s t + φm see [`Averaged::envelope`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Averaged {
    pub f_rz: f64,
    pub m_r: f64,
    pub p_t: f64,
    pub p_n: f64,
    pub f_d1_cos: f64,
    pub f_d1_sin: f64,
    pub f_d2_cos: f64,
    pub f_d2_sin: f64,
}

/// The fundamentals of the modal forces on each mode's own phase (the
/// envelope outputs): with θ1 = ω_s t, θ2 = ω_s t + φm,
/// F_di(t) ≈ `f_di_sin`·sin θi + `f_di_cos`·cos θi, i.e.
/// `f_di_sin` = (2/T_s)∫F_di sin θi dt, `f_di_cos` = (2/T_s)∫F_di cos θi dt (N).
/// The sin parts act on mode i like a stiffness, the cos parts like a
/// damping: ½ω_s(ŵ1 `f_d1_cos` + ŵ2 `f_d2_cos`) = −⟨p_n + p_t⟩.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Envelope {
    pub f_d1_sin: f64,
    pub f_d1_cos: f64,
    pub f_d2_sin: f64,
    pub f_d2_cos: f64,
}

impl Averaged {
    /// The four envelope coefficients for the excitation's phase `phi_m`
    /// (rad): mode 1 as it is, mode 2 turned from the phase ω_s t onto
    /// θ2 = ω_s t + φm (cos(θ2 − φm) and sin(θ2 − φm) expanded).
    pub fn envelope(&self, phi_m: f64) -> Envelope {
        let (s, c) = phi_m.sin_cos();
        Envelope {
            f_d1_sin: self.f_d1_sin,
            f_d1_cos: self.f_d1_cos,
            f_d2_sin: self.f_d2_sin * c + self.f_d2_cos * s,
            f_d2_cos: self.f_d2_cos * c - self.f_d2_sin * s,
        }
    }
}

/// [`Averaged`] plus what the averaging cost and the mean half contact
/// length ⟨k x0⟩ (whose product with −2n(c_N/k) is d⟨F_Rz⟩/dw_R).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AverageReport {
    pub avg: Averaged,
    /// ⟨k x0⟩ over the period, rad.
    pub kx0_mean: f64,
    /// Number of contact evaluations used.
    pub evaluations: usize,
    /// False if the interval budget ran out before the tolerance was met
    /// (the result is then the best estimate, still finite).
    pub converged: bool,
}

/// Relative tolerance on each average, applied to the Legendre-tail error
/// estimate of the pieces (see the module docs).
const REL_TOL: f64 = 1e-10;
/// Absolute floor, as a fraction of the natural scale of each output.
const FLOOR: f64 = 1e-2;
/// Size of the interval list for the bisection fallback.
const MAX_SEG: usize = 32;
/// Capacity for cuts: 2 (lift-off / full contact) + 2 (stick-point birth) +
/// 3 (self-locking band and R minimum) + 6 (edge crossings).
const MAX_CUTS: usize = 16;
/// Cuts closer than this (fraction of the half period) are merged: a kink
/// that close to a piece end costs at most ~δ^{3/2} of the integral.
const MERGE: f64 = 1e-9;

/// Carrier-period averages with w_R (m) and ω_R (rad/s) frozen, through
/// [`contact::evaluate`](super::contact::evaluate).
pub fn period_average(p: &ContactParams, exc: &Sinusoidal, w_r: f64, omega_r: f64) -> Averaged {
    period_average_report(p, exc, w_r, omega_r).avg
}

/// [`period_average`] with its cost and ⟨k x0⟩.
pub fn period_average_report(
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> AverageReport {
    let rip = match regime(exc, w_r) {
        Regime::LiftedOff => {
            return AverageReport {
                converged: true,
                ..Default::default()
            }
        }
        Regime::Constant => return constant_contact(p, exc, w_r, omega_r),
        Regime::Varying(rip) => rip,
    };
    let node = |m: &ModalMotion, s1, c1, mirror: Mirror| {
        let c = loads(p, m, w_r, omega_r);
        let outs = [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2, c.kx0];
        folded_row(outs, [c.f_n, c.f_a, c.f_b], (c.w_hat, c.r), s1, c1, mirror)
    };
    let (v, evaluations, converged) = integrate_period(p, exc, rip, (w_r, omega_r), true, node);
    AverageReport {
        avg: averaged_of(&v),
        kx0_mean: v[8],
        evaluations,
        converged,
    }
}

/// The eight averages from the first entries of an integrated vector (the
/// order of [`output_scales`]).
fn averaged_of(v: &[f64]) -> Averaged {
    Averaged {
        f_rz: v[0],
        m_r: v[1],
        p_t: v[2],
        p_n: v[3],
        f_d1_cos: v[4],
        f_d1_sin: v[5],
        f_d2_cos: v[6],
        f_d2_sin: v[7],
    }
}

/// What kind of period the excitation and w_R give.
enum Regime {
    /// w_R ≥ ŵ_max: no contact at any instant but isolated ones, no force.
    LiftedOff,
    /// Still stator (constant in time, no fundamental) or ideal wave.
    Constant,
    /// Otherwise, with the ripple (A, h, γ) of [`amplitude_ripple`].
    Varying((f64, f64, f64)),
}

#[inline]
fn regime(exc: &Sinusoidal, w_r: f64) -> Regime {
    // ŵ², R² ripple once: its atan2 and hypot are a visible share here.
    let rip = amplitude_ripple(exc);
    let (_, w_max) = range_of(rip.0, rip.1);
    if w_r >= w_max {
        Regime::LiftedOff
    } else if w_max == 0.0 || exc.is_ideal() {
        Regime::Constant
    } else {
        Regime::Varying(rip)
    }
}

/// The mirror instant handed to a folded node ([`integrate_period`]): its
/// motion and sin ω_s t, cos ω_s t there.
type Mirror = Option<(ModalMotion, f64, f64)>;

/// The half-period integral (= the period mean) of `node(m, sin ω_s t,
/// cos ω_s t, None)` over the motion m of `exc`, whose first nine entries
/// are the integrated outputs in the order of [`output_scales`]: they set
/// the kinks' pieces, the rules and the error control. Entries beyond the
/// ninth ride along at the same nodes without a tolerance of their own
/// (scale ∞): the partial derivatives of the averaged Jacobians. Returns
/// the integrals, the number of evaluations and whether the tolerance was
/// met.
///
/// `fold`: a kinked period is integrated over the quarter period between
/// two mirror axes of the motion only ([`integrate_folded`]), and `node`
/// is given the mirror instant as well and returns the sum of both rows.
#[inline]
fn integrate_period<const N: usize, F: FnMut(&ModalMotion, f64, f64, Mirror) -> [f64; N]>(
    p: &ContactParams,
    exc: &Sinusoidal,
    rip: (f64, f64, f64),
    (w_r, omega_r): (f64, f64),
    fold: bool,
    mut node: F,
) -> ([f64; N], usize, bool) {
    let mut buf = [0.0_f64; MAX_CUTS];
    let mut kinds = [Kink::Other; MAX_CUTS];
    let nc = kink_instants(p, exc, rip, w_r, omega_r, &mut buf, &mut kinds);
    let cuts = &buf[..nc];
    let s9 = output_scales(p, exc, rip, w_r);
    let scales: [f64; N] = std::array::from_fn(|k| if k < 9 { s9[k] } else { f64::INFINITY });
    let ws = exc.omega_s();
    let (w1h, w2h) = (exc.w1_hat, exc.w2_hat);
    let (sp, cp) = exc.phi_m.sin_cos();
    // The motion at sin ω_s t = s1, cos ω_s t = c1 (ω_s t = π x, x the
    // fraction of the half period): the sine and cosine come from the
    // quadratures (rotation along the trapezoid's nodes, one sin_cos per
    // Gauss piece).
    let motion = move |s1: f64, c1: f64| {
        let (s2, c2) = (s1 * cp + c1 * sp, c1 * cp - s1 * sp);
        ModalMotion {
            w1: w1h * s1,
            w2: w2h * s2,
            w1_dot: w1h * ws * c1,
            w2_dot: w2h * ws * c2,
        }
    };
    let mut evals = 0usize;
    let mut sites = [(0.0, 0.0); MAX_SITES];
    let ns = if cuts.is_empty() {
        0
    } else {
        singular_sites(exc, rip, w_r, p, omega_r, &mut sites)
    };
    let known = Known {
        cuts,
        kinds: &kinds[..nc],
        rip,
        sites: &sites[..ns],
    };
    let strip = || {
        let s = strip_sources(p, exc, rip, w_r, omega_r);
        s.map(|(sigma, alg): (f64, [f64; 9])| {
            let a: [f64; N] = std::array::from_fn(|k| if k < 9 { alg[k] } else { 1.0 });
            (sigma, a)
        })
    };
    let (v, converged) = if fold {
        let x_a = mirror_axis(rip);
        let (s_ax, c_ax) = (2.0 * PI * x_a).sin_cos();
        let mut g = |_x: f64, s1: f64, c1: f64| {
            evals += 1;
            // sin, cos of π(2 x_a − x).
            let (s1m, c1m) = (s_ax * c1 - c_ax * s1, c_ax * c1 + s_ax * s1);
            node(&motion(s1, c1), s1, c1, Some((motion(s1m, c1m), s1m, c1m)))
        };
        let trap = if cuts.is_empty() {
            periodic_trapezoid(&mut g, &scales, REL_TOL, Some(&strip()[..]), Some(x_a))
        } else {
            None
        };
        match trap {
            Some(v) => (v, true),
            None => integrate_folded(&known, x_a, &mut g, &scales),
        }
    } else {
        let mut g = |_x: f64, s1: f64, c1: f64| {
            evals += 1;
            node(&motion(s1, c1), s1, c1, None)
        };
        if cuts.is_empty() {
            let known = Known::cuts(cuts);
            integrate_cut(&known, &mut g, &scales, REL_TOL, Some(&strip()[..]))
        } else {
            integrate_cut(&known, &mut g, &scales, REL_TOL, None)
        }
    };
    (v, evals, converged)
}

/// [`sample_row`] at the node with motion `m`, plus, with the `mirror`
/// instant (folded periods, [`integrate_period`]), the mirror's row: the
/// same contact in the wave's frame with sin ψ, hence p_n and f_b,
/// negated (module docs), turned into (F_d1, F_d2) by that instant's own
/// directions (with ŵ and R of this one, equal to its own). `parts` =
/// [`Loads::f_n`](super::contact::Loads::f_n), `f_a`, `f_b`; `(w_hat, r)`
/// those of the node's motion.
#[inline(always)]
fn folded_row(
    outs: [f64; 7],
    [f_n, f_a, f_b]: [f64; 3],
    (w_hat, r): (f64, f64),
    s1: f64,
    c1: f64,
    mirror: Mirror,
) -> [f64; 9] {
    let row = sample_row(outs, s1, c1);
    let Some((mm, s1m, c1m)) = mirror else {
        return row;
    };
    let [f_rz, m_r, p_t, p_n, _, _, kx0] = outs;
    let (f1, f2) = directions_with(&mm, w_hat, r).modal_forces(f_n, f_a, -f_b);
    let r2 = sample_row([f_rz, m_r, p_t, -p_n, f1, f2, kx0], s1m, c1m);
    std::array::from_fn(|k| row[k] + r2[k])
}

/// One sample of the averaged integrand from the instantaneous (F_Rz, M_R,
/// p_t, p_n, F_d1, F_d2, k x0) at sin ω_s t = `s1`, cos ω_s t = `c1`: the
/// nine entries every quadrature here integrates, the modal forces as
/// their doubled fundamental components (so the mean is the coefficient).
#[inline]
fn sample_row([f_rz, m_r, p_t, p_n, f_d1, f_d2, kx0]: [f64; 7], s1: f64, c1: f64) -> [f64; 9] {
    [
        f_rz,
        m_r,
        p_t,
        p_n,
        2.0 * f_d1 * c1,
        2.0 * f_d1 * s1,
        2.0 * f_d2 * c1,
        2.0 * f_d2 * s1,
        kx0,
    ]
}

/// Still stator or ideal wave: one evaluation gives everything.
fn constant_contact(p: &ContactParams, exc: &Sinusoidal, w_r: f64, omega_r: f64) -> AverageReport {
    let c = evaluate(p, &exc.at(0.0), w_r, omega_r);
    let mut avg = Averaged {
        f_rz: c.f_rz,
        m_r: c.m_r,
        p_t: c.p_t,
        p_n: c.p_n,
        ..Default::default()
    };
    if exc.is_ideal() {
        // The wave rotates rigidly: φ = ω_s t (φm = +90°) or π − ω_s t (−90°),
        // and (F_d1, F_d2) rotates with it, so the instant t = 0 gives all.
        let sg = if exc.phi_m > 0.0 { 1.0 } else { -1.0 };
        avg.f_d1_cos = c.f_d1;
        avg.f_d1_sin = sg * c.f_d2;
        avg.f_d2_cos = c.f_d2;
        avg.f_d2_sin = -sg * c.f_d1;
    }
    AverageReport {
        avg,
        kx0_mean: c.kx0,
        evaluations: 1,
        converged: true,
    }
}

/// Natural scales of the nine integrated outputs, for the absolute floor
/// of the tolerance.
fn output_scales(
    p: &ContactParams,
    exc: &Sinusoidal,
    (a, h, _): (f64, f64, f64),
    w_r: f64,
) -> [f64; 9] {
    let (w_min, w_max) = range_of(a, h);
    let ak = p.a * p.k();
    let f_s = 2.0 * PI * p.n * p.cn_k * (w_max + (-w_r).max(0.0));
    let r_max = exc.omega_s() * (2.0 * a - w_min * w_min).max(0.0).sqrt();
    let f_d = f_s * (1.0 + p.mu * ak);
    [
        f_s,
        p.mu * f_s * p.r_w,
        p.mu * f_s * ak * r_max,
        f_s * r_max,
        f_d,
        f_d,
        f_d,
        f_d,
        PI,
    ]
}

/// ŵ² and R²/ω_s² = ẇ1² + ẇ2² over ω_s² of the sinusoidal excitation:
/// `ŵ² = A − ½|Z| cos(2ω_s t + γ)`, `R²/ω_s² = A + ½|Z| cos(2ω_s t + γ)`,
/// `Z = ŵ1² + ŵ2² e^{2iφm}`. Returns (A, h = |Z|/2, γ).
#[inline]
pub fn amplitude_ripple(exc: &Sinusoidal) -> (f64, f64, f64) {
    let (a1, a2) = (exc.w1_hat * exc.w1_hat, exc.w2_hat * exc.w2_hat);
    let (s, c) = (2.0 * exc.phi_m).sin_cos();
    let (zr, zi) = (a1 + a2 * c, a2 * s);
    (0.5 * (a1 + a2), 0.5 * zr.hypot(zi), zi.atan2(zr))
}

/// (ŵ_min, ŵ_max) over the period, m.
pub fn amplitude_range(exc: &Sinusoidal) -> (f64, f64) {
    let (a, h, _) = amplitude_ripple(exc);
    range_of(a, h)
}

/// (ŵ_min, ŵ_max) from A and h of [`amplitude_ripple`].
#[inline]
fn range_of(a: f64, h: f64) -> (f64, f64) {
    ((a - h).max(0.0).sqrt(), (a + h).max(0.0).sqrt())
}
