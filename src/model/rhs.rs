//! The inputs over a Co-Simulation step as the physics' drive of (9), (10)
//! (`physics::system::Course`, for `usm_solver`).
#![forbid(unsafe_code)]
use super::variables::N_ENERGY;
use super::{Inputs, Variables, N_ROTOR};
use crate::physics::excitation::PhaseLaw;
use crate::physics::system::{Course, Drive, DriveCourse};
use fmi2_shell::cosim::StepSource;

impl DriveCourse for &Variables {
    #[inline]
    fn varies(&self) -> bool {
        self.rates.active
    }

    #[inline]
    fn at(&self, t: f64) -> Drive {
        self.inputs.at(&self.rates, t).drive()
    }

    fn rate(&self, t: f64) -> Drive {
        Inputs::from_array(self.rates.rates_at(t)).drive()
    }
}

/// The right-hand side d/dt (w_R, ẇ_R, ω_R) of Co-Simulation.
pub type RotorRhs<'a> = Course<&'a Variables>;

impl Variables {
    /// The right-hand side over a step from now, θ along `law`.
    pub fn course(&self, law: PhaseLaw) -> RotorRhs<'_> {
        Course::new(self.system(), self.inputs.drive(), self, law)
    }

    /// Whether the right-hand side ripples (`System::ripples`).
    pub fn ripples(&self) -> bool {
        let p = &self.params;
        let (mode, source) = (p.contact_mode.into(), p.excitation.into());
        crate::physics::system::ripples(mode, source, &self.inputs.sinusoidal())
    }
}

/// One step's `cosim::StepSource`: the variables and θ's law.
pub struct StepCourse<'a> {
    pub vars: &'a Variables,
    pub law: PhaseLaw,
}

impl<'a> StepSource<N_ROTOR, N_ENERGY, Inputs> for StepCourse<'a> {
    type Rhs = RotorRhs<'a>;

    #[inline]
    fn rhs(&self) -> RotorRhs<'a> {
        self.vars.course(self.law)
    }

    #[inline]
    fn same(&self, held: &Inputs) -> bool {
        self.vars.inputs.same_to_rounding(held)
    }
}
