//! The drive's energy ledger: every power of the coupled system, their
//! integrals (quadratures of the solver's steps, [`crate::step`]), the
//! stored energy and the closure
//!
//! `E_in + E_retune = stator losses + friction + load + axial damping
//!  + preload work + layer and envelope port + ΔE_stored`,
//!
//! with E_stored = E_stator + ½Jω_R² + ½m_R ẇ_R² and the terms
//!
//! - stator losses: E_copper + E_dielectric + E_damping (inverter coils,
//!   ceramic, modal damping; `usm_stator_physics` powers);
//! - friction: E_t − E_m, the contact's dissipation (p_t − M_R ω_R ≥ 0);
//! - load: ∫M_L ω_R, the mechanical output;
//! - axial damping ∫d_Z ẇ_R² and the work against the preload ∫F_N ẇ_R;
//! - layer and envelope port: E_contact_envelope + E_n − E_axial. In
//!   formulation 1 this is the change of the contact layer's elastic
//!   energy (p_n − F_Rz ẇ_R is its rate, docs/contact-model.md); in
//!   formulation 2 it is what the envelope books without a counterpart:
//!   the stator's work along Ẇ, −½Re{F̂ Ẇ*} (USMStator's
//!   P_contact_envelope), less the axial work it feeds (⟨p_n⟩ = 0);
//! - E_retune: the envelope's stored energy depends on ω, so a step
//!   whose f_s differs from the last one's starts from another E at the
//!   same phasors (USMStator's E_retune; 0 in formulation 1).
//!
//! The closure is the sum of four identities that hold pointwise, each
//! checked on its own by [`Closure`]: the stator's power balance (exact at
//! a held ω), the contact's port (−ΣF_di ẇ_i = p_n + p_t, formulation 1;
//! ½ω Σŵ_i F_di_cos = −⟨p_n + p_t⟩ to the average's quadrature tolerance,
//! formulation 2), the rotor's (10) and the axial motion's (9).
use crate::{state, DriveParams, Formulation, Inputs, N};
use usm_contact_physics::RotorParams;
use usm_stator_physics::envelope as env;
use usm_stator_physics::instantaneous::{self as inst, Powers as StatorPowers};

/// Integrated energies, J (indices below).
pub const NQ: usize = 13;
/// Entries of [`Energies`]: the NQ integrals and E_retune.
pub const NE: usize = NQ + 1;
pub const E_IN: usize = 0;
pub const E_COPPER: usize = 1;
pub const E_DIELECTRIC: usize = 2;
pub const E_DAMPING: usize = 3;
/// −ΣF_di ẇ_i (formulation 1), −½ΣRe{F̂_i V̂_i*} (formulation 2).
pub const E_CONTACT: usize = 4;
/// −½ΣRe{F̂_i Ẇ_i*}, formulation 2 only.
pub const E_CONTACT_ENVELOPE: usize = 5;
/// ∫p_t, ∫p_n: the contact's tangential and normal input powers (11), (12).
pub const E_T: usize = 6;
pub const E_N: usize = 7;
/// ∫M_R ω_R, ∫M_L ω_R.
pub const E_M: usize = 8;
pub const E_LOAD: usize = 9;
/// ∫F_Rz ẇ_R, ∫d_Z ẇ_R², ∫F_N ẇ_R.
pub const E_AXIAL: usize = 10;
pub const E_AXIAL_DAMPING: usize = 11;
pub const E_PRELOAD: usize = 12;
/// The retuning jumps of the envelope's stored energy.
pub const E_RETUNE: usize = 13;
/// The losses, which only grow: coils, ceramic, modal and axial damping.
pub const LOSSES: [usize; 4] = [E_COPPER, E_DIELECTRIC, E_DAMPING, E_AXIAL_DAMPING];
/// The loosest solver tolerance at which the envelope formulation's
/// ledger closes to 1e-8 of the input over a run: its Co-Simulation steps
/// integrate at [`solver_tolerance`].
pub const TOLERANCE: f64 = 1e-8;

/// The solver tolerance for the `requested` one: at most [`TOLERANCE`] in
/// the envelope formulation, where that closes the ledger; the requested
/// one in the instantaneous formulation, whose Gauss–Legendre collocation
/// closes the ledger to about 1e-12 of the input at any tolerance
/// (`step::method`, tests/stepping.rs `instantaneous_ledger`), so that
/// capping it would only cost time (pack/bench --equal-accuracy).
pub fn solver_tolerance(requested: f64, formulation: crate::Formulation) -> f64 {
    match formulation {
        crate::Formulation::Envelope => requested.min(TOLERANCE),
        crate::Formulation::Instantaneous => requested,
    }
}

/// Names of the entries (the FMU's output names).
pub const NAMES: [&str; NE] = [
    "E_in",
    "E_copper",
    "E_dielectric",
    "E_damping",
    "E_contact",
    "E_contact_envelope",
    "E_t",
    "E_n",
    "E_m",
    "E_load",
    "E_axial",
    "E_axial_damping",
    "E_preload",
    "E_retune",
];

/// The energies since the start, J.
pub type Energies = [f64; NE];
/// The powers the energies integrate, W (indices of [`Energies`]).
pub type Powers = [f64; NQ];

/// Adds one phase's stator powers.
pub(crate) fn add_stator(pw: &mut Powers, s: &StatorPowers) {
    pw[E_IN] += s.p_in;
    pw[E_COPPER] += s.p_copper;
    pw[E_DIELECTRIC] += s.p_dielectric;
    pw[E_DAMPING] += s.p_damping;
    pw[E_CONTACT] += s.p_contact;
}

/// Adds the contact's and the rotor's powers from (F_Rz, M_R, p_t, p_n).
pub(crate) fn add_contact(
    pw: &mut Powers,
    r: &RotorParams,
    u: &Inputs,
    x: &[f64; N],
    (f_rz, m_r, p_t, p_n): (f64, f64, f64, f64),
) {
    let (w_r_dot, omega_r) = (x[state::W_R_DOT], x[state::OMEGA_R]);
    pw[E_T] = p_t;
    pw[E_N] = p_n;
    pw[E_M] = m_r * omega_r;
    pw[E_LOAD] = u.m_l * omega_r;
    pw[E_AXIAL] = f_rz * w_r_dot;
    pw[E_AXIAL_DAMPING] = r.d_z * w_r_dot * w_r_dot;
    pw[E_PRELOAD] = u.f_n * w_r_dot;
}

/// The energy stored in the drive, J, by where it is.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stored {
    /// The stator's (coils, ceramic, modes): ½(L i² + C_p u_C² + m ẇ² + k w²)
    /// or the envelope's ¼(Zᴴ K Z + ω² Zᴴ M Z).
    pub stator: f64,
    /// ½ J ω_R².
    pub rotation: f64,
    /// ½ m_R ẇ_R².
    pub axial: f64,
}

impl Stored {
    pub fn total(&self) -> f64 {
        self.stator + self.rotation + self.axial
    }
}

/// The stored energy at state x under inputs u (the envelope's depends on ω).
pub fn stored(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Stored {
    let xs = crate::stator_x(x);
    let stator = match p.formulation {
        Formulation::Instantaneous => inst::stored_energy(&p.stator, &xs).iter().sum(),
        Formulation::Envelope => {
            // E does not depend on the coefficients: none are needed here.
            let inp = crate::envelope::stator_inputs(u, env::Coefficients::default());
            env::stored_energy(&p.stator, &xs, &inp).iter().sum()
        }
    };
    Stored {
        stator,
        rotation: 0.5 * p.rotor.j * x[state::OMEGA_R].powi(2),
        axial: 0.5 * p.rotor.m_r * x[state::W_R_DOT].powi(2),
    }
}

/// The ledger between two points of a run: each term and the residuals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Closure {
    /// E_in + E_retune.
    pub input: f64,
    pub stator_losses: f64,
    pub friction: f64,
    pub load: f64,
    pub axial_damping: f64,
    pub preload: f64,
    /// E_contact_envelope + E_n − E_axial (see the module docs).
    pub layer_and_port: f64,
    pub d_stored: Stored,
    /// input − every term − ΔE_stored.
    pub residual: f64,
    /// The four identities: the stator's balance, the contact's port, the
    /// rotor's (10), the axial motion's (9).
    pub stator_residual: f64,
    pub port_residual: f64,
    pub rotor_residual: f64,
    pub axial_residual: f64,
}

/// The ledger between energies `e0` at stored energy `s0` and `e1` at `s1`.
pub fn closure(e0: &Energies, s0: &Stored, e1: &Energies, s1: &Stored) -> Closure {
    let d: [f64; NE] = std::array::from_fn(|k| e1[k] - e0[k]);
    let d_stored = Stored {
        stator: s1.stator - s0.stator,
        rotation: s1.rotation - s0.rotation,
        axial: s1.axial - s0.axial,
    };
    let input = d[E_IN] + d[E_RETUNE];
    let stator_losses = d[E_COPPER] + d[E_DIELECTRIC] + d[E_DAMPING];
    let c = Closure {
        input,
        stator_losses,
        friction: d[E_T] - d[E_M],
        load: d[E_LOAD],
        axial_damping: d[E_AXIAL_DAMPING],
        preload: d[E_PRELOAD],
        layer_and_port: d[E_CONTACT_ENVELOPE] + d[E_N] - d[E_AXIAL],
        d_stored,
        residual: 0.0,
        stator_residual: input - stator_losses - d[E_CONTACT] - d_stored.stator,
        port_residual: d[E_CONTACT] - d[E_CONTACT_ENVELOPE] - d[E_T] - d[E_N],
        rotor_residual: d[E_M] - d[E_LOAD] - d_stored.rotation,
        axial_residual: d[E_AXIAL] - d[E_AXIAL_DAMPING] - d[E_PRELOAD] - d_stored.axial,
    };
    Closure {
        residual: input
            - c.stator_losses
            - c.friction
            - c.load
            - c.axial_damping
            - c.preload
            - c.layer_and_port
            - d_stored.total(),
        ..c
    }
}
