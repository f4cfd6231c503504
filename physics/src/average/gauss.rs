//! The Gauss–Legendre pieces of a kinked period (docs/contact-model.md §7,
//! "Quadrature"): the rules ([`RULES`]), the end maps s(u) of a piece at
//! its kinks ([`Map`]), and one piece by one rule with its error estimate
//! from the last two discrete Legendre coefficients of its samples
//! ([`Seg`]), which needs no extra evaluation.

use std::f64::consts::PI;

/// A Gauss–Legendre rule with the two rows that give its last two discrete
/// Legendre coefficients.
pub(super) struct Rule {
    pub(super) x: &'static [f64],
    w: &'static [f64],
    ta: &'static [f64],
    tb: &'static [f64],
}

/// The rules a piece may use, in increasing order.
pub(super) const RULES: [Rule; 7] = [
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
pub(super) enum Map {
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
    pub(super) fn of(kink_a: bool, kink_b: bool) -> Self {
        match (kink_a, kink_b) {
            (true, true) => Map::Both,
            (true, false) => Map::Start,
            (false, true) => Map::End,
            (false, false) => Map::Plain,
        }
    }

    /// Whether the start and the end are kinks.
    pub(super) fn kinks(self) -> (bool, bool) {
        match self {
            Map::Plain => (false, false),
            Map::Both => (true, true),
            Map::Start => (true, false),
            Map::End => (false, true),
        }
    }

    /// u ∈ [0, 1] with s(u) = `s` ∈ [0, 1], by bisection (s is increasing;
    /// needed once per anchored piece end, [`Known::anchored`]).
    ///
    /// [`Known::anchored`]: super::pieces::Known::anchored
    pub(super) fn inverse(self, s: f64) -> f64 {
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
pub(super) struct Seg<const N: usize> {
    pub(super) xa: f64,
    pub(super) xb: f64,
    pub(super) ua: f64,
    pub(super) ub: f64,
    pub(super) mapped: Map,
    pub(super) order: usize,
    pub(super) val: [f64; N],
    pub(super) err: [f64; N],
    size: [f64; N],
    tail: [f64; N],
}

impl<const N: usize> Seg<N> {
    pub(super) const ZERO: Self = Seg {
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
    pub(super) fn new<F: FnMut(f64, f64, f64) -> [f64; N]>(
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
    pub(super) fn next_order(&self, tol: &[f64; N]) -> Option<usize> {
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
pub(super) fn initial_order(len: f64) -> usize {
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
pub(super) fn square_law(d: f64, c: f64) -> f64 {
    if c > 0.0 {
        d * (d / c).min(1.0)
    } else {
        d
    }
}

// The nodes X<n>, weights W<n> and Legendre-tail rows TA<n>, TB<n> of the
// rules, generated by physics/build.rs from tables/gauss_legendre.txt.
include!(concat!(env!("OUT_DIR"), "/gauss_legendre.rs"));
