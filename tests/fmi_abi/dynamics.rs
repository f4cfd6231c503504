//! Model Exchange (explicit RK4 written here) and Co-Simulation runs at the
//! rated point: direction of rotation, ME against CS, independence of the
//! communication step.
use crate::harness::*;
use std::f64::consts::FRAC_PI_2;

pub const T_END: f64 = 5e-3;
pub const TOL: f64 = 1e-6;

/// A CS instance at the rated point with `phi_m`, initialised.
pub fn cs_at(prefix: &str, phi_m: f64, f_n: f64, tol: f64) -> Inst {
    let i = Inst::new(CS, prefix);
    i.ok(i.set_reals(&[PHI_M, F_N], &[phi_m, f_n]), "phi_m, F_N");
    i.initialize(Some(tol));
    i
}

/// CS run from rest to `t_end` in steps of `h`: (instance, values of RECORDED at the end).
pub fn cs_run(prefix: &str, phi_m: f64, f_n: f64, t_end: f64, h: f64) -> (Inst, Vec<f64>) {
    let i = cs_at(prefix, phi_m, f_n, TOL);
    let n = (t_end / h).round() as usize;
    i.steps(0.0, h, n);
    let v = i.reals(&RECORDED);
    (i, v)
}

/// Explicit RK4 through the ME interface, with `n` steps of `h`, an event
/// iteration at the start and one half way; returns the end states.
pub fn me_rk4(i: &Inst, h: f64, n: usize) -> [f64; NX] {
    i.event_iteration_to_ct();
    let (s, mut x) = i.get_states();
    i.ok(s, "fmi2GetContinuousStates");
    let f = |t: f64, x: &[f64; NX]| -> [f64; NX] {
        i.ok(i.set_time(t), "fmi2SetTime");
        i.ok(i.set_states(x), "fmi2SetContinuousStates");
        let (s, d) = i.get_derivatives();
        i.ok(s, "fmi2GetDerivatives");
        d
    };
    let axpy = |x: &[f64; NX], a: f64, k: &[f64; NX]| std::array::from_fn(|j| x[j] + a * k[j]);
    let mut t = 0.0;
    for step in 0..n {
        let k1 = f(t, &x);
        let k2 = f(t + h / 2.0, &axpy(&x, h / 2.0, &k1));
        let k3 = f(t + h / 2.0, &axpy(&x, h / 2.0, &k2));
        let k4 = f(t + h, &axpy(&x, h, &k3));
        for j in 0..NX {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        t = (step + 1) as f64 * h;
        i.ok(i.set_time(t), "fmi2SetTime");
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        let (s, enter, term) = i.completed_integrator_step();
        i.ok(s, "fmi2CompletedIntegratorStep");
        assert!(!term, "terminateSimulation");
        if enter || step == n / 2 {
            i.ok(i.enter_event_mode(), "fmi2EnterEventMode");
            i.event_iteration_to_ct();
        }
    }
    x
}

pub fn me_at(prefix: &str, phi_m: f64, f_n: f64) -> Inst {
    let i = Inst::new(ME, prefix);
    i.ok(i.set_reals(&[PHI_M, F_N], &[phi_m, f_n]), "phi_m, F_N");
    i.initialize(None);
    i
}

#[test]
fn co_simulation_turns_the_rotor_in_the_papers_directions() {
    // phi_m = -90 deg: positive; +90 deg: negative (d_sp = -1).
    for (phi_m, sign) in [(-FRAC_PI_2, 1.0), (FRAC_PI_2, -1.0)] {
        let i = cs_at("cs-dir", phi_m, 400.0, TOL);
        // Equilibrium start: F_Rz = F_N, w_R_dot = 0, omega_R = 0.
        let f_rz = i.real(F_RZ);
        assert!(
            (f_rz - 400.0).abs() < 1e-6 * 400.0,
            "F_Rz = {f_rz} at the axial equilibrium"
        );
        assert_eq!(i.real(W_R_DOT), 0.0);
        assert_eq!(i.real(OMEGA_R), 0.0);
        let w_r = i.real(W_R);
        assert!(
            w_r.abs() < 0.98e-6 && w_r != 0.0,
            "w_R = {w_r} within the wave amplitude"
        );
        assert_eq!(i.real(D_SP), sign, "d_sp at phi_m = {phi_m} (+90 deg: -1)");
        assert!(
            i.real(MR_OUT) * sign > 0.0,
            "driving torque M_R = {} at rest",
            i.real(MR_OUT)
        );
        let t = i.steps(0.0, 5e-4, 10);
        assert!((t - T_END).abs() < 1e-15);
        let omega = i.real(OMEGA_R);
        assert!(
            omega * sign > 0.5,
            "omega_R = {omega} rad/s after 5 ms at phi_m = {phi_m}"
        );
        assert!(
            omega.abs() < 100.0,
            "omega_R = {omega}: bounded by the crest speed"
        );
        assert_eq!(i.real(SPEED_RPM), omega * 30.0 / std::f64::consts::PI);
        // Still at the axial equilibrium (ideal wave): F_Rz = F_N.
        let f_rz = i.real(F_RZ);
        assert!(
            (f_rz - 400.0).abs() < 1e-3 * 400.0,
            "F_Rz = {f_rz} after 5 ms"
        );
    }
}

#[test]
fn model_exchange_rk4_agrees_with_co_simulation() {
    for (phi_m, sign) in [(-FRAC_PI_2, 1.0), (FRAC_PI_2, -1.0)] {
        let me = me_at("me-rk4", phi_m, 400.0);
        let h = 1e-6;
        let x = me_rk4(&me, h, (T_END / h).round() as usize);
        assert!((me.real(TIME) - T_END).abs() < 1e-12);
        assert_eq!(
            me.real(OMEGA_R).to_bits(),
            x[2].to_bits(),
            "GetReal(omega_R) is the state set"
        );
        let (s, d) = me.get_derivatives();
        me.ok(s, "fmi2GetDerivatives");
        assert_eq!(me.real(DER_OMEGA_R).to_bits(), d[2].to_bits());
        assert_eq!(me.real(DER_W_R).to_bits(), d[0].to_bits());
        assert!(
            x[2] * sign > 0.5,
            "ME omega_R = {} at phi_m = {phi_m}",
            x[2]
        );

        let (_cs, v) = cs_run("cs-vs-me", phi_m, 400.0, T_END, 5e-4);
        let omega_cs = v[3];
        let rel = (x[2] - omega_cs).abs() / omega_cs.abs();
        assert!(
            rel < 0.01,
            "omega_R at 5 ms: ME {} vs CS {omega_cs} ({:.3} %)",
            x[2],
            rel * 100.0
        );
        // Axial position too (ideal wave: the rotor stays at its equilibrium).
        let dw = (x[0] - v[1]).abs();
        assert!(
            dw < 0.01 * v[1].abs() + 1e-9,
            "w_R: ME {} vs CS {}",
            x[0],
            v[1]
        );
    }
}

#[test]
fn model_exchange_nominals_and_initial_states() {
    let i = me_at("me-nominals", -FRAC_PI_2, 400.0);
    let mut nom = [0.0; NX];
    let s = unsafe { (api().fmi2GetNominalsOfContinuousStates)(i.c, nom.as_mut_ptr(), NX) };
    i.ok(s, "fmi2GetNominalsOfContinuousStates");
    assert_eq!(
        nom,
        [1e-6, 0.06, 1.0, std::f64::consts::TAU],
        "the nominals of modelDescription.xml"
    );
    let (s, x) = i.get_states();
    i.ok(s, "fmi2GetContinuousStates");
    assert_eq!(x[0], i.real(W_R));
    assert_eq!(x[1], 0.0);
    assert_eq!(x[2], 0.0);
    // The same equilibrium in ME and CS.
    let c = cs_at("cs-nominals", -FRAC_PI_2, 400.0, TOL);
    assert_eq!(c.real(W_R).to_bits(), x[0].to_bits());
}

/// CS run with the Real variables `set` before initialisation.
fn cs_run_with(prefix: &str, set: &[(u32, f64)], t_end: f64, h: f64) -> Vec<f64> {
    let i = Inst::new(CS, prefix);
    for &(vr, x) in set {
        i.ok(i.set_real(vr, x), name(vr));
    }
    i.initialize(Some(TOL));
    let t = i.steps(0.0, h, (t_end / h).round() as usize);
    assert!((t - t_end).abs() < 1e-12, "t = {t}");
    i.reals(&RECORDED)
}

#[track_caller]
fn assert_same_end_state(fine: &[f64], other: &[f64], label: &str, factor: f64) {
    // (index in RECORDED, name, nominal)
    for (k, what, nominal) in [(1, "w_R", 1e-6), (2, "w_R_dot", 0.06), (3, "omega_R", 1.0)] {
        let scale = nominal + fine[k].abs();
        let err = (fine[k] - other[k]).abs() / scale;
        assert!(
            err < factor * TOL,
            "{label}: {what} with 1 us steps {} vs {} (relative {err:e} >= {:e})",
            fine[k],
            other[k],
            factor * TOL
        );
    }
}

#[test]
fn co_simulation_result_is_independent_of_the_communication_step() {
    // Ideal wave, 5 ms from rest: 5000 steps of 1 us against 5 steps of 1 ms
    // (and 20 of 250 us): the same end state within the tolerance times a
    // small factor. Inputs are constant, so only the solver's error differs.
    let set = [(PHI_M, -FRAC_PI_2)];
    let fine = cs_run_with("cs-fine", &set, T_END, 1e-6);
    let coarse = cs_run_with("cs-coarse", &set, T_END, 1e-3);
    let mid = cs_run_with("cs-mid", &set, T_END, 2.5e-4);
    assert_same_end_state(&fine, &coarse, "ideal wave, 1 ms steps", 10.0);
    assert_same_end_state(&fine, &mid, "ideal wave, 250 us steps", 10.0);
    assert!(fine[3] > 0.5, "the rotor started: omega_R = {}", fine[3]);

    // Non-ideal wave (carrier ripple resolved by the solver), 1 ms:
    // 1000 steps of 1 us against 1 step of 1 ms.
    let set = [(PHI_M, -1.2), (W2_HAT, 0.8e-6)];
    let fine = cs_run_with("cs-fine-ripple", &set, 1e-3, 1e-6);
    let coarse = cs_run_with("cs-coarse-ripple", &set, 1e-3, 1e-3);
    assert_same_end_state(&fine, &coarse, "non-ideal wave, 1 ms step", 10.0);
    assert!(fine[3] > 0.0, "the rotor started: omega_R = {}", fine[3]);
}

#[test]
fn co_simulation_honours_the_tolerance() {
    // A tighter tolerance gets closer to a reference than a looser one.
    let run = |tol: f64| {
        let i = cs_at("cs-tol", -FRAC_PI_2, 400.0, tol);
        i.steps(0.0, 1e-3, 2);
        i.real(OMEGA_R)
    };
    let reference = run(1e-9);
    let loose = run(1e-3);
    let tight = run(1e-6);
    let e_loose = (loose - reference).abs();
    let e_tight = (tight - reference).abs();
    assert!(
        e_tight <= e_loose + 1e-12,
        "tol 1e-6 error {e_tight:e} vs tol 1e-3 error {e_loose:e}"
    );
    assert!(
        e_tight < 1e-4 * reference.abs().max(1.0),
        "tol 1e-6: omega_R {tight} vs {reference}"
    );
}
