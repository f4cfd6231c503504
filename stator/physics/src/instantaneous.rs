//! Formulation (a): every carrier period resolved.
//!
//! Per phase p (offset 4p), the state is (i_L, u_C, w, ẇ):
//! - `L di/dt = v_s − R_L i − u`, with the terminal voltage `u = u_C + R_s (i − α ẇ)`
//! - `C_p du_C/dt = i − α ẇ` (the ceramic's clamped capacitance takes what the
//!   motional current α ẇ leaves)
//! - `m ẅ + d ẇ + k w = α u + F_d` (the contact's modal force F_d adds here)
//!
//! and `θ̇ = 2π f_s` (index 8) carries the switching phase, so a change of
//! f_s never makes the source jump. Apart from v_s(θ) the model is linear.
// Phase and matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::params::{PhaseParams, StatorParams, Waveform};
use crate::source::{self, Drive};

/// Number of states.
pub const N: usize = 9;
/// Offsets within a phase block.
pub const I_L: usize = 0;
pub const U_C: usize = 1;
pub const W: usize = 2;
pub const W_DOT: usize = 3;
/// Index of the carrier phase θ.
pub const THETA: usize = 8;
/// State names, units, nominal magnitudes (rated operation, defaults).
pub const STATES: [(&str, &str, f64); N] = [
    ("i1", "A", 0.6),
    ("uC1", "V", 150.0),
    ("w1", "m", 1e-6),
    ("w1_dot", "m/s", 0.3),
    ("i2", "A", 0.6),
    ("uC2", "V", 150.0),
    ("w2", "m", 1e-6),
    ("w2_dot", "m/s", 0.3),
    ("theta", "rad", 1.0),
];

/// Index of state `s` (I_L, U_C, W, W_DOT) of phase p.
pub const fn idx(p: usize, s: usize) -> usize {
    4 * p + s
}

/// Inputs of the instantaneous model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    pub drive: Drive,
    /// Contact's instantaneous modal forces F_d1, F_d2, N.
    pub f_d: [f64; 2],
}

fn terminal_voltage(ph: &PhaseParams, i: f64, u_c: f64, w_dot: f64) -> f64 {
    u_c + ph.r_s * (i - ph.alpha * w_dot)
}

/// Right-hand side ẋ = f(x, inputs).
pub fn rhs(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [f64; N] {
    let mut dx = [0.0; N];
    for q in 0..2 {
        let v_s = source::voltage(p.waveform, &inp.drive, x[THETA], q);
        let b = phase_rhs(&p.phase[q], x, q, v_s, inp.f_d[q]);
        dx[4 * q..4 * q + 4].copy_from_slice(&b);
    }
    dx[THETA] = inp.drive.omega();
    dx
}

/// One phase's derivatives with its source voltage v_s given: what an
/// integrator that treats the square wave's switching as events calls
/// between switchings.
pub fn phase_rhs(ph: &PhaseParams, x: &[f64; N], q: usize, v_s: f64, f_d: f64) -> [f64; 4] {
    let (i, u_c, w, wd) = (
        x[idx(q, I_L)],
        x[idx(q, U_C)],
        x[idx(q, W)],
        x[idx(q, W_DOT)],
    );
    let u = terminal_voltage(ph, i, u_c, wd);
    [
        (v_s - ph.r_l * i - u) / ph.l,
        (i - ph.alpha * wd) / ph.c_p,
        wd,
        (ph.alpha * u - ph.k * w - ph.d * wd + f_d) / ph.m,
    ]
}

/// The constant 4×4 system matrix of one phase (state order i, u_C, w, ẇ).
pub fn phase_matrix(ph: &PhaseParams) -> [[f64; 4]; 4] {
    let (a, rs) = (ph.alpha, ph.r_s);
    [
        [-(ph.r_l + rs) / ph.l, -1.0 / ph.l, 0.0, a * rs / ph.l],
        [1.0 / ph.c_p, 0.0, 0.0, -a / ph.c_p],
        [0.0, 0.0, 0.0, 1.0],
        [
            a * rs / ph.m,
            a / ph.m,
            -ph.k / ph.m,
            -(ph.d + a * a * rs) / ph.m,
        ],
    ]
}

/// Exact ∂f/∂Δ (the phase shift): phase 2's source moves with its carrier
/// θ + Δ, so the fundamental's ∂v_s2/∂θ / L2 enters di2/dt; the square
/// wave's levels are discrete states (its switching instants events): 0.
pub fn shift_rate(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [f64; N] {
    let mut shift = [0.0; N];
    if p.waveform == Waveform::Fundamental {
        let dv = source::dvoltage_dtheta(p.waveform, &inp.drive, x[THETA], 1);
        shift[idx(1, I_L)] = dv / p.phase[1].l;
    }
    shift
}

/// Exact Jacobian ∂f/∂x (row = equation). Block-diagonal in the phases; the
/// θ column holds ∂v_s/∂θ / L (zero between the square wave's switchings).
pub fn jacobian(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [[f64; N]; N] {
    let mut j = [[0.0; N]; N];
    for q in 0..2 {
        let a = phase_matrix(&p.phase[q]);
        for r in 0..4 {
            for c in 0..4 {
                j[4 * q + r][4 * q + c] = a[r][c];
            }
        }
        j[idx(q, I_L)][THETA] =
            source::dvoltage_dtheta(p.waveform, &inp.drive, x[THETA], q) / p.phase[q].l;
    }
    j
}

/// Power flows of one phase, W. Sign: p_in flows from the inverter into the
/// phase; the losses and p_contact (power the stator gives to the contact,
/// −F_d ẇ) are positive when leaving the stator.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Powers {
    pub p_in: f64,
    pub p_copper: f64,
    pub p_dielectric: f64,
    pub p_damping: f64,
    pub p_contact: f64,
}

impl Powers {
    /// p_in − losses − p_contact: equals dE/dt.
    pub fn net(&self) -> f64 {
        self.p_in - self.p_copper - self.p_dielectric - self.p_damping - self.p_contact
    }
}

/// Instantaneous power flows per phase.
pub fn powers(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [Powers; 2] {
    let mut out = [Powers::default(); 2];
    for q in 0..2 {
        let v_s = source::voltage(p.waveform, &inp.drive, x[THETA], q);
        out[q] = phase_powers(&p.phase[q], x, q, v_s, inp.f_d[q]);
    }
    out
}

/// [`powers`] of one phase with v_s given.
pub fn phase_powers(ph: &PhaseParams, x: &[f64; N], q: usize, v_s: f64, f_d: f64) -> Powers {
    let (i, wd) = (x[idx(q, I_L)], x[idx(q, W_DOT)]);
    let i_c = i - ph.alpha * wd;
    Powers {
        p_in: v_s * i,
        p_copper: ph.r_l * i * i,
        p_dielectric: ph.r_s * i_c * i_c,
        p_damping: ph.d * wd * wd,
        p_contact: -f_d * wd,
    }
}

/// Stored energy per phase, J: ½L i² + ½C_p u_C² + ½m ẇ² + ½k w².
pub fn stored_energy(p: &StatorParams, x: &[f64; N]) -> [f64; 2] {
    let mut e = [0.0; 2];
    for q in 0..2 {
        let ph = &p.phase[q];
        let (i, u_c, w, wd) = (
            x[idx(q, I_L)],
            x[idx(q, U_C)],
            x[idx(q, W)],
            x[idx(q, W_DOT)],
        );
        e[q] = 0.5 * (ph.l * i * i + ph.c_p * u_c * u_c + ph.m * wd * wd + ph.k * w * w);
    }
    e
}

/// Outputs of one phase.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseOutputs {
    /// Inverter (inductor) current, A.
    pub i_l: f64,
    /// Inverter output voltage v_s, V.
    pub v_s: f64,
    /// Terminal voltage u of the ceramic, V.
    pub u: f64,
    /// Modal displacement w and velocity ẇ, m and m/s.
    pub w: f64,
    pub w_dot: f64,
}

/// Outputs of both phases.
pub fn outputs(p: &StatorParams, x: &[f64; N], inp: &Inputs) -> [PhaseOutputs; 2] {
    let mut o = [PhaseOutputs::default(); 2];
    for q in 0..2 {
        let ph = &p.phase[q];
        let (i, u_c, wd) = (x[idx(q, I_L)], x[idx(q, U_C)], x[idx(q, W_DOT)]);
        o[q] = PhaseOutputs {
            i_l: i,
            v_s: source::voltage(p.waveform, &inp.drive, x[THETA], q),
            u: terminal_voltage(ph, i, u_c, wd),
            w: x[idx(q, W)],
            w_dot: wd,
        };
    }
    o
}
