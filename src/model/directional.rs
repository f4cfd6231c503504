//! fmi2GetDirectionalDerivative: the change of the state derivatives and
//! outputs along a direction of the states and continuous inputs, for the
//! importers' implicit solvers and linearisations.
//!
//! With the instantaneous contact everything but the envelope outputs is in
//! closed form: the contact's partial derivatives (`physics::jacobian`,
//! where they are discontinuous or unbounded is said there) through the
//! rotor's equations (9), (10) and, for the sinusoidal excitation, the
//! modal motion's dependence on θ, ŵ1, ŵ2, φm and f_s (§7). The period
//! average (contact_mode = 2) and the envelope outputs have no closed-form
//! partials yet: for them it is a central difference of the model's own
//! evaluation along the direction, a relative step of 1e-6 in the
//! direction's largest component (about 1e-6 relative error where the
//! average is smooth).
#![forbid(unsafe_code)]
use super::variables::{modal_direction, sinusoidal_direction, ExcitationMode, Inputs, N_INPUTS};
use super::vars::{state, Var, N_STATES, STATES, STATE_NOMINALS};
use super::{ContactMode, Variables};
use crate::physics::jacobian::{contact_jacobian, Out};

/// The variables whose directional derivative is known, in the order of the
/// rows of [`Variables::directional`]: the state derivatives, then the
/// outputs.
pub const UNKNOWNS: [Var; 14] = [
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
];
const N_UNKNOWNS: usize = UNKNOWNS.len();
/// Where the envelope outputs start in [`UNKNOWNS`].
const FIRST_ENVELOPE: usize = 10;

/// Typical magnitudes of the inputs (slots of `Inputs::to_array`) that set
/// the difference step where an input is near zero.
const INPUT_SCALES: [f64; N_INPUTS] = [100.0, 0.1, 1e-6, 1e-6, 1.0, 1e-6, 1e-6, 0.3, 0.3, 1e4];

/// A direction in the states and the continuous inputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Direction {
    pub dx: [f64; N_STATES],
    pub du: [f64; N_INPUTS],
}

impl Direction {
    /// Adds `dv` along the known variable `v`; `Err` names what `v` is if
    /// it is neither a continuous state nor a continuous input.
    pub fn add(&mut self, v: Var, dv: f64) -> Result<(), String> {
        if let Some(k) = STATES.iter().position(|s| *s == v) {
            self.dx[k] += dv;
        } else if let Some(k) = Inputs::slot(v) {
            self.du[k] += dv;
        } else {
            return Err(format!(
                "{} is neither a continuous state nor a continuous input: it cannot be a known of fmi2GetDirectionalDerivative",
                v.info().name
            ));
        }
        Ok(())
    }
}

/// The row of `v` in [`UNKNOWNS`], or why it has none.
pub fn unknown_row(v: Var) -> Result<usize, String> {
    UNKNOWNS.iter().position(|u| *u == v).ok_or_else(|| {
        format!(
            "{} is neither a state derivative nor an output: it cannot be an unknown of fmi2GetDirectionalDerivative",
            v.info().name
        )
    })
}

impl Variables {
    /// The change of every entry of [`UNKNOWNS`] along `d` at the current
    /// time, states and inputs (the envelope rows only if `envelope`, since
    /// they cost two period averages; 0 otherwise).
    pub fn directional(&self, d: &Direction, envelope: bool) -> [f64; N_UNKNOWNS] {
        let mut out = match self.contact_mode {
            ContactMode::Instantaneous => self.directional_closed(d),
            ContactMode::PeriodAveraged => self.directional_difference(d, false),
        };
        if envelope {
            let env = self.directional_difference(d, true);
            out[FIRST_ENVELOPE..].copy_from_slice(&env[FIRST_ENVELOPE..]);
        }
        out
    }

    /// The closed form of the instantaneous contact (module docs); the
    /// envelope rows are left 0.
    fn directional_closed(&self, d: &Direction) -> [f64; N_UNKNOWNS] {
        let (x, i) = (&self.x, self.inputs_now());
        let (dx, du) = (&d.dx, &d.du);
        let theta = x[state::theta];
        let (m, dm) = match self.excitation {
            ExcitationMode::ModalInputs => (i.modal(), modal_direction(du)),
            ExcitationMode::Sinusoidal => (
                i.sinusoidal().carrier().at_phase(theta),
                sinusoidal_direction(&i, theta, du, dx[state::theta]),
            ),
        };
        let cj = contact_jacobian(&self.contact, &m, x[state::w_R], x[state::omega_R]);
        let dc = cj.along(&[
            dx[state::w_R],
            dx[state::omega_R],
            dm.w1,
            dm.w2,
            dm.w1_dot,
            dm.w2_dot,
        ]);
        let r = &self.rotor;
        let mut out = [0.0; N_UNKNOWNS];
        out[..FIRST_ENVELOPE].copy_from_slice(&[
            dx[state::w_R_dot],
            // m_R ẅ_R = F_Rz − F_N − d_Z ẇ_R (9).
            (dc[Out::F_RZ] - du[0] - r.d_z * dx[state::w_R_dot]) / r.m_r,
            // J ω̇_R = M_R − M_L (10).
            (dc[Out::M_R] - du[1]) / r.j,
            std::f64::consts::TAU * du[super::variables::F_S_SLOT],
            dx[state::omega_R],
            dc[Out::M_R],
            dc[Out::F_RZ],
            dc[Out::P_T],
            dc[Out::F_D1],
            dc[Out::F_D2],
        ]);
        out
    }

    /// Central difference of the model's evaluation along `d` (module docs).
    fn directional_difference(&self, d: &Direction, envelope: bool) -> [f64; N_UNKNOWNS] {
        let (x, u) = (&self.x, self.inputs.to_array());
        let mut largest = 0.0f64;
        for k in 0..N_STATES {
            largest = largest.max(d.dx[k].abs() / x[k].abs().max(STATE_NOMINALS[k]));
        }
        for k in 0..N_INPUTS {
            largest = largest.max(d.du[k].abs() / u[k].abs().max(INPUT_SCALES[k]));
        }
        if !(largest > 0.0 && largest.is_finite()) {
            return [0.0; N_UNKNOWNS];
        }
        let eps = 1e-6 / largest;
        let plus = self.moved(d, eps).unknowns(envelope);
        let minus = self.moved(d, -eps).unknowns(envelope);
        std::array::from_fn(|k| (plus[k] - minus[k]) / (2.0 * eps))
    }

    /// A copy with the states and inputs moved by `s·d`.
    fn moved(&self, d: &Direction, s: f64) -> Variables {
        let mut w = self.clone();
        for (x, dx) in w.x.iter_mut().zip(&d.dx) {
            *x += s * dx;
        }
        let mut u = w.inputs.to_array();
        for (x, du) in u.iter_mut().zip(&d.du) {
            *x += s * du;
        }
        w.inputs = Inputs::from_array(u);
        w
    }

    /// The values of [`UNKNOWNS`] now, as the FMU reports them.
    fn unknowns(&self, envelope: bool) -> [f64; N_UNKNOWNS] {
        let mut e = self.evaluate();
        if envelope && e.envelope.is_none() {
            e.envelope = Some(self.envelope());
        }
        UNKNOWNS.map(|v| self.get(v, &e).as_f64())
    }
}
