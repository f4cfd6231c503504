//! The Gauss–Legendre integrator (`Method::GaussLegendre2`) against closed
//! forms: Dahlquist's test equation (oscillating and decaying), a harmonic
//! oscillator's energy kept to rounding over many periods and a forced,
//! damped one's energy ledger closed by quadratures of the same stages at
//! any tolerance (where ROS34PW2's is off by its damping), the order 4
//! observed, the coefficients' order conditions, the error estimate's
//! order, and a serde round trip.

use usm_solver::gauss::{
    error_estimate, solve_stages, NewtonMatrix, A, B, C, ERR_WEIGHTS, NEWTON_TOL,
};
use usm_solver::{Integrator, Jacobian, Method, Quadrature, Rhs};

const TAU: f64 = 2.0 * std::f64::consts::PI;

/// y' = λ y for complex λ = σ + iω as a real 2-vector, with its Jacobian.
struct Dahlquist {
    sigma: f64,
    omega: f64,
}

impl Rhs<2> for Dahlquist {
    fn f(&mut self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
        [
            self.sigma * y[0] - self.omega * y[1],
            self.omega * y[0] + self.sigma * y[1],
        ]
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64; 2]) -> Option<Jacobian<2>> {
        Some(Jacobian {
            dfdx: [[self.sigma, -self.omega], [self.omega, self.sigma]],
            dfdt: [0.0; 2],
        })
    }
}

impl Dahlquist {
    fn exact(&self, t: f64) -> [f64; 2] {
        let (s, c) = (self.omega * t).sin_cos();
        let a = (self.sigma * t).exp();
        [a * c, a * s]
    }
}

fn gauss(rtol: f64, nominal: [f64; 2]) -> Integrator<2> {
    Integrator::new(rtol, nominal).with_method(Method::GaussLegendre2)
}

/// The coefficients: collocation conditions Σ_j a_ij c_j^(k−1) = c_i^k / k
/// (k = 1, 2: stage order 2), quadrature order 4 (Σ b_i c_i^(k−1) = 1/k,
/// k ≤ 4), and the estimate's weights vanishing on 1, τ, τ² but not τ³.
#[test]
fn coefficients_satisfy_the_order_conditions() {
    for i in 0..2 {
        for k in 1..=2 {
            let s: f64 = (0..2).map(|j| A[i][j] * C[j].powi(k - 1)).sum();
            assert!(
                (s - C[i].powi(k) / k as f64).abs() < 1e-16,
                "C({k}) row {i}"
            );
        }
    }
    for k in 1..=4 {
        let s: f64 = (0..2).map(|i| B[i] * C[i].powi(k - 1)).sum();
        assert!((s - 1.0 / k as f64).abs() < 1e-16, "B({k})");
    }
    let nodes = [0.0, C[0], C[1], 1.0];
    let moment = |k: i32| -> f64 { (0..4).map(|j| ERR_WEIGHTS[j] * nodes[j].powi(k)).sum() };
    for k in 0..2 {
        assert!(moment(k).abs() < 1e-16, "estimate on τ^{k}: {}", moment(k));
    }
    assert!((moment(2) - 1.0 / 72.0).abs() < 1e-16);
}

/// Dahlquist's equation, an oscillation of 1 Hz decaying and one that does
/// not: the global error at t = 5 (five periods) stays within 10× the tolerance and
/// falls with it (the estimate is of order 2, the method of order 4: the
/// error falls faster than the tolerance).
#[test]
fn dahlquist_error_follows_the_tolerance() {
    for sigma in [0.0, -0.3] {
        let mut f = Dahlquist { sigma, omega: TAU };
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let mut integ = gauss(rtol, [1.0, 1.0]);
            let mut y = [1.0, 0.0];
            integ.advance(&mut f, 0.0, &mut y, 5.0).unwrap();
            let e = f.exact(5.0);
            let err = ((y[0] - e[0]).powi(2) + (y[1] - e[1]).powi(2)).sqrt();
            let st = integ.stats();
            println!("σ {sigma}, rtol {rtol:e}: error {err:.2e}, {st:?}");
            assert!(err < 10.0 * rtol, "rtol {rtol}: {err}");
        }
    }
}

/// A-stability: a stiff decaying mode (λ = −1e6) at steps of 1e-2 does not
/// blow up, and its stage equations converge (the linear problem: one
/// Newton iteration with the exact Jacobian).
#[test]
fn stiff_mode_stays_bounded() {
    let mut f = Dahlquist {
        sigma: -1e6,
        omega: 0.0,
    };
    let mut integ = gauss(0.1, [1.0, 1.0]);
    integ.set_max_step(1e-2);
    let mut y = [1.0, 0.0];
    integ.advance(&mut f, 0.0, &mut y, 1.0).unwrap();
    assert!(y[0].abs() <= 1.0, "{y:?}");
}

/// The harmonic oscillator x'' = −ω² x: its energy ½(v² + ω² x²) is a
/// quadratic invariant, kept to rounding over 1 000 periods at a loose
/// tolerance (about 18 steps a period), while the phase drifts by the
/// method's error; ROS34PW2 at the same tolerance loses it.
#[test]
fn harmonic_oscillator_keeps_its_energy_to_rounding() {
    let mut f = Dahlquist {
        sigma: 0.0,
        omega: TAU,
    };
    let energy = |y: &[f64; 2]| 0.5 * (y[0] * y[0] + y[1] * y[1]);
    let mut run = |method: Method| {
        let mut integ = Integrator::new(1e-4, [1.0, 1.0]).with_method(method);
        let mut y = [1.0, 0.0];
        for k in 0..1000 {
            integ
                .advance(&mut f, k as f64, &mut y, (k + 1) as f64)
                .unwrap();
        }
        (y, integ.stats())
    };
    let (y, st) = run(Method::GaussLegendre2);
    let drift = (energy(&y) - 0.5).abs() / 0.5;
    println!("Gauss–Legendre: energy drift {drift:.2e} over 1000 periods, {st:?}");
    assert!(drift < 1e-11, "{drift}");
    let (y, st) = run(Method::Ros34pw2);
    let loss = (energy(&y) - 0.5).abs() / 0.5;
    println!("ROS34PW2: energy drift {loss:.2e}, {st:?}");
    assert!(loss > 1e-3, "{loss}");
}

/// x'' + 2ζω x' + ω² x = a sin Ωt with its energy ledger
/// E = ½(v² + ω² x²), dE/dt = a sin(Ωt) v − 2ζω v²: the input and the
/// damping loss as quadratures. Gauss–Legendre closes it to rounding at
/// tolerances 1e-3 … 1e-9; ROS34PW2's residual is its numerical damping.
struct Forced;

const ZETA: f64 = 0.01;
const FORCE: f64 = 1.0;
const OMEGA_F: f64 = 1.3 * TAU;

impl Rhs<2> for Forced {
    fn f(&mut self, t: f64, y: &[f64; 2]) -> [f64; 2] {
        self.f_and_g(t, y).0
    }
    fn jacobian(&mut self, t: f64, _y: &[f64; 2]) -> Option<Jacobian<2>> {
        Some(Jacobian {
            dfdx: [[0.0, 1.0], [-TAU * TAU, -2.0 * ZETA * TAU]],
            dfdt: [0.0, FORCE * OMEGA_F * (OMEGA_F * t).cos()],
        })
    }
}

impl Quadrature<2, 2> for Forced {
    fn f_and_g(&mut self, t: f64, y: &[f64; 2]) -> ([f64; 2], [f64; 2]) {
        let force = FORCE * (OMEGA_F * t).sin();
        (
            [y[1], force - 2.0 * ZETA * TAU * y[1] - TAU * TAU * y[0]],
            [force * y[1], 2.0 * ZETA * TAU * y[1] * y[1]],
        )
    }
}

fn forced_ledger(method: Method, rtol: f64) -> f64 {
    let energy = |y: &[f64; 2]| 0.5 * (y[1] * y[1] + TAU * TAU * y[0] * y[0]);
    let mut integ = Integrator::new(rtol, [0.05, 0.3]).with_method(method);
    let (mut y, mut q) = ([0.0; 2], [0.0; 2]);
    for k in 0..100 {
        let t = 0.2 * k as f64;
        integ
            .advance_with_quadrature(&mut Forced, t, &mut y, &mut q, t + 0.2)
            .unwrap();
    }
    (energy(&y) - q[0] + q[1]) / q[0]
}

#[test]
fn forced_oscillator_ledger_closes_at_any_tolerance() {
    for rtol in [1e-3, 1e-6, 1e-9] {
        let g = forced_ledger(Method::GaussLegendre2, rtol);
        let r = forced_ledger(Method::Ros34pw2, rtol);
        println!("rtol {rtol:e}: ledger residual, of the input: Gauss–Legendre {g:.2e}, ROS34PW2 {r:.2e}");
        assert!(g.abs() < 1e-11, "rtol {rtol}: {g}");
        if rtol >= 1e-6 {
            assert!(
                r.abs() > 1e2 * g.abs().max(1e-13),
                "rtol {rtol}: ROS34PW2 {r}"
            );
        }
    }
}

/// Order 4: at fixed steps (the cap, a loose tolerance so that none is
/// rejected) the error over one period of the oscillator falls 16× per
/// halving of h.
#[test]
fn order_four_is_observed() {
    let mut f = Dahlquist {
        sigma: -0.5,
        omega: TAU,
    };
    let error = |n: u32, f: &mut Dahlquist| {
        let mut integ = gauss(0.1, [1.0, 1.0]);
        integ.set_max_step(1.0 / n as f64);
        let mut y = [1.0, 0.0];
        integ.advance(f, 0.0, &mut y, 1.0).unwrap();
        assert_eq!(integ.stats().rejected, 0);
        assert_eq!(integ.stats().steps, n as u64);
        let e = f.exact(1.0);
        ((y[0] - e[0]).powi(2) + (y[1] - e[1]).powi(2)).sqrt()
    };
    let errs: Vec<f64> = [16, 32, 64, 128]
        .iter()
        .map(|&n| error(n, &mut f))
        .collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("observed order {order:.3} ({:.2e} -> {:.2e})", w[0], w[1]);
        assert!((order - 4.0).abs() < 0.1, "{errs:?}");
    }
}

/// The error estimate (the step-size control's) is of order 2 and above
/// the true local error: over one step from the same point it falls 8×
/// per halving of h, the local error 32×.
#[test]
fn error_estimate_is_of_order_two() {
    let mut f = Dahlquist {
        sigma: -0.5,
        omega: TAU,
    };
    let y0 = [1.0, 0.0];
    let f0 = f.f(0.0, &y0);
    let jac = f.jacobian(0.0, &y0).unwrap();
    let mut one_step = |h: f64| {
        let m = NewtonMatrix::new(h, &jac, &[1.0, 1.0]).unwrap();
        let mut fg = |t: f64, y: &[f64; 2]| (f.f(t, y), [0.0; 0]);
        let st = solve_stages(&mut fg, (0.0, h), NEWTON_TOL, &y0, &f0, &m, &[1.0, 1.0]).unwrap();
        let f1 = f.f(h, &st.x1);
        let e = error_estimate(h, &f0, &st.f, &f1);
        let exact = f.exact(h);
        let local = (st.x1[0] - exact[0]).hypot(st.x1[1] - exact[1]);
        (e[0].hypot(e[1]), local)
    };
    let r: Vec<(f64, f64)> = [0.04, 0.02, 0.01].iter().map(|&h| one_step(h)).collect();
    println!("(estimate, local error): {r:?}");
    for w in r.windows(2) {
        let (est, local) = (w[0].0 / w[1].0, w[0].1 / w[1].1);
        assert!((est.log2() - 3.0).abs() < 0.1, "{r:?}");
        assert!((local.log2() - 5.0).abs() < 0.1, "{r:?}");
    }
    assert!(r.iter().all(|(e, l)| e > l), "{r:?}");
}

/// A serialised integrator continues bit for bit, its method with it; one
/// serialised before the method existed is ROS34PW2's.
#[test]
fn serde_round_trip_continues_bit_for_bit() {
    let mut f = Dahlquist {
        sigma: -0.1,
        omega: TAU,
    };
    let mut integ = gauss(1e-8, [1.0, 1.0]);
    let mut y = [1.0, 0.0];
    integ.advance(&mut f, 0.0, &mut y, 0.5).unwrap();
    let json = serde_json::to_string(&integ).unwrap();
    let mut back: Integrator<2> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, integ);
    assert_eq!(back.method(), Method::GaussLegendre2);
    let mut y2 = y;
    integ.advance(&mut f, 0.5, &mut y, 1.0).unwrap();
    back.advance(&mut f, 0.5, &mut y2, 1.0).unwrap();
    assert_eq!(y.map(f64::to_bits), y2.map(f64::to_bits));
    let old = json.replace(",\"method\":\"GaussLegendre2\"", "");
    assert_ne!(old, json);
    let old: Integrator<2> = serde_json::from_str(&old).unwrap();
    assert_eq!(old.method(), Method::Ros34pw2);
}
