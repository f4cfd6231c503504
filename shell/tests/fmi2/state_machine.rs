//! Every function that takes a component, in every state of both
//! interfaces, against the standard's tables (FMI 2.0.4 §3.2.3 and §4.2.4,
//! transcribed in fuzz/standard.rs independently of the shell's machine.rs),
//! and every variable's settability against the tables' footnotes.
use std::ptr::null_mut;

use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;
use crate::standard::{allowed, State, TABLE};

const Y: u32 = Var::y as u32;
const U: u32 = Var::u as u32;
const LAMBDA: u32 = Var::lambda as u32;

/// Whether the log says the state machine refused the call.
fn refused_by_table(errors: &str) -> bool {
    errors.contains("is not allowed in") || errors.contains("function, but this instance")
}

/// An instance brought into `state`, and an FMU state taken there.
pub fn prepared(kind: fmi2Type, state: State) -> (Inst, fmi2FMUstate) {
    let me = kind == ME;
    let i = Inst::new(api(), kind, "table");
    match state {
        State::Instantiated => {}
        State::Initialization => i.ok(i.enter_init(), "enter"),
        State::Error => assert_eq!(i.set_real(9999, 0.0), ERROR),
        _ => {
            // lambda = 100: a step of 10 s overflows e^(lambda h) (stepFailed).
            i.ok(i.set_real(LAMBDA, 100.0), "lambda");
            i.initialize(None);
        }
    }
    match (state, me) {
        (State::ContinuousOrStepFailed, true) => i.to_continuous_time(),
        (State::ContinuousOrStepFailed, false) => {
            assert_eq!(i.do_step(0.0, 10.0), DISCARD, "{:?}", i.logs())
        }
        (State::Terminated, _) => i.ok(i.terminate(), "terminate"),
        _ => {}
    }
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    i.clear_logs();
    (i, s)
}

/// Calls `f` with arguments valid wherever the call is allowed (the output
/// y, the continuous input u; the model has no Integer, Boolean or String
/// variables, so those calls have nvr = 0).
fn call(i: &Inst, f: &str) -> fmi2Status {
    let (a, c) = (api(), i.c);
    let (mut r, mut n, mut b) = (0.0, 0, 0);
    let mut x = [0.0; 1];
    let mut st: fmi2FMUstate = null_mut();
    let mut s_ptr: fmi2String = std::ptr::null();
    let one = 1;
    unsafe {
        match f {
            "fmi2SetDebugLogging" => i.set_debug_logging(false, &[]),
            "fmi2SetupExperiment" => i.setup(None),
            "fmi2EnterInitializationMode" => i.enter_init(),
            "fmi2ExitInitializationMode" => i.exit_init(),
            "fmi2Terminate" => i.terminate(),
            "fmi2Reset" => i.reset(),
            "fmi2GetReal" => (a.fmi2GetReal)(c, &Y, 1, &mut r),
            "fmi2GetInteger" => (a.fmi2GetInteger)(c, &Y, 0, &mut n),
            "fmi2GetBoolean" => (a.fmi2GetBoolean)(c, &Y, 0, &mut b),
            "fmi2GetString" => (a.fmi2GetString)(c, &Y, 0, &mut s_ptr),
            "fmi2SetReal" => (a.fmi2SetReal)(c, &U, 1, &0.5),
            "fmi2SetInteger" => (a.fmi2SetInteger)(c, &U, 0, &1),
            "fmi2SetBoolean" => (a.fmi2SetBoolean)(c, &U, 0, &1),
            "fmi2SetString" => (a.fmi2SetString)(c, &U, 0, &s_ptr),
            "fmi2GetFMUstate" => (a.fmi2GetFMUstate)(c, &mut st),
            "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate"
            | "fmi2DeSerializeFMUstate" => state_call(i, f),
            "fmi2GetDirectionalDerivative" => i.directional(&[Y], &[U], &[1.0]).0,
            "fmi2EnterEventMode" => i.enter_event_mode(),
            "fmi2NewDiscreteStates" => i.new_discrete_states(),
            "fmi2EnterContinuousTimeMode" => i.enter_ct_mode(),
            "fmi2CompletedIntegratorStep" => {
                let (mut e, mut t) = (0, 0);
                (a.fmi2CompletedIntegratorStep)(c, 1, &mut e, &mut t)
            }
            "fmi2SetTime" => i.set_time(0.0),
            "fmi2SetContinuousStates" => i.set_states(&[1.0]),
            "fmi2GetEventIndicators" => (a.fmi2GetEventIndicators)(c, x.as_mut_ptr(), 0),
            "fmi2GetContinuousStates" => (a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), 1),
            "fmi2GetDerivatives" => (a.fmi2GetDerivatives)(c, x.as_mut_ptr(), 1),
            "fmi2GetNominalsOfContinuousStates" => {
                (a.fmi2GetNominalsOfContinuousStates)(c, x.as_mut_ptr(), 1)
            }
            "fmi2SetRealInputDerivatives" => i.set_input_derivative(U, 1, 0.0),
            "fmi2GetRealOutputDerivatives" => {
                (a.fmi2GetRealOutputDerivatives)(c, &Y, 1, &one, &mut r)
            }
            "fmi2DoStep" => {
                let (_, t) = i.get_reals(&[Var::time as u32]);
                i.clear_logs();
                i.do_step(if t[0].is_finite() { t[0] } else { 0.0 }, 1e-6)
            }
            "fmi2CancelStep" => (a.fmi2CancelStep)(c),
            "fmi2GetStatus" => {
                let mut v = 0;
                (a.fmi2GetStatus)(c, fmi2StatusKind_fmi2DoStepStatus, &mut v)
            }
            "fmi2GetRealStatus" => {
                (a.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r)
            }
            "fmi2GetIntegerStatus" => {
                (a.fmi2GetIntegerStatus)(c, fmi2StatusKind_fmi2DoStepStatus, &mut n)
            }
            "fmi2GetBooleanStatus" => {
                (a.fmi2GetBooleanStatus)(c, fmi2StatusKind_fmi2Terminated, &mut b)
            }
            "fmi2GetStringStatus" => {
                (a.fmi2GetStringStatus)(c, fmi2StatusKind_fmi2PendingStatus, &mut s_ptr)
            }
            other => panic!("no call written for {other}"),
        }
    }
}

/// The FMU-state functions on a state of their own.
fn state_call(i: &Inst, f: &str) -> fmi2Status {
    let a = api();
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let bytes = i.serialize(s);
    i.clear_logs();
    let mut size = 0usize;
    let mut d: fmi2FMUstate = null_mut();
    unsafe {
        match f {
            "fmi2SetFMUstate" => i.set_state(s),
            "fmi2FreeFMUstate" => i.free_state(&mut s),
            "fmi2SerializedFMUstateSize" => (a.fmi2SerializedFMUstateSize)(i.c, s, &mut size),
            "fmi2SerializeFMUstate" => {
                let mut buf = vec![0u8; bytes.len()];
                (a.fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr() as *mut fmi2Byte, buf.len())
            }
            _ => i.deserialize(&bytes, &mut d),
        }
    }
}

#[test]
fn every_function_in_every_state_follows_the_standards_table() {
    let skip = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2Instantiate",
        "fmi2FreeInstance",
    ];
    let mut checked = 0;
    for kind in [ME, CS] {
        let me = kind == ME;
        for state in State::ALL {
            let (i, snapshot) = prepared(kind, state);
            for (f, _, _) in TABLE.iter().filter(|(f, _, _)| !skip.contains(f)) {
                let status = call(&i, f);
                let errors = i.messages(log::Level::Error);
                let iface = if me { "ME" } else { "CS" };
                if allowed(f, me, state) {
                    assert!(
                        !refused_by_table(&errors),
                        "{iface} {state:?}: {f} is allowed by the standard but was refused: {errors}"
                    );
                } else {
                    assert!(
                        status == ERROR && refused_by_table(&errors) && errors.contains(f),
                        "{iface} {state:?}: {f} is not allowed by the standard, got {} {errors}",
                        status_name(status)
                    );
                }
                checked += 1;
                i.ok(i.set_state(snapshot), "fmi2SetFMUstate back");
                i.clear_logs();
            }
        }
    }
    // 40 component-taking functions, 6 states, 2 interfaces.
    assert_eq!(TABLE.len() - skip.len(), 40);
    assert_eq!(checked, 2 * 6 * 40);
}

/// The Set* footnotes (1, 3, 4, 5, 6 of §3.2.3 and §4.2.4) from the
/// variables' attributes, plus the shell's one documented leniency (inputs
/// in Instantiated).
fn may_set(v: Var, state: State, me: bool) -> bool {
    use fmi2_shell::{Causality as C, Initial as I, Variability as V};
    let i = v.info();
    let input = i.causality == C::Input;
    match state {
        State::Instantiated => {
            input || (i.variability != V::Constant && matches!(i.initial, I::Exact | I::Approx))
        }
        State::Initialization => input || (i.variability != V::Constant && i.initial == I::Exact),
        State::EventOrStepComplete => {
            input || (i.causality == C::Parameter && i.variability == V::Tunable)
        }
        State::ContinuousOrStepFailed => me && input && i.variability == V::Continuous,
        State::Terminated | State::Error => false,
    }
}

#[test]
fn every_variable_is_settable_as_the_footnotes_say() {
    let mut refused = 0;
    for kind in [ME, CS] {
        let me = kind == ME;
        for state in State::ALL {
            let (i, snapshot) = prepared(kind, state);
            for v in Var::ALL {
                let value = v.info().start.unwrap_or(0.0);
                let status = i.set_real(v as u32, value);
                let want = may_set(v, state, me) && allowed("fmi2SetReal", me, state);
                let errors = i.messages(log::Level::Error);
                assert_eq!(
                    status == OK,
                    want,
                    "{kind} {state:?}: set {} -> {}: {errors}",
                    v.info().name,
                    status_name(status),
                );
                if !want {
                    refused += 1;
                    assert!(
                        errors.contains(v.info().name) || refused_by_table(&errors),
                        "{errors}"
                    );
                }
                i.ok(i.set_state(snapshot), "back");
                i.clear_logs();
            }
        }
    }
    assert!(refused > 0);
}
