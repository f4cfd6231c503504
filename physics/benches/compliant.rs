//! Cost of the compliant layer's period average (contact law 2) against the
//! rigid law's, per case, and of its instantaneous outputs at a carrier
//! phase (docs/contact-model.md §11.6):
//! `cargo bench -p usm_contact_physics --bench compliant`.
use criterion::{criterion_group, criterion_main, Criterion};
use std::f64::consts::PI;
use std::hint::black_box;
use usm_contact_physics::compliant::{self, Layer};
use usm_contact_physics::{
    axial_equilibrium, period_average, ContactParams, Excitation, Sinusoidal,
};

const W: f64 = 0.98e-6;

fn bench(c: &mut Criterion) {
    let p = ContactParams::TABLE_I;
    let ideal = Sinusoidal {
        w1_hat: W,
        w2_hat: W,
        phi_m: PI / 2.0,
        f_s: 45e3,
    };
    let v_hat = p.a * p.k() * ideal.omega_s() * W;
    let q: f64 = 0.695 * PI;
    // ideal: rated point, v = 0.43. non_ideal: the rigid bench's case
    // (benches/contact.rs: ŵ2 = 0.7ŵ1, φm = 60°, w_R = ŵ cos 0.695π,
    // ω_R = −0.43 v̂/R_w; full contact near ŵ_min). phi_m_-60: ŵ1 = ŵ2,
    // φm = −60° at the 400 N equilibrium, ω_R = 2 rad/s (partial contact).
    let m60 = Sinusoidal {
        phi_m: -PI / 3.0,
        ..ideal
    };
    let cases = [
        ("ideal", ideal, W * q.cos(), -0.43 * v_hat / p.r_w),
        (
            "non_ideal",
            Sinusoidal {
                w2_hat: 0.7 * W,
                phi_m: 1.047,
                ..ideal
            },
            W * q.cos(),
            -0.43 * v_hat / p.r_w,
        ),
        (
            "phi_m_-60",
            m60,
            axial_equilibrium(&p, &Excitation::Sinusoidal(m60), 400.0).unwrap(),
            2.0,
        ),
    ];
    let mut g = c.benchmark_group("compliant_average");
    for (name, e, w_r, om) in cases {
        g.bench_function(format!("{name}/rigid"), |b| {
            b.iter(|| period_average(black_box(&p), black_box(&e), black_box(w_r), black_box(om)))
        });
        for ratio in [1.0, 0.1] {
            let layer = Layer {
                ct_k: ratio * p.cn_k,
            };
            g.bench_function(format!("{name}/instant_cT_{ratio}"), |b| {
                b.iter(|| {
                    compliant::evaluate(
                        black_box(&p),
                        black_box(&layer),
                        black_box(&e),
                        black_box(1.0),
                        black_box(w_r),
                        black_box(om),
                    )
                })
            });
            g.bench_function(format!("{name}/cT_{ratio}"), |b| {
                b.iter(|| {
                    compliant::period_average(
                        black_box(&p),
                        black_box(&layer),
                        black_box(&e),
                        black_box(w_r),
                        black_box(om),
                    )
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
