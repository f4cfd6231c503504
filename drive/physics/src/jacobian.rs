//! Exact Jacobians ∂f/∂x of the coupled system (row = equation, column =
//! state, [`crate::state`] order), composed from the parts' exact ones:
//! the stator's (`envelope::jacobian`, `instantaneous::jacobian`, with the
//! contact's forces held) plus the contact's dependence on the states
//! through the chain rule — `period_average_jacobian` chained through
//! ŵ_i = |W_i|, φm = arg W2 − arg W1 and the turn of F̂_2 onto mode 2's
//! phase (formulation 2), `contact_jacobian` at the modal motion
//! (formulation 1) — and the rotor's (9), (10).
// Matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::{envelope, instantaneous, state, stator_x, DriveParams, Formulation, Inputs, N};
use usm_contact_physics::average::AvgVar;
use usm_contact_physics::jacobian::{contact_jacobian, Out, Var};
use usm_stator_physics::complex::{inv2, C64};
use usm_stator_physics::envelope::{self as env, W_C, W_S};
use usm_stator_physics::instantaneous::{self as inst, idx, W, W_DOT};

/// A full Jacobian of the drive.
pub type Matrix = [[f64; N]; N];

/// The eigenvalues λ = (Re, Im) of [`jacobian`] at (x, u): the modes of
/// the linearisation, whose fastest sets an explicit importer's step limit
/// (θ and φ_R enter no derivative: eigenvalues 0).
pub fn eigenvalues(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Vec<(f64, f64)> {
    let j = jacobian(p, u, x);
    let l = nalgebra::SMatrix::<f64, N, N>::from_fn(|r, c| j[r][c]).complex_eigenvalues();
    l.iter().map(|l| (l.re, l.im)).collect()
}

/// ∂f/∂x of the chosen formulation at (x, u); `level` as in [`crate::rhs`]
/// (the square wave's levels do not enter it: between switchings the
/// source is constant).
pub fn jacobian(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Matrix {
    jacobian_work(p, u, x).0
}

/// [`jacobian`] and its work units beyond one evaluation, for the
/// stepper's budget: the envelope's average's Jacobian
/// (`envelope::average_jacobian_counted`); formulation 1's closed form
/// costs about one evaluation, 0.
pub fn jacobian_work(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> (Matrix, u64) {
    match p.formulation {
        Formulation::Envelope => envelope_jacobian_work(p, u, x),
        Formulation::Instantaneous => (instantaneous_jacobian(p, u, x), 0),
    }
}

/// The stator's 9×9 block into the drive's matrix.
fn put_stator(j: &mut Matrix, js: &[[f64; 9]; 9]) {
    for r in 0..9 {
        j[r][..9].copy_from_slice(&js[r]);
    }
}

/// The rotor's rows (9), (10) and φ̇_R = ω_R, with ∂F_Rz/∂x and ∂M_R/∂x.
fn put_rotor(j: &mut Matrix, p: &DriveParams, df_rz: &[f64; N], dm_r: &[f64; N]) {
    let r = &p.rotor;
    j[state::W_R][state::W_R_DOT] = 1.0;
    for c in 0..N {
        j[state::W_R_DOT][c] = df_rz[c] / r.m_r;
        j[state::OMEGA_R][c] = dm_r[c] / r.j;
    }
    j[state::W_R_DOT][state::W_R_DOT] -= r.d_z / r.m_r;
    j[state::PHI_R][state::OMEGA_R] = 1.0;
}

/// Formulation 2.
pub fn envelope_jacobian(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Matrix {
    envelope_jacobian_work(p, u, x).0
}

/// [`envelope_jacobian`] and its work units.
fn envelope_jacobian_work(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> (Matrix, u64) {
    let xs = stator_x(x);
    let a = env::modal_amplitudes(&xs);
    let exc = envelope::excitation(u, &a);
    let (aj, work) = envelope::average_jacobian_counted(p, &exc, x[state::W_R], x[state::OMEGA_R]);
    let coeffs = envelope::coefficients(&aj.avg, a.phi_m);
    let inp = envelope::stator_inputs(u, coeffs);
    let mut j = [[0.0; N]; N];
    put_stator(&mut j, &env::jacobian(&p.stator, &xs, &inp));
    // ∂(w_R, ω_R, ŵ1, ŵ2, φm)/∂x: the average's variables from the states.
    let dvar = average_variables(&xs);
    // ∂(any average)/∂x for average row o (Averaged's field order).
    let d_avg = |o: usize| -> [f64; N] {
        std::array::from_fn(|c| (0..5).map(|v| aj.d[o][v] * dvar[v][c]).sum())
    };
    // The coefficients on each mode's own phase: mode 2's turned by φm,
    // e2_sin = s2 c + c2 s, e2_cos = c2 c − s2 s (Averaged::envelope).
    let (s, c) = a.phi_m.sin_cos();
    let [d1c, d1s, d2c, d2s] = [4, 5, 6, 7].map(d_avg);
    let dphi = dvar[AvgVar::PHI_M];
    let d_e2_sin: [f64; N] =
        std::array::from_fn(|k| d2s[k] * c + d2c[k] * s + coeffs.f_cos[1] * dphi[k]);
    let d_e2_cos: [f64; N] =
        std::array::from_fn(|k| d2c[k] * c - d2s[k] * s - coeffs.f_sin[1] * dphi[k]);
    let d_coeff = [[d1s, d1c], [d_e2_sin, d_e2_cos]];
    let omega = u.drive().omega();
    let w = env::w_phasors(&xs);
    for q in 0..2 {
        let (sm, _) = env::phase_matrices(&p.stator.phase[q], omega);
        let si = inv2(&sm);
        let unit = unit_phasor(w[q]);
        // ∂Ż/∂f_sin = S⁻¹ e₂ u, ∂Ż/∂f_cos = S⁻¹ e₂ (j u) (F̂ = (f_sin + j f_cos) u)
        for (k, dir) in [unit, C64::J * unit].into_iter().enumerate() {
            for r in 0..2 {
                let v = si[r][1] * dir;
                for col in 0..N {
                    let dc = d_coeff[q][k][col];
                    j[4 * q + 2 * r][col] += v.re * dc;
                    j[4 * q + 2 * r + 1][col] += v.im * dc;
                }
            }
        }
    }
    put_rotor(&mut j, p, &d_avg(0), &d_avg(1));
    (j, work)
}

/// W/|W|, 1 for W = 0 (as `envelope::phasor_forces`).
fn unit_phasor(w: C64) -> C64 {
    let r = w.abs();
    if r > 0.0 {
        w.scale(1.0 / r)
    } else {
        C64::new(1.0, 0.0)
    }
}

/// Rows ∂v/∂x of the period average's first five variables (w_R, ω_R, ŵ1,
/// ŵ2, φm; [`AvgVar`] order): ŵ_i = |W_i|, φm = arg W2 − arg W1 (0 rows
/// where W_i = 0, where they are not differentiable).
fn average_variables(xs: &[f64; 9]) -> [[f64; N]; 5] {
    let mut d = [[0.0; N]; 5];
    d[AvgVar::W_R][state::W_R] = 1.0;
    d[AvgVar::OMEGA_R][state::OMEGA_R] = 1.0;
    for q in 0..2 {
        let (ws, wc) = (xs[4 * q + W_S], xs[4 * q + W_C]);
        let r2 = ws * ws + wc * wc;
        if r2 == 0.0 {
            continue;
        }
        let r = r2.sqrt();
        let row = [AvgVar::W1_HAT, AvgVar::W2_HAT][q];
        d[row][4 * q + W_S] = ws / r;
        d[row][4 * q + W_C] = wc / r;
        let sign = if q == 0 { -1.0 } else { 1.0 };
        d[AvgVar::PHI_M][4 * q + W_S] = -sign * wc / r2;
        d[AvgVar::PHI_M][4 * q + W_C] = sign * ws / r2;
    }
    d
}

/// Formulation 1.
pub fn instantaneous_jacobian(p: &DriveParams, u: &Inputs, x: &[f64; N]) -> Matrix {
    let xs = stator_x(x);
    let m = instantaneous::modal_motion(x);
    let cj = contact_jacobian(&p.contact, &m, x[state::W_R], x[state::OMEGA_R]);
    let inp = inst::Inputs {
        drive: u.drive(),
        f_d: [cj.value.f_d1, cj.value.f_d2],
    };
    let mut j = [[0.0; N]; N];
    put_stator(&mut j, &inst::jacobian(&p.stator, &xs, &inp));
    // the contact's variables as states
    let col = |v: usize| match v {
        Var::W_R => state::W_R,
        Var::OMEGA_R => state::OMEGA_R,
        Var::W1 => idx(0, W),
        Var::W2 => idx(1, W),
        Var::W1_DOT => idx(0, W_DOT),
        _ => idx(1, W_DOT),
    };
    let d_out = |o: usize| -> [f64; N] {
        let mut d = [0.0; N];
        for v in 0..6 {
            d[col(v)] += cj.d[o][v];
        }
        d
    };
    for (q, o) in [(0, Out::F_D1), (1, Out::F_D2)] {
        let d = d_out(o);
        let mass = p.stator.phase[q].m;
        for c in 0..N {
            j[idx(q, W_DOT)][c] += d[c] / mass;
        }
    }
    put_rotor(&mut j, p, &d_out(Out::F_RZ), &d_out(Out::M_R));
    j
}
