//! The rows of fmi2GetDirectionalDerivative (the description's UNKNOWNS,
//! dispatched by the generated `vars::directional_rows`) from the physics'
//! `directional::Along`: the state derivatives from the exact Jacobians
//! ∂f/∂x, ∂f/∂u and the k_drift column; M_R and F_Rz exact from the
//! rotor's rows (10), (9); every other computed output by central
//! differences of the physics' outputs, within 1e-7 of the closed form of
//! ŵ1 in both formulations (tests/fmu.rs), not at the contact's kinks.
//! (The outputs that are states and the energies the generated dispatch
//! answers.)
#![forbid(unsafe_code)]
use super::variables::{drive_params, output};
use super::vars::{input, Computed, Direction, Inputs, Wanted, N_STATES, N_UNKNOWNS};
use super::UsmDrive;
use crate::directional::{self, input_array, Along};
use crate::DriveParams;

impl UsmDrive {
    /// The rows of `UNKNOWNS` along `d` (those `wanted`; the others 0).
    pub(super) fn directional_rows(
        &self,
        d: &Direction,
        wanted: &Wanted,
    ) -> Result<[f64; N_UNKNOWNS], String> {
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        let dir = directional::Direction {
            dx: self.map().gather(&d.dx),
            du: input_array(&Inputs::from_array(d.du).physics()),
        };
        // the drive's parameters at k_drift moved by `by`
        let drifted = |by: f64| -> DriveParams {
            let mut u = self.vars.inputs;
            u.k_drift += by;
            drive_params(&self.vars.params, &u)
        };
        let at = (&p, &u, &self.vars.own.level, &x);
        let mut along = Along::new(at, dir, d.du[input::k_drift], &drifted);
        let mut rows = [0.0; N_UNKNOWNS];
        rows[..N_STATES].copy_from_slice(&self.map().spread::<N_STATES>(&along.rate));
        let gain = self.vars.params.sensor_gain;
        for (r, c) in wanted.computed() {
            rows[r] = match c {
                Computed::M_R => along.m_r(),
                Computed::F_Rz => along.f_rz(),
                _ => along.output(|o, e| output(c, o, e, gain)),
            };
        }
        Ok(rows)
    }
}
