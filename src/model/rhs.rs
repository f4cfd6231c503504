//! The Co-Simulation right-hand side of the rotor (9), (10) with its
//! Jacobian and the powers its quadrature integrates, for `usm_solver`: the
//! inputs along their derivatives and the carrier phase along its law,
//! handed to the physics' [`System`] (`physics::system`).
#![forbid(unsafe_code)]
use super::variables::{Energy, Rotor, N_ENERGY, N_ROTOR};
use super::{Inputs, Variables};
use crate::physics::excitation::{Carrier, PhaseLaw};
use crate::physics::system::{Drive, System};

/// Accepted steps between Jacobians when the closed form is used: the
/// solver's default. Taking it at every step (a true Rosenbrock method)
/// was measured on the non-ideal start-up: the same steps and rejections to
/// the count, 1/3 slower (the steps are bounded by accuracy on the ripple,
/// which the Jacobian's age does not change).
const EXACT_JACOBIAN_AGE: u32 = crate::solver::MAX_JAC_AGE;

/// The Co-Simulation right-hand side of [`Variables::rhs`] with the
/// Jacobian of [`System::jacobian`]: ∂f/∂x, and ∂f/∂t along the carrier
/// phase law and the input derivatives.
pub struct RotorRhs<'a> {
    pub(super) vars: &'a Variables,
    pub(super) system: System,
    /// The inputs as set, for a step with none following derivatives.
    pub(super) held: Drive,
    pub(super) law: PhaseLaw,
    pub(super) carrier: Carrier,
    /// [`Variables::ripples`]: the error estimate repeats with the carrier.
    pub(super) ripples: bool,
    /// The work units its evaluations reported (`solver::Rhs::work`: the
    /// period averages' contact evaluations, the compliant law's charge).
    pub(super) work: u64,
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
        let (v, theta) = (self.vars, self.law.theta(t));
        let (dx, pw, work) = if v.rates.active {
            let i = v.inputs.at(&v.rates, t);
            self.system
                .rhs_powers_work(&i.drive(), &i.sinusoidal().carrier(), theta, x)
        } else {
            self.system
                .rhs_powers_work(&self.held, &self.carrier, theta, x)
        };
        self.work += work;
        (dx, pw)
    }
}

impl crate::solver::Rhs<N_ROTOR> for RotorRhs<'_> {
    #[inline]
    fn f(&mut self, t: f64, x: &Rotor) -> Rotor {
        let (v, theta) = (self.vars, self.law.theta(t));
        let (dx, work) = if v.rates.active {
            let i = v.inputs.at(&v.rates, t);
            self.system
                .rhs_work(&i.drive(), &i.sinusoidal().carrier(), theta, x)
        } else {
            self.system.rhs_work(&self.held, &self.carrier, theta, x)
        };
        self.work += work;
        dx
    }

    fn jacobian(&mut self, t: f64, x: &Rotor) -> Option<crate::solver::Jacobian<N_ROTOR>> {
        let i = self.inputs_at(t);
        let rate = Inputs::from_array(self.vars.input_rates_at(t)).drive();
        let (theta, theta_dot) = (self.law.theta(t), std::f64::consts::TAU * self.law.f_s(t));
        let (j, work) = self
            .system
            .jacobian_work(&i.drive(), &rate, theta, theta_dot, x);
        self.work += work;
        let (dfdx, dfdt) = j?;
        Some(crate::solver::Jacobian { dfdx, dfdt })
    }

    fn max_jacobian_age(&self) -> u32 {
        EXACT_JACOBIAN_AGE
    }

    /// The carrier period while the right-hand side ripples with it.
    fn error_period(&self, t: f64) -> Option<f64> {
        (self.ripples && self.law.f_s(t) > 0.0).then(|| 1.0 / self.law.f_s(t))
    }

    fn work(&self) -> u64 {
        self.work
    }
}
