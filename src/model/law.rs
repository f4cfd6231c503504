//! The contact law (`contact_law`, issue 22): the parameters passed to the
//! physics' choice of law (`physics::law`), and what USMContact refuses with
//! the compliant layer, never falling back to the rigid law silently — modal
//! inputs, the instantaneous field of a wave that is not ideal (0.6–7 ms per
//! evaluation), whatever the physics refuses, named: the table and its why
//! in docs/contact-model.md §11.8.
#![forbid(unsafe_code)]
use super::{ContactLaw, ContactMode, Excitation, Variables};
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

    /// The combination of parameters the compliant law refuses (modal
    /// inputs); a state with it cannot be restored either.
    pub fn check_law_parameters(&self) -> Result<(), String> {
        if self.params.contact_law == ContactLaw::Compliant
            && self.params.excitation != Excitation::Sinusoidal
        {
            return Err("contact_law = 2 (compliant) needs excitation = 1 (sinusoidal): the layer's deflection depends on the contact's history over the carrier period, which the modal inputs of excitation = 2 do not give; use contact_law = 1 with a stator model".into());
        }
        Ok(())
    }

    /// The combinations of parameters and inputs (now) that the compliant
    /// law refuses, for an evaluation or a step; Ok for the rigid law. (The
    /// inputs may leave the ideal wave and come back: a state that holds
    /// such inputs is valid, only not evaluated.)
    pub fn check_law_now(&self) -> Result<(), String> {
        self.check_law_parameters()?;
        if self.params.contact_law == ContactLaw::Rigid {
            return Ok(());
        }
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
