//! Adaptive stiff integrator for Co-Simulation: the L-stable Rosenbrock-W
//! method ROS34PW2 (order 3, embedded order 2, 4 stages) of
//! J. Rang and L. Angermann, "New Rosenbrock W-methods of order 3 for partial
//! differential algebraic equations of index 1", BIT Numer. Math. 45 (2005)
//! 761–787. Implementation form, step-size control and starting step follow
//! Hairer & Wanner, *Solving ODE II* §IV.7–8, and Hairer, Nørsett & Wanner,
//! *Solving ODE I* §II.4.
//!
//! # Why ROS34PW2
//! The rotor states see a lightly damped ~10 kHz axial contact mode, a
//! 2·f_s carrier ripple, ~1 ms run-up and, at standstill, a self-locking
//! regularisation with ∂ω̇/∂ω down to −1e7 1/s. Under an ideal wave the
//! solution settles and steps must grow towards the communication step,
//! limited by accuracy, not stability: that needs an L-stable implicit
//! method. A linearly implicit one costs one 3×3 LU per step and no Newton
//! iteration. Being a *W*-method, it keeps order 3 with an approximate or
//! stale Jacobian (and ∂f/∂t), so the finite-difference Jacobian
//! (N + 1 = 4 right-hand-side calls, the dominant cost) is reused over
//! several steps.
//!
//! # Why written here rather than taken from an integrator crate
//! The FMU needs, all at once: no heap allocation inside a `doStep`; no
//! panic paths (it is called from C); the *whole* solver state — step size,
//! cached Jacobian and its age — serialisable with serde so that
//! `fmi2SerializeFMUstate` + restore continues bit for bit; a fixed 3-state
//! stiff system with Jacobian reuse across steps and across communication
//! points. General-purpose ODE crates are built for arbitrary dimension
//! (heap vectors/matrices) and keep their controller state private, so
//! meeting all of this would mean forking one; the method itself is ~300
//! lines, cheaper to own and to verify (see `tests/solver.rs`).
//!
//! # Tolerances
//! Error per component is measured against `atol_i + rtol·|x_i|` with
//! **`atol_i = rtol · nominal_i`**: the states differ by orders of magnitude
//! (w_R ~ 1e-6 m, ẇ_R ~ 1e-3 m/s, ω_R ~ 1 rad/s), so a single absolute
//! tolerance would be meaningless. The norm is the RMS over components; a
//! step is accepted when it is ≤ 1.
#![forbid(unsafe_code)]

pub mod ros34pw2;

use ros34pw2::{Jacobian, StepFailure};
use std::fmt;

/// Number of states: (w_R, ẇ_R, ω_R).
pub const N: usize = 3;

/// The Jacobian is re-evaluated after this many accepted steps even when
/// all goes well (the contact switches between regimes; a W-method is
/// accurate with a stale one but stability of the stiff modes is not).
const MAX_JAC_AGE: u32 = 8;
/// Step-size controller: safety factor and bounds of the change per step.
const SAFETY: f64 = 0.9;
// The controller's exponent is 1/(embedded order + 1) = 1/3: a cube root.
const _: () = assert!(ros34pw2::ORDER_EMBEDDED == 2);
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 5.0;
/// Shrink factor after a non-finite stage or a singular iteration matrix.
const FAC_FAIL: f64 = 0.25;
/// Per `advance`: how many non-finite / singular stage failures are
/// retried with a smaller step before giving up with `NonFinite`.
const MAX_FAIL_RETRIES: u32 = 8;
/// Default cap on step attempts (accepted + rejected) per `advance`.
const DEFAULT_MAX_STEPS: u64 = 1_000_000;

/// Failure of [`Integrator::advance`]. On error, `x` holds the last accepted
/// state, which is the state at the reported `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverError {
    /// The right-hand side (or the initial state) was NaN/Inf at `t`.
    NonFinite { t: f64 },
    /// The controller asked for a step `h` below the resolution of `t`
    /// (also returned for a backward interval, with `h = t1 − t0 < 0`).
    StepTooSmall { t: f64, h: f64 },
    /// The cap on step attempts per call was reached at `t`.
    TooManySteps { t: f64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NonFinite { t } => {
                write!(f, "non-finite right-hand side or state at t = {t:e} s")
            }
            SolverError::StepTooSmall { t, h } => {
                write!(f, "step size {h:e} s too small at t = {t:e} s")
            }
            SolverError::TooManySteps { t } => {
                write!(
                    f,
                    "too many steps in one communication step, stopped at t = {t:e} s"
                )
            }
        }
    }
}

impl std::error::Error for SolverError {}

/// Work counters, cumulative since [`Integrator::new`] (not cleared by `reset`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
    pub jacobians: u64,
}

/// Adaptive ROS34PW2 integrator for the 3 rotor states; see the module doc.
///
/// All state lives here (no heap), and serialises through a representation
/// that stores every `f64` as its bit pattern, so a restore continues bit
/// for bit whatever the float formatting of the serde format.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize, PartialEq)]
#[serde(try_from = "repr::Repr", into = "repr::Repr")]
pub struct Integrator {
    rtol: f64,
    nominal: [f64; N],
    atol: [f64; N],
    /// Proposed step size for the next step; 0 = unknown (choose automatically).
    h: f64,
    /// Optional cap on the step; `f64::INFINITY` = none.
    h_max: f64,
    max_steps: u64,
    jac: Option<Jacobian>,
    /// Accepted steps since `jac` was evaluated; 0 = at the current point.
    jac_age: u32,
    stats: Stats,
}

impl Integrator {
    /// Integrator with relative tolerance `rtol` and absolute tolerances
    /// `atol_i = rtol · nominal_i`.
    ///
    /// `rtol` is clamped to [1e-13, 0.1] (NaN → 1e-6); a nominal value that is
    /// zero or non-finite is replaced by 1, negative ones by their magnitude.
    pub fn new(rtol: f64, nominal: [f64; N]) -> Self {
        let rtol = if rtol.is_nan() {
            1e-6
        } else {
            rtol.clamp(1e-13, 0.1)
        };
        let mut nom = [1.0; N];
        let mut atol = [0.0; N];
        for i in 0..N {
            let v = nominal[i].abs();
            nom[i] = if v.is_finite() && v > 0.0 { v } else { 1.0 };
            atol[i] = rtol * nom[i];
        }
        Integrator {
            rtol,
            nominal: nom,
            atol,
            h: 0.0,
            h_max: f64::INFINITY,
            max_steps: DEFAULT_MAX_STEPS,
            jac: None,
            jac_age: 0,
            stats: Stats::default(),
        }
    }

    /// Forget the step size and the Jacobian, e.g. after an input
    /// discontinuity or when the states were set. Counters are kept.
    pub fn reset(&mut self) {
        self.h = 0.0;
        self.jac = None;
        self.jac_age = 0;
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Cap the step size, e.g. a fraction of the carrier period when the
    /// non-ideal wave is integrated instantaneously. `h <= 0`, NaN or
    /// infinity remove the cap.
    pub fn set_max_step(&mut self, h: f64) {
        self.h_max = if h.is_finite() && h > 0.0 {
            h
        } else {
            f64::INFINITY
        };
    }

    /// Cap the step attempts (accepted + rejected) per [`advance`](Self::advance)
    /// (default 1e6); at least 1.
    pub fn set_max_steps(&mut self, n: u64) {
        self.max_steps = n.max(1);
    }

    /// Step size the next step will try (before the cap and clipping);
    /// `None` until chosen, and after [`reset`](Self::reset).
    pub fn step_size(&self) -> Option<f64> {
        if self.h > 0.0 {
            Some(self.h)
        } else {
            None
        }
    }

    pub fn rtol(&self) -> f64 {
        self.rtol
    }

    /// The nominal values the absolute tolerances are scaled by.
    pub fn nominal(&self) -> [f64; N] {
        self.nominal
    }

    /// `atol_i = rtol · nominal_i`.
    pub fn atol(&self) -> [f64; N] {
        self.atol
    }

    fn eval<F: FnMut(f64, &[f64; N]) -> [f64; N]>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
    ) -> Result<[f64; N], SolverError> {
        self.stats.rhs_evals += 1;
        let v = f(t, x);
        if ros34pw2::all_finite(&v) {
            Ok(v)
        } else {
            Err(SolverError::NonFinite { t })
        }
    }

    /// RMS of `e_i / (atol_i + rtol·max(|a_i|, |b_i|))`.
    fn norm(&self, e: &[f64; N], a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let sc = self.atol[i] + self.rtol * a[i].abs().max(b[i].abs());
            let r = e[i] / sc;
            s += r * r;
        }
        (s / N as f64).sqrt()
    }

    /// Difference of two states in tolerance units (the step-control norm).
    pub fn distance(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut d = [0.0; N];
        for i in 0..N {
            d[i] = a[i] - b[i];
        }
        self.norm(&d, a, b)
    }

    /// How far `x` is from the equilibrium of a right-hand side that does not
    /// depend on time, in tolerance units: ‖J⁻¹ f(x)‖, the Newton step to
    /// the equilibrium of the linearisation. `None` when the linearisation
    /// is singular or not attracting (Routh–Hurwitz on the characteristic
    /// polynomial of J), since then closeness says nothing about the future.
    /// Uses the cached Jacobian when there is one (near an equilibrium it is
    /// taken at practically the same point); one or five RHS evaluations.
    pub fn equilibrium_distance<F: FnMut(f64, &[f64; N]) -> [f64; N]>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
    ) -> Option<f64> {
        let f0 = self.eval(f, t, x).ok()?;
        if self.jac.is_none() {
            self.stats.jacobians += 1;
            let mut n_ev = 0u64;
            let mut fc = |tt: f64, xx: &[f64; N]| {
                n_ev += 1;
                f(tt, xx)
            };
            self.jac =
                ros34pw2::fd_jacobian(&mut fc, t, x, &f0, self.h.max(f64::EPSILON), &self.nominal);
            self.stats.rhs_evals += n_ev;
            self.jac_age = 0;
        }
        let j = nalgebra::SMatrix::<f64, N, N>::from_fn(|r, c| {
            self.jac.as_ref().map_or(f64::NAN, |jac| jac.dfdx[r][c])
        });
        // s³ + c2 s² + c1 s + c0: all roots in the left half-plane iff
        // c2 > 0, c0 > 0 and c2 c1 > c0.
        let c2 = -j.trace();
        let c1 = j[(0, 0)] * j[(1, 1)] - j[(0, 1)] * j[(1, 0)] + j[(0, 0)] * j[(2, 2)]
            - j[(0, 2)] * j[(2, 0)]
            + j[(1, 1)] * j[(2, 2)]
            - j[(1, 2)] * j[(2, 1)];
        let c0 = -j.determinant();
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(c2 > 0.0 && c0 > 0.0 && c2 * c1 > c0) {
            return None;
        }
        let delta = j
            .lu()
            .solve(&nalgebra::SVector::<f64, N>::from_column_slice(&f0))?;
        let delta: [f64; N] = delta.into();
        let d = self.norm(&delta, x, x);
        d.is_finite().then_some(d)
    }

    /// Starting step (Hairer, Nørsett & Wanner, Solving ODE I, §II.4),
    /// bounded by the interval and the cap.
    fn initial_step<F: FnMut(f64, &[f64; N]) -> [f64; N]>(
        &mut self,
        f: &mut F,
        t: f64,
        x: &[f64; N],
        f0: &[f64; N],
        span: f64,
    ) -> f64 {
        let hcap = span.min(self.h_max);
        let d0 = self.norm(x, x, x);
        let d1 = self.norm(f0, x, x);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(hcap);
        let mut x1 = *x;
        for i in 0..N {
            x1[i] += h0 * f0[i];
        }
        self.stats.rhs_evals += 1;
        let f1 = f(t + h0, &x1);
        if !ros34pw2::all_finite(&f1) {
            // Probe left the domain of f: start small, the controller grows h.
            return (0.01 * h0).min(hcap);
        }
        let mut df = [0.0; N];
        for i in 0..N {
            df[i] = f1[i] - f0[i];
        }
        let d2 = self.norm(&df, x, x) / h0;
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / dm).powf(1.0 / (ros34pw2::ORDER as f64 + 1.0))
        };
        let h = (100.0 * h0).min(h1).min(hcap);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            hcap
        }
    }

    /// Advance `x` from `t0` to exactly `t1`.
    ///
    /// `t1` is computed by the caller (not accumulated here); the last step is
    /// clipped to land on it. The proposed step size is kept across calls,
    /// and a clipped step does not shrink it, so results do not depend on
    /// the communication step beyond the tolerance. The Jacobian is kept
    /// across calls too; call [`reset`](Self::reset) after a discontinuity.
    ///
    /// `t1 == t0` does nothing; `t1 < t0` gives `StepTooSmall` with `h < 0`.
    /// NaN/Inf from f at a trial stage (or a singular I − hγW) retries the
    /// step 4× smaller, at most 8 times per call, then gives `NonFinite`;
    /// NaN/Inf at an accepted point or in the Jacobian gives it at once.
    /// At most `max_steps` attempts (default 1e6, [`set_max_steps`](Self::set_max_steps))
    /// per call, then `TooManySteps`.
    /// On error, `x` is the last accepted state (at the `t` in the error).
    pub fn advance<F: FnMut(f64, &[f64; N]) -> [f64; N]>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        t1: f64,
    ) -> Result<(), SolverError> {
        if !t0.is_finite() || !t1.is_finite() || !ros34pw2::all_finite(x) {
            return Err(SolverError::NonFinite { t: t0 });
        }
        if t1 < t0 {
            return Err(SolverError::StepTooSmall { t: t0, h: t1 - t0 });
        }
        if t1 == t0 {
            return Ok(());
        }
        let span = t1 - t0;
        let mut t = t0;
        let mut xc = *x;
        let mut f0 = self.eval(f, t, &xc)?;
        if !(self.h > 0.0 && self.h.is_finite()) {
            self.h = self.initial_step(f, t, &xc, &f0, span);
        }
        let mut attempts: u64 = 0;
        let mut fail_retries: u32 = 0;
        let mut last_rejected = false;
        // A single rejection is usually a kink of the contact, not a bad
        // Jacobian: a W-method keeps its order with a stale one, so only a
        // second rejection in a row asks for a fresh one.
        let mut rejected_in_a_row = 0u32;
        loop {
            if attempts >= self.max_steps {
                *x = xc;
                return Err(SolverError::TooManySteps { t });
            }
            attempts += 1;

            let h_prop = self.h.min(self.h_max);
            let remaining = t1 - t;
            // Land on t1; split the rest in two rather than leave a sliver.
            let (h_step, last) = if h_prop >= remaining {
                (remaining, true)
            } else if 2.0 * h_prop > remaining {
                (0.5 * remaining, false)
            } else {
                (h_prop, false)
            };
            let hmin = 16.0 * f64::EPSILON * t.abs().max(t1.abs());
            // Negated so that a NaN step also stops here.
            #[allow(clippy::neg_cmp_op_on_partial_ord)]
            let too_small = !(h_step > hmin);
            if !last && too_small {
                *x = xc;
                return Err(SolverError::StepTooSmall { t, h: h_step });
            }

            let stale = self.jac_age > 0;
            if self.jac.is_none()
                || self.jac_age >= MAX_JAC_AGE
                || (rejected_in_a_row >= 2 && stale)
            {
                self.stats.jacobians += 1;
                let mut n_ev = 0u64;
                let mut fc = |tt: f64, xx: &[f64; N]| {
                    n_ev += 1;
                    f(tt, xx)
                };
                let jac = ros34pw2::fd_jacobian(&mut fc, t, &xc, &f0, h_step, &self.nominal);
                self.stats.rhs_evals += n_ev;
                match jac {
                    Some(j) => {
                        self.jac = Some(j);
                        self.jac_age = 0;
                    }
                    None => {
                        *x = xc;
                        return Err(SolverError::NonFinite { t });
                    }
                }
            }
            let jac = match &self.jac {
                Some(j) => *j,
                None => {
                    *x = xc;
                    return Err(SolverError::NonFinite { t });
                }
            };

            let mut n_ev = 0u64;
            let mut fc = |tt: f64, xx: &[f64; N]| {
                n_ev += 1;
                f(tt, xx)
            };
            let res = ros34pw2::step(&mut fc, t, &xc, &f0, h_step, &jac, &self.nominal);
            self.stats.rhs_evals += n_ev;
            let res = match res {
                Ok(r) => {
                    let e = self.norm(&r.err, &xc, &r.x1);
                    if e.is_finite() {
                        Ok((r, e))
                    } else {
                        Err(StepFailure::NonFinite)
                    }
                }
                Err(e) => Err(e),
            };
            match res {
                Err(_) => {
                    // A too-large step can leave the domain of f or hit a
                    // singular I − hγW: retry smaller, but only a few times.
                    fail_retries += 1;
                    self.stats.rejected += 1;
                    if fail_retries > MAX_FAIL_RETRIES {
                        *x = xc;
                        return Err(SolverError::NonFinite { t });
                    }
                    self.h = FAC_FAIL * h_step;
                    last_rejected = true;
                    rejected_in_a_row += 1;
                }
                Ok((r, err)) => {
                    let fac_max = if last_rejected { 1.0 } else { FAC_MAX };
                    let fac = if err > 0.0 {
                        (SAFETY / err.cbrt()).clamp(FAC_MIN, fac_max)
                    } else {
                        fac_max
                    };
                    let h_new = h_step * fac;
                    if err <= 1.0 {
                        self.stats.steps += 1;
                        self.jac_age = self.jac_age.saturating_add(1);
                        xc = r.x1;
                        t = if last { t1 } else { t + h_step };
                        // A clipped step that went well says nothing against
                        // the unclipped proposal: keep the larger one.
                        self.h = if h_step < h_prop && fac >= 1.0 {
                            h_new.max(h_prop)
                        } else {
                            h_new
                        };
                        last_rejected = false;
                        rejected_in_a_row = 0;
                        if last {
                            *x = xc;
                            return Ok(());
                        }
                        f0 = match self.eval(f, t, &xc) {
                            Ok(v) => v,
                            Err(e) => {
                                *x = xc;
                                return Err(e);
                            }
                        };
                    } else {
                        self.stats.rejected += 1;
                        self.h = h_new;
                        last_rejected = true;
                        rejected_in_a_row += 1;
                    }
                }
            }
        }
    }
}

/// Serialised form: every `f64` as its IEEE bit pattern (`u64`), so that no
/// float formatting/parsing (serde_json's default parser is not exactly
/// round-trip) can change a bit of the restored state.
mod repr {
    use super::{Integrator, Jacobian, Stats, N};

    fn b(v: f64) -> u64 {
        v.to_bits()
    }
    fn f(v: u64) -> f64 {
        f64::from_bits(v)
    }
    fn ba(v: &[f64; N]) -> [u64; N] {
        let mut o = [0; N];
        for i in 0..N {
            o[i] = v[i].to_bits();
        }
        o
    }
    fn fa(v: &[u64; N]) -> [f64; N] {
        let mut o = [0.0; N];
        for i in 0..N {
            o[i] = f64::from_bits(v[i]);
        }
        o
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    pub struct JacRepr {
        dfdx: [[u64; N]; N],
        dfdt: [u64; N],
    }

    #[derive(serde::Serialize, serde::Deserialize)]
    pub struct Repr {
        rtol: u64,
        nominal: [u64; N],
        atol: [u64; N],
        h: u64,
        h_max: u64,
        max_steps: u64,
        jac: Option<JacRepr>,
        jac_age: u32,
        steps: u64,
        rejected: u64,
        rhs_evals: u64,
        jacobians: u64,
    }

    impl From<Integrator> for Repr {
        fn from(s: Integrator) -> Self {
            Repr {
                rtol: b(s.rtol),
                nominal: ba(&s.nominal),
                atol: ba(&s.atol),
                h: b(s.h),
                h_max: b(s.h_max),
                max_steps: s.max_steps,
                jac: s.jac.map(|j| JacRepr {
                    dfdx: j.dfdx.map(|r| ba(&r)),
                    dfdt: ba(&j.dfdt),
                }),
                jac_age: s.jac_age,
                steps: s.stats.steps,
                rejected: s.stats.rejected,
                rhs_evals: s.stats.rhs_evals,
                jacobians: s.stats.jacobians,
            }
        }
    }

    impl TryFrom<Repr> for Integrator {
        type Error = String;

        /// Refuses what `new` and `advance` could never have produced, so a
        /// tampered serialised state cannot reach the stepper.
        fn try_from(r: Repr) -> Result<Self, String> {
            let positive = |x: f64| x.is_finite() && x > 0.0;
            let (rtol, h, h_max) = (f(r.rtol), f(r.h), f(r.h_max));
            if !(rtol.is_finite() && (1e-13..=0.1).contains(&rtol)) {
                return Err(format!("solver rtol = {rtol}"));
            }
            if !fa(&r.nominal).into_iter().chain(fa(&r.atol)).all(positive) {
                return Err("solver nominal or atol not finite and positive".into());
            }
            if !(h.is_finite() && h >= 0.0 && h_max > 0.0) {
                return Err(format!("solver step h = {h}, h_max = {h_max}"));
            }
            if let Some(j) = &r.jac {
                if !j
                    .dfdx
                    .iter()
                    .flatten()
                    .chain(&j.dfdt)
                    .all(|&v| f(v).is_finite())
                {
                    return Err("solver Jacobian not finite".into());
                }
            }
            Ok(Integrator {
                rtol: f(r.rtol),
                nominal: fa(&r.nominal),
                atol: fa(&r.atol),
                h: f(r.h),
                h_max: f(r.h_max),
                max_steps: r.max_steps.max(1),
                jac: r.jac.map(|j| Jacobian {
                    dfdx: j.dfdx.map(|r| fa(&r)),
                    dfdt: fa(&j.dfdt),
                }),
                jac_age: r.jac_age,
                stats: Stats {
                    steps: r.steps,
                    rejected: r.rejected,
                    rhs_evals: r.rhs_evals,
                    jacobians: r.jacobians,
                },
            })
        }
    }
}
