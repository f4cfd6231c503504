//! USMDrive's variables mapped onto the drive's physics: the generated
//! `Parameters` and `Inputs` onto `DriveParams` (with the mappings
//! drive/build.rs declares: `phase`, `contact`, `rotor`, `Inputs::physics`
//! for the physics' `Inputs`), the FMU's
//! state vector (the union of both formulations, as USMStator's) onto the
//! physics' 13 entries of the chosen formulation (the generated
//! `Formulation::state_map`, `INSTANTANEOUS` and `ENVELOPE`), and the outputs (the
//! generated fields of `Outputs`; the exhaustive match over the model's own
//! keeps modelDescription.xml and the code together).
#![forbid(unsafe_code)]
use super::vars::{self, Computed, OwnOfOutputs, N_STATES};
pub use super::vars::{Inputs, Parameters};
use crate::ledger;
use crate::{DriveParams, Law, Layer, Outputs, StatorParams};

// The XML's integrals are the ledger's energies, in its order.
const _: () = assert!(vars::N_INTEGRALS == ledger::NE && N_STATES == 21);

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

/// The value of output or local `c` in `o`: its field of the physics'
/// `Outputs` (generated, `Computed::of_outputs`; the powers by ledger term)
/// or the model's own: the drive's stored energy `e_stored`, the sensor
/// voltage `sensor_gain` times mode 1's displacement.
pub fn output(c: Computed, o: &Outputs, e_stored: f64, sensor_gain: f64) -> f64 {
    c.of_outputs(o).unwrap_or_else(|own| match own {
        OwnOfOutputs::E_stored => e_stored,
        OwnOfOutputs::u_sensor => sensor_gain * o.w[0],
        OwnOfOutputs::u_sensor_hat => sensor_gain * o.w_hat[0],
    })
}
