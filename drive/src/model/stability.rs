//! USMDrive's forward Euler limit for Model Exchange importers (issue 23,
//! item 7; the shell's `fmi2_shell::stability` warns with it).
use fmi2_shell::stability::forward_euler_limit;
use nalgebra::SMatrix;

use super::UsmDrive;
use crate::{jacobian::jacobian, N};

impl UsmDrive {
    /// h* = min −2 Re λ / |λ|² over the eigenvalues λ of the physics' exact
    /// Jacobian at the current point (θ and φ_R enter no derivative:
    /// eigenvalues 0, no limit).
    pub(super) fn forward_euler_limit(&self) -> Option<f64> {
        let j = jacobian(
            &self.drive_params(),
            &self.drive_inputs(),
            &self.physics_x(),
        );
        let eigenvalues = SMatrix::<f64, N, N>::from_fn(|r, c| j[r][c])
            .complex_eigenvalues()
            .iter()
            .map(|l| (l.re, l.im))
            .collect::<Vec<_>>();
        forward_euler_limit(eigenvalues)
    }
}
