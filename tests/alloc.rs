//! No heap allocation on the hot paths, and a small instance.
//!
//! A counting `#[global_allocator]` (per thread, so the test harness's other
//! threads are not counted) wraps the system allocator. The exported FMI
//! functions are called directly through the rlib, exactly as an importer
//! calls them through the C ABI, and after a warm-up the test asserts that
//! none of these allocates:
//! - `fmi2DoStep` (Co-Simulation): ideal wave, non-ideal wave
//!   (instantaneous contact), and the period-averaged contact;
//! - `fmi2SetTime`, `fmi2SetContinuousStates`, `fmi2GetDerivatives` (Model
//!   Exchange), instantaneous and period-averaged;
//! - `fmi2SetReal` of the inputs and `fmi2GetReal` of the outputs.
//!
//! It also measures one instance's memory: the heap bytes still held after
//! `fmi2Instantiate` (the boxed component and everything it owns) and after
//! initialisation, and checks them against 64 KiB; and that
//! `fmi2FreeInstance` gives all of it back.
#![allow(non_upper_case_globals)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;

use fmi_sys::fmi2::*;
use usm_contact::fmi::*;
use usm_contact::model::vars::{Var, GUID};

// ---- the counting allocator -------------------------------------------

struct Counting;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static LIVE: Cell<i64> = const { Cell::new(0) };
    static PEAK: Cell<i64> = const { Cell::new(0) };
}

fn add_live(d: i64) {
    let _ = LIVE.try_with(|l| {
        let v = l.get() + d;
        l.set(v);
        let _ = PEAK.try_with(|p| {
            if v > p.get() {
                p.set(v)
            }
        });
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        add_live(layout.size() as i64);
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        add_live(layout.size() as i64);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        add_live(-(layout.size() as i64));
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        add_live(new_size as i64 - layout.size() as i64);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocs() -> u64 {
    ALLOCS.with(|c| c.get())
}
fn live() -> i64 {
    LIVE.with(|c| c.get())
}
fn reset_peak() {
    let l = live();
    PEAK.with(|p| p.set(l));
}
fn peak() -> i64 {
    PEAK.with(|p| p.get())
}

/// Allocations made by `f` on this thread.
fn count<R>(f: impl FnOnce() -> R) -> (u64, R) {
    let before = allocs();
    let r = f();
    (allocs() - before, r)
}

// ---- FMU helpers ---------------------------------------------------------

/// Value references, from the generated table.
const VR_CONTACT_MODE: u32 = Var::contact_mode as u32;
const VR_OMEGA_R: u32 = Var::omega_R as u32;
const INPUTS: [u32; 5] = [
    Var::F_N as u32,
    Var::M_L as u32,
    Var::w1_hat as u32,
    Var::w2_hat as u32,
    Var::phi_m as u32,
];
const OUTPUTS: [u32; 8] = [
    Var::M_R as u32,
    Var::F_Rz as u32,
    Var::p_t as u32,
    Var::F_d1 as u32,
    Var::F_d2 as u32,
    VR_OMEGA_R,
    Var::P_m as u32,
    Var::kx_0 as u32,
];

const OK: fmi2Status = fmi2Status_fmi2OK;
const RAD: f64 = std::f64::consts::PI / 180.0;

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

struct Names {
    name: CString,
    guid: CString,
    callbacks: fmi2CallbackFunctions,
}

fn names() -> Names {
    Names {
        name: CString::new("alloc-test").unwrap(),
        guid: CString::new(GUID).unwrap(),
        callbacks: callbacks(),
    }
}

unsafe fn instantiate(n: &Names, ty: fmi2Type) -> fmi2Component {
    let c = unsafe {
        fmi2Instantiate(
            n.name.as_ptr(),
            ty,
            n.guid.as_ptr(),
            std::ptr::null(),
            &n.callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate returned NULL");
    c
}

/// Sets contact_mode and the inputs, sets up and initialises.
unsafe fn initialise(c: fmi2Component, contact_mode: i32, phi_m_deg: f64) {
    unsafe {
        assert_eq!(fmi2SetInteger(c, &VR_CONTACT_MODE, 1, &contact_mode), OK);
        let vals = [400.0, 0.5, 0.98e-6, 0.98e-6, phi_m_deg * RAD];
        assert_eq!(
            fmi2SetReal(c, INPUTS.as_ptr(), INPUTS.len(), vals.as_ptr()),
            OK
        );
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
}

/// What a master does each communication step: set the inputs, step, read
/// the outputs. Returns the allocations of (SetReal, DoStep, GetReal).
unsafe fn cs_step(c: fmi2Component, t: f64, h: f64, phi_m_deg: f64, m_l: f64) -> [u64; 3] {
    let vals = [400.0, m_l, 0.98e-6, 0.98e-6, phi_m_deg * RAD];
    let (a_set, s) =
        count(|| unsafe { fmi2SetReal(c, INPUTS.as_ptr(), INPUTS.len(), vals.as_ptr()) });
    assert_eq!(s, OK);
    let (a_step, s) = count(|| unsafe { fmi2DoStep(c, t, h, 1) });
    assert_eq!(s, OK, "fmi2DoStep at t = {t}");
    let mut out = [0.0; OUTPUTS.len()];
    let (a_get, s) =
        count(|| unsafe { fmi2GetReal(c, OUTPUTS.as_ptr(), OUTPUTS.len(), out.as_mut_ptr()) });
    assert_eq!(s, OK);
    assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
    [a_set, a_step, a_get]
}

/// Co-Simulation: `warm` steps of warm-up, then `steps` counted steps of `h`.
fn cs_case(contact_mode: i32, phi_m_deg: f64, h: f64, warm: usize, steps: usize) {
    let n = names();
    unsafe {
        let c = instantiate(&n, fmi2Type_fmi2CoSimulation);
        initialise(c, contact_mode, phi_m_deg);
        let mut t = 0.0;
        for _ in 0..warm {
            cs_step(c, t, h, phi_m_deg, 0.5);
            t += h;
        }
        let mut total = [0u64; 3];
        for i in 0..steps {
            // the load changes every step, so outputs and solver really move
            let m_l = 0.5 + 0.1 * ((i % 3) as f64 - 1.0);
            let a = cs_step(c, t, h, phi_m_deg, m_l);
            for k in 0..3 {
                total[k] += a[k];
            }
            t += h;
        }
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
        assert_eq!(
            total,
            [0, 0, 0],
            "allocations in (fmi2SetReal, fmi2DoStep, fmi2GetReal) over {steps} steps, contact_mode {contact_mode}, phi_m {phi_m_deg} deg"
        );
    }
}

#[test]
fn do_step_ideal_wave_does_not_allocate() {
    cs_case(1, -90.0, 1e-3, 5, 30);
}

#[test]
fn do_step_non_ideal_wave_does_not_allocate() {
    // ~36 solver steps per 0.1 ms step (quarter-ripple cap): keep it short in debug builds
    cs_case(1, -60.0, 1e-4, 3, 10);
}

#[test]
fn do_step_period_averaged_does_not_allocate() {
    cs_case(2, -60.0, 1e-3, 5, 30);
}

/// Model Exchange: the integrator's calls, set time, set states, get
/// derivatives and outputs, with a crude explicit Euler on the states.
fn me_case(contact_mode: i32, phi_m_deg: f64) {
    let n = names();
    unsafe {
        let c = instantiate(&n, fmi2Type_fmi2ModelExchange);
        initialise(c, contact_mode, phi_m_deg);
        let mut info = fmi2EventInfo::default();
        assert_eq!(fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(fmi2EnterContinuousTimeMode(c), OK);
        let mut x = [0.0; 4];
        assert_eq!(fmi2GetContinuousStates(c, x.as_mut_ptr(), 4), OK);
        let h = 1e-7;
        let mut t = 0.0;
        let mut dx = [0.0; 4];
        let mut out = [0.0; OUTPUTS.len()];
        let mut run = |t: &mut f64, x: &mut [f64; 4], counted: bool| -> [u64; 5] {
            let (a_time, s) = count(|| fmi2SetTime(c, *t));
            assert_eq!(s, OK);
            let (a_x, s) = count(|| fmi2SetContinuousStates(c, x.as_ptr(), 4));
            assert_eq!(s, OK);
            let vals = [400.0, 0.5, 0.98e-6, 0.98e-6, phi_m_deg * RAD];
            let (a_set, s) = count(|| fmi2SetReal(c, INPUTS.as_ptr(), INPUTS.len(), vals.as_ptr()));
            assert_eq!(s, OK);
            let (a_der, s) = count(|| fmi2GetDerivatives(c, dx.as_mut_ptr(), 4));
            assert_eq!(s, OK);
            let (a_get, s) =
                count(|| fmi2GetReal(c, OUTPUTS.as_ptr(), OUTPUTS.len(), out.as_mut_ptr()));
            assert_eq!(s, OK);
            let mut terminate = 0;
            let mut enter_event = 0;
            let (a_done, s) =
                count(|| fmi2CompletedIntegratorStep(c, 1, &mut enter_event, &mut terminate));
            assert_eq!(s, OK);
            for i in 0..4 {
                x[i] += h * dx[i];
            }
            *t += h;
            let _ = counted;
            [a_time + a_x, a_set, a_der, a_get, a_done]
        };
        for _ in 0..5 {
            run(&mut t, &mut x, false);
        }
        let mut total = [0u64; 5];
        for _ in 0..50 {
            let a = run(&mut t, &mut x, true);
            for k in 0..5 {
                total[k] += a[k];
            }
        }
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
        assert_eq!(
            total,
            [0; 5],
            "allocations in (fmi2SetTime + fmi2SetContinuousStates, fmi2SetReal, fmi2GetDerivatives, fmi2GetReal, fmi2CompletedIntegratorStep), contact_mode {contact_mode}, phi_m {phi_m_deg} deg"
        );
    }
}

#[test]
fn get_derivatives_instantaneous_does_not_allocate() {
    me_case(1, -90.0);
    me_case(1, -60.0);
}

#[test]
fn get_derivatives_period_averaged_does_not_allocate() {
    me_case(2, -60.0);
}

/// fmi2GetDirectionalDerivative, what an importer's implicit solver calls
/// at every Newton iteration: the state derivatives along the states and an
/// input, instantaneous contact, in Co-Simulation after a step.
#[test]
fn directional_derivative_does_not_allocate() {
    let n = names();
    unsafe {
        let c = instantiate(&n, fmi2Type_fmi2CoSimulation);
        initialise(c, 1, -60.0);
        cs_step(c, 0.0, 1e-4, -60.0, 0.5);
        let unknown = [
            Var::der_w_R_dot as u32,
            Var::der_omega_R as u32,
            Var::M_R as u32,
        ];
        let known = [Var::w_R as u32, VR_OMEGA_R, Var::M_L as u32];
        let seed = [1.0, 0.5, 0.25];
        let mut out = [0.0; 3];
        let call = |out: &mut [f64; 3]| {
            fmi2GetDirectionalDerivative(
                c,
                unknown.as_ptr(),
                3,
                known.as_ptr(),
                3,
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(call(&mut out), OK); // warm-up
        let (a, s) = count(|| call(&mut out));
        assert_eq!(s, OK);
        assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
        assert_eq!(a, 0, "allocations in fmi2GetDirectionalDerivative");
        fmi2FreeInstance(c);
    }
}

/// One instance's memory: heap held after fmi2Instantiate (the boxed
/// component and what it owns), after initialisation and after running;
/// peak during initialisation; all freed by fmi2FreeInstance.
#[test]
fn instance_memory_is_under_64_kib() {
    const LIMIT: i64 = 64 * 1024;
    let n = names();
    for (ty, label) in [
        (fmi2Type_fmi2CoSimulation, "CS"),
        (fmi2Type_fmi2ModelExchange, "ME"),
    ] {
        for mode in [1, 2] {
            unsafe {
                let base = live();
                reset_peak();
                let c = instantiate(&n, ty);
                let held_inst = live() - base;
                let peak_inst = peak() - base;
                reset_peak();
                initialise(c, mode, -60.0);
                let held_init = live() - base;
                let peak_init = peak() - base;
                reset_peak();
                if ty == fmi2Type_fmi2CoSimulation {
                    let h = if mode == 1 { 1e-4 } else { 1e-3 };
                    for i in 0..3 {
                        assert_eq!(fmi2DoStep(c, i as f64 * h, h, 1), OK);
                    }
                }
                let held_run = live() - base;
                let peak_run = peak() - base;
                fmi2FreeInstance(c);
                let after_free = live() - base;
                println!(
                    "{label} contact_mode {mode}: held after fmi2Instantiate {held_inst} B (peak {peak_inst} B), \
                     after initialisation {held_init} B (peak {peak_init} B), after 3 steps {held_run} B (peak {peak_run} B), \
                     after fmi2FreeInstance {after_free} B"
                );
                assert!(
                    held_inst > 0,
                    "the component must be on the heap: the counter is not seeing it"
                );
                for (what, v) in [
                    ("held after fmi2Instantiate", held_inst),
                    ("held after initialisation", held_init),
                    ("held after stepping", held_run),
                ] {
                    assert!(
                        v < LIMIT,
                        "{label}, contact_mode {mode}: {what} = {v} B >= 64 KiB"
                    );
                }
                assert_eq!(
                    after_free, 0,
                    "{label}: fmi2FreeInstance leaks {after_free} B"
                );
            }
        }
    }
}

/// Control: the counter does see the FMU's allocations (fmi2GetFMUstate
/// boxes a copy of the state), so the zeros above mean something.
#[test]
fn counter_sees_allocations_through_the_api() {
    let n = names();
    unsafe {
        let c = instantiate(&n, fmi2Type_fmi2CoSimulation);
        initialise(c, 1, -90.0);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let (a, s) = count(|| fmi2GetFMUstate(c, &mut state));
        assert_eq!(s, OK);
        assert!(
            a > 0,
            "fmi2GetFMUstate made {a} allocations: the counting allocator is not in use"
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut state), OK);
        fmi2FreeInstance(c);
    }
}
