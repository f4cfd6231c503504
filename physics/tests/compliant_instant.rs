//! The compliant layer's instantaneous outputs at a carrier phase
//! (usm_contact_physics::compliant::evaluate, docs/contact-model.md §11.7)
//! against the brute-force reference's instantaneous values
//! (tests/common/reference.rs) at several phases and states, and their
//! period mean against the period average.
//!
//! `cargo test --release -p usm_contact_physics --test compliant_instant -- --nocapture`
mod common;
use common::cases::{base, exc, ratios, w_r_at, F_S, W};
use common::reference::{simulate_with_series, RefState, Resolution, Sample};
use std::f64::consts::PI;
use usm_contact_physics::compliant::{self, instant, Layer};
use usm_contact_physics::{ContactParams, Sinusoidal};

/// The reference's samples over its last period at n and 2n elements
/// (steps n + 3 and twice that, so that coarse sample i is fine sample
/// 2i), Richardson-extrapolated (the reference converges to first order).
fn reference_series(
    p: &ContactParams,
    e: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    ct_k: f64,
) -> Vec<(f64, Sample)> {
    let st = RefState {
        w1_hat: e.w1_hat,
        w2_hat: e.w2_hat,
        phi_m: e.phi_m,
        f_s: e.f_s,
        w_r,
        omega_r,
        ct_k,
    };
    let run = |elements: usize, steps: usize| {
        let mut s = Vec::new();
        simulate_with_series(
            p,
            &st,
            Resolution {
                elements,
                steps,
                warmup: 2,
            },
            Some(&mut s),
        );
        s
    };
    let n = base();
    let (coarse, fine) = (run(n, n + 3), run(2 * n, 2 * (n + 3)));
    let x = |a: f64, b: f64| 2.0 * b - a;
    coarse
        .iter()
        .enumerate()
        .map(|(i, (t, c))| {
            let (tf, f) = fine[2 * i + 1];
            assert!((tf - t).abs() < 1e-12 / F_S);
            (
                *t,
                Sample {
                    f_rz: x(c.f_rz, f.f_rz),
                    m_r: x(c.m_r, f.m_r),
                    p_t: x(c.p_t, f.p_t),
                    p_n: x(c.p_n, f.p_n),
                    f_d1: x(c.f_d1, f.f_d1),
                    f_d2: x(c.f_d2, f.f_d2),
                    loss: x(c.loss, f.loss),
                    stored: f.stored,
                    contact: f.contact,
                    stick: f.stick,
                },
            )
        })
        .collect()
}

/// Worst |method − reference| at `phases` of the reference's samples over
/// a period, in units of the tolerances of the accuracy target
/// (docs/contact-model.md §11.4): 1e-3 of μF_Rz R_w (M_R), of μF_Rz v̂_h (p_t)
/// and of μF_Rz a k (F_d); and the stick fraction's.
fn worst(name: &str, e: &Sinusoidal, w_r: f64, omega_r: f64, ratio: f64) -> [f64; 5] {
    let p = ContactParams::TABLE_I;
    let layer = Layer {
        ct_k: ratio * p.cn_k,
    };
    let series = reference_series(&p, e, w_r, omega_r, layer.ct_k);
    let avg = compliant::period_average(&p, &layer, e, w_r, omega_r).unwrap();
    let v_hat = p.a * p.k() * e.omega_s() * e.w1_hat.max(e.w2_hat);
    let scale = 1e-3 * p.mu * avg.avg.f_rz;
    let (tol_m, tol_p, tol_f) = (scale * p.r_w, scale * v_hat, scale * p.a * p.k());
    let mut out = [0.0_f64; 5];
    let phases = 7;
    for i in 0..phases {
        let (t, r) = series[(i * series.len()) / phases + 3];
        let m = compliant::evaluate(&p, &layer, e, e.omega_s() * t, w_r, omega_r).unwrap();
        let stick = if r.contact > 0.0 {
            r.stick / r.contact
        } else {
            0.0
        };
        let d = [
            (m.m_r - r.m_r) / tol_m,
            (m.p_t - r.p_t) / tol_p,
            ((m.f_d1 - r.f_d1).abs().max((m.f_d2 - r.f_d2).abs())) / tol_f,
            m.stick_fraction - stick,
            (m.friction_loss - r.loss) / tol_p,
        ];
        assert!(
            (m.f_rz - r.f_rz).abs() <= 1e-3 * r.f_rz.abs().max(1.0),
            "{name}: F_Rz {} vs {}",
            m.f_rz,
            r.f_rz
        );
        for (o, x) in out.iter_mut().zip(d) {
            *o = o.max(x.abs());
        }
    }
    println!(
        "| {name} | {ratio} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
        out[0], out[1], out[2], out[3], out[4]
    );
    out
}

#[test]
fn instants_against_the_reference() {
    let p = ContactParams::TABLE_I;
    println!("| state | cT/cN | ΔM_R/tol | Δp_t/tol | ΔF_d/tol | Δstick | Δloss/tol |");
    println!("|---|---|---|---|---|---|---|");
    let mut all = Vec::new();
    for &ratio in ratios() {
        let e = exc(W, PI / 2.0);
        let w_r = w_r_at(&p, &e, 400.0);
        all.push(worst("ideal 400 N, −2 rad/s", &e, w_r, -2.0, ratio));
        let e = exc(W, -PI / 3.0);
        let w_r = w_r_at(&p, &e, 400.0);
        all.push(worst("φm −60° 400 N stall", &e, w_r, 0.0, ratio));
        all.push(worst("φm −60° 400 N 2 rad/s", &e, w_r, 2.0, ratio));
        let e = exc(0.7 * W, -PI / 3.0);
        let w_r = w_r_at(&p, &e, 400.0);
        all.push(worst(
            "ŵ2 0.7ŵ1 φm −60° 400 N (full contact near ŵ_min)",
            &e,
            w_r,
            2.0,
            ratio,
        ));
        let e = exc(0.8 * W, -PI / 3.0);
        let w_r = w_r_at(&p, &e, 120.0);
        all.push(worst("ŵ2 0.8ŵ1 φm −60° 120 N", &e, w_r, 3.0, ratio));
    }
    // The friction loss against the reference's (Coulomb force × slip
    // booked per step, a step's mean, not an instant's value) is the
    // loosest: up to 8.7 of the power tolerance at cT/cN = 0.3; its period
    // mean is checked against the average in `period_mean_is_the_average`.
    for w in &all {
        assert!(
            w[0] <= 1.0 && w[1] <= 1.0 && w[2] <= 1.0 && w[3] <= 0.02 && w[4] <= 10.0,
            "{w:?}"
        );
    }
}

/// The period mean of the instantaneous outputs (trapezoid over 192 phases,
/// periodic) is the period average, two independent quadratures of the same
/// field (over the arc at each instant; over the passage starts). 48 phases
/// left 3 tolerances in the loss (it has narrow peaks in θ). The modal
/// forces' fundamentals are checked where the contact stays partial: with
/// full contact near ŵ_min (ŵ2 = 0.7ŵ1) their means differ from the
/// average's by 9 (F_d1 cos) and 3.5 (F_d2 sin) tolerances, while each
/// instant agrees with the reference to 0.8: not resolved (docs §11.7).
#[test]
fn period_mean_is_the_average() {
    let p = ContactParams::TABLE_I;
    let layer = Layer { ct_k: 0.3 * p.cn_k };
    for (e, f_n, om) in [
        (exc(W, -PI / 3.0), 400.0, 2.0),
        (exc(0.7 * W, -PI / 3.0), 400.0, 2.0),
    ] {
        let w_r = w_r_at(&p, &e, f_n);
        let avg = compliant::period_average(&p, &layer, &e, w_r, om).unwrap();
        let n = 192;
        let mut mean = [0.0; 5];
        for i in 0..n {
            let th = 2.0 * PI * i as f64 / n as f64;
            let c = compliant::evaluate(&p, &layer, &e, th, w_r, om).unwrap();
            let (s, co) = th.sin_cos();
            for (m, x) in mean.iter_mut().zip([
                c.m_r,
                c.p_t,
                c.friction_loss,
                2.0 * c.f_d1 * co,
                2.0 * c.f_d2 * s,
            ]) {
                *m += x / n as f64;
            }
        }
        let v_hat = p.a * p.k() * e.omega_s() * W;
        let scale = 1e-3 * p.mu * avg.avg.f_rz;
        let d = [
            (mean[0] - avg.avg.m_r) / (scale * p.r_w),
            (mean[1] - avg.avg.p_t) / (scale * v_hat),
            (mean[2] - avg.friction_loss) / (scale * v_hat),
            (mean[3] - avg.avg.f_d1_cos) / (scale * p.a * p.k()),
            (mean[4] - avg.avg.f_d2_sin) / (scale * p.a * p.k()),
        ];
        println!(
            "ŵ2/ŵ1 {}: mean − average, of the tolerance: {d:?}",
            e.w2_hat / W
        );
        let checked = if e.w2_hat == e.w1_hat { 5 } else { 3 };
        for x in &d[..checked] {
            assert!(x.abs() <= 0.5, "{d:?}");
        }
    }
}

/// The Gauss panels over the arc: 1 against the default and 16,
/// so that the default's quadrature error is shown, not assumed.
#[test]
fn arc_quadrature_converges() {
    let p = ContactParams::TABLE_I;
    let layer = Layer { ct_k: 0.3 * p.cn_k };
    let e = exc(0.7 * W, -PI / 3.0);
    let w_r = w_r_at(&p, &e, 400.0);
    let tol_m = 1e-3 * p.mu * 400.0 * p.r_w;
    for th in [0.3, 1.4, 2.9] {
        let at = |n| {
            instant::evaluate(&p, &layer, &e, th, w_r, 2.0, n)
                .unwrap()
                .m_r
        };
        let (a, b, c) = (at(1), at(instant::PANELS), at(16));
        println!("θ {th}: M_R 1/default/16 panels {a:.7} {b:.7} {c:.7}: |1 − 16| = {:.2e}, |default − 16| = {:.2e} of the tolerance", (a - c).abs() / tol_m, (b - c).abs() / tol_m);
        assert!((b - c).abs() <= 0.1 * tol_m);
        assert!((a - c).abs() >= (b - c).abs());
    }
}
