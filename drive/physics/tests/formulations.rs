//! (v) Formulation 1 (carrier resolved, instantaneous contact) against
//! formulation 2 (envelope, period-averaged contact) over the first
//! milliseconds of the rated start-up, both from rest with the
//! fundamental source (the envelope takes the square wave's fundamental
//! anyway). They differ by the envelope's own approximation (the dropped
//! Z̈: a few per cent in the start-up's beat, docs/stator.md) and the
//! contact's carrier ripple; a coupling of the wrong sign or phase moves
//! ŵ and ω_R by far more (the contact's stiffness is 6 % of the modes',
//! its damping most of their load).
mod common;
use common::{params, run};
use usm_drive_physics::{envelope, instantaneous, state, Formulation, Inputs, State, Waveform};
use usm_stator_physics::envelope::phasors;

const T_END: f64 = 4e-3;
const EVERY: f64 = 0.25e-3;

/// ω_R, ŵ1, î1 of the instantaneous formulation: ŵ1 and î1 as USMStator
/// estimates them (w.hypot(ẇ/ω)).
fn inst_signals(p: &usm_drive_physics::DriveParams, s: &State) -> [f64; 3] {
    let u = Inputs::RATED;
    let omega = u.drive().omega();
    let dx = usm_drive_physics::rhs(p, &u, &s.level, &s.x);
    let m = instantaneous::modal_motion(&s.x);
    [
        s.x[state::OMEGA_R],
        m.w1.hypot(m.w1_dot / omega),
        s.x[0].hypot(dx[0] / omega),
    ]
}

fn env_signals(p: &usm_drive_physics::DriveParams, s: &State) -> [f64; 3] {
    let u = Inputs::RATED;
    let a = envelope::amplitudes(&s.x);
    let c = envelope::coefficients(&envelope::contact(p, &u, &s.x), a.phi_m);
    let ph = phasors(
        &p.stator,
        &usm_drive_physics::stator_x(&s.x),
        &envelope::stator_inputs(&u, c),
    );
    [s.x[state::OMEGA_R], a.w_hat[0], ph[0].i_l.abs()]
}

#[test]
fn instantaneous_and_envelope_agree_to_the_envelopes_approximation() {
    let u = Inputs::RATED;
    let pi = params(Formulation::Instantaneous, Waveform::Fundamental);
    let pe = params(Formulation::Envelope, Waveform::Fundamental);
    let ri = run(&pi, &u, 1e-6, EVERY, T_END);
    let re = run(&pe, &u, 1e-6, EVERY, T_END);
    let a: Vec<_> = ri.iter().map(|(_, s)| inst_signals(&pi, s)).collect();
    let b: Vec<_> = re.iter().map(|(_, s)| env_signals(&pe, s)).collect();
    let whole = deviation(&a, &b, 0);
    let settled = deviation(&a, &b, (3e-3 / EVERY) as usize);
    println!(
        "inst vs env, 0-4 ms: omega_R {:.2e}, w1_hat {:.2e}, i1_hat {:.2e} of the peaks",
        whole[0], whole[1], whole[2]
    );
    println!(
        "inst vs env, 3-4 ms: omega_R {:.2e}, w1_hat {:.2e}, i1_hat {:.2e}",
        settled[0], settled[1], settled[2]
    );
    // measured: 1.3e-2, 3.8e-2, 1.2e-1 and 9.8e-4, 2.2e-3, 1.3e-2; bounds
    // about twice that (with the contact's damping coefficients F_cos of
    // the wrong sign: 8.9e-2, 8.8e-2, 0.46 and 7.2e-2, 4.4e-2, 0.19)
    let (bw, bs) = ([3e-2, 8e-2, 0.25], [2e-3, 5e-3, 3e-2]);
    for i in 0..3 {
        assert!(
            whole[i] < bw[i] && settled[i] < bs[i],
            "{whole:?} {settled:?}"
        );
    }
}

/// The largest deviation of each signal from `from` on, relative to the
/// envelope's peak over the whole run.
fn deviation(a: &[[f64; 3]], b: &[[f64; 3]], from: usize) -> [f64; 3] {
    std::array::from_fn(|i| {
        let peak = b.iter().map(|v| v[i].abs()).fold(0.0, f64::max);
        a.iter()
            .zip(b)
            .skip(from)
            .map(|(x, y)| (x[i] - y[i]).abs())
            .fold(0.0, f64::max)
            / peak
    })
}
