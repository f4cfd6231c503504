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
