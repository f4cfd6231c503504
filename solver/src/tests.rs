//! Unit tests of the controller: the periodic one against the plain one on a
//! forced oscillator (the integrator as a whole: tests/solver.rs).

use super::*;

/// A damped oscillator driven at 90 kHz (the contact's 2 f_s ripple),
/// x'' + 2ζω0 x' + ω0² x = cos ωt, with or without its forcing period
/// told to the controller.
struct Forced {
    period: Option<f64>,
}

const W: f64 = 2.0 * std::f64::consts::PI * 90e3;
const W0: f64 = 2.0 * std::f64::consts::PI * 10e3;
const ZETA: f64 = 0.15;

impl Rhs<2> for Forced {
    fn f(&mut self, t: f64, x: &[f64; 2]) -> [f64; 2] {
        [
            x[1],
            (W * t).cos() - 2.0 * ZETA * W0 * x[1] - W0 * W0 * x[0],
        ]
    }
    fn error_period(&self, _t: f64) -> Option<f64> {
        self.period
    }
}

/// The forced (periodic) solution, which the run starts on.
fn steady(t: f64) -> [f64; 2] {
    let (re, im) = (W0 * W0 - W * W, 2.0 * ZETA * W0 * W);
    let d = re * re + im * im;
    let (a, b) = (re / d, im / d); // x = a cos ωt + b sin ωt
    let (s, c) = (W * t).sin_cos();
    [a * c + b * s, W * (-a * s + b * c)]
}

fn run(period: Option<f64>) -> (f64, Stats) {
    let x0 = steady(0.0);
    let nominal = [x0[0].abs().max(1e-12), x0[1].abs().max(1e-12)];
    let mut integ = Integrator::new(1e-4, nominal);
    let mut f = Forced { period };
    let mut x = x0;
    let t1 = 2e-3;
    for k in 0..20 {
        let (a, b) = (k as f64 * 1e-4, (k + 1) as f64 * 1e-4);
        integ.advance(&mut f, a, &mut x, b).unwrap();
    }
    (integ.distance(&x, &steady(t1)), integ.stats())
}

#[test]
fn periodic_controller_stops_the_rejections_and_keeps_the_accuracy() {
    let (e_plain, plain) = run(None);
    let (e_periodic, periodic) = run(Some(1.0 / 90e3));
    assert!(plain.rejected * 10 > plain.steps, "plain: {plain:?}");
    assert!(
        periodic.rejected * 100 < periodic.steps,
        "periodic: {periodic:?}"
    );
    // Not asserted: here the error constant varies several-fold along
    // the period, so sizing every step for the worst phase costs about
    // twice the steps of the plain controller (18 433 against 9 639).
    // It pays where the constant varies little and the plain controller
    // oscillates: the contact's ripple (`Rhs::error_period`).
    // Global error after 180 forcing periods, in tolerance units.
    assert!(
        e_periodic < 20.0 && e_plain < 20.0,
        "{e_periodic} {e_plain}"
    );
}

/// A stiff linear system (eigenvalues −λ and −10, the slow one forced):
/// x0' = −λ (x0 − cos 50t), x1' = −10 x1 + x0, with or without the
/// factorised matrix kept within `reuse` of the step.
struct Stiff {
    lambda: f64,
    reuse: f64,
}

impl Rhs<2> for Stiff {
    fn f(&mut self, t: f64, x: &[f64; 2]) -> [f64; 2] {
        [
            -self.lambda * (x[0] - (50.0 * t).cos()),
            -10.0 * x[1] + x[0],
        ]
    }
    fn jacobian(&mut self, t: f64, _x: &[f64; 2]) -> Option<Jacobian<2>> {
        Some(Jacobian {
            dfdx: [[-self.lambda, 0.0], [1.0, -10.0]],
            dfdt: [-self.lambda * 50.0 * (50.0 * t).sin(), 0.0],
        })
    }
    fn factor_reuse(&self) -> f64 {
        self.reuse
    }
}

fn stiff_run(lambda: f64, reuse: f64, rtol: f64) -> ([f64; 2], Stats) {
    let mut integ = Integrator::new(rtol, [1.0, 0.1]);
    let mut x = [1.0, 0.0];
    for k in 0..10 {
        let (a, b) = (k as f64 * 0.01, (k + 1) as f64 * 0.01);
        integ
            .advance(&mut Stiff { lambda, reuse }, a, &mut x, b)
            .unwrap();
    }
    (x, integ.stats())
}

/// `Rhs::factor_reuse`: kept factorisations (W' = (h_w/h) W) leave the
/// solution within the tolerance of the tight reference. Where the stiff
/// mode is slow against the steps (λ = 100, hλ < 1) they take the same
/// steps (127 against 126); where it is fast (λ = 1e3 … 1e6) the inexact W'
/// costs rejections (31–38, and 50 % more steps at λ ≥ 1e4): why it is
/// opt-in, measured per model (USMDrive: the same steps within 0.1 %, see
/// its `Piece::factor_reuse`). With reuse 0 nothing changes:
/// `step_factored` with h_w = h is `step` bit for bit.
#[test]
fn kept_factorisations_keep_the_accuracy() {
    let integ = Integrator::new(1e-6, [1.0, 0.1]);
    for lambda in [1e2, 1e3, 1e4, 1e6] {
        let (reference, _) = stiff_run(lambda, 0.0, 1e-11);
        let (plain, plain_stats) = stiff_run(lambda, 0.0, 1e-6);
        let (kept, kept_stats) = stiff_run(lambda, 0.1, 1e-6);
        let (e_plain, e_kept) = (
            integ.distance(&plain, &reference),
            integ.distance(&kept, &reference),
        );
        assert!(
            e_plain < 20.0 && e_kept < 20.0,
            "{lambda}: {e_plain} {e_kept}"
        );
        assert!(
            kept != plain,
            "{lambda}: the kept factorisations were not used"
        );
        let similar = kept_stats.steps <= plain_stats.steps + plain_stats.steps / 10;
        assert_eq!(
            similar,
            lambda < 5e2,
            "{lambda}: {kept_stats:?} {plain_stats:?}"
        );
    }
    let jac = Stiff {
        lambda: 1e6,
        reuse: 0.0,
    }
    .jacobian(0.0, &[1.0, 0.0])
    .unwrap();
    let (x, h, scale) = ([1.0, 0.0], 1e-4, [1.0, 0.1]);
    let mut f = |t: f64, y: &[f64; 2]| {
        Stiff {
            lambda: 1e6,
            reuse: 0.0,
        }
        .f(t, y)
    };
    let f0 = f(0.0, &x);
    let a = ros34pw2::step(&mut f, 0.0, &x, &f0, h, &jac, &scale).unwrap();
    let m = ros34pw2::factor(h, &jac, &scale).unwrap();
    let b = ros34pw2::step_factored(&mut f, 0.0, &x, &f0, (h, h), &jac, &scale, &m).unwrap();
    assert!(a.x1 == b.x1 && a.err == b.err);
}

/// A restored solver is the one `new(rtol, nominal)` makes, or the check
/// names what differs: another rtol, another nominal.
#[test]
fn a_solver_is_checked_against_the_one_its_tolerance_makes() {
    let s = Integrator::new(1e-6, [1.0, 2.0]);
    assert!(s.check_made_with(1e-6, [1.0, 2.0]).is_ok());
    let e = s.check_made_with(1e-7, [1.0, 2.0]).unwrap_err();
    assert!(
        e.contains("rtol = 1e-6") && e.contains("rtol = 1e-7"),
        "{e}"
    );
    assert!(s.check_made_with(1e-6, [1.0, 3.0]).is_err());
}
