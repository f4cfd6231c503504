//! The layout of a kinked period's pieces (docs/contact-model.md §7,
//! "Quadrature"): what is known of the integrand ([`Known`]: the cuts and
//! their kinds, the complex singularities, the anchored end maps), the
//! initial pieces of the half period ([`initial_pieces`]) or of its folded
//! half between two mirror axes ([`half_pieces`]), split at the near
//! singularities, and the rule each piece starts with ([`first_order`]).

use super::gauss::{initial_order, Map, RULES};
use super::kinks::{Kink, MAX_SITES};
use super::{MAX_CUTS, MERGE};

/// Room for the initial pieces: one per cut, and one more per split at a
/// near singularity ([`singular_sites`]).
///
/// [`singular_sites`]: super::kinks::singular_sites
pub(super) const MAX_PIECES: usize = MAX_CUTS + 1 + MAX_SITES;

/// What is known of the integrand for laying out the pieces: the cuts
/// (sorted, in [0, 1)) with their kinds (none: every cut is
/// [`Kink::Other`]), the ripple (A, h, γ) the kinds are tested on, and the
/// complex singularities ([`singular_sites`]).
///
/// [`singular_sites`]: super::kinks::singular_sites
pub(super) struct Known<'a> {
    pub(super) cuts: &'a [f64],
    pub(super) kinds: &'a [Kink],
    pub(super) rip: (f64, f64, f64),
    pub(super) sites: &'a [(f64, f64)],
}

impl<'a> Known<'a> {
    /// Cuts alone, each mapped on both sides.
    pub(super) fn cuts(cuts: &'a [f64]) -> Self {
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
    ///
    /// [`Seg`]: super::gauss::Seg
    pub(super) fn anchored(&self, xa: f64, xb: f64, map: Map) -> (f64, f64, f64, f64, Map) {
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
pub(super) fn initial_pieces(known: &Known, out: &mut [(f64, f64, Map); MAX_PIECES]) -> usize {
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
///
/// [`Seg::new`]: super::gauss::Seg::new
pub(super) fn first_order(xa: f64, xb: f64, sites: &[(f64, f64)]) -> usize {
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

/// The pieces of [x_a, x_a + ½] cut at the known cuts inside it (taken
/// modulo 1), mapped at the cuts as [`initial_pieces`] does; the axes are
/// plain ends unless a cut lies on them (within `MERGE`). Then split at
/// the complex singularities as there. Returns the count.
pub(super) fn half_pieces(
    known: &Known,
    x_a: f64,
    out: &mut [(f64, f64, Map); MAX_PIECES],
) -> usize {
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
