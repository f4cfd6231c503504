//! The inverter's waveforms and switching instants.
use std::f64::consts::PI;
use usm_stator::source::{self, Drive};
use usm_stator::Waveform;

#[test]
fn next_switch_is_the_next_sign_change() {
    let d = Drive {
        f_s: 45e3,
        v_dc: 100.0,
        phase_shift: 1.1,
        v_ratio2: 1.0,
    };
    for k in 0..200 {
        let theta = -7.0 + 0.173 * k as f64;
        for p in 0..2 {
            let ts = source::next_switch(&d, theta, p);
            assert!(ts > theta && ts <= theta + PI + 1e-12);
            let v = |t: f64| source::voltage(Waveform::Square, &d, t, p);
            // constant up to the switching instant, opposite just after it
            assert_eq!(v(theta), v(0.5 * (theta + ts)));
            assert_eq!(v(ts - 1e-9), -v(ts + 1e-9));
        }
    }
}

/// The square wave's fundamental is (4/π)(V_dc/2) and in phase with sin θ_p.
#[test]
fn square_wave_fundamental() {
    let d = Drive {
        f_s: 45e3,
        v_dc: 100.0,
        phase_shift: 0.7,
        v_ratio2: 1.0,
    };
    let n = 100_000;
    for p in 0..2 {
        let (mut s, mut c) = (0.0, 0.0);
        for k in 0..n {
            let th = 2.0 * PI * (k as f64 + 0.5) / n as f64;
            let v = source::voltage(Waveform::Square, &d, th, p);
            s += 2.0 * v * th.sin() / n as f64;
            c += 2.0 * v * th.cos() / n as f64;
        }
        let z = source::phasor(&d, p);
        // midpoint rule across the two jumps per period: each misplaced by at
        // most half a cell, |error| ≤ 2·V_dc·(π/n)/π = 2 V_dc/n
        let tol = 2.0 * d.v_dc / n as f64;
        assert!(
            (s - z.re).abs() < tol && (c - z.im).abs() < tol,
            "{s} {c} {z:?}"
        );
        assert!((z.abs() - 4.0 / PI * 50.0).abs() < 1e-12);
    }
}
