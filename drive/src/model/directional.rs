//! The rows of fmi2GetDirectionalDerivative (the description's UNKNOWNS,
//! dispatched by the generated `vars::directional_rows`) from the physics'
//! `directional` module: the state derivatives from the exact Jacobians
//! ∂f/∂x and ∂f/∂u; the two outputs the rotor's rows give exactly,
//! M_R = J ω̇_R + M_L (10) and F_Rz = m_R ẅ_R + d_Z ẇ_R + F_N (9); every
//! other computed output by central differences of the physics' outputs,
//! within 1e-7 of the closed form of ŵ1 in both formulations
//! (tests/fmu.rs), not at the contact's kinks. (The outputs that are states
//! and the energies the generated dispatch answers.) The input k_drift is
//! no input of the physics (the model drifts the stiffness of its
//! parameters, k_i (1 + k_drift)): the right-hand side is affine in it
//! (stator rows k_i w_i, envelope H = K − ω²M + jωD; the contact sees the
//! states only), so one difference of unit step is its column to rounding;
//! the outputs' by central differences as the rest.
#![forbid(unsafe_code)]
use super::variables::{drive_params, output, state_map, to_fmu};
use super::vars::{input, state, Computed, Direction, Inputs, Wanted, N_STATES, N_UNKNOWNS};
use super::UsmDrive;
use crate::directional::{self, input_array, output_differences, parameter_differences};
use crate::directional::{rhs_along, rhs_difference, RELATIVE_STEP};
use crate::{DriveParams, N};

impl UsmDrive {
    /// The rows of `UNKNOWNS` along `d` (those `wanted`; the others 0).
    pub(super) fn directional_rows(
        &self,
        d: &Direction,
        wanted: &Wanted,
    ) -> Result<[f64; N_UNKNOWNS], String> {
        let (p, u, x) = (self.drive_params(), self.drive_inputs(), self.physics_x());
        let along = directional::Direction {
            dx: state_map(p.formulation).map(|k| d.dx[k]),
            du: input_array(&Inputs::from_array(d.du).physics()),
        };
        let dk = d.du[input::k_drift];
        let mut along_rhs = rhs_along(&p, &u, &self.vars.own.level, &x, &along);
        if dk != 0.0 {
            let column = rhs_difference(&p, &self.drifted(1.0), &u, &self.vars.own.level, &x);
            for r in 0..N {
                along_rhs[r] += dk * column[r];
            }
        }
        let rate = to_fmu(p.formulation, &along_rhs);
        let mut rows = [0.0; N_UNKNOWNS];
        rows[..N_STATES].copy_from_slice(&rate);
        let (gain, mut differences, mut drift) = (self.vars.params.sensor_gain, None, None);
        for (r, c) in wanted.computed() {
            rows[r] = match c {
                Computed::M_R => p.rotor.j * rate[state::omega_R] + d.du[input::M_L],
                Computed::F_Rz => {
                    p.rotor.m_r * rate[state::w_R_dot]
                        + p.rotor.d_z * d.dx[state::w_R_dot]
                        + d.du[input::F_N]
                }
                _ => {
                    let of_state_and_inputs = differences
                        .get_or_insert_with(|| {
                            output_differences(&p, &u, &self.vars.own.level, &x, &along)
                        })
                        .of(|o, e| output(c, o, e, gain));
                    // added only when k_drift moves: a -0.0 stays what it was
                    match dk {
                        0.0 => of_state_and_inputs,
                        _ => {
                            let drift = drift.get_or_insert_with(|| {
                                let at = [RELATIVE_STEP, -RELATIVE_STEP].map(|s| self.drifted(s));
                                parameter_differences(
                                    &at,
                                    RELATIVE_STEP,
                                    &u,
                                    &self.vars.own.level,
                                    &x,
                                )
                            });
                            of_state_and_inputs + drift.along(dk, |o, e| output(c, o, e, gain))
                        }
                    }
                }
            };
        }
        Ok(rows)
    }

    /// The drive's parameters at k_drift moved by `by`.
    fn drifted(&self, by: f64) -> DriveParams {
        let mut u = self.vars.inputs;
        u.k_drift += by;
        drive_params(&self.vars.params, &u)
    }
}
