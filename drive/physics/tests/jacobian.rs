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
