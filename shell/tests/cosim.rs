//! The shell's Co-Simulation invariants through its test model at the
//! Instance level: a discarded step leaves the model at the last point its
//! states hold (here its start), reported as fmi2LastSuccessfulTime, in
//! StepFailed; an FMU state saved before it restores the run bit for bit.
mod dahlquist;

use dahlquist::{vars::Var, Dahlquist};
use fmi2_shell::{Experiment, Failure, Instance, Interface, Logger, Mode, Model, Value};

fn running(lambda: f64) -> Instance<Dahlquist> {
    let mut i = Instance::<Dahlquist>::new(Interface::CoSimulation, Logger::disabled());
    let exp = Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    };
    assert_eq!(i.setup_experiment(exp), Ok(()));
    assert_eq!(i.set(&[Var::lambda.vr()], &[Value::Real(lambda)]), Ok(()));
    assert_eq!(i.enter_initialization_mode(), Ok(()));
    assert_eq!(i.exit_initialization_mode(), Ok(()));
    i
}

#[test]
fn a_discarded_step_leaves_the_instance_at_its_last_accepted_point() {
    let mut i = running(1.0);
    assert_eq!(i.do_step(0.0, 0.5), Ok(()));
    let saved = i.snapshot();
    let before = i.model().clone();
    // λ h = 1000: e^{λh} overflows, the model refuses the step
    let r = i.do_step(0.5, 1000.0);
    assert!(matches!(r, Err(Failure::Discard(_))), "{r:?}");
    assert_eq!(i.mode(), Mode::StepFailed);
    assert_eq!(i.last_successful_time(), 0.5);
    assert_eq!(i.model(), &before, "the discarded step changed the model");
    // a retry from the saved state with a shorter step goes on exactly
    assert_eq!(i.restore(&saved), Ok(()));
    assert_eq!(i.do_step(0.5, 0.25), Ok(()));
    let x = i.model().x();
    let mut j = running(1.0);
    assert_eq!(j.do_step(0.0, 0.5), Ok(()));
    assert_eq!(j.do_step(0.5, 0.25), Ok(()));
    assert_eq!(j.model().x().to_bits(), x.to_bits());
    assert_eq!(i.model().time(), 0.75);
}

/// The generated `Var::standard_value` answers time, the state and its
/// derivative from the model's arrays, and nothing it cannot know.
#[test]
fn the_generated_code_answers_time_states_and_derivatives() {
    let (x, dx) = ([2.5], [-7.0]);
    let at = |v: Var| v.standard_value(1.25, &x, &dx, &[]);
    assert_eq!(at(Var::time), Some(1.25));
    assert_eq!(at(Var::x), Some(2.5));
    assert_eq!(at(Var::der_x), Some(-7.0));
    for v in [Var::lambda, Var::u, Var::y] {
        assert_eq!(at(v), None, "{v:?} is the model's");
    }
}

/// `sensitivity::central_difference` is exact for a quadratic at both
/// orders and sees a cubic's second derivative at 0 as 0.
#[test]
fn central_differences_are_exact_for_quadratics() {
    use fmi2_shell::sensitivity::central_difference;
    let q = |t: f64| 3.0 + 2.0 * t - 5.0 * t * t;
    assert!((central_difference(1, 0.5, q) - 2.0).abs() < 1e-14);
    assert!((central_difference(2, 0.5, q) + 10.0).abs() < 1e-13);
    assert_eq!(central_difference(2, 0.5, |t| t * t * t), 0.0);
}

/// `sensitivity::along_motion` on Dahlquist's motion x(t) = x0 e^{λt}
/// (ẋ = λx, ẍ = λ²x) of the output y = x1 x2 + c t: ẏ = 2λ x1 x2 + c and
/// ÿ = 4λ² x1 x2 in closed form.
#[test]
fn output_derivatives_along_the_motion_meet_the_closed_form() {
    use fmi2_shell::sensitivity::{along_motion, moved};
    let (lambda, c) = (-3.0, 0.25);
    let x = [1.5, -0.8];
    let (dx, ddx) = (x.map(|v| lambda * v), x.map(|v| lambda * lambda * v));
    let y = |d: f64, xd: &[f64; 2]| xd[0] * xd[1] + c * d;
    let p = x[0] * x[1];
    let first = along_motion(1, 1e-5, (&x, &dx, &ddx), y);
    assert!((first - (2.0 * lambda * p + c)).abs() < 1e-8, "{first}");
    let second = along_motion(2, 1e-3, (&x, &dx, &ddx), y);
    assert!(
        (second - 4.0 * lambda * lambda * p).abs() < 1e-4,
        "{second}"
    );
    // The moved states follow the motion to O(dt^3), and not at all at 0.
    let (d, m) = (1e-3, moved(&x, &dx, &ddx, 1e-3));
    for k in 0..2 {
        assert!((m[k] - x[k] * (lambda * d).exp()).abs() < 1e-8, "x{k}");
    }
    assert_eq!(moved(&x, &dx, &ddx, 0.0), x);
}

#[test]
fn a_hold_stays_under_rounding_and_leaves_at_a_real_change() {
    use fmi2_shell::cosim::{same_to_rounding, HOLD_ROUNDING};
    let held = [2.0, -3.0, 0.0];
    // the last bits of a stator's outputs, relayed: the same inputs
    let ulp = [2.0 + 4.0 * f64::EPSILON, -3.0 - 2.0 * f64::EPSILON, 0.0];
    assert!(same_to_rounding(&ulp, &held));
    // just inside and just past the relative bound, of either sign
    let inside = [2.0 * (1.0 + 0.9 * HOLD_ROUNDING), -3.0, 0.0];
    let past = [2.0, -3.0 * (1.0 + 1.1 * HOLD_ROUNDING), 0.0];
    assert!(same_to_rounding(&inside, &held));
    assert!(!same_to_rounding(&past, &held));
    // a drift that adds up past the bound, step after step, releases it
    let drifted = [2.0 * (1.0 + 0.6 * HOLD_ROUNDING).powi(2), -3.0, 0.0];
    assert!(!same_to_rounding(&drifted, &held));
    // zero has no rounding: any value beside it is a change; NaN is never the same
    assert!(!same_to_rounding(&[2.0, -3.0, 1e-300], &held));
    assert!(!same_to_rounding(&[f64::NAN, -3.0, 0.0], &held));
    assert!(!same_to_rounding(&[2.0, -3.0], &held));
}

#[test]
fn the_generated_inputs_hold_by_the_shells_rounding_rule() {
    use dahlquist::vars::Inputs;
    let held = Inputs { u: 0.5 };
    assert!(Inputs {
        u: 0.5 + f64::EPSILON
    }
    .same_to_rounding(&held));
    assert!(!Inputs {
        u: 0.5 * (1.0 + 2e-12)
    }
    .same_to_rounding(&held));
}
