//! Loads the built cdylib with libloading, looks every FMI 2.0 function up
//! by name with the fmi-sys function-pointer types, captures the FMU's log
//! messages through fmi-sys's C logger handler and the `log` crate, and wraps
//! one instance in [`Inst`].
#![allow(non_snake_case, dead_code)]

use std::ffi::{c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use fmi_sys::fmi2::*;
use libloading::Library;
use usm_contact::model::vars::Var;

pub use fmi_sys::fmi2::{fmi2Component, fmi2EventInfo, fmi2FMUstate, fmi2Status};

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

pub const ME: fmi2Type = fmi2Type_fmi2ModelExchange;
pub const CS: fmi2Type = fmi2Type_fmi2CoSimulation;

pub const GUID: &str = usm_contact::model::vars::GUID;

// ---- value references, from the generated table (short names for the tests) --

pub const TIME: u32 = Var::time as u32;
pub const N: u32 = Var::n as u32;
pub const A: u32 = Var::a as u32;
pub const CN_K: u32 = Var::cN_k as u32;
pub const R_W: u32 = Var::R_w as u32;
pub const MU: u32 = Var::mu as u32;
pub const F_S: u32 = Var::f_s as u32;
pub const M_R: u32 = Var::m_R as u32;
pub const D_Z: u32 = Var::d_Z as u32;
pub const J: u32 = Var::J as u32;
pub const V_LOCK: u32 = Var::v_lock as u32;
pub const EXCITATION: u32 = Var::excitation as u32;
pub const CONTACT_MODE: u32 = Var::contact_mode as u32;
pub const EQUILIBRIUM_START: u32 = Var::equilibrium_start as u32;
pub const INTEGRATE_ENERGIES: u32 = Var::integrate_energies as u32;
pub const F_N: u32 = Var::F_N as u32;
pub const M_L: u32 = Var::M_L as u32;
pub const W1_HAT: u32 = Var::w1_hat as u32;
pub const W2_HAT: u32 = Var::w2_hat as u32;
pub const PHI_M: u32 = Var::phi_m as u32;
pub const W1: u32 = Var::w1 as u32;
pub const W2: u32 = Var::w2 as u32;
pub const W1_DOT: u32 = Var::w1_dot as u32;
pub const W2_DOT: u32 = Var::w2_dot as u32;
pub const W_R: u32 = Var::w_R as u32;
pub const DER_W_R: u32 = Var::der_w_R as u32;
pub const W_R_DOT: u32 = Var::w_R_dot as u32;
pub const DER_W_R_DOT: u32 = Var::der_w_R_dot as u32;
pub const OMEGA_R: u32 = Var::omega_R as u32;
pub const DER_OMEGA_R: u32 = Var::der_omega_R as u32;
pub const MR_OUT: u32 = Var::M_R as u32;
pub const F_RZ: u32 = Var::F_Rz as u32;
pub const P_T: u32 = Var::p_t as u32;
pub const F_D1: u32 = Var::F_d1 as u32;
pub const F_D2: u32 = Var::F_d2 as u32;
pub const P_N: u32 = Var::p_n as u32;
pub const P_M: u32 = Var::P_m as u32;
pub const KX_0: u32 = Var::kx_0 as u32;
pub const KX_C: u32 = Var::kx_c as u32;
pub const D_SP: u32 = Var::d_sp as u32;
pub const W_HAT: u32 = Var::w_hat as u32;
pub const V_H_HAT: u32 = Var::v_h_hat as u32;
pub const SPEED_RPM: u32 = Var::speed_rpm as u32;
/// One past the last value reference.
pub const N_VARS: u32 = Var::ALL.len() as u32;

/// The value references of every Real variable, from the generated table.
pub fn real_vrs() -> Vec<u32> {
    (0..N_VARS)
        .filter(|&v| Var::ALL[v as usize].info().ty == fmi2_shell::VarType::Real)
        .collect()
}

pub fn name(vr: u32) -> &'static str {
    Var::ALL[vr as usize].info().name
}

/// Real parameters (fixed).
pub const REAL_PARAMETERS: [u32; 9] = [N, A, CN_K, R_W, MU, M_R, D_Z, J, V_LOCK];
/// Real inputs (continuous).
pub const REAL_INPUTS: [u32; 10] = [F_N, M_L, W1_HAT, W2_HAT, PHI_M, W1, W2, W1_DOT, W2_DOT, F_S];
/// Number of continuous states: the rotor's three and the carrier phase θ.
pub const NX: usize = 4;
/// States, settable as start values before initialisation.
pub const STATES: [u32; 3] = [W_R, W_R_DOT, OMEGA_R];
/// What the dynamics tests record at each communication point.
pub const RECORDED: [u32; 8] = [TIME, W_R, W_R_DOT, OMEGA_R, MR_OUT, F_RZ, P_T, F_D1];

// ---- the library -------------------------------------------------------

#[path = "../common/fmi_api.rs"]
mod fmi_api;
pub use fmi_api::{call_all, Api};

struct Loaded {
    _lib: Library,
    api: Api,
}

/// The cdylib this test binary was built with: target/<profile>/ (where
/// cargo uplifts it) or target/<profile>/deps/ (where rustc writes it), the
/// newer of the two: the uplifted copy can be stale when only a test target
/// was rebuilt.
pub fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    let file = format!(
        "{}usm_contact{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    // target/<profile>/deps/fmi_abi-xxxx -> target/<profile>/
    let deps = exe.parent().expect("exe has a folder");
    let profile = deps.parent().expect("deps has a parent");
    let mtime = |p: &PathBuf| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    [profile.join(&file), deps.join(&file)]
        .into_iter()
        .filter(|p| p.exists())
        .max_by_key(mtime)
        .unwrap_or_else(|| panic!("{file} not found next to {}", exe.display()))
}

/// The FMU's functions (the library is loaded once and never unloaded).
pub fn api() -> &'static Api {
    static LOADED: OnceLock<Loaded> = OnceLock::new();
    &LOADED
        .get_or_init(|| {
            let path = library_path();
            // SAFETY: the crate's own cdylib; its initialisers are Rust's.
            let lib = unsafe { Library::new(&path) }
                .unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()));
            let api = unsafe { Api::load(&lib) };
            Loaded { _lib: lib, api }
        })
        .api
}

// ---- the log capture ---------------------------------------------------

#[derive(Debug, Clone)]
pub struct Entry {
    /// The instance name the FMU passed to the logger.
    pub instance: String,
    pub level: log::Level,
    pub message: String,
}

static LOGS: Mutex<Vec<Entry>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        let e = Entry {
            instance: record.target().to_string(),
            level: record.level(),
            message: record.args().to_string(),
        };
        LOGS.lock().unwrap_or_else(|p| p.into_inner()).push(e);
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

pub fn init_logging() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&CAPTURE).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Removes and returns the messages the FMU logged for instance name `name`.
pub fn take_logs(name: &str) -> Vec<Entry> {
    let mut all = LOGS.lock().unwrap_or_else(|p| p.into_inner());
    let (mine, rest): (Vec<Entry>, Vec<Entry>) = all.drain(..).partition(|e| e.instance == name);
    *all = rest;
    mine
}

/// The callbacks every instance gets: fmi-sys's C variadic handler, which
/// formats the message and hands it to the `log` crate (target = instance name).
pub fn callbacks() -> &'static fmi2CallbackFunctions {
    init_logging();
    struct Sync(fmi2CallbackFunctions);
    unsafe impl std::marker::Sync for Sync {}
    unsafe impl Send for Sync {}
    static CB: OnceLock<Sync> = OnceLock::new();
    &CB.get_or_init(|| {
        Sync(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        })
    })
    .0
}

/// A process-wide unique instance name, so parallel tests find their own messages.
pub fn unique(prefix: &str) -> String {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    format!("{prefix}#{}", COUNT.fetch_add(1, Ordering::Relaxed))
}

/// Whether `msg` mentions the variable `var` as a whole word (so "n" is not
/// found inside "not"). Identifier characters include '(' ')' for der(..).
pub fn mentions(msg: &str, var: &str) -> bool {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = msg[from..].find(var) {
        let start = from + i;
        let end = start + var.len();
        let before = msg[..start].chars().next_back();
        let after = msg[end..].chars().next();
        if !before.is_some_and(ident) && !after.is_some_and(ident) {
            return true;
        }
        from = start + 1;
    }
    false
}

pub fn status_name(s: fmi2Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        _ => "fmi2Pending/unknown",
    }
}

#[track_caller]
pub fn assert_status(got: fmi2Status, want: fmi2Status, what: &str) {
    assert_eq!(
        got,
        want,
        "{what}: got {}, want {}",
        status_name(got),
        status_name(want)
    );
}

// ---- one instance ------------------------------------------------------

/// An FMU instance, freed on drop.
pub struct Inst {
    pub c: fmi2Component,
    pub name: String,
    pub kind: fmi2Type,
}

pub fn cstr(s: &str) -> CString {
    CString::new(s).expect("no NUL")
}

/// fmi2Instantiate with the given raw arguments (NULL-able), the right callbacks.
pub fn instantiate_raw(
    name: Option<&str>,
    kind: fmi2Type,
    guid: Option<&str>,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let name = name.map(cstr);
    let guid = guid.map(cstr);
    let resources = cstr("file:///nonexistent/resources");
    unsafe {
        (api().fmi2Instantiate)(
            name.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            kind,
            guid.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            resources.as_ptr(),
            functions,
            0,
            logging_on as fmi2Boolean,
        )
    }
}

impl Inst {
    pub fn new(kind: fmi2Type, prefix: &str) -> Inst {
        Self::with_logging(kind, prefix, false)
    }

    pub fn with_logging(kind: fmi2Type, prefix: &str, logging_on: bool) -> Inst {
        let name = unique(prefix);
        let c = instantiate_raw(Some(&name), kind, Some(GUID), callbacks(), logging_on);
        assert!(
            !c.is_null(),
            "fmi2Instantiate({name}) returned NULL: {:?}",
            take_logs(&name)
        );
        Inst { c, name, kind }
    }

    pub fn logs(&self) -> Vec<Entry> {
        take_logs(&self.name)
    }

    pub fn clear_logs(&self) {
        take_logs(&self.name);
    }

    /// Asserts `status` is fmi2Error and that an error message of this
    /// instance names `function` and every variable in `vars`.
    #[track_caller]
    pub fn expect_error(&self, status: fmi2Status, function: &str, vars: &[&str]) {
        let logs = self.logs();
        assert_eq!(
            status,
            ERROR,
            "{function} ({vars:?}) on {}: got {}, want fmi2Error; log: {logs:#?}",
            self.name,
            status_name(status)
        );
        let found = logs.iter().any(|e| {
            e.level == log::Level::Error
                && e.message.contains(function)
                && vars.iter().all(|v| mentions(&e.message, v))
        });
        assert!(
            found,
            "no error message of {} naming {function} and {vars:?}; log: {logs:#?}",
            self.name
        );
    }

    /// Asserts fmi2OK, showing the log if not.
    #[track_caller]
    pub fn ok(&self, status: fmi2Status, what: &str) {
        if status != OK {
            panic!(
                "{what} on {}: got {}, want fmi2OK; log: {:#?}",
                self.name,
                status_name(status),
                self.logs()
            );
        }
    }

    // -- raw wrappers returning the status --

    pub fn setup_experiment(&self, tol: Option<f64>, t0: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            (api().fmi2SetupExperiment)(
                self.c,
                tol.is_some() as fmi2Boolean,
                tol.unwrap_or(0.0),
                t0,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (api().fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (api().fmi2ExitInitializationMode)(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (api().fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> fmi2Status {
        unsafe { (api().fmi2Reset)(self.c) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let owned: Vec<CString> = categories.iter().map(|s| cstr(s)).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        unsafe {
            (api().fmi2SetDebugLogging)(
                self.c,
                on as fmi2Boolean,
                ptrs.len(),
                if ptrs.is_empty() {
                    std::ptr::null()
                } else {
                    ptrs.as_ptr()
                },
            )
        }
    }

    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::from_bits(0x7ff8_dead_beef_0001); vrs.len()];
        let s = unsafe { (api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    /// Reads one Real, asserting fmi2OK.
    #[track_caller]
    pub fn real(&self, vr: u32) -> f64 {
        let (s, v) = self.get_reals(&[vr]);
        self.ok(s, &format!("fmi2GetReal({})", name(vr)));
        v[0]
    }
    #[track_caller]
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, v) = self.get_reals(vrs);
        self.ok(s, "fmi2GetReal");
        v
    }
    pub fn set_reals(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { (api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        self.set_reals(&[vr], &[value])
    }
    pub fn get_integers(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![-7777; vrs.len()];
        let s = unsafe { (api().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        unsafe { (api().fmi2SetInteger)(self.c, &vr, 1, &value) }
    }
    pub fn get_booleans(&self, vrs: &[u32]) -> (fmi2Status, Vec<i32>) {
        let mut v = vec![-7777; vrs.len()];
        let s = unsafe { (api().fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_boolean(&self, vr: u32, value: bool) -> fmi2Status {
        let v = value as fmi2Boolean;
        unsafe { (api().fmi2SetBoolean)(self.c, &vr, 1, &v) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (api().fmi2DoStep)(self.c, t, h, 1) }
    }

    // ME
    pub fn set_time(&self, t: f64) -> fmi2Status {
        unsafe { (api().fmi2SetTime)(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> fmi2Status {
        unsafe { (api().fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn get_states(&self) -> (fmi2Status, [f64; NX]) {
        let mut x = [f64::NAN; NX];
        let s = unsafe { (api().fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), NX) };
        (s, x)
    }
    pub fn get_derivatives(&self) -> (fmi2Status, [f64; NX]) {
        let mut x = [f64::NAN; NX];
        let s = unsafe { (api().fmi2GetDerivatives)(self.c, x.as_mut_ptr(), NX) };
        (s, x)
    }
    pub fn enter_event_mode(&self) -> fmi2Status {
        unsafe { (api().fmi2EnterEventMode)(self.c) }
    }
    pub fn enter_ct_mode(&self) -> fmi2Status {
        unsafe { (api().fmi2EnterContinuousTimeMode)(self.c) }
    }
    pub fn new_discrete_states(&self) -> (fmi2Status, fmi2EventInfo) {
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 7,
            terminateSimulation: 7,
            nominalsOfContinuousStatesChanged: 7,
            valuesOfContinuousStatesChanged: 7,
            nextEventTimeDefined: 7,
            nextEventTime: f64::NAN,
        };
        let s = unsafe { (api().fmi2NewDiscreteStates)(self.c, &mut info) };
        (s, info)
    }
    pub fn completed_integrator_step(&self) -> (fmi2Status, bool, bool) {
        let (mut enter, mut term) = (7, 7);
        let s = unsafe { (api().fmi2CompletedIntegratorStep)(self.c, 1, &mut enter, &mut term) };
        (s, enter != 0, term != 0)
    }

    // FMU state
    pub fn get_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2GetFMUstate)(self.c, s) }
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { (api().fmi2FreeFMUstate)(self.c, s) }
    }
    /// Serialises `s`, asserting fmi2OK.
    #[track_caller]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        let st = unsafe { (api().fmi2SerializedFMUstateSize)(self.c, s, &mut size) };
        self.ok(st, "fmi2SerializedFMUstateSize");
        assert!(size > 0);
        let mut buf = vec![0u8; size];
        let st = unsafe {
            (api().fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut fmi2Byte, size)
        };
        self.ok(st, "fmi2SerializeFMUstate");
        buf
    }
    pub fn deserialize(&self, bytes: &[u8], s: &mut fmi2FMUstate) -> fmi2Status {
        unsafe {
            (api().fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                s,
            )
        }
    }

    // -- composite steps --

    /// SetupExperiment(tol, 0), Enter- and ExitInitializationMode, asserting fmi2OK;
    /// for ME also the event-mode handshake into Continuous-Time Mode when `to_ct`.
    #[track_caller]
    pub fn initialize(&self, tol: Option<f64>) {
        self.ok(self.setup_experiment(tol, 0.0, None), "fmi2SetupExperiment");
        self.ok(self.enter_init(), "fmi2EnterInitializationMode");
        self.ok(self.exit_init(), "fmi2ExitInitializationMode");
    }

    /// ME: NewDiscreteStates until no more are needed, then Continuous-Time Mode.
    #[track_caller]
    pub fn event_iteration_to_ct(&self) {
        for _ in 0..10 {
            let (s, info) = self.new_discrete_states();
            self.ok(s, "fmi2NewDiscreteStates");
            assert_eq!(info.terminateSimulation, 0, "terminateSimulation");
            assert!(
                info.newDiscreteStatesNeeded == 0 || info.newDiscreteStatesNeeded == 1,
                "newDiscreteStatesNeeded not written"
            );
            assert!(info.nextEventTimeDefined == 0 || info.nextEventTimeDefined == 1);
            if info.newDiscreteStatesNeeded == 0 {
                self.ok(self.enter_ct_mode(), "fmi2EnterContinuousTimeMode");
                return;
            }
        }
        panic!("event iteration does not converge");
    }

    /// CS: DoStep from `t` in `n` steps of `h`, asserting fmi2OK; returns the end time.
    #[track_caller]
    pub fn steps(&self, mut t: f64, h: f64, n: usize) -> f64 {
        for _ in 0..n {
            let s = self.do_step(t, h);
            if s != OK {
                panic!(
                    "fmi2DoStep({t}, {h}) on {}: {}; log: {:#?}",
                    self.name,
                    status_name(s),
                    self.logs()
                );
            }
            t += h;
        }
        t
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (api().fmi2FreeInstance)(self.c) };
        take_logs(&self.name);
    }
}

/// The bit patterns of `v`, for bit-for-bit comparisons.
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

pub fn c_str(p: *const std::ffi::c_char) -> String {
    assert!(!p.is_null());
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

pub fn null<T>() -> *mut T {
    std::ptr::null_mut()
}

pub fn void_ptr<T>(p: &mut T) -> *mut c_void {
    p as *mut T as *mut c_void
}

// ---- additions for the reliability tests ----

// Serialised FMU-state bytes with the header's CRC-32 recomputed: shared
// with the other FMUs' tests (tests/common/fmu_state.rs).
pub use crate::fmu_state_bytes::reframe;
