//! Shared test helpers: a fixed-step RK4 and the linear stand-in for the
//! contact.
#![allow(dead_code)]
use usm_stator::envelope;
use usm_stator::{Drive, StatorParams};

/// One classical RK4 step of ẋ = f(x).
pub fn rk4<const N: usize>(f: &dyn Fn(&[f64; N]) -> [f64; N], x: &mut [f64; N], h: f64) {
    let add = |a: &[f64; N], b: &[f64; N], s: f64| {
        let mut c = *a;
        for i in 0..N {
            c[i] += s * b[i];
        }
        c
    };
    let k1 = f(x);
    let k2 = f(&add(x, &k1, h / 2.0));
    let k3 = f(&add(x, &k2, h / 2.0));
    let k4 = f(&add(x, &k3, h));
    for i in 0..N {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// Linear stand-in for the contact at the rated point: modal stiffness of an
/// ideal wave at k x0 = 0.695π, n (c_N/k)(q − ½ sin 2q), and a damping that
/// dissipates the tangential input power ⟨p_t⟩ ≈ 7.7 W at 45 kHz, ŵ = 0.98 µm
/// (d_c = p_t/(ω² ŵ²)). N/m and N·s/m.
pub const K_C: f64 = 2.61e8;
pub const D_C: f64 = 100.9;

/// Nominal drive: 45 kHz, ideal-wave phase shift +90°.
pub fn drive(v_dc: f64) -> Drive {
    Drive {
        f_s: 45e3,
        v_dc,
        phase_shift: std::f64::consts::FRAC_PI_2,
        v_ratio2: 1.0,
    }
}

/// The DC-link voltage that gives ŵ = 0.98 µm in steady state with the
/// linear load (the closed-form steady state is linear in V_dc).
pub fn rated_v_dc(p: &StatorParams) -> f64 {
    let x = envelope::steady_state_linear_load(p, &drive(1.0), K_C, D_C, 0.0);
    0.98e-6 / envelope::modal_amplitudes(&x).w_hat[0]
}

/// Fourier phasor (sin, cos components) of samples over exactly one period,
/// trapezoid on a uniform periodic grid (θ_k, x_k), k = 0..n-1.
pub fn fourier(theta: &[f64], x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (mut s, mut c) = (0.0, 0.0);
    for (t, v) in theta.iter().zip(x) {
        s += v * t.sin();
        c += v * t.cos();
    }
    (2.0 * s / n, 2.0 * c / n)
}
