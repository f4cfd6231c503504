//! Intermediate update (FMI 3.0.2 §4.2.2) with the test model, whose
//! internal points are the quarters of each step: the callback comes at
//! increasing times inside (t, t + h], the values read there are those of
//! the run split at the points, an early return leaves exactly that run's
//! state, and only the required outputs may be read there.
use std::ffi::{c_void, CStr};
use std::ptr::null;

use crate::dahlquist::vars::{Var, GUID};
use crate::fmi;
use crate::harness::*;

const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const Y: u32 = Var::y as u32;

/// What the importer does in its callback, and what it saw there.
struct Watch {
    c: fmi3Instance,
    /// (time, y read, canReturnEarly, finished, get allowed, set requested)
    seen: Vec<(f64, f64, bool, bool, bool, bool)>,
    /// Request an early return at this call (0-based), at this time.
    return_at: Option<(usize, f64)>,
    /// Read this value reference instead of y (a status kept).
    read: u32,
    statuses: Vec<fmi3Status>,
    /// Try to set u in the callback.
    try_set: bool,
}

unsafe extern "C" fn log(_: *mut c_void, _: fmi3Status, _: fmi3String, m: fmi3String) {
    eprintln!("{}", unsafe { CStr::from_ptr(m) }.to_string_lossy());
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn update(
    env: *mut c_void,
    time: f64,
    set_requested: bool,
    get_allowed: bool,
    finished: bool,
    can_return: bool,
    requested: *mut bool,
    early_time: *mut f64,
) {
    let w = unsafe { &mut *(env as *mut Watch) };
    let mut y = f64::NAN;
    let s = unsafe { fmi::fmi3GetFloat64(w.c, &w.read, 1, &mut y, 1) };
    w.statuses.push(s);
    if w.try_set {
        let s = unsafe { fmi::fmi3SetFloat64(w.c, &U, 1, &1.0, 1) };
        w.statuses.push(s);
    }
    if let Some((k, t)) = w.return_at {
        if k == w.seen.len() {
            unsafe { (*requested, *early_time) = (true, t) };
        }
    }
    w.seen
        .push((time, y, can_return, finished, get_allowed, set_requested));
}

/// A Co-Simulation instance with the callback, initialised at
/// λ = −0.7, u = 0.3, x = 2; `required` the intermediate variables.
fn watched(w: &mut Watch, required: &[u32], early_allowed: bool) -> fmi3Instance {
    let token = std::ffi::CString::new(GUID).expect("no NUL");
    let c = unsafe {
        fmi::fmi3InstantiateCoSimulation(
            c"watched".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            early_allowed,
            required.as_ptr(),
            required.len(),
            w as *mut Watch as *mut c_void,
            Some(log),
            Some(update),
        )
    };
    w.c = c;
    c
}

fn watch() -> Watch {
    Watch {
        c: std::ptr::null_mut(),
        seen: Vec::new(),
        return_at: None,
        read: Y,
        statuses: Vec::new(),
        try_set: false,
    }
}

fn initialise(c: fmi3Instance) {
    unsafe {
        let vr = [LAMBDA, U, X];
        let v = [-0.7, 0.3, 2.0];
        assert_eq!(fmi::fmi3SetFloat64(c, vr.as_ptr(), 3, v.as_ptr(), 3), OK);
        assert_eq!(
            fmi::fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi::fmi3ExitInitializationMode(c), OK);
    }
}

/// (status, earlyReturn, lastSuccessfulTime)
fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, bool, f64) {
    let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
    let s = unsafe { fmi::fmi3DoStep(c, t, h, false, &mut ev, &mut term, &mut early, &mut last) };
    (s, early, last)
}

fn x_of(c: fmi3Instance) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { fmi::fmi3GetFloat64(c, &X, 1, &mut x, 1) }, OK);
    x
}

/// x at each of `times` of a run without callback, split there.
fn split_run(times: &[f64]) -> Vec<f64> {
    let i = Inst::new(Kind::CS);
    initialise(i.c);
    let mut t = 0.0;
    times
        .iter()
        .map(|&t1| {
            assert_eq!(step(i.c, t, t1 - t).0, OK);
            t = t1;
            x_of(i.c)
        })
        .collect()
}

#[test]
fn the_callback_sees_the_split_run_at_increasing_times_and_the_step_is_undisturbed() {
    let mut w = watch();
    let c = watched(&mut w, &[Y], true);
    assert!(!c.is_null());
    initialise(c);
    let (t0, h) = (0.0, 0.4);
    assert_eq!(step(c, t0, h), (OK, false, 0.4));
    let times: Vec<f64> = w.seen.iter().map(|s| s.0).collect();
    assert_eq!(times, [0.1, 0.2, 0.30000000000000004, 0.4]);
    let want = split_run(&times[..3]);
    for (k, s) in w.seen.iter().enumerate() {
        let (_, y, can_return, finished, get, set) = *s;
        assert!(finished && get && !set, "{s:?}");
        assert_eq!(can_return, k < 3, "not at the step's end");
        if k < 3 {
            assert_eq!(y.to_bits(), want[k].to_bits(), "point {k}");
        }
    }
    // The end: the undisturbed step, bit for bit as without a callback.
    let plain = Inst::new(Kind::CS);
    initialise(plain.c);
    assert_eq!(step(plain.c, t0, h).0, OK);
    assert_eq!(x_of(c).to_bits(), x_of(plain.c).to_bits());
    assert_eq!(w.seen[3].1.to_bits(), x_of(plain.c).to_bits());
    assert!(w.statuses.iter().all(|&s| s == OK));
    unsafe { fmi::fmi3FreeInstance(c) };
}

#[test]
fn an_early_return_leaves_the_split_runs_state_and_the_next_step_continues_it() {
    for (ask, want_t, splits) in [
        // at the second point: the run split at 0.1, 0.2
        (0.2, 0.2, vec![0.1, 0.2, 0.4]),
        // between the first and the second: stepped from 0.1 to 0.15
        (0.15, 0.15, vec![0.1, 0.15, 0.4]),
        // after the point: the FMU stops at the point
        (0.35, 0.2, vec![0.1, 0.2, 0.4]),
    ] {
        let mut w = watch();
        w.return_at = Some((1, ask));
        let c = watched(&mut w, &[Y], true);
        initialise(c);
        assert_eq!(step(c, 0.0, 0.4), (OK, true, want_t), "ask {ask}");
        assert_eq!(w.seen.len(), 2, "no callback after the early return");
        let want = split_run(&splits);
        assert_eq!(x_of(c).to_bits(), want[1].to_bits(), "ask {ask}");
        w.return_at = None;
        assert_eq!(step(c, want_t, 0.4 - want_t).0, OK);
        assert_eq!(x_of(c).to_bits(), want[2].to_bits(), "ask {ask}");
        unsafe { fmi::fmi3FreeInstance(c) };
    }
}

#[test]
fn an_early_return_is_refused_unless_allowed_or_before_the_previous_point() {
    // earlyReturnAllowed = false: canReturnEarly is false, requests ignored
    let mut w = watch();
    w.return_at = Some((1, 0.2));
    let c = watched(&mut w, &[Y], false);
    initialise(c);
    assert_eq!(step(c, 0.0, 0.4), (OK, false, 0.4));
    assert!(w.seen.iter().all(|s| !s.2));
    unsafe { fmi::fmi3FreeInstance(c) };
    // a time before the previous point: an error, not a silent later time
    let mut w = watch();
    w.return_at = Some((2, 0.05));
    let c = watched(&mut w, &[Y], true);
    initialise(c);
    assert_eq!(step(c, 0.0, 0.4).0, ERROR);
    unsafe { fmi::fmi3FreeInstance(c) };
}

#[test]
fn only_the_required_outputs_may_be_read_and_nothing_set_in_the_callback() {
    let mut w = watch();
    w.read = X;
    let c = watched(&mut w, &[Y], true);
    initialise(c);
    assert_eq!(step(c, 0.0, 0.4).0, ERROR, "x is not required");
    assert_eq!(w.statuses, [ERROR]);
    unsafe { fmi::fmi3FreeInstance(c) };
    let mut w = watch();
    w.try_set = true;
    let c = watched(&mut w, &[Y], true);
    initialise(c);
    assert_eq!(step(c, 0.0, 0.4).0, ERROR, "no set inside");
    assert_eq!(w.statuses, [OK, ERROR]);
    unsafe { fmi::fmi3FreeInstance(c) };
    // required variables must be outputs, and need the callback
    let mut w = watch();
    assert!(watched(&mut w, &[X], true).is_null(), "x is no output");
    let token = std::ffi::CString::new(GUID).expect("no NUL");
    let c = unsafe {
        fmi::fmi3InstantiateCoSimulation(
            c"no callback".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            &Y,
            1,
            std::ptr::null_mut(),
            Some(log),
            None,
        )
    };
    assert!(c.is_null());
}
