//! Whether a Jacobian of any size is attracting (every eigenvalue in the
//! open left half-plane), for [`crate::Integrator::equilibrium_distance`]
//! beyond the 3 × 3 case, which keeps its Routh–Hurwitz test.
//!
//! The test is the Cayley transform C = (I − τA)⁻¹ (I + τA) of the scaled
//! Jacobian A = D⁻¹ J D (D = diag(nominal), τ = 1/‖A‖∞): λ ↦ (1 + τλ)/(1 − τλ)
//! maps the open left half-plane onto the open unit disc, so J is
//! attracting iff the spectral radius ρ(C) < 1. C is squared repeatedly:
//! ρ(C)^(2^k) ≤ ‖C^(2^k)‖, so a norm below 1 after k squarings proves
//! ρ(C) < 1, and a norm beyond 1e30 (or not finite) shows ρ(C) > 1 (a
//! stable C of these sizes cannot grow that far). A lightly damped mode
//! has |c| close to 1 and takes more squarings: [`SQUARINGS`] of them
//! decide eigenvalues down to about 2⁻⁶⁴ · ‖A‖ from the imaginary axis;
//! undecided is "not known to be stable". Stack only, no allocation:
//! about 70 products of N × N matrices at most, once per steady state found.

use crate::linear::Lu;

/// Squarings before the test gives up (undecided = not known stable).
pub const SQUARINGS: u32 = 64;

/// ‖M‖∞, the largest row sum of magnitudes.
fn norm_inf<const N: usize>(m: &[[f64; N]; N]) -> f64 {
    m.iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn product<const N: usize>(a: &[[f64; N]; N], b: &[[f64; N]; N]) -> [[f64; N]; N] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..N).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The Cayley transform of `a` with τ = 1/‖a‖∞; `None` if I − τa is
/// singular (an eigenvalue at 1/τ: not attracting) or a is not finite.
fn cayley<const N: usize>(a: &[[f64; N]; N]) -> Option<[[f64; N]; N]> {
    let norm = norm_inf(a);
    if !norm.is_finite() {
        return None;
    }
    if norm == 0.0 {
        // J = 0: every eigenvalue at 0, not attracting.
        return None;
    }
    let tau = 1.0 / norm;
    let id = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
    let m: [[f64; N]; N] =
        std::array::from_fn(|i| std::array::from_fn(|j| id(i, j) - tau * a[i][j]));
    let lu = Lu::<N>::new(m)?;
    let mut c = [[0.0; N]; N];
    for j in 0..N {
        let rhs: [f64; N] = std::array::from_fn(|i| id(i, j) + tau * a[i][j]);
        let col = lu.solve(&rhs);
        for i in 0..N {
            c[i][j] = col[i];
        }
    }
    Some(c)
}

/// Whether every eigenvalue of `dfdx` has a negative real part, decided in
/// the variables scaled by `nominal` (see the module doc); `false` where
/// it cannot be shown.
pub fn is_attracting<const N: usize>(dfdx: &[[f64; N]; N], nominal: &[f64; N]) -> bool {
    let a: [[f64; N]; N] =
        std::array::from_fn(|i| std::array::from_fn(|j| dfdx[i][j] * nominal[j] / nominal[i]));
    let Some(mut c) = cayley(&a) else {
        return false;
    };
    for _ in 0..SQUARINGS {
        let n = norm_inf(&c);
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(n <= 1e30) {
            return false;
        }
        if n < 1.0 {
            return true;
        }
        c = product(&c, &c);
    }
    false
}

/// J⁻¹ f₀ by LU, if J is attracting ([`is_attracting`]).
pub fn newton_step_if_attracting<const N: usize>(
    dfdx: &[[f64; N]; N],
    f0: &[f64; N],
    nominal: &[f64; N],
) -> Option<[f64; N]> {
    if !is_attracting(dfdx, nominal) {
        return None;
    }
    let delta = Lu::<N>::new(*dfdx)?.solve(f0);
    delta.iter().all(|x| x.is_finite()).then_some(delta)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Block-diagonal 2 × 2 oscillators −σ ± iω and a real pole, in a
    /// similarity transform that mixes them (non-normal).
    #[allow(clippy::needless_range_loop)] // T⁻¹ column by column
    fn mixed(sigma: [f64; 2], omega: [f64; 2], real: f64) -> [[f64; 5]; 5] {
        let mut d = [[0.0; 5]; 5];
        for k in 0..2 {
            let (s, w) = (sigma[k], omega[k]);
            d[2 * k][2 * k] = -s;
            d[2 * k][2 * k + 1] = w;
            d[2 * k + 1][2 * k] = -w;
            d[2 * k + 1][2 * k + 1] = -s;
        }
        d[4][4] = real;
        // T = I + 0.5 (upper neighbour), T⁻¹ by solving.
        let t: [[f64; 5]; 5] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if i == j {
                    1.0
                } else if j == i + 1 {
                    0.5
                } else {
                    0.0
                }
            })
        });
        let lu = Lu::new(t).unwrap();
        let mut t_inv = [[0.0; 5]; 5];
        for j in 0..5 {
            let e: [f64; 5] = std::array::from_fn(|i| if i == j { 1.0 } else { 0.0 });
            let col = lu.solve(&e);
            for i in 0..5 {
                t_inv[i][j] = col[i];
            }
        }
        product(&product(&t, &d), &t_inv)
    }

    #[test]
    fn decides_lightly_damped_and_unstable_systems() {
        // States of very different magnitudes: the physical Jacobian is
        // D J D⁻¹ of the well-scaled J, and the nominals D undo it.
        let nom = [1.0, 1e-6, 1e3, 1.0, 1e-2];
        let physical = |j: [[f64; 5]; 5]| -> [[f64; 5]; 5] {
            std::array::from_fn(|r| std::array::from_fn(|c| j[r][c] * nom[r] / nom[c]))
        };
        // Stiff and lightly damped: poles −1 ± 6e4 i, −1e7 ± 1e3 i, −0.1.
        let stable = mixed([1.0, 1e7], [6e4, 1e3], -0.1);
        assert!(is_attracting(&stable, &[1.0; 5]));
        assert!(is_attracting(&physical(stable), &nom));
        let nom = [1.0; 5];
        // One slightly unstable oscillator, or one unstable real pole.
        assert!(!is_attracting(&mixed([-1.0, 1e7], [6e4, 1e3], -0.1), &nom));
        assert!(!is_attracting(&mixed([1.0, 1e7], [6e4, 1e3], 0.1), &nom));
        // Zero and not finite: not shown attracting. (A mode on the axis
        // to rounding is undecidable: 2⁶⁴ squarings see ρ − 1 of 1e-16.)
        assert!(!is_attracting(&[[0.0; 5]; 5], &nom));
        assert!(!is_attracting(&[[f64::NAN; 5]; 5], &nom));
    }

    #[test]
    fn newton_step_is_the_solution_of_the_linear_system() {
        let j = mixed([1.0, 1e7], [6e4, 1e3], -0.1);
        let f0 = [1.0, -2.0, 0.5, 3.0, -1.0];
        let d = newton_step_if_attracting(&j, &f0, &[1.0; 5]).unwrap();
        for i in 0..5 {
            let r: f64 = (0..5).map(|k| j[i][k] * d[k]).sum::<f64>() - f0[i];
            assert!(r.abs() < 1e-6 * f0[i].abs().max(1.0), "row {i}: {r}");
        }
    }
}
