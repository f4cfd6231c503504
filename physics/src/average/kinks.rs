//! Where the integrand of a period is not analytic, in closed form
//! (docs/contact-model.md §7, "Quadrature"): the kink instants of a half
//! period ([`kink_instants`]: lift-off and full contact, stick-point births,
//! the self-locking band, each labelled with its [`Kink`], and a stick point
//! crossing a zone edge, the roots of a cubic, [`edge_crossings`]), the
//! complex singularities of the levels without a real root
//! ([`singular_sites`]) and, for a kink-free period, the strip of
//! analyticity the trapezoid's error follows ([`strip_sources`]).

use super::trapezoid::{ALG_HALF, ALG_MINUS_HALF, ALG_THREE_HALVES};
use super::{range_of, MAX_CUTS, MERGE};
use crate::{excitation::Sinusoidal, params::ContactParams, roots};
use std::f64::consts::PI;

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
pub(super) enum Kink {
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
    pub(super) fn maps(self, (a, h, gamma): (f64, f64, f64), x_mid: f64) -> bool {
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
pub(super) fn kink_instants(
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
pub(super) const MAX_SITES: usize = 5;

/// The complex singularities of the integrand's closed-form pieces (the
/// ingredients of [`strip_sources`]: ŵ = |w_R|, ŵ = 0, R = 0, a k R = |v_R|,
/// a k R = v_lock) that lie off the real axis, as (real part x_r,
/// distance σ), both as fractions of the half period: a level
/// `A ± h cos X = level` with cos X = c, |c| > 1, is met at
/// X = ±i acosh|c| (c > 1) or π ± i acosh|c| (c < −1). Writes them to
/// `out`; returns how many.
pub(super) fn singular_sites(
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
///
/// [`periodic_trapezoid`]: super::trapezoid::periodic_trapezoid
pub(super) fn strip_sources(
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
pub(super) fn edge_crossings(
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

/// Real roots in (lo, hi) of Σ `coef[i]` cⁱ (degree ≤ 3), ascending: the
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
