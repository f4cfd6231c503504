//! The shell's Co-Simulation driver (`fmi2_shell::cosim`) on Dahlquist's
//! equation dx/dt = λ x + u, three of them side by side (the solver's
//! stability test of an equilibrium is written for three states), against
//! its closed form x(t) = e^{λt} (x0 + u/λ) − u/λ.
use fmi2_shell::cosim::{self, StepPlan, STEADY_TOLERANCE};
use fmi2_shell::Failure;
use usm_solver::{Integrator, Quadrature, Rhs};

const LAMBDA: [f64; 3] = [-1.0, -20.0, -300.0];

/// dx/dt = λ x + u for each λ of [`LAMBDA`]; the quadrature q' = x.
#[derive(Clone, Copy)]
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

fn hold_step(
    t0: f64,
    h: f64,
    budget: u64,
    time_invariant: bool,
    constant_rhs: bool,
) -> cosim::HoldStep<f64> {
    cosim::HoldStep {
        plan: plan(t0, t0 + h, budget),
        h,
        inputs: 0.5,
        time_invariant,
        constant_rhs,
    }
}

#[test]
fn step_or_hold_integrates_as_integrate_does_and_sets_a_hold_only_when_settled() {
    let same = |held: &f64| *held == 0.5;
    let x0 = [1.0, -2.0, 3.0];
    // Off an equilibrium: integrated, bit for bit as `integrate`, no hold.
    let (mut s, mut hold) = (solver(), None);
    let (mut x, mut q) = (x0, [0.0; 3]);
    let step = hold_step(0.0, 0.1, 10_000, true, true);
    let out = cosim::step_or_hold(
        &mut s,
        &mut hold,
        &step,
        same,
        || Dahlquist3 { u: 0.5 },
        (&mut x, Some(&mut q)),
        &mut |_| {},
    );
    assert_eq!(out, Ok(cosim::Outcome::Integrated { settled: false }));
    assert_eq!(hold, None);
    let (mut y, mut r) = (x0, [0.0; 3]);
    cosim::integrate(
        &mut solver(),
        &mut Dahlquist3 { u: 0.5 },
        step.plan,
        &mut y,
        Some(&mut r),
        &mut |_| {},
    )
    .unwrap();
    assert_eq!((x, q), (y, r));
    // At the equilibrium: integrated, found settled, held under the step's inputs.
    let eq: [f64; 3] = std::array::from_fn(|k| -0.5 / LAMBDA[k]);
    let mut x = eq;
    let step = hold_step(1.0, 0.1, 10_000, true, true);
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &step,
        same,
        || NoQ3(Dahlquist3 { u: 0.5 }),
        (&mut x, None),
        &mut |_| {},
    );
    assert_eq!(out, Ok(cosim::Outcome::Integrated { settled: true }));
    assert_eq!(hold, Some(0.5));
    // Held: no integration (no solver step taken), the states untouched.
    let before = s.stats();
    let mut x = [7.0; 3];
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &step,
        same,
        || NoQ3(Dahlquist3 { u: 0.5 }),
        (&mut x, None),
        &mut |_| panic!("no step is taken"),
    );
    assert_eq!(out, Ok(cosim::Outcome::Held));
    assert_eq!((x, s.stats()), ([7.0; 3], before));
    // h = 0: nothing, the hold kept by its rule.
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &hold_step(1.0, 0.0, 10, true, true),
        same,
        || NoQ3(Dahlquist3 { u: 0.5 }),
        (&mut x, None),
        &mut |_| {},
    );
    assert_eq!((out, hold), (Ok(cosim::Outcome::Empty), Some(0.5)));
}

#[test]
fn step_or_hold_releases_and_never_sets_a_hold_against_its_rules() {
    let eq: [f64; 3] = std::array::from_fn(|k| -0.5 / LAMBDA[k]);
    let rhs = || NoQ3(Dahlquist3 { u: 0.5 });
    // Other inputs release the hold; the step is integrated (and settles again).
    let (mut s, mut hold, mut x) = (solver(), Some(0.25), eq);
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &hold_step(0.0, 0.1, 10_000, true, true),
        |h| *h == 0.5,
        rhs,
        (&mut x, None),
        &mut |_| {},
    );
    assert_eq!(
        (out, hold),
        (Ok(cosim::Outcome::Integrated { settled: true }), Some(0.5))
    );
    // Inputs along derivatives release it and set none.
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &hold_step(0.1, 0.1, 10_000, false, true),
        |h| *h == 0.5,
        rhs,
        (&mut x, None),
        &mut |_| {},
    );
    assert_eq!(
        (out, hold),
        (Ok(cosim::Outcome::Integrated { settled: false }), None)
    );
    // A right-hand side that follows time of itself sets none, however still.
    let out = cosim::step_or_hold::<3, 0, _, _>(
        &mut s,
        &mut hold,
        &hold_step(0.2, 0.1, 10_000, true, false),
        |h| *h == 0.5,
        rhs,
        (&mut x, None),
        &mut |_| {},
    );
    assert_eq!(
        (out, hold),
        (Ok(cosim::Outcome::Integrated { settled: false }), None)
    );
    // A stop leaves the states at the point it names, as `integrate` does.
    let x0 = [1.0, -2.0, 3.0];
    let mut x = x0;
    let step = hold_step(0.0, 100.0, 6, true, true);
    let stop = cosim::step_or_hold::<3, 0, _, _>(
        &mut solver(),
        &mut hold,
        &step,
        |h| *h == 0.5,
        rhs,
        (&mut x, None),
        &mut |_| {},
    )
    .expect_err("6 attempts cannot cover 100 s");
    let mut y = x0;
    let want = cosim::integrate::<3, 0, _>(
        &mut solver(),
        &mut rhs(),
        step.plan,
        &mut y,
        None,
        &mut |_| {},
    )
    .expect_err("the same stop");
    assert_eq!((stop, x, hold), (want, y, None));
}

#[test]
fn constant_rates_grow_by_the_step_and_are_evaluated_again_only_for_a_new_key() {
    let mut rates = cosim::ConstantRates::<u8, 2>::default();
    let (mut q, mut calls) = ([1.0, 2.0], 0);
    let at = |k: u8| move || -> Result<[f64; 2], String> { Ok([f64::from(k), -3.0]) };
    for _ in 0..3 {
        rates
            .grow(1, &mut q, 0.5, || {
                calls += 1;
                at(1)()
            })
            .unwrap();
    }
    assert_eq!((q, calls), ([1.0 + 3.0 * 0.5, 2.0 - 3.0 * 1.5], 1));
    rates
        .grow(2, &mut q, 0.25, || {
            calls += 1;
            at(2)()
        })
        .unwrap();
    assert_eq!((q, calls), ([2.5 + 0.5, -2.5 - 0.75], 2));
    // A failed evaluation leaves the quadratures as they were and keeps no rates.
    let err = rates.grow(3, &mut q, 1.0, || Err("no answer".to_string()));
    assert_eq!((err, q), (Err("no answer".to_string()), [3.0, -3.25]));
    rates
        .grow(3, &mut q, 1.0, || {
            calls += 1;
            at(3)()
        })
        .unwrap();
    assert_eq!((q, calls), ([6.0, -6.25], 3));
}

/// [`Dahlquist3`] with no quadratures.
#[derive(Clone, Copy)]
struct NoQ3(Dahlquist3);
impl Rhs<3> for NoQ3 {
    fn f(&mut self, t: f64, x: &[f64; 3]) -> [f64; 3] {
        self.0.f(t, x)
    }
}
impl Quadrature<3, 0> for NoQ3 {
    fn f_and_g(&mut self, t: f64, x: &[f64; 3]) -> ([f64; 3], [f64; 0]) {
        (self.0.f(t, x), [])
    }
}

#[test]
fn a_restored_solver_and_hold_follow_the_mode() {
    use fmi2_shell::{Experiment, Interface, Mode};
    let exp = |tolerance| Experiment {
        tolerance,
        start_time: 0.0,
        stop_time: None,
    };
    let (start, at_rtol) = (cosim::solver_for(1e-6, [1.0; 3]).unwrap(), solver());
    // Before initialisation the start solver, whatever the experiment says.
    for mode in [Mode::Instantiated, Mode::InitializationMode] {
        cosim::check_solver_in(&start, &exp(Some(RTOL)), mode, 1e-6, [1.0; 3])
            .expect("the start one");
        assert!(cosim::check_solver_in(&at_rtol, &exp(Some(RTOL)), mode, 1e-6, [1.0; 3]).is_err());
    }
    // After it, the experiment's tolerance, or the start one if it gives none.
    cosim::check_solver_in(
        &at_rtol,
        &exp(Some(RTOL)),
        Mode::StepComplete,
        1e-6,
        [1.0; 3],
    )
    .expect("rtol 1e-8");
    assert!(
        cosim::check_solver_in(&start, &exp(Some(RTOL)), Mode::StepComplete, 1e-6, [1.0; 3])
            .is_err()
    );
    cosim::check_solver_in(&start, &exp(None), Mode::StepComplete, 1e-6, [1.0; 3])
        .expect("no tolerance given");
    let msg = cosim::check_solver_in(&start, &exp(None), Mode::StepComplete, 1e-6, [2.0; 3])
        .expect_err("other nominals");
    assert!(msg.contains("nominal"), "{msg}");
    // A hold only after initialisation, only in Co-Simulation; none is always fine.
    let cs = Interface::CoSimulation;
    cosim::check_hold_in("hold", true, Mode::StepComplete, cs).expect("a step set it");
    for (mode, interface) in [
        (Mode::Instantiated, cs),
        (Mode::InitializationMode, cs),
        (Mode::EventMode, Interface::ModelExchange),
    ] {
        let msg = cosim::check_hold_in("hold", true, mode, interface)
            .expect_err("no step can have set it");
        assert!(
            msg.starts_with(&format!("hold is set in {mode:?}")),
            "{msg}"
        );
        cosim::check_hold_in("hold", false, mode, interface).expect("no hold");
    }
}

#[test]
fn a_field_only_a_step_moves_is_at_its_initial_value_until_one_can_have() {
    use fmi2_shell::{Interface, Mode};
    let (cs, why) = (Interface::CoSimulation, "it is 0 until a step moves it");
    for mode in [Mode::StepComplete, Mode::StepFailed] {
        for initial in [true, false] {
            let moved = cosim::moved_by_a_step("anchor", initial, (mode, cs), why);
            assert_eq!(moved, Ok(true), "{mode:?}: a step can have moved it");
        }
    }
    for (mode, interface) in [
        (Mode::Instantiated, cs),
        (Mode::InitializationMode, cs),
        (Mode::ContinuousTimeMode, Interface::ModelExchange),
    ] {
        let at = (mode, interface);
        assert_eq!(cosim::moved_by_a_step("anchor", true, at, why), Ok(false));
        let msg = cosim::moved_by_a_step("anchor", false, at, why).expect_err("moved");
        assert_eq!(msg, format!("anchor in {mode:?}: {why}"));
    }
}

#[test]
fn outputs_take_the_held_inputs_only_while_the_inputs_differ_in_rounding() {
    let same = |now: f64| move |held: &f64| (now - held).abs() <= 1e-12 * now.abs();
    let now = 0.5 * (1.0 + 1e-14);
    assert_eq!(
        cosim::held_inputs(&now, Some(0.5), true, same(now)),
        Some(0.5)
    );
    // Bit for bit the held ones, or no hold: the inputs as they are.
    assert_eq!(cosim::held_inputs(&0.5, Some(0.5), true, same(0.5)), None);
    assert_eq!(cosim::held_inputs(&now, None, true, same(now)), None);
    // Along derivatives, or changed for real: as they are.
    assert_eq!(cosim::held_inputs(&now, Some(0.5), false, same(now)), None);
    assert_eq!(cosim::held_inputs(&0.6, Some(0.5), true, same(0.6)), None);
}

#[test]
fn outputs_at_the_held_inputs_see_them_and_leave_the_inputs_as_they_were() {
    /// A model's variables: its input and a state.
    struct Vars {
        u: f64,
        x: f64,
    }
    let same = |now: &f64, held: &f64| (now - held).abs() <= 1e-12 * now.abs();
    let now = 0.5 * (1.0 + 1e-14);
    let mut v = Vars { u: now, x: 2.0 };
    let seen = |held, time_invariant, v: &mut Vars| {
        cosim::at_held_inputs(v, |v| &mut v.u, (held, time_invariant), same, |v| v.u * v.x)
    };
    assert_eq!(seen(Some(0.5), true, &mut v), 1.0, "the held input");
    assert_eq!((v.u, v.x), (now, 2.0), "the input as it was after the call");
    assert_eq!(
        seen(Some(0.5), false, &mut v),
        now * 2.0,
        "along derivatives"
    );
    assert_eq!(seen(None, true, &mut v), now * 2.0, "no hold");
    v.u = 0.6;
    assert_eq!(seen(Some(0.5), true, &mut v), 1.2, "a real change");
}

#[test]
fn a_restored_hold_stands_only_at_the_same_inputs_constant_and_still_settled() {
    let eq: [f64; 3] = std::array::from_fn(|k| -0.5 / LAMBDA[k]);
    let rhs = || NoQ3(Dahlquist3 { u: 0.5 });
    let s = solver();
    let same = |held: &f64| *held == 0.5;
    assert!(cosim::hold_stands(
        &s,
        Some(&0.5),
        same,
        true,
        rhs,
        (0.0, &eq)
    ));
    assert!(!cosim::hold_stands(&s, None, same, true, rhs, (0.0, &eq)));
    assert!(!cosim::hold_stands(
        &s,
        Some(&0.25),
        same,
        true,
        rhs,
        (0.0, &eq)
    ));
    assert!(!cosim::hold_stands(
        &s,
        Some(&0.5),
        same,
        false,
        rhs,
        (0.0, &eq)
    ));
    let mut off = eq;
    off[2] += 100.0 * RTOL;
    assert!(!cosim::hold_stands(
        &s,
        Some(&0.5),
        same,
        true,
        rhs,
        (0.0, &off)
    ));
    assert_eq!(s, solver(), "the restored solver is left as it was");
}
