//! FMU state: get/set/free, in-place update, serialise/deserialise round
//! trips that continue bit for bit, and the refusals of foreign, freed and
//! corrupted states.
use std::ptr::null_mut;

use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;

const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const TIME: u32 = Var::time as u32;

/// A Co-Simulation instance after a few steps with an input derivative.
fn stepped(prefix: &str) -> (Inst, f64) {
    let i = Inst::new(api(), CS, prefix);
    i.ok(i.set_reals(&[LAMBDA, U], &[-0.7, 0.3]), "set");
    i.initialize(None);
    let mut t = 0.0;
    for _ in 0..3 {
        i.ok(i.do_step(t, 0.1), "step");
        t += 0.1;
    }
    i.ok(i.set_input_derivative(U, 1, 2.5), "u'");
    (i, t)
}

/// The bits of time, x and u after `n` steps of 0.1 from `t`.
fn record(i: &Inst, mut t: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for _ in 0..n {
        i.ok(i.do_step(t, 0.1), "step");
        t += 0.1;
        out.extend(i.get_reals(&[TIME, X, U]).1.iter().map(|v| v.to_bits()));
    }
    out
}

#[test]
fn get_and_set_fmu_state_continue_bit_for_bit() {
    let (i, t) = stepped("state");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get");
    let first = record(&i, t, 5);
    i.ok(i.set_state(s), "set");
    assert_eq!(record(&i, t, 5), first);
    // Updated in place: the same handle, the later state.
    let handle = s;
    i.ok(i.get_state(&mut s), "get again");
    assert_eq!(s, handle);
    let later = record(&i, t + 0.5, 2);
    i.ok(i.set_state(s), "set later");
    assert_eq!(record(&i, t + 0.5, 2), later);
    i.ok(i.free_state(&mut s), "free");
    assert!(s.is_null(), "the importer's handle is set to NULL");
}

#[test]
fn serialised_states_continue_bit_for_bit_here_and_in_another_instance() {
    let (i, t) = stepped("ser");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get");
    let bytes = i.serialize(s);
    let first = record(&i, t, 5);
    // The same bytes again from the same state: serialisation is a function.
    assert_eq!(i.serialize(s), bytes);
    let other = Inst::new(api(), CS, "ser-other");
    let mut d: fmi2FMUstate = null_mut();
    other.ok(other.deserialize(&bytes, &mut d), "deserialize");
    other.ok(other.set_state(d), "set");
    assert_eq!(record(&other, t, 5), first);
    // Deserialised and serialised again: the same bytes.
    assert_eq!(other.serialize(d), bytes);
}

#[test]
fn a_state_restores_the_mode_and_the_interface_must_match() {
    let i = Inst::new(api(), ME, "mode");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get in Instantiated");
    i.initialize(None);
    i.to_continuous_time();
    i.ok(i.set_state(s), "back to Instantiated");
    // Instantiated again: set-up is allowed, continuous-time calls are not.
    i.ok(i.setup(None), "setup");
    i.expect_error(
        i.set_time(1.0),
        &["fmi2SetTime", "not allowed in Instantiated"],
    );
    // A Model Exchange state refused by a Co-Simulation instance.
    let bytes = {
        let j = Inst::new(api(), ME, "me-bytes");
        let mut s: fmi2FMUstate = null_mut();
        j.ok(j.get_state(&mut s), "get");
        j.serialize(s)
    };
    let cs = Inst::new(api(), CS, "cs");
    let mut d: fmi2FMUstate = null_mut();
    cs.expect_error(
        cs.deserialize(&bytes, &mut d),
        &["ModelExchange", "CoSimulation"],
    );
}

#[test]
fn foreign_freed_and_corrupted_states_are_refused() {
    let (i, _) = stepped("refuse");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get");
    let bytes = i.serialize(s);
    let mut gone = s;
    i.ok(i.free_state(&mut gone), "free");
    i.expect_error(
        i.set_state(s),
        &["fmi2SetFMUstate", "not made by this instance, or was freed"],
    );
    // Another instance's state.
    let (j, _) = stepped("refuse-j");
    let mut theirs: fmi2FMUstate = null_mut();
    j.ok(j.get_state(&mut theirs), "get");
    let (k, _) = stepped("refuse-k");
    k.expect_error(
        k.set_state(theirs),
        &["fmi2SetFMUstate", "not made by this instance"],
    );
    // Every truncation and a flipped bit in every byte of the payload.
    for n in [0, 1, 20, bytes.len() / 2, bytes.len() - 1] {
        let (k, _) = stepped("trunc");
        let mut d: fmi2FMUstate = null_mut();
        k.expect_error(
            k.deserialize(&bytes[..n], &mut d),
            &["fmi2DeSerializeFMUstate"],
        );
        assert!(d.is_null());
    }
    let mut flipped = 0;
    for at in 0..bytes.len() {
        let mut b = bytes.clone();
        b[at] ^= 0x10;
        let (k, _) = stepped("flip");
        let mut d: fmi2FMUstate = null_mut();
        assert_eq!(k.deserialize(&b, &mut d), ERROR, "flip at {at}");
        flipped += 1;
    }
    assert_eq!(flipped, bytes.len());
}

#[test]
fn serialise_into_a_short_buffer_is_an_error_that_says_the_size() {
    let (i, _) = stepped("short");
    let mut s: fmi2FMUstate = null_mut();
    i.ok(i.get_state(&mut s), "get");
    let n = i.serialize(s).len();
    let mut buf = vec![0 as fmi2Byte; n - 1];
    let status = unsafe { (api().fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr(), n - 1) };
    i.expect_error(
        status,
        &[
            "fmi2SerializeFMUstate",
            &(n - 1).to_string(),
            &n.to_string(),
        ],
    );
    assert!(buf.iter().all(|&b| b == 0), "nothing written");
}

/// `bytes` (a serialised state) with its JSON payload edited by `edit` and
/// the CRC-32 recomputed: only the semantic validation can refuse it.
fn forged(bytes: &[u8], edit: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    let mut json: serde_json::Value = serde_json::from_slice(&bytes[nl + 1..]).expect("JSON");
    edit(&mut json);
    let text = serde_json::to_string(&json).expect("JSON");
    let crc = fmi2_shell::instance::crc32(text.as_bytes());
    let mut out = format!("fmi2_shell FMU state crc32={crc:08x}\n").into_bytes();
    out.extend_from_slice(text.as_bytes());
    out
}

/// The shell's generic part of the one validation, with the test model:
/// each impossible content is refused by fmi2DeSerializeFMUstate (the
/// CRC-32 recomputed) and, in a state of ours altered in memory, by
/// fmi2SetFMUstate, with the same message naming the field; the instance
/// is unchanged by the refusal.
#[test]
fn forged_states_are_refused_by_deserialise_and_set_alike() {
    use fmi2_shell::{Experiment, Interface, Mode, Snapshot};
    type Edit = Box<dyn Fn(&mut Snapshot<crate::dahlquist::Dahlquist>)>;
    let cases: Vec<(&str, Edit, Vec<&str>)> = vec![
        (
            "a Model Exchange mode",
            Box::new(|s| s.mode = Mode::ContinuousTimeMode),
            vec!["mode = ContinuousTimeMode", "not a mode of CoSimulation"],
        ),
        (
            "the other interface",
            Box::new(|s| s.interface = Interface::ModelExchange),
            vec!["interface = ModelExchange", "this instance is CoSimulation"],
        ),
        (
            "a time before the start",
            Box::new(|s| s.experiment.start_time = 5.0),
            vec!["time = 0.30000000000000004 s is before startTime = 5.0 s"],
        ),
        (
            "a time past the stop time",
            Box::new(|s| s.experiment.stop_time = Some(0.2)),
            vec!["time = 0.30000000000000004 s is past stopTime = 0.2 s"],
        ),
        (
            "a tolerance of 2",
            Box::new(|s| s.experiment.tolerance = Some(2.0)),
            vec!["experiment", "tolerance = 2.0 must be in (0, 1)"],
        ),
        (
            "a parameter past its max",
            Box::new(|s| s.model.vars.params.lambda = 1e3),
            vec!["lambda = 1000.0", "maximum 100.0"],
        ),
        (
            "an input past its min",
            Box::new(|s| s.model.vars.inputs.u = -2e6),
            vec!["u = -2000000.0", "minimum"],
        ),
        (
            "an input derivative set after the state's time (the record's)",
            Box::new(|s| {
                s.model.vars.rates.set(0, 1, 2.0, 0.5);
            }),
            vec!["derivatives of u were set at, t_ref = 0.5 s, is after the model's time"],
        ),
        (
            "another time before initialisation",
            Box::new(|s| {
                s.mode = Mode::Instantiated;
                s.experiment = Experiment {
                    tolerance: None,
                    start_time: 0.0,
                    stop_time: None,
                };
            }),
            vec!["time = 0.30000000000000004 s in Instantiated, but startTime = 0.0 s"],
        ),
        (
            "another GUID",
            Box::new(|s| s.guid = "{not-this-one}".into()),
            vec!["GUID {not-this-one} does not fit this FMU"],
        ),
    ];
    for (what, edit, words) in cases {
        let (i, _) = stepped("forged");
        let mut s: fmi2FMUstate = null_mut();
        i.ok(i.get_state(&mut s), "get");
        let bytes = i.serialize(s);
        // fmi2DeSerializeFMUstate of the edited, re-checksummed bytes.
        let bad = forged(&bytes, |j| {
            let mut snap: Snapshot<crate::dahlquist::Dahlquist> =
                serde_json::from_value(j.clone()).expect("snapshot");
            edit(&mut snap);
            *j = serde_json::to_value(&snap).expect("JSON");
        });
        let (j, _) = stepped("forged-into");
        let before = j.get_reals(&[TIME, X, U]).1;
        let mut d: fmi2FMUstate = null_mut();
        let status = j.deserialize(&bad, &mut d);
        let by_bytes = j.messages(log::Level::Error);
        assert_eq!(status, ERROR, "{what}: deserialised");
        assert!(d.is_null(), "{what}: no state handed out");
        // fmi2SetFMUstate of our own state altered in memory: the test owns
        // the model type, so the handle is a Snapshot<Dahlquist> it may edit.
        // SAFETY: `s` came from fmi2GetFMUstate of `i` and is not freed.
        edit(unsafe { &mut *(s as *mut Snapshot<crate::dahlquist::Dahlquist>) });
        let status = i.set_state(s);
        let by_set = i.messages(log::Level::Error);
        assert_eq!(status, ERROR, "{what}: set");
        assert!(
            by_bytes.contains("fmi2DeSerializeFMUstate") && by_set.contains("fmi2SetFMUstate"),
            "{what}: the function is named: {by_bytes} / {by_set}"
        );
        for w in &words {
            assert!(by_bytes.contains(w), "{what}: {w:?} not in {by_bytes}");
            assert!(by_set.contains(w), "{what}: {w:?} not in {by_set}");
        }
        let strip = |m: &str, f: &str| m.replacen(f, "", 1);
        assert_eq!(
            strip(&by_bytes, "fmi2DeSerializeFMUstate"),
            strip(&by_set, "fmi2SetFMUstate"),
            "{what}: one validation, one message"
        );
        assert_eq!(
            j.get_reals(&[TIME, X, U]).1,
            before,
            "{what}: the refusal changed nothing"
        );
    }
}
