//! Random FMI call sequences with hostile values, driven through the
//! exported C functions of an FMU built on `fmi2_shell` (USMContact,
//! USMStator, USMDrive) in process, through FMI 2.0 ([`Fmu`]) or FMI 3.0
//! ([`fmi3::Fmu3`]): one binary exports fmi2* and fmi3*. Shared, as a module
//! file, by the cargo-fuzz targets (`fuzz/fuzz_targets/`, bytes from
//! libFuzzer) and the deterministic tests (each FMU crate's
//! `tests/fuzz_sequences.rs`, bytes from a seeded PRNG). Everything
//! model-specific (GUID, variables with their bounds, the time variable, the
//! continuous states) comes from the FMU's generated `DESCRIPTION`, so a
//! variable added to a modelDescription.xml is fuzzed without a change here.
//!
//! One driver ([`Driver`]) for both versions: a sequence, a misuse, a
//! hostile value, a state round trip is written once, against the
//! [`Fmi`] trait (each version's function names, its standard's table and
//! its ABI, `fmi2/` and `fmi3/`); a version's own functions (FMI 2.0's
//! fmi2SetupExperiment, status calls and input derivatives; FMI 3.0's
//! other types, nValues, adjoint derivatives, dependencies and unsupported
//! functions) are written in its module, with its table of calls.
//!
//! Properties, checked after every call (a violation panics with the
//! sequence so far):
//! - no panic escapes (a Rust panic would abort the C caller; here it would
//!   unwind out of the `extern "C"` function and abort the process);
//! - no non-finite Real leaves with OK or Warning;
//! - a call the standard's table does not allow in the current state
//!   returns Error (FMI 2.0: [`crate::standard`], a transcription of FMI
//!   2.0.4 §3.2.3 and §4.2.4; FMI 3.0: shell/tests/fmi3/standard.rs, of
//!   FMI 3.0.2 §2.3, §3.2, §4.2); Discard only from the functions the
//!   standard lets return it; never Fatal (nor Pending, nor a status
//!   outside the enum);
//! - every call returns within `max_call` wall time;
//! - a single-bit flip of a serialised FMU state is refused; an FMU state
//!   the FMU took itself (outside Error mode) is accepted back; an accepted
//!   state, once set, serialises to a state that is accepted again;
//! - after Discard from DoStep the last successful time lies in the step
//!   (FMI 2.0: fmi2GetRealStatus; FMI 3.0: fmi3DoStep's own result, which
//!   after OK is the step's end, with no event, termination or early
//!   return) and the instance is in stepFailed;
//! - a state vector of the wrong length is refused;
//! - the hostile cases of docs/reliability.md (`misuse.rs`, `forge.rs`): a parameter
//!   or input one ulp beyond its min or max is refused, one at a bound (or
//!   all at their minima or maxima) accepted before initialisation ends; a
//!   step whose input derivatives carry an input past its bound is refused
//!   with the state unchanged or stays within the bound (FMI 2.0 only: FMI
//!   3.0 has no input derivatives, `fmi2/overrun.rs`); a forged FMU state
//!   with a valid checksum is refused or behaves once set; directional (and
//!   FMI 3.0's adjoint) derivatives of extreme seeds are finite with OK; a
//!   foreign pointer as the instance or as an FMU state is refused and
//!   neither written nor freed. Known defects still open on main are
//!   counted, not failed, where the FMU says so (`Stats::known_defect_item1`,
//!   `_item2`).
//!
//! The files: `source.rs` (the bytes), `stats.rs` (the counts), `runs.rs`
//! (seeded, long and libFuzzer runs), `abi.rs` (the [`Fmi`] trait and its
//! [`Call`]s), `calls.rs` (modes, values, Co-Simulation), `me.rs` (Model
//! Exchange), `state.rs` (FMU states, bit flips, hand edits), `forge.rs`
//! (forged states), `misuse.rs` (the other hostile cases); `fmi2/` and
//! `fmi3/` the two versions.
#![allow(clippy::missing_safety_doc, dead_code)]

use std::ffi::c_char;
use std::time::{Duration, Instant};

use fmi2_shell::{Causality, ModelDescription, VarInfo, VarType};

pub use crate::standard::State;

mod abi;
mod calls;
pub mod fmi2;
pub mod fmi3;
mod forge;
mod me;
mod misuse;
mod runs;
mod source;
mod state;
mod stats;

pub use abi::{Call, Experiment, Fmi, FmuState, Instance, Status, StepResults};
#[allow(unused_imports)]
pub use fmi2::Fmu;
// Each user (the tests, the fuzz targets) takes the runner it needs.
#[allow(unused_imports)]
pub use runs::{fuzz_one, long_run_from_env, run_for, run_seeds, LongRun};
pub use source::{Bytes, Prng, Source};
pub use stats::Stats;

// The statuses, the same numbers in both versions (fmi2Status, fmi3Status).
const OK: Status = 0;
const WARNING: Status = 1;
const DISCARD: Status = 2;
const ERROR: Status = 3;

/// What both versions' FMUs have: the generated table.
trait Described {
    fn described(&self) -> &'static ModelDescription;
    fn info(&self, vr: u32) -> Option<&'static VarInfo> {
        self.described().variables.get(vr as usize)
    }
    fn n_vars(&self) -> u32 {
        self.described().variables.len() as u32
    }
    /// The independent variable (the generator checks there is one).
    fn time_vr(&self) -> u32 {
        let vars = &self.described().variables;
        let t = vars
            .iter()
            .position(|v| v.causality == Causality::Independent);
        t.expect("the model has an independent variable") as u32
    }
    fn reals(&self) -> Vec<u32> {
        (0..self.n_vars())
            .filter(|&v| self.described().variables[v as usize].ty == VarType::Real)
            .collect()
    }
}

impl<F: Fmi> Described for F {
    fn described(&self) -> &'static ModelDescription {
        self.desc()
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
#[derive(Clone, Copy)]
struct Handle {
    ptr: FmuState,
    state: State,
    live: bool,
}

/// One instance under test through one FMI version, with the driver's
/// mirror of its state (a column of the standard's table: both versions'
/// tables have the same six).
pub struct Driver<'s, 'f, F: Fmi, S: Source> {
    fmu: &'f F,
    src: &'s mut S,
    c: Instance,
    me: bool,
    state: State,
    handles: Vec<Handle>,
    log: Vec<String>,
    max_call: Duration,
    pub stats: Stats,
}

impl<'s, 'f, F: Fmi, S: Source> Driver<'s, 'f, F, S> {
    /// Runs one sequence of at most `max_calls` calls on one new instance
    /// of `fmu`.
    pub fn run(
        fmu: &'f F,
        src: &'s mut S,
        max_calls: usize,
        max_call: Duration,
        stats: &mut Stats,
    ) {
        let me = src.chance(40);
        let name: &[u8] = F::INSTANCE_NAMES[src.below(4).min(2)];
        let logging = src.chance(30);
        // SAFETY: a NUL-terminated name.
        let c = unsafe { fmu.instantiate(name.as_ptr() as *const c_char, me, logging) };
        assert!(!c.is_null(), "{} instantiation failed", F::VERSION);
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
            F::one_call(&mut d);
        }
        // SAFETY: our live instance; frees its FMU states too.
        unsafe { fmu.free_instance(d.c) };
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("sequence:\n  {}", d.log.join("\n  "));
        }
        *stats = std::mem::take(&mut d.stats);
    }

    fn fail(&self, what: &str) -> ! {
        panic!(
            "property violated: {what}\n{} {} {} interface, sequence:\n  {}",
            self.fmu.desc().model_name,
            F::VERSION,
            if self.me { "ME" } else { "CS" },
            self.log.join("\n  ")
        );
    }

    /// `call` of the function [`Fmi::name`] names, through the driver's
    /// instance, checked as [`Self::call`] checks it.
    fn invoke(&mut self, detail: String, call: Call<'_>) -> Status {
        let (c, fmu) = (self.c, self.fmu);
        // SAFETY: our live instance, and slices of the lengths the call passes.
        self.call(F::name(&call), detail, || unsafe { fmu.call(c, call) })
    }

    /// Times `call`, checks the status against the table and updates the
    /// mirror for an Error; returns the status.
    fn call(&mut self, f: &str, detail: String, call: impl FnOnce() -> Status) -> Status {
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
        let allowed_now = F::allowed(f, self.me, self.state);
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
        if status == DISCARD && !F::may_discard(f, self.me) {
            self.fail(&format!("{f} may not return Discard"));
        }
        if status == ERROR {
            self.state = State::Error;
        }
        status
    }

    fn finite(&self, f: &str, status: Status, values: &[f64]) {
        if matches!(status, OK | WARNING) && values.iter().any(|v| !v.is_finite()) {
            self.fail(&format!("{f} returned {values:?} with status {status}"));
        }
    }

    /// A call that an importer following the standard would make next, so
    /// that sequences get past initialisation instead of ending in Error
    /// (the version's own steps of it: [`Fmi::own_progress`]).
    fn progress(&mut self) {
        let (me, state) = (self.me, self.state);
        match state {
            State::Instantiated if self.src.chance(5) => self.corner(),
            State::Instantiated if F::own_progress(self) => {}
            State::Instantiated if self.src.chance(40) => self.set_real(),
            State::Instantiated => self.enter_init(),
            State::Initialization if self.src.chance(40) => self.set_real(),
            State::Initialization => self.exit_init(),
            State::EventOrStepComplete if me && self.src.chance(50) => self.me_call(),
            State::EventOrStepComplete if me => self.enter_continuous_time_mode(),
            State::EventOrStepComplete if F::own_progress(self) => {}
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
