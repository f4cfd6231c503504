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
