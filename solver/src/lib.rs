//! Adaptive stiff integrator for Co-Simulation: the L-stable Rosenbrock-W
//! method ROS34PW2 (order 3, embedded order 2, 4 stages; and, chosen by
//! [`Method`], two-stage Gauss–Legendre collocation, [`gauss`]) of
//! J. Rang and L. Angermann, "New Rosenbrock W-methods of order 3 for partial
//! differential algebraic equations of index 1", BIT Numer. Math. 45 (2005)
//! 761–787. Implementation form, step-size control and starting step follow
//! Hairer & Wanner, *Solving ODE II* §IV.7–8, and Hairer, Nørsett & Wanner,
//! *Solving ODE I* §II.4.
//!
//! # Why ROS34PW2
//! The rotor states see a lightly damped ~10 kHz axial contact mode, a
//! 2·f_s carrier ripple, ~1 ms run-up and, at standstill, a self-locking
//! regularisation with ∂ω̇/∂ω down to −1e7 1/s. Under an ideal wave the
//! solution settles and steps must grow towards the communication step,
//! limited by accuracy, not stability: that needs an L-stable implicit
//! method. A linearly implicit one costs one small linear factorisation per
//! step (a cofactor inverse for 3 states) and no Newton iteration. Being a
//! *W*-method, it keeps order 3 with an approximate or stale Jacobian (and
//! ∂f/∂t), so the finite-difference Jacobian (N + 1 right-hand-side calls,
//! 4 for the rotor, the dominant cost) is reused over several steps; a
//! model with a closed-form Jacobian can hand it over instead ([`Rhs`]).
//!
//! # Why written here rather than taken from an integrator crate
//! The FMU needs, all at once: no heap allocation inside a `doStep`; no
//! panic paths (it is called from C); the *whole* solver state — step size,
//! cached Jacobian and its age — serialisable with serde so that
//! `fmi2SerializeFMUstate` + restore continues bit for bit (serde_json with
//! its `float_roundtrip` feature parses every float it wrote back to the
//! same bits); a small stiff system of fixed size (the 3 rotor states, the
//! stator's 9) with Jacobian reuse across steps and across communication
//! points. General-purpose ODE crates are built for arbitrary dimension
//! (heap vectors/matrices) and keep their controller state private, so
//! meeting all of this would mean forking one; the method itself is ~300
//! lines, cheaper to own and to verify (see `tests/solver.rs`).
//!
//! # Tolerances
//! Error per component is measured against `atol_i + rtol·|x_i|` with
//! **`atol_i = rtol · nominal_i`**: the states differ by orders of magnitude
//! (w_R ~ 1e-6 m, ẇ_R ~ 1e-3 m/s, ω_R ~ 1 rad/s), so a single absolute
//! tolerance would be meaningless. The norm is the RMS over components; a
//! step is accepted when it is ≤ 1.
//!
//! # Files
//! - this one: the right-hand side's traits ([`Rhs`], [`Quadrature`]), the
//!   [`Integrator`] with its state, tolerances, Jacobian cache, starting
//!   step and public calls;
//! - `control.rs`: the step loop of [`Integrator::advance`] and the
//!   step-size controller, plain and periodic;
//! - [`ros34pw2`]: the method's coefficients and one step; `linear.rs`: its
//!   linear solves (one matrix I − hγW̃, four right-hand sides);
//! - [`gauss`]: the alternative [`Method::GaussLegendre2`], two-stage
//!   Gauss–Legendre collocation (order 4, symplectic) by a simplified
//!   Newton iteration, for a lightly damped oscillation whose energy ledger
//!   must close whatever the state's error (the same loop, controller,
//!   budgets and counters; tested in `tests/gauss_legendre.rs`);
//! - `stability.rs`: whether a Jacobian of any size is attracting (the
//!   steady-state test of [`Integrator::equilibrium_distance`]);
//! - `tests.rs`: the periodic controller's unit test (the integrator
//!   against closed forms, its order and round trips: tests/solver.rs).
#![forbid(unsafe_code)]

mod control;
pub mod gauss;
mod linear;
pub mod ros34pw2;
mod stability;
#[cfg(test)]
mod tests;

use control::Peak;
pub use ros34pw2::Jacobian;
use std::fmt;

/// A right-hand side x' = f(t, x) of `N` states, for [`Integrator`].
///
/// Every `FnMut(f64, &[f64; N]) -> [f64; N]` closure is one, with the
/// default Jacobian: forward differences (N + 1 evaluations of f). A model
/// that knows ∂f/∂x and ∂f/∂t in closed form implements
/// [`jacobian`](Rhs::jacobian) (or wraps its closures in [`WithJacobian`]):
/// cheaper, and exact where differences lose digits. Being a W-method, the
/// solver keeps its order with either.
pub trait Rhs<const N: usize> {
    /// f(t, x).
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N];

    /// ∂f/∂x and ∂f/∂t at (t, x), if known in closed form; `None` (the
    /// default) lets the solver take forward differences. A non-finite
    /// entry fails the step like a non-finite f.
    fn jacobian(&mut self, t: f64, x: &[f64; N]) -> Option<Jacobian<N>> {
        let _ = (t, x);
        None
    }

    /// Accepted steps after which the Jacobian is re-evaluated even when
    /// all goes well (default [`MAX_JAC_AGE`]). A right-hand side whose
    /// closed-form Jacobian costs about one evaluation of f can ask for 1:
    /// with the Jacobian of the current point the W-method is a true
    /// Rosenbrock method.
    fn max_jacobian_age(&self) -> u32 {
        MAX_JAC_AGE
    }

    /// The period (s) of a periodic forcing at time t, if f has one, over
    /// which the local error estimate repeats: the controller then sizes
    /// the step for the largest error of the last period, not for the
    /// last step's (see [`Integrator`]'s `peak`). `None` (the default):
    /// the plain controller. It pays when the error constant varies little
    /// along the period and the plain controller keeps overshooting (the
    /// contact's ripple: rejections 5.8 → 0 per period, 15–20 % fewer
    /// evaluations); where the constant varies several-fold, sizing every
    /// step for the worst phase costs steps.
    fn error_period(&self, t: f64) -> Option<f64> {
        let _ = t;
        None
    }

    /// The work this right-hand side has done so far beyond the solver's
    /// count of its calls, in units of its own that grow with what its
    /// evaluations cost (counted, never timed, so that a budget on it is
    /// reproducible bit for bit): e.g. the integrand evaluations of a
    /// quadrature inside f or inside the Jacobian. Cumulative, from any
    /// start: the solver reads it at the start of an `advance` and at
    /// every attempt, and bounds the increase with the calls
    /// ([`Integrator::set_max_work`]). Default 0: each evaluation of f and
    /// each Jacobian is one unit.
    fn work(&self) -> u64 {
        0
    }

    /// Within one [`Integrator::advance`], the relative change of the step
    /// h within which the factorised I − h_w γ W of an earlier attempt with
    /// the same Jacobian is kept instead of factorised anew (the W-method
    /// with W' = (h_w/h) W, `ros34pw2::step_factored`); 0 (the default):
    /// factorised at every attempt.
    fn factor_reuse(&self) -> f64 {
        0.0
    }
}

impl<const N: usize, F: FnMut(f64, &[f64; N]) -> [f64; N]> Rhs<N> for F {
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        self(t, x)
    }
}

/// A right-hand side with `M` quadrature components q' = g(t, x) for
/// [`Integrator::advance_with_quadrature`]: integrals along the solution
/// (energies from powers) that feed nothing back into f.
///
/// They ride along in the same Rosenbrock-W step as the states of the
/// augmented system (x, q) with the Jacobian's q rows taken as 0 (a
/// W-method keeps its order with any approximation): then
/// k_i^q = h g(t + α_i h, X_i) at the stage states X_i, and
/// q₁ = q₀ + Σ b_i k_i^q, order 3 like x. They stay outside the error
/// norm and the step control, so the states and the steps are those of
/// [`Integrator::advance`] bit for bit.
pub trait Quadrature<const N: usize, const M: usize>: Rhs<N> {
    /// f(t, x) and g(t, x) together (a model computes both in one pass);
    /// f must be [`Rhs::f`]'s value to the bit.
    fn f_and_g(&mut self, t: f64, x: &[f64; N]) -> ([f64; N], [f64; M]);
}

/// A plain right-hand side as one with no quadrature components.
struct NoQuadrature<'a, F>(&'a mut F);

impl<const N: usize, F: Rhs<N>> Rhs<N> for NoQuadrature<'_, F> {
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        self.0.f(t, x)
    }
    fn jacobian(&mut self, t: f64, x: &[f64; N]) -> Option<Jacobian<N>> {
        self.0.jacobian(t, x)
    }
    fn max_jacobian_age(&self) -> u32 {
        self.0.max_jacobian_age()
    }
    fn error_period(&self, t: f64) -> Option<f64> {
        self.0.error_period(t)
    }
    fn work(&self) -> u64 {
        self.0.work()
    }
    fn factor_reuse(&self) -> f64 {
        self.0.factor_reuse()
    }
}

impl<const N: usize, F: Rhs<N>> Quadrature<N, 0> for NoQuadrature<'_, F> {
    fn f_and_g(&mut self, t: f64, x: &[f64; N]) -> ([f64; N], [f64; 0]) {
        (self.0.f(t, x), [])
    }
}

/// A right-hand side `.0` with its Jacobian `.1` (`None` where the closed
/// form is not available: forward differences there).
pub struct WithJacobian<F, J>(pub F, pub J);

impl<const N: usize, F, J> Rhs<N> for WithJacobian<F, J>
where
    F: FnMut(f64, &[f64; N]) -> [f64; N],
    J: FnMut(f64, &[f64; N]) -> Option<Jacobian<N>>,
{
    fn f(&mut self, t: f64, x: &[f64; N]) -> [f64; N] {
        (self.0)(t, x)
    }

    fn jacobian(&mut self, t: f64, x: &[f64; N]) -> Option<Jacobian<N>> {
        (self.1)(t, x)
    }
}

/// The method an [`Integrator`] steps with (part of its serialised state;
/// a state serialised before there was a choice is ROS34PW2's).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Method {
    /// ROS34PW2 (the module docs): L-stable, linearly implicit, order 3.
    #[default]
    Ros34pw2,
    /// Two-stage Gauss–Legendre collocation ([`gauss`]): A-stable,
    /// symplectic, order 4, its stages by a simplified Newton iteration;
    /// a quadratic energy's balance, integrated as quadratures of the same
    /// stages, closes to the Newton tolerance whatever the state's error.
    GaussLegendre2,
}

/// The Jacobian is re-evaluated after this many accepted steps even when
/// all goes well (the contact switches between regimes; a W-method is
/// accurate with a stale one but stability of the stiff modes is not).
pub const MAX_JAC_AGE: u32 = 8;
/// Distance (in units of the tolerance, the step-control norm) from an
/// equilibrium below which a Co-Simulation step may hold the states at it
/// ([`Integrator::is_steady`]): the held state is then off the exact
/// equilibrium by at most a thousandth of what one step may err.
pub const STEADY_TOLERANCE: f64 = 1e-3;
/// Default cap on step attempts (accepted + rejected) per `advance`.
const DEFAULT_MAX_STEPS: u64 = 1_000_000;
/// Range of the relative tolerance.
const RTOL_MIN: f64 = 1e-13;
const RTOL_MAX: f64 = 0.1;

/// Failure of [`Integrator::advance`]. On error, `x` holds the last accepted
/// state, which is the state at the reported `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverError {
    /// The right-hand side (or the initial state) was NaN/Inf at `t`.
    NonFinite { t: f64 },
    /// The controller asked for a step `h` below the resolution of `t`
    /// (also returned for a backward interval, with `h = t1 − t0 < 0`).
    StepTooSmall { t: f64, h: f64 },
    /// The cap on step attempts or on work units per call
    /// ([`Integrator::set_max_steps`], [`Integrator::set_max_work`]) was
    /// reached at `t`.
    TooManySteps { t: f64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NonFinite { t } => {
                write!(f, "non-finite right-hand side or state at t = {t:e} s")
            }
            SolverError::StepTooSmall { t, h } => {
                write!(f, "step size {h:e} s too small at t = {t:e} s")
            }
            SolverError::TooManySteps { t } => {
                write!(
                    f,
                    "too many steps in one communication step, stopped at t = {t:e} s"
                )
            }
        }
    }
}

impl std::error::Error for SolverError {}

/// Work counters, cumulative since [`Integrator::new`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
    pub jacobians: u64,
    /// Work units ([`Rhs::work`]): one per evaluation of f and per
    /// Jacobian, plus what the right-hand side reported beyond them.
    #[serde(default)]
    pub work: u64,
}

/// Adaptive ROS34PW2 integrator for `N` states; see the module doc.
///
/// All state lives here (no heap) and serialises as it is: a restore
/// continues bit for bit. A deserialised value is only as sound as its
/// source: check it with [`validate`](Self::validate) before stepping.
/// Serialisable for `N` ≤ 32 (serde's array implementations).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
#[serde(bound(
    serialize = "[f64; N]: serde::Serialize, [[f64; N]; N]: serde::Serialize",
    deserialize = "[f64; N]: serde::Deserialize<'de>, [[f64; N]; N]: serde::Deserialize<'de>"
))]
pub struct Integrator<const N: usize> {
    rtol: f64,
    nominal: [f64; N],
    atol: [f64; N],
    /// Proposed step size for the next step; 0 = unknown (choose automatically).
    h: f64,
    /// Optional cap on the step (an `Option` rather than an infinite cap,
    /// which JSON could not carry).
    h_max: Option<f64>,
    max_steps: u64,
    /// Cap on the work units per `advance` ([`Stats::work`]); `u64::MAX`:
    /// none but `max_steps`.
    #[serde(default = "unbounded")]
    max_work: u64,
    jac: Option<Jacobian<N>>,
    /// The method it steps with ([`Integrator::with_method`]).
    #[serde(default)]
    method: Method,
    /// Accepted steps since `jac` was evaluated; 0 = at the current point.
    jac_age: u32,
    /// With a periodic forcing ([`Rhs::error_period`]): the largest error
    /// constant err/h³ seen in the current and in the previous window of
    /// one period, and when the current window began.
    #[serde(default)]
    peak: Peak,
    stats: Stats,
}

/// No cap on the work units (a state serialised before they existed).
fn unbounded() -> u64 {
    u64::MAX
}

/// J⁻¹ f₀ (the Newton step to the equilibrium of the linearisation, with the
/// opposite sign) if all eigenvalues of J have negative real parts; `None`
/// otherwise (singular, or not attracting). 3 × 3: Routh–Hurwitz; any other
/// N: the Cayley-transform test of [`stability`] in the variables scaled by
/// `nominal`.
fn newton_step_if_stable<const N: usize>(
    dfdx: &[[f64; N]; N],
    f0: &[f64; N],
    nominal: &[f64; N],
) -> Option<[f64; N]> {
    if N != 3 {
        return stability::newton_step_if_attracting(dfdx, f0, nominal);
    }
    let rows: &[[f64; N]; 3] = dfdx.as_slice().try_into().ok()?;
    let mut j3 = [[0.0; 3]; 3];
    for (r, row) in rows.iter().enumerate() {
        j3[r] = row.as_slice().try_into().ok()?;
    }
    let f3: &[f64; 3] = f0.as_slice().try_into().ok()?;
    let delta = newton_step_if_stable_3(&j3, f3)?;
    delta.as_slice().try_into().ok()
}

/// [`newton_step_if_stable`] for N = 3: Routh–Hurwitz on the characteristic
/// polynomial.
fn newton_step_if_stable_3(dfdx: &[[f64; 3]; 3], f0: &[f64; 3]) -> Option<[f64; 3]> {
    let j = nalgebra::Matrix3::from_fn(|r, c| dfdx[r][c]);
    // s³ + c2 s² + c1 s + c0: all roots in the left half-plane iff
    // c2 > 0, c0 > 0 and c2 c1 > c0.
    let c2 = -j.trace();
    let c1 = j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)] + j[(0, 0)] * j[(2, 2)]
        - j[(0, 2)] * j[(2, 0)]
        + j[(1, 1)] * j[(2, 2)]
        - j[(1, 2)] * j[(2, 1)];
    let c0 = -j.determinant();
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(c2 > 0.0 && c0 > 0.0 && c2 * c1 > c0) {
        return None;
    }
    let delta = j.lu().solve(&nalgebra::Vector3::from_column_slice(f0))?;
    Some(delta.into())
}

impl<const N: usize> Integrator<N> {
    /// Integrator with relative tolerance `rtol` and absolute tolerances
    /// `atol_i = rtol · nominal_i`.
    ///
    /// `rtol` is clamped to [1e-13, 0.1] (NaN → 1e-6); a nominal value that is
    /// zero or non-finite is replaced by 1, negative ones by their magnitude.
    pub fn new(rtol: f64, nominal: [f64; N]) -> Self {
        let rtol = if rtol.is_nan() {
            1e-6
        } else {
            rtol.clamp(RTOL_MIN, RTOL_MAX)
        };
        let mut nom = [1.0; N];
        let mut atol = [0.0; N];
        for i in 0..N {
            let v = nominal[i].abs();
            nom[i] = if v.is_finite() && v > 0.0 { v } else { 1.0 };
            atol[i] = rtol * nom[i];
        }
        Integrator {
            rtol,
            nominal: nom,
            atol,
            h: 0.0,
            h_max: None,
            max_steps: DEFAULT_MAX_STEPS,
            max_work: u64::MAX,
            jac: None,
            method: Method::Ros34pw2,
            jac_age: 0,
            peak: Peak::default(),
            stats: Stats::default(),
        }
    }

    /// Refuses what `new` and `advance` could never have produced (a
    /// tampered or corrupted serialised state), so that it cannot reach the
    /// stepper: `rtol` in [1e-13, 0.1], nominal values and absolute
    /// tolerances finite and positive, a finite step h ≥ 0, a cap (if any)
    /// finite and positive, at least one step allowed, a finite Jacobian.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |x: &f64| x.is_finite() && *x > 0.0;
        if !(RTOL_MIN..=RTOL_MAX).contains(&self.rtol) {
            return Err(format!("solver rtol = {}", self.rtol));
        }
        if !self.nominal.iter().chain(&self.atol).all(positive) {
            return Err("solver nominal or atol not finite and positive".into());
        }
        if !(self.h.is_finite() && self.h >= 0.0 && self.h_max.as_ref().is_none_or(positive)) {
            return Err(format!(
                "solver step h = {}, h_max = {:?}",
                self.h, self.h_max
            ));
        }
        if self.max_steps == 0 || self.max_work == 0 {
            return Err(format!(
                "solver max_steps = {}, max_work = {} (at least 1 each)",
                self.max_steps, self.max_work
            ));
        }
        if !self.peak.is_valid() {
            return Err(format!("solver error peak {:?}", self.peak));
        }
        if self.jac.as_ref().is_some_and(|j| !j.is_finite()) {
            return Err("solver Jacobian not finite".into());
        }
        Ok(())
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The same integrator stepping with `method` (ROS34PW2 by default).
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// Steps from now on with `method`; the step size, the Jacobian and the
    /// counters carry over (they only steer and count).
    pub fn set_method(&mut self, method: Method) {
        self.method = method;
    }

    pub fn method(&self) -> Method {
        self.method
    }

    /// Cap the step size, e.g. a fraction of the carrier period when the
    /// non-ideal wave is integrated instantaneously. `h <= 0`, NaN or
    /// infinity remove the cap.
    pub fn set_max_step(&mut self, h: f64) {
        self.h_max = (h.is_finite() && h > 0.0).then_some(h);
    }

    /// Cap the step attempts (accepted + rejected) per [`advance`](Self::advance)
    /// (default 1e6); at least 1.
    pub fn set_max_steps(&mut self, n: u64) {
        self.max_steps = n.max(1);
    }

    /// Cap the work units per [`advance`](Self::advance): one per
    /// evaluation of f and per Jacobian, plus what the right-hand side
    /// reports beyond them ([`Rhs::work`]); at least 1, `u64::MAX` (the
    /// default) for none. An attempt starts only while the call has spent
    /// less, so one call spends at most the cap plus one attempt's work.
    /// Reached: `TooManySteps` at the last accepted point, as the cap on
    /// attempts.
    pub fn set_max_work(&mut self, units: u64) {
        self.max_work = units.max(1);
    }

    /// Step size the next step will try (before the cap and clipping);
    /// `None` until chosen.
    pub fn step_size(&self) -> Option<f64> {
        if self.h > 0.0 {
            Some(self.h)
        } else {
            None
        }
    }

    pub fn rtol(&self) -> f64 {
        self.rtol
    }

    /// The nominal values the absolute tolerances are scaled by.
    pub fn nominal(&self) -> [f64; N] {
        self.nominal
    }

    /// `atol_i = rtol · nominal_i`.
    pub fn atol(&self) -> [f64; N] {
        self.atol
    }

    /// Whether this is the solver [`Integrator::new`]`(rtol, nominal)`
    /// makes, its step size, Jacobian and counters aside (which only steer
    /// or count): a restored FMU state's check, the message naming what
    /// differs.
    pub fn check_made_with(&self, rtol: f64, nominal: [f64; N]) -> Result<(), String> {
        let expected = Integrator::new(rtol, nominal);
        if self.rtol == rtol && self.atol == expected.atol && self.nominal == expected.nominal {
            return Ok(());
        }
        Err(format!(
            "solver rtol = {:e}, nominal = {:?}, atol = {:?}, but rtol = {rtol:e} gives nominal = {:?}, atol = {:?}",
            self.rtol, self.nominal, self.atol, expected.nominal, expected.atol
        ))
    }

    #[inline]
    fn eval<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
    ) -> Result<[f64; N], SolverError> {
        self.stats.rhs_evals += 1;
        let v = f.f(t, x);
        if ros34pw2::all_finite(&v) {
            Ok(v)
        } else {
            Err(SolverError::NonFinite { t })
        }
    }

    /// f and g at an accepted point, counted as one evaluation.
    #[inline]
    fn eval_g<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
    ) -> Result<([f64; N], [f64; M]), SolverError> {
        self.stats.rhs_evals += 1;
        let (v, g) = f.f_and_g(t, x);
        if ros34pw2::all_finite(&v) {
            Ok((v, g))
        } else {
            Err(SolverError::NonFinite { t })
        }
    }

    /// RMS of `e_i / (atol_i + rtol·max(|a_i|, |b_i|))`.
    fn norm(&self, e: &[f64; N], a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let sc = self.atol[i] + self.rtol * a[i].abs().max(b[i].abs());
            let r = e[i] / sc;
            s += r * r;
        }
        (s / N as f64).sqrt()
    }

    /// Difference of two states in tolerance units (the step-control norm).
    pub fn distance(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut d = [0.0; N];
        for i in 0..N {
            d[i] = a[i] - b[i];
        }
        self.norm(&d, a, b)
    }

    /// Evaluates a fresh Jacobian at (t, x) — the right-hand side's own if
    /// it has one, else forward differences (`f0 = f(t, x)`, `h` the time
    /// scale of ∂f/∂t) — and caches it; `None`, leaving the cache as it was,
    /// if it is not finite.
    fn fresh_jacobian<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
        f0: &[f64; N],
        h: f64,
    ) -> Option<Jacobian<N>> {
        self.stats.jacobians += 1;
        let jac = match f.jacobian(t, x) {
            Some(exact) => Some(exact).filter(Jacobian::is_finite),
            None => {
                let mut n_ev = 0u64;
                let mut fc = |tt: f64, xx: &[f64; N]| {
                    n_ev += 1;
                    f.f(tt, xx)
                };
                let jac = ros34pw2::fd_jacobian(&mut fc, t, x, f0, h, &self.nominal);
                self.stats.rhs_evals += n_ev;
                jac
            }
        };
        if jac.is_some() {
            self.jac = jac;
            self.jac_age = 0;
        }
        jac
    }

    /// How far `x` is from the equilibrium of a right-hand side that does not
    /// depend on time, in tolerance units: ‖J⁻¹ f(x)‖, the Newton step to
    /// the equilibrium of the linearisation. `None` when the linearisation
    /// is singular or not attracting (Routh–Hurwitz on the characteristic
    /// polynomial of J), since then closeness says nothing about the future.
    /// For N = 3 stability is Routh–Hurwitz's test, for any other N the
    /// Cayley-transform test of `stability.rs` (undecided: `None`, "not
    /// known to be stable").
    /// Uses the cached Jacobian when there is one (near an equilibrium it is
    /// taken at practically the same point); one RHS evaluation, and
    /// without a cached Jacobian a fresh one (N + 1 more by differences).
    pub fn equilibrium_distance<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
    ) -> Option<f64> {
        let f0 = self.eval(f, t, x).ok()?;
        let jac = match self.jac {
            Some(j) => j,
            None => self.fresh_jacobian(f, t, x, &f0, self.h.max(f64::EPSILON))?,
        };
        let delta = newton_step_if_stable(&jac.dfdx, &f0, &self.nominal)?;
        let d = self.norm(&delta, x, x);
        d.is_finite().then_some(d)
    }

    /// Whether a step from `x0` to `x1` (at `t`) ended at a steady state:
    /// it left the state practically unchanged ([`distance`](Self::distance)
    /// ≤ [`STEADY_TOLERANCE`]) and `x1` is within [`STEADY_TOLERANCE`] of a
    /// stable equilibrium ([`equilibrium_distance`](Self::equilibrium_distance)).
    /// Only meaningful for a right-hand side constant in time with the
    /// inputs held: then the state may be held there while they are.
    pub fn is_steady<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        x0: &[f64; N],
        x1: &[f64; N],
    ) -> bool {
        self.distance(x0, x1) <= STEADY_TOLERANCE
            && self
                .equilibrium_distance(f, t, x1)
                .is_some_and(|d| d <= STEADY_TOLERANCE)
    }

    /// ‖J⁻¹ f₀‖ in tolerance units with the cached Jacobian, `f0` = f at
    /// `x`: [`equilibrium_distance`](Self::equilibrium_distance) without its
    /// evaluation and its stability test, for a state held at a steady
    /// state (the cached Jacobian found attracting there, and unchanged
    /// while no step is taken) under inputs that moved slightly. `None`
    /// without a cached Jacobian or when it is singular.
    pub fn newton_distance(&self, f0: &[f64; N], x: &[f64; N]) -> Option<f64> {
        let jac = self.jac?;
        let delta = linear::Lu::<N>::new(jac.dfdx)?.solve(f0);
        let d = self.norm(&delta, x, x);
        d.is_finite().then_some(d)
    }

    /// Starting step (Hairer, Nørsett & Wanner, Solving ODE I, §II.4),
    /// bounded by the interval and the cap.
    fn initial_step<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
        f0: &[f64; N],
        span: f64,
    ) -> f64 {
        let hcap = self.h_max.map_or(span, |cap| span.min(cap));
        let d0 = self.norm(x, x, x);
        let d1 = self.norm(f0, x, x);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(hcap);
        let mut x1 = *x;
        for i in 0..N {
            x1[i] += h0 * f0[i];
        }
        self.stats.rhs_evals += 1;
        let f1 = f.f(t + h0, &x1);
        if !ros34pw2::all_finite(&f1) {
            // Probe left the domain of f: start small, the controller grows h.
            return (0.01 * h0).min(hcap);
        }
        let mut df = [0.0; N];
        for i in 0..N {
            df[i] = f1[i] - f0[i];
        }
        let d2 = self.norm(&df, x, x) / h0;
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / dm).powf(1.0 / (ros34pw2::ORDER as f64 + 1.0))
        };
        let h = (100.0 * h0).min(h1).min(hcap);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            hcap
        }
    }

    /// Advance `x` from `t0` to exactly `t1`.
    ///
    /// `t1` is computed by the caller (not accumulated here); the last step is
    /// clipped to land on it. The proposed step size is kept across calls,
    /// and a clipped step does not shrink it, so results do not depend on
    /// the communication step beyond the tolerance. The Jacobian is kept
    /// across calls too: after a discontinuity of the inputs it is stale,
    /// which a W-method tolerates; the error control rejects what the jump
    /// spoils, and two rejections in a row bring a fresh Jacobian.
    ///
    /// `t1 == t0` does nothing; `t1 < t0` gives `StepTooSmall` with `h < 0`.
    /// NaN/Inf from f at a trial stage (or a singular I − hγW) retries the
    /// step 4× smaller, at most 8 times per call, then gives `NonFinite`;
    /// NaN/Inf at an accepted point or in the Jacobian gives it at once.
    /// At most `max_steps` attempts (default 1e6, [`set_max_steps`](Self::set_max_steps))
    /// per call, then `TooManySteps`.
    /// On error, `x` is the last accepted state (at the `t` in the error).
    pub fn advance<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        t1: f64,
    ) -> Result<(), SolverError> {
        self.advance_with_quadrature(&mut NoQuadrature(f), t0, x, &mut [], t1)
    }

    /// [`advance`](Self::advance), and the quadrature components `q`
    /// advanced by ∫ g dt over the accepted steps (see [`Quadrature`]): the
    /// same steps, states and statistics as `advance`. On error, `q` is the
    /// integral up to the last accepted state.
    pub fn advance_with_quadrature<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        q: &mut [f64; M],
        t1: f64,
    ) -> Result<(), SolverError> {
        self.advance_with_quadrature_reporting(f, t0, x, q, t1, &mut |_| {})
    }

    /// [`advance`](Self::advance), telling `reached` the accepted steps as
    /// [`advance_with_quadrature_reporting`](Self::advance_with_quadrature_reporting).
    pub fn advance_reporting<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        t1: f64,
        reached: &mut dyn FnMut(f64),
    ) -> Result<(), SolverError> {
        self.advance_with_quadrature_reporting(&mut NoQuadrature(f), t0, x, &mut [], t1, reached)
    }

    /// [`advance_with_quadrature`](Self::advance_with_quadrature), the same
    /// steps and numbers, and `reached(t)` at each accepted step's end
    /// inside (t0, t1) (for an importer that watches inside a
    /// communication step: FMI 3.0's intermediate update).
    pub fn advance_with_quadrature_reporting<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        q: &mut [f64; M],
        t1: f64,
        reached: &mut dyn FnMut(f64),
    ) -> Result<(), SolverError> {
        let mut xc = *x;
        let start = self.work_mark(f);
        let result = self.integrate(f, t0, &mut xc, q, t1, reached, start);
        self.stats.work = self.stats.work.saturating_add(self.work_since(f, &start));
        // The one exit, on success and on failure: `xc` always holds the
        // last accepted state.
        *x = xc;
        result
    }
}
