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
//!   step and the instance is in stepFailed.
#![allow(clippy::missing_safety_doc, dead_code)]

use std::ffi::c_char;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

use fmi2_shell::{Causality, ModelDescription, VarInfo, VarType};
use fmi_sys::fmi2::*;

use crate::fmi_api::Api;
use crate::standard::{allowed, State};

/// The FMU under test: its exported functions and its generated table.
pub struct Fmu {
    pub api: Api,
    pub desc: &'static ModelDescription,
    /// The longest finite step the generator asks for (longer ones, which
    /// the shell would pass to the model, are cut to it): `f64::INFINITY`,
    /// unless the model is known not to bound a doStep's work (then the
    /// test that names the defect says so).
    pub max_step: f64,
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

/// Where the random choices come from.
pub trait Source {
    /// The next byte; 0 once exhausted.
    fn byte(&mut self) -> u8;
    /// Whether the source is exhausted (a fuzz input has a length).
    fn done(&self) -> bool;

    fn below(&mut self, n: usize) -> usize {
        let x = u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()]);
        x as usize % n.max(1)
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
    fn chance(&mut self, percent: u8) -> bool {
        self.byte() % 100 < percent
    }
}

/// A fuzz input.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, at: 0 }
    }
}

impl Source for Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }
    fn done(&self) -> bool {
        self.at >= self.data.len()
    }
}

/// SplitMix64: a seeded, endless source for the deterministic test.
pub struct Prng {
    state: u64,
    left: usize,
}

impl Prng {
    /// `len` bytes from `seed`.
    pub fn new(seed: u64, len: usize) -> Self {
        Prng {
            state: seed,
            left: len,
        }
    }
}

impl Source for Prng {
    fn byte(&mut self) -> u8 {
        self.left = self.left.saturating_sub(1);
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as u8
    }
    fn done(&self) -> bool {
        self.left == 0
    }
}

/// What a run saw, for the report.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    pub sequences: u64,
    pub calls: u64,
    pub ok: u64,
    pub warnings: u64,
    pub discards: u64,
    /// fmi2DoStep's statuses, of all calls above.
    pub steps_ok: u64,
    pub steps_discarded: u64,
    /// Steps of at least 1 ms that returned fmi2OK (many carrier periods).
    pub long_steps_ok: u64,
    /// Model Exchange state-vector calls (set, get, derivatives, nominals)
    /// that returned fmi2OK.
    pub state_vectors_ok: u64,
    pub errors: u64,
    pub refused_by_table: u64,
    pub bit_flips_refused: u64,
    pub edits_accepted: u64,
    pub edits_refused: u64,
    pub max_call: Duration,
    pub max_call_what: String,
}

impl Stats {
    /// The generator reached the places every FMU has, or it tested
    /// nothing: long steps that succeed, accepted Model Exchange state
    /// vectors, calls outside the state table, bit flips of saved states,
    /// hand-edited states both accepted and refused.
    pub fn assert_coverage(&self) {
        assert!(self.long_steps_ok > 0, "no step of 1 ms or more succeeded");
        assert!(self.state_vectors_ok > 0, "no ME state vector was accepted");
        assert!(self.refused_by_table > 0, "no call outside the table");
        assert!(self.bit_flips_refused > 0, "no bit flip tried");
        assert!(
            self.edits_accepted > 0 && self.edits_refused > 0,
            "hand-edited states: none accepted or none refused"
        );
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
        1 => match info.and_then(|i| if src.chance(50) { i.min } else { i.max }) {
            // At a bound, or one ulp beyond it.
            Some(b) if src.chance(50) => b,
            Some(b) => f64::from_bits(b.to_bits().wrapping_add(1)),
            None => start,
        },
        2 => start,
        _ => {
            let e = src.below(25) as i32 - 12;
            let sign = if src.chance(20) { -1.0 } else { 1.0 };
            sign * start.abs().max(1e-6) * 10f64.powi(e / 2) * (1.0 + src.below(100) as f64 / 50.0)
        }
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

/// The deterministic tests' run: `sequences` sequences of at most `calls`
/// calls each, from the seeds `seed0..seed0 + sequences`.
pub fn run_seeds(fmu: &Fmu, seed0: u64, sequences: u64, calls: usize, max_call: Duration) -> Stats {
    let mut stats = Stats::default();
    for seed in seed0..seed0 + sequences {
        let mut src = Prng::new(seed, 1 << 16);
        Driver::run(fmu, &mut src, calls, max_call, &mut stats);
    }
    stats
}

/// One libFuzzer input: one sequence of at most 200 calls, each held to
/// 1 s (a release build); the slow calls are printed for the record
/// (pack/fuzz's log: the slowest of a run is the largest of these).
pub fn fuzz_one(fmu: &Fmu, data: &[u8]) {
    let mut stats = Stats::default();
    let mut src = Bytes::new(data);
    Driver::run(fmu, &mut src, 200, Duration::from_secs(1), &mut stats);
    if stats.max_call > Duration::from_millis(20) {
        eprintln!("slow call: {:?} {}", stats.max_call, stats.max_call_what);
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
        match self.src.below(20) {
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
            _ => self.unsupported_call(),
        }
    }

    /// A call that an importer following the standard would make next, so
    /// that sequences get past initialisation instead of ending in Error.
    fn progress(&mut self) {
        let me = self.me;
        match self.state {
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
            State::EventOrStepComplete if self.src.chance(60) => self.do_step(),
            State::EventOrStepComplete => self.get_real(),
            State::ContinuousOrStepFailed if me => self.me_call(),
            State::ContinuousOrStepFailed | State::Error if self.src.chance(50) => {
                self.set_or_free_state()
            }
            State::Terminated | State::ContinuousOrStepFailed | State::Error => self.reset(),
        }
    }

    // ---- common functions ----------------------------------------------

    fn setup_experiment(&mut self) {
        let (td, tol) = (self.src.chance(70), real(self.src, None) * 1e-1);
        let start = if self.src.chance(60) {
            0.0
        } else {
            real(self.src, None)
        };
        let (sd, stop) = (self.src.chance(50), start + real(self.src, None));
        let (c, f) = (self.c, self.api());
        self.call(
            "fmi2SetupExperiment",
            format!("{td}, {tol:e}, {start:e}, {sd}, {stop:e}"),
            // SAFETY: our live instance.
            || unsafe { (f.fmi2SetupExperiment)(c, td.into(), tol, start, sd.into(), stop) },
        );
    }

    fn enter_init(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2EnterInitializationMode", String::new(), || unsafe {
            (f.fmi2EnterInitializationMode)(c)
        });
        if s == OK && self.state != State::Error {
            self.state = State::Initialization;
        }
    }

    fn exit_init(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2ExitInitializationMode", String::new(), || unsafe {
            (f.fmi2ExitInitializationMode)(c)
        });
        if s == OK {
            self.state = State::EventOrStepComplete;
            // Every Real is finite right after a successful initialisation.
            self.get_reals(&self.fmu.reals());
        }
    }

    fn terminate(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2Terminate", String::new(), || unsafe {
            (f.fmi2Terminate)(c)
        });
        if s == OK {
            self.state = State::Terminated;
        }
    }

    fn reset(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2Reset", String::new(), || unsafe { (f.fmi2Reset)(c) });
        if s == OK {
            self.state = State::Instantiated;
        }
    }

    // ---- values --------------------------------------------------------

    fn set_real(&mut self) {
        let n = 1 + self.src.below(3);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        let vals: Vec<f64> = vrs
            .iter()
            .map(|&v| real(self.src, self.fmu.info(v)))
            .collect();
        let (c, f) = (self.c, self.api());
        self.call("fmi2SetReal", format!("{vrs:?}, {vals:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
        });
    }

    fn set_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        if self.src.chance(50) {
            let x = self.src.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN]);
            self.call("fmi2SetInteger", format!("[{v}], [{x}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2SetInteger)(c, &v, 1, &x) }
            });
        } else {
            let b = self.src.pick(&[0, 1, 2, -1]);
            self.call("fmi2SetBoolean", format!("[{v}], [{b}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2SetBoolean)(c, &v, 1, &b) }
            });
        }
    }

    fn get_reals(&mut self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi2GetReal", format!("{vrs:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
        });
        self.finite("fmi2GetReal", s, &out);
        (s, out)
    }

    fn get_real(&mut self) {
        let n = 1 + self.src.below(6);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        self.get_reals(&vrs);
    }

    fn get_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        let mut x = 0;
        if self.src.chance(50) {
            self.call("fmi2GetInteger", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2GetInteger)(c, &v, 1, &mut x) }
            });
        } else {
            self.call("fmi2GetBoolean", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2GetBoolean)(c, &v, 1, &mut x) }
            });
        }
    }

    // ---- Co-Simulation -------------------------------------------------

    /// The model's time, read without counting it as a call of the sequence.
    fn time(&self) -> Option<f64> {
        let (vr, mut t) = (self.fmu.time_vr(), 0.0);
        // SAFETY: arrays of one element.
        let s = unsafe { (self.fmu.api.fmi2GetReal)(self.c, &vr, 1, &mut t) };
        (s == OK).then_some(t)
    }

    fn do_step(&mut self) {
        let t_now = if self.state == State::EventOrStepComplete && !self.me {
            self.time()
        } else {
            None
        };
        let t0 = match t_now {
            Some(t) if self.src.chance(90) => t,
            _ => real(self.src, None),
        };
        let h = match self.src.below(10) {
            0..=5 => 10f64.powi(-(self.src.below(6) as i32) - 3),
            6 => self
                .src
                .pick(&[0.0, -1e-3, f64::NAN, f64::INFINITY, 1e300, 4.94e-324]),
            _ => real(self.src, None).abs(),
        };
        let within = (t0 + h).abs() <= fmi2_shell::instance::MAX_TIME;
        let h = if h > self.fmu.max_step && within {
            self.fmu.max_step
        } else {
            h
        };
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi2DoStep", format!("{t0:e}, {h:e}"), || {
            // SAFETY: our live instance.
            unsafe { (f.fmi2DoStep)(c, t0, h, 0) }
        });
        match s {
            OK if h >= 1e-3 => {
                self.stats.steps_ok += 1;
                self.stats.long_steps_ok += 1;
            }
            OK => self.stats.steps_ok += 1,
            DISCARD => self.stats.steps_discarded += 1,
            _ => {}
        }
        if s == DISCARD {
            self.state = State::ContinuousOrStepFailed;
            let mut last = f64::NAN;
            let s = self.call("fmi2GetRealStatus", "fmi2LastSuccessfulTime".into(), || {
                // SAFETY: our live instance, one writable Real.
                unsafe {
                    (f.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last)
                }
            });
            if s != OK || !(t0 <= last && last <= t0 + h) {
                self.fail(&format!("after a Discard, fmi2LastSuccessfulTime = {last} (status {s}) is not in [{t0}, {}]", t0 + h));
            }
        }
    }

    fn status_calls(&mut self) {
        let (c, f) = (self.c, self.api());
        let kind = self.src.pick(&[
            fmi2StatusKind_fmi2DoStepStatus,
            fmi2StatusKind_fmi2PendingStatus,
            fmi2StatusKind_fmi2LastSuccessfulTime,
            fmi2StatusKind_fmi2Terminated,
            77,
        ]);
        let (mut r, mut b, mut i, mut st) = (0.0, 0, 0, 0);
        let mut sp: fmi2String = std::ptr::null();
        match self.src.below(5) {
            0 => {
                let s = self.call("fmi2GetRealStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetRealStatus)(c, kind, &mut r) }
                });
                self.finite("fmi2GetRealStatus", s, &[r]);
            }
            1 => {
                self.call("fmi2GetBooleanStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetBooleanStatus)(c, kind, &mut b) }
                });
            }
            2 => {
                self.call("fmi2GetIntegerStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetIntegerStatus)(c, kind, &mut i) }
                });
            }
            3 => {
                self.call("fmi2GetStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetStatus)(c, kind, &mut st) }
                });
            }
            _ => {
                self.call("fmi2GetStringStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetStringStatus)(c, kind, &mut sp) }
                });
            }
        }
    }

    // ---- FMU state -----------------------------------------------------

    fn get_state(&mut self) {
        let live: Vec<usize> = (0..self.handles.len())
            .filter(|&k| self.handles[k].live)
            .collect();
        let reuse = (!live.is_empty() && self.src.chance(30)).then(|| self.src.pick(&live));
        let mut slot: fmi2FMUstate = reuse.map_or(null_mut(), |k| self.handles[k].ptr);
        let (c, f) = (self.c, self.api());
        let before = self.state;
        let s = self.call("fmi2GetFMUstate", format!("reuse {reuse:?}"), || {
            // SAFETY: a slot of ours.
            unsafe { (f.fmi2GetFMUstate)(c, &mut slot) }
        });
        if s == OK {
            match reuse {
                Some(k) => self.handles[k].state = before,
                None => self.push_handle(slot, before),
            }
        }
    }

    fn set_or_free_state(&mut self) {
        if self.handles.is_empty() {
            return;
        }
        let k = self.src.below(self.handles.len());
        let (ptr, live, state) = (
            self.handles[k].ptr,
            self.handles[k].live,
            self.handles[k].state,
        );
        let (c, f) = (self.c, self.api());
        match self.src.below(3) {
            0 => {
                let s = self.call("fmi2SetFMUstate", format!("#{k} live {live}"), || {
                    // SAFETY: the FMU checks the handle against its own list.
                    unsafe { (f.fmi2SetFMUstate)(c, ptr) }
                });
                if live && s == OK {
                    self.state = state;
                } else if !live && s != ERROR {
                    self.fail("a freed FMU state was accepted");
                }
            }
            1 => {
                let mut slot = ptr;
                let s = self.call("fmi2FreeFMUstate", format!("&#{k} live {live}"), || {
                    // SAFETY: a slot of ours.
                    unsafe { (f.fmi2FreeFMUstate)(c, &mut slot) }
                });
                if live && s == OK {
                    self.handles[k].live = false;
                }
            }
            // A freed state passed as if it were a slot is a dangling
            // pointer: the FMU has to read through it and cannot tell it
            // from a caller's slot that the allocator put there (the
            // standard asks for a valid pointer), so only live states.
            _ if !live => {}
            _ => {
                // The fmusim misuse: the state itself instead of its address.
                let s = self.call(
                    "fmi2FreeFMUstate",
                    format!("#{k} itself, live {live}"),
                    || {
                        // SAFETY: the FMU recognises its own states before any use.
                        unsafe { (f.fmi2FreeFMUstate)(c, ptr as *mut fmi2FMUstate) }
                    },
                );
                if live && allowed("fmi2FreeFMUstate", self.me, self.state_before_error()) {
                    if s != OK {
                        self.fail(&format!(
                            "FreeFMUstate(state itself) returned {s}, not OK (fmusim stops on anything else)"
                        ));
                    }
                    self.handles[k].live = false;
                }
            }
        }
    }

    /// The table allows the FMU-state functions in every state.
    fn state_before_error(&self) -> State {
        self.state
    }

    fn serialise(&mut self, ptr: fmi2FMUstate) -> Option<Vec<u8>> {
        let (c, f) = (self.c, self.api());
        let mut size = 0usize;
        let s = self.call("fmi2SerializedFMUstateSize", String::new(), || {
            // SAFETY: one writable size.
            unsafe { (f.fmi2SerializedFMUstateSize)(c, ptr, &mut size) }
        });
        if s != OK {
            return None;
        }
        let mut buf = vec![0u8; size];
        let s = self.call("fmi2SerializeFMUstate", format!("{size}"), || {
            // SAFETY: a buffer of `size` bytes.
            unsafe { (f.fmi2SerializeFMUstate)(c, ptr, buf.as_mut_ptr() as *mut fmi2Byte, size) }
        });
        (s == OK).then_some(buf)
    }

    fn deserialise(&mut self, bytes: &[u8], what: &str) -> (fmi2Status, fmi2FMUstate) {
        let (c, f) = (self.c, self.api());
        let mut out: fmi2FMUstate = null_mut();
        let s = self.call("fmi2DeSerializeFMUstate", what.into(), || {
            // SAFETY: `bytes.len()` readable bytes, one slot.
            unsafe {
                (f.fmi2DeSerializeFMUstate)(
                    c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut out,
                )
            }
        });
        (s, out)
    }

    fn serialise_and_mutate(&mut self) {
        let live: Vec<usize> = (0..self.handles.len())
            .filter(|&k| self.handles[k].live)
            .collect();
        if live.is_empty() {
            return;
        }
        let k = self.src.pick(&live);
        let (ptr, state) = (self.handles[k].ptr, self.handles[k].state);
        let Some(bytes) = self.serialise(ptr) else {
            return;
        };
        match self.src.below(3) {
            0 => {
                let (s, p) = self.deserialise(&bytes, "unchanged");
                let healthy = state != State::Error && self.state != State::Error;
                if healthy && s != OK {
                    self.fail("the FMU refused a state it serialised itself");
                }
                self.adopt(s, p, state);
            }
            1 => {
                let mut b = bytes.clone();
                let bit = self.src.below(b.len() * 8);
                b[bit / 8] ^= 1 << (bit % 8);
                let (s, p) = self.deserialise(&b, &format!("bit {bit} flipped"));
                if s == OK {
                    self.fail(&format!("a state with bit {bit} flipped was accepted"));
                }
                self.stats.bit_flips_refused += 1;
                self.adopt(s, p, state);
            }
            _ => self.hand_edit(&bytes),
        }
    }

    /// Replaces one number of the JSON payload with a hostile one and
    /// recomputes the checksum: only the invariant checks stand in the way.
    fn hand_edit(&mut self, bytes: &[u8]) {
        let Some(nl) = bytes.iter().position(|&b| b == b'\n') else {
            return;
        };
        let text = String::from_utf8_lossy(&bytes[nl + 1..]).into_owned();
        let numbers: Vec<(usize, usize)> = number_spans(&text);
        if numbers.is_empty() {
            return;
        }
        let (a, b) = self.src.pick(&numbers);
        let replacement = match self.src.below(4) {
            0 => format!(
                "{}",
                self.src.pick(&[
                    0u64,
                    1,
                    2,
                    u64::MAX,
                    0x7ff8_0000_0000_0000,
                    0x7ff0_0000_0000_0000
                ])
            ),
            1 => format!("{:e}", real(self.src, None))
                .replace("inf", "1e999")
                .replace("NaN", "0"),
            2 => "null".into(),
            _ => format!("{}", self.src.below(1000)),
        };
        let edited = format!("{}{replacement}{}", &text[..a], &text[b..]);
        let mut framed = b"fmi2_shell FMU state crc32=".to_vec();
        framed.extend_from_slice(
            format!("{:08x}\n", fmi2_shell::instance::crc32(edited.as_bytes())).as_bytes(),
        );
        framed.extend_from_slice(edited.as_bytes());
        let mode = json_mode(&edited);
        let what = format!("edited {:?} -> {replacement}", &text[a..b]);
        let (s, p) = self.deserialise(&framed, &what);
        if s == OK {
            self.stats.edits_accepted += 1;
            let Some(state) = mode else {
                self.fail("accepted a state without a mode");
            };
            let (c, f) = (self.c, self.api());
            let set = self.call("fmi2SetFMUstate", "the edited state".into(), || {
                // SAFETY: a state the FMU just handed out.
                unsafe { (f.fmi2SetFMUstate)(c, p) }
            });
            self.adopt(s, p, state);
            if set == OK {
                self.state = state;
                self.round_trip_current(state);
            }
        } else {
            self.stats.edits_refused += 1;
        }
    }

    /// An accepted state, once set, serialises to one that is accepted again.
    fn round_trip_current(&mut self, state: State) {
        let mut slot: fmi2FMUstate = null_mut();
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi2GetFMUstate", "of the edited state".into(), || {
            // SAFETY: a slot of ours.
            unsafe { (f.fmi2GetFMUstate)(c, &mut slot) }
        });
        if s != OK {
            return;
        }
        self.adopt(s, slot, state);
        if let Some(bytes) = self.serialise(slot) {
            let (s, p) = self.deserialise(&bytes, "round trip of the edited state");
            if s != OK && state != State::Error {
                self.fail("an accepted edited state did not survive a round trip");
            }
            self.adopt(s, p, state);
        }
    }

    fn adopt(&mut self, s: fmi2Status, p: fmi2FMUstate, state: State) {
        if s == OK && !p.is_null() && !self.handles.iter().any(|h| h.ptr == p && h.live) {
            self.push_handle(p, state);
        }
    }

    /// A new state; the allocator may reuse the address of a freed one,
    /// which then is no longer dead.
    fn push_handle(&mut self, ptr: fmi2FMUstate, state: State) {
        self.handles.retain(|h| h.ptr != ptr);
        self.handles.push(Handle {
            ptr,
            state,
            live: true,
        });
    }

    // ---- Model Exchange ------------------------------------------------

    fn me_call(&mut self) {
        let (c, f) = (self.c, self.api());
        let nx = self.nx();
        match self.src.below(9) {
            0 => {
                let s = self.call("fmi2EnterEventMode", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2EnterEventMode)(c) }
                });
                if s == OK {
                    self.state = State::EventOrStepComplete;
                }
            }
            1 => {
                let mut info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 0,
                    terminateSimulation: 0,
                    nominalsOfContinuousStatesChanged: 0,
                    valuesOfContinuousStatesChanged: 0,
                    nextEventTimeDefined: 0,
                    nextEventTime: 0.0,
                };
                self.call("fmi2NewDiscreteStates", String::new(), || {
                    // SAFETY: one writable event info.
                    unsafe { (f.fmi2NewDiscreteStates)(c, &mut info) }
                });
            }
            2 => {
                let s = self.call("fmi2EnterContinuousTimeMode", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2EnterContinuousTimeMode)(c) }
                });
                if s == OK {
                    self.state = State::ContinuousOrStepFailed;
                }
            }
            3 => {
                let t = real(self.src, None);
                self.call("fmi2SetTime", format!("{t:e}"), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2SetTime)(c, t) }
                });
            }
            4 => {
                let states = self.fmu.desc.states;
                let x: Vec<f64> = (0..nx)
                    .map(|k| {
                        let info = states.get(k).and_then(|&v| self.fmu.info(v));
                        real(self.src, info)
                    })
                    .collect();
                let s = self.call("fmi2SetContinuousStates", format!("{x:?}"), || {
                    // SAFETY: nx readable Reals.
                    unsafe { (f.fmi2SetContinuousStates)(c, x.as_ptr(), nx) }
                });
                self.right_length("fmi2SetContinuousStates", nx, s);
            }
            5 => self.me_read("fmi2GetDerivatives", nx, f.fmi2GetDerivatives),
            6 => self.me_read("fmi2GetContinuousStates", nx, f.fmi2GetContinuousStates),
            7 => self.me_read(
                "fmi2GetNominalsOfContinuousStates",
                nx,
                f.fmi2GetNominalsOfContinuousStates,
            ),
            _ => {
                let (mut e, mut t) = (0, 0);
                self.call("fmi2CompletedIntegratorStep", String::new(), || {
                    // SAFETY: two writable Booleans.
                    unsafe { (f.fmi2CompletedIntegratorStep)(c, 1, &mut e, &mut t) }
                });
            }
        }
    }

    /// The length of a state vector: mostly the model's, sometimes one
    /// off or zero (which the FMU must refuse).
    fn nx(&mut self) -> usize {
        let n = self.fmu.desc.n_states;
        match self.src.below(10) {
            0 => n + 1,
            1 => n.saturating_sub(1),
            2 => 0,
            _ => n,
        }
    }

    /// A state vector of the wrong length is refused, whatever the state.
    fn right_length(&mut self, f: &str, nx: usize, s: fmi2Status) {
        if nx != self.fmu.desc.n_states && s != ERROR {
            self.fail(&format!("{f} with nx = {nx} returned {s}"));
        }
        if s == OK {
            self.stats.state_vectors_ok += 1;
        }
    }

    fn me_read(
        &mut self,
        f: &str,
        nx: usize,
        func: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    ) {
        let c = self.c;
        let mut buf = vec![0.0; nx];
        // SAFETY: nx writable Reals.
        let s = self.call(f, format!("nx = {nx}"), || unsafe {
            func(c, buf.as_mut_ptr(), nx)
        });
        self.finite(f, s, &buf);
        self.right_length(f, nx, s);
    }

    fn unsupported_call(&mut self) {
        let (c, f) = (self.c, self.api());
        let v = vr(self.src, self.fmu.n_vars());
        let (order, mut x, dv) = (1, 0.0, 1.0);
        match self.src.below(6) {
            0 => {
                let s = self.call("fmi2GetDirectionalDerivative", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2GetDirectionalDerivative)(c, &v, 1, &v, 1, &dv, &mut x) }
                });
                self.finite("fmi2GetDirectionalDerivative", s, &[x]);
            }
            1 => {
                self.call("fmi2SetRealInputDerivatives", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2SetRealInputDerivatives)(c, &v, 1, &order, &dv) }
                });
            }
            2 => {
                let s = self.call("fmi2GetRealOutputDerivatives", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2GetRealOutputDerivatives)(c, &v, 1, &order, &mut x) }
                });
                self.finite("fmi2GetRealOutputDerivatives", s, &[x]);
            }
            3 => {
                self.call("fmi2CancelStep", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2CancelStep)(c) }
                });
            }
            4 => {
                let mut e = [0.0f64; 1];
                self.call("fmi2GetEventIndicators", "0".into(), || {
                    // SAFETY: zero elements.
                    unsafe { (f.fmi2GetEventIndicators)(c, e.as_mut_ptr(), 0) }
                });
            }
            _ => {
                let on = i32::from(self.src.chance(50));
                self.call("fmi2SetDebugLogging", format!("{on}, all"), || {
                    // SAFETY: no categories.
                    unsafe { (f.fmi2SetDebugLogging)(c, on, 0, std::ptr::null()) }
                });
            }
        }
    }
}

/// The spans of the JSON numbers in `text`.
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = (b[i] == b'-' || b[i].is_ascii_digit())
            && (i == 0 || matches!(b[i - 1], b':' | b',' | b'['));
        if starts {
            let j = (i + 1..b.len())
                .find(|&j| !matches!(b[j], b'0'..=b'9' | b'.' | b'e' | b'E' | b'-' | b'+'))
                .unwrap_or(b.len());
            spans.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    spans
}

/// The mode a serialised state's JSON names, as a column of the table.
fn json_mode(text: &str) -> Option<State> {
    let at = text.find("\"mode\":\"")? + 8;
    let name = &text[at..at + text[at..].find('"')?];
    Some(match name {
        "Instantiated" => State::Instantiated,
        "InitializationMode" => State::Initialization,
        "EventMode" | "StepComplete" => State::EventOrStepComplete,
        "ContinuousTimeMode" | "StepFailed" => State::ContinuousOrStepFailed,
        "Terminated" => State::Terminated,
        _ => State::Error,
    })
}
