//! USMStator's forward Euler limit for Model Exchange importers (issue 23,
//! item 7; the shell's `fmi2_shell::stability` warns with it).
use fmi2_shell::stability::forward_euler_limit;
use nalgebra::{Matrix4, SMatrix};

use super::{Formulation, UsmStator};
use crate::{envelope, instantaneous};

impl UsmStator {
    /// h* = min −2 Re λ / |λ|² over the eigenvalues λ of the formulation's
    /// exact Jacobian at the current point (θ̇ = 2π f_s depends on no state:
    /// eigenvalue 0, no limit). Instantaneous: each phase's constant 4×4
    /// matrix of (i_L, u_C, w, ẇ) ([`instantaneous::phase_matrix`]), both
    /// phases' eigenvalues; envelope: [`envelope::jacobian`] with the contact's
    /// coefficients held, its states only (the instantaneous ones it leaves
    /// at rest, eigenvalue 0).
    pub(super) fn forward_euler_limit(&self) -> Option<f64> {
        let v = &self.vars;
        let eigenvalues = match v.formulation() {
            Formulation::Instantaneous => (0..2)
                .flat_map(|q| {
                    let a = instantaneous::phase_matrix(&v.phase(q));
                    let l = Matrix4::from_fn(|r, c| a[r][c]).complex_eigenvalues();
                    l.iter().map(|l| (l.re, l.im)).collect::<Vec<_>>()
                })
                .collect::<Vec<_>>(),
            Formulation::Envelope => {
                let j = envelope::jacobian(&v.params(), &v.env_x(), &v.inputs.envelope());
                SMatrix::<f64, { envelope::N }, { envelope::N }>::from_fn(|r, c| j[r][c])
                    .complex_eigenvalues()
                    .iter()
                    .map(|l| (l.re, l.im))
                    .collect()
            }
        };
        forward_euler_limit(eigenvalues)
    }
}

#[cfg(test)]
mod tests {
    use fmi2_shell::{Model, Value};

    use super::*;
    use crate::model::vars::Var;

    #[test]
    fn the_limits_at_the_defaults() {
        let mut m = UsmStator::from_start_values();
        let h = m.explicit_step_limit().unwrap();
        println!("USMStator forward Euler limit, instantaneous: {h:e} s");
        // the lower of the two coupled resonances, -876 +- 264 470i 1/s
        // (42.1 kHz; the upper, -1 560 +- 290 337i, allows 3.7e-8 s)
        assert!((2.50e-8..2.51e-8).contains(&h), "{h:e}");
        m.set(Var::formulation, Value::Integer(2));
        let h = m.explicit_step_limit().unwrap();
        println!("USMStator forward Euler limit, envelope: {h:e} s");
        // the envelope's pair -821 +- 17 684i 1/s (the lower resonance seen
        // from the carrier, 2.8 kHz away): 2 * 821 / |lambda|^2
        assert!((5.23e-6..5.25e-6).contains(&h), "{h:e}");
    }
}
