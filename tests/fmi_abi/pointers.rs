//! NULL and foreign pointers, unknown value references, wrong types.
use crate::harness::*;
use fmi_sys::fmi2::*;
use std::ptr::{null, null_mut};
use usm_contact::model::vars::N_STATES;

/// (function, what is NULL, the call).
type Case<'a> = (&'a str, &'a str, Box<dyn Fn() -> fmi2Status + 'a>);

#[test]
fn null_component_is_an_error_for_every_function() {
    let results = call_all(api(), null_mut(), F_N, N_STATES);
    assert_eq!(results.len(), 40);
    for (f, s) in results {
        assert_status(s, ERROR, &format!("{f}(NULL component)"));
    }
    // fmi2FreeInstance(NULL) returns nothing and must not crash.
    unsafe { (api().fmi2FreeInstance)(null_mut()) };
}

#[test]
fn foreign_component_pointer_is_an_error() {
    // Not made by fmi2Instantiate: zeroed memory, large enough for any read.
    let mut junk = vec![0u64; 1 << 14];
    let c = junk.as_mut_ptr() as fmi2Component;
    for (f, s) in call_all(api(), c, F_N, N_STATES) {
        assert_status(s, ERROR, &format!("{f}(foreign component)"));
    }
    unsafe { (api().fmi2FreeInstance)(c) };
    assert!(
        junk.iter().all(|&w| w == 0),
        "a foreign component must not be written to"
    );
    // Misaligned pointer.
    let c = (junk.as_mut_ptr() as *mut u8).wrapping_add(1) as fmi2Component;
    for (f, s) in call_all(api(), c, F_N, N_STATES) {
        assert_status(s, ERROR, &format!("{f}(misaligned component)"));
    }
}

/// A CS instance in Initialization Mode (everything readable and settable).
fn in_init(prefix: &str) -> Inst {
    let inst = Inst::new(CS, prefix);
    inst.ok(
        inst.setup_experiment(None, 0.0, None),
        "fmi2SetupExperiment",
    );
    inst.ok(inst.enter_init(), "fmi2EnterInitializationMode");
    inst
}

/// Back to Initialization Mode after an error.
fn again(inst: &Inst) {
    inst.ok(inst.reset(), "fmi2Reset");
    inst.ok(inst.enter_init(), "fmi2EnterInitializationMode");
}

#[test]
fn null_arrays_with_nvr_are_errors() {
    let a = api();
    let inst = in_init("null-arrays");
    let c = inst.c;
    let vr = [F_N];
    let bvr = [EQUILIBRIUM_START];
    let ivr = [EXCITATION];
    let r = [0.0];
    let i = [0i32];
    let s: [fmi2String; 1] = [null()];
    let cases: Vec<Case> = vec![
        (
            "fmi2GetReal",
            "vr",
            Box::new(|| unsafe { (a.fmi2GetReal)(c, null(), 1, r.as_ptr() as *mut f64) }),
        ),
        (
            "fmi2GetReal",
            "value",
            Box::new(|| unsafe { (a.fmi2GetReal)(c, vr.as_ptr(), 1, null_mut()) }),
        ),
        (
            "fmi2SetReal",
            "vr",
            Box::new(|| unsafe { (a.fmi2SetReal)(c, null(), 1, r.as_ptr()) }),
        ),
        (
            "fmi2SetReal",
            "value",
            Box::new(|| unsafe { (a.fmi2SetReal)(c, vr.as_ptr(), 1, null()) }),
        ),
        (
            "fmi2GetInteger",
            "vr",
            Box::new(|| unsafe { (a.fmi2GetInteger)(c, null(), 1, i.as_ptr() as *mut i32) }),
        ),
        (
            "fmi2GetInteger",
            "value",
            Box::new(|| unsafe { (a.fmi2GetInteger)(c, ivr.as_ptr(), 1, null_mut()) }),
        ),
        (
            "fmi2SetInteger",
            "vr",
            Box::new(|| unsafe { (a.fmi2SetInteger)(c, null(), 1, i.as_ptr()) }),
        ),
        (
            "fmi2SetInteger",
            "value",
            Box::new(|| unsafe { (a.fmi2SetInteger)(c, ivr.as_ptr(), 1, null()) }),
        ),
        (
            "fmi2GetBoolean",
            "vr",
            Box::new(|| unsafe { (a.fmi2GetBoolean)(c, null(), 1, i.as_ptr() as *mut i32) }),
        ),
        (
            "fmi2GetBoolean",
            "value",
            Box::new(|| unsafe { (a.fmi2GetBoolean)(c, bvr.as_ptr(), 1, null_mut()) }),
        ),
        (
            "fmi2SetBoolean",
            "vr",
            Box::new(|| unsafe { (a.fmi2SetBoolean)(c, null(), 1, i.as_ptr()) }),
        ),
        (
            "fmi2SetBoolean",
            "value",
            Box::new(|| unsafe { (a.fmi2SetBoolean)(c, bvr.as_ptr(), 1, null()) }),
        ),
        (
            "fmi2GetString",
            "vr",
            Box::new(|| unsafe { (a.fmi2GetString)(c, null(), 1, s.as_ptr() as *mut fmi2String) }),
        ),
        (
            "fmi2GetString",
            "value",
            Box::new(|| unsafe { (a.fmi2GetString)(c, vr.as_ptr(), 1, null_mut()) }),
        ),
        (
            "fmi2SetString",
            "vr",
            Box::new(|| unsafe { (a.fmi2SetString)(c, null(), 1, s.as_ptr()) }),
        ),
        (
            "fmi2SetDebugLogging",
            "categories",
            Box::new(|| unsafe { (a.fmi2SetDebugLogging)(c, 1, 2, null()) }),
        ),
        (
            "fmi2GetFMUstate",
            "FMUstate",
            Box::new(|| unsafe { (a.fmi2GetFMUstate)(c, null_mut()) }),
        ),
        (
            "fmi2FreeFMUstate",
            "FMUstate",
            Box::new(|| unsafe { (a.fmi2FreeFMUstate)(c, null_mut()) }),
        ),
        (
            "fmi2SetFMUstate",
            "FMUstate",
            Box::new(|| unsafe { (a.fmi2SetFMUstate)(c, null_mut()) }),
        ),
        (
            "fmi2DeSerializeFMUstate",
            "serializedState",
            Box::new(|| unsafe {
                let mut st = null_mut();
                (a.fmi2DeSerializeFMUstate)(c, null(), 10, &mut st)
            }),
        ),
    ];
    for (f, what, call) in &cases {
        inst.expect_error(call(), f, &[what]);
        again(&inst);
    }
    // nvr = 0 with NULL arrays is a valid empty call.
    unsafe {
        inst.ok(
            (a.fmi2GetReal)(c, null(), 0, null_mut()),
            "fmi2GetReal(nvr = 0)",
        );
        inst.ok(
            (a.fmi2SetReal)(c, null(), 0, null()),
            "fmi2SetReal(nvr = 0)",
        );
        inst.ok(
            (a.fmi2GetInteger)(c, null(), 0, null_mut()),
            "fmi2GetInteger(nvr = 0)",
        );
        inst.ok(
            (a.fmi2SetInteger)(c, null(), 0, null()),
            "fmi2SetInteger(nvr = 0)",
        );
        inst.ok(
            (a.fmi2GetBoolean)(c, null(), 0, null_mut()),
            "fmi2GetBoolean(nvr = 0)",
        );
        inst.ok(
            (a.fmi2SetBoolean)(c, null(), 0, null()),
            "fmi2SetBoolean(nvr = 0)",
        );
        inst.ok(
            (a.fmi2GetString)(c, null(), 0, null_mut()),
            "fmi2GetString(nvr = 0)",
        );
        inst.ok(
            (a.fmi2SetString)(c, null(), 0, null()),
            "fmi2SetString(nvr = 0)",
        );
        inst.ok(
            (a.fmi2SetDebugLogging)(c, 1, 0, null()),
            "fmi2SetDebugLogging(0 categories)",
        );
    }
    // A NULL entry inside the category array.
    let cats: [fmi2String; 1] = [null()];
    inst.expect_error(
        unsafe { (a.fmi2SetDebugLogging)(c, 1, 1, cats.as_ptr()) },
        "fmi2SetDebugLogging",
        &["category"],
    );
}

#[test]
fn null_arrays_of_model_exchange_and_co_simulation_functions() {
    let a = api();
    // ME, Continuous-Time Mode.
    let inst = Inst::new(ME, "null-me");
    let me_ct = |inst: &Inst| {
        inst.ok(inst.reset(), "fmi2Reset");
        inst.initialize(None);
        inst.event_iteration_to_ct();
    };
    let c = inst.c;
    let cases: Vec<Case> = vec![
        (
            "fmi2SetContinuousStates",
            "x",
            Box::new(move || unsafe { (a.fmi2SetContinuousStates)(c, null(), 3) }),
        ),
        (
            "fmi2GetContinuousStates",
            "x",
            Box::new(move || unsafe { (a.fmi2GetContinuousStates)(c, null_mut(), 3) }),
        ),
        (
            "fmi2GetDerivatives",
            "derivatives",
            Box::new(move || unsafe { (a.fmi2GetDerivatives)(c, null_mut(), 3) }),
        ),
        (
            "fmi2GetNominalsOfContinuousStates",
            "x_nominal",
            Box::new(move || unsafe { (a.fmi2GetNominalsOfContinuousStates)(c, null_mut(), 3) }),
        ),
        (
            "fmi2CompletedIntegratorStep",
            "enterEventMode",
            Box::new(move || unsafe { (a.fmi2CompletedIntegratorStep)(c, 1, null_mut(), &mut 0) }),
        ),
        (
            "fmi2CompletedIntegratorStep",
            "terminateSimulation",
            Box::new(move || unsafe { (a.fmi2CompletedIntegratorStep)(c, 1, &mut 0, null_mut()) }),
        ),
    ];
    for (f, what, call) in &cases {
        me_ct(&inst);
        inst.expect_error(call(), f, &[what]);
    }
    me_ct(&inst);
    inst.ok(inst.enter_event_mode(), "fmi2EnterEventMode");
    inst.expect_error(
        unsafe { (a.fmi2NewDiscreteStates)(c, null_mut()) },
        "fmi2NewDiscreteStates",
        &["eventInfo"],
    );
    // Wrong lengths.
    me_ct(&inst);
    let x = [0.0; 2];
    inst.expect_error(
        unsafe { (a.fmi2SetContinuousStates)(c, x.as_ptr(), 2) },
        "fmi2SetContinuousStates",
        &["nx"],
    );
    me_ct(&inst);
    let mut x = [0.0; 5];
    inst.expect_error(
        unsafe { (a.fmi2GetDerivatives)(c, x.as_mut_ptr(), 5) },
        "fmi2GetDerivatives",
        &["nx"],
    );
    me_ct(&inst);
    inst.expect_error(
        unsafe { (a.fmi2GetEventIndicators)(c, x.as_mut_ptr(), 1) },
        "fmi2GetEventIndicators",
        &["ni"],
    );
    me_ct(&inst);
    inst.ok(
        unsafe { (a.fmi2GetEventIndicators)(c, null_mut(), 0) },
        "fmi2GetEventIndicators(ni = 0)",
    );

    // CS status getters with NULL value.
    let cs = Inst::new(CS, "null-cs");
    cs.initialize(None);
    cs.expect_error(
        unsafe { (a.fmi2GetRealStatus)(cs.c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()) },
        "fmi2GetRealStatus",
        &["value"],
    );
    cs.ok(cs.reset(), "fmi2Reset");
    cs.initialize(None);
    cs.expect_error(
        unsafe { (a.fmi2GetBooleanStatus)(cs.c, fmi2StatusKind_fmi2Terminated, null_mut()) },
        "fmi2GetBooleanStatus",
        &["value"],
    );
}

#[test]
fn unknown_value_references_are_errors() {
    let inst = in_init("unknown-vr");
    for vr in [N_VARS, N_VARS + 1, 1000, u32::MAX] {
        let (s, _) = inst.get_reals(&[F_N, vr]);
        inst.expect_error(s, "fmi2GetReal", &[&vr.to_string()]);
        again(&inst);
        let s = inst.set_reals(&[vr], &[1.0]);
        inst.expect_error(s, "fmi2SetReal", &[&vr.to_string()]);
        again(&inst);
        let (s, _) = inst.get_integers(&[vr]);
        inst.expect_error(s, "fmi2GetInteger", &[&vr.to_string()]);
        again(&inst);
        let s = inst.set_integer(vr, 1);
        inst.expect_error(s, "fmi2SetInteger", &[&vr.to_string()]);
        again(&inst);
        let (s, _) = inst.get_booleans(&[vr]);
        inst.expect_error(s, "fmi2GetBoolean", &[&vr.to_string()]);
        again(&inst);
        let s = inst.set_boolean(vr, true);
        inst.expect_error(s, "fmi2SetBoolean", &[&vr.to_string()]);
        again(&inst);
    }
    // A refused set with a known and an unknown reference changes nothing.
    let s = inst.set_reals(&[F_N, 999], &[123.0, 1.0]);
    inst.expect_error(s, "fmi2SetReal", &["999"]);
    assert_eq!(
        inst.real(F_N),
        400.0,
        "nothing of a refused fmi2SetReal is applied"
    );
}

#[test]
fn every_variable_reads_with_its_own_type_only() {
    let inst = in_init("types");
    // Reals.
    let reals = real_vrs();
    let (s, v) = inst.get_reals(&reals);
    inst.ok(s, "fmi2GetReal(all Reals)");
    assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
    let (s, v) = inst.get_integers(&[EXCITATION, CONTACT_MODE]);
    inst.ok(s, "fmi2GetInteger(enumerations)");
    assert_eq!(v, vec![1, 1]);
    let (s, v) = inst.get_booleans(&[EQUILIBRIUM_START, INTEGRATE_ENERGIES]);
    inst.ok(s, "fmi2GetBoolean");
    assert_eq!(v, vec![1, 1]);

    let (s, _) = inst.get_integers(&[F_N]);
    inst.expect_error(s, "fmi2GetInteger", &["F_N"]);
    again(&inst);
    let (s, _) = inst.get_reals(&[EXCITATION]);
    inst.expect_error(s, "fmi2GetReal", &["excitation"]);
    again(&inst);
    let (s, _) = inst.get_booleans(&[OMEGA_R]);
    inst.expect_error(s, "fmi2GetBoolean", &["omega_R"]);
    again(&inst);
    let (s, _) = inst.get_reals(&[EQUILIBRIUM_START]);
    inst.expect_error(s, "fmi2GetReal", &["equilibrium_start"]);
    again(&inst);
    let s = inst.set_integer(F_N, 300);
    inst.expect_error(s, "fmi2SetInteger", &["F_N"]);
    again(&inst);
    let s = inst.set_real(CONTACT_MODE, 1.0);
    inst.expect_error(s, "fmi2SetReal", &["contact_mode"]);
    again(&inst);
    let s = inst.set_boolean(M_L, true);
    inst.expect_error(s, "fmi2SetBoolean", &["M_L"]);
    again(&inst);
    let s = inst.set_integer(EQUILIBRIUM_START, 1);
    inst.expect_error(s, "fmi2SetInteger", &["equilibrium_start"]);
    again(&inst);
    // No String variables at all.
    let mut out: [fmi2String; 1] = [null()];
    let s = unsafe { (api().fmi2GetString)(inst.c, [F_N].as_ptr(), 1, out.as_mut_ptr()) };
    inst.expect_error(s, "fmi2GetString", &["F_N"]);
    again(&inst);
    let val = cstr("x");
    let s = unsafe { (api().fmi2SetString)(inst.c, [F_N].as_ptr(), 1, [val.as_ptr()].as_ptr()) };
    assert_eq!(s, ERROR);
    let logs = inst.logs();
    assert!(
        logs.iter().any(|e| e.message.contains("fmi2SetString")),
        "{logs:#?}"
    );
}

#[test]
fn calculated_variables_cannot_be_set() {
    let inst = in_init("calculated");
    for vr in [
        TIME,
        DER_W_R,
        DER_W_R_DOT,
        DER_OMEGA_R,
        MR_OUT,
        F_RZ,
        P_T,
        F_D1,
        F_D2,
        P_N,
        P_M,
        KX_0,
        KX_C,
        D_SP,
        W_HAT,
        V_H_HAT,
        SPEED_RPM,
    ] {
        let s = inst.set_real(vr, 1.0);
        inst.expect_error(s, "fmi2SetReal", &[name(vr)]);
        again(&inst);
    }
}

#[test]
fn refused_derivative_requests_and_cancel_step_are_errors_that_say_so() {
    let inst = in_init("unsupported");
    let a = api();
    // m_R is a parameter: neither a derivative or output (unknown) nor a
    // state or continuous input (known) of a directional derivative.
    let vr = [M_R];
    let mut out = [0.0];
    let s = unsafe {
        (a.fmi2GetDirectionalDerivative)(
            inst.c,
            vr.as_ptr(),
            1,
            vr.as_ptr(),
            1,
            [1.0].as_ptr(),
            out.as_mut_ptr(),
        )
    };
    inst.expect_error(s, "fmi2GetDirectionalDerivative", &["m_R"]);
    again(&inst);
    // Output derivatives are not available in Initialization Mode (input
    // derivatives are supported: tests/fmi_abi/derivatives.rs).
    let s = unsafe {
        (a.fmi2GetRealOutputDerivatives)(inst.c, vr.as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
    };
    inst.expect_error(s, "fmi2GetRealOutputDerivatives", &[]);
    again(&inst);
    inst.expect_error(unsafe { (a.fmi2CancelStep)(inst.c) }, "fmi2CancelStep", &[]);
}
