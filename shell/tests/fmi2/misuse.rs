//! The shell's misuse cases (docs/reliability.md), each a regression test
//! that failed before its fix: a foreign pointer to a small allocation,
//! fmusim's fmi2FreeFMUstate given the state itself (docs/importers.md,
//! "fmusim"), a step past the stop time, messages that name the function,
//! the variable, the value and the rule with numbers in their shortest
//! form, and non-finite directional derivatives.
use std::ptr::null_mut;

use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;
use crate::guards::call_all;

const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const Y: u32 = Var::y as u32;
const DER_X: u32 = Var::der_x as u32;

/// 8 readable bytes holding `value` right before an unmapped page: a
/// foreign "component" that is a small allocation, where any read past its
/// 8 bytes faults (SIGSEGV) instead of going unnoticed.
struct GuardPage {
    base: *mut libc::c_void,
    len: usize,
}

impl GuardPage {
    fn new(value: u64) -> (GuardPage, fmi2Component) {
        let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as usize;
        let (prot, flags) = (
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
        );
        let base = unsafe { libc::mmap(null_mut(), 2 * page, prot, flags, -1, 0) };
        assert_ne!(base, libc::MAP_FAILED);
        let guard = unsafe { (base as *mut u8).add(page) } as *mut libc::c_void;
        assert_eq!(unsafe { libc::mprotect(guard, page, libc::PROT_NONE) }, 0);
        let word = unsafe { (base as *mut u8).add(page - 8) } as *mut u64;
        unsafe { word.write(value) };
        (
            GuardPage {
                base,
                len: 2 * page,
            },
            word as fmi2Component,
        )
    }
}

impl Drop for GuardPage {
    fn drop(&mut self) {
        unsafe { libc::munmap(self.base, self.len) };
    }
}

#[test]
fn item5_a_foreign_pointer_to_8_bytes_is_refused_without_reading_past_them() {
    for value in [0, u64::MAX, 0x464d_4932_5368_656b] {
        let (page, c) = GuardPage::new(value);
        for (f, s) in call_all(c) {
            assert_eq!(s, ERROR, "{f}(foreign 8 bytes {value:#x})");
        }
        unsafe { (api().fmi2FreeInstance)(c) };
        assert_eq!(unsafe { *(c as *const u64) }, value, "not written to");
        drop(page);
    }
    // A Box<u64> of the heap, likewise (out-of-bounds reads here show
    // under valgrind or ASan rather than as a fault).
    let mut b = Box::new(7u64);
    let c = &mut *b as *mut u64 as fmi2Component;
    for (f, s) in call_all(c) {
        assert_eq!(s, ERROR, "{f}(Box<u64>)");
    }
    assert_eq!(*b, 7);
}

/// fmusim v0.0.39 calls fmi2FreeFMUstate(c, state) instead of (c, &state).
fn free_the_state_itself(i: &Inst, s: fmi2FMUstate) -> fmi2Status {
    unsafe { (i.api.fmi2FreeFMUstate)(i.c, s as *mut fmi2FMUstate) }
}

#[test]
fn item6_free_fmu_state_given_the_state_itself_frees_it_with_ok() {
    for logging in [true, false] {
        let i = Inst::with_logging(api(), CS, "fmusim", logging);
        i.initialize(None);
        let (mut s, mut kept): (fmi2FMUstate, fmi2FMUstate) = (null_mut(), null_mut());
        i.ok(i.get_state(&mut s), "get");
        i.ok(i.get_state(&mut kept), "get another");
        i.clear_logs();
        assert_eq!(
            free_the_state_itself(&i, s),
            OK,
            "fmusim stops on anything else"
        );
        let warnings = i.messages(log::Level::Warn);
        if logging {
            assert!(
                warnings.starts_with("fmi2FreeFMUstate: ")
                    && warnings.contains("instead of its address"),
                "{warnings:?}"
            );
        } else {
            assert!(warnings.is_empty(), "logging off: {warnings:?}");
        }
        // Freed: refused from now on; the other state is untouched.
        assert_eq!(free_the_state_itself(&i, s), ERROR, "freed twice");
        let i = Inst::new(api(), CS, "fmusim-2");
        i.initialize(None);
        let mut s: fmi2FMUstate = null_mut();
        i.ok(i.get_state(&mut s), "get");
        i.ok(free_the_state_itself(&i, s), "free");
        i.expect_error(i.set_state(s), &["fmi2SetFMUstate", "freed"]);
    }
}

#[test]
fn item6_anything_but_a_state_of_this_instance_is_still_refused() {
    let i = Inst::new(api(), CS, "not-mine");
    let j = Inst::new(api(), CS, "theirs");
    let mut theirs: fmi2FMUstate = null_mut();
    j.ok(j.get_state(&mut theirs), "get");
    // The address of another instance's state.
    i.expect_error(
        i.free_state(&mut theirs),
        &["fmi2FreeFMUstate", "not made by this instance"],
    );
    // A slot holding a foreign pointer.
    let mut junk = [0u64; 4];
    let mut slot = junk.as_mut_ptr() as fmi2FMUstate;
    let i = Inst::new(api(), CS, "not-mine-2");
    i.expect_error(
        i.free_state(&mut slot),
        &["fmi2FreeFMUstate", "not made by this instance"],
    );
    // Theirs still works.
    j.ok(j.set_state(theirs), "their state is intact");
}

/// A Co-Simulation instance with stop time `stop`, at time `t` after steps
/// of `h` (the importer's own sum, as FMPy computes its communication points).
fn at(stop: f64, h: f64, n: usize) -> (Inst, f64) {
    let i = Inst::with_logging(api(), CS, "stop", true);
    i.initialize(Some(stop));
    let mut t = 0.0;
    for _ in 0..n {
        i.ok(i.do_step(t, h), "step before the stop time");
        t += h;
    }
    (i, t)
}

#[test]
fn item8_a_step_past_the_stop_time_is_an_error_beyond_rounding() {
    // Ends exactly at, or by rounding just past, the stop time: allowed.
    let (i, t) = at(0.3, 0.1, 2);
    i.ok(
        i.do_step(t, 0.1),
        "the last step, ending at 0.1 + 0.1 + 0.1",
    );
    assert_eq!(t + 0.1, 0.30000000000000004);
    let (i, t) = at(1.0, 0.25, 3);
    i.ok(i.do_step(t, 0.25), "ending exactly at the stop time");
    // FMPy steps to start + n * interval unclamped when it is within a
    // relative 1e-9 of the stop time (math.isclose): 3 * 0.3333333334.
    let (i, t) = at(1.0, 0.3333333334, 2);
    i.ok(i.do_step(t, 0.3333333334), "FMPy's last step, 2e-10 past");
    // Past it by more than rounding: fmi2Error, naming the function, the
    // values and the rule, and the step that would have been allowed.
    let (i, t) = at(1.0, 0.25, 3);
    i.expect_error(
        i.do_step(t, 0.25 + 2e-9),
        &["fmi2DoStep", "past stopTime = 1.0"],
    );
    let (i, t) = at(0.3, 0.1, 2);
    let status = i.do_step(t, 0.1 + 1e-9);
    i.expect_error(
        status,
        &[
            "fmi2DoStep",
            "stopTime = 0.3",
            "section 2.1.6",
            "end at t = 0.300000001 s",
        ],
    );
    let (i, t) = at(1.0, 0.25, 4);
    i.expect_error(i.do_step(t, 0.25), &["fmi2DoStep", "past stopTime = 1.0"]);
    // No stop time defined: no limit.
    let i = Inst::new(api(), CS, "no-stop");
    i.initialize(None);
    i.ok(i.do_step(0.0, 1e3), "a long step");
}

#[test]
fn item8_model_exchange_may_evaluate_past_the_stop_time() {
    let i = Inst::new(api(), ME, "me-stop");
    i.initialize(Some(0.3));
    i.to_continuous_time();
    i.ok(i.set_time(0.35), "an integrator's step past the stop time");
    i.ok(i.get_derivatives(1).0, "evaluated there");
}

/// `call` on a fresh Co-Simulation instance (Instantiated, logging on) is
/// refused with a message of at most 400 characters that contains every
/// piece of `words`.
#[track_caller]
fn says(call: impl Fn(&Inst) -> fmi2Status, words: &[&str]) {
    let i = Inst::with_logging(api(), CS, "says", true);
    i.clear_logs();
    let status = call(&i);
    let msgs: Vec<String> = i.logs().into_iter().map(|e| e.message).collect();
    assert!(
        status == ERROR || status == DISCARD,
        "{words:?}: {} {msgs:?}",
        status_name(status)
    );
    let m = msgs.last().cloned().unwrap_or_default();
    for w in words {
        assert!(m.contains(w), "{w:?} not in {m:?}");
    }
    assert!(m.len() <= 400, "{} characters: {m}", m.len());
}

#[test]
fn item9_refusals_name_function_variable_value_and_rule_in_short_numbers() {
    says(
        |i| i.set_real(U, -1e300),
        &[
            "fmi2SetReal",
            "u = -1e300",
            "minimum -1000000.0",
            "modelDescription.xml",
        ],
    );
    says(
        |i| i.set_real(LAMBDA, f64::NAN),
        &["fmi2SetReal", "lambda = NaN", "finite"],
    );
    let in_init = |i: &Inst| i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    says(
        |i| {
            in_init(i);
            i.get_reals(&[6]).0
        },
        &["fmi2GetReal", "value reference 6", "0 to 5"],
    );
    says(
        |i| {
            i.ok(i.setup(Some(0.0)), "stop time 0");
            i.ok(i.enter_init(), "enter");
            i.ok(i.exit_init(), "exit");
            i.do_step(0.0, 5e-324)
        },
        &[
            "fmi2DoStep",
            "t = 5e-324 s",
            "stopTime = 0.0",
            "section 2.1.6",
        ],
    );
    says(
        |i| unsafe { (i.api.fmi2SetupExperiment)(i.c, 1, -1e-320, 0.0, 0, 0.0) },
        &["fmi2SetupExperiment", "tolerance = -1e-320", "(0, 1)"],
    );
    says(
        |i| i.set_input_derivative(U, 3, 1.0),
        &["fmi2SetRealInputDerivatives", "order 3", "u", "1 to 1"],
    );
    says(
        |i| i.set_input_derivative(U, 1, f64::INFINITY),
        &["derivative 1 of u = inf", "finite"],
    );
    says(
        |i| {
            i.initialize(None);
            let mut r = 0.0;
            unsafe { (i.api.fmi2GetRealStatus)(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut r) }
        },
        &[
            "fmi2GetRealStatus",
            "status kind 0",
            "fmi2LastSuccessfulTime",
        ],
    );
    says(
        |i| {
            i.initialize(None);
            i.do_step(0.1, 0.1)
        },
        &[
            "fmi2DoStep",
            "currentCommunicationPoint = 0.1 s",
            "FMU's time 0.0",
        ],
    );
    says(
        |i| {
            in_init(i);
            i.directional(&[Y], &[X], &[f64::NAN]).0
        },
        &[
            "fmi2GetDirectionalDerivative",
            "dvKnown for x = NaN",
            "finite",
        ],
    );
}

#[test]
fn item4_directional_derivatives_that_overflow_are_refused() {
    let i = Inst::new(api(), ME, "dd-overflow");
    i.ok(i.set_real(LAMBDA, -1000.0), "lambda");
    i.initialize(None);
    // Finite seeds, a finite Jacobian, an infinite product.
    let (s, d) = i.directional(&[DER_X, Y], &[X], &[1e306]);
    assert_eq!(s, ERROR, "{d:?} with {}", status_name(s));
    let errors = i.messages(log::Level::Error);
    assert!(
        errors.contains("fmi2GetDirectionalDerivative")
            && errors.contains("der(x)")
            && errors.contains("-inf"),
        "{errors}"
    );
    let i = Inst::new(api(), ME, "dd-fine");
    i.ok(i.set_real(LAMBDA, -1000.0), "lambda");
    i.initialize(None);
    let (s, d) = i.directional(&[DER_X, Y], &[X], &[1e300]);
    i.ok(s, "a finite product");
    assert_eq!(d, [-1e303, 1e300]);
}
