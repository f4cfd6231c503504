//! Period average of the contact over one carrier period, for sinusoidal
//! excitation with w_R and ω_R frozen (the fast system-level mode).
//!
//! API CONTRACT (used by the FMI shell; keep the signature):
//! `period_average(&ContactParams, &Sinusoidal, w_r, omega_r) -> Averaged`.
//!
//! Method (docs/contact-model.md §7):
//! - F_Rz, M_R, p_t, p_n have period T_s/2; F_d1, F_d2 are antiperiodic over
//!   T_s/2 (odd harmonics only), so F_d·cos ω_s t, F_d·sin ω_s t have period
//!   T_s/2 too: everything is integrated over one half period.
//! - ŵ²(t) and R²(t) = ẇ1² + ẇ2² are both `A ∓ ½|Z| cos(2ω_s t + γ)` with
//!   `Z = ŵ1² + ŵ2² e^{2iφm}`, so the instants where the contact changes its
//!   nature with a non-smooth (√ or ^{3/2}) dependence on t are known in
//!   closed form: lift-off (ŵ = w_R), onset of full contact (ŵ = −w_R) and the
//!   birth of a pair of stick points (a k R = |v_R|). The half period is cut
//!   there (cyclically, so that no artificial cut remains), and each piece is
//!   mapped by t = t_a + (t_b − t_a)·u²(3 − 2u), whose vanishing Jacobian at
//!   both ends turns those endpoint singularities into smooth integrands.
//! - Remaining kinks (a stick point crossing the contact edge: a jump in the
//!   second derivative) are left to global adaptive Gauss–Kronrod (G7/K15),
//!   bisecting the piece with the largest error until every output meets
//!   its tolerance. The interval list is a fixed-size array: no heap.
//! - Ideal wave (`Sinusoidal::is_ideal`): the contact is constant and the
//!   modal reactions rotate rigidly with the wave: one evaluation.
// `!(x > y)` is deliberate: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Component loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use super::contact::{evaluate, Contact, ModalMotion};
use super::{excitation::Sinusoidal, params::ContactParams, roots};
use std::f64::consts::PI;

/// Carrier-period averages, and the fundamental Fourier components of the
/// modal forces: F_d(t) ≈ c·cos(ω_s t) + s·sin(ω_s t).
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

/// Relative tolerance on each average, applied to the Kronrod–Gauss
/// difference |K15 − G7|, which over-estimates the K15 error by orders of
/// magnitude (measured: 3e-7 gives ≤ 2e-8 actual error, random inputs).
const REL_TOL: f64 = 3e-7;
/// Absolute floor, as a fraction of the natural scale of each output.
const FLOOR: f64 = 1e-3;
/// Size of the interval list: 128 pieces ≈ 3800 evaluations at most.
const MAX_SEG: usize = 128;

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
    period_average_with(p, exc, w_r, omega_r, |m| evaluate(p, m, w_r, omega_r))
}

/// ŵ² and R²/ω_s² = ẇ1² + ẇ2² over ω_s² of the sinusoidal excitation:
/// `ŵ² = A − ½|Z| cos(2ω_s t + γ)`, `R²/ω_s² = A + ½|Z| cos(2ω_s t + γ)`.
/// Returns (A, |Z|/2, γ).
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
    ((a - h).max(0.0).sqrt(), (a + h).max(0.0).sqrt())
}

/// Capacity for cuts: 2 (lift-off / full contact) + 2 (stick-point birth) +
/// edge crossings; more are left to the adaptive bisection.
const MAX_CUTS: usize = 16;
/// Samples per half period in the search for edge crossings.
const EDGE_SAMPLES: usize = 16;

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
    for root in [ac - gamma, -ac - gamma] {
        let x = (root / (2.0 * PI)).rem_euclid(1.0);
        if *n < out.len() && x.is_finite() {
            out[*n] = if x >= 1.0 { 0.0 } else { x };
            *n += 1;
        }
    }
}

/// Slip at the contact edge k x = ±q (sign = ±1), times −ŵ²: with
/// R cos ψ = (w2ẇ1 − w1ẇ2)/ŵ, R sin ψ = (w1ẇ1 + w2ẇ2)/ŵ (§2) and
/// cos q = w_R/ŵ, it is a k ŵ² R cos(ψ ± q) + v_R ŵ², smooth up to lift-off
/// and the onset of full contact (where sin q = 0).
#[inline]
fn edge_slip(m: &ModalMotion, ak: f64, v_r: f64, w_r: f64, sign: f64) -> f64 {
    let w2 = m.w1 * m.w1 + m.w2 * m.w2;
    let d = (w2 - w_r * w_r).max(0.0);
    let rc = m.w2 * m.w1_dot - m.w1 * m.w2_dot;
    let rs = m.w1 * m.w1_dot + m.w2 * m.w2_dot;
    ak * (rc * w_r - sign * rs * d.sqrt()) + v_r * w2
}

/// Instants where a stick point crosses a contact edge (slip zero at ±x0)
/// while the contact is partial: the torque, powers and modal forces have a
/// jump in their second derivative there. Found by sampling each
/// partial-contact piece [xa, xb] (between the lift-off / full-contact cuts
/// `wcuts`) and Illinois refinement of the cheap [`edge_slip`]; a pair of
/// crossings closer than the sampling is missed and left to the adaptive
/// quadrature.
fn edge_crossings(
    exc: &Sinusoidal,
    ak: f64,
    v_r: f64,
    w_r: f64,
    wcuts: &[f64],
    out: &mut [f64],
    n: &mut usize,
) {
    let half_t = PI / exc.omega_s();
    if !(half_t.is_finite() && half_t > 0.0) {
        return;
    }
    let partial = |x: f64| {
        let m = exc.at(x * half_t);
        m.w1 * m.w1 + m.w2 * m.w2 > w_r * w_r
    };
    let mut pieces = [(0.0, 1.0); 2];
    let np = match wcuts.len() {
        0 => 1,
        1 => {
            pieces[0] = (wcuts[0], wcuts[0] + 1.0);
            1
        }
        _ => {
            let (c0, c1) = (wcuts[0].min(wcuts[1]), wcuts[0].max(wcuts[1]));
            pieces[0] = (c0, c1);
            pieces[1] = (c1, c0 + 1.0);
            2
        }
    };
    for &(xa, xb) in &pieces[..np] {
        if !(xb > xa) || !partial(0.5 * (xa + xb)) {
            continue;
        }
        for sign in [1.0, -1.0] {
            let f = |x: f64| edge_slip(&exc.at(x * half_t), ak, v_r, w_r, sign);
            let mut x0 = xa;
            let mut f0 = f(x0);
            for j in 1..=EDGE_SAMPLES {
                let x1 = xa + (xb - xa) * j as f64 / EDGE_SAMPLES as f64;
                let f1 = f(x1);
                if ((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0)) && *n < out.len() {
                    let root = roots::illinois(&mut |x| f(x), x0, f0, x1, f1, 60, |_, _, a, b| {
                        b - a < 1e-14
                    });
                    // The last iterate serves even unconverged: a cut need not be exact.
                    out[*n] = root.unwrap_or_else(|x| x).rem_euclid(1.0);
                    *n += 1;
                }
                x0 = x1;
                f0 = f1;
            }
        }
    }
}

/// Period averages through a caller-supplied contact evaluation (the same
/// w_R and ω_R must be frozen inside `eval`). `period_average` is this with
/// `contact::evaluate`.
pub fn period_average_with<E: FnMut(&ModalMotion) -> Contact>(
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    eval: E,
) -> AverageReport {
    period_average_with_tol(p, exc, w_r, omega_r, REL_TOL, eval)
}

/// [`period_average_with`] with a relative tolerance `rel_tol` on each
/// output (floor: `FLOOR` × its natural scale) instead of the default.
pub fn period_average_with_tol<E: FnMut(&ModalMotion) -> Contact>(
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    rel_tol: f64,
    mut eval: E,
) -> AverageReport {
    let (w_min, w_max) = amplitude_range(exc);
    // Lifted off at every instant: no contact, no force (ŵ(t) = w_R only at
    // isolated instants).
    if w_r >= w_max {
        return AverageReport {
            converged: true,
            ..Default::default()
        };
    }
    let ws = exc.omega_s();
    // Still stator: constant in time, no fundamental.
    if w_max == 0.0 {
        let c = eval(&exc.at(0.0));
        let avg = Averaged {
            f_rz: c.f_rz,
            m_r: c.m_r,
            p_t: c.p_t,
            p_n: c.p_n,
            ..Default::default()
        };
        return AverageReport {
            avg,
            kx0_mean: c.kx0,
            evaluations: 1,
            converged: true,
        };
    }
    if exc.is_ideal() {
        // The wave rotates rigidly: φ = ω_s t (φm = +90°) or π − ω_s t (−90°),
        // and (F_d1, F_d2) rotates with it, so the instant t = 0 gives all.
        let c = eval(&exc.at(0.0));
        let sg = if exc.phi_m > 0.0 { 1.0 } else { -1.0 };
        let avg = Averaged {
            f_rz: c.f_rz,
            m_r: c.m_r,
            p_t: c.p_t,
            p_n: c.p_n,
            f_d1_cos: c.f_d1,
            f_d1_sin: sg * c.f_d2,
            f_d2_cos: c.f_d2,
            f_d2_sin: -sg * c.f_d1,
        };
        return AverageReport {
            avg,
            kx0_mean: c.kx0,
            evaluations: 1,
            converged: true,
        };
    }

    // Cuts where the integrand is not smooth (see module doc).
    let (a, h, gamma) = amplitude_ripple(exc);
    let mut cuts = [0.0_f64; MAX_CUTS];
    let mut nc = 0;
    if w_r != 0.0 {
        crossings(a, h, gamma, -1.0, w_r * w_r, &mut cuts, &mut nc);
    }
    let n_w = nc;
    let ak = p.a * p.k();
    let v_r = omega_r * p.r_w;
    if ak > 0.0 && ws > 0.0 && v_r != 0.0 {
        let lvl = v_r / (ak * ws);
        crossings(a, h, gamma, 1.0, lvl * lvl, &mut cuts, &mut nc);
    }
    let wcuts = [cuts[0], cuts[1]];
    edge_crossings(exc, ak, v_r, w_r, &wcuts[..n_w], &mut cuts, &mut nc);
    let cuts = &mut cuts[..nc];
    cuts.sort_unstable_by(|x, y| x.total_cmp(y));
    // Merge cuts closer than the quadrature could use.
    let mut m = 0;
    for i in 0..cuts.len() {
        if m == 0 || cuts[i] - cuts[m - 1] > 1e-9 {
            cuts[m] = cuts[i];
            m += 1;
        }
    }
    if m > 1 && cuts[0] + 1.0 - cuts[m - 1] <= 1e-9 {
        m -= 1;
    }
    let cuts = &cuts[..m];

    // Natural scales of the outputs, for the absolute floor of the tolerance.
    let f_s = 2.0 * PI * p.n * p.cn_k * (w_max + (-w_r).max(0.0));
    let r_max = ws * (2.0 * a - w_min * w_min).max(0.0).sqrt();
    let scales = [
        f_s,
        p.mu * f_s * p.r_w,
        p.mu * f_s * ak * r_max,
        f_s * r_max,
        f_s * (1.0 + p.mu * ak),
        f_s * (1.0 + p.mu * ak),
        f_s * (1.0 + p.mu * ak),
        f_s * (1.0 + p.mu * ak),
        PI,
    ];
    let half_t = PI / ws;
    let mut evals = 0usize;
    let mut f = |x: f64| -> [f64; 9] {
        evals += 1;
        let t = x * half_t;
        let c = eval(&exc.at(t));
        let (s, co) = (ws * t).sin_cos();
        [
            c.f_rz,
            c.m_r,
            c.p_t,
            c.p_n,
            2.0 * c.f_d1 * co,
            2.0 * c.f_d1 * s,
            2.0 * c.f_d2 * co,
            2.0 * c.f_d2 * s,
            c.kx0,
        ]
    };
    let (v, converged) = integrate_unit(cuts, &mut f, &scales, rel_tol);
    let avg = Averaged {
        f_rz: v[0],
        m_r: v[1],
        p_t: v[2],
        p_n: v[3],
        f_d1_cos: v[4],
        f_d1_sin: v[5],
        f_d2_cos: v[6],
        f_d2_sin: v[7],
    };
    AverageReport {
        avg,
        kx0_mean: v[8],
        evaluations: evals,
        converged,
    }
}

/// G7/K15 nodes and weights on [−1, 1] (QUADPACK qk15).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One piece: x = xa + (xb − xa)·s(u), u ∈ [ua, ub], s the smoothing map
/// (or the identity).
#[derive(Clone, Copy)]
struct Seg<const N: usize> {
    xa: f64,
    xb: f64,
    ua: f64,
    ub: f64,
    mapped: bool,
    val: [f64; N],
    err: [f64; N],
}

impl<const N: usize> Seg<N> {
    const ZERO: Self = Seg {
        xa: 0.0,
        xb: 0.0,
        ua: 0.0,
        ub: 0.0,
        mapped: false,
        val: [0.0; N],
        err: [0.0; N],
    };

    fn new<F: FnMut(f64) -> [f64; N]>(
        xa: f64,
        xb: f64,
        ua: f64,
        ub: f64,
        mapped: bool,
        f: &mut F,
    ) -> Self {
        let mut s = Seg {
            xa,
            xb,
            ua,
            ub,
            mapped,
            val: [0.0; N],
            err: [0.0; N],
        };
        s.rule(f);
        s
    }

    /// Integrand times Jacobian at u.
    #[inline]
    fn at<F: FnMut(f64) -> [f64; N]>(&self, u: f64, f: &mut F) -> [f64; N] {
        let d = self.xb - self.xa;
        let (s, ds) = if self.mapped {
            (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u))
        } else {
            (u, 1.0)
        };
        let mut y = f(self.xa + d * s);
        let j = d * ds;
        for yi in y.iter_mut() {
            *yi *= j;
        }
        y
    }

    fn rule<F: FnMut(f64) -> [f64; N]>(&mut self, f: &mut F) {
        let c = 0.5 * (self.ua + self.ub);
        let hw = 0.5 * (self.ub - self.ua);
        // Values at the 15 Kronrod nodes, ordered as −x_0 … −x_6, 0, x_6 … x_0.
        let mut fv = [[0.0; N]; 15];
        let mut wk = [0.0; 15];
        let mut wgt = [0.0; 15];
        for j in 0..7 {
            fv[j] = self.at(c - hw * XGK[j], f);
            fv[14 - j] = self.at(c + hw * XGK[j], f);
            wk[j] = WGK[j];
            wk[14 - j] = WGK[j];
            if j % 2 == 1 {
                wgt[j] = WG[j / 2];
                wgt[14 - j] = WG[j / 2];
            }
        }
        fv[7] = self.at(c, f);
        wk[7] = WGK[7];
        wgt[7] = WG[3];
        for i in 0..N {
            let (mut k, mut g) = (0.0, 0.0);
            for j in 0..15 {
                k += wk[j] * fv[j][i];
                g += wgt[j] * fv[j][i];
            }
            let raw = (hw * (k - g)).abs();
            self.val[i] = hw * k;
            self.err[i] = raw;
        }
    }
}

/// ∫₀¹ f(x) dx for a 1-periodic f, cut (cyclically) at `cuts` ⊂ [0, 1)
/// (sorted), each output to `REL_TOL`·max(|I|, `FLOOR`·scale).
/// Returns the integrals and whether the tolerance was met.
pub(crate) fn integrate_unit<const N: usize, F: FnMut(f64) -> [f64; N]>(
    cuts: &[f64],
    f: &mut F,
    scales: &[f64; N],
    rel_tol: f64,
) -> ([f64; N], bool) {
    let mut segs = [Seg::<N>::ZERO; MAX_SEG];
    let mut ns = 0;
    if cuts.is_empty() {
        // No known singularity: two plain pieces.
        segs[0] = Seg::new(0.0, 0.5, 0.0, 1.0, false, f);
        segs[1] = Seg::new(0.5, 1.0, 0.0, 1.0, false, f);
        ns = 2;
    } else {
        for (i, &xa) in cuts.iter().enumerate() {
            let xb = if i + 1 < cuts.len() {
                cuts[i + 1]
            } else {
                cuts[0] + 1.0
            };
            if xb > xa && ns < MAX_SEG {
                segs[ns] = Seg::new(xa, xb, 0.0, 1.0, true, f);
                ns += 1;
            }
        }
        if ns == 0 {
            // All cuts coincide: one full cyclic piece from there.
            segs[0] = Seg::new(cuts[0], cuts[0] + 1.0, 0.0, 1.0, true, f);
            ns = 1;
        }
    }
    let mut tol = [0.0; N];
    loop {
        let mut total = [0.0; N];
        let mut err = [0.0; N];
        for s in &segs[..ns] {
            for i in 0..N {
                total[i] += s.val[i];
                err[i] += s.err[i];
            }
        }
        for i in 0..N {
            tol[i] = rel_tol * total[i].abs().max(FLOOR * scales[i].abs());
        }
        if total.iter().any(|v| !v.is_finite()) {
            return (total, false);
        }
        let ok = (0..N).all(|i| err[i] <= tol[i]);
        if ok || ns + 1 > MAX_SEG {
            return (total, ok);
        }
        // Split the piece with the largest error relative to its tolerance.
        let mut worst = 0;
        let mut worst_r = -1.0;
        for (j, s) in segs[..ns].iter().enumerate() {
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
        let s = segs[worst];
        let um = 0.5 * (s.ua + s.ub);
        if !(um > s.ua && um < s.ub) {
            // Cannot split any further (or NaN): give up with what we have.
            return (total, false);
        }
        segs[worst] = Seg::new(s.xa, s.xb, s.ua, um, s.mapped, f);
        segs[ns] = Seg::new(s.xa, s.xb, um, s.ub, s.mapped, f);
        ns += 1;
    }
}
