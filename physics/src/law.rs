//! The contact law as a choice (docs/contact-model.md §11.8): the
//! paper's tangentially rigid layer or the compliant layer of
//! [`crate::compliant`], behind one function per use, each returning the
//! same structure for both laws. An FMU passes its `contact_law` parameter
//! here and does no physics of its own.
//!
//! For the rigid law every function returns the rigid computation's own
//! results, bit for bit (the friction loss and the stick fraction added
//! beside them): choosing the law costs the rigid law nothing.
use crate::average::{period_average_jacobian, period_average_report, AveragedJacobian, AvgVar};
use crate::compliant::jacobian::{period_average_partials_counted, Row, Var, STEP};
use crate::compliant::{self, CompliantAveraged, CompliantContact, Layer};
use crate::excitation::Sinusoidal;
use crate::params::ContactParams;
use crate::PhysicsError;

/// A contact law.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Law {
    /// The paper's layer, tangentially rigid: τ = μp sgn(v_h − v_R) (7).
    Rigid,
    /// The tangentially compliant layer with stick zones (§11).
    Compliant(Layer),
}

/// Work units of the contact's averages, for a solver's budget on what a
/// step costs (`usm_solver`'s `Rhs::work`): counted, never timed, so that a
/// budget on them is reproducible. One unit is one contact evaluation of
/// the rigid average's quadrature (its [`AverageReport::evaluations`](crate::average::AverageReport),
/// at most about 0.21 µs each in release over 3 000 random periods, kinks
/// and singular sites included); a node of its Jacobian (the partials
/// ride along) is [`JACOBIAN_NODE_UNITS`] (≤ 0.42 µs); the compliant law's
/// passages are charged by their field evaluations,
/// [`COMPLIANT_FIELD_EVALUATIONS_PER_UNIT`] to a unit (≤ 0.061 µs each over
/// 300 random periods and layers; 1 200–1 800 an average), the ideal
/// wave's closed form [`COMPLIANT_IDEAL_UNITS`] (≤ 1.6 µs).
pub const JACOBIAN_NODE_UNITS: u64 = 2;
/// See [`JACOBIAN_NODE_UNITS`].
pub const COMPLIANT_FIELD_EVALUATIONS_PER_UNIT: u64 = 4;
/// See [`JACOBIAN_NODE_UNITS`].
pub const COMPLIANT_IDEAL_UNITS: u64 = 8;

/// Carrier-period averages under `law`, w_R (m) and ω_R (rad/s) held. The
/// rigid law: [`crate::average::period_average`] as it is, its friction loss
/// ⟨p_t⟩ − ⟨M_R⟩ω_R (a rigid layer stores no energy, so the whole
/// difference is lost in sliding) and stick fraction 0 (it slides
/// everywhere in contact but at isolated points). The compliant law:
/// [`compliant::period_average`], with its errors.
pub fn period_average_with(
    law: &Law,
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantAveraged, PhysicsError> {
    period_average_counted(law, p, exc, w_r, omega_r).0
}

/// [`period_average_with`] (the same values, bit for bit) and its work
/// units ([`JACOBIAN_NODE_UNITS`]).
pub fn period_average_counted(
    law: &Law,
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> (Result<CompliantAveraged, PhysicsError>, u64) {
    match law {
        Law::Rigid => {
            let r = period_average_report(p, exc, w_r, omega_r);
            let avg = r.avg;
            let a = CompliantAveraged {
                avg,
                friction_loss: avg.p_t - avg.m_r * omega_r,
                stick_fraction: 0.0,
            };
            (Ok(a), r.evaluations as u64)
        }
        Law::Compliant(layer) => {
            let mut n = None;
            let a = compliant::period_average_counted(p, layer, exc, w_r, omega_r, &mut n);
            (a, compliant_units(n))
        }
    }
}

/// The work units of the compliant law's averages from their passages'
/// field evaluations (`None`: the ideal wave's closed form).
fn compliant_units(field_evaluations: Option<u64>) -> u64 {
    field_evaluations.map_or(COMPLIANT_IDEAL_UNITS, |n| {
        n.div_ceil(COMPLIANT_FIELD_EVALUATIONS_PER_UNIT)
    })
}

/// The compliant law's instantaneous outputs at the carrier phase θ (rad):
/// [`compliant::evaluate`]. (The rigid law's are [`crate::contact::evaluate`],
/// which also takes modal motion without a carrier.)
pub fn compliant_evaluate(
    layer: &Layer,
    p: &ContactParams,
    exc: &Sinusoidal,
    theta: f64,
    w_r: f64,
    omega_r: f64,
) -> Result<CompliantContact, PhysicsError> {
    compliant::evaluate(p, layer, exc, theta, w_r, omega_r)
}

/// The partial derivatives of the eight averages of [`crate::Averaged`]
/// (rows in its field order) in the rigid law's layout ([`AvgVar`]:
/// w_R, ω_R, ŵ1, ŵ2, φm, f_s). The rigid law: [`period_average_jacobian`]
/// as it is. The compliant law: [`period_average_partials`](crate::compliant::jacobian::period_average_partials) (central
/// differences, [`STEP`]) for w_R, ω_R, ŵ1, ŵ2, φm; the rows of F_Rz and
/// p_n, which depend on the pressure alone, the rigid law's (exact); and
/// the f_s column exactly from the law's similarity in the carrier phase:
/// in θ = ω_s t the stick rate dy/dθ = K (v_h − v_R)/ω_s depends on ω_s
/// only through ω_R/ω_s (v_h ∝ ω_s), so the forces are functions g(ω_R/ω_s)
/// and the powers ω_s·g(ω_R/ω_s): ∂F/∂f_s = −(ω_R/f_s) ∂F/∂ω_R and
/// ∂P/∂f_s = (P − ω_R ∂P/∂ω_R)/f_s.
pub fn period_average_jacobian_with(
    law: &Law,
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> Result<AveragedJacobian, PhysicsError> {
    period_average_jacobian_counted(law, p, exc, w_r, omega_r).0
}

/// [`period_average_jacobian_with`] (the same values, bit for bit) and its
/// work units: the rigid Jacobian's nodes at [`JACOBIAN_NODE_UNITS`] each,
/// and for the compliant law its ten averages as well.
pub fn period_average_jacobian_counted(
    law: &Law,
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
) -> (Result<AveragedJacobian, PhysicsError>, u64) {
    let rigid = period_average_jacobian(p, exc, w_r, omega_r);
    let rigid_units = JACOBIAN_NODE_UNITS * rigid.evaluations as u64;
    let Law::Compliant(layer) = law else {
        return (Ok(rigid), rigid_units);
    };
    let mut n = None;
    let j = compliant_jacobian(layer, p, exc, w_r, omega_r, rigid, &mut n);
    // the partials' own rigid Jacobian beside this one
    (j, 2 * rigid_units + compliant_units(n))
}

/// The compliant averages [`period_average_partials`](crate::compliant::jacobian::period_average_partials) takes beside the
/// value: a central difference in each of its five variables.
const COMPLIANT_DIFFERENCES: usize = 10;

/// The compliant law's Jacobian of [`period_average_jacobian_with`] from
/// the rigid law's (`rigid`, at the same point), the field evaluations of
/// its averages added to `field_evaluations`.
#[allow(clippy::too_many_arguments)]
fn compliant_jacobian(
    layer: &Layer,
    p: &ContactParams,
    exc: &Sinusoidal,
    w_r: f64,
    omega_r: f64,
    rigid: AveragedJacobian,
    field_evaluations: &mut Option<u64>,
) -> Result<AveragedJacobian, PhysicsError> {
    let cj = period_average_partials_counted(p, layer, exc, w_r, omega_r, STEP, field_evaluations)?;
    let v = &cj.value.avg;
    // (row of AveragedJacobian, row of CompliantJacobian, value, a power?)
    let rows = [
        (1, Row::M_R, v.m_r, false),
        (2, Row::P_T, v.p_t, true),
        (4, Row::F_D1_COS, v.f_d1_cos, false),
        (5, Row::F_D1_SIN, v.f_d1_sin, false),
        (6, Row::F_D2_COS, v.f_d2_cos, false),
        (7, Row::F_D2_SIN, v.f_d2_sin, false),
    ];
    let cols = [
        (AvgVar::W_R, Var::W_R),
        (AvgVar::OMEGA_R, Var::OMEGA_R),
        (AvgVar::W1_HAT, Var::W1_HAT),
        (AvgVar::W2_HAT, Var::W2_HAT),
        (AvgVar::PHI_M, Var::PHI_M),
    ];
    let mut d = rigid.d;
    for (to, from, value, power) in rows {
        for (c_to, c_from) in cols {
            d[to][c_to] = cj.d[from][c_from];
        }
        let d_omega = cj.d[from][Var::OMEGA_R];
        let own = if power { value } else { 0.0 };
        d[to][AvgVar::F_S] = (own - omega_r * d_omega) / exc.f_s;
    }
    Ok(AveragedJacobian {
        avg: *v,
        d,
        // 10 compliant averages (the differences) and one rigid Jacobian.
        evaluations: COMPLIANT_DIFFERENCES + rigid.evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::average::period_average;

    fn rated(phi_m: f64, w2: f64) -> (ContactParams, Sinusoidal) {
        let exc = Sinusoidal {
            w1_hat: 0.98e-6,
            w2_hat: w2,
            phi_m,
            f_s: 45e3,
        };
        (ContactParams::TABLE_I, exc)
    }

    /// The counted twins give the same values to the bit and the work the
    /// quadratures did: the rigid average's nodes (its report's), its
    /// Jacobian's at 2 each, the compliant passages' field evaluations.
    #[test]
    fn the_counted_twins_count_what_the_quadratures_did() {
        let (p, exc) = rated(-1.0, 0.7e-6);
        let (a, units) = period_average_counted(&Law::Rigid, &p, &exc, 0.2e-6, 2.0);
        let report = period_average_report(&p, &exc, 0.2e-6, 2.0);
        assert_eq!(a.unwrap().avg, report.avg);
        assert_eq!(units, report.evaluations as u64);
        assert!(units > 12, "{units}");
        let (j, ju) = period_average_jacobian_counted(&Law::Rigid, &p, &exc, 0.2e-6, 2.0);
        assert_eq!(ju, 2 * j.unwrap().evaluations as u64);
        let law = Law::Compliant(Layer { ct_k: 2.685e6 });
        let (c, cu) = period_average_counted(&law, &p, &exc, 0.2e-6, 2.0);
        assert_eq!(
            c.unwrap(),
            period_average_with(&law, &p, &exc, 0.2e-6, 2.0).unwrap()
        );
        // some 1 200-1 800 field evaluations, 4 a unit
        assert!((200..1_000).contains(&cu), "{cu}");
        let (_, cju) = period_average_jacobian_counted(&law, &p, &exc, 0.2e-6, 2.0);
        assert!(cju > 10 * cu / 2, "eleven averages: {cju} against {cu}");
        let ideal = Sinusoidal {
            w2_hat: exc.w1_hat,
            phi_m: -std::f64::consts::FRAC_PI_2,
            ..exc
        };
        let (_, iu) = period_average_counted(&law, &p, &ideal, 0.2e-6, 2.0);
        assert_eq!(iu, COMPLIANT_IDEAL_UNITS);
    }

    #[test]
    fn the_rigid_law_is_the_rigid_average_bit_for_bit() {
        let (p, exc) = rated(-1.0, 0.7e-6);
        let a = period_average_with(&Law::Rigid, &p, &exc, 0.2e-6, 2.0).unwrap();
        assert_eq!(a.avg, period_average(&p, &exc, 0.2e-6, 2.0));
        assert_eq!(a.friction_loss, a.avg.p_t - a.avg.m_r * 2.0);
        assert_eq!(a.stick_fraction, 0.0);
        let j = period_average_jacobian_with(&Law::Rigid, &p, &exc, 0.2e-6, 2.0).unwrap();
        assert_eq!(j, period_average_jacobian(&p, &exc, 0.2e-6, 2.0));
    }

    /// The f_s column from the similarity against a central difference in
    /// f_s of the compliant average itself, for the ideal wave and a
    /// non-ideal one.
    #[test]
    fn the_f_s_column_is_the_difference_in_f_s() {
        let layer = Layer { ct_k: 0.3 * 8.95e6 };
        let law = Law::Compliant(layer);
        for (phi_m, w2, w_r, om) in [
            (-std::f64::consts::FRAC_PI_2, 0.98e-6, 0.3e-6, 2.0),
            (-1.0, 0.7e-6, 0.2e-6, 1.5),
        ] {
            let (p, exc) = rated(phi_m, w2);
            let j = period_average_jacobian_with(&law, &p, &exc, w_r, om).unwrap();
            let h = 1e-4 * exc.f_s;
            let at = |f_s: f64| {
                let e = Sinusoidal { f_s, ..exc };
                let a = period_average_with(&law, &p, &e, w_r, om).unwrap().avg;
                [a.m_r, a.p_t, a.f_d1_cos, a.f_d1_sin, a.f_d2_cos, a.f_d2_sin]
            };
            let (plus, minus) = (at(exc.f_s + h), at(exc.f_s - h));
            // Scales: μ F_Rz R_w for the torque, μ F_Rz v̂_h for the power,
            // μ F_Rz a k for the modal forces, each per f_s.
            let f_rz = j.avg.f_rz;
            let v_hat = p.a * p.k() * exc.omega_s() * exc.w1_hat;
            let scales = [
                p.r_w,
                v_hat,
                p.a * p.k(),
                p.a * p.k(),
                p.a * p.k(),
                p.a * p.k(),
            ]
            .map(|s| p.mu * f_rz * s / exc.f_s);
            for (k, row) in [1, 2, 4, 5, 6, 7].into_iter().enumerate() {
                let fd = (plus[k] - minus[k]) / (2.0 * h);
                let err = (j.d[row][AvgVar::F_S] - fd).abs() / scales[k];
                assert!(
                    err < 1e-5,
                    "row {row}: {} against {fd}, {err:e}",
                    j.d[row][AvgVar::F_S]
                );
            }
        }
    }
}
