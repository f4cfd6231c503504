//! USMContact's forward Euler limit for Model Exchange importers (issue 23,
//! item 7; the shell's `fmi2_shell::stability` warns with it).
use fmi2_shell::stability::forward_euler_limit;
use nalgebra::Matrix3;

use super::vars::state;
use super::UsmContact;
use crate::physics::excitation::PhaseLaw;
use crate::solver::Rhs;

impl UsmContact {
    /// h* = min −2 Re λ / |λ|² over the eigenvalues λ of the rotor's exact
    /// Jacobian ∂(ẇ_R, ẅ_R, ω̇_R)/∂(w_R, ẇ_R, ω_R) of (9), (10) at the current
    /// time, states and inputs (θ̇ = ω_s depends on no state: its eigenvalue
    /// is 0 and sets no limit). The axial contact mode m_R s² + d_Z s + k_c
    /// decides it, k_c = −∂F_Rz/∂w_R: h* ≈ d_Z/k_c, 4.65 µs at the defaults
    /// (F_N = 400 N); the rotational mode alone would allow about 0.5 ms.
    pub(super) fn forward_euler_limit(&mut self) -> Option<f64> {
        self.refresh_initial_state().ok()?;
        let v = &self.vars;
        let law = PhaseLaw::held(v.x[state::theta], v.time, v.inputs.f_s);
        let j = v.course(law).jacobian(v.time, &v.rotor_states())?;
        let eigenvalues = Matrix3::from_fn(|r, c| j.dfdx[r][c]).complex_eigenvalues();
        forward_euler_limit(eigenvalues.iter().map(|l| (l.re, l.im)))
    }
}

#[cfg(test)]
mod tests {
    use fmi2_shell::{Experiment, Logger, Model};

    use super::*;

    #[test]
    fn the_limit_at_the_defaults_is_d_z_over_the_contact_stiffness() {
        let mut m = UsmContact::from_start_values();
        let exp = Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        };
        m.enter_initialization(&exp).unwrap();
        m.exit_initialization(&exp, &Logger::disabled()).unwrap();
        let h = m.explicit_step_limit().unwrap();
        println!("USMContact forward Euler limit at the defaults: {h:e} s");
        // d_Z / k_c of tests/python/test_euler_stability.py: 4.65 us; the
        // friction's coupling to omega_R moves it little
        assert!((4.6e-6..4.7e-6).contains(&h), "{h:e}");
    }
}
