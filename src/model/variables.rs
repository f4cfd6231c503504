//! USMContact's variables (the generated record, the carrier anchor beside
//! it) on the physics' [`System`] (docs/architecture.md, "A model: physics only").
#![forbid(unsafe_code)]
use fmi2_shell::Value;
use serde::{Deserialize, Serialize};

use super::vars::{input, state, OwnOfEvaluated, Var, N_STATES, STATE_NOMINALS};
pub use super::vars::{ContactLaw, ContactMode, Excitation, InputRates, Inputs, Parameters};
use crate::physics::system::System;
use crate::physics::{
    self, compliant::CompliantAveraged, excitation::PhaseLaw, law::Law, ContactParams, Envelope,
    Sinusoidal,
};

/// The last period average, keyed by (law, contact, wave, w_R, ω_R): a held
/// steady state's outputs, read after every doStep, do not recompute it
/// (up to 18 µs rigid, a few hundred compliant on a non-ideal wave).
pub type AverageMemo = fmi2_shell::memo::Slot<
    (Law, ContactParams, Sinusoidal, f64, f64),
    Result<CompliantAveraged, physics::PhysicsError>,
>;

/// The rotor's states (9), (10), the solver's (θ, the 4th, has a closed form).
pub const N_ROTOR: usize = 3;
pub type Rotor = [f64; N_ROTOR];

// The physics' (9), (10) order the states as the XML, θ last: else no build.
const _: () = assert!(
    state::w_R == physics::RotorState::W_R
        && state::w_R_dot == physics::RotorState::W_R_DOT
        && state::omega_R == physics::RotorState::OMEGA_R
        && state::theta == N_ROTOR
        && N_STATES == N_ROTOR + 1
);

/// Phase spans (rad) beyond which Co-Simulation re-anchors θ at a
/// communication point even while f_s is held: ω_s (t − t_a) then never
/// exceeds 2^20 rad, whose rounding is 2.3e-10 rad.
pub const PHASE_SPAN: f64 = 1_048_576.0;

pub use crate::physics::system::Evaluated;

/// The generated record ([`super::vars::Record`]), the carrier anchor beside it.
pub type Variables = super::vars::Record<CarrierAnchor>;

/// Co-Simulation's held-f_s phase law θ = θ_a + ω_s (t − t_a).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CarrierAnchor {
    /// (θ_a, t_a).
    pub anchor: (f64, f64),
    /// Set when f_s changed: the next doStep re-anchors θ.
    pub anchor_stale: bool,
}

impl Variables {
    /// The contact and the rotor as the parameters select them.
    pub fn system(&self) -> System {
        let p = &self.params;
        System {
            law: self.law(),
            mode: p.contact_mode.into(),
            source: p.excitation.into(),
            contact: p.contact(),
            rotor: p.rotor(),
        }
    }

    /// The rotor states, the first three of the state vector.
    pub fn rotor_states(&self) -> Rotor {
        std::array::from_fn(|k| self.x[k])
    }

    /// The carrier phase over a step from now: f_s along its derivatives
    /// from θ now, else the held-f_s anchor.
    pub fn phase_law(&self) -> PhaseLaw {
        let (k, f_s) = (input::f_s, self.inputs.f_s);
        match self.rates.d[k] {
            [0.0, 0.0] => PhaseLaw::held(self.anchor.0, self.anchor.1, f_s),
            [f1, f2] => PhaseLaw {
                theta0: self.x[state::theta],
                t0: self.time,
                t_ref: self.rates.t_ref[k],
                f: [f_s, f1, f2],
            },
        }
    }

    /// d/dt of (F_Rz, M_R, p_t, p_n, F_d1, F_d2) now where the physics has
    /// their closed form ([`System::contact_rates`]), the states moving at
    /// `dx`, the inputs along their derivatives.
    pub fn contact_rates(&self, dx: &[f64; N_STATES]) -> Option<[f64; 6]> {
        let rate = Inputs::from_array(self.rates.rates_at(self.time)).drive();
        self.system()
            .contact_rates(&self.inputs_now().drive(), &rate, &self.x, dx)
    }

    /// Output `v` at time + d, the states `x`, the inputs along their
    /// derivatives (`sensitivity::along_motion`'s differences).
    pub fn shifted(&self, v: Var, d: f64, x: &[f64; N_STATES]) -> f64 {
        let mut w = self.clone();
        w.time += d;
        w.x = *x;
        // A state the law cannot evaluate: the difference is not a number.
        let Ok(mut e) = w.evaluate() else {
            return f64::NAN;
        };
        if super::ENVELOPE.contains(&v) {
            let Ok(envelope) = w.envelope_memo(&mut None) else {
                return f64::NAN;
            };
            e.envelope = Some(envelope);
        }
        w.get(v, &e).as_f64()
    }

    /// The modal forces' envelope now (zero with modal inputs: no carrier).
    pub fn envelope_memo(&self, memo: &mut AverageMemo) -> Result<Envelope, String> {
        if self.params.excitation != Excitation::Sinusoidal {
            return Ok(Envelope::default());
        }
        let i = self.inputs_now();
        Ok(self.average(memo, &i)?.avg.envelope(i.phi_m))
    }

    /// Outputs, diagnostics and derivatives now.
    pub fn evaluate(&self) -> Result<Evaluated, String> {
        self.evaluate_memo(&mut None)
    }

    /// [`Self::evaluate`], the period average from (or into) `memo`.
    pub fn evaluate_memo(&self, memo: &mut AverageMemo) -> Result<Evaluated, String> {
        self.check_law_now()?;
        let i = self.inputs_now();
        let averaged = match self.params.contact_mode {
            ContactMode::Instantaneous => None,
            ContactMode::PeriodAveraged => Some(self.average(memo, &i)?),
        };
        self.system()
            .evaluate(&i.drive(), &self.x, averaged)
            .map_err(|e| super::law::law_error(&e))
    }

    /// [`physics::law::period_average_with`] under `i` now, from `memo`.
    fn average(&self, memo: &mut AverageMemo, i: &Inputs) -> Result<CompliantAveraged, String> {
        let (w_r, omega_r) = (self.x[state::w_R], self.x[state::omega_R]);
        let (law, p, exc) = (self.law(), self.params.contact(), i.sinusoidal());
        fmi2_shell::memo::cached_ref(memo, (law, p, exc, w_r, omega_r), || {
            physics::law::period_average_with(&law, &p, &exc, w_r, omega_r)
        })
        .clone()
        .map_err(|e| super::law::law_error(&e))
    }

    /// The states at the end of initialisation: axial equilibrium for the
    /// initial excitation (ẇ_R = 0) when `equilibrium_start`, else the start
    /// values; the carrier phase θ = ω_s t0, as if f_s had been held since t = 0.
    pub fn initial_state(&self) -> Result<[f64; N_STATES], String> {
        let mut x = self.start_x;
        x[state::theta] = self.inputs.sinusoidal().omega_s() * self.time;
        if self.params.equilibrium_start {
            x[state::w_R] = (self.system().axial_equilibrium(&self.inputs.drive()))
                .map_err(|e| format!("axial equilibrium for F_N = {} N: {e}", self.inputs.f_n))?;
            x[state::w_R_dot] = 0.0;
        }
        Ok(x)
    }

    /// Nominal values of the rotor's states, the solver's.
    pub fn rotor_nominals(&self) -> Rotor {
        std::array::from_fn(|k| STATE_NOMINALS[k])
    }

    /// The value of `v` (`Record::value`), a computed one `e`'s field
    /// (`Computed::of_evaluated`) or `own_output`.
    pub fn get(&self, v: Var, e: &Evaluated) -> Value {
        self.value(v, &e.dx, |c| {
            c.of_evaluated(e)
                .unwrap_or_else(|own| own_output(own, e, self.x[state::omega_R]))
        })
    }
}

/// The outputs that are no field of [`Evaluated`]: P_m = M_R ω_R, the speed
/// in rpm, the envelope (computed only when read, an `Option` there).
fn own_output(c: OwnOfEvaluated, e: &Evaluated, omega_r: f64) -> f64 {
    let envelope = e.envelope.unwrap_or_default();
    match c {
        OwnOfEvaluated::P_m => e.m_r * omega_r,
        OwnOfEvaluated::speed_rpm => omega_r * 30.0 / std::f64::consts::PI,
        OwnOfEvaluated::F_d1_sin => envelope.f_d1_sin,
        OwnOfEvaluated::F_d1_cos => envelope.f_d1_cos,
        OwnOfEvaluated::F_d2_sin => envelope.f_d2_sin,
        OwnOfEvaluated::F_d2_cos => envelope.f_d2_cos,
    }
}

/// The integrated energies (J) since initialisation, Co-Simulation only:
/// ∫p_n, ∫p_t, ∫M_R ω_R, ∫M_L ω_R (the outputs E_n, E_t, E_m, E_load).
pub const N_ENERGY: usize = super::vars::N_INTEGRALS;
// in the powers' order: build.rs's `integrals_in_order`
pub type Energy = [f64; N_ENERGY];
