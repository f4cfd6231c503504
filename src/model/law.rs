//! The contact law (`contact_law`, docs/contact-model.md §11.8) and what
//! USMContact refuses with the compliant layer, never the rigid law silently instead: the
//! table and its why in docs/contact-model.md §11.8.
#![forbid(unsafe_code)]
use super::{ContactLaw, ContactMode, Variables};
use crate::physics::law::Law;
use crate::physics::PhysicsError;

/// The message of a physics error of the compliant law.
pub fn law_error(e: &PhysicsError) -> String {
    format!("the compliant contact layer (contact_law = 2) has no answer here: {e}")
}

impl Variables {
    /// The contact law the parameters select.
    pub fn law(&self) -> Law {
        match self.params.contact_law {
            ContactLaw::Rigid => Law::Rigid,
            ContactLaw::Compliant => Law::Compliant(self.params.layer()),
        }
    }

    /// What the compliant law refuses now (`vars::RULES`, here already in
    /// Initialization Mode; a non-ideal wave instantaneously: a state that
    /// holds such inputs is valid, only not evaluated).
    pub fn check_law_now(&self) -> Result<(), String> {
        if self.params.contact_law == ContactLaw::Rigid {
            return Ok(());
        }
        self.check_rules()?;
        let i = self.inputs_now();
        if self.params.contact_mode == ContactMode::Instantaneous && !i.sinusoidal().is_ideal() {
            return Err(format!(
                "contact_law = 2 (compliant) with contact_mode = 1 (instantaneous) needs the ideal travelling wave (w1_hat = w2_hat, phi_m = +-90 deg), not w1_hat = {:e} m, w2_hat = {:e} m, phi_m = {} rad: the non-ideal wave's instantaneous field costs 0.6-7 ms per evaluation (docs/contact-model.md section 11.8); use contact_mode = 2 (period_averaged)",
                i.w1_hat, i.w2_hat, i.phi_m
            ));
        }
        Ok(())
    }
}
