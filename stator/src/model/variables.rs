//! USMStator's variables mapped onto the stator physics: parameters,
//! inputs, the union state vector of both formulations, and what they
//! compute. The exhaustive matches over [`Var`] keep modelDescription.xml
//! and the code together.
#![forbid(unsafe_code)]
use fmi2_shell::Value;
use serde::{Deserialize, Serialize};

use super::vars::{state, Computed, OwnOfOutputs, Var, N_STATES};
pub use super::vars::{Formulation, Inputs, Parameters};
use crate::envelope::{self, Coefficients};
use crate::formulated::Formulated;
use crate::instantaneous as inst;
use crate::ledger;
pub use crate::outputs::Outputs;
use crate::params::StatorParams;
use crate::switching;

/// The FMU states of either formulation in its physics' order
/// ([`inst`]'s: per phase i, u_C, w, ẇ, then θ; [`envelope`]'s: per phase
/// Q_s, Q_c, W_s, W_c, then θ), generated from build.rs.
pub use super::vars::{ENV, INST};

/// The integrated energies: the XML's integrals (outputs without
/// dependencies), in the order of [`ledger::Energies`].
pub use super::vars::INTEGRALS as ENERGIES;
const _: () = assert!(matches!(
    ENERGIES,
    [
        Var::E_in,
        Var::E_copper,
        Var::E_dielectric,
        Var::E_damping,
        Var::E_contact,
        Var::E_contact_envelope,
        Var::E_retune,
    ]
));

/// What the physics shows at one (t, x) ([`Outputs`]), with the state's
/// rate in the FMU's order (0 for the other formulation's states).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluated {
    pub out: Outputs,
    pub dx: [f64; N_STATES],
}

/// Parameters, inputs, states and time of one instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variables {
    pub params: Parameters,
    pub inputs: Inputs,
    /// States as the importer gave them before initialisation.
    pub start_x: [f64; N_STATES],
    /// Current states, indexed with `vars::state`.
    pub x: [f64; N_STATES],
    pub time: f64,
    /// Square-wave level (+1 or −1) of each phase: discrete states, moved
    /// only at switching instants (events in Model Exchange, the exact
    /// propagation's split points in Co-Simulation).
    pub level: [f64; 2],
    /// E_in, E_copper, E_dielectric, E_damping, E_contact,
    /// E_contact_envelope, E_retune since initialisation (J): integrated by
    /// the Co-Simulation steps ([`crate::ledger`]), not in Model Exchange.
    pub energy: ledger::Energies,
    /// E at the end of the last Co-Simulation step or at initialisation
    /// (None before): a step that starts elsewhere adds the jump to E_retune.
    pub e_end: Option<f64>,
}

impl Variables {
    /// Every variable at its start value from modelDescription.xml.
    pub fn from_start_values() -> Self {
        let start = |v: Var| v.info().start.unwrap_or(0.0);
        let x = super::vars::STATES.map(start);
        let mut v = Variables {
            params: Parameters::from_start_values(),
            inputs: Inputs::from_start_values(),
            start_x: x,
            x,
            time: 0.0,
            level: [1.0; 2],
            energy: ENERGIES.map(start),
            e_end: None,
        };
        v.update_levels();
        v
    }

    /// The stator of these parameters and inputs: the generated per-phase
    /// family onto [`StatorParams::drifted`] (k_i (1 + k_drift)), the
    /// mapping USMDrive shares.
    pub fn params(&self) -> StatorParams {
        let p = &self.params;
        StatorParams::drifted(p.phase(), p.waveform.into(), self.inputs.k_drift)
    }

    /// The square-wave levels for the current θ ([`switching::levels`]).
    pub fn update_levels(&mut self) {
        self.level = switching::levels(&self.inputs.drive(), self.x[state::theta]);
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
                level: self.level,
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
        self.params
            .formulation
            .state_map()
            .scatter(&mut self.x, f.x());
    }

    /// Outputs and derivatives at the current time and states.
    pub fn evaluate(&self) -> Evaluated {
        let out = self.formulated().outputs(&self.params());
        let dx = self.params.formulation.state_map().spread(&out.dx);
        Evaluated { out, dx }
    }

    /// The value of variable `v` where the description places it
    /// (generated, `Var::value`); `e` holds what was computed at (time, x).
    pub fn get(&self, v: Var, e: &Evaluated) -> Value {
        let standard = (self.time, &self.x[..], &e.dx[..], &self.energy[..]);
        let gain = self.params.sensor_gain;
        v.value(&self.params, &self.inputs, standard, |c| {
            get_output(c, &e.out, gain)
        })
    }

    /// Sets `v` to a checked `value` where the description places it
    /// (generated, `Var::set_described`: a state's start value resets the
    /// states); which variables may be set in which mode is the shell's
    /// business. The current half period follows θ and the phase shift.
    pub fn set(&mut self, v: Var, value: Value) {
        let (p, i) = (&mut self.params, &mut self.inputs);
        v.set_described(value, p, i, &mut self.start_x, &mut self.x);
        if matches!(v, Var::phase_shift | Var::theta) {
            self.update_levels();
        }
    }
}

/// The outputs and calculated locals: the fields of [`Outputs`]
/// (generated, `Computed::of_outputs`), the loss P_loss their sum, the
/// sensor voltage `sensor_gain` times mode 1's displacement.
pub fn get_output(c: Computed, e: &Outputs, sensor_gain: f64) -> f64 {
    c.of_outputs(e).unwrap_or_else(|own| match own {
        OwnOfOutputs::P_loss => e.p_loss(),
        OwnOfOutputs::u_sensor => sensor_gain * e.w[0],
        OwnOfOutputs::u_sensor_hat => sensor_gain * e.w_hat[0],
    })
}
