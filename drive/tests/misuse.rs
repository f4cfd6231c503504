//! Misuse on USMDrive (docs/reliability.md; docs/drive.md, "USMDrive under
//! misuse") through its exported FMI 2.0 functions: what a careless or hostile
//! importer does, each case refused with a message naming the function, the
//! variable, the value and the rule, or answered with finite values — never OK
//! with a wrong one. Loops run over the generated variable table, so a new
//! variable is covered unasked.
mod common;
#[path = "../../tests/common/fmu_state.rs"]
mod fmu_state;

use common::{messages, vr, Fmu, ERROR, OK};
use fmi2_shell::fmi2::*;
use fmi2_shell::{Causality, VarType};
use std::ptr::null_mut;
use usm_drive::model::vars::{DERIVATIVES, DESCRIPTION, STATES};

/// The continuous Real inputs of the description.
fn real_inputs() -> impl Iterator<Item = &'static fmi2_shell::VarInfo> {
    DESCRIPTION
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Input)
}

/// Input derivatives: canInterpolateInputs = false, so fmi2SetRealInputDerivatives is
/// refused with fmi2Error for every input, naming the function, the
/// variable and the allowed order; the next step is unaffected (OK).
#[test]
fn input_derivatives_are_refused_for_every_input_with_the_order_rule() {
    let mut n = 0;
    for info in real_inputs() {
        let inst = format!("derivative_{}", info.name);
        let m = Fmu::new(&inst, false);
        m.init(None, &[]);
        let (r, order, d) = (vr(info.name), 1, -1e300);
        let s = unsafe { (m.api.fmi2SetRealInputDerivatives)(m.c, &r, 1, &order, &d) };
        assert_eq!(s, ERROR, "{}", info.name);
        let log = messages(&inst).join("\n");
        assert!(
            log.contains("fmi2SetRealInputDerivatives")
                && log.contains(info.name)
                && log.contains("takes no input derivatives"),
            "{}: {log}",
            info.name
        );
        n += 1;
    }
    assert!(n >= 3, "USMDrive has V_dc, f_s, F_N, M_L... as inputs: {n}");
}

/// The stop time: with a stop time, a step that ends past it by more than the
/// rounding margin is fmi2Error naming the rule and the step that would
/// work, the state unchanged; ten steps of 1e-4 s that sum to 1e-3 s up to
/// rounding (the last from 0.0009000000000000002) reach a stop time of
/// 1e-3 s and pass.
#[test]
fn a_step_past_the_stop_time_is_an_error_within_the_rounding_margin_ok() {
    let stop = 1e-3;
    let nine_steps = |inst: &str| {
        let m = Fmu::new(inst, false);
        let setup = unsafe { (m.api.fmi2SetupExperiment)(m.c, 0, 0.0, 0.0, 1, stop) };
        assert_eq!(setup, OK);
        unsafe {
            assert_eq!((m.api.fmi2EnterInitializationMode)(m.c), OK);
            assert_eq!((m.api.fmi2ExitInitializationMode)(m.c), OK);
        }
        let mut t = 0.0;
        for _ in 0..9 {
            assert_eq!(m.do_step(t, 1e-4), OK, "{:?}", messages(inst));
            t += 1e-4;
        }
        (m, t)
    };
    let (m, t) = nine_steps("stop_time_past");
    let before = m.states();
    // 2e-4 s ends 1e-4 s past the stop time: refused, nothing moved
    assert_eq!(m.do_step(t, 2e-4), ERROR);
    let log = messages("stop_time_past").join("\n");
    assert!(
        log.contains("fmi2DoStep")
            && log.contains("stopTime = 0.001")
            && log.contains("2.1.6")
            && log.contains("a last step of at most"),
        "{log}"
    );
    assert_eq!(m.states(), before, "a refused step moved the state");
    let (m, t) = nine_steps("stop_time_at");
    assert!(t + 1e-4 > stop, "the steps should end past it by rounding");
    assert_eq!(m.do_step(t, 1e-4), OK, "{:?}", messages("stop_time_at"));
}

/// Overflowing directional derivatives: directional derivatives seeded with
/// ±1e300 and the largest double, in Model Exchange along every state and every
/// input: never a non-finite value with fmi2OK (the FMU refuses the overflow instead).
#[test]
fn extreme_directional_seeds_never_give_a_non_finite_value_with_ok() {
    let m = Fmu::new("seeds", true);
    m.init(None, &common::RATED);
    m.continuous_time();
    let unknowns: Vec<u32> = DERIVATIVES.iter().map(|v| v.vr()).collect();
    let knowns: Vec<u32> = STATES
        .iter()
        .map(|v| v.vr())
        .chain(real_inputs().map(|v| vr(v.name)))
        .collect();
    let (mut refused, mut ok) = (0, 0);
    for seed in [1e300, -1e300, f64::MAX, 1e-300, 5e-324] {
        for k in 0..knowns.len() {
            let (s, out) = m.directional(&unknowns, &knowns[k..=k], &[seed]);
            if s == OK {
                assert!(
                    out.iter().all(|d| d.is_finite()),
                    "seed {seed} along {}: {out:?} with fmi2OK",
                    knowns[k]
                );
                ok += 1;
            } else {
                refused += 1;
            }
        }
        // all seeds at once
        let dv = vec![seed; knowns.len()];
        let (s, out) = m.directional(&unknowns, &knowns, &dv);
        assert!(s != OK || out.iter().all(|d| d.is_finite()), "{seed}");
    }
    // small seeds pass, the largest overflow some rows: both paths taken
    assert!(ok > 0 && refused > 0, "ok {ok}, refused {refused}");
    let log = messages("seeds").join("\n");
    assert!(log.contains("fmi2GetDirectionalDerivative"), "{log}");
}

/// A foreign pointer: a pointer to a small foreign allocation is refused with
/// fmi2Error by every function tried, and nothing is written through it
/// (the magic number is the instance's first field, read alone).
#[test]
fn a_foreign_component_pointer_is_refused_and_left_untouched() {
    let api = common::api();
    let mut foreign: Box<[u64; 2]> = Box::new([0x1234_5678, 0]);
    let c = foreign.as_mut_ptr() as fmi2Component;
    let (r, mut v) = (vr("omega_R"), 0.0);
    unsafe {
        assert_eq!((api.fmi2GetReal)(c, &r, 1, &mut v), ERROR);
        assert_eq!((api.fmi2SetReal)(c, &r, 1, &1.0), ERROR);
        assert_eq!((api.fmi2DoStep)(c, 0.0, 1e-4, 1), ERROR);
        assert_eq!((api.fmi2EnterInitializationMode)(c), ERROR);
        assert_eq!((api.fmi2Reset)(c), ERROR);
    }
    assert_eq!(
        *foreign,
        [0x1234_5678, 0],
        "written through a foreign pointer"
    );
}

/// fmusim's state round trip (docs/importers.md, "fmusim"): fmusim v0.0.39
/// hands fmi2FreeFMUstate the state itself instead of its address: freed with
/// fmi2OK and a logged warning naming the mistake; the freed state is then
/// refused (fmi2Error), and after fmi2Reset the instance runs again.
#[test]
fn free_fmu_state_given_the_state_itself_frees_it_with_ok_and_a_warning() {
    let inst = "fmusim_free";
    let m = Fmu::new(inst, false);
    m.init(None, &[]);
    let mut st: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!((m.api.fmi2GetFMUstate)(m.c, &mut st), OK);
        let freed = (m.api.fmi2FreeFMUstate)(m.c, st as *mut fmi2FMUstate);
        assert_eq!(freed, OK, "{:?}", messages(inst));
    }
    let log = messages(inst).join("\n");
    assert!(
        log.contains("fmi2FreeFMUstate") && log.contains("instead of its address"),
        "{log}"
    );
    assert_eq!(unsafe { (m.api.fmi2SetFMUstate)(m.c, st) }, ERROR);
    assert_eq!(unsafe { (m.api.fmi2Reset)(m.c) }, OK);
    m.init(None, &[]);
    assert_eq!(m.do_step(0.0, 1e-4), OK, "{:?}", messages(inst));
}

/// Messages, spot checks: a refused value names the function, the variable,
/// the value in its shortest round-trip form (a denormal is 5e-324, not
/// 330 digits) and the range.
#[test]
fn a_refusal_names_function_variable_value_and_range() {
    for (name, bad, value) in [
        ("k1", 1e14, "100000000000000"),
        ("F_N", -5e-324, "-5e-324"),
        ("f_s", 10.5, "10.5"),
    ] {
        let inst = format!("message_{name}");
        let m = Fmu::new(&inst, false);
        assert_eq!(m.set(name, bad), ERROR, "{name} = {bad}");
        let log = messages(&inst).join("\n");
        assert!(
            log.contains("fmi2SetReal") && log.contains(name) && log.contains(value),
            "{name}: {log}"
        );
        assert!(log.contains("min") || log.contains("max"), "{name}: {log}");
        assert!(log.len() < 600, "{name}: a message of {} bytes", log.len());
    }
}

/// A serialised state with one field edited and the checksum recomputed.
fn forged(bytes: &[u8], pointer: &str, v: serde_json::Value) -> Vec<u8> {
    let mut j: serde_json::Value = serde_json::from_slice(fmu_state::payload(bytes)).expect("JSON");
    *j.pointer_mut(pointer).expect(pointer) = v;
    fmu_state::reframe(format!("x\n{j}").as_bytes())
}

/// Forged states (docs/reliability.md, "FMU states"): FMU states whose checksum
/// was recomputed but whose content no run could produce are refused by
/// fmi2DeSerializeFMUstate with fmi2Error naming the field, and the instance's
/// own state is unchanged: the time, the carrier phase θ against the
/// square-wave levels, a negative loss, the inactive formulation's states,
/// states off their start values in Instantiated, and the compliant law in
/// formulation 1 (the shell's rules of drive/build.rs). The unedited bytes load
/// (OK) and continue bit for bit
/// (drive/tests/fmu.rs `a_serialised_state_continues_bit_for_bit`).
#[test]
fn forged_states_with_a_valid_checksum_are_refused_naming_the_field() {
    use serde_json::json;
    use usm_drive::model::vars::state;
    let src = Fmu::new("forge_src", false);
    src.init(None, &common::RATED);
    assert_eq!(src.do_step(0.0, 1e-4), OK);
    let good = src.serialize();
    let theta = src.states()[state::theta];
    let fresh = Fmu::new("forge_src_instantiated", false);
    let instantiated = fresh.serialize();
    let x = |k: usize| format!("/model/x/{k}");
    let cases = [
        ("time", forged(&good, "/model/time", json!(-1.0)), "time"),
        (
            "theta half a period on",
            forged(&good, &x(state::theta), json!(theta + std::f64::consts::PI)),
            "theta",
        ),
        (
            "a negative copper loss",
            forged(&good, "/model/energy/1", json!(-1.0)),
            "negative",
        ),
        (
            "formulation 1's current in the envelope",
            forged(&good, &x(state::inst_i1), json!(1.0)),
            "inst_i1",
        ),
        (
            "Instantiated, a state off its start",
            forged(&instantiated, &x(state::omega_R), json!(1.0)),
            "omega_R",
        ),
        (
            "the compliant law in formulation 1",
            forged(
                &forged(&good, "/model/params/contact_law", json!("Compliant")),
                "/model/params/formulation",
                json!("Instantaneous"),
            ),
            "contact_law = 2 (compliant) needs formulation = 2 (envelope)",
        ),
    ];
    for (what, bytes, field) in cases {
        let inst = format!("forged {what}");
        let m = Fmu::new(&inst, false);
        m.init(None, &[]);
        let before = m.states();
        assert_eq!(m.deserialize(&bytes), ERROR, "{what}: accepted");
        let log = messages(&inst).join("\n");
        eprintln!("{what}: {}", messages(&inst).last().map_or("", |m| m));
        assert!(
            log.contains("fmi2DeSerializeFMUstate") && log.contains(field),
            "{what}: {log}"
        );
        assert_eq!(m.states(), before, "{what}: the state moved");
    }
    let m = Fmu::new("forge_good", false);
    m.init(None, &[]);
    assert_eq!(m.deserialize(&fmu_state::reframe(&good)), OK);
}

/// The compliant law needs the envelope: fmi2ExitInitializationMode refuses
/// it in formulation 1 naming both (the shell's rule, drive/build.rs);
/// formulation 1 with the rigid law starts. (The envelope's compliant law
/// is refused at rest for another reason: it has no answer on a still
/// stator, `envelope::law_answers`.)
#[test]
fn formulation_1_refuses_the_compliant_law_at_initialisation() {
    for (formulation, law, expected) in [(1.0, 2.0, ERROR), (1.0, 1.0, OK)] {
        let inst = format!("law {formulation} {law}");
        let m = Fmu::new(&inst, false);
        assert_eq!(m.setup(None), OK);
        assert_eq!(m.set("formulation", formulation), OK);
        assert_eq!(m.set("contact_law", law), OK);
        let exit = unsafe {
            assert_eq!((m.api.fmi2EnterInitializationMode)(m.c), OK);
            (m.api.fmi2ExitInitializationMode)(m.c)
        };
        assert_eq!(exit, expected, "formulation {formulation}, law {law}");
        if expected == ERROR {
            let log = messages(&inst).join("\n");
            assert!(
                log.contains("contact_law = 2 (compliant) needs formulation = 2 (envelope): the layer's deflection"),
                "{log}"
            );
        }
    }
}

/// The FMI 3.0 messages of [`a_step_past_the_stop_time_is_an_error_in_fmi3_too`].
static LOG3: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

unsafe extern "C" fn log3(
    _env: fmi2_shell::fmi3::sys::fmi3InstanceEnvironment,
    _status: fmi2_shell::fmi3::sys::fmi3Status,
    _category: fmi2_shell::fmi3::sys::fmi3String,
    message: fmi2_shell::fmi3::sys::fmi3String,
) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let m = unsafe { std::ffi::CStr::from_ptr(message) };
    let mut log = LOG3.lock().unwrap_or_else(|p| p.into_inner());
    log.push(m.to_string_lossy().into_owned());
}

/// The stop time through FMI 3.0 (the same exported binary): fmi3DoStep past the
/// stopTime of fmi3EnterInitializationMode is fmi3Error naming the rule;
/// the step that ends at it (to rounding) is fmi3OK.
#[test]
fn a_step_past_the_stop_time_is_an_error_in_fmi3_too() {
    use usm_drive::fmi3::*;
    let token = std::ffi::CString::new(usm_drive::model::vars::GUID).unwrap();
    let (ok, error) = (0, 3);
    let run = |h_last: f64| unsafe {
        let c = fmi3InstantiateCoSimulation(
            c"stop3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            null_mut(),
            Some(log3),
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 1e-3),
            ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), ok);
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        let mut t = 0.0;
        for _ in 0..9 {
            let s = fmi3DoStep(c, t, 1e-4, false, &mut ev, &mut term, &mut early, &mut last);
            assert_eq!(s, ok, "{:?}", LOG3.lock().unwrap());
            t += 1e-4;
        }
        let s = fmi3DoStep(
            c, t, h_last, false, &mut ev, &mut term, &mut early, &mut last,
        );
        fmi3FreeInstance(c);
        s
    };
    assert_eq!(run(1e-4), ok, "{:?}", LOG3.lock().unwrap());
    assert_eq!(run(2e-4), error);
    let log = LOG3.lock().unwrap().join("\n");
    assert!(
        log.contains("fmi3DoStep")
            && log.contains("stopTime")
            && log.contains("a last step of at most"),
        "{log}"
    );
}
