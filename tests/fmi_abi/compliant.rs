//! The compliant contact layer (contact_law = 2, docs/contact-model.md §11) through the C
//! ABI: the outputs are the physics crate's functions bit for bit (the
//! averaged mode in Co-Simulation, the ideal wave's instantaneous field in
//! Model Exchange), the combinations it refuses answer fmi2Error naming
//! the parameters, and its directional derivatives match differences.
use crate::directional::{check, directional, Known, UNKNOWNS};
use crate::harness::*;
use fmi_sys::fmi2::{fmi2FMUstate, fmi2Type};
use std::f64::consts::FRAC_PI_2;
use usm_contact::model::vars::Var;
use usm_contact::physics::compliant::Layer;
use usm_contact::physics::law::{compliant_evaluate, period_average_with, Law};
use usm_contact::physics::{ContactParams, Sinusoidal};

const CONTACT_LAW: u32 = Var::contact_law as u32;
const CT_K: u32 = Var::cT_k as u32;
const P_FRIC: u32 = Var::P_fric as u32;
const STICK: u32 = Var::stick_fraction as u32;
const THETA: u32 = Var::theta as u32;
const ENVELOPE: [u32; 4] = [
    Var::F_d1_sin as u32,
    Var::F_d1_cos as u32,
    Var::F_d2_sin as u32,
    Var::F_d2_cos as u32,
];

/// An instance with contact_law = 2, `cT_k`, contact_mode `mode` and the
/// inputs `set`, initialised (ME: in Continuous-Time Mode).
fn compliant(kind: fmi2Type, mode: i32, ct_k: f64, set: &[(u32, f64)]) -> Inst {
    let i = Inst::new(kind, "compliant");
    i.ok(i.set_integer(CONTACT_LAW, 2), "contact_law");
    i.ok(i.set_integer(CONTACT_MODE, mode), "contact_mode");
    i.ok(i.set_real(CT_K, ct_k), "cT_k");
    for &(vr, v) in set {
        i.ok(i.set_real(vr, v), "fmi2SetReal");
    }
    i.initialize(None);
    if kind == ME {
        i.event_iteration_to_ct();
    }
    i
}

/// The instance's contact parameters, layer and excitation, read back.
fn physics_of(i: &Inst) -> (ContactParams, Layer, Sinusoidal) {
    let r = i.reals(&[
        N, A, CN_K, R_W, MU, V_LOCK, CT_K, W1_HAT, W2_HAT, PHI_M, F_S,
    ]);
    let p = ContactParams {
        n: r[0],
        a: r[1],
        cn_k: r[2],
        r_w: r[3],
        mu: r[4],
        v_lock: r[5],
    };
    let exc = Sinusoidal {
        w1_hat: r[7],
        w2_hat: r[8],
        phi_m: r[9],
        f_s: r[10],
    };
    (p, Layer { ct_k: r[6] }, exc)
}

#[test]
fn averaged_outputs_are_the_physics_averages_bit_for_bit() {
    // A non-ideal wave under load, some steps into the start-up.
    let set = [
        (PHI_M, (-60.0f64).to_radians()),
        (W2_HAT, 0.8e-6),
        (M_L, 0.3),
    ];
    let i = compliant(CS, 2, 0.3 * 8.95e6, &set);
    i.steps(0.0, 2e-3, 5);
    let (p, layer, exc) = physics_of(&i);
    let [w_r, omega_r, theta] = i.reals(&[W_R, OMEGA_R, THETA])[..] else {
        unreachable!()
    };
    let a = period_average_with(&Law::Compliant(layer), &p, &exc, w_r, omega_r).unwrap();
    let (s, c) = theta.sin_cos();
    let env = a.avg.envelope(exc.phi_m);
    let want = [
        a.avg.m_r,
        a.avg.f_rz,
        a.avg.p_t,
        a.avg.p_n,
        a.friction_loss,
        a.stick_fraction,
        a.avg.f_d1_cos * c + a.avg.f_d1_sin * s,
        a.avg.f_d2_cos * c + a.avg.f_d2_sin * s,
        env.f_d1_sin,
        env.f_d1_cos,
        env.f_d2_sin,
        env.f_d2_cos,
    ];
    let mut vrs = vec![MR_OUT, F_RZ, P_T, P_N, P_FRIC, STICK, F_D1, F_D2];
    vrs.extend(ENVELOPE);
    let got = i.reals(&vrs);
    for ((vr, g), w) in vrs.iter().zip(&got).zip(want) {
        assert_eq!(
            g.to_bits(),
            w.to_bits(),
            "{}: {g:e} against {w:e}",
            name(*vr)
        );
    }
    assert!(a.stick_fraction > 0.05 && a.friction_loss > 0.0, "{a:?}");
    // The energy balance of the periodic field, ⟨p_t⟩ = ⟨M_R⟩ω_R + ⟨loss⟩,
    // the loss integrated on its own: within the 1e-3 (docs/contact-model.md
    // §11.4) of μ F_Rz v̂_h.
    let pm = i.real(P_M);
    let v_hat = p.a * p.k() * exc.omega_s() * exc.w1_hat.max(exc.w2_hat);
    let tol = 1e-3 * p.mu * got[1] * v_hat;
    let gap = got[2] - pm - got[4];
    println!(
        "p_t {:e}, P_m {pm:e}, P_fric {:e}: gap {:.3} of the tolerance",
        got[2],
        got[4],
        gap / tol
    );
    assert!(gap.abs() <= tol, "{gap:e} against {tol:e}");
}

#[test]
fn instantaneous_ideal_wave_outputs_are_the_physics_field_bit_for_bit() {
    let i = compliant(ME, 1, 8.95e6, &[(PHI_M, -FRAC_PI_2)]);
    let (p, layer, exc) = physics_of(&i);
    let (_, mut x) = i.get_states();
    for (om, th) in [(0.0, 0.3), (2.0, 1.9), (4.5, -2.2)] {
        x[2] = om;
        x[3] = th;
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        let c = compliant_evaluate(&layer, &p, &exc, th, x[0], om).unwrap();
        let want = [
            c.m_r,
            c.f_rz,
            c.p_t,
            c.p_n,
            c.f_d1,
            c.f_d2,
            c.kx0,
            c.friction_loss,
            c.stick_fraction,
        ];
        let vrs = [MR_OUT, F_RZ, P_T, P_N, F_D1, F_D2, KX_0, P_FRIC, STICK];
        for ((vr, g), w) in vrs.iter().zip(i.reals(&vrs)).zip(want) {
            assert_eq!(
                g.to_bits(),
                w.to_bits(),
                "{} at {om}: {g:e} against {w:e}",
                name(*vr)
            );
        }
        let (s, dx) = i.get_derivatives();
        i.ok(s, "fmi2GetDerivatives");
        let j = i.real(J);
        assert_eq!(dx[2], c.m_r / j, "der(omega_R) = M_R/J with M_L = 0");
        // The ideal wave's field is steady in the wave frame: the forces
        // are its averages and the modal forces exactly their fundamentals
        // at θ (what the directional derivatives rest on).
        let a = period_average_with(&Law::Compliant(layer), &p, &exc, x[0], om).unwrap();
        let (s, co) = th.sin_cos();
        let f_d1 = a.avg.f_d1_cos * co + a.avg.f_d1_sin * s;
        let scale = p.mu * c.f_rz * p.a * p.k() + c.f_rz * 1e-3;
        assert!((c.m_r - a.avg.m_r).abs() <= 1e-9 * p.mu * c.f_rz * p.r_w);
        assert!((c.f_d1 - f_d1).abs() <= 1e-9 * scale, "{} {f_d1}", c.f_d1);
    }
}

#[test]
fn the_compliant_law_refuses_modal_inputs_at_initialisation() {
    let i = Inst::with_logging(CS, "compliant-modal", true);
    i.ok(i.set_integer(CONTACT_LAW, 2), "contact_law");
    i.ok(i.set_integer(EXCITATION, 2), "excitation");
    i.ok(i.setup_experiment(None, 0.0, None), "setup");
    i.ok(i.enter_init(), "enter");
    i.expect_error(
        i.exit_init(),
        "fmi2ExitInitializationMode",
        &["contact_law", "excitation"],
    );
}

#[test]
fn the_instantaneous_compliant_law_refuses_a_non_ideal_wave() {
    // At initialisation ...
    let i = Inst::with_logging(ME, "compliant-nonideal", true);
    i.ok(i.set_integer(CONTACT_LAW, 2), "contact_law");
    i.ok(i.set_real(PHI_M, -1.0), "phi_m");
    i.ok(i.setup_experiment(None, 0.0, None), "setup");
    i.ok(i.enter_init(), "enter");
    i.expect_error(
        i.exit_init(),
        "fmi2ExitInitializationMode",
        &["contact_law", "contact_mode", "phi_m"],
    );
    // ... and when the inputs leave the ideal wave later (Co-Simulation).
    let i = Inst::with_logging(CS, "compliant-later", true);
    i.ok(i.set_integer(CONTACT_LAW, 2), "contact_law");
    i.initialize(None);
    i.steps(0.0, 1e-4, 2);
    i.ok(i.set_real(W2_HAT, 0.5e-6), "w2_hat");
    i.expect_error(
        i.do_step(2e-4, 1e-4),
        "fmi2DoStep",
        &["contact_law", "w2_hat"],
    );
    // In Model Exchange the evaluation says it.
    let i = compliant(ME, 1, 8.95e6, &[]);
    i.clear_logs();
    i.ok(i.set_real(W1_HAT, 0.5e-6), "w1_hat");
    let (s, _) = i.get_derivatives();
    i.expect_error(s, "fmi2GetDerivatives", &["contact_law", "contact_mode"]);
}

#[test]
fn the_rigid_law_answers_p_fric_and_stick_fraction() {
    let i = Inst::new(ME, "rigid-fric");
    i.ok(i.set_real(PHI_M, -1.0), "phi_m");
    i.initialize(None);
    i.event_iteration_to_ct();
    let (_, mut x) = i.get_states();
    x[2] = 2.0;
    i.ok(i.set_states(&x), "fmi2SetContinuousStates");
    let [p_t, m_r, fric, stick] = i.reals(&[P_T, MR_OUT, P_FRIC, STICK])[..] else {
        unreachable!()
    };
    assert_eq!(fric, p_t - m_r * 2.0);
    assert!(fric > 0.0);
    assert_eq!(stick, 0.0);
}

/// The state derivatives and outputs along w_R, ω_R, θ, F_N, M_L, f_s
/// (and ŵ1, ŵ2, φm in the averaged mode) against differences of the FMU's
/// own evaluations. The law's partials are central differences of its
/// averages (`physics::compliant::jacobian`, step 1e-4 of each scale) and
/// this test's are Richardson differences at other steps: the two agree to
/// about 1e-5 of a row's scale.
#[test]
fn compliant_directional_derivatives_match_differences() {
    let knowns = |averaged: bool| {
        let mut k = vec![
            (Known::State(0), 1e-10),
            (Known::State(1), 1e-5),
            (Known::State(2), 1e-4),
            (Known::State(3), 1e-4),
            (Known::Input(F_N), 1e-2),
            (Known::Input(M_L), 1e-4),
            (Known::Input(F_S), 1.0),
        ];
        if averaged {
            k.extend([
                (Known::Input(W1_HAT), 1e-10),
                (Known::Input(W2_HAT), 1e-10),
                (Known::Input(PHI_M), 1e-4),
            ]);
        }
        k
    };
    for (mode, phi_m, om) in [(2, -1.0, 2.0), (2, -FRAC_PI_2, 1.0), (1, -FRAC_PI_2, 3.0)] {
        let i = compliant(ME, mode, 0.3 * 8.95e6, &[(PHI_M, phi_m)]);
        let (_, mut x) = i.get_states();
        x[2] = om;
        x[3] = 0.7;
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        let case = format!("contact_mode {mode}, phi_m {phi_m}, omega_R {om}");
        check(&i, &knowns(mode == 2), 1e-4, 1e-9, &case);
    }
    // Instantaneous: a direction that leaves the ideal wave is refused.
    let i = compliant(ME, 1, 0.3 * 8.95e6, &[]);
    let (s, _) = directional(&i, &UNKNOWNS, &[PHI_M], &[1.0]);
    i.expect_error(s, "fmi2GetDirectionalDerivative", &["contact_law", "phi_m"]);
}

/// Before initialisation ends any combination may be on its way: the
/// parameters stay readable and an FMU state holding a refused one restores
/// (only an evaluation or the end of the initialisation refuses it).
#[test]
fn a_refused_combination_on_its_way_stays_readable_and_restorable() {
    let i = Inst::new(CS, "compliant-on-its-way");
    i.ok(i.set_integer(CONTACT_LAW, 2), "contact_law");
    i.ok(i.set_real(PHI_M, -1.0), "phi_m");
    i.ok(i.setup_experiment(None, 0.0, None), "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    assert_eq!(i.reals(&[CT_K, PHI_M]), vec![2.685e6, -1.0]);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    i.ok(i.get_state(&mut s), "fmi2GetFMUstate");
    i.ok(i.set_state(s), "fmi2SetFMUstate");
    i.ok(i.set_integer(CONTACT_MODE, 2), "contact_mode");
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    i.ok(i.free_state(&mut s), "fmi2FreeFMUstate");
    i.steps(0.0, 1e-3, 2);
}
