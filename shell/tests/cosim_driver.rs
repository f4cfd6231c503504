//! The shell's Co-Simulation driver (`fmi2_shell::cosim`) on Dahlquist's
//! equation dx/dt = λ x + u, three of them side by side (the solver's
//! stability test of an equilibrium is written for three states), against
//! its closed form x(t) = e^{λt} (x0 + u/λ) − u/λ.
use fmi2_shell::cosim::{self, StepPlan, STEADY_TOLERANCE};
use fmi2_shell::Failure;
use usm_solver::{Integrator, Quadrature, Rhs};

const LAMBDA: [f64; 3] = [-1.0, -20.0, -300.0];

/// dx/dt = λ x + u for each λ of [`LAMBDA`]; the quadrature q' = x.
struct Dahlquist3 {
    u: f64,
}

impl Dahlquist3 {
    fn exact(&self, x0: &[f64; 3], t: f64) -> [f64; 3] {
        std::array::from_fn(|k| {
            let (l, u) = (LAMBDA[k], self.u);
            (l * t).exp() * (x0[k] + u / l) - u / l
        })
    }

    /// ∫0^t x dt of [`Self::exact`].
    fn integral(&self, x0: &[f64; 3], t: f64) -> [f64; 3] {
        std::array::from_fn(|k| {
            let (l, u) = (LAMBDA[k], self.u);
            (x0[k] + u / l) * (l * t).exp_m1() / l - u / l * t
        })
    }
}

impl Rhs<3> for Dahlquist3 {
    fn f(&mut self, _t: f64, x: &[f64; 3]) -> [f64; 3] {
        std::array::from_fn(|k| LAMBDA[k] * x[k] + self.u)
    }
}

impl Quadrature<3, 3> for Dahlquist3 {
    fn f_and_g(&mut self, t: f64, x: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        (self.f(t, x), *x)
    }
}

const RTOL: f64 = 1e-8;

fn solver() -> Integrator<3> {
    cosim::solver_for(RTOL, [1.0; 3]).expect("1e-8 is honoured")
}

fn plan(t0: f64, t1: f64, budget: u64) -> StepPlan {
    StepPlan {
        t0,
        t1,
        max_step: f64::INFINITY,
        budget,
        work: u64::MAX,
    }
}

#[test]
fn a_step_meets_the_closed_form_and_reports_its_accepted_points_inside_it() {
    let (mut s, mut rhs) = (solver(), Dahlquist3 { u: 0.5 });
    let x0 = [1.0, -2.0, 3.0];
    let (mut x, mut q) = (x0, [0.0; 3]);
    let mut points = Vec::new();
    cosim::integrate(
        &mut s,
        &mut rhs,
        plan(0.0, 2.0, 10_000),
        &mut x,
        Some(&mut q),
        &mut |t| points.push(t),
    )
    .expect("the budget suffices");
    let (want, want_q) = (rhs.exact(&x0, 2.0), rhs.integral(&x0, 2.0));
    for k in 0..3 {
        assert!(
            (x[k] - want[k]).abs() < 1e-6,
            "x{k} = {} vs {}",
            x[k],
            want[k]
        );
        assert!(
            (q[k] - want_q[k]).abs() < 1e-6,
            "q{k} = {} vs {}",
            q[k],
            want_q[k]
        );
    }
    assert!(points.len() > 5, "{} points", points.len());
    assert!(points.windows(2).all(|w| w[0] < w[1]));
    assert!(points.iter().all(|&t| t > 0.0 && t < 2.0));
}

#[test]
fn no_quadrature_gives_the_same_states_bit_for_bit() {
    let x0 = [1.0, -2.0, 3.0];
    let (mut a, mut b) = (x0, x0);
    let mut q = [0.0; 3];
    let rhs = || Dahlquist3 { u: 0.5 };
    let p = plan(0.0, 1.0, 10_000);
    cosim::integrate(
        &mut solver(),
        &mut rhs(),
        p,
        &mut a,
        Some(&mut q),
        &mut |_| {},
    )
    .unwrap();
    cosim::integrate::<3, 3, _>(&mut solver(), &mut rhs(), p, &mut b, None, &mut |_| {}).unwrap();
    assert_eq!(a, b);
}

#[test]
fn a_spent_budget_stops_at_the_last_accepted_point_and_names_the_step_that_fits() {
    let (mut s, mut rhs) = (solver(), Dahlquist3 { u: 0.5 });
    let x0 = [1.0, -2.0, 3.0];
    let (mut x, mut q) = (x0, [0.0; 3]);
    let mut last = 0.0;
    let stop = cosim::integrate(
        &mut s,
        &mut rhs,
        plan(0.0, 100.0, 6),
        &mut x,
        Some(&mut q),
        &mut |t| last = t,
    )
    .expect_err("6 attempts cannot cover 100 s");
    let t = stop.t();
    assert!(t > 0.0 && t < 100.0, "t = {t}");
    assert_eq!(t, last, "the stop is the last point reported");
    let st = s.stats();
    assert!(st.steps + st.rejected <= 6, "{st:?}");
    // The states and the quadratures are those of the point it names.
    let (want, want_q) = (rhs.exact(&x0, t), rhs.integral(&x0, t));
    for k in 0..3 {
        assert!(
            (x[k] - want[k]).abs() < 1e-5,
            "x{k} = {} vs {}",
            x[k],
            want[k]
        );
        assert!((q[k] - want_q[k]).abs() < 1e-5, "q{k}");
    }
    let Failure::Discard(msg) = stop.discard(|_| None) else {
        panic!("a spent budget is a discard");
    };
    assert!(msg.contains("work budget of 6 solver steps"), "{msg}");
    assert!(msg.contains(&format!("{t:.3e} s")), "{msg}");
    assert!(
        msg.contains(&format!("stopped at t = {t} s of [0, 100] s")),
        "{msg}"
    );
}

/// Dahlquist's equation whose every evaluation reports 50 work units (a
/// quadrature inside it).
struct Costly(Dahlquist3, u64);

impl Rhs<3> for Costly {
    fn f(&mut self, t: f64, x: &[f64; 3]) -> [f64; 3] {
        self.1 += 50;
        self.0.f(t, x)
    }
    fn work(&self) -> u64 {
        self.1
    }
}

impl Quadrature<3, 3> for Costly {
    fn f_and_g(&mut self, t: f64, x: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        (self.f(t, x), *x)
    }
}

/// The plan's work units bound the step by what its evaluations cost, with
/// attempts to spare; the discard says which budget and names the step.
#[test]
fn the_work_budget_stops_a_costly_step() {
    let mut s = solver();
    let mut rhs = Costly(Dahlquist3 { u: 0.3 }, 0);
    let (mut x, mut q) = ([1.0, -0.5, 2.0], [0.0; 3]);
    let p = StepPlan {
        work: 2_000,
        ..plan(0.0, 100.0, 1_000_000)
    };
    let stop = cosim::integrate(&mut s, &mut rhs, p, &mut x, Some(&mut q), &mut |_| {})
        .expect_err("2 000 units cannot cover 100 s");
    let st = s.stats();
    assert!(st.steps + st.rejected < 15, "{st:?}");
    assert!((2_000..2_000 + 4 * 51).contains(&st.work), "{st:?}");
    let Failure::Discard(msg) = stop.discard(|_| None) else {
        panic!("a spent budget is a discard");
    };
    assert!(msg.contains("or 2000 work units"), "{msg}");
    assert!(msg.contains("steps of at most"), "{msg}");
}

#[test]
fn a_non_finite_stop_takes_the_models_detail() {
    let mut s = solver();
    let mut rhs = |t: f64, x: &[f64; 3]| {
        let f = if t > 0.5 { f64::NAN } else { -1.0 };
        [f * x[0], f * x[1], f * x[2]]
    };
    let mut x = [1.0; 3];
    let stop = cosim::integrate::<3, 0, _>(
        &mut s,
        &mut NoQ(&mut rhs),
        plan(0.0, 1.0, 1000),
        &mut x,
        None,
        &mut |_| {},
    )
    .expect_err("NaN past t = 0.5");
    assert!(stop.t() <= 0.5);
    let Failure::Discard(msg) = stop.discard(|e| Some(format!("model says: {e}"))) else {
        panic!("a discard");
    };
    assert!(msg.starts_with("model says: non-finite"), "{msg}");
}

/// A closure as a right-hand side with no quadratures.
struct NoQ<'a, F>(&'a mut F);
impl<F: FnMut(f64, &[f64; 3]) -> [f64; 3]> Rhs<3> for NoQ<'_, F> {
    fn f(&mut self, t: f64, x: &[f64; 3]) -> [f64; 3] {
        (self.0)(t, x)
    }
}
impl<F: FnMut(f64, &[f64; 3]) -> [f64; 3]> Quadrature<3, 0> for NoQ<'_, F> {
    fn f_and_g(&mut self, t: f64, x: &[f64; 3]) -> ([f64; 3], [f64; 0]) {
        ((self.0)(t, x), [])
    }
}

#[test]
fn a_hold_is_set_only_near_a_stable_equilibrium() {
    let (mut s, mut rhs) = (solver(), Dahlquist3 { u: 0.5 });
    let eq: [f64; 3] = std::array::from_fn(|k| -0.5 / LAMBDA[k]);
    assert!(cosim::settled(&mut s, &mut rhs, &eq, &eq, 0.0));
    assert!(cosim::still_settled(&s, &mut rhs, 0.0, &eq));
    // Off the equilibrium by 100 tolerance units of x3: not held.
    let mut off = eq;
    off[2] += 100.0 * RTOL;
    assert!(!cosim::settled(&mut s, &mut rhs, &off, &off, 0.0));
    // A step that moved the states is not a hold, even ending at one.
    assert!(!cosim::settled(&mut s, &mut rhs, &off, &eq, 0.0));
    // Just inside the tolerance: held.
    let mut near = eq;
    near[2] += 0.1 * STEADY_TOLERANCE * RTOL * (1.0 + eq[2].abs());
    assert!(cosim::settled(&mut s, &mut rhs, &near, &near, 0.0));
    // An unstable equilibrium (λ > 0) is never held (on a fresh solver:
    // one with a Jacobian cached judges by that one).
    let mut unstable = |_t: f64, x: &[f64; 3]| [x[0], -x[1], -x[2]];
    assert!(!cosim::still_settled(
        &solver(),
        &mut NoQ(&mut unstable),
        0.0,
        &[0.0; 3]
    ));
}

#[test]
fn a_hold_is_kept_only_while_time_invariant_and_the_inputs_the_same() {
    let same = |h: &f64| *h == 1.0;
    let mut held = Some(1.0);
    cosim::keep_hold(&mut held, true, same);
    assert_eq!(held, Some(1.0));
    cosim::keep_hold(&mut held, false, same);
    assert_eq!(held, None, "input derivatives release it");
    let mut held = Some(2.0);
    cosim::keep_hold(&mut held, true, same);
    assert_eq!(held, None, "other inputs release it");
}

#[test]
fn a_tolerance_the_solver_cannot_honour_is_refused_not_clamped() {
    let msg = cosim::solver_for(1e-20, [1.0; 3]).expect_err("below 1e-13");
    assert!(msg.contains("tolerance 1e-20"), "{msg}");
    let s = solver();
    cosim::check_solver(&s, RTOL, [1.0; 3]).expect("the same solver");
    assert!(cosim::check_solver(&s, 1e-6, [1.0; 3]).is_err());
    assert!(cosim::check_solver(&s, RTOL, [2.0, 1.0, 1.0]).is_err());
}
