//! USMStator's variables (the generated record and the model's own
//! fields) mapped onto the stator physics: the union state vector onto
//! either formulation's (`INST`, `ENV`, generated from build.rs), and what
//! they compute.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

use super::vars::Waveform::Square;
use super::vars::{state, Computed, OwnOfOutputs, Record, ENV, INST, N_STATES};
pub use super::vars::{Formulation, Inputs, Parameters};
use crate::envelope::{self, Coefficients};
use crate::formulated::Formulated;
use crate::instantaneous as inst;
pub use crate::outputs::Outputs;
use crate::params::StatorParams;
use crate::switching;

/// What the physics shows at one (t, x) ([`Outputs`]), with the state's
/// rate in the FMU's order (0 for the other formulation's states).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluated {
    pub out: Outputs,
    pub dx: [f64; N_STATES],
}

/// The model's own fields beside the generated record (`vars::Record`:
/// parameters, inputs, start values, states, time, the energies E_in …
/// E_retune, integrated by the Co-Simulation steps only, [`crate::ledger`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Own {
    /// Square-wave level (+1 or −1) of each phase: discrete states, moved
    /// only at switching instants (events in Model Exchange, the exact
    /// propagation's split points in Co-Simulation).
    pub level: [f64; 2],
    /// E at the end of the last Co-Simulation step or at initialisation
    /// (None before): a step that starts elsewhere adds the jump to E_retune.
    pub e_end: Option<f64>,
}

/// One instance's variables: the generated record and [`Own`].
pub type Variables = Record<Own>;

impl Variables {
    /// The stator of these parameters and inputs: the generated per-phase
    /// family onto [`StatorParams::drifted`] (k_i (1 + k_drift)), the
    /// mapping USMDrive shares.
    pub fn params(&self) -> StatorParams {
        let p = &self.params;
        StatorParams::drifted(p.phase(), p.waveform.into(), self.inputs.k_drift)
    }

    /// [`Formulated::switches`] read off the record, without gathering a `Formulated`.
    pub fn switches(&self) -> bool {
        (self.params.formulation, self.params.waveform) == (Formulation::Instantaneous, Square)
    }

    /// The square-wave levels for the current θ ([`switching::levels`]).
    pub fn update_levels(&mut self) {
        self.own.level = switching::levels(&self.inputs.drive(), self.x[state::theta]);
    }

    /// The chosen formulation's state vector (its generated state map,
    /// [`INST`] or [`ENV`]) and inputs: the instantaneous modal forces
    /// F_d1, F_d2 and the square wave's levels, or the envelope's contact
    /// coefficients.
    pub fn formulated(&self) -> Formulated {
        let (u, drive) = (&self.inputs, self.inputs.drive());
        match self.params.formulation {
            Formulation::Instantaneous => Formulated::Instantaneous {
                x: INST.gather(&self.x),
                inputs: inst::Inputs {
                    drive,
                    f_d: [u.f_d1, u.f_d2],
                },
                level: self.own.level,
            },
            Formulation::Envelope => Formulated::Envelope {
                x: ENV.gather(&self.x),
                inputs: envelope::Inputs {
                    drive,
                    coeffs: Coefficients {
                        f_sin: [u.f_d1_sin, u.f_d2_sin],
                        f_cos: [u.f_d1_cos, u.f_d2_cos],
                    },
                },
            },
        }
    }

    /// Sets the states of `f`'s formulation to its state vector.
    pub fn set_formulated(&mut self, f: &Formulated) {
        let map = self.params.formulation.state_map();
        map.scatter(&mut self.x, f.x());
    }

    /// Outputs and derivatives at the current time and states, on `p`, this
    /// record's [`params`](Self::params) (built once by a caller that keeps it).
    pub fn evaluate_with(&self, p: &StatorParams) -> Evaluated {
        let out = self.formulated().outputs(p);
        let dx = self.params.formulation.state_map().spread(&out.dx);
        Evaluated { out, dx }
    }
}

/// The outputs and calculated locals: the fields of [`Outputs`]
/// (generated, `Computed::of_outputs`), the loss P_loss their sum, the
/// sensor voltage `sensor_gain` times mode 1's displacement, φ_i [`Outputs::phi_i`].
pub fn get_output(c: Computed, e: &Outputs, sensor_gain: f64) -> f64 {
    c.of_outputs(e).unwrap_or_else(|own| match own {
        OwnOfOutputs::P_loss => e.p_loss(),
        OwnOfOutputs::u_sensor => sensor_gain * e.w[0],
        OwnOfOutputs::u_sensor_hat => sensor_gain * e.w_hat[0],
        OwnOfOutputs::phi_i1 => e.phi_i(0),
        OwnOfOutputs::phi_i2 => e.phi_i(1),
    })
}
