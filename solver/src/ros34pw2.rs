//! One step of the Rosenbrock-W method ROS34PW2 and the finite-difference
//! Jacobian it runs on. Any fixed number of states `N`, stack only.
//!
//! The step's pieces are `#[inline]`: they run in the models' crates, and
//! out of line there (this crate apart since the redesign) they cost the
//! resolved wave some 40 M instructions per 0.25 s against 83e687f, where
//! they were inlined (docs/measurements.md, "Old against new binaries").
//!
//! Coefficients: Rang & Angermann (2005), BIT 45, 761–787, method ROS34PW2,
//! in the Hairer–Wanner form (Solving ODE II, §IV.7, eq. (7.4'') for
//! non-autonomous problems)
//!
//! ```text
//! (I − h γ W) k_i = h f(t + α_i h, x + Σ_{j<i} α_ij k_j) + h W Σ_{j<i} γ_ij k_j + h² γ_i f_t
//! x₁ = x + Σ b_i k_i,     error estimate  Σ (b_i − b̂_i) k_i
//! ```
//!
//! with `α_i = Σ_j α_ij`, `γ_i = Σ_{j≤i} γ_ij` and `W ≈ ∂f/∂x`, `f_t ≈ ∂f/∂t`
//! arbitrary approximations (W-method). The digits were cross-checked against
//! two independent transcriptions (PETSc `TSROSWRA34PW2`, MATLODE
//! `Coefficients_ROS34PW2`); `tests/solver.rs` verifies the order conditions
//! and the empirical order.

// The coefficients are written with the 17 digits of the source, to be
// checkable against it digit by digit.
#![allow(clippy::excessive_precision)]

use super::linear::Factored;
use nalgebra::{SMatrix, SVector};

/// Stages.
pub const S: usize = 4;
/// Diagonal γ (L-stability needs it to be a root of a cubic; 0.4358665215…).
pub const GAMMA: f64 = 4.3586652150845900e-01;
/// α_ij, strictly lower triangular.
pub const ALPHA: [[f64; S]; S] = [
    [0.0, 0.0, 0.0, 0.0],
    [8.7173304301691801e-01, 0.0, 0.0, 0.0],
    [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];
/// γ_ij, strictly lower part (the diagonal is [`GAMMA`]).
pub const GAMMA_IJ: [[f64; S]; S] = [
    [0.0, 0.0, 0.0, 0.0],
    [-8.7173304301691801e-01, 0.0, 0.0, 0.0],
    [-9.0338057013044082e-01, 5.4180672388095326e-02, 0.0, 0.0],
    [
        2.4212380706095346e-01,
        -1.2232505839045147e+00,
        5.4526025533510214e-01,
        0.0,
    ],
];
/// Weights of the order-3 solution.
pub const B: [f64; S] = [
    2.4212380706095346e-01,
    -1.2232505839045147e+00,
    1.5452602553351020e+00,
    4.3586652150845900e-01,
];
/// Weights of the embedded order-2 solution.
pub const B_HAT: [f64; S] = [
    3.7810903145819369e-01,
    -9.6042292212423178e-02,
    5.0000000000000000e-01,
    2.1793326075422950e-01,
];
/// Order of the solution and of the embedded solution.
pub const ORDER: u32 = 3;
pub const ORDER_EMBEDDED: u32 = 2;

/// α_i = Σ_j α_ij: stage times as fractions of h.
#[inline]
pub fn alpha_sum(i: usize) -> f64 {
    ALPHA[i % S].iter().sum()
}

/// γ_i = γ + Σ_{j<i} γ_ij: weight of h² f_t in stage i.
#[inline]
pub fn gamma_sum(i: usize) -> f64 {
    GAMMA + GAMMA_IJ[i % S].iter().sum::<f64>()
}

/// Approximate derivatives of f at one point: `dfdx[i][j] = ∂f_i/∂x_j`,
/// `dfdt[i] = ∂f_i/∂t`. Any approximation keeps the order (W-method); only
/// stability for the stiff modes needs it to be close.
///
/// Serialisable for `N` ≤ 32 (serde's array implementations).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(bound(
    serialize = "[f64; N]: serde::Serialize, [[f64; N]; N]: serde::Serialize",
    deserialize = "[f64; N]: serde::Deserialize<'de>, [[f64; N]; N]: serde::Deserialize<'de>"
))]
pub struct Jacobian<const N: usize> {
    pub dfdx: [[f64; N]; N],
    pub dfdt: [f64; N],
}

impl<const N: usize> Jacobian<N> {
    /// Every entry finite: the stepper can use it.
    pub fn is_finite(&self) -> bool {
        all_finite(&self.dfdt) && self.dfdx.iter().all(all_finite)
    }
}

/// Why a step could not be computed (the caller shrinks h and retries).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepFailure {
    /// f returned NaN/Inf at a stage, or a stage became non-finite.
    NonFinite,
    /// I − hγW is singular to working precision.
    Singular,
}

/// Result of one step: the new state and the local error estimate
/// (difference of the order-3 and order-2 solutions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepResult<const N: usize> {
    pub x1: [f64; N],
    pub err: [f64; N],
}

#[inline]
pub(crate) fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Forward-difference Jacobian at (t, x), reusing `f0 = f(t, x)`: N + 1
/// evaluations. `nominal` sets the perturbation for states near zero, `h`
/// (the step) the time scale for ∂f/∂t. Returns `None` if any
/// value is non-finite.
// `!(a > 0.0)` on purpose: NaN must fail the test too.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn fd_jacobian<const N: usize, F: FnMut(f64, &[f64; N]) -> [f64; N]>(
    f: &mut F,
    t: f64,
    x: &[f64; N],
    f0: &[f64; N],
    h: f64,
    nominal: &[f64; N],
) -> Option<Jacobian<N>> {
    let sqrt_eps = f64::EPSILON.sqrt();
    let mut dfdx = [[0.0; N]; N];
    for j in 0..N {
        let mut xp = *x;
        let del = sqrt_eps * x[j].abs().max(nominal[j].abs());
        xp[j] = x[j] + del;
        // The increment actually applied, so rounding of x+δ does not bias the slope.
        let del = xp[j] - x[j];
        if !(del > 0.0) {
            return None;
        }
        let fj = f(t, &xp);
        for i in 0..N {
            dfdx[i][j] = (fj[i] - f0[i]) / del;
        }
    }
    // The time increment scales with the step, not with t: √eps·t is a
    // sizeable part of a carrier period late in a run (7 % at t = 100 s,
    // 45 kHz). It is kept above 1e3 ulp of t so that rounding t + δ costs
    // at most 1e-3 of the slope.
    let mut ts = h.abs();
    if !(ts > 0.0) || !ts.is_finite() {
        ts = 1.0;
    }
    let tp = t + (sqrt_eps * ts).max(1e3 * f64::EPSILON * t.abs());
    let dt = tp - t;
    if !(dt > 0.0) {
        return None;
    }
    let ft = f(tp, x);
    let mut dfdt = [0.0; N];
    for i in 0..N {
        dfdt[i] = (ft[i] - f0[i]) / dt;
    }
    let jac = Jacobian { dfdx, dfdt };
    jac.is_finite().then_some(jac)
}

/// One ROS34PW2 step of size h from (t, x), given `f0 = f(t, x)` and an
/// approximate Jacobian. Evaluates f three times (stages 2–4).
///
/// The linear systems are solved in variables scaled by `scale` (the
/// nominal values): the states differ by six orders of magnitude, and in
/// scaled variables I − hγW̃ stays near the identity for small h, which
/// keeps the cofactor inverse (N = 3) and the pivot choice of the LU
/// (other N) well conditioned.
pub fn step<const N: usize, F: FnMut(f64, &[f64; N]) -> [f64; N]>(
    f: &mut F,
    t: f64,
    x: &[f64; N],
    f0: &[f64; N],
    h: f64,
    jac: &Jacobian<N>,
    scale: &[f64; N],
) -> Result<StepResult<N>, StepFailure> {
    let m = factor(h, jac, scale).ok_or(StepFailure::Singular)?;
    step_factored(f, t, x, f0, (h, h), jac, scale, &m)
}

/// I − h_w γ W̃ factorised (W̃ = D⁻¹ W D, D = diag(scale)); `None` if singular.
#[inline]
pub fn factor<const N: usize>(
    h_w: f64,
    jac: &Jacobian<N>,
    scale: &[f64; N],
) -> Option<Factored<N>> {
    let m = SMatrix::<f64, N, N>::from_fn(|i, j| {
        let id = if i == j { 1.0 } else { 0.0 };
        id - h_w * GAMMA * jac.dfdx[i][j] * scale[j] / scale[i]
    });
    Factored::new(m)
}

/// [`step`] of size h = `steps.0` with the matrix `m` = [`factor`]`(h_w)`,
/// h_w = `steps.1`: the W-method with W' = (h_w / h) W in both of its
/// places, I − hγW' = I − h_w γ W and h W' Σγ_ij k_j = h_w W Σγ_ij k_j, so
/// a factorisation made for a nearby step serves (a W-method keeps its
/// order with any W; h_w = h is [`step`] bit for bit).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn step_factored<const N: usize, F: FnMut(f64, &[f64; N]) -> [f64; N]>(
    f: &mut F,
    t: f64,
    x: &[f64; N],
    f0: &[f64; N],
    (h, h_w): (f64, f64),
    jac: &Jacobian<N>,
    scale: &[f64; N],
    m: &Factored<N>,
) -> Result<StepResult<N>, StepFailure> {
    let w = SMatrix::<f64, N, N>::from_fn(|i, j| jac.dfdx[i][j]);
    let ft = SVector::<f64, N>::from_fn(|i, _| jac.dfdt[i]);
    let x0 = SVector::<f64, N>::from_fn(|i, _| x[i]);
    let mut k = [SVector::<f64, N>::zeros(); S];
    for i in 0..S {
        let fi = if i == 0 {
            SVector::<f64, N>::from_fn(|r, _| f0[r])
        } else {
            let mut y = x0;
            for j in 0..i {
                if ALPHA[i][j] != 0.0 {
                    y += k[j] * ALPHA[i][j];
                }
            }
            let ya: [f64; N] = y.into();
            if !all_finite(&ya) {
                return Err(StepFailure::NonFinite);
            }
            let v = f(t + alpha_sum(i) * h, &ya);
            if !all_finite(&v) {
                return Err(StepFailure::NonFinite);
            }
            SVector::<f64, N>::from_fn(|r, _| v[r])
        };
        let mut gk = SVector::<f64, N>::zeros();
        for j in 0..i {
            gk += k[j] * GAMMA_IJ[i][j];
        }
        let rhs = fi * h + (w * gk) * h_w + ft * (h * h * gamma_sum(i));
        let rhs_s = SVector::<f64, N>::from_fn(|r, _| rhs[r] / scale[r]);
        let sol = m.solve(&rhs_s);
        k[i] = SVector::<f64, N>::from_fn(|r, _| sol[r] * scale[r]);
    }
    let mut x1 = x0;
    let mut err = SVector::<f64, N>::zeros();
    for i in 0..S {
        x1 += k[i] * B[i];
        err += k[i] * (B[i] - B_HAT[i]);
    }
    let res = StepResult {
        x1: x1.into(),
        err: err.into(),
    };
    if all_finite(&res.x1) && all_finite(&res.err) {
        Ok(res)
    } else {
        Err(StepFailure::NonFinite)
    }
}

/// Σ b_i k_i^q of quadrature components with zero Jacobian rows:
/// k_i^q = h g_i, g_i = g(t + α_i h, X_i) at the stage states (see
/// `super::Quadrature`). The h² γ_i ∂g/∂t term is dropped with the rows:
/// the W-method's order holds for that approximation too.
#[inline]
pub fn quadrature<const M: usize>(g: &[[f64; M]; S], h: f64) -> [f64; M] {
    std::array::from_fn(|c| {
        let mut s = 0.0;
        for i in 0..S {
            s += B[i] * (h * g[i][c]);
        }
        s
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∂f/∂t of a 45 kHz carrier late in a run (t = 100 s) and at its
    /// start: the difference step follows the solver's step, not t (√eps·t
    /// would be 7 % of a carrier period at 100 s and miss the slope by
    /// tens of per cent).
    #[test]
    fn time_derivative_of_a_carrier_is_right_late_in_a_run() {
        let ws = 2.0 * std::f64::consts::PI * 45e3;
        let mut f = |t: f64, x: &[f64; 1]| [(ws * t).sin() + x[0]];
        for t in [1e-4, 1.0, 100.0, 3600.0] {
            let x = [0.0];
            let f0 = f(t, &x);
            let j = fd_jacobian(&mut f, t, &x, &f0, 1e-6, &[1.0]).unwrap();
            let exact = ws * (ws * t).cos();
            // Rounding of ω_s·t (about 2e-16·ω_s t rad) against the
            // increment, 1e3 ulp of t at least: about 1e-3 of ω_s.
            assert!(
                (j.dfdt[0] - exact).abs() <= 2e-3 * ws,
                "t = {t}: df/dt = {:e}, exact {exact:e}",
                j.dfdt[0]
            );
            assert!((j.dfdx[0][0] - 1.0).abs() < 1e-7);
        }
    }
}
