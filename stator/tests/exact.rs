//! The exact propagator (matrix exponential of the augmented LTI system)
//! against fine RK4 integrations of the crate's own right-hand sides:
//! the fundamental source as an oscillator, the square wave split at its
//! switching instants inside a step, and the envelope with held phasors.
mod common;
use common::{drive, rk4};
use std::f64::consts::PI;
use usm_stator::complex::C64;
use usm_stator::exact::{self, NI};
use usm_stator::instantaneous::{self as inst, idx, Inputs};
use usm_stator::{envelope, source, StatorParams, Waveform};

/// Largest difference over the 8 phase states, each relative to its peak
/// over the reference run.
fn worst(a: &[[f64; 8]], b: &[[f64; 8]]) -> f64 {
    (0..8)
        .map(|s| {
            let peak = a.iter().map(|x| x[s].abs()).fold(0.0, f64::max);
            let d = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x[s] - y[s]).abs())
                .fold(0.0, f64::max);
            d / peak
        })
        .fold(0.0, f64::max)
}

const F_D: [f64; 2] = [50.0, -30.0];
const PERIODS: usize = 30;
/// Communication steps per carrier period for the exact runs: 7 (not a
/// divisor of the switching pattern), so switchings fall inside steps.
const STEPS: usize = 7;

fn reference(p: &StatorParams, v_dc: f64) -> Vec<[f64; 8]> {
    let d = drive(v_dc);
    let inp = Inputs { drive: d, f_d: F_D };
    let fine = 2800; // per period: a multiple of 4 (switchings on step boundaries) and of 7
    let h = 1.0 / d.f_s / fine as f64;
    let mut x = [0.0; 9];
    let mut out = Vec::new();
    for n in 0..PERIODS * fine {
        let v = (p.waveform == Waveform::Square).then(|| {
            let th = x[8] + 0.5 * h * d.omega();
            [0, 1].map(|q| source::voltage(Waveform::Square, &d, th, q))
        });
        let f = |y: &[f64; 9]| match v {
            None => inst::rhs(p, y, &inp),
            Some(v) => {
                let mut dx = [0.0; 9];
                for q in 0..2 {
                    let b = inst::phase_rhs(&p.phase[q], y, q, v[q], F_D[q]);
                    dx[4 * q..4 * q + 4].copy_from_slice(&b);
                }
                dx[8] = d.omega();
                dx
            }
        };
        rk4(&f, &mut x, h);
        // exact θ, as the exact run has it
        x[8] = (n + 1) as f64 * h * d.omega();
        if (n + 1) % (fine / STEPS) == 0 {
            out.push(x[..8].try_into().unwrap());
        }
    }
    out
}

fn exact_run(p: &StatorParams, v_dc: f64) -> Vec<[f64; 8]> {
    let d = drive(v_dc);
    let h = 1.0 / d.f_s / STEPS as f64;
    let ph = p.phase[0];
    let sine = exact::inst_transition(&ph, d.omega(), h);
    // the matrix for the recurring lengths, the series for the others, as the FMU does
    let mut phi = |tau: f64, reuse: bool, z: &[f64; NI]| match reuse {
        true => exact::apply(&exact::inst_transition(&ph, 0.0, tau), z),
        false => exact::inst_expv(&ph, tau, z),
    };
    let mut x = [[0.0; 4]; 2];
    let mut out = Vec::new();
    for n in 0..PERIODS * STEPS {
        let theta = n as f64 * h * d.omega();
        for q in 0..2 {
            let th = d.phase_of(theta, q);
            match p.waveform {
                Waveform::Square => exact::square_phase_step(
                    &mut x[q],
                    F_D[q],
                    (th, d.omega(), h),
                    0.5 * v_dc,
                    &mut phi,
                ),
                Waveform::Fundamental => exact::sine_phase_step(
                    &mut x[q],
                    F_D[q],
                    source::fundamental_amplitude(v_dc),
                    th,
                    &sine,
                ),
            }
        }
        let mut s = [0.0; 8];
        s[..4].copy_from_slice(&x[0]);
        s[4..].copy_from_slice(&x[1]);
        out.push(s);
    }
    out
}

fn check(w: Waveform, bound: f64) {
    let p = StatorParams::default().with_waveform(w);
    let (a, b) = (reference(&p, 65.3), exact_run(&p, 65.3));
    assert_eq!(a.len(), b.len());
    let e = worst(&a, &b);
    println!("{w:?}: exact vs RK4 (T/2800), worst state error relative to its peak: {e:.2e}");
    assert!(e < bound, "{e}");
    // the run is a start-up: the states grew far from rest
    let w_peak = a
        .iter()
        .map(|x| x[idx(0, inst::W)].abs())
        .fold(0.0, f64::max);
    assert!(w_peak > 1e-7, "{w_peak}");
}

#[test]
fn fundamental_source_is_exact() {
    check(Waveform::Fundamental, 1e-9);
}

#[test]
fn square_wave_split_at_switchings_is_exact() {
    check(Waveform::Square, 1e-9);
}

/// The envelope with the source and force phasors held: exact steps of
/// 0.1 ms against RK4 at 0.1 µs of `phase_zdot`.
#[test]
fn envelope_with_held_phasors_is_exact() {
    let p = StatorParams::default();
    let ph = p.phase[0];
    let d = drive(65.3);
    let omega = d.omega();
    let v = source::phasor(&d, 0);
    let f = C64::new(-40.0, 25.0);
    let h = 1e-4;
    let phi = exact::env_transition(&ph, omega, C64::ZERO, h);
    let mut z = [0.0; 4];
    let mut x = [0.0; 9];
    let zdot = |y: &[f64; 9]| {
        let zd = envelope::phase_zdot(&ph, omega, y, 0, v, f);
        let mut dx = [0.0; 9];
        dx[..4].copy_from_slice(&[zd[0].re, zd[0].im, zd[1].re, zd[1].im]);
        dx
    };
    let mut worst: f64 = 0.0;
    let mut peak: f64 = 0.0;
    for _ in 0..50 {
        exact::envelope_phase_step(&mut z, v, f, &phi);
        for _ in 0..1000 {
            rk4(&zdot, &mut x, h / 1000.0);
        }
        for s in 0..4 {
            worst = worst.max((z[s] - x[s]).abs() / 2e-6);
            peak = peak.max(x[s].abs() / 2e-6);
        }
    }
    println!(
        "envelope: exact (0.1 ms) vs RK4 (0.1 µs): {worst:.2e} of the nominal, peak {peak:.2}"
    );
    assert!(peak > 0.1);
    assert!(worst < 1e-9 * peak, "{worst}");
}

/// θ exactly on a switching instant (rounding just short) counts as past it.
#[test]
fn half_period_takes_a_switching_instant_rounded_short() {
    let k = 123_456.0;
    let theta = k * PI * (1.0 - 1e-15);
    assert_eq!(exact::half_period(theta), k);
    assert_eq!(exact::half_period(k * PI + 0.5), k);
    assert_eq!(exact::level(k), 1.0);
    assert_eq!(exact::level(k + 1.0), -1.0);
    let _ = NI;
}

/// The series propagation equals the Padé matrix exponential times the
/// vector, for short, half-period and long (sub-stepped) intervals.
#[test]
fn series_propagation_equals_the_matrix_exponential() {
    let ph = StatorParams::default().phase[0];
    let z = [0.3, -120.0, 7e-7, 0.2, 32.65, 0.0, 80.0];
    let scale = [0.6, 150.0, 1e-6, 0.3, 40.0, 40.0, 100.0];
    // 1e-4, 2e-4: many sub-steps of the series; 1e-3: beyond
    // MAX_SERIES_SUBSTEPS, the matrix exponential itself
    for tau in [1e-9, 3.3e-6, 0.5 / 45e3, 1e-4, 2e-4, 1e-3] {
        let a = exact::inst_expv(&ph, tau, &z);
        let b = exact::apply(&exact::inst_transition(&ph, 0.0, tau), &z);
        let e = (0..NI)
            .map(|k| (a[k] - b[k]).abs() / scale[k])
            .fold(0.0, f64::max);
        println!("tau = {tau:e}: series vs Pade {e:.1e} of the nominals");
        assert!(e < 1e-11, "{tau}: {e}");
    }
}

/// A stiff mode (k = 7.35e14 N/m, within the XML's bounds; found by the
/// fuzzer, where a 10 µs step took seconds: the series' sub-steps grew with
/// the norm) is propagated, and its energy integrated, with bounded work and
/// the same result as the matrix forms.
#[test]
fn a_stiff_mode_costs_bounded_work() {
    let mut ph = StatorParams::default().phase[0];
    ph.k = 7.35e14;
    let z = [0.3, -120.0, 7e-10, 0.2, 32.65, 0.0, 80.0];
    let t = std::time::Instant::now();
    let a = exact::inst_expv(&ph, 1e-5, &z);
    let (e, z1) = usm_stator::ledger::inst_energies_series(&ph, 1e-5, &z);
    let dt = t.elapsed();
    let b = exact::apply(&exact::inst_transition(&ph, 0.0, 1e-5), &z);
    let f = usm_stator::ledger::inst_energies_from_forms(
        &usm_stator::ledger::inst_forms(&ph, 0.0, 1e-5),
        &z,
    );
    assert!(a.iter().chain(&e).all(|v| v.is_finite()));
    assert_eq!(a, b);
    assert_eq!(z1, a);
    assert_eq!(e, f);
    // a hang detector for a debug build, not a benchmark (it was seconds)
    assert!(dt < std::time::Duration::from_secs(2), "{dt:?}");
}
