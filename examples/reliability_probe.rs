//! The hostile single calls of docs/reliability.md, timed, through the C
//! API of any build of the FMU's binary (so the same probe measures before
//! and after a change): one case per run, one line on stdout,
//! `case,status,wall_s,last_successful_time`.
//!
//! Build:  cargo build --release --example reliability_probe
//! Usage:  target/release/examples/reliability_probe LIB CASE
//! Cases:  fs_max     f_s = 1e6 Hz (the maximum), phi_m = -60 deg, DoStep(0, 1 s)
//!         fs_1e12    f_s = 1e12 Hz (refused since f_s has a maximum), DoStep(0, 1 ms)
//!         fs_rated   f_s = 45 kHz, phi_m = -60 deg, DoStep(0, 1 s)
//!         averaged   period-averaged contact, phi_m = -60 deg, DoStep(0, 1e6 s)
//!         stiff_lock v_lock = 1e-9 m/s, J = 1e-10 kg m2 (the minima), M_L = 1 N m, DoStep(0, 1 s)
//!         tol_tiny   tolerance 1e-13 (the smallest the solver takes), phi_m = -60 deg, DoStep(0, 10 ms)
//!
//! Performance is not asserted here: this is a measurement for the README.
use std::ffi::{c_void, CString};
use std::time::Instant;

use fmi_sys::fmi2::*;
use libloading::Library;

#[path = "../tests/common/fmi_api.rs"]
mod fmi_api;
use fmi_api::Api;
use usm_contact::model::vars::Var;

/// Parameter and input settings, the tolerance, and the step of one case.
struct Case {
    reals: &'static [(Var, f64)],
    contact_mode: i32,
    tol: Option<f64>,
    h: f64,
}

fn case(name: &str) -> Case {
    const PHI: f64 = -std::f64::consts::FRAC_PI_3;
    let c = |reals, contact_mode, tol, h| Case {
        reals,
        contact_mode,
        tol,
        h,
    };
    match name {
        "fs_max" => c(&[(Var::f_s, 1e6), (Var::phi_m, PHI)], 1, None, 1.0),
        "fs_1e12" => c(&[(Var::f_s, 1e12), (Var::phi_m, PHI)], 1, None, 1e-3),
        "fs_rated" => c(&[(Var::phi_m, PHI)], 1, None, 1.0),
        "averaged" => c(&[(Var::phi_m, PHI)], 2, None, 1e6),
        "stiff_lock" => c(
            &[(Var::v_lock, 1e-9), (Var::J, 1e-10), (Var::M_L, 1.0)],
            1,
            None,
            1.0,
        ),
        "tol_tiny" => c(&[(Var::phi_m, PHI)], 1, Some(1e-13), 1e-2),
        other => panic!("unknown case {other}"),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (path, name) = match args.as_slice() {
        [_, p, n] => (p.as_str(), n.as_str()),
        _ => panic!("usage: reliability_probe LIB CASE"),
    };
    // SAFETY: an FMU binary: a plain shared library exporting FMI 2.0.
    let lib = unsafe { Library::new(path) }.unwrap_or_else(|e| panic!("{path}: {e}"));
    let api = unsafe { Api::load(&lib) };
    let k = case(name);
    let guid = CString::new(usm_contact::model::vars::GUID).unwrap_or_default();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    unsafe {
        let c = (api.fmi2Instantiate)(
            c"probe".as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null(), "fmi2Instantiate returned NULL");
        let mut setup = 0;
        for &(v, x) in k.reals {
            setup = setup.max((api.fmi2SetReal)(c, &(v as u32), 1, &x));
        }
        let cm = Var::contact_mode as u32;
        setup = setup.max((api.fmi2SetInteger)(c, &cm, 1, &k.contact_mode));
        let (td, tol) = (k.tol.is_some(), k.tol.unwrap_or(0.0));
        setup = setup.max((api.fmi2SetupExperiment)(c, td.into(), tol, 0.0, 0, 0.0));
        setup = setup.max((api.fmi2EnterInitializationMode)(c));
        setup = setup.max((api.fmi2ExitInitializationMode)(c));
        if setup != fmi2Status_fmi2OK {
            println!("{name},setup refused ({setup}),0,0");
            return;
        }
        let t = Instant::now();
        let s = (api.fmi2DoStep)(c, 0.0, k.h, 1);
        let wall = t.elapsed().as_secs_f64();
        let mut last = f64::NAN;
        (api.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last);
        println!("{name},{s},{wall:.4},{last:e}");
        (api.fmi2FreeInstance)(c);
    }
}
