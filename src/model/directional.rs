//! fmi2GetDirectionalDerivative: the physics' rows in closed form
//! (`physics::system::System::directional`) along the direction's drive.
#![forbid(unsafe_code)]
use super::law::law_error;
use super::vars::{Direction, N_UNKNOWNS};
use super::{Inputs, Variables};
use crate::physics::system::N_ROWS;

// The physics' rows in the XML's order: build.rs's `unknowns_in_order`.
const _: () = assert!(N_UNKNOWNS == N_ROWS);

impl Variables {
    /// The change of every [`UNKNOWNS`](super::vars::UNKNOWNS) along `d`
    /// now (the envelope's only if `envelope`: a period average); refused
    /// where the compliant law's field cannot follow (`directional_along`).
    pub fn directional(&self, d: &Direction, envelope: bool) -> Result<[f64; N_UNKNOWNS], String> {
        let (system, dd) = (self.system(), Inputs::from_array(d.du).drive());
        if !system.directional_along(&dd) {
            return Err("contact_law = 2 with contact_mode = 1: directional derivatives along w1_hat, w2_hat (other than equally) or phi_m leave the ideal wave, whose instantaneous field alone the compliant law offers; use contact_mode = 2".into());
        }
        let now = self.inputs_now().drive();
        system
            .directional(&now, &self.x, &d.dx, &dd, envelope)
            .map_err(|e| law_error(&e))
    }
}
