//! Every Real parameter and input of USMContact in its range
//! (docs/reliability.md, "Bounded doStep"): the value (w2_hat = 1e300) that
//! gave NaN directional derivatives with fmi2OK is refused
//! when set, and every corner of the documented ranges runs: each ranged
//! variable at each end with the others at their start values, all at their
//! minima and all at their maxima; Co-Simulation steps of 1e-4 s and 1e-3 s,
//! and in Model Exchange the derivatives and every directional derivative (each
//! unknown along each state and continuous input): fmi2OK with every value finite, or
//! fmi2Discard with a message for the cases of [`EXPECTED_REFUSALS`].
use crate::harness::*;
use fmi_sys::fmi2::fmi2Type;
use std::sync::mpsc;
use std::time::Duration;
use usm_contact::model::vars::UNKNOWNS;
use usm_contact::model::vars::{Var, STATES as STATE_VARS};

/// A hang detector, not a benchmark (the work budget of a doStep keeps one
/// under a second in a release build; a debug build is ~20 times slower).
const MAX_RUN: Duration = Duration::from_secs(60);

/// Runs `f` in a thread; fails the test if it takes longer than [`MAX_RUN`].
fn within_time<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(MAX_RUN) {
        Ok(x) => x,
        Err(mpsc::RecvTimeoutError::Timeout) => {
            panic!("{what}: no answer within {MAX_RUN:?} (a hang)")
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("{what}: the run panicked"),
    }
}

/// (value reference, min, max) of every Real parameter and input.
fn ranged() -> Vec<(u32, f64, f64)> {
    REAL_PARAMETERS
        .iter()
        .chain(&REAL_INPUTS)
        .map(|&vr| {
            let info = Var::ALL[vr as usize].info();
            let (lo, hi) = (info.min, info.max);
            (vr, lo.expect("a min"), hi.expect("a max"))
        })
        .collect()
}

type Corner = Vec<(u32, f64)>;

fn corners() -> Vec<(String, Corner)> {
    let vars = ranged();
    let mut out = Vec::new();
    for &(vr, lo, hi) in &vars {
        out.push((format!("{} = {lo:e}", name(vr)), vec![(vr, lo)]));
        out.push((format!("{} = {hi:e}", name(vr)), vec![(vr, hi)]));
    }
    out.push((
        "all at min".into(),
        vars.iter().map(|v| (v.0, v.1)).collect(),
    ));
    out.push((
        "all at max".into(),
        vars.iter().map(|v| (v.0, v.2)).collect(),
    ));
    out
}

#[derive(Debug, Clone, PartialEq)]
enum Outcome {
    Finite,
    Refused(fmi2Status, String),
}

fn refusal(i: &Inst, s: fmi2Status) -> Outcome {
    let msg = i.logs().last().map(|e| e.message.clone());
    Outcome::Refused(s, msg.unwrap_or_default())
}

/// Sets the corner on an instance of `kind` with `excitation` and
/// `contact_mode`, initialises it; None if initialisation refused (with why).
fn start(kind: fmi2Type, (excitation, mode): (i32, i32), corner: &Corner) -> Result<Inst, Outcome> {
    let i = Inst::with_logging(kind, "ranges", true);
    i.ok(i.set_integer(EXCITATION, excitation), "excitation");
    i.ok(i.set_integer(CONTACT_MODE, mode), "contact_mode");
    for &(vr, x) in corner {
        i.ok(
            i.set_real(vr, x),
            &format!("{} = {x:e} (in range)", name(vr)),
        );
    }
    i.ok(i.setup_experiment(None, 0.0, None), "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    match i.exit_init() {
        OK => Ok(i),
        s => Err(refusal(&i, s)),
    }
}

#[track_caller]
fn all_finite(i: &Inst, what: &str) {
    let vrs = real_vrs();
    let (s, v) = i.get_reals(&vrs);
    i.ok(s, &format!("{what}: fmi2GetReal"));
    for (vr, x) in vrs.iter().zip(&v) {
        assert!(x.is_finite(), "{what}: {} = {x}", name(*vr));
    }
}

fn cs_corner(config: (i32, i32), corner: &Corner, h: f64) -> Outcome {
    let i = match start(CS, config, corner) {
        Ok(i) => i,
        Err(o) => return o,
    };
    for n in 0..3 {
        let s = i.do_step(n as f64 * h, h);
        if s != OK {
            return refusal(&i, s);
        }
        all_finite(&i, "after a step");
    }
    Outcome::Finite
}

/// The derivatives and every directional derivative at the initial point.
fn me_corner(config: (i32, i32), corner: &Corner) -> Outcome {
    let i = match start(ME, config, corner) {
        Ok(i) => i,
        Err(o) => return o,
    };
    i.event_iteration_to_ct();
    let (s, dx) = i.get_derivatives();
    if s != OK {
        return refusal(&i, s);
    }
    assert!(dx.iter().all(|d| d.is_finite()), "derivatives {dx:?}");
    all_finite(&i, "Model Exchange");
    let unknowns: Vec<u32> = UNKNOWNS.iter().map(|v| *v as u32).collect();
    let knowns = STATE_VARS
        .iter()
        .map(|v| *v as u32)
        .chain(REAL_INPUTS)
        .collect::<Vec<u32>>();
    for known in knowns {
        let mut out = vec![f64::NAN; unknowns.len()];
        // SAFETY: our live instance, arrays of the lengths given.
        let s = unsafe {
            (api().fmi2GetDirectionalDerivative)(
                i.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &known,
                1,
                &1.0,
                out.as_mut_ptr(),
            )
        };
        if s != OK {
            return refusal(&i, s);
        }
        for (u, d) in unknowns.iter().zip(&out) {
            assert!(d.is_finite(), "d {} / d {} = {d}", name(*u), name(known));
        }
    }
    Outcome::Finite
}

/// The value that once passed: w2_hat = 1e300 was accepted and the directional
/// derivatives then came back NaN with fmi2OK. Refused when set, naming the
/// variable and its bound.
#[test]
fn an_amplitude_of_1e300_is_refused_when_set() {
    for vr in [W1_HAT, W2_HAT, F_N, M_L, W1_DOT] {
        let i = Inst::with_logging(ME, "huge", true);
        i.expect_error(i.set_real(vr, 1e300), "fmi2SetReal", &[name(vr), "maximum"]);
    }
}

/// The refusals the corners are allowed: (corner prefix, words of the
/// message). All at max with the instantaneous contact: φm = 2π is a
/// standing wave, so the contact ripples at 2 f_s = 2 MHz and the solver's
/// steps are capped at 1/(8 f_s); the work budget of a doStep
/// (`usm_contact::model::STEP_BUDGET`, about 800 carrier periods) covers
/// half of a 1 ms step there, which ends with fmi2Discard at that point and
/// a message naming the step that fits (1e-4 s steps pass).
const EXPECTED_REFUSALS: [(&str, &str); 1] = [(
    "all at max, excitation/contact_mode (1, 1), CS 1e-3",
    "steps of at most",
)];

/// Every corner, sinusoidal excitation with the instantaneous and the
/// period-averaged contact and modal inputs, CS 1e-4 s and 1e-3 s and ME:
/// fmi2OK with every value finite or one of [`EXPECTED_REFUSALS`].
#[test]
fn every_corner_of_the_ranges_runs_or_is_refused_with_a_reason() {
    let configs = [(1, 1), (1, 2), (2, 1)];
    let mut outcomes = Vec::new();
    for (label, corner) in corners() {
        for config in configs {
            for how in ["CS 1e-4", "CS 1e-3", "ME"] {
                let what = format!("{label}, excitation/contact_mode {config:?}, {how}");
                let corner = corner.clone();
                let outcome = within_time(&what, move || match how {
                    "CS 1e-4" => cs_corner(config, &corner, 1e-4),
                    "CS 1e-3" => cs_corner(config, &corner, 1e-3),
                    _ => me_corner(config, &corner),
                });
                outcomes.push((what, outcome));
            }
        }
    }
    let mut unexpected = Vec::new();
    for (what, outcome) in &outcomes {
        if let Outcome::Refused(s, msg) = outcome {
            eprintln!("refused: {what}: {}: {msg}", status_name(*s));
            let expected = EXPECTED_REFUSALS
                .iter()
                .any(|(corner, why)| what.starts_with(corner) && msg.contains(why));
            if !expected {
                unexpected.push(what.clone());
            }
        }
    }
    eprintln!("{} corner runs", outcomes.len());
    assert!(
        unexpected.is_empty(),
        "unexpected refusals: {unexpected:#?}"
    );
}
