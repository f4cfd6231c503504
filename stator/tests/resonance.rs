//! Resonance frequencies and quality factors of the unloaded stator against
//! their closed forms, measured by integrating the ODE.
mod common;
use common::{drive, fourier, rk4};
use std::f64::consts::TAU;
use usm_stator::instantaneous::{self as inst, idx, Inputs, I_L, U_C, W, W_DOT};
use usm_stator::{envelope, StatorDesign, StatorParams, Waveform};

/// Free decay of one oscillator pair (a, b) of state indices, from x0:
/// returns (ω0, Q) measured from upward zero crossings of x[a]: ω_d from
/// their spacing, σ from the energy ½·c·x[b]² at the crossings, which
/// decays exactly as e^{−2σt} from crossing to crossing.
fn ringdown(p: &StatorParams, x0: [f64; 9], a: usize, b: usize, periods: usize) -> (f64, f64) {
    let inp = Inputs {
        drive: drive(0.0),
        f_d: [0.0; 2],
    };
    let f = |x: &[f64; 9]| inst::rhs(p, x, &inp);
    let om = p.phase[0].omega_mech().max(p.phase[0].omega_lc());
    let h = TAU / om / 400.0;
    let mut x = x0;
    let mut t = 0.0;
    let mut crossings: Vec<(f64, f64)> = Vec::new();
    for _ in 0..periods * 400 {
        let prev = x;
        rk4(&f, &mut x, h);
        if prev[a] < 0.0 && x[a] >= 0.0 {
            let s = -prev[a] / (x[a] - prev[a]);
            let vb = prev[b] + s * (x[b] - prev[b]);
            crossings.push((t + s * h, vb * vb));
        }
        t += h;
    }
    let (t0, e0) = crossings[1];
    let (t1, e1) = crossings[crossings.len() - 1];
    let cycles = (crossings.len() - 2) as f64;
    let omega_d = TAU * cycles / (t1 - t0);
    let sigma = -(e1 / e0).ln() / (2.0 * (t1 - t0));
    let omega0 = (omega_d * omega_d + sigma * sigma).sqrt();
    (omega0, omega0 / (2.0 * sigma))
}

fn uncoupled() -> StatorParams {
    let mut p = StatorParams::default();
    for ph in p.phase.iter_mut() {
        ph.alpha = 0.0;
    }
    p
}

#[test]
fn mechanical_resonance_and_q_from_free_decay() {
    let p = uncoupled();
    let mut x0 = [0.0; 9];
    x0[idx(0, W)] = 1e-6;
    let (om, q) = ringdown(&p, x0, idx(0, W), idx(0, W_DOT), 300);
    let ph = p.phase[0];
    println!(
        "mechanical: f0 measured {:.3} Hz closed {:.3} Hz, Q measured {:.3} closed {:.3}",
        om / TAU,
        ph.omega_mech() / TAU,
        q,
        ph.q_mech()
    );
    assert!((om / ph.omega_mech() - 1.0).abs() < 1e-5);
    assert!((q / ph.q_mech() - 1.0).abs() < 1e-4);
}

#[test]
fn electrical_series_resonance_and_q_from_free_decay() {
    let p = uncoupled();
    let mut x0 = [0.0; 9];
    x0[idx(1, I_L)] = 0.5;
    let (om, q) = ringdown(&p, x0, idx(1, I_L), idx(1, U_C), 100);
    let ph = p.phase[1];
    println!(
        "electrical: f_LC measured {:.3} Hz closed {:.3} Hz, Q measured {:.4} closed {:.4}",
        om / TAU,
        ph.omega_lc() / TAU,
        q,
        ph.q_lc()
    );
    assert!((om / ph.omega_lc() - 1.0).abs() < 1e-5);
    assert!((q / ph.q_lc() - 1.0).abs() < 1e-4);
}

/// The coupled, unloaded stator fed by the inverter's fundamental: the
/// amplitude ŵ and current amplitude measured after the start-up transient
/// equal the harmonic balance of the network, at frequencies across the
/// mechanical resonance. (Behind the series inductance the response is not a
/// single-resonance curve: the LC and the modal resonance interact, so the
/// closed form to meet is the network's, not a Lorentzian.)
#[test]
fn coupled_frequency_response_matches_harmonic_balance() {
    let p = StatorParams::default().with_waveform(Waveform::Fundamental);
    let fm = p.phase[0].omega_mech() / TAU;
    let bw = fm / p.phase[0].q_mech();
    for df in [-2.0, -0.5, 0.0, 0.5, 2.0] {
        let mut d = drive(10.0);
        d.f_s = fm + df * bw;
        let inp = Inputs {
            drive: d,
            f_d: [0.0; 2],
        };
        let f = |x: &[f64; 9]| inst::rhs(&p, x, &inp);
        let steps = 100;
        let h = 1.0 / d.f_s / steps as f64;
        let mut x = [0.0; 9];
        for _ in 0..1400 * steps {
            rk4(&f, &mut x, h);
        }
        let (mut th, mut w, mut i) = (vec![], vec![], vec![]);
        for _ in 0..steps {
            th.push(x[8]);
            w.push(x[idx(0, W)]);
            i.push(x[idx(0, I_L)]);
            rk4(&f, &mut x, h);
        }
        let (ws, wc) = fourier(&th, &w);
        let (is, ic) = fourier(&th, &i);
        let z = envelope::steady_state_linear_load(&p, &d, 0.0, 0.0, 0.0);
        let ph = envelope::phasors(
            &p,
            &z,
            &envelope::Inputs {
                drive: d,
                coeffs: Default::default(),
            },
        );
        let ew = (ws - ph[0].w.re).hypot(wc - ph[0].w.im) / ph[0].w.abs();
        let ei = (is - ph[0].i_l.re).hypot(ic - ph[0].i_l.im) / ph[0].i_l.abs();
        println!(
            "f_s = f_m {:+.1} bw: w_hat {:.5e} m (closed form {:.5e}), rel. err w {:.1e}, i {:.1e}",
            df,
            ws.hypot(wc),
            ph[0].w.abs(),
            ew,
            ei
        );
        assert!(ew < 1e-4 && ei < 1e-4);
    }
}

#[test]
fn print_default_parameters() {
    let d = StatorDesign::default();
    let s = d.section();
    let ph = d.phase();
    println!("{s:#?}\n{ph:#?}");
    println!(
        "f_m = {:.1} Hz, Q_m = {:.1}, f_LC = {:.1} Hz, Q_LC = {:.2}, k_eff = {:.4}, f_open = {:.1} Hz",
        ph.omega_mech() / TAU,
        ph.q_mech(),
        ph.omega_lc() / TAU,
        ph.q_lc(),
        ph.k_eff(),
        ((ph.k + ph.alpha * ph.alpha / ph.c_p) / ph.m).sqrt() / TAU
    );
    // a = (h_b − z_n) + h_t holds with a positive tooth height
    assert!(s.h_tooth > 0.0);
    assert!((d.h_base - s.z_neutral + s.h_tooth - d.a).abs() < 1e-15);
}

/// Plausibility of the defaults at the rated point: with the linear stand-in
/// for the contact (≈ 7.7 W of tangential input power at ŵ = 0.98 µm,
/// F_N = 400 N) the inverter reaches ŵ at a realistic DC-link voltage and
/// current.
#[test]
fn rated_operating_point() {
    let p = StatorParams::default();
    let v_dc = common::rated_v_dc(&p);
    let d = drive(v_dc);
    let x = envelope::steady_state_linear_load(&p, &d, common::K_C, common::D_C, 0.0);
    let inp = envelope::Inputs {
        drive: d,
        coeffs: envelope::linear_load_coefficients(&x, d.omega(), common::K_C, common::D_C),
    };
    let ph = envelope::phasors(&p, &x, &inp);
    let pw = envelope::powers(&p, &x, &inp);
    let e: f64 = envelope::stored_energy(&p, &x, &inp).iter().sum();
    let a = envelope::modal_amplitudes(&x);
    let m = p.phase[0];
    let f_loaded = ((m.k + common::K_C) / m.m).sqrt() / TAU;
    println!(
        "V_dc {v_dc:.2} V (fundamental {:.2} V), |u| {:.2} V, |i| {:.4} A, w_hat {:.4e} m, phi_m {:.2} deg, loaded f_m {:.1} Hz",
        ph[0].v_s.abs(),
        ph[0].u.abs(),
        ph[0].i_l.abs(),
        a.w_hat[0],
        a.phi_m.to_degrees(),
        f_loaded
    );
    let sum = |f: fn(&usm_stator::instantaneous::Powers) -> f64| pw.iter().map(f).sum::<f64>();
    println!(
        "P_in {:.3} W = copper {:.3} + dielectric {:.3} + damping {:.3} + contact {:.3}; <E> {:.4e} J; contact from coefficients {:.3} W",
        sum(|w| w.p_in),
        sum(|w| w.p_copper),
        sum(|w| w.p_dielectric),
        sum(|w| w.p_damping),
        sum(|w| w.p_contact),
        e,
        envelope::contact_power_from_coefficients(&x, &inp)
    );
    assert!((sum(|w| w.p_contact) / 7.74 - 1.0).abs() < 0.01);
    assert!(sum(|w| w.net()).abs() < 1e-9 * sum(|w| w.p_in));
    assert!(v_dc > 10.0 && v_dc < 400.0 && ph[0].i_l.abs() < 2.0);
    assert!(f_loaded < d.f_s && f_loaded > 0.97 * d.f_s);
}
