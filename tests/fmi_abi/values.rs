//! NaN, ±Inf and physically impossible values: refused with fmi2Error and a
//! message naming the function and the variable; never clamped.
use crate::harness::*;

const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

/// Sets `vr = value` in the instance's current mode and asserts the refusal:
/// fmi2Error, the message, and the old value still there.
#[track_caller]
fn assert_refused(i: &Inst, vr: u32, value: f64) {
    let before = i.get_reals(&[vr]);
    let s = i.set_real(vr, value);
    i.expect_error(s, "fmi2SetReal", &[name(vr)]);
    // Error mode still reads: the value is the old one (nothing clamped or applied).
    let (st, after) = i.get_reals(&[vr]);
    if before.0 == OK {
        i.ok(st, "fmi2GetReal in Error mode");
        assert_eq!(
            after[0].to_bits(),
            before.1[0].to_bits(),
            "{} = {value} refused, but the variable changed to {}",
            name(vr),
            after[0]
        );
    }
}

#[test]
fn non_finite_parameters_inputs_and_start_values_are_refused() {
    let i = Inst::new(CS, "nonfinite-inst");
    let all: Vec<u32> = REAL_PARAMETERS
        .iter()
        .chain(&REAL_INPUTS)
        .chain(&STATES)
        .copied()
        .collect();
    for &vr in &all {
        for x in NON_FINITE {
            // Instantiated.
            let s = i.set_real(vr, x);
            i.expect_error(s, "fmi2SetReal", &[name(vr)]);
            i.ok(i.reset(), "fmi2Reset");
            // Initialization Mode: the old value is still read back.
            i.ok(i.enter_init(), "enter");
            assert_refused(&i, vr, x);
            i.ok(i.reset(), "fmi2Reset");
        }
    }
    // The instance still works with its start values afterwards.
    i.initialize(None);
    assert_eq!(i.real(F_N), 400.0);
    i.steps(0.0, 1e-5, 1);
}

#[test]
fn non_finite_inputs_are_refused_while_running() {
    for kind in [CS, ME] {
        let i = Inst::new(kind, "nonfinite-run");
        for &vr in &REAL_INPUTS {
            for x in NON_FINITE {
                i.ok(i.reset(), "fmi2Reset");
                i.initialize(None);
                if kind == ME {
                    i.event_iteration_to_ct();
                }
                assert_refused(&i, vr, x);
            }
        }
    }
}

#[test]
fn a_refused_value_in_a_batch_changes_nothing() {
    let i = Inst::new(CS, "batch");
    i.ok(i.enter_init(), "enter");
    let s = i.set_reals(&[F_N, M_L, N, W1_HAT], &[300.0, 0.1, f64::NAN, 1e-6]);
    i.expect_error(s, "fmi2SetReal", &["n"]);
    assert_eq!(
        i.reals(&[F_N, M_L, N, W1_HAT]),
        vec![400.0, 0.0, 11.0, 0.98e-6]
    );
}

#[test]
fn physically_impossible_values_are_refused_not_clamped() {
    let cases: &[(u32, f64)] = &[
        (N, 0.5),
        (N, 0.0),
        (N, -11.0),
        (A, 0.0),
        (A, -4.5e-3),
        (CN_K, 0.0),
        (CN_K, -1.0),
        (R_W, 0.0),
        (R_W, -0.044),
        (MU, -0.12),
        (MU, -f64::MIN_POSITIVE),
        (F_S, 0.0),
        (F_S, -45e3),
        (M_R, 0.0),
        (M_R, -0.1),
        (J, 0.0),
        (J, -1e-4),
        (D_Z, -1.0),
        (V_LOCK, 0.0),
        (V_LOCK, -1e-4),
        (F_N, -1.0),
        (F_N, -f64::MIN_POSITIVE),
        (W1_HAT, -1e-9),
        (W2_HAT, -1e-9),
    ];
    let i = Inst::new(CS, "impossible");
    for &(vr, x) in cases {
        let s = i.set_real(vr, x);
        i.expect_error(s, "fmi2SetReal", &[name(vr)]);
        i.ok(i.reset(), "fmi2Reset");
        i.ok(i.enter_init(), "enter");
        assert_refused(&i, vr, x);
        i.ok(i.reset(), "fmi2Reset");
    }
    // Inputs out of range while running, too.
    for &(vr, x) in &[(F_N, -1.0), (W1_HAT, -1e-9), (W2_HAT, -1e-6)] {
        i.ok(i.reset(), "fmi2Reset");
        i.initialize(None);
        i.steps(0.0, 1e-5, 1);
        assert_refused(&i, vr, x);
    }
    // The limits themselves are allowed.
    i.ok(i.reset(), "fmi2Reset");
    for &(vr, x) in &[
        (N, 1.0),
        (MU, 0.0),
        (D_Z, 0.0),
        (F_N, 0.0),
        (W1_HAT, 0.0),
        // The physical minima of modelDescription.xml (docs/parameters.md).
        (A, 1e-6),
        (J, 1e-10),
    ] {
        i.ok(i.set_real(vr, x), &format!("{} = {x}", name(vr)));
        i.ok(i.enter_init(), "enter");
        assert_eq!(i.real(vr), x, "{} kept exactly", name(vr));
        i.ok(i.reset(), "fmi2Reset");
    }
}

#[test]
fn enumerations_accept_only_their_items() {
    let i = Inst::new(CS, "enums");
    for vr in [EXCITATION, CONTACT_MODE] {
        for x in [0, 3, -1, i32::MAX, i32::MIN] {
            let s = i.set_integer(vr, x);
            i.expect_error(s, "fmi2SetInteger", &[name(vr)]);
            i.ok(i.reset(), "fmi2Reset");
        }
        for x in [1, 2] {
            i.ok(i.set_integer(vr, x), &format!("{} = {x}", name(vr)));
            i.ok(i.enter_init(), "enter");
            let (s, v) = i.get_integers(&[vr]);
            i.ok(s, "GetInteger");
            assert_eq!(v, vec![x]);
            i.ok(i.reset(), "fmi2Reset");
        }
    }
    // Booleans: any non-zero fmi2Boolean is true.
    let s = unsafe { (api().fmi2SetBoolean)(i.c, &EQUILIBRIUM_START, 1, &0) };
    i.ok(s, "equilibrium_start = false");
}

#[test]
fn period_averaged_contact_needs_sinusoidal_excitation() {
    let i = Inst::new(CS, "consistency");
    i.ok(i.set_integer(EXCITATION, 2), "excitation = 2");
    i.ok(i.set_integer(CONTACT_MODE, 2), "contact_mode = 2");
    i.ok(i.setup_experiment(None, 0.0, None), "setup");
    i.ok(i.enter_init(), "enter");
    let s = i.exit_init();
    i.expect_error(
        s,
        "fmi2ExitInitializationMode",
        &["contact_mode", "excitation"],
    );
    // Either order of setting, and the good combinations work.
    for (e, c) in [(1, 2), (2, 1), (1, 1)] {
        i.ok(i.reset(), "fmi2Reset");
        i.ok(i.set_integer(CONTACT_MODE, c), "contact_mode");
        i.ok(i.set_integer(EXCITATION, e), "excitation");
        i.initialize(None);
    }
}

/// Extreme but finite values: every call answers with a status, and no
/// panic is caught on the way (a caught panic is a bug in the FMU).
#[test]
fn extreme_finite_values_give_statuses_not_panics() {
    let extremes = [f64::MAX, 1e300, 1e-300, f64::MIN_POSITIVE, 5e-324];
    let i = Inst::new(CS, "extreme");
    let mut statuses = Vec::new();
    for &vr in REAL_PARAMETERS.iter().chain(&REAL_INPUTS).chain(&STATES) {
        for &x in &extremes {
            for x in [x, -x] {
                i.ok(i.reset(), "fmi2Reset");
                i.ok(i.setup_experiment(Some(1e-4), 0.0, None), "setup");
                let s = i.set_real(vr, x);
                if s != OK {
                    statuses.push((name(vr), x, "set", s));
                    continue;
                }
                let s = i.enter_init();
                if s == OK {
                    let _ = i.get_reals(&RECORDED);
                    let s = i.exit_init();
                    if s == OK {
                        let s = i.do_step(0.0, 1e-7);
                        let _ = i.get_reals(&RECORDED);
                        statuses.push((name(vr), x, "step", s));
                    } else {
                        statuses.push((name(vr), x, "exit", s));
                    }
                } else {
                    statuses.push((name(vr), x, "enter", s));
                }
            }
        }
    }
    for (n, x, what, s) in &statuses {
        assert!(
            [OK, WARNING, DISCARD, ERROR].contains(s),
            "{n} = {x}: {what} gave status {s}"
        );
    }
    let logs = i.logs();
    let panics: Vec<_> = logs
        .iter()
        .filter(|e| e.message.contains("panic"))
        .collect();
    assert!(panics.is_empty(), "panics caught at the ABI: {panics:#?}");
    let n_errors = statuses.iter().filter(|(_, _, _, s)| *s == ERROR).count();
    let errors_logged = logs.iter().filter(|e| e.level == log::Level::Error).count();
    assert!(
        errors_logged >= n_errors,
        "every fmi2Error is logged: {errors_logged} < {n_errors}"
    );
}

#[test]
fn non_finite_continuous_states_are_refused_naming_the_state() {
    let i = Inst::new(ME, "nonfinite-states");
    // A non-finite state: the message names the state variable.
    for (k, var) in ["w_R", "w_R_dot", "omega_R"].iter().enumerate() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            i.initialize(None);
            i.event_iteration_to_ct();
            let (s, x0) = i.get_states();
            i.ok(s, "fmi2GetContinuousStates");
            let mut x = x0;
            x[k] = bad;
            i.expect_error(i.set_states(&x), "fmi2SetContinuousStates", &[var]);
            let (s, now) = i.get_states();
            i.ok(s, "fmi2GetContinuousStates in Error mode");
            assert_eq!(
                bits(&now),
                bits(&x0),
                "a refused state vector changes nothing"
            );
            i.ok(i.reset(), "fmi2Reset");
        }
    }
}
