//! The ideal-wave oracle (13), (14), F_Rz(q) (9) and the table of
//! docs/contact-model.md §8, against the steady-state solver on the averaged
//! model (which goes through `contact::evaluate`).
use std::f64::consts::PI;
use usm_contact::physics::ideal::{self, efficiency, f_rz_of_q, power_norm, q_of_f_n, torque_norm};
use usm_contact::physics::steady::{steady_state, Operating};
use usm_contact::physics::{period_average, ContactParams, Sinusoidal};

const W_HAT: f64 = 0.98e-6;

fn ideal_exc(f_s: f64, sign: f64) -> Sinusoidal {
    Sinusoidal {
        w1_hat: W_HAT,
        w2_hat: W_HAT,
        phi_m: sign * PI / 2.0,
        f_s,
    }
}

/// Maximum of a unimodal-ish f on [a, b]: grid, then golden section.
fn maximise<F: Fn(f64) -> f64>(f: F, a: f64, b: f64) -> (f64, f64) {
    let n = 200;
    let mut best = a;
    for i in 0..=n {
        let x = a + (b - a) * i as f64 / n as f64;
        if f(x) > f(best) {
            best = x;
        }
    }
    let h = (b - a) / n as f64;
    let (mut lo, mut hi) = ((best - h).max(a), (best + h).min(b));
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let x1 = hi - r * (hi - lo);
        let x2 = lo + r * (hi - lo);
        if f(x1) < f(x2) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    let x = 0.5 * (lo + hi);
    (x, f(x))
}

#[test]
fn f_rz_closed_form_matches_quadrature_of_the_pressure() {
    let p = ContactParams::TABLE_I;
    let (k, c_n) = (p.k(), p.c_n());
    for i in 1..=20 {
        let q = PI * i as f64 / 20.0;
        let w_r = W_HAT * q.cos();
        // F_Rz = n ∫ c_N (ŵ cos kx − w_R) dx over |kx| < q: Simpson, 2000 panels.
        let m = 2000;
        let h = 2.0 * q / m as f64;
        let mut s = 0.0;
        for j in 0..=m {
            let u = -q + h * j as f64;
            let wgt = if j == 0 || j == m {
                1.0
            } else if j % 2 == 1 {
                4.0
            } else {
                2.0
            };
            s += wgt * c_n * (W_HAT * u.cos() - w_r);
        }
        let brute = p.n * s * h / 3.0 / k;
        let closed = f_rz_of_q(&p, W_HAT, q);
        assert!(
            (closed - brute).abs() <= 1e-9 * brute,
            "q = {q}: {closed} vs {brute}"
        );
        // The instantaneous contact gives the same (ideal wave: one instant).
        let avg = period_average(&p, &ideal_exc(40e3, 1.0), w_r, 0.0);
        assert!(
            (avg.f_rz - closed).abs() <= 1e-9 * closed + 1e-9,
            "q = {q}: evaluate {} vs {closed}",
            avg.f_rz
        );
        // Inverse.
        let back = q_of_f_n(&p, W_HAT, closed).unwrap();
        assert!(
            (back - q).abs() <= if q > 3.1 { 1e-6 } else { 1e-10 },
            "q = {q}: back {back}"
        );
    }
    // Full contact continues linearly: F_Rz = −2π n (c_N/k) w_R.
    let w_r = -1.5 * W_HAT;
    let f = ideal::f_rz_of_w_r(&p, W_HAT, w_r);
    assert!((f - (-2.0 * PI * p.n * p.cn_k * w_r)).abs() < 1e-9 * f);
    let avg = period_average(&p, &ideal_exc(40e3, 1.0), w_r, 0.0);
    assert!((avg.f_rz - f).abs() < 1e-9 * f);
}

/// (13), (14) and the normalised torque against the steady solver over the
/// whole range of v: all driving (v < cos q), case 1, all braking (v > 1),
/// and the rotor pushed backwards (v < 0). Through the ideal-wave shortcut
/// and, with φm off 90° by 1e-9, through the general quadrature.
#[test]
fn normalised_results_match_the_averaged_model() {
    let p = ContactParams::TABLE_I;
    let f_s = 40e3;
    for &q in &[0.3 * PI, 0.45 * PI, 0.5 * PI, 0.695 * PI, 0.9 * PI] {
        let f_n = f_rz_of_q(&p, W_HAT, q);
        for &(phi, shortcut) in &[
            (PI / 2.0, true),
            (PI / 2.0 + 1e-9, false),
            (-PI / 2.0, true),
        ] {
            let exc = Sinusoidal {
                w1_hat: W_HAT,
                w2_hat: W_HAT,
                phi_m: phi,
                f_s,
            };
            assert_eq!(exc.is_ideal(), shortcut);
            let dir = if phi > 0.0 { -1.0 } else { 1.0 };
            let ws = exc.omega_s();
            let vh = ideal::v_h_hat(&p, ws, W_HAT);
            let ph = ideal::p_hat(&p, ws, W_HAT);
            let m_c = p.mu * f_n * p.r_w;
            for i in 0..=32 {
                let v = -0.4 + 1.9 * i as f64 / 32.0;
                let st =
                    steady_state(&p, &exc, f_n, Operating::Speed(dir * v * vh / p.r_w)).unwrap();
                assert!((st.kx0 - q).abs() < 1e-7, "q {q} kx0 {}", st.kx0);
                let (pm, eta, tn) = (power_norm(v, q), efficiency(v, q), torque_norm(v, q));
                let ctx = format!("q = {:.3}π, v = {v:.4}, φm = {phi}", q / PI);
                assert!(
                    (st.p_m / ph - pm).abs() < 1e-7,
                    "{ctx}: P_m/P̂ {} vs (13) {pm}",
                    st.p_m / ph
                );
                assert!(
                    (dir * st.torque / m_c - tn).abs() < 1e-7,
                    "{ctx}: M/μFR {} vs {tn}",
                    dir * st.torque / m_c
                );
                assert!(
                    (st.eta - eta).abs() < 1e-6 * eta.abs().max(1.0),
                    "{ctx}: η {} vs (14) {eta}",
                    st.eta
                );
                assert!(st.p_n.abs() < 1e-9 * ph, "{ctx}: ⟨p_n⟩ = {}", st.p_n);
                // Range rules: all braking above the crest speed, all driving
                // below cos q.
                if v > 1.0 {
                    assert!((tn + 1.0).abs() < 1e-12);
                }
                if v < q.cos() {
                    assert!((tn - 1.0).abs() < 1e-12);
                }
                assert_eq!(st.motoring, v > 0.0 && pm > 0.0, "{ctx}");
            }
        }
    }
}

/// Torque mode inverts speed mode in the strictly monotone range.
#[test]
fn torque_mode_recovers_the_speed() {
    let p = ContactParams::TABLE_I;
    let exc = ideal_exc(40e3, 1.0);
    let vh = ideal::v_h_hat(&p, exc.omega_s(), W_HAT);
    for &q in &[0.4 * PI, 0.695 * PI] {
        let f_n = f_rz_of_q(&p, W_HAT, q);
        for &v in &[q.cos().max(0.0) + 0.05, 0.6, 0.95] {
            let m_l = -p.mu * f_n * p.r_w * torque_norm(v, q);
            let st = steady_state(&p, &exc, f_n, Operating::Torque(m_l)).unwrap();
            let v_back = -st.omega_r * p.r_w / vh;
            assert!((v_back - v).abs() < 1e-7, "q {q}: v {v} back {v_back}");
            assert!((st.torque - m_l).abs() < 1e-8 * m_l.abs());
        }
        // Full Coulomb torque in the driving direction: for q < π/2 the whole
        // range v ≤ cos q gives it; the solver returns its edge v = cos q.
        if q < PI / 2.0 {
            let st = steady_state(&p, &exc, f_n, Operating::Torque(-p.mu * f_n * p.r_w)).unwrap();
            let v_back = -st.omega_r * p.r_w / vh;
            assert!(
                (v_back - q.cos()).abs() < 1e-4,
                "edge of all-driving: v {v_back} vs cos q {}",
                q.cos()
            );
        }
    }
}

/// The table of §8, computed from the formulas and, where it concerns the
/// motor, from the steady solver.
#[test]
fn section_8_table() {
    let p = ContactParams::TABLE_I;
    // q maximising max_v P_m/P̂: 0.714π (the paper says √2/2·π = 0.7071π).
    let best_v = |q: f64| maximise(|v| power_norm(v, q), 0.0, 1.0);
    let (q_p, pm_max) = maximise(|q| best_v(q).1, 0.3 * PI, PI);
    let v_p = best_v(q_p).0;
    assert!((q_p / PI - 0.714).abs() < 0.002, "q_opt = {}π", q_p / PI);
    assert!(
        (q_p / PI - 0.5f64.sqrt()).abs() > 0.004,
        "q_opt = {}π equals √2/2·π after all",
        q_p / PI
    );
    assert!((pm_max - 0.885).abs() < 0.002, "max P_m/P̂ = {pm_max}");
    assert!((v_p - 0.43).abs() < 0.01, "v at max = {v_p}");
    // q maximising max_v (P_m/P̂)·η over the motoring range: 0.505π.
    // (Past the no-load speed p_t changes sign and the bare ratio of (14)
    // diverges, so P·η is taken as 0 outside P_m > 0, p_t > 0.)
    let p_eta = |v: f64, q: f64| {
        let pm = power_norm(v, q);
        if pm > 0.0 && ideal::p_t_norm(v, q) > 0.0 {
            pm * efficiency(v, q)
        } else {
            0.0
        }
    };
    let (q_pe, pe_max) = maximise(
        |q| maximise(|v| p_eta(v, q), 0.0, 1.0).1,
        0.3 * PI,
        0.9 * PI,
    );
    assert!(
        (q_pe / PI - 0.505).abs() < 0.002,
        "q_opt(Pη) = {}π",
        q_pe / PI
    );
    // q at F_N = 400 N, ŵ = 0.98 µm: 0.695π.
    let q400 = q_of_f_n(&p, W_HAT, 400.0).unwrap();
    assert!(
        (q400 / PI - 0.695).abs() < 0.001,
        "q(400 N) = {}π",
        q400 / PI
    );
    // F_N giving q = π/2: 2n(c_N/k)ŵ = 192.96 N (the paper: ≈ 350 N).
    let f_half = f_rz_of_q(&p, W_HAT, PI / 2.0);
    assert!((f_half - 192.96).abs() < 0.01, "F_N(π/2) = {f_half}");
    // Coulomb limit and standstill torque at 400 N (through the averaged model).
    assert!((p.mu * 400.0 * p.r_w - 2.112).abs() < 1e-9);
    let exc40 = ideal_exc(40e3, 1.0);
    let st0 = steady_state(&p, &exc40, 400.0, Operating::Speed(0.0)).unwrap();
    assert!(
        (st0.torque.abs() - 1.765).abs() < 0.001,
        "standstill torque {}",
        st0.torque
    );
    assert!(st0.torque < 0.0, "φm = +90° drives negative");
    assert!((st0.kx0 - q400).abs() < 1e-9);
    // All braking beyond the crest speed: the full Coulomb limit.
    let vh40 = ideal::v_h_hat(&p, exc40.omega_s(), W_HAT);
    let st_b = steady_state(&p, &exc40, 400.0, Operating::Speed(-1.2 * vh40 / p.r_w)).unwrap();
    assert!(
        (st_b.torque - 2.112).abs() < 1e-6,
        "all-braking torque {}",
        st_b.torque
    );
    // P_m,max at 40 kHz from the steady solver: 2.84 W at 1.02 N·m.
    let pm_at = |v: f64| {
        steady_state(&p, &exc40, 400.0, Operating::Speed(-v * vh40 / p.r_w))
            .map(|s| s.p_m)
            .unwrap_or(f64::NAN)
    };
    let (v_m, p_max) = maximise(pm_at, 0.0, 1.0);
    let st_m = steady_state(&p, &exc40, 400.0, Operating::Speed(-v_m * vh40 / p.r_w)).unwrap();
    assert!((p_max - 2.84).abs() < 0.005, "P_m,max(40 kHz) = {p_max}");
    assert!(
        (st_m.torque.abs() - 1.02).abs() < 0.01,
        "torque at P_m,max = {}",
        st_m.torque
    );
    // P_m ∝ f_s at fixed v: 3.2 W needs 45.1 kHz.
    let f_32 = 40e3 * 3.2 / p_max;
    assert!((f_32 / 1e3 - 45.1).abs() < 0.05, "f_s for 3.2 W = {f_32}");
    let exc_f = ideal_exc(f_32, 1.0);
    let vh_f = ideal::v_h_hat(&p, exc_f.omega_s(), W_HAT);
    let st_f = steady_state(&p, &exc_f, 400.0, Operating::Speed(-v_m * vh_f / p.r_w)).unwrap();
    assert!(
        (st_f.p_m - 3.2).abs() < 1e-6,
        "P_m at {f_32} Hz = {}",
        st_f.p_m
    );
    println!(
        "§8: q_opt(P) = {:.4}π (P/P̂ = {pm_max:.4} at v = {v_p:.3}), q_opt(Pη) = {:.4}π (Pη = {pe_max:.4}), q(400 N) = {:.4}π, \
         F_N(π/2) = {f_half:.2} N, M_0(400 N) = {:.4} N·m, P_max(40 kHz) = {p_max:.4} W at {:.4} N·m, f(3.2 W) = {:.2} kHz",
        q_p / PI,
        q_pe / PI,
        q400 / PI,
        st0.torque.abs(),
        st_m.torque.abs(),
        f_32 / 1e3
    );
}

/// φm → −φm mirrors speed and torque of the steady state.
#[test]
fn mirrored_phase_mirrors_the_characteristic() {
    let p = ContactParams::TABLE_I;
    for &(w1, w2, phi) in &[
        (W_HAT, W_HAT, PI / 2.0),
        (0.98e-6, 0.7e-6, 1.2),
        (0.9e-6, 1.1e-6, 2.0),
    ] {
        let a = Sinusoidal {
            w1_hat: w1,
            w2_hat: w2,
            phi_m: phi,
            f_s: 40e3,
        };
        let b = Sinusoidal { phi_m: -phi, ..a };
        for &m_l in &[-1.0, -0.5, 0.0, 0.3] {
            let sa = steady_state(&p, &a, 400.0, Operating::Torque(m_l)).unwrap();
            let sb = steady_state(&p, &b, 400.0, Operating::Torque(-m_l)).unwrap();
            let scale = ideal::v_h_hat(&p, a.omega_s(), W_HAT) / p.r_w;
            assert!(
                (sa.omega_r + sb.omega_r).abs() < 1e-7 * scale,
                "φm {phi}, M_L {m_l}: {} vs {}",
                sa.omega_r,
                sb.omega_r
            );
            assert!((sa.torque + sb.torque).abs() < 1e-9);
            assert!((sa.p_m - sb.p_m).abs() < 1e-6 * sa.p_m.abs().max(1e-3));
            if m_l < 0.0 {
                assert!(sa.omega_r < 0.0 && sa.motoring, "φm > 0 drives negative");
            }
        }
    }
}

/// Beyond the Coulomb limit μ F_N R_w there is no steady state; between the
/// standstill torque and the limit the load drives the rotor backwards.
#[test]
fn loads_beyond_stall() {
    let p = ContactParams::TABLE_I;
    let exc = ideal_exc(40e3, 1.0);
    let lim = p.mu * 400.0 * p.r_w;
    assert!(steady_state(&p, &exc, 400.0, Operating::Torque(-1.01 * lim)).is_err());
    assert!(steady_state(&p, &exc, 400.0, Operating::Torque(1.01 * lim)).is_err());
    assert!(steady_state(&p, &exc, 400.0, Operating::Torque(f64::NAN)).is_err());
    // Between the standstill torque (1.765) and the limit (2.112): backwards.
    let st = steady_state(&p, &exc, 400.0, Operating::Torque(-2.0)).unwrap();
    assert!(st.omega_r > 0.0 && !st.motoring && st.p_m < 0.0, "{st:?}");
    // A load pushing along the drive: the rotor overruns the no-load speed
    // and the contact brakes it.
    let st = steady_state(&p, &exc, 400.0, Operating::Torque(1.0)).unwrap();
    let st0 = steady_state(&p, &exc, 400.0, Operating::Torque(0.0)).unwrap();
    assert!(
        st.omega_r < st0.omega_r && st0.omega_r < 0.0 && st.p_m < 0.0,
        "{st:?}"
    );
}
