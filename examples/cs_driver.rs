//! Co-Simulation timing driver for pack/bench: dlopens the FMU's binary and
//! runs fmi2DoStep loops through the C API, timing only the loop.
//!
//! Build:  cargo build --release --example cs_driver
//! Usage:  target/release/examples/cs_driver --lib DIR/binaries/linux64/USMContact.so \
//!             [--guid GUID | --md modelDescription.xml] [--repeats N]
//!             [--cases ideal,nonideal,averaged] [--stop 1.0] [--step 1e-3] [--tol RTOL]
//!
//! Output: one CSV line per case on stdout,
//! `case,stop_time,step,repeats,median_s,min_s,max_s,rtf_median,omega_R_end,M_R_end`
//! (rtf = simulated seconds per wall second, from the median wall time).
//!
//! It links only libloading and fmi-sys's types; the FMU itself is reached
//! through the symbols of the dlopened library, exactly as an importer does.
use std::ffi::{c_void, CString};
use std::time::Instant;

use fmi_sys::fmi2::*;
use libloading::Library;

/// Value references (0-based order of modelDescription.xml).
mod vr {
    pub const CONTACT_MODE: u32 = 12;
    pub const F_N: u32 = 14;
    pub const M_L: u32 = 15;
    pub const PHI_M: u32 = 18;
    pub const OMEGA_R: u32 = 27;
    pub const M_R: u32 = 29;
}

struct Api {
    _lib: Library,
    instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    free_instance: unsafe extern "C" fn(fmi2Component),
    setup_experiment: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    enter_init: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    exit_init: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
    ) -> fmi2Status,
    set_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
    ) -> fmi2Status,
    get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Real,
    ) -> fmi2Status,
    do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
}

/// Loads symbol `name` as the fmi-sys function-pointer type `T` (an `Option<fn>`).
unsafe fn sym<T: Copy>(lib: &Library, name: &str) -> T {
    let s: libloading::Symbol<T> = unsafe { lib.get(name.as_bytes()) }
        .unwrap_or_else(|e| panic!("symbol {name} not found: {e}"));
    *s
}

impl Api {
    fn load(path: &str) -> Api {
        // SAFETY: the FMU binary is a plain shared library without constructors
        // beyond Rust's std.
        let lib =
            unsafe { Library::new(path) }.unwrap_or_else(|e| panic!("cannot load {path}: {e}"));
        unsafe {
            let instantiate: fmi2InstantiateTYPE = sym(&lib, "fmi2Instantiate");
            let free_instance: fmi2FreeInstanceTYPE = sym(&lib, "fmi2FreeInstance");
            let setup_experiment: fmi2SetupExperimentTYPE = sym(&lib, "fmi2SetupExperiment");
            let enter_init: fmi2EnterInitializationModeTYPE =
                sym(&lib, "fmi2EnterInitializationMode");
            let exit_init: fmi2ExitInitializationModeTYPE = sym(&lib, "fmi2ExitInitializationMode");
            let terminate: fmi2TerminateTYPE = sym(&lib, "fmi2Terminate");
            let set_real: fmi2SetRealTYPE = sym(&lib, "fmi2SetReal");
            let set_integer: fmi2SetIntegerTYPE = sym(&lib, "fmi2SetInteger");
            let get_real: fmi2GetRealTYPE = sym(&lib, "fmi2GetReal");
            let do_step: fmi2DoStepTYPE = sym(&lib, "fmi2DoStep");
            Api {
                instantiate: instantiate.expect("fmi2Instantiate"),
                free_instance: free_instance.expect("fmi2FreeInstance"),
                setup_experiment: setup_experiment.expect("fmi2SetupExperiment"),
                enter_init: enter_init.expect("fmi2EnterInitializationMode"),
                exit_init: exit_init.expect("fmi2ExitInitializationMode"),
                terminate: terminate.expect("fmi2Terminate"),
                set_real: set_real.expect("fmi2SetReal"),
                set_integer: set_integer.expect("fmi2SetInteger"),
                get_real: get_real.expect("fmi2GetReal"),
                do_step: do_step.expect("fmi2DoStep"),
                _lib: lib,
            }
        }
    }
}

#[derive(Clone, Copy)]
struct Case {
    name: &'static str,
    phi_m_deg: f64,
    contact_mode: i32,
}

const CASES: [Case; 3] = [
    Case {
        name: "ideal",
        phi_m_deg: -90.0,
        contact_mode: 1,
    },
    Case {
        name: "nonideal",
        phi_m_deg: -60.0,
        contact_mode: 1,
    },
    Case {
        name: "averaged",
        phi_m_deg: -60.0,
        contact_mode: 2,
    },
];

fn ok(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2Status_fmi2OK, "{what} returned status {status}");
}

/// One run: instantiate, set up, initialise, then the timed DoStep loop.
/// Returns (wall seconds of the loop, ω_R and M_R at the end).
fn run(
    api: &Api,
    guid: &CString,
    case: Case,
    stop: f64,
    step: f64,
    tol: Option<f64>,
) -> (f64, f64, f64) {
    let name = CString::new("bench").unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    unsafe {
        let c = (api.instantiate)(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(
            !c.is_null(),
            "fmi2Instantiate returned NULL (GUID mismatch?)"
        );
        ok(
            (api.set_integer)(c, &vr::CONTACT_MODE, 1, &case.contact_mode),
            "fmi2SetInteger(contact_mode)",
        );
        let vrs = [vr::F_N, vr::M_L, vr::PHI_M];
        let vals = [400.0, 0.5, case.phi_m_deg.to_radians()];
        ok(
            (api.set_real)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()),
            "fmi2SetReal(inputs)",
        );
        // --tol: the tolerance an importer gives (pack/bench passes the
        // DefaultExperiment's, as fmpy does); none: the FMU's own default.
        let (tol_defined, tol_value) = match tol {
            Some(t) => (1, t),
            None => (0, 0.0),
        };
        ok(
            (api.setup_experiment)(c, tol_defined, tol_value, 0.0, 1, stop),
            "fmi2SetupExperiment",
        );
        ok((api.enter_init)(c), "fmi2EnterInitializationMode");
        ok((api.exit_init)(c), "fmi2ExitInitializationMode");
        let n = (stop / step).round() as u64;
        let t_start = Instant::now();
        for i in 0..n {
            let t = i as f64 * step;
            let s = (api.do_step)(c, t, step, 1);
            if s != fmi2Status_fmi2OK {
                panic!("fmi2DoStep at t = {t} returned {s}");
            }
        }
        let wall = t_start.elapsed().as_secs_f64();
        let out_vr = [vr::OMEGA_R, vr::M_R];
        let mut out = [0.0; 2];
        ok(
            (api.get_real)(c, out_vr.as_ptr(), 2, out.as_mut_ptr()),
            "fmi2GetReal",
        );
        (api.terminate)(c);
        (api.free_instance)(c);
        (wall, out[0], out[1])
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// The guid attribute of modelDescription.xml (the driver does not link the
/// crate, so that only the dlopened binary's symbols are ever called).
fn guid_of(md: &str) -> String {
    let xml = std::fs::read_to_string(md).unwrap_or_else(|e| panic!("cannot read {md}: {e}"));
    let start = xml
        .find("guid=\"")
        .expect("no guid in modelDescription.xml")
        + 6;
    let len = xml[start..].find('"').expect("unterminated guid");
    xml[start..start + len].to_string()
}

fn main() {
    let mut lib = String::from("target/release/libusm_contact.so");
    let mut guid = String::new();
    let mut md = String::from("modelDescription.xml");
    let mut repeats = 5usize;
    let mut cases = String::from("ideal,nonideal,averaged");
    let mut stop = 1.0f64;
    let mut step = 1e-3f64;
    let mut tol: Option<f64> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--lib" => lib = val(),
            "--guid" => guid = val(),
            "--md" => md = val(),
            "--repeats" => repeats = val().parse().expect("--repeats N"),
            "--cases" => cases = val(),
            "--stop" => stop = val().parse().expect("--stop SECONDS"),
            "--step" => step = val().parse().expect("--step SECONDS"),
            "--tol" => tol = Some(val().parse().expect("--tol RTOL")),
            "-h" | "--help" => {
                eprintln!("usage: cs_driver [--lib PATH] [--guid GUID | --md modelDescription.xml] [--repeats N] [--cases ideal,nonideal,averaged] [--stop S] [--step S] [--tol RTOL]");
                return;
            }
            other => panic!("unknown argument {other}"),
        }
    }
    if guid.is_empty() {
        guid = guid_of(&md);
    }
    let api = Api::load(&lib);
    let guid = CString::new(guid).unwrap();
    println!("case,stop_time,step,repeats,median_s,min_s,max_s,rtf_median,omega_R_end,M_R_end");
    for name in cases.split(',').filter(|s| !s.is_empty()) {
        let case = *CASES
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("unknown case {name}"));
        let mut walls = Vec::with_capacity(repeats);
        let mut last = (0.0, 0.0);
        for _ in 0..repeats.max(1) {
            let (w, om, m) = run(&api, &guid, case, stop, step, tol);
            walls.push(w);
            last = (om, m);
        }
        let min = walls.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = walls.iter().cloned().fold(0.0, f64::max);
        let med = median(&mut walls);
        println!(
            "{},{},{},{},{:.6},{:.6},{:.6},{:.3},{:.6},{:.6}",
            case.name,
            stop,
            step,
            walls.len(),
            med,
            min,
            max,
            stop / med,
            last.0,
            last.1
        );
    }
}
