//! The rated 20 ms start-up from rest (docs/drive.md, "USMDrive's physics";
//! V_dc 65.3 V, f_s 45 kHz, phase_shift −90°, F_N 400 N, M_L 0.5 N·m), envelope
//! formulation, tolerance 1e-6: the result does not depend on the communication step,
//! agrees with a tight reference, and its ledger closes.
//!
//! Release builds run the whole 20 ms at 10 µs, 0.1 ms, 1 ms and 10 ms
//! (`cargo test --release -p usm_drive_physics --test startup -- --nocapture`);
//! debug builds the first 2 ms at 0.1 ms, 1 ms and 2 ms.
mod common;
use common::run;
use usm_drive_physics::ledger::{closure, stored};
use usm_drive_physics::{envelope, state, DriveParams, Formulation, Inputs, State, Waveform};

#[cfg(not(debug_assertions))]
const T_END: f64 = 20e-3;
#[cfg(debug_assertions)]
const T_END: f64 = 2e-3;
#[cfg(not(debug_assertions))]
const STEPS: [f64; 4] = [10e-6, 0.1e-3, 1e-3, 10e-3];
#[cfg(debug_assertions)]
const STEPS: [f64; 3] = [0.1e-3, 1e-3, 2e-3];

/// ω_R, ŵ1, î1 at a state.
fn signals(p: &DriveParams, s: &State) -> [f64; 3] {
    let u = Inputs::RATED;
    let a = envelope::amplitudes(&s.x);
    let (_, pw) = usm_drive_physics::rhs_and_powers(p, &u, &s.level, &s.x);
    let _ = pw;
    let coeffs = envelope::coefficients(&envelope::contact(p, &u, &s.x), a.phi_m);
    let ph = usm_stator_physics::envelope::phasors(
        &p.stator,
        &usm_drive_physics::stator_x(&s.x),
        &envelope::stator_inputs(&u, coeffs),
    );
    [s.x[state::OMEGA_R], a.w_hat[0], ph[0].i_l.abs()]
}

/// The signals at the multiples of `every` of a run at step h.
fn at_points(p: &DriveParams, tol: f64, h: f64, every: f64) -> Vec<[f64; 3]> {
    let k = (every / h).round() as usize;
    run(p, &Inputs::RATED, tol, h, T_END)
        .iter()
        .step_by(k)
        .map(|(_, s)| signals(p, s))
        .collect()
}

/// The largest deviation of each signal relative to its peak in `a`.
fn deviation(a: &[[f64; 3]], b: &[[f64; 3]]) -> [f64; 3] {
    std::array::from_fn(|i| {
        let peak = a.iter().map(|v| v[i].abs()).fold(0.0, f64::max);
        a.iter()
            .zip(b)
            .map(|(x, y)| (x[i] - y[i]).abs())
            .fold(0.0, f64::max)
            / peak
    })
}

fn params() -> DriveParams {
    common::params(Formulation::Envelope, Waveform::Square)
}

/// (ii): every step agrees with the finest at the coarsest's points
/// within 1e-4 of each signal's peak.
#[test]
fn communication_steps_agree() {
    let p = params();
    let every = *STEPS.last().unwrap();
    let finest = at_points(&p, 1e-6, STEPS[0], every);
    for &h in &STEPS[1..] {
        let d = deviation(&finest, &at_points(&p, 1e-6, h, every));
        println!(
            "step {h:e} s vs {:e} s: omega_R {:.2e}, w1_hat {:.2e}, i1_hat {:.2e}",
            STEPS[0], d[0], d[1], d[2]
        );
        assert!(d.iter().all(|&e| e < 1e-4), "{h}: {d:?}");
    }
}

/// (iv): the 1 ms run (2 ms in debug) against the same right-hand side
/// at tolerance 1e-10, at every 1 ms point: within 1e-4 of each peak.
#[test]
fn agrees_with_a_tight_reference() {
    let p = params();
    let h = STEPS[STEPS.len() - 2];
    let tight = at_points(&p, 1e-10, h, h);
    let d = deviation(&tight, &at_points(&p, 1e-6, h, h));
    println!(
        "tol 1e-6 vs 1e-10 at {h:e} s steps: omega_R {:.2e}, w1_hat {:.2e}, i1_hat {:.2e}",
        d[0], d[1], d[2]
    );
    assert!(d.iter().all(|&e| e < 1e-4), "{d:?}");
}

/// Tolerances at which (iii) asks for closure to 1e-8 of the input: the
/// residual is about 0.2·tol of the input over the 20 ms (1e-6: 2.2e-7,
/// 1e-8: 2.2e-9, 1e-9: 2.3e-10; ledger_trace example), nearly all of it
/// from the first millisecond's beat; over the debug build's 2 ms it is
/// 1.4·tol.
#[cfg(not(debug_assertions))]
const LEDGER_TOLS: [f64; 1] = [1e-8];
#[cfg(debug_assertions)]
const LEDGER_TOLS: [f64; 1] = [1e-9];

/// (iii): the ledger closes to 1e-8 of the input over the run, and each
/// of its four identities on its own; at tolerance 1e-6 to 5·tol.
#[test]
fn ledger_closes() {
    let p = params();
    let u = Inputs::RATED;
    let runs = [(1e-6, 1e-3, 5e-6), (1e-6, 1e-4, 5e-6)]
        .into_iter()
        .chain(LEDGER_TOLS.map(|t| (t, 1e-3, 1e-8)))
        .chain(LEDGER_TOLS.map(|t| (t, 1e-4, 1e-8)));
    for (tol, h, bound) in runs {
        let r = run(&p, &u, tol, h, T_END);
        let (s0, s1) = (&r[0].1, &r.last().unwrap().1);
        let c = closure(
            &s0.energy,
            &stored(&p, &u, &s0.x),
            &s1.energy,
            &stored(&p, &u, &s1.x),
        );
        let rel = |v: f64| v / c.input;
        println!(
            "tol {tol:e}, h {h:e}: input {:.6e} J, residual {:.2e} (stator {:.2e}, port {:.2e}, rotor {:.2e}, axial {:.2e}); losses {:.4}, friction {:.4}, load {:.4}, axial damping {:.2e}, preload {:.2e}, layer/port {:.2e}, dE {:.4}",
            c.input,
            rel(c.residual),
            rel(c.stator_residual),
            rel(c.port_residual),
            rel(c.rotor_residual),
            rel(c.axial_residual),
            rel(c.stator_losses),
            rel(c.friction),
            rel(c.load),
            rel(c.axial_damping),
            rel(c.preload),
            rel(c.layer_and_port),
            rel(c.d_stored.total()),
        );
        for r in [
            c.residual,
            c.stator_residual,
            c.port_residual,
            c.rotor_residual,
            c.axial_residual,
        ] {
            assert!(rel(r).abs() < bound, "tol {tol}, h {h}: {c:?}");
        }
        // every term booked: a term lost would leave its share (≥ 1e-5) open
        assert!(c.stator_losses > 0.0 && c.friction > 0.0 && c.load > 0.0);
        assert!(c.axial_damping > 0.0 && c.preload > 0.0 && c.d_stored.total() > 0.0);
    }
}

/// (iv) against an independent integration: classical RK4 at a fixed
/// 0.2 µs (inside its stability bound for the self-locking contact at
/// standstill, ∂ω̇_R/∂ω_R down to −1e7 1/s) of the same right-hand side
/// from the same state: the 1 ms run at tol 1e-6 within 1e-4 of each peak
/// at every 1 ms point.
#[test]
fn agrees_with_an_independent_integration() {
    let p = params();
    let u = Inputs::RATED;
    let h = 1e-3;
    let ros = at_points(&p, 1e-6, h, h);
    let mut s = State::at_rest(&p, &u).unwrap();
    let dt = 0.2e-6;
    let per = (h / dt).round() as usize;
    let mut rk = vec![signals(&p, &s)];
    let f = |x: &[f64; usm_drive_physics::N]| usm_drive_physics::rhs(&p, &u, &s.level, x);
    for _ in 0..(T_END / h).round() as usize {
        for _ in 0..per {
            let x = s.x;
            let add = |a: &[f64; 13], k: &[f64; 13], c: f64| -> [f64; 13] {
                std::array::from_fn(|i| a[i] + c * k[i])
            };
            let k1 = f(&x);
            let k2 = f(&add(&x, &k1, 0.5 * dt));
            let k3 = f(&add(&x, &k2, 0.5 * dt));
            let k4 = f(&add(&x, &k3, dt));
            s.x =
                std::array::from_fn(|i| x[i] + dt / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
        }
        rk.push(signals(&p, &s));
    }
    let d = deviation(&rk, &ros);
    println!(
        "tol 1e-6 at 1 ms vs RK4 at 0.2 us: omega_R {:.2e}, w1_hat {:.2e}, i1_hat {:.2e}",
        d[0], d[1], d[2]
    );
    assert!(d.iter().all(|&e| e < 1e-4), "{d:?}");
}
