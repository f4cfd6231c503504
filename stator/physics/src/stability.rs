//! The eigenvalues λ of each formulation's exact Jacobian ∂f/∂x, from
//! which an FMU gives Model Exchange importers forward Euler's stability
//! limit h* = min −2 Re λ / |λ|² (θ̇ = 2π f_s depends on no state:
//! eigenvalue 0, no limit).
use nalgebra::{Matrix4, SMatrix};

use crate::params::StatorParams;
use crate::{envelope, instantaneous};

/// Instantaneous: each phase's constant 4×4 matrix of (i_L, u_C, w, ẇ)
/// ([`instantaneous::phase_matrix`]), both phases' eigenvalues as (re, im).
pub fn instantaneous(p: &StatorParams) -> Vec<(f64, f64)> {
    p.phase
        .iter()
        .flat_map(|ph| {
            let a = instantaneous::phase_matrix(ph);
            let l = Matrix4::from_fn(|r, c| a[r][c]).complex_eigenvalues();
            l.iter().map(|l| (l.re, l.im)).collect::<Vec<_>>()
        })
        .collect()
}

/// Envelope: [`envelope::jacobian`] with the contact's coefficients held,
/// at state `x`, its eigenvalues as (re, im).
pub fn envelope(
    p: &StatorParams,
    x: &[f64; envelope::N],
    inputs: &envelope::Inputs,
) -> Vec<(f64, f64)> {
    let j = envelope::jacobian(p, x, inputs);
    SMatrix::<f64, { envelope::N }, { envelope::N }>::from_fn(|r, c| j[r][c])
        .complex_eigenvalues()
        .iter()
        .map(|l| (l.re, l.im))
        .collect()
}
