//! The energy ledger of a Co-Simulation step: the integrals over the step
//! of every power of the stator (input, copper, dielectric, damping,
//! contact), exact to rounding like the propagation of [`crate::exact`].
//!
//! With the inputs held the stator is linear, each power a quadratic form
//! of the augmented state z, and z(s) = e^{Ms} z0: the integral of zᵀ P z
//! over the step is Σ P_ij X_ij with the Gram integral X = ∫ z zᵀ ds, which
//! Van Loan's block exponential gives ([`gram`]); the instantaneous
//! formulation caches the form matrices of its recurring step lengths
//! ([`inst_forms`]) and integrates the odd remainders at the square wave's
//! switchings by series ([`inst_energies_series`]). The envelope has a
//! cheaper closed form: its phase is a complex 2×2 system, each phasor
//! along the step a constant plus two exponentials, each product's
//! integral elementary ([`env_energies_modal`]); the block exponential
//! remains its fallback (near-degenerate eigenvalues) and its test oracle.
// Matrix loops over parallel fixed-size arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]
use crate::complex::{inv2, mat_mul, mat_vec, C64, M2};
use crate::envelope;
use crate::exact::{
    exp_bounded, inst_matrix, one_norm, Mat, ENV_SCALE, FORCE, INST_SCALE, MAX_EXPONENT_NORM, NE,
    NI, SRC_A,
};
use crate::params::PhaseParams;
use nalgebra::{Const, DimMin, SMatrix};

/// The Gram integral X = ∫₀^τ z(s) z(s)ᵀ ds along z(s) = e^{Ms} z0, by
/// Van Loan's block exponential: e^{Cτ} with C = [[−M, z0 z0ᵀ], [0, Mᵀ]]
/// is [[·, F12], [0, F22]] and X = F22ᵀ F12 (C. F. Van Loan, Computing
/// integrals involving the matrix exponential, IEEE TAC 23, 1978). Computed
/// on the balanced system (y = D⁻¹z) like [`crate::exact`]'s exponential; `N2` = 2N. Every power
/// of the linear stator is a quadratic form zᵀ P z of the augmented state,
/// so its integral over the step is Σ P_ij X_ij, exact to rounding like the
/// propagation itself.
pub fn gram<const N: usize, const N2: usize>(
    m: &Mat<N>,
    scale: &[f64; N],
    tau: f64,
    z0: &[f64; N],
) -> Mat<N>
where
    Const<N2>: DimMin<Const<N2>, Output = Const<N2>>,
{
    let y: [f64; N] = std::array::from_fn(|k| z0[k] / scale[k]);
    let bal = |i: usize, j: usize| m[i][j] * scale[j] / scale[i];
    let x = van_loan::<N, N2>(bal, |i, j| y[i] * y[j], tau);
    std::array::from_fn(|r| std::array::from_fn(|c| x[r][c] * scale[r] * scale[c]))
}

/// ∫₀^τ e^{As} Q e^{Aᵀs} ds = F22ᵀ F12 of e^{Ch}, C = [[−A, Q], [0, Aᵀ]]
/// (Van Loan 1978), over τ = 2^j h by doubling: X(2h) = X(h) + Φ X(h) Φᵀ
/// with Φ = e^{Ah} = F22ᵀ. The block exponential over the whole τ lost
/// accuracy as e^{2στ} (F12 carries e^{−Aτ}, which grows with the decay
/// rate σ of the damped modes, cancelled by F22): 1e-3 relative at a 20 ms
/// step of the default stator, overflow beyond 0.3 s. On a sub-interval
/// with ‖Ah‖₁ ≤ ½ nothing is lost, and the doubling only adds decaying
/// terms. Q enters scaled to unit size (X is linear in Q), so the block
/// exponential needs no squarings. Bounded work (j ≤ 41); NaN for a
/// non-finite input or ‖Aτ‖₁ beyond [`MAX_EXPONENT_NORM`], as the
/// propagation. A and Q given entrywise.
fn van_loan<const N: usize, const N2: usize>(
    a: impl Fn(usize, usize) -> f64,
    q: impl Fn(usize, usize) -> f64,
    tau: f64,
) -> Mat<N>
where
    Const<N2>: DimMin<Const<N2>, Output = Const<N2>>,
{
    assert!(N2 == 2 * N, "van_loan: N2 must be 2N");
    let a = SMatrix::<f64, N, N>::from_fn(&a);
    let q = SMatrix::<f64, N, N>::from_fn(&q);
    let (a_norm, q_size) = (one_norm(&(a * tau)), q.amax());
    // beyond MAX_EXPONENT_NORM refused as the propagation is (NaN)
    if a_norm.is_nan() || a_norm > MAX_EXPONENT_NORM || !q_size.is_finite() {
        return [[f64::NAN; N]; N];
    }
    if q_size == 0.0 {
        return [[0.0; N]; N];
    }
    let j = if a_norm > 0.5 {
        (a_norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let h = tau * 2f64.powi(-j);
    let c = SMatrix::<f64, N2, N2>::from_fn(|r, col| match (r < N, col < N) {
        (true, true) => -a[(r, col)] * h,
        (true, false) => q[(r, col - N)] / q_size * h,
        (false, false) => a[(col - N, r - N)] * h,
        (false, true) => 0.0,
    });
    let e = exp_bounded(c);
    let f12 = SMatrix::<f64, N, N>::from_fn(|r, col| e[(r, N + col)]);
    let phi = SMatrix::<f64, N, N>::from_fn(|r, col| e[(N + col, N + r)]);
    let mut x = phi * f12;
    let mut phi = phi;
    for _ in 0..j {
        x += phi * x * phi.transpose();
        phi *= phi;
    }
    std::array::from_fn(|r| std::array::from_fn(|col| x[(r, col)] * q_size))
}

/// The form matrices W = ∫₀^τ e^{Mᵀs} P e^{Ms} ds of the five powers of
/// [`inst_energies`] (P symmetric), so that a power's integral from z0 is
/// z0ᵀ W z0: independent of z0, cached with the transition matrix (the
/// instantaneous formulation's steps repeat; [`inst_energies_from_forms`]).
pub fn inst_forms(ph: &PhaseParams, omega_src: f64, tau: f64) -> [Mat<NI>; 5] {
    let m = inst_matrix(ph, omega_src);
    let d = &INST_SCALE;
    let mut ic = [0.0; NI];
    (ic[0], ic[3]) = (1.0, -ph.alpha);
    let unit = |k: usize| -> [f64; NI] { std::array::from_fn(|j| if j == k { 1.0 } else { 0.0 }) };
    let pairs: [([f64; NI], [f64; NI], f64); 5] = [
        (unit(SRC_A), unit(0), 1.0),
        (unit(0), unit(0), ph.r_l),
        (ic, ic, ph.r_s),
        (unit(3), unit(3), ph.d),
        (unit(FORCE), unit(3), -1.0),
    ];
    pairs.map(|(x, y, k)| {
        // the balanced problem: A = Bᵀ, Q = D P D, then W = D⁻¹ (·) D⁻¹
        let p = |i: usize, j: usize| 0.5 * k * (x[i] * y[j] + x[j] * y[i]) * d[i] * d[j];
        let bt = |i: usize, j: usize| m[j][i] * d[i] / d[j];
        let w = van_loan::<NI, 14>(bt, p, tau);
        std::array::from_fn(|r| std::array::from_fn(|c| w[r][c] / (d[r] * d[c])))
    })
}

/// [`inst_energies`] from the cached form matrices of [`inst_forms`].
pub fn inst_energies_from_forms(w: &[Mat<NI>; 5], z0: &[f64; NI]) -> Energies {
    let mut e = [0.0; 7];
    for (k, wk) in w.iter().enumerate() {
        e[k] = form(wk, z0, z0);
    }
    e
}

/// Σ_ij a_i X_ij b_j: ∫ (a·z)(b·z) ds from the Gram integral X.
pub fn form<const N: usize>(x: &Mat<N>, a: &[f64; N], b: &[f64; N]) -> f64 {
    let mut s = 0.0;
    for r in 0..N {
        for c in 0..N {
            s += a[r] * x[r][c] * b[c];
        }
    }
    s
}

/// Energies over an interval, J, in the order of the FMU's outputs: input,
/// copper, dielectric, damping, contact (signs of [`crate::instantaneous::Powers`]),
/// then the envelope's share of the contact work (0 in the instantaneous
/// formulation, see [`env_energies`]) and the retuning jumps of the
/// envelope's stored energy ([`RETUNE`], booked between steps by
/// [`crate::formulated::Formulated::step`], not by a propagation).
pub type Energies = [f64; 7];

/// Index of E_retune in [`Energies`]: the jumps of the stored energy E
/// between one step's end and the next one's start.
pub const RETUNE: usize = 6;

/// The instantaneous powers of one phase as quadratic forms of its
/// augmented state (i, u_C, w, ẇ, a, b, F_d), integrated with the Gram
/// integral `x`: p_in = a i (the source is a), R_L i², R_s (i − αẇ)², d ẇ², −F_d ẇ.
pub fn inst_energies(ph: &PhaseParams, x: &Mat<NI>) -> Energies {
    let unit = |k: usize| std::array::from_fn::<f64, NI, _>(|j| if j == k { 1.0 } else { 0.0 });
    let (i, wd, a, f) = (unit(0), unit(3), unit(SRC_A), unit(FORCE));
    let mut ic = i;
    ic[3] = -ph.alpha;
    [
        form(x, &a, &i),
        ph.r_l * form(x, &i, &i),
        ph.r_s * form(x, &ic, &ic),
        ph.d * form(x, &wd, &wd),
        -form(x, &f, &wd),
        0.0,
        0.0,
    ]
}

/// The envelope's powers of one phase, carrier-period means ½Re{A B*}, as
/// quadratic forms of the augmented state (Q, W, V̂_s, F̂_d held) under the
/// step's matrix `m` (whose rows give Q̇, Ẇ): Î = jωQ + Q̇, V̂ = jωW + Ẇ,
/// the contact's force g W + F̂_d ([`crate::exact::envelope_force`]); integrated with `x`.
/// The sixth entry is the part of the contact work −½Re{F̂ Ẇ*} done along
/// the envelope's own rate Ẇ (the rest, −½Re{F̂ (jωW)*}, is the mean power
/// USMContact's period average books as p_n + p_t at the held ŵ): in a
/// transient the in-phase force F_sin works along dŵ/dt, energy the contact
/// layer takes up and returns, which a period average at held ŵ cannot see.
pub fn env_energies(ph: &PhaseParams, omega: f64, g: C64, m: &Mat<NE>, x: &Mat<NE>) -> Energies {
    // (re, im) rows of each phasor as linear maps of z
    let rate = |row: usize, re: usize, sign: f64| -> [f64; NE] {
        let mut l = m[row];
        l[re] += sign * omega;
        l
    };
    // jωX = (−ω X_c, ω X_s)
    let (i_re, i_im) = (rate(0, 1, -1.0), rate(1, 0, 1.0));
    let (v_re, v_im) = (rate(2, 3, -1.0), rate(3, 2, 1.0));
    let mut f_re = [0.0; NE];
    let mut f_im = [0.0; NE];
    (f_re[2], f_re[3], f_re[6]) = (g.re, -g.im, 1.0);
    (f_im[2], f_im[3], f_im[7]) = (g.im, g.re, 1.0);
    let mut s_re = [0.0; NE];
    let mut s_im = [0.0; NE];
    s_re[4] = 1.0;
    s_im[5] = 1.0;
    let comb = |a: &[f64; NE], b: &[f64; NE]| -> [f64; NE] {
        std::array::from_fn(|k| a[k] - ph.alpha * b[k])
    };
    let (c_re, c_im) = (comb(&i_re, &v_re), comb(&i_im, &v_im));
    let re = |a: &[f64; NE], b: &[f64; NE], c: &[f64; NE], d: &[f64; NE]| {
        0.5 * (form(x, a, b) + form(x, c, d))
    };
    [
        re(&s_re, &i_re, &s_im, &i_im),
        ph.r_l * re(&i_re, &i_re, &i_im, &i_im),
        ph.r_s * re(&c_re, &c_re, &c_im, &c_im),
        ph.d * re(&v_re, &v_re, &v_im, &v_im),
        -re(&f_re, &v_re, &f_im, &v_im),
        -re(&f_re, &m[2], &f_im, &m[3]),
        0.0,
    ]
}

/// [`inst_energies`] over τ from z0 under a constant source (ω_src = 0, the
/// square wave's level), by the Taylor series of the trajectory, for the
/// odd remainders at switching instants that no cache would reuse: on the
/// balanced system in sub-steps of norm ≤ 1 (as [`crate::exact::expv`]),
/// y(σ) = Σ c_k σ^k with c_k = Bᵏy/k!, so each product of two linear
/// functionals a·y, b·y integrates to τ_j Σ_{k,l} (a·c_k)(b·c_l)/(k+l+1),
/// the series summed until its terms fall below 10⁻¹⁸ of the sum. Also
/// returns the state at τ: the same sub-steps and terms as
/// [`crate::exact::inst_expv`], so bit for bit its result.
pub fn inst_energies_series(ph: &PhaseParams, tau: f64, z0: &[f64; NI]) -> (Energies, [f64; NI]) {
    const K: usize = 31;
    let m = inst_matrix(ph, 0.0);
    let d = &INST_SCALE;
    let Some((bal, steps)) = crate::exact::balanced_substeps(&m, d, tau) else {
        // as in expv: bounded work for any parameters
        let e = inst_energies_from_forms(&inst_forms(ph, 0.0, tau), z0);
        return (e, crate::exact::inst_expv(ph, tau, z0));
    };
    // the functionals i, ẇ, a, F_d and i − αẇ on the balanced state
    let f = |k: usize| -> [f64; NI] { std::array::from_fn(|j| if j == k { d[k] } else { 0.0 }) };
    let mut ic = f(0);
    ic[3] = -ph.alpha * d[3];
    let fun = [f(0), f(3), f(SRC_A), f(FORCE), ic];
    let mut y: [f64; NI] = std::array::from_fn(|k| z0[k] / d[k]);
    let mut out = [0.0; 7];
    let h = tau / steps;
    for _ in 0..steps as usize {
        let mut alpha = [[0.0; K]; 5];
        let (mut c, mut sum, mut n) = (y, y, 1);
        let dot = |l: &[f64; NI], v: &[f64; NI]| l.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
        for (a, l) in alpha.iter_mut().zip(&fun) {
            a[0] = dot(l, &c);
        }
        while n < K {
            let next = crate::exact::apply(&bal, &c);
            let kf = 1.0 / n as f64;
            c = next.map(|v| v * kf);
            let mut size: f64 = 0.0;
            for (s, v) in sum.iter_mut().zip(&c) {
                *s += v;
                size = size.max(v.abs());
            }
            for (a, l) in alpha.iter_mut().zip(&fun) {
                a[n] = dot(l, &c);
            }
            n += 1;
            if size <= 1e-18 * sum.iter().fold(0.0, |a: f64, b| a.max(b.abs())) {
                break;
            }
        }
        let prod = |a: &[f64; K], b: &[f64; K]| {
            let mut s = 0.0;
            for k in 0..n {
                for l in 0..n {
                    s += a[k] * b[l] / (k + l + 1) as f64;
                }
            }
            s * h
        };
        let [i, wd, src, force, i_c] = &alpha;
        out[0] += prod(src, i);
        out[1] += ph.r_l * prod(i, i);
        out[2] += ph.r_s * prod(i_c, i_c);
        out[3] += ph.d * prod(wd, wd);
        out[4] -= prod(force, wd);
        y = sum;
    }
    (out, std::array::from_fn(|k| y[k] * d[k]))
}

/// The Gram integral of the instantaneous augmented state over τ from z0.
pub fn inst_gram(ph: &PhaseParams, omega_src: f64, tau: f64, z0: &[f64; NI]) -> Mat<NI> {
    gram::<NI, 14>(&inst_matrix(ph, omega_src), &INST_SCALE, tau, z0)
}

/// The Gram integral of the envelope augmented state over τ from z0, with
/// the step's matrix `m` ([`crate::exact::env_matrix`]).
pub fn env_gram(m: &Mat<NE>, tau: f64, z0: &[f64; NE]) -> Mat<NE> {
    gram::<NE, 16>(m, &ENV_SCALE, tau, z0)
}

/// ∫₀^h e^{−μs} ds = (1 − e^{−μh})/μ, by its series where μh is small.
fn exp_integral(mu: C64, h: f64) -> C64 {
    let x = mu.scale(h);
    if x.abs() < 1e-3 {
        // h(1 − x/2 + x²/6 − x³/24): the next term is below 1e-14 of h
        let x2 = x * x;
        let s =
            C64::new(1.0, 0.0) - x.scale(0.5) + x2.scale(1.0 / 6.0) - (x2 * x).scale(1.0 / 24.0);
        return s.scale(h);
    }
    let e = C64::polar((-x.re).exp(), -x.im);
    (C64::new(1.0, 0.0) - e) / mu
}

/// A phasor along the step: `c + Σ_k a_k e^{−λ_k s}`.
#[derive(Debug, Clone, Copy)]
struct Signal {
    c: C64,
    a: [C64; 2],
}

/// The two decaying modes of a phase: eigenvalues λ_k of G and the
/// step's integrals of e^{−(λ_k + λ̄_j)s} and e^{−λ_k s}.
struct Modes {
    lambda: [C64; 2],
    /// ∫ e^{−λ_k s} ds and its conjugate's.
    single: [C64; 2],
    single_conj: [C64; 2],
    /// ∫ e^{−(λ_k + λ̄_j)s} ds.
    pair: [[C64; 2]; 2],
    h: f64,
}

impl Modes {
    /// ∫₀^h ½Re{x y*} ds.
    fn mean_product(&self, x: &Signal, y: &Signal) -> f64 {
        let mut s = x.c * y.c.conj();
        s = s.scale(self.h);
        for k in 0..2 {
            s = s + x.a[k] * y.c.conj() * self.single[k];
            s = s + x.c * y.a[k].conj() * self.single_conj[k];
            for j in 0..2 {
                s = s + x.a[k] * y.a[j].conj() * self.pair[k][j];
            }
        }
        0.5 * s.re
    }
}

/// Eigenvalues and eigenvectors (columns) of a complex 2×2 matrix; `None`
/// where the eigenvector matrix is near singular (a near-double eigenvalue).
fn eigen2(g: &M2) -> Option<([C64; 2], M2)> {
    let (a, b, c, d) = (g[0][0], g[0][1], g[1][0], g[1][1]);
    let half = C64::new(0.5, 0.0);
    let m = (a + d) * half;
    let q = (a - d) * half;
    let disc = q * q + b * c;
    let root = C64::polar(disc.abs().sqrt(), 0.5 * disc.arg());
    let lambda = [m + root, m - root];
    let vec = |l: C64| {
        if (l - a).abs() + b.abs() >= (l - d).abs() + c.abs() {
            [b, l - a]
        } else {
            [l - d, c]
        }
    };
    let (v0, v1) = (vec(lambda[0]), vec(lambda[1]));
    let v = [[v0[0], v1[0]], [v0[1], v1[1]]];
    let det = (v[0][0] * v[1][1] - v[0][1] * v[1][0]).abs();
    let size = (v0[0].abs().hypot(v0[1].abs())) * (v1[0].abs().hypot(v1[1].abs()));
    (det > 1e-6 * size && size > 0.0).then_some((lambda, v))
}

/// The envelope's energies of one phase over a step of `h` in closed form:
/// `(2jωM + D) Ż = F̂ − H' Z` with H' = H − g·e₂e₂ᵀ (the contact's force g W,
/// [`crate::exact::envelope_force`]) and F̂ = (V̂_s, F̂_held) held is
/// Ż = −G Z + u, so Z = Z_p + Σ c_k v_k e^{−λ_k s} with Z_p = G⁻¹u; every
/// phasor of [`env_energies`] is then a constant plus two exponentials and each product's
/// integral elementary. Same entries as [`env_energies`]; `None` where G
/// is near defective or singular (the caller falls back to [`env_gram`]).
pub fn env_energies_modal(
    ph: &PhaseParams,
    omega: f64,
    g: C64,
    z0: &[f64; 4],
    (v_s, f_held): (C64, C64),
    h: f64,
) -> Option<Energies> {
    let (s, mut hm) = envelope::phase_matrices(ph, omega);
    hm[1][1] = hm[1][1] - g;
    let si = inv2(&s);
    let gm = mat_mul(&si, &hm);
    let det = gm[0][0] * gm[1][1] - gm[0][1] * gm[1][0];
    if det.abs() == 0.0 || !det.abs().is_finite() {
        return None;
    }
    let (lambda, v) = eigen2(&gm)?;
    let zp = mat_vec(&inv2(&gm), mat_vec(&si, [v_s, f_held]));
    let z = [C64::new(z0[0], z0[1]), C64::new(z0[2], z0[3])];
    let c = mat_vec(&inv2(&v), [z[0] - zp[0], z[1] - zp[1]]);
    let single = lambda.map(|l| exp_integral(l, h));
    // ∫e^{−(λ1 + λ̄0)s} is the conjugate of ∫e^{−(λ0 + λ̄1)s}
    let cross = exp_integral(lambda[0] + lambda[1].conj(), h);
    let diag = |k: usize| exp_integral(C64::new(2.0 * lambda[k].re, 0.0), h);
    let modes = Modes {
        lambda,
        single,
        single_conj: single.map(C64::conj),
        pair: [[diag(0), cross], [cross.conj(), diag(1)]],
        h,
    };
    Some(modal_powers(ph, omega, g, (v_s, f_held), zp, c, &v, &modes))
}

/// The integrals of [`env_energies_modal`] from the modal decomposition.
#[allow(clippy::too_many_arguments)]
fn modal_powers(
    ph: &PhaseParams,
    omega: f64,
    g: C64,
    (v_s, f_held): (C64, C64),
    zp: [C64; 2],
    c: [C64; 2],
    v: &M2,
    modes: &Modes,
) -> Energies {
    let jw = C64::new(0.0, omega);
    // component r of Z's mode k, and of Ż's
    let zk = |r: usize, k: usize| c[k] * v[r][k];
    let rate = |r: usize| Signal {
        c: jw * zp[r],
        a: [0, 1].map(|k| (jw - modes.lambda[k]) * zk(r, k)),
    };
    let (i, vel) = (rate(0), rate(1));
    let w_rate = Signal {
        c: C64::ZERO,
        a: [0, 1].map(|k| -modes.lambda[k] * zk(1, k)),
    };
    let force = Signal {
        c: g * zp[1] + f_held,
        a: [0, 1].map(|k| g * zk(1, k)),
    };
    let source = Signal {
        c: v_s,
        a: [C64::ZERO; 2],
    };
    let alpha = ph.alpha;
    let i_c = Signal {
        c: i.c - vel.c.scale(alpha),
        a: [0, 1].map(|k| i.a[k] - vel.a[k].scale(alpha)),
    };
    let p = |x: &Signal, y: &Signal| modes.mean_product(x, y);
    [
        p(&source, &i),
        ph.r_l * p(&i, &i),
        ph.r_s * p(&i_c, &i_c),
        ph.d * p(&vel, &vel),
        -p(&force, &vel),
        -p(&force, &w_rate),
        0.0,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::env_matrix;
    use crate::params::StatorDesign;

    /// The cached form matrices against the Gram integral from the same
    /// z0, both ways of the same exact integral (to 1e-10 of the largest).
    #[test]
    fn instantaneous_forms_match_gram() {
        let ph = StatorDesign::default().phase();
        let z0 = [0.3, 120.0, 1e-6, 0.2, 30.0, -20.0, 80.0];
        for (omega, tau) in [(0.0, 5e-7), (2.8e5, 2e-6), (2.8e5, 1.1e-5)] {
            let a = inst_energies(&ph, &inst_gram(&ph, omega, tau, &z0));
            let b = inst_energies_from_forms(&inst_forms(&ph, omega, tau), &z0);
            let big = a.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-10 * big, "{a:?} vs {b:?}");
            }
        }
    }

    /// The series for the odd remainders against the block exponential,
    /// from 0.1 µs to 20 µs (sub-stepped beyond norm 1), to 1e-11 of the
    /// largest entry.
    #[test]
    fn instantaneous_series_matches_gram() {
        let ph = StatorDesign::default().phase();
        let z0 = [0.3, 120.0, 1e-6, 0.2, 32.6, 0.0, 80.0];
        for tau in [1e-7, 1.3e-6, 5e-6, 2e-5] {
            let a = inst_energies(&ph, &inst_gram(&ph, 0.0, tau, &z0));
            let (b, z1) = inst_energies_series(&ph, tau, &z0);
            // the state it returns is the propagator's, bit for bit
            assert_eq!(z1, crate::exact::inst_expv(&ph, tau, &z0), "{tau}");
            let big = a.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-11 * big, "{tau}: {a:?} vs {b:?}");
            }
        }
    }

    /// The closed form against the block exponential, over steps from
    /// 10 µs to 10 ms, with and without the contact's turning force, from
    /// rest under a held force phasor too; each entry to 1e-9 of the
    /// largest (both are exact: they differ by rounding).
    #[test]
    fn modal_closed_form_matches_van_loan() {
        let ph = StatorDesign::default().phase();
        let omega = 2.0 * std::f64::consts::PI * 45.3e3;
        let cases = [
            (
                C64::new(-2.1e8, -3.0e7),
                [1e-6, 2e-7, 5e-7, -3e-7],
                C64::ZERO,
            ),
            (C64::ZERO, [3e-7, -1e-7, 8e-7, 2e-7], C64::ZERO),
            (C64::ZERO, [0.0; 4], C64::new(-120.0, -30.0)),
        ];
        for (g, z, f) in cases {
            for h in [1e-5, 1e-4, 1e-3, 1e-2] {
                let v_s = C64::new(41.0, -3.0);
                let m = env_matrix(&ph, omega, g);
                let z0 = [z[0], z[1], z[2], z[3], v_s.re, v_s.im, f.re, f.im];
                let oracle = env_energies(&ph, omega, g, &m, &env_gram(&m, h, &z0));
                let modal = env_energies_modal(&ph, omega, g, &z, (v_s, f), h).unwrap();
                let big = oracle.iter().fold(0.0, |a: f64, b| a.max(b.abs()));
                for (a, b) in oracle.iter().zip(&modal) {
                    assert!(
                        (a - b).abs() < 1e-9 * big,
                        "g {g:?} h {h}: {oracle:?} vs {modal:?}"
                    );
                }
            }
        }
    }
}
