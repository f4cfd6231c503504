//! The drive's physics alone: one evaluation of the coupled right-hand
//! side and of its Jacobian per formulation, and 1 s of the envelope
//! formulation at 1 ms communication steps (start-up from rest, a load
//! step at 0.5 s), tolerance 1e-6.
//! `cargo bench -p usm_drive_physics` (medians in criterion's report).
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use usm_drive_physics::jacobian::jacobian;
use usm_drive_physics::{
    rhs, DriveParams, Formulation, Inputs, State, StatorParams, Stepper, Waveform,
};

fn params(f: Formulation) -> DriveParams {
    DriveParams {
        stator: StatorParams::default().with_waveform(Waveform::Fundamental),
        formulation: f,
        ..DriveParams::default()
    }
}

/// The state after `t` of the rated start-up at `h` steps.
fn state_after(p: &DriveParams, t: f64, h: f64) -> State {
    let u = Inputs::RATED;
    let mut s = State::at_rest(p, &u).unwrap();
    let mut st = Stepper::new(1e-6, p.formulation).unwrap();
    let n = (t / h).round() as usize;
    for k in 0..n {
        st.advance(p, &u, &mut s, k as f64 * h, h).unwrap();
    }
    s
}

/// 1 s at 1 ms: start-up from rest, M_L 0.5 → 0.8 N·m at 0.5 s. Returns
/// ω_R at the end and the solver's work.
pub fn envelope_second(p: &DriveParams) -> (f64, usm_solver::Stats) {
    let mut u = Inputs::RATED;
    let mut s = State::at_rest(p, &u).unwrap();
    let mut st = Stepper::new(1e-6, p.formulation).unwrap();
    for k in 0..1000 {
        if k == 500 {
            u.m_l = 0.8;
        }
        st.advance(p, &u, &mut s, k as f64 * 1e-3, 1e-3).unwrap();
    }
    (s.x[usm_drive_physics::state::OMEGA_R], st.stats())
}

fn benches(c: &mut Criterion) {
    let u = Inputs::RATED;
    for (f, t, h) in [
        (Formulation::Envelope, 20e-3, 1e-3),
        (Formulation::Instantaneous, 2e-3, 1e-4),
    ] {
        let p = params(f);
        let s = state_after(&p, t, h);
        c.bench_function(&format!("rhs {f:?}"), |b| {
            b.iter(|| rhs(black_box(&p), &u, &s.level, black_box(&s.x)))
        });
        c.bench_function(&format!("jacobian {f:?}"), |b| {
            b.iter(|| jacobian(black_box(&p), &u, black_box(&s.x)))
        });
    }
    let p = params(Formulation::Envelope);
    let (w, stats) = envelope_second(&p);
    println!("envelope 1 s at 1 ms: omega_R {w} rad/s at the end, {stats:?}");
    let mut g = c.benchmark_group("run");
    g.sample_size(10);
    g.bench_function("envelope 1 s at 1 ms", |b| {
        b.iter(|| envelope_second(black_box(&p)))
    });
    g.finish();
}

criterion_group!(drive, benches);
criterion_main!(drive);
