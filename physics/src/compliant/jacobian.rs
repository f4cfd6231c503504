//! Partial derivatives of the compliant layer's period averages
//! (docs/contact-model.md §11.7), for the averaged mode's Jacobians
//! (fmi2GetDirectionalDerivative, the Co-Simulation solver).
//!
//! F_Rz depends on the pressure alone, which the layer leaves as the rigid
//! law's, so its row is the rigid [`period_average_jacobian`]'s (exact). The
//! other rows are central differences of [`period_average`](super::period_average), with the step
//! of each variable a fixed fraction [`STEP`] of its scale (ŵ_max for w_R,
//! ŵ1, ŵ2; v̂_h/R_w for ω_R; 1 rad for φm). Why that step: the truncation
//! error is (h²/6)·f''' ≈ 2e-9 of the output's scale, and the averages'
//! own noise (the zone ends' Newton stop at 1e-9 of a grid bracket, the
//! trapezoid over the passage starts moving with the state) is amplified
//! by 1/(2h) = 5e3; tests/compliant_jacobian.rs measures the difference
//! between STEP and 4·STEP. Across a kink of an average (a zone born at
//! some passage start) the difference gives the mean of the one-sided
//! slopes. For the ideal wave both points of the ŵ2 and φm differences
//! are non-ideal, so both come from the passages (no mix of methods).
//!
//! Cost: 10 period averages (the centre is not needed), ~2.5–3.5 ms for a
//! non-ideal wave, ~25 µs for the ideal one.
use super::{period_average_counted, CompliantAveraged, Layer};
use crate::average::{period_average_jacobian, AvgVar};
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;

/// The step of the central differences, as a fraction of each variable's
/// scale.
pub const STEP: f64 = 1e-4;

/// The variables (columns of [`CompliantJacobian::d`]).
pub struct Var;
impl Var {
    pub const W_R: usize = 0;
    pub const OMEGA_R: usize = 1;
    pub const W1_HAT: usize = 2;
    pub const W2_HAT: usize = 3;
    pub const PHI_M: usize = 4;
}

/// The outputs (rows of [`CompliantJacobian::d`]).
pub struct Row;
impl Row {
    pub const F_RZ: usize = 0;
    pub const M_R: usize = 1;
    pub const P_T: usize = 2;
    pub const F_D1_COS: usize = 3;
    pub const F_D1_SIN: usize = 4;
    pub const F_D2_COS: usize = 5;
    pub const F_D2_SIN: usize = 6;
    pub const FRICTION_LOSS: usize = 7;
}

/// The averages with their partial derivatives, SI units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CompliantJacobian {
    pub value: CompliantAveraged,
    /// `d[row][var]`: ∂(F_Rz, M_R, p_t, F_d1_cos, F_d1_sin, F_d2_cos,
    /// F_d2_sin, friction loss)/∂(w_R, ω_R, ŵ1, ŵ2, φm), see [`Row`], [`Var`].
    pub d: [[f64; 5]; 8],
}

fn rows(a: &CompliantAveraged) -> [f64; 8] {
    let v = &a.avg;
    [
        v.f_rz,
        v.m_r,
        v.p_t,
        v.f_d1_cos,
        v.f_d1_sin,
        v.f_d2_cos,
        v.f_d2_sin,
        a.friction_loss,
    ]
}

/// The steps of each variable for the fraction `step` of its scale.
pub fn steps(p: &ContactParams, exc: &Sinusoidal, step: f64) -> [f64; 5] {
    let w_max = exc.w1_hat.max(exc.w2_hat);
    let v_hat = p.a * p.k() * exc.omega_s() * w_max;
    [
        step * w_max,
        step * v_hat / p.r_w,
        step * w_max,
        step * w_max,
        step,
    ]
}

/// [`period_average`](super::period_average) and its partials at w_R (m), ω_R (rad/s), with the
/// steps the fraction `step` of the scales (see the module; [`STEP`] by
/// default). Errors: those of [`period_average`](super::period_average) at any of the points.
pub fn period_average_partials(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    step: f64,
) -> Result<CompliantJacobian, PhysicsError> {
    period_average_partials_counted(p, layer, exc, w_r, omega_r, step, &mut None)
}

/// [`period_average_partials`], the field evaluations of its eleven
/// averages in `field_evaluations` as [`period_average_counted`] counts
/// them.
pub fn period_average_partials_counted(
    p: &ContactParams,
    layer: &Layer,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    step: f64,
    field_evaluations: &mut Option<u64>,
) -> Result<CompliantJacobian, PhysicsError> {
    let value = period_average_counted(p, layer, exc, w_r, omega_r, field_evaluations)?;
    let h = steps(p, exc, step);
    let mut d = [[0.0; 5]; 8];
    for (var, &hv) in h.iter().enumerate() {
        let mut at = |sign: f64| {
            let (mut e, mut w, mut om) = (*exc, w_r, omega_r);
            match var {
                Var::W_R => w += sign * hv,
                Var::OMEGA_R => om += sign * hv,
                Var::W1_HAT => e.w1_hat += sign * hv,
                Var::W2_HAT => e.w2_hat += sign * hv,
                _ => e.phi_m += sign * hv,
            }
            period_average_counted(p, layer, &e, w, om, field_evaluations).map(|a| rows(&a))
        };
        let (plus, minus) = (at(1.0)?, at(-1.0)?);
        for (row, (a, b)) in d.iter_mut().zip(plus.iter().zip(minus)) {
            row[var] = (a - b) / (2.0 * hv);
        }
    }
    let rigid = period_average_jacobian(p, exc, w_r, omega_r);
    let cols = [
        AvgVar::W_R,
        AvgVar::OMEGA_R,
        AvgVar::W1_HAT,
        AvgVar::W2_HAT,
        AvgVar::PHI_M,
    ];
    for (var, col) in cols.into_iter().enumerate() {
        d[Row::F_RZ][var] = rigid.d[0][col];
    }
    Ok(CompliantJacobian { value, d })
}
