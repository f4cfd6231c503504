//! The contact law (`contact_law`, issue 22): the parameters passed to the
//! physics' choice of law (`physics::law`), and what USMContact refuses
//! with the compliant layer (docs/contact-model.md §11.8):
//!
//! - excitation = 2 (modal inputs): the layer's deflection depends on the
//!   contact's history over the carrier period, which instantaneous modal
//!   inputs do not give;
//! - contact_mode = 1 (instantaneous) with a wave that is not ideal: the
//!   physics offers its field only quasi-statically, at 0.6–7 ms per
//!   evaluation, which a solver calling it 4–8 times per step and ~25
//!   steps per carrier period cannot afford (contact_mode = 2 averages the
//!   same law at a few hundred µs per period);
//! - whatever the physics refuses (`compliant::period_average`: a wave that
//!   does not outrun the rotor, full contact that never slips), named.
//!
//! None of them ever falls back to the rigid law silently.
#![forbid(unsafe_code)]
use super::variables::{Evaluated, Rotor};
use super::vars::state;
use super::{ContactLaw, ContactMode, Excitation, Inputs, Variables};
use crate::physics::compliant::Layer;
use crate::physics::law::{compliant_evaluate, period_average_with, Law};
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
            ContactLaw::Compliant => Law::Compliant(Layer {
                ct_k: self.params.ct_k,
            }),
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
    /// law refuses (module docs), for an evaluation or a step; Ok for the
    /// rigid law. (The inputs may leave the ideal wave and come back: a
    /// state that holds such inputs is valid, only not evaluated.)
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

    /// (F_Rz, M_R, p_t, p_n) of the compliant law for the rotor's
    /// right-hand side at the inputs `i`, carrier phase θ and states `x`:
    /// the period averages (contact_mode = 2) or the instantaneous field
    /// (contact_mode = 1, the ideal wave). Not a number where the law has
    /// no answer, so that the solver stops there (the message is the
    /// evaluation's, [`Self::check_law_now`] or [`law_error`]).
    pub(super) fn compliant_forces(
        &self,
        layer: &Layer,
        i: &Inputs,
        theta: f64,
        x: &Rotor,
    ) -> [f64; 4] {
        let (w_r, omega_r) = (x[state::w_R], x[state::omega_R]);
        let (p, exc) = (self.contact(), i.sinusoidal());
        let refused = self.params.excitation != Excitation::Sinusoidal;
        match self.params.contact_mode {
            _ if refused => [f64::NAN; 4],
            ContactMode::PeriodAveraged => {
                period_average_with(&Law::Compliant(*layer), &p, &exc, w_r, omega_r)
                    .map_or([f64::NAN; 4], |a| {
                        [a.avg.f_rz, a.avg.m_r, a.avg.p_t, a.avg.p_n]
                    })
            }
            ContactMode::Instantaneous if exc.is_ideal() => {
                compliant_evaluate(layer, &p, &exc, theta, w_r, omega_r)
                    .map_or([f64::NAN; 4], |c| [c.f_rz, c.m_r, c.p_t, c.p_n])
            }
            ContactMode::Instantaneous => [f64::NAN; 4],
        }
    }

    /// The instantaneous outputs of the compliant law into `e` (which holds
    /// the rigid law's geometry: k x_c, d_sp, ŵ, v̂_h, the same for both
    /// laws): `compliant::evaluate` at the carrier phase θ, as it is.
    pub(super) fn compliant_instant(
        &self,
        layer: &Layer,
        i: &Inputs,
        e: &mut Evaluated,
    ) -> Result<(), String> {
        let x = &self.x;
        let c = compliant_evaluate(
            layer,
            &self.contact(),
            &i.sinusoidal(),
            x[state::theta],
            x[state::w_R],
            x[state::omega_R],
        )
        .map_err(|e| law_error(&e))?;
        e.f_rz = c.f_rz;
        e.m_r = c.m_r;
        e.p_t = c.p_t;
        e.p_n = c.p_n;
        e.f_d1 = c.f_d1;
        e.f_d2 = c.f_d2;
        e.kx0 = c.kx0;
        e.friction_loss = c.friction_loss;
        e.stick_fraction = c.stick_fraction;
        Ok(())
    }
}
