//! USMDrive through its exported FMI 2.0 functions against its physics
//! crate: Co-Simulation is the physics' stepper bit for bit, Model
//! Exchange's derivatives the physics' right-hand side bit for bit, the
//! directional derivatives its exact Jacobians; a refused step changes
//! nothing; a serialised state continues bit for bit; bad values and calls
//! are refused with a message.
mod common;

use common::{messages, state_map, vr, Fmu, DISCARD, ERROR, OK, RATED};
use usm_drive::jacobian::jacobian;
use usm_drive::model::vars::{DERIVATIVES, N_STATES, STATES};
use usm_drive::{ledger, rhs, DriveParams, Formulation, Inputs, State, Stepper, Waveform, N};

/// The physics' parameters as the FMU's defaults give them.
fn params(f: Formulation, w: Waveform) -> DriveParams {
    let mut p = DriveParams::default();
    (p.formulation, p.stator.waveform) = (f, w);
    p
}

fn rated() -> Inputs {
    Inputs {
        phase_shift: -std::f64::consts::FRAC_PI_2,
        ..Inputs::RATED
    }
}

/// The FMU's energies in the ledger's order.
fn energies(m: &Fmu) -> Vec<f64> {
    ledger::NAMES.iter().map(|n| m.get(n)).collect()
}

#[test]
fn the_state_machine_refuses_a_step_before_initialisation() {
    let m = Fmu::new("sm", false);
    assert_eq!(m.setup(None), OK);
    assert_eq!(m.do_step(0.0, 1e-3), ERROR);
    let m = Fmu::new("sm2", false);
    m.init(None, &RATED);
    assert_eq!(m.do_step(0.0, 1e-3), OK);
    // a step that does not start at the FMU's time
    assert_eq!(m.do_step(0.5, 1e-3), ERROR);
}

#[test]
fn out_of_range_values_are_refused_with_a_message_naming_them() {
    for (name, bad) in [
        ("k1", 1e14),
        ("V_ratio2", 2.5),
        ("k_drift", -0.3),
        ("F_N", -1.0),
        ("f_s", 10.0),
        ("mu", 2.0),
        ("formulation", 3.0),
    ] {
        let inst = format!("range_{name}");
        let m = Fmu::new(&inst, false);
        assert_eq!(m.set(name, bad), ERROR, "{name} = {bad}");
        let log = messages(&inst);
        assert!(log.iter().any(|l| l.contains(name)), "{name}: {log:?}");
    }
}

#[test]
fn co_simulation_is_the_physics_stepper_bit_for_bit() {
    for (f, w, h, n) in [
        (Formulation::Envelope, Waveform::Square, 1e-3, 6),
        (Formulation::Instantaneous, Waveform::Square, 2e-5, 5),
    ] {
        let m = Fmu::new("cs", false);
        let mut start = RATED.to_vec();
        start.push(("formulation", f as i32 as f64));
        m.init(None, &start);
        let (p, u) = (params(f, w), rated());
        let mut s = State::at_rest(&p, &u).unwrap();
        // the FMU's solver at the DefaultExperiment's tolerance, as it takes it
        let tol = ledger::solver_tolerance(usm_drive::model::vars::DEFAULT_TOLERANCE, f);
        let mut st = Stepper::new(tol, f).unwrap();
        for k in 0..n {
            let t0 = k as f64 * h;
            assert_eq!(m.do_step(t0, h), OK);
            st.advance(&p, &u, &mut s, t0, h).unwrap();
            assert_eq!(m.physics_x(f), s.x, "{f:?} step {k}");
            assert_eq!(energies(&m), s.energy.to_vec(), "{f:?} step {k}");
        }
        // the envelope's rotor turns within the first millisecond
        assert!(f == Formulation::Instantaneous || m.get("omega_R") > 0.0);
    }
}

/// The experiment's tolerance reaches the solver: the envelope's at most
/// the ledger's 1e-8 (a looser one steps as 1e-8, bit for bit), the
/// instantaneous formulation's as given (its ledger is not closed by a
/// tighter one: ledger::solver_tolerance), so 1e-4 and 1e-8 differ there.
#[test]
fn the_experiment_tolerance_reaches_the_solver_capped_in_the_envelope_only() {
    for (f, h, capped) in [
        (Formulation::Envelope, 1e-3, true),
        (Formulation::Instantaneous, 2e-5, false),
    ] {
        let run = |tol: f64| {
            let m = Fmu::new("tolerance", false);
            let mut start = RATED.to_vec();
            start.push(("formulation", f as i32 as f64));
            m.init(Some(tol), &start);
            for k in 0..3 {
                assert_eq!(m.do_step(k as f64 * h, h), OK);
            }
            m.physics_x(f)
        };
        let (loose, tight) = (run(1e-4), run(1e-8));
        assert_eq!(loose == tight, capped, "{f:?}: {loose:?} vs {tight:?}");
    }
}

/// A state of the start-up (the physics' stepper from rest) and its levels.
fn some_state(p: &DriveParams, u: &Inputs, t: f64) -> State {
    let mut s = State::at_rest(p, u).unwrap();
    Stepper::new(1e-8, p.formulation)
        .unwrap()
        .advance(p, u, &mut s, 0.0, t)
        .unwrap();
    s
}

/// A Model Exchange instance of formulation `f` at the physics' state `s`.
fn me_at(f: Formulation, s: &State) -> Fmu {
    let m = Fmu::new("me", true);
    let mut start = RATED.to_vec();
    start.push(("formulation", f as i32 as f64));
    m.init(None, &start);
    m.continuous_time();
    let mut x = m.states();
    for (k, &i) in state_map(f).iter().enumerate() {
        x[i] = s.x[k];
    }
    m.set_states(&x);
    m
}

#[test]
fn model_exchange_derivatives_are_the_physics_rhs_bit_for_bit() {
    for (f, t) in [
        (Formulation::Envelope, 2e-3),
        (Formulation::Instantaneous, 1.3e-5),
    ] {
        let (p, u) = (params(f, Waveform::Square), rated());
        let s = some_state(&p, &u, t);
        let m = me_at(f, &s);
        // the levels of the FMU are those at its start (θ = 0), as after
        // initialisation; the physics' with the same levels
        let level = usm_drive::levels_at(&u.drive(), 0.0);
        let want = rhs(&p, &u, &level, &s.x);
        let dx = m.derivatives();
        let map = state_map(f);
        for (i, d) in dx.iter().enumerate() {
            let expected = map.iter().position(|&j| j == i).map_or(0.0, |k| want[k]);
            assert_eq!(
                d.to_bits(),
                expected.to_bits(),
                "{f:?} {}",
                STATES[i].info().name
            );
        }
    }
}

#[test]
fn directional_derivatives_are_the_physics_jacobian() {
    for (f, t) in [
        (Formulation::Envelope, 2e-3),
        (Formulation::Instantaneous, 1.3e-5),
    ] {
        let (p, u) = (params(f, Waveform::Square), rated());
        let s = some_state(&p, &u, t);
        let m = me_at(f, &s);
        let j = jacobian(&p, &u, &s.x);
        let map = state_map(f);
        let unknowns: Vec<u32> = DERIVATIVES.iter().map(|v| v.vr()).collect();
        for (c, &col) in map.iter().enumerate() {
            let (st, d) = m.directional(&unknowns, &[STATES[col].vr()], &[1.0]);
            assert_eq!(st, OK);
            for (r, &row) in map.iter().enumerate() {
                assert_eq!(d[row], j[r][c], "{f:?} d(der {})/d({})", r, c);
            }
            let others: f64 = (0..N_STATES)
                .filter(|i| !map.contains(i))
                .map(|i| d[i].abs())
                .sum();
            assert_eq!(others, 0.0);
        }
        // M_R and F_Rz along w_R against central differences of the outputs
        let x0 = m.states();
        let w_r = usm_drive::model::vars::state::w_R;
        let (st, d) = m.directional(&[vr("M_R"), vr("F_Rz")], &[vr("w_R")], &[1.0]);
        assert_eq!(st, OK);
        let dw = 1e-11;
        let at = |w: f64| {
            let mut x = x0.clone();
            x[w_r] = w;
            m.set_states(&x);
            [m.get("M_R"), m.get("F_Rz")]
        };
        let (hi, lo) = (at(x0[w_r] + dw), at(x0[w_r] - dw));
        for k in 0..2 {
            let fd = (hi[k] - lo[k]) / (2.0 * dw);
            assert!(
                (d[k] - fd).abs() <= 1e-4 * fd.abs(),
                "{f:?} output {k}: {} vs {fd}",
                d[k]
            );
        }
        // an output without an exact Jacobian: central differences, against
        // the closed form of w1_hat = |W1| (envelope: along W1_s, W1_s/|W1|;
        // instantaneous: the estimate hypot(w1, w1_dot/omega), along w1, w1/w1_hat)
        let (known, at) = match f {
            Formulation::Envelope => ("env_w1_s", 2),
            Formulation::Instantaneous => ("inst_w1", 2),
        };
        let w1_hat = m.get("w1_hat");
        let (st, d) = m.directional(&[vr("w1_hat")], &[vr(known)], &[1.0]);
        assert_eq!(st, OK);
        let exact = s.x[at] / w1_hat;
        assert!(
            (d[0] - exact).abs() < 1e-7 * exact.abs(),
            "{f:?}: {} vs {exact}",
            d[0]
        );
    }
}

/// Along the inputs k_drift and V_ratio2 (the right-hand side affine in
/// each) the derivatives are the central differences of the FMU's own
/// derivatives, and an output's (w1_hat, u_sensor_hat, phi_i2) those of
/// the output, at a state of the start-up, both formulations.
#[test]
fn directional_derivatives_along_k_drift_and_v_ratio2_are_central_differences() {
    for (f, t) in [
        (Formulation::Envelope, 2e-3),
        (Formulation::Instantaneous, 1.3e-5),
    ] {
        let (p, u) = (params(f, Waveform::Fundamental), rated());
        let s = some_state(&p, &u, t);
        let m = me_at(f, &s);
        let outputs = ["w1_hat", "w2_hat", "u_sensor_hat", "phi_i2"];
        let mut unknowns: Vec<u32> = DERIVATIVES.iter().map(|v| v.vr()).collect();
        unknowns.extend(outputs.map(vr));
        for (known, at, delta) in [("k_drift", 0.0, 1e-6), ("V_ratio2", 1.0, 1e-6)] {
            let (st, d) = m.directional(&unknowns, &[vr(known)], &[1.0]);
            assert_eq!(st, OK);
            let values = |x: f64| {
                assert_eq!(m.set(known, x), OK);
                let mut v = m.derivatives();
                v.extend(outputs.map(|o| m.get(o)));
                v
            };
            let (hi, lo) = (values(at + delta), values(at - delta));
            assert_eq!(m.set(known, at), OK);
            let fd: Vec<f64> = hi
                .iter()
                .zip(&lo)
                .map(|(a, b)| (a - b) / (2.0 * delta))
                .collect();
            let scale = fd[..N_STATES].iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(scale > 0.0, "{f:?} {known}: no effect");
            for (k, (e, c)) in d.iter().zip(&fd).enumerate() {
                let bound = if k < N_STATES {
                    1e-6 * scale
                } else {
                    1e-5 * c.abs().max(1e-12)
                };
                assert!(
                    (e - c).abs() <= bound,
                    "{f:?} {known} unknown {k}: {e:e} vs {c:e}"
                );
            }
        }
    }
}

#[test]
fn a_step_beyond_the_work_budget_is_refused_and_changes_nothing() {
    let m = Fmu::new("budget", false);
    let mut start = RATED.to_vec();
    start.push(("formulation", 1.0));
    m.init(None, &start);
    assert_eq!(m.do_step(0.0, 1e-5), OK);
    let (x, e) = (m.states(), energies(&m));
    assert_eq!(m.do_step(1e-5, 1.0), DISCARD);
    assert_eq!(m.states(), x);
    assert_eq!(energies(&m), e);
    let log = messages("budget").join("\n");
    assert!(
        log.contains("work budget") && log.contains("use steps of at most"),
        "{log}"
    );
}

#[test]
fn a_serialised_state_continues_bit_for_bit() {
    let m = Fmu::new("ser", false);
    m.init(None, &RATED);
    for k in 0..3 {
        assert_eq!(m.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    let bytes = m.serialize();
    let run = |m: &Fmu| {
        for k in 3..5 {
            assert_eq!(m.do_step(k as f64 * 1e-3, 1e-3), OK);
        }
        (m.states(), energies(m))
    };
    let first = run(&m);
    let other = Fmu::new("ser2", false);
    other.init(None, &RATED);
    assert_eq!(other.deserialize(&bytes), OK);
    assert_eq!(run(&other), first);
    // the physics' state count and the FMU's
    assert_eq!(N, 13);
}
