//! fmi2GetDirectionalDerivative: the change of the state derivatives and
//! outputs along a direction of the states and continuous inputs, for the
//! importers' implicit solvers and linearisations. The rows are the
//! physics' (`physics::system::System::directional`, in closed form); here
//! the direction's inputs become the physics' drive, and what the
//! compliant law cannot follow is refused.
#![forbid(unsafe_code)]
use super::law::law_error;
use super::vars::{input, Direction, Var, N_UNKNOWNS, UNKNOWNS};
use super::{ContactMode, Inputs, Variables};
use crate::physics::law::Law;
use crate::physics::system::N_ROWS;

/// Where the envelope outputs start in [`UNKNOWNS`] (the rows of
/// [`Variables::directional`]).
pub const FIRST_ENVELOPE: usize = crate::physics::system::FIRST_ENVELOPE;

// The physics' rows are in the order of the XML's ModelStructure (its
// derivatives, then its outputs that depend on a known): a reordered XML
// fails to compile here.
const _: () = assert!(
    N_UNKNOWNS == N_ROWS
        && matches!(
            UNKNOWNS,
            [
                Var::der_w_R,
                Var::der_w_R_dot,
                Var::der_omega_R,
                Var::der_theta,
                Var::omega_R,
                Var::M_R,
                Var::F_Rz,
                Var::p_t,
                Var::F_d1,
                Var::F_d2,
                Var::F_d1_sin,
                Var::F_d1_cos,
                Var::F_d2_sin,
                Var::F_d2_cos,
            ]
        )
);

impl Variables {
    /// The change of every entry of [`UNKNOWNS`] along `d` at the current
    /// time, states and inputs (the envelope rows only if `envelope`, since
    /// with the instantaneous contact they cost a period average; 0
    /// otherwise).
    pub fn directional(&self, d: &Direction, envelope: bool) -> Result<[f64; N_UNKNOWNS], String> {
        if self.law() != Law::Rigid && self.params.contact_mode == ContactMode::Instantaneous {
            keeps_the_wave_ideal(d)?;
        }
        let (now, dd) = (self.inputs_now().drive(), Inputs::from_array(d.du).drive());
        self.system()
            .directional(&now, &self.x, &d.dx, &dd, envelope)
            .map_err(|e| law_error(&e))
    }
}

/// The compliant law's instantaneous field is offered for the ideal wave
/// alone (`law.rs`), so are its derivatives: a direction that changes ŵ1
/// and ŵ2 differently or φm leaves it, and the quasi-static non-ideal field
/// has no derivative here.
fn keeps_the_wave_ideal(d: &Direction) -> Result<(), String> {
    let du = &d.du;
    if du[input::w1_hat] != du[input::w2_hat] || du[input::phi_m] != 0.0 {
        return Err("contact_law = 2 with contact_mode = 1: directional derivatives along w1_hat, w2_hat (other than equally) or phi_m leave the ideal wave, whose instantaneous field alone the compliant law offers; use contact_mode = 2".into());
    }
    Ok(())
}
