//! A loop over the compliant average for a profiler or an instruction
//! counter: `cargo build --release -p usm_contact_physics --example
//! compliant_profile`, then `perf record target/release/examples/compliant_profile
//! CASE RATIO N` or `valgrind --tool=callgrind ... CASE RATIO N` (the
//! instruction count per evaluation is noise-free where wall time, on a
//! shared machine, is not). CASE: ideal | nonideal | m60 (the bench's three,
//! benches/compliant.rs); RATIO: c_T/c_N, or `rigid` for the rigid law's
//! `period_average`; N: evaluations (default 2e6 ideal, 2e4 otherwise).
use std::f64::consts::PI;
use std::hint::black_box;
use usm_contact_physics::compliant::{self, Layer};
use usm_contact_physics::{
    axial_equilibrium, period_average, ContactParams, Excitation, Sinusoidal,
};

fn main() {
    let p = ContactParams::TABLE_I;
    let w = 0.98e-6;
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map_or("ideal", String::as_str);
    let ratio = args.get(2).map_or("1", String::as_str);
    let ideal = Sinusoidal {
        w1_hat: w,
        w2_hat: w,
        phi_m: PI / 2.0,
        f_s: 45e3,
    };
    let v_hat = p.a * p.k() * ideal.omega_s() * w;
    let (e, w_r, om) = match case {
        "ideal" => (ideal, w * (0.695 * PI).cos(), -0.43 * v_hat / p.r_w),
        "nonideal" => (
            Sinusoidal {
                w2_hat: 0.7 * w,
                phi_m: 1.047,
                ..ideal
            },
            w * (0.695 * PI).cos(),
            -0.43 * v_hat / p.r_w,
        ),
        "m60" => {
            let e = Sinusoidal {
                phi_m: -PI / 3.0,
                ..ideal
            };
            let w_r = axial_equilibrium(&p, &Excitation::Sinusoidal(e), 400.0).unwrap();
            (e, w_r, 2.0)
        }
        other => panic!("unknown case {other} (ideal, nonideal, m60)"),
    };
    let default_n = if case == "ideal" { 2_000_000 } else { 20_000 };
    let n = args.get(3).map_or(default_n, |s| s.parse().unwrap());
    let mut acc = 0.0;
    for _ in 0..n {
        acc += if ratio == "rigid" {
            period_average(black_box(&p), black_box(&e), w_r, om).m_r
        } else {
            let layer = Layer {
                ct_k: ratio.parse::<f64>().unwrap() * p.cn_k,
            };
            compliant::period_average(black_box(&p), &layer, black_box(&e), w_r, om)
                .unwrap()
                .avg
                .m_r
        };
    }
    println!("{acc}");
}
