//! The compliant layer's method (usm_contact_physics::compliant,
//! docs/contact-model.md §11) against the brute-force reference
//! (tests/common/reference.rs) at the states of docs/contact-model.md §11.4, and its own
//! identities: the rigid limit, the energy balance, the power identity of
//! the modal forces.
//!
//! The accuracy table: `cargo test --release -p usm_contact_physics --test
//! compliant_method -- --nocapture accuracy`.
mod common;
use common::cases::{base, exc, ratios, w_r_at, W};
use common::reference::{simulate, RefAverages, RefState, Resolution};
use std::f64::consts::PI;
use usm_contact_physics::compliant::{self, ideal_wave, CompliantAveraged, Layer};
use usm_contact_physics::{period_average, ContactParams, Sinusoidal};

fn reference(p: &ContactParams, e: &Sinusoidal, w_r: f64, omega_r: f64, ct_k: f64) -> RefAverages {
    let st = RefState {
        w1_hat: e.w1_hat,
        w2_hat: e.w2_hat,
        phi_m: e.phi_m,
        f_s: e.f_s,
        w_r,
        omega_r,
        ct_k,
    };
    let run = |n: usize| {
        simulate(
            p,
            &st,
            Resolution {
                elements: n,
                steps: n + 3,
                warmup: 2,
            },
        )
    };
    richardson(&run(base()), &run(2 * base()))
}

/// The reference converges to first order (tests/compliant_reference.rs,
/// `convergence_study`; its error is up to 0.4 of the target's tolerance at
/// 1000 elements at stall with cT/cN = 0.1, halving with each doubling):
/// 2·fine − coarse removes that term. At 8000 elements the extrapolation
/// from (1000, 2000) agrees with the method to 5e-4 of the tolerance there.
fn richardson(c: &RefAverages, f: &RefAverages) -> RefAverages {
    let x = |a: f64, b: f64| 2.0 * b - a;
    RefAverages {
        f_rz: x(c.f_rz, f.f_rz),
        m_r: x(c.m_r, f.m_r),
        p_t: x(c.p_t, f.p_t),
        p_n: x(c.p_n, f.p_n),
        f_d1_cos: x(c.f_d1_cos, f.f_d1_cos),
        f_d1_sin: x(c.f_d1_sin, f.f_d1_sin),
        f_d2_cos: x(c.f_d2_cos, f.f_d2_cos),
        f_d2_sin: x(c.f_d2_sin, f.f_d2_sin),
        loss: x(c.loss, f.loss),
        stored_change: f.stored_change,
        stick_fraction: x(c.stick_fraction, f.stick_fraction),
        m_r_period_change: f.m_r_period_change,
    }
}

/// The method's no-load speed (⟨M_R⟩ = 0) of a wave, by bisection.
fn no_load_speed(p: &ContactParams, layer: &Layer, e: &Sinusoidal, w_r: f64) -> f64 {
    let v_max = p.a * p.k() * e.omega_s() * e.w1_hat.max(e.w2_hat) / p.r_w;
    let m = |om: f64| {
        compliant::period_average(p, layer, e, w_r, om)
            .unwrap()
            .avg
            .m_r
    };
    let (mut a, mut b) = (-1.2 * v_max, 1.2 * v_max);
    let fa = m(a);
    for _ in 0..60 {
        let c = 0.5 * (a + b);
        if (m(c) < 0.0) == (fa < 0.0) {
            a = c;
        } else {
            b = c;
        }
    }
    0.5 * (a + b)
}

struct Row {
    name: String,
    ratio: f64,
    m: CompliantAveraged,
    r: RefAverages,
    tol_m: f64,
    tol_p: f64,
}

/// The tolerances of the accuracy target (docs/contact-model.md §11.4): 1e-3 of
/// μ F_Rz R_w (torque) and of μ F_Rz v̂_h (power).
fn row(p: &ContactParams, name: &str, e: &Sinusoidal, w_r: f64, om: f64, ratio: f64) -> Row {
    let layer = Layer {
        ct_k: ratio * p.cn_k,
    };
    let m = compliant::period_average(p, &layer, e, w_r, om).unwrap();
    let r = reference(p, e, w_r, om, layer.ct_k);
    let v_hat = p.a * p.k() * e.omega_s() * e.w1_hat.max(e.w2_hat);
    Row {
        name: name.to_string(),
        ratio,
        m,
        r,
        tol_m: 1e-3 * p.mu * m.avg.f_rz * p.r_w,
        tol_p: 1e-3 * p.mu * m.avg.f_rz * v_hat,
    }
}

fn check_rows(rows: &[Row]) {
    println!("| state | cT/cN | M_R method | M_R ref | ΔM/tol | p_t method | p_t ref | Δp_t/tol | Δloss/tol | stick m / ref |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for w in rows {
        let (dm, dp, dl) = (
            (w.m.avg.m_r - w.r.m_r) / w.tol_m,
            (w.m.avg.p_t - w.r.p_t) / w.tol_p,
            (w.m.friction_loss - w.r.loss) / w.tol_p,
        );
        println!(
            "| {} | {} | {:.5} | {:.5} | {dm:.1e} | {:.4} | {:.4} | {dp:.1e} | {dl:.1e} | {:.3} / {:.3} |",
            w.name, w.ratio, w.m.avg.m_r, w.r.m_r, w.m.avg.p_t, w.r.p_t, w.m.stick_fraction, w.r.stick_fraction
        );
        assert!(
            dm.abs() <= 1.0 && dp.abs() <= 1.0 && dl.abs() <= 1.0,
            "{}",
            w.name
        );
        // The modal-force fundamentals: their friction part is a k τ, so
        // the same tolerance scaled by a k (N).
        let tol_f = w.tol_m / (ContactParams::TABLE_I.r_w)
            * ContactParams::TABLE_I.a
            * ContactParams::TABLE_I.k();
        for (x, y) in [
            (w.m.avg.f_d1_cos, w.r.f_d1_cos),
            (w.m.avg.f_d1_sin, w.r.f_d1_sin),
            (w.m.avg.f_d2_cos, w.r.f_d2_cos),
            (w.m.avg.f_d2_sin, w.r.f_d2_sin),
        ] {
            assert!((x - y).abs() <= tol_f, "{}: F_d {x} vs {y}", w.name);
        }
        assert!(
            (w.m.stick_fraction - w.r.stick_fraction).abs() <= 0.01,
            "{}",
            w.name
        );
    }
}

#[test]
fn accuracy_ideal_wave_against_the_reference() {
    let p = ContactParams::TABLE_I;
    let mut rows = Vec::new();
    for &ratio in ratios() {
        let layer = Layer {
            ct_k: ratio * p.cn_k,
        };
        let e = exc(W, PI / 2.0);
        let w_r = w_r_at(&p, &e, 400.0);
        let nl = no_load_speed(&p, &layer, &e, w_r);
        rows.push(row(&p, "ideal 400 N stall", &e, w_r, 0.0, ratio));
        rows.push(row(&p, "ideal 400 N mid", &e, w_r, 0.5 * nl, ratio));
        rows.push(row(
            &p,
            "ideal 400 N near no-load",
            &e,
            w_r,
            0.97 * nl,
            ratio,
        ));
        rows.push(row(
            &p,
            "ideal 100 N (shallow)",
            &e,
            w_r_at(&p, &e, 100.0),
            -3.0,
            ratio,
        ));
        rows.push(row(
            &p,
            "ideal 580 N (deep)",
            &e,
            w_r_at(&p, &e, 580.0),
            -2.0,
            ratio,
        ));
        // Full contact (F_N > 2πn(c_N/k)ŵ = 606 N): no element leaves the
        // stator; the passages' fixed point (§11.3).
        let full = w_r_at(&p, &e, 700.0);
        rows.push(row(&p, "ideal 700 N (full contact)", &e, full, -2.0, ratio));
        let e2 = exc(W, -PI / 2.0);
        rows.push(row(&p, "ideal φm = −90°", &e2, w_r, 3.0, ratio));
    }
    check_rows(&rows);
}

#[test]
fn large_ct_recovers_the_rigid_law() {
    let p = ContactParams::TABLE_I;
    for (e, f_n, om) in [
        (exc(W, PI / 2.0), 400.0, -3.0),
        (exc(W, PI / 2.0), 400.0, 0.0),
        (exc(W, -PI / 2.0), 150.0, 6.0),
        (exc(W, PI / 2.0), 400.0, -8.0),
    ] {
        let w_r = w_r_at(&p, &e, f_n);
        let rig = period_average(&p, &e, w_r, om);
        let v_hat = p.a * p.k() * e.omega_s() * W;
        for (ratio, rel) in [(1e4, 2e-3), (1e7, 2e-6)] {
            let layer = Layer {
                ct_k: ratio * p.cn_k,
            };
            let m = compliant::period_average(&p, &layer, &e, w_r, om).unwrap();
            let (tm, tp) = (p.mu * rig.f_rz * p.r_w, p.mu * rig.f_rz * v_hat);
            let d = [(m.avg.m_r - rig.m_r) / tm, (m.avg.p_t - rig.p_t) / tp];
            println!(
                "cT/cN {ratio:e}, ω_R {om}: (ΔM_R, Δp_t)/(μF_Rz R_w, μF_Rz v̂_h) {:.1e} {:.1e}",
                d[0], d[1]
            );
            // The stick zones shrink like cN/cT: so do the differences.
            assert!(d[0].abs() <= rel && d[1].abs() <= rel, "{d:?}");
            assert_eq!(m.avg.f_rz, rig.f_rz);
            let f = 2.0 * PI * p.n * p.cn_k * W * (1.0 + p.a * p.k());
            for (x, y) in [
                (m.avg.f_d1_cos, rig.f_d1_cos),
                (m.avg.f_d2_sin, rig.f_d2_sin),
            ] {
                assert!((x - y).abs() <= rel * f, "{x} vs {y}");
            }
        }
    }
}

/// p_t = M_R ω_R + friction loss for the steady field (no stored energy
/// change), with the loss summed over the slip zones alone, and the modal
/// forces' power identity F_d1 ẇ1 + F_d2 ẇ2 = −(p_n + p_t) at every phase.
#[test]
fn energy_balance_and_power_identity_of_the_ideal_wave() {
    let p = ContactParams::TABLE_I;
    let e = exc(W, PI / 2.0);
    let w_r = w_r_at(&p, &e, 400.0);
    let v_hat = p.a * p.k() * e.omega_s() * W;
    for ratio in [1.0, 0.3, 0.1] {
        let layer = Layer {
            ct_k: ratio * p.cn_k,
        };
        for om in [0.0, -2.0, -4.0, -7.5, 3.0] {
            let scale = p.mu * 400.0 * v_hat;
            for th in [0.0, 0.7, 2.9, 4.4] {
                let m = e.carrier().at_phase(th);
                let c = ideal_wave::evaluate(&p, &layer, &m, w_r, om).unwrap();
                let bal = c.p_t - c.m_r * om - c.friction_loss;
                assert!(bal.abs() <= 1e-9 * scale, "balance {bal}");
                assert!(c.friction_loss >= 0.0);
                let id = c.f_d1 * m.w1_dot + c.f_d2 * m.w2_dot + c.p_n + c.p_t;
                assert!(id.abs() <= 1e-9 * scale, "power identity {id}");
            }
        }
    }
}

#[test]
fn accuracy_non_ideal_against_the_reference() {
    let p = ContactParams::TABLE_I;
    let mut rows = Vec::new();
    for &ratio in ratios() {
        let layer = Layer {
            ct_k: ratio * p.cn_k,
        };
        // φm = −60°: the wave turns the rotor positive.
        let e = exc(W, -PI / 3.0);
        let w_r = w_r_at(&p, &e, 400.0);
        let nl = no_load_speed(&p, &layer, &e, w_r);
        rows.push(row(&p, "φm −60° 400 N stall", &e, w_r, 0.0, ratio));
        rows.push(row(&p, "φm −60° 400 N mid", &e, w_r, 0.5 * nl, ratio));
        rows.push(row(
            &p,
            "φm −60° 400 N near no-load",
            &e,
            w_r,
            0.97 * nl,
            ratio,
        ));
        // Unequal amplitudes, at 400 N in full contact near ŵ_min.
        let e = exc(0.7 * W, -PI / 3.0);
        rows.push(row(
            &p,
            "ŵ2 0.7ŵ1 φm −60° 400 N",
            &e,
            w_r_at(&p, &e, 400.0),
            2.0,
            ratio,
        ));
        let e = exc(0.7 * W, PI / 2.0);
        rows.push(row(
            &p,
            "ŵ2 0.7ŵ1 φm 90° 400 N",
            &e,
            w_r_at(&p, &e, 400.0),
            -2.5,
            ratio,
        ));
        let e = exc(0.8 * W, -PI / 3.0);
        rows.push(row(
            &p,
            "ŵ2 0.8ŵ1 φm −60° 120 N (shallow)",
            &e,
            w_r_at(&p, &e, 120.0),
            3.0,
            ratio,
        ));
        rows.push(row(
            &p,
            "ŵ2 0.8ŵ1 φm −60° 600 N (deep)",
            &e,
            w_r_at(&p, &e, 600.0),
            1.0,
            ratio,
        ));
    }
    check_rows(&rows);
}

/// The non-ideal path (passages in the element's time, trapezoid over their
/// starts) on the ideal wave: the wave frame's closed form, independently.
#[test]
fn passages_reproduce_the_ideal_closed_form() {
    let p = ContactParams::TABLE_I;
    for (phi_m, om, f_n) in [
        (PI / 2.0, 0.0, 400.0),
        (PI / 2.0, -3.0, 400.0),
        (-PI / 2.0, 5.0, 150.0),
    ] {
        let e = exc(W, phi_m);
        let w_r = w_r_at(&p, &e, f_n);
        for ratio in [1.0, 0.1] {
            let layer = Layer {
                ct_k: ratio * p.cn_k,
            };
            let a = compliant::period_average(&p, &layer, &e, w_r, om).unwrap();
            let b = compliant::periodic::period_average(&p, &layer, &e, w_r, om, 4).unwrap();
            let f = p.mu * 400.0;
            let v_hat = p.a * p.k() * e.omega_s() * W;
            for (x, y, sc) in [
                (a.avg.m_r, b.avg.m_r, f * p.r_w),
                (a.avg.p_t, b.avg.p_t, f * v_hat),
                (a.friction_loss, b.friction_loss, f * v_hat),
                (a.avg.f_d1_cos, b.avg.f_d1_cos, f),
                (a.avg.f_d1_sin, b.avg.f_d1_sin, f),
                (a.avg.f_d2_cos, b.avg.f_d2_cos, f),
                (a.avg.f_d2_sin, b.avg.f_d2_sin, f),
                (a.stick_fraction, b.stick_fraction, 1.0),
            ] {
                assert!((x - y).abs() <= 1e-7 * sc, "{x} vs {y}");
            }
        }
    }
}

/// The non-ideal averages' own identities: p_t = M_R ω_R + loss (periodic
/// field; the loss from the slip zones alone), the mean power identity of
/// the envelope ½ω_s(ŵ1 F_d1_cos + ŵ2 F_d2_cos) = −⟨p_t⟩ (§7), and the
/// rigid limit.
#[test]
fn non_ideal_balance_power_identity_and_rigid_limit() {
    let p = ContactParams::TABLE_I;
    for (e, f_n, om) in [
        (exc(W, -PI / 3.0), 400.0, 2.0),
        (exc(0.7 * W, -PI / 3.0), 400.0, 0.0),
        (exc(0.8 * W, 2.0), 200.0, -1.5),
    ] {
        let w_r = w_r_at(&p, &e, f_n);
        let v_hat = p.a * p.k() * e.omega_s() * W;
        let sc = p.mu * f_n * v_hat;
        for ratio in [1.0, 0.1] {
            let layer = Layer {
                ct_k: ratio * p.cn_k,
            };
            let m = compliant::period_average(&p, &layer, &e, w_r, om).unwrap();
            let bal = m.avg.p_t - m.avg.m_r * om - m.friction_loss;
            assert!(bal.abs() <= 1e-6 * sc, "balance {bal}");
            let env = m.avg.envelope(e.phi_m);
            let id =
                0.5 * e.omega_s() * (e.w1_hat * env.f_d1_cos + e.w2_hat * env.f_d2_cos) + m.avg.p_t;
            assert!(id.abs() <= 1e-6 * sc, "power identity {id}");
            assert!(m.friction_loss > 0.0);
        }
        let rig = period_average(&p, &e, w_r, om);
        let layer = Layer { ct_k: 1e5 * p.cn_k };
        let m = compliant::period_average(&p, &layer, &e, w_r, om).unwrap();
        let d = [
            (m.avg.m_r - rig.m_r) / (p.mu * f_n * p.r_w),
            (m.avg.p_t - rig.p_t) / sc,
        ];
        println!("cT/cN 1e5: {d:?}");
        assert!(d[0].abs() <= 2e-4 && d[1].abs() <= 2e-4, "{d:?}");
    }
}

/// The expected figures (docs/contact-model.md §11.5) for the ideal wave at
/// 400 N by the method: no-load speed and stall torque for cT/cN = ∞ (the rigid
/// law), 1, 0.3, 0.1. The reference (`compliant_reference -- --ignored
/// issue_figures`: 1000 elements for the speeds, 2000 for the torques) gave
/// 5.446, 4.685, 3.563, 2.663 rad/s and 1.7652, 1.6446, 1.4053, 1.0093 N·m; the
/// figures asked for are 5.45, ~4.7, ~3.6, ~2.7 rad/s and 1.77 → ~1.0 N·m.
#[test]
fn issue_figures_by_the_method() {
    let p = ContactParams::TABLE_I;
    let e = exc(W, PI / 2.0);
    let w_r = w_r_at(&p, &e, 400.0);
    let want = [
        (1e7, 5.446, 1.7652),
        (1.0, 4.685, 1.6446),
        (0.3, 3.563, 1.4053),
        (0.1, 2.663, 1.0093),
    ];
    for (ratio, speed, torque) in want {
        let layer = Layer {
            ct_k: ratio * p.cn_k,
        };
        let nl = no_load_speed(&p, &layer, &e, w_r);
        let stall = compliant::period_average(&p, &layer, &e, w_r, 0.0).unwrap();
        let at_nl = compliant::period_average(&p, &layer, &e, w_r, nl).unwrap();
        let eta_mid = {
            let m = compliant::period_average(&p, &layer, &e, w_r, 0.5 * nl).unwrap();
            m.avg.m_r * 0.5 * nl / m.avg.p_t
        };
        println!(
            "cT/cN {ratio:e}: no-load {nl:.4} rad/s, stall {:.4} N·m, stick fraction at stall {:.3}, at no-load {:.3}, η at half the no-load speed {eta_mid:.3}",
            stall.avg.m_r, stall.stick_fraction, at_nl.stick_fraction
        );
        // The reference's own error there is ~1e-3 (first order at 1000).
        assert!((nl.abs() - speed).abs() <= 0.01, "{nl}");
        assert!(
            (stall.avg.m_r.abs() - torque).abs() <= 0.003,
            "{}",
            stall.avg.m_r
        );
    }
}

/// M_R(ω_R) is continuous and non-increasing (the rigid law's is, and
/// `steady_state` relies on it), across stall and the no-load speed, for
/// the ideal and a non-ideal wave: a scan that a wrong zone at one speed
/// would break (a spurious stick zone at exactly ω_R = 0 made a 2 % jump).
#[test]
fn torque_is_continuous_and_non_increasing_in_the_speed() {
    let p = ContactParams::TABLE_I;
    for e in [exc(W, PI / 2.0), exc(0.8 * W, -PI / 3.0)] {
        let w_r = w_r_at(&p, &e, 400.0);
        let v_max = p.a * p.k() * e.omega_s() * W / p.r_w;
        let layer = Layer { ct_k: 0.3 * p.cn_k };
        let n = 400;
        let h = 2.4 * v_max / n as f64;
        let m: Vec<f64> = (0..=n)
            .map(|i| {
                // ω_R = 0 exactly at i = n/2.
                let om = h * (i as f64 - (n / 2) as f64);
                compliant::period_average(&p, &layer, &e, w_r, om)
                    .unwrap()
                    .avg
                    .m_r
            })
            .collect();
        let scale = p.mu * 400.0 * p.r_w;
        // The torque falls by at most 2μF_Rz R_w over the range: a step
        // 20× the mean slope is a jump.
        let jump = 20.0 * 2.0 * scale / n as f64;
        for (i, w) in m.windows(2).enumerate() {
            assert!(
                w[1] <= w[0] + 1e-9 * scale,
                "rises at step {i}: {} → {}",
                w[0],
                w[1]
            );
            assert!(w[0] - w[1] <= jump, "jump at step {i}: {} → {}", w[0], w[1]);
        }
    }
}

/// What the law refuses, and lift-off.
#[test]
fn errors_and_lift_off() {
    let p = ContactParams::TABLE_I;
    let e = exc(W, PI / 2.0);
    for ct_k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(compliant::period_average(&p, &Layer { ct_k }, &e, 0.0, 0.0).is_err());
    }
    let layer = Layer { ct_k: p.cn_k };
    assert!(compliant::period_average(&p, &layer, &e, f64::NAN, 0.0).is_err());
    // A standing wave (φm = 0): the crest does not travel.
    let standing = exc(0.8 * W, 0.0);
    let err = compliant::period_average(&p, &layer, &standing, 0.0, 0.0).unwrap_err();
    assert!(err.to_string().contains("standing wave"), "{err}");
    // Lifted off (ŵ_max = ŵ, 1.10ŵ): nothing, for the closed form and the
    // passages.
    for e in [exc(W, PI / 2.0), exc(0.7 * W, -1.0)] {
        let m = compliant::period_average(&p, &layer, &e, 1.2 * W, -2.0).unwrap();
        assert_eq!(m, compliant::CompliantAveraged::default());
    }
}
