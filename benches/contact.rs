//! Cost of one instantaneous contact evaluation (closed form,
//! docs/contact-model.md §4) and of one carrier-period average.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use usm_contact::physics::{
    axial_equilibrium,
    contact::{forces, loads},
    evaluate, period_average, ContactParams, Excitation, ModalMotion, Sinusoidal,
};

const W: f64 = 0.98e-6;
const WS: f64 = 2.0 * std::f64::consts::PI * 45e3;

fn bench_evaluate(c: &mut Criterion) {
    let p = ContactParams::TABLE_I;
    let t: f64 = 3.7e-6;
    let (s, co) = (WS * t).sin_cos();
    let q: f64 = 0.695 * std::f64::consts::PI;
    // Ideal wave (φm = 90°), case 1 at v = 0.43.
    let ideal = ModalMotion {
        w1: W * s,
        w2: W * co,
        w1_dot: W * WS * co,
        w2_dot: -W * WS * s,
    };
    let v_hat = p.a * p.k() * WS * W;
    let inputs = [
        ("ideal_case1", ideal, W * q.cos(), -0.43 * v_hat / p.r_w),
        // Non-ideal: ŵ2 = 0.7 ŵ1, φm = 60°.
        (
            "non_ideal",
            ModalMotion {
                w1: W * s,
                w2: 0.7 * W * (WS * t + 1.047).sin(),
                w1_dot: W * WS * co,
                w2_dot: 0.7 * W * WS * (WS * t + 1.047).cos(),
            },
            0.3 * W,
            -0.2 * v_hat / p.r_w,
        ),
        // Full contact (w_R < −ŵ).
        ("full_contact", ideal, -1.3 * W, 0.1 * v_hat / p.r_w),
        // Lifted off.
        ("lift_off", ideal, 1.1 * W, 0.0),
    ];
    let mut g = c.benchmark_group("evaluate");
    for (name, m, w_r, om) in inputs {
        g.bench_function(name, |b| {
            b.iter(|| evaluate(black_box(&p), black_box(&m), black_box(w_r), black_box(om)))
        });
    }
    g.finish();
    // What the solver's right-hand side calls: F_Rz and M_R only.
    let mut g = c.benchmark_group("forces");
    for (name, m, w_r, om) in &inputs[..2] {
        g.bench_function(*name, |b| {
            b.iter(|| forces(black_box(&p), black_box(m), black_box(*w_r), black_box(*om)))
        });
    }
    g.finish();
    // What one node of the period average computes (contact::loads: the
    // integrated outputs, case 1 without the frame's atan).
    let mut g = c.benchmark_group("loads");
    for (name, m, w_r, om) in &inputs[..2] {
        g.bench_function(*name, |b| {
            b.iter(|| loads(black_box(&p), black_box(m), black_box(*w_r), black_box(*om)))
        });
    }
    g.finish();
}

fn bench_period_average(c: &mut Criterion) {
    let p = ContactParams::TABLE_I;
    let v_hat = p.a * p.k() * WS * W;
    let q: f64 = 0.695 * std::f64::consts::PI;
    let mut g = c.benchmark_group("period_average");
    // ideal: the shortcut, one evaluation. non_ideal (ŵ2 = 0.7 ŵ1, φm = 60°,
    // w_R = ŵ cos 0.695π, ω_R = −0.43 v̂/R_w): full contact near ŵ_min, so two
    // kinks a half period (x ≈ 0.8715, 0.9655), and a stick-point birth at
    // complex t (σ = 0.12 of the half period) inside the long piece. Folded at
    // the mirror axes of the motion (docs/contact-model.md §7): from one axis
    // to the next, 10 nodes on the full-contact piece and 24 up to the axis the
    // singularity sits on, 34 evaluations (58 unfolded, 110 with the long piece
    // whole). The counts are printed by `cargo run --release --example
    // solver_stats`.
    for (name, exc) in [
        (
            "ideal",
            Sinusoidal {
                w1_hat: W,
                w2_hat: W,
                phi_m: std::f64::consts::FRAC_PI_2,
                f_s: 45e3,
            },
        ),
        (
            "non_ideal",
            Sinusoidal {
                w1_hat: W,
                w2_hat: 0.7 * W,
                phi_m: 1.047,
                f_s: 45e3,
            },
        ),
    ] {
        let (w_r, om) = (W * q.cos(), -0.43 * v_hat / p.r_w);
        g.bench_function(name, |b| {
            b.iter(|| {
                period_average(
                    black_box(&p),
                    black_box(&exc),
                    black_box(w_r),
                    black_box(om),
                )
            })
        });
    }
    // The operating point of the Co-Simulation start-up in pack/bench
    // (φm = −60°, equal amplitudes, F_N = 400 N): at ω_R = 3.8 rad/s there is
    // no kink in the period (partial contact throughout, no stick-point
    // birth): the trapezoid laid from a mirror axis, 13 evaluations (24
    // unfolded); at 6 rad/s stick points are born and die twice a half
    // period: Gauss pieces between one axis and the next, 30 evaluations (60
    // unfolded).
    let rated = Sinusoidal {
        w1_hat: W,
        w2_hat: W,
        phi_m: (-60.0f64).to_radians(),
        f_s: 45e3,
    };
    let w_r = axial_equilibrium(&p, &Excitation::Sinusoidal(rated), 400.0).unwrap_or(0.0);
    for (name, om) in [("rated_3.8", 3.8), ("rated_6", 6.0)] {
        g.bench_function(name, |b| {
            b.iter(|| {
                period_average(
                    black_box(&p),
                    black_box(&rated),
                    black_box(w_r),
                    black_box(om),
                )
            })
        });
    }
    g.finish();
}

/// Exact partial derivatives (`physics::jacobian`) beside what the solver's
/// finite-difference Jacobian costs: 4 further `forces` calls (3 states, t).
fn bench_jacobian(c: &mut Criterion) {
    use usm_contact::physics::jacobian::{
        carrier_rate, contact_jacobian, rhs_jacobian, sinusoidal_jacobian,
    };
    use usm_contact::physics::RotorParams;
    let p = ContactParams::TABLE_I;
    let r = RotorParams::DEFAULT;
    let t: f64 = 3.7e-6;
    let v_hat = p.a * p.k() * WS * W;
    let q: f64 = 0.695 * std::f64::consts::PI;
    let ideal = Sinusoidal {
        w1_hat: W,
        w2_hat: W,
        phi_m: std::f64::consts::FRAC_PI_2,
        f_s: 45e3,
    };
    let non_ideal = Sinusoidal {
        w2_hat: 0.7 * W,
        phi_m: 1.047,
        ..ideal
    };
    // The states of `bench_evaluate`: ideal case 1, non-ideal, full contact.
    let cases = [
        (
            "ideal_case1",
            ideal,
            [W * q.cos(), 0.0, -0.43 * v_hat / p.r_w],
        ),
        ("non_ideal", non_ideal, [0.3 * W, 0.0, -0.2 * v_hat / p.r_w]),
        ("full_contact", ideal, [-1.3 * W, 0.0, 0.1 * v_hat / p.r_w]),
    ];
    let mut g = c.benchmark_group("jacobian");
    for (name, e, x) in cases {
        let m = e.at(t);
        g.bench_function(format!("contact_jacobian/{name}"), |b| {
            b.iter(|| {
                contact_jacobian(
                    black_box(&p),
                    black_box(&m),
                    black_box(x[0]),
                    black_box(x[2]),
                )
            })
        });
    }
    let (_, e, x) = cases[1];
    g.bench_function("sinusoidal_jacobian/non_ideal", |b| {
        b.iter(|| {
            sinusoidal_jacobian(
                black_box(&p),
                &r,
                black_box(&e),
                black_box(t),
                black_box(&x),
            )
        })
    });
    let carrier = e.carrier();
    // What the W-method needs (∂f/∂x, ∂f/∂t) from the exact partials.
    g.bench_function("rhs_jacobian/non_ideal", |b| {
        b.iter(|| {
            let m = carrier.at(black_box(t));
            rhs_jacobian(&p, &r, &m, &carrier_rate(&m, WS), black_box(&x))
        })
    });
    // The solver's right-hand side is forces at carrier.at(t): 4 calls.
    let f = |t: f64, w_r: f64, om: f64| forces(&p, &carrier.at(t), w_r, om);
    g.bench_function("fd_4_forces/non_ideal", |b| {
        b.iter(|| {
            let (t, x) = (black_box(t), black_box(x));
            (
                f(t, x[0] + 1e-14, x[2]),
                f(t, x[0], x[2]),
                f(t, x[0], x[2] + 1e-8),
                f(t + 1e-14, x[0], x[2]),
            )
        })
    });
    g.finish();
}

criterion_group!(
    benches,
    bench_evaluate,
    bench_period_average,
    bench_jacobian
);
criterion_main!(benches);
