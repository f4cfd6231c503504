//! Formulation (b): slowly varying phasors relative to the carrier phase θ.
//!
//! Every signal is written `x(t) = Im{X e^{jθ}} = X_s sin θ + X_c cos θ` with
//! `X = X_s + j X_c`. Each phase is the two-degree-of-freedom system
//! `M z̈ + D ż + K z = f` in z = (q, w), q the charge through L (see
//! [`PhaseParams::mdk`]). With `ż → jωZ + Ż` and `z̈ → −ω²Z + 2jωŻ` (Z̈
//! dropped: the slowly-varying-envelope approximation) it becomes
//!
//! `(2jωM + D) Ż = F̂ − (K − ω²M + jωD) Z`,
//!
//! first order and free of the carrier: its eigenvalues are the resonances'
//! detunings, not the carrier. The steady state (Ż = 0) is the exact harmonic
//! balance of the linear network; transients carry an error of order
//! |Z̈|/(ω|Ż|) ~ damping rate/ω and detuning/ω (see docs/stator.md).
//! The source enters through its fundamental: for the square wave (4/π)(V_dc/2).
//!
//! State layout (offset 4p for phase p): Q_s, Q_c (C), W_s, W_c (m); index 8 θ.
// Phase and matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::complex::{inv2, mat_mul, mat_vec, C64, M2};
use crate::params::{PhaseParams, StatorParams};
use crate::source::{self, Drive};
use std::f64::consts::PI;

/// Number of states.
pub const N: usize = 9;
pub const Q_S: usize = 0;
pub const Q_C: usize = 1;
pub const W_S: usize = 2;
pub const W_C: usize = 3;
pub const THETA: usize = 8;
/// State names, units, nominal magnitudes (rated operation, defaults).
pub const STATES: [(&str, &str, f64); N] = [
    ("q1_s", "C", 2e-6),
    ("q1_c", "C", 2e-6),
    ("w1_s", "m", 1e-6),
    ("w1_c", "m", 1e-6),
    ("q2_s", "C", 2e-6),
    ("q2_c", "C", 2e-6),
    ("w2_s", "m", 1e-6),
    ("w2_c", "m", 1e-6),
    ("theta", "rad", 1.0),
];

/// Index of state `s` (Q_S, Q_C, W_S, W_C) of phase p.
pub const fn idx(p: usize, s: usize) -> usize {
    4 * p + s
}

/// The contact FMU's fundamental-harmonic coefficients (its period-averaged
/// outputs): F_di(t) ≈ sin_i·sin θi + cos_i·cos θi, θ2 = θ1 + φm, N.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Coefficients {
    pub f_sin: [f64; 2],
    pub f_cos: [f64; 2],
}

/// Inputs of the envelope model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    pub drive: Drive,
    pub coeffs: Coefficients,
}

/// What the contact FMU takes: w1 = ŵ1 sin θ1, w2 = ŵ2 sin(θ1 + φm).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModalAmplitudes {
    /// ŵ1, ŵ2, m.
    pub w_hat: [f64; 2],
    /// φm = arg W2 − arg W1 folded into (−π, π], rad.
    pub phi_m: f64,
    /// Mode 1's own phase ahead of the carrier, θ1 = θ + phi_1, rad.
    pub phi_1: f64,
}

fn phasor_at(x: &[f64; N], p: usize, re: usize) -> C64 {
    C64::new(x[idx(p, re)], x[idx(p, re + 1)])
}

/// Displacement phasors W1, W2.
pub fn w_phasors(x: &[f64; N]) -> [C64; 2] {
    [phasor_at(x, 0, W_S), phasor_at(x, 1, W_S)]
}

/// Phasors → (ŵ1, ŵ2, φm): ŵi = |Wi|, φm = arg W2 − arg W1.
pub fn modal_amplitudes(x: &[f64; N]) -> ModalAmplitudes {
    let w = w_phasors(x);
    let phi_1 = w[0].arg();
    let mut phi_m = w[1].arg() - phi_1;
    if phi_m > PI {
        phi_m -= 2.0 * PI;
    } else if phi_m <= -PI {
        phi_m += 2.0 * PI;
    }
    ModalAmplitudes {
        w_hat: [w[0].abs(), w[1].abs()],
        phi_m,
        phi_1,
    }
}

/// Unit phasor of mode i's own phase, Wi/|Wi| (1 for Wi = 0, where the
/// contact's fundamental vanishes with ŵi anyway).
fn unit(w: C64) -> C64 {
    let r = w.abs();
    if r > 0.0 {
        w.scale(1.0 / r)
    } else {
        C64::new(1.0, 0.0)
    }
}

/// Coefficients → phasor forces: F̂i = (sin_i + j cos_i)·Wi/|Wi|. The sin part
/// is in phase with the displacement (a stiffness), the cos part with the
/// velocity jωW (a damping); ½ω Σ ŵi cos_i is the mean power the contact
/// returns to the stator.
pub fn phasor_forces(x: &[f64; N], c: &Coefficients) -> [C64; 2] {
    let w = w_phasors(x);
    [0, 1].map(|i| C64::new(c.f_sin[i], c.f_cos[i]) * unit(w[i]))
}

/// S = 2jωM + D and H = K − ω²M + jωD of one phase.
pub fn phase_matrices(ph: &PhaseParams, omega: f64) -> (M2, M2) {
    let (m, d, k) = ph.mdk();
    let mut s = [[C64::ZERO; 2]; 2];
    let mut h = [[C64::ZERO; 2]; 2];
    for r in 0..2 {
        for c in 0..2 {
            let mdiag = if r == c { m[r] } else { 0.0 };
            s[r][c] = C64::new(d[r][c], 2.0 * omega * mdiag);
            h[r][c] = C64::new(k[r][c] - omega * omega * mdiag, omega * d[r][c]);
        }
    }
    (s, h)
}

/// Right-hand side of the envelope model.
pub fn rhs(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [f64; N] {
    let omega = inp.drive.omega();
    let forces = phasor_forces(x, &inp.coeffs);
    let mut dx = [0.0; N];
    for q in 0..2 {
        let zd = phase_zdot(
            &p.phase[q],
            omega,
            x,
            q,
            source::phasor(&inp.drive, q),
            forces[q],
        );
        dx[idx(q, Q_S)] = zd[0].re;
        dx[idx(q, Q_C)] = zd[0].im;
        dx[idx(q, W_S)] = zd[1].re;
        dx[idx(q, W_C)] = zd[1].im;
    }
    dx[THETA] = omega;
    dx
}

/// Ż = S⁻¹(F̂ − H Z) of one phase, F̂ = (V̂_s, F̂_d).
pub fn phase_zdot(
    ph: &PhaseParams,
    omega: f64,
    x: &[f64; N],
    q: usize,
    v_s: C64,
    f_d: C64,
) -> [C64; 2] {
    let (s, h) = phase_matrices(ph, omega);
    let z = [phasor_at(x, q, Q_S), phasor_at(x, q, W_S)];
    let hz = mat_vec(&h, z);
    mat_vec(&inv2(&s), [v_s - hz[0], f_d - hz[1]])
}

/// Exact ∂f/∂f_s and ∂f/∂Δ (the phase shift) at (x, inp), the contact
/// coefficients held. With Ż = S⁻¹(F̂ − H Z), S = 2jωM + D,
/// H = K − ω²M + jωD and F̂ independent of ω:
/// ∂Ż/∂ω = −S⁻¹(2jM Ż + (jD − 2ωM) Z), θ̇ = ω, ω = 2π f_s; the source
/// phasor of phase 2 turns with Δ, ∂V̂₂/∂Δ = jV̂₂ (phase 1's does not).
pub fn frequency_and_shift_rates(
    p: &StatorParams,
    x: &[f64; N],
    inp: &Inputs,
) -> ([f64; N], [f64; N]) {
    let omega = inp.drive.omega();
    let dx = rhs(p, x, inp);
    let (mut per_f_s, mut per_shift) = ([0.0; N], [0.0; N]);
    let put = |out: &mut [f64; N], q: usize, d: [C64; 2]| {
        (out[idx(q, Q_S)], out[idx(q, Q_C)]) = (d[0].re, d[0].im);
        (out[idx(q, W_S)], out[idx(q, W_C)]) = (d[1].re, d[1].im);
    };
    for q in 0..2 {
        let ph = &p.phase[q];
        let (s, _) = phase_matrices(ph, omega);
        let s_inv = inv2(&s);
        let (m, d, _) = ph.mdk();
        let z = [phasor_at(x, q, Q_S), phasor_at(x, q, W_S)];
        let zd = [phasor_at(&dx, q, Q_S), phasor_at(&dx, q, W_S)];
        let b: [C64; 2] = std::array::from_fn(|r| {
            let mut v = C64::new(0.0, 2.0 * m[r]) * zd[r];
            for (c, zc) in z.iter().enumerate() {
                let mdiag = if r == c { m[r] } else { 0.0 };
                v = v + C64::new(-2.0 * omega * mdiag, d[r][c]) * *zc;
            }
            v.scale(-std::f64::consts::TAU)
        });
        put(&mut per_f_s, q, mat_vec(&s_inv, b));
        if q == 1 {
            let v = source::phasor(&inp.drive, q);
            put(&mut per_shift, q, mat_vec(&s_inv, [C64::J * v, C64::ZERO]));
        }
    }
    per_f_s[THETA] = std::f64::consts::TAU;
    (per_f_s, per_shift)
}

/// Exact Jacobian ∂f/∂x with the contact coefficients held (as inputs).
/// Linear part −S⁻¹H; the force phasors turn with Wi/|Wi|, which adds
/// S⁻¹·∂F̂/∂W (set to 0 at Wi = 0, where that direction is undefined).
/// The right-hand side does not depend on θ.
pub fn jacobian(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [[f64; N]; N] {
    let omega = inp.drive.omega();
    let mut j = [[0.0; N]; N];
    let w = w_phasors(x);
    for q in 0..2 {
        let (s, h) = phase_matrices(&p.phase[q], omega);
        let si = inv2(&s);
        let mut g = mat_mul(&si, &h);
        for row in g.iter_mut() {
            for e in row.iter_mut() {
                *e = -*e;
            }
        }
        for r in 0..2 {
            for c in 0..2 {
                put_complex(&mut j, 4 * q + 2 * r, 4 * q + 2 * c, g[r][c]);
            }
        }
        let (ws, wc, rr) = (w[q].re, w[q].im, w[q].abs());
        if rr > 0.0 {
            let f = C64::new(inp.coeffs.f_sin[q], inp.coeffs.f_cos[q]);
            let r3 = rr * rr * rr;
            let du = [
                C64::new(wc * wc / r3, -ws * wc / r3),
                C64::new(-ws * wc / r3, ws * ws / r3),
            ];
            for (col, dui) in du.iter().enumerate() {
                let df = f * *dui;
                for r in 0..2 {
                    let v = si[r][1] * df;
                    j[4 * q + 2 * r][idx(q, W_S) + col] += v.re;
                    j[4 * q + 2 * r + 1][idx(q, W_S) + col] += v.im;
                }
            }
        }
    }
    j
}

/// The real 2×2 block of multiplication by the complex a, at (row, col).
fn put_complex(j: &mut [[f64; N]; N], row: usize, col: usize, a: C64) {
    j[row][col] = a.re;
    j[row][col + 1] = -a.im;
    j[row + 1][col] = a.im;
    j[row + 1][col + 1] = a.re;
}

/// All phasors of one phase (relative to θ).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhasePhasors {
    /// Inverter current Î = jωQ + Q̇, A.
    pub i_l: C64,
    /// Source fundamental V̂_s, V.
    pub v_s: C64,
    /// Ceramic terminal voltage Û = (Q − αW)/C_p + R_s(Î − αV̂), V.
    pub u: C64,
    /// Displacement Ŵ (m) and velocity V̂ = jωW + Ẇ (m/s).
    pub w: C64,
    pub w_dot: C64,
    /// Contact force phasor F̂_d, N.
    pub f_d: C64,
}

/// Phasors of both phases.
pub fn phasors(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [PhasePhasors; 2] {
    phasors_with_rhs(p, x, inp, &rhs(p, x, inp))
}

/// [`phasors`] from the derivative `dx` = [`rhs`]`(p, x, inp)` already
/// evaluated (a caller that needs both computes it once: USMDrive's
/// right-hand side with its ledger's powers).
pub fn phasors_with_rhs(
    p: &StatorParams,
    x: &[f64; N],
    inp: &Inputs,
    dx: &[f64; N],
) -> [PhasePhasors; 2] {
    let omega = inp.drive.omega();
    let forces = phasor_forces(x, &inp.coeffs);
    let jw = C64::new(0.0, omega);
    [0, 1].map(|q| {
        let ph = &p.phase[q];
        let qz = phasor_at(x, q, Q_S);
        let wz = phasor_at(x, q, W_S);
        let i_l = jw * qz + phasor_at(dx, q, Q_S);
        let w_dot = jw * wz + phasor_at(dx, q, W_S);
        let u_c = (qz - wz.scale(ph.alpha)).scale(1.0 / ph.c_p);
        PhasePhasors {
            i_l,
            v_s: source::phasor(&inp.drive, q),
            u: u_c + (i_l - w_dot.scale(ph.alpha)).scale(ph.r_s),
            w: wz,
            w_dot,
            f_d: forces[q],
        }
    })
}

/// Carrier-period means of the power flows (same signs as
/// [`crate::instantaneous::Powers`]): ⟨a b⟩ = ½ Re{A B*}.
pub fn powers(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [crate::instantaneous::Powers; 2] {
    powers_of(p, &phasors(p, x, inp))
}

/// [`powers`] from the phasors `ph` = [`phasors`]`(p, x, inp)` already
/// evaluated.
pub fn powers_of(p: &StatorParams, ph: &[PhasePhasors; 2]) -> [crate::instantaneous::Powers; 2] {
    [0, 1].map(|q| {
        let pp = &p.phase[q];
        let z = &ph[q];
        let i_c = z.i_l - z.w_dot.scale(pp.alpha);
        crate::instantaneous::Powers {
            p_in: 0.5 * (z.v_s * z.i_l.conj()).re,
            p_copper: 0.5 * pp.r_l * z.i_l.norm_sqr(),
            p_dielectric: 0.5 * pp.r_s * i_c.norm_sqr(),
            p_damping: 0.5 * pp.d * z.w_dot.norm_sqr(),
            p_contact: -0.5 * (z.f_d * z.w_dot.conj()).re,
        }
    })
}

/// Mean power into the contact as the contact FMU defines it from its
/// coefficients, −½ω(ŵ1 F_d1_cos + ŵ2 F_d2_cos) = ⟨p_n + p_t⟩ (velocity jωW).
pub fn contact_power_from_coefficients(x: &[f64; N], inp: &Inputs) -> f64 {
    let a = modal_amplitudes(x);
    -0.5 * inp.drive.omega() * (a.w_hat[0] * inp.coeffs.f_cos[0] + a.w_hat[1] * inp.coeffs.f_cos[1])
}

/// Stored energy per phase of the envelope model, J:
/// E = ¼(|Q − αW|²/C_p + k|W|² + ω²(L|Q|² + m|W|²)), i.e. ¼(Zᴴ K Z + ω² Zᴴ M Z).
/// In steady state (Ż = 0) it is the carrier-period mean of the
/// instantaneous ½(L i² + C_p u_C² + m ẇ² + k w²); in a transient it is the
/// energy the envelope equation itself conserves: with V = jωZ + Ż,
/// ½Re{Vᴴ F̂} = ½ Vᴴ D V + dE/dt holds exactly for
/// (2jωM + D) Ż = F̂ − (K − ω²M + jωD) Z at a held ω, so P_in = losses +
/// P_contact + dE/dt with the powers of [`powers`] (the mean ¼ m|V|² with
/// the full velocity would not: the dropped Z̈ leaves a remainder of order
/// damping rate/ω, 3e-4 of the input over a start-up).
pub fn stored_energy(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [f64; 2] {
    let w2 = inp.drive.omega().powi(2);
    [0, 1].map(|q| {
        let pp = &p.phase[q];
        let (qz, wz) = (phasor_at(x, q, Q_S), phasor_at(x, q, W_S));
        let q_c = qz - wz.scale(pp.alpha);
        0.25 * (q_c.norm_sqr() / pp.c_p
            + pp.k * wz.norm_sqr()
            + w2 * (pp.l * qz.norm_sqr() + pp.m * wz.norm_sqr()))
    })
}

/// Instantaneous value Im{X e^{jθ}} of a phasor at carrier phase θ.
pub fn at(x: C64, theta: f64) -> f64 {
    x.re * theta.sin() + x.im * theta.cos()
}

/// Instantaneous modal motion (w_i, ẇ_i) reconstructed at the state's carrier
/// phase θ: what an envelope stator gives a contact FMU with excitation = 2.
pub fn modal_motion(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [(f64, f64); 2] {
    let ph = phasors(p, x, inp);
    [0, 1].map(|q| (at(ph[q].w, x[THETA]), at(ph[q].w_dot, x[THETA])))
}

/// Closed-form steady state (Ż = 0) with a linear modal load F_d = −k_c w − d_c ẇ
/// on each mode: solves (H + diag(0, k_c + jωd_c)) Z = (V̂_s, 0). Returns the
/// envelope state.
pub fn steady_state_linear_load(
    p: &StatorParams,
    drive: &Drive,
    k_c: f64,
    d_c: f64,
    theta: f64,
) -> [f64; N] {
    let omega = drive.omega();
    let mut x = [0.0; N];
    for q in 0..2 {
        let (_, mut h) = phase_matrices(&p.phase[q], omega);
        h[1][1] = h[1][1] + C64::new(k_c, omega * d_c);
        let z = mat_vec(&inv2(&h), [source::phasor(drive, q), C64::ZERO]);
        x[idx(q, Q_S)] = z[0].re;
        x[idx(q, Q_C)] = z[0].im;
        x[idx(q, W_S)] = z[1].re;
        x[idx(q, W_C)] = z[1].im;
    }
    x[THETA] = theta;
    x
}

/// Coefficients the contact would return for the linear load −k_c w − d_c ẇ
/// under steady motion at ω: sin part −k_c ŵi, cos part −d_c ω ŵi.
pub fn linear_load_coefficients(x: &[f64; N], omega: f64, k_c: f64, d_c: f64) -> Coefficients {
    let a = modal_amplitudes(x);
    Coefficients {
        f_sin: a.w_hat.map(|w| -k_c * w),
        f_cos: a.w_hat.map(|w| -d_c * omega * w),
    }
}
