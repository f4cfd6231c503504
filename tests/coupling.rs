//! The coupling interface of the contact model inside the generic shell:
//! the envelope outputs against brute-force Fourier coefficients and the
//! averaged power identity, and the Co-Simulation output derivatives
//! against differences of the model's own trajectory.
use fmi2_shell::sensitivity::output_derivatives;
use fmi2_shell::{Experiment, Instance, Interface, Logger, Model, Value};
use std::f64::consts::PI;
use usm_contact::model::vars::{input, Var};
use usm_contact::model::UsmContact;
use usm_contact::physics::{self, Sinusoidal};

type Inst = Instance<UsmContact>;

/// A Co-Simulation instance initialised with `values`, solver tolerance 1e-8
/// (so that differences of its trajectory over 1e-8 s stay above its noise).
fn cs(values: &[(Var, f64)]) -> Inst {
    let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
    let exp = Experiment {
        tolerance: Some(1e-8),
        start_time: 0.0,
        stop_time: None,
    };
    assert_eq!(i.setup_experiment(exp), Ok(()));
    for &(v, x) in values {
        let value = match v {
            Var::excitation | Var::contact_mode => Value::Integer(x as i32),
            Var::equilibrium_start => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        };
        assert_eq!(i.set(&[v.vr()], &[value]), Ok(()), "{}", v.info().name);
    }
    assert_eq!(i.enter_initialization_mode(), Ok(()));
    assert_eq!(i.exit_initialization_mode(), Ok(()));
    i
}

fn copy(i: &Inst) -> Inst {
    let mut j = Inst::new(Interface::CoSimulation, Logger::disabled());
    assert_eq!(j.restore(&i.snapshot()), Ok(()));
    j
}

fn get(i: &mut Inst, v: Var) -> f64 {
    let mut out = [0.0];
    let r = i.get(&[v.vr()], &mut out, |_, value| Ok(value.as_f64()));
    assert_eq!(r, Ok(()), "{}", v.info().name);
    out[0]
}

/// Waves and rotor states: non-ideal, unequal amplitudes, ideal.
const WAVES: [(f64, f64, f64); 3] = [
    (-PI / 3.0, 0.98e-6, 0.98e-6),
    (-1.2, 0.98e-6, 0.6e-6),
    (-PI / 2.0, 0.98e-6, 0.98e-6),
];

fn averaged(phi_m: f64, w2_hat: f64, w_r: f64, omega: f64) -> Inst {
    cs(&[
        (Var::contact_mode, 2.0),
        (Var::phi_m, phi_m),
        (Var::w2_hat, w2_hat),
        (Var::equilibrium_start, 0.0),
        (Var::w_R, w_r),
        (Var::omega_R, omega),
    ])
}

#[test]
fn envelope_keeps_the_averaged_power_identity_to_rounding() {
    for (phi_m, w1_hat, w2_hat) in WAVES {
        for (w_r, omega) in [(-0.3e-6, 2.0), (0.2e-6, -1.0), (-0.7e-6, 6.0)] {
            let mut i = averaged(phi_m, w2_hat, w_r, omega);
            let ws = 2.0 * PI * get(&mut i, Var::f_s);
            let (c1, c2) = (get(&mut i, Var::F_d1_cos), get(&mut i, Var::F_d2_cos));
            let p = get(&mut i, Var::p_n) + get(&mut i, Var::p_t);
            let lhs = 0.5 * ws * (w1_hat * c1 + w2_hat * c2);
            let scale = 0.5 * ws * (w1_hat * c1.abs() + w2_hat * c2.abs()) + p.abs();
            assert!(
                (lhs + p).abs() <= 1e-12 * scale,
                "phi_m {phi_m}, w_R {w_r}: 0.5 w_s (w1 F_d1_cos + w2 F_d2_cos) = {lhs} vs -<p_n + p_t> = {}",
                -p
            );
        }
    }
}

#[test]
fn envelope_is_the_fundamental_in_each_modes_own_phase() {
    let contact = physics::ContactParams::TABLE_I;
    for (phi_m, w1_hat, w2_hat) in WAVES {
        let (w_r, omega) = (-0.3e-6, 2.0);
        let exc = Sinusoidal {
            w1_hat,
            w2_hat,
            phi_m,
            f_s: 45e3,
        };
        // Brute force over one carrier period: midpoints in θ.
        let n = 20_000;
        let mut want = [0.0; 4];
        let mut peak: f64 = 0.0;
        for k in 0..n {
            let th = 2.0 * PI * (k as f64 + 0.5) / n as f64;
            let c = physics::evaluate(&contact, &exc.carrier().at_phase(th), w_r, omega);
            let th2 = th + phi_m;
            for (slot, x) in want.iter_mut().zip([
                c.f_d1 * th.sin(),
                c.f_d1 * th.cos(),
                c.f_d2 * th2.sin(),
                c.f_d2 * th2.cos(),
            ]) {
                *slot += 2.0 * x / n as f64;
            }
            peak = peak.max(c.f_d1.abs()).max(c.f_d2.abs());
        }
        let mut i = averaged(phi_m, w2_hat, w_r, omega);
        let got =
            [Var::F_d1_sin, Var::F_d1_cos, Var::F_d2_sin, Var::F_d2_cos].map(|v| get(&mut i, v));
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g - w).abs() <= 1e-6 * peak,
                "phi_m {phi_m}: {got:?} vs {want:?}"
            );
        }
        // The same envelope read with the instantaneous contact.
        let mut j = cs(&[
            (Var::phi_m, phi_m),
            (Var::w2_hat, w2_hat),
            (Var::equilibrium_start, 0.0),
            (Var::w_R, w_r),
            (Var::omega_R, omega),
        ]);
        let inst =
            [Var::F_d1_sin, Var::F_d1_cos, Var::F_d2_sin, Var::F_d2_cos].map(|v| get(&mut j, v));
        assert_eq!(inst, got);
    }
}

/// The first and second output derivatives (fmi2GetRealOutputDerivatives)
/// at t0 + δ against central differences of the trajectory through t0,
/// t0 + δ, t0 + 2δ (two CS steps of δ; errors O(δ²)). `rel` is relative to
/// the derivative; the floor, 1e-6 of the output turning at the carrier's
/// rate (or its square), lies above the solver's noise in an output that is
/// constant in time.
fn rates_match_the_trajectory(mut i: Inst, outputs: &[Var], t0: f64, delta: f64, rel: [f64; 2]) {
    let values = |i: &mut Inst| -> Vec<f64> { outputs.iter().map(|&v| get(i, v)).collect() };
    let ym = values(&mut i);
    assert_eq!(i.do_step(t0, delta), Ok(()));
    let yc = values(&mut i);
    let d: Vec<[f64; 2]> = outputs
        .iter()
        .map(|&v| {
            let mut m = i.model().clone();
            // through the shell, which answers a state's (ω_R's) from its derivative
            [1, 2].map(|n| {
                let mut d = [f64::NAN];
                let asked = output_derivatives(&mut m, &[v as u32], &[n], &mut d);
                asked.map_or(f64::NAN, |()| d[0])
            })
        })
        .collect();
    assert_eq!(i.do_step(t0 + delta, delta), Ok(()));
    let yp = values(&mut i);
    let ws = 2.0 * PI * 45e3;
    for (k, v) in outputs.iter().enumerate() {
        let fd = [
            (yp[k] - ym[k]) / (2.0 * delta),
            (yp[k] - 2.0 * yc[k] + ym[k]) / (delta * delta),
        ];
        for n in 0..2 {
            let floor = 1e-6 * yc[k].abs() * ws.powi(n as i32 + 1);
            let tol = rel[n] * d[k][n].abs().max(fd[n].abs()) + floor;
            assert!(
                (d[k][n] - fd[n]).abs() <= tol,
                "{}: output derivative of order {} = {} vs trajectory difference {} (value {})",
                v.info().name,
                n + 1,
                d[k][n],
                fd[n],
                yc[k]
            );
        }
    }
}

fn run(mut i: Inst, t_end: f64) -> (Inst, f64) {
    let h = 1e-5;
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        assert_eq!(i.do_step(k as f64 * h, h), Ok(()));
    }
    (i, n as f64 * h)
}

const OUTPUTS: [Var; 6] = [
    Var::omega_R,
    Var::M_R,
    Var::F_Rz,
    Var::p_t,
    Var::F_d1,
    Var::F_d2,
];

#[test]
fn output_derivatives_follow_the_trajectory_non_ideal_instantaneous() {
    let (i, t) = run(cs(&[(Var::phi_m, -PI / 3.0), (Var::M_L, 0.3)]), 1e-3);
    rates_match_the_trajectory(copy(&i), &OUTPUTS, t, 2e-9, [1e-4, 1e-2]);
    rates_match_the_trajectory(i, &OUTPUTS, t, 2e-8, [1e-3, 1e-3]);
}

#[test]
fn output_derivatives_follow_the_trajectory_period_averaged() {
    let (i, t) = run(
        cs(&[
            (Var::phi_m, -1.2),
            (Var::w2_hat, 0.6e-6),
            (Var::contact_mode, 2.0),
            (Var::M_L, 0.2),
        ]),
        1e-3,
    );
    let mut outs = OUTPUTS.to_vec();
    outs.extend([Var::F_d1_sin, Var::F_d1_cos, Var::F_d2_sin, Var::F_d2_cos]);
    // Second differences of the trajectory cannot check the second order
    // here: the period average's quadrature (1e-10 relative) is noise over 1e-8 s.
    rates_match_the_trajectory(i, &outs, t, 2e-9, [1e-4, f64::MAX]);
}

#[test]
fn output_derivatives_include_the_input_derivatives() {
    // Modal inputs of a wave at 45 kHz, with their first and second derivatives.
    let (w, ws, th) = (0.98e-6, 2.0 * PI * 45e3, 0.7);
    let modal = |ph: f64| {
        let (s, c) = (th + ph).sin_cos();
        [w * s, w * ws * c, -w * ws * ws * s, -w * ws * ws * ws * c]
    };
    let (m1, m2) = (modal(0.0), modal(-PI / 2.0));
    let mut i = cs(&[
        (Var::excitation, 2.0),
        (Var::w1, m1[0]),
        (Var::w2, m2[0]),
        (Var::w1_dot, m1[1]),
        (Var::w2_dot, m2[1]),
        (Var::M_L, 0.3),
    ]);
    let m = i.model_mut();
    for (v, d) in [
        (Var::w1, &m1[1..3]),
        (Var::w2, &m2[1..3]),
        (Var::w1_dot, &m1[2..4]),
        (Var::w2_dot, &m2[2..4]),
    ] {
        m.set_input_derivative(v, 1, d[0]);
        m.set_input_derivative(v, 2, d[1]);
    }
    // First order only: the quadratic inputs leave the wave's amplitude off
    // by (ω_s t)⁴/8, whose fourth derivative spoils a second difference of
    // the trajectory at this scale (the second order is checked above).
    rates_match_the_trajectory(i, &OUTPUTS, 0.0, 2e-9, [1e-4, f64::MAX]);
}

#[test]
fn a_set_real_resets_only_that_inputs_derivatives() {
    let mut i = cs(&[(Var::excitation, 2.0)]);
    i.model_mut().set_input_derivative(Var::w1, 1, 3.0);
    i.model_mut().set_input_derivative(Var::w2, 2, 5.0);
    assert_eq!(i.set(&[Var::w1.vr()], &[Value::Real(1e-7)]), Ok(()));
    let r = i.model().vars.rates;
    assert_eq!(
        (r.d[input::w1], r.d[input::w2], r.active),
        ([0.0; 2], [0.0, 5.0], true)
    );
    assert_eq!(i.set(&[Var::w2.vr()], &[Value::Real(1e-7)]), Ok(()));
    assert!(!i.model().vars.rates.active);
}

#[test]
fn exact_output_derivatives_follow_the_sinusoidal_inputs_derivatives() {
    // ŵ1, ŵ2, φm and f_s all changing over the step, non-ideal wave.
    let (i, t) = run(
        cs(&[(Var::phi_m, -1.1), (Var::w2_hat, 0.8e-6), (Var::M_L, 0.3)]),
        5e-4,
    );
    let mut i = i;
    let m = i.model_mut();
    for (v, d1, d2) in [
        (Var::w1_hat, 2e-2, -3e2),
        (Var::w2_hat, -1e-2, 5e2),
        (Var::phi_m, 3e4, 1e8),
        (Var::f_s, -3e6, 2e9),
    ] {
        m.set_input_derivative(v, 1, d1);
        m.set_input_derivative(v, 2, d2);
    }
    rates_match_the_trajectory(i, &OUTPUTS, t, 2e-9, [1e-4, f64::MAX]);
}
