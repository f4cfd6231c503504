//! A bounded doStep on USMDrive (docs/reliability.md, "Bounded doStep"): every
//! Real parameter and input has a documented range (modelDescription.xml,
//! docs/drive.md), and the corners of those ranges (tests/common/corners.rs,
//! shared with USMStator: each at each end with the others at their defaults,
//! all at min, all at max) run in Co-Simulation with every Real finite, or are
//! refused with a message naming what would work. Through the exported C functions.
mod common;
#[path = "../../tests/common/corners.rs"]
mod corners;

use common::{messages, Fmu, OK};
use corners::Corner;
use fmi2_shell::VarType;
use usm_drive::model::vars::DESCRIPTION;

/// Every Real of the description, read in one call.
fn all_reals(m: &Fmu) -> Vec<(&'static str, f64)> {
    let (names, vrs): (Vec<_>, Vec<u32>) = DESCRIPTION
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.ty == VarType::Real)
        .map(|(k, v)| (v.name, k as u32))
        .unzip();
    let mut x = vec![f64::NAN; vrs.len()];
    let s = unsafe { (m.api.fmi2GetReal)(m.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
    assert_eq!(s, OK);
    names.into_iter().zip(x).collect()
}

/// What one corner run gave: OK with every Real finite, or refused, with
/// the FMU's last message.
#[derive(Debug)]
enum Outcome {
    Finite,
    Refused(String),
}

/// One corner in Co-Simulation: the formulation, the corner's values,
/// initialisation and `n` steps of `h`; or (`follow`), as an adaptive
/// master would, the same span with every fmi2Discard
/// restored from the FMU state saved before it and retried at the step its
/// message names, then on at that step (at most 100 refusals followed).
fn cs_corner(
    inst: &str,
    formulation: i32,
    corner: &Corner,
    h: f64,
    n: usize,
    follow: bool,
) -> Outcome {
    let m = Fmu::new(inst, false);
    assert_eq!(m.setup(None), OK);
    assert_eq!(m.set("formulation", formulation.into()), OK);
    for &(name, x) in corner {
        assert_eq!(m.set(name, x), OK, "{inst}: {name} = {x:e} is in range");
    }
    let refused = || Outcome::Refused(messages(inst).last().cloned().unwrap_or_default());
    unsafe {
        assert_eq!((m.api.fmi2EnterInitializationMode)(m.c), OK, "{inst}");
        if (m.api.fmi2ExitInitializationMode)(m.c) != OK {
            return refused();
        }
    }
    let (t_end, mut t, mut step, mut followed) = (n as f64 * h, 0.0, h, 0);
    while t < t_end * (1.0 - 1e-12) {
        let h_k = step.min(t_end - t);
        let saved = follow.then(|| m.serialize());
        if m.do_step(t, h_k) != OK {
            let msg = messages(inst).last().cloned().unwrap_or_default();
            match (step_named(&msg), saved) {
                (Some(fits), Some(saved)) if followed < 100 && fits < h_k => {
                    // FMI 2.0.4 §4.2.3: after fmi2Discard, restore and retry
                    assert_eq!(m.deserialize(&saved), OK, "{inst}");
                    (step, followed) = (fits, followed + 1);
                    continue;
                }
                _ => return refused(),
            }
        }
        t += h_k;
        for (name, x) in all_reals(&m) {
            assert!(x.is_finite(), "{inst}: {name} = {x} at t = {t:e}");
        }
    }
    Outcome::Finite
}

/// The formulations and the documented steps of the full corner runs:
/// the envelope at the DefaultExperiment's stepSize 1e-3 s, the
/// instantaneous formulation at 2e-5 s (its work budget refuses steps over
/// about 0.45 ms at the defaults, and the corners at f_s = 1 MHz take 20
/// periods per step), two steps each. 140 runs, about 60 s of CPU in a debug
/// build; 10 envelope corners (C_p1, C_p2 at 1e-10 and 1e-5, R_L1, R_L2 at
/// 1e4, alpha1, alpha2 at 10, f_s at 1 MHz, all at their maxima) spend the
/// work budget of a doStep (`step::WORK_BUDGET`) and are refused naming the
/// step that fits; each run again as an adaptive master would (restore,
/// retry at the named step) ends fmi2OK and finite (a named step is what
/// fits from that state: three of them, C_p1, C_p2 at 1e-5 and all at max,
/// are refused again further on and retried once more).
const FULL: [(i32, f64, usize); 2] = [(2, 1e-3, 2), (1, 2e-5, 2)];

/// The short set, a few seconds in a debug build: the envelope, one step
/// of 1e-4 s.
const SHORT: [(i32, f64, usize); 1] = [(2, 1e-4, 1)];

/// Every corner of the ranges in the given runs: fmi2OK with every Real
/// finite, or refusals whose messages name steps that work: the same span
/// run again, each refusal retried at the step it names, ends fmi2OK.
fn corners_run_or_are_refused_naming_a_step(runs: &[(i32, f64, usize)]) {
    let (mut runs_done, mut unexplained) = (0, Vec::new());
    for (k, (label, corner)) in corners::corners(&DESCRIPTION).into_iter().enumerate() {
        for &(formulation, h, n) in runs {
            let inst = format!("corner#{k}/{formulation}/{h:e}/");
            let what = format!("{label}, formulation {formulation}, CS {h:e} s");
            runs_done += 1;
            let Outcome::Refused(msg) = cs_corner(&inst, formulation, &corner, h, n, false) else {
                continue;
            };
            eprintln!("refused: {what}: {msg}");
            // the same span, each refusal retried at the step it names
            let again = cs_corner(&format!("{inst}follow/"), formulation, &corner, h, n, true);
            eprintln!("  following the named steps: {again:?}");
            let works = matches!(again, Outcome::Finite);
            if !works {
                unexplained.push(what);
            }
        }
    }
    eprintln!("{runs_done} corner runs");
    assert!(
        unexplained.is_empty(),
        "refused without naming a step that works: {unexplained:#?}"
    );
}

/// The step a refusal names ("... steps of at most 5.762e-4 s ...").
fn step_named(msg: &str) -> Option<f64> {
    let rest = msg.split("steps of at most ").nth(1)?;
    rest.split_whitespace().next()?.parse().ok()
}

#[test]
fn every_corner_of_the_ranges_runs_in_short_envelope_steps() {
    corners_run_or_are_refused_naming_a_step(&SHORT);
}

/// The full set: `cargo test --release -p usm_drive --test ranges --
/// --ignored --nocapture` (the refusals of `FULL`'s comment, each run
/// again at the step it names).
#[test]
#[ignore = "about a minute in a debug build: run in release"]
fn every_corner_of_the_ranges_runs_or_is_refused_naming_a_step() {
    corners_run_or_are_refused_naming_a_step(&FULL);
}
