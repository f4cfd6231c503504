//! Co-Simulation steps beyond the envelope's start-up: formulation 1 with
//! the square wave (switching instants as step boundaries) independent of
//! the communication step, a retuning booked so that the ledger still
//! closes, and the work budget of one step.
mod common;
use common::{params, run};
use usm_drive_physics::ledger::{closure, stored, E_RETUNE};
use usm_drive_physics::step::{STEP_BUDGET, WORK_BUDGET};
use usm_drive_physics::{state, DriveParams, Formulation, Inputs, State, Stepper, Waveform};
use usm_solver::SolverError;

/// The window of the formulation-1 step test (debug builds: a third).
#[cfg(not(debug_assertions))]
const INST_WINDOW: f64 = 1e-3;
#[cfg(debug_assertions)]
const INST_WINDOW: f64 = 0.3e-3;

/// Formulation 1, square wave, tolerance 1e-6: 1 ms at steps of 0.1 ms
/// and of 7.3 µs (no multiple of the switching period) agree at every
/// 0.1 ms point within 1e-4 of each signal's peak (ω_R, w1, i1
/// instantaneous).
#[test]
fn instantaneous_square_wave_independent_of_the_step() {
    let p = params(Formulation::Instantaneous, Waveform::Square);
    let u = Inputs::RATED;
    let coarse = run(&p, &u, 1e-6, 1e-4, INST_WINDOW);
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

/// The budget counts what a step costs, not its attempts: the fuzzer's
/// far-off stator (phase 2's C_p = 1e-5 F, `examples/hostile_step.rs`),
/// whose 1 ms envelope step at 1e-8 took 9 667 steps at about 53 µs (the
/// non-ideal period average's quadrature, some 200 contact evaluations a
/// call) and 2.1 s, stops at the work budget, well inside the attempts',
/// at its last accepted point; a retry from the start with the step it
/// covered passes (what the FMU's message advises).
#[test]
fn an_expensive_step_stops_at_the_work_budget() {
    let mut p = DriveParams::default();
    p.stator.phase[1].c_p = 1e-5;
    let u = Inputs {
        phase_shift: std::f64::consts::FRAC_PI_2,
        m_l: 0.0,
        ..Inputs::RATED
    };
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(1e-8, p.formulation).unwrap();
    let (s0, st0) = (s, st.clone());
    let e = st.advance(&p, &u, &mut s, 0.0, 1e-3).unwrap_err();
    assert!(matches!(e.cause, SolverError::TooManySteps { .. }), "{e}");
    assert!(e.to_string().contains("work units"), "{e}");
    let w = st.stats();
    // one attempt's work at most beyond the budget: 4 averages and a Jacobian
    assert!(
        (WORK_BUDGET..WORK_BUDGET + 5_000).contains(&w.work),
        "{w:?}"
    );
    assert!(w.steps + w.rejected < STEP_BUDGET / 4, "{w:?}");
    assert!(e.t > 1e-5 && e.t < 1e-3, "{e}");
    let theta = u.drive().omega() * e.t;
    assert!((s.x[state::THETA] - theta).abs() <= 1e-12 * theta);
    let (mut s, mut st) = (s0, st0);
    st.advance(&p, &u, &mut s, 0.0, 0.999 * e.t).unwrap();
}

/// Formulation 1's ledger over the first 0.5 ms from rest, by two-stage
/// Gauss–Legendre collocation (`usm_solver::Method::GaussLegendre2`): the
/// stator's, the rotor's and the axial motion's stored energies are
/// quadratic, so their balances close on the collocation stages to the
/// Newton tolerance whatever the tolerance of the states, and the contact's
/// port identity −ΣF_di ẇ_i = p_n + p_t holds pointwise: the ledger closes
/// to 1e-8 of the input at the loosest tolerance the speed target uses
/// (1.5e-3), at the FMU's default 1e-6 and at 1e-8, both waveforms (the
/// square wave's switchings as step boundaries). Measured (release): every
/// residual below 1e-12 of the input (docs/drive.md); with ROS34PW2 before,
/// the stator's was its numerical damping of the 45 kHz oscillation, 9.2e-5
/// of the input at 1e-6 and proportional to the tolerance.
#[test]
fn instantaneous_ledger() {
    let u = Inputs::RATED;
    for waveform in [Waveform::Fundamental, Waveform::Square] {
        let p = params(Formulation::Instantaneous, waveform);
        for tol in [1.5e-3, 1e-6, 1e-8] {
            let r = run(&p, &u, tol, 1e-4, INST_WINDOW.min(0.5e-3));
            let (s0, s1) = (&r[0].1, &r.last().unwrap().1);
            let c = closure(
                &s0.energy,
                &stored(&p, &u, &s0.x),
                &s1.energy,
                &stored(&p, &u, &s1.x),
            );
            let rel = |v: f64| v / c.input;
            println!(
                "{waveform:?}, tol {tol:e}: residual {:.2e} (stator {:.2e}, port {:.2e}, rotor {:.2e}, axial {:.2e}), layer {:.2e}, ω_R {:.6e}",
                rel(c.residual),
                rel(c.stator_residual),
                rel(c.port_residual),
                rel(c.rotor_residual),
                rel(c.axial_residual),
                rel(c.layer_and_port),
                s1.x[state::OMEGA_R],
            );
            assert!(rel(c.port_residual).abs() < 1e-12, "{c:?}");
            for part in [
                c.residual,
                c.stator_residual,
                c.rotor_residual,
                c.axial_residual,
            ] {
                assert!(rel(part).abs() < 1e-8, "tol {tol:e}: {c:?}");
            }
        }
    }
}

/// The state and the stepper serialise (the FMU state), the solver's method
/// with it: a run restored from JSON after 2 ms (envelope; formulation 1,
/// Gauss–Legendre, after 0.2 ms) continues bit for bit. A formulation-1
/// stepper serialised before the method was part of the solver's state
/// (no `method`: ROS34PW2) still passes `validate` and steps on with
/// Gauss–Legendre.
#[test]
fn a_restored_run_continues_bit_for_bit() {
    for (f, h) in [
        (Formulation::Envelope, 1e-3),
        (Formulation::Instantaneous, 1e-4),
    ] {
        let p = params(f, Waveform::Square);
        let u = Inputs::RATED;
        let mut s = State::at_rest(&p, &u).unwrap();
        let mut st = Stepper::new(1e-6, p.formulation).unwrap();
        for k in 0..2 {
            st.advance(&p, &u, &mut s, k as f64 * h, h).unwrap();
        }
        let json = serde_json::to_string(&(s, st.clone())).unwrap();
        let (mut s2, mut st2): (State, Stepper) = serde_json::from_str(&json).unwrap();
        assert_eq!((s2, &st2), (s, &st));
        for k in 2..4 {
            st.advance(&p, &u, &mut s, k as f64 * h, h).unwrap();
            st2.advance(&p, &u, &mut s2, k as f64 * h, h).unwrap();
        }
        let bits = |s: &State| s.x.map(f64::to_bits);
        assert_eq!(bits(&s), bits(&s2));
        assert_eq!(s.energy.map(f64::to_bits), s2.energy.map(f64::to_bits));
        if f == Formulation::Instantaneous {
            assert!(json.contains("\"method\":\"GaussLegendre2\""), "{json}");
            let old = json.replace(",\"method\":\"GaussLegendre2\"", "");
            let (mut s3, mut st3): (State, Stepper) = serde_json::from_str(&old).unwrap();
            st3.validate(1e-6, f).unwrap();
            for k in 2..4 {
                st3.advance(&p, &u, &mut s3, k as f64 * h, h).unwrap();
            }
            assert_eq!(bits(&s3), bits(&s), "the old stepper steps on as the new");
        }
    }
}

/// The envelope's step out of the self-locked standstill, as pack/drive's
/// position scheme (5) makes it: 1 ms at V_dc = 0 under M_L = 0.2 N·m (the
/// rotor creeps backwards, stuck), then V_dc set to the PI's first command
/// (the speed error times kp + ki h) with the wave reversed. The creep is
/// the stiffest mode (∂ω̇_R/∂ω_R about −1e7 1/s): at the FMU's solver
/// tolerance for its default 1e-6 (`ledger::solver_tolerance`, ROS34PW2 at
/// 1e-8) the step takes 5 661 attempts, within half the attempts' budget.
/// The guard of the envelope's integrator: by Gauss–Legendre collocation
/// the step stalls at the same ω_R at every tolerance from 1e-3 to 1e-8
/// and spends the whole budget (at 1e-6 9 384 steps, 10 641 rejections),
/// fmi2Discard in the FMU (docs/measurements.md, "The envelope by
/// Gauss–Legendre").
#[test]
fn the_envelope_leaves_the_self_locked_standstill_within_budget() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let mut u = Inputs {
        v_dc: 0.0,
        phase_shift: -std::f64::consts::FRAC_PI_2,
        m_l: 0.2,
        ..Inputs::RATED
    };
    let mut s = State::at_rest(&p, &u).unwrap();
    let tol = usm_drive_physics::ledger::solver_tolerance(1e-6, p.formulation);
    let mut st = Stepper::new(tol, p.formulation).unwrap();
    st.advance(&p, &u, &mut s, 0.0, 1e-3).unwrap();
    let w = s.x[state::OMEGA_R];
    assert!(w < 0.0 && w > -1e-3, "stuck, creeping backwards: {w}");
    let command = -(2.0 + 2000.0 * 1e-3) * w;
    u.v_dc = command.abs();
    u.phase_shift = std::f64::consts::FRAC_PI_2.copysign(-command);
    let before = st.stats();
    st.advance(&p, &u, &mut s, 1e-3, 1e-3).unwrap();
    let n = st.stats();
    let (steps, work) = (
        n.steps + n.rejected - before.steps - before.rejected,
        n.work - before.work,
    );
    println!(
        "the step out of standstill: {steps} attempts, {work} work units, omega_R {:e}",
        s.x[state::OMEGA_R]
    );
    assert!(steps < STEP_BUDGET / 2 && work < WORK_BUDGET / 2, "{n:?}");
}
