//! Where the step floor of the resolved carrier ripple lies: from a state of
//! the non-ideal start-up (φm = −60°, F_N = 400 N, M_L = 0.5 N·m, tolerance
//! 1e-4), one ROS34PW2 step of h = T/N (T the carrier period) from every
//! phase of a period, with the exact Jacobian at the step's start: the
//! error estimate in tolerance units (the controller's norm) per component,
//! its maximum over the period and its mean. A controller that knew the
//! period could take the smallest N whose maximum is ≤ 1 with no rejection.
//!
//! cargo run --release --example ripple_floor -- [--at 0.1]
use fmi2_shell::{Experiment, Instance, Interface, Logger, Value};
use usm_contact::model::vars::{state, Var};
use usm_contact::model::UsmContact;
use usm_contact::solver::{ros34pw2, Rhs};

#[derive(clap::Parser)]
struct Args {
    /// Simulated time before the probe, s.
    #[arg(long, default_value_t = 0.1)]
    at: f64,
    #[arg(long, default_value_t = 1e-4)]
    tol: f64,
}

fn main() {
    let a = <Args as clap::Parser>::parse();
    let mut inst = Instance::<UsmContact>::new(Interface::CoSimulation, Logger::disabled());
    for (v, x) in [
        (Var::F_N, 400.0),
        (Var::M_L, 0.5),
        (Var::phi_m, (-60.0f64).to_radians()),
    ] {
        inst.set(&[v.vr()], &[Value::Real(x)]).unwrap();
    }
    inst.setup_experiment(Experiment {
        tolerance: Some(a.tol),
        start_time: 0.0,
        stop_time: None,
    })
    .unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let n = (a.at / 1e-3).round() as u64;
    for i in 0..n {
        inst.do_step(i as f64 * 1e-3, 1e-3).unwrap();
    }
    let m = inst.model();
    let t0 = m.vars.time;
    let period = 1.0 / m.vars.inputs.f_s;
    let law = m.vars.phase_law();
    let nominal = m.vars.rotor_nominals();
    let atol = m.solver.atol();
    let rtol = m.solver.rtol();
    println!("t0 = {t0} s, omega_R = {}", m.vars.x[state::omega_R]);
    println!("N,max_err,mean_err,max_w_R,max_w_R_dot,max_omega_R");
    for steps in [6u32, 8, 10, 12, 14, 16, 18, 20, 24, 32] {
        let h = period / f64::from(steps);
        let (mut max, mut mean, mut comp) = (0.0f64, 0.0, [0.0f64; 3]);
        let probes = 200;
        // Integrate along the period with tight steps for the states, and
        // probe a step of h from each.
        let mut x = m.vars.rotor_states();
        let mut rj = m.vars.course(law);
        let mut plain = m.vars.course(law);
        let mut f = |t: f64, x: &[f64; 3]| plain.f(t, x);
        for k in 0..probes {
            let t = t0 + period * f64::from(k) / f64::from(probes);
            let f0 = f(t, &x);
            let jac = rj.jacobian(t, &x).unwrap();
            let r = ros34pw2::step(&mut f, t, &x, &f0, h, &jac, &nominal).unwrap();
            let mut s = 0.0;
            for i in 0..3 {
                let sc = atol[i] + rtol * x[i].abs().max(r.x1[i].abs());
                let e = (r.err[i] / sc).abs();
                comp[i] = comp[i].max(e);
                s += e * e;
            }
            let e = (s / 3.0).sqrt();
            max = max.max(e);
            mean += e / f64::from(probes);
            // Advance the probe point by period/probes in small steps.
            let hs = period / f64::from(probes) / 4.0;
            for q in 0..4 {
                let tq = t + hs * f64::from(q);
                let fq = f(tq, &x);
                let jq = rj.jacobian(tq, &x).unwrap();
                x = ros34pw2::step(&mut f, tq, &x, &fq, hs, &jq, &nominal)
                    .unwrap()
                    .x1;
            }
        }
        println!(
            "{steps},{max:.3},{mean:.3},{:.3},{:.3},{:.3}",
            comp[0], comp[1], comp[2]
        );
    }
}
