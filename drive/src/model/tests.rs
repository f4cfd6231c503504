//! The model's own unit tests (the C ABI's are in drive/tests/).
use super::*;
use fmi2_shell::Model;

#[test]
fn the_integrals_are_the_ledgers_energies_in_its_order() {
    let names: Vec<&str> = vars::INTEGRALS.iter().map(|v| v.info().name).collect();
    assert_eq!(names, ledger::NAMES);
}

#[test]
fn the_defaults_are_the_physics_defaults() {
    let m = UsmDrive::from_start_values();
    assert_eq!(m.drive_params(), DriveParams::default());
}

#[test]
fn the_forward_euler_limits_at_the_start_values() {
    let mut m = UsmDrive::from_start_values();
    m.initial_states().unwrap();
    let env = m.explicit_step_limit().unwrap();
    m.params.formulation = vars::Formulation::Instantaneous;
    m.invalidate();
    let inst = m.explicit_step_limit().unwrap();
    println!("USMDrive forward Euler limit: envelope {env:e} s, instantaneous {inst:e} s");
    // at rest the self-locking creep of the still stator: dM_R/domega_R
    // about mu F_N R_w^2 / v_lock = 929 N m s over J = 1e-4, -2/lambda =
    // 2.15e-7 s in both (the instantaneous' stator modes are faster still)
    assert!((2.15e-7..2.16e-7).contains(&env), "{env:e}");
    assert!((5.05e-8..5.07e-8).contains(&inst), "{inst:e}");
    let creep = 2.0 * m.params.j * m.params.v_lock / (m.params.mu * 400.0 * m.params.r_w.powi(2));
    assert!((env / creep - 1.0).abs() < 1e-2, "{env:e} vs {creep:e}");
}

/// A Co-Simulation model after initialisation and two 1 ms steps.
fn stepped() -> (UsmDrive, Experiment) {
    let exp = Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    };
    let log = Logger::disabled();
    let mut m = UsmDrive::from_start_values();
    m.set(Var::M_L, Value::Real(0.5));
    m.enter_initialization(&exp).unwrap();
    m.exit_initialization(&exp, &log).unwrap();
    for k in 0..2 {
        m.do_step(k as f64 * 1e-3, 1e-3, &log).unwrap();
    }
    (m, exp)
}

#[test]
fn a_restored_state_that_no_run_could_produce_is_refused_by_name() {
    let (m, exp) = stepped();
    let cs = |m: &mut UsmDrive| m.validate(&exp, Mode::StepComplete, Interface::CoSimulation);
    assert_eq!(cs(&mut m.clone()), Ok(()));
    type Edit = fn(&mut UsmDrive);
    let edits: [(&str, Edit); 7] = [
        ("not finite", |m| m.x[vars::state::omega_R] = f64::NAN),
        ("square-wave levels", |m| m.level[0] = 0.5),
        ("are not those of theta", |m| m.level[1] = -m.level[1]),
        ("is negative", |m| m.energy[ledger::E_COPPER] = -1.0),
        ("e_end", |m| m.e_end = None),
        ("stepper missing", |m| m.stepper = None),
        ("initializing", |m| m.initializing = true),
    ];
    for (what, edit) in edits {
        let mut bad = m.clone();
        edit(&mut bad);
        let err = cs(&mut bad).expect_err(what);
        assert!(err.contains(what), "{what}: {err}");
    }
    // Model Exchange integrates no energy: a state with energies is refused
    let err = m
        .clone()
        .validate(&exp, Mode::ContinuousTimeMode, Interface::ModelExchange)
        .unwrap_err();
    assert!(err.contains("where nothing integrates it"), "{err}");
}
