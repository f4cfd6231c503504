//! The periodic trapezoid of a kink-free period (docs/contact-model.md §7,
//! "Quadrature"): nested doubling, its error from the integrand's strip of
//! analyticity when known ([`periodic_trapezoid`]).

use super::gauss::square_law;
use super::integrate::meets;
use std::f64::consts::PI;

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
///
/// [`strip_sources`]: super::kinks::strip_sources
pub(super) const ALG_THREE_HALVES: f64 = 0.176_776_695_296_636_9;
pub(super) const ALG_HALF: f64 = 0.353_553_390_593_273_8;
pub(super) const ALG_MINUS_HALF: f64 = std::f64::consts::FRAC_1_SQRT_2;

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
///
/// [`integrate_folded`]: super::integrate::integrate_folded
/// [`strip_sources`]: super::kinks::strip_sources
pub(super) fn periodic_trapezoid<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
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
