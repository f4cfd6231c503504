//! Property-based tests (proptest) of the instantaneous contact: identities
//! that must hold for every input, whatever the case. The quadrature tests
//! (contact_quadrature.rs) check the values; these check the structure.
use proptest::prelude::*;
use usm_contact::physics::{contact::forces, evaluate, Contact, ContactParams, ModalMotion};

const P: ContactParams = ContactParams::TABLE_I;
/// Modal amplitudes up to 2 µm, velocities up to 2 µm · 2π · 45 kHz.
const W: f64 = 2e-6;
const V: f64 = 2e-6 * 2.0 * std::f64::consts::PI * 45e3;

fn motion() -> impl Strategy<Value = ModalMotion> {
    (-W..W, -W..W, -V..V, -V..V).prop_map(|(w1, w2, w1_dot, w2_dot)| ModalMotion {
        w1,
        w2,
        w1_dot,
        w2_dot,
    })
}

/// Force, torque and power scales of one evaluation (the absolute floors of
/// docs/contact-model.md §4).
fn scales(m: &ModalMotion, c: &Contact) -> (f64, f64, f64) {
    let force = 2.0 * P.n * P.cn_k * c.w_hat.max(1e-9);
    let torque = force * P.mu * P.r_w;
    let speed = c.v_h_hat + (m.w1_dot.hypot(m.w2_dot)) + 1e-6;
    (force, torque, force * speed)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn the_stator_loses_what_the_contact_takes(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64) {
        let c = evaluate(&P, &m, wr, om);
        let (_, _, power) = scales(&m, &c);
        let balance = c.f_d1 * m.w1_dot + c.f_d2 * m.w2_dot + c.p_n + c.p_t;
        prop_assert!(balance.abs() <= 1e-9 * power, "F_d·ẇ + p_n + p_t = {balance:e} (scale {power:e}), {c:?}");
    }

    #[test]
    fn friction_only_dissipates(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64) {
        let c = evaluate(&P, &m, wr, om);
        let (_, _, power) = scales(&m, &c);
        prop_assert!(c.p_t - c.m_r * om >= -1e-9 * power, "p_t - M_R ω_R = {:e}", c.p_t - c.m_r * om);
    }

    #[test]
    fn coulomb_bounds_the_torque(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64) {
        let c = evaluate(&P, &m, wr, om);
        let (force, torque, _) = scales(&m, &c);
        prop_assert!(c.f_rz >= -1e-12 * force);
        prop_assert!((0.0..=std::f64::consts::PI).contains(&c.kx0));
        prop_assert!(c.m_r.abs() <= P.mu * c.f_rz * P.r_w + 1e-12 * torque, "|M_R| = {} > μ F_Rz R_w = {}", c.m_r.abs(), P.mu * c.f_rz * P.r_w);
        prop_assert!(c.n_stick <= 2);
    }

    #[test]
    fn mirroring_the_stator_mirrors_the_rotor(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64) {
        // x̂ → −x̂ turns the sine mode over (w1 → −w1) and the direction of travel.
        let c = evaluate(&P, &m, wr, om);
        let mm = ModalMotion { w1: -m.w1, w1_dot: -m.w1_dot, ..m };
        let r = evaluate(&P, &mm, wr, -om);
        let (force, torque, power) = scales(&m, &c);
        prop_assert!((r.f_rz - c.f_rz).abs() <= 1e-9 * force);
        prop_assert!((r.m_r + c.m_r).abs() <= 1e-9 * torque, "M_R {} vs mirrored {}", c.m_r, r.m_r);
        prop_assert!((r.p_t - c.p_t).abs() <= 1e-9 * power);
        prop_assert!((r.f_d1 + c.f_d1).abs() <= 1e-9 * force && (r.f_d2 - c.f_d2).abs() <= 1e-9 * force);
    }

    #[test]
    fn the_axial_force_depends_on_the_amplitude_only(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64, turn in 0.0..6.3f64) {
        // F_Rz (9) sees ŵ and w_R, not the wave's position or its velocity.
        let c = evaluate(&P, &m, wr, om);
        let (s, co) = turn.sin_cos();
        let turned = ModalMotion { w1: m.w1 * co - m.w2 * s, w2: m.w1 * s + m.w2 * co, w1_dot: 0.3 * m.w2_dot, w2_dot: -m.w1_dot };
        let r = evaluate(&P, &turned, wr, 0.5 * om);
        let (force, _, _) = scales(&m, &c);
        prop_assert!((r.f_rz - c.f_rz).abs() <= 1e-9 * force, "F_Rz {} vs {}", c.f_rz, r.f_rz);
    }

    #[test]
    fn the_solvers_forces_are_the_full_evaluations(m in motion(), wr in -2.5e-6..2.5e-6f64, om in -10.0..10.0f64) {
        let c = evaluate(&P, &m, wr, om);
        let (f_rz, m_r) = forces(&P, &m, wr, om);
        prop_assert_eq!((f_rz.to_bits(), m_r.to_bits()), (c.f_rz.to_bits(), c.m_r.to_bits()));
    }
}
