//! What a hostile importer tries: unbounded steps, values that overflow the
//! model, impossible FMU states, fmusim's FreeFMUstate misuse, instance
//! names that are not UTF-8.
use crate::dynamics::{cs_at, TOL};
use crate::harness::*;
use fmi_sys::fmi2::*;
use std::f64::consts::FRAC_PI_2;
use std::ptr::null_mut;
use usm_contact::model::vars::Var;

fn last_successful_time(i: &Inst) -> (fmi2Status, f64) {
    let mut t = f64::NAN;
    let s =
        unsafe { (api().fmi2GetRealStatus)(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) };
    (s, t)
}

#[test]
fn a_step_beyond_the_work_budget_is_discarded_where_it_stopped() {
    // The carrier ripple resolved at f_s's maximum, 1 MHz: one second of it
    // needs some 10^8 solver steps, far beyond the budget of one call.
    let i = Inst::with_logging(CS, "budget", true);
    i.ok(
        i.set_reals(&[F_S, PHI_M], &[1e6, -FRAC_PI_2 * 2.0 / 3.0]),
        "f_s, phi_m",
    );
    i.initialize(None);
    let mut before: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut before), "fmi2GetFMUstate");
    let s = i.do_step(0.0, 1.0);
    assert_eq!(s, DISCARD, "{:#?}", i.logs());
    let logs = i.logs();
    assert!(
        logs.iter()
            .any(|e| e.message.contains("fmi2DoStep") && e.message.contains("work budget")),
        "{logs:#?}"
    );
    // Where it stopped: inside the step, and the FMU is there.
    let (s, t) = last_successful_time(&i);
    i.ok(s, "fmi2GetRealStatus(fmi2LastSuccessfulTime) in stepFailed");
    assert!(t > 0.0 && t < 1.0, "stopped at t = {t}");
    assert_eq!(i.real(TIME), t);
    let (s, v) = i.get_reals(&[OMEGA_R, MR_OUT, F_RZ, P_T]);
    i.ok(s, "outputs at the last successful time");
    assert!(v.iter().all(|x| x.is_finite()));
    // stepFailed: no further step; terminate or restore.
    i.expect_error(i.do_step(t, 1e-6), "fmi2DoStep", &["StepFailed"]);
    i.ok(i.set_state(before), "fmi2SetFMUstate back to t = 0");
    i.steps(0.0, 1e-4, 2);
}

#[test]
fn every_parameter_has_physical_bounds() {
    // Beyond each bound by a factor of ten (or an ulp where the bound is 0).
    for vr in [N, A, CN_K, R_W, MU, F_S, M_R, D_Z, J, V_LOCK] {
        let info = usm_contact::model::vars::Var::ALL[vr as usize].info();
        let (min, max) = (info.min.expect("min"), info.max.expect("max"));
        assert!(min < info.start.unwrap_or(0.0) && info.start.unwrap_or(0.0) < max || min == 0.0);
        let i = Inst::new(CS, "bounds");
        let below = if min > 0.0 {
            min / 10.0
        } else {
            -f64::MIN_POSITIVE
        };
        i.expect_error(i.set_real(vr, below), "fmi2SetReal", &[name(vr)]);
        i.ok(i.reset(), "reset");
        i.expect_error(i.set_real(vr, max * 10.0), "fmi2SetReal", &[name(vr)]);
        // At the bounds it runs: initialises and steps, finite.
        for edge in [min.max(f64::MIN_POSITIVE), max] {
            let i = Inst::new(CS, "edge");
            i.ok(i.set_real(vr, edge), "at the bound");
            i.ok(i.setup_experiment(None, 0.0, None), "setup");
            i.ok(i.enter_init(), "enter");
            let s = i.exit_init();
            if s == OK {
                let s = i.do_step(0.0, 1e-5);
                assert!(
                    s == OK || s == DISCARD,
                    "{} = {edge}: {}",
                    name(vr),
                    status_name(s)
                );
                let (s, v) = i.get_reals(&[OMEGA_R, MR_OUT, F_RZ, P_T, F_D1, F_D2]);
                assert!(s != OK || v.iter().all(|x| x.is_finite()));
            } else {
                assert_eq!(s, ERROR, "{} = {edge}", name(vr));
            }
        }
    }
}

#[test]
fn a_tolerance_the_solver_cannot_honour_is_an_error_not_a_warning() {
    for tol in [1e-308, 1e-14] {
        let i = Inst::with_logging(CS, "tol", true);
        i.ok(i.setup_experiment(Some(tol), 0.0, None), "setup");
        i.ok(i.enter_init(), "enter");
        i.expect_error(i.exit_init(), "fmi2ExitInitializationMode", &["tolerance"]);
    }
    let i = cs_at("tol-ok", -FRAC_PI_2, 400.0, 1e-13);
    i.steps(0.0, 1e-5, 1);
}

#[test]
fn start_and_stop_times_must_make_sense() {
    for (t0, stop) in [
        (f64::MAX, None),
        (-f64::MAX, None),
        (1e13, None),
        (0.0, Some(f64::MAX)),
    ] {
        let i = Inst::new(CS, "times");
        i.expect_error(
            i.setup_experiment(None, t0, stop),
            "fmi2SetupExperiment",
            &[],
        );
    }
    // A step that would end beyond the time range.
    let i = Inst::new(CS, "times-step");
    i.ok(i.setup_experiment(None, 1e12, None), "setup at the edge");
    i.ok(i.enter_init(), "enter");
    i.ok(i.exit_init(), "exit");
    i.expect_error(i.do_step(1e12, 1e12), "fmi2DoStep", &[]);
}

#[test]
fn no_non_finite_value_leaves_with_ok() {
    // A force that would overflow the equilibrium is beyond F_N's range:
    // refused when set, naming it.
    for f_n in [1e308, f64::MAX] {
        let i = Inst::with_logging(CS, "overflow", true);
        i.expect_error(i.set_reals(&[F_N], &[f_n]), "fmi2SetReal", &["F_N"]);
    }
    // The largest force on the softest layer: refused at initialisation
    // naming the function, or finite.
    let f_n = Var::F_N.info().max.expect("F_N's maximum");
    for kind in [CS, ME] {
        let i = Inst::with_logging(kind, "overflow", true);
        i.ok(i.set_reals(&[F_N, CN_K], &[f_n, 1e4]), "F_N, cN_k");
        i.ok(i.setup_experiment(None, 0.0, None), "setup");
        i.ok(i.enter_init(), "enter");
        match i.exit_init() {
            OK => {
                let all: Vec<u32> = (0..N_VARS)
                    .filter(|v| ![EXCITATION, CONTACT_MODE, EQUILIBRIUM_START].contains(v))
                    .collect();
                let (s, v) = i.get_reals(&all);
                assert!(s != OK || v.iter().all(|x| x.is_finite()), "{v:?}");
            }
            s => {
                assert_eq!(s, ERROR);
                let logs = i.logs();
                assert!(
                    logs.iter()
                        .any(|e| e.message.contains("fmi2ExitInitializationMode")),
                    "{logs:#?}"
                );
            }
        }
    }
    // ME: states that overflow the right-hand side.
    let i = Inst::new(ME, "me-overflow");
    i.initialize(None);
    i.event_iteration_to_ct();
    i.ok(
        i.set_states(&[-1e308, 0.0, 0.0, 0.0]),
        "fmi2SetContinuousStates",
    );
    let (s, d) = i.get_derivatives();
    assert!(s != OK || d.iter().all(|x| x.is_finite()), "{d:?}");
    let (s, v) = i.get_reals(&[DER_OMEGA_R, DER_W_R_DOT, MR_OUT, F_RZ, P_T]);
    assert!(s != OK || v.iter().all(|x| x.is_finite()), "{v:?}");
    if s == ERROR {
        let logs = i.logs();
        assert!(logs.iter().any(|e| e.message.contains(" = ")), "{logs:#?}");
    }
}

/// The JSON payload of serialised bytes (after the header line).
fn payload(bytes: &[u8]) -> String {
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    String::from_utf8(bytes[nl + 1..].to_vec()).expect("JSON")
}

#[test]
fn every_single_bit_flip_of_a_serialised_state_is_refused() {
    let src = cs_at("flip-src", -FRAC_PI_2, 400.0, TOL);
    src.steps(0.0, 1e-5, 2);
    let mut s: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut s), "get");
    let good = src.serialize(s);
    let i = Inst::new(CS, "flip");
    let mut refused = 0;
    for bit in 0..good.len() * 8 {
        let mut b = good.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        let mut st: fmi2FMUstate = null_mut();
        if i.deserialize(&b, &mut st) != OK {
            refused += 1;
        }
        assert!(st.is_null(), "bit {bit}: a state was handed out");
        i.ok(i.reset(), "reset");
        i.clear_logs();
    }
    eprintln!("{refused} of {} single-bit flips refused", good.len() * 8);
    assert_eq!(refused, good.len() * 8, "every flip refused");
}

#[test]
fn hand_built_impossible_states_are_refused() {
    let src = cs_at("hand-src", -FRAC_PI_2, 400.0, TOL);
    src.steps(0.0, 1e-5, 2);
    let mut s: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut s), "get");
    let json = payload(&src.serialize(s));
    let one = |from: &str, to: &str| -> Vec<u8> {
        assert!(
            json.contains(from),
            "format changed: {from} not in the state"
        );
        reframe(format!("x\n{}", json.replacen(from, to, 1)).as_bytes())
    };
    let atol_1e300 = format!("\"atol\":[{0},{0},{0}]", 1e300f64.to_bits());
    let atol_at = json.find("\"atol\":[").expect("atol");
    let atol_end = atol_at + json[atol_at..].find(']').expect("]") + 1;
    let atol_now = json[atol_at..atol_end].to_string();
    let nominal_at = json.find("\"nominal\":[").expect("nominal");
    let nominal_end = nominal_at + json[nominal_at..].find(']').expect("]") + 1;
    let nominal_now = json[nominal_at..nominal_end].to_string();
    let nominal_1e300 = format!("\"nominal\":[{0},{0},{0}]", 1e300f64.to_bits());
    let cases = [
        (
            "CS state in Continuous-Time Mode",
            one(
                "\"mode\":\"StepComplete\"",
                "\"mode\":\"ContinuousTimeMode\"",
            ),
        ),
        ("solver atol 1e300", one(&atol_now, &atol_1e300)),
        ("solver nominal 1e300", one(&nominal_now, &nominal_1e300)),
        (
            "stop before start",
            one("\"stop_time\":null", "\"stop_time\":-1.0"),
        ),
        (
            "time before start",
            one("\"start_time\":0.0", "\"start_time\":1.0"),
        ),
        (
            "initialising after initialisation",
            one("\"initializing\":false", "\"initializing\":true"),
        ),
    ];
    for (what, bytes) in cases {
        let i = Inst::new(CS, "hand");
        let mut st: fmi2FMUstate = null_mut();
        let status = i.deserialize(&bytes, &mut st);
        assert_eq!(status, ERROR, "{what} was accepted");
        assert!(st.is_null());
    }
}

#[test]
fn a_hand_built_steady_state_hold_is_dropped_not_trusted() {
    // At t = 0 under a non-ideal wave (phi_m = -60 deg, period-averaged so
    // that the right-hand side is constant in time) the rotor is at rest
    // and far from its steady speed: a hold claimed there is false.
    let src = Inst::new(CS, "hold-src");
    src.ok(src.set_reals(&[PHI_M], &[-FRAC_PI_2 * 2.0 / 3.0]), "phi_m");
    src.ok(src.set_integer(CONTACT_MODE, 2), "period-averaged");
    src.initialize(Some(TOL));
    let mut s: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut s), "get");
    let bytes = src.serialize(s);
    let json = payload(&bytes);
    let at = json.find("\"inputs\":").expect("inputs") + 9;
    let end = at + json[at..].find('}').expect("}") + 1;
    let inputs = &json[at..end];
    let forged = reframe(
        format!(
            "x\n{}",
            json.replacen(
                "\"steady_under\":null",
                &format!("\"steady_under\":{inputs}"),
                1
            )
        )
        .as_bytes(),
    );
    assert_ne!(forged, bytes);
    let run = |bytes: &[u8], name: &str| -> Vec<f64> {
        let i = Inst::new(CS, name);
        let mut st: fmi2FMUstate = null_mut();
        i.ok(i.deserialize(bytes, &mut st), "deserialise");
        i.ok(i.set_state(st), "set");
        i.steps(0.0, 1e-3, 20);
        i.reals(&[OMEGA_R, W_R, MR_OUT])
    };
    let honest = run(&bytes, "hold-honest");
    let forged = run(&forged, "hold-forged");
    assert!(honest[0].abs() > 1.0, "the rotor runs up: {honest:?}");
    assert_eq!(
        bits(&forged),
        bits(&honest),
        "the forged hold changed the run"
    );
}

#[test]
fn free_fmu_state_given_the_state_itself_frees_it_with_ok_and_a_logged_warning() {
    let i = Inst::with_logging(CS, "fmusim-free", true);
    i.initialize(None);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get");
    i.clear_logs();
    // fmusim: fmi2FreeFMUstate(c, state) instead of (c, &state).
    let status = unsafe { (api().fmi2FreeFMUstate)(i.c, s as *mut fmi2FMUstate) };
    // fmi2OK: fmusim v0.0.39 stops on any other status (docs/importers.md, "fmusim").
    assert_eq!(status, OK, "{:#?}", i.logs());
    let logs = i.logs();
    assert!(
        logs.iter().any(|e| e.level == log::Level::Warn
            && e.message.contains("fmi2FreeFMUstate")
            && e.message.contains("instead of its address")),
        "{logs:#?}"
    );
    // Freed: no longer usable, and the instance is still fine.
    i.expect_error(i.set_state(s), "fmi2SetFMUstate", &["FMUstate"]);
    i.ok(i.reset(), "reset");
    i.initialize(None);
    i.steps(0.0, 1e-5, 1);
}

#[test]
fn a_non_utf8_instance_name_is_said_in_the_log() {
    init_logging();
    let name = format!("bad\u{fffd}name#{}", unique("u"));
    let mut raw = name.replace('\u{fffd}', "\u{1}").into_bytes();
    let at = raw.iter().position(|&b| b == 1).expect("marker");
    raw[at] = 0xff;
    raw.push(0);
    let guid = cstr(GUID);
    let c = unsafe {
        (api().fmi2Instantiate)(
            raw.as_ptr() as *const std::ffi::c_char,
            CS,
            guid.as_ptr(),
            c"file:///nonexistent".as_ptr(),
            callbacks(),
            0,
            1,
        )
    };
    assert!(!c.is_null(), "a non-UTF-8 name is accepted");
    let logs = take_logs(&name);
    unsafe { (api().fmi2FreeInstance)(c) };
    assert!(
        logs.iter().any(|e| e.message.contains("not UTF-8")),
        "{logs:#?}"
    );
}

/// Forged FMU states (docs/reliability.md, "FMU states") through the C ABI:
/// states whose content is impossible, the checksum recomputed, are refused by
/// fmi2DeSerializeFMUstate with an error naming the function and the field; the
/// model-level cases of both paths (set and deserialise) are tests/state_roundtrip.rs.
#[test]
fn forged_states_with_a_valid_checksum_are_refused_naming_the_field() {
    use serde_json::json;
    let src = cs_at("forge-src", -FRAC_PI_2, 400.0, TOL);
    let vr = [M_L];
    let (order, value) = ([1], [30.0]);
    let s = unsafe {
        (api().fmi2SetRealInputDerivatives)(src.c, vr.as_ptr(), 1, order.as_ptr(), value.as_ptr())
    };
    src.ok(s, "fmi2SetRealInputDerivatives");
    let t = src.steps(0.0, 1e-5, 2);
    let mut st: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut st), "get");
    let good: serde_json::Value = serde_json::from_str(&payload(&src.serialize(st))).expect("JSON");
    let with = |pointer: &str, v: serde_json::Value| {
        let mut j = good.clone();
        *j.pointer_mut(pointer).expect(pointer) = v;
        reframe(format!("x\n{j}").as_bytes())
    };
    let cases = [
        (
            "anchor after the time",
            with("/model/vars/anchor", json!([0.5, t + 1.0])),
            vec!["carrier anchor", "does not match the time"],
        ),
        (
            "theta = 1e15",
            with("/model/vars/x/3", json!(1e15)),
            vec!["theta", "2 pi f_s,max"],
        ),
        (
            "an input derivative from the future",
            with("/model/vars/rates/t_ref/2", json!(t + 1.0)),
            vec!["M_L", "t_ref"],
        ),
        (
            "energies without integrate_energies",
            with("/model/vars/params/integrate_energies", json!(false)),
            vec!["E_n", "integrate_energies"],
        ),
    ];
    for (what, bytes, words) in cases {
        let i = Inst::new(CS, "forged");
        let mut d: fmi2FMUstate = null_mut();
        let status = i.deserialize(&bytes, &mut d);
        i.expect_error(status, "fmi2DeSerializeFMUstate", &words);
        assert!(d.is_null(), "{what}: a state was handed out");
    }
}

fn set_input_derivative(i: &Inst, vr: u32, order: i32, value: f64) -> fmi2Status {
    unsafe { (api().fmi2SetRealInputDerivatives)(i.c, &vr, 1, &order, &value) }
}

/// Inputs along their derivatives (docs/reliability.md): an input along its
/// derivatives obeys the bounds of a value set directly. The fuzzer's case
/// (w1_dot, min −1e3 m/s, driven down at −1e8 m/s²) and a parabola that peaks
/// past w1's max inside the step while both ends are in range: each step is refused with
/// fmi2Discard before any work, the values unchanged, the message naming
/// the variable, the value, the time, the bound and the longest step; the
/// step it names then succeeds. On main before the fix both steps
/// returned fmi2OK.
#[test]
fn a_step_carrying_an_input_past_its_bound_along_its_derivatives_is_discarded() {
    let cases: [(u32, [f64; 2], f64, &[&str]); 2] = [
        (
            W1_DOT,
            [-1e8, 0.0],
            2e-5,
            &[
                "w1_dot along its input derivatives",
                "would be -2000.0000000000002 at t = 2e-5 s",
                "below its minimum -1000.0",
                // 1e-5 s to rounding: −1e8 · 1e-5 is −1000.0000000000001
                "the longest step from t0 = 0.0 s within it is 9.999999999999999e-6 s",
            ],
        ),
        (
            // w1 = 1e-4 (4.4 s/τ − 4.4 s²/τ²), τ = 1e-5 s: 1.1e-4 m at τ/2
            W1,
            [44.0, -8.8e6],
            1e-5,
            &[
                "w1 along its input derivatives",
                "at t = 5e-6 s",
                "above its maximum 0.0001",
                "leaves its range at t = ",
            ],
        ),
    ];
    for (vr, [d1, d2], h, words) in cases {
        let i = Inst::with_logging(CS, "along", true);
        i.initialize(None);
        let mut before: fmi2FMUstate = null_mut();
        i.ok(i.get_state(&mut before), "fmi2GetFMUstate");
        let set = |i: &Inst| {
            i.ok(set_input_derivative(i, vr, 1, d1), "order 1");
            if d2 != 0.0 {
                i.ok(set_input_derivative(i, vr, 2, d2), "order 2");
            }
        };
        set(&i);
        let all = real_vrs();
        let was = i.get_reals(&all);
        i.clear_logs();
        assert_eq!(i.do_step(0.0, h), DISCARD, "{}: {:#?}", name(vr), i.logs());
        let msg: String = i.logs().iter().map(|e| e.message.clone() + "\n").collect();
        for w in words.iter().chain(&["fmi2DoStep", "nothing was computed"]) {
            assert!(msg.contains(w), "{w:?} not in {msg}");
        }
        assert_eq!(i.get_reals(&all), was, "{}: the state moved", name(vr));
        assert_eq!(last_successful_time(&i), (OK, 0.0));
        // the longest step the message names, from the state saved before
        let longest: f64 = msg
            .split("within it is ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|x| x.parse().ok())
            .expect("a longest step in the message");
        assert!(longest > 0.0 && longest < h, "longest {longest}");
        i.ok(i.set_state(before), "fmi2SetFMUstate");
        set(&i);
        i.ok(i.do_step(0.0, longest), "the longest step within the bound");
        let info = Var::ALL[vr as usize].info();
        let u = i.real(vr);
        assert!(
            info.min.is_none_or(|m| u >= m) && info.max.is_none_or(|m| u <= m),
            "{} = {u} after the longest step",
            name(vr)
        );
    }
}
