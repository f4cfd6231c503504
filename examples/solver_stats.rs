//! Where the Co-Simulation time goes: runs the bench cases on an `Instance`
//! (the rlib, not the C API) and prints the solver's work counters per
//! simulated second, plus the average cost of one right-hand side.
//!
//! cargo run --release --example solver_stats [-- STOP_SECONDS]
use std::time::Instant;

use usm_contact::fmi::instance::{Instance, Interface};
use usm_contact::fmi::logger::Logger;
use usm_contact::fmi::model::Value;
use usm_contact::fmi::vars::Var;
use usm_contact::physics;

fn main() {
    let stop: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("STOP_SECONDS"))
        .unwrap_or(0.1);
    let step: f64 = std::env::var("USM_STEP")
        .ok()
        .map(|s| s.parse().expect("USM_STEP"))
        .unwrap_or(1e-3);
    // USM_TOL: the tolerance given to fmi2SetupExperiment (none: the FMU's default)
    let tol: Option<f64> = std::env::var("USM_TOL")
        .ok()
        .map(|s| s.parse().expect("USM_TOL"));
    println!("case,stop,wall_s,rtf,steps,rejected,rhs_evals,jacobians,rhs_per_sim_s,steps_per_sim_s,ns_per_rhs,w_R_end,w_R_dot_end,omega_R_end");
    for (name, phi_deg, mode) in [
        ("ideal", -90.0f64, 1),
        ("nonideal", -60.0, 1),
        ("averaged", -60.0, 2),
    ] {
        let mut inst = Instance::new(Interface::CoSimulation, Logger::disabled());
        let set = |inst: &mut Instance, v: Var, x: Value| {
            inst.set(&[v.vr()], &[x])
                .unwrap_or_else(|e| panic!("{e:?}"))
        };
        set(&mut inst, Var::contact_mode, Value::Integer(mode));
        set(&mut inst, Var::F_N, Value::Real(400.0));
        set(&mut inst, Var::M_L, Value::Real(0.5));
        set(&mut inst, Var::phi_m, Value::Real(phi_deg.to_radians()));
        inst.setup_experiment(tol, 0.0, Some(stop)).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        if let Ok(v) = std::env::var("USM_NOM_WDOT") {
            // experiment: another nominal (so atol) for w_R_dot
            let mut nom = inst.s.model.nominals();
            nom[1] = v.parse().expect("USM_NOM_WDOT");
            let rtol = inst.s.solver.rtol();
            inst.s.solver = usm_contact::solver::Integrator::new(rtol, nom);
        }
        let n = (stop / step).round() as u64;
        let t0 = Instant::now();
        for i in 0..n {
            if let Err(e) = inst.do_step(i as f64 * step, step) {
                let s = inst.s.solver.stats();
                println!("{name}: do_step({}, {step}) failed: {e:?}; stats {s:?}, proposed h {:?}, x {:?}", i as f64 * step, inst.s.solver.step_size(), inst.s.model.x);
                std::process::exit(1);
            }
        }
        let wall = t0.elapsed().as_secs_f64();
        let x_end = inst.s.model.x;
        if std::env::var("USM_RIPPLE").is_ok() {
            // ripple of the states over two carrier periods at the end, sampled at 0.25 us
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            let mut t = n as f64 * step;
            for _ in 0..178 {
                inst.do_step(t, 0.25e-6).unwrap();
                t += 0.25e-6;
                for k in 0..3 {
                    lo[k] = lo[k].min(inst.s.model.x[k]);
                    hi[k] = hi[k].max(inst.s.model.x[k]);
                }
            }
            let nom = inst.s.model.nominals();
            let at = inst.s.solver.atol();
            for k in 0..3 {
                eprintln!("{name}: state {k}: peak-to-peak ripple {:.3e} (nominal {:e}, atol {:e}, mean {:.3e})", hi[k] - lo[k], nom[k], at[k], 0.5 * (hi[k] + lo[k]));
            }
        }
        let s = inst.s.solver.stats();
        // cost of one rhs at the final state, measured alone
        let m = &inst.s.model;
        let reps = if mode == 2 { 2_000 } else { 200_000 };
        let t1 = Instant::now();
        let mut acc = 0.0;
        for k in 0..reps {
            let d = m.rhs()(k as f64 * 1.1e-7, &m.x);
            acc += d[2];
        }
        let ns = t1.elapsed().as_secs_f64() / reps as f64 * 1e9;
        std::hint::black_box(acc);
        println!(
            "{name},{stop},{wall:.4},{:.2},{},{},{},{},{:.0},{:.0},{ns:.0},{:.9e},{:.4e},{:.9}",
            stop / wall,
            s.steps,
            s.rejected,
            s.rhs_evals,
            s.jacobians,
            s.rhs_evals as f64 / stop,
            s.steps as f64 / stop,
            x_end[0],
            x_end[1],
            x_end[2],
        );
    }
    // one period average at the rated non-ideal point: how many contact evaluations
    let p = physics::ContactParams::TABLE_I;
    let exc = physics::Sinusoidal {
        w1_hat: 0.98e-6,
        w2_hat: 0.98e-6,
        phi_m: (-60.0f64).to_radians(),
        f_s: 45e3,
    };
    let w_r = physics::axial_equilibrium(&p, &physics::Excitation::Sinusoidal(exc), 400.0).unwrap();
    for om in [0.0, 1.0, 3.8, 6.0] {
        let r = physics::average::period_average_report(&p, &exc, w_r, om);
        println!(
            "period_average(phi_m=-60, omega_R={om}): {} contact evaluations, converged {}",
            r.evaluations, r.converged
        );
    }
}
