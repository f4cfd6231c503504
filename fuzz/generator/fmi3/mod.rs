//! The FMI 3.0 side of the generator: random call sequences with hostile
//! values through the fmi3* functions of an FMU built on the shell (the
//! same binary exports fmi2* and fmi3*), with the properties of the FMI 2.0
//! driver ([`super`]) in FMI 3.0's terms:
//! - no panic escapes, never fmi3Fatal (nor a status outside the enum);
//! - no non-finite Float64 leaves with fmi3OK or fmi3Warning;
//! - a call the standard's table (shell/tests/fmi3/standard.rs, a
//!   transcription of FMI 3.0.2 §2.3, §3.2, §4.2) does not allow in the
//!   current state returns fmi3Error; fmi3Discard only from the functions
//!   that may return it;
//! - every call returns within `max_call` wall time;
//! - fmi3DoStep's lastSuccessfulTime is the step's end after fmi3OK and
//!   lies in the step after fmi3Discard; no event, termination or early
//!   return is reported (the FMU has none);
//! - a single-bit flip of a serialised FMU state is refused; a state the
//!   FMU took itself (outside Error) is accepted back; an accepted state,
//!   once set, serialises to one accepted again;
//! - issue 23's hostile cases ([`hostile`]): parameters and inputs at and one
//!   ulp beyond their bounds, all at their minima or maxima; forged FMU
//!   states with a valid checksum (refused, or accepted and behaving);
//!   directional and adjoint derivatives of extreme seeds (finite with
//!   OK); foreign pointers as the instance and as FMU states (fmi3Error,
//!   never written or freed).
//!
//! FMI 3.0 has no input derivatives (no fmi3SetInputDerivatives), so the
//! FMI 2.0 driver's input-derivative case has no counterpart here.
//! The files: `calls.rs` (values, modes, steps, Model Exchange,
//! derivatives, unsupported calls), `hostile.rs` (corners, foreign
//! pointers, extreme seeds, FMU states, bit flips, forged states).

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

use fmi2_shell::{Causality, ModelDescription, VarInfo, VarType};
use fmi_sys::fmi3::*;

use super::{Source, Stats};
use crate::fmi_api::OptFn;

mod calls;
mod hostile;
#[path = "../../../shell/tests/fmi3/standard.rs"]
mod standard;

macro_rules! api3 {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every FMI 3.0 function of an FMU, as function pointers.
        #[allow(non_snake_case)]
        pub struct Api3 { $(pub $f: <$t as OptFn>::F,)* }
    };
}
fmi2_shell::fmi3_functions!(api3);

/// `fmi2_shell::fmi3_functions!(linked_api3)`: the [`Api3`] of the
/// exported functions of the module named `fmi` at the call site (`use
/// usm_contact::fmi3 as fmi;`), for an FMU crate linked into the binary.
#[allow(unused_macros)]
macro_rules! linked_api3 {
    ($($f:ident : $t:ident),* $(,)?) => {
        $crate::generator::fmi3::Api3 { $($f: fmi::$f,)* }
    };
}
#[allow(unused_imports)]
pub(crate) use linked_api3;

/// The FMU under test through FMI 3.0.
pub struct Fmu3 {
    pub api: Api3,
    pub desc: &'static ModelDescription,
    /// The longest finite step asked for (as [`super::Fmu::max_step`]).
    pub max_step: f64,
    /// As [`super::Fmu::at_bounds_accepted`].
    pub at_bounds_accepted: bool,
}

impl Fmu3 {
    fn n_vars(&self) -> u32 {
        self.desc.variables.len() as u32
    }
    fn info(&self, vr: u32) -> Option<&'static VarInfo> {
        self.desc.variables.get(vr as usize)
    }
    fn time_vr(&self) -> u32 {
        let t = self
            .desc
            .variables
            .iter()
            .position(|v| v.causality == Causality::Independent);
        t.expect("the model has an independent variable") as u32
    }
    fn of_type(&self, ty: VarType) -> Vec<u32> {
        (0..self.n_vars())
            .filter(|&v| self.desc.variables[v as usize].ty == ty)
            .collect()
    }
}

const OK: fmi3Status = fmi3Status_fmi3OK;
const WARNING: fmi3Status = fmi3Status_fmi3Warning;
const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// The states of the standard's table (its columns), in both interfaces:
/// Model Exchange's Event Mode and Continuous-Time Mode are Co-Simulation's
/// Step Mode and Step Mode after a discarded step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State3 {
    Instantiated,
    Initialization,
    EventOrStep,
    ContinuousOrDiscarded,
    Terminated,
    Error,
}

/// Whether the standard allows `f` in `state` (of Model Exchange if `me`).
fn allowed(f: &str, me: bool, state: State3) -> bool {
    let (_, me_row, cs_row) = standard::TABLE
        .iter()
        .find(|(name, _, _)| *name == f)
        .unwrap_or_else(|| panic!("{f} is not in the FMI 3.0 table"));
    let row = if me { me_row } else { cs_row };
    row.as_bytes()[state as usize] == b'x'
}

/// The functions that may return fmi3Discard (FMI 3.0.2 §2.2.3 and the
/// functions' own texts): the value setters, Model Exchange's evaluations,
/// fmi3DoStep.
fn may_discard(f: &str, me: bool) -> bool {
    let setter = f.starts_with("fmi3Set")
        && !matches!(f, "fmi3SetFMUState" | "fmi3SetDebugLogging" | "fmi3SetTime");
    let me_only = [
        "fmi3GetFloat64",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3SetContinuousStates",
    ];
    setter || (me && me_only.contains(&f)) || (!me && f == "fmi3DoStep")
}

/// The importer's logger: reads every message (a message that is not a
/// NUL-terminated string would fault here, under ASan at once).
unsafe extern "C" fn read_message(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    for s in [category, message] {
        if !s.is_null() {
            // SAFETY: the FMU passes NUL-terminated strings.
            std::hint::black_box(unsafe { CStr::from_ptr(s) }.to_bytes().len());
        }
    }
}

/// A live or dead FMU-state handle of the driver, and the state it holds.
#[derive(Clone, Copy)]
struct Handle {
    ptr: fmi3FMUState,
    state: State3,
    live: bool,
}

/// One instance under test, with the driver's mirror of its state.
pub struct Driver3<'s, 'f, S: Source> {
    fmu: &'f Fmu3,
    src: &'s mut S,
    c: fmi3Instance,
    me: bool,
    state: State3,
    handles: Vec<Handle>,
    log: Vec<String>,
    max_call: Duration,
    pub stats: Stats,
}

impl<'s, 'f, S: Source> Driver3<'s, 'f, S> {
    /// Runs one sequence of at most `max_calls` calls on one new instance.
    pub fn run(
        fmu: &'f Fmu3,
        src: &'s mut S,
        max_calls: usize,
        max_call: Duration,
        stats: &mut Stats,
    ) {
        let me = src.chance(40);
        let name: &[u8] = match src.below(4) {
            0 => b"fuzz3-\xff\xfe-not-utf8\0",
            1 => b"fuzz3 %s %n\0",
            _ => b"fuzz3\0",
        };
        let token = std::ffi::CString::new(fmu.desc.guid).unwrap_or_default();
        let logging = src.chance(30);
        let (name, token) = (name.as_ptr() as *const c_char, token.as_ptr());
        let env = null_mut::<c_void>();
        // SAFETY: valid strings and a callback that outlives the instance.
        let c = unsafe {
            if me {
                (fmu.api.fmi3InstantiateModelExchange)(
                    name,
                    token,
                    null(),
                    false,
                    logging,
                    env,
                    Some(read_message),
                )
            } else {
                (fmu.api.fmi3InstantiateCoSimulation)(
                    name,
                    token,
                    null(),
                    false,
                    logging,
                    false,
                    false,
                    null(),
                    0,
                    env,
                    Some(read_message),
                    None,
                )
            }
        };
        assert!(!c.is_null(), "fmi3Instantiate failed");
        let mut d = Driver3 {
            fmu,
            src,
            c,
            me,
            state: State3::Instantiated,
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
        unsafe { (fmu.api.fmi3FreeInstance)(d.c) };
        *stats = std::mem::take(&mut d.stats);
    }

    fn api(&self) -> &'f Api3 {
        &self.fmu.api
    }

    fn fail(&self, what: &str) -> ! {
        panic!(
            "property violated: {what}\n{} FMI 3.0 {} interface, sequence:\n  {}",
            self.fmu.desc.model_name,
            if self.me { "ME" } else { "CS" },
            self.log.join("\n  ")
        );
    }

    /// Times `call`, checks the status against the table and updates the
    /// mirror for an Error; returns the status.
    fn call(&mut self, f: &str, detail: String, call: impl FnOnce() -> fmi3Status) -> fmi3Status {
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
        match status {
            OK => self.stats.ok += 1,
            WARNING => self.stats.warnings += 1,
            DISCARD => self.stats.discards += 1,
            ERROR => self.stats.errors += 1,
            other => self.fail(&format!("{f} returned status {other}")),
        }
        if !allowed(f, self.me, self.state) {
            self.stats.refused_by_table += 1;
            if status != ERROR {
                self.fail(&format!(
                    "{f} is not allowed in {:?} but returned {status}",
                    self.state
                ));
            }
        }
        if status == DISCARD && !may_discard(f, self.me) {
            self.fail(&format!("{f} may not return fmi3Discard"));
        }
        if status == ERROR {
            self.state = State3::Error;
        }
        status
    }

    fn finite(&self, f: &str, status: fmi3Status, values: &[f64]) {
        if matches!(status, OK | WARNING) && values.iter().any(|v| !v.is_finite()) {
            self.fail(&format!("{f} returned {values:?} with status {status}"));
        }
    }

    fn one_call(&mut self) {
        if self.src.chance(50) {
            return self.progress();
        }
        match self.src.below(20) {
            0 => self.enter_init(),
            1 => self.exit_init(),
            2 if self.src.chance(30) => self.terminate(),
            3 if self.src.chance(30) => self.reset(),
            4 | 5 => self.set_float64(),
            6 => self.set_other(),
            7 | 8 => self.get_float64(),
            9 => self.get_other(),
            10 | 11 => self.do_step(),
            12 => self.get_state(),
            13 => self.set_or_free_state(),
            14 => self.serialise_and_mutate(),
            15 | 16 => self.me_call(),
            17 => self.other_call(),
            _ => self.hostile(),
        }
    }

    /// A call that an importer following the standard would make next, so
    /// that sequences get past initialisation instead of ending in Error.
    fn progress(&mut self) {
        let me = self.me;
        match self.state {
            State3::Instantiated if self.src.chance(5) => self.corner(),
            State3::Instantiated if self.src.chance(40) => self.set_float64(),
            State3::Instantiated => self.enter_init(),
            State3::Initialization if self.src.chance(40) => self.set_float64(),
            State3::Initialization => self.exit_init(),
            State3::EventOrStep if me && self.src.chance(40) => self.me_call(),
            State3::EventOrStep if me => self.enter_continuous_time_mode(),
            State3::EventOrStep if self.src.chance(60) => self.do_step(),
            State3::EventOrStep => self.get_float64(),
            State3::ContinuousOrDiscarded if me => self.me_call(),
            State3::ContinuousOrDiscarded | State3::Error if self.src.chance(50) => {
                self.set_or_free_state()
            }
            State3::Terminated | State3::ContinuousOrDiscarded | State3::Error => self.reset(),
        }
    }
}
