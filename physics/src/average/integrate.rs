//! The adaptive integration of a period over its pieces
//! (docs/contact-model.md §7, "Quadrature"): the trapezoid first when no
//! cut is known ([`integrate_cut`]), else the pieces, the worst re-done
//! with a larger rule or halved until every output meets its tolerance
//! ([`integrate_pieces`]); the folded half period between two mirror axes
//! ([`integrate_folded`]); and [`integrate_unit`], the same for any
//! 1-periodic integrand (the mean axial force of `equilibrium`).

use super::gauss::{Map, Seg};
use super::pieces::{first_order, half_pieces, initial_pieces, Known, MAX_PIECES};
use super::trapezoid::periodic_trapezoid;
use super::{FLOOR, MAX_SEG, REL_TOL};
use std::f64::consts::PI;

/// Tolerances `rel_tol`·max(|I|, `FLOOR`·scale) and whether `err` meets them.
pub(super) fn meets<const N: usize>(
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
pub(super) fn integrate_cut<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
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
pub(super) fn mirror_axis((_, _, gamma): (f64, f64, f64)) -> f64 {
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
pub(super) fn integrate_folded<const N: usize, G: FnMut(f64, f64, f64) -> [f64; N]>(
    known: &Known,
    x_a: f64,
    g: &mut G,
    scales: &[f64; N],
) -> ([f64; N], bool) {
    let mut pieces = [(0.0, 0.0, Map::Plain); MAX_PIECES];
    let np = half_pieces(known, x_a, &mut pieces);
    integrate_pieces(&pieces[..np], known, g, scales, REL_TOL)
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
