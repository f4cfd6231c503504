//! Every Real parameter and input of USMStator in its range, and every
//! doStep bounded (docs/reliability.md, "Bounded doStep"; docs/stator.md,
//! "Ranges"): through the exported C functions (the crate linked into the test,
//! as `fuzz_sequences` does).
//!
//! - The extreme values that hung fmi2DoStep (stiffness 1e90, damping and
//!   resistances 1e100, capacitance 1e-100: nalgebra's scaling and
//!   squaring took 2^64 squarings of an infinite norm) are refused by
//!   fmi2SetReal with fmi2Error, naming the variable; a call never takes
//!   longer than [`MAX_CALL`] (each run in a thread with a timeout).
//! - The corners of the documented ranges: each parameter and input at each
//!   end with the others at their start values, all at their minima and all
//!   at their maxima, for both formulations and waveforms, Co-Simulation
//!   steps of 1e-4 s and 1e-3 s and one Model Exchange evaluation of the
//!   derivatives: each returns fmi2OK with every Real finite, or fmi2Discard
//!   with a message for the cases listed in [`EXPECTED_REFUSALS`].
//!
//! Its own test binary: one FMU crate per binary (the C names collide).
#![allow(non_upper_case_globals)]

#[path = "../../tests/common/corners.rs"]
mod corners;
#[path = "../../tests/common/fmi_api.rs"]
mod fmi_api;

use corners::Corner;
use fmi2_shell::fmi2::*;
use fmi2_shell::{Causality, VarType};
use fmi_api::{linked_api, Api};
use std::ffi::CString;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Mutex};
use std::time::Duration;
use usm_stator::model::vars::DESCRIPTION;

/// A hang detector, not a benchmark: the slowest corner call takes a few
/// milliseconds in a debug build.
const MAX_CALL: Duration = Duration::from_secs(20);

fn api() -> Api {
    use usm_stator::fmi;
    fmi2_shell::fmi2_functions!(linked_api)
}

fn vr(name: &str) -> u32 {
    DESCRIPTION
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

/// The messages the FMU logged, by instance name (fmi-sys's variadic C
/// handler formats them and hands them to the `log` crate).
static LOGS: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        let entry = (record.target().to_string(), record.args().to_string());
        LOGS.lock().unwrap_or_else(|p| p.into_inner()).push(entry);
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

fn init_logging() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        log::set_logger(&CAPTURE).expect("no other logger in this test binary");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// One instance with its importer-side log.
struct Inst {
    api: Api,
    c: fmi2Component,
    name: String,
    _cb: Box<fmi2CallbackFunctions>,
}

// SAFETY: an instance is used by one thread at a time (moved into the
// thread that runs it); the FMU has no thread-local state.
unsafe impl Send for Inst {}

impl Inst {
    fn new(kind: fmi2Type) -> Inst {
        static NEXT: AtomicUsize = AtomicUsize::new(0);
        init_logging();
        let api = api();
        let cb = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let name = format!("ranges{}", NEXT.fetch_add(1, Ordering::Relaxed));
        let cname = CString::new(name.clone()).expect("name");
        let guid = CString::new(DESCRIPTION.guid).expect("GUID");
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.fmi2Instantiate)(
                cname.as_ptr(),
                kind,
                guid.as_ptr(),
                c"".as_ptr(),
                &*cb,
                0,
                1,
            )
        };
        assert!(!c.is_null());
        Inst {
            api,
            c,
            name,
            _cb: cb,
        }
    }
    fn set(&self, name: &str, x: f64) -> fmi2Status {
        let r = vr(name);
        // SAFETY: our live instance, one-element arrays.
        unsafe { (self.api.fmi2SetReal)(self.c, &r, 1, &x) }
    }
    fn set_int(&self, name: &str, x: i32) -> fmi2Status {
        let r = vr(name);
        // SAFETY: as `set`.
        unsafe { (self.api.fmi2SetInteger)(self.c, &r, 1, &x) }
    }
    fn init(&self) -> fmi2Status {
        // SAFETY: our live instance.
        unsafe {
            let s = (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0);
            assert_eq!(s, fmi2Status_fmi2OK);
            let s = (self.api.fmi2EnterInitializationMode)(self.c);
            assert_eq!(s, fmi2Status_fmi2OK);
            (self.api.fmi2ExitInitializationMode)(self.c)
        }
    }
    fn reset(&self) -> fmi2Status {
        // SAFETY: our live instance.
        unsafe { (self.api.fmi2Reset)(self.c) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: our live instance.
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, 1) }
    }
    /// Every Real of the description (NaN where fmi2GetReal refuses one).
    fn reals(&self) -> Vec<(&'static str, f64)> {
        DESCRIPTION
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.ty == VarType::Real)
            .map(|(k, v)| {
                let (r, mut x) = (k as u32, f64::NAN);
                // SAFETY: our live instance, one-element arrays.
                let s = unsafe { (self.api.fmi2GetReal)(self.c, &r, 1, &mut x) };
                assert_eq!(s, fmi2Status_fmi2OK, "fmi2GetReal({})", v.name);
                (v.name, x)
            })
            .collect()
    }
    fn messages(&self) -> Vec<String> {
        let all = LOGS.lock().unwrap_or_else(|p| p.into_inner());
        all.iter()
            .filter(|(who, _)| *who == self.name)
            .map(|(_, m)| m.clone())
            .collect()
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: our live instance, freed once.
        unsafe { (self.api.fmi2FreeInstance)(self.c) };
    }
}

/// Runs `f` in a thread; fails the test if it takes longer than
/// [`MAX_CALL`] (the thread is then left behind, the process ends with the
/// test binary).
fn within_time<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(MAX_CALL) {
        Ok(x) => x,
        Err(mpsc::RecvTimeoutError::Timeout) => {
            panic!("{what}: no answer within {MAX_CALL:?} (a hang)")
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => panic!("{what}: the run panicked"),
    }
}

/// The extreme values that once hung fmi2DoStep (Co-Simulation, 1e-5 s step,
/// the rest at their start values): now refused when set, naming the
/// variable and its bound; and whatever is accepted steps in bounded time.
#[test]
fn the_values_that_hung_do_step_are_refused_when_set() {
    let cases = [
        ("k1", 1e90),
        ("k2", 1e300),
        ("d1", 1e100),
        ("R_s2", 1e100),
        ("R_L1", 1e100),
        ("C_p2", 1e-100),
        ("m1", 1e-300),
        ("L2", 1e-300),
        ("alpha1", 1e200),
    ];
    for (name, x) in cases {
        for formulation in [1, 2] {
            let what = format!("{name} = {x:e}, formulation {formulation}");
            let (set, step, msgs) = within_time(&what, move || {
                let i = Inst::new(fmi2Type_fmi2CoSimulation);
                assert_eq!(i.set_int("formulation", formulation), fmi2Status_fmi2OK);
                let set = i.set(name, x);
                if set != fmi2Status_fmi2OK {
                    // fmi2Error leaves the instance in its Error state
                    assert_eq!(i.reset(), fmi2Status_fmi2OK);
                }
                assert_eq!(i.init(), fmi2Status_fmi2OK);
                let step = i.step(0.0, 1e-5);
                (set, step, i.messages())
            });
            assert_eq!(set, fmi2Status_fmi2Error, "{what}: fmi2SetReal");
            assert!(
                msgs.iter().any(|m| m.contains(name) && m.contains("max")
                    || m.contains(name) && m.contains("min")),
                "{what}: {msgs:#?}"
            );
            assert_eq!(step, fmi2Status_fmi2OK, "{what}: the start values step");
        }
    }
}

/// The physics on its own (other FMUs link it, with their own checks):
/// the exponentials of extreme parameters return in bounded time, finite or
/// NaN, never looping — nalgebra's scaling and squaring of an infinite norm
/// squared 2^64 times.
#[test]
fn the_exponentials_are_bounded_for_any_parameters() {
    use usm_stator::complex::C64;
    use usm_stator::{exact, ledger, StatorDesign};
    let base = StatorDesign::default().phase();
    for (k, d, r, c_p) in [
        (1e90, base.d, base.r_s, base.c_p),
        (1e300, base.d, base.r_s, base.c_p),
        (base.k, 1e100, base.r_s, base.c_p),
        (base.k, base.d, 1e100, base.c_p),
        (base.k, base.d, base.r_s, 1e-100),
    ] {
        let mut ph = base;
        (ph.k, ph.d, ph.r_s, ph.r_l, ph.c_p) = (k, d, r, r, c_p);
        let what = format!("k {k:e}, d {d:e}, R {r:e}, C_p {c_p:e}");
        within_time(&what, move || {
            let z = [0.1, 10.0, 1e-7, 0.1, 30.0, 0.0, 5.0];
            for tau in [1e-6, 1.0] {
                let _ = exact::inst_transition(&ph, 2.8e5, tau);
                let _ = exact::inst_expv(&ph, tau, &z);
                let _ = exact::env_transition(&ph, 2.8e5, C64::new(-1e8, 1e7), tau);
                let _ = ledger::inst_forms(&ph, 0.0, tau);
                let _ = ledger::inst_energies_series(&ph, tau, &z);
            }
        });
    }
}

/// The energy ledger of one long step equals that of many short ones: the
/// fundamental source over 0.2 s in one doStep against 2000 steps of 0.1
/// ms, every integrated energy to 1e-9 of E_in. Van Loan's block
/// exponential over the whole step gave 1e-3 relative at 20 ms, 1e16
/// times E_in at 50 ms and NaN from 0.3 s (the decaying modes' e^{2στ});
/// the ledger now doubles from a short interval.
#[test]
fn a_long_step_books_the_energies_of_short_ones() {
    let energies = ["E_in", "E_copper", "E_dielectric", "E_damping", "E_contact"];
    let run = |steps: usize, h: f64| {
        let i = Inst::new(fmi2Type_fmi2CoSimulation);
        assert_eq!(i.set_int("waveform", 2), fmi2Status_fmi2OK);
        assert_eq!(i.set("F_d1", 30.0), fmi2Status_fmi2OK);
        assert_eq!(i.init(), fmi2Status_fmi2OK);
        for n in 0..steps {
            assert_eq!(i.step(n as f64 * h, h), fmi2Status_fmi2OK);
        }
        let all = i.reals();
        energies.map(|e| all.iter().find(|(n, _)| *n == e).expect("energy").1)
    };
    let long = run(1, 0.2);
    let short = run(2000, 1e-4);
    for ((name, a), b) in energies.iter().zip(long).zip(short) {
        assert!(
            (a - b).abs() <= 1e-9 * short[0],
            "{name}: {a:e} in one step, {b:e} in 2000"
        );
    }
}

/// What one corner run gave: fmi2OK with every Real finite, or a refusal
/// with the FMU's message.
#[derive(Debug, Clone, PartialEq)]
enum Outcome {
    Finite,
    Refused(fmi2Status, String),
}

/// Sets the corner, initialises and checks that every Real is finite.
fn start(kind: fmi2Type, (formulation, waveform): (i32, i32), corner: &Corner) -> Inst {
    let i = Inst::new(kind);
    assert_eq!(i.set_int("formulation", formulation), fmi2Status_fmi2OK);
    assert_eq!(i.set_int("waveform", waveform), fmi2Status_fmi2OK);
    for &(name, x) in corner {
        assert_eq!(
            i.set(name, x),
            fmi2Status_fmi2OK,
            "{name} = {x:e} is in range"
        );
    }
    assert_eq!(i.init(), fmi2Status_fmi2OK, "initialisation");
    i
}

fn all_finite(i: &Inst, what: &str) {
    for (name, x) in i.reals() {
        assert!(x.is_finite(), "{what}: {name} = {x}");
    }
}

/// Co-Simulation: three steps of `h` (the envelope's first step starts
/// from rest, where the contact's force has no gain yet).
fn cs_corner(form: (i32, i32), corner: &Corner, h: f64) -> Outcome {
    let i = start(fmi2Type_fmi2CoSimulation, form, corner);
    for n in 0..3 {
        let s = i.step(n as f64 * h, h);
        if s != fmi2Status_fmi2OK {
            return Outcome::Refused(s, i.messages().last().cloned().unwrap_or_default());
        }
        all_finite(&i, "after a step");
    }
    Outcome::Finite
}

/// Model Exchange: the derivatives at the states' nominal magnitudes (a
/// running stator, not the rest it starts from).
fn me_corner(form: (i32, i32), corner: &Corner) -> Outcome {
    let i = start(fmi2Type_fmi2ModelExchange, form, corner);
    let n = DESCRIPTION.n_states;
    let mut x = vec![0.0; n];
    let mut dx = vec![f64::NAN; n];
    let mut info = fmi2EventInfo::default();
    // SAFETY: our live instance, arrays of the state count.
    unsafe {
        assert_eq!(
            (i.api.fmi2NewDiscreteStates)(i.c, &mut info),
            fmi2Status_fmi2OK
        );
        assert_eq!((i.api.fmi2EnterContinuousTimeMode)(i.c), fmi2Status_fmi2OK);
        let s = (i.api.fmi2GetNominalsOfContinuousStates)(i.c, x.as_mut_ptr(), n);
        assert_eq!(s, fmi2Status_fmi2OK);
        let s = (i.api.fmi2SetContinuousStates)(i.c, x.as_ptr(), n);
        assert_eq!(s, fmi2Status_fmi2OK);
        let s = (i.api.fmi2GetDerivatives)(i.c, dx.as_mut_ptr(), n);
        if s != fmi2Status_fmi2OK {
            return Outcome::Refused(s, i.messages().last().cloned().unwrap_or_default());
        }
    }
    assert!(dx.iter().all(|d| d.is_finite()), "{dx:?}");
    all_finite(&i, "Model Exchange");
    Outcome::Finite
}

/// The refusals the corners are allowed (corner, words of the message),
/// each physically impossible. The envelope with every contact coefficient
/// at -1e6 N (all at min): held at any amplitude, a force of constant size
/// that turns with the mode stops it within a step (|W| to 1e-266 m, V_dc
/// = 0 drives nothing), after which its gain coefficient/|W| is unbounded
/// (a real contact's coefficients vanish with the amplitude). At +1e6 N
/// (all at max) the coefficients along the velocity feed the modes energy,
/// an active contact: the envelope grows past the largest double within a
/// 1 ms step.
const EXPECTED_REFUSALS: [(&str, &str); 2] = [
    (
        "all at min, formulation/waveform (2, 1)",
        "use steps of at most",
    ),
    ("all at max, formulation/waveform (2, 1)", "is not finite"),
];

/// Every corner of the documented ranges, both formulations and both
/// waveforms, Co-Simulation steps of 1e-4 s and 1e-3 s and a Model Exchange
/// evaluation: fmi2OK with every Real finite, or one of
/// [`EXPECTED_REFUSALS`]. About 330 runs, 2 s in a debug build.
#[test]
fn every_corner_of_the_ranges_runs_or_is_refused_with_a_reason() {
    let forms = [(1, 1), (1, 2), (2, 1)];
    let mut outcomes = Vec::new();
    for (label, corner) in corners::corners(&DESCRIPTION) {
        for form in forms {
            for how in ["CS 1e-4", "CS 1e-3", "ME"] {
                let what = format!("{label}, formulation/waveform {form:?}, {how}");
                let corner = corner.clone();
                let outcome = within_time(&what, move || match how {
                    "CS 1e-4" => cs_corner(form, &corner, 1e-4),
                    "CS 1e-3" => cs_corner(form, &corner, 1e-3),
                    _ => me_corner(form, &corner),
                });
                outcomes.push((what, outcome));
            }
        }
    }
    let mut unexpected = Vec::new();
    for (what, outcome) in &outcomes {
        if let Outcome::Refused(s, msg) = outcome {
            eprintln!("refused: {what}: status {s}: {msg}");
            let expected = EXPECTED_REFUSALS
                .iter()
                .any(|(corner, why)| what.starts_with(corner) && msg.contains(why));
            if !expected {
                unexpected.push(what.clone());
            }
        }
    }
    eprintln!("{} corner runs", outcomes.len());
    assert!(
        unexpected.is_empty(),
        "unexpected refusals: {unexpected:#?}"
    );
}

/// A step beyond the exponentials' bound (`exact::MAX_EXPONENT_NORM`) is
/// refused with fmi2Discard, the state unchanged and
/// fmi2LastSuccessfulTime at its start, and the step its message names
/// then passes: at a stiff vertex of the ranges with the fundamental
/// source (phase 2: m2 = 1e-4 kg, k2 = 1e13 N/m: a 50 MHz mode, at most 3.3 s), a
/// 100 s step after one of 1 ms.
#[test]
fn a_step_beyond_the_exponent_bound_names_a_step_that_passes() {
    let stiff = [
        ("m2", 1e-4),
        ("k2", 1e13),
        ("alpha2", 10.0),
        ("C_p2", 1e-10),
        ("R_s2", 1e4),
        ("L2", 1e-6),
        ("f_s", 1e3),
    ];
    let i = Inst::new(fmi2Type_fmi2CoSimulation);
    assert_eq!(i.set_int("waveform", 2), fmi2Status_fmi2OK);
    for (name, x) in stiff {
        assert_eq!(i.set(name, x), fmi2Status_fmi2OK, "{name}");
    }
    assert_eq!(i.init(), fmi2Status_fmi2OK);
    assert_eq!(i.step(0.0, 1e-3), fmi2Status_fmi2OK);
    let before = i.reals();
    assert_eq!(i.step(1e-3, 100.0), fmi2Status_fmi2Discard);
    let msg = i.messages().last().cloned().unwrap_or_default();
    let mut last = f64::NAN;
    // SAFETY: our live instance, a valid out pointer.
    let s =
        unsafe { (i.api.fmi2GetRealStatus)(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) };
    assert_eq!((s, last), (fmi2Status_fmi2OK, 1e-3), "{msg}");
    let max: f64 = msg
        .split("use steps of at most ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no step named: {msg}"));
    assert!(max > 1e-3 && max < 100.0, "{max}: {msg}");
    // the state as it was: a Discard leaves the instance in stepFailed,
    // where fmi2GetReal still reads it
    assert_eq!(
        i.reals().iter().map(|v| v.1.to_bits()).collect::<Vec<_>>(),
        before.iter().map(|v| v.1.to_bits()).collect::<Vec<_>>(),
        "the state changed"
    );
    let j = Inst::new(fmi2Type_fmi2CoSimulation);
    assert_eq!(j.set_int("waveform", 2), fmi2Status_fmi2OK);
    for (name, x) in stiff {
        assert_eq!(j.set(name, x), fmi2Status_fmi2OK, "{name}");
    }
    assert_eq!(j.init(), fmi2Status_fmi2OK);
    assert_eq!(j.step(0.0, 1e-3), fmi2Status_fmi2OK);
    assert_eq!(
        j.step(1e-3, max),
        fmi2Status_fmi2OK,
        "the step named: {max}"
    );
    all_finite(&j, "after the named step");
}

/// Inputs along their derivatives obey the bounds (docs/reliability.md) on
/// USMStator: its inputs cannot be carried past their
/// bounds along input derivatives, because it takes none
/// (canInterpolateInputs = false, the shell's MAX_INPUT_DERIVATIVE_ORDER
/// 0): fmi2SetRealInputDerivatives is refused with fmi2Error saying it
/// takes none, for every continuous input, and nothing of it reaches a
/// step. (The shell's bound check along derivatives, which USMContact's
/// tests/fmi_abi/reliability.rs exercises, would apply unchanged if the
/// model ever declared an order: it reads Model::input_polynomial.)
#[test]
fn input_derivatives_are_refused_so_no_step_carries_an_input_past_its_bound() {
    let inputs = DESCRIPTION
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Input);
    for info in inputs {
        let i = Inst::new(fmi2Type_fmi2CoSimulation);
        assert_eq!(i.init(), fmi2Status_fmi2OK);
        let (r, order, d) = (vr(info.name), 1, -1e300);
        // SAFETY: our live instance, one-element arrays.
        let s = unsafe { (i.api.fmi2SetRealInputDerivatives)(i.c, &r, 1, &order, &d) };
        assert_eq!(s, fmi2Status_fmi2Error, "{}", info.name);
        let m = i.messages().join("\n");
        assert!(
            m.contains("fmi2SetRealInputDerivatives")
                && m.contains(info.name)
                && m.contains("takes no input derivatives"),
            "{}: {m}",
            info.name
        );
    }
}
