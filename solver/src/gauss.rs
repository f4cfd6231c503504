//! Gauss–Legendre collocation with two stages (order 4, A-stable,
//! symplectic; Hairer, Lubich & Wanner, *Geometric Numerical Integration*
//! §II.1.3 and §IV.2; Hairer & Wanner, *Solving ODE II* §IV.5, §IV.8 for the
//! simplified Newton iteration) for an energy ledger
//! that closes independently of the state's error.
//!
//! ```text
//! Y_i = y₀ + h Σ_j a_ij f(t + c_i h, Y_j),   y₁ = y₀ + h Σ_i b_i f(t + c_i h, Y_i)
//! c = ½ ∓ √3/6,   A = [[¼, ¼ − √3/6], [¼ + √3/6, ¼]],   b = (½, ½)
//! ```
//!
//! # Why: quadratic invariants and the ledger
//! Collocation conserves every quadratic invariant, and more: for any
//! quadratic E the collocation polynomial u (degree 2, u(0) = y₀, u(1) = y₁,
//! u'(c_i) = f(Y_i)) gives E(y₁) − E(y₀) = ∫₀¹ ∇E(u)·u' dτ, an integrand of
//! degree 3 that the two Gauss nodes integrate exactly:
//! E(y₁) − E(y₀) = h Σ b_i ∇E(Y_i)·f(Y_i). With the powers integrated as
//! quadratures on the same stages (q₁ = q₀ + h Σ b_i g(Y_i), [`Quadrature`])
//! a power balance dE/dt = ∇E·f = Σ powers that holds pointwise closes over
//! every step to the stage equations' residual (the Newton tolerance
//! [`NEWTON_TOL`]), whatever the step size and whatever the state's error.
//! ROS34PW2's L-stable damping of a lightly damped oscillation, by contrast,
//! is an energy loss no power books.
//!
//! # The simplified Newton iteration
//! With W ≈ ∂f/∂x (the [`Rhs`]'s Jacobian) the iteration matrix
//! I − h A ⊗ W has blocks that are polynomials in W and so commute: its
//! inverse is the block adjugate times D⁻¹ with
//! D = (I − h a₁₁ W)(I − h a₂₂ W) − h² a₁₂ a₂₁ W² = I − (h/2) W + (h²/12) W²
//! (tr A = ½, det A = 1/12: the (2,2) Padé denominator), so one N × N LU
//! per matrix serves, as in ROS34PW2, and no 2N × 2N system is formed. The
//! matrix only steers the iteration: any W that converges gives the same
//! stages to the Newton tolerance, so a factorisation is kept across steps while h stays within
//! [`Rhs::factor_reuse`] of the h it was made for.
//!
//! # The error estimate
//! From f(y₀), the stages and f(y₁) (which the next step starts from
//! anyway): [`ERR_WEIGHTS`], the collocation defect at the step's ends, an
//! order-2 estimate (the controller's cube root, as ROS34PW2's). Unfiltered:
//! RADAU5's filter (I − hγ₀W)⁻¹ (Solving ODE II §IV.8) bounds a stiff
//! component's estimate but shrinks an oscillatory one's by about 1/|hω|
//! (D⁻¹ by 1/|hω|²) and accepts too long steps; this method is for lightly damped oscillations,
//! whose energy it keeps, not for stiff decay (A-stable, not L-stable:
//! R(∞) = 1).

use crate::control::{kept_serves, Control, Planned, FAC_FAIL, MAX_FAIL_RETRIES};
use crate::linear::Lu;
use crate::{ros34pw2::all_finite, Integrator, Jacobian, Quadrature, Rhs, SolverError};
use nalgebra::{SMatrix, SVector};

/// √3/6.
const SQRT3_6: f64 = 0.288_675_134_594_812_9;
/// Stages.
pub const S: usize = 2;
/// The nodes c_i.
pub const C: [f64; S] = [0.5 - SQRT3_6, 0.5 + SQRT3_6];
/// The collocation matrix a_ij.
pub const A: [[f64; S]; S] = [[0.25, 0.25 - SQRT3_6], [0.25 + SQRT3_6, 0.25]];
/// The weights b_i.
pub const B: [f64; S] = [0.5, 0.5];
/// Order of the solution and of the error estimate.
pub const ORDER: u32 = 4;
pub const ORDER_EMBEDDED: u32 = 2;
/// The estimate's weights on f at the nodes (0, c₁, c₂, 1):
/// (h/24)(f(y₀) − F₁ − F₂ + f(y₁)), 1/12 of the trapezoidal rule's
/// integral of f(u(τ)) less the Gauss rule's, or equally 1/12 of h times
/// the mean collocation defect f(u) − u' at τ = 0 and τ = 1 (u' is linear
/// through F₁, F₂). Exact on 1 and τ, so O(h³): an order-2 estimate of an
/// order-4 method, conservative (for y' = iωy it is (hω)³/144 against the
/// local error (hω)⁵/720, above it up to hω ≈ 2). A third divided
/// difference on the four nodes would be of order 3 but vanishes on every
/// linear problem, where f(u(τ)) is a quadratic.
pub const ERR_WEIGHTS: [f64; 4] = [1.0 / 24.0, -1.0 / 24.0, -1.0 / 24.0, 1.0 / 24.0];
/// The stage equations are solved until the last Newton increment is at
/// most this, relative to each state's scale (its nominal value plus its
/// magnitude, RMS over both stages), or a hundredth of the tolerance if
/// that is tighter: the residual to which a quadratic energy's balance
/// closes per step, independent of the tolerance.
pub const NEWTON_TOL: f64 = 1e-12;
/// An increment below this (relative, as [`NEWTON_TOL`]) that no longer
/// shrinks is rounding: converged.
const ROUNDING_FLOOR: f64 = 1e-10;
/// Newton iterations per attempt before it counts as not converging.
pub const MAX_NEWTON: u32 = 12;

/// D = I − (h/2) W̃ + (h²/12) W̃² factorised, W̃ = S⁻¹ W S in the variables
/// scaled by the nominal values, with W̃ kept for the block adjugate.
pub struct NewtonMatrix<const N: usize> {
    lu: Lu<N>,
    w: SMatrix<f64, N, N>,
    /// The step it was made for.
    pub h_w: f64,
}

impl<const N: usize> NewtonMatrix<N> {
    /// `None` if D is singular (or W not finite).
    pub fn new(h_w: f64, jac: &Jacobian<N>, scale: &[f64; N]) -> Option<Self> {
        let w = SMatrix::<f64, N, N>::from_fn(|i, j| jac.dfdx[i][j] * scale[j] / scale[i]);
        let d = SMatrix::<f64, N, N>::identity() - w * (0.5 * h_w) + (w * w) * (h_w * h_w / 12.0);
        let rows = std::array::from_fn(|i| std::array::from_fn(|j| d[(i, j)]));
        Some(NewtonMatrix {
            lu: Lu::new(rows)?,
            w,
            h_w,
        })
    }

    fn solve_d(&self, v: &SVector<f64, N>) -> SVector<f64, N> {
        let y = self.lu.solve(&std::array::from_fn(|i| v[i]));
        SVector::<f64, N>::from_fn(|i, _| y[i])
    }

    /// (I − h_w A ⊗ W̃)⁻¹ (g₁, g₂) by the block adjugate.
    fn solve(&self, g: &[SVector<f64, N>; S]) -> [SVector<f64, N>; S] {
        let h = self.h_w;
        let wg = [self.w * g[0], self.w * g[1]];
        [
            self.solve_d(&(g[0] - wg[0] * (h * A[1][1]) + wg[1] * (h * A[0][1]))),
            self.solve_d(&(wg[0] * (h * A[1][0]) + g[1] - wg[1] * (h * A[0][0]))),
        ]
    }
}

/// Why an attempt produced no step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StageFailure {
    /// f returned NaN/Inf at a stage, or a stage became non-finite.
    NonFinite,
    /// The simplified Newton iteration did not converge.
    Newton,
}

/// The converged stages of one step: y₁, the quadrature's increment, the
/// stages' derivatives (for the error estimate) and the Newton iterations.
pub struct Stages<const N: usize, const M: usize> {
    pub x1: [f64; N],
    pub dq: [f64; M],
    pub f: [[f64; N]; S],
    pub iterations: u32,
}

/// Relative RMS of the increments over both stages (scaled: `dz` = Δz/nominal).
fn increment_norm<const N: usize>(
    dz: &[SVector<f64, N>; S],
    x: &[f64; N],
    scale: &[f64; N],
) -> f64 {
    let mut s = 0.0;
    for d in dz {
        for i in 0..N {
            let r = d[i] * scale[i] / (scale[i] + x[i].abs());
            s += r * r;
        }
    }
    (s / (S * N) as f64).sqrt()
}

/// Solves the stage equations of a step of `h` from (t, x), `f0` = f(t, x),
/// by the simplified Newton iteration with `m` to `newton_tol` (relative,
/// see [`NEWTON_TOL`]), from the explicit guess
/// Y_i = x + c_i h f0; `fg` evaluates f and the quadrature integrand g and
/// counts. Returns the stages evaluated at the last iterate (so that y₁ and
/// the quadrature use the very f and g of the Y_i whose residual the last
/// increment measured).
pub fn solve_stages<const N: usize, const M: usize, F>(
    fg: &mut F,
    (t, h): (f64, f64),
    newton_tol: f64,
    x: &[f64; N],
    f0: &[f64; N],
    m: &NewtonMatrix<N>,
    scale: &[f64; N],
) -> Result<Stages<N, M>, StageFailure>
where
    F: FnMut(f64, &[f64; N]) -> ([f64; N], [f64; M]),
{
    let x0 = SVector::<f64, N>::from_fn(|i, _| x[i]);
    let f0v = SVector::<f64, N>::from_fn(|i, _| f0[i]);
    let mut z = [f0v * (C[0] * h), f0v * (C[1] * h)];
    let mut previous = f64::INFINITY;
    for k in 1..=MAX_NEWTON {
        let mut fv = [SVector::<f64, N>::zeros(); S];
        let mut gv = [[0.0; M]; S];
        for i in 0..S {
            let y: [f64; N] = (x0 + z[i]).into();
            if !all_finite(&y) {
                return Err(StageFailure::NonFinite);
            }
            let (v, g) = fg(t + C[i] * h, &y);
            if !all_finite(&v) {
                return Err(StageFailure::NonFinite);
            }
            fv[i] = SVector::<f64, N>::from_fn(|r, _| v[r]);
            gv[i] = g;
        }
        // the stage equations' residual h A F − Z, scaled
        let res: [SVector<f64, N>; S] = std::array::from_fn(|i| {
            let r = (fv[0] * A[i][0] + fv[1] * A[i][1]) * h - z[i];
            SVector::<f64, N>::from_fn(|c, _| r[c] / scale[c])
        });
        let dz = m.solve(&res);
        let norm = increment_norm(&dz, x, scale);
        if !norm.is_finite() {
            return Err(StageFailure::NonFinite);
        }
        let stagnant = norm > 0.5 * previous;
        if norm <= newton_tol || (stagnant && norm <= ROUNDING_FLOOR) {
            return Ok(finish(x, h, &fv, &gv, k));
        }
        if stagnant && k > 1 {
            return Err(StageFailure::Newton);
        }
        previous = norm;
        for i in 0..S {
            z[i] += SVector::<f64, N>::from_fn(|c, _| dz[i][c] * scale[c]);
        }
    }
    Err(StageFailure::Newton)
}

/// y₁ = y₀ + h Σ b_i F_i and q's increment h Σ b_i g_i at the stages.
fn finish<const N: usize, const M: usize>(
    x: &[f64; N],
    h: f64,
    fv: &[SVector<f64, N>; S],
    gv: &[[f64; M]; S],
    iterations: u32,
) -> Stages<N, M> {
    Stages {
        x1: std::array::from_fn(|i| x[i] + h * (B[0] * fv[0][i] + B[1] * fv[1][i])),
        dq: std::array::from_fn(|c| h * (B[0] * gv[0][c] + B[1] * gv[1][c])),
        f: [fv[0].into(), fv[1].into()],
        iterations,
    }
}

/// The unfiltered error estimate h Σ (b̂_j − b_j) f(τ_j) from f(y₀), the
/// stages' f and f(y₁).
pub fn error_estimate<const N: usize>(
    h: f64,
    f0: &[f64; N],
    stages: &[[f64; N]; S],
    f1: &[f64; N],
) -> [f64; N] {
    let e = ERR_WEIGHTS;
    std::array::from_fn(|i| {
        h * (e[0] * f0[i] + e[1] * stages[0][i] + e[2] * stages[1][i] + e[3] * f1[i])
    })
}

/// A factorised Newton matrix kept across attempts of one advance: made
/// with the `generation`-th Jacobian.
pub(crate) struct KeptMatrix<const N: usize> {
    m: NewtonMatrix<N>,
    generation: u64,
}

/// An accepted step: its new state, the quadrature's increment and (f, g)
/// at the new state, which the next step starts from.
type Accepted<const N: usize, const M: usize> = ([f64; N], [f64; M], ([f64; N], [f64; M]));

impl<const N: usize> Integrator<N> {
    /// Leaves in `kept` the Newton matrix for a step of `h`: the one there if
    /// it was made with the same Jacobian for a step within
    /// [`Rhs::factor_reuse`] of h (it only steers the iteration), else one
    /// made for h (`None` if D is singular: the attempt then fails).
    pub(crate) fn newton_matrix<F: Rhs<N>>(
        &self,
        f: &F,
        kept: &mut Option<KeptMatrix<N>>,
        jac: &Jacobian<N>,
        h: f64,
    ) {
        let generation = self.stats.jacobians;
        let reuse = f.factor_reuse();
        if let Some(k) = kept.as_ref() {
            if kept_serves((k.generation, k.m.h_w), generation, h, reuse) {
                return;
            }
        }
        *kept = NewtonMatrix::new(h, jac, &self.nominal).map(|m| KeptMatrix { m, generation });
    }

    /// One attempted Gauss–Legendre step: `Some` if accepted, `None` if
    /// rejected by the error estimate or after a Newton iteration that did
    /// not converge (then h is halved and a stale Jacobian refreshed). A
    /// step that could not be computed (non-finite, singular D) is retried
    /// smaller as ROS34PW2's, [`MAX_FAIL_RETRIES`] times per call.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn attempt_gauss<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        ctl: &mut Control,
        (t, x): (f64, &[f64; N]),
        f0: &([f64; N], [f64; M]),
        kept: &Option<KeptMatrix<N>>,
        plan: Planned,
    ) -> Result<Option<Accepted<N, M>>, SolverError> {
        let h = plan.h;
        let mut n_ev = 0u64;
        let stages = match kept {
            Some(k) => {
                let mut fg = |tt: f64, yy: &[f64; N]| {
                    n_ev += 1;
                    f.f_and_g(tt, yy)
                };
                let tol = NEWTON_TOL.min(0.01 * self.rtol);
                solve_stages(&mut fg, (t, h), tol, x, &f0.0, &k.m, &self.nominal)
            }
            None => Err(StageFailure::NonFinite),
        };
        self.stats.rhs_evals += n_ev;
        let stages = match stages {
            Ok(s) => s,
            Err(StageFailure::Newton) => {
                self.stats.rejected += 1;
                self.h = 0.5 * h;
                if self.jac_age > 0 {
                    self.jac_age = u32::MAX;
                }
                ctl.rejected();
                return Ok(None);
            }
            Err(StageFailure::NonFinite) => return self.failed_stage(ctl, t, h).map(|()| None),
        };
        // f(y₁): the estimate's last node and the next step's start
        self.stats.rhs_evals += 1;
        let f1 = f.f_and_g(t + h, &stages.x1);
        let err = if all_finite(&f1.0) {
            let e = error_estimate(h, &f0.0, &stages.f, &f1.0);
            self.norm(&e, x, &stages.x1)
        } else {
            f64::NAN
        };
        if !err.is_finite() {
            return self.failed_stage(ctl, t, h).map(|()| None);
        }
        let period = f.error_period(t);
        let accepted = self.control(ctl, err, plan, t, period);
        Ok(accepted.then_some((stages.x1, stages.dq, f1)))
    }

    /// After a stage that could not be computed: retry 4× smaller, or give
    /// up with `NonFinite` after [`MAX_FAIL_RETRIES`] in this call.
    fn failed_stage(&mut self, ctl: &mut Control, t: f64, h: f64) -> Result<(), SolverError> {
        ctl.fail_retries += 1;
        self.stats.rejected += 1;
        if ctl.fail_retries > MAX_FAIL_RETRIES {
            return Err(SolverError::NonFinite { t });
        }
        self.h = FAC_FAIL * h;
        ctl.rejected();
        Ok(())
    }
}
