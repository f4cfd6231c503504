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
    carrier_rate, contact_jacobian, output_rates, rhs_jacobian, rotor_jacobian,
    sinusoidal_jacobian, sinusoidal_motion_rate, ContactJacobian, Out, Var, NO, NV,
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
    let (a, b) = (
        outputs(p, &shifted(x, v, h)),
        outputs(p, &shifted(x, v, -h)),
    );
    std::array::from_fn(|o| (a[o] - b[o]) / (2.0 * h))
}

/// Second-order one-sided difference (−3f₀ + 4f₁ − f₂)/(2h), side = ±1.
fn one_sided(p: &ContactParams, x: &X, v: usize, h: f64, side: f64) -> [f64; NO] {
    let f0 = outputs(p, x);
    let f1 = outputs(p, &shifted(x, v, side * h));
    let f2 = outputs(p, &shifted(x, v, 2.0 * side * h));
    // Differences first: an output that does not move gives exactly 0.
    std::array::from_fn(|o| side * (4.0 * (f1[o] - f0[o]) - (f2[o] - f0[o])) / (2.0 * h))
}

/// The largest error of the exact column v against `fd`, in units of the
/// allowed error RTOL·|fd| + FLOOR·S_o/s_v (≤ 1 passes); s_v is the scale
/// the step was taken on (the difference's rounding error is eps·S_o/(H s_v)).
fn misfit(j: &ContactJacobian, v: usize, fd: &[f64; NO], sv: f64) -> f64 {
    let so = out_scale();
    (0..NO)
        .map(|o| (j.d[o][v] - fd[o]).abs() / (RTOL * fd[o].abs() + FLOOR * so[o] / sv))
        .fold(0.0, f64::max)
}

/// The finite-difference step in units of the scale, and the margin to a
/// case boundary that a state needs for central differences to be valid.
const H: f64 = 1e-5;
const MARGIN: f64 = 0.1;
/// The tolerance of the smooth tests (see the module docs): the measured
/// misfits of central differences at H are below 1e-9 relative.
const RTOL: f64 = 1e-6;
const FLOOR: f64 = 1e-9;

/// Per variable, the misfit of the exact column against central differences
/// with steps H·sv.
fn misfits(p: &ContactParams, x: &X, sv: &[f64; NV]) -> [f64; NV] {
    let j = jac(p, x);
    std::array::from_fn(|v| misfit(&j, v, &central(p, x, v, H * sv[v]), sv[v]))
}

/// The case, the number of stick points, full contact and the blend's
/// branches (λ < 1, inside the slip band) stay the same within MARGIN·sv in
/// every variable: no kink within reach of the steps.
fn interior(p: &ContactParams, x: &X, sv: &[f64; NV]) -> bool {
    let key = |x: &X| {
        let c = evaluate(p, &motion(x), x[Var::W_R], x[Var::OMEGA_R]);
        let v_r = x[Var::OMEGA_R] * P.r_w;
        let blend = (c.v_h_hat < p.v_lock, v_r.abs() < p.v_lock);
        (c.case, c.n_stick, c.kx0 == std::f64::consts::PI, blend)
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
        ("case 2b", by_arc(1.3, 2.6, 2.6), Case2b),
        ("case 3b", by_arc(-1.3, 2.6, 2.6), Case3b),
        ("case 5a", state(W, 0.3, V, 1.0, 2.0, 1.3), Case5a),
        (
            "case 5a backwards",
            state(W, 0.3, V, 1.0, 2.0, -1.3),
            Case5a,
        ),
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
        (
            "near lift-off, case 5b",
            by_arc(0.8, 0.05, 0.5),
            Case5b,
            lift,
        ),
    ]
}

#[test]
fn every_case_matches_central_differences() {
    let with_default = named_states()
        .into_iter()
        .map(|(n, x, c)| (n, x, c, var_scale()));
    for (name, x, want, sv) in with_default.chain(local_scale_states()) {
        assert_eq!(case(&P, &x), want, "{name}");
        assert!(
            interior(&P, &x, &sv),
            "{name} is too close to a case boundary"
        );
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

#[test]
fn a_dropped_stick_point_term_cannot_pass() {
    // In the stator frame ω_R, ẇ1, ẇ2 move only the stick points, so these
    // columns are the boundary terms alone: they must be far above what the
    // tolerance forgives, or dropping them would pass unnoticed.
    let (so, sv) = (out_scale(), var_scale());
    for (name, x, _) in named_states() {
        let j = jac(&P, &x);
        if j.value.n_stick == 0 {
            continue;
        }
        for v in [Var::OMEGA_R, Var::W1_DOT, Var::W2_DOT] {
            let big = (0..NO)
                .map(|o| j.d[o][v].abs() * sv[v] / so[o])
                .fold(0.0, f64::max);
            assert!(
                big > 1e4 * FLOOR,
                "{name}: column {v} is only {big:e} of its scale"
            );
        }
    }
}

/// The self-locking states (§4, R → 0): v_lock = 1e-4 m/s, so λ < 1 needs
/// R < v_lock/(a k) ≈ 8.9e-5 m/s; their own scales for ẇ and ω_R.
fn r_lock() -> f64 {
    P.v_lock / (P.a * P.k())
}

#[test]
fn the_self_locking_blend_matches_central_differences() {
    let sv = var_scale();
    let (r, om) = (0.5 * r_lock(), P.v_lock / P.r_w);
    let local = [sv[0], 0.5 * om, sv[2], sv[3], r, r];
    for (name, c) in [
        ("λ = 0.5, in the band", 0.3),
        ("λ = 0.5, beyond the band", -3.0),
    ] {
        let x = state(W, 0.3, r, 0.2, 2.0, c);
        let j = jac(&P, &x);
        assert!(interior(&P, &x, &local), "{name}: {:?}", j.value.case);
        assert_exact(&P, name, &x, &local);
    }
}

#[test]
fn a_still_stator_has_the_slip_band_derivative_and_a_one_sided_one_in_the_velocity() {
    // R = 0: λ = 0, M_R = μ F_Rz R_w sat(−v_R/v_lock). Smooth in w_R, ω_R,
    // w1, w2 (central differences). In ẇ, λ ∝ |ẇ|: for v_R ≠ 0 a cone, and
    // the returned columns are the one-sided derivatives along +ẇ1, +ẇ2; for
    // v_R = 0 (rotor at rest) the contact is odd in ẇ, so central
    // differences give the same columns.
    let sv = var_scale();
    let om = P.v_lock / P.r_w;
    let local = [
        sv[0],
        1e-2 * om,
        sv[2],
        sv[3],
        1e-3 * r_lock(),
        1e-3 * r_lock(),
    ];
    let mut x = state(W, 0.3, 0.0, 0.0, 2.0, 0.0);
    x[Var::OMEGA_R] = 0.3 * om;
    let mut rest = x;
    rest[Var::OMEGA_R] = 0.0;
    // The usual initial state: stator off (ŵ = 0), rotor resting on it.
    let off = [-0.5 * W, 0.0, 0.0, 0.0, 0.0, 0.0];
    for (name, x) in [("R = 0", x), ("R = 0, ω_R = 0", rest), ("stator off", off)] {
        let j = jac(&P, &x);
        assert_eq!(j.value.case, ContactCase::NoVibration, "{name}");
        let odd = x[Var::OMEGA_R] == 0.0;
        for v in 0..NV {
            let h = H * local[v];
            let fd = if v >= Var::W1_DOT && !odd {
                one_sided(&P, &x, v, h, 1.0)
            } else {
                central(&P, &x, v, h)
            };
            let m = misfit(&j, v, &fd, local[v]);
            assert!(
                m <= 1.0,
                "{name}, column {v}: {:?} vs {fd:?}",
                j.d.map(|r| r[v])
            );
        }
        // The band's stiffness: ∂M_R/∂ω_R = −μ F_Rz R_w² / v_lock.
        let want = -P.mu * j.value.f_rz * P.r_w * P.r_w / P.v_lock;
        assert!((j.d[Out::M_R][Var::OMEGA_R] - want).abs() <= 1e-12 * want.abs());
    }
}

/// The two one-sided columns of v at x agree with each other and with the
/// exact one (a boundary where the Jacobian is continuous).
fn assert_continuous(name: &str, x: &X, v: usize, h: f64, sv: f64) {
    let j = jac(&P, x);
    for side in [-1.0, 1.0] {
        let fd = one_sided(&P, x, v, h, side);
        let m = misfit(&j, v, &fd, sv);
        assert!(
            m <= 1.0,
            "{name}, side {side}: misfit {m:.2e}, {:?} vs {fd:?}",
            j.d.map(|r| r[v])
        );
    }
}

#[test]
fn a_stick_point_crossing_the_edge_of_the_zone_leaves_the_jacobian_continuous() {
    // θ_l = −ψ − α = −q: case 1 on one side, 2a on the other. δ(−q) = 0, so
    // the stick point's term vanishes as it leaves: one-sided differences of
    // second order from both sides agree with the exact column.
    let (psi, q) = (0.2, 1.5);
    let x = by_arc(psi, q, q - psi);
    let sv = var_scale();
    let h = 1e-6;
    let turn = |d: f64| by_arc(psi, q, q - psi + d);
    let labels = [case(&P, &turn(-1e-3)), case(&P, &turn(1e-3))];
    assert_eq!(labels, [ContactCase::Case1, ContactCase::Case2a]);
    for v in [
        Var::W_R,
        Var::OMEGA_R,
        Var::W1,
        Var::W2,
        Var::W1_DOT,
        Var::W2_DOT,
    ] {
        assert_continuous("θ_l = −q", &x, v, h * sv[v], sv[v]);
    }
}

#[test]
fn the_onset_of_full_contact_is_continuous_with_a_square_root_from_inside() {
    // w_R = −ŵ: ∂F_Rz/∂w_R = −2 n (c_N/k) q is continuous, but q = acos(w_R/ŵ)
    // has an infinite slope there, so from inside the zone a one-sided
    // difference converges only like √h; from the full-contact side it is exact.
    let mut x = by_arc(0.2, 2.0, 1.2);
    x[Var::W_R] = -W;
    let j = jac(&P, &x);
    let sv = var_scale();
    let h = 1e-6 * sv[Var::W_R];
    let outside = one_sided(&P, &x, Var::W_R, h, -1.0);
    assert!(
        misfit(&j, Var::W_R, &outside, sv[0]) <= 1.0,
        "{:?} vs {outside:?}",
        j.d.map(|r| r[0])
    );
    let inside = one_sided(&P, &x, Var::W_R, h, 1.0);
    let f = j.d[Out::F_RZ][Var::W_R];
    assert!((f + 2.0 * P.n * P.cn_k * std::f64::consts::PI).abs() <= 1e-12 * f.abs());
    assert!(
        (inside[Out::F_RZ] - f).abs() <= 1e-2 * f.abs(),
        "{} vs {f}",
        inside[Out::F_RZ]
    );
}

#[test]
fn at_lift_off_the_derivatives_vanish_continuously() {
    // F_Rz ∝ (ŵ − w_R)^{3/2} as w_R → ŵ: zero slope at lift-off.
    let mut x = by_arc(0.0, 1.0, 1.5);
    x[Var::W_R] = W;
    let j = jac(&P, &x);
    assert_eq!(j.value.case, ContactCase::LiftOff);
    assert!(j.d.iter().flatten().all(|d| *d == 0.0));
    let fd = one_sided(&P, &x, Var::W_R, 1e-9 * W, -1.0);
    let (so, sv) = (out_scale(), var_scale());
    for o in 0..NO {
        assert!(fd[o].abs() <= 1e-4 * so[o] / sv[0], "output {o}: {}", fd[o]);
    }
}

#[test]
fn at_tangency_the_velocity_columns_grow_like_one_over_sin_alpha() {
    // Case 1 with a drive arc of half-width α → 0 around the crest: the
    // stick-point terms scale like 1/sin α (the arc is 2α wide and
    // α ∝ √(1 − |v_R|/v̂_h)); on the 5a side they are absent.
    let col = |alpha: f64| jac(&P, &by_arc(0.0, 1.0, alpha)).d[Out::M_R][Var::OMEGA_R];
    let (a, b) = (col(1e-2) * 1e-2_f64.sin(), col(1e-3) * 1e-3_f64.sin());
    assert!((a - b).abs() <= 1e-3 * a.abs(), "{a} vs {b}");
    // Close to tangency, with steps scaled to the distance α²/2 in v_R/v̂_h.
    let sv = var_scale();
    let alpha = 1e-2;
    let x = by_arc(0.0, 1.0, alpha);
    let local = [
        sv[0],
        alpha * alpha * sv[1],
        sv[2],
        sv[3],
        alpha * alpha * V,
        alpha * alpha * V,
    ];
    assert!(interior(&P, &x, &local));
    assert_exact(&P, "α = 0.01", &x, &local);
    // Just on the 5a side: no stick points, M_R = −μ F_Rz R_w flat in ω_R,
    // and the exact column is the one-sided difference into 5a.
    let x = state(W, 0.3, V, -0.3, 1.0, -1.0 - 1e-12);
    let j = jac(&P, &x);
    assert_eq!(j.value.case, ContactCase::Case5a);
    assert_eq!(j.d[Out::M_R][Var::OMEGA_R], 0.0);
    let fd = one_sided(&P, &x, Var::OMEGA_R, 1e-6 * sv[1], -1.0);
    assert!(misfit(&j, Var::OMEGA_R, &fd, sv[1]) <= 1.0, "{fd:?}");
    // Into the split side the slope is unbounded: the one-sided difference
    // grows like h^(−1/2), here beyond 100× the limit of sin α · ∂M_R/∂ω_R.
    let into_split = one_sided(&P, &x, Var::OMEGA_R, 1e-6 * sv[1], 1.0);
    assert!(into_split[Out::M_R].abs() > 1e2 * a.abs(), "{into_split:?}");
}

#[test]
fn the_blend_kinks_at_v_lock() {
    // λ = min(v̂_h/v_lock, 1): the ẇ column jumps by (T_coul − σW)·a k/v_lock
    // at R = v_lock/(a k). Either side matches its own one-sided difference,
    // and the two sides differ by far more than the tolerance.
    let r = r_lock();
    let col = |f: f64, side: f64| {
        let x = state(W, 0.3, r * f, 0.0, 2.0, 0.3 / f);
        let fd = one_sided(&P, &x, Var::W1_DOT, 1e-6 * r, side);
        let j = jac(&P, &x);
        assert!(
            misfit(&j, Var::W1_DOT, &fd, r) <= 1.0,
            "side {side}: {:?} vs {fd:?}",
            j.d.map(|r| r[4])
        );
        j.d[Out::M_R][Var::W1_DOT]
    };
    let (below, above) = (col(1.0 - 1e-9, -1.0), col(1.0 + 1e-9, 1.0));
    let scale = out_scale()[Out::M_R] / r;
    assert!(
        (below - above).abs() > 1e3 * (RTOL * above.abs() + FLOOR * scale),
        "{below} vs {above}"
    );
}

#[test]
fn the_power_balance_differentiates_to_zero() {
    // F_d1 ẇ1 + F_d2 ẇ2 + p_n + p_t = 0 for every state (§5), so its
    // derivative in every variable is zero, the velocities' own factors included.
    let mut states: Vec<X> = named_states().into_iter().map(|(_, x, _)| x).collect();
    states.extend(local_scale_states().into_iter().map(|(_, x, _, _)| x));
    states.push(state(W, 0.3, 0.5 * r_lock(), 0.2, 2.0, 0.3));
    for x in states {
        assert_power_balance(&jac(&P, &x), &x);
    }
}

fn assert_power_balance(j: &ContactJacobian, x: &X) {
    let (so, sv) = (out_scale(), var_scale());
    for (v, s) in sv.iter().enumerate() {
        let mut b = j.d[Out::F_D1][v] * x[Var::W1_DOT]
            + j.d[Out::F_D2][v] * x[Var::W2_DOT]
            + j.d[Out::P_N][v]
            + j.d[Out::P_T][v];
        if v == Var::W1_DOT {
            b += j.value.f_d1;
        }
        if v == Var::W2_DOT {
            b += j.value.f_d2;
        }
        let tol = 1e-12 * so[Out::P_T] / s;
        assert!(
            b.abs() <= tol,
            "column {v}: {b:e} > {tol:e}, {:?}",
            j.value.case
        );
    }
}

/// Modal amplitudes up to 2 µm, velocities up to 2 µm · ω_s (as in
/// contact_properties.rs), w_R over lift-off and full contact.
fn any_state() -> impl Strategy<Value = X> {
    (
        -2.5 * W..2.5 * W,
        -10.0..10.0f64,
        -2.0 * W..2.0 * W,
        -2.0 * W..2.0 * W,
        -2.0 * V..2.0 * V,
        -2.0 * V..2.0 * V,
    )
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 2000,
        max_global_rejects: 20000,
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_states_match_central_differences(x in any_state()) {
        let sv = var_scale();
        prop_assume!(interior(&P, &x, &sv));
        let m = misfits(&P, &x, &sv);
        prop_assert!(m.iter().all(|v| *v <= 1.0), "misfits {m:?} at {x:?}, {:?}", case(&P, &x));
    }

    #[test]
    fn random_self_locking_states_match_central_differences(
        x in any_state(),
        r in 0.0..2.0f64,
        beta in -3.2..3.2f64,
        c in -3.0..3.0f64,
    ) {
        // R up to 2 v_lock/(a k), v_R up to 3 v̂_h: the blend and the band.
        let r = r * r_lock();
        let mut x = x;
        x[Var::W1_DOT] = r * beta.cos();
        x[Var::W2_DOT] = r * beta.sin();
        x[Var::OMEGA_R] = c * P.a * P.k() * r / P.r_w;
        let sv = var_scale();
        let local = [sv[0], P.v_lock / P.r_w, sv[2], sv[3], r_lock(), r_lock()];
        prop_assume!(interior(&P, &x, &local));
        let m = misfits(&P, &x, &local);
        prop_assert!(m.iter().all(|v| *v <= 1.0), "misfits {m:?} at {x:?}, {:?}", case(&P, &x));
    }

    #[test]
    fn random_states_keep_the_power_balance_and_the_values(x in any_state()) {
        let j = jac(&P, &x);
        assert_power_balance(&j, &x);
        let c = evaluate(&P, &motion(&x), x[Var::W_R], x[Var::OMEGA_R]);
        prop_assert_eq!(format!("{:?}", j.value), format!("{c:?}"));
    }
}

/// The rotor's right-hand side (9), (10) through `forces`, as the solver sees it.
fn rhs(m: &ModalMotion, x: &[f64; 3], f_n: f64, m_l: f64) -> [f64; 3] {
    let (f_rz, m_r) = forces(&P, m, x[0], x[2]);
    rotor_rhs(&RotorParams::DEFAULT, x, f_rz, m_r, f_n, m_l)
}

/// |exact − fd| ≤ RTOL·|fd| + FLOOR·scale per component.
fn assert_close3(what: &str, exact: &[f64; 3], fd: &[f64; 3], scale: &[f64; 3]) {
    for i in 0..3 {
        let tol = RTOL * fd[i].abs() + FLOOR * scale[i];
        assert!(
            (exact[i] - fd[i]).abs() <= tol,
            "{what}[{i}]: {} vs {}",
            exact[i],
            fd[i]
        );
    }
}

/// Scales of f = (ẇ_R, ẅ_R, ω̇_R): what a force scale and a torque scale drive.
fn rhs_scale() -> [f64; 3] {
    let r = RotorParams::DEFAULT;
    let so = out_scale();
    [V, so[Out::F_RZ] / r.m_r, so[Out::M_R] / r.j]
}

#[test]
fn the_rotor_jacobian_is_the_derivative_of_the_right_hand_side() {
    let r = RotorParams::DEFAULT;
    let (f_n, m_l) = (300.0, 0.5);
    let sv = var_scale();
    for (name, xv, _) in named_states() {
        let m = motion(&xv);
        let x = [xv[Var::W_R], 0.02, xv[Var::OMEGA_R]];
        let rj = rotor_jacobian(&r, &jac(&P, &xv));
        // States: steps on the scales of w_R, ẇ_R, ω_R.
        for (j, s) in [sv[Var::W_R], V, sv[Var::OMEGA_R]].into_iter().enumerate() {
            let h = H * s;
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let (a, b) = (rhs(&m, &xp, f_n, m_l), rhs(&m, &xm, f_n, m_l));
            let fd: [f64; 3] = std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h));
            let exact = [rj.dfdx[0][j], rj.dfdx[1][j], rj.dfdx[2][j]];
            assert_close3(
                &format!("{name}: ∂f/∂x{j}"),
                &exact,
                &fd,
                &rhs_scale().map(|v| v / s),
            );
        }
        // F_N and M_L enter linearly: the differences are exact to rounding.
        let f0 = rhs(&m, &x, f_n, m_l);
        let dfn = rhs(&m, &x, f_n + 1.0, m_l);
        let dml = rhs(&m, &x, f_n, m_l + 1e-3);
        let fd_fn: [f64; 3] = std::array::from_fn(|i| dfn[i] - f0[i]);
        let fd_ml: [f64; 3] = std::array::from_fn(|i| (dml[i] - f0[i]) / 1e-3);
        assert_close3("∂f/∂F_N", &rj.df_dfn, &fd_fn, &[0.0, 1e-6 / r.m_r, 0.0]);
        assert_close3("∂f/∂M_L", &rj.df_dml, &fd_ml, &[0.0, 0.0, 1e-3 / r.j]);
        // The modal motion: the contact's columns divided by m_R and J.
        for (k, v) in [Var::W1, Var::W2, Var::W1_DOT, Var::W2_DOT]
            .into_iter()
            .enumerate()
        {
            let h = H * sv[v];
            let (a, b) = (
                rhs(&motion(&shifted(&xv, v, h)), &x, f_n, m_l),
                rhs(&motion(&shifted(&xv, v, -h)), &x, f_n, m_l),
            );
            let fd: [f64; 3] = std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h));
            let exact = [
                rj.df_dmotion[0][k],
                rj.df_dmotion[1][k],
                rj.df_dmotion[2][k],
            ];
            assert_close3(
                &format!("{name}: ∂f/∂motion{k}"),
                &exact,
                &fd,
                &rhs_scale().map(|s| s / sv[v]),
            );
        }
    }
}

/// A non-ideal excitation (the bench's) and an instant, state.
fn non_ideal() -> (Sinusoidal, f64, [f64; 3]) {
    let e = Sinusoidal {
        w1_hat: W,
        w2_hat: 0.7 * W,
        phi_m: 1.047,
        f_s: 45e3,
    };
    (e, 3.7e-6, [0.3 * W, 0.01, -0.2 * v_hat() / P.r_w])
}

#[test]
fn the_sinusoidal_chain_rule_gives_the_excitation_and_time_derivatives() {
    let r = RotorParams::DEFAULT;
    let (e, t, x) = non_ideal();
    let f = |e: &Sinusoidal, t: f64| rhs(&e.at(t), &x, 300.0, 0.5);
    let (cj, sj) = sinusoidal_jacobian(&P, &r, &e, t, &x);
    // Case 2a here and within 1e-3 of a carrier radian either side (10⁵ steps).
    for dt in [-1e-3, 0.0, 1e-3] {
        let c = evaluate(&P, &e.at(t + dt / e.omega_s()), x[0], x[2]);
        assert_eq!(c.case, ContactCase::Case2a);
    }
    assert_eq!(cj.value.case, ContactCase::Case2a);
    // ∂f/∂(ŵ1, ŵ2, φm) with steps H·ŵ, H·ŵ, H rad.
    let bump = |k: usize, d: f64| {
        let mut e2 = e;
        match k {
            0 => e2.w1_hat += d,
            1 => e2.w2_hat += d,
            _ => e2.phi_m += d,
        }
        e2
    };
    for (k, s) in [W, W, 1.0].into_iter().enumerate() {
        let h = H * s;
        let (a, b) = (f(&bump(k, h), t), f(&bump(k, -h), t));
        let fd: [f64; 3] = std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h));
        let exact = [sj.df_dexc[0][k], sj.df_dexc[1][k], sj.df_dexc[2][k]];
        assert_close3(
            &format!("∂f/∂exc{k}"),
            &exact,
            &fd,
            &rhs_scale().map(|v| v / s),
        );
    }
    // ∂f/∂t on the carrier's time scale 1/ω_s; nonzero for a non-ideal wave.
    let h = H / e.omega_s();
    let (a, b) = (f(&e, t + h), f(&e, t - h));
    let fd: [f64; 3] = std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h));
    assert_close3(
        "∂f/∂t",
        &sj.dfdt,
        &fd,
        &rhs_scale().map(|v| v * e.omega_s()),
    );
    assert!(sj.dfdt[1].abs() > 1e-3 * rhs_scale()[1] * e.omega_s());
    // The solver's form: the carrier's rate from the motion itself.
    let m = e.at(t);
    let (_, rj, dfdt) = rhs_jacobian(&P, &r, &m, &carrier_rate(&m, e.omega_s()), &x);
    assert_eq!(rj, sj.rotor);
    assert_close3(
        "rhs_jacobian ∂f/∂t",
        &dfdt,
        &sj.dfdt,
        &rhs_scale().map(|v| v * e.omega_s() * 1e-3),
    );
    // The ideal wave: F_Rz and M_R are constant in time, so ∂f/∂t vanishes.
    let ideal = Sinusoidal {
        w2_hat: W,
        phi_m: std::f64::consts::FRAC_PI_2,
        ..e
    };
    let (_, sj) = sinusoidal_jacobian(&P, &r, &ideal, t, &x);
    assert_close3(
        "ideal ∂f/∂t",
        &sj.dfdt,
        &[0.0; 3],
        &rhs_scale().map(|v| v * e.omega_s()),
    );
}

#[test]
fn the_output_rates_are_the_derivatives_along_the_motion() {
    // d/dt y along (t, x(t)): central differences along the straight line
    // through (t, x) with the slope ẋ of (9), (10) have the same first derivative.
    let r = RotorParams::DEFAULT;
    let (e, t, x) = non_ideal();
    let (m_l, m_l_dot) = (0.5, 30.0);
    let exc_dot = [0.1 * W * 1e3, -0.2 * W * 1e3, 50.0];
    let m_dot = sinusoidal_motion_rate(&e, t, &exc_dot);
    let cj = contact_jacobian(&P, &e.at(t), x[0], x[2]);
    let rates = output_rates(&cj, &r, &x, m_l, m_l_dot, &m_dot);
    let omega_dot = (cj.value.m_r - m_l) / r.j;
    let along = |s: f64| {
        let es = Sinusoidal {
            w1_hat: e.w1_hat + s * exc_dot[0],
            w2_hat: e.w2_hat + s * exc_dot[1],
            phi_m: e.phi_m + s * exc_dot[2],
            ..e
        };
        let c = evaluate(&P, &es.at(t + s), x[0] + s * x[1], x[2] + s * omega_dot);
        let y = [c.f_rz, c.m_r, c.p_t, c.p_n, c.f_d1, c.f_d2];
        (y, (c.m_r - m_l - s * m_l_dot) / r.j)
    };
    let h = H / e.omega_s();
    let ((yp, dp), (ym, dm)) = (along(h), along(-h));
    let so = out_scale();
    for o in 0..NO {
        let fd = (yp[o] - ym[o]) / (2.0 * h);
        let tol = RTOL * fd.abs() + FLOOR * so[o] * e.omega_s();
        assert!(
            (rates.contact[o] - fd).abs() <= tol,
            "output {o}: {} vs {fd}",
            rates.contact[o]
        );
    }
    let fd = (dp - dm) / (2.0 * h);
    assert!((rates.der_omega_r - fd).abs() <= RTOL * fd.abs() + FLOOR * so[1] / r.j * e.omega_s());
    assert_eq!(rates.omega_r, omega_dot);
    // With modal inputs (excitation = 2) the rate is the importer's input
    // derivatives; held inputs and a rotor at rest give zero.
    let held = output_rates(
        &cj,
        &r,
        &[x[0], 0.0, x[2]],
        cj.value.m_r,
        0.0,
        &ModalMotion::default(),
    );
    assert!(held.contact.iter().all(|v| *v == 0.0) && held.der_omega_r == 0.0);
}
