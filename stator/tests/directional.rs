//! USMStator's directional derivatives (docs/stator.md, "Variables": exact, as
//! USMContact's and USMDrive's) against central differences of the model's own
//! derivatives and outputs, along every state of the chosen formulation and every input,
//! in both formulations and waveforms, at a state of a run with the contact's
//! forces on and the modes unequal.
use fmi2_shell::{Experiment, Logger, Model, Value};
use usm_stator::model::vars::{Var, DERIVATIVES, INPUTS, N_STATES, STATES, STATE_NOMINALS};
use usm_stator::model::UsmStator;

const EXP: Experiment = Experiment {
    tolerance: None,
    start_time: 0.0,
    stop_time: None,
};
/// Outputs checked beside the derivatives.
const OUTPUTS: [Var; 8] = [
    Var::w1,
    Var::w2_dot,
    Var::w1_hat,
    Var::phi_m,
    Var::i2_hat,
    Var::u_sensor_hat,
    Var::phi_i1,
    Var::P_in,
];

fn model(formulation: i32, waveform: i32) -> UsmStator {
    let mut m = UsmStator::from_start_values();
    m.set(Var::formulation, Value::Integer(formulation));
    m.set(Var::waveform, Value::Integer(waveform));
    let k2 = m.get(Var::k2).unwrap().as_f64() * 1.03f64.powi(2);
    for (v, x) in [
        (Var::k2, k2),
        (Var::F_d1, 50.0),
        (Var::F_d2, -30.0),
        (Var::F_d1_sin, -120.0),
        (Var::F_d1_cos, -40.0),
        (Var::F_d2_sin, -100.0),
        (Var::F_d2_cos, -35.0),
        (Var::k_drift, 0.01),
        (Var::V_ratio2, 0.95),
    ] {
        m.set(v, Value::Real(x));
    }
    m.enter_initialization(&EXP).unwrap();
    m.exit_initialization(&EXP, &Logger::disabled()).unwrap();
    let (h, n) = if formulation == 1 {
        (1.1e-6, 37)
    } else {
        (1e-4, 20)
    };
    for k in 0..n {
        m.do_step(k as f64 * h, h, &Logger::disabled()).unwrap();
    }
    m
}

/// The derivatives and the checked outputs.
fn values(m: &mut UsmStator) -> Vec<f64> {
    let mut dx = vec![0.0; N_STATES];
    m.derivatives(&mut dx).unwrap();
    dx.extend(OUTPUTS.map(|v| m.get(v).unwrap().as_f64()));
    dx
}

fn check(formulation: i32, waveform: i32) -> f64 {
    let mut m = model(formulation, waveform);
    let unknowns: Vec<u32> = DERIVATIVES
        .iter()
        .chain(&OUTPUTS)
        .map(|v| *v as u32)
        .collect();
    let prefix = if formulation == 1 { "inst_" } else { "env_" };
    let states = STATES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.info().name.starts_with(prefix) || **v == Var::theta);
    let mut knowns: Vec<(Var, Option<usize>, f64)> = states
        .map(|(k, v)| (*v, Some(k), STATE_NOMINALS[k]))
        .collect();
    for v in INPUTS {
        let u = m.get(v).unwrap().as_f64();
        knowns.push((v, None, u.abs().max(1.0)));
    }
    let mut worst: f64 = 0.0;
    for (known, slot, scale) in knowns {
        let mut dd = vec![0.0; unknowns.len()];
        m.directional_derivative(&unknowns, &[known as u32], &[1.0], &mut dd)
            .unwrap();
        let delta = 1e-6 * scale;
        let mut x0 = vec![0.0; N_STATES];
        m.continuous_states(&mut x0).unwrap();
        let u0 = m.get(known).unwrap().as_f64();
        let mut at = |s: f64| {
            match slot {
                Some(k) => {
                    let mut x = x0.clone();
                    x[k] += s * delta;
                    m.set_continuous_states(&x);
                }
                None => m.set(known, Value::Real(u0 + s * delta)),
            }
            values(&mut m)
        };
        let (hi, lo) = (at(1.0), at(-1.0));
        match slot {
            Some(_) => m.set_continuous_states(&x0),
            None => m.set(known, Value::Real(u0)),
        }
        let fd: Vec<f64> = hi
            .iter()
            .zip(&lo)
            .map(|(a, b)| (a - b) / (2.0 * delta))
            .collect();
        // derivatives: against the column's largest balanced entry
        let balanced = |k: usize, x: f64| x * scale / STATE_NOMINALS[k];
        let big = (0..N_STATES)
            .map(|k| balanced(k, dd[k]).abs().max(balanced(k, fd[k]).abs()))
            .fold(0.0, f64::max);
        for k in 0..N_STATES {
            let e = (balanced(k, dd[k]) - balanced(k, fd[k])).abs() / big.max(1e-300);
            assert!(
                e < 1e-6,
                "formulation {formulation} waveform {waveform}: d {}/d {} = {:e}, differences {:e} ({e:e})",
                DERIVATIVES[k].info().name,
                known.info().name,
                dd[k],
                fd[k]
            );
            worst = worst.max(e);
        }
        for (o, v) in OUTPUTS.iter().enumerate() {
            let (e, f) = (dd[N_STATES + o], fd[N_STATES + o]);
            let floor = 1e-9 * hi[N_STATES + o].abs().max(1e-12) / delta;
            assert!(
                (e - f).abs() <= 1e-4 * f.abs() + floor,
                "formulation {formulation} waveform {waveform}: d {}/d {} = {e:e}, differences {f:e}",
                v.info().name,
                known.info().name
            );
        }
    }
    println!("formulation {formulation}, waveform {waveform}: derivatives within {worst:.1e} of central differences (balanced)");
    worst
}

#[test]
fn the_instantaneous_directional_derivatives_are_the_central_differences() {
    check(1, 1);
    check(1, 2);
}

#[test]
fn the_envelope_directional_derivatives_are_the_central_differences() {
    check(2, 1);
}

/// The derivatives are linear in the seed (and V_dc reaches them).
#[test]
fn the_derivatives_along_v_dc_are_linear() {
    let mut m = model(2, 1);
    let mut dd = vec![0.0; N_STATES];
    let unknowns: Vec<u32> = DERIVATIVES.iter().map(|v| *v as u32).collect();
    m.directional_derivative(&unknowns, &[Var::V_dc as u32], &[2.0], &mut dd)
        .unwrap();
    let mut one = vec![0.0; N_STATES];
    m.directional_derivative(&unknowns, &[Var::V_dc as u32], &[1.0], &mut one)
        .unwrap();
    for k in 0..N_STATES {
        assert_eq!(dd[k], 2.0 * one[k]);
    }
    assert!(one.iter().any(|x| *x != 0.0));
}
