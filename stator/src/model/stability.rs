//! USMStator's forward Euler limit for Model Exchange importers (issue 23,
//! item 7; the shell's `fmi2_shell::stability` warns with it).
use fmi2_shell::stability::forward_euler_limit;

use super::UsmStator;

impl UsmStator {
    /// h* = min −2 Re λ / |λ|² over the eigenvalues λ of the formulation's
    /// exact Jacobian at the current point (`Formulated::eigenvalues`; the other
    /// formulation's states, at rest, have eigenvalue 0).
    pub(super) fn forward_euler_limit(&self) -> Option<f64> {
        let v = &self.vars;
        forward_euler_limit(v.formulated().eigenvalues(&v.params()))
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
