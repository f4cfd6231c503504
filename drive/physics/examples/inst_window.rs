//! Formulation 1 (square wave) from rest at the rated inputs over a window
//! at communication steps of h, through the physics' `Stepper` (what
//! USMDrive's fmi2DoStep runs, without the shell): for USMDrive's
//! instantaneous speed target (at least 10× the two-FMU co-simulation) at equal accuracy
//! (docs/measurements.md, "USMDrive: where the time goes";
//! pack/drivesim/equal_accuracy.py).
//!
//!     cargo run --release -p usm_drive_physics --example inst_window -- TOL [T_END H REPEATS OUT.csv]
//!
//! Prints one line: the tolerance, the median wall seconds of the step
//! loop over REPEATS runs, the solver's steps, rejections, right-hand sides
//! and Jacobians of one run (deterministic), ω_R at the end and the ledger's
//! residual of the input; with OUT.csv, the run's ω_R, w1, i1 after every step.
use std::io::Write;
use std::time::Instant;
use usm_drive_physics::{ledger, state, DriveParams, Formulation, Inputs, State, Stepper};

struct Run {
    wall: f64,
    stats: usm_solver::Stats,
    rows: Vec<[f64; 4]>,
    omega_end: f64,
    residual: f64,
}

fn run(tol: f64, t_end: f64, h: f64) -> Run {
    let p = DriveParams {
        formulation: Formulation::Instantaneous,
        ..DriveParams::default()
    };
    let u = Inputs::RATED;
    let mut s = State::at_rest(&p, &u).expect("the rated start");
    let s0 = s;
    let mut st = Stepper::new(tol, p.formulation).expect("a tolerance the solver honours");
    let n = (t_end / h).round() as usize;
    let mut rows = Vec::with_capacity(n);
    let start = Instant::now();
    for k in 0..n {
        st.advance(&p, &u, &mut s, k as f64 * h, h).expect("a step");
        rows.push([
            (k + 1) as f64 * h,
            s.x[state::OMEGA_R],
            s.x[state::STATOR + 2],
            s.x[state::STATOR],
        ]);
    }
    let wall = start.elapsed().as_secs_f64();
    let c = ledger::closure(
        &s0.energy,
        &ledger::stored(&p, &u, &s0.x),
        &s.energy,
        &ledger::stored(&p, &u, &s.x),
    );
    Run {
        wall,
        stats: st.stats(),
        rows,
        omega_end: s.x[state::OMEGA_R],
        residual: c.residual / c.input,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, d: f64| args.get(i).map_or(d, |a| a.parse().expect("a number"));
    let tol = arg(0, 1e-8);
    let (t_end, h) = (arg(1, 2e-3), arg(2, 1e-5));
    let repeats = arg(3, 1.0) as usize;
    let mut runs: Vec<Run> = (0..repeats.max(1)).map(|_| run(tol, t_end, h)).collect();
    runs.sort_by(|a, b| a.wall.total_cmp(&b.wall));
    let r = &runs[runs.len() / 2];
    println!(
        "tol {tol:e} wall_s {:.6e} steps {} rejected {} rhs {} jacobians {} omega_R_end {:.12e} ledger_residual {:.3e}",
        r.wall, r.stats.steps, r.stats.rejected, r.stats.rhs_evals, r.stats.jacobians, r.omega_end, r.residual
    );
    if let Some(path) = args.get(4) {
        let mut f = std::fs::File::create(path).expect("the output file");
        writeln!(f, "time,omega_R,w1,i1").unwrap();
        for row in &r.rows {
            writeln!(f, "{:e},{:e},{:e},{:e}", row[0], row[1], row[2], row[3]).unwrap();
        }
    }
}
