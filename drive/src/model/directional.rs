//! fmi2GetDirectionalDerivative from the physics' `directional` module: the
//! state derivatives from the exact Jacobians ∂f/∂x and ∂f/∂u; the outputs
//! that are states (w_R, ω_R, φ_R) and the two the rotor's rows give
//! exactly, M_R = J ω̇_R + M_L (10) and F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9);
//! the energies 0 (integrals over the run); every other output by central
//! differences of the physics' outputs, within 1e-7 of the closed form of
//! ŵ1 in both formulations (tests/fmu.rs), not at the contact's kinks.
#![forbid(unsafe_code)]
use super::variables::{output, state_map, to_fmu};
use super::vars::{input, state, Direction, Var};
use super::UsmDrive;
use crate::directional::{self, output_differences, rhs_along};
use crate::input_jacobian;

/// The FMU's inputs in the physics' column order ([`input_jacobian::input`]).
const INPUT_COLUMNS: [usize; input_jacobian::NU] = [
    input::V_dc,
    input::f_s,
    input::phase_shift,
    input::F_N,
    input::M_L,
];
const _: () = assert!(
    input_jacobian::input::V_DC == 0
        && input_jacobian::input::F_S == 1
        && input_jacobian::input::PHASE_SHIFT == 2
        && input_jacobian::input::F_N == 3
        && input_jacobian::input::M_L == 4
);

impl UsmDrive {
    /// The shell's fmi2GetDirectionalDerivative (it checked the references,
    /// their kinds and the lengths).
    pub(super) fn directional(
        &self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        let mut d = Direction::default();
        for (&vr, &dv) in known.iter().zip(dv_known) {
            d.add(var(vr)?, dv)?;
        }
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        let map = state_map(p.formulation);
        let along = directional::Direction {
            dx: map.map(|k| d.dx[k]),
            du: INPUT_COLUMNS.map(|k| d.du[k]),
        };
        let row = to_fmu(p.formulation, &rhs_along(&p, &u, &self.level, &x, &along));
        let mut differences = None;
        for (out, &vr) in dv_unknown.iter_mut().zip(unknown) {
            let v = var(vr)?;
            *out = match (v.derivative(), v.state(), v) {
                (Some(k), _, _) => row[k],
                (_, Some(k), _) => d.dx[k],
                (_, _, Var::M_R) => p.rotor.j * row[state::omega_R] + d.du[input::M_L],
                (_, _, Var::F_Rz) => {
                    p.rotor.m_r * row[state::w_R_dot]
                        + p.rotor.d_z * d.dx[state::w_R_dot]
                        + d.du[input::F_N]
                }
                _ if v.integral().is_some() => 0.0,
                _ => {
                    let c = v
                        .computed()
                        .ok_or_else(|| format!("{} is not an unknown", v.info().name))?;
                    differences
                        .get_or_insert_with(|| output_differences(&p, &u, &self.level, &x, &along))
                        .of(|o, e| output(c, o, e))
                }
            };
        }
        Ok(())
    }
}

/// The variable of value reference `vr` (the shell checked it is one).
fn var(vr: u32) -> Result<Var, String> {
    Var::ALL
        .get(vr as usize)
        .copied()
        .ok_or_else(|| format!("value reference {vr} is not a variable"))
}
