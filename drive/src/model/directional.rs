//! fmi2GetDirectionalDerivative from the physics' `directional` module: the
//! state derivatives from the exact Jacobians ∂f/∂x and ∂f/∂u; the outputs
//! that are states (w_R, ω_R, φ_R) and the two the rotor's rows give
//! exactly, M_R = J ω̇_R + M_L (10) and F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9);
//! the energies 0 (integrals over the run); every other output by central
//! differences of the physics' outputs, within 1e-7 of the closed form of
//! ŵ1 in both formulations (tests/fmu.rs), not at the contact's kinks.
//! The input k_drift is no input of the physics (the model drifts the
//! stiffness of its parameters, k_i (1 + k_drift)): the right-hand side is
//! affine in it (stator rows k_i w_i, envelope H = K − ω²M + jωD; the
//! contact sees the states only), so one difference of unit step is its
//! column to rounding; the outputs' by central differences as the rest.
#![forbid(unsafe_code)]
use super::variables::drive_params;
use super::variables::{output, state_map, to_fmu};
use super::vars::{input, state, Direction, Var};
use super::UsmDrive;
use crate::directional::{self, output_differences, rhs_along, RELATIVE_STEP};
use crate::{input_jacobian, ledger, outputs, rhs, DriveParams, N};

/// The FMU's inputs in the physics' column order ([`input_jacobian::input`]).
const INPUT_COLUMNS: [usize; input_jacobian::NU] = [
    input::V_dc,
    input::f_s,
    input::phase_shift,
    input::F_N,
    input::M_L,
    input::V_ratio2,
];
const _: () = assert!(
    input_jacobian::input::V_DC == 0
        && input_jacobian::input::F_S == 1
        && input_jacobian::input::PHASE_SHIFT == 2
        && input_jacobian::input::F_N == 3
        && input_jacobian::input::M_L == 4
        && input_jacobian::input::V_RATIO2 == 5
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
        let dk = d.du[input::k_drift];
        let mut along_rhs = rhs_along(&p, &u, &self.level, &x, &along);
        if dk != 0.0 {
            let (f0, f1) = (
                rhs(&p, &u, &self.level, &x),
                rhs(&self.drifted(1.0), &u, &self.level, &x),
            );
            for r in 0..N {
                along_rhs[r] += dk * (f1[r] - f0[r]);
            }
        }
        let row = to_fmu(p.formulation, &along_rhs);
        let mut differences = None;
        let mut drift = None;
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
                    let gain = self.params.sensor_gain;
                    let of_state_and_inputs = differences
                        .get_or_insert_with(|| output_differences(&p, &u, &self.level, &x, &along))
                        .of(|o, e| output(c, o, e, gain));
                    // added only when k_drift moves: a -0.0 stays what it was
                    match dk {
                        0.0 => of_state_and_inputs,
                        _ => {
                            let [(a, ea), (b, eb)] = *drift.get_or_insert_with(|| {
                                [1.0, -1.0].map(|s| {
                                    let p = self.drifted(s * RELATIVE_STEP);
                                    let e = ledger::stored(&p, &u, &x).total();
                                    (outputs(&p, &u, &self.level, &x), e)
                                })
                            });
                            of_state_and_inputs
                                + dk * (output(c, &a, ea, gain) - output(c, &b, eb, gain))
                                    / (2.0 * RELATIVE_STEP)
                        }
                    }
                }
            };
        }
        Ok(())
    }
}

impl UsmDrive {
    /// The drive's parameters at k_drift moved by `by`.
    fn drifted(&self, by: f64) -> DriveParams {
        let mut u = self.inputs;
        u.k_drift += by;
        drive_params(&self.params, &u)
    }
}

/// The variable of value reference `vr` (the shell checked it is one).
fn var(vr: u32) -> Result<Var, String> {
    Var::ALL
        .get(vr as usize)
        .copied()
        .ok_or_else(|| format!("value reference {vr} is not a variable"))
}
