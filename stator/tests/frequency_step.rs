//! A step of the switching frequency keeps the carrier phase, and with it
//! the source voltage and every state, continuous.
mod common;
use common::{drive, rk4};
use std::f64::consts::TAU;
use usm_stator::instantaneous::{self as inst, Inputs};
use usm_stator::{envelope as env, source, StatorParams, Waveform};

#[test]
fn frequency_step_keeps_phase_continuous() {
    let p = StatorParams::default().with_waveform(Waveform::Fundamental);
    let mut inp = Inputs {
        drive: drive(60.0),
        f_d: [0.0; 2],
    };
    let h = 1.0 / 45e3 / 200.0;
    let mut x = [0.0; 9];
    x[8] = 0.3; // θ0
    let n1 = 2037; // not a whole number of periods
    for _ in 0..n1 {
        let f = |y: &[f64; 9]| inst::rhs(&p, y, &inp);
        rk4(&f, &mut x, h);
    }
    let t1 = n1 as f64 * h;
    let before = x;
    let v_before = source::voltage(p.waveform, &inp.drive, x[8], 1);
    inp.drive.f_s = 46e3;
    let v_after = source::voltage(p.waveform, &inp.drive, x[8], 1);
    // θ is a state: the source does not jump...
    assert_eq!(v_before, v_after);
    // ...whereas a source written as sin(2π f_s t + Δ) would
    let naive = |f: f64| {
        source::fundamental_amplitude(60.0) * (TAU * f * t1 + 0.3 + inp.drive.phase_shift).sin()
    };
    println!(
        "v_s at the step: {v_before:.6} V; a sin(2π f_s t) source would jump by {:.3} V",
        naive(46e3) - naive(45e3)
    );
    assert!((naive(46e3) - naive(45e3)).abs() > 1.0);
    let n2 = 500;
    for _ in 0..n2 {
        let f = |y: &[f64; 9]| inst::rhs(&p, y, &inp);
        rk4(&f, &mut x, h);
    }
    // θ(t) = θ(t1) + 2π f_s,new (t − t1)
    let expect = before[8] + TAU * 46e3 * n2 as f64 * h;
    assert!((x[8] - expect).abs() < 1e-12 * expect);
    // nothing but θ̇ sees f_s directly: every other derivative is the same
    // just before and just after the step, so no state's slope jumps
    let mut old = inp;
    old.drive.f_s = 45e3;
    let (d0, d1) = (inst::rhs(&p, &before, &old), inst::rhs(&p, &before, &inp));
    assert_eq!(d0[..8], d1[..8]);
}

/// Envelope: the phasors and θ are states, so the reconstructed displacement
/// w = Im{W e^{jθ}} cannot jump. The velocity phasor jωW + Ẇ does depend on
/// ω, but to first order the step's Ẇ = S⁻¹(H(ω) − H(ω'))W ≈ −jΔω W cancels
/// the change of jωW: what is left, O((Δω/ω)²), is the averaging error of a
/// step (the instantaneous model's velocity is continuous).
#[test]
fn envelope_at_frequency_step() {
    let p = StatorParams::default();
    let mut d = drive(60.0);
    let x = env::steady_state_linear_load(&p, &d, 0.0, 0.0, 1.234);
    let coeffs = Default::default();
    let before = env::phasors(&p, &x, &env::Inputs { drive: d, coeffs });
    d.f_s = 46e3;
    let after = env::phasors(&p, &x, &env::Inputs { drive: d, coeffs });
    assert_eq!(env::at(before[1].w, x[8]), env::at(after[1].w, x[8]));
    let jump = (after[1].w_dot - before[1].w_dot).abs() / before[1].w_dot.abs();
    println!(
        "envelope velocity phasor jump at a 45 -> 46 kHz step: {jump:.2e} ((Δf/f)² = {:.2e})",
        (1.0f64 / 45.0).powi(2)
    );
    assert!(jump < (1.0f64 / 45.0).powi(2));
    assert_eq!(
        env::rhs(&p, &x, &env::Inputs { drive: d, coeffs })[8],
        TAU * 46e3
    );
}
