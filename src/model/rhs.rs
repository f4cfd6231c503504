//! The Co-Simulation right-hand side of the rotor (9), (10) with its
//! Jacobian and the powers its quadrature integrates, for `usm_solver`.
#![forbid(unsafe_code)]
use super::variables::{modal_direction, sinusoidal_direction, Energy, Rotor, N_ENERGY, N_ROTOR};
use super::vars::{input, state, N_INPUTS};
use super::{ContactMode, Excitation, Inputs, Variables};
use crate::physics::{self, excitation::Carrier, excitation::PhaseLaw, law::Law};

/// Accepted steps between Jacobians when the closed form is used: the
/// solver's default. Taking it at every step (a true Rosenbrock method)
/// was measured on the non-ideal start-up: the same steps and rejections to
/// the count, 1/3 slower (the steps are bounded by accuracy on the ripple,
/// which the Jacobian's age does not change).
const EXACT_JACOBIAN_AGE: u32 = crate::solver::MAX_JAC_AGE;

/// The Co-Simulation right-hand side of [`Variables::rhs`] with the
/// closed-form Jacobian of the instantaneous contact
/// (`physics::jacobian`): ∂f/∂x, and ∂f/∂t along the carrier phase law
/// and the input derivatives; with the period-averaged contact the period
/// mean of those partials (`physics::average`, through `averaged_jacobian`).
pub struct RotorRhs<'a> {
    pub(super) vars: &'a Variables,
    pub(super) law: PhaseLaw,
    pub(super) carrier: Carrier,
    /// [`Variables::ripples`]: the error estimate repeats with the carrier.
    pub(super) ripples: bool,
}

impl RotorRhs<'_> {
    /// The inputs at time `t` (along their derivatives, if any are set).
    #[inline]
    fn inputs_at(&self, t: f64) -> Inputs {
        let v = self.vars;
        if v.rates.active {
            v.inputs.at(&v.rates, t)
        } else {
            v.inputs
        }
    }
}

impl crate::solver::Quadrature<N_ROTOR, N_ENERGY> for RotorRhs<'_> {
    #[inline]
    fn f_and_g(&mut self, t: f64, x: &Rotor) -> (Rotor, Energy) {
        let v = self.vars;
        let theta = self.law.theta(t);
        if v.rates.active {
            let i = v.inputs.at(&v.rates, t);
            v.rotor_rhs_powers(&i, &i.sinusoidal().carrier(), theta, x)
        } else {
            v.rotor_rhs_powers(&v.inputs, &self.carrier, theta, x)
        }
    }
}

impl crate::solver::Rhs<N_ROTOR> for RotorRhs<'_> {
    #[inline]
    fn f(&mut self, t: f64, x: &Rotor) -> Rotor {
        let v = self.vars;
        let theta = self.law.theta(t);
        if v.rates.active {
            let i = v.inputs.at(&v.rates, t);
            v.rotor_rhs(&i, &i.sinusoidal().carrier(), theta, x)
        } else {
            v.rotor_rhs(&v.inputs, &self.carrier, theta, x)
        }
    }

    fn jacobian(&mut self, t: f64, x: &Rotor) -> Option<crate::solver::Jacobian<N_ROTOR>> {
        let v = self.vars;
        let i = self.inputs_at(t);
        let u = v.input_rates_at(t);
        // The compliant law's instantaneous forces (the ideal wave only)
        // are its averages: its field is steady in the wave frame.
        if v.params.contact_mode == ContactMode::PeriodAveraged || v.law() != Law::Rigid {
            return averaged_jacobian(v, &i, &u, x);
        }
        let (m, m_rate) = match v.params.excitation {
            Excitation::ModalInputs => (i.modal(), modal_direction(&u)),
            Excitation::Sinusoidal => {
                let theta = self.law.theta(t);
                let theta_dot = std::f64::consts::TAU * self.law.f_s(t);
                (
                    i.sinusoidal().carrier().at_phase(theta),
                    sinusoidal_direction(&i, theta, &u, theta_dot),
                )
            }
        };
        let (_, rj, mut dfdt) =
            physics::jacobian::rhs_jacobian(&v.contact(), &v.rotor(), &m, &m_rate, x);
        for (k, d) in dfdt.iter_mut().enumerate() {
            *d += rj.df_dfn[k] * u[input::F_N] + rj.df_dml[k] * u[input::M_L];
        }
        Some(crate::solver::Jacobian {
            dfdx: rj.dfdx,
            dfdt,
        })
    }

    fn max_jacobian_age(&self) -> u32 {
        EXACT_JACOBIAN_AGE
    }

    /// The carrier period while the right-hand side ripples with it.
    fn error_period(&self, t: f64) -> Option<f64> {
        (self.ripples && self.law.f_s(t) > 0.0).then(|| 1.0 / self.law.f_s(t))
    }
}

/// The solver's Jacobian with the period-averaged contact: ∂⟨F_Rz⟩, ∂⟨M_R⟩
/// in closed form (`physics::average`), through (9), (10); ∂f/∂t from the
/// inputs' rates `u` alone (the average does not depend on the phase).
/// Only while ŵ1, ŵ2, φm or f_s follow derivatives are their partials needed
/// (the 6-variable average, about three times the cost); the compliant law
/// then takes its own partials (`physics::law::period_average_jacobian_with`,
/// differences of its averages), none where it has no answer (the solver
/// then takes its own differences, and stops on the right-hand side's NaN).
fn averaged_jacobian(
    v: &Variables,
    i: &Inputs,
    u: &[f64; N_INPUTS],
    x: &Rotor,
) -> Option<crate::solver::Jacobian<N_ROTOR>> {
    use physics::average::{averaged_force_partials, AvgVar};
    use physics::law::period_average_jacobian_with;
    let exc = i.sinusoidal();
    let (w_r, omega_r) = (x[state::w_R], x[state::omega_R]);
    let r = &v.rotor();
    let mut dfdt = [0.0, -u[input::F_N] / r.m_r, -u[input::M_L] / r.j];
    let exc_rates = [
        u[input::w1_hat],
        u[input::w2_hat],
        u[input::phi_m],
        u[input::f_s],
    ];
    let law = v.law();
    // The compliant law with the excitation held: the rigid law's closed-form
    // partials. ROS34PW2 is a W-method (any Jacobian keeps its order), and
    // they are exact where it matters, ∂F_Rz (the stiff axial mode: the
    // pressure is the same for both laws); ∂M_R is the rigid slope, within
    // a factor of about 2 of the compliant one, which only the slow rotary
    // mode sees. The compliant partials cost 10 averages (0.1-0.2 ms each
    // for a non-ideal wave), which made a start-up 3-5 times slower.
    let d = if exc_rates == [0.0; 4] {
        averaged_force_partials(&v.contact(), &exc, w_r, omega_r).d
    } else {
        let aj = period_average_jacobian_with(&law, &v.contact(), &exc, w_r, omega_r).ok()?;
        let cols = [AvgVar::W1_HAT, AvgVar::W2_HAT, AvgVar::PHI_M, AvgVar::F_S];
        for (row, den) in [(0, r.m_r), (1, r.j)] {
            let rate: f64 = cols
                .iter()
                .zip(&exc_rates)
                .map(|(&c, u)| aj.d[row][c] * u)
                .sum();
            dfdt[row + 1] += rate / den;
        }
        [
            [aj.d[0][AvgVar::W_R], aj.d[0][AvgVar::OMEGA_R]],
            [aj.d[1][AvgVar::W_R], aj.d[1][AvgVar::OMEGA_R]],
        ]
    };
    Some(crate::solver::Jacobian {
        dfdx: [
            [0.0, 1.0, 0.0],
            [d[0][0] / r.m_r, -r.d_z / r.m_r, d[0][1] / r.m_r],
            [d[1][0] / r.j, 0.0, d[1][1] / r.j],
        ],
        dfdt,
    })
}
