//! The whole rotary travelling-wave ultrasonic motor as one coupled system:
//! the two-phase resonant inverter and the piezoelectric stator
//! (`usm_stator_physics`), the stator/rotor contact and the rotor
//! (`usm_contact_physics`, after Maas, Ide, Grotstollen), solved together
//! by one implicit solver (`usm_solver`'s ROS34PW2), so that the coupling
//! no longer depends on a communication step. Plain Rust, no FMI, no
//! `unsafe`: the USMDrive FMU is a thin model on top of it.
//!
//! No equation is written a third time: every right-hand side, Jacobian
//! and power is composed from the two crates' functions, mapped exactly
//! as USMStator and USMContact map their inputs when two FMUs are coupled
//! (pack/drivesim, docs/coupling.md):
//!
//! - formulation 2, envelope ([`envelope`]): USMStator formulation 2 +
//!   USMContact contact_mode 2. The stator's phasors give ŵ1, ŵ2, φm
//!   (`usm_stator_physics::envelope::modal_amplitudes`); the contact is
//!   period-averaged at them (`usm_contact_physics::period_average`) and
//!   acts back through the fundamental coefficients on each mode's own
//!   phase (`Averaged::envelope`), the rotor (9), (10) through ⟨F_Rz⟩, ⟨M_R⟩.
//! - formulation 1, instantaneous ([`instantaneous`]): USMStator
//!   formulation 1 + USMContact excitation 2: the contact is driven by the
//!   modal motion w1, w2, ẇ1, ẇ2 (states) and returns F_d1, F_d2 to the
//!   modal equations.
//!
//! # The state vector ([`N`] = 13 entries, [`state`])
//!
//! | index | formulation 1 | formulation 2 | unit |
//! |---|---|---|---|
//! | 0–3 | i1, u_C1, w1, ẇ1 | Q1_s, Q1_c, W1_s, W1_c | A, V, m, m/s / C, C, m, m |
//! | 4–7 | i2, u_C2, w2, ẇ2 | Q2_s, Q2_c, W2_s, W2_c | as phase 1 |
//! | 8 | θ | θ | rad |
//! | 9 | w_R | w_R | m |
//! | 10 | ẇ_R | ẇ_R | m/s |
//! | 11 | ω_R | ω_R | rad/s |
//! | 12 | φ_R | φ_R | rad |
//!
//! Entries 0–8 are the stator crate's own state vector of the formulation
//! (`instantaneous::N`, `envelope::N`, in their order), so the stator's
//! functions take `x[..9]` as it is; 9–11 are the contact crate's rotor
//! states in `RotorState`'s order; φ_R (dφ_R/dt = ω_R) is new, the rotor
//! angle for position control. θ (θ̇ = 2π f_s) and φ_R enter no
//! derivative of the others: the solver integrates the 11 others
//! ([`SOLVER_STATES`]), θ in closed form and φ_R as a quadrature.
//!
//! # Modules
//! - [`envelope`], [`instantaneous`]: the coupled right-hand sides and
//!   every power of the ledger ([`Powers`]).
//! - [`jacobian`]: exact ∂f/∂x composed from the parts' exact Jacobians;
//!   [`input_jacobian`]: ∂f/∂u; [`directional`]: along a direction, the
//!   right-hand side's and the outputs' (central differences).
//! - [`ledger`]: the energies, the stored energy, the closure.
//! - [`mod@outputs`]: what the FMU outputs, as the two FMUs define it.
//! - [`step`]: Co-Simulation steps with error control ([`step::Stepper`]).
#![forbid(unsafe_code)]

pub mod directional;
pub mod envelope;
pub mod input_jacobian;
pub mod instantaneous;
pub mod jacobian;
pub mod ledger;
pub mod outputs;
pub mod step;

pub use ledger::{Closure, Energies, Powers};
pub use outputs::{outputs, Outputs};
pub use step::{StepError, Stepper};
pub use usm_contact_physics::compliant::Layer;
pub use usm_contact_physics::law::Law;
pub use usm_contact_physics::{ContactParams, RotorParams};
pub use usm_stator_physics::{Drive, PhaseParams, StatorParams, Waveform};

use serde::{Deserialize, Serialize};
use usm_stator_physics::exact;

/// Number of entries of the state vector.
pub const N: usize = 13;

/// Index of each entry of the state vector (see the crate docs).
pub mod state {
    /// Offset of phase p's four stator states: 4p.
    pub const STATOR: usize = 0;
    /// The carrier phase θ, rad (index 8 of the stator's own vector too).
    pub const THETA: usize = 8;
    /// Axial rotor position w_R, m.
    pub const W_R: usize = 9;
    /// Axial rotor velocity ẇ_R, m/s.
    pub const W_R_DOT: usize = 10;
    /// Rotor angular velocity ω_R, rad/s.
    pub const OMEGA_R: usize = 11;
    /// Rotor angle φ_R, rad.
    pub const PHI_R: usize = 12;
}

/// The states the solver integrates: the stator's eight and the rotor's
/// three (θ in closed form, φ_R as a quadrature).
pub const N_SOLVER: usize = 11;
/// Their positions in the state vector.
pub const SOLVER_STATES: [usize; N_SOLVER] = [0, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11];

// The rotor's states are the contact crate's, in its order.
const _: () = assert!(
    state::W_R + usm_contact_physics::RotorState::W_R_DOT == state::W_R_DOT
        && state::W_R + usm_contact_physics::RotorState::OMEGA_R == state::OMEGA_R
        && usm_stator_physics::envelope::THETA == state::THETA
        && usm_stator_physics::instantaneous::THETA == state::THETA
);

/// Which stator model, as USMStator's parameter `formulation`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Formulation {
    /// Every carrier period resolved; the contact instantaneous.
    Instantaneous = 1,
    /// Carrier-free phasors; the contact period-averaged.
    Envelope = 2,
}

/// Parameters: the stator's (per phase: modal mass, stiffness, damping,
/// force factor, C_p, R_s, L, R_L; and the waveform), the contact's
/// (Table I) and its law, the rotor's, and the formulation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DriveParams {
    pub stator: StatorParams,
    pub contact: ContactParams,
    pub rotor: RotorParams,
    pub formulation: Formulation,
    /// The contact law (USMContact's contact_law): the paper's rigid layer
    /// or the compliant one (§11), which only the envelope takes (the
    /// instantaneous formulation's contact is the rigid law's: the FMU's
    /// rule, drive/build.rs, refuses the other).
    pub law: Law,
}

impl DriveParams {
    /// Whether the drive can start at (x, u): in the envelope, a law with
    /// an answer there ([`envelope::law_answers`]).
    pub fn check_start(&self, u: &Inputs, x: &[f64; N]) -> Result<(), String> {
        if self.formulation == Formulation::Envelope {
            envelope::law_answers(self, u, x)?;
        }
        Ok(())
    }

    /// Whether the square wave switches (formulation 1 with the square
    /// wave: the drive's only discrete behaviour, at the instants
    /// [`step::next_switch`] gives).
    pub fn switches(&self) -> bool {
        self.formulation == Formulation::Instantaneous && self.stator.waveform == Waveform::Square
    }
}

impl Default for DriveParams {
    /// The two FMUs' defaults: the stator of docs/stator.md with the square
    /// wave, Table I, the rotor of docs/parameters.md, the envelope.
    fn default() -> Self {
        DriveParams {
            stator: StatorParams::default(),
            contact: ContactParams::default(),
            rotor: RotorParams::default(),
            formulation: Formulation::Envelope,
            law: Law::Rigid,
        }
    }
}

/// The drive's inputs, held over a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// DC-link voltage V_dc, V (the square wave is ±V_dc/2).
    pub v_dc: f64,
    /// Switching frequency f_s, Hz.
    pub f_s: f64,
    /// Phase shift Δ of phase 2's carrier ahead of phase 1's, rad.
    pub phase_shift: f64,
    /// Axial force F_N on the rotor (9), N.
    pub f_n: f64,
    /// Load torque M_L (10), N·m; brakes when of the sign of M_R.
    pub m_l: f64,
    /// Phase 2's inverter amplitude relative to phase 1's (its DC link
    /// V_ratio2 · V_dc; [`Drive::v_ratio2`]).
    pub v_ratio2: f64,
}

impl Inputs {
    /// The rated start-up (docs/drive.md, "USMDrive right at any step"): V_dc
    /// 65.3 V, f_s 45 kHz, Δ = −90°, F_N 400 N, M_L 0.5 N·m.
    pub const RATED: Inputs = Inputs {
        v_dc: 65.3,
        f_s: 45e3,
        phase_shift: -std::f64::consts::FRAC_PI_2,
        f_n: 400.0,
        m_l: 0.5,
        v_ratio2: 1.0,
    };

    /// The inverter commands as the stator crate takes them.
    pub fn drive(&self) -> Drive {
        Drive {
            f_s: self.f_s,
            v_dc: self.v_dc,
            phase_shift: self.phase_shift,
            v_ratio2: self.v_ratio2,
        }
    }
}

/// The state of the drive: the continuous states, the square wave's
/// levels (discrete states, moved only at switching instants, as in
/// USMStator) and the energy ledger.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// In the order of [`state`].
    pub x: [f64; N],
    /// Square-wave level (+1 or −1) of each phase (formulation 1, square).
    pub level: [f64; 2],
    /// The integrated energies and the retuning jumps ([`ledger`]).
    pub energy: Energies,
    /// The stored energy at the end of the last step (None before one):
    /// a step that starts elsewhere books the jump as a retuning.
    pub e_end: Option<f64>,
}

impl State {
    /// The motor at rest: stator de-energised (θ = 0), the rotor pressed
    /// onto the still stator at axial equilibrium (F_Rz = F_N at ŵ = 0, as
    /// USMContact's `equilibrium_start`), ẇ_R = ω_R = φ_R = 0.
    pub fn at_rest(p: &DriveParams, u: &Inputs) -> Result<State, String> {
        use usm_contact_physics::{axial_equilibrium, Excitation};
        let w_r = axial_equilibrium(&p.contact, &Excitation::Amplitude(0.0), u.f_n)
            .map_err(|e| format!("axial equilibrium for F_N = {} N: {e}", u.f_n))?;
        let mut x = [0.0; N];
        x[state::W_R] = w_r;
        let mut s = State {
            x,
            level: [1.0; 2],
            energy: [0.0; ledger::NE],
            e_end: None,
        };
        s.update_levels(u);
        Ok(s)
    }

    /// The stator's own state vector (entries 0–8).
    pub fn stator(&self) -> [f64; 9] {
        stator_x(&self.x)
    }

    /// The square-wave levels for the current θ: a θ on a switching
    /// instant takes the level after it (USMStator's rule).
    pub fn update_levels(&mut self, u: &Inputs) {
        self.level = levels_at(&u.drive(), self.x[state::THETA]);
    }
}

/// The square wave's levels of both phases at carrier phase θ.
pub fn levels_at(d: &Drive, theta: f64) -> [f64; 2] {
    [0, 1].map(|p| exact::level(exact::half_period(d.phase_of(theta, p))))
}

/// The stator's state vector, entries 0–8 of the drive's.
pub fn stator_x(x: &[f64; N]) -> [f64; 9] {
    std::array::from_fn(|k| x[k])
}

/// The rotor's (w_R, ẇ_R, ω_R), entries 9–11.
pub fn rotor_x(x: &[f64; N]) -> [f64; 3] {
    [x[state::W_R], x[state::W_R_DOT], x[state::OMEGA_R]]
}

/// Nominal magnitudes of the states (the stator's and USMContact's), for
/// the solver's absolute tolerances.
pub fn nominals(f: Formulation) -> [f64; N] {
    let stator = match f {
        Formulation::Envelope => usm_stator_physics::envelope::STATES,
        Formulation::Instantaneous => usm_stator_physics::instantaneous::STATES,
    };
    let mut n = [1.0; N];
    for (k, (_, _, nom)) in stator.iter().enumerate() {
        n[k] = *nom;
    }
    n[state::W_R] = 1e-6;
    n[state::W_R_DOT] = 0.06;
    n[state::OMEGA_R] = 1.0;
    n[state::PHI_R] = 1.0;
    n
}

/// The right-hand side of the chosen formulation, dx/dt of every entry
/// (`level` is used by the square wave of formulation 1 only).
pub fn rhs(p: &DriveParams, u: &Inputs, level: &[f64; 2], x: &[f64; N]) -> [f64; N] {
    match p.formulation {
        Formulation::Envelope => envelope::rhs(p, u, x),
        Formulation::Instantaneous => instantaneous::rhs(p, u, level, x),
    }
}

/// The right-hand side and every power of the ledger, in one pass.
pub fn rhs_and_powers(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> ([f64; N], Powers) {
    let (dx, pw, _) = rhs_powers_work(p, u, level, x);
    (dx, pw)
}

/// [`rhs_and_powers`] and its work units beyond one evaluation, for the
/// stepper's budget (`usm_solver`'s `Rhs::work`): the envelope's period
/// average's (`envelope::averages_counted`); formulation 1's closed-form
/// contact is one evaluation, 0.
pub fn rhs_powers_work(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> ([f64; N], Powers, u64) {
    match p.formulation {
        Formulation::Envelope => envelope::rhs_powers_work(p, u, x),
        Formulation::Instantaneous => {
            let (dx, pw) = instantaneous::rhs_and_powers(p, u, level, x);
            (dx, pw, 0)
        }
    }
}
