//! Model Exchange under forward Euler on dx/dt = λ x, whose limit is
//! 2/|λ| (the test model's explicit_step_limit): the shell's one message in
//! logExplicitStability (docs/importers.md, "The warning:
//! `logExplicitStability`") above it, none below it, none
//! for another method at the same step, none with logging off.
use crate::api;
use crate::common::*;
use crate::dahlquist::vars::Var;

const LAMBDA: u32 = Var::lambda as u32;
const X: u32 = Var::x as u32;

/// `steps` steps of `h` from x = 1 with λ = -1, each x_{k+1} = `method`(x_k,
/// dx_k, h); the messages logged, with every call fmi2OK.
fn run(h: f64, steps: u32, logging: bool, method: fn(f64, f64, f64) -> f64) -> Vec<Entry> {
    let i = Inst::with_logging(api(), ME, "explicit", logging);
    i.ok(i.set_reals(&[LAMBDA, X], &[-1.0, 1.0]), "lambda, x");
    i.initialize(None);
    i.to_continuous_time();
    for k in 0..steps {
        let (s, x) = i.get_states(1);
        i.ok(s, "fmi2GetContinuousStates");
        let (s, dx) = i.get_derivatives(1);
        i.ok(s, "fmi2GetDerivatives");
        i.ok(
            i.set_states(&[method(x[0], dx[0], h)]),
            "fmi2SetContinuousStates",
        );
        i.ok(i.set_time(f64::from(k + 1) * h), "fmi2SetTime");
    }
    i.logs()
}

fn forward_euler(x: f64, dx: f64, h: f64) -> f64 {
    x + h * dx
}

/// Backward Euler on dx/dt = -x: stable at any step.
fn backward_euler(x: f64, _dx: f64, h: f64) -> f64 {
    x / (1.0 + h)
}

fn warned(logs: &[Entry]) -> Vec<&Entry> {
    logs.iter()
        .filter(|e| e.message.contains("forward Euler steps"))
        .collect()
}

#[test]
fn forward_euler_above_the_limit_is_warned_once_naming_the_step_and_the_limit() {
    let logs = run(2.5, 200, true, forward_euler);
    let w = warned(&logs);
    assert_eq!(w.len(), 1, "{logs:#?}");
    assert_eq!(w[0].level, log::Level::Warn);
    let m = &w[0].message;
    assert!(
        m.contains("h = 2.50000e0 s") && m.contains("limit: 2.000e0 s"),
        "{m}"
    );
}

#[test]
fn forward_euler_below_the_limit_is_not_warned() {
    let logs = run(1.9, 200, true, forward_euler);
    assert!(warned(&logs).is_empty(), "{logs:#?}");
}

#[test]
fn backward_euler_above_the_limit_is_not_warned() {
    let logs = run(2.5, 200, true, backward_euler);
    assert!(warned(&logs).is_empty(), "{logs:#?}");
}

#[test]
fn with_logging_off_nothing_is_watched_or_logged() {
    let logs = run(2.5, 200, false, forward_euler);
    assert!(warned(&logs).is_empty(), "{logs:#?}");
}
