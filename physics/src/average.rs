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
// `!(x > y)` is deliberate: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Component loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use super::contact::{directions, directions_with, evaluate, loads, wave_parts, ModalMotion};
use super::jacobian::{contact_jacobian, force_partials, Out};
use super::{excitation::Sinusoidal, params::ContactParams, roots};
use std::f64::consts::PI;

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

/// Appends x ∈ [0, 1) (fraction of the half period, 2ω_s t = 2πx) for
/// X = 2πx + γ, if there is room.
#[inline]
fn push_phase(big_x: f64, gamma: f64, out: &mut [f64], n: &mut usize) {
    let x = ((big_x - gamma) / (2.0 * PI)).rem_euclid(1.0);
    if *n < out.len() && x.is_finite() {
        out[*n] = if x >= 1.0 { 0.0 } else { x };
        *n += 1;
    }
}

/// Instants (as fractions x ∈ [0, 1) of the half period, 2ω_s t = 2πx) where
/// `A + sign·h·cos(2πx + γ) = level`.
fn crossings(a: f64, h: f64, gamma: f64, sign: f64, level: f64, out: &mut [f64], n: &mut usize) {
    if !(h > 0.0) {
        return;
    }
    let c = sign * (level - a) / h;
    if !(c > -1.0 && c < 1.0) {
        return;
    }
    let ac = c.acos();
    push_phase(ac, gamma, out, n);
    push_phase(-ac, gamma, out, n);
}

/// What a cut is, for the map of the pieces that meet there.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Kink {
    /// A square-root branch on one side only, the side where
    /// A + sign·h cos(2πx + γ) > level: lift-off and the onset of full
    /// contact (ŵ² = w_R², the partial-contact side), the birth of a pair
    /// of stick points (R²/ω_s² = (v_R/a k ω_s)², the side with stick
    /// points). The other side is analytic (no contact, full contact, no
    /// stick point): its expression continues past the cut.
    Sqrt { sign: f64, level: f64 },
    /// Analytic on both sides (a stick point crossing a zone edge: two
    /// expressions that meet on the real axis only).
    Smooth,
    /// Anything else, or cuts of different kinds merged: mapped on both
    /// sides.
    Other,
}

impl Kink {
    /// Whether the piece whose midpoint is `x_mid` needs the end map at
    /// this cut.
    fn maps(self, (a, h, gamma): (f64, f64, f64), x_mid: f64) -> bool {
        match self {
            Kink::Sqrt { sign, level } => {
                let v = a + sign * h * (2.0 * PI * x_mid + gamma).cos();
                // NaN takes the safe branch (mapped).
                !(v <= level)
            }
            Kink::Smooth => false,
            Kink::Other => true,
        }
    }
}

/// Labels `kinds[from..n]` as `k`.
#[inline]
fn label(kinds: &mut [Kink; MAX_CUTS], from: usize, n: usize, k: Kink) {
    for kind in &mut kinds[from..n] {
        *kind = k;
    }
}

/// The kink instants of the integrand in one half period (module docs),
/// sorted, near-duplicates merged, each with its [`Kink`]; returns how many
/// were written to `out` and `kinds`.
fn kink_instants(
    p: &ContactParams,
    exc: &Sinusoidal,
    (a, h, gamma): (f64, f64, f64),
    w_r: f64,
    omega_r: f64,
    out: &mut [f64; MAX_CUTS],
    kinds: &mut [Kink; MAX_CUTS],
) -> usize {
    let mut n = 0;
    // Lift-off (w_R > 0) or onset of full contact (w_R < 0): ŵ² = w_R².
    if w_r != 0.0 {
        let level = w_r * w_r;
        crossings(a, h, gamma, -1.0, level, out, &mut n);
        label(kinds, 0, n, Kink::Sqrt { sign: -1.0, level });
    }
    let ak = p.a * p.k();
    let ws = exc.omega_s();
    let v_r = omega_r * p.r_w;
    if ak > 0.0 && ws > 0.0 {
        if v_r != 0.0 {
            // Birth of a pair of stick points: a k R = |v_R|.
            let lvl = v_r / (ak * ws);
            let (before, level) = (n, lvl * lvl);
            crossings(a, h, gamma, 1.0, level, out, &mut n);
            label(kinds, before, n, Kink::Sqrt { sign: 1.0, level });
        }
        if p.v_lock > 0.0 {
            // Edges of the self-locking band a k R < v_lock, and inside it the
            // R minimum, where the direction β of the surface velocity can turn.
            let lvl = p.v_lock / (ak * ws);
            let before = n;
            crossings(a, h, gamma, 1.0, lvl * lvl, out, &mut n);
            if n > before {
                push_phase(PI, gamma, out, &mut n);
            }
            label(kinds, before, n, Kink::Other);
        }
        let (_, w_max) = range_of(a, h);
        let nu = v_r / (ak * ws * w_max);
        let before = n;
        edge_crossings(exc, a, h, gamma, w_r / w_max, nu, out, &mut n);
        label(kinds, before, n, Kink::Smooth);
    }
    sort_and_merge(out, kinds, n)
}

/// Sorts the cuts (with their kinds) and merges those closer than
/// `MERGE`, cyclically; a merged cut of two kinds is [`Kink::Other`].
fn sort_and_merge(out: &mut [f64; MAX_CUTS], kinds: &mut [Kink; MAX_CUTS], n: usize) -> usize {
    // Insertion sort: at most MAX_CUTS entries.
    for i in 1..n {
        let (x, k) = (out[i], kinds[i]);
        let mut j = i;
        while j > 0 && out[j - 1].total_cmp(&x).is_gt() {
            out[j] = out[j - 1];
            kinds[j] = kinds[j - 1];
            j -= 1;
        }
        out[j] = x;
        kinds[j] = k;
    }
    let mut m = 0;
    for i in 0..n {
        if m == 0 || out[i] - out[m - 1] > MERGE {
            out[m] = out[i];
            kinds[m] = kinds[i];
            m += 1;
        } else if kinds[m - 1] != kinds[i] {
            kinds[m - 1] = Kink::Other;
        }
    }
    if m > 1 && out[0] + 1.0 - out[m - 1] <= MERGE {
        if kinds[0] != kinds[m - 1] {
            kinds[0] = Kink::Other;
        }
        m -= 1;
    }
    m
}

/// Most complex singularities [`singular_sites`] lists.
const MAX_SITES: usize = 5;

/// The complex singularities of the integrand's closed-form pieces (the
/// ingredients of [`strip_sources`]: ŵ = |w_R|, ŵ = 0, R = 0, a k R = |v_R|,
/// a k R = v_lock) that lie off the real axis, as (real part x_r,
/// distance σ), both as fractions of the half period: a level
/// `A ± h cos X = level` with cos X = c, |c| > 1, is met at
/// X = ±i acosh|c| (c > 1) or π ± i acosh|c| (c < −1). Writes them to
/// `out`; returns how many.
fn singular_sites(
    exc: &Sinusoidal,
    (a, h, gamma): (f64, f64, f64),
    w_r: f64,
    p: &ContactParams,
    omega_r: f64,
    out: &mut [(f64, f64); MAX_SITES],
) -> usize {
    let ak = p.a * p.k();
    let ws = exc.omega_s();
    let lvl = |v: f64| {
        let l = v / (ak * ws);
        l * l
    };
    let levels = [
        (-1.0, w_r * w_r),
        (-1.0, 0.0),
        (1.0, 0.0),
        (1.0, lvl(omega_r * p.r_w)),
        (
            1.0,
            if p.v_lock > 0.0 {
                lvl(p.v_lock)
            } else {
                f64::NAN
            },
        ),
    ];
    let mut n = 0;
    if !(h > 0.0 && ak > 0.0 && ws > 0.0) {
        return 0;
    }
    for (sign, level) in levels {
        let c = sign * (level - a) / h;
        if c.abs() > 1.0 && c.is_finite() {
            let x_r = ((if c > 0.0 { 0.0 } else { PI } - gamma) / (2.0 * PI)).rem_euclid(1.0);
            out[n] = (x_r, c.abs().acosh() / (2.0 * PI));
            n += 1;
        }
    }
    n
}

/// The integrand's complex singularities nearest the real axis, for a
/// period without kinks: per source its distance σ in X = 2ω_s t + γ (the
/// trapezoid error on the half period falls like e^{−σN}) and, per output,
/// the factor by which the algebraic part of that error falls per doubling
/// of N (see [`periodic_trapezoid`]).
///
/// Without a kink one closed-form expression holds over the whole period,
/// so its singularities are those of its ingredients alone: the acos of q
/// at ŵ = |w_R|, the acos of the stick-point half width α at a k R = |v_R|,
/// the square roots and quotients at ŵ = 0 and R = 0, and (to be safe) the
/// edges a k R = v_lock of the self-locking band. A stick point meeting a
/// contact edge switches between two expressions on the real axis only: no
/// singularity of either. Each is a level `A ± h cos X = level` with no real
/// root, cos X = c, |c| > 1: at X = ±i acosh|c| (+ π if c < 0).
///
/// The algebraic factor is 2^{−β−1} for an error ∝ N^{−β−1} e^{−σN}, i.e. a
/// singularity (t − t0)^β: ^{3/2} in the forces and powers at the onset of
/// lift-off or full contact (the gap closes like a parabola's segment), ½ in
/// k x0 there and in every output at a stick-point birth (α ∝ √), and −½
/// (1/ŵ, 1/R) at ŵ = 0, R = 0 and at the band edges.
fn strip_sources(
    p: &ContactParams,
    exc: &Sinusoidal,
    (a, h, _): (f64, f64, f64),
    w_r: f64,
    omega_r: f64,
) -> [(f64, [f64; 9]); 4] {
    let dist = |sign: f64, level: f64| {
        let c = (sign * (level - a) / h).abs();
        if h > 0.0 && c > 1.0 {
            c.acosh()
        } else if h > 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    };
    let mut zone = [ALG_THREE_HALVES; 9];
    zone[8] = ALG_HALF;
    let ak = p.a * p.k();
    let ws = exc.omega_s();
    let (mut stick, mut band) = (f64::INFINITY, f64::INFINITY);
    if ak > 0.0 && ws > 0.0 {
        let lvl = omega_r * p.r_w / (ak * ws);
        stick = dist(1.0, lvl * lvl);
        if p.v_lock > 0.0 {
            let lvl = p.v_lock / (ak * ws);
            band = dist(1.0, lvl * lvl);
        }
    }
    [
        (dist(-1.0, w_r * w_r), zone),
        (dist(1.0, 0.0), [ALG_MINUS_HALF; 9]),
        (stick, [ALG_HALF; 9]),
        (band, [ALG_MINUS_HALF; 9]),
    ]
}

/// Instants where a stick point crosses a contact edge k x = ±q while the
/// contact is partial: the torque, powers and modal forces have a jump in
/// their second derivative there.
///
/// In units of ŵ_max (lengths) and a k ω_s ŵ_max (speeds), with
/// X = 2ω_s t + γ, c = cos X: w2ẇ1 − w1ẇ2 = ω_s ŵ1ŵ2 sin φm is constant,
/// w1ẇ1 + w2ẇ2 = ω_s h sin X, and the slip at the edge (cos q = w_R/ŵ,
/// R cos ψ = (w2ẇ1 − w1ẇ2)/ŵ, R sin ψ = (w1ẇ1 + w2ẇ2)/ŵ, §2), times −ŵ², is
/// `B − ν h c ∓ h sin X·√(E − h c)` with ν = v_R, E = A − w_R²,
/// B = ŵ1ŵ2 sin φm·w_R + ν A. Squaring removes both the edge sign and the
/// sign of sin X: each root c ∈ (−1, 1) of the cubic
/// `h²(1 − c²)(E − h c) − (B − ν h c)²` with E − h c > 0 (partial contact)
/// gives the two crossings X = ±acos c, one on each edge.
#[allow(clippy::too_many_arguments)]
fn edge_crossings(
    exc: &Sinusoidal,
    a: f64,
    h: f64,
    gamma: f64,
    wr: f64,
    nu: f64,
    out: &mut [f64],
    n: &mut usize,
) {
    let (_, w_max) = range_of(a, h);
    let l2 = w_max * w_max;
    let (an, hn) = (a / l2, h / l2);
    let s12 = exc.w1_hat * exc.w2_hat * exc.phi_m.sin() / l2;
    let e = an - wr * wr;
    let b = s12 * wr + nu * an;
    // Cubic p3 c³ + p2 c² + p1 c + p0.
    let h2 = hn * hn;
    let coef = [
        h2 * e - b * b,
        hn * (2.0 * b * nu - h2),
        -h2 * (e + nu * nu),
        h2 * hn,
    ];
    if !(hn > 0.0) || coef.iter().any(|v| !v.is_finite()) {
        return;
    }
    let mut roots = [0.0; 3];
    let nr = cubic_roots_in(&coef, -1.0, 1.0, &mut roots);
    for &c in &roots[..nr] {
        if e - hn * c > 0.0 {
            let ac = c.clamp(-1.0, 1.0).acos();
            push_phase(ac, gamma, out, n);
            push_phase(-ac, gamma, out, n);
        }
    }
}

/// Real roots in (lo, hi) of Σ coef[i] cⁱ (degree ≤ 3), ascending: the
/// interval is split at the critical points, and each monotone part with a
/// sign change is solved by Illinois.
fn cubic_roots_in(coef: &[f64; 4], lo: f64, hi: f64, out: &mut [f64; 3]) -> usize {
    let poly = |c: f64| ((coef[3] * c + coef[2]) * c + coef[1]) * c + coef[0];
    // Critical points: 3 p3 c² + 2 p2 c + p1 = 0 (stable quadratic formula).
    let (qa, qb, qc) = (3.0 * coef[3], 2.0 * coef[2], coef[1]);
    let mut brk = [lo, hi, hi, hi];
    let mut nb = 1;
    let disc = qb * qb - 4.0 * qa * qc;
    if qa != 0.0 && disc > 0.0 {
        let t = -0.5 * (qb + qb.signum() * disc.sqrt());
        for r in [t / qa, if t != 0.0 { qc / t } else { f64::NAN }] {
            if r > lo && r < hi {
                brk[nb] = r;
                nb += 1;
            }
        }
    } else if qa == 0.0 && qb != 0.0 {
        let r = -qc / qb;
        if r > lo && r < hi {
            brk[nb] = r;
            nb += 1;
        }
    }
    brk[nb] = hi;
    let brk = &mut brk[..=nb];
    brk.sort_unstable_by(|x, y| x.total_cmp(y));
    let mut nr = 0;
    for w in brk.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let (f0, f1) = (poly(x0), poly(x1));
        if f0 == 0.0 && x0 > lo && nr < 3 {
            out[nr] = x0;
            nr += 1;
        }
        if (f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0) {
            let mut f = poly;
            let r = roots::illinois(&mut f, x0, f0, x1, f1, 100, |_, _, a, b| b - a < 1e-15);
            // The last iterate serves even unconverged: a cut need not be exact.
            if nr < 3 {
                out[nr] = r.unwrap_or_else(|x| x);
                nr += 1;
            }
        }
    }
    nr
}

/// A Gauss–Legendre rule with the two rows that give its last two discrete
/// Legendre coefficients.
struct Rule {
    x: &'static [f64],
    w: &'static [f64],
    ta: &'static [f64],
    tb: &'static [f64],
}

/// The rules a piece may use, in increasing order.
const RULES: [Rule; 7] = [
    Rule {
        x: &X10,
        w: &W10,
        ta: &TA10,
        tb: &TB10,
    },
    Rule {
        x: &X14,
        w: &W14,
        ta: &TA14,
        tb: &TB14,
    },
    Rule {
        x: &X20,
        w: &W20,
        ta: &TA20,
        tb: &TB20,
    },
    Rule {
        x: &X24,
        w: &W24,
        ta: &TA24,
        tb: &TB24,
    },
    Rule {
        x: &X30,
        w: &W30,
        ta: &TA30,
        tb: &TB30,
    },
    Rule {
        x: &X40,
        w: &W40,
        ta: &TA40,
        tb: &TB40,
    },
    Rule {
        x: &X80,
        w: &W80,
        ta: &TA80,
        tb: &TB80,
    },
];

/// The map s(u) of a piece, u ∈ [0, 1], by which of its ends are kinks:
/// s(u) ∝ u² at a kink end (its Jacobian vanishes there, so √ and ^{3/2}
/// of the distance become analytic in u), s′ = 1 at an end that is only a
/// split (at the real part of a complex singularity, which a steeper map
/// would pull toward the real axis).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Map {
    /// No kink at either end: s = u.
    Plain,
    /// Kinks at both ends: s = u²(3 − 2u).
    Both,
    /// A kink at the start: s = u²(2 − u).
    Start,
    /// A kink at the end: s = 1 − (1 − u)²(1 + u).
    End,
}

impl Map {
    /// The map for a piece with a kink at its start and/or end.
    fn of(kink_a: bool, kink_b: bool) -> Self {
        match (kink_a, kink_b) {
            (true, true) => Map::Both,
            (true, false) => Map::Start,
            (false, true) => Map::End,
            (false, false) => Map::Plain,
        }
    }

    /// Whether the start and the end are kinks.
    fn kinks(self) -> (bool, bool) {
        match self {
            Map::Plain => (false, false),
            Map::Both => (true, true),
            Map::Start => (true, false),
            Map::End => (false, true),
        }
    }

    /// u ∈ [0, 1] with s(u) = `s` ∈ [0, 1], by bisection (s is increasing;
    /// needed once per anchored piece end, [`Known::anchored`]).
    fn inverse(self, s: f64) -> f64 {
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.at(mid).0 < s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// s(u) and s′(u).
    #[inline]
    fn at(self, u: f64) -> (f64, f64) {
        match self {
            Map::Plain => (u, 1.0),
            Map::Both => (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u)),
            Map::Start => (u * u * (2.0 - u), u * (4.0 - 3.0 * u)),
            Map::End => {
                let v = 1.0 - u;
                (1.0 - v * v * (1.0 + u), v * (1.0 + 3.0 * u))
            }
        }
    }
}

/// One piece: x = xa + (xb − xa)·s(u), u ∈ [ua, ub], s its [`Map`], with
/// the value of rule `RULES[order]`, its error estimate, and per output the
/// size C of the integrand's variation and the size of its last two
/// Legendre coefficients (whose ratio to C gives the observed decay ρ,
/// [`Seg::ln_rho`], needed only when the piece fails).
#[derive(Clone, Copy)]
struct Seg<const N: usize> {
    xa: f64,
    xb: f64,
    ua: f64,
    ub: f64,
    mapped: Map,
    order: usize,
    val: [f64; N],
    err: [f64; N],
    size: [f64; N],
    tail: [f64; N],
}

impl<const N: usize> Seg<N> {
    const ZERO: Self = Seg {
        xa: 0.0,
        xb: 0.0,
        ua: 0.0,
        ub: 0.0,
        mapped: Map::Plain,
        order: 0,
        val: [0.0; N],
        err: [0.0; N],
        size: [0.0; N],
        tail: [0.0; N],
    };

    /// The piece by rule `RULES[order]` and its Legendre-tail error
    /// estimate (module docs): the last two discrete coefficients
    /// |a_{n−1}| + |a_{n−2}| ~ C ρ^{−(n−1)}, the Gauss error ~ C ρ^{−2n},
    /// with C the size of the integrand's variation.
    ///
    /// sin πx, cos πx of the nodes: one `sin_cos` at the middle x0 of the
    /// piece's x-range, the offsets π(x − x0) (|·| ≤ π/2) by
    /// [`sin_cos_near`], and the sum formulas.
    #[allow(clippy::too_many_arguments)]
    fn new<F: FnMut(f64, f64, f64) -> [f64; N]>(
        xa: f64,
        xb: f64,
        ua: f64,
        ub: f64,
        mapped: Map,
        order: usize,
        f: &mut F,
    ) -> Self {
        let rule = &RULES[order];
        let n = rule.x.len();
        let c = 0.5 * (ua + ub);
        let hw = 0.5 * (ub - ua);
        let d = xb - xa;
        let mut s = Seg {
            xa,
            xb,
            ua,
            ub,
            mapped,
            order,
            ..Self::ZERO
        };
        let mut ta = [0.0; N];
        let mut tb = [0.0; N];
        let mut lo = [f64::INFINITY; N];
        let mut hi = [f64::NEG_INFINITY; N];
        let m0 = 0.5 * (mapped.at(ua).0 + mapped.at(ub).0);
        let (s0, c0) = (PI * (xa + d * m0)).sin_cos();
        let pd = PI * d;
        for i in 0..n {
            let u = c + hw * rule.x[i];
            let (m, dm) = mapped.at(u);
            let (sd, cd) = sin_cos_near(pd * (m - m0));
            let y = f(xa + d * m, s0 * cd + c0 * sd, c0 * cd - s0 * sd);
            let j = d * dm;
            for k in 0..N {
                let g = y[k] * j;
                s.val[k] += rule.w[i] * g;
                ta[k] += rule.ta[i] * g;
                tb[k] += rule.tb[i] * g;
                // Plain comparisons, as in `periodic_trapezoid`.
                lo[k] = if g < lo[k] { g } else { lo[k] };
                hi[k] = if g > hi[k] { g } else { hi[k] };
            }
        }
        for k in 0..N {
            s.val[k] *= hw;
            let tail = 2.0 * hw * (ta[k].abs() + tb[k].abs());
            s.size[k] = hw * (hi[k] - lo[k]);
            s.err[k] = square_law(tail, s.size[k]);
            s.tail[k] = tail;
        }
        s
    }

    /// The observed decay ln ρ of output `k`'s Legendre coefficients,
    /// |a_{n−1}| + |a_{n−2}| ~ C ρ^{−(n−1)} (0 when it does not decay).
    fn ln_rho(&self, k: usize) -> f64 {
        let (tail, size) = (self.tail[k], self.size[k]);
        if tail > 0.0 && size > tail {
            (size / tail).ln() / (RULES[self.order].x.len() - 1) as f64
        } else {
            0.0
        }
    }

    /// A larger rule, if the decay observed says it could bring
    /// every output to `tol` (within a factor 4 in nodes: the estimate of ρ
    /// from a short rule is pessimistic, measured), else None (bisect).
    fn next_order(&self, tol: &[f64; N]) -> Option<usize> {
        if self.order + 1 >= RULES.len() {
            return None;
        }
        let max_nodes = RULES[RULES.len() - 1].x.len() as f64;
        for k in 0..N {
            if self.err[k] <= tol[k] {
                continue;
            }
            let ln_rho = self.ln_rho(k);
            if !(ln_rho > 0.0 && tol[k] > 0.0) {
                return None;
            }
            // C ρ^{−2n} ≤ tol.
            let n = (self.size[k] / tol[k]).ln() / (2.0 * ln_rho);
            if !(n <= 4.0 * max_nodes) {
                return None;
            }
        }
        // A step of at least 1.6× the nodes (the rules are not nested: the
        // samples of this one are lost).
        let want = 1.6 * RULES[self.order].x.len() as f64;
        RULES
            .iter()
            .position(|r| r.x.len() as f64 >= want)
            .or(Some(RULES.len() - 1))
    }
}

/// sin θ, cos θ for |θ| ≤ π/2 (the node offsets of [`Seg::new`]): the
/// Taylor polynomials through θ²¹ and θ²², whose remainders there are
/// below 1.3e-18 and 8e-20, so the result is within a few ulp of
/// `sin_cos`; about half its cost at the nodes, with no range reduction
/// and no call.
#[inline(always)]
fn sin_cos_near(t: f64) -> (f64, f64) {
    // 1/k! for k = 2..=22 (the factorials are exact in f64).
    const S: [f64; 10] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
        -1.0 / 121_645_100_408_832_000.0,
        1.0 / 51_090_942_171_709_440_000.0,
    ];
    const C: [f64; 11] = [
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
        -1.0 / 6_402_373_705_728_000.0,
        1.0 / 2_432_902_008_176_640_000.0,
        -1.0 / 1_124_000_727_777_607_680_000.0,
    ];
    // Estrin's scheme: short dependency chains, the node loop is latency
    // bound.
    let z = t * t;
    let (z2, z4) = (z * z, z * z * (z * z));
    let z8 = z4 * z4;
    let pair = |c: &[f64], k: usize| c[k] + c[k + 1] * z;
    let ps =
        (pair(&S, 0) + z2 * pair(&S, 2)) + z4 * (pair(&S, 4) + z2 * pair(&S, 6)) + z8 * pair(&S, 8);
    let pc = (pair(&C, 0) + z2 * pair(&C, 2))
        + z4 * (pair(&C, 4) + z2 * pair(&C, 6))
        + z8 * (pair(&C, 8) + z2 * C[10]);
    (t + t * z * ps, 1.0 + z * pc)
}

/// The rule a piece of `len` (fraction of the half period) starts with:
/// the near-singularities of the integrand off the real axis (ŵ = |w_R|,
/// ŵ = 0, R = 0, a k R = |v_R| at complex t) are typically ~0.1 away, so a
/// long piece needs the long rule anyway (measured at the rated point).
fn initial_order(len: f64) -> usize {
    if len <= 0.25 {
        0
    } else if len <= 0.5 {
        2
    } else if len <= 0.75 {
        5
    } else {
        6
    }
}

/// Error estimate of a geometrically converging rule from `d` ~ C ρ^{−m},
/// the size of the terms it leaves out at the previous resolution, and the
/// size C of the integrand's variation over the piece: the rule's own error
/// is then ~ C ρ^{−2m} = d²/C (d itself when d ≥ C, or C = 0). A NaN
/// propagates, on purpose.
#[inline]
fn square_law(d: f64, c: f64) -> f64 {
    if c > 0.0 {
        d * (d / c).min(1.0)
    } else {
        d
    }
}

/// Error of the newest of three nested estimates whose differences were
/// `d_old` and then `d`: the ratio d/d_old assumed to persist one more step
/// (exact for an algebraic or constant-ratio decay, pessimistic by the
/// ratio's inverse once the decay is geometric in N, i.e. squared).
#[inline]
fn ratio_law(d: f64, d_old: f64) -> f64 {
    if d_old > d {
        d * (d / d_old)
    } else {
        d
    }
}

/// Trapezoid nodes of the first level of [`periodic_trapezoid`] without,
/// and with, a known strip of analyticity.
const TRAP_START: usize = 8;
const TRAP_START_STRIP: usize = 12;
/// Most trapezoid nodes before the fallback to Gauss pieces.
const TRAP_MAX: usize = 256;
/// Ratios E_N / (E_{N/2} e^{−σN/2}) of trapezoid errors beyond the
/// exponential: 2^{−β−1} for a singularity (t − t0)^β, whose error is
/// ∝ N^{−β−1} e^{−σN} ([`strip_sources`]); β = 3/2, 1/2, −1/2.
const ALG_THREE_HALVES: f64 = 0.176_776_695_296_636_9;
const ALG_HALF: f64 = 0.353_553_390_593_273_8;
const ALG_MINUS_HALF: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// ∫₀¹ g(x, sin πx, cos πx) dx for a 1-periodic integrand analytic on the
/// real line (no cut): the trapezoid rule, whose error for a function
/// analytic in the strip |Im 2πx| < σ falls like e^{−σN}, faster per node
/// than Gauss rules on sub-intervals. Nested doubling reuses every value;
/// sin πx, cos πx of the nodes come by rotation (one `sin_cos` per level).
///
/// The error of T_N, from d = |T_N − T_{N/2}| ≈ |E_{N/2}|:
/// - `strip` = the integrand's complex singularities ([`strip_sources`]:
///   per source its distance σ and per output the algebraic factor a):
///   E_N ≈ E_{N/2}·max over the sources of a·e^{−σN/2}, or d²/C (C the
///   integrand's variation over the nodes) when larger, which guards the
///   case where N/2 had not yet resolved the integrand. Levels 12, 24, …:
///   at the rated point T_24 meets the tolerance (measured there: T_24
///   within 3.4e-11 relative of the converged value, T_20 only 8e-10, so 24
///   is about the least a trapezoid rule can do at this tolerance).
/// - `None`: [`ratio_law`] on the last two differences, from 8 nodes; the
///   plainer d²/C law alone fails here: before N resolves a narrow feature
///   (a stick-point pair nearly born) the differences fall by a constant
///   ratio per doubling, not a squared one (measured: it accepted T_32 with
///   a 5e-9 error).
///
/// `fold` = Some(x_a): `g` is folded at the mirror axis x_a
/// ([`integrate_folded`]), returning the sum of the rows at x and 2x_a − x.
/// The nodes x_a + j/N pair with their mirrors (j with N − j on the first
/// level, the midpoints j + ½ with N − j − ½ after), so half of each
/// level is evaluated; the two self-mirrored nodes of the first level (x_a,
/// x_a + ½) count half. The same T_N to rounding, and a range C no larger
/// than the unfolded one (that of the pair means).
///
/// `None` when `TRAP_MAX` nodes do not meet the tolerance.
fn periodic_trapezoid<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
    g: &mut G,
    scales: &[f64; N],
    rel_tol: f64,
    strip: Option<&[(f64, [f64; N])]>,
    fold: Option<f64>,
) -> Option<[f64; N]> {
    let (x0, half) = match fold {
        Some(x_a) => (x_a, 0.5),
        None => (0.0, 1.0),
    };
    let start = if strip.is_some() {
        TRAP_START_STRIP
    } else {
        TRAP_START
    };
    let mut sum = [0.0; N];
    let mut lo = [f64::INFINITY; N];
    let mut hi = [f64::NEG_INFINITY; N];
    let mut n = 0;
    let mut levels = 0;
    let mut prev = [0.0; N];
    let mut prev_d = [0.0; N];
    while n < TRAP_MAX {
        // The new nodes: all of the first level, then the midpoints.
        let (count, step, first) = if n == 0 {
            (start, 1.0 / start as f64, 0.0)
        } else {
            (n, 1.0 / n as f64, 0.5 / n as f64)
        };
        let (mut sn, mut cs) = (PI * (x0 + first)).sin_cos();
        let (ds, dc) = (PI * step).sin_cos();
        let todo = match (fold, n) {
            (None, _) => count,
            (Some(_), 0) => count / 2 + 1,
            (Some(_), _) => count / 2,
        };
        for j in 0..todo {
            let y = g(x0 + first + j as f64 * step, sn, cs);
            (sn, cs) = (sn * dc + cs * ds, cs * dc - sn * ds);
            let own = fold.is_some() && n == 0 && (j == 0 || 2 * j == count);
            let w = if own { 0.5 } else { 1.0 };
            for k in 0..N {
                sum[k] += w * y[k];
                // Plain comparisons (one instruction each, unlike the NaN
                // rules of f64::min): a NaN sample reaches `sum` anyway.
                let yk = half * y[k];
                lo[k] = if yk < lo[k] { yk } else { lo[k] };
                hi[k] = if yk > hi[k] { yk } else { hi[k] };
            }
        }
        n += count;
        levels += 1;
        let t: [f64; N] = std::array::from_fn(|k| sum[k] / n as f64);
        let d: [f64; N] = std::array::from_fn(|k| (t[k] - prev[k]).abs());
        let err: Option<[f64; N]> = match strip {
            Some(sources) if levels >= 2 => {
                // E_N/E_{N/2} predicted: the slowest of the sources.
                let mut rate = [0.0_f64; N];
                for (sigma, alg) in sources {
                    let e = (-0.5 * sigma * n as f64).exp();
                    for k in 0..N {
                        rate[k] = rate[k].max(alg[k] * e);
                    }
                }
                Some(std::array::from_fn(|k| {
                    (d[k] * rate[k]).max(square_law(d[k], hi[k] - lo[k]))
                }))
            }
            // Three levels are needed for two differences.
            None if levels >= 3 => Some(std::array::from_fn(|k| ratio_law(d[k], prev_d[k]))),
            _ => None,
        };
        if let Some(err) = err {
            if t.iter().chain(err.iter()).any(|v| !v.is_finite()) {
                return None;
            }
            if meets(&t, &err, scales, rel_tol).1 {
                return Some(t);
            }
        }
        prev = t;
        prev_d = d;
    }
    None
}

/// Room for the initial pieces: one per cut, and one more per split at a
/// near singularity ([`singular_sites`]).
const MAX_PIECES: usize = MAX_CUTS + 1 + MAX_SITES;

/// What is known of the integrand for laying out the pieces: the cuts
/// (sorted, in [0, 1)) with their kinds (none: every cut is
/// [`Kink::Other`]), the ripple (A, h, γ) the kinds are tested on, and the
/// complex singularities ([`singular_sites`]).
struct Known<'a> {
    cuts: &'a [f64],
    kinds: &'a [Kink],
    rip: (f64, f64, f64),
    sites: &'a [(f64, f64)],
}

impl<'a> Known<'a> {
    /// Cuts alone, each mapped on both sides.
    fn cuts(cuts: &'a [f64]) -> Self {
        Known {
            cuts: &cuts[..cuts.len().min(MAX_CUTS)],
            kinds: &[],
            rip: (0.0, 0.0, 0.0),
            sites: &[],
        }
    }

    /// Whether the piece (xa, xb) needs the end map at cut `i`.
    fn maps(&self, i: usize, xa: f64, xb: f64) -> bool {
        self.kinds
            .get(i)
            .is_none_or(|k| k.maps(self.rip, 0.5 * (xa + xb)))
    }

    /// The distance δ ∈ (0, `len`) beyond the piece end `x` (outward:
    /// `dir` = +1 past an end, −1 before a start) to the nearest cut, if
    /// `x` is itself a cut, and that nearest cut is one where the piece
    /// (xa, xb) would need the end map: the piece's expression continues
    /// through the unmapped cut at `x` (an edge crossing, or the analytic
    /// side of a square root) to that one's branch point.
    fn branch_beyond(&self, x: f64, dir: f64, (xa, xb): (f64, f64)) -> Option<f64> {
        let len = xb - xa;
        let mut at_end = false;
        let mut nearest: Option<(f64, usize)> = None;
        for (i, &c) in self.cuts.iter().enumerate() {
            // Modulo 1 by floor: no fmod on this path.
            let d = dir * (c - x);
            let d = d - d.floor();
            if d <= MERGE || d >= 1.0 - MERGE {
                at_end = true;
            } else if nearest.is_none_or(|(dn, _)| d < dn) {
                nearest = Some((d, i));
            }
        }
        let (d, i) = nearest?;
        (at_end && d < len && self.maps(i, xa, xb)).then_some(d)
    }

    /// The piece (xa, xb, `map`) as a [`Seg`] takes it: (ya, yb, ua, ub,
    /// map), x = ya + (yb − ya)·s(u) over u ∈ [ua, ub]. Where an unmapped
    /// end of the piece is a cut with a square-root branch point δ beyond
    /// it ([`Known::branch_beyond`]; an edge crossing 1e-6 of the half
    /// period from a stick-point birth, say), the map is anchored at the
    /// branch point instead: the span reaches out to it, the end map sits
    /// there, and the rule covers only the piece's part of u. Then the
    /// square root is analytic in u on the piece as well, where the plain
    /// end's Gauss rule would converge like ρ ≈ 1 + √(4δ/L) only, slowly
    /// enough to fool the Legendre-tail estimate (tests/envelope.rs,
    /// `near_coincident_edge_crossing_and_square_root`); no evaluation
    /// more.
    fn anchored(&self, xa: f64, xb: f64, map: Map) -> (f64, f64, f64, f64, Map) {
        let (ka, kb) = map.kinks();
        let da = if ka {
            None
        } else {
            self.branch_beyond(xa, -1.0, (xa, xb))
        };
        let db = if kb {
            None
        } else {
            self.branch_beyond(xb, 1.0, (xa, xb))
        };
        if da.is_none() && db.is_none() {
            return (xa, xb, 0.0, 1.0, map);
        }
        let (ya, yb) = (xa - da.unwrap_or(0.0), xb + db.unwrap_or(0.0));
        let m = Map::of(ka || da.is_some(), kb || db.is_some());
        let span = yb - ya;
        let ua = if da.is_some() {
            m.inverse((xa - ya) / span)
        } else {
            0.0
        };
        let ub = if db.is_some() {
            m.inverse((xb - ya) / span)
        } else {
            1.0
        };
        (ya, yb, ua, ub, m)
    }
}

/// The initial pieces of [0, 1) cut (cyclically) at the known cuts, as
/// (xa, xb, map), the map by the kinds of the cuts at either end, then
/// split at the real part of each complex singularity that lies well
/// inside a piece and close to the real axis against the piece's length:
/// `n` pieces written to `out`.
fn initial_pieces(known: &Known, out: &mut [(f64, f64, Map); MAX_PIECES]) -> usize {
    let cuts = known.cuts;
    if cuts.is_empty() {
        // No known singularity: two plain pieces.
        out[0] = (0.0, 0.5, Map::Plain);
        out[1] = (0.5, 1.0, Map::Plain);
        return 2;
    }
    let mut n = 0;
    for (i, &xa) in cuts.iter().enumerate() {
        let j = if i + 1 < cuts.len() { i + 1 } else { 0 };
        let xb = if i + 1 < cuts.len() {
            cuts[i + 1]
        } else {
            cuts[0] + 1.0
        };
        if xb > xa {
            out[n] = (
                xa,
                xb,
                Map::of(known.maps(i, xa, xb), known.maps(j, xa, xb)),
            );
            n += 1;
        }
    }
    if n == 0 {
        // All cuts coincide: one full cyclic piece from there.
        out[0] = (cuts[0], cuts[0] + 1.0, Map::Both);
        n = 1;
    }
    for &(x_r, sigma) in known.sites {
        n = split_at_site(out, n, x_r, sigma);
    }
    n
}

/// Nodes a Gauss rule needs on (xa, xb) for the complex singularities
/// `sites` (x_r, σ), from the rate ρ of the nearest: for a singularity at
/// z (the piece mapped to [−1, 1]) the error falls like ρ^{−2n},
/// ρ = α + √(α² − 1), α = (|z − 1| + |z + 1|)/2 (the Bernstein ellipse
/// through z), and the error estimate of [`Seg::new`] passes once
/// ρ^{−2n} ≲ 1e-14 (measured: it is pessimistic by up to ~1e3 against the
/// true error). The first rule of the piece is the smallest with that
/// many nodes (or by its length when there are no sites).
fn first_order(xa: f64, xb: f64, sites: &[(f64, f64)]) -> usize {
    if sites.is_empty() {
        return initial_order(xb - xa);
    }
    let half = 0.5 * (xb - xa);
    let mid = 0.5 * (xa + xb);
    // The smallest ellipse, of the nearest copy of each site (period 1).
    let mut alpha = f64::INFINITY;
    for &(x_r, sigma) in sites {
        let x = x_r + (mid - x_r).round();
        let (re, im) = ((x - mid) / half, sigma / half);
        let (im2, a, b) = (im * im, re - 1.0, re + 1.0);
        alpha = alpha.min(0.5 * ((a * a + im2).sqrt() + (b * b + im2).sqrt()));
    }
    let ln_rho = (alpha + (alpha * alpha - 1.0).max(0.0).sqrt()).ln();
    let need = 0.5 * 14.0 * std::f64::consts::LN_10 / ln_rho;
    RULES
        .iter()
        .position(|r| r.x.len() as f64 >= need)
        .unwrap_or(RULES.len() - 1)
}

/// A singularity at distance σ (fraction of the half period) from the
/// real axis is split at when σ is below this fraction of its piece's
/// length: then the Gauss rule on the whole piece converges slowly (the
/// rate ρ ≈ 1 + 2σ/length, i.e. ~80 nodes at σ = 0.13·length for 1e-10), on
/// the two parts, with the singularity above an end, ρ ≈ 1 + √(2σ/ℓ) for a
/// part of length ℓ (2–3 when σ is comparable to ℓ: ~20 nodes each).
const SPLIT_SIGMA: f64 = 0.25;

/// Splits the piece of `out[..n]` that holds x_r (modulo 1) at x_r, if σ is
/// small against its length and x_r is not within σ/2 of either end; the
/// new end is a split, not a kink. Returns the new count.
fn split_at_site(out: &mut [(f64, f64, Map); MAX_PIECES], n: usize, x_r: f64, sigma: f64) -> usize {
    if n >= MAX_PIECES {
        return n;
    }
    for j in 0..n {
        let (xa, xb, map) = out[j];
        // The piece may run past 1 (cyclic): try x_r and x_r + 1.
        for x in [x_r, x_r + 1.0] {
            let inside = x - xa > 0.5 * sigma && xb - x > 0.5 * sigma;
            if inside && sigma < SPLIT_SIGMA * (xb - xa) {
                let (ka, kb) = map.kinks();
                out[j] = (xa, x, Map::of(ka, false));
                out[n] = (x, xb, Map::of(false, kb));
                return n + 1;
            }
        }
    }
    n
}

/// Tolerances `rel_tol`·max(|I|, `FLOOR`·scale) and whether `err` meets them.
fn meets<const N: usize>(
    total: &[f64; N],
    err: &[f64; N],
    scales: &[f64; N],
    rel_tol: f64,
) -> ([f64; N], bool) {
    let mut tol = [0.0; N];
    for i in 0..N {
        tol[i] = rel_tol * total[i].abs().max(FLOOR * scales[i].abs());
    }
    let ok = (0..N).all(|i| err[i] <= tol[i]);
    (tol, ok)
}

/// ∫₀¹ f(x) dx for a 1-periodic f, cut (cyclically) at `cuts` ⊂ [0, 1)
/// (sorted, at most `MAX_CUTS`), each output to
/// `rel_tol`·max(|I|, `FLOOR`·scale). Returns the integrals and whether the
/// tolerance was met.
///
/// Without cuts: [`periodic_trapezoid`]. With cuts (or if that fails):
/// global adaptive over the pieces, each started with the Gauss rule its
/// length suggests; the worst piece (error over tolerance) is re-done with
/// the next larger rule if its observed decay says that could do, else
/// halved in u.
pub(crate) fn integrate_unit<const N: usize, F: FnMut(f64) -> [f64; N]>(
    cuts: &[f64],
    f: &mut F,
    scales: &[f64; N],
    rel_tol: f64,
) -> ([f64; N], bool) {
    integrate_cut(
        &Known::cuts(cuts),
        &mut |x, _, _| f(x),
        scales,
        rel_tol,
        None,
    )
}

/// [`integrate_unit`] for an integrand `g(x, sin πx, cos πx)`, with the
/// strip of analyticity `strip` (see [`periodic_trapezoid`]) when known.
fn integrate_cut<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
    known: &Known,
    g: &mut G,
    scales: &[f64; N],
    rel_tol: f64,
    strip: Option<&[(f64, [f64; N])]>,
) -> ([f64; N], bool) {
    if known.cuts.is_empty() {
        if let Some(v) = periodic_trapezoid(g, scales, rel_tol, strip, None) {
            return (v, true);
        }
    }
    let mut pieces = [(0.0, 0.0, Map::Plain); MAX_PIECES];
    let np = initial_pieces(known, &mut pieces);
    integrate_pieces(&pieces[..np], known, g, scales, rel_tol)
}

/// The mirror axis x_a ∈ [0, ½) of the motion (fraction of the half
/// period): ŵ² and R² are even about it (`A ∓ h cos(2πx + γ)`,
/// 2πx_a + γ ≡ 0 mod π), and so is c_psi·ŵR = ŵ1 ŵ2 ω_s sin φm, while
/// s_psi·ŵR = ½ dŵ²/dt is odd.
fn mirror_axis((_, _, gamma): (f64, f64, f64)) -> f64 {
    (-gamma / (2.0 * PI)).rem_euclid(0.5)
}

/// The kinked half period folded at its mirror axes: reflected about x_a
/// (x → 2x_a − x, the same as 2x_a + 1 − x since each row has period 1),
/// the motion keeps ŵ, R and cos ψ and negates sin ψ, so the contact in
/// the wave's frame is the mirror image of itself (the pressure and the
/// slip distribution reflected about the crest), and its kinks (levels
/// of ŵ² and R², stick points meeting the zone's edges) come in mirror
/// pairs. ∫ over [x_a, x_a + 1) = ∫ over [x_a, x_a + ½] of the row plus the
/// mirror's row, which `g` returns: one contact evaluation for two
/// instants.
fn integrate_folded<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
    known: &Known,
    x_a: f64,
    g: &mut G,
    scales: &[f64; N],
) -> ([f64; N], bool) {
    let mut pieces = [(0.0, 0.0, Map::Plain); MAX_PIECES];
    let np = half_pieces(known, x_a, &mut pieces);
    integrate_pieces(&pieces[..np], known, g, scales, REL_TOL)
}

/// The pieces of [x_a, x_a + ½] cut at the known cuts inside it (taken
/// modulo 1), mapped at the cuts as [`initial_pieces`] does; the axes are
/// plain ends unless a cut lies on them (within `MERGE`). Then split at
/// the complex singularities as there. Returns the count.
fn half_pieces(known: &Known, x_a: f64, out: &mut [(f64, f64, Map); MAX_PIECES]) -> usize {
    // Piece ends with the index of their cut, if any.
    let mut ends = [(0.0, None::<usize>); MAX_CUTS + 2];
    let (mut at_a, mut at_b, mut n) = (None, None, 1);
    for (i, &c) in known.cuts.iter().enumerate() {
        let y = x_a + (c - x_a).rem_euclid(1.0);
        if y - x_a <= MERGE || x_a + 1.0 - y <= MERGE {
            at_a = Some(i);
        } else if (y - x_a - 0.5).abs() <= MERGE {
            at_b = Some(i);
        } else if y < x_a + 0.5 {
            // Insertion in order (at most MAX_CUTS).
            let mut j = n;
            while j > 1 && ends[j - 1].0 > y {
                ends[j] = ends[j - 1];
                j -= 1;
            }
            ends[j] = (y, Some(i));
            n += 1;
        }
    }
    ends[0] = (x_a, at_a);
    ends[n] = (x_a + 0.5, at_b);
    let maps = |e: Option<usize>, xa: f64, xb: f64| e.is_some_and(|i| known.maps(i, xa, xb));
    for j in 0..n {
        let ((xa, ea), (xb, eb)) = (ends[j], ends[j + 1]);
        out[j] = (xa, xb, Map::of(maps(ea, xa, xb), maps(eb, xa, xb)));
    }
    for &(x_r, sigma) in known.sites {
        n = split_at_site(out, n, x_r, sigma);
    }
    n
}

/// [`integrate_cut`]'s adaptive loop over the initial `pieces`.
fn integrate_pieces<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
    pieces: &[(f64, f64, Map)],
    known: &Known,
    f: &mut G,
    scales: &[f64; N],
    rel_tol: f64,
) -> ([f64; N], bool) {
    let mut segs = [Seg::<N>::ZERO; MAX_SEG];
    for (s, &(xa, xb, mapped)) in segs.iter_mut().zip(pieces) {
        let order = first_order(xa, xb, known.sites);
        let (ya, yb, ua, ub, mapped) = known.anchored(xa, xb, mapped);
        *s = Seg::new(ya, yb, ua, ub, mapped, order, f);
    }
    let mut ns = pieces.len();
    loop {
        let mut total = [0.0; N];
        let mut err = [0.0; N];
        for s in &segs[..ns] {
            for i in 0..N {
                total[i] += s.val[i];
                err[i] += s.err[i];
            }
        }
        if total.iter().chain(err.iter()).any(|v| !v.is_finite()) {
            return (total, false);
        }
        let (tol, ok) = meets(&total, &err, scales, rel_tol);
        if ok {
            return (total, true);
        }
        let worst = worst_piece(&segs[..ns], &tol);
        let s = segs[worst];
        if let Some(order) = s.next_order(&tol) {
            segs[worst] = Seg::new(s.xa, s.xb, s.ua, s.ub, s.mapped, order, f);
            continue;
        }
        let um = 0.5 * (s.ua + s.ub);
        if ns + 1 > MAX_SEG || !(um > s.ua && um < s.ub) {
            // Out of room, or cannot split any further: the best estimate.
            return (total, false);
        }
        let order = s.order.saturating_sub(1);
        segs[worst] = Seg::new(s.xa, s.xb, s.ua, um, s.mapped, order, f);
        segs[ns] = Seg::new(s.xa, s.xb, um, s.ub, s.mapped, order, f);
        ns += 1;
    }
}

/// The piece with the largest error relative to the tolerance.
fn worst_piece<const N: usize>(segs: &[Seg<N>], tol: &[f64; N]) -> usize {
    let mut worst = 0;
    let mut worst_r = -1.0;
    for (j, s) in segs.iter().enumerate() {
        let mut r = 0.0_f64;
        for i in 0..N {
            let q = if tol[i] > 0.0 {
                s.err[i] / tol[i]
            } else if s.err[i] > 0.0 {
                f64::MAX
            } else {
                0.0
            };
            r = r.max(q);
        }
        if r > worst_r {
            worst_r = r;
            worst = j;
        }
    }
    worst
}

/// 10-point Gauss–Legendre nodes on [−1, 1].
const X10: [f64; 10] = [
    -0.9739065285171717,
    -0.8650633666889845,
    -0.6794095682990244,
    -0.4333953941292472,
    -0.14887433898163122,
    0.14887433898163122,
    0.4333953941292472,
    0.6794095682990244,
    0.8650633666889845,
    0.9739065285171717,
];
/// 10-point Gauss–Legendre weights.
const W10: [f64; 10] = [
    0.06667134430868814,
    0.1494513491505804,
    0.219086362515982,
    0.2692667193099965,
    0.2955242247147528,
    0.2955242247147528,
    0.2692667193099965,
    0.219086362515982,
    0.1494513491505804,
    0.06667134430868814,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 9: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA10: [f64; 10] = [
    -0.07872948881977154,
    0.26055550546134276,
    -0.4614236659817267,
    0.628279653017819,
    -0.7222179086488291,
    0.7222179086488291,
    -0.628279653017819,
    0.4614236659817267,
    -0.26055550546134276,
    0.07872948881977154,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 8: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB10: [f64; 10] = [
    0.144830863724745,
    -0.42574993188706245,
    0.5921584570032412,
    -0.5143321814813059,
    0.20309279264038213,
    0.20309279264038213,
    -0.5143321814813059,
    0.5921584570032412,
    -0.42574993188706245,
    0.144830863724745,
];
/// 20-point Gauss–Legendre nodes on [−1, 1].
const X20: [f64; 20] = [
    -0.993128599185095,
    -0.9639719272779138,
    -0.912234428251326,
    -0.8391169718222188,
    -0.7463319064601508,
    -0.636053680726515,
    -0.5108670019508271,
    -0.37370608871541955,
    -0.22778585114164507,
    -0.07652652113349734,
    0.07652652113349734,
    0.22778585114164507,
    0.37370608871541955,
    0.5108670019508271,
    0.636053680726515,
    0.7463319064601508,
    0.8391169718222188,
    0.912234428251326,
    0.9639719272779138,
    0.993128599185095,
];
/// 20-point Gauss–Legendre weights.
const W20: [f64; 20] = [
    0.017614007139150893,
    0.040601429800386446,
    0.06267204833410879,
    0.08327674157670471,
    0.1019301198172407,
    0.1181945319615186,
    0.1316886384491769,
    0.1420961093183824,
    0.14917298647260424,
    0.15275338713072628,
    0.15275338713072628,
    0.14917298647260424,
    0.1420961093183824,
    0.1316886384491769,
    0.1181945319615186,
    0.1019301198172407,
    0.08327674157670471,
    0.06267204833410879,
    0.040601429800386446,
    0.017614007139150893,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 19: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA20: [f64; 20] = [
    -0.021416031600054647,
    0.07390578438010252,
    -0.14141296162008368,
    0.21644186508752788,
    -0.2929997149232358,
    0.3657933000208384,
    -0.43015043504117584,
    0.4821106367038117,
    -0.5185550825232178,
    0.5373281811555966,
    -0.5373281811555966,
    0.5185550825232178,
    -0.4821106367038117,
    0.43015043504117584,
    -0.3657933000208384,
    0.2929997149232358,
    -0.21644186508752788,
    0.14141296162008368,
    -0.07390578438010252,
    0.021416031600054647,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 18: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB20: [f64; 20] = [
    0.041418332533338376,
    -0.13873656589564648,
    0.2512139774242344,
    -0.3536811352151885,
    0.4258408592497237,
    -0.45308286683916044,
    0.42793355453058834,
    -0.3508528512481702,
    0.2300222053129453,
    -0.08007550985266397,
    -0.08007550985266397,
    0.2300222053129453,
    -0.3508528512481702,
    0.42793355453058834,
    -0.45308286683916044,
    0.4258408592497237,
    -0.3536811352151885,
    0.2512139774242344,
    -0.13873656589564648,
    0.041418332533338376,
];
/// 14-point Gauss–Legendre nodes on [−1, 1].
const X14: [f64; 14] = [
    -0.9862838086968124,
    -0.9284348836635735,
    -0.827201315069765,
    -0.6872929048116855,
    -0.5152486363581541,
    -0.31911236892788974,
    -0.10805494870734367,
    0.10805494870734367,
    0.31911236892788974,
    0.5152486363581541,
    0.6872929048116855,
    0.827201315069765,
    0.9284348836635735,
    0.9862838086968124,
];
/// 14-point Gauss–Legendre weights.
const W14: [f64; 14] = [
    0.03511946033175175,
    0.08015808715975999,
    0.12151857068790331,
    0.15720316715819363,
    0.18553839747793788,
    0.20519846372129572,
    0.21526385346315793,
    0.21526385346315793,
    0.20519846372129572,
    0.18553839747793788,
    0.15720316715819363,
    0.12151857068790331,
    0.08015808715975999,
    0.03511946033175175,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 13: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA14: [f64; 14] = [
    -0.04218247575189058,
    0.14343250502248595,
    -0.26711942614641654,
    0.3927493583455796,
    -0.5034300113469102,
    0.5854454052740276,
    -0.6290077331980021,
    0.6290077331980021,
    -0.5854454052740276,
    0.5034300113469102,
    -0.3927493583455796,
    0.26711942614641654,
    -0.14343250502248595,
    0.04218247575189058,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 12: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB14: [f64; 14] = [
    0.08000748624006784,
    -0.2560918098348577,
    0.4249260395942234,
    -0.5191035526158824,
    0.4988300516312798,
    -0.3592747502979682,
    0.1307065352831396,
    0.1307065352831396,
    -0.3592747502979682,
    0.4988300516312798,
    -0.5191035526158824,
    0.4249260395942234,
    -0.2560918098348577,
    0.08000748624006784,
];
/// 24-point Gauss–Legendre nodes on [−1, 1].
const X24: [f64; 24] = [
    -0.9951872199970213,
    -0.9747285559713095,
    -0.9382745520027328,
    -0.8864155270044011,
    -0.820001985973903,
    -0.7401241915785544,
    -0.6480936519369755,
    -0.5454214713888396,
    -0.4337935076260451,
    -0.3150426796961634,
    -0.1911188674736163,
    -0.06405689286260563,
    0.06405689286260563,
    0.1911188674736163,
    0.3150426796961634,
    0.4337935076260451,
    0.5454214713888396,
    0.6480936519369755,
    0.7401241915785544,
    0.820001985973903,
    0.8864155270044011,
    0.9382745520027328,
    0.9747285559713095,
    0.9951872199970213,
];
/// 24-point Gauss–Legendre weights.
const W24: [f64; 24] = [
    0.01234122979998869,
    0.02853138862893356,
    0.04427743881741941,
    0.05929858491543636,
    0.07334648141108016,
    0.0861901615319532,
    0.09761865210411393,
    0.10744427011596556,
    0.11550566805372552,
    0.1216704729278033,
    0.12583745634682825,
    0.12793819534675202,
    0.12793819534675202,
    0.12583745634682825,
    0.1216704729278033,
    0.11550566805372552,
    0.10744427011596556,
    0.09761865210411393,
    0.0861901615319532,
    0.07334648141108016,
    0.05929858491543636,
    0.04427743881741941,
    0.02853138862893356,
    0.01234122979998869,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 23: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA24: [f64; 24] = [
    -0.015074422043109511,
    0.052251866135701285,
    -0.10078656328461245,
    0.15608887413910463,
    -0.2146500768800602,
    0.2733842651225168,
    -0.32949021039193743,
    0.3804443849065232,
    -0.42403723477919636,
    0.45842246936301134,
    -0.4821658954123008,
    0.49428664713009585,
    -0.49428664713009585,
    0.4821658954123008,
    -0.45842246936301134,
    0.42403723477919636,
    -0.3804443849065232,
    0.32949021039193743,
    -0.2733842651225168,
    0.2146500768800602,
    -0.15608887413910463,
    0.10078656328461245,
    -0.052251866135701285,
    0.015074422043109511,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 22: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB24: [f64; 24] = [
    0.029351489020717495,
    -0.09964836396246136,
    0.18501939296171294,
    -0.2707035684056171,
    0.34437421825650044,
    -0.39587929867976035,
    0.41779665729859583,
    -0.4059832229947912,
    0.3598916075978797,
    -0.2825660410064126,
    0.1802954345196543,
    -0.061948304606013464,
    -0.061948304606013464,
    0.1802954345196543,
    -0.2825660410064126,
    0.3598916075978797,
    -0.4059832229947912,
    0.41779665729859583,
    -0.39587929867976035,
    0.34437421825650044,
    -0.2707035684056171,
    0.18501939296171294,
    -0.09964836396246136,
    0.029351489020717495,
];
/// 30-point Gauss–Legendre nodes on [−1, 1].
const X30: [f64; 30] = [
    -0.9968934840746495,
    -0.9836681232797472,
    -0.9600218649683075,
    -0.9262000474292743,
    -0.8825605357920527,
    -0.8295657623827684,
    -0.7677774321048262,
    -0.6978504947933158,
    -0.6205261829892429,
    -0.5366241481420199,
    -0.44703376953808915,
    -0.3527047255308781,
    -0.25463692616788985,
    -0.15386991360858354,
    -0.0514718425553177,
    0.0514718425553177,
    0.15386991360858354,
    0.25463692616788985,
    0.3527047255308781,
    0.44703376953808915,
    0.5366241481420199,
    0.6205261829892429,
    0.6978504947933158,
    0.7677774321048262,
    0.8295657623827684,
    0.8825605357920527,
    0.9262000474292743,
    0.9600218649683075,
    0.9836681232797472,
    0.9968934840746495,
];
/// 30-point Gauss–Legendre weights.
const W30: [f64; 30] = [
    0.007968192496169034,
    0.01846646831109169,
    0.02878470788332254,
    0.03879919256962683,
    0.04840267283059379,
    0.05749315621761923,
    0.06597422988218044,
    0.0737559747377049,
    0.08075589522941996,
    0.08689978720108285,
    0.09212252223778594,
    0.09636873717464392,
    0.09959342058679493,
    0.10176238974840528,
    0.10285265289355859,
    0.10285265289355859,
    0.10176238974840528,
    0.09959342058679493,
    0.09636873717464392,
    0.09212252223778594,
    0.08689978720108285,
    0.08075589522941996,
    0.0737559747377049,
    0.06597422988218044,
    0.05749315621761923,
    0.04840267283059379,
    0.03879919256962683,
    0.02878470788332254,
    0.01846646831109169,
    0.007968192496169034,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 29: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA30: [f64; 30] = [
    -0.009777096682966837,
    0.0340141979945097,
    -0.06604476445935362,
    0.10327752910218455,
    -0.14385731062825963,
    0.18619853854384932,
    -0.2288594911571084,
    0.2705048330807673,
    -0.3099001675951211,
    0.34591997526613694,
    -0.3775611561075061,
    0.40395832702892875,
    -0.4243987077995153,
    0.4383352543217131,
    -0.4453971620371079,
    0.4453971620371079,
    -0.4383352543217131,
    0.4243987077995153,
    -0.40395832702892875,
    0.3775611561075061,
    -0.34591997526613694,
    0.3099001675951211,
    -0.2705048330807673,
    0.2288594911571084,
    -0.18619853854384932,
    0.14385731062825963,
    -0.10327752910218455,
    0.06604476445935362,
    -0.0340141979945097,
    0.009777096682966837,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 28: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB30: [f64; 30] = [
    0.01915735402261899,
    -0.06576361694652247,
    0.12462247665574588,
    -0.18801283393485604,
    0.24954754321737221,
    -0.3036015226605559,
    0.34536723064500163,
    -0.3710344862667446,
    0.37797126144879406,
    -0.3648570236893957,
    0.33174508449021245,
    -0.28004298686403806,
    0.21240869648794825,
    -0.13256747033456825,
    0.04506029372898908,
    0.04506029372898908,
    -0.13256747033456825,
    0.21240869648794825,
    -0.28004298686403806,
    0.33174508449021245,
    -0.3648570236893957,
    0.37797126144879406,
    -0.3710344862667446,
    0.34536723064500163,
    -0.3036015226605559,
    0.24954754321737221,
    -0.18801283393485604,
    0.12462247665574588,
    -0.06576361694652247,
    0.01915735402261899,
];
/// 40-point Gauss–Legendre nodes on [−1, 1].
const X40: [f64; 40] = [
    -0.9982377097105591,
    -0.990726238699457,
    -0.9772599499837743,
    -0.9579168192137917,
    -0.9328128082786765,
    -0.9020988069688742,
    -0.8659595032122595,
    -0.8246122308333117,
    -0.7783056514265194,
    -0.7273182551899271,
    -0.6719566846141796,
    -0.6125538896679802,
    -0.5494671250951282,
    -0.4830758016861787,
    -0.413779204371605,
    -0.3419940908257585,
    -0.2681521850072537,
    -0.1926975807013711,
    -0.11608407067525521,
    -0.038772417506050816,
    0.038772417506050816,
    0.11608407067525521,
    0.1926975807013711,
    0.2681521850072537,
    0.3419940908257585,
    0.413779204371605,
    0.4830758016861787,
    0.5494671250951282,
    0.6125538896679802,
    0.6719566846141796,
    0.7273182551899271,
    0.7783056514265194,
    0.8246122308333117,
    0.8659595032122595,
    0.9020988069688742,
    0.9328128082786765,
    0.9579168192137917,
    0.9772599499837743,
    0.990726238699457,
    0.9982377097105591,
];
/// 40-point Gauss–Legendre weights.
const W40: [f64; 40] = [
    0.004521277098536349,
    0.010498284531153814,
    0.016421058381906828,
    0.022245849194166653,
    0.027937006980023434,
    0.03346019528254789,
    0.03878216797447219,
    0.04387090818567321,
    0.04869580763507193,
    0.0532278469839367,
    0.05743976909939129,
    0.061306242492928834,
    0.06480401345660076,
    0.06791204581523368,
    0.07061164739128656,
    0.07288658239580377,
    0.07472316905796794,
    0.07611036190062598,
    0.07703981816424763,
    0.07750594797842451,
    0.07750594797842451,
    0.07703981816424763,
    0.07611036190062598,
    0.07472316905796794,
    0.07288658239580377,
    0.07061164739128656,
    0.06791204581523368,
    0.06480401345660076,
    0.061306242492928834,
    0.05743976909939129,
    0.0532278469839367,
    0.04869580763507193,
    0.04387090818567321,
    0.03878216797447219,
    0.03346019528254789,
    0.027937006980023434,
    0.022245849194166653,
    0.016421058381906828,
    0.010498284531153814,
    0.004521277098536349,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 39: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA40: [f64; 40] = [
    -0.005572434390716076,
    0.01944218174935007,
    -0.037947246404766634,
    0.05978992298385884,
    -0.08411630405708458,
    0.11023686817560509,
    -0.13754261121620884,
    0.165472320606339,
    -0.1934988570759952,
    0.22112394077438474,
    -0.2478771830577168,
    0.27331736347088675,
    -0.29703490047821884,
    0.31865491006693347,
    -0.33784047493178176,
    0.35429587360243736,
    -0.36776959433696843,
    0.3780570069809901,
    -0.38500259944984044,
    0.3885017104890411,
    -0.3885017104890411,
    0.38500259944984044,
    -0.3780570069809901,
    0.36776959433696843,
    -0.35429587360243736,
    0.33784047493178176,
    -0.31865491006693347,
    0.29703490047821884,
    -0.27331736347088675,
    0.2478771830577168,
    -0.22112394077438474,
    0.1934988570759952,
    -0.165472320606339,
    0.13754261121620884,
    -0.11023686817560509,
    0.08411630405708458,
    -0.05978992298385884,
    0.037947246404766634,
    -0.01944218174935007,
    0.005572434390716076,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 38: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB40: [f64; 40] = [
    0.010982597155515082,
    -0.038029864844660234,
    0.07321776814135474,
    -0.11307898741337642,
    0.15491761454698563,
    -0.1963392343441111,
    0.23515865406427022,
    -0.2694022681179369,
    0.2973409373980788,
    -0.3175311760621918,
    0.32885462100411095,
    -0.33055036631557627,
    0.32223693043688995,
    -0.3039219144338521,
    0.27599833192252415,
    -0.2392273417577102,
    0.19470776828597636,
    -0.14383337531173682,
    0.08823937205849482,
    -0.029740066413051304,
    -0.029740066413051304,
    0.08823937205849482,
    -0.14383337531173682,
    0.19470776828597636,
    -0.2392273417577102,
    0.27599833192252415,
    -0.3039219144338521,
    0.32223693043688995,
    -0.33055036631557627,
    0.32885462100411095,
    -0.3175311760621918,
    0.2973409373980788,
    -0.2694022681179369,
    0.23515865406427022,
    -0.1963392343441111,
    0.15491761454698563,
    -0.11307898741337642,
    0.07321776814135474,
    -0.038029864844660234,
    0.010982597155515082,
];
/// 80-point Gauss–Legendre nodes on [−1, 1].
const X80: [f64; 80] = [
    -0.9995538226516306,
    -0.9976498643982377,
    -0.9942275409656882,
    -0.9892913024997555,
    -0.982848572738629,
    -0.9749091405857278,
    -0.9654850890437993,
    -0.9545907663436349,
    -0.9422427613098727,
    -0.9284598771724458,
    -0.9132631025717577,
    -0.8966755794387706,
    -0.8787225676782138,
    -0.8594314066631111,
    -0.8388314735802552,
    -0.8169541386814635,
    -0.7938327175046055,
    -0.7695024201350413,
    -0.7440002975835973,
    -0.7173651853620999,
    -0.6896376443420276,
    -0.6608598989861199,
    -0.631075773046872,
    -0.6003306228297517,
    -0.5686712681227097,
    -0.536145920897132,
    -0.5028041118887849,
    -0.46869661517054445,
    -0.4338753708317561,
    -0.39839340588196925,
    -0.3623047534994873,
    -0.32566437074770194,
    -0.28852805488451183,
    -0.25095235839227215,
    -0.21299450285766613,
    -0.1747122918326468,
    -0.1361640228091439,
    -0.0974083984415846,
    -0.058504437152420666,
    -0.019511383256794,
    0.019511383256794,
    0.058504437152420666,
    0.0974083984415846,
    0.1361640228091439,
    0.1747122918326468,
    0.21299450285766613,
    0.25095235839227215,
    0.28852805488451183,
    0.32566437074770194,
    0.3623047534994873,
    0.39839340588196925,
    0.4338753708317561,
    0.46869661517054445,
    0.5028041118887849,
    0.536145920897132,
    0.5686712681227097,
    0.6003306228297517,
    0.631075773046872,
    0.6608598989861199,
    0.6896376443420276,
    0.7173651853620999,
    0.7440002975835973,
    0.7695024201350413,
    0.7938327175046055,
    0.8169541386814635,
    0.8388314735802552,
    0.8594314066631111,
    0.8787225676782138,
    0.8966755794387706,
    0.9132631025717577,
    0.9284598771724458,
    0.9422427613098727,
    0.9545907663436349,
    0.9654850890437993,
    0.9749091405857278,
    0.982848572738629,
    0.9892913024997555,
    0.9942275409656882,
    0.9976498643982377,
    0.9995538226516306,
];
/// 80-point Gauss–Legendre weights.
const W80: [f64; 80] = [
    0.0011449500031856929,
    0.002663533589513107,
    0.00418031312469486,
    0.005690922451403788,
    0.007192904768117926,
    0.008683945269261181,
    0.01016176604110297,
    0.011624114120797488,
    0.013068761592401376,
    0.014493508040508753,
    0.015896183583725444,
    0.017274652056269577,
    0.018626814208299293,
    0.019950610878141723,
    0.021244026115782185,
    0.022505090246332377,
    0.02373188286592992,
    0.02492253576411566,
    0.026075235767564948,
    0.027188227500486294,
    0.028259816057277006,
    0.029288369583267835,
    0.030272321759557897,
    0.031210174188114764,
    0.03210049867348791,
    0.03294193939764544,
    0.03373321498461149,
    0.03447312045175391,
    0.035160529044747604,
    0.03579439395341604,
    0.03637374990583596,
    0.03689771463827604,
    0.0373654902387305,
    0.03777636436200141,
    0.03812971131447762,
    0.038424993006959444,
    0.03866175977407642,
    0.03883965105905192,
    0.03895839596276953,
    0.03901781365630669,
    0.03901781365630669,
    0.03895839596276953,
    0.03883965105905192,
    0.03866175977407642,
    0.038424993006959444,
    0.03812971131447762,
    0.03777636436200141,
    0.0373654902387305,
    0.03689771463827604,
    0.03637374990583596,
    0.03579439395341604,
    0.035160529044747604,
    0.03447312045175391,
    0.03373321498461149,
    0.03294193939764544,
    0.03210049867348791,
    0.031210174188114764,
    0.030272321759557897,
    0.029288369583267835,
    0.028259816057277006,
    0.027188227500486294,
    0.026075235767564948,
    0.02492253576411566,
    0.02373188286592992,
    0.022505090246332377,
    0.021244026115782185,
    0.019950610878141723,
    0.018626814208299293,
    0.017274652056269577,
    0.015896183583725444,
    0.014493508040508753,
    0.013068761592401376,
    0.011624114120797488,
    0.01016176604110297,
    0.008683945269261181,
    0.007192904768117926,
    0.005690922451403788,
    0.00418031312469486,
    0.002663533589513107,
    0.0011449500031856929,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 79: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TA80: [f64; 80] = [
    -0.0014203837962782065,
    0.004969667974953729,
    -0.009749095640873635,
    0.015473942923930893,
    -0.021980582743153818,
    0.02915291637068118,
    -0.03689903349521001,
    0.045141093967095446,
    -0.053810165021197155,
    0.06284330859958565,
    -0.07218182597799107,
    0.08177015279839142,
    -0.09155514478585657,
    0.10148561060305315,
    -0.1115120075945014,
    0.12158624848454656,
    -0.13166158566267597,
    0.14169255084567173,
    -0.15163493486473342,
    0.16144579680915175,
    -0.17108349472968143,
    0.18050773212434695,
    -0.18967961583333298,
    0.1985617219659682,
    -0.20711816720354467,
    0.21531468335281237,
    -0.22311869342314447,
    0.23049938780422813,
    -0.23742779935695238,
    0.2438768764166415,
    -0.24982155285766897,
    0.2552388144914613,
    -0.2601077611725578,
    0.2644096640748353,
    -0.26812801767585254,
    0.27124858605438934,
    -0.2737594431666271,
    0.2756510068217539,
    -0.2769160661292237,
    0.27754980223848635,
    -0.27754980223848635,
    0.2769160661292237,
    -0.2756510068217539,
    0.2737594431666271,
    -0.27124858605438934,
    0.26812801767585254,
    -0.2644096640748353,
    0.2601077611725578,
    -0.2552388144914613,
    0.24982155285766897,
    -0.2438768764166415,
    0.23742779935695238,
    -0.23049938780422813,
    0.22311869342314447,
    -0.21531468335281237,
    0.20711816720354467,
    -0.1985617219659682,
    0.18967961583333298,
    -0.18050773212434695,
    0.17108349472968143,
    -0.16144579680915175,
    0.15163493486473342,
    -0.14169255084567173,
    0.13166158566267597,
    -0.12158624848454656,
    0.1115120075945014,
    -0.10148561060305315,
    0.09155514478585657,
    -0.08177015279839142,
    0.07218182597799107,
    -0.06284330859958565,
    0.053810165021197155,
    -0.045141093967095446,
    0.03689903349521001,
    -0.02915291637068118,
    0.021980582743153818,
    -0.015473942923930893,
    0.009749095640873635,
    -0.004969667974953729,
    0.0014203837962782065,
];
/// (2j + 1)/2·w_i·P_j(x_i), j = 78: Σ_i of it times g_i is the discrete
/// Legendre coefficient a_j of the sampled integrand.
const TB80: [f64; 80] = [
    0.002821528586741698,
    -0.009853217813505023,
    0.01926294485505978,
    -0.030422699146248174,
    0.042933705660766625,
    -0.0564831241669356,
    0.070799978005585,
    -0.08563708383457341,
    0.10076267646518455,
    -0.11595640533679002,
    0.13100755366692232,
    -0.14571448057194022,
    0.15988476949277866,
    -0.17333579251940978,
    0.18589551543576027,
    -0.1974034311173903,
    0.2077115452025062,
    -0.21668536005270636,
    0.22420481716656404,
    -0.23016516773122495,
    0.2344777477432309,
    -0.23707063916470505,
    0.23788920253596035,
    -0.236896469724336,
    0.2340733882885824,
    -0.22941891142597703,
    0.22294992973808228,
    -0.2147010431575665,
    0.20472417335705312,
    -0.19308801883041257,
    0.17987735660673704,
    -0.16519219622968223,
    0.14914679320839108,
    -0.13186853061597756,
    0.1134966788715382,
    -0.09418104498443784,
    0.07408052365795927,
    -0.05336156363570667,
    0.03219656352170107,
    -0.010762212007577583,
    -0.010762212007577583,
    0.03219656352170107,
    -0.05336156363570667,
    0.07408052365795927,
    -0.09418104498443784,
    0.1134966788715382,
    -0.13186853061597756,
    0.14914679320839108,
    -0.16519219622968223,
    0.17987735660673704,
    -0.19308801883041257,
    0.20472417335705312,
    -0.2147010431575665,
    0.22294992973808228,
    -0.22941891142597703,
    0.2340733882885824,
    -0.236896469724336,
    0.23788920253596035,
    -0.23707063916470505,
    0.2344777477432309,
    -0.23016516773122495,
    0.22420481716656404,
    -0.21668536005270636,
    0.2077115452025062,
    -0.1974034311173903,
    0.18589551543576027,
    -0.17333579251940978,
    0.15988476949277866,
    -0.14571448057194022,
    0.13100755366692232,
    -0.11595640533679002,
    0.10076267646518455,
    -0.08563708383457341,
    0.070799978005585,
    -0.0564831241669356,
    0.042933705660766625,
    -0.030422699146248174,
    0.01926294485505978,
    -0.009853217813505023,
    0.002821528586741698,
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Slip at the contact edges θ = ±k x0 at half-period fraction x, from
    /// `evaluate` (v_h = d_sp v̂_h cos(θ + k x_c), eq. 5), over v̂_h; None
    /// unless the contact is partial.
    fn edge_slips(
        p: &ContactParams,
        e: &Sinusoidal,
        w_r: f64,
        om: f64,
        x: f64,
    ) -> Option<[f64; 2]> {
        let c = evaluate(p, &e.at(x * 0.5 / e.f_s), w_r, om);
        if !(c.kx0 > 0.0 && c.kx0 < PI && c.v_h_hat > 0.0) {
            return None;
        }
        let s = |th: f64| (c.d_sp * c.v_h_hat * (th + c.kx_c).cos() - om * p.r_w) / c.v_h_hat;
        Some([s(c.kx0), s(-c.kx0)])
    }

    /// The cubic finds every edge crossing a fine sampling sees, and each
    /// instant it gives is one.
    #[test]
    fn edge_crossings_are_the_zeros_of_the_edge_slip() {
        let p = ContactParams::TABLE_I;
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        let mut rnd = || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut found = 0;
        for _ in 0..200 {
            let e = Sinusoidal {
                w1_hat: 1e-6 * (0.2 + rnd()),
                w2_hat: 1e-6 * (0.2 + rnd()),
                phi_m: (2.0 * rnd() - 1.0) * PI,
                f_s: 40e3,
            };
            let (_, w_max) = amplitude_range(&e);
            let w_r = (2.0 * rnd() - 1.0) * w_max;
            let vh = p.a * p.k() * e.omega_s() * w_max;
            let om = (2.0 * rnd() - 1.0) * vh / p.r_w;
            let (a, h, gamma) = amplitude_ripple(&e);
            let nu = om * p.r_w / (p.a * p.k() * e.omega_s() * w_max);
            let mut cuts = [0.0; 6];
            let mut n = 0;
            edge_crossings(&e, a, h, gamma, w_r / w_max, nu, &mut cuts, &mut n);
            for &x in &cuts[..n] {
                let s = edge_slips(&p, &e, w_r, om, x).expect("partial contact");
                assert!(
                    s[0].abs().min(s[1].abs()) < 1e-7,
                    "{e:?}: slip {s:?} at {x}"
                );
            }
            // Sign changes of either edge's slip on a fine grid.
            let m = 4000;
            let mut prev: Option<[f64; 2]> = None;
            for j in 0..=m {
                let x = j as f64 / m as f64;
                let cur = edge_slips(&p, &e, w_r, om, x);
                if let (Some(a), Some(b)) = (prev, cur) {
                    for k in 0..2 {
                        if a[k] * b[k] < 0.0 {
                            let near = cuts[..n].iter().any(|&c| {
                                (c - x).abs() < 2.0 / m as f64
                                    || (c - x).abs() > 1.0 - 2.0 / m as f64
                            });
                            assert!(
                                near,
                                "{e:?} w_R {w_r:e} ω_R {om}: crossing near {x} missed, cuts {:?}",
                                &cuts[..n]
                            );
                            found += 1;
                        }
                    }
                }
                prev = cur;
            }
        }
        assert!(found > 20, "only {found} crossings: the test sees too few");
    }
}
