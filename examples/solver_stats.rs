//! Where the Co-Simulation time goes: runs the bench cases on the shell's
//! `Instance` of the model (the rlib, not the C API) and prints the
//! solver's work counters per simulated second, and the average cost of one
//! right-hand side at the final state.
//!
//! cargo run --release --example solver_stats -- [--stop 0.1] [--step 1e-3] [--tol 1e-4] [--repeat 1]
//!
//! With `--repeat N` each case runs N times from a fresh instance and the
//! wall time (and real-time factor) is the median of the N runs: a 1 s
//! averaged start-up takes ~0.2 ms, too short for one run on a shared machine.
use std::time::Instant;

use fmi2_shell::{Experiment, Instance, Interface, Logger, Value};
use usm_contact::model::vars::{state, Var};
use usm_contact::model::UsmContact;
use usm_contact::physics;

/// Command line (see the module doc).
#[derive(clap::Parser)]
struct Args {
    /// Simulated seconds per case.
    #[arg(long, default_value_t = 0.1)]
    stop: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Tolerance for fmi2SetupExperiment (none: the FMU's default).
    #[arg(long)]
    tol: Option<f64>,
    /// Runs per case; the median wall time is reported.
    #[arg(long, default_value_t = 1)]
    repeat: usize,
}

/// One run of a case from a fresh instance: the instance at the end and the
/// wall time of its doSteps.
fn run(a: &Args, name: &str, phi_deg: f64, mode: i32) -> (Instance<UsmContact>, f64) {
    let mut inst = instance(a, phi_deg, mode);
    let n = (a.stop / a.step).round() as u64;
    let t0 = Instant::now();
    for i in 0..n {
        if let Err(e) = inst.do_step(i as f64 * a.step, a.step) {
            println!("{name}: do_step at {} failed: {e:?}", i as f64 * a.step);
            std::process::exit(1);
        }
    }
    (inst, t0.elapsed().as_secs_f64())
}

/// A Co-Simulation instance at F_N = 400 N, M_L = 0.5 N·m, initialised.
fn instance(a: &Args, phi_deg: f64, mode: i32) -> Instance<UsmContact> {
    let mut inst = Instance::new(Interface::CoSimulation, Logger::disabled());
    let set = [
        (Var::contact_mode, Value::Integer(mode)),
        (Var::F_N, Value::Real(400.0)),
        (Var::M_L, Value::Real(0.5)),
        (Var::phi_m, Value::Real(phi_deg.to_radians())),
    ];
    for (v, x) in set {
        inst.set(&[v.vr()], &[x])
            .unwrap_or_else(|e| panic!("{e:?}"));
    }
    let exp = Experiment {
        tolerance: a.tol,
        start_time: 0.0,
        stop_time: Some(a.stop),
    };
    inst.setup_experiment(exp).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Nanoseconds per right-hand-side call at the model's final state.
fn rhs_cost(m: &UsmContact, reps: u32) -> f64 {
    let t1 = Instant::now();
    let mut acc = 0.0;
    for k in 0..reps {
        let d = usm_contact::solver::Rhs::f(
            &mut m.vars.course(m.vars.phase_law()),
            f64::from(k) * 1.1e-7,
            &m.vars.rotor_states(),
        );
        acc += d[state::omega_R];
    }
    std::hint::black_box(acc);
    t1.elapsed().as_secs_f64() / f64::from(reps) * 1e9
}

fn main() {
    let a = <Args as clap::Parser>::parse();
    println!("case,stop,wall_s,rtf,steps,rejected,rhs_evals,jacobians,rhs_per_sim_s,steps_per_sim_s,ns_per_rhs,w_R_end,w_R_dot_end,omega_R_end");
    for (name, phi_deg, mode) in [
        ("ideal", -90.0, 1),
        ("nonideal", -60.0, 1),
        ("averaged", -60.0, 2),
    ] {
        let mut walls = Vec::with_capacity(a.repeat.max(1));
        let mut last = None;
        for _ in 0..a.repeat.max(1) {
            let (inst, wall) = run(&a, name, phi_deg, mode);
            walls.push(wall);
            last = Some(inst);
        }
        walls.sort_by(f64::total_cmp);
        let wall = walls[walls.len() / 2];
        let inst = last.expect("at least one run");
        let m = inst.model();
        let (s, x) = (m.solver.stats(), m.vars.x);
        let ns = rhs_cost(m, if mode == 2 { 2_000 } else { 200_000 });
        println!(
            "{name},{},{wall:.4},{:.2},{},{},{},{},{:.0},{:.0},{ns:.0},{:.9e},{:.4e},{:.9}",
            a.stop,
            a.stop / wall,
            s.steps,
            s.rejected,
            s.rhs_evals,
            s.jacobians,
            s.rhs_evals as f64 / a.stop,
            s.steps as f64 / a.stop,
            x[state::w_R],
            x[state::w_R_dot],
            x[state::omega_R],
        );
    }
    average_costs();
}

/// The four cases of `cargo bench --bench contact -- period_average`: per
/// case the contact evaluations of one average and the time per call, the
/// minimum and the median over 101 batches of 200 calls (the minimum is the
/// figure least disturbed by other load on a shared machine).
fn average_costs() {
    let p = physics::ContactParams::TABLE_I;
    let w = 0.98e-6;
    let ws = 2.0 * std::f64::consts::PI * 45e3;
    let v_hat = p.a * p.k() * ws * w;
    let q = 0.695 * std::f64::consts::PI;
    let exc = |w2: f64, phi_m: f64| physics::Sinusoidal {
        w1_hat: w,
        w2_hat: w2,
        phi_m,
        f_s: 45e3,
    };
    let rated = exc(w, (-60.0f64).to_radians());
    let w_eq = physics::axial_equilibrium(&p, &physics::Excitation::Sinusoidal(rated), 400.0)
        .unwrap_or(0.0);
    let (w_ni, om_ni) = (w * q.cos(), -0.43 * v_hat / p.r_w);
    let cases = [
        ("ideal", exc(w, std::f64::consts::FRAC_PI_2), w_ni, om_ni),
        ("non_ideal", exc(0.7 * w, 1.047), w_ni, om_ni),
        ("rated_3.8", rated, w_eq, 3.8),
        ("rated_6", rated, w_eq, 6.0),
    ];
    println!("average,evaluations,min_ns,median_ns");
    for (name, e, w_r, om) in cases {
        let r = physics::average::period_average_report(&p, &e, w_r, om);
        let mut batches: Vec<f64> = (0..101)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..200 {
                    std::hint::black_box(physics::period_average(
                        std::hint::black_box(&p),
                        std::hint::black_box(&e),
                        std::hint::black_box(w_r),
                        std::hint::black_box(om),
                    ));
                }
                t.elapsed().as_secs_f64() / 200.0 * 1e9
            })
            .collect();
        batches.sort_by(f64::total_cmp);
        println!(
            "{name},{},{:.0},{:.0}",
            r.evaluations, batches[0], batches[50]
        );
    }
}
