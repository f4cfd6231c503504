//! Model Exchange and Co-Simulation runs of the test model against the
//! closed form of dx/dt = λ x + u: what the shell passes through (time,
//! states, derivatives, inputs, input and output derivatives) arrives.
use crate::api;
use crate::common::*;
use crate::dahlquist::{phi1, phi2, vars::Var};

const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const Y: u32 = Var::y as u32;
const DER_X: u32 = Var::der_x as u32;
const TIME: u32 = Var::time as u32;

/// Relative difference.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn co_simulation_steps_are_the_closed_form() {
    let i = Inst::new(api(), CS, "cs");
    i.ok(i.set_reals(&[LAMBDA, X], &[-2.0, 3.0]), "lambda, x");
    i.initialize(None);
    let (mut t, h) = (0.0, 0.1);
    for k in 0..10 {
        i.ok(i.do_step(t, h), "fmi2DoStep");
        t += h;
        let want = 3.0 * (-2.0 * t).exp();
        assert!(
            rel(i.real(Y), want) < 1e-14,
            "step {k}: {} vs {want}",
            i.real(Y)
        );
    }
    assert_eq!(i.real(TIME), t);
}

/// With an input and its derivative, against a brute-force reference
/// (classical Runge-Kutta with 10 000 substeps), not the same formula.
#[test]
fn input_derivatives_are_used_over_the_step() {
    let (lambda, x0, u0, du, h) = (-3.0, 1.5, 2.0, -4.0, 0.5);
    let i = Inst::new(api(), CS, "cs-du");
    i.ok(i.set_reals(&[LAMBDA, X, U], &[lambda, x0, u0]), "set");
    i.initialize(None);
    i.ok(i.set_input_derivative(U, 1, du), "u'");
    i.ok(i.do_step(0.0, h), "step");
    let f = |t: f64, x: f64| lambda * x + u0 + du * t;
    let (n, mut x, mut t) = (10_000, x0, 0.0);
    let dt = h / f64::from(n);
    for _ in 0..n {
        let k1 = f(t, x);
        let k2 = f(t + dt / 2.0, x + dt / 2.0 * k1);
        let k3 = f(t + dt / 2.0, x + dt / 2.0 * k2);
        let k4 = f(t + dt, x + dt * k3);
        x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t += dt;
    }
    assert!(rel(i.real(Y), x) < 1e-12, "{} vs {x}", i.real(Y));
    // The output derivative is dx/dt at the end of the step.
    let mut d = f64::NAN;
    let s = unsafe { (api().fmi2GetRealOutputDerivatives)(i.c, &Y, 1, &1, &mut d) };
    i.ok(s, "fmi2GetRealOutputDerivatives");
    assert!(rel(d, f(h, x)) < 1e-10, "{d} vs {}", f(h, x));
}

#[test]
fn the_phi_functions_are_continuous_where_they_switch_formulas() {
    for z in [0.5, -0.5] {
        let (below, above) = (z * (1.0 - 1e-15), z * (1.0 + 1e-15));
        assert!(rel(phi2(below), phi2(above)) < 1e-13, "phi2 at {z}");
    }
    assert_eq!(phi1(0.0), 1.0);
    assert_eq!(phi2(0.0), 0.5);
    assert!(rel(phi2(1e-3), (1e-3f64.exp_m1() - 1e-3) / 1e-6) < 1e-9);
}

/// Model Exchange: the importer's explicit Euler with the shell in between
/// is the same sequence as Euler written here.
#[test]
fn model_exchange_passes_states_time_and_derivatives() {
    let i = Inst::new(api(), ME, "me");
    i.ok(i.set_reals(&[LAMBDA, U], &[-0.5, 0.25]), "set");
    i.initialize(None);
    i.to_continuous_time();
    let (mut t, mut x, h) = (0.0, 1.0, 0.01);
    for _ in 0..100 {
        let (s, dx) = i.get_derivatives(1);
        i.ok(s, "fmi2GetDerivatives");
        assert_eq!(dx[0], -0.5 * x + 0.25);
        x += h * dx[0];
        t += h;
        i.ok(i.set_time(t), "fmi2SetTime");
        i.ok(i.set_states(&[x]), "fmi2SetContinuousStates");
    }
    let (s, got) = i.get_states(1);
    i.ok(s, "fmi2GetContinuousStates");
    assert_eq!(
        (got[0], i.real(TIME), i.real(DER_X)),
        (x, t, -0.5 * x + 0.25)
    );
    // Directional derivatives: the Jacobian [[λ, 1], [1, 0]] times a seed.
    let (s, d) = i.directional(&[DER_X, Y], &[X, U], &[2.0, 3.0]);
    i.ok(s, "fmi2GetDirectionalDerivative");
    assert_eq!(d, [-0.5 * 2.0 + 3.0, 2.0]);
}
