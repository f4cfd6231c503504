//! The model's own unit tests (the C ABI's are in drive/tests/).
use super::*;
use crate::Formulation;
use fmi2_shell::Model;

/// The FMU state of each physics entry for formulation `f`.
fn state_map(f: Formulation) -> &'static [usize; N] {
    match f {
        Formulation::Instantaneous => &vars::INSTANTANEOUS.0,
        Formulation::Envelope => &vars::ENVELOPE.0,
    }
}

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

/// Each per-mode and per-phase parameter reaches its own phase of the
/// physics (a swapped or shared field would not), the stiffness drifted by
/// k_drift, and V_ratio2 reaches phase 2's DC link.
#[test]
fn the_per_phase_parameters_reach_their_phase() {
    let mut m = UsmDrive::from_start_values();
    let names = ["m", "k", "d", "alpha", "C_p", "R_s", "L", "R_L"];
    for (q, factor) in [(1, 1.1), (2, 1.3)] {
        for (n, name) in names.iter().enumerate() {
            let v = Var::ALL
                .into_iter()
                .find(|v| v.info().name == format!("{name}{q}"))
                .unwrap();
            let x = v.info().start.unwrap() * (factor + 0.01 * n as f64);
            m.set(v, Value::Real(x));
        }
    }
    m.set(Var::k_drift, Value::Real(0.05));
    m.set(Var::V_ratio2, Value::Real(0.8));
    let p = m.drive_params();
    let base = DriveParams::default().stator.phase[0];
    for (q, factor) in [(0, 1.1), (1, 1.3)] {
        let ph = p.stator.phase[q];
        let got = [
            ph.m,
            ph.k / 1.05,
            ph.d,
            ph.alpha,
            ph.c_p,
            ph.r_s,
            ph.l,
            ph.r_l,
        ];
        let want = [
            base.m, base.k, base.d, base.alpha, base.c_p, base.r_s, base.l, base.r_l,
        ];
        for (n, (g, w)) in got.iter().zip(want).enumerate() {
            let f = factor + 0.01 * n as f64;
            assert!(
                (g / (w * f) - 1.0).abs() < 1e-6,
                "phase {q} parameter {n}: {g} vs {}",
                w * f
            );
        }
    }
    let d = m.drive_inputs().drive();
    assert_eq!((d.v_dc_of(0), d.v_dc_of(1)), (d.v_dc, 0.8 * d.v_dc));
}

#[test]
fn the_forward_euler_limits_at_the_start_values() {
    let mut m = UsmDrive::from_start_values();
    m.initial_states().unwrap();
    let env = m.explicit_step_limit().unwrap();
    m.vars.params.formulation = vars::Formulation::Instantaneous;
    m.invalidate();
    let inst = m.explicit_step_limit().unwrap();
    println!("USMDrive forward Euler limit: envelope {env:e} s, instantaneous {inst:e} s");
    // at rest the self-locking creep of the still stator: dM_R/domega_R
    // about mu F_N R_w^2 / v_lock = 929 N m s over J = 1e-4, -2/lambda =
    // 2.15e-7 s in both (the instantaneous' stator modes are faster still)
    assert!((2.15e-7..2.16e-7).contains(&env), "{env:e}");
    assert!((5.05e-8..5.07e-8).contains(&inst), "{inst:e}");
    let creep = 2.0 * m.vars.params.j * m.vars.params.v_lock
        / (m.vars.params.mu * 400.0 * m.vars.params.r_w.powi(2));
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
    // as the shell's Instance::validate: its checks from the description,
    // the caches dropped, then the model's own
    let check = |m: &mut UsmDrive, mode, interface| {
        let view = m
            .state_view(interface)
            .expect("USMDrive gives its state view");
        fmi2_shell::state_check::check(&vars::DESCRIPTION, &view, mode, interface)?;
        fmi2_shell::rules::check_integrals(&vars::DESCRIPTION, &vars::RULES, &view)?;
        m.invalidate();
        m.validate(&exp, mode, interface)
    };
    let cs = |m: &mut UsmDrive| check(m, Mode::StepComplete, Interface::CoSimulation);
    assert_eq!(cs(&mut m.clone()), Ok(()));
    type Edit = fn(&mut UsmDrive);
    let edits: [(&str, Edit); 7] = [
        ("not finite", |m| m.vars.x[vars::state::omega_R] = f64::NAN),
        ("square-wave levels", |m| m.vars.own.level[0] = 0.5),
        ("are not those of theta", |m| {
            m.vars.own.level[1] = -m.vars.own.level[1]
        }),
        ("is negative", |m| m.vars.energy[ledger::E_COPPER] = -1.0),
        ("e_end", |m| m.vars.own.e_end = None),
        ("stepper missing", |m| m.vars.own.stepper = None),
        ("initializing", |m| m.vars.own.initializing = true),
    ];
    for (what, edit) in edits {
        let mut bad = m.clone();
        edit(&mut bad);
        let err = cs(&mut bad).expect_err(what);
        assert!(err.contains(what), "{what}: {err}");
    }
    // Model Exchange integrates no energy: a state with energies is refused
    let me = (Mode::ContinuousTimeMode, Interface::ModelExchange);
    let err = check(&mut m.clone(), me.0, me.1).unwrap_err();
    assert!(err.contains("where nothing integrates it"), "{err}");
}

/// contact_law and cT_k reach the physics' law; formulation 1 with
/// contact_law = 2 is refused by the rule drive/build.rs declares (the shell
/// checks it at fmi2ExitInitializationMode: drive/tests/misuse.rs), the
/// message naming both, and the envelope takes it.
#[test]
fn the_contact_law_reaches_the_physics_and_formulation_1_refuses_law_2() {
    let exp = Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    };
    let log = Logger::disabled();
    let mut m = UsmDrive::from_start_values();
    assert_eq!(m.drive_params().law, crate::Law::Rigid);
    m.set(Var::contact_law, Value::Integer(2));
    m.set(Var::cT_k, Value::Real(3e6));
    let law = crate::Law::Compliant(crate::Layer { ct_k: 3e6 });
    assert_eq!(m.drive_params().law, law);
    let mut inst = m.clone();
    inst.set(Var::formulation, Value::Integer(1));
    // the shell checks the rule before the model's exit_initialization
    let e = fmi2_shell::rules::check_parameters(&mut inst).unwrap_err();
    assert!(
        e.contains("contact_law = 2") && e.contains("formulation = 2"),
        "{e}"
    );
    // the envelope takes it, though not from rest: the message says why
    m.enter_initialization(&exp).unwrap();
    let e = m.exit_initialization(&exp, &log).unwrap_err();
    assert!(e.contains("running travelling wave"), "{e}");
}

/// The envelope with contact_law = 2 from a running stator (the rigid
/// start-up's state at 30 ms as start values): initialised, stepped, the
/// layer sticking on part of the contact (0 < stick_fraction < 1).
#[test]
fn the_envelope_steps_with_the_compliant_law_from_a_running_wave() {
    let exp = Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    };
    let log = Logger::disabled();
    let (p, u) = (DriveParams::default(), crate::Inputs::RATED);
    let mut s = State::at_rest(&p, &u).unwrap();
    let mut st = Stepper::new(1e-6, p.formulation).unwrap();
    for k in 0..30 {
        st.advance(&p, &u, &mut s, k as f64 * 1e-3, 1e-3).unwrap();
    }
    let mut m = UsmDrive::from_start_values();
    for (v, x) in [
        (Var::V_dc, u.v_dc),
        (Var::f_s, u.f_s),
        (Var::phase_shift, u.phase_shift),
        (Var::F_N, u.f_n),
        (Var::M_L, u.m_l),
    ] {
        m.set(v, Value::Real(x));
    }
    m.set(Var::equilibrium_start, Value::Boolean(false));
    m.set(Var::contact_law, Value::Integer(2));
    for (k, &i) in state_map(Formulation::Envelope).iter().enumerate() {
        m.set(vars::STATES[i], Value::Real(s.x[k]));
    }
    m.enter_initialization(&exp).unwrap();
    m.exit_initialization(&exp, &log).unwrap();
    for k in 0..2 {
        m.do_step(k as f64 * 1e-3, 1e-3, &log).unwrap();
    }
    let stick = m.get(Var::stick_fraction).unwrap().as_f64();
    assert!(stick > 0.0 && stick < 1.0, "{stick}");
}

/// The FMU state of each physics entry, by name: the physics' order
/// (`usm_drive_physics::state`) written out here, independently of
/// `variables::physics_order`'s arithmetic on the XML's order.
#[test]
fn each_physics_state_maps_onto_the_fmu_state_of_its_name() {
    let stator = [
        (
            "inst_",
            ["i1", "uC1", "w1", "w1_dot", "i2", "uC2", "w2", "w2_dot"],
        ),
        (
            "env_",
            [
                "q1_s", "q1_c", "w1_s", "w1_c", "q2_s", "q2_c", "w2_s", "w2_c",
            ],
        ),
    ];
    let rotor = ["theta", "w_R", "w_R_dot", "omega_R", "phi_R"];
    for (f, (prefix, names)) in [Formulation::Instantaneous, Formulation::Envelope]
        .into_iter()
        .zip(stator)
    {
        let want = names.iter().map(|n| format!("{prefix}{n}"));
        let want: Vec<String> = want.chain(rotor.iter().map(|n| n.to_string())).collect();
        let got: Vec<&str> = state_map(f)
            .iter()
            .map(|&i| vars::STATES[i].info().name)
            .collect();
        assert_eq!(got, want, "{f:?}");
    }
}

/// The generated dispatch answers the outputs that are states by their
/// seeds and the energies by 0, without asking the model for a row.
#[test]
fn the_dispatch_answers_state_outputs_and_energies_without_the_model() {
    let vr = |v: Var| v as u32;
    let unknown = [Var::omega_R, Var::E_in, Var::phi_R, Var::E_retune].map(vr);
    let known = [Var::omega_R, Var::V_dc, Var::omega_R].map(vr);
    let mut out = [f64::NAN; 4];
    vars::directional_rows(&unknown, &known, &[2.0, 5.0, 0.5], &mut out, |_, _| {
        panic!("no row of the model is wanted")
    })
    .unwrap();
    assert_eq!(out, [2.5, 0.0, 0.0, 0.0]);
}
