//! The change of the state derivatives and outputs of [`System`] along a
//! direction of its states and drive: the rows of an FMU's
//! directional derivatives, in closed form.
use super::{sinusoidal_direction, Drive, Mode, Source, System, OMEGA_R, THETA, W_R};
use crate::average::AveragedJacobian;
use crate::jacobian::{contact_jacobian, Out};
use crate::law::{period_average_jacobian_with, Law};
use crate::{PhysicsError, RotorState, Sinusoidal};

/// The rows of [`System::directional`]: the changes of ẇ_R, ẅ_R, ω̇_R, θ̇
/// (the state derivatives), then of the outputs ω_R, M_R, F_Rz, p_t,
/// F_d1, F_d2 and, from [`FIRST_ENVELOPE`] on, of the envelope F_d1_sin,
/// F_d1_cos, F_d2_sin, F_d2_cos.
pub const N_ROWS: usize = 14;
/// Where the envelope rows start in [`System::directional`].
pub const FIRST_ENVELOPE: usize = 10;

impl System {
    /// The change of every row ([`N_ROWS`]) along a change `dx` of the
    /// states (w_R, ẇ_R, ω_R, θ) and `dd` of the drive, at the drive `d`
    /// and states `x` (the envelope rows only if `envelope`, since with the
    /// instantaneous contact they cost a period average; 0 otherwise).
    ///
    /// All in closed form. The instantaneous rigid contact: its partial
    /// derivatives (`jacobian`, where they are discontinuous or unbounded
    /// is said there) through (9), (10) and, for the sinusoidal excitation,
    /// the modal motion's dependence on θ, ŵ1, ŵ2, φm and f_s (§7). The
    /// period average and the envelope: the period average of those
    /// pointwise partials at the average's own nodes
    /// (`average::period_average_jacobian`, exact to the quadrature's
    /// tolerance: the kinks move but the integrand is continuous there),
    /// with respect to w_R, ω_R, ŵ1, ŵ2, φm and f_s; the fundamentals F_d1,
    /// F_d2 at the phase θ add their θ-derivative. The compliant law in the
    /// instantaneous mode is the ideal wave's steady field: its forces are
    /// the averages and F_d1, F_d2 exactly their fundamentals at θ, so the
    /// averaged rows hold, along every direction that keeps the wave ideal
    /// (which the caller checks: [`Self::directional_along`]).
    pub fn directional(
        &self,
        d: &Drive,
        x: &[f64; 4],
        dx: &[f64; 4],
        dd: &Drive,
        envelope: bool,
    ) -> Result<[f64; N_ROWS], PhysicsError> {
        let averaged = self.mode == Mode::PeriodAveraged || self.law != Law::Rigid;
        let mut out = if averaged {
            [0.0; N_ROWS]
        } else {
            self.directional_closed(d, x, dx, dd)
        };
        if (averaged || envelope) && self.source == Source::Sinusoidal {
            let e = d.wave;
            let aj =
                period_average_jacobian_with(&self.law, &self.contact, &e, x[W_R], x[OMEGA_R])?;
            let da = averaged_along(&aj, dx, &dd.wave);
            if averaged {
                out[..FIRST_ENVELOPE].copy_from_slice(&self.averaged_rows(&aj, &da, x, dx, dd));
            }
            if envelope {
                out[FIRST_ENVELOPE..].copy_from_slice(&envelope_rows(&aj, &da, e.phi_m, dd));
            }
        }
        Ok(out)
    }

    /// Whether [`Self::directional`]'s rows hold along the drive's change
    /// `dd`: everywhere but for the compliant law's instantaneous field,
    /// which is the ideal wave's steady one (the only one offered in that
    /// mode) and so has rows only along directions that keep the wave ideal,
    /// ŵ1 and ŵ2 changed equally and φm not (the quasi-static non-ideal
    /// field has none here).
    pub fn directional_along(&self, dd: &Drive) -> bool {
        let keeps_ideal = dd.wave.w1_hat == dd.wave.w2_hat && dd.wave.phi_m == 0.0;
        self.law == Law::Rigid || self.mode != Mode::Instantaneous || keeps_ideal
    }

    /// The rows before the envelope with the period-averaged contact: the
    /// means drive (9), (10), F_d1 and F_d2 are the fundamentals at θ.
    fn averaged_rows(
        &self,
        aj: &AveragedJacobian,
        da: &[f64; 8],
        x: &[f64; 4],
        dx: &[f64; 4],
        dd: &Drive,
    ) -> [f64; FIRST_ENVELOPE] {
        let (r, a) = (&self.rotor, &aj.avg);
        let (s, c) = x[THETA].sin_cos();
        let dth = dx[THETA];
        [
            dx[RotorState::W_R_DOT],
            (da[0] - dd.f_n - r.d_z * dx[RotorState::W_R_DOT]) / r.m_r,
            (da[1] - dd.m_l) / r.j,
            std::f64::consts::TAU * dd.wave.f_s,
            dx[OMEGA_R],
            da[1],
            da[0],
            da[2],
            da[4] * c + da[5] * s + (a.f_d1_sin * c - a.f_d1_cos * s) * dth,
            da[6] * c + da[7] * s + (a.f_d2_sin * c - a.f_d2_cos * s) * dth,
        ]
    }

    /// The closed form of the instantaneous rigid contact; the envelope
    /// rows are left 0.
    fn directional_closed(
        &self,
        d: &Drive,
        x: &[f64; 4],
        dx: &[f64; 4],
        dd: &Drive,
    ) -> [f64; N_ROWS] {
        let theta = x[THETA];
        let (m, dm) = match self.source {
            Source::ModalInputs => (d.modal, dd.modal),
            Source::Sinusoidal => (
                d.wave.carrier().at_phase(theta),
                sinusoidal_direction(&d.wave, theta, &dd.wave, dx[THETA]),
            ),
        };
        let cj = contact_jacobian(&self.contact, &m, x[W_R], x[OMEGA_R]);
        let dc = cj.along_states_and_motion(dx[W_R], dx[OMEGA_R], &dm);
        let r = &self.rotor;
        let w_r_ddot = dx[RotorState::W_R_DOT];
        let mut out = [0.0; N_ROWS];
        out[..FIRST_ENVELOPE].copy_from_slice(&[
            w_r_ddot,
            // m_R ẅ_R = F_Rz − F_N − d_Z ẇ_R (9).
            (dc[Out::F_RZ] - dd.f_n - r.d_z * w_r_ddot) / r.m_r,
            // J ω̇_R = M_R − M_L (10).
            (dc[Out::M_R] - dd.m_l) / r.j,
            std::f64::consts::TAU * dd.wave.f_s,
            dx[OMEGA_R],
            dc[Out::M_R],
            dc[Out::F_RZ],
            dc[Out::P_T],
            dc[Out::F_D1],
            dc[Out::F_D2],
        ]);
        out
    }
}

impl System {
    /// d/dt of (F_Rz, M_R, p_t, p_n, F_d1, F_d2) of the instantaneous
    /// contact under `d` changing at `rate`, the states `x` (w_R, ẇ_R, ω_R,
    /// θ) moving at `dx`, in closed form: the contact's partial derivatives
    /// (`jacobian`) along ẇ_R, ω̇_R and the modal motion's rate (the stator
    /// model's, or the wave's with θ̇ = 2π f_s and the rates of ŵ1, ŵ2, φm,
    /// f_s, §7). `None` where no closed form exists: the period average
    /// and the compliant law (its field is the period average's, whose
    /// rates are differences: docs/coupling.md, "Input and output
    /// derivatives").
    pub fn contact_rates(
        &self,
        d: &Drive,
        rate: &Drive,
        x: &[f64; 4],
        dx: &[f64; 4],
    ) -> Option<[f64; 6]> {
        if self.mode != Mode::Instantaneous || self.law != Law::Rigid {
            return None;
        }
        let theta = x[THETA];
        let m = self.modal(d, theta);
        let cj = contact_jacobian(&self.contact, &m, x[W_R], x[OMEGA_R]);
        let dm = match self.source {
            Source::ModalInputs => rate.modal,
            Source::Sinusoidal => {
                let theta_dot = std::f64::consts::TAU * d.wave.f_s;
                sinusoidal_direction(&d.wave, theta, &rate.wave, theta_dot)
            }
        };
        Some(cj.along_states_and_motion(dx[W_R], dx[OMEGA_R], &dm))
    }
}

/// The change of the eight averages ([`AveragedJacobian::d`]'s rows) along
/// `dx` of the states and `dw` of the wave.
fn averaged_along(aj: &AveragedJacobian, dx: &[f64; 4], dw: &Sinusoidal) -> [f64; 8] {
    let dv = [dx[W_R], dx[OMEGA_R], dw.w1_hat, dw.w2_hat, dw.phi_m, dw.f_s];
    aj.d.map(|row| row.iter().zip(&dv).map(|(a, b)| a * b).sum())
}

/// The envelope rows F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos: mode 2's pair
/// turned onto its own phase by φm (`Averaged::envelope`), so φm enters
/// once more through the turn.
fn envelope_rows(aj: &AveragedJacobian, da: &[f64; 8], phi_m: f64, dd: &Drive) -> [f64; 4] {
    let a = &aj.avg;
    let (s, c) = phi_m.sin_cos();
    let dphi = dd.wave.phi_m;
    [
        da[5],
        da[4],
        da[7] * c + da[6] * s + (a.f_d2_cos * c - a.f_d2_sin * s) * dphi,
        da[6] * c - da[7] * s - (a.f_d2_cos * s + a.f_d2_sin * c) * dphi,
    ]
}

#[cfg(test)]
mod tests;
