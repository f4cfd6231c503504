//! USMDrive through its exported FMI 2.0 functions (the crate linked into
//! the test binary, as the other FMUs' tests do): a small safe importer,
//! with the FMU's log messages captured through the `log` crate.
#![allow(dead_code)]

#[path = "../../../tests/common/fmi_api.rs"]
pub mod fmi_api;

use fmi2_shell::fmi2::*;
use fmi_api::{linked_api, Api};
use std::ffi::CString;
use std::ptr::null_mut;
use std::sync::{Mutex, Once};
use usm_drive::model::vars::DESCRIPTION;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

pub fn api() -> Api {
    use usm_drive::fmi;
    fmi2_shell::fmi2_functions!(linked_api)
}

/// The value reference of `name`.
pub fn vr(name: &str) -> u32 {
    DESCRIPTION
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// The messages the FMUs logged, by instance name.
static LOGS: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());
struct Capture;
impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        let e = (r.target().to_string(), r.args().to_string());
        LOGS.lock().unwrap_or_else(|p| p.into_inner()).push(e);
    }
    fn flush(&self) {}
}
static CAPTURE: Capture = Capture;
static INIT: Once = Once::new();

/// The messages of instance `name` so far.
pub fn messages(name: &str) -> Vec<String> {
    let logs = LOGS.lock().unwrap_or_else(|p| p.into_inner());
    logs.iter()
        .filter(|(t, _)| t.contains(name))
        .map(|(_, m)| m.clone())
        .collect()
}

/// One instance of USMDrive.
pub struct Fmu {
    pub api: Api,
    pub c: fmi2Component,
    pub name: String,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// Instantiates (`me`: Model Exchange) with logging on.
    pub fn new(name: &str, me: bool) -> Fmu {
        INIT.call_once(|| {
            let _ = log::set_logger(&CAPTURE);
            log::set_max_level(log::LevelFilter::Trace);
        });
        let api = api();
        let cb = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        });
        let (n, g) = (
            CString::new(name).unwrap(),
            CString::new(usm_drive::model::vars::GUID).unwrap(),
        );
        let ty = if me {
            fmi2Type_fmi2ModelExchange
        } else {
            fmi2Type_fmi2CoSimulation
        };
        let c =
            unsafe { (api.fmi2Instantiate)(n.as_ptr(), ty, g.as_ptr(), c"".as_ptr(), &*cb, 0, 1) };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        Fmu {
            api,
            c,
            name: name.into(),
            _cb: cb,
        }
    }

    pub fn setup(&self, tol: Option<f64>) -> fmi2Status {
        let (on, t) = (tol.is_some() as i32, tol.unwrap_or(0.0));
        unsafe { (self.api.fmi2SetupExperiment)(self.c, on, t, 0.0, 0, 0.0) }
    }

    pub fn set(&self, name: &str, v: f64) -> fmi2Status {
        let vr = [vr(name)];
        if DESCRIPTION.variables[vr[0] as usize].ty == fmi2_shell::VarType::Integer {
            return unsafe { (self.api.fmi2SetInteger)(self.c, vr.as_ptr(), 1, &(v as i32)) };
        }
        unsafe { (self.api.fmi2SetReal)(self.c, vr.as_ptr(), 1, &v) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let (vr, mut v) = ([vr(name)], 0.0);
        assert_eq!(
            unsafe { (self.api.fmi2GetReal)(self.c, vr.as_ptr(), 1, &mut v) },
            OK,
            "get {name}"
        );
        v
    }

    /// Setup, the given start values, initialisation.
    pub fn init(&self, tol: Option<f64>, start: &[(&str, f64)]) {
        assert_eq!(self.setup(tol), OK);
        for (n, v) in start {
            assert_eq!(self.set(n, *v), OK, "set {n}");
        }
        unsafe {
            let enter = (self.api.fmi2EnterInitializationMode)(self.c);
            assert_eq!(enter, OK, "{:?}", messages(&self.name));
            let exit = (self.api.fmi2ExitInitializationMode)(self.c);
            assert_eq!(exit, OK, "{:?}", messages(&self.name));
        }
    }

    /// Model Exchange after initialisation: the event iteration, then
    /// Continuous-Time Mode.
    pub fn continuous_time(&self) {
        let mut info = fmi2EventInfo::default();
        unsafe {
            assert_eq!((self.api.fmi2NewDiscreteStates)(self.c, &mut info), OK);
            assert_eq!((self.api.fmi2EnterContinuousTimeMode)(self.c), OK);
        }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, 1) }
    }

    /// The states, read by value reference (fmi2GetContinuousStates is
    /// Model Exchange's only).
    pub fn states(&self) -> Vec<f64> {
        use usm_drive::model::vars::STATES;
        let vrs: Vec<u32> = STATES.iter().map(|v| v.vr()).collect();
        let mut x = vec![0.0; vrs.len()];
        let s = unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
        assert_eq!(s, OK);
        x
    }

    pub fn set_states(&self, x: &[f64]) {
        assert_eq!(
            unsafe { (self.api.fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) },
            OK
        );
    }

    pub fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![0.0; usm_drive::model::vars::N_STATES];
        assert_eq!(
            unsafe { (self.api.fmi2GetDerivatives)(self.c, dx.as_mut_ptr(), dx.len()) },
            OK
        );
        dx
    }

    /// fmi2GetDirectionalDerivative of `unknowns` along `known` · `dv`.
    pub fn directional(
        &self,
        unknowns: &[u32],
        known: &[u32],
        dv: &[f64],
    ) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; unknowns.len()];
        let s = unsafe {
            (self.api.fmi2GetDirectionalDerivative)(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                known.as_ptr(),
                known.len(),
                dv.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// The serialised FMU state.
    pub fn serialize(&self) -> Vec<u8> {
        let mut st: fmi2FMUstate = null_mut();
        let mut size = 0;
        unsafe {
            assert_eq!((self.api.fmi2GetFMUstate)(self.c, &mut st), OK);
            assert_eq!(
                (self.api.fmi2SerializedFMUstateSize)(self.c, st, &mut size),
                OK
            );
            let mut b = vec![0 as fmi2Byte; size];
            assert_eq!(
                (self.api.fmi2SerializeFMUstate)(self.c, st, b.as_mut_ptr(), size),
                OK
            );
            assert_eq!((self.api.fmi2FreeFMUstate)(self.c, &mut st), OK);
            b.iter().map(|&x| x as u8).collect()
        }
    }

    /// Restores a serialised FMU state.
    pub fn deserialize(&self, bytes: &[u8]) -> fmi2Status {
        let b: Vec<fmi2Byte> = bytes.iter().map(|&x| x as fmi2Byte).collect();
        let mut st: fmi2FMUstate = null_mut();
        unsafe {
            let s = (self.api.fmi2DeSerializeFMUstate)(self.c, b.as_ptr(), b.len(), &mut st);
            if s != OK {
                return s;
            }
            let r = (self.api.fmi2SetFMUstate)(self.c, st);
            (self.api.fmi2FreeFMUstate)(self.c, &mut st);
            r
        }
    }

    /// The states of the chosen formulation in the physics' order.
    pub fn physics_x(&self, f: usm_drive::Formulation) -> [f64; usm_drive::N] {
        let x = self.states();
        state_map(f).map(|k| x[k])
    }
}

/// The FMU state of each physics entry for formulation `f` (the generated
/// maps of drive/build.rs).
pub fn state_map(f: usm_drive::Formulation) -> &'static [usize; usm_drive::N] {
    use usm_drive::model::vars::{ENVELOPE, INSTANTANEOUS};
    match f {
        usm_drive::Formulation::Instantaneous => &INSTANTANEOUS.0,
        usm_drive::Formulation::Envelope => &ENVELOPE.0,
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) }
    }
}

/// The rated start-up (docs/drive.md, "USMDrive right at any step") as start
/// values (V_dc, f_s, F_N are the start values already).
pub const RATED: [(&str, f64); 2] = [("phase_shift", -std::f64::consts::FRAC_PI_2), ("M_L", 0.5)];
