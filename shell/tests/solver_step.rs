//! The shell's Co-Simulation step of a solver-driven model
//! (`fmi2_shell::cosim::do_step` on `SolverStep`), on a model of Dahlquist's
//! equation dx/dt = λ x + u, three side by side (the solver's stability test
//! of an equilibrium is written for three states), with their integrals as
//! quadratures and a clock θ = t beside them in closed form. Its invariants:
//! the step is `step_or_hold`'s bit for bit and the model reaches its end; a
//! stop leaves the model at the last accepted point, in the discard's words;
//! a refused step leaves the model as it was; a held step takes no solver
//! step and grows only quadratures that are integrated, at the model's rates.
use fmi2_shell::cosim::{self, HoldStep, Outcome, SolverStep, StepParts, StepPlan, StepSource};
use fmi2_shell::{CallResult, Failure, Logger};
use usm_solver::{Integrator, Quadrature, Rhs, SolverError};

const LAMBDA: [f64; 3] = [-1.0, -20.0, -300.0];
const RTOL: f64 = 1e-8;

/// dx/dt = λ x + u, q' = x; not finite from `nan_after` on.
#[derive(Clone, Copy)]
struct Dahlquist3 {
    u: f64,
    nan_after: f64,
}

impl Rhs<3> for Dahlquist3 {
    fn f(&mut self, t: f64, x: &[f64; 3]) -> [f64; 3] {
        let nan = if t > self.nan_after { f64::NAN } else { 0.0 };
        std::array::from_fn(|k| LAMBDA[k] * x[k] + self.u + nan)
    }
}

impl Quadrature<3, 3> for Dahlquist3 {
    fn f_and_g(&mut self, t: f64, x: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
        (self.f(t, x), *x)
    }
}

impl StepSource<3, 3, f64> for Dahlquist3 {
    type Rhs = Dahlquist3;

    fn rhs(&self) -> Dahlquist3 {
        *self
    }

    fn same(&self, held: &f64) -> bool {
        *held == self.u
    }
}

/// The test model: its states, integrals, input, clock and solver.
#[derive(Debug, Clone, PartialEq)]
struct Model {
    t: f64,
    x: [f64; 3],
    q: [f64; 3],
    /// The clock θ = t, in closed form beside the solver's states.
    theta: f64,
    u: f64,
    integrating: bool,
    solver: Integrator<3>,
    hold: Option<f64>,
    budget: u64,
    nan_after: f64,
    /// `begin_step` refuses.
    refuse: bool,
    /// How often the rates of a hold were asked for.
    grown: usize,
}

impl Model {
    fn new(x: [f64; 3], integrating: bool) -> Self {
        Model {
            t: 0.0,
            x,
            q: [0.0; 3],
            theta: 0.0,
            u: 0.5,
            integrating,
            solver: cosim::solver_for(RTOL, [1.0; 3]).expect("1e-8 is honoured"),
            hold: None,
            budget: 10_000,
            nan_after: f64::INFINITY,
            refuse: false,
            grown: 0,
        }
    }

    fn rhs(&self) -> Dahlquist3 {
        Dahlquist3 {
            u: self.u,
            nan_after: self.nan_after,
        }
    }

    fn step(&mut self, h: f64) -> CallResult<Outcome> {
        let t0 = self.t;
        cosim::do_step(self, t0, h, &Logger::disabled(), &mut |_| {})
    }
}

impl SolverStep<3, 3> for Model {
    type Inputs = f64;
    type Source<'a> = Dahlquist3;

    fn begin_step(&mut self, t0: f64, h: f64) -> CallResult<HoldStep<f64>> {
        if self.refuse {
            return Err(Failure::Error("refused".into()));
        }
        Ok(HoldStep {
            plan: plan(t0, t0 + h, self.budget),
            h,
            inputs: self.u,
            time_invariant: true,
            constant_rhs: true,
        })
    }

    fn parts(&mut self) -> StepParts<'_, 3, 3, f64, Dahlquist3> {
        StepParts {
            source: self.rhs(),
            x: self.x,
            q: self.integrating.then_some(self.q),
            solver: &mut self.solver,
            hold: &mut self.hold,
        }
    }

    fn reach(&mut self, t: f64, x: &[f64; 3], q: Option<&[f64; 3]>) {
        self.x = *x;
        if let Some(q) = q {
            self.q = *q;
        }
        self.theta = t;
        self.t = t;
    }

    /// q' = x, constant at the held x.
    fn grow_held(&mut self, q: &mut [f64; 3], h: f64) -> CallResult {
        self.grown += 1;
        for (qk, xk) in q.iter_mut().zip(self.x) {
            *qk += xk * h;
        }
        Ok(())
    }

    fn settled_words(&self, x: &[f64; 3]) -> String {
        format!("x = {x:?}")
    }

    fn stop_words(&self, e: &SolverError) -> Option<String> {
        Some(format!("the model says: {e}"))
    }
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

fn equilibrium() -> [f64; 3] {
    std::array::from_fn(|k| -0.5 / LAMBDA[k])
}

#[test]
fn a_step_is_step_or_hold_bit_for_bit_and_the_model_reaches_its_end() {
    let x0 = [1.0, -2.0, 3.0];
    let mut m = Model::new(x0, true);
    let mut points = Vec::new();
    let out = cosim::do_step(&mut m, 0.0, 0.1, &Logger::disabled(), &mut |t| {
        points.push(t)
    });
    assert_eq!(out, Ok(Outcome::Integrated { settled: false }));
    let (mut s, mut hold, mut x, mut q) = (Model::new(x0, true).solver, None, x0, [0.0; 3]);
    let want = cosim::step_or_hold(
        &mut s,
        &mut hold,
        &Model::new(x0, true).begin_step(0.0, 0.1).unwrap(),
        |held| *held == 0.5,
        || m.rhs(),
        (&mut x, Some(&mut q)),
        &mut |_| {},
    );
    assert_eq!(want.ok(), out.ok());
    assert_eq!((m.x, m.q, m.solver.stats()), (x, q, s.stats()));
    assert_eq!(
        (m.t, m.theta),
        (0.1, 0.1),
        "the time and the closed form at the end"
    );
    assert!(!points.is_empty() && points.iter().all(|&t| t > 0.0 && t < 0.1));
    // Without quadratures the integrals stay where they were.
    let mut m = Model::new(x0, false);
    m.q = [9.0; 3];
    m.step(0.1).unwrap();
    assert_eq!((m.x, m.q), (x, [9.0; 3]));
}

#[test]
fn a_stop_leaves_the_model_at_the_last_accepted_point_in_the_discards_words() {
    let x0 = [1.0, -2.0, 3.0];
    let mut m = Model::new(x0, true);
    m.budget = 3;
    let Err(Failure::Discard(msg)) = m.step(1.0) else {
        panic!("a spent budget discards");
    };
    assert!(m.t > 0.0 && m.t < 1.0, "inside the step: {}", m.t);
    assert!(
        msg.contains(&format!("stopped at t = {} s of [0, 1] s", m.t)),
        "{msg}"
    );
    assert!(msg.contains("work budget of 3 solver steps"), "{msg}");
    // The states and integrals are those of the last accepted point: the
    // same step to that point, taken whole.
    let mut whole = Model::new(x0, true);
    whole.step(m.t).unwrap();
    assert_eq!((m.x, m.q, m.theta), (whole.x, whole.q, m.t));
    // A stop of the right-hand side's own takes the model's words.
    let mut m = Model::new(x0, true);
    m.nan_after = 0.05;
    let Err(Failure::Discard(msg)) = m.step(1.0) else {
        panic!("a non-finite right-hand side discards");
    };
    assert!(msg.starts_with("the model says: non-finite"), "{msg}");
    assert!(m.t <= 0.05 && m.x.iter().all(|x| x.is_finite()));
}

#[test]
fn a_refused_step_leaves_the_model_as_it_was() {
    let mut m = Model::new([1.0, -2.0, 3.0], true);
    m.step(0.1).unwrap();
    m.refuse = true;
    let before = m.clone();
    assert_eq!(m.step(0.1), Err(Failure::Error("refused".into())));
    assert_eq!(m, before);
}

#[test]
fn a_held_step_takes_no_solver_step_and_grows_only_integrated_quadratures() {
    for integrating in [true, false] {
        let mut m = Model::new(equilibrium(), integrating);
        assert_eq!(m.step(0.1), Ok(Outcome::Integrated { settled: true }));
        assert_eq!(m.hold, Some(0.5));
        let (x, q, stats) = (m.x, m.q, m.solver.stats());
        assert_eq!(m.step(0.25), Ok(Outcome::Held));
        assert_eq!((m.x, m.solver.stats()), (x, stats), "no solver step");
        assert_eq!((m.t, m.theta), (0.35, 0.35));
        let want: [f64; 3] = std::array::from_fn(|k| q[k] + x[k] * 0.25);
        if integrating {
            assert_eq!((m.q, m.grown), (want, 1));
        } else {
            assert_eq!((m.q, m.grown), (q, 0), "nothing integrates them");
        }
        // A new input releases the hold: integrated again.
        m.u = 0.6;
        assert_eq!(m.step(0.1), Ok(Outcome::Integrated { settled: false }));
        assert_eq!(m.hold, None);
    }
}

#[test]
fn a_restored_hold_stands_only_where_it_still_holds_and_leaves_the_solver_as_it_was() {
    let mut m = Model::new(equilibrium(), true);
    assert_eq!(m.step(0.1), Ok(Outcome::Integrated { settled: true }));
    let solver = m.solver.clone();
    assert!(m.restored_hold_stands(m.t, true));
    assert_eq!(m.solver, solver, "checked on a copy of the solver");
    assert!(
        !m.restored_hold_stands(m.t, false),
        "a right-hand side moving in time"
    );
    m.u = 0.6;
    assert!(!m.restored_hold_stands(m.t, true), "other inputs");
    m.u = 0.5;
    m.x[2] += 1e-3;
    assert!(
        !m.restored_hold_stands(m.t, true),
        "states off the equilibrium"
    );
    m.hold = None;
    m.x = equilibrium();
    assert!(!m.restored_hold_stands(m.t, true), "no hold to stand");
}

#[test]
fn by_differences_is_the_right_hand_sides_f_alone() {
    /// A right-hand side that claims a (wrong) closed-form Jacobian.
    struct Claims(Dahlquist3);
    impl Rhs<3> for Claims {
        fn f(&mut self, t: f64, x: &[f64; 3]) -> [f64; 3] {
            self.0.f(t, x)
        }
        fn jacobian(&mut self, _t: f64, _x: &[f64; 3]) -> Option<usm_solver::Jacobian<3>> {
            Some(usm_solver::Jacobian {
                dfdx: [[7.0; 3]; 3],
                dfdt: [0.0; 3],
            })
        }
    }
    let d = Dahlquist3 {
        u: 0.5,
        nan_after: f64::INFINITY,
    };
    let mut r = cosim::ByDifferences(Claims(d));
    let x = [1.0, 2.0, 3.0];
    assert_eq!(r.f(0.0, &x), Dahlquist3 { ..d }.f(0.0, &x));
    assert!(r.jacobian(0.0, &x).is_none(), "the solver's differences");
}
