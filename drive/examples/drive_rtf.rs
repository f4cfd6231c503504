//! Real-time factor of USMDrive's Co-Simulation: simulated time over wall
//! time through the shell's instance (what fmi2DoStep, fmi2SetReal and
//! fmi2GetReal call), a controller's traffic every step (ω_R read, V_dc
//! set), the rated start-up from rest and a load step 0.5 → 0.8 N·m half
//! way; and the cost of one steady step against one evaluation of the
//! physics' right-hand side. Medians of 7 runs.
//!
//!     cargo run --release -p usm_drive --example drive_rtf
use fmi2_shell::{Instance, Interface, Logger, Value};
use std::time::Instant;
use usm_drive::model::vars::Var;
use usm_drive::model::UsmDrive;

fn real(i: &mut Instance<UsmDrive>, v: Var) -> f64 {
    let mut out = [0.0];
    let _ = i.get(&[v as u32], &mut out, |_, x| Ok(x.as_f64()));
    out[0]
}

fn set(i: &mut Instance<UsmDrive>, v: Var, x: f64) {
    let _ = i.set(&[v as u32], &[Value::Real(x)]);
}

fn started(formulation: i32) -> Instance<UsmDrive> {
    let mut i = Instance::<UsmDrive>::new(Interface::CoSimulation, Logger::disabled());
    let _ = i.enter_initialization_mode();
    let _ = i.set(&[Var::formulation as u32], &[Value::Integer(formulation)]);
    set(&mut i, Var::phase_shift, -std::f64::consts::FRAC_PI_2);
    set(&mut i, Var::M_L, 0.5);
    let _ = i.exit_initialization_mode();
    i
}

/// Simulated seconds per wall second over `t_end` at steps of `h`, and
/// the wall seconds of the first 20 steps (the start-up) and of the 20
/// from the load step on.
fn run(formulation: i32, h: f64, t_end: f64) -> (f64, f64, f64) {
    let mut i = started(formulation);
    let n = (t_end / h).round() as usize;
    let start = Instant::now();
    let (mut t_start_up, mut t_load) = (0.0, 0.0);
    for k in 0..n {
        if k == 20 {
            t_start_up = start.elapsed().as_secs_f64();
        }
        if k == n / 2 {
            t_load = start.elapsed().as_secs_f64();
        }
        if k == n / 2 + 20 {
            t_load = start.elapsed().as_secs_f64() - t_load;
        }
        let omega = real(&mut i, Var::omega_R);
        if std::env::var("NO_SET").is_err() {
            set(&mut i, Var::V_dc, 65.3 + 1e-9 * omega);
        }
        if k == n / 2 {
            set(&mut i, Var::M_L, 0.8);
        }
        assert!(i.do_step(k as f64 * h, h).is_ok(), "step {k}");
    }
    let wall = start.elapsed().as_secs_f64();
    std::hint::black_box(real(&mut i, Var::omega_R));
    (t_end / wall, t_start_up, t_load)
}

/// Wall seconds of one steady 1 ms step and of one right-hand side there.
fn steady_costs() -> (f64, f64) {
    let mut i = started(2);
    for k in 0..100 {
        let _ = i.do_step(k as f64 * 1e-3, 1e-3);
    }
    let start = Instant::now();
    for k in 100..300 {
        let _ = i.do_step(k as f64 * 1e-3, 1e-3);
    }
    let step = start.elapsed().as_secs_f64() / 200.0;
    let s = i.model();
    let (p, u, x, level) = (
        s.drive_params(),
        s.drive_inputs(),
        s.physics_x(),
        s.vars.own.level,
    );
    let start = Instant::now();
    for _ in 0..2000 {
        std::hint::black_box(usm_drive::rhs(&p, &u, &level, std::hint::black_box(&x)));
    }
    let rhs = start.elapsed().as_secs_f64() / 2000.0;
    (step, rhs)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    println!("formulation     h       simulated  real-time factor (median of 7)  us per step");
    for (f, h, t_end) in [(2, 1e-3, 1.0), (2, 1e-4, 0.2), (1, 1e-4, 1e-3)] {
        let runs: Vec<(f64, f64, f64)> = (0..7).map(|_| run(f, h, t_end)).collect();
        let rtf = median(runs.iter().map(|r| r.0).collect());
        let name = if f == 1 { "instantaneous" } else { "envelope" };
        println!(
            "{name:13} {h:8.0e} {t_end:8} s {rtf:14.1}                 {:10.1}",
            h / rtf * 1e6
        );
        if f == 2 && h == 1e-3 {
            let up = median(runs.iter().map(|r| r.1).collect());
            let load = median(runs.iter().map(|r| r.2).collect());
            println!(
                "    of which the first 20 steps (start-up) {:.1} ms, the 20 from the load step {:.1} ms, of {:.1} ms",
                up * 1e3,
                load * 1e3,
                t_end / rtf * 1e3
            );
        }
    }
    let costs: Vec<(f64, f64)> = (0..7).map(|_| steady_costs()).collect();
    let step = median(costs.iter().map(|c| c.0).collect());
    let rhs = median(costs.iter().map(|c| c.1).collect());
    println!(
        "envelope, steady 1 ms step: {:.1} us = {:.1} right-hand sides of {:.2} us",
        step * 1e6,
        step / rhs,
        rhs * 1e6
    );
}
