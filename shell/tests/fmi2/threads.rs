//! Separate instances in threads are independent: each thread's run equals
//! the same run alone, bit for bit.
use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;

fn run(lambda: f64, u: f64) -> Vec<u64> {
    let i = Inst::new(api(), CS, "thread");
    i.ok(
        i.set_reals(&[Var::lambda as u32, Var::u as u32], &[lambda, u]),
        "set",
    );
    i.initialize(None);
    let mut t = 0.0;
    let mut out = Vec::new();
    for k in 0..2000 {
        i.ok(i.do_step(t, 1e-3), "step");
        t += 1e-3;
        if k % 100 == 0 {
            let mut s = std::ptr::null_mut();
            i.ok(i.get_state(&mut s), "get");
            i.ok(i.set_state(s), "set");
        }
        out.push(i.real(Var::y as u32).to_bits());
    }
    out
}

#[test]
fn instances_in_threads_stay_independent() {
    let cases: Vec<(f64, f64)> = (0..8)
        .map(|k| (-0.5 * f64::from(k + 1), f64::from(k)))
        .collect();
    let alone: Vec<Vec<u64>> = cases.iter().map(|&(l, u)| run(l, u)).collect();
    let threads: Vec<_> = cases
        .iter()
        .map(|&(l, u)| std::thread::spawn(move || run(l, u)))
        .collect();
    for (k, t) in threads.into_iter().enumerate() {
        assert_eq!(t.join().expect("no panic"), alone[k], "case {k}");
    }
    // And the cases differ from each other, so a mix-up would show.
    assert_ne!(alone[0], alone[1]);
}
