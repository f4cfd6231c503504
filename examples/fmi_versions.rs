//! FMI 3.0 against FMI 2.0 call cost, for pack/bench: the same USMContact
//! instance work through both ABIs of the crate (linked in, not dlopened:
//! the same path to the shell for both), in interleaved rounds (the order
//! of the versions alternates), medians over the rounds.
//!
//! Build:  cargo build --release --example fmi_versions
//! Usage:  target/release/examples/fmi_versions [--rounds N]
//!
//! Output: one CSV line per call on stdout,
//! `call,calls_per_round,rounds,fmi2_ns_median,fmi3_ns_median,ratio` (ratio =
//! FMI 3.0 / FMI 2.0 of the medians):
//! - `get4`: fmi2GetReal / fmi3GetFloat64 of four parameters and inputs,
//! - `set1`: fmi2SetReal / fmi3SetFloat64 of the load torque M_L,
//! - `step`: fmi2DoStep / fmi3DoStep of 0.1 ms, ideal wave, instantaneous
//!   contact, held at its steady state (the model skips the integration of
//!   a steady state under unchanged inputs): the ABI and the hold check.
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::time::Instant;

use fmi_sys::{fmi2, fmi3};
use usm_contact::fmi as f2;
use usm_contact::fmi3 as f3;
use usm_contact::model::vars::{Var, GUID};

const VRS: [u32; 4] = [
    Var::F_N as u32,
    Var::M_L as u32,
    Var::phi_m as u32,
    Var::mu as u32,
];
const M_L: u32 = Var::M_L as u32;
const STEP: f64 = 1e-4;

/// One initialised Co-Simulation instance of each version.
struct Pair {
    c2: fmi2::fmi2Component,
    c3: fmi3::fmi3Instance,
    t2: f64,
    t3: f64,
}

fn instantiate() -> Pair {
    let name = CString::new("bench").unwrap();
    let guid = CString::new(GUID).unwrap();
    let callbacks = fmi2::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid strings and callbacks that outlive the calls.
    unsafe {
        let c2 = f2::fmi2Instantiate(
            name.as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &callbacks,
            0,
            0,
        );
        let c3 = f3::fmi3InstantiateCoSimulation(
            name.as_ptr(),
            guid.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c2.is_null() && !c3.is_null());
        assert_eq!(f2::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(f2::fmi2EnterInitializationMode(c2), 0);
        assert_eq!(f2::fmi2ExitInitializationMode(c2), 0);
        assert_eq!(
            f3::fmi3EnterInitializationMode(c3, false, 0.0, 0.0, false, 0.0),
            0
        );
        assert_eq!(f3::fmi3ExitInitializationMode(c3), 0);
        Pair {
            c2,
            c3,
            t2: 0.0,
            t3: 0.0,
        }
    }
}

/// ns per call of `n` calls of `call`.
fn time(n: usize, mut call: impl FnMut() -> u32) -> f64 {
    let t = Instant::now();
    for _ in 0..n {
        assert_eq!(call(), 0);
    }
    t.elapsed().as_nanos() as f64 / n as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// (ns per call of FMI 2.0, of FMI 3.0) for one round of `call`.
fn round(p: &mut Pair, name: &str, n: usize, fmi3_first: bool) -> (f64, f64) {
    let mut out = [0.0; 2];
    let mut v = [0.0; 4];
    let ml = [0.5];
    for k in 0..2 {
        let fmi3 = (k == 0) == fmi3_first;
        // SAFETY: live instances, arrays of the given lengths.
        let ns = unsafe {
            match (name, fmi3) {
                ("get4", false) => {
                    time(n, || f2::fmi2GetReal(p.c2, VRS.as_ptr(), 4, v.as_mut_ptr()))
                }
                ("get4", true) => time(n, || {
                    f3::fmi3GetFloat64(p.c3, VRS.as_ptr(), 4, v.as_mut_ptr(), 4)
                }),
                ("set1", false) => time(n, || f2::fmi2SetReal(p.c2, &M_L, 1, ml.as_ptr())),
                ("set1", true) => time(n, || f3::fmi3SetFloat64(p.c3, &M_L, 1, ml.as_ptr(), 1)),
                ("step", false) => time(n, || {
                    let s = f2::fmi2DoStep(p.c2, p.t2, STEP, 1);
                    p.t2 += STEP;
                    s
                }),
                _ => time(n, || {
                    let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
                    let s =
                        f3::fmi3DoStep(p.c3, p.t3, STEP, true, &mut a, &mut b, &mut c, &mut last);
                    p.t3 = last;
                    s
                }),
            }
        };
        out[usize::from(fmi3)] = ns;
    }
    (out[0], out[1])
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rounds = args
        .iter()
        .position(|a| a == "--rounds")
        .and_then(|i| args.get(i + 1)?.parse().ok())
        .unwrap_or(101);
    let mut p = instantiate();
    println!("call,calls_per_round,rounds,fmi2_ns_median,fmi3_ns_median,ratio");
    for (name, n) in [("get4", 20_000), ("set1", 20_000), ("step", 10_000)] {
        let (mut a, mut b) = (Vec::new(), Vec::new());
        for r in 0..rounds {
            let (x, y) = round(&mut p, name, n, r % 2 == 1);
            a.push(x);
            b.push(y);
        }
        let (m2, m3) = (median(a), median(b));
        println!("{name},{n},{rounds},{m2:.1},{m3:.1},{:.3}", m3 / m2);
    }
    // SAFETY: instances made above, freed once.
    unsafe {
        f2::fmi2FreeInstance(p.c2);
        f3::fmi3FreeInstance(p.c3);
    }
}
