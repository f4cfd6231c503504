//! The analytic Jacobians against central finite differences, and the
//! phasor ↔ contact conventions.
use std::f64::consts::PI;
use usm_stator::envelope::{self as env, Coefficients};
use usm_stator::instantaneous::{self as inst, STATES};
use usm_stator::{Drive, StatorParams, Waveform};

fn fd_check<F: Fn(&[f64; 9]) -> [f64; 9]>(
    f: F,
    j: &[[f64; 9]; 9],
    x: &[f64; 9],
    scale: &[f64; 9],
) -> f64 {
    let mut worst: f64 = 0.0;
    for c in 0..9 {
        let h = 1e-6 * scale[c];
        let (mut xp, mut xm) = (*x, *x);
        xp[c] += h;
        xm[c] -= h;
        let (fp, fm) = (f(&xp), f(&xm));
        for r in 0..9 {
            let fd = (fp[r] - fm[r]) / (2.0 * h);
            let norm = (0..9)
                .map(|k| (j[r][k] * scale[k]).abs())
                .fold(1e-300, f64::max);
            worst = worst.max((fd - j[r][c]).abs() * scale[c] / norm);
        }
    }
    worst
}

fn drive() -> Drive {
    Drive {
        f_s: 45.2e3,
        v_dc: 80.0,
        phase_shift: 1.3,
        v_ratio2: 0.93,
    }
}

#[test]
fn instantaneous_jacobian_exact() {
    let p = StatorParams::default().with_waveform(Waveform::Fundamental);
    let inp = inst::Inputs {
        drive: drive(),
        f_d: [3.0, -2.0],
    };
    let scale = STATES.map(|s| s.2);
    let x = [0.3, 120.0, 0.7e-6, -0.2, -0.5, 80.0, -0.4e-6, 0.25, 2.1];
    let j = inst::jacobian(&p, &x, &inp);
    let e = fd_check(|y| inst::rhs(&p, y, &inp), &j, &x, &scale);
    println!("instantaneous Jacobian vs FD: {e:.1e}");
    assert!(e < 1e-8);
}

#[test]
fn envelope_jacobian_exact() {
    let p = StatorParams::default();
    let inp = env::Inputs {
        drive: drive(),
        coeffs: Coefficients {
            f_sin: [-250.0, -240.0],
            f_cos: [-28.0, -30.0],
        },
    };
    let scale = env::STATES.map(|s| s.2);
    let x = [
        1.1e-6, -0.4e-6, 0.6e-6, 0.5e-6, -0.3e-6, 0.9e-6, -0.2e-6, 0.8e-6, 0.7,
    ];
    let j = env::jacobian(&p, &x, &inp);
    let e = fd_check(|y| env::rhs(&p, y, &inp), &j, &x, &scale);
    println!("envelope Jacobian vs FD: {e:.1e}");
    assert!(e < 1e-7);
}

/// W1 = ŵ1 e^{jφ1}, W2 = ŵ2 e^{j(φ1+φm)} reconstructs the contact's
/// w1 = ŵ1 sin θ1, w2 = ŵ2 sin(θ1 + φm); the coefficients come back as a
/// force F_di = sin_i sin θi + cos_i cos θi, whose mean power into the mode is
/// ½ω ŵi cos_i.
#[test]
fn phasor_contact_conventions() {
    let (w1, w2, phi1, phim): (f64, f64, f64, f64) = (0.9e-6, 1.05e-6, 0.4, -PI / 2.0 + 0.1);
    let mut x = [0.0; 9];
    x[env::idx(0, env::W_S)] = w1 * phi1.cos();
    x[env::idx(0, env::W_C)] = w1 * phi1.sin();
    x[env::idx(1, env::W_S)] = w2 * (phi1 + phim).cos();
    x[env::idx(1, env::W_C)] = w2 * (phi1 + phim).sin();
    let a = env::modal_amplitudes(&x);
    assert!((a.w_hat[0] - w1).abs() < 1e-18 && (a.w_hat[1] - w2).abs() < 1e-18);
    assert!((a.phi_m - phim).abs() < 1e-14 && (a.phi_1 - phi1).abs() < 1e-14);
    let c = Coefficients {
        f_sin: [-200.0, -190.0],
        f_cos: [-25.0, -27.0],
    };
    let f = env::phasor_forces(&x, &c);
    let om = 2.0 * PI * 45e3;
    let n = 1000;
    let mut pow = [0.0; 2];
    for k in 0..n {
        let th = 2.0 * PI * k as f64 / n as f64;
        let t1 = th + phi1;
        let ti = [t1, t1 + phim];
        let wh = [w1, w2];
        for i in 0..2 {
            assert!((env::at(env::w_phasors(&x)[i], th) - wh[i] * ti[i].sin()).abs() < 1e-18);
            let fi = c.f_sin[i] * ti[i].sin() + c.f_cos[i] * ti[i].cos();
            assert!((env::at(f[i], th) - fi).abs() < 1e-10);
            pow[i] += fi * wh[i] * om * ti[i].cos() / n as f64;
        }
    }
    for i in 0..2 {
        let wh = [w1, w2][i];
        assert!((pow[i] - 0.5 * om * wh * c.f_cos[i]).abs() < 1e-9 * pow[i].abs());
    }
}
