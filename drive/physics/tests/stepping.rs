//! Co-Simulation steps beyond the envelope's start-up: formulation 1 with
//! the square wave (switching instants as step boundaries) independent of
//! the communication step, a retuning booked so that the ledger still
//! closes, and the work budget of one step.
mod common;
use common::{params, run};
use usm_drive_physics::ledger::{closure, stored, E_RETUNE};
use usm_drive_physics::step::STEP_BUDGET;
use usm_drive_physics::{state, Formulation, Inputs, State, Stepper, Waveform};
use usm_solver::SolverError;

/// Formulation 1, square wave, tolerance 1e-6: 1 ms at steps of 0.1 ms
/// and of 7.3 µs (no multiple of the switching period) agree at every
/// 0.1 ms point within 1e-4 of each signal's peak (ω_R, w1, i1
/// instantaneous).
#[test]
fn instantaneous_square_wave_independent_of_the_step() {
    let p = params(Formulation::Instantaneous, Waveform::Square);
    let u = Inputs::RATED;
    let coarse = run(&p, &u, 1e-6, 1e-4, 1e-3);
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(1e-6, p.formulation).unwrap();
    let mut fine = vec![s];
    let mut t = 0.0;
    for k in 1..coarse.len() {
        let t1 = k as f64 * 1e-4;
        while t < t1 {
            let h = (t1 - t).min(7.3e-6);
            st.advance(&p, &u, &mut s, t, h).unwrap();
            t = if t + h >= t1 { t1 } else { t + h };
        }
        fine.push(s);
    }
    let sig = |s: &State| [s.x[state::OMEGA_R], s.x[2], s.x[0]];
    let a: Vec<_> = coarse.iter().map(|(_, s)| sig(s)).collect();
    let b: Vec<_> = fine.iter().map(sig).collect();
    for i in 0..3 {
        let peak = a.iter().map(|v| v[i].abs()).fold(0.0, f64::max);
        let d = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x[i] - y[i]).abs())
            .fold(0.0, f64::max)
            / peak;
        println!("signal {i}: {d:.2e} of its peak {peak:e}");
        assert!(d < 1e-4, "signal {i}: {d}");
    }
}

/// A change of f_s between steps (45 → 44.8 kHz) moves the envelope's
/// stored energy at the same phasors: booked as E_retune, the ledger
/// closes over the run as without one (tolerance 1e-9).
#[test]
fn retuning_is_booked() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let mut u = Inputs::RATED;
    let mut s = State::at_rest(&p, &u).unwrap();
    let (s0, e0) = (s, stored(&p, &u, &s.x));
    let mut st = Stepper::new(1e-9, p.formulation).unwrap();
    for k in 0..20 {
        if k == 10 {
            u.f_s = 44.8e3;
        }
        st.advance(&p, &u, &mut s, k as f64 * 1e-4, 1e-4).unwrap();
    }
    let c = closure(&s0.energy, &e0, &s.energy, &stored(&p, &u, &s.x));
    println!(
        "E_retune {:.3e} of the input, residual {:.2e}",
        s.energy[E_RETUNE] / c.input,
        c.residual / c.input
    );
    assert!((s.energy[E_RETUNE] / c.input).abs() > 1e-4);
    assert!((c.residual / c.input).abs() < 1e-8, "{c:?}");
}

/// A step that would take more than the budget stops with TooManySteps
/// at its last accepted point, the state consistent with that time.
#[test]
fn a_long_step_stops_at_the_budget() {
    let p = params(Formulation::Instantaneous, Waveform::Fundamental);
    let u = Inputs::RATED;
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(1e-6, p.formulation).unwrap();
    let e = st.advance(&p, &u, &mut s, 0.0, 10.0).unwrap_err();
    assert!(matches!(e.cause, SolverError::TooManySteps { .. }), "{e}");
    assert!(e.t > 0.0 && e.t < 10.0);
    assert!(st.stats().steps + st.stats().rejected <= STEP_BUDGET);
    let theta = u.drive().omega() * e.t;
    assert!((s.x[state::THETA] - theta).abs() <= 1e-12 * theta);
    // and it continues from there
    st.advance(&p, &u, &mut s, e.t, 1e-5).unwrap();
}
