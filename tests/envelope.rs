//! The period average (§7) and its envelope coefficients against Fourier
//! integrals of the instantaneous contact, taken here by an independent
//! global adaptive Gauss–Kronrod quadrature over the FULL carrier period
//! (no half-period symmetry, none of the average's pieces, maps or cut
//! list: its only knowledge of the kinks is a few extra piece ends at the
//! level crossings of ŵ and R, found here, `level_instants`).
#[path = "common/rng.rs"]
mod rng;
use rng::Rng;
use std::collections::BinaryHeap;
use usm_contact::physics::average::{
    amplitude_range, amplitude_ripple, period_average_report, Envelope,
};
use usm_contact::physics::{evaluate, ContactParams, Sinusoidal};

/// Outputs of the reference: F_Rz, M_R, p_t, p_n, then the envelope
/// coefficients F_d1 sin, F_d1 cos, F_d2 sin, F_d2 cos on θ1, θ2.
const K: usize = 8;
const NAMES: [&str; K] = [
    "F_Rz", "M_R", "p_t", "p_n", "F_d1_sin", "F_d1_cos", "F_d2_sin", "F_d2_cos",
];

/// The integrand at t: averages (1/T) and Fourier projections (2/T) are
/// applied by the caller's normalisation.
fn integrand(p: &ContactParams, s: &Sinusoidal, w_r: f64, om: f64, t: f64) -> [f64; K] {
    let ws = s.omega_s();
    let (th1, th2) = (ws * t, ws * t + s.phi_m);
    let c = evaluate(p, &s.at(t), w_r, om);
    [
        c.f_rz,
        c.m_r,
        c.p_t,
        c.p_n,
        2.0 * c.f_d1 * th1.sin(),
        2.0 * c.f_d1 * th1.cos(),
        2.0 * c.f_d2 * th2.sin(),
        2.0 * c.f_d2 * th2.cos(),
    ]
}

/// G7/K15 on [a, b]: (Kronrod value, |K − G|) per output.
fn gk15<F: Fn(f64) -> [f64; K]>(f: &F, a: f64, b: f64) -> ([f64; K], [f64; K]) {
    const XK: [f64; 8] = [
        0.991_455_371_120_812_6,
        0.949_107_912_342_758_5,
        0.864_864_423_359_769_1,
        0.741_531_185_599_394_4,
        0.586_087_235_467_691_1,
        0.405_845_151_377_397_2,
        0.207_784_955_007_898_5,
        0.0,
    ];
    const WK: [f64; 8] = [
        0.022_935_322_010_529_22,
        0.063_092_092_629_978_55,
        0.104_790_010_322_250_2,
        0.140_653_259_715_525_9,
        0.169_004_726_639_267_9,
        0.190_350_578_064_785_4,
        0.204_432_940_075_298_9,
        0.209_482_141_084_727_8,
    ];
    const WG: [f64; 4] = [
        0.129_484_966_168_869_7,
        0.279_705_391_489_276_7,
        0.381_830_050_505_118_9,
        0.417_959_183_673_469_4,
    ];
    let (c, hw) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut kv, mut gv) = ([0.0; K], [0.0; K]);
    let mut add = |x: f64, wk: f64, wg: f64| {
        let y = f(x);
        for i in 0..K {
            kv[i] += wk * y[i];
            gv[i] += wg * y[i];
        }
    };
    for j in 0..7 {
        let wg = if j % 2 == 1 { WG[j / 2] } else { 0.0 };
        add(c - hw * XK[j], WK[j], wg);
        add(c + hw * XK[j], WK[j], wg);
    }
    add(c, WK[7], WG[3]);
    let mut e = [0.0; K];
    for i in 0..K {
        kv[i] *= hw;
        e[i] = (hw * (kv[i] / hw - gv[i])).abs();
    }
    (kv, e)
}

/// Interval of the global adaptive reference, ordered by its worst error
/// relative to the tolerance.
struct Iv {
    key: f64,
    a: f64,
    b: f64,
    v: [f64; K],
    e: [f64; K],
}
impl PartialEq for Iv {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key
    }
}
impl Eq for Iv {}
impl PartialOrd for Iv {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Iv {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.key.total_cmp(&o.key)
    }
}

/// Means over one full period: (1/T)∫ of the integrand, each output to an
/// absolute `tol[i]` on the sum of |K − G| (itself a gross over-estimate of
/// the K15 error). Returns (values, error bound).
fn reference(
    p: &ContactParams,
    s: &Sinusoidal,
    w_r: f64,
    om: f64,
    tol: &[f64; K],
) -> ([f64; K], [f64; K]) {
    let tp = 1.0 / s.f_s;
    let f = |t: f64| {
        let mut y = integrand(p, s, w_r, om, t);
        for v in y.iter_mut() {
            *v /= tp;
        }
        y
    };
    let key = |e: &[f64; K]| (0..K).map(|i| e[i] / tol[i]).fold(0.0, f64::max);
    // Enough initial pieces that no feature wider than ~1e-5 T (the
    // self-locking band of a standing wave is ~1e-4 T) slips between nodes.
    // Extra ends at the level crossings: without them the |K − G| sum was
    // fooled in 4 of the 1000 draws of `sweep_1000` (85, 211, 397, 441: 1.4
    // to 35× the test's tolerance off a composite rule on 6.4·10⁶ pieces,
    // refining the tolerance 100-fold did not move it). An extra end can
    // only make the pieces finer, never bias a value.
    let n0 = 4096;
    let mut heap = BinaryHeap::with_capacity(2 * n0);
    let (mut et, mut vt) = ([0.0; K], [0.0; K]);
    let push = |heap: &mut BinaryHeap<Iv>, et: &mut [f64; K], vt: &mut [f64; K], a, b| {
        let (v, e) = gk15(&f, a, b);
        for i in 0..K {
            et[i] += e[i];
            vt[i] += v[i];
        }
        heap.push(Iv {
            key: key(&e),
            a,
            b,
            v,
            e,
        });
    };
    let mut ends: Vec<f64> = (0..=n0).map(|j| tp * j as f64 / n0 as f64).collect();
    ends.extend(level_instants(p, s, w_r, om));
    ends.sort_by(f64::total_cmp);
    ends.dedup();
    for w in ends.windows(2) {
        push(&mut heap, &mut et, &mut vt, w[0], w[1]);
    }
    for _ in 0..200_000 {
        if (0..K).all(|i| et[i] <= 0.5 * tol[i]) {
            // Exact sums (the running ones drift by rounding).
            let (mut e, mut v) = ([0.0; K], [0.0; K]);
            for iv in heap.iter() {
                for i in 0..K {
                    e[i] += iv.e[i];
                    v[i] += iv.v[i];
                }
            }
            return (v, e);
        }
        let w = heap.pop().unwrap();
        for i in 0..K {
            et[i] -= w.e[i];
            vt[i] -= w.v[i];
        }
        let m = 0.5 * (w.a + w.b);
        push(&mut heap, &mut et, &mut vt, w.a, m);
        push(&mut heap, &mut et, &mut vt, m, w.b);
    }
    panic!("reference quadrature did not converge");
}

/// The instants t ∈ (0, T) at which ŵ² = A − h cos X or R²/ω_s² = A + h cos X
/// (X = 2ω_s t + γ, `amplitude_ripple`) cross a level where the contact
/// changes its form: lift-off or the onset of full contact (ŵ = |w_R|), the
/// birth of a pair of stick points (a k R = |v_R|), the edges of the
/// self-locking band (a k R = v_lock) and the R minimum inside it.
fn level_instants(p: &ContactParams, s: &Sinusoidal, w_r: f64, om: f64) -> Vec<f64> {
    let (a, h, gamma) = amplitude_ripple(s);
    let ws = s.omega_s();
    let tp = 1.0 / s.f_s;
    let lv = |v: f64| (v / (p.a * p.k() * ws)).powi(2);
    let mut xs = Vec::new();
    for c in [
        (a - w_r * w_r) / h,
        (lv(om * p.r_w) - a) / h,
        (lv(p.v_lock) - a) / h,
    ] {
        if c.abs() < 1.0 {
            xs.extend([c.acos(), -c.acos()]);
        }
    }
    if p.v_lock > 0.0 && lv(p.v_lock) > a - h {
        xs.push(std::f64::consts::PI);
    }
    let mut t = Vec::new();
    for x in xs {
        for k in 0..3 {
            let tk = (x - gamma + 2.0 * std::f64::consts::PI * k as f64) / (2.0 * ws);
            let tk = tk.rem_euclid(tp);
            if tk > 0.0 && tk < tp {
                t.push(tk);
            }
        }
    }
    t
}

/// Natural scales of the outputs (absolute floors).
fn scales(p: &ContactParams, s: &Sinusoidal, w_r: f64) -> [f64; K] {
    let (_, w_max) = amplitude_range(s);
    let f = 2.0 * p.n * p.cn_k * (w_max + (-w_r).max(0.0));
    let vh = p.a * p.k() * s.omega_s() * w_max;
    [
        f,
        p.mu * f * p.r_w,
        p.mu * f * vh,
        f * vh / (p.a * p.k()),
        f,
        f,
        f,
        f,
    ]
}

/// Relative accuracy demanded of the average, and its absolute floor as a
/// fraction of the natural scale.
const REL: f64 = 1e-9;
const ABS: f64 = 1e-12;

fn as_array(avg: &usm_contact::physics::Averaged, e: &Envelope) -> [f64; K] {
    [
        avg.f_rz, avg.m_r, avg.p_t, avg.p_n, e.f_d1_sin, e.f_d1_cos, e.f_d2_sin, e.f_d2_cos,
    ]
}

/// Checks one configuration; returns the worst error relative to the
/// tolerance.
fn check(p: &ContactParams, s: &Sinusoidal, w_r: f64, om: f64, what: &str) -> f64 {
    let sc = scales(p, s, w_r);
    let tol_ref: [f64; K] = std::array::from_fn(|i| 0.1 * ABS * sc[i]);
    let (want, ref_err) = reference(p, s, w_r, om, &tol_ref);
    let r = period_average_report(p, s, w_r, om);
    assert!(r.converged, "{what}: not converged");
    let got = as_array(&r.avg, &r.avg.envelope(s.phi_m));
    let mut worst = 0.0_f64;
    for i in 0..K {
        let tol = REL * want[i].abs() + ABS * sc[i] + ref_err[i];
        let d = (got[i] - want[i]).abs();
        assert!(
            d <= tol,
            "{what} {s:?} w_R {w_r:e} ω_R {om}: {} = {} vs reference {} (diff {d:e}, tol {tol:e})",
            NAMES[i],
            got[i],
            want[i]
        );
        worst = worst.max(d / tol);
    }
    worst
}

fn exc(w1: f64, w2: f64, phi_deg: f64) -> Sinusoidal {
    Sinusoidal {
        w1_hat: w1,
        w2_hat: w2,
        phi_m: phi_deg.to_radians(),
        f_s: 45e3,
    }
}

/// A crest speed v̂_h of the excitation, for choosing ω_R.
fn om_of(p: &ContactParams, s: &Sinusoidal, v: f64) -> f64 {
    let (_, w_max) = amplitude_range(s);
    v * p.a * p.k() * s.omega_s() * w_max / p.r_w
}

const W: f64 = 0.98e-6;

#[test]
fn ideal_waves() {
    let p = ContactParams::TABLE_I;
    for phi in [90.0, -90.0] {
        let s = exc(W, W, phi);
        for (w_r, v) in [
            (0.3 * W, -0.43),
            (-0.5 * W, 0.2),
            (-1.3 * W, -0.1),
            (0.9 * W, 1.3),
        ] {
            check(&p, &s, w_r, om_of(&p, &s, v), "ideal");
        }
    }
}

#[test]
fn non_ideal_waves() {
    let p = ContactParams::TABLE_I;
    for phi in [-60.0, -30.0, 60.0, 150.0] {
        let s = exc(W, W, phi);
        for (w_r, v) in [
            (-0.5657e-6, 0.0),
            (-0.5657e-6, -0.3),
            (0.2 * W, -0.43),
            (0.9 * W, 0.1),
            (-0.8 * W, 0.6),
        ] {
            check(&p, &s, w_r, om_of(&p, &s, v), "non-ideal");
        }
    }
}

#[test]
fn unequal_amplitudes() {
    let p = ContactParams::TABLE_I;
    for (w1, w2, phi) in [
        (W, 0.7 * W, 60.0),
        (0.5 * W, W, -90.0),
        (1.1 * W, 0.9 * W, -23.0),
    ] {
        let s = exc(w1, w2, phi);
        for (w_r, v) in [(0.1 * W, -0.3), (-0.6 * W, 0.05), (0.6 * W, -0.9)] {
            check(&p, &s, w_r, om_of(&p, &s, v), "unequal");
        }
    }
}

/// w_R above the crest: nothing at all; below −ŵ_max: full contact at every
/// instant; just above −ŵ_min: partial contact at every instant, close to
/// the full-contact tangency.
#[test]
fn lift_off_and_full_contact() {
    let p = ContactParams::TABLE_I;
    let s = exc(W, 0.8 * W, -60.0);
    let (w_min, w_max) = amplitude_range(&s);
    for w_r in [w_max * (1.0 + 1e-12), 2.0 * w_max] {
        let r = period_average_report(&p, &s, w_r, 1.0);
        let got = as_array(&r.avg, &r.avg.envelope(s.phi_m));
        assert_eq!(got, [0.0; K], "lifted off at w_R {w_r:e}");
    }
    for w_r in [-1.01 * w_max, -2.0 * w_max, -0.99 * w_min] {
        for v in [0.0, -0.4, 0.9, 1.5] {
            check(&p, &s, w_r, om_of(&p, &s, v), "full contact");
        }
    }
}

/// Random configurations, from deep full contact to partial lift-off,
/// speeds on both sides of the crest speed.
#[test]
fn random_configurations() {
    let p = ContactParams::TABLE_I;
    let mut worst = 0.0_f64;
    for (case, (s, w_r, om)) in random_draws(40).into_iter().enumerate() {
        worst = worst.max(check(&p, &s, w_r, om, &format!("case {case}")));
    }
    println!("worst error / tolerance: {worst:.3e}");
}

/// ½ω_s(ŵ1 F_d1_cos + ŵ2 F_d2_cos) = −⟨p_n + p_t⟩: the stator loses what it
/// feeds into the contact, period by period (the instantaneous identity of
/// §5 averaged), to rounding.
#[test]
fn averaged_power_identity() {
    let p = ContactParams::TABLE_I;
    for (w1, w2, phi) in [
        (W, W, -60.0),
        (W, 0.7 * W, 60.0),
        (W, W, 90.0),
        (0.4 * W, W, -130.0),
    ] {
        let s = exc(w1, w2, phi);
        for (w_r, v) in [
            (0.2 * W, -0.43),
            (-0.6 * W, 0.3),
            (-1.5 * W, -0.2),
            (0.5 * W, 1.4),
        ] {
            let a = period_average_report(&p, &s, w_r, om_of(&p, &s, v)).avg;
            let e = a.envelope(s.phi_m);
            let lhs = 0.5 * s.omega_s() * (w1 * e.f_d1_cos + w2 * e.f_d2_cos);
            let rhs = -(a.p_n + a.p_t);
            let sc = scales(&p, &s, w_r)[2];
            assert!(
                (lhs - rhs).abs() <= 1e-12 * sc,
                "{s:?} w_R {w_r:e}: {lhs} vs {rhs}"
            );
        }
    }
}

/// One mode still (a standing wave): finite, the still mode's own
/// projections are still defined (its phase θi is), the reference agrees,
/// and a mode with ŵi = 0 takes no power.
#[test]
fn one_mode_still() {
    let p = ContactParams::TABLE_I;
    for (w1, w2) in [(W, 0.0), (0.0, W)] {
        for phi in [-60.0, 0.0, 90.0] {
            let s = exc(w1, w2, phi);
            for (w_r, v) in [(0.3 * W, -0.2), (-0.5 * W, 0.0), (-1.2 * W, 0.4)] {
                check(&p, &s, w_r, om_of(&p, &s, v), "standing wave");
                let a = period_average_report(&p, &s, w_r, om_of(&p, &s, v)).avg;
                let e = a.envelope(s.phi_m);
                let lhs = 0.5 * s.omega_s() * (w1 * e.f_d1_cos + w2 * e.f_d2_cos);
                let sc = scales(&p, &s, w_r)[2];
                assert!((lhs + a.p_n + a.p_t).abs() <= 1e-12 * sc);
            }
        }
    }
}

/// Periods without a kink, where the trapezoid rule's error is predicted
/// from the nearest complex singularity: the singularity brought close to
/// the real axis from the kink-free side, i.e. partial contact throughout
/// with w_R → ±ŵ_min (the onset of lift-off or full contact nearly
/// touched), and no stick-point birth with |v_R| → a k R_min from below or
/// → a k R_max from above (a pair nearly born).
#[test]
fn near_tangent_kink_free_periods() {
    let p = ContactParams::TABLE_I;
    let mut worst = 0.0_f64;
    for (w1, w2, phi) in [(W, W, -60.0), (W, 0.8 * W, 45.0), (0.7 * W, W, -120.0)] {
        let s = exc(w1, w2, phi);
        let (w_min, _) = amplitude_range(&s);
        let (a, h, _) = usm_contact::physics::average::amplitude_ripple(&s);
        let v_of_r = |r2: f64| p.a * p.k() * s.omega_s() * r2.sqrt() / p.r_w;
        let (om_lo, om_hi) = (v_of_r(a - h), v_of_r(a + h));
        for eps in [1e-1, 1e-2, 1e-3, 1e-4] {
            for w_r in [-(1.0 - eps) * w_min, (1.0 - eps) * w_min, -0.577e-6] {
                for om in [0.5 * om_lo, (1.0 - eps) * om_lo, -(1.0 + eps) * om_hi] {
                    let what = format!("eps {eps}");
                    worst = worst.max(check(&p, &s, w_r, om, &what));
                }
            }
        }
    }
    println!("worst error / tolerance: {worst:.3e}");
}

/// The integrand the average uses (`contact::loads`, with its shorter
/// case-1 path) is the instantaneous contact of `evaluate`, to rounding, at
/// random instants of every case, and in particular at the boundaries of
/// case 1 (a stick point on a contact edge).
#[test]
fn loads_match_evaluate() {
    use usm_contact::physics::contact::loads;
    use usm_contact::physics::{ContactCase, ModalMotion};
    let p = ContactParams::TABLE_I;
    let mut rng = Rng(0x2545_f491_4f6c_dd1du64);
    let mut rnd = || rng.next();
    let ws = 2.0 * std::f64::consts::PI * 45e3;
    let mut case1 = 0;
    for _ in 0..20_000 {
        let m = ModalMotion {
            w1: W * (2.0 * rnd() - 1.0),
            w2: W * (2.0 * rnd() - 1.0),
            w1_dot: W * ws * (2.0 * rnd() - 1.0),
            w2_dot: W * ws * (2.0 * rnd() - 1.0),
        };
        let w_r = W * (2.8 * rnd() - 1.4);
        let v = p.a * p.k() * ws * W * (3.0 * rnd() - 1.5);
        let om = v / p.r_w;
        let c = evaluate(&p, &m, w_r, om);
        case1 += usize::from(c.case == ContactCase::Case1);
        let l = loads(&p, &m, w_r, om);
        let f_s = 2.0 * std::f64::consts::PI * p.n * p.cn_k * 2.0 * W;
        let pairs = [
            (l.f_rz, c.f_rz, f_s),
            (l.m_r, c.m_r, p.mu * f_s * p.r_w),
            (l.p_t, c.p_t, p.mu * f_s * p.a * p.k() * ws * W),
            (l.p_n, c.p_n, f_s * ws * W),
            (l.f_d1, c.f_d1, f_s),
            (l.f_d2, c.f_d2, f_s),
            (l.kx0, c.kx0, std::f64::consts::PI),
        ];
        for (j, (a, b, sc)) in pairs.into_iter().enumerate() {
            assert!(
                (a - b).abs() <= 1e-13 * sc,
                "{m:?} w_R {w_r:e} ω_R {om} ({:?}): output {j}: {a} vs {b}",
                c.case
            );
        }
    }
    assert!(case1 > 2000, "case 1 drawn {case1} times");
}

/// Random kink-free periods (partial contact throughout, no stick-point
/// birth): the trapezoid path with its predicted error, across excitations.
/// The tightest output is ⟨p_n⟩ (zero, its tolerance the floor alone, as
/// the quadrature's own): measured at 0.65 of the tolerance.
#[test]
fn random_kink_free_periods() {
    let p = ContactParams::TABLE_I;
    let mut rng = Rng(0x6a09_e667_f3bc_c908u64);
    let mut rnd = || rng.next();
    let mut worst = 0.0_f64;
    for case in 0..60 {
        let s = exc(
            W * (0.3 + rnd()),
            W * (0.3 + rnd()),
            (2.0 * rnd() - 1.0) * 180.0,
        );
        let (w_min, _) = amplitude_range(&s);
        let (a, h, _) = usm_contact::physics::average::amplitude_ripple(&s);
        let w_r = (2.0 * rnd() - 1.0) * w_min;
        let v_of_r = |r2: f64| p.a * p.k() * s.omega_s() * r2.max(0.0).sqrt() / p.r_w;
        let u = rnd();
        // Stick points at every instant, or none (above the crest speed).
        let om = if u < 0.7 {
            (2.0 * u / 0.7 - 1.0) * v_of_r(a - h)
        } else {
            -(1.0 + u) * v_of_r(a + h)
        };
        worst = worst.max(check(&p, &s, w_r, om, &format!("case {case}")));
    }
    println!("worst error / tolerance: {worst:.3e}");
}

/// Worst error / tolerance of one configuration per output, without
/// asserting (for the sweeps that list every miss).
fn ratios(p: &ContactParams, s: &Sinusoidal, w_r: f64, om: f64, refine: f64) -> ([f64; K], usize) {
    let sc = scales(p, s, w_r);
    let tol_ref: [f64; K] = std::array::from_fn(|i| refine * ABS * sc[i]);
    let (want, ref_err) = reference(p, s, w_r, om, &tol_ref);
    let r = period_average_report(p, s, w_r, om);
    let got = as_array(&r.avg, &r.avg.envelope(s.phi_m));
    let q = std::array::from_fn(|i| {
        let tol = REL * want[i].abs() + ABS * sc[i] + ref_err[i];
        (got[i] - want[i]).abs() / tol
    });
    (q, r.evaluations)
}

/// The draws of `random_configurations`, `n` of them.
fn random_draws(n: usize) -> Vec<(Sinusoidal, f64, f64)> {
    let p = ContactParams::TABLE_I;
    let mut rng = Rng(0x0123_4567_89ab_cdefu64);
    let mut rnd = || rng.next();
    (0..n)
        .map(|_| {
            let s = exc(
                W * (0.2 + rnd()),
                W * (0.2 + rnd()),
                (2.0 * rnd() - 1.0) * 180.0,
            );
            let (_, w_max) = amplitude_range(&s);
            let w_r = (2.4 * rnd() - 1.4) * w_max;
            let om = om_of(&p, &s, 2.4 * rnd() - 1.2);
            (s, w_r, om)
        })
        .collect()
}

/// `random_configurations` over 1000 draws, every case above the
/// tolerance listed, none allowed (slow, 8 s: `cargo test --release
/// --test envelope -- --ignored sweep_1000 --nocapture`). Prints the total
/// of the average's evaluations as well.
#[test]
#[ignore]
fn sweep_1000() {
    let p = ContactParams::TABLE_I;
    let (mut worst, mut misses, mut evals) = (0.0_f64, 0, 0);
    for (case, (s, w_r, om)) in random_draws(1000).into_iter().enumerate() {
        let (q, n) = ratios(&p, &s, w_r, om, 0.1);
        evals += n;
        let m = q.iter().copied().fold(0.0, f64::max);
        worst = worst.max(m);
        if m > 1.0 {
            misses += 1;
            let bad: Vec<String> = (0..K)
                .filter(|&i| q[i] > 1.0)
                .map(|i| format!("{} {:.1}", NAMES[i], q[i]))
                .collect();
            println!(
                "case {case}: ŵ1 {:e} ŵ2 {:e} φm {} w_R {w_r:e} ω_R {om}: {}",
                s.w1_hat,
                s.w2_hat,
                s.phi_m,
                bad.join(", ")
            );
            let (q2, _) = ratios(&p, &s, w_r, om, 0.001);
            println!(
                "   refined reference: {:?}",
                q2.map(|v| (v * 100.0).round() / 100.0)
            );
        }
    }
    println!("misses {misses}, worst {worst:.3e}, evaluations {evals}");
    assert_eq!(misses, 0, "worst error / tolerance {worst:.3e}");
}

/// Plain composite G7/K15 over `m` equal pieces of the full period: no
/// error estimate to be fooled (for arbitrating between references).
fn brute(p: &ContactParams, s: &Sinusoidal, w_r: f64, om: f64, m: usize) -> [f64; K] {
    let tp = 1.0 / s.f_s;
    let f = |t: f64| integrand(p, s, w_r, om, t).map(|v| v / tp);
    let mut v = [0.0; K];
    for j in 0..m {
        let (a, b) = (tp * j as f64 / m as f64, tp * (j + 1) as f64 / m as f64);
        let (k, _) = gk15(&f, a, b);
        for i in 0..K {
            v[i] += k[i];
        }
    }
    v
}

/// The misses of the 1000-draw sweep ([`sweep_1000`]) where the average was
/// off and the reference right (plain composite G7/K15 on 10⁵ and 4·10⁵
/// pieces agrees with `reference` to 0.00 of the tolerance for each):
/// draws 443, 579 and 901 of `random_draws`, M_R, p_t and F_d*_cos at
/// 40–275× the tolerance before the fix. In each, an edge crossing
/// (`Kink::Smooth`, an unmapped piece end) lies 1e-6–1e-5 of the half
/// period from a stick-point birth or a lift-off (`Kink::Sqrt`). The piece
/// beyond the edge crossing has that square-root branch point just outside
/// its end (its expression continues analytically through the crossing to
/// the branch point), so its Gauss rule converged like ρ ≈ 1 + √(4δ/L)
/// (δ ≈ 3e-6, L ≈ 0.2) and the Legendre-tail estimate (square law) took the
/// slow algebraic decay for convergence. Fixed by anchoring that piece's
/// end map at the branch point (`Known::anchored` in physics::average).
#[test]
fn near_coincident_edge_crossing_and_square_root() {
    let p = ContactParams::TABLE_I;
    let draws = random_draws(902);
    for case in [443usize, 579, 901] {
        let (s, w_r, om) = draws[case];
        check(&p, &s, w_r, om, &format!("draw {case}"));
    }
}

/// The misses of the sweep where the reference was off instead: for draws
/// 85, 211, 397 and 441 the average agreed with plain composite G7/K15 on
/// 6.4·10⁶ pieces to 0.07 of the tolerance at most (the composite rule
/// converges slowly at the kinks: on 4·10⁵ pieces it is still 4.6 of the
/// tolerance away in 211, on 1.6·10⁶ 0.3) while `reference` stayed at 10×,
/// 6.6×, 35× and 1.4× (its |K − G| sum fooled; refining its tolerance
/// 100-fold did not move it) until it was given the level crossings as
/// extra piece ends (`level_instants`); now both agree with the composite
/// rule there. Prints the ratios of both against the composite rule (slow:
/// about a minute); 443, 579 and 901 are the draws of
/// [`near_coincident_edge_crossing_and_square_root`].
#[test]
#[ignore]
fn arbitrate() {
    let p = ContactParams::TABLE_I;
    for case in [85usize, 211, 397, 441, 443, 579, 901] {
        let (s, w_r, om) = random_draws(case + 1)[case];
        let sc = scales(&p, &s, w_r);
        let tol_ref: [f64; K] = std::array::from_fn(|i| 0.1 * ABS * sc[i]);
        let (want, _) = reference(&p, &s, w_r, om, &tol_ref);
        let r = period_average_report(&p, &s, w_r, om);
        let got = as_array(&r.avg, &r.avg.envelope(s.phi_m));
        for m in [400_000, 6_400_000] {
            let b = brute(&p, &s, w_r, om, m);
            let q = |x: &[f64; K]| -> Vec<String> {
                (0..K)
                    .map(|i| {
                        format!(
                            "{:.2}",
                            (x[i] - b[i]).abs() / (REL * b[i].abs() + ABS * sc[i])
                        )
                    })
                    .collect()
            };
            println!("case {case} m {m}: reference {:?}", q(&want));
            println!("case {case} m {m}: average   {:?}", q(&got));
        }
    }
}
