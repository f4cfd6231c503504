//! fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives through the
//! C ABI: what is refused, the
//! reset of an input's derivatives by fmi2SetReal, and that the derivatives
//! reach the step.
use crate::harness::*;

fn set_ders(i: &Inst, vr: &[u32], order: &[i32], value: &[f64]) -> fmi2Status {
    unsafe {
        (api().fmi2SetRealInputDerivatives)(
            i.c,
            vr.as_ptr(),
            vr.len(),
            order.as_ptr(),
            value.as_ptr(),
        )
    }
}

fn get_ders(i: &Inst, vr: &[u32], order: &[i32]) -> (fmi2Status, Vec<f64>) {
    let mut out = vec![f64::NAN; vr.len()];
    let s = unsafe {
        (api().fmi2GetRealOutputDerivatives)(
            i.c,
            vr.as_ptr(),
            vr.len(),
            order.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (s, out)
}

fn cs_ready(prefix: &str) -> Inst {
    let i = Inst::new(CS, prefix);
    i.ok(i.setup_experiment(None, 0.0, None), "fmi2SetupExperiment");
    i.ok(i.enter_init(), "fmi2EnterInitializationMode");
    i.ok(i.set_real(PHI_M, -std::f64::consts::FRAC_PI_2), "phi_m");
    i.ok(i.exit_init(), "fmi2ExitInitializationMode");
    i
}

#[test]
fn refused_input_derivatives_name_the_reason_and_change_nothing() {
    for (vr, order, value, words) in [
        (MR_OUT, 1, 1.0, vec!["M_R", "input"]),
        (N, 1, 1.0, vec!["n", "input"]),
        (F_N, 3, 1.0, vec!["F_N", "order 3"]),
        (F_N, 0, 1.0, vec!["F_N", "order 0"]),
        (F_N, 1, f64::NAN, vec!["F_N", "not finite"]),
    ] {
        let i = cs_ready("der-refused");
        // A valid derivative first in the same call: all are checked first.
        let s = set_ders(&i, &[M_L, vr], &[1, order], &[1e3, value]);
        i.expect_error(s, "fmi2SetRealInputDerivatives", &words);
    }
}

#[test]
fn an_input_derivative_acts_over_the_step_until_set_real_resets_it() {
    let h = 1e-3;
    let run = |slope: Option<f64>, reset: bool| {
        let i = cs_ready("der-ml");
        if let Some(s) = slope {
            i.ok(
                set_ders(&i, &[M_L], &[1], &[s]),
                "fmi2SetRealInputDerivatives",
            );
        }
        if reset {
            i.ok(i.set_real(M_L, 0.0), "fmi2SetReal resets the derivative");
        }
        i.ok(i.do_step(0.0, h), "fmi2DoStep");
        i.real(OMEGA_R)
    };
    let (held, ramp, reset) = (
        run(None, false),
        run(Some(400.0), false),
        run(Some(400.0), true),
    );
    // M_L = 400 t N.m over 1 ms: the rotor sees a mean load of 0.2 N.m,
    // J = 1e-4: omega_R lower by about 0.2 * 1e-3 / 1e-4 / 2 = 1 rad/s.
    let drop = held - ramp;
    assert!(drop > 0.3 && drop < 1.2, "held {held}, ramp {ramp}");
    assert_eq!(reset.to_bits(), held.to_bits());
}

#[test]
fn output_derivatives_orders_and_causality() {
    let i = cs_ready("der-out");
    i.ok(i.do_step(0.0, 1e-4), "fmi2DoStep");
    let (s, d) = get_ders(&i, &[OMEGA_R, F_D1], &[1, 3]);
    i.ok(s, "fmi2GetRealOutputDerivatives");
    assert_eq!(
        d[0],
        i.real(DER_OMEGA_R),
        "d omega_R/dt is its state derivative"
    );
    assert_eq!(d[1], 0.0, "an order above maxOutputDerivativeOrder gives 0");
    let (s, _) = get_ders(&i, &[W_R], &[1]);
    i.expect_error(s, "fmi2GetRealOutputDerivatives", &["w_R", "output"]);
    let i = cs_ready("der-out-0");
    let (s, _) = get_ders(&i, &[F_D1], &[0]);
    i.expect_error(s, "fmi2GetRealOutputDerivatives", &["F_d1", "order 0"]);
}
