//! The importer's side of the shell's tests: every FMI 2.0 function of the
//! model a test binary exports (its `fmi` module, [`linked_api!`]), the
//! FMU's log messages captured per instance name, and one instance wrapped
//! in [`Inst`].
#![allow(non_snake_case, dead_code, unused_macros, unused_imports)]

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

pub use fmi_sys::fmi2::*;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const ME: fmi2Type = fmi2Type_fmi2ModelExchange;
pub const CS: fmi2Type = fmi2Type_fmi2CoSimulation;

/// `Option<F>` -> `F`: the fmi-sys types are `Option<unsafe extern "C" fn ..>`.
pub trait OptFn {
    type F;
}
impl<F> OptFn for Option<F> {
    type F = F;
}

macro_rules! api {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every FMI 2.0 function of the model under test.
        pub struct Api { $(pub $f: <$t as OptFn>::F,)* }
    };
}
fmi2_shell::fmi2_functions!(api);

/// `fmi2_shell::fmi2_functions!(linked_api)`: the [`Api`] of the functions
/// exported by the module `fmi` at the call site.
macro_rules! linked_api {
    ($($f:ident : $t:ident),* $(,)?) => {
        $crate::common::Api { $($f: fmi::$f,)* }
    };
}
pub(crate) use linked_api;

// ---- the log capture ---------------------------------------------------

#[derive(Debug, Clone)]
pub struct Entry {
    pub level: log::Level,
    pub message: String,
}

/// Messages by instance name (fmi-sys's handler gives the name as target).
static LOGS: Mutex<Vec<(String, Entry)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        let e = Entry {
            level: record.level(),
            message: record.args().to_string(),
        };
        let mut logs = LOGS.lock().unwrap_or_else(|p| p.into_inner());
        logs.push((record.target().to_string(), e));
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

/// Removes and returns the messages logged for instance `name`.
pub fn take_logs(name: &str) -> Vec<Entry> {
    let mut all = LOGS.lock().unwrap_or_else(|p| p.into_inner());
    let (mine, rest) = all.drain(..).partition(|(n, _)| n == name);
    *all = rest;
    mine.into_iter().map(|(_, e)| e).collect()
}

/// The callbacks of every instance: fmi-sys's C variadic handler formats
/// the message and hands it to the `log` crate. (It drops the category:
/// the level, from the status, tells logStatusWarning, logStatusDiscard
/// and logStatusError apart; logEvents and logAll are both Info.)
pub fn callbacks() -> &'static fmi2CallbackFunctions {
    struct Shared(fmi2CallbackFunctions);
    unsafe impl Sync for Shared {}
    unsafe impl Send for Shared {}
    static CB: OnceLock<Shared> = OnceLock::new();
    &CB.get_or_init(|| {
        log::set_logger(&CAPTURE).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
        Shared(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        })
    })
    .0
}

/// A process-wide unique instance name, so parallel tests find their own messages.
pub fn unique(prefix: &str) -> String {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    format!("{prefix}#{}", COUNT.fetch_add(1, Ordering::Relaxed))
}

pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        _ => "other",
    }
}

pub fn cstr(s: &str) -> CString {
    CString::new(s).expect("no NUL")
}

// ---- one instance ------------------------------------------------------

/// An instance of the model under test, freed on drop.
pub struct Inst {
    pub api: &'static Api,
    pub c: fmi2Component,
    pub name: String,
    pub kind: fmi2Type,
}

// The tests move instances into threads; each is used by one thread at a time.
unsafe impl Send for Inst {}

impl Inst {
    pub fn new(api: &'static Api, kind: fmi2Type, prefix: &str) -> Inst {
        Self::with_logging(api, kind, prefix, false)
    }

    pub fn with_logging(api: &'static Api, kind: fmi2Type, prefix: &str, on: bool) -> Inst {
        let name = unique(prefix);
        let c = instantiate(api, Some(&name), kind, Some(guid()), on);
        assert!(!c.is_null(), "{name}: {:?}", take_logs(&name));
        Inst { api, c, name, kind }
    }

    pub fn logs(&self) -> Vec<Entry> {
        take_logs(&self.name)
    }

    pub fn clear_logs(&self) {
        take_logs(&self.name);
    }

    /// The messages of `level`, joined (for `contains` checks).
    pub fn messages(&self, level: log::Level) -> String {
        let logs = self.logs();
        let mine: Vec<String> = logs
            .iter()
            .filter(|e| e.level == level)
            .map(|e| e.message.clone())
            .collect();
        mine.join("\n")
    }

    #[track_caller]
    pub fn ok(&self, status: fmi2Status, what: &str) {
        assert_eq!(
            status,
            OK,
            "{what}: {} {:#?}",
            status_name(status),
            self.logs()
        );
    }

    /// `status` is fmi2Error and the error message contains every piece of `words`.
    #[track_caller]
    pub fn expect_error(&self, status: fmi2Status, words: &[&str]) {
        let errors = self.messages(log::Level::Error);
        assert_eq!(status, ERROR, "{words:?}: {} {errors}", status_name(status));
        for w in words {
            assert!(
                errors.contains(w),
                "{w:?} not in the error message {errors:?}"
            );
        }
    }

    pub fn setup(&self, stop: Option<f64>) -> fmi2Status {
        let (on, t1) = (stop.is_some() as fmi2Boolean, stop.unwrap_or(0.0));
        unsafe { (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, on, t1) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
    }
    /// Set-up (stop time `stop`), Initialization Mode and out of it.
    pub fn initialize(&self, stop: Option<f64>) {
        self.ok(self.setup(stop), "fmi2SetupExperiment");
        self.ok(self.enter_init(), "fmi2EnterInitializationMode");
        self.ok(self.exit_init(), "fmi2ExitInitializationMode");
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (self.api.fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { (self.api.fmi2Reset)(self.c) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let names: Vec<CString> = categories.iter().map(|c| cstr(c)).collect();
        let ptrs: Vec<fmi2String> = names.iter().map(|c| c.as_ptr()).collect();
        unsafe { (self.api.fmi2SetDebugLogging)(self.c, on as i32, ptrs.len(), ptrs.as_ptr()) }
    }
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s =
            unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    #[track_caller]
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_reals(&[vr]);
        self.ok(s, "fmi2GetReal");
        v[0]
    }
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { (self.api.fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        self.set_reals(&[vr], &[value])
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, 1) }
    }
    pub fn set_input_derivative(&self, vr: u32, order: i32, value: f64) -> fmi2Status {
        unsafe { (self.api.fmi2SetRealInputDerivatives)(self.c, &vr, 1, &order, &value) }
    }
    pub fn get_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api.fmi2GetFMUstate)(self.c, s) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (self.api.fmi2FreeFMUstate)(self.c, s) }
    }
    /// The serialised bytes of `s` (size asked first, as an importer does).
    #[track_caller]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        self.ok(
            unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, s, &mut size) },
            "fmi2SerializedFMUstateSize",
        );
        let mut buf = vec![0u8; size];
        let p = buf.as_mut_ptr() as *mut fmi2Byte;
        self.ok(
            unsafe { (self.api.fmi2SerializeFMUstate)(self.c, s, p, size) },
            "fmi2SerializeFMUstate",
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8], s: &mut fmi2FMUstate) -> fmi2Status {
        let p = bytes.as_ptr() as *const fmi2Byte;
        unsafe { (self.api.fmi2DeSerializeFMUstate)(self.c, p, bytes.len(), s) }
    }
    pub fn get_states(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        let s = unsafe { (self.api.fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }
    pub fn get_derivatives(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut dx = vec![f64::NAN; n];
        let s = unsafe { (self.api.fmi2GetDerivatives)(self.c, dx.as_mut_ptr(), n) };
        (s, dx)
    }
    pub fn set_states(&self, x: &[f64]) -> fmi2Status {
        unsafe { (self.api.fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn set_time(&self, t: f64) -> fmi2Status {
        unsafe { (self.api.fmi2SetTime)(self.c, t) }
    }
    pub fn enter_event_mode(&self) -> fmi2Status {
        unsafe { (self.api.fmi2EnterEventMode)(self.c) }
    }
    pub fn new_discrete_states(&self) -> fmi2Status {
        let mut info = fmi2EventInfo::default();
        unsafe { (self.api.fmi2NewDiscreteStates)(self.c, &mut info) }
    }
    pub fn enter_ct_mode(&self) -> fmi2Status {
        unsafe { (self.api.fmi2EnterContinuousTimeMode)(self.c) }
    }
    /// Model Exchange: from Event Mode (after initialisation) to Continuous-Time Mode.
    pub fn to_continuous_time(&self) {
        self.ok(self.new_discrete_states(), "fmi2NewDiscreteStates");
        self.ok(self.enter_ct_mode(), "fmi2EnterContinuousTimeMode");
    }
    pub fn directional(
        &self,
        unknown: &[u32],
        known: &[u32],
        seed: &[f64],
    ) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknown.len()];
        let s = unsafe {
            (self.api.fmi2GetDirectionalDerivative)(
                self.c,
                unknown.as_ptr(),
                unknown.len(),
                known.as_ptr(),
                known.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}

/// The GUID of the test model's modelDescription.xml.
pub fn guid() -> &'static str {
    crate::dahlquist::vars::GUID
}

/// fmi2Instantiate with the given (NULL-able) name and GUID and the capturing logger.
pub fn instantiate(
    api: &Api,
    name: Option<&str>,
    kind: fmi2Type,
    guid: Option<&str>,
    logging_on: bool,
) -> fmi2Component {
    let (name, guid) = (name.map(cstr), guid.map(cstr));
    let resources = cstr("file:///nonexistent/resources");
    let p = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
    unsafe {
        (api.fmi2Instantiate)(
            p(&name),
            kind,
            p(&guid),
            resources.as_ptr(),
            callbacks(),
            0,
            logging_on as fmi2Boolean,
        )
    }
}

pub fn c_str(p: *const std::ffi::c_char) -> String {
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}
