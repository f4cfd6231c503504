//! USMDrive's variables mapped onto the drive's physics: the generated
//! `Parameters` and `Inputs` onto `DriveParams` (with the mappings
//! drive/build.rs declares: `phase`, `contact`, `rotor`, `Inputs::physics`
//! for the physics' `Inputs`), the FMU's
//! state vector (the union of both formulations, as USMStator's) onto the
//! physics' 13 entries of the chosen formulation, and the outputs. The
//! exhaustive match over [`Computed`] keeps modelDescription.xml and the
//! code together.
#![forbid(unsafe_code)]
use super::vars::{self, Computed, N_STATES};
pub use super::vars::{Inputs, Parameters};
use crate::ledger;
use crate::{DriveParams, Formulation, Law, Layer, Outputs, StatorParams};
use usm_drive_physics::N;

// The XML's integrals are the ledger's energies, in its order.
const _: () = assert!(vars::N_INTEGRALS == ledger::NE && N_STATES == 21);

/// The FMU state of each physics entry for formulation `f` (the maps
/// drive/build.rs declares by the states' names).
pub fn state_map(f: Formulation) -> &'static [usize; N] {
    match f {
        Formulation::Instantaneous => &vars::INSTANTANEOUS.0,
        Formulation::Envelope => &vars::ENVELOPE.0,
    }
}

/// A vector of the physics' entries (derivatives) in the FMU's state
/// order, 0 for the other formulation's states.
pub fn to_fmu(f: Formulation, v: &[f64; N]) -> [f64; N_STATES] {
    fmi2_shell::StateMap(*state_map(f)).spread(v)
}

/// The drive's parameters from the FMU's: the stator by USMStator's one
/// mapping (its generated per-phase family, the modal stiffness drifted by
/// the input k_drift: `StatorParams::drifted`), the contact's and rotor's
/// records.
pub fn drive_params(p: &Parameters, u: &Inputs) -> DriveParams {
    DriveParams {
        stator: StatorParams::drifted(p.phase(), p.waveform.into(), u.k_drift),
        contact: p.contact(),
        rotor: p.rotor(),
        law: match p.contact_law {
            vars::ContactLaw::Rigid => Law::Rigid,
            vars::ContactLaw::Compliant => Law::Compliant(Layer { ct_k: p.ct_k }),
        },
        formulation: p.formulation.into(),
    }
}

/// The value of output or local `c` in `o` (`e_stored`: the drive's stored
/// energy; the sensor voltage is `sensor_gain` times mode 1's displacement).
pub fn output(c: Computed, o: &Outputs, e_stored: f64, sensor_gain: f64) -> f64 {
    let pw = &o.powers;
    match c {
        Computed::M_R => o.m_r,
        Computed::F_Rz => o.f_rz,
        Computed::w1_hat => o.w_hat[0],
        Computed::w2_hat => o.w_hat[1],
        Computed::phi_m => o.phi_m,
        Computed::i1_hat => o.i_hat[0],
        Computed::i2_hat => o.i_hat[1],
        Computed::u1_hat => o.u_hat[0],
        Computed::u2_hat => o.u_hat[1],
        Computed::v_s1 => o.v_s[0],
        Computed::v_s2 => o.v_s[1],
        Computed::u1 => o.u[0],
        Computed::u2 => o.u[1],
        Computed::i1 => o.i[0],
        Computed::i2 => o.i[1],
        Computed::w1 => o.w[0],
        Computed::w2 => o.w[1],
        Computed::w1_dot => o.w_dot[0],
        Computed::w2_dot => o.w_dot[1],
        Computed::P_in => pw[ledger::E_IN],
        Computed::P_copper => pw[ledger::E_COPPER],
        Computed::P_dielectric => pw[ledger::E_DIELECTRIC],
        Computed::P_damping => pw[ledger::E_DAMPING],
        Computed::P_contact => pw[ledger::E_CONTACT],
        Computed::P_contact_envelope => pw[ledger::E_CONTACT_ENVELOPE],
        Computed::p_t => pw[ledger::E_T],
        Computed::p_n => pw[ledger::E_N],
        Computed::P_m => pw[ledger::E_M],
        Computed::P_friction => o.p_friction(),
        Computed::P_load => pw[ledger::E_LOAD],
        Computed::P_axial => pw[ledger::E_AXIAL],
        Computed::P_axial_damping => pw[ledger::E_AXIAL_DAMPING],
        Computed::P_preload => pw[ledger::E_PRELOAD],
        Computed::E_stored => e_stored,
        Computed::u_sensor => sensor_gain * o.w[0],
        Computed::u_sensor_hat => sensor_gain * o.w_hat[0],
        Computed::phi_i1 => o.phi_i[0],
        Computed::phi_i2 => o.phi_i[1],
        Computed::stick_fraction => o.stick_fraction,
    }
}
