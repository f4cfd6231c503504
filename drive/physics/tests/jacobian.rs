//! The exact Jacobians against central differences of the right-hand side,
//! at states along the rated start-up, in the balanced form
//! J̃_rc = J_rc·nominal_c/nominal_r (so that currents, volts and
//! micrometres weigh alike): every entry within a bound of the largest of
//! its row.
mod common;
use common::{params, run};
use usm_drive_physics::jacobian::jacobian;
use usm_drive_physics::{
    levels_at, nominals, rhs, state, DriveParams, Formulation, Inputs, Waveform, N,
};

/// The largest balanced deviation relative to its row's largest entry.
fn worst(p: &DriveParams, x: &[f64; N], delta: f64) -> f64 {
    let u = Inputs::RATED;
    let level = levels_at(&u.drive(), x[state::THETA]);
    let nom = nominals(p.formulation);
    let j = jacobian(p, &u, x);
    let mut fd = [[0.0; N]; N];
    for c in 0..N {
        if c == state::THETA || c == state::PHI_R {
            continue; // θ: the source's phase, not a solver state; φ_R: enters nothing
        }
        let h = delta * nom[c];
        let (mut a, mut b) = (*x, *x);
        a[c] += h;
        b[c] -= h;
        let (fa, fb) = (rhs(p, &u, &level, &a), rhs(p, &u, &level, &b));
        for r in 0..N {
            fd[r][c] = (fa[r] - fb[r]) / (2.0 * h);
        }
    }
    let mut worst: f64 = 0.0;
    for r in 0..N {
        let bal = |m: &[[f64; N]; N], c: usize| m[r][c] * nom[c] / nom[r];
        let cols = (0..N).filter(|&c| c != state::THETA && c != state::PHI_R);
        let big = cols.clone().map(|c| bal(&j, c).abs()).fold(0.0, f64::max);
        if big == 0.0 {
            continue;
        }
        for c in cols {
            worst = worst.max((bal(&j, c) - bal(&fd, c)).abs() / big);
        }
    }
    worst
}

fn check(f: Formulation, w: Waveform, t_end: f64, h: f64, delta: f64, bound: f64) {
    let p = params(f, w);
    let mut max: f64 = 0.0;
    for (t, s) in run(&p, &Inputs::RATED, 1e-6, h, t_end).iter().skip(1) {
        let e = worst(&p, &s.x, delta);
        assert!(e < bound, "{f:?} at t = {t}: {e:e}");
        max = max.max(e);
    }
    println!("{f:?} {w:?}: worst balanced deviation {max:.2e} (bound {bound:e})");
}

#[test]
fn envelope_jacobian_is_the_derivative() {
    check(
        Formulation::Envelope,
        Waveform::Square,
        6e-3,
        1e-3,
        1e-4,
        1e-5,
    );
}

#[test]
fn instantaneous_jacobian_is_the_derivative() {
    check(
        Formulation::Instantaneous,
        Waveform::Fundamental,
        2e-4,
        1.7e-5,
        1e-6,
        1e-6,
    );
    check(
        Formulation::Instantaneous,
        Waveform::Square,
        2e-4,
        1.7e-5,
        1e-6,
        1e-6,
    );
}

/// ∂f/∂u against central differences in each input, at the same states:
/// each column within 1e-6 (envelope: 1e-5) of its largest balanced entry.
fn check_inputs(f: Formulation, w: Waveform, t_end: f64, h: f64, bound: f64) {
    use usm_drive_physics::input_jacobian::{input_jacobian, NU};
    let p = params(f, w);
    let u0 = Inputs::RATED;
    let nom = nominals(f);
    let scale = [1.0, 45e3, 1.0, 400.0, 0.5, 1.0];
    let mut max: f64 = 0.0;
    for (t, s) in run(&p, &u0, 1e-6, h, t_end).iter().skip(1) {
        let ju = input_jacobian(&p, &u0, &s.level, &s.x);
        for c in 0..NU {
            let d = 1e-6 * scale[c];
            let shift = |k: f64| {
                let mut u = u0;
                let v = [
                    &mut u.v_dc,
                    &mut u.f_s,
                    &mut u.phase_shift,
                    &mut u.f_n,
                    &mut u.m_l,
                    &mut u.v_ratio2,
                ];
                *v.into_iter().nth(c).unwrap() += k * d;
                rhs(&p, &u, &s.level, &s.x)
            };
            let (a, b) = (shift(1.0), shift(-1.0));
            let fd: Vec<f64> = (0..N)
                .map(|r| (a[r] - b[r]) / (2.0 * d) * scale[c] / nom[r])
                .collect();
            let ex: Vec<f64> = (0..N).map(|r| ju[r][c] * scale[c] / nom[r]).collect();
            let big = ex.iter().chain(&fd).fold(0.0f64, |m, v| m.max(v.abs()));
            if big == 0.0 {
                continue;
            }
            let e = ex
                .iter()
                .zip(&fd)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                / big;
            assert!(
                e < bound,
                "{f:?} {w:?} input {c} at t = {t}: {e:e}\n{ex:?}\n{fd:?}"
            );
            max = max.max(e);
        }
    }
    println!("{f:?} {w:?}: inputs, worst {max:.2e} (bound {bound:e})");
}

#[test]
fn input_jacobians_are_the_derivatives() {
    check_inputs(Formulation::Envelope, Waveform::Square, 6e-3, 1e-3, 1e-5);
    check_inputs(
        Formulation::Instantaneous,
        Waveform::Fundamental,
        2e-4,
        1.7e-5,
        1e-6,
    );
    check_inputs(
        Formulation::Instantaneous,
        Waveform::Square,
        2e-4,
        1.7e-5,
        1e-6,
    );
}

/// `directional::Along` against brute force, at states along the rated
/// start-up: its right-hand side's change along a drift of the modal
/// stiffness (one unit difference, the right-hand side being affine in
/// k_drift) equals a central difference of the right-hand side in k_drift,
/// and its exact rows of M_R (10) and F_Rz (9) along a state direction
/// equal central differences of the outputs' M_R and F_Rz, each within
/// 1e-6 of the largest value compared.
#[test]
fn along_the_drift_and_the_rotor_rows_are_the_derivatives() {
    use usm_drive_physics::directional::{Along, Direction};
    use usm_drive_physics::{outputs, StatorParams};
    for (f, t_end, h) in [
        (Formulation::Envelope, 6e-3, 1e-3),
        (Formulation::Instantaneous, 1e-4, 1.7e-5),
    ] {
        let p = params(f, Waveform::Fundamental);
        let u = Inputs::RATED;
        let base = p.stator;
        let drifted = |k: f64| DriveParams {
            stator: StatorParams::drifted(base.phase, base.waveform, k),
            ..p
        };
        for (t, s) in run(&p, &u, 1e-6, h, t_end).iter().skip(1) {
            let at = (&p, &u, &s.level, &s.x);
            let still = Direction {
                dx: [0.0; N],
                du: [0.0; 6],
            };
            let along = Along::new(at, still, 1.0, &drifted);
            let k = 1e-6;
            let (a, b) = (
                rhs(&drifted(k), &u, &s.level, &s.x),
                rhs(&drifted(-k), &u, &s.level, &s.x),
            );
            let big = along.rate.iter().map(|r| r.abs()).fold(0.0, f64::max);
            for r in 0..N {
                let fd = (a[r] - b[r]) / (2.0 * k);
                assert!(
                    (along.rate[r] - fd).abs() <= 1e-6 * big,
                    "{f:?} t = {t}, row {r}: {} vs {fd}",
                    along.rate[r]
                );
            }
            // along the rotor's velocities and the inputs F_N, M_L
            let mut d = still;
            (d.dx[state::W_R_DOT], d.dx[state::OMEGA_R]) = (1e-3, 1.0);
            (d.du[3], d.du[4]) = (10.0, 0.1);
            let along = Along::new(at, d, 0.0, &drifted);
            let e = 1e-6;
            let shifted = |s_: f64| {
                let x: [f64; N] = std::array::from_fn(|i| s.x[i] + s_ * e * d.dx[i]);
                let u = Inputs {
                    f_n: u.f_n + s_ * e * d.du[3],
                    m_l: u.m_l + s_ * e * d.du[4],
                    ..u
                };
                outputs::outputs(&p, &u, &s.level, &x)
            };
            let (oa, ob) = (shifted(1.0), shifted(-1.0));
            for (exact, fd, name) in [
                (along.m_r(), (oa.m_r - ob.m_r) / (2.0 * e), "M_R"),
                (along.f_rz(), (oa.f_rz - ob.f_rz) / (2.0 * e), "F_Rz"),
            ] {
                let big = exact.abs().max(fd.abs());
                assert!(
                    (exact - fd).abs() <= 1e-6 * big,
                    "{f:?} t = {t}, {name}: {exact} vs {fd}"
                );
            }
        }
    }
}
