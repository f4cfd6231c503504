//! Where the envelope formulation's time goes along 1 s at 1 ms steps
//! (start-up from rest, M_L 0.5 -> 0.8 N·m at 0.5 s, tolerance 1e-8 as the
//! FMU's, or the first argument): per window the wall time, the solver's
//! steps, rejections, evaluations and Jacobians (one LU factorisation per
//! attempt, accepted or rejected), and at its end the cost of one
//! right-hand side and the contact evaluations of its period average.
//! Also whether a steady state is held at the window's end and the
//! ledger's residual from t = 0 (of the input); the whole run's counters.
//! `cargo run --release -p usm_drive_physics --example cost_profile [-- TOL]`.
//!
//! With `inst` first (`-- inst [TOL]`): formulation 1 (square wave, as the
//! FMU's default) over its first 1 ms from rest at 0.1 ms steps, per
//! 0.1 ms the wall time and the solver's work, and the steps per carrier
//! period.
use std::time::Instant;
use usm_contact_physics::average::period_average_report;
use usm_drive_physics::{
    envelope, ledger, rhs, state, DriveParams, Formulation, Inputs, State, Stepper,
};

/// Formulation 1's first ms at 0.1 ms steps.
fn instantaneous(tol: f64) {
    let p = DriveParams {
        formulation: Formulation::Instantaneous,
        ..DriveParams::default()
    };
    let u = Inputs::RATED;
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(tol, p.formulation).unwrap();
    let start = Instant::now();
    let mut prev = st.stats();
    for k in 0..10 {
        let t0 = Instant::now();
        st.advance(&p, &u, &mut s, k as f64 * 1e-4, 1e-4).unwrap();
        let now = st.stats();
        println!(
            "{:.1}-{:.1} ms: wall {:.2} ms, steps {} ({:.0} per carrier period), rejected {}, rhs {}, jacobians {}",
            k as f64 * 0.1,
            (k + 1) as f64 * 0.1,
            t0.elapsed().as_secs_f64() * 1e3,
            now.steps - prev.steps,
            (now.steps - prev.steps) as f64 / (1e-4 * u.f_s),
            now.rejected - prev.rejected,
            now.rhs_evals - prev.rhs_evals,
            now.jacobians - prev.jacobians
        );
        prev = now;
    }
    println!(
        "tolerance {tol:e}: {:.1} ms of wall time per simulated ms, omega_R {:.6e} rad/s at 1 ms",
        start.elapsed().as_secs_f64() * 1e3,
        s.x[state::OMEGA_R]
    );
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "inst") {
        let tol = args
            .get(1)
            .map_or(1e-8, |a| a.parse().expect("a tolerance"));
        return instantaneous(tol);
    }
    let p = DriveParams::default();
    let mut u = Inputs::RATED;
    let tol = args.pop().map_or(1e-8, |a| a.parse().expect("a tolerance"));
    let mut s = State::at_rest(&p, &u).unwrap();
    let s0 = s;
    let mut st = Stepper::new(tol, p.formulation).unwrap();
    let ends = [0.005, 0.02, 0.05, 0.1, 0.2, 0.5, 0.52, 0.6, 1.0];
    let (mut k, mut t_prev, mut prev) = (0usize, 0.0, st.stats());
    for &end in &ends {
        let t0 = Instant::now();
        while (k as f64) * 1e-3 < end - 1e-9 {
            if k == 500 {
                u.m_l = 0.8;
            }
            st.advance(&p, &u, &mut s, k as f64 * 1e-3, 1e-3).unwrap();
            k += 1;
        }
        let wall = t0.elapsed().as_secs_f64();
        let now = st.stats();
        let a = envelope::amplitudes(&s.x);
        let rep = period_average_report(
            &p.contact,
            &envelope::excitation(&u, &a),
            s.x[state::W_R],
            s.x[state::OMEGA_R],
        );
        let n = 2000;
        let t1 = Instant::now();
        for _ in 0..n {
            std::hint::black_box(rhs(&p, &u, &s.level, std::hint::black_box(&s.x)));
        }
        let per = t1.elapsed().as_secs_f64() / n as f64;
        println!(
            "{t_prev:.3}-{end:.3} s: wall {:.2} ms, steps {}, rejected {}, rhs {}, jacobians {}; at the end: omega_R {:.4}, w1 {:.4e}, w2 {:.4e}, phi_m {:.2} deg, rhs {:.2} us, {} contact evaluations, held {}, ledger residual from t = 0 {:.2e} of the input",
            wall * 1e3,
            now.steps - prev.steps,
            now.rejected - prev.rejected,
            now.rhs_evals - prev.rhs_evals,
            now.jacobians - prev.jacobians,
            s.x[state::OMEGA_R],
            a.w_hat[0],
            a.w_hat[1],
            a.phi_m.to_degrees(),
            per * 1e6,
            rep.evaluations,
            st.hold().is_some(),
            residual(&p, &u, &s0, &s)
        );
        t_prev = end;
        prev = now;
    }
    let n = st.stats();
    println!(
        "whole run at tolerance {tol:e}: steps {}, rejected {}, rhs {}, jacobians {}; omega_R at the end {:.10}",
        n.steps, n.rejected, n.rhs_evals, n.jacobians, s.x[state::OMEGA_R]
    );
}

/// The ledger's residual from `s0` to `s`, of the input (both stored
/// energies under `u`: the load step changes no stored energy): what a
/// change of tolerance must keep within 1e-8 over every run, the
/// start-up's first 20 ms the hardest (the held steps book balanced rates).
fn residual(p: &DriveParams, u: &Inputs, s0: &State, s: &State) -> f64 {
    let c = ledger::closure(
        &s0.energy,
        &ledger::stored(p, u, &s0.x),
        &s.energy,
        &ledger::stored(p, u, &s.x),
    );
    c.residual / c.input
}
