//! The envelope formulation against the instantaneous one: same parameters,
//! fundamental-only source, the linear load −k_c w − d_c ẇ standing in for
//! the contact (instantaneous: the force itself; envelope: the coefficients
//! a contact would return for it, −k_c ŵ and −d_c ω ŵ).
mod common;
use common::{drive, fourier, rated_v_dc, rk4, D_C, K_C};
use usm_stator::envelope::{self as env, linear_load_coefficients};
use usm_stator::instantaneous::{self as inst, idx, I_L, W, W_DOT};
use usm_stator::{Drive, StatorParams, Waveform};

struct Run {
    /// per period k: instantaneous (Fourier over period k) and envelope (at
    /// the start of period k+1) phasors of w1, w2, i1, i2
    inst: Vec<[(f64, f64); 4]>,
    env: Vec<[(f64, f64); 4]>,
    env_energy_resid: f64,
    env_e_in: f64,
}

fn env_inputs(x: &[f64; 9], d: &Drive) -> env::Inputs {
    env::Inputs {
        drive: *d,
        coeffs: linear_load_coefficients(x, d.omega(), K_C, D_C),
    }
}

/// Both models from rest; at period `step_at` f_s jumps to `f2`.
fn run(p: &StatorParams, periods: usize, step_at: usize, f2: f64) -> Run {
    let mut d = drive(rated_v_dc(p));
    let steps = 200;
    let env_sub = 10; // envelope: 10 steps per carrier period
    let (mut xi, mut xe) = ([0.0; 9], [0.0; 9]);
    let mut out = Run {
        inst: vec![],
        env: vec![],
        env_energy_resid: 0.0,
        env_e_in: 0.0,
    };
    let e0: f64 = 0.0;
    let mut e_in = 0.0;
    let mut e_out = 0.0;
    for k in 0..periods {
        if k == step_at {
            d.f_s = f2;
        }
        let h = 1.0 / d.f_s / steps as f64;
        let fi = |x: &[f64; 9]| {
            let f_d = [0, 1].map(|q| -K_C * x[idx(q, W)] - D_C * x[idx(q, W_DOT)]);
            inst::rhs(p, x, &inst::Inputs { drive: d, f_d })
        };
        let (mut th, mut sig) = (vec![], vec![vec![]; 4]);
        for _ in 0..steps {
            th.push(xi[8]);
            for (j, s) in [idx(0, W), idx(1, W), idx(0, I_L), idx(1, I_L)]
                .iter()
                .enumerate()
            {
                sig[j].push(xi[*s]);
            }
            rk4(&fi, &mut xi, h);
        }
        out.inst.push([0, 1, 2, 3].map(|j| fourier(&th, &sig[j])));
        let he = 1.0 / d.f_s / env_sub as f64;
        let fe = |x: &[f64; 9]| env::rhs(p, x, &env_inputs(x, &d));
        let net = |x: &[f64; 9]| {
            let pw = env::powers(p, x, &env_inputs(x, &d));
            let pin: f64 = pw.iter().map(|w| w.p_in).sum();
            (pin, pin - pw.iter().map(|w| w.net()).sum::<f64>())
        };
        for _ in 0..env_sub {
            // trapezoid for the envelope's (slow) power terms
            let (a_in, a_out) = net(&xe);
            rk4(&fe, &mut xe, he);
            let (b_in, b_out) = net(&xe);
            e_in += 0.5 * he * (a_in + b_in);
            e_out += 0.5 * he * (a_out + b_out);
        }
        let ph = env::phasors(p, &xe, &env_inputs(&xe, &d));
        out.env
            .push([ph[0].w, ph[1].w, ph[0].i_l, ph[1].i_l].map(|z| (z.re, z.im)));
    }
    let e_end: f64 = env::stored_energy(p, &xe, &env_inputs(&xe, &d))
        .iter()
        .sum();
    out.env_energy_resid = e_in - e_out - (e_end - e0);
    out.env_e_in = e_in;
    out
}

fn rel(a: (f64, f64), b: (f64, f64), scale: f64) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1) / scale
}

#[test]
fn envelope_agrees_with_instantaneous_start_up() {
    let p = StatorParams::default().with_waveform(Waveform::Fundamental);
    let r = run(&p, 400, usize::MAX, 0.0);
    let last = r.inst.len() - 1;
    let scale: [f64; 4] = [0, 1, 2, 3].map(|j| r.inst[last][j].0.hypot(r.inst[last][j].1));
    // the start-up overshoots (the LC rings up before the mode's motional
    // current builds): the transient is judged against each signal's peak
    let peak: [f64; 4] = [0, 1, 2, 3].map(|j| {
        r.inst
            .iter()
            .map(|z| z[j].0.hypot(z[j].1))
            .fold(0.0, f64::max)
    });
    let mut worst = [0.0f64; 4];
    for k in 0..r.inst.len() {
        for j in 0..4 {
            // the instantaneous Fourier phasor is the mean over period k, the
            // envelope's is at its end: compare with the envelope's mean
            // (average of the ends of periods k−1 and k)
            let e_prev = if k == 0 { (0.0, 0.0) } else { r.env[k - 1][j] };
            let e_mid = (
                0.5 * (e_prev.0 + r.env[k][j].0),
                0.5 * (e_prev.1 + r.env[k][j].1),
            );
            worst[j] = worst[j].max(rel(r.inst[k][j], e_mid, peak[j]));
        }
    }
    let end: [f64; 4] = [0, 1, 2, 3].map(|j| rel(r.inst[last][j], r.env[last][j], scale[j]));
    println!(
        "steady w_hat {:.4e} m, |i| {:.4} A; peaks {peak:?}",
        scale[0], scale[2]
    );
    println!("start-up, worst over the run / peak (w1, w2, i1, i2): {worst:?}");
    println!("steady state (period 400): {end:?}");
    println!(
        "envelope energy balance residual / E_in over the run: {:.2e}",
        r.env_energy_resid / r.env_e_in
    );
    // The averaging error scales with how fast the envelope moves relative to
    // the carrier, |Z̈|/(ω|Ż|): in this start-up the envelope beats at the
    // splitting of the coupled LC/modal resonances, of order k_eff·ω.
    let bound = p.phase[0].k_eff();
    for j in 0..4 {
        assert!(end[j] < 1e-5, "steady state {j}: {}", end[j]);
        assert!(worst[j] < bound, "transient {j}: {} vs {bound}", worst[j]);
    }
}

#[test]
fn frequency_step_envelope_and_instantaneous_agree() {
    let p = StatorParams::default().with_waveform(Waveform::Fundamental);
    let r = run(&p, 700, 250, 44.6e3);
    let last = r.inst.len() - 1;
    let end: [f64; 4] = [0, 1, 2, 3].map(|j| {
        let s = r.inst[last][j].0.hypot(r.inst[last][j].1);
        rel(r.inst[last][j], r.env[last][j], s)
    });
    println!("after a step 45 -> 44.6 kHz, settled: {end:?}");
    for e in end {
        assert!(e < 1e-5);
    }
}

/// Square wave in the instantaneous model: the network is linear, so the
/// harmonics of the square wave leave the fundamentals untouched — they must
/// equal the envelope's steady state (which uses (4/π)(V_dc/2)). Prints what
/// the envelope leaves out: the harmonic content of current, terminal voltage
/// and displacement.
#[test]
fn square_wave_fundamentals_equal_envelope() {
    use usm_stator::source;
    let p = StatorParams::default();
    let d = drive(rated_v_dc(&p));
    let steps = 400; // multiple of 4: switchings of both phases on step boundaries
    let h = 1.0 / d.f_s / steps as f64;
    let mut x = [0.0; 9];
    let mut last: Vec<(f64, [f64; 3])> = vec![];
    for k in 0..600 * steps {
        let th = x[8] + 0.5 * h * d.omega();
        let v = [0, 1].map(|q| source::voltage(Waveform::Square, &d, th, q));
        let f = |y: &[f64; 9]| {
            let mut out = [0.0; 9];
            for q in 0..2 {
                let f_d = -K_C * y[idx(q, W)] - D_C * y[idx(q, W_DOT)];
                let b = inst::phase_rhs(&p.phase[q], y, q, v[q], f_d);
                out[4 * q..4 * q + 4].copy_from_slice(&b);
            }
            out[8] = d.omega();
            out
        };
        if k >= 599 * steps {
            let o = inst::outputs(
                &p,
                &x,
                &inst::Inputs {
                    drive: d,
                    f_d: [0.0; 2],
                },
            );
            last.push((x[8], [o[0].i_l, o[0].u, o[0].w]));
        }
        rk4(&f, &mut x, h);
    }
    let xe = env::steady_state_linear_load(&p, &d, K_C, D_C, 0.0);
    let ph = env::phasors(&p, &xe, &env_inputs(&xe, &d))[0];
    let th: Vec<f64> = last.iter().map(|s| s.0).collect();
    for (j, (name, z)) in [("i", ph.i_l), ("u", ph.u), ("w", ph.w)].iter().enumerate() {
        let sig: Vec<f64> = last.iter().map(|s| s.1[j]).collect();
        let (fs, fc) = fourier(&th, &sig);
        let err = (fs - z.re).hypot(fc - z.im) / z.abs();
        let ms: f64 = sig.iter().map(|v| v * v).sum::<f64>() / sig.len() as f64;
        let harm =
            (ms - 0.5 * (fs * fs + fc * fc)).max(0.0).sqrt() / (0.5f64).sqrt() / fs.hypot(fc);
        println!("square wave {name}: fundamental vs envelope {err:.1e}, harmonics rms / fundamental rms {harm:.2e}");
        assert!(err < 1e-4);
    }
}
