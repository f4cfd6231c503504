//! fmi2GetFMUstate / SetFMUstate / FreeFMUstate and (de)serialisation:
//! a restored run continues bit for bit (the solver's state included);
//! garbage bytes and foreign states are errors, not undefined behaviour.
use crate::dynamics::{cs_at, me_at, TOL};
use crate::harness::*;
use std::f64::consts::FRAC_PI_2;
use std::ptr::null_mut;

const H: f64 = 2.5e-4;

/// Steps `n` times from `t`, recording RECORDED after each step.
fn record(i: &Inst, t: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    let mut t = t;
    for _ in 0..n {
        t = i.steps(t, H, 1);
        out.extend(bits(&i.reals(&RECORDED)));
    }
    out
}

#[test]
fn get_and_set_fmu_state_continue_bit_for_bit() {
    let i = cs_at("state-cs", -FRAC_PI_2, 400.0, TOL);
    let t = i.steps(0.0, H, 4);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    assert!(!s.is_null());
    let first = record(&i, t, 4);
    // Something else in between: other inputs, another run.
    i.ok(i.set_real(M_L, 0.05), "M_L");
    i.steps(t + 4.0 * H, H, 2);
    i.ok(i.set_state(s), "fmi2SetFMUstate");
    assert_eq!(i.real(TIME), t, "time restored");
    assert_eq!(i.real(M_L), 0.0, "inputs restored");
    let second = record(&i, t, 4);
    assert_eq!(
        second, first,
        "continuation after fmi2SetFMUstate is bit-identical"
    );
    // The same state restores again (it is not consumed).
    i.ok(i.set_state(s), "fmi2SetFMUstate again");
    assert_eq!(record(&i, t, 4), first);
    i.ok(i.free_state(&mut s), "fmi2FreeFMUstate");
    assert!(s.is_null());
}

#[test]
fn get_fmu_state_updates_a_state_in_place() {
    let i = cs_at("state-inplace", -FRAC_PI_2, 400.0, TOL);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let p = s;
    let t = i.steps(0.0, H, 2);
    let later = record(&i, t, 2);
    i.ok(i.set_real(F_N, 350.0), "F_N");
    i.ok(i.set_state(p), "restore t = 0");
    i.steps(0.0, H, 2);
    i.ok(
        i.get_state(&mut s),
        "fmi2GetFMUstate into the existing state",
    );
    assert_eq!(s, p, "an existing state is overwritten, not leaked");
    i.steps(t, H, 3);
    i.ok(i.set_state(s), "fmi2SetFMUstate");
    assert_eq!(i.real(TIME), t);
    assert_eq!(record(&i, t, 2), later);
    i.ok(i.free_state(&mut s), "free");
}

#[test]
fn model_exchange_fmu_state_restores_time_states_and_mode() {
    let i = me_at("state-me", FRAC_PI_2, 400.0);
    i.event_iteration_to_ct();
    i.ok(i.set_time(1e-4), "SetTime");
    i.ok(
        i.set_states(&[-0.4e-6, 1e-4, -0.5, 2.0]),
        "SetContinuousStates",
    );
    let (s0, d0) = i.get_derivatives();
    i.ok(s0, "GetDerivatives");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let bytes = i.serialize(s);
    i.ok(i.set_time(2e-4), "SetTime");
    i.ok(
        i.set_states(&[-0.3e-6, 0.0, -1.0, 3.0]),
        "SetContinuousStates",
    );
    i.ok(i.set_real(F_N, 100.0), "F_N");
    i.ok(i.enter_event_mode(), "event mode");
    i.ok(i.set_state(s), "fmi2SetFMUstate");
    // Back in Continuous-Time Mode at t = 1e-4 with the states of then.
    assert_eq!(i.real(TIME), 1e-4);
    let (st, x) = i.get_states();
    i.ok(st, "GetContinuousStates");
    assert_eq!(x, [-0.4e-6, 1e-4, -0.5, 2.0]);
    let (st, d) = i.get_derivatives();
    i.ok(st, "GetDerivatives");
    assert_eq!(bits(&d), bits(&d0));
    let (st, _, _) = i.completed_integrator_step();
    i.ok(
        st,
        "CompletedIntegratorStep: the mode was restored (Continuous-Time)",
    );

    // The serialised ME state into a second ME instance.
    let j = Inst::new(ME, "state-me-2");
    let mut sj: fmi2FMUstate = null_mut();
    j.ok(j.deserialize(&bytes, &mut sj), "fmi2DeSerializeFMUstate");
    j.ok(j.set_state(sj), "fmi2SetFMUstate");
    let (st, dj) = j.get_derivatives();
    j.ok(st, "GetDerivatives");
    assert_eq!(bits(&dj), bits(&d0));
    // ... but not into a CS instance.
    let k = Inst::new(CS, "state-me-into-cs");
    let mut sk: fmi2FMUstate = null_mut();
    k.expect_error(
        k.deserialize(&bytes, &mut sk),
        "fmi2DeSerializeFMUstate",
        &[],
    );
    assert!(sk.is_null());
}

#[test]
fn serialised_state_continues_bit_for_bit_in_this_and_another_instance() {
    let i = cs_at("ser-a", -FRAC_PI_2, 420.0, TOL);
    let t = i.steps(0.0, H, 3);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let bytes = i.serialize(s);
    i.ok(i.free_state(&mut s), "fmi2FreeFMUstate");
    let first = record(&i, t, 4);

    // The same instance, after running on and changing inputs.
    i.ok(i.set_real(F_N, 380.0), "F_N");
    i.steps(t + 4.0 * H, H, 1);
    let mut back: fmi2FMUstate = null_mut();
    i.ok(i.deserialize(&bytes, &mut back), "fmi2DeSerializeFMUstate");
    i.ok(i.set_state(back), "fmi2SetFMUstate");
    assert_eq!(i.real(F_N), 420.0);
    assert_eq!(
        record(&i, t, 4),
        first,
        "same instance: bit-identical continuation"
    );
    // Serialising the deserialised state gives the same bytes.
    assert_eq!(i.serialize(back), bytes, "serialise(deserialise(b)) == b");
    i.ok(i.free_state(&mut back), "free");

    // A second, freshly instantiated instance (never initialised).
    let j = Inst::new(CS, "ser-b");
    let mut sj: fmi2FMUstate = null_mut();
    j.ok(j.deserialize(&bytes, &mut sj), "fmi2DeSerializeFMUstate");
    j.ok(j.set_state(sj), "fmi2SetFMUstate in Instantiated");
    assert_eq!(j.real(TIME), t);
    assert_eq!(
        record(&j, t, 4),
        first,
        "another instance: bit-identical continuation"
    );
    // A CS state is refused by an ME instance.
    let k = Inst::new(ME, "ser-into-me");
    let mut sk: fmi2FMUstate = null_mut();
    k.expect_error(
        k.deserialize(&bytes, &mut sk),
        "fmi2DeSerializeFMUstate",
        &[],
    );
}

#[test]
fn serialized_state_size_and_buffer_checks() {
    let i = cs_at("ser-size", -FRAC_PI_2, 400.0, TOL);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let bytes = i.serialize(s);
    let mut small = vec![0u8; bytes.len() - 1];
    let st =
        unsafe { (api().fmi2SerializeFMUstate)(i.c, s, small.as_mut_ptr() as *mut _, small.len()) };
    i.expect_error(st, "fmi2SerializeFMUstate", &[]);
    assert!(
        small.iter().all(|&b| b == 0),
        "nothing written into a too small buffer"
    );
    i.ok(i.reset(), "reset");
    // A larger buffer is fine.
    let mut big = vec![0u8; bytes.len() + 100];
    let st =
        unsafe { (api().fmi2SerializeFMUstate)(i.c, s, big.as_mut_ptr() as *mut _, big.len()) };
    i.ok(st, "fmi2SerializeFMUstate into a larger buffer");
    assert_eq!(&big[..bytes.len()], &bytes[..]);
    // NULL size / buffer.
    let st = unsafe { (api().fmi2SerializedFMUstateSize)(i.c, s, null_mut()) };
    i.expect_error(st, "fmi2SerializedFMUstateSize", &["size"]);
    i.ok(i.reset(), "reset");
    let st = unsafe { (api().fmi2SerializeFMUstate)(i.c, s, null_mut(), bytes.len()) };
    i.expect_error(st, "fmi2SerializeFMUstate", &["serializedState"]);
    i.ok(i.reset(), "reset");
    // Size of a NULL or foreign state.
    let mut size = 0usize;
    let st = unsafe { (api().fmi2SerializedFMUstateSize)(i.c, null_mut(), &mut size) };
    i.expect_error(st, "fmi2SerializedFMUstateSize", &["FMUstate"]);
    i.ok(i.reset(), "reset");
    let mut junk = [0u64; 64];
    let st = unsafe { (api().fmi2SerializedFMUstateSize)(i.c, void_ptr(&mut junk), &mut size) };
    i.expect_error(st, "fmi2SerializedFMUstateSize", &["FMUstate"]);
}

#[test]
fn garbage_serialized_bytes_are_errors() {
    let src = cs_at("garbage-src", -FRAC_PI_2, 400.0, TOL);
    src.steps(0.0, H, 1);
    let mut s: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut s), "fmi2GetFMUstate");
    let good = src.serialize(s);

    let text = String::from_utf8(good.clone()).ok();
    let replace = |from: &str, to: &str| -> Vec<u8> {
        let t = text.as_deref().expect("the serialised state is JSON text");
        assert!(
            t.contains(from),
            "serialised format changed ({from} not found): update this test"
        );
        // The checksum recomputed: only the invariant checks can refuse it.
        reframe(t.replacen(from, to, 1).as_bytes())
    };
    let mut pseudo = Vec::with_capacity(4096);
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    for _ in 0..4096 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        pseudo.push(x as u8);
    }
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("random bytes", pseudo),
        ("all 0xFF", vec![0xFF; 100_000]),
        ("zeros", vec![0; 64]),
        ("truncated to half", good[..good.len() / 2].to_vec()),
        ("truncated by one byte", good[..good.len() - 1].to_vec()),
        ("one byte", good[..1].to_vec()),
        ("wrong version", replace("\"version\":3", "\"version\":4")),
        (
            "wrong GUID",
            replace(GUID, "{00000000-0000-0000-0000-000000000000}"),
        ),
        ("JSON of something else", b"{\"hello\": [1, 2, 3]}".to_vec()),
        ("deeply nested", "[".repeat(100_000).into_bytes()),
        ("NaN state", replace("\"time\":", "\"time\":NaN,\"x\":")),
    ];
    for (what, bytes) in &cases {
        let i = Inst::new(CS, "garbage");
        let mut st: fmi2FMUstate = null_mut();
        let status = i.deserialize(bytes, &mut st);
        assert!(st.is_null(), "{what}: no state handed out");
        i.expect_error(status, "fmi2DeSerializeFMUstate", &[]);
        // No crash and still answering; Reset brings it back.
        i.ok(i.reset(), &format!("{what}: fmi2Reset"));
        i.initialize(None);
        i.steps(0.0, H, 1);
    }
    // Empty: size 0, with a pointer and with NULL.
    for p in [good.as_ptr(), std::ptr::null()] {
        let i = Inst::new(CS, "garbage-empty");
        let mut st: fmi2FMUstate = null_mut();
        let status = unsafe { (api().fmi2DeSerializeFMUstate)(i.c, p as *const _, 0, &mut st) };
        assert!(st.is_null());
        i.expect_error(status, "fmi2DeSerializeFMUstate", &[]);
    }
    // The good bytes still work (the control).
    let i = Inst::new(CS, "garbage-control");
    let mut st: fmi2FMUstate = null_mut();
    i.ok(i.deserialize(&good, &mut st), "good bytes");
    // NULL out-pointer.
    let status = unsafe {
        (api().fmi2DeSerializeFMUstate)(i.c, good.as_ptr() as *const _, good.len(), null_mut())
    };
    i.expect_error(status, "fmi2DeSerializeFMUstate", &["FMUstate"]);
}

#[test]
fn freed_twice_foreign_and_dangling_states_are_errors() {
    let i = cs_at("free-a", -FRAC_PI_2, 400.0, TOL);
    let j = cs_at("free-b", -FRAC_PI_2, 400.0, TOL);
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    let copy = s;

    // Another instance's state.
    j.expect_error(j.set_state(copy), "fmi2SetFMUstate", &["FMUstate"]);
    j.ok(j.reset(), "reset");
    let mut c2 = copy;
    j.expect_error(j.free_state(&mut c2), "fmi2FreeFMUstate", &["FMUstate"]);
    assert_eq!(c2, copy, "a refused free leaves the pointer");
    j.ok(j.reset(), "reset");
    // Still valid for its owner.
    i.ok(i.set_state(copy), "owner's SetFMUstate");

    // Freed twice.
    i.ok(i.free_state(&mut s), "first fmi2FreeFMUstate");
    assert!(s.is_null());
    let mut again = copy;
    i.expect_error(i.free_state(&mut again), "fmi2FreeFMUstate", &["FMUstate"]);
    i.ok(i.reset(), "reset");
    // Used after free.
    i.expect_error(i.set_state(copy), "fmi2SetFMUstate", &["FMUstate"]);
    i.ok(i.reset(), "reset");
    // Freeing NULL is a no-op (FMI 2.0: "if *FMUstate is NULL, the call is ignored").
    let mut none: fmi2FMUstate = null_mut();
    i.ok(i.free_state(&mut none), "fmi2FreeFMUstate(NULL state)");
    // A pointer that was never a state.
    let mut junk = [0u64; 64];
    i.expect_error(
        i.set_state(void_ptr(&mut junk)),
        "fmi2SetFMUstate",
        &["FMUstate"],
    );
    i.ok(i.reset(), "reset");
    let mut jp = void_ptr(&mut junk);
    i.expect_error(i.free_state(&mut jp), "fmi2FreeFMUstate", &["FMUstate"]);
    assert!(junk.iter().all(|&w| w == 0));

    // Freeing an instance with states outstanding does not crash.
    let k = cs_at("free-outstanding", -FRAC_PI_2, 400.0, TOL);
    for _ in 0..3 {
        let mut s: fmi2FMUstate = null_mut();
        k.ok(k.get_state(&mut s), "fmi2GetFMUstate");
    }
    drop(k);
}

/// Well-formed serialised states whose values no fmi2SetReal would accept
/// (or whose solver numbers are not finite) are garbage too: refused by
/// fmi2DeSerializeFMUstate or fmi2SetFMUstate, never run.
#[test]
fn tampered_well_formed_states_are_refused() {
    let src = cs_at("tamper-src", -FRAC_PI_2, 400.0, TOL);
    src.steps(0.0, H, 1);
    let mut s: fmi2FMUstate = null_mut();
    src.ok(src.get_state(&mut s), "fmi2GetFMUstate");
    let good = String::from_utf8(src.serialize(s)).expect("JSON text");
    let cases: Vec<(&str, &str, String)> = vec![
        ("n < 1", "\"n\":11.0", "\"n\":-1.0".into()),
        ("c_N/k = 0", "\"cn_k\":8950000.0", "\"cn_k\":0.0".into()),
        ("R_w < 0", "\"r_w\":0.044", "\"r_w\":-0.044".into()),
        ("mu < 0", "\"mu\":0.12", "\"mu\":-0.12".into()),
        ("J = 0", "\"j\":0.0001", "\"j\":0.0".into()),
        ("m_R < 0", "\"m_r\":0.1", "\"m_r\":-0.1".into()),
        ("f_s = 0", "\"f_s\":45000.0", "\"f_s\":0.0".into()),
        ("F_N < 0", "\"f_n\":400.0", "\"f_n\":-400.0".into()),
        (
            "period-averaged with modal inputs",
            "\"excitation\":\"Sinusoidal\",\"contact_mode\":\"Instantaneous\"",
            "\"excitation\":\"ModalInputs\",\"contact_mode\":\"PeriodAveraged\"".into(),
        ),
        // JSON has no NaN or infinity: the solver's numbers are tampered
        // with to values its parser accepts but the solver never produces.
        ("solver rtol > 0.1", "\"rtol\":1e-6", "\"rtol\":0.5".into()),
        ("solver rtol < 0", "\"rtol\":1e-6", "\"rtol\":-1e-6".into()),
        ("solver h_max = 0", "\"h_max\":null", "\"h_max\":0.0".into()),
        (
            "solver h_max < 0",
            "\"h_max\":null",
            "\"h_max\":-1e-3".into(),
        ),
        (
            "tolerance < 0",
            "\"tolerance\":1e-6",
            "\"tolerance\":-1.0".into(),
        ),
    ];
    let mut accepted = Vec::new();
    for (what, from, to) in &cases {
        assert!(
            good.contains(from),
            "serialised format changed ({from} not found): update this test"
        );
        let bytes = good.replacen(from, to, 1).into_bytes();
        let i = Inst::new(CS, "tamper");
        let mut st: fmi2FMUstate = null_mut();
        let d = i.deserialize(&bytes, &mut st);
        let status = if d == OK { i.set_state(st) } else { d };
        let logs = i.logs();
        if status == OK {
            // Accepted: at least it must not panic when run.
            let step = i.do_step(i.real(TIME), H);
            let logs = i.logs();
            assert!(
                !logs.iter().any(|e| e.message.contains("panic")),
                "{what}: {logs:#?}"
            );
            accepted.push(format!(
                "{what} (then fmi2DoStep gave {})",
                status_name(step)
            ));
        } else {
            assert_eq!(status, ERROR, "{what}");
            assert!(
                logs.iter().any(|e| e.level == log::Level::Error
                    && (e.message.contains("fmi2DeSerializeFMUstate")
                        || e.message.contains("fmi2SetFMUstate"))),
                "{what}: the refusal is logged: {logs:#?}"
            );
        }
    }
    assert!(
        accepted.is_empty(),
        "tampered states accepted: {accepted:#?}"
    );
}
