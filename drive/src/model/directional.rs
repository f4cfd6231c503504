//! fmi2GetDirectionalDerivative: the change of the state derivatives along
//! a direction of the states and inputs, from the physics' exact Jacobians
//! ∂f/∂x (`usm_drive_physics::jacobian`) and ∂f/∂u
//! (`usm_drive_physics::input_jacobian`); the outputs that are states
//! (w_R, ω_R, φ_R) and the two the rotor's rows give exactly, M_R = J ω̇_R +
//! M_L (10) and F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9). The other outputs have
//! no exact derivative in the physics crate: they are refused by name, not
//! approximated.
#![forbid(unsafe_code)]
use super::variables::state_map;
use super::vars::{input, state, Direction, Var};
use super::UsmDrive;
use crate::input_jacobian::{self, input_jacobian, NU};
use crate::jacobian::jacobian;
use crate::N;

/// The inputs in the physics' column order ([`input_jacobian::input`]).
const INPUT_COLUMNS: [usize; NU] = [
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
    /// The derivatives' change along `d` in the physics' order.
    fn along(&self, d: &Direction) -> [f64; N] {
        let (p, u) = (self.drive_params(), self.drive_inputs());
        let x = self.physics_x();
        let (j, ju) = (
            jacobian(&p, &u, &x),
            input_jacobian(&p, &u, &self.level, &x),
        );
        let dx = state_map(p.formulation).map(|k| d.dx[k]);
        let du = INPUT_COLUMNS.map(|k| d.du[k]);
        std::array::from_fn(|r| {
            let states: f64 = (0..N).map(|c| j[r][c] * dx[c]).sum();
            states + (0..NU).map(|c| ju[r][c] * du[c]).sum::<f64>()
        })
    }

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
        let f = self.drive_params().formulation;
        let map = state_map(f);
        let dd = self.along(&d);
        let rotor = self.drive_params().rotor;
        let row = |k: usize| map.iter().position(|&i| i == k).map_or(0.0, |j| dd[j]);
        for (out, &vr) in dv_unknown.iter_mut().zip(unknown) {
            let v = var(vr)?;
            *out = if let Some(k) = v.derivative() {
                row(k)
            } else if let Some(k) = v.state() {
                d.dx[k]
            } else {
                match v {
                    Var::M_R => rotor.j * row(state::omega_R) + d.du[input::M_L],
                    Var::F_Rz => {
                        rotor.m_r * row(state::w_R_dot)
                            + rotor.d_z * d.dx[state::w_R_dot]
                            + d.du[input::F_N]
                    }
                    _ => return Err(format!(
                        "the directional derivative of {} is not provided (exact only for the state derivatives, w_R, omega_R, phi_R, M_R and F_Rz)",
                        v.info().name
                    )),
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
