//! The importer's side of the FMI 3.0 tests: one instance of the test
//! model, the FMU's log messages captured per instance.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub use fmi_sys::fmi3::*;

use crate::dahlquist::vars::GUID;
use crate::fmi;

pub const OK: fmi3Status = fmi3Status_fmi3OK;
pub const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
pub const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// (instance id, status, message) of every message.
static LOGS: Mutex<Vec<(usize, fmi3Status, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn capture(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    let mut logs = LOGS.lock().unwrap_or_else(|p| p.into_inner());
    logs.push((env as usize, status, text));
}

#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Kind {
    ME,
    CS,
}

/// An instance, freed on drop; its id is its instanceEnvironment.
pub struct Inst {
    pub c: fmi3Instance,
    pub id: usize,
    pub kind: Kind,
}

fn cstr(s: &str) -> CString {
    CString::new(s).expect("no NUL")
}

/// Instantiates with these arguments (NULL instance on refusal).
pub fn instantiate(kind: Kind, name: &str, token: &str, event_mode_used: bool) -> Inst {
    static NEXT: AtomicUsize = AtomicUsize::new(1);
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    let (name, token) = (cstr(name), cstr(token));
    let env = id as *mut c_void;
    let c = unsafe {
        match kind {
            Kind::ME => fmi::fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                true,
                env,
                Some(capture),
            ),
            Kind::CS => fmi::fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                true,
                event_mode_used,
                false,
                null(),
                0,
                env,
                Some(capture),
                None,
            ),
        }
    };
    Inst { c, id, kind }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi::fmi3FreeInstance(self.c) }
    }
}

impl Inst {
    pub fn new(kind: Kind) -> Inst {
        let i = instantiate(kind, "dahlquist", GUID, false);
        assert!(!i.c.is_null(), "{}", i.messages());
        i
    }

    /// The messages logged for this instance (and forgets them).
    pub fn messages(&self) -> String {
        let mut logs = LOGS.lock().unwrap_or_else(|p| p.into_inner());
        let (mine, rest): (Vec<_>, Vec<_>) = logs.drain(..).partition(|(id, _, _)| *id == self.id);
        *logs = rest;
        mine.into_iter()
            .map(|(_, _, m)| m)
            .collect::<Vec<_>>()
            .join("\n")
    }

    #[track_caller]
    pub fn ok(&self, status: fmi3Status, what: &str) {
        assert_eq!(status, OK, "{what}: {}", self.messages());
    }

    /// `status` is fmi3Error and the messages contain every word.
    #[track_caller]
    pub fn expect_error(&self, status: fmi3Status, words: &[&str]) {
        let m = self.messages();
        assert_eq!(status, ERROR, "{words:?}: {m}");
        for w in words {
            assert!(m.contains(w), "{w:?} not in {m:?}");
        }
    }

    pub fn enter_init(&self, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi::fmi3EnterInitializationMode(
                self.c,
                false,
                0.0,
                0.0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn exit_init(&self) -> fmi3Status {
        unsafe { fmi::fmi3ExitInitializationMode(self.c) }
    }

    #[track_caller]
    pub fn initialize(&self) {
        self.ok(self.enter_init(None), "enter");
        self.ok(self.exit_init(), "exit");
    }

    pub fn set(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        unsafe {
            fmi::fmi3SetFloat64(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    #[track_caller]
    pub fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe {
            fmi::fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        self.ok(s, "get");
        out
    }

    /// (status, lastSuccessfulTime) of a step.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            fmi::fmi3DoStep(
                self.c, t, h, false, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        if s == OK {
            assert!(
                !ev && !term && !early,
                "no events, termination or early return"
            );
        }
        (s, last)
    }

    /// The Jacobian's entries from directional derivatives with unit seeds.
    pub fn directional(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknowns.len()];
        let s = unsafe {
            fmi::fmi3GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (s, out)
    }

    pub fn adjoint(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; knowns.len()];
        let s = unsafe {
            fmi::fmi3GetAdjointDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (s, out)
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = null_mut();
        self.ok(unsafe { fmi::fmi3GetFMUState(self.c, &mut s) }, "get state");
        s
    }

    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        self.ok(
            unsafe { fmi::fmi3SerializedFMUStateSize(self.c, s, &mut n) },
            "size",
        );
        let mut bytes = vec![0u8; n];
        self.ok(
            unsafe { fmi::fmi3SerializeFMUState(self.c, s, bytes.as_mut_ptr(), n) },
            "serialize",
        );
        bytes
    }
}

pub fn name_ptr(s: &CString) -> *const c_char {
    s.as_ptr()
}
