//! The shell's behaviour with a model's data, as one compact loop over
//! cases for any FMU on `fmi2_shell` (run on USMContact by
//! tests/shell_cases.rs and on USMStator by stator/tests/shell_cases.rs),
//! through the exported C functions ([`Api`]): what tests/fmi_abi checks
//! of USMContact in detail, here for every variable of the generated table:
//! - fmi2Instantiate: wrong, NULL GUID; NULL, empty name; NULL callbacks;
//!   unknown fmuType -> NULL; both interfaces instantiate;
//! - a NULL component -> fmi2Error from every function that takes one;
//! - NULL arrays with nvr > 0, unknown value references -> fmi2Error;
//! - every variable reads with its own type only (Initialization Mode);
//! - hostile values for every parameter and input: NaN, ±Inf, one step
//!   beyond min or max -> fmi2Error; the start value -> fmi2OK;
//! - FMU state bytes: the FMU's own bytes accepted and continued bit for
//!   bit; truncated, garbage, bit-flipped bytes, another GUID or version
//!   (with a correct checksum) refused.
#![allow(dead_code)]

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi2_shell::{Causality, ModelDescription, VarInfo, VarType};
use fmi_sys::fmi2::*;

use crate::fmi_api::Api;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The FMU under test and the cases that failed.
pub struct Cases<'a> {
    api: &'a Api,
    desc: &'static ModelDescription,
    cb: Box<fmi2CallbackFunctions>,
    pub checked: usize,
    pub failed: Vec<String>,
}

impl<'a> Cases<'a> {
    pub fn new(api: &'a Api, desc: &'static ModelDescription) -> Self {
        let cb = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        });
        Cases {
            api,
            desc,
            cb,
            checked: 0,
            failed: Vec::new(),
        }
    }

    /// Runs every case; panics with the list of those that failed.
    pub fn run_all(mut self) -> usize {
        self.instantiate();
        self.null_component();
        self.null_arrays_and_unknown_references();
        self.types();
        self.hostile_values();
        self.fmu_state_bytes();
        assert!(
            self.failed.is_empty(),
            "{}: {} of {} cases failed:\n  {}",
            self.desc.model_name,
            self.failed.len(),
            self.checked,
            self.failed.join("\n  ")
        );
        self.checked
    }

    fn expect(&mut self, case: impl AsRef<str>, got: fmi2Status, want: fmi2Status) {
        self.checked += 1;
        if got != want {
            self.failed
                .push(format!("{}: status {got}, expected {want}", case.as_ref()));
        }
    }

    fn guid(&self) -> CString {
        CString::new(self.desc.guid).expect("GUID")
    }

    /// fmi2Instantiate with the given pieces (NULL where `None`).
    fn raw_instance(
        &self,
        name: Option<&CString>,
        kind: fmi2Type,
        guid: Option<&CString>,
        cb: bool,
    ) -> fmi2Component {
        let p = |s: Option<&CString>| s.map_or(null(), |s| s.as_ptr());
        let cb: *const fmi2CallbackFunctions = if cb { &*self.cb } else { null() };
        // SAFETY: valid strings or NULL (which the FMU must refuse).
        unsafe { (self.api.fmi2Instantiate)(p(name), kind, p(guid), c"".as_ptr(), cb, 0, 0) }
    }

    fn instance(&self, kind: fmi2Type) -> fmi2Component {
        let c = self.raw_instance(
            Some(&CString::from(c"cases")),
            kind,
            Some(&self.guid()),
            true,
        );
        assert!(
            !c.is_null(),
            "{}: fmi2Instantiate failed",
            self.desc.model_name
        );
        c
    }

    fn free(&self, c: fmi2Component) {
        // SAFETY: an instance of ours.
        unsafe { (self.api.fmi2FreeInstance)(c) }
    }

    /// A Co-Simulation instance in Initialization Mode.
    fn in_init(&mut self) -> fmi2Component {
        let c = self.instance(fmi2Type_fmi2CoSimulation);
        // SAFETY: our live instance.
        let s = unsafe { (self.api.fmi2EnterInitializationMode)(c) };
        self.expect("fmi2EnterInitializationMode", s, OK);
        c
    }

    fn instantiate(&mut self) {
        let (name, guid) = (CString::from(c"cases"), self.guid());
        let other = CString::from(c"{00000000-0000-0000-0000-000000000000}");
        let empty = CString::from(c"");
        let cs = fmi2Type_fmi2CoSimulation;
        // (what, instance name, type, GUID, with callbacks)
        type Refused<'a> = (
            &'a str,
            Option<&'a CString>,
            fmi2Type,
            Option<&'a CString>,
            bool,
        );
        let refused: [Refused; 6] = [
            ("wrong GUID", Some(&name), cs, Some(&other), true),
            ("NULL GUID", Some(&name), cs, None, true),
            ("NULL name", None, cs, Some(&guid), true),
            ("empty name", Some(&empty), cs, Some(&guid), true),
            ("NULL callbacks", Some(&name), cs, Some(&guid), false),
            ("fmuType 7", Some(&name), 7, Some(&guid), true),
        ];
        for (case, n, kind, g, cb) in refused {
            let c = self.raw_instance(n, kind, g, cb);
            self.checked += 1;
            if !c.is_null() {
                self.failed
                    .push(format!("fmi2Instantiate with {case} returned an instance"));
                self.free(c);
            }
        }
        for kind in [fmi2Type_fmi2ModelExchange, cs] {
            let c = self.instance(kind);
            self.checked += 1;
            self.free(c);
        }
    }

    fn null_component(&mut self) {
        let calls = crate::fmi_api::call_all(self.api, null_mut(), 0, self.desc.n_states);
        for (f, s) in calls {
            self.expect(format!("{f}(NULL component)"), s, ERROR);
        }
    }

    fn null_arrays_and_unknown_references(&mut self) {
        let (a, n) = (self.api, self.desc.variables.len() as u32);
        let c = self.in_init();
        let vr = 0u32;
        // SAFETY (every call): our instance; the NULL arrays have nvr = 1,
        // which the FMU must refuse before it reads them.
        let nulls = unsafe {
            [
                (
                    "fmi2GetReal(vr NULL)",
                    (a.fmi2GetReal)(c, null(), 1, &mut 0.0),
                ),
                (
                    "fmi2GetReal(value NULL)",
                    (a.fmi2GetReal)(c, &vr, 1, null_mut()),
                ),
                (
                    "fmi2SetReal(value NULL)",
                    (a.fmi2SetReal)(c, &vr, 1, null()),
                ),
                (
                    "fmi2GetInteger(value NULL)",
                    (a.fmi2GetInteger)(c, &vr, 1, null_mut()),
                ),
                (
                    "fmi2SetBoolean(value NULL)",
                    (a.fmi2SetBoolean)(c, &vr, 1, null()),
                ),
                (
                    "fmi2GetString(value NULL)",
                    (a.fmi2GetString)(c, &vr, 1, null_mut()),
                ),
            ]
        };
        for (case, s) in nulls {
            self.expect(case, s, ERROR);
            // SAFETY: our instance; back to Initialization Mode.
            unsafe {
                (a.fmi2Reset)(c);
                (a.fmi2EnterInitializationMode)(c);
            }
        }
        for bad in [n, n + 1, 9999, u32::MAX] {
            // SAFETY: one-element arrays.
            let s = unsafe { (a.fmi2GetReal)(c, &bad, 1, &mut 0.0) };
            self.expect(format!("fmi2GetReal(vr {bad})"), s, ERROR);
            // SAFETY: our instance; back to Initialization Mode.
            unsafe {
                (a.fmi2Reset)(c);
                (a.fmi2EnterInitializationMode)(c);
            }
        }
        self.free(c);
    }

    /// Reads `vr` with the getter of type `ty` (Real, Integer, Boolean).
    fn get_as(&self, c: fmi2Component, vr: u32, ty: VarType) -> fmi2Status {
        let a = self.api;
        let (mut r, mut i) = (0.0, 0);
        // SAFETY: one-element arrays.
        unsafe {
            match ty {
                VarType::Real => (a.fmi2GetReal)(c, &vr, 1, &mut r),
                VarType::Boolean => (a.fmi2GetBoolean)(c, &vr, 1, &mut i),
                _ => (a.fmi2GetInteger)(c, &vr, 1, &mut i),
            }
        }
    }

    fn types(&mut self) {
        let c = self.in_init();
        for (vr, info) in self.desc.variables.iter().enumerate() {
            let own = match info.ty {
                VarType::Enumeration => VarType::Integer,
                t => t,
            };
            for ty in [VarType::Real, VarType::Integer, VarType::Boolean] {
                let want = if ty == own { OK } else { ERROR };
                let s = self.get_as(c, vr as u32, ty);
                self.expect(format!("{} read as {ty:?}", info.name), s, want);
                if s == ERROR {
                    // SAFETY: our instance; back to Initialization Mode.
                    unsafe {
                        (self.api.fmi2Reset)(c);
                        (self.api.fmi2EnterInitializationMode)(c);
                    }
                }
            }
        }
        self.free(c);
    }

    /// Sets `vr` of type `ty` to `x` in a fresh Instantiated instance.
    fn set_fresh(&self, vr: u32, ty: VarType, x: f64) -> fmi2Status {
        let c = self.instance(fmi2Type_fmi2CoSimulation);
        // SAFETY: one-element arrays.
        let s = unsafe {
            match ty {
                VarType::Real => (self.api.fmi2SetReal)(c, &vr, 1, &x),
                VarType::Boolean => (self.api.fmi2SetBoolean)(c, &vr, 1, &(x as i32)),
                _ => (self.api.fmi2SetInteger)(c, &vr, 1, &(x as i32)),
            }
        };
        self.free(c);
        s
    }

    fn hostile_values(&mut self) {
        let settable = |i: &VarInfo| matches!(i.causality, Causality::Parameter | Causality::Input);
        for (vr, info) in self
            .desc
            .variables
            .iter()
            .enumerate()
            .filter(|(_, i)| settable(i))
        {
            let (vr, name) = (vr as u32, info.name);
            if let Some(start) = info.start {
                let s = self.set_fresh(vr, info.ty, start);
                self.expect(format!("{name} = start {start}"), s, OK);
            }
            let mut hostile: Vec<f64> = Vec::new();
            match info.ty {
                VarType::Real => {
                    hostile.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
                    let below = |m: f64| m - m.abs().max(1.0) * 1e-9;
                    hostile.extend(info.min.map(below));
                    hostile.extend(info.max.map(|m| -below(-m)));
                }
                VarType::Integer | VarType::Enumeration => {
                    let lo = info.min.filter(|&m| m > f64::from(i32::MIN));
                    hostile.extend(lo.map(|m| m - 1.0));
                    let hi = info.max.filter(|&m| m < f64::from(i32::MAX));
                    hostile.extend(hi.map(|m| m + 1.0));
                }
                _ => {}
            }
            for x in hostile {
                let s = self.set_fresh(vr, info.ty, x);
                self.expect(format!("{name} = {x:e}"), s, ERROR);
            }
        }
    }

    fn serialise(&self, c: fmi2Component) -> Vec<u8> {
        let a = self.api;
        let (mut st, mut size): (fmi2FMUstate, usize) = (null_mut(), 0);
        // SAFETY: our instance, a slot and a size of ours, a buffer of size bytes.
        unsafe {
            assert_eq!((a.fmi2GetFMUstate)(c, &mut st), OK);
            assert_eq!((a.fmi2SerializedFMUstateSize)(c, st, &mut size), OK);
            let mut buf = vec![0u8; size];
            let s = (a.fmi2SerializeFMUstate)(c, st, buf.as_mut_ptr() as *mut fmi2Byte, size);
            assert_eq!(s, OK);
            assert_eq!((a.fmi2FreeFMUstate)(c, &mut st), OK);
            buf
        }
    }

    /// fmi2DeSerializeFMUstate of `bytes`, then fmi2SetFMUstate if accepted;
    /// the first refusal's status (or fmi2OK).
    fn load(&self, c: fmi2Component, bytes: &[u8]) -> fmi2Status {
        let a = self.api;
        let mut st: fmi2FMUstate = null_mut();
        // SAFETY: bytes.len() readable bytes, a slot of ours.
        unsafe {
            let p = bytes.as_ptr() as *const fmi2Byte;
            let s = (a.fmi2DeSerializeFMUstate)(c, p, bytes.len(), &mut st);
            if s != OK {
                return s;
            }
            let s = (a.fmi2SetFMUstate)(c, st);
            (a.fmi2FreeFMUstate)(c, &mut st);
            s
        }
    }

    /// Steps a Co-Simulation instance and reads every Real, as bits.
    fn step_and_read(&self, c: fmi2Component, t: f64) -> Vec<u64> {
        let reals: Vec<u32> = (0..self.desc.variables.len() as u32)
            .filter(|&v| self.desc.variables[v as usize].ty == VarType::Real)
            .collect();
        let mut out = vec![0.0; reals.len()];
        // SAFETY: our instance, arrays of reals.len() elements.
        unsafe {
            assert_eq!((self.api.fmi2DoStep)(c, t, 1e-4, 1), OK);
            let s = (self.api.fmi2GetReal)(c, reals.as_ptr(), reals.len(), out.as_mut_ptr());
            assert_eq!(s, OK);
        }
        out.iter().map(|x| x.to_bits()).collect()
    }

    fn fmu_state_bytes(&mut self) {
        let c = self.in_init();
        // SAFETY: our instance.
        unsafe { assert_eq!((self.api.fmi2ExitInitializationMode)(c), OK) };
        self.step_and_read(c, 0.0);
        let bytes = self.serialise(c);
        let ahead = self.step_and_read(c, 1e-4);
        // Back to the saved state: the same step gives the same values.
        let s = self.load(c, &bytes);
        self.expect("its own serialised state", s, OK);
        self.checked += 1;
        if s == OK && self.step_and_read(c, 1e-4) != ahead {
            self.failed
                .push("the restored state did not continue bit for bit".into());
        }
        let (nl, text) = split(&bytes);
        let frame = |payload: &str| {
            let mut b = format!(
                "fmi2_shell FMU state crc32={:08x}\n",
                fmi2_shell::instance::crc32(payload.as_bytes())
            )
            .into_bytes();
            b.extend_from_slice(payload.as_bytes());
            b
        };
        let mut garbage: Vec<(String, Vec<u8>)> = vec![
            ("no bytes".into(), vec![]),
            ("zeros".into(), vec![0; bytes.len()]),
            ("the header only".into(), bytes[..=nl].to_vec()),
            (
                "another GUID".into(),
                frame(&text.replace(self.desc.guid, "{0}")),
            ),
            ("not JSON".into(), frame("{\"x\":")),
            ("an empty object".into(), frame("{}")),
        ];
        for len in [1, nl, nl + 2, bytes.len() / 2, bytes.len() - 1] {
            garbage.push((format!("truncated to {len} bytes"), bytes[..len].to_vec()));
        }
        for bit in [
            0,
            8 * nl + 3,
            8 * (nl + 1) + 1,
            4 * bytes.len(),
            8 * bytes.len() - 1,
        ] {
            let mut b = bytes.clone();
            b[bit / 8] ^= 1 << (bit % 8);
            garbage.push((format!("bit {bit} flipped"), b));
        }
        let v = text.find("\"version\":").expect("a version field");
        let edited = format!(
            "{}\"version\":999,{}",
            &text[..v],
            after_number(&text[v + 10..])
        );
        garbage.push(("version 999".into(), frame(&edited)));
        for (case, b) in garbage {
            let s = self.load(c, &b);
            self.expect(format!("FMU state bytes: {case}"), s, ERROR);
            // SAFETY: our instance, to leave Error mode for the next case.
            unsafe { (self.api.fmi2Reset)(c) };
            let s = self.load(c, &bytes);
            self.expect(format!("its own state again after {case}"), s, OK);
        }
        self.free(c);
    }
}

/// The header's end and the JSON payload of serialised bytes.
fn split(bytes: &[u8]) -> (usize, String) {
    let nl = bytes
        .iter()
        .position(|&b| b == b'\n')
        .expect("a header line");
    (nl, String::from_utf8_lossy(&bytes[nl + 1..]).into_owned())
}

/// `text` after its leading number and the comma that follows it.
fn after_number(text: &str) -> &str {
    let end = text.find(',').map_or(text.len(), |k| k + 1);
    &text[end..]
}
