//! The linear solves of a Rosenbrock step: one matrix I − hγW̃ per step,
//! four right-hand sides (one per stage). Fixed size, stack only.
//!
//! For N = 3 the matrix is inverted by cofactors (nalgebra's closed form),
//! cheaper than a factorisation followed by four pairs of triangular
//! solves, and exactly what the 3-state solver has always done, so its
//! results stay bit for bit the same. Larger systems (the stator has nine
//! states) are factorised once by Gaussian elimination with partial
//! pivoting, and each stage costs one forward and one back substitution.

use nalgebra::{SMatrix, SVector};

/// I − hγW̃ ready to solve with.
pub enum Factored<const N: usize> {
    /// N = 3: the explicit inverse.
    Inverse(SMatrix<f64, N, N>),
    /// Other N: the LU factors.
    Lu(Lu<N>),
}

impl<const N: usize> Factored<N> {
    /// `None` when the matrix is singular to working precision (or not finite).
    pub fn new(m: SMatrix<f64, N, N>) -> Option<Self> {
        if N == 3 {
            m.try_inverse().map(Factored::Inverse)
        } else {
            let rows = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]));
            Lu::new(rows).map(Factored::Lu)
        }
    }

    /// The solution y of M y = b.
    #[inline]
    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        match self {
            Factored::Inverse(m_inv) => m_inv * b,
            Factored::Lu(lu) => {
                let y = lu.solve(&std::array::from_fn(|i| b[i]));
                SVector::<f64, N>::from_fn(|i, _| y[i])
            }
        }
    }
}

/// P M = L U with unit lower-triangular L (stored below the diagonal) and
/// upper-triangular U (on and above it); `perm[i]` is the row of M that
/// became row i.
#[derive(Clone, Copy, Debug)]
pub struct Lu<const N: usize> {
    lu: [[f64; N]; N],
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factorises `a`, each column pivoting on its largest remaining entry in
    /// magnitude; `None` if a pivot is zero or not finite.
    #[allow(clippy::needless_range_loop)] // row-operation indices read as the algorithm
    pub fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        for k in 0..N {
            // total_cmp ranks NaN above every number, so a NaN is chosen
            // as the pivot and refused below.
            let p = (k..N).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
            let pivot = a[p][k];
            if pivot == 0.0 || !pivot.is_finite() {
                return None;
            }
            a.swap(k, p);
            perm.swap(k, p);
            for i in k + 1..N {
                let l = a[i][k] / pivot;
                a[i][k] = l;
                for j in k + 1..N {
                    a[i][j] -= l * a[k][j];
                }
            }
        }
        Some(Lu { lu: a, perm })
    }

    /// The solution y of M y = b: forward then back substitution.
    #[allow(clippy::needless_range_loop)]
    #[inline]
    pub fn solve(&self, b: &[f64; N]) -> [f64; N] {
        let mut y: [f64; N] = std::array::from_fn(|i| b[self.perm[i]]);
        for i in 0..N {
            for j in 0..i {
                y[i] -= self.lu[i][j] * y[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                y[i] -= self.lu[i][j] * y[j];
            }
            y[i] /= self.lu[i][i];
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6×6 matrix with zeros on the diagonal (no LU without row swaps)
    /// and entries of mixed sign.
    fn needs_pivoting() -> [[f64; 6]; 6] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if i == j {
                    0.0
                } else if j == (i + 1) % 6 {
                    3.0
                } else {
                    ((i * 7 + j * 3) % 5) as f64 * 0.25 - 0.5
                }
            })
        })
    }

    fn residual<const N: usize>(a: &[[f64; N]; N], y: &[f64; N], b: &[f64; N]) -> f64 {
        (0..N)
            .map(|i| (a[i].iter().zip(y).map(|(p, q)| p * q).sum::<f64>() - b[i]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn lu_solves_a_system_that_needs_row_swaps() {
        let a = needs_pivoting();
        let b = [1.0, -2.0, 0.5, 3.0, 0.0, -1.0];
        let lu = Lu::new(a).expect("regular");
        assert_ne!(lu.perm, [0, 1, 2, 3, 4, 5], "pivoting happened");
        let y = lu.solve(&b);
        let r = residual(&a, &y, &b);
        assert!(r < 1e-14, "residual {r}");
    }

    #[test]
    fn lu_refuses_singular_and_non_finite() {
        let mut a = needs_pivoting();
        a[3] = a[1]; // two equal rows
        assert!(Lu::new(a).is_none());
        let mut a = needs_pivoting();
        a[2][4] = f64::NAN;
        assert!(Lu::new(a).is_none());
        assert!(Lu::new([[0.0; 4]; 4]).is_none());
    }

    #[test]
    fn inverse_for_three_states_agrees_with_lu() {
        let a = [[1.0, 0.2, -0.1], [0.05, 0.9, 0.3], [-0.4, 0.1, 1.2]];
        let m = SMatrix::<f64, 3, 3>::from_fn(|i, j| a[i][j]);
        let b = SVector::<f64, 3>::new(0.3, -1.0, 2.0);
        let Some(inv @ Factored::Inverse(_)) = Factored::new(m) else {
            panic!("N = 3 inverts by cofactors");
        };
        let y_inv = inv.solve(&b);
        let y_lu = Lu::new(a).expect("regular").solve(&[0.3, -1.0, 2.0]);
        for i in 0..3 {
            assert!((y_inv[i] - y_lu[i]).abs() < 1e-15, "{y_inv} vs {y_lu:?}");
        }
        assert!(matches!(
            Factored::new(SMatrix::<f64, 4, 4>::identity()),
            Some(Factored::Lu(_))
        ));
    }
}
