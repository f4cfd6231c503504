//! Exact propagation of the linear stator over an interval with held inputs.
//!
//! Between the square wave's switching instants, and for a held switching
//! frequency, both formulations are linear and time-invariant once the
//! held inputs are made states with zero derivative: `ż = M z`, so
//! `z(t + τ) = e^{Mτ} z(t)` to rounding, whatever τ. The sinusoidal source
//! of the instantaneous formulation joins the state as a harmonic
//! oscillator (a, b) = V̂ (sin θ_p, cos θ_p), `ȧ = ω b`, `ḃ = −ω a`, so the
//! fundamental is exact too.
//!
//! The exponential is computed by nalgebra's scaling-and-squaring Padé on
//! the matrix balanced by the states' magnitudes (`D⁻¹ M D` with D the
//! nominal magnitudes), so that currents, volts and micrometres weigh alike.
// Matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::complex::{inv2, mat_mul, C64};
use crate::envelope;
use crate::instantaneous;
use crate::params::{PhaseParams, StatorParams, Waveform};
use nalgebra::{Const, DimMin, SMatrix};
use std::f64::consts::PI;

/// Augmented instantaneous state of one phase: i, u_C, w, ẇ (the model's,
/// in [`instantaneous`]'s order), then the source pair (a, b) and the
/// contact force F_d.
pub const NI: usize = 7;
/// Augmented envelope state of one phase: Q_s, Q_c, W_s, W_c (as in
/// [`envelope`]), then the held phasors V̂_s (re, im) and F̂_d (re, im).
pub const NE: usize = 8;

/// Index of the source pair and the force in the instantaneous augmented state.
pub const SRC_A: usize = 4;
pub const SRC_B: usize = 5;
pub const FORCE: usize = 6;

/// Magnitudes of the augmented states at rated operation (for balancing only).
pub(crate) const INST_SCALE: [f64; NI] = [0.6, 150.0, 1e-6, 0.3, 40.0, 40.0, 100.0];
pub(crate) const ENV_SCALE: [f64; NE] = [2e-6, 2e-6, 1e-6, 1e-6, 40.0, 40.0, 100.0, 100.0];

pub type Mat<const N: usize> = [[f64; N]; N];

/// The system matrix M of one phase's instantaneous augmented state, for a
/// source oscillating at `omega_src` rad/s (0: a constant source level `a`).
pub fn inst_matrix(ph: &PhaseParams, omega_src: f64) -> Mat<NI> {
    let a = instantaneous::phase_matrix(ph);
    let mut m = [[0.0; NI]; NI];
    for r in 0..4 {
        m[r][..4].copy_from_slice(&a[r]);
    }
    // L di/dt = v_s − …, v_s = a
    m[0][SRC_A] = 1.0 / ph.l;
    // m ẅ = … + F_d
    m[3][FORCE] = 1.0 / ph.m;
    m[SRC_A][SRC_B] = omega_src;
    m[SRC_B][SRC_A] = -omega_src;
    m
}

/// The real 2×2 block of multiplication by the complex c at (row, col).
fn put(m: &mut Mat<NE>, row: usize, col: usize, c: C64) {
    m[row][col] = c.re;
    m[row][col + 1] = -c.im;
    m[row + 1][col] = c.im;
    m[row + 1][col + 1] = c.re;
}

/// The system matrix of one phase's envelope augmented state at the
/// carrier ω: Ż = S⁻¹(F̂ − H Z) with F̂ = (V̂_s, F̂_d + g W): the held
/// phasors and a contact force g W that turns with the mode (g = 0: none).
pub fn env_matrix(ph: &PhaseParams, omega: f64, g: C64) -> Mat<NE> {
    let (s, mut h) = envelope::phase_matrices(ph, omega);
    h[1][1] = h[1][1] - g;
    let si = inv2(&s);
    let g = mat_mul(&si, &h);
    let mut m = [[0.0; NE]; NE];
    for r in 0..2 {
        for c in 0..2 {
            put(&mut m, 2 * r, 2 * c, -g[r][c]);
            put(&mut m, 2 * r, 4 + 2 * c, si[r][c]);
        }
    }
    m
}

/// The largest balanced norm ‖D⁻¹ M D τ‖₁ a propagation may have, 2⁴⁰
/// ≈ 1.1e12: the work of the exponential grows with log₂ of it (one
/// squaring per doubling, 40 at most beyond what the Padé approximant
/// covers), and so does its rounding — an undamped oscillation exponentiated
/// over a norm ν carries a relative error of about ν·ε, 1e-4 here. Beyond
/// it the propagators and the ledger return NaN, which the model turns into
/// a refused step naming the longest that passes ([`max_interval`]). At
/// the defaults of docs/stator.md that is 2.3e6 s with the fundamental
/// source and 9.9e6 s in the envelope; the square wave's exponentials span
/// at most a half period, within the bound everywhere in the documented
/// ranges. Over every vertex of the ranges (f_s included) the fundamental
/// passes steps up to 3.2 s, the envelope without a contact gain 46 ms
/// (m = 1e-4 kg, k = 1e13 N/m, α = 10 N/V, C_p = 0.1 nF, R_s = 10 kΩ, L =
/// 1 µH at 1 kHz); each entry of the instantaneous balanced matrix is
/// monotone in each parameter, so its worst case over the box is a vertex
/// (`stator/tests/ranges.rs` runs the corners).
pub const MAX_EXPONENT_NORM: f64 = 1_099_511_627_776.0;

/// Above this 1-norm nalgebra's exponential is not handed the matrix as it
/// is: its Padé scaling forms A⁴ … A¹⁰ of the unscaled matrix, which
/// overflow beyond about 1e30, and an infinite norm made it square 2⁶⁴
/// times (USMStator's fmi2DoStep hung at k ≥ 1e90, C_p ≤ 1e-100 before);
/// [`exp_bounded`] halves the matrix first.
const PADE_NORM_MAX: f64 = 1e20;

/// The 1-norm (largest column sum of magnitudes); NaN if an entry is not
/// finite.
pub(crate) fn one_norm<const N: usize, const M: usize>(a: &SMatrix<f64, N, M>) -> f64 {
    if a.iter().any(|x| !x.is_finite()) {
        return f64::NAN;
    }
    a.column_iter()
        .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// e^A in bounded work for any matrix: NaN entries for a non-finite one,
/// else nalgebra's scaling and squaring, on A/2^j squared j times where the
/// norm exceeds [`PADE_NORM_MAX`] (j ≤ 1000 for any finite norm).
pub(crate) fn exp_bounded<const N: usize>(a: SMatrix<f64, N, N>) -> SMatrix<f64, N, N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let norm = one_norm(&a);
    if !norm.is_finite() {
        return SMatrix::from_element(f64::NAN);
    }
    if norm <= PADE_NORM_MAX {
        return a.exp();
    }
    let j = (norm / PADE_NORM_MAX).log2().ceil() as i32;
    let mut e = (a * 2f64.powi(-j)).exp();
    for _ in 0..j {
        e = e * e;
    }
    e
}

/// The balanced rate of a system matrix, the larger of ‖B‖₁ and ‖Bᵀ‖₁
/// for B = D⁻¹ M D, 1/s: a propagation over τ exponentiates Bτ, the
/// ledger's forms Bᵀτ ([`crate::ledger`]), each bounded by rate·τ.
pub fn balanced_rate<const N: usize>(m: &Mat<N>, scale: &[f64; N]) -> f64 {
    let b = SMatrix::<f64, N, N>::from_fn(|r, c| m[r][c] * scale[c] / scale[r]);
    one_norm(&b).max(one_norm(&b.transpose()))
}

/// The longest interval whose propagation stays within
/// [`MAX_EXPONENT_NORM`], s (0 if the matrix is not finite).
pub fn max_interval<const N: usize>(m: &Mat<N>, scale: &[f64; N]) -> f64 {
    let rate = balanced_rate(m, scale);
    if rate.is_nan() {
        return 0.0;
    }
    MAX_EXPONENT_NORM / rate
}

/// [`max_interval`] of the instantaneous augmented state, the source at
/// `omega_src` (0: the square wave's constant level).
pub fn inst_max_interval(ph: &PhaseParams, omega_src: f64) -> f64 {
    max_interval(&inst_matrix(ph, omega_src), &INST_SCALE)
}

/// [`max_interval`] of the envelope augmented state with the contact's
/// turning force g W ([`env_matrix`]).
pub fn env_max_interval(ph: &PhaseParams, omega: f64, g: C64) -> f64 {
    max_interval(&env_matrix(ph, omega, g), &ENV_SCALE)
}

/// The longest communication step of the instantaneous formulation whose
/// propagations all stay within [`MAX_EXPONENT_NORM`]: the fundamental
/// source exponentiates the whole step, the square wave at most a half
/// period π/ω (then any step length passes) or the whole step.
pub fn inst_max_step(ph: &PhaseParams, waveform: Waveform, omega: f64) -> f64 {
    match waveform {
        Waveform::Fundamental => inst_max_interval(ph, omega),
        Waveform::Square => {
            let limit = inst_max_interval(ph, 0.0);
            if PI / omega <= limit {
                f64::INFINITY
            } else {
                limit
            }
        }
    }
}

/// [`inst_max_step`] of both phases, the shorter.
pub fn inst_max_step_of(p: &StatorParams, omega: f64) -> f64 {
    p.phase
        .iter()
        .map(|ph| inst_max_step(ph, p.waveform, omega))
        .fold(f64::INFINITY, f64::min)
}

/// The longest communication step of the envelope formulation within
/// [`MAX_EXPONENT_NORM`], both phases, with the contact's turning force
/// ([`envelope_force`]) of the step's start state `xe`.
pub fn env_max_step(
    phases: &[PhaseParams; 2],
    omega: f64,
    coeffs: &envelope::Coefficients,
    xe: &[f64; envelope::N],
) -> f64 {
    let w0 = envelope::w_phasors(xe);
    (0..2)
        .map(|q| {
            let c = C64::new(coeffs.f_sin[q], coeffs.f_cos[q]);
            env_max_interval(&phases[q], omega, envelope_force(c, w0[q]).0)
        })
        .fold(f64::INFINITY, f64::min)
}

/// e^{Mτ}, computed on the balanced matrix D⁻¹ M D τ; NaN beyond
/// [`MAX_EXPONENT_NORM`] (refused: the caller sees a non-finite result).
fn expm<const N: usize>(m: &Mat<N>, scale: &[f64; N], tau: f64) -> Mat<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let bal = SMatrix::<f64, N, N>::from_fn(|r, c| m[r][c] * scale[c] / scale[r] * tau);
    let norm = one_norm(&bal);
    if norm.is_nan() || norm > MAX_EXPONENT_NORM {
        return [[f64::NAN; N]; N];
    }
    let e = exp_bounded(bal);
    let mut out = [[0.0; N]; N];
    for r in 0..N {
        for c in 0..N {
            out[r][c] = e[(r, c)] * scale[r] / scale[c];
        }
    }
    out
}

/// The most sub-steps of norm ≤ 1 the Taylor series of [`expv`] (and the
/// ledger's series) takes before the matrix exponential, whose scaling and
/// squaring costs ~log₂ of the norm, does the job instead. With the
/// parameters of docs/stator.md an odd remainder (at most a half period)
/// has a balanced norm of a few units.
pub const MAX_SERIES_SUBSTEPS: f64 = 64.0;

/// The balanced D⁻¹MD·τ of [`expv`] divided into sub-steps of column norm
/// at most 1, and their number; None when that number would exceed
/// [`MAX_SERIES_SUBSTEPS`] or the norm is NaN (then the matrix exponential
/// does the job). Shared with the ledger's series, which must take the
/// same sub-steps.
pub(crate) fn balanced_substeps<const N: usize>(
    m: &Mat<N>,
    scale: &[f64; N],
    tau: f64,
) -> Option<(Mat<N>, f64)> {
    let mut bal = [[0.0; N]; N];
    let mut norm: f64 = 0.0;
    for c in 0..N {
        let mut col = 0.0;
        for r in 0..N {
            bal[r][c] = m[r][c] * scale[c] / scale[r] * tau;
            col += bal[r][c].abs();
        }
        norm = norm.max(col);
    }
    if norm.is_nan() || norm > MAX_SERIES_SUBSTEPS {
        return None;
    }
    let steps = norm.ceil().max(1.0);
    for row in bal.iter_mut() {
        for e in row.iter_mut() {
            *e /= steps;
        }
    }
    Some((bal, steps))
}

/// e^{Mτ} z without the matrix: the Taylor series on the balanced
/// system, in sub-steps whose balanced norm is at most 1 (so every series
/// converges to rounding within 20 terms). For the odd interval lengths
/// of a square wave's switching instants, which no cache would reuse.
pub fn expv<const N: usize>(m: &Mat<N>, scale: &[f64; N], tau: f64, z: &[f64; N]) -> [f64; N]
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let Some((bal, steps)) = balanced_substeps(m, scale, tau) else {
        // Extreme parameters (a stiff mode) or a NaN: sub-steps would be
        // unbounded in number; scaling and squaring costs log₂ of the norm.
        return apply(&expm(m, scale, tau), z);
    };
    let mut y: [f64; N] = std::array::from_fn(|k| z[k] / scale[k]);
    for _ in 0..steps as usize {
        let (mut term, mut sum) = (y, y);
        for n in 1..=30 {
            term = apply(&bal, &term);
            let k = 1.0 / n as f64;
            let mut size: f64 = 0.0;
            for (t, s) in term.iter_mut().zip(sum.iter_mut()) {
                *t *= k;
                *s += *t;
                size = size.max(t.abs());
            }
            if size <= 1e-18 * sum.iter().fold(0.0, |a: f64, b| a.max(b.abs())) {
                break;
            }
        }
        y = sum;
    }
    std::array::from_fn(|k| y[k] * scale[k])
}

/// [`expv`] for the instantaneous augmented state of one phase, ω_src = 0
/// (the square wave's constant level).
pub fn inst_expv(ph: &PhaseParams, tau: f64, z: &[f64; NI]) -> [f64; NI] {
    expv(&inst_matrix(ph, 0.0), &INST_SCALE, tau, z)
}

/// Transition matrix of the instantaneous augmented state over τ.
pub fn inst_transition(ph: &PhaseParams, omega_src: f64, tau: f64) -> Mat<NI> {
    expm(&inst_matrix(ph, omega_src), &INST_SCALE, tau)
}

/// Transition matrix of the envelope augmented state over τ, with the
/// contact force g W of [`env_matrix`].
pub fn env_transition(ph: &PhaseParams, omega: f64, g: C64, tau: f64) -> Mat<NE> {
    expm(&env_matrix(ph, omega, g), &ENV_SCALE, tau)
}

/// The contact's force on one mode in an envelope step: its coefficients
/// c = F_sin + j F_cos describe F̂ = c W/|W|, a force that turns with the
/// mode. With |W| held at the step's start |W0| this is linear, g W with
/// g = c/|W0|, so the mode's phase moves the force within the step (a
/// spring or damper held this way is exact at any step length). Returns
/// (g, the held phasor): for W0 = 0 the force is c on the unit phasor, as
/// [`envelope::phasor_forces`] has it.
pub fn envelope_force(c: C64, w0: C64) -> (C64, C64) {
    let r = w0.abs();
    if r > 0.0 {
        (c.scale(1.0 / r), C64::ZERO)
    } else {
        (C64::ZERO, c)
    }
}

/// Φ z.
pub fn apply<const N: usize>(phi: &Mat<N>, z: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    for r in 0..N {
        out[r] = phi[r].iter().zip(z).map(|(a, b)| a * b).sum();
    }
    out
}

/// Index k of the half period that phase p's carrier phase θ_p is in,
/// θ_p ∈ [kπ, (k+1)π) (the square wave is + for even k). A θ_p that
/// rounding left within 1e-12 (relative) short of a switching instant counts
/// as past it, so a step or an event that ends on a switching instant
/// takes it.
pub fn half_period(theta_p: f64) -> f64 {
    let r = theta_p / PI;
    (r + 1e-12 * (1.0 + r.abs())).floor()
}

/// Square-wave level (+1 or −1) of half period k.
pub fn level(k: f64) -> f64 {
    if k.rem_euclid(2.0) == 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Propagates an augmented state over τ: `prop(τ, reuse, z)` = e^{Mτ} z;
/// `reuse` is set for the lengths that recur from step to step (the whole
/// step, a whole half period), which a cache keeps as matrices, and not for
/// the odd remainders ([`expv`]).
pub type Transition<'a, const N: usize> = &'a mut dyn FnMut(f64, bool, &[f64; N]) -> [f64; N];

/// Advances one phase of the instantaneous formulation by `h` under the
/// square wave ±`v_half`, which switches where the phase's carrier phase
/// θ_p (θ_p0 at the start, rate ω) crosses a multiple of π: exact
/// propagation between the switching instants. `x` is (i, u_C, w, ẇ),
/// `prop` propagates with ω_src = 0.
pub fn square_phase_step(
    x: &mut [f64; 4],
    f_d: f64,
    (theta_p0, omega, h): (f64, f64, f64),
    v_half: f64,
    prop: Transition<NI>,
) {
    let mut k = half_period(theta_p0);
    let mut to_switch = ((k + 1.0) * PI - theta_p0) / omega;
    let mut left = h;
    let mut at_switch = false;
    loop {
        let z = [x[0], x[1], x[2], x[3], level(k) * v_half, 0.0, f_d];
        let (tau, last) = if to_switch >= left {
            (left, true)
        } else {
            (to_switch, false)
        };
        let reuse = if last {
            !at_switch && tau == h
        } else {
            at_switch
        };
        let z = prop(tau, reuse, &z);
        x.copy_from_slice(&z[..4]);
        if last {
            return;
        }
        left -= tau;
        k += 1.0;
        at_switch = true;
        to_switch = PI / omega;
    }
}

/// The augmented state of [`sine_phase_step`] at the step's start.
pub fn sine_state(x: &[f64; 4], f_d: f64, v_hat: f64, theta_p0: f64) -> [f64; NI] {
    let (s, c) = theta_p0.sin_cos();
    [x[0], x[1], x[2], x[3], v_hat * s, v_hat * c, f_d]
}

/// Advances one phase of the instantaneous formulation by `h` under the
/// fundamental source V̂ sin θ_p (θ_p0 at the start): one exact propagation
/// with the source as the oscillator (a, b); `phi` is [`inst_transition`]
/// with ω_src = ω over h.
pub fn sine_phase_step(x: &mut [f64; 4], f_d: f64, v_hat: f64, theta_p0: f64, phi: &Mat<NI>) {
    let z = apply(phi, &sine_state(x, f_d, v_hat, theta_p0));
    x.copy_from_slice(&z[..4]);
}

/// Advances one phase of the envelope formulation, `z` = (Q_s, Q_c, W_s,
/// W_c), with the source and contact-force phasors held; `phi` is
/// [`env_transition`] over the step.
pub fn envelope_phase_step(z: &mut [f64; 4], v_s: C64, f_d: C64, phi: &Mat<NE>) {
    let a = [z[0], z[1], z[2], z[3], v_s.re, v_s.im, f_d.re, f_d.im];
    let a = apply(phi, &a);
    z.copy_from_slice(&a[..4]);
}
