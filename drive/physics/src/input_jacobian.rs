//! ∂f/∂u: the right-hand side's derivatives with respect to the inputs
//! (V_dc, f_s, phase_shift, F_N, M_L, V_ratio2; [`input`] order), exact, for the
//! FMU's directional derivatives with inputs as knowns.
//!
//! Envelope: the source phasors V̂_q = (2V_dc/π) e^{jΔ_q} are linear in
//! V_dc (phase 2's in V_ratio2 too) and turn with Δ (phase 2); f_s moves S = 2jωM + D and
//! H = K − ω²M + jωD (∂Ż/∂ω = S⁻¹(∂F̂/∂ω − 2jM Ż − (jD − 2ωM) Z)), the
//! contact's averages (`period_average_jacobian`'s f_s column) and θ̇.
//! Instantaneous: the source voltage's V_dc and Δ (fundamental: the
//! square wave's levels are discrete states, its switching instants move
//! with Δ as events), θ̇ = 2π f_s; F_N and M_L enter (9), (10) linearly.
// Matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::{envelope, instantaneous, state, stator_x, DriveParams, Formulation, Inputs, N};
use std::f64::consts::TAU;
use usm_contact_physics::average::AvgVar;
use usm_stator_physics::complex::{inv2, mat_vec, C64};
use usm_stator_physics::envelope as env;
use usm_stator_physics::instantaneous::{idx, I_L};
use usm_stator_physics::{source, Waveform};

/// Number of inputs.
pub const NU: usize = 6;
/// Column of each input.
pub mod input {
    pub const V_DC: usize = 0;
    pub const F_S: usize = 1;
    pub const PHASE_SHIFT: usize = 2;
    pub const F_N: usize = 3;
    pub const M_L: usize = 4;
    pub const V_RATIO2: usize = 5;
}

/// ∂f/∂u at (x, u): rows in [`crate::state`] order, columns [`input`].
pub fn input_jacobian(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> [[f64; NU]; N] {
    let mut j = [[0.0; NU]; N];
    match p.formulation {
        Formulation::Envelope => envelope_columns(p, u, x, &mut j),
        Formulation::Instantaneous => instantaneous_columns(p, u, level, x, &mut j),
    }
    j[state::THETA][input::F_S] = TAU;
    j[state::W_R_DOT][input::F_N] = -1.0 / p.rotor.m_r;
    j[state::OMEGA_R][input::M_L] = -1.0 / p.rotor.j;
    j
}

/// Adds the complex derivative `d` of phase q's (Q̇, Ẇ) to column `col`.
fn put(j: &mut [[f64; NU]; N], q: usize, col: usize, d: [C64; 2]) {
    for (r, v) in d.iter().enumerate() {
        j[4 * q + 2 * r][col] += v.re;
        j[4 * q + 2 * r + 1][col] += v.im;
    }
}

fn envelope_columns(p: &DriveParams, u: &Inputs, x: &[f64; N], j: &mut [[f64; NU]; N]) {
    let xs = stator_x(x);
    let a = env::modal_amplitudes(&xs);
    let aj = envelope::average_jacobian(
        p,
        &envelope::excitation(u, &a),
        x[state::W_R],
        x[state::OMEGA_R],
    );
    let inp = envelope::stator_inputs(u, envelope::coefficients(&aj.avg, a.phi_m));
    let dx = env::rhs(&p.stator, &xs, &inp);
    let omega = u.drive().omega();
    let unit_drive = source::Drive {
        v_dc: 1.0,
        ..u.drive()
    };
    let w = env::w_phasors(&xs);
    // ∂(envelope coefficients)/∂f_s: mode 2's turned by φm (held here)
    let (s, c) = a.phi_m.sin_cos();
    let d = |o: usize| aj.d[o][AvgVar::F_S];
    let dc = [
        C64::new(d(5), d(4)),
        C64::new(d(7) * c + d(6) * s, d(6) * c - d(7) * s),
    ];
    for q in 0..2 {
        let ph = &p.stator.phase[q];
        let (sm, _) = env::phase_matrices(ph, omega);
        let si = inv2(&sm);
        let v1 = source::phasor(&unit_drive, q);
        put(j, q, input::V_DC, mat_vec(&si, [v1, C64::ZERO]));
        if q == 1 {
            // V̂_2 is linear in V_ratio2
            let at_unit_ratio = source::Drive {
                v_ratio2: 1.0,
                ..u.drive()
            };
            let v2 = source::phasor(&at_unit_ratio, q);
            put(j, q, input::V_RATIO2, mat_vec(&si, [v2, C64::ZERO]));
            let v = source::phasor(&u.drive(), q);
            put(
                j,
                q,
                input::PHASE_SHIFT,
                mat_vec(&si, [C64::J * v, C64::ZERO]),
            );
        }
        let (m, dmat, _) = ph.mdk();
        let z = [
            C64::new(xs[4 * q], xs[4 * q + 1]),
            C64::new(xs[4 * q + 2], xs[4 * q + 3]),
        ];
        let zd = [
            C64::new(dx[4 * q], dx[4 * q + 1]),
            C64::new(dx[4 * q + 2], dx[4 * q + 3]),
        ];
        let norm = w[q].abs();
        let unit = if norm > 0.0 {
            w[q].scale(1.0 / norm)
        } else {
            C64::new(1.0, 0.0)
        };
        // ∂Ż/∂f_s = S⁻¹(∂F̂/∂f_s − 2π(∂S/∂ω Ż + ∂H/∂ω Z)), ∂S/∂ω = 2jM,
        // ∂H/∂ω = jD − 2ωM
        let b: [C64; 2] = std::array::from_fn(|r| {
            let mut v = C64::new(0.0, 2.0 * m[r]) * zd[r];
            for k in 0..2 {
                let mdiag = if r == k { m[r] } else { 0.0 };
                v = v + C64::new(-2.0 * omega * mdiag, dmat[r][k]) * z[k];
            }
            let force = if r == 1 { dc[q] * unit } else { C64::ZERO };
            force - v.scale(TAU)
        });
        let per_fs = mat_vec(&si, b);
        put(j, q, input::F_S, per_fs);
    }
    j[state::W_R_DOT][input::F_S] = aj.d[0][AvgVar::F_S] / p.rotor.m_r;
    j[state::OMEGA_R][input::F_S] = aj.d[1][AvgVar::F_S] / p.rotor.j;
}

fn instantaneous_columns(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
    j: &mut [[f64; NU]; N],
) {
    let theta = x[state::THETA];
    let unit = Inputs { v_dc: 1.0, ..*u };
    let unit_ratio = Inputs {
        v_ratio2: 1.0,
        ..*u
    };
    for q in 0..2 {
        let l = p.stator.phase[q].l;
        j[idx(q, I_L)][input::V_DC] = instantaneous::source_voltage(p, &unit, level, theta, q) / l;
        if q == 1 {
            j[idx(q, I_L)][input::V_RATIO2] =
                instantaneous::source_voltage(p, &unit_ratio, level, theta, q) / l;
        }
        if q == 1 && p.stator.waveform == Waveform::Fundamental {
            let dv = source::dvoltage_dtheta(Waveform::Fundamental, &u.drive(), theta, q);
            j[idx(q, I_L)][input::PHASE_SHIFT] = dv / l;
        }
    }
}
