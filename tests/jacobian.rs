//! The exact partial derivatives of `physics::jacobian` against central
//! finite differences of `physics::evaluate`, in every contact case, at the
//! case boundaries (one-sided where the Jacobian kinks), over random states,
//! and the derivative of the power balance of §5.
//!
//! Scales: S_v for each variable (ŵ for positions, the modal velocity ŵω_s,
//! v̂_h/R_w for ω_R) and S_o for each output (forces 2n(c_N/k)ŵ, torque
//! μ R_w times that, powers force times speed). The finite-difference step is
//! H·S_v. An entry passes when |exact − fd| ≤ RTOL·|fd| + FLOOR·S_o/S_v.
use proptest::prelude::*;
use usm_contact::physics::jacobian::{
    contact_jacobian, output_rates, rotor_jacobian, sinusoidal_jacobian, sinusoidal_motion_rate,
    ContactJacobian, Out, Var, NO, NV,
};
use usm_contact::physics::{
    contact::forces, evaluate, rotor_rhs, ContactCase, ContactParams, ModalMotion, RotorParams,
    Sinusoidal,
};

const P: ContactParams = ContactParams::TABLE_I;
const W: f64 = 1e-6;
const WS: f64 = 2.0 * std::f64::consts::PI * 45e3;
/// Modal velocity scale ŵ ω_s, m/s.
const V: f64 = W * WS;

/// v̂_h for the modal velocity scale, m/s.
fn v_hat() -> f64 {
    P.a * P.k() * V
}

/// S_v in the order of [`Var`].
fn var_scale() -> [f64; NV] {
    [W, v_hat() / P.r_w, W, W, V, V]
}

/// S_o in the order of [`Out`].
fn out_scale() -> [f64; NO] {
    let f = 2.0 * P.n * P.cn_k * W;
    let pw = f * (V + v_hat());
    [f, P.mu * P.r_w * f, pw, pw, f, f]
}

/// The state (w_R, ω_R, w1, w2, ẇ1, ẇ2) as one vector, and back.
type X = [f64; NV];

fn motion(x: &X) -> ModalMotion {
    ModalMotion {
        w1: x[Var::W1],
        w2: x[Var::W2],
        w1_dot: x[Var::W1_DOT],
        w2_dot: x[Var::W2_DOT],
    }
}

fn outputs(p: &ContactParams, x: &X) -> [f64; NO] {
    let c = evaluate(p, &motion(x), x[Var::W_R], x[Var::OMEGA_R]);
    [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2]
}

fn case(p: &ContactParams, x: &X) -> ContactCase {
    evaluate(p, &motion(x), x[Var::W_R], x[Var::OMEGA_R]).case
}

fn jac(p: &ContactParams, x: &X) -> ContactJacobian {
    contact_jacobian(p, &motion(x), x[Var::W_R], x[Var::OMEGA_R])
}

fn shifted(x: &X, v: usize, d: f64) -> X {
    let mut y = *x;
    y[v] += d;
    y
}

/// Central difference of every output in variable v with step h.
fn central(p: &ContactParams, x: &X, v: usize, h: f64) -> [f64; NO] {
    let (a, b) = (outputs(p, &shifted(x, v, h)), outputs(p, &shifted(x, v, -h)));
    std::array::from_fn(|o| (a[o] - b[o]) / (2.0 * h))
}

/// Second-order one-sided difference (−3f₀ + 4f₁ − f₂)/(2h), side = ±1.
fn one_sided(p: &ContactParams, x: &X, v: usize, h: f64, side: f64) -> [f64; NO] {
    let f0 = outputs(p, x);
    let f1 = outputs(p, &shifted(x, v, side * h));
    let f2 = outputs(p, &shifted(x, v, 2.0 * side * h));
    std::array::from_fn(|o| side * (-3.0 * f0[o] + 4.0 * f1[o] - f2[o]) / (2.0 * h))
}

/// The largest error of the exact column v against `fd`, in units of the
/// allowed error RTOL·|fd| + FLOOR·S_o/S_v (≤ 1 passes).
fn misfit(j: &ContactJacobian, v: usize, fd: &[f64; NO], rtol: f64, floor: f64) -> f64 {
    let (so, sv) = (out_scale(), var_scale()[v]);
    (0..NO)
        .map(|o| (j.d[o][v] - fd[o]).abs() / (rtol * fd[o].abs() + floor * so[o] / sv))
        .fold(0.0, f64::max)
}

/// The finite-difference step in units of the scale, and the margin to a
/// case boundary that a state needs for central differences to be valid.
const H: f64 = 1e-5;
const MARGIN: f64 = 3e-2;
/// The tolerance of the smooth tests (see the module docs): the measured
/// misfits of central differences at H are below 1e-9 relative.
const RTOL: f64 = 1e-6;
const FLOOR: f64 = 1e-9;

/// Per variable, the misfit of the exact column against central differences
/// with steps H·sv.
fn misfits(p: &ContactParams, x: &X, sv: &[f64; NV]) -> [f64; NV] {
    let j = jac(p, x);
    std::array::from_fn(|v| misfit(&j, v, &central(p, x, v, H * sv[v]), RTOL, FLOOR))
}

/// The case, the number of stick points and full contact stay the same
/// within MARGIN·sv in every variable: no kink within reach of the steps.
fn interior(p: &ContactParams, x: &X, sv: &[f64; NV]) -> bool {
    let key = |x: &X| {
        let c = evaluate(p, &motion(x), x[Var::W_R], x[Var::OMEGA_R]);
        (c.case, c.n_stick, c.kx0 == std::f64::consts::PI)
    };
    let k0 = key(x);
    (0..NV).all(|v| {
        [1.0, -1.0, 0.1, -0.1, 0.01, -0.01]
            .iter()
            .all(|f| key(&shifted(x, v, f * MARGIN * sv[v])) == k0)
    })
}

/// Asserts every column against central differences.
fn assert_exact(p: &ContactParams, name: &str, x: &X, sv: &[f64; NV]) {
    let m = misfits(p, x, sv);
    let j = jac(p, x);
    for (v, mv) in m.iter().enumerate() {
        assert!(
            *mv <= 1.0,
            "{name} ({:?}): column {v} misfit {mv:.2e}, exact {:?}, fd {:?}",
            j.value.case,
            j.d.map(|r| r[v]),
            central(p, x, v, H * sv[v])
        );
    }
}

/// A state from the §2 frame: amplitude ŵ, phase φ, velocity R, direction β,
/// w_R = ŵ cos q, v_R = c·v̂_h.
fn state(w_hat: f64, phi: f64, r: f64, beta: f64, q: f64, c: f64) -> X {
    let v_r = c * P.a * P.k() * r;
    let mut x = [0.0; NV];
    x[Var::W_R] = w_hat * q.cos();
    x[Var::OMEGA_R] = v_r / P.r_w;
    x[Var::W1] = w_hat * phi.sin();
    x[Var::W2] = w_hat * phi.cos();
    x[Var::W1_DOT] = r * beta.cos();
    x[Var::W2_DOT] = r * beta.sin();
    x
}

/// A state of the given ψ = φ + β (φ = 0.3) with drive half-arc α:
/// for |ψ| < π/2 the stick points are at θ = −ψ ∓ α (module docs of contact).
fn by_arc(psi: f64, q: f64, alpha: f64) -> X {
    state(W, 0.3, V, psi - 0.3, q, -alpha.cos())
}

/// One state per case of the paper, and the special ones (those with
/// their own scales are in `local_scale_states`).
fn named_states() -> Vec<(&'static str, X, ContactCase)> {
    use ContactCase::*;
    let mut full = by_arc(0.2, 2.0, 1.2);
    full[Var::W_R] = -1.2 * W;
    let mut w0 = state(W, 0.0, V, 0.7, 2.0, 0.3);
    (w0[Var::W1], w0[Var::W2], w0[Var::W_R]) = (0.0, 0.0, -0.5 * W);
    vec![
        ("case 1", by_arc(0.2, 2.0, 1.2), Case1),
        ("case 2a", by_arc(0.5, 1.0, 1.2), Case2a),
        ("case 3a", by_arc(-0.5, 1.0, 1.2), Case3a),
        ("case 4", by_arc(0.0, 1.0, 1.5), Case4),
        ("case 5b", by_arc(1.4, 0.5, 0.5), Case5b),
        ("case 2b", by_arc(1.3, 2.8, 2.6), Case2b),
        ("case 3b", by_arc(-1.3, 2.8, 2.6), Case3b),
        ("case 5a", state(W, 0.3, V, 1.0, 2.0, 1.3), Case5a),
        ("case 5a backwards", state(W, 0.3, V, 1.0, 2.0, -1.3), Case5a),
        ("full contact", full, Case1),
        ("w_hat = 0, full contact", w0, Case1),
    ]
}

/// States whose variables move on smaller scales than the defaults:
/// the scales go into the steps and the margin, not into the tolerance.
fn local_scale_states() -> Vec<(&'static str, X, ContactCase, [f64; NV])> {
    use ContactCase::*;
    let sv = var_scale();
    // q = 0.05: the overlap is ŵ(1 − cos q) ≈ 1.2e-3 ŵ.
    let lift = [1e-3 * W, sv[1], 1e-3 * W, 1e-3 * W, V, V];
    vec![
        ("near lift-off", by_arc(0.0, 0.05, 1.5), Case4, lift),
        ("near lift-off, case 5b", by_arc(0.8, 0.05, 0.5), Case5b, lift),
    ]
}

#[test]
fn every_case_matches_central_differences() {
    let with_default = named_states()
        .into_iter()
        .map(|(n, x, c)| (n, x, c, var_scale()));
    for (name, x, want, sv) in with_default.chain(local_scale_states()) {
        assert_eq!(case(&P, &x), want, "{name}");
        assert!(interior(&P, &x, &sv), "{name} is too close to a case boundary");
        assert_exact(&P, name, &x, &sv);
    }
}

#[test]
fn the_standing_wave_is_smooth_across_the_fold_of_the_paper_frame() {
    // ẇ ∥ w: ψ = π/2, where kx_c folds from π/2 to −π/2 and d_sp flips, so
    // the paper's label of the same drive/brake pattern changes (2a ↔ 3a);
    // the contact itself is smooth there, and so must the derivatives be.
    let x = state(W, 0.8, V, std::f64::consts::FRAC_PI_2 - 0.8, 2.0, 0.1);
    let turn = |d: f64| state(W, 0.8, V, std::f64::consts::FRAC_PI_2 - 0.8 + d, 2.0, 0.1);
    let labels = [case(&P, &turn(-1e-3)), case(&P, &turn(1e-3))];
    assert!(
        labels.contains(&ContactCase::Case2a) && labels.contains(&ContactCase::Case3a),
        "{labels:?}"
    );
    assert_exact(&P, "standing wave", &x, &var_scale());
}
