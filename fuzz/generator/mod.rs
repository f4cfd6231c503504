//! Random FMI 2.0 call sequences with hostile values, driven through the
//! exported C functions of an FMU built on `fmi2_shell` (USMContact or
//! USMStator: [`Fmu`]) in process, and the properties every sequence must
//! keep. Shared, as a module file, by the cargo-fuzz target
//! (`fuzz/fuzz_targets/fmi_sequences.rs`, bytes from libFuzzer) and the
//! deterministic tests (`tests/fuzz_sequences.rs` for USMContact,
//! `stator/tests/fuzz_sequences.rs` for USMStator, bytes from a seeded PRNG).
//! Everything model-specific (GUID, variables with their bounds, the time
//! variable, the continuous states) comes from the FMU's generated
//! `DESCRIPTION`, so a variable added to a modelDescription.xml is fuzzed
//! without a change here.
//!
//! Properties, checked after every call (a violation panics with the
//! sequence so far):
//! - no panic escapes (a Rust panic would abort the C caller; here it would
//!   unwind out of the `extern "C"` function and abort the process);
//! - no non-finite Real leaves with fmi2OK or fmi2Warning;
//! - a call the standard's table ([`crate::standard`]) does not allow in
//!   the current state returns fmi2Error; fmi2Discard only from functions
//!   the standard lets return it; never fmi2Fatal or fmi2Pending;
//! - every call returns within `max_call` wall time;
//! - a single-bit flip of a serialised FMU state is refused; an FMU state
//!   the FMU took itself (outside Error mode) is accepted back; an accepted
//!   state, once set, serialises to a state that is accepted again;
//! - after fmi2Discard from fmi2DoStep, fmi2LastSuccessfulTime lies in the
//!   step and the instance is in stepFailed;
//! - the hostile cases of issue 23 (`misuse.rs`, `forge.rs`): a parameter
//!   or input one ulp beyond its min or max is refused, one at a bound (or
//!   all at their minima or maxima) accepted before initialisation ends; a
//!   step whose input derivatives carry an input past its bound is refused
//!   with the state unchanged or stays within the bound; a forged FMU state
//!   with a valid checksum is refused or behaves once set; directional
//!   derivatives of extreme seeds are finite with OK; a foreign pointer as
//!   the component or as an FMU state is refused and neither written nor
//!   freed. Known defects still open on main are counted, not failed,
//!   where the [`Fmu`] says so (`Stats::known_defect_item1`, `_item2`).
//!
//! The files: `source.rs` (the bytes), `stats.rs` (the counts), `runs.rs`
//! (seeded, long and libFuzzer runs), `calls.rs` (common, values,
//! Co-Simulation), `me.rs` (Model Exchange), `state.rs` (FMU states, bit
//! flips, hand edits), `forge.rs` (forged states), `misuse.rs` (the other
//! hostile cases); `fmi3/` the same through the FMI 3.0 functions
//! ([`fmi3::Fmu3`], [`fmi3::Driver3`]), and `runs.rs` drives either
//! ([`Target`]).
#![allow(clippy::missing_safety_doc, dead_code)]

use std::ffi::c_char;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

use fmi2_shell::{Causality, ModelDescription, VarInfo, VarType};
use fmi_sys::fmi2::*;

use crate::fmi_api::Api;
use crate::standard::{allowed, State};

mod calls;
pub mod fmi3;
mod forge;
mod me;
mod misuse;
mod runs;
mod source;
mod state;
mod stats;

// Each user (the tests, the fuzz targets) takes the runner it needs.
#[allow(unused_imports)]
pub use runs::{fuzz_one, long_run_from_env, run_for, run_seeds, LongRun, Target};
pub use source::{Bytes, Prng, Source};
pub use stats::Stats;

/// The FMU under test: its exported functions and its generated table.
pub struct Fmu {
    pub api: Api,
    pub desc: &'static ModelDescription,
    /// The longest finite step the generator asks for (longer ones, which
    /// the shell would pass to the model, are cut to it): `f64::INFINITY`,
    /// unless the model is known not to bound a doStep's work (then the
    /// test that names the defect says so).
    pub max_step: f64,
    /// Whether a step whose input derivatives carry an input past its
    /// bound must be refused (issue 23 item 2, fixed in the shell: true for
    /// every FMU on it); false counts such steps in
    /// [`Stats::known_defect_item2`] instead of failing.
    pub input_derivatives_bounded: bool,
    /// Whether a parameter or input exactly at its min or max must be
    /// accepted before initialisation ends: false while the description's
    /// bounds are not those the model checks (issue 23 item 1: USMStator's
    /// m, k, C_p and L have min="0" and refuse 0 until the `ranges` branch
    /// lands); the refusals are then counted in [`Stats::known_defect_item1`].
    pub at_bounds_accepted: bool,
}

impl Fmu {
    fn info(&self, vr: u32) -> Option<&'static VarInfo> {
        self.desc.variables.get(vr as usize)
    }
    fn n_vars(&self) -> u32 {
        self.desc.variables.len() as u32
    }
    /// The independent variable (the generator checks there is one).
    fn time_vr(&self) -> u32 {
        let t = self
            .desc
            .variables
            .iter()
            .position(|v| v.causality == Causality::Independent);
        t.expect("the model has an independent variable") as u32
    }
    fn reals(&self) -> Vec<u32> {
        (0..self.n_vars())
            .filter(|&v| self.desc.variables[v as usize].ty == VarType::Real)
            .collect()
    }
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const WARNING: fmi2Status = fmi2Status_fmi2Warning;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The functions the standard lets return fmi2Discard (§2.1.3, §2.1.7, §4.2.2).
fn may_discard(f: &str, me: bool) -> bool {
    let common = f.starts_with("fmi2Set") && f != "fmi2SetFMUstate" && f != "fmi2SetupExperiment";
    let me_only = [
        "fmi2GetReal",
        "fmi2GetDerivatives",
        "fmi2GetContinuousStates",
        "fmi2GetEventIndicators",
    ];
    let cs_only = [
        "fmi2DoStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    common
        || (me && me_only.contains(&f))
        || (!me && cs_only.contains(&f))
        // Documented in fmi2Functions.h for SetContinuousStates (ME).
        || (me && f == "fmi2SetContinuousStates")
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// Hostile and ordinary Reals for variable `info` (or for a time or step).
fn real(src: &mut impl Source, info: Option<&VarInfo>) -> f64 {
    let start = info.and_then(|i| i.start).unwrap_or(1e-3);
    match src.below(8) {
        0 => src.pick(&[
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            4.94e-324,
            -4.94e-324,
            1e300,
            -1e300,
            1e-308,
        ]),
        1 => {
            let is_max = src.chance(50);
            match info.and_then(|i| if is_max { i.max } else { i.min }) {
                // At a bound, or one ulp beyond it.
                Some(b) if src.chance(50) => b,
                Some(b) => beyond(b, is_max),
                None => start,
            }
        }
        2 => start,
        _ => {
            let e = src.below(25) as i32 - 12;
            let sign = if src.chance(20) { -1.0 } else { 1.0 };
            sign * start.abs().max(1e-6) * 10f64.powi(e / 2) * (1.0 + src.below(100) as f64 / 50.0)
        }
    }
}

/// One ulp outside the bound `b`: above a maximum, below a minimum.
fn beyond(b: f64, is_max: bool) -> f64 {
    if is_max {
        b.next_up()
    } else {
        b.next_down()
    }
}

/// A value reference: mostly a variable of the table (of `n`), sometimes not.
fn vr(src: &mut impl Source, n: u32) -> u32 {
    if src.chance(3) {
        src.pick(&[n, 9999, u32::MAX])
    } else {
        src.below(n as usize) as u32
    }
}
/// A live or dead FMU-state handle of the driver, and the state it holds.
struct Handle {
    ptr: fmi2FMUstate,
    state: State,
    live: bool,
}

/// One instance under test, with the driver's mirror of its state.
pub struct Driver<'s, 'f, S: Source> {
    fmu: &'f Fmu,
    src: &'s mut S,
    c: fmi2Component,
    me: bool,
    state: State,
    handles: Vec<Handle>,
    log: Vec<String>,
    max_call: Duration,
    pub stats: Stats,
}

impl<'s, 'f, S: Source> Driver<'s, 'f, S> {
    /// Runs one sequence of at most `max_calls` calls on one new instance
    /// of `fmu`.
    pub fn run(
        fmu: &'f Fmu,
        src: &'s mut S,
        max_calls: usize,
        max_call: Duration,
        stats: &mut Stats,
    ) {
        let me = src.chance(40);
        let name: &[u8] = match src.below(4) {
            0 => b"fuzz-\xff\xfe-not-utf8\0",
            1 => b"fuzz %s %n\0",
            _ => b"fuzz\0",
        };
        let cb = callbacks();
        let guid = std::ffi::CString::new(fmu.desc.guid).unwrap_or_default();
        let kind = if me {
            fmi2Type_fmi2ModelExchange
        } else {
            fmi2Type_fmi2CoSimulation
        };
        let logging = i32::from(src.chance(30));
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (fmu.api.fmi2Instantiate)(
                name.as_ptr() as *const c_char,
                kind,
                guid.as_ptr(),
                c"file:///tmp".as_ptr(),
                &cb,
                0,
                logging,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let mut d = Driver {
            fmu,
            src,
            c,
            me,
            state: State::Instantiated,
            handles: Vec::new(),
            log: Vec::new(),
            max_call,
            stats: std::mem::take(stats),
        };
        d.stats.sequences += 1;
        for _ in 0..max_calls {
            if d.src.done() {
                break;
            }
            d.one_call();
        }
        // SAFETY: our live instance; frees its FMU states too.
        unsafe { (fmu.api.fmi2FreeInstance)(d.c) };
        *stats = std::mem::take(&mut d.stats);
    }

    /// The functions, borrowed for `'f`, not from `self`.
    fn api(&self) -> &'f Api {
        &self.fmu.api
    }

    fn fail(&self, what: &str) -> ! {
        panic!(
            "property violated: {what}\n{} {} interface, sequence:\n  {}",
            self.fmu.desc.model_name,
            if self.me { "ME" } else { "CS" },
            self.log.join("\n  ")
        );
    }

    /// Times `call`, checks the status against the table and updates the
    /// mirror for an Error; returns the status.
    fn call(&mut self, f: &str, detail: String, call: impl FnOnce() -> fmi2Status) -> fmi2Status {
        self.log.push(format!("{f}({detail}) in {:?}", self.state));
        let t = Instant::now();
        let status = call();
        let dt = t.elapsed();
        if let Some(l) = self.log.last_mut() {
            l.push_str(&format!(" -> {status} in {dt:.1?}"));
        }
        self.stats.calls += 1;
        if dt > self.stats.max_call {
            self.stats.max_call = dt;
            self.stats.max_call_what = format!("{f}({detail})");
        }
        if dt > self.max_call {
            self.fail(&format!("{f} took {dt:?}"));
        }
        let allowed_now = allowed(f, self.me, self.state);
        match status {
            OK => self.stats.ok += 1,
            WARNING => self.stats.warnings += 1,
            DISCARD => self.stats.discards += 1,
            ERROR => self.stats.errors += 1,
            other => self.fail(&format!("{f} returned status {other}")),
        }
        if !allowed_now {
            self.stats.refused_by_table += 1;
            if status != ERROR {
                self.fail(&format!(
                    "{f} is not allowed in {:?} but returned {status}",
                    self.state
                ));
            }
        }
        if status == DISCARD && !may_discard(f, self.me) {
            self.fail(&format!("{f} may not return fmi2Discard"));
        }
        if status == ERROR {
            self.state = State::Error;
        }
        status
    }

    fn finite(&self, f: &str, status: fmi2Status, values: &[f64]) {
        if matches!(status, OK | WARNING) && values.iter().any(|v| !v.is_finite()) {
            self.fail(&format!("{f} returned {values:?} with status {status}"));
        }
    }

    fn one_call(&mut self) {
        if self.src.chance(50) {
            return self.progress();
        }
        match self.src.below(22) {
            0 => self.setup_experiment(),
            1 => self.enter_init(),
            2 => self.exit_init(),
            3 if self.src.chance(30) => self.terminate(),
            4 if self.src.chance(30) => self.reset(),
            5 | 6 => self.set_real(),
            7 => self.set_other(),
            8 | 9 => self.get_real(),
            10 => self.get_other(),
            11 | 12 => self.do_step(),
            13 => self.status_calls(),
            14 => self.get_state(),
            15 => self.set_or_free_state(),
            16 => self.serialise_and_mutate(),
            17 | 18 => self.me_call(),
            19 => self.unsupported_call(),
            _ => self.hostile(),
        }
    }

    /// A call that an importer following the standard would make next, so
    /// that sequences get past initialisation instead of ending in Error.
    fn progress(&mut self) {
        let me = self.me;
        match self.state {
            State::Instantiated if self.src.chance(5) => self.corner(),
            State::Instantiated if self.src.chance(30) => self.setup_experiment(),
            State::Instantiated if self.src.chance(40) => self.set_real(),
            State::Instantiated => self.enter_init(),
            State::Initialization if self.src.chance(40) => self.set_real(),
            State::Initialization => self.exit_init(),
            State::EventOrStepComplete if me && self.src.chance(50) => self.me_call(),
            State::EventOrStepComplete if me => {
                let (c, f) = (self.c, self.api());
                let s = self.call("fmi2EnterContinuousTimeMode", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2EnterContinuousTimeMode)(c) }
                });
                if s == OK {
                    self.state = State::ContinuousOrStepFailed;
                }
            }
            State::EventOrStepComplete if self.src.chance(10) => self.input_derivative_overrun(),
            State::EventOrStepComplete if self.src.chance(60) => self.do_step(),
            State::EventOrStepComplete => self.get_real(),
            State::ContinuousOrStepFailed if me => self.me_call(),
            State::ContinuousOrStepFailed | State::Error if self.src.chance(50) => {
                self.set_or_free_state()
            }
            State::Terminated | State::ContinuousOrStepFailed | State::Error => self.reset(),
        }
    }
}
