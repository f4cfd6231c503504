//! Issue 23 item 1 on USMDrive: every Real parameter and input has a
//! documented range (modelDescription.xml, docs/drive.md), and the corners
//! of those ranges (tests/common/corners.rs, shared with USMStator: each
//! at each end with the others at their defaults, all at min, all at max)
//! run in Co-Simulation with every Real finite, or are refused with a
//! message naming what would work. Through the exported C functions.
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

/// What one corner run gave: OK with every Real finite, or the refusal's
/// status and the FMU's last message.
#[derive(Debug)]
enum Outcome {
    Finite,
    Refused(u32, String),
}

/// One corner in Co-Simulation: the formulation, the corner's values,
/// initialisation and `n` steps of `h`.
fn cs_corner(inst: &str, formulation: i32, corner: &Corner, h: f64, n: usize) -> Outcome {
    let m = Fmu::new(inst, false);
    assert_eq!(m.setup(None), OK);
    assert_eq!(m.set("formulation", formulation.into()), OK);
    for &(name, x) in corner {
        assert_eq!(m.set(name, x), OK, "{inst}: {name} = {x:e} is in range");
    }
    unsafe {
        assert_eq!((m.api.fmi2EnterInitializationMode)(m.c), OK, "{inst}");
        let s = (m.api.fmi2ExitInitializationMode)(m.c);
        if s != OK {
            return Outcome::Refused(s, messages(inst).last().cloned().unwrap_or_default());
        }
    }
    for k in 0..n {
        let s = m.do_step(k as f64 * h, h);
        if s != OK {
            return Outcome::Refused(s, messages(inst).last().cloned().unwrap_or_default());
        }
        for (name, x) in all_reals(&m) {
            assert!(x.is_finite(), "{inst}: {name} = {x} after step {k}");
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
/// step that fits.
const FULL: [(i32, f64, usize); 2] = [(2, 1e-3, 2), (1, 2e-5, 2)];

/// The short set, a few seconds in a debug build: the envelope, one step
/// of 1e-4 s.
const SHORT: [(i32, f64, usize); 1] = [(2, 1e-4, 1)];

/// Every corner of the ranges in the given runs: fmi2OK with every Real
/// finite, or a refusal whose message names a step that would work.
fn corners_run_or_are_refused_naming_a_step(runs: &[(i32, f64, usize)]) {
    let mut outcomes = Vec::new();
    for (k, (label, corner)) in corners::corners(&DESCRIPTION).into_iter().enumerate() {
        for &(formulation, h, n) in runs {
            let inst = format!("corner#{k}/{formulation}/{h:e}/");
            let what = format!("{label}, formulation {formulation}, CS {h:e} s");
            outcomes.push((what, cs_corner(&inst, formulation, &corner, h, n)));
        }
    }
    let mut unexplained = Vec::new();
    for (what, outcome) in &outcomes {
        if let Outcome::Refused(s, msg) = outcome {
            eprintln!("refused: {what}: status {s}: {msg}");
            if !msg.contains("steps of at most") {
                unexplained.push(what.clone());
            }
        }
    }
    eprintln!("{} corner runs", outcomes.len());
    assert!(
        unexplained.is_empty(),
        "refused without a step that works: {unexplained:#?}"
    );
}

#[test]
fn every_corner_of_the_ranges_runs_in_short_envelope_steps() {
    corners_run_or_are_refused_naming_a_step(&SHORT);
}

/// The full set: `cargo test --release -p usm_drive --test ranges --
/// --ignored --nocapture`. Measured: 92 runs, all fmi2OK and finite but
/// two refused with fmi2Discard naming the step that works, both the
/// envelope at 1e-3 s: f_s = 1e6 Hz (use steps of at most 5.762e-4 s) and
/// all at max (4.472e-4 s).
#[test]
#[ignore = "about a minute in a debug build: run in release"]
fn every_corner_of_the_ranges_runs_or_is_refused_naming_a_step() {
    corners_run_or_are_refused_naming_a_step(&FULL);
}
