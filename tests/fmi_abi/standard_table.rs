//! Every FMI function in every state of both interfaces against the
//! standard's tables (FMI 2.0.4 §3.2.3 and §4.2.4, transcribed in
//! fuzz/standard.rs independently of the FMU's machine.rs), and every
//! variable's settability and readability against the footnotes.
use crate::harness::*;
use crate::standard::{allowed, State, TABLE};
use fmi_sys::fmi2::*;
use std::ptr::null_mut;
use usm_contact::model::vars::Var;

/// Whether the FMU's log says the state machine refused the call.
fn refused_by_table(logs: &[Entry]) -> bool {
    logs.iter().any(|e| {
        e.level == log::Level::Error
            && (e.message.contains("is not allowed in")
                || e.message.contains("function, but this instance"))
    })
}

/// An instance brought into `state`, and an FMU state taken there.
fn prepared(kind: fmi2Type, state: State) -> (Inst, fmi2FMUstate) {
    let me = kind == ME;
    let i = Inst::new(kind, "table");
    if state == State::ContinuousOrStepFailed && !me {
        // A step that spends the work budget: the carrier ripple resolved
        // at 1 MHz over one second needs far more than 20 000 steps.
        i.ok(i.set_reals(&[F_S, PHI_M], &[1e6, -1.0]), "f_s, phi_m");
    }
    match state {
        State::Instantiated => {}
        State::Initialization => i.ok(i.enter_init(), "enter"),
        State::Error => {
            assert_eq!(i.set_real(9999, 0.0), ERROR);
        }
        _ => i.initialize(None),
    }
    match (state, me) {
        (State::ContinuousOrStepFailed, true) => i.event_iteration_to_ct(),
        (State::ContinuousOrStepFailed, false) => {
            assert_eq!(i.do_step(0.0, 1.0), DISCARD, "{:?}", i.logs())
        }
        (State::Terminated, _) => i.ok(i.terminate(), "terminate"),
        _ => {}
    }
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    i.clear_logs();
    (i, s)
}

/// Calls `f` with arguments that are valid wherever the call is allowed
/// (variables chosen to meet the footnotes: the output omega_R, the
/// continuous input F_N).
fn call(i: &Inst, f: &str) -> fmi2Status {
    let a = api();
    let c = i.c;
    let (mut r, mut n, mut b) = (0.0, 0, 0);
    let mut x = [0.0; 3];
    let mut st: fmi2FMUstate = null_mut();
    let mut s_ptr: fmi2String = std::ptr::null();
    let (out, inp, one) = (OMEGA_R, F_N, 1);
    unsafe {
        match f {
            "fmi2SetDebugLogging" => i.set_debug_logging(false, &[]),
            "fmi2SetupExperiment" => i.setup_experiment(None, 0.0, None),
            "fmi2EnterInitializationMode" => i.enter_init(),
            "fmi2ExitInitializationMode" => i.exit_init(),
            "fmi2Terminate" => i.terminate(),
            "fmi2Reset" => i.reset(),
            "fmi2GetReal" => (a.fmi2GetReal)(c, &out, 1, &mut r),
            "fmi2GetInteger" => (a.fmi2GetInteger)(c, &(EXCITATION), 1, &mut n),
            "fmi2GetBoolean" => (a.fmi2GetBoolean)(c, &(EQUILIBRIUM_START), 1, &mut b),
            "fmi2GetString" => (a.fmi2GetString)(c, &out, 0, &mut s_ptr),
            "fmi2SetReal" => (a.fmi2SetReal)(c, &inp, 1, &400.0),
            "fmi2SetInteger" => (a.fmi2SetInteger)(c, &(EXCITATION), 0, &1),
            "fmi2SetBoolean" => (a.fmi2SetBoolean)(c, &(EQUILIBRIUM_START), 0, &1),
            "fmi2SetString" => (a.fmi2SetString)(c, &out, 0, &s_ptr),
            "fmi2GetFMUstate" => (a.fmi2GetFMUstate)(c, &mut st),
            "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate"
            | "fmi2DeSerializeFMUstate" => state_call(i, f),
            "fmi2GetDirectionalDerivative" => {
                (a.fmi2GetDirectionalDerivative)(c, &out, 1, &inp, 1, &1.0, &mut r)
            }
            "fmi2EnterEventMode" => i.enter_event_mode(),
            "fmi2NewDiscreteStates" => i.new_discrete_states().0,
            "fmi2EnterContinuousTimeMode" => i.enter_ct_mode(),
            "fmi2CompletedIntegratorStep" => i.completed_integrator_step().0,
            "fmi2SetTime" => i.set_time(0.0),
            "fmi2SetContinuousStates" => {
                let (_, now) = i.get_states();
                i.clear_logs();
                i.set_states(&now)
            }
            "fmi2GetEventIndicators" => (a.fmi2GetEventIndicators)(c, x.as_mut_ptr(), 0),
            "fmi2GetContinuousStates" => (a.fmi2GetContinuousStates)(c, x.as_mut_ptr(), 3),
            "fmi2GetDerivatives" => (a.fmi2GetDerivatives)(c, x.as_mut_ptr(), 3),
            "fmi2GetNominalsOfContinuousStates" => {
                (a.fmi2GetNominalsOfContinuousStates)(c, x.as_mut_ptr(), 3)
            }
            "fmi2SetRealInputDerivatives" => {
                (a.fmi2SetRealInputDerivatives)(c, &inp, 1, &one, &0.0)
            }
            "fmi2GetRealOutputDerivatives" => {
                (a.fmi2GetRealOutputDerivatives)(c, &out, 1, &one, &mut r)
            }
            "fmi2DoStep" => {
                // The FMU's time where it can be read, else the start time.
                let (_, t) = i.get_reals(&[TIME]);
                i.clear_logs();
                let t = t[0];
                i.do_step(if t.is_finite() { t } else { 0.0 }, 1e-6)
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

/// The FMU-state functions on a state of their own (taken first with
/// fmi2GetFMUstate, which the table allows in every state reached here).
fn state_call(i: &Inst, f: &str) -> fmi2Status {
    let a = api();
    let mut s: fmi2FMUstate = null_mut();
    i.ok(
        i.get_state(&mut s),
        "fmi2GetFMUstate for the state functions",
    );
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
                let logs = i.logs();
                let want = allowed(f, me, state);
                let iface = if me { "ME" } else { "CS" };
                if want {
                    assert!(
                        !refused_by_table(&logs),
                        "{iface} {state:?}: {f} is allowed by the standard but was refused: {logs:#?}"
                    );
                } else {
                    assert!(
                        status == ERROR && refused_by_table(&logs),
                        "{iface} {state:?}: {f} is not allowed by the standard, got {} {logs:#?}",
                        status_name(status)
                    );
                }
                checked += 1;
                // Back to the state under test (allowed in every state).
                i.ok(i.set_state(snapshot), "fmi2SetFMUstate back");
                i.clear_logs();
            }
        }
    }
    assert_eq!(checked, 2 * 6 * (TABLE.len() - skip.len()));
}

/// The Set* footnotes (1, 3, 4, 5, 6 of §3.2.3 and §4.2.4) written out from
/// the variables' attributes, plus the FMU's one documented leniency
/// (inputs in Instantiated).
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
fn every_variable_is_settable_and_readable_as_the_footnotes_say() {
    use fmi2_shell::VarType;
    for kind in [ME, CS] {
        let me = kind == ME;
        for state in State::ALL {
            let (i, snapshot) = prepared(kind, state);
            for v in Var::ALL {
                let (vr, info) = (v as u32, v.info());
                // The start value (or the current one) is always in range.
                let value = info.start.unwrap_or(0.0);
                let status = match info.ty {
                    VarType::Real => i.set_real(vr, value),
                    VarType::Boolean => i.set_boolean(vr, value != 0.0),
                    _ => i.set_integer(vr, value as i32),
                };
                let want = may_set(v, state, me) && allowed("fmi2SetReal", me, state);
                assert_eq!(
                    status == OK,
                    want,
                    "{kind} {state:?}: set {} -> {}: {:#?}",
                    info.name,
                    status_name(status),
                    i.logs()
                );
                i.ok(i.set_state(snapshot), "back");
                if info.ty == VarType::Real && allowed("fmi2GetReal", me, state) {
                    let (status, _) = i.get_reals(&[vr]);
                    // Footnote 2 (2.0.4) allows outputs and InitialUnknowns
                    // in Initialization Mode; the FMU's documented leniency
                    // (machine.rs, for libcosim) every variable.
                    let want = true;
                    assert_eq!(
                        status == OK,
                        want,
                        "{kind} {state:?}: get {}: {:#?}",
                        info.name,
                        i.logs()
                    );
                    i.ok(i.set_state(snapshot), "back");
                }
                i.clear_logs();
            }
        }
    }
}
