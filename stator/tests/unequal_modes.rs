//! The stator as built (docs/drive.md, "The USMDrive FMU"): modes 1 % and 3 %
//! apart and every per-phase parameter different, through USMStator's model (both
//! formulations, Co-Simulation), against the closed-form steady state of
//! each phase as a driven, damped two-degree-of-freedom circuit, written
//! here from the circuit itself (not the physics' matrices):
//!
//! L q̈ + R_L q̇ + u = v_s, u = (q − α w)/C_p + R_s (q̇ − α ẇ),
//! m ẅ + d ẇ + k (1 + k_drift) w = α u,
//!
//! so with v_s = Im{V e^{jθ}}, Y = 1/C_p + jω R_s and
//! Z_m = k (1 + k_drift) − ω² m + jω d: W = α Y Q / (Z_m + α² Y) and
//! (−ω² L + jω R_L + Y − α² Y² / (Z_m + α² Y)) Q = V, I = jω Q,
//! U = Y (Q − α W); V_1 = (2 V_dc/π), V_2 = (2 V_ratio2 V_dc/π) e^{jΔ}.
use fmi2_shell::{Experiment, Logger, Model, Value};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use usm_stator::complex::C64;
use usm_stator::model::vars::Var;
use usm_stator::model::UsmStator;

const EXP: Experiment = Experiment {
    tolerance: None,
    start_time: 0.0,
    stop_time: None,
};
const F_S: f64 = 43.4e3;
const V_DC: f64 = 65.3;
const V_RATIO2: f64 = 0.9;
const K_DRIFT: f64 = 0.004;

/// One phase's values (the FMU's defaults scaled).
#[derive(Clone, Copy)]
struct Phase {
    m: f64,
    k: f64,
    d: f64,
    alpha: f64,
    c_p: f64,
    r_s: f64,
    l: f64,
    r_l: f64,
}

fn start(v: Var) -> f64 {
    v.info().start.unwrap()
}

fn phase_1() -> Phase {
    Phase {
        m: start(Var::m1),
        k: start(Var::k1),
        d: start(Var::d1),
        alpha: start(Var::alpha1),
        c_p: start(Var::C_p1),
        r_s: start(Var::R_s1),
        l: start(Var::L1),
        r_l: start(Var::R_L1),
    }
}

/// Phase 2 of a stator whose mode 2 resonates `apart` (relative) above
/// mode 1, every other per-phase value a few percent off too.
fn phase_2(apart: f64) -> Phase {
    let p = phase_1();
    let m = 1.01 * p.m;
    Phase {
        m,
        k: p.k / p.m * m * (1.0 + apart).powi(2),
        d: 1.2 * p.d,
        alpha: 0.97 * p.alpha,
        c_p: 1.02 * p.c_p,
        r_s: 1.1 * p.r_s,
        l: 0.99 * p.l,
        r_l: 1.05 * p.r_l,
    }
}

/// The closed-form steady phasors (Q, W, I, U) of one phase driven by V.
fn steady(p: &Phase, v: C64) -> [C64; 4] {
    let omega = TAU * F_S;
    let j_omega = C64::new(0.0, omega);
    let y = C64::new(1.0 / p.c_p, omega * p.r_s);
    let z_m = C64::new(p.k * (1.0 + K_DRIFT) - omega * omega * p.m, omega * p.d);
    let alpha = C64::new(p.alpha, 0.0);
    let mode = z_m + alpha * alpha * y;
    let circuit = C64::new(-omega * omega * p.l, omega * p.r_l) + y - alpha * alpha * y * y / mode;
    let q = v / circuit;
    let w = alpha * y * q / mode;
    [q, w, j_omega * q, y * (q - alpha * w)]
}

fn model(formulation: i32, p2: &Phase) -> UsmStator {
    let mut m = UsmStator::from_start_values();
    let p1 = phase_1();
    let set = |m: &mut UsmStator, v: Var, x: f64| m.set(v, Value::Real(x));
    m.set(Var::formulation, Value::Integer(formulation));
    m.set(Var::waveform, Value::Integer(2));
    for (v, x) in [
        (Var::m2, p2.m),
        (Var::k2, p2.k),
        (Var::d2, p2.d),
        (Var::alpha2, p2.alpha),
        (Var::C_p2, p2.c_p),
        (Var::R_s2, p2.r_s),
        (Var::L2, p2.l),
        (Var::R_L2, p2.r_l),
        (Var::f_s, F_S),
        (Var::V_dc, V_DC),
        (Var::phase_shift, FRAC_PI_2),
        (Var::k_drift, K_DRIFT),
        (Var::V_ratio2, V_RATIO2),
    ] {
        set(&mut m, v, x);
    }
    assert_eq!(m.vars.params().phase[0].k, p1.k * (1.0 + K_DRIFT));
    m.enter_initialization(&EXP).unwrap();
    m.exit_initialization(&EXP, &Logger::disabled()).unwrap();
    m
}

fn real(m: &mut UsmStator, v: Var) -> f64 {
    m.get(v).unwrap().as_f64()
}

/// Runs 80 ms in 1 ms steps (the slowest transient decays at about
/// 800 1/s: e^-64) and compares amplitudes, phases and (instantaneous)
/// the waveforms at the end with the closed form.
fn check(formulation: i32, apart: f64) -> f64 {
    let p2 = phase_2(apart);
    let mut m = model(formulation, &p2);
    for k in 0..80 {
        m.do_step(k as f64 * 1e-3, 1e-3, &Logger::disabled())
            .unwrap();
    }
    let amplitude = 2.0 * V_DC / PI;
    let s1 = steady(&phase_1(), C64::new(amplitude, 0.0));
    let s2 = steady(&p2, C64::polar(V_RATIO2 * amplitude, FRAC_PI_2));
    let gain = real(&mut m, Var::sensor_gain);
    let pairs = [
        (Var::w1_hat, s1[1].abs()),
        (Var::w2_hat, s2[1].abs()),
        (Var::i1_hat, s1[2].abs()),
        (Var::i2_hat, s2[2].abs()),
        (Var::u1_hat, s1[3].abs()),
        (Var::u2_hat, s2[3].abs()),
        (Var::u_sensor_hat, gain * s1[1].abs()),
    ];
    let mut worst: f64 = 0.0;
    for (v, expected) in pairs {
        let got = real(&mut m, v);
        let e = (got - expected).abs() / expected;
        assert!(
            e < 1e-9,
            "{}: {got:e} against {expected:e} ({e:e})",
            v.info().name
        );
        worst = worst.max(e);
    }
    let angles = [
        (Var::phi_m, (s2[1] * s1[1].conj()).arg()),
        (Var::phi_i1, (s1[2] * s1[3].conj()).arg()),
        (Var::phi_i2, (s2[2] * s2[3].conj()).arg()),
    ];
    for (v, expected) in angles {
        let got = real(&mut m, v);
        assert!(
            (got - expected).abs() < 1e-9,
            "{}: {got} against {expected}",
            v.info().name
        );
        worst = worst.max((got - expected).abs());
    }
    // the waveforms at θ: x = Im{X e^{jθ}}
    let theta = real(&mut m, Var::theta);
    let at = |x: C64| (x * C64::polar(1.0, theta)).im;
    let waves = [
        (Var::w1, at(s1[1]), s1[1].abs()),
        (Var::w2, at(s2[1]), s2[1].abs()),
        (Var::i1, at(s1[2]), s1[2].abs()),
        (Var::u2, at(s2[3]), s2[3].abs()),
        (Var::u_sensor, gain * at(s1[1]), gain * s1[1].abs()),
    ];
    for (v, expected, scale) in waves {
        let got = real(&mut m, v);
        let e = (got - expected).abs() / scale;
        assert!(
            e < 1e-9,
            "{}: {got:e} against {expected:e} ({e:e})",
            v.info().name
        );
        worst = worst.max(e);
    }
    let f = |p: &Phase| (p.k * (1.0 + K_DRIFT) / p.m).sqrt() / TAU;
    println!(
        "formulation {formulation}, modes {:.0} % apart (f_m1 {:.1} Hz, f_m2 {:.1} Hz) at {F_S} Hz: w1_hat {:.4e} m, w2_hat {:.4e} m, phi_m {:.2} deg, phi_i1 {:.2} deg, phi_i2 {:.2} deg; worst deviation from the closed form {worst:.1e}",
        apart * 100.0,
        f(&phase_1()),
        f(&p2),
        s1[1].abs(),
        s2[1].abs(),
        (s2[1] * s1[1].conj()).arg().to_degrees(),
        (s1[2] * s1[3].conj()).arg().to_degrees(),
        (s2[2] * s2[3].conj()).arg().to_degrees(),
    );
    worst
}

#[test]
fn the_envelope_of_an_unequal_stator_is_the_closed_form_steady_state() {
    for apart in [0.01, 0.03] {
        check(2, apart);
    }
}

#[test]
fn the_instantaneous_unequal_stator_is_the_closed_form_steady_state() {
    for apart in [0.01, 0.03] {
        check(1, apart);
    }
}

/// The modes being apart is what the test sees: mode 2's amplitude differs
/// from mode 1's well beyond the tolerance (a test that cannot fail would
/// not say so).
#[test]
fn modes_apart_move_the_amplitudes() {
    let amplitude = C64::new(2.0 * V_DC / PI, 0.0);
    let w1 = steady(&phase_1(), amplitude)[1].abs();
    for apart in [0.01, 0.03] {
        let w2 = steady(&phase_2(apart), amplitude)[1].abs();
        assert!((w2 / w1 - 1.0).abs() > 0.05, "{apart}: {w1:e} {w2:e}");
    }
}
