//! A loop over the compliant average for a profiler:
//! `cargo build --release -p usm_contact_physics --example compliant_profile`,
//! then `perf record target/release/examples/compliant_profile ideal|nonideal`.
use std::f64::consts::PI;
use std::hint::black_box;
use usm_contact_physics::compliant::{self, Layer};
use usm_contact_physics::{ContactParams, Sinusoidal};

fn main() {
    let p = ContactParams::TABLE_I;
    let w = 0.98e-6;
    let ideal = std::env::args().nth(1).as_deref() != Some("nonideal");
    let e = Sinusoidal {
        w1_hat: w,
        w2_hat: if ideal { w } else { 0.7 * w },
        phi_m: if ideal { PI / 2.0 } else { 1.047 },
        f_s: 45e3,
    };
    let w_r = w * (0.695 * PI).cos();
    let om = -0.43 * p.a * p.k() * e.omega_s() * w / p.r_w;
    let layer = Layer { ct_k: p.cn_k };
    let n = if ideal { 2_000_000 } else { 20_000 };
    let mut acc = 0.0;
    for _ in 0..n {
        acc += compliant::period_average(black_box(&p), &layer, black_box(&e), w_r, om)
            .unwrap()
            .avg
            .m_r;
    }
    println!("{acc}");
}
