//! `evaluate` (closed form) against brute-force quadrature of the integrands.
//!
//! The reference works in the stator frame x̂ (phase X = k x̂) straight from
//! eq. (1), (2), (6), (7) and docs/contact-model.md §5: w = w1 sin X + w2 cos X, v_h from
//! u = −a ∂w/∂x̂, modal forces by virtual work. It never uses the wave frame,
//! the stick-point formula or the antiderivatives: breakpoints are sign changes
//! of δ and s on a fine grid refined by bisection, each piece is integrated by
//! Gauss–Legendre.
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use usm_contact::physics::*;

const GRID: usize = 2048;
const GL_N: usize = 24;
const TOL: f64 = 1e-9;

// ---------------------------------------------------------------- reference

fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for j in 2..=n {
                let p2 = ((2 * j - 1) as f64 * x * p1 - (j - 1) as f64 * p0) / j as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[derive(Debug, Clone, Copy)]
struct Ref {
    f_rz: f64,
    m_r: f64,
    p_t: f64,
    p_n: f64,
    f_d1: f64,
    f_d2: f64,
    /// sign changes of s inside the contact
    n_stick: usize,
    /// smallest distance (phase) between a slip root and a contact edge
    edge_gap: f64,
}

/// Grid sign changes refined by bisection; pushes roots into `out`.
fn roots(f: &dyn Fn(f64) -> f64, x0: f64, out: &mut Vec<f64>) {
    let h = TAU / GRID as f64;
    let mut a = x0;
    let mut fa = f(a);
    for i in 1..=GRID {
        let b = x0 + i as f64 * h;
        let fb = f(b);
        if fa == 0.0 {
            out.push(a);
        } else if fa * fb < 0.0 {
            let (mut lo, mut hi, flo) = (a, b, fa);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let fm = f(mid);
                if fm == 0.0 {
                    lo = mid;
                    hi = mid;
                    break;
                }
                if (fm < 0.0) == (flo < 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(0.5 * (lo + hi));
        }
        a = b;
        fa = fb;
    }
}

fn reference(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> Ref {
    thread_local!(static GL: Vec<(f64, f64)> = gauss_legendre(GL_N));
    let k = p.k();
    let ak = p.a * k;
    let v_r = omega_r * p.r_w;
    let v_hat = ak * (m.w1_dot * m.w1_dot + m.w2_dot * m.w2_dot).sqrt();
    let lam = if p.v_lock > 0.0 {
        (v_hat / p.v_lock).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let sat = if p.v_lock > 0.0 {
        (-v_r / p.v_lock).clamp(-1.0, 1.0)
    } else {
        sgn(-v_r)
    };
    let delta = |x: f64| m.w1 * x.sin() + m.w2 * x.cos() - w_r;
    let vh = |x: f64| -ak * (m.w1_dot * x.cos() - m.w2_dot * x.sin());
    let slip = |x: f64| vh(x) - v_r;
    let x0 = 0.123_456_789;
    let mut dr = Vec::new();
    let mut sr = Vec::new();
    roots(&delta, x0, &mut dr);
    roots(&slip, x0, &mut sr);
    let mut edge_gap = f64::INFINITY;
    for &s in &sr {
        for &d in &dr {
            edge_gap = edge_gap.min((s - d).abs());
        }
    }
    let mut br: Vec<f64> = vec![x0, x0 + TAU];
    br.extend(&dr);
    br.extend(&sr);
    br.sort_by(|a, b| a.total_cmp(b));
    let mut acc = [0.0f64; 6];
    let mut pieces: Vec<(f64, f64, bool, f64)> = Vec::new();
    GL.with(|gl| {
        for w in br.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            let mid = 0.5 * (a + b);
            let in_contact = delta(mid) > 0.0;
            let sg = sgn(slip(mid));
            pieces.push((a, b, in_contact, sg));
            if !in_contact {
                continue;
            }
            let sigma = lam * sg + (1.0 - lam) * sat;
            let (c, hw) = (0.5 * (a + b), 0.5 * (b - a));
            for &(t, wt) in gl.iter() {
                let x = c + hw * t;
                let (sx, cx) = x.sin_cos();
                let d = delta(x);
                let tau = d * sigma * p.mu; // τ / (c_N/k)
                let wd = m.w1_dot * sx + m.w2_dot * cx;
                let f = [
                    d,
                    tau,
                    vh(x) * tau,
                    d * wd,
                    -d * sx + ak * tau * cx,
                    -d * cx - ak * tau * sx,
                ];
                for i in 0..6 {
                    acc[i] += wt * hw * f[i];
                }
            }
        }
    });
    let mut n_stick = 0;
    let np = pieces.len();
    for i in 0..np {
        let (a, b) = (pieces[i], pieces[(i + 1) % np]);
        let adjacent = i + 1 < np || (a.1 - x0 - TAU).abs() < 1e-12;
        if adjacent && a.2 && b.2 && a.3 * b.3 < 0.0 {
            n_stick += 1;
        }
    }
    let kk = p.n * p.cn_k;
    Ref {
        f_rz: kk * acc[0],
        m_r: kk * p.r_w * acc[1],
        p_t: kk * acc[2],
        p_n: kk * acc[3],
        f_d1: kk * acc[4],
        f_d2: kk * acc[5],
        n_stick,
        edge_gap,
    }
}

// ------------------------------------------------------------------ helpers

/// Scale of contact forces: 2 n (c_N/k) max(ŵ, |w_R|) (§4 conditioning).
fn force_scale(p: &ContactParams, m: &ModalMotion, w_r: f64) -> f64 {
    2.0 * p.n * p.cn_k * m.w1.hypot(m.w2).max(w_r.abs()).max(1e-30)
}

fn close(what: &str, got: f64, want: f64, scale: f64, ctx: &str) {
    let tol = TOL * want.abs().max(scale);
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:e}, want {want:e} (diff {:e}, tol {tol:e}) {ctx}",
        got - want
    );
}

/// Wave given in the wave frame: ŵ, φ, R, β (§2).
fn motion(w_hat: f64, phi: f64, r: f64, beta: f64) -> ModalMotion {
    ModalMotion {
        w1: w_hat * phi.sin(),
        w2: w_hat * phi.cos(),
        w1_dot: r * beta.cos(),
        w2_dot: r * beta.sin(),
    }
}

/// Motion with crest amplitude ŵ, ψ = φ + β and crest speed v̂_h.
fn wave(p: &ContactParams, w_hat: f64, psi: f64, v_hat: f64) -> ModalMotion {
    let phi = 0.37;
    motion(w_hat, phi, v_hat / (p.a * p.k()), psi - phi)
}

/// Full check of one input against the reference and the identities of §5.
fn check(p: &ContactParams, m: &ModalMotion, w_r: f64, omega_r: f64) -> (Contact, Ref) {
    let c = evaluate(p, m, w_r, omega_r);
    let r = reference(p, m, w_r, omega_r);
    let ctx = format!("at m={m:?} w_r={w_r:e} omega_r={omega_r:e} -> {c:?}");
    let sf = force_scale(p, m, w_r);
    let rr = m.w1_dot.hypot(m.w2_dot);
    let v_hat = p.a * p.k() * rr;
    let v_r = omega_r * p.r_w;
    close("f_rz", c.f_rz, r.f_rz, sf, &ctx);
    close("m_r", c.m_r, r.m_r, sf * p.mu * p.r_w, &ctx);
    close("p_t", c.p_t, r.p_t, sf * p.mu * v_hat, &ctx);
    close("p_n", c.p_n, r.p_n, sf * rr, &ctx);
    let sd = sf * (1.0 + p.a * p.k() * p.mu);
    close("f_d1", c.f_d1, r.f_d1, sd, &ctx);
    close("f_d2", c.f_d2, r.f_d2, sd, &ctx);
    // Power balance of §5 and dissipation, at every tested point.
    let bal = c.f_d1 * m.w1_dot + c.f_d2 * m.w2_dot + c.p_n + c.p_t;
    assert!(
        bal.abs() <= TOL * sd * (rr + v_hat),
        "power identity {bal:e} {ctx}"
    );
    let diss = c.p_t - c.m_r * omega_r;
    assert!(
        diss >= -TOL * sf * p.mu * (v_hat + v_r.abs()),
        "p_t - M_R w_R = {diss:e} {ctx}"
    );
    // Diagnostics.
    assert!(
        (c.w_hat - m.w1.hypot(m.w2)).abs() <= 1e-15 * c.w_hat.max(1e-300),
        "{ctx}"
    );
    assert!(
        (c.v_h_hat - v_hat).abs() <= 1e-14 * v_hat.max(1e-300),
        "{ctx}"
    );
    // v_h = d_sp v̂_h cos(θ + kx_c) (4) at a few points, with θ = X − φ.
    // §2: φ = 0 at ŵ = 0 (atan2(0, −0) would give π).
    let phi = if m.w1.hypot(m.w2) > 0.0 {
        m.w1.atan2(m.w2)
    } else {
        0.0
    };
    let ak = p.a * p.k();
    let vh = |x: f64| -ak * (m.w1_dot * x.cos() - m.w2_dot * x.sin());
    for th in [-2.0, -0.5, 0.0, 1.0, 2.5] {
        let want = vh(th + phi);
        let got = c.d_sp * c.v_h_hat * (th + c.kx_c).cos();
        assert!(
            (got - want).abs() <= 1e-12 * v_hat.max(1e-300),
            "eq. (4) at {th}: {got} vs {want} {ctx}"
        );
    }
    assert!(c.kx_c > -FRAC_PI_2 && c.kx_c <= FRAC_PI_2, "{ctx}");
    if c.case == ContactCase::LiftOff {
        assert_eq!(
            [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2],
            [0.0; 6],
            "{ctx}"
        );
    }
    // Stick points: in (−π, π], inside the contact, slip zero there, ascending.
    for j in 0..c.n_stick as usize {
        let th = c.stick_points[j];
        assert!(
            th > -PI && th <= PI && th.abs() <= c.kx0 + 1e-12,
            "stick point {th} {ctx}"
        );
        assert!(
            vh(th + phi) - v_r <= 1e-9 * v_hat && vh(th + phi) - v_r >= -1e-9 * v_hat,
            "slip at {th} {ctx}"
        );
        if j > 0 {
            assert!(c.stick_points[j - 1] <= th, "{ctx}");
        }
    }
    if r.edge_gap > 1e-7 && c.case != ContactCase::NoVibration {
        assert_eq!(c.n_stick as usize, r.n_stick, "n_stick {ctx}");
    }
    (c, r)
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        // SplitMix64.
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uni(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

const P: ContactParams = ContactParams::TABLE_I;
const W: f64 = 0.98e-6;

fn mirror(m: &ModalMotion) -> ModalMotion {
    ModalMotion {
        w1: -m.w1,
        w2: m.w2,
        w1_dot: -m.w1_dot,
        w2_dot: m.w2_dot,
    }
}

// -------------------------------------------------------------------- tests

#[test]
fn random_inputs_match_quadrature() {
    let p = P;
    let mut rng = Rng(0x5eed_1234);
    let ws = TAU * 45e3;
    let mut seen = std::collections::HashSet::new();
    let mut done = 0;
    while done < 8000 {
        let w_hat = if rng.next() < 0.1 {
            0.0
        } else {
            rng.uni(0.1e-6, 1.5e-6)
        };
        let phi = rng.uni(-PI, PI);
        let kind = rng.next();
        let (w1, w2) = (w_hat * phi.sin(), w_hat * phi.cos());
        let amp = ws * 1e-6 * rng.uni(0.1, 1.5);
        let (wd1, wd2) = if kind < 0.55 {
            let b = rng.uni(-PI, PI);
            (amp * b.cos(), amp * b.sin())
        } else if kind < 0.7 {
            // standing wave: ẇ parallel to w
            let s = rng.uni(-1.0, 1.0);
            (amp * s * phi.sin(), amp * s * phi.cos())
        } else if kind < 0.85 {
            // sinusoidal excitation (§7), non-ideal
            let t = rng.uni(0.0, 1.0 / 45e3);
            let (a1, a2, pm) = (
                rng.uni(0.3, 1.2) * 1e-6,
                rng.uni(0.3, 1.2) * 1e-6,
                rng.uni(-PI, PI),
            );
            let w1 = a1 * (ws * t).sin();
            let w2 = a2 * (ws * t + pm).sin();
            let m = ModalMotion {
                w1,
                w2,
                w1_dot: a1 * ws * (ws * t).cos(),
                w2_dot: a2 * ws * (ws * t + pm).cos(),
            };
            let wh = w1.hypot(w2);
            let q = rng.uni(0.002, PI - 0.002);
            let v_r = rng.uni(-1.4, 1.4) * p.a * p.k() * m.w1_dot.hypot(m.w2_dot);
            check(&p, &m, wh * q.cos(), v_r / p.r_w);
            done += 1;
            continue;
        } else if kind < 0.97 {
            // crest speed around v_lock: the self-locking blend
            let v = rng.uni(0.0, 2.0) * p.v_lock / (p.a * p.k());
            let b = rng.uni(-PI, PI);
            (v * b.cos(), v * b.sin())
        } else {
            (0.0, 0.0)
        };
        let m = ModalMotion {
            w1,
            w2,
            w1_dot: wd1,
            w2_dot: wd2,
        };
        let zone = rng.next();
        let w_r = if w_hat == 0.0 {
            if zone < 0.2 {
                0.0
            } else {
                -rng.uni(0.1e-6, 1e-6)
            }
        } else if zone < 0.05 {
            w_hat * rng.uni(1.0, 1.5)
        } else if zone < 0.2 {
            -w_hat * rng.uni(1.0, 2.0)
        } else {
            w_hat * rng.uni(0.002, PI - 0.002).cos()
        };
        let v_hat = p.a * p.k() * wd1.hypot(wd2);
        let v_r = if v_hat > 10.0 * p.v_lock {
            let c = rng.uni(-1.4, 1.4);
            if (1.0 - c.abs()).abs() < 1e-5 {
                continue;
            }
            c * v_hat
        } else {
            rng.uni(-3.0, 3.0) * p.v_lock
        };
        let omega = if rng.next() < 0.02 { 0.0 } else { v_r / p.r_w };
        let (c, _) = check(&p, &m, w_r, omega);
        seen.insert(c.case);
        done += 1;
    }
    use ContactCase::*;
    for case in [
        LiftOff,
        Case1,
        Case2a,
        Case2b,
        Case3a,
        Case3b,
        Case4,
        Case5a,
        Case5b,
        NoVibration,
    ] {
        assert!(seen.contains(&case), "random set never hit {case:?}");
    }
}

/// The input of a named case, with its d_sp = +1 twin (ψ + π, −v_R: same
/// geometry, all horizontal velocities reversed).
fn case_test(case: ContactCase, q: f64, psi: f64, alpha: f64, full: bool) {
    let p = P;
    let v_hat = 0.3;
    // d_sp = −1 when cos ψ > 0: α = acos(−v_R / v̂_h).
    assert!(psi.cos() > 0.0);
    let v_r = -v_hat * alpha.cos();
    let w_r = if full { -1.3 * W } else { W * q.cos() };
    let m = wave(&p, W, psi, v_hat);
    let (c, _) = check(&p, &m, w_r, v_r / p.r_w);
    assert_eq!(c.case, case, "{c:?}");
    assert_eq!(c.d_sp, -1.0);
    assert!((c.kx_c - psi).abs() < 1e-12);
    let m2 = wave(&p, W, psi + PI, v_hat);
    let (c2, _) = check(&p, &m2, w_r, -v_r / p.r_w);
    assert_eq!(c2.case, case, "{c2:?}");
    assert_eq!(c2.d_sp, 1.0);
    assert!((c2.m_r + c.m_r).abs() <= 1e-12 * c.f_rz * p.mu * p.r_w);
    assert!((c2.p_t - c.p_t).abs() <= 1e-12 * c.f_rz * p.mu * v_hat);
}

#[test]
fn case_1() {
    case_test(ContactCase::Case1, 0.7 * PI, 0.0, PI / 3.0, false);
    case_test(ContactCase::Case1, 0.5, 0.3, 0.15, false);
    case_test(ContactCase::Case1, PI, 0.5, 2.0, true);
}

#[test]
fn case_2a() {
    case_test(ContactCase::Case2a, PI / 3.0, 0.8, 1.0, false);
}

#[test]
fn case_2b() {
    case_test(ContactCase::Case2b, 0.8 * PI, 1.2, 2.7, false);
    case_test(ContactCase::Case2b, PI, 1.2, 2.5, true);
}

#[test]
fn case_3a() {
    case_test(ContactCase::Case3a, PI / 3.0, -0.8, 1.0, false);
}

#[test]
fn case_3b() {
    case_test(ContactCase::Case3b, 0.8 * PI, -1.2, 2.7, false);
    case_test(ContactCase::Case3b, PI, -1.2, 2.5, true);
}

#[test]
fn case_4() {
    case_test(ContactCase::Case4, PI / 3.0, 0.0, 1.5, false);
    case_test(ContactCase::Case4, 0.4, 0.5, 1.2, false);
}

#[test]
fn case_5a() {
    let p = P;
    for (psi, vr) in [(0.0, 0.36), (0.0, -0.36), (0.9, 0.5), (-1.3, -0.4)] {
        let m = wave(&p, W, psi, 0.3);
        let (c, _) = check(&p, &m, W * 0.3, vr / p.r_w);
        assert_eq!(c.case, ContactCase::Case5a);
        assert_eq!(c.n_stick, 0);
        assert!(
            (c.m_r + vr.signum() * p.mu * c.f_rz * p.r_w).abs() <= 1e-12 * c.f_rz * p.mu * p.r_w
        );
    }
}

#[test]
fn case_5b() {
    // drive arc entirely left of the contact ...
    case_test(ContactCase::Case5b, 0.3, 1.2, 0.5, false);
    // ... and entirely right of it
    case_test(ContactCase::Case5b, 0.3, -1.2, 0.5, false);
}

#[test]
fn tangency_is_not_a_split() {
    // k = 22/m and R_w = 0.5 make v_R = ω_R R_w exact, so |v_R| = v̂_h exactly.
    let p = ContactParams {
        n: 11.0,
        r_w: 0.5,
        ..P
    };
    for psi in [0.0, 0.7, -1.1, 2.0] {
        for q in [0.6f64, 2.0] {
            let m = wave(&p, W, psi, 0.3);
            let v_hat = p.a * p.k() * m.w1_dot.hypot(m.w2_dot);
            for s in [1.0, -1.0] {
                let v_r = s * v_hat;
                let omega = v_r / p.r_w;
                assert_eq!(omega * p.r_w, v_r);
                let (c, _) = check(&p, &m, W * q.cos(), omega);
                assert_eq!(c.case, ContactCase::Case5a);
                let want = -s * p.mu * c.f_rz * p.r_w;
                assert!(
                    (c.m_r - want).abs() <= 1e-12 * want.abs(),
                    "{} vs {want}",
                    c.m_r
                );
            }
        }
    }
    // Table I: search the ω_R with ω_R R_w == v̂_h to the last bit.
    let p = P;
    let m = wave(&p, W, 0.2, 0.3);
    let v_hat = p.a * p.k() * m.w1_dot.hypot(m.w2_dot);
    let base = v_hat / p.r_w;
    let omega = (-4i64..=4)
        .map(|d| f64::from_bits((base.to_bits() as i64 + d) as u64))
        .find(|o| o * p.r_w == v_hat)
        .expect("an exact ω_R");
    for o in [omega, -omega] {
        let (c, _) = check(&p, &m, W * 0.2, o);
        assert_eq!(c.case, ContactCase::Case5a);
        assert!(
            (c.m_r + o.signum() * p.mu * c.f_rz * p.r_w).abs() <= 1e-12 * c.f_rz * p.mu * p.r_w
        );
    }
}

#[test]
fn cos_psi_zero_sign_convention() {
    let p = P;
    let r = 0.2;
    // φ = π/2, β = 0: cos ψ = w2 ẇ1 − w1 ẇ2 = 0 exactly, ψ = π/2.
    let m = ModalMotion {
        w1: W,
        w2: 0.0,
        w1_dot: r,
        w2_dot: 0.0,
    };
    let (c, _) = check(&p, &m, 0.2 * W, 0.05 / p.r_w);
    assert_eq!((c.kx_c, c.d_sp), (FRAC_PI_2, -1.0));
    // β = π: ψ = −π/2.
    let m = ModalMotion {
        w1: W,
        w2: 0.0,
        w1_dot: -r,
        w2_dot: 0.0,
    };
    let (c, _) = check(&p, &m, 0.2 * W, 0.05 / p.r_w);
    assert_eq!((c.kx_c, c.d_sp), (FRAC_PI_2, 1.0));
    // Standing waves (ẇ ∥ w) sit at cos ψ ≈ 0, on either side.
    for phi in [0.3, 1.0, -2.0, 3.0] {
        for s in [1.0, -1.0] {
            let m = ModalMotion {
                w1: W * f64::sin(phi),
                w2: W * f64::cos(phi),
                w1_dot: s * r * f64::sin(phi),
                w2_dot: s * r * f64::cos(phi),
            };
            for vr in [-0.3, -0.1, 0.0, 0.05, 0.2] {
                let (c, _) = check(&p, &m, 0.1 * W, vr / p.r_w);
                assert!((c.kx_c.abs() - FRAC_PI_2).abs() < 1e-9);
            }
        }
    }
    // R = 0: d_sp = 0, kx_c = 0.
    let c = evaluate(
        &p,
        &ModalMotion {
            w1: W,
            w2: 0.0,
            w1_dot: 0.0,
            w2_dot: 0.0,
        },
        0.0,
        1.0,
    );
    assert_eq!(
        (c.kx_c, c.d_sp, c.case),
        (0.0, 0.0, ContactCase::NoVibration)
    );
}

fn ideal(t: f64, phi_m: f64) -> ModalMotion {
    let ws = TAU * 45e3;
    ModalMotion {
        w1: W * (ws * t).sin(),
        w2: W * (ws * t + phi_m).sin(),
        w1_dot: W * ws * (ws * t).cos(),
        w2_dot: W * ws * (ws * t + phi_m).cos(),
    }
}

#[test]
fn ideal_wave_frame_and_axial_force() {
    let p = P;
    let ws = TAU * 45e3;
    let v_hat = p.a * p.k() * ws * W;
    for i in 0..7 {
        let t = i as f64 * 3.3e-6;
        let m = ideal(t, FRAC_PI_2);
        for q in [0.3f64, 1.0, FRAC_PI_2, 2.2, 3.0] {
            for v in [-0.2f64, 0.4, 0.9, 1.2] {
                let (c, _) = check(&p, &m, W * q.cos(), -v * v_hat / p.r_w);
                assert!(c.kx_c.abs() < 1e-12 && c.d_sp == -1.0, "{c:?}");
                let f = 2.0 * p.n * p.cn_k * W * (q.sin() - q * q.cos());
                assert!((c.f_rz - f).abs() <= 1e-11 * f, "{} vs {f}", c.f_rz);
                // P_m (13), v > 0 in the driving direction (−x for d_sp = −1);
                // θ = acos v clamped to the contact (§8).
                let th = v.clamp(-1.0, 1.0).acos().min(q);
                let bracket = 2.0 * th.sin() - 2.0 * th * q.cos() - q.sin() + q * q.cos();
                let p_hat = p.mu * p.n * p.c_n() * p.a * ws * W * W;
                let pm = c.m_r * (-v * v_hat / p.r_w);
                assert!(
                    (pm - p_hat * 2.0 * v * bracket).abs() <= 1e-9 * p_hat,
                    "{pm} vs {}",
                    p_hat * 2.0 * v * bracket
                );
                let want = if v > 1.0 {
                    ContactCase::Case5a
                } else if v.acos() > q {
                    ContactCase::Case4
                } else {
                    ContactCase::Case1
                };
                assert_eq!(c.case, want);
            }
        }
    }
}

#[test]
fn mirror_symmetry() {
    use ContactCase::*;
    let p = P;
    let mut rng = Rng(77);
    for _ in 0..1000 {
        let m = motion(
            rng.uni(0.2e-6, 1.4e-6),
            rng.uni(-PI, PI),
            rng.uni(0.05, 0.4),
            rng.uni(-PI, PI),
        );
        let w_hat = m.w1.hypot(m.w2);
        let w_r = if rng.next() < 0.2 {
            -1.2 * w_hat
        } else {
            w_hat * rng.uni(0.01, 3.1).cos()
        };
        let omega = rng.uni(-1.3, 1.3) * p.a * p.k() * m.w1_dot.hypot(m.w2_dot) / p.r_w;
        let a = evaluate(&p, &m, w_r, omega);
        let b = evaluate(&p, &mirror(&m), w_r, -omega);
        let sf = force_scale(&p, &m, w_r);
        let e = 1e-12 * sf;
        assert!(
            (a.f_rz - b.f_rz).abs() <= e
                && (a.m_r + b.m_r).abs() <= e * p.r_w
                && (a.f_d1 + b.f_d1).abs() <= e
                && (a.f_d2 - b.f_d2).abs() <= e
        );
        assert!((a.p_t - b.p_t).abs() <= e && (a.p_n - b.p_n).abs() <= e);
        let mirrored = match a.case {
            Case2a => Case3a,
            Case3a => Case2a,
            Case2b => Case3b,
            Case3b => Case2b,
            c => c,
        };
        assert_eq!(b.case, mirrored);
        assert_eq!(a.n_stick, b.n_stick);
        for j in 0..a.n_stick as usize {
            let jj = a.n_stick as usize - 1 - j;
            let (x, y) = (a.stick_points[j], -b.stick_points[jj]);
            let d = (x - y).rem_euclid(TAU);
            assert!(d.min(TAU - d) < 1e-9, "{a:?} {b:?}");
        }
    }
    // Travelling direction of the ideal wave: φm = −90° mirrors ω_R and M_R.
    for v in [-0.5, 0.1, 0.6, 1.3] {
        let om = v * 0.3 / p.r_w;
        let a = evaluate(&p, &ideal(1e-6, FRAC_PI_2), 0.2 * W, om);
        let b = evaluate(&p, &ideal(1e-6, -FRAC_PI_2), 0.2 * W, -om);
        assert!((a.m_r + b.m_r).abs() <= 1e-9 * a.f_rz * p.mu * p.r_w);
        assert!((a.f_rz - b.f_rz).abs() <= 1e-12 * a.f_rz);
    }
}

/// M_R(ω_R): non-increasing (sgn(v_h − v_R) only falls as v_R grows),
/// continuous across the case transitions (jumps ≤ the √-law at tangency).
fn sweep(
    p: &ContactParams,
    m: &ModalMotion,
    w_r: f64,
    v_lo: f64,
    v_hi: f64,
    n: usize,
    expect_cases: usize,
) {
    let v_hat = p.a * p.k() * m.w1_dot.hypot(m.w2_dot);
    let w_hat = m.w1.hypot(m.w2);
    let dmax = p.n * p.cn_k * (w_hat - w_r).max(0.0); // n (c_N/k) δ_max
    let h = (v_hi - v_lo) / n as f64;
    let tangency = if v_hat > 0.0 {
        12.0 * p.mu * p.r_w * dmax * (h / v_hat).sqrt()
    } else {
        0.0
    };
    let bound = tangency + 8.0 * p.mu * p.r_w * dmax * h / p.v_lock.max(h);
    let mut prev: Option<Contact> = None;
    let mut cases = std::collections::HashSet::new();
    for i in 0..=n {
        let v = v_lo + i as f64 * h;
        let c = evaluate(p, m, w_r, v / p.r_w);
        cases.insert(c.case);
        if i % 97 == 0 {
            check(p, m, w_r, v / p.r_w);
        }
        if let Some(a) = prev {
            let dm = c.m_r - a.m_r;
            assert!(
                dm <= 1e-12 * a.f_rz * p.mu * p.r_w,
                "M_R rises at v_R = {v}: {dm:e}"
            );
            assert!(
                dm.abs() <= bound,
                "M_R jumps {dm:e} > {bound:e} at v_R = {v} ({:?} -> {:?})",
                a.case,
                c.case
            );
        }
        prev = Some(c);
    }
    assert!(cases.len() >= expect_cases, "{cases:?}");
}

#[test]
fn torque_continuous_across_stick_point_transitions() {
    let p = P;
    let v = 0.3;
    // ideal: 5a - 1 - 4 - 1 - 5a
    sweep(
        &p,
        &wave(&p, W, 0.0, v),
        W * 1.0f64.cos(),
        -1.5 * v,
        1.5 * v,
        4000,
        3,
    );
    // non-ideal, small contact: 5a, 5b, 2a/3a, 4, ...
    sweep(
        &p,
        &wave(&p, W, 0.9, v),
        W * 0.5f64.cos(),
        -1.5 * v,
        1.5 * v,
        4000,
        4,
    );
    sweep(
        &p,
        &wave(&p, W, -1.3, v),
        W * 2.4f64.cos(),
        -1.5 * v,
        1.5 * v,
        4000,
        4,
    );
    // full contact: 1, 2b/3b, 5a
    sweep(
        &p,
        &wave(&p, W, 1.2, v),
        -1.5 * W,
        -1.5 * v,
        1.5 * v,
        4000,
        3,
    );
}

#[test]
fn self_locking_at_rest() {
    let p = P;
    let still = ModalMotion {
        w1: 0.3 * W,
        w2: -0.5 * W,
        w1_dot: 0.0,
        w2_dot: 0.0,
    };
    for w_r in [0.1 * W, -0.4 * W, -1.2 * W] {
        let f = evaluate(&p, &still, w_r, 0.0).f_rz;
        let full = p.mu * f * p.r_w;
        for i in -300..=300 {
            let v = i as f64 * 0.01 * p.v_lock;
            let (c, _) = check(&p, &still, w_r, v / p.r_w);
            assert_eq!(c.case, ContactCase::NoVibration);
            let want = full * (-v / p.v_lock).clamp(-1.0, 1.0);
            assert!((c.m_r - want).abs() <= 1e-12 * full, "{} vs {want}", c.m_r);
            if v.abs() >= p.v_lock {
                assert!((c.m_r.abs() - full).abs() <= 1e-12 * full);
            }
        }
        sweep(&p, &still, w_r, -3.0 * p.v_lock, 3.0 * p.v_lock, 3000, 1);
    }
    // Rotor at rest on a still, flat stator: full contact, holds μ F R_w.
    let flat = ModalMotion::default();
    let c = evaluate(&p, &flat, -1e-7, -2.0 * p.v_lock / p.r_w);
    assert_eq!(c.case, ContactCase::NoVibration);
    assert!((c.m_r - p.mu * c.f_rz * p.r_w).abs() <= 1e-12 * c.m_r && c.f_rz > 0.0);
}

#[test]
fn self_locking_blend_and_pure_coulomb() {
    let coulomb = ContactParams { v_lock: 0.0, ..P }; // λ = 1 always
    let p = P;
    for psi in [0.0, 0.8, PI, -2.0, FRAC_PI_2] {
        for q in [0.4, 1.6, 2.9] {
            let w_r = W * f64::cos(q);
            // v̂_h ≥ v_lock: pure Coulomb, bit for bit.
            for f in [1.0, 1.0001, 3.0, 1e4] {
                let m = wave(&p, W, psi, f * p.v_lock);
                for v in [-2.0, -0.7, 0.0, 0.3, 0.999, 1.5] {
                    let om = v * f * p.v_lock / p.r_w;
                    let c = evaluate(&p, &m, w_r, om);
                    if p.a * p.k() * m.w1_dot.hypot(m.w2_dot) >= p.v_lock {
                        assert_eq!(c, evaluate(&coulomb, &m, w_r, om));
                    }
                    check(&p, &m, w_r, om);
                }
            }
            // v̂_h < v_lock: blended, differs from Coulomb, still dissipative.
            for f in [0.0, 0.01, 0.3, 0.7, 0.99] {
                let m = wave(&p, W, psi, f * p.v_lock);
                for i in -40..=40 {
                    let om = i as f64 * 0.05 * p.v_lock / p.r_w;
                    check(&p, &m, w_r, om);
                }
                let om = 0.2 * f * p.v_lock / p.r_w;
                if f > 0.0 {
                    assert_ne!(
                        evaluate(&p, &m, w_r, om).m_r,
                        evaluate(&coulomb, &m, w_r, om).m_r
                    );
                }
            }
        }
    }
}

#[test]
fn self_locking_continuous_in_crest_speed() {
    let p = P;
    for psi in [0.0, 1.0, -2.5] {
        for v in [-1.5, -0.5, 0.0, 0.3, 2.0] {
            let om = v * p.v_lock / p.r_w;
            let w_r = 0.2 * W;
            let mut prev = evaluate(&p, &wave(&p, W, psi, 0.0), w_r, om);
            let full = p.mu * prev.f_rz * p.r_w;
            let n = 4000;
            for i in 1..=n {
                let vh = 3.0 * p.v_lock * i as f64 / n as f64;
                let c = evaluate(&p, &wave(&p, W, psi, vh), w_r, om);
                // |dM/dv̂_h| ≤ 2μ F R_w / v_lock in the blend, √-law at tangency.
                let h = 3.0 / n as f64;
                let bound = 4.0 * full * h + 12.0 * full * (h * p.v_lock / vh.max(1e-30)).sqrt();
                assert!(
                    (c.m_r - prev.m_r).abs() <= bound,
                    "jump {} at v̂_h {vh}",
                    c.m_r - prev.m_r
                );
                prev = c;
            }
        }
    }
}

#[test]
fn lift_off_and_degenerate_inputs() {
    let p = P;
    let m = wave(&p, W, 0.4, 0.3);
    for w_r in [W, 1.5 * W] {
        let (c, _) = check(&p, &m, w_r, 1.0);
        assert_eq!(c.case, ContactCase::LiftOff);
        assert_eq!((c.kx0, c.n_stick), (0.0, 0));
        assert!(c.w_hat > 0.0 && c.v_h_hat > 0.0 && c.d_sp != 0.0);
    }
    // ŵ = 0: lifted off at w_R ≥ 0, full contact below.
    let flat_moving = ModalMotion {
        w1: 0.0,
        w2: 0.0,
        w1_dot: 0.1,
        w2_dot: -0.2,
    };
    assert_eq!(
        evaluate(&p, &flat_moving, 0.0, 0.0).case,
        ContactCase::LiftOff
    );
    for v in [-0.5, -0.1, 0.0, 0.2] {
        let (c, _) = check(&p, &flat_moving, -0.5 * W, v / p.r_w);
        assert_eq!(c.kx0, PI);
    }
    // Full contact kx0 = π at w_R = −ŵ exactly, acos branch just above it.
    assert_eq!(evaluate(&p, &m, -W, 0.0).kx0, PI);
    let c = evaluate(&p, &m, -W * (1.0 - 1e-12), 0.0);
    assert!(c.kx0 < PI && c.kx0 > PI - 1e-5);
    // Near lift-off: conditioning floor.
    for e in [1e-4, 1e-8, 1e-12] {
        check(&p, &m, W * (1.0 - e), 0.1 / p.r_w);
    }
}
