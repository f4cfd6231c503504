//! The envelope's steady-state hold (`usm_solver::Integrator::is_steady`,
//! the rule USMContact's Co-Simulation holds by): found after the rated
//! start-up, right against the same steps integrated without it, kept
//! under a controller's last-digit traffic, released by a load step.
mod common;
use common::params;
use usm_drive_physics::ledger::{closure, stored, E_IN};
use usm_drive_physics::{state, Formulation, Inputs, State, Stepper, Waveform};

const TOL: f64 = 1e-6;

/// The rated start-up at 1 ms steps until the stepper holds a steady
/// state (at most 400 ms): the state, the stepper and the time.
fn held_after_start_up(p: &usm_drive_physics::DriveParams) -> (State, Stepper, f64) {
    let u = Inputs::RATED;
    let mut s = State::at_rest(p, &u).unwrap();
    let mut st = Stepper::new(TOL, p.formulation).unwrap();
    for k in 0..400 {
        st.advance(p, &u, &mut s, k as f64 * 1e-3, 1e-3).unwrap();
        if st.hold().is_some() {
            return (s, st, (k + 1) as f64 * 1e-3);
        }
    }
    panic!("no steady state held within 400 ms");
}

/// 50 held 1 ms steps against the same 50 integrated by a fresh stepper
/// from the same state: the solver states within the tolerance, φ_R and
/// every energy within 1e-6 of their scale, and the held run's ledger
/// closes to 1e-8 of its input.
#[test]
fn a_held_steady_state_is_the_integrated_one() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let u = Inputs::RATED;
    let (s0, mut held, t0) = held_after_start_up(&p);
    println!("held from t = {t0} s, omega_R = {}", s0.x[state::OMEGA_R]);
    let mut free = Stepper::new(TOL, p.formulation).unwrap();
    let (mut a, mut b) = (s0, s0);
    let work = held.stats();
    for k in 0..50 {
        let t = t0 + k as f64 * 1e-3;
        held.advance(&p, &u, &mut a, t, 1e-3).unwrap();
        free.advance(&p, &u, &mut b, t, 1e-3).unwrap();
    }
    assert!(held.hold().is_some());
    assert_eq!(held.stats(), work, "a held step does no solver work");
    let n = usm_drive_physics::nominals(p.formulation);
    for (k, ((xa, xb), nom)) in a.x.iter().zip(&b.x).zip(&n).enumerate() {
        let d = (xa - xb).abs() / (nom + xa.abs());
        println!("state {k}: {d:.2e} of its scale");
        assert!(d < TOL, "state {k}: {xa} vs {xb}");
    }
    let e_in = a.energy[E_IN] - s0.energy[E_IN];
    for (k, (ea, eb)) in a.energy.iter().zip(&b.energy).enumerate() {
        let d = (ea - eb).abs() / e_in;
        assert!(d < TOL, "energy {k}: {ea} vs {eb}");
    }
    let c = closure(
        &s0.energy,
        &stored(&p, &u, &s0.x),
        &a.energy,
        &stored(&p, &u, &a.x),
    );
    println!(
        "held ledger residual {:.2e} of the input",
        c.residual / c.input
    );
    assert!((c.residual / c.input).abs() < 1e-8, "{c:?}");
}

/// V_dc moved in its last digits every step (a controller's traffic)
/// keeps the hold; a load step (M_L 0.5 → 0.8 N·m) releases it and the
/// rotor slows.
#[test]
fn last_digit_traffic_keeps_the_hold_and_a_load_step_releases_it() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let (mut s, mut st, t0) = held_after_start_up(&p);
    let mut u = Inputs::RATED;
    let omega0 = s.x[state::OMEGA_R];
    for k in 0..10 {
        u.v_dc = Inputs::RATED.v_dc * (1.0 + 1e-13 * (k as f64 + 1.0));
        st.advance(&p, &u, &mut s, t0 + k as f64 * 1e-3, 1e-3)
            .unwrap();
        assert!(st.hold().is_some(), "released at step {k}");
    }
    assert_eq!(s.x[state::OMEGA_R], omega0);
    u.m_l = 0.8;
    st.advance(&p, &u, &mut s, t0 + 10e-3, 1e-3).unwrap();
    assert!(st.hold().is_none());
    assert!(s.x[state::OMEGA_R] < omega0 - 1e-3 * omega0.abs());
}

/// A restored hold: kept when genuine (and the run continues bit for bit),
/// dropped when its states are no longer the state's or not steady (a hold
/// moved onto the state of the start-up's 5th ms).
#[test]
fn a_restored_hold_is_rechecked() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let u = Inputs::RATED;
    let (s, st, t) = held_after_start_up(&p);
    let json = serde_json::to_string(&st).unwrap();
    let mut restored: Stepper = serde_json::from_str(&json).unwrap();
    restored.recheck_hold(&p, &s, t);
    assert_eq!(restored, st, "a genuine hold is kept as it was");
    let (mut a, mut b, mut st_a) = (s, s, st.clone());
    st_a.advance(&p, &u, &mut a, t, 1e-3).unwrap();
    restored.advance(&p, &u, &mut b, t, 1e-3).unwrap();
    assert_eq!(a, b);

    let mut moved = s;
    moved.x[state::OMEGA_R] *= 1.0 + 1e-6;
    let mut r: Stepper = serde_json::from_str(&json).unwrap();
    r.recheck_hold(&p, &moved, t);
    assert!(r.hold().is_none(), "states no longer the held ones");

    let early = common::run(&p, &u, TOL, 1e-3, 5e-3).pop().unwrap().1;
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let y: Vec<f64> = usm_drive_physics::SOLVER_STATES
        .iter()
        .map(|&k| early.x[k])
        .collect();
    v["hold"]["y"] = serde_json::json!(y);
    let mut r: Stepper = serde_json::from_value(v).unwrap();
    assert!(r.hold().is_some());
    r.recheck_hold(&p, &early, 5e-3);
    assert!(r.hold().is_none(), "a hold at a state that is not steady");
}

/// The stiffness drifted as USMDrive's k_drift drifts it, k_i (1 + k_drift).
fn drifted(p: &usm_drive_physics::DriveParams, k_drift: f64) -> usm_drive_physics::DriveParams {
    let mut q = *p;
    for phase in &mut q.stator.phase {
        phase.k *= 1.0 + k_drift;
    }
    q
}

/// Once held, a change of what the right-hand side receives — effective
/// parameters as well as inputs — releases the hold: 150 steps of 1 ms
/// from the held state under `p2`, `u2`, against the same steps by a fresh
/// stepper that never held there; the states within the tolerance of
/// their scale (the bound of the held-against-integrated test), and ω_R
/// moved by more than `min_move` rad/s.
fn change_released(p2: &usm_drive_physics::DriveParams, u2: &Inputs, min_move: f64) {
    let p = params(Formulation::Envelope, Waveform::Square);
    let (s0, mut held, t0) = held_after_start_up(&p);
    let mut free = Stepper::new(TOL, p.formulation).unwrap();
    let (mut a, mut b) = (s0, s0);
    for k in 0..150 {
        let t = t0 + k as f64 * 1e-3;
        held.advance(p2, u2, &mut a, t, 1e-3).unwrap();
        free.advance(p2, u2, &mut b, t, 1e-3).unwrap();
    }
    let moved = (a.x[state::OMEGA_R] - s0.x[state::OMEGA_R]).abs();
    println!(
        "omega_R {} -> {} rad/s (never held: {})",
        s0.x[state::OMEGA_R],
        a.x[state::OMEGA_R],
        b.x[state::OMEGA_R]
    );
    assert!(moved > min_move, "omega_R moved by {moved} rad/s only");
    let n = usm_drive_physics::nominals(p.formulation);
    for &k in &usm_drive_physics::SOLVER_STATES {
        let d = (a.x[k] - b.x[k]).abs() / (n[k] + a.x[k].abs());
        assert!(d < TOL, "state {k}: {} vs {} ({d:.2e})", a.x[k], b.x[k]);
    }
}

/// A +3 % drift of the modal stiffness (USMDrive's k_drift, which reaches
/// the physics through the parameters, not the inputs) once held: the
/// rotor goes where a run that never held goes (with these parameters
/// ω_R moves by about 4e-3 rad/s in 150 ms; held, it did not move at all).
#[test]
fn a_stiffness_drift_releases_the_hold() {
    let p = params(Formulation::Envelope, Waveform::Square);
    change_released(&drifted(&p, 0.03), &Inputs::RATED, 1e-3);
}

/// Phase 2's inverter amplitude stepped (V_ratio2 1 → 0.8) once held.
#[test]
fn a_v_ratio2_step_releases_the_hold() {
    let p = params(Formulation::Envelope, Waveform::Square);
    let u = Inputs {
        v_ratio2: 0.8,
        ..Inputs::RATED
    };
    change_released(&p, &u, 0.1);
}
