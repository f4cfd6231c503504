//! fmi2GetDirectionalDerivative through the C ABI: the closed forms against
//! central differences of the model's own fmi2GetDerivatives / fmi2GetReal
//! across contact cases (partial and full contact, drive and brake, the
//! self-locking band, modal inputs, the period average), and the FMI 2.0
//! rules on what may be known and unknown.
use crate::harness::*;
use usm_contact::model::vars::Var;

const THETA: u32 = Var::theta as u32;
const DER_THETA: u32 = Var::der_theta as u32;
const F_D1_SIN: u32 = Var::F_d1_sin as u32;
const F_D1_COS: u32 = Var::F_d1_cos as u32;
const F_D2_SIN: u32 = Var::F_d2_sin as u32;
const F_D2_COS: u32 = Var::F_d2_cos as u32;

pub const UNKNOWNS: [u32; 10] = [
    DER_W_R,
    DER_W_R_DOT,
    DER_OMEGA_R,
    DER_THETA,
    OMEGA_R,
    MR_OUT,
    F_RZ,
    P_T,
    F_D1,
    F_D2,
];

pub fn directional(i: &Inst, unknown: &[u32], known: &[u32], dv: &[f64]) -> (fmi2Status, Vec<f64>) {
    let mut out = vec![f64::NAN; unknown.len()];
    let s = unsafe {
        (api().fmi2GetDirectionalDerivative)(
            i.c,
            unknown.as_ptr(),
            unknown.len(),
            known.as_ptr(),
            known.len(),
            dv.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (s, out)
}

/// The unknowns now: state derivatives from fmi2GetDerivatives, the rest
/// from fmi2GetReal.
fn unknowns(i: &Inst) -> Vec<f64> {
    let (s, dx) = i.get_derivatives();
    i.ok(s, "fmi2GetDerivatives");
    let mut v = dx.to_vec();
    v.extend(i.reals(&UNKNOWNS[4..]));
    v
}

/// Sets known `known` to `value`.
fn put(i: &Inst, known: Known, value: f64) {
    match known {
        Known::State(k) => {
            let (s, mut x) = i.get_states();
            i.ok(s, "fmi2GetContinuousStates");
            x[k] = value;
            i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        }
        Known::Input(vr) => i.ok(i.set_real(vr, value), "fmi2SetReal"),
    }
}

#[derive(Clone, Copy, Debug)]
pub enum Known {
    State(usize),
    Input(u32),
}

fn value_of(i: &Inst, k: Known) -> f64 {
    match k {
        Known::State(s) => i.get_states().1[s],
        Known::Input(vr) => i.real(vr),
    }
}

fn vr_of(k: Known) -> u32 {
    match k {
        Known::State(s) => [W_R, W_R_DOT, OMEGA_R, THETA][s],
        Known::Input(vr) => vr,
    }
}

/// Central difference of every unknown along known `k` with step `h`,
/// fourth order (Richardson): the kinks of the contact lie away from the
/// points tested, so it is accurate to about 1e-9 of the largest entry.
fn difference(i: &Inst, k: Known, h: f64) -> Vec<f64> {
    let x0 = value_of(i, k);
    let at = |d: f64| {
        put(i, k, x0 + d);
        unknowns(i)
    };
    let (p1, m1, p2, m2) = (at(h), at(-h), at(2.0 * h), at(-2.0 * h));
    put(i, k, x0);
    (0..p1.len())
        .map(|r| (8.0 * (p1[r] - m1[r]) - (p2[r] - m2[r])) / (12.0 * h))
        .collect()
}

/// ME instance in Continuous-Time Mode with `set` applied before
/// initialisation (axial equilibrium) and the states then moved to `x`.
pub fn me_case(set: &[(u32, f64)], x: Option<[f64; NX]>) -> Inst {
    let i = Inst::new(ME, "dirder");
    for &(vr, v) in set {
        i.ok(i.set_real(vr, v), "fmi2SetReal");
    }
    i.initialize(None);
    i.event_iteration_to_ct();
    if let Some(x) = x {
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
    }
    i
}

/// The closed forms against differences, every known one at a time and
/// all together; `rel` is the allowed error relative to the row's scale,
/// `linear` that of a combined direction against the sum of its columns
/// (exact for a closed form up to rounding; a difference quotient's step
/// depends on the direction).
pub fn check(i: &Inst, knowns: &[(Known, f64)], rel: f64, linear: f64, case: &str) {
    let mut columns = Vec::new();
    for &(k, h) in knowns {
        let fd = difference(i, k, h);
        let (s, dd) = directional(i, &UNKNOWNS, &[vr_of(k)], &[1.0]);
        assert_eq!(s, OK, "{case}: fmi2GetDirectionalDerivative");
        columns.push((k, h, fd, dd));
    }
    for r in 0..UNKNOWNS.len() {
        // The row's scale: the largest change of this unknown over one
        // step h of any known.
        let scale = columns
            .iter()
            .map(|(_, h, fd, _)| (fd[r] * h).abs())
            .fold(0.0, f64::max);
        for (k, h, fd, dd) in &columns {
            let err = ((dd[r] - fd[r]) * h).abs();
            assert!(
                err <= rel * scale + 1e-300,
                "{case}: d {} / d {} = {:e}, differences {:e} (error {:e} of the row's scale {:e})",
                name(UNKNOWNS[r]),
                name(vr_of(*k)),
                dd[r],
                fd[r],
                err / scale,
                scale
            );
        }
    }
    // A combined direction is the sum of the columns.
    let (vrs, dv): (Vec<u32>, Vec<f64>) = knowns.iter().map(|&(k, h)| (vr_of(k), h)).unzip();
    let (s, dd) = directional(i, &UNKNOWNS, &vrs, &dv);
    assert_eq!(s, OK, "{case}: combined direction");
    for r in 0..UNKNOWNS.len() {
        let sum: f64 = columns.iter().map(|(_, h, _, d)| d[r] * h).sum();
        assert!(
            (dd[r] - sum).abs() <= linear * sum.abs().max(1e-300) + 1e-300,
            "{case}: {} along the sum {:e}, sum of the columns {:e}",
            name(UNKNOWNS[r]),
            dd[r],
            sum
        );
    }
}

pub fn sinusoidal_knowns() -> Vec<(Known, f64)> {
    vec![
        (Known::State(0), 1e-10),
        (Known::State(1), 1e-5),
        (Known::State(2), 1e-4),
        (Known::State(3), 1e-4),
        (Known::Input(F_N), 1e-2),
        (Known::Input(M_L), 1e-4),
        (Known::Input(W1_HAT), 1e-10),
        (Known::Input(W2_HAT), 1e-10),
        (Known::Input(PHI_M), 1e-4),
        (Known::Input(F_S), 1.0),
    ]
}

#[test]
fn instantaneous_sinusoidal_matches_differences_across_contact_cases() {
    use std::f64::consts::FRAC_PI_2;
    let phi60 = (-60.0f64).to_radians();
    // (phi_m, F_N, w_R offset from equilibrium, w_R_dot, omega_R, theta)
    for (phi_m, f_n, dw, wd, om, th) in [
        // non-ideal, partial contact, driving, at several carrier phases
        (phi60, 400.0, 0.0, 0.0, 2.0, 0.3),
        (phi60, 400.0, 0.0, 1e-3, 3.8, 2.1),
        // braking (v_R above the crest speed)
        (phi60, 400.0, 0.0, 0.0, 9.0, 1.0),
        // ideal wave, partial contact
        (-FRAC_PI_2, 400.0, 5e-8, -2e-3, 1.0, 0.7),
        // full contact (w_R well below -w_hat)
        (phi60, 400.0, -1.5e-6, 0.0, 2.0, 0.4),
        // inside the self-locking band: a slow rotor, low amplitude
        (phi60, 100.0, 0.0, 0.0, 1e-4, 0.2),
    ] {
        let i = me_case(&[(PHI_M, phi_m), (F_N, f_n)], None);
        let (_, mut x) = i.get_states();
        x[0] += dw;
        x[1] = wd;
        x[2] = om;
        x[3] = th;
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        check(
            &i,
            &sinusoidal_knowns(),
            1e-6,
            1e-12,
            &format!("phi_m {phi_m}, x {x:?}"),
        );
    }
}

#[test]
fn self_locking_band_of_a_still_stator_matches_differences() {
    // A still stator (w1_hat = w2_hat = 0 would have no carrier; a tiny
    // amplitude keeps v_h_hat below v_lock): M_R ∝ ω_R through the blend.
    let i = me_case(&[(W1_HAT, 1e-11), (W2_HAT, 1e-11), (F_N, 400.0)], None);
    let (_, mut x) = i.get_states();
    x[2] = 1e-4;
    i.ok(i.set_states(&x), "fmi2SetContinuousStates");
    let v = i.real(V_H_HAT);
    let (v_lock, v_r) = (i.real(V_LOCK), x[2] * i.real(R_W));
    assert!(
        v < v_lock && v_r < v_lock,
        "v_h_hat {v}, v_R {v_r} not in the self-locking band"
    );
    let mut knowns = sinusoidal_knowns();
    knowns[2].1 = 1e-7;
    knowns[6].1 = 1e-15;
    knowns[7].1 = 1e-15;
    check(&i, &knowns, 1e-6, 1e-12, "self-locking");
}

#[test]
fn modal_inputs_match_differences() {
    for (w1, w2, w1d, w2d, om) in [
        (0.5e-6, 0.8e-6, 0.2, -0.1, 2.0),
        (-0.9e-6, 0.1e-6, -0.25, 0.05, 0.5),
        (0.3e-6, -0.2e-6, 0.1, 0.2, 6.0),
    ] {
        let i = Inst::new(ME, "dirder-modal");
        i.ok(i.set_integer(EXCITATION, 2), "excitation");
        i.ok(
            i.set_reals(&[W1, W2, W1_DOT, W2_DOT], &[w1, w2, w1d, w2d]),
            "modal inputs",
        );
        i.initialize(None);
        i.event_iteration_to_ct();
        let (_, mut x) = i.get_states();
        x[2] = om;
        i.ok(i.set_states(&x), "fmi2SetContinuousStates");
        let knowns = [
            (Known::State(0), 1e-10),
            (Known::State(1), 1e-5),
            (Known::State(2), 1e-4),
            (Known::Input(F_N), 1e-2),
            (Known::Input(M_L), 1e-4),
            (Known::Input(W1), 1e-10),
            (Known::Input(W2), 1e-10),
            (Known::Input(W1_DOT), 1e-5),
            (Known::Input(W2_DOT), 1e-5),
        ];
        check(
            &i,
            &knowns,
            1e-6,
            1e-12,
            &format!("modal {w1} {w2} {w1d} {w2d}"),
        );
    }
}

#[test]
fn period_average_and_envelope_match_differences() {
    let i = Inst::new(ME, "dirder-avg");
    i.ok(i.set_integer(CONTACT_MODE, 2), "contact_mode");
    i.ok(
        i.set_reals(&[PHI_M, F_N], &[(-60.0f64).to_radians(), 400.0]),
        "phi_m, F_N",
    );
    i.initialize(None);
    i.event_iteration_to_ct();
    let (_, mut x) = i.get_states();
    x[2] = 3.0;
    x[3] = 0.5;
    i.ok(i.set_states(&x), "fmi2SetContinuousStates");
    // The period average's quadrature adapts: differences agree to ~1e-5.
    check(&i, &sinusoidal_knowns(), 1e-4, 1e-6, "averaged");
    // The envelope outputs, in both contact modes.
    for mode in [1, 2] {
        let i = Inst::new(CS, "dirder-env");
        i.ok(i.set_integer(CONTACT_MODE, mode), "contact_mode");
        i.ok(i.set_real(PHI_M, (-60.0f64).to_radians()), "phi_m");
        i.initialize(None);
        i.ok(i.set_real(M_L, 0.1), "M_L");
        let env = [F_D1_SIN, F_D1_COS, F_D2_SIN, F_D2_COS];
        for (vr, h) in [(F_N, 1e-1), (W2_HAT, 1e-9), (PHI_M, 1e-3)] {
            let x0 = i.real(vr);
            let at = |d: f64| {
                i.ok(i.set_real(vr, x0 + d), "fmi2SetReal");
                i.reals(&env)
            };
            let (p, m) = (at(h), at(-h));
            i.ok(i.set_real(vr, x0), "fmi2SetReal");
            let (s, dd) = directional(&i, &env, &[vr], &[1.0]);
            assert_eq!(s, OK, "envelope");
            let scale = p.iter().map(|v| v.abs()).fold(0.0, f64::max);
            for k in 0..4 {
                let fd = (p[k] - m[k]) / (2.0 * h);
                assert!(
                    ((dd[k] - fd) * h).abs() <= 1e-6 * scale,
                    "mode {mode}: d {} / d {} = {:e}, differences {fd:e}",
                    name(env[k]),
                    name(vr),
                    dd[k]
                );
            }
        }
    }
}

#[test]
fn co_simulation_outputs_with_respect_to_inputs() {
    let i = Inst::new(CS, "dirder-cs");
    i.ok(i.set_real(PHI_M, (-60.0f64).to_radians()), "phi_m");
    i.initialize(None);
    i.steps(0.0, 1e-4, 3);
    let outs = [OMEGA_R, MR_OUT, F_RZ, P_T, F_D1, F_D2];
    for (vr, h) in [(F_N, 1e-2), (W1_HAT, 1e-10), (PHI_M, 1e-4), (F_S, 1.0)] {
        let x0 = i.real(vr);
        let at = |d: f64| {
            i.ok(i.set_real(vr, x0 + d), "fmi2SetReal");
            i.reals(&outs)
        };
        let (p1, m1, p2, m2) = (at(h), at(-h), at(2.0 * h), at(-2.0 * h));
        i.ok(i.set_real(vr, x0), "fmi2SetReal");
        let (s, dd) = directional(&i, &outs, &[vr], &[1.0]);
        assert_eq!(s, OK, "CS");
        for k in 0..outs.len() {
            let fd = (8.0 * (p1[k] - m1[k]) - (p2[k] - m2[k])) / (12.0 * h);
            let scale = p1[k].abs().max(1e-9);
            assert!(
                ((dd[k] - fd) * h).abs() <= 1e-7 * scale,
                "CS: d {} / d {} = {:e}, differences {fd:e}",
                name(outs[k]),
                name(vr),
                dd[k]
            );
        }
    }
}

#[test]
fn unknowns_and_knowns_of_the_wrong_kind_are_errors_that_name_them() {
    for (unknown, known, words) in [
        (
            P_N,
            F_N,
            vec!["p_n", "neither a state derivative nor an output"],
        ),
        (
            W_R,
            F_N,
            vec!["w_R", "neither a state derivative nor an output"],
        ),
        (F_RZ, N, vec!["n", "neither a continuous state nor"]),
        (
            F_RZ,
            DER_W_R,
            vec!["der(w_R)", "neither a continuous state nor"],
        ),
        (F_RZ, P_N, vec!["p_n", "neither a continuous state nor"]),
        (F_RZ, N_VARS, vec!["unknown value reference"]),
    ] {
        let i = me_case(&[], None);
        let (s, _) = directional(&i, &[DER_OMEGA_R, unknown], &[W_R, known], &[1.0, 1.0]);
        i.expect_error(s, "fmi2GetDirectionalDerivative", &words);
    }
    let i = me_case(&[], None);
    let (s, _) = directional(&i, &[F_RZ], &[F_N], &[f64::NAN]);
    i.expect_error(s, "fmi2GetDirectionalDerivative", &["F_N", "NaN"]);
}

/// The integrated energies are outputs (so they may be unknowns) whose
/// value depends on the run's history, not on the present states and
/// inputs: their directional derivatives are 0, beside a nonzero one.
#[test]
fn the_integrated_energies_have_zero_directional_derivatives() {
    let i = me_case(&[], None);
    let energies = [Var::E_n, Var::E_t, Var::E_m, Var::E_load].map(|v| v as u32);
    let unknown = [F_RZ, energies[0], energies[1], energies[2], energies[3]];
    let (s, out) = directional(&i, &unknown, &[W_R], &[1.0]);
    i.ok(s, "fmi2GetDirectionalDerivative");
    assert!(
        out[0].is_finite() && out[0] != 0.0,
        "dF_Rz/dw_R = {}",
        out[0]
    );
    assert_eq!(&out[1..], &[0.0; 4]);
}
