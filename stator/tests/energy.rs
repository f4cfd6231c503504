//! The energy chain closes: ∫p_in = ∫(copper + dielectric + damping) +
//! ∫p_contact + ΔE, the power terms integrated along the run with the same
//! RK4 stages as the states.
mod common;
use common::{drive, rated_v_dc, rk4, D_C, K_C};
use usm_stator::instantaneous::{self as inst, idx, Inputs, Powers, W, W_DOT};
use usm_stator::{source, StatorParams, Waveform};

/// Augmented state: 9 model states, then ∫p_in, ∫copper, ∫dielectric,
/// ∫damping, ∫contact (both phases summed).
type Aug = [f64; 14];

fn aug_rhs(p: &StatorParams, x: &Aug, inp: &Inputs, v_s: Option<[f64; 2]>) -> Aug {
    let mut s = [0.0; 9];
    s.copy_from_slice(&x[..9]);
    let mut inp = *inp;
    // the linear stand-in for the contact
    inp.f_d = [0, 1].map(|q| -K_C * s[idx(q, W)] - D_C * s[idx(q, W_DOT)]);
    let mut out = [0.0; 14];
    let pw: [Powers; 2] = match v_s {
        None => {
            out[..9].copy_from_slice(&inst::rhs(p, &s, &inp));
            inst::powers(p, &s, &inp)
        }
        Some(v) => {
            for q in 0..2 {
                let b = inst::phase_rhs(&p.phase[q], &s, q, v[q], inp.f_d[q]);
                out[4 * q..4 * q + 4].copy_from_slice(&b);
            }
            out[8] = inp.drive.omega();
            [0, 1].map(|q| inst::phase_powers(&p.phase[q], &s, q, v[q], inp.f_d[q]))
        }
    };
    for ph in pw {
        out[9] += ph.p_in;
        out[10] += ph.p_copper;
        out[11] += ph.p_dielectric;
        out[12] += ph.p_damping;
        out[13] += ph.p_contact;
    }
    out
}

fn check(p: &StatorParams, square: bool) {
    let d = drive(rated_v_dc(p));
    let inp = Inputs {
        drive: d,
        f_d: [0.0; 2],
    };
    let steps = 200; // a multiple of 4: every switching instant (θ, θ+90° on kπ) is a step boundary
    let h = 1.0 / d.f_s / steps as f64;
    let mut x: Aug = [0.0; 14];
    for _ in 0..300 * steps {
        // square wave: held at its value in the middle of the step
        let v = square.then(|| {
            let th = x[8] + 0.5 * h * d.omega();
            [0, 1].map(|q| source::voltage(Waveform::Square, &d, th, q))
        });
        let f = |y: &Aug| aug_rhs(p, y, &inp, v);
        rk4(&f, &mut x, h);
    }
    let mut s = [0.0; 9];
    s.copy_from_slice(&x[..9]);
    let e: f64 = inst::stored_energy(p, &s).iter().sum();
    let resid = x[9] - x[10] - x[11] - x[12] - x[13] - e;
    println!(
        "square {square}: E_in {:.6e} J, copper {:.4e}, dielectric {:.4e}, damping {:.4e}, contact {:.4e}, stored {:.4e}, residual/E_in {:.2e}",
        x[9], x[10], x[11], x[12], x[13], e, resid / x[9]
    );
    assert!(resid.abs() < 1e-4 * x[9]);
    // every term matters: leaving one out would fail the balance
    for term in [x[10], x[11], x[12], x[13], e] {
        assert!(term > 1e-3 * x[9]);
    }
}

#[test]
fn energy_chain_closes_square_wave() {
    check(&StatorParams::default(), true);
}

#[test]
fn energy_chain_closes_fundamental() {
    check(
        &StatorParams::default().with_waveform(Waveform::Fundamental),
        false,
    );
}
