//! The brute-force reference of the compliant layer (tests/common/reference.rs,
//! docs/contact-model.md §11) checked on its own: convergence as elements and
//! steps are refined, the energy balance over a period, periodicity, and the
//! rigid limit c_T → ∞ against the rigid law's `period_average`.
//!
//! The default run is short (coarser in debug builds); the long convergence
//! study and the figures of docs/contact-model.md §11.5 are `#[ignore]`d:
//! `cargo test --release -p usm_contact_physics --test compliant_reference -- --ignored --nocapture`
mod common;
use common::reference::{simulate, simulate_with_series, RefAverages, RefState, Resolution};
use std::f64::consts::PI;
use usm_contact_physics::{
    axial_equilibrium, period_average, ContactParams, Excitation, Sinusoidal,
};

const W: f64 = 0.98e-6;
const F_S: f64 = 45e3;

/// Elements = steps per period of the default runs: 1000 in release, 600 in debug.
fn base() -> usize {
    if cfg!(debug_assertions) {
        600
    } else {
        1000
    }
}

fn res(n: usize) -> Resolution {
    Resolution {
        elements: n,
        // Not a multiple of the elements: at ω_R = 0 the elements would all
        // sample the same phases of their (identical) histories.
        steps: n + 3,
        warmup: 2,
    }
}

/// A state with w_R at the axial equilibrium for F_N.
fn state(p: &ContactParams, exc: Sinusoidal, f_n: f64, omega_r: f64, ct_ratio: f64) -> RefState {
    let w_r = axial_equilibrium(p, &Excitation::Sinusoidal(exc), f_n).unwrap();
    RefState {
        w1_hat: exc.w1_hat,
        w2_hat: exc.w2_hat,
        phi_m: exc.phi_m,
        f_s: exc.f_s,
        w_r,
        omega_r,
        ct_k: ct_ratio * p.cn_k,
    }
}

fn ideal() -> Sinusoidal {
    Sinusoidal {
        w1_hat: W,
        w2_hat: W,
        phi_m: PI / 2.0,
        f_s: F_S,
    }
}

fn non_ideal() -> Sinusoidal {
    Sinusoidal {
        w1_hat: W,
        w2_hat: 0.7 * W,
        phi_m: -PI / 3.0,
        f_s: F_S,
    }
}

/// The tolerance scales of the accuracy target (docs/contact-model.md §11.4):
/// μ F_Rz R_w (torque) and μ F_Rz v̂_h (power).
fn scales(p: &ContactParams, a: &RefAverages, exc: &Sinusoidal) -> (f64, f64) {
    let v_hat = p.a * p.k() * exc.omega_s() * exc.w1_hat.max(exc.w2_hat);
    (p.mu * a.f_rz * p.r_w, p.mu * a.f_rz * v_hat)
}

/// p_t − M_R ω_R − loss − ΔE/T: what the period's energy balance leaves.
fn balance(a: &RefAverages, st: &RefState) -> f64 {
    a.p_t - a.m_r * st.omega_r - a.loss - a.stored_change * st.f_s
}

#[test]
fn rigid_limit_recovers_the_rigid_period_average() {
    let p = ContactParams::TABLE_I;
    for (exc, omega_r) in [(ideal(), -3.0), (ideal(), -6.5), (non_ideal(), 2.0)] {
        let st = state(&p, exc, 400.0, omega_r, 1e5);
        let a = simulate(&p, &st, res(base()));
        let r = period_average(&p, &exc, st.w_r, st.omega_r);
        let (tm, tp) = scales(&p, &a, &exc);
        let f = 2.0 * PI * p.n * p.cn_k * W;
        println!(
            "ω_R {omega_r}: M_R {} vs {}, p_t {} vs {}",
            a.m_r, r.m_r, a.p_t, r.p_t
        );
        // The rigid law's averages within the reference's own resolution
        // (~5e-4 of the scales at 1000 elements, first order).
        let tol = 2.0e-3 * 1000.0 / base() as f64;
        assert!(
            (a.m_r - r.m_r).abs() <= tol * tm,
            "M_R {} vs {}",
            a.m_r,
            r.m_r
        );
        assert!(
            (a.p_t - r.p_t).abs() <= tol * tp,
            "p_t {} vs {}",
            a.p_t,
            r.p_t
        );
        assert!(
            (a.f_rz - r.f_rz).abs() <= 1e-5 * f,
            "F_Rz {} vs {}",
            a.f_rz,
            r.f_rz
        );
        for (x, y) in [
            (a.f_d1_cos, r.f_d1_cos),
            (a.f_d1_sin, r.f_d1_sin),
            (a.f_d2_cos, r.f_d2_cos),
            (a.f_d2_sin, r.f_d2_sin),
        ] {
            assert!((x - y).abs() <= tol * f, "F_d {x} vs {y}");
        }
        assert!(
            a.stick_fraction < 0.01,
            "stick fraction {}",
            a.stick_fraction
        );
    }
}

#[test]
fn converges_as_elements_and_steps_are_refined() {
    let p = ContactParams::TABLE_I;
    let n = base() / 2;
    for (exc, omega_r, ratio) in [(ideal(), -3.0, 0.3), (non_ideal(), 2.0, 1.0)] {
        let st = state(&p, exc, 400.0, omega_r, ratio);
        let coarse = simulate(&p, &st, res(n));
        let fine = simulate(&p, &st, res(2 * n));
        let (tm, tp) = scales(&p, &fine, &exc);
        let (dm, dp) = ((coarse.m_r - fine.m_r) / tm, (coarse.p_t - fine.p_t) / tp);
        println!(
            "n = {n} → {}: ΔM_R/tol_M {dm:.2e}, Δp_t/tol_P {dp:.2e}",
            2 * n
        );
        // The difference of two resolutions, a bound on the coarse one's
        // error for a first-order scheme: well inside the target's 1e-3.
        assert!(dm.abs() <= 5e-4 && dp.abs() <= 5e-4, "{dm:e} {dp:e}");
        // The field is periodic: the last two periods agree.
        assert!(fine.m_r_period_change.abs() <= 1e-5 * tm);
    }
}

#[test]
fn energy_balance_closes_over_a_period() {
    let p = ContactParams::TABLE_I;
    let n = base() / 2;
    for (exc, omega_r, ratio) in [
        (ideal(), -3.0, 1.0),
        (ideal(), -1.0, 0.1),
        (non_ideal(), 2.0, 0.3),
    ] {
        let st = state(&p, exc, 400.0, omega_r, ratio);
        let coarse = simulate(&p, &st, res(n));
        let fine = simulate(&p, &st, res(2 * n));
        let (_, tp) = scales(&p, &fine, &exc);
        let (bc, bf) = (balance(&coarse, &st), balance(&fine, &st));
        println!(
            "balance/(μF_Rz v̂_h): {:.2e} → {:.2e} (loss {} W, ΔE·f_s {:.1e} W)",
            bc / tp,
            bf / tp,
            fine.loss,
            fine.stored_change * st.f_s
        );
        // Closed at both resolutions to a few 1e-6 of μ F_Rz v̂_h (the loss
        // booked with the step-end pressure instead of the step's mean left
        // 7e-4 here at 1000: the balance sees the scheme's errors).
        assert!(
            bf.abs() <= 2e-5 * tp && bc.abs() <= 2e-5 * tp,
            "{bc} → {bf}"
        );
        // Periodic: the stored energy returns to its value (to the sampling of
        // the elements' positions).
        assert!(fine.loss > 0.0 && fine.stored_change.abs() * st.f_s <= 1e-5 * fine.loss);
    }
}

/// The long convergence study: N = elements = steps per period from 250 to
/// 8000, ideal wave at cT/cN = 0.3 and the non-ideal state at 1.
#[test]
#[ignore]
fn convergence_study() {
    let p = ContactParams::TABLE_I;
    for (exc, omega_r, ratio) in [(ideal(), -3.0, 0.3), (non_ideal(), 2.0, 1.0)] {
        let st = state(&p, exc, 400.0, omega_r, ratio);
        let mut prev: Option<RefAverages> = None;
        for n in [250, 500, 1000, 2000, 4000, 8000] {
            let a = simulate(&p, &st, res(n));
            let (tm, tp) = scales(&p, &a, &exc);
            let d = prev.map(|b| ((b.m_r - a.m_r) / tm, (b.p_t - a.p_t) / tp));
            println!(
                "N {n:5}: M_R {:.7} p_t {:.6} loss {:.6} stick {:.4} balance/(μF_Rz v̂_h) {:.1e} Δ(M_R, p_t)/(μF_Rz R_w, μF_Rz v̂_h) {:?}",
                a.m_r, a.p_t, a.loss, a.stick_fraction, balance(&a, &st) / tp, d
            );
            prev = Some(a);
        }
    }
}

/// Speed ratio: the ω_R (rad/s) at which ⟨M_R⟩ = target, by the Illinois method.
fn speed_for_torque(p: &ContactParams, ratio: f64, target: f64, n: usize) -> f64 {
    let m = |om: f64| simulate(p, &state(p, ideal(), 400.0, om, ratio), res(n)).m_r - target;
    let (mut a, mut b) = (-7.2, 0.0);
    let (mut fa, mut fb) = (m(a), m(b));
    let mut side = 0;
    for _ in 0..40 {
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = m(c);
        if (b - a).abs() < 1e-4 || fc == 0.0 {
            return c;
        }
        if fc.signum() == fb.signum() {
            b = c;
            fb = fc;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            a = c;
            fa = fc;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    0.5 * (a + b)
}

/// The expected figures (docs/contact-model.md §11.5) for the ideal wave at
/// 400 N (φm = +90°, so the rotor turns negative): no-load speed and stall torque
/// for cT/cN = ∞ (1e5), 1, 0.3, 0.1.
#[test]
#[ignore]
fn issue_figures() {
    let p = ContactParams::TABLE_I;
    for ratio in [1e5, 1.0, 0.3, 0.1] {
        let stall = simulate(&p, &state(&p, ideal(), 400.0, 0.0, ratio), res(2000));
        let no_load = speed_for_torque(&p, ratio, 0.0, 1000);
        println!(
            "cT/cN {ratio}: no-load speed {no_load:.3} rad/s, stall torque {:.4} N·m, stick fraction at stall {:.3}",
            stall.m_r, stall.stick_fraction
        );
    }
}

/// The rigid law's period average folds the period about an extremum t_a of
/// ŵ² (docs §7): the reflection t → 2t_a − t with x → −x maps the contact
/// onto itself, so M_R(2t_a − t) = M_R(t). It runs every element's passage
/// backwards, and stick/slip is not invariant under that: with a compliant
/// layer M_R(t) is not even about t_a, and the fold would be wrong. (The
/// half-period symmetry M_R(t + T_s/2) = M_R(t) holds for both.)
#[test]
fn the_mirror_fold_holds_for_the_rigid_law_only() {
    let p = ContactParams::TABLE_I;
    let e = non_ideal();
    let (a1, a2) = (e.w1_hat * e.w1_hat, e.w2_hat * e.w2_hat);
    let (zr, zi) = (a1 + a2 * (2.0 * e.phi_m).cos(), a2 * (2.0 * e.phi_m).sin());
    // ŵ² = A − ½|Z| cos(2ω_s t + γ): an extremum at 2ω_s t_a + γ = 0.
    let t_a = -zi.atan2(zr) / (2.0 * e.omega_s());
    let n = base() / 2;
    let mut odd = Vec::new();
    for ratio in [1e5, 1.0] {
        let st = state(&p, e, 400.0, 2.0, ratio);
        let mut series = Vec::new();
        let a = simulate_with_series(&p, &st, res(n), Some(&mut series));
        // M_R at t and at 2 t_a − t, by linear interpolation on the samples
        // (the series covers one period; M_R has period T_s/2).
        let period = 1.0 / F_S;
        let (t0, dt) = (series[0].0, series[1].0 - series[0].0);
        let at = |t: f64| {
            let x = (t - t0).rem_euclid(period) / dt;
            let i = x.floor() as usize % series.len();
            let j = (i + 1) % series.len();
            let f = x - x.floor();
            (1.0 - f) * series[i].1.m_r + f * series[j].1.m_r
        };
        let worst = (0..200)
            .map(|i| {
                let t = t_a + period * i as f64 / 200.0;
                (at(t) - at(2.0 * t_a - t)).abs()
            })
            .fold(0.0, f64::max);
        let half = (0..200)
            .map(|i| {
                let t = t_a + period * i as f64 / 200.0;
                (at(t) - at(t + 0.5 * period)).abs()
            })
            .fold(0.0, f64::max);
        let scale = p.mu * a.f_rz * p.r_w;
        println!(
            "cT/cN {ratio:e}: max |M_R(t) − M_R(2t_a − t)| = {:.2e}, max |M_R(t) − M_R(t + T/2)| = {:.2e} of μF_Rz R_w",
            worst / scale,
            half / scale
        );
        odd.push((worst / scale, half / scale));
    }
    // Rigid: even about t_a to the reference's sampling; compliant: not.
    assert!(odd[0].0 < 0.02 && odd[0].1 < 0.02, "{odd:?}");
    assert!(odd[1].1 < 0.02, "{odd:?}");
    assert!(odd[1].0 > 5.0 * odd[0].0.max(0.01), "{odd:?}");
}
