//! The guards every entry point passes before the model is asked: the
//! component pointer, NULL arrays, lengths, value references, types,
//! ranges and finiteness. Each refusal is fmi2Error with a message naming
//! the function and what was wrong, and changes nothing.
use std::ptr::{null, null_mut};

use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;
use crate::standard::TABLE;

const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const Y: u32 = Var::y as u32;
const DER_X: u32 = Var::der_x as u32;

/// Every function that takes a component, called with `c` and otherwise
/// valid arguments: (name, status).
pub fn call_all(c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let a = api();
    let vr = [U];
    let (mut r, mut i, mut st) = ([0.0f64; 2], [0i32; 2], OK);
    let mut s: [fmi2String; 1] = [null()];
    let mut state: fmi2FMUstate = null_mut();
    let (mut size, mut bytes) = (0usize, [0 as fmi2Byte; 16]);
    let mut info = fmi2EventInfo::default();
    let (mut b1, mut b2) = (0, 0);
    let cat = cstr("logAll");
    let (cats, order, rp, ip) = ([cat.as_ptr()], [1i32], r.as_mut_ptr(), i.as_mut_ptr());
    let (v, sp, bp) = (vr.as_ptr(), s.as_mut_ptr(), bytes.as_mut_ptr());
    use fmi2StatusKind_fmi2DoStepStatus as DO_STEP;
    use fmi2StatusKind_fmi2LastSuccessfulTime as LAST;
    /// (name, status) of `fmi2F(c, args..)` for each `fmi2F(args..)`.
    macro_rules! each {
        ($($f:ident($($arg:expr),*)),* $(,)?) => {
            vec![$((stringify!($f), (a.$f)(c, $($arg),*))),*]
        };
    }
    // SAFETY: every pointer but the component is valid for its length.
    unsafe {
        each![
            fmi2SetDebugLogging(1, 1, cats.as_ptr()),
            fmi2SetupExperiment(0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(),
            fmi2ExitInitializationMode(),
            fmi2Terminate(),
            fmi2Reset(),
            fmi2GetReal(v, 1, rp),
            fmi2GetInteger(v, 1, ip),
            fmi2GetBoolean(v, 1, ip),
            fmi2GetString(v, 1, sp),
            fmi2SetReal(v, 1, rp),
            fmi2SetInteger(v, 1, ip),
            fmi2SetBoolean(v, 1, ip),
            fmi2SetString(v, 1, sp),
            fmi2GetFMUstate(&mut state),
            fmi2SetFMUstate(state),
            fmi2FreeFMUstate(&mut state),
            fmi2SerializedFMUstateSize(state, &mut size),
            fmi2SerializeFMUstate(state, bp, 16),
            fmi2DeSerializeFMUstate(bp, 16, &mut state),
            fmi2GetDirectionalDerivative(v, 1, v, 1, rp, rp),
            fmi2EnterEventMode(),
            fmi2NewDiscreteStates(&mut info),
            fmi2EnterContinuousTimeMode(),
            fmi2CompletedIntegratorStep(1, &mut b1, &mut b2),
            fmi2SetTime(0.0),
            fmi2SetContinuousStates(rp, 1),
            fmi2GetDerivatives(rp, 1),
            fmi2GetEventIndicators(rp, 0),
            fmi2GetContinuousStates(rp, 1),
            fmi2GetNominalsOfContinuousStates(rp, 1),
            fmi2SetRealInputDerivatives(v, 1, order.as_ptr(), rp),
            fmi2GetRealOutputDerivatives(v, 1, order.as_ptr(), rp),
            fmi2DoStep(0.0, 1e-3, 1),
            fmi2CancelStep(),
            fmi2GetStatus(DO_STEP, &mut st),
            fmi2GetRealStatus(LAST, rp),
            fmi2GetIntegerStatus(DO_STEP, ip),
            fmi2GetBooleanStatus(fmi2StatusKind_fmi2Terminated, ip),
            fmi2GetStringStatus(fmi2StatusKind_fmi2PendingStatus, sp),
        ]
    }
}

#[test]
fn call_all_calls_the_40_functions_of_the_standards_table() {
    let mut names: Vec<&str> = call_all(null_mut()).iter().map(|(f, _)| *f).collect();
    let skip = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2Instantiate",
        "fmi2FreeInstance",
    ];
    let mut table: Vec<&str> = TABLE
        .iter()
        .map(|(f, _, _)| *f)
        .filter(|f| !skip.contains(f))
        .collect();
    names.sort_unstable();
    table.sort_unstable();
    assert_eq!(names, table);
}

#[test]
fn a_null_or_misaligned_component_is_an_error_for_every_function() {
    for (f, s) in call_all(null_mut()) {
        assert_eq!(s, ERROR, "{f}(NULL)");
    }
    let mut words = vec![0u64; 4096];
    let misaligned = (words.as_mut_ptr() as *mut u8).wrapping_add(1) as fmi2Component;
    for (f, s) in call_all(misaligned) {
        assert_eq!(s, ERROR, "{f}(misaligned)");
    }
    assert!(words.iter().all(|&w| w == 0), "nothing written");
    unsafe { (api().fmi2FreeInstance)(null_mut()) };
}

#[test]
fn instantiate_refuses_a_wrong_guid_name_or_type() {
    let a = api();
    let name = unique("inst");
    assert!(instantiate(a, Some(&name), CS, Some("{wrong}"), true).is_null());
    let log = take_logs(&name);
    assert!(log.iter().any(|e| e.message.contains("GUID")), "{log:?}");
    assert!(instantiate(a, None, CS, Some(guid()), true).is_null());
    assert!(instantiate(a, Some(""), ME, Some(guid()), true).is_null());
    assert!(instantiate(a, Some(&name), CS, None, true).is_null());
    assert!(instantiate(a, Some(&name), 7, Some(guid()), true).is_null());
    let log = take_logs(&name);
    assert!(
        log.iter().any(|e| e.message.contains("fmuType = 7")),
        "{log:?}"
    );
    assert_eq!(c_str(unsafe { (a.fmi2GetVersion)() }), "2.0");
    assert_eq!(c_str(unsafe { (a.fmi2GetTypesPlatform)() }), "default");
}

/// In Initialization Mode, where every getter and setter is allowed.
fn in_init() -> Inst {
    let i = Inst::new(api(), CS, "guards");
    i.ok(i.setup(None), "setup");
    i.ok(i.enter_init(), "enter");
    i
}

/// `call` on a fresh instance in Initialization Mode is an error whose
/// message contains `words` (an error leaves the instance in Error mode).
#[track_caller]
fn refused(call: impl Fn(&Inst) -> fmi2Status, words: &[&str]) {
    let i = in_init();
    i.expect_error(call(&i), words);
}

#[test]
fn null_arrays_with_a_length_are_errors_that_name_the_array() {
    let a = api();
    let mut r = [0.0];
    let rp = r.as_mut_ptr();
    let mut st: fmi2FMUstate = null_mut();
    let sp: *mut fmi2FMUstate = &mut st;
    unsafe {
        refused(
            |i| (a.fmi2GetReal)(i.c, null(), 1, rp),
            &["fmi2GetReal", "vr", "NULL"],
        );
        refused(
            |i| (a.fmi2GetReal)(i.c, &U, 1, null_mut()),
            &["fmi2GetReal", "value", "NULL"],
        );
        refused(
            |i| (a.fmi2SetReal)(i.c, &U, 1, null()),
            &["fmi2SetReal", "value"],
        );
        refused(
            |i| (a.fmi2SetReal)(i.c, null(), 1, rp),
            &["fmi2SetReal", "vr"],
        );
        refused(
            |i| (a.fmi2GetDirectionalDerivative)(i.c, &Y, 1, &U, 1, null(), rp),
            &["fmi2GetDirectionalDerivative", "dvKnown"],
        );
        refused(
            |i| (a.fmi2SetRealInputDerivatives)(i.c, &U, 1, null(), rp),
            &["fmi2SetRealInputDerivatives", "order"],
        );
        refused(
            |i| (a.fmi2GetFMUstate)(i.c, null_mut()),
            &["fmi2GetFMUstate", "FMUstate"],
        );
        refused(
            |i| (a.fmi2DeSerializeFMUstate)(i.c, null(), 8, sp),
            &["serializedState"],
        );
        refused(
            |i| (a.fmi2SetDebugLogging)(i.c, 1, 2, null()),
            &["categories"],
        );
    }
    // Length 0 with NULL arrays is nothing to do.
    let i = in_init();
    unsafe {
        i.ok(
            (a.fmi2GetReal)(i.c, null(), 0, null_mut()),
            "empty fmi2GetReal",
        );
        i.ok((a.fmi2SetReal)(i.c, null(), 0, null()), "empty fmi2SetReal");
    }
}

#[test]
fn a_state_vector_of_the_wrong_length_is_an_error() {
    let i = Inst::new(api(), ME, "lengths");
    i.initialize(None);
    i.to_continuous_time();
    for n in [0, 2] {
        i.expect_error(
            i.get_states(n).0,
            &["fmi2GetContinuousStates", &format!("nx = {n}")],
        );
        let i = Inst::new(api(), ME, "lengths");
        i.initialize(None);
        i.to_continuous_time();
        i.expect_error(i.get_derivatives(n).0, &["fmi2GetDerivatives", "1 states"]);
        let i = Inst::new(api(), ME, "lengths");
        i.initialize(None);
        i.to_continuous_time();
        i.expect_error(i.set_states(&vec![1.0; n]), &["fmi2SetContinuousStates"]);
    }
}

#[test]
fn unknown_value_references_are_errors_that_name_them() {
    let i = in_init();
    i.expect_error(i.get_reals(&[6]).0, &["fmi2GetReal", "6"]);
    let i = in_init();
    i.expect_error(
        i.set_real(u32::MAX, 1.0),
        &["fmi2SetReal", &u32::MAX.to_string()],
    );
    let i = in_init();
    i.expect_error(i.directional(&[99], &[X], &[1.0]).0, &["99"]);
}

#[test]
fn every_variable_reads_with_its_own_type_only() {
    let a = api();
    for v in Var::ALL {
        let i = in_init();
        let vr = v as u32;
        let mut n = 0;
        i.expect_error(
            unsafe { (a.fmi2GetInteger)(i.c, &vr, 1, &mut n) },
            &[v.info().name, "fmi2GetInteger"],
        );
        let i = in_init();
        i.expect_error(
            unsafe { (a.fmi2GetBoolean)(i.c, &vr, 1, &mut n) },
            &[v.info().name],
        );
        let i = in_init();
        let mut s: fmi2String = null();
        i.expect_error(
            unsafe { (a.fmi2GetString)(i.c, &vr, 1, &mut s) },
            &[v.info().name],
        );
        let i = in_init();
        i.ok(i.get_reals(&[vr]).0, v.info().name);
    }
    let i = in_init();
    i.expect_error(unsafe { (a.fmi2SetInteger)(i.c, &U, 1, &3) }, &["u"]);
}

#[test]
fn out_of_range_and_non_finite_values_are_refused_and_change_nothing() {
    for (vr, bad) in [
        (LAMBDA, 100.000_000_001),
        (LAMBDA, -1000.5),
        (LAMBDA, f64::NAN),
        (U, f64::INFINITY),
        (U, -1.1e6),
        (X, f64::NEG_INFINITY),
    ] {
        let i = in_init();
        let before = i.get_reals(&[LAMBDA, U, X]).1;
        // Also with a valid value before it in the same call: all or nothing.
        let status = i.set_reals(&[U, vr], &[0.5, bad]);
        let name = Var::ALL[vr as usize].info().name;
        i.expect_error(status, &["fmi2SetReal", name]);
        let i2 = in_init();
        let _ = i2.set_reals(&[U, vr], &[0.5, bad]);
        // The instance is in Error now, where reads are allowed.
        assert_eq!(i2.get_reals(&[LAMBDA, U, X]).1, before, "{name} = {bad}");
    }
}

#[test]
fn wrong_derivative_orders_and_variables_are_refused() {
    let i = in_init();
    i.expect_error(
        i.set_input_derivative(U, 2, 1.0),
        &["fmi2SetRealInputDerivatives", "order 2", "u"],
    );
    let i = in_init();
    i.expect_error(i.set_input_derivative(Y, 1, 1.0), &["y", "input"]);
    let i = in_init();
    i.expect_error(i.set_input_derivative(U, 1, f64::NAN), &["u", "finite"]);
    let i = in_init();
    i.expect_error(i.directional(&[U], &[X], &[1.0]).0, &["vUnknown_ref", "u"]);
    let i = in_init();
    i.expect_error(
        i.directional(&[Y], &[LAMBDA], &[1.0]).0,
        &["vKnown_ref", "lambda"],
    );
    let i = in_init();
    i.expect_error(
        i.directional(&[Y], &[X], &[f64::INFINITY]).0,
        &["dvKnown", "x"],
    );
    let _ = DER_X;
}
