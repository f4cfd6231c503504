//! No global mutable state: many instances in one process, in parallel
//! threads, give the same results as the same runs done serially.
use crate::dynamics::{cs_at, TOL};
use crate::harness::*;
use std::f64::consts::FRAC_PI_2;

const H: f64 = 2.5e-4;
const STEPS: usize = 8;

/// One run with its own F_N: the RECORDED values after every step, as bits.
fn run(f_n: f64, tag: &str) -> Vec<u64> {
    let i = cs_at(tag, -FRAC_PI_2, f_n, TOL);
    let f_rz = i.real(F_RZ);
    assert!(
        (f_rz - f_n).abs() < 1e-6 * f_n,
        "equilibrium start: F_Rz = {f_rz} for F_N = {f_n}"
    );
    let mut out = Vec::new();
    let mut t = 0.0;
    for _ in 0..STEPS {
        t = i.steps(t, H, 1);
        out.extend(bits(&i.reals(&RECORDED)));
    }
    out
}

#[test]
fn eight_instances_in_threads_equal_the_serial_runs() {
    let forces: Vec<f64> = (0..8).map(|k| 300.0 + 25.0 * k as f64).collect();
    let serial: Vec<Vec<u64>> = forces.iter().map(|&f| run(f, "serial")).collect();
    // Different F_N give different results (the instances really differ).
    for k in 1..serial.len() {
        assert_ne!(
            serial[k], serial[0],
            "F_N = {} and {} gave the same run",
            forces[k], forces[0]
        );
    }
    let stop = std::sync::atomic::AtomicBool::new(false);
    let parallel: Vec<Vec<u64>> = std::thread::scope(|scope| {
        // A troublemaker: an instance erroring and resetting all the time,
        // with logAll on, next to the runs.
        let noisy = scope.spawn(|| {
            let i = Inst::with_logging(CS, "noisy", true);
            let mut n = 0;
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                assert_eq!(i.set_real(F_N, f64::NAN), ERROR);
                assert_eq!(i.reset(), OK);
                assert_eq!(i.set_reals(&[N, F_N, MU], &[3.0, 100.0, 0.5]), OK);
                i.clear_logs();
                n += 1;
            }
            n
        });
        let handles: Vec<_> = forces
            .iter()
            .map(|&f| scope.spawn(move || run(f, "parallel")))
            .collect();
        let out = handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect();
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        assert!(noisy.join().expect("noisy thread") > 0);
        out
    });
    for (k, (p, s)) in parallel.iter().zip(&serial).enumerate() {
        assert_eq!(
            p, s,
            "F_N = {}: the parallel run differs from the serial one",
            forces[k]
        );
    }
}

#[test]
fn interleaved_instances_do_not_see_each_other() {
    // Two instances stepped alternately in one thread equal each run alone.
    let alone_a = run(310.0, "alone-a");
    let alone_b = run(450.0, "alone-b");
    let a = cs_at("inter-a", -FRAC_PI_2, 310.0, TOL);
    let b = cs_at("inter-b", -FRAC_PI_2, 450.0, TOL);
    let (mut ra, mut rb) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    for _ in 0..STEPS {
        a.steps(t, H, 1);
        b.steps(t, H, 1);
        t += H;
        ra.extend(bits(&a.reals(&RECORDED)));
        rb.extend(bits(&b.reals(&RECORDED)));
    }
    assert_eq!(ra, alone_a);
    assert_eq!(rb, alone_b);
    // One instance's error leaves the other alone.
    a.expect_error(a.set_real(N, 5.0), "fmi2SetReal", &["n"]);
    b.steps(t, H, 1);
}
