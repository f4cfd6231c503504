//! fmi2GetDirectionalDerivative: the change of the state derivatives and
//! outputs along a direction of the states and continuous inputs, for the
//! importers' implicit solvers and linearisations.
//!
//! Everything is in closed form. The instantaneous contact: its partial
//! derivatives (`physics::jacobian`, where they are discontinuous or
//! unbounded is said there) through the rotor's equations (9), (10) and,
//! for the sinusoidal excitation, the modal motion's dependence on θ, ŵ1,
//! ŵ2, φm and f_s (§7). The period average (contact_mode = 2) and the
//! envelope outputs: the period average of those pointwise partials at the
//! average's own nodes (`physics::average::period_average_jacobian`, exact
//! to the quadrature's tolerance: the kinks move but the integrand is
//! continuous there), with respect to w_R, ω_R, ŵ1, ŵ2, φm and f_s; the
//! fundamentals F_d1, F_d2 at the phase θ add their θ-derivative.
#![forbid(unsafe_code)]
use super::law::law_error;
use super::variables::{modal_direction, sinusoidal_direction, Excitation};
use super::vars::{input, state, Direction, Var, N_UNKNOWNS, UNKNOWNS};
use super::{ContactMode, Variables};
use crate::physics::average::AveragedJacobian;
use crate::physics::jacobian::{contact_jacobian, Out};
use crate::physics::law::{period_average_jacobian_with, Law};

/// Where the envelope outputs start in [`UNKNOWNS`] (the rows of
/// [`Variables::directional`]).
pub const FIRST_ENVELOPE: usize = 10;

// The rows below are written in the order of the XML's ModelStructure (its
// derivatives, then its outputs that depend on a known): a reordered XML
// fails to compile here.
const _: () = assert!(matches!(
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
));

impl Variables {
    /// The change of every entry of [`UNKNOWNS`] along `d` at the current
    /// time, states and inputs (the envelope rows only if `envelope`, since
    /// with the instantaneous contact they cost a period average; 0
    /// otherwise).
    pub fn directional(&self, d: &Direction, envelope: bool) -> Result<[f64; N_UNKNOWNS], String> {
        let law = self.law();
        // The compliant law in contact_mode = 1 is the ideal wave's steady
        // field: its forces are the averages and F_d1, F_d2 exactly their
        // fundamentals at θ, so the averaged rows hold, along every
        // direction that keeps the wave ideal.
        let averaged = self.params.contact_mode == ContactMode::PeriodAveraged || law != Law::Rigid;
        if law != Law::Rigid && self.params.contact_mode == ContactMode::Instantaneous {
            keeps_the_wave_ideal(d)?;
        }
        let mut out = if averaged {
            [0.0; N_UNKNOWNS]
        } else {
            self.directional_closed(d)
        };
        if (averaged || envelope) && self.params.excitation == Excitation::Sinusoidal {
            let i = self.inputs_now();
            let (x, e) = (&self.x, i.sinusoidal());
            let aj = period_average_jacobian_with(
                &law,
                &self.contact(),
                &e,
                x[state::w_R],
                x[state::omega_R],
            )
            .map_err(|e| law_error(&e))?;
            let da = averaged_along(&aj, d);
            if averaged {
                out[..FIRST_ENVELOPE].copy_from_slice(&self.averaged_rows(&aj, &da, d));
            }
            if envelope {
                out[FIRST_ENVELOPE..].copy_from_slice(&envelope_rows(&aj, &da, i.phi_m, d));
            }
        }
        Ok(out)
    }

    /// The rows before the envelope with the period-averaged contact: the
    /// means drive (9), (10), F_d1 and F_d2 are the fundamentals at θ.
    fn averaged_rows(
        &self,
        aj: &AveragedJacobian,
        da: &[f64; 8],
        d: &Direction,
    ) -> [f64; FIRST_ENVELOPE] {
        let (dx, du, r, a) = (&d.dx, &d.du, &self.rotor(), &aj.avg);
        let (s, c) = self.x[state::theta].sin_cos();
        let dth = dx[state::theta];
        [
            dx[state::w_R_dot],
            (da[0] - du[input::F_N] - r.d_z * dx[state::w_R_dot]) / r.m_r,
            (da[1] - du[input::M_L]) / r.j,
            std::f64::consts::TAU * du[input::f_s],
            dx[state::omega_R],
            da[1],
            da[0],
            da[2],
            da[4] * c + da[5] * s + (a.f_d1_sin * c - a.f_d1_cos * s) * dth,
            da[6] * c + da[7] * s + (a.f_d2_sin * c - a.f_d2_cos * s) * dth,
        ]
    }

    /// The closed form of the instantaneous contact (module docs); the
    /// envelope rows are left 0.
    fn directional_closed(&self, d: &Direction) -> [f64; N_UNKNOWNS] {
        let (x, i) = (&self.x, self.inputs_now());
        let (dx, du) = (&d.dx, &d.du);
        let theta = x[state::theta];
        let (m, dm) = match self.params.excitation {
            Excitation::ModalInputs => (i.modal(), modal_direction(du)),
            Excitation::Sinusoidal => (
                i.sinusoidal().carrier().at_phase(theta),
                sinusoidal_direction(&i, theta, du, dx[state::theta]),
            ),
        };
        let cj = contact_jacobian(&self.contact(), &m, x[state::w_R], x[state::omega_R]);
        let dc = cj.along_states_and_motion(dx[state::w_R], dx[state::omega_R], &dm);
        let r = &self.rotor();
        let mut out = [0.0; N_UNKNOWNS];
        out[..FIRST_ENVELOPE].copy_from_slice(&[
            dx[state::w_R_dot],
            // m_R ẅ_R = F_Rz − F_N − d_Z ẇ_R (9).
            (dc[Out::F_RZ] - du[input::F_N] - r.d_z * dx[state::w_R_dot]) / r.m_r,
            // J ω̇_R = M_R − M_L (10).
            (dc[Out::M_R] - du[input::M_L]) / r.j,
            std::f64::consts::TAU * du[input::f_s],
            dx[state::omega_R],
            dc[Out::M_R],
            dc[Out::F_RZ],
            dc[Out::P_T],
            dc[Out::F_D1],
            dc[Out::F_D2],
        ]);
        out
    }
}

/// The change of the eight averages ([`AveragedJacobian::d`]'s rows) along `d`.
fn averaged_along(aj: &AveragedJacobian, d: &Direction) -> [f64; 8] {
    let (dx, du) = (&d.dx, &d.du);
    let dv = [
        dx[state::w_R],
        dx[state::omega_R],
        du[input::w1_hat],
        du[input::w2_hat],
        du[input::phi_m],
        du[input::f_s],
    ];
    aj.d.map(|row| row.iter().zip(&dv).map(|(a, b)| a * b).sum())
}

/// The envelope rows F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos: mode 2's pair
/// turned onto its own phase by φm (`Averaged::envelope`), so φm enters
/// once more through the turn.
fn envelope_rows(aj: &AveragedJacobian, da: &[f64; 8], phi_m: f64, d: &Direction) -> [f64; 4] {
    let a = &aj.avg;
    let (s, c) = phi_m.sin_cos();
    let dphi = d.du[input::phi_m];
    [
        da[5],
        da[4],
        da[7] * c + da[6] * s + (a.f_d2_cos * c - a.f_d2_sin * s) * dphi,
        da[6] * c - da[7] * s - (a.f_d2_cos * s + a.f_d2_sin * c) * dphi,
    ]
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
