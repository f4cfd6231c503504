//! fmi2GetDirectionalDerivative: the change of the state derivatives along
//! a direction of the states and inputs, from the physics' exact Jacobians
//! ∂f/∂x (`usm_drive_physics::jacobian`) and ∂f/∂u
//! (`usm_drive_physics::input_jacobian`); the outputs that are states
//! (w_R, ω_R, φ_R) and the two the rotor's rows give exactly, M_R = J ω̇_R +
//! M_L (10) and F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9). The other outputs have
//! no exact derivative in the physics crate: theirs are central differences
//! of the physics' outputs along the direction, its largest component
//! [`RELATIVE_STEP`] of its variable's scale (the state's nominal, the
//! input's magnitude, at least 1): within 1e-7 of the closed form of ŵ1
//! in both formulations (tests/fmu.rs), not at the contact's kinks.
#![forbid(unsafe_code)]
use super::variables::{output, state_map};
use super::vars::{input, state, Direction, Var, N_INPUTS};
use super::UsmDrive;
use crate::input_jacobian::{self, input_jacobian, NU};
use crate::jacobian::jacobian;
use crate::{ledger, nominals, outputs, Outputs, N};

/// The central differences' step: the direction's largest component, in
/// units of its variable's scale.
pub const RELATIVE_STEP: f64 = 1e-6;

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
            } else if v.integral().is_some() {
                // an energy integrated over the run: no function of the present
                0.0
            } else {
                match v {
                    Var::M_R => rotor.j * row(state::omega_R) + d.du[input::M_L],
                    Var::F_Rz => {
                        rotor.m_r * row(state::w_R_dot)
                            + rotor.d_z * d.dx[state::w_R_dot]
                            + d.du[input::F_N]
                    }
                    _ => {
                        let c = v
                            .computed()
                            .ok_or_else(|| format!("{} is not an unknown", v.info().name))?;
                        let ((hi, e_hi), (lo, e_lo), eps) = self.differences(&d);
                        (output(c, &hi, e_hi) - output(c, &lo, e_lo)) / (2.0 * eps)
                    }
                }
            };
        }
        Ok(())
    }
}

impl UsmDrive {
    /// The outputs and the stored energy at x ± ε d_x, u ± ε d_u, and ε
    /// (the direction's largest component [`RELATIVE_STEP`] of its scale).
    #[allow(clippy::type_complexity)]
    fn differences(&self, d: &Direction) -> ((Outputs, f64), (Outputs, f64), f64) {
        let (p, u0) = (self.drive_params(), self.inputs.to_array());
        let (map, nom) = (state_map(p.formulation), nominals(p.formulation));
        let x0 = self.physics_x();
        let dx = map.map(|k| d.dx[k]);
        let ratio_x = (0..N).map(|k| dx[k].abs() / nom[k]);
        let ratio_u = (0..N_INPUTS).map(|k| d.du[k].abs() / u0[k].abs().max(1.0));
        let largest = ratio_x.chain(ratio_u).fold(0.0, f64::max);
        let eps = if largest > 0.0 {
            RELATIVE_STEP / largest
        } else {
            1.0
        };
        let at = |s: f64| {
            let x: [f64; N] = std::array::from_fn(|k| x0[k] + s * eps * dx[k]);
            let u =
                super::vars::Inputs::from_array(std::array::from_fn(|k| u0[k] + s * eps * d.du[k]));
            let u = super::variables::drive_inputs(&u);
            (
                outputs(&p, &u, &self.level, &x),
                ledger::stored(&p, &u, &x).total(),
            )
        };
        (at(1.0), at(-1.0), eps)
    }
}

/// The variable of value reference `vr` (the shell checked it is one).
fn var(vr: u32) -> Result<Var, String> {
    Var::ALL
        .get(vr as usize)
        .copied()
        .ok_or_else(|| format!("value reference {vr} is not a variable"))
}
