//! The step loop of [`Integrator::advance`] and its controller: the step
//! planned to land on the interval's end, the Jacobian reused or refreshed,
//! one ROS34PW2 attempt with its quadrature, and the step-size control, plain
//! (Hairer & Wanner, *Solving ODE II* §IV.8) or periodic
//! ([`Rhs::error_period`]), with the retries after a failed stage.

use crate::{ros34pw2, Integrator, Jacobian, Method, Quadrature, Rhs, SolverError};

/// Step-size controller: safety factor and bounds of the change per step.
const SAFETY: f64 = 0.9;
/// The periodic controller's safety factor: its prediction is the largest
/// error of a whole period, not one step's.
const SAFETY_PERIODIC: f64 = 0.97;
// The controller's exponent is 1/(embedded order + 1) = 1/3 for both
// methods: a cube root.
const _: () = assert!(ros34pw2::ORDER_EMBEDDED == 2);
const _: () = assert!(crate::gauss::ORDER_EMBEDDED == 2);
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 5.0;
/// Shrink factor after a non-finite stage or a singular iteration matrix.
pub(crate) const FAC_FAIL: f64 = 0.25;
/// Per `advance`: how many non-finite / singular stage failures are
/// retried with a smaller step before giving up with `NonFinite`.
pub(crate) const MAX_FAIL_RETRIES: u32 = 8;

/// The periodic controller's memory (see [`Rhs::error_period`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct Peak {
    current: f64,
    previous: f64,
    window_start: f64,
}

impl Peak {
    /// Records the error constant `c` at time `t` and returns the largest
    /// over the last one to two periods.
    fn record(&mut self, c: f64, t: f64, period: f64) -> f64 {
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(t - self.window_start < period) || t < self.window_start {
            self.previous = self.current;
            self.current = 0.0;
            self.window_start = t;
        }
        self.current = self.current.max(c);
        self.current.max(self.previous)
    }

    pub(crate) fn is_valid(&self) -> bool {
        [self.current, self.previous]
            .iter()
            .all(|x| x.is_finite() && *x >= 0.0)
            && self.window_start.is_finite()
    }
}

/// The work counters at the start of a call: the solver's evaluations of
/// f and its Jacobians, and the right-hand side's own [`Rhs::work`].
#[derive(Clone, Copy, Default)]
pub(crate) struct WorkMark {
    rhs_evals: u64,
    jacobians: u64,
    reported: u64,
}

/// The controller's memory within one [`Integrator::advance`] call.
#[derive(Default)]
pub(crate) struct Control {
    /// Step attempts, accepted or not.
    attempts: u64,
    /// The work counters when the call began.
    start: WorkMark,
    /// Attempts that failed outright (non-finite stage, singular matrix).
    pub(crate) fail_retries: u32,
    last_rejected: bool,
    /// A single rejection is usually a kink of the contact, not a bad
    /// Jacobian: a W-method keeps its order with a stale one, so only a
    /// second rejection in a row asks for a fresh one.
    rejected_in_a_row: u32,
}

impl Control {
    pub(crate) fn rejected(&mut self) {
        self.last_rejected = true;
        self.rejected_in_a_row += 1;
    }
}

/// A factorised iteration matrix kept within one advance
/// ([`Rhs::factor_reuse`]): I − h_w γ W of the Jacobian evaluated as the
/// `generation`-th.
struct Factorised<const N: usize> {
    m: crate::linear::Factored<N>,
    h_w: f64,
    generation: u64,
}

/// An accepted step's new state and the quadrature's increment over it.
pub(crate) type StepAndIntegral<const N: usize, const M: usize> = ([f64; N], [f64; M]);

/// The next step to attempt.
#[derive(Clone, Copy)]
pub(crate) struct Planned {
    /// The proposal after the cap, before clipping to the interval.
    pub(crate) h_prop: f64,
    /// The step taken.
    pub(crate) h: f64,
    /// It lands on the end of the interval.
    pub(crate) last: bool,
}

impl<const N: usize> Integrator<N> {
    /// The loop of [`advance`](Self::advance) on the accepted state `x`
    /// and the quadrature `q`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn integrate<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        t0: f64,
        x: &mut [f64; N],
        q: &mut [f64; M],
        t1: f64,
        reached: &mut dyn FnMut(f64),
        start: WorkMark,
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
        let mut t = t0;
        let mut f0 = self.eval_g(f, t, x)?;
        if !(self.h > 0.0 && self.h.is_finite()) {
            self.h = self.initial_step(f, t, x, &f0.0, t1 - t0);
        }
        let mut ctl = Control {
            start,
            ..Control::default()
        };
        let mut w = None;
        let mut newton = None;
        loop {
            let spent = self.work_since(f, &ctl.start);
            let plan = self.plan(&mut ctl, t, t1, spent)?;
            let jac = self.jacobian(f, &ctl, t, x, &f0.0, plan.h)?;
            let accepted = match self.method {
                Method::Ros34pw2 => {
                    self.iteration_matrix(f, &mut w, &jac, plan.h);
                    self.attempt(f, &mut ctl, (t, x), &f0, &jac, &w, plan)?
                        .map(|(x1, dq)| (x1, dq, None))
                }
                Method::GaussLegendre2 => {
                    self.newton_matrix(f, &mut newton, &jac, plan.h);
                    self.attempt_gauss(f, &mut ctl, (t, x), &f0, &newton, plan)?
                        .map(|(x1, dq, f1)| (x1, dq, Some(f1)))
                }
            };
            if let Some((x1, dq, f1)) = accepted {
                *x = x1;
                for (qi, d) in q.iter_mut().zip(dq) {
                    *qi += d;
                }
                if plan.last {
                    return Ok(());
                }
                t += plan.h;
                reached(t);
                // Gauss–Legendre evaluated f(y₁) for its error estimate
                f0 = match f1 {
                    Some(f1) => f1,
                    None => self.eval_g(f, t, x)?,
                };
            }
        }
    }

    /// The work counters now, for [`Self::work_since`].
    pub(crate) fn work_mark<F: Rhs<N>>(&self, f: &F) -> WorkMark {
        WorkMark {
            rhs_evals: self.stats.rhs_evals,
            jacobians: self.stats.jacobians,
            reported: f.work(),
        }
    }

    /// The work units spent since `start` ([`Stats::work`](crate::Stats)):
    /// one per evaluation of f and per Jacobian, plus the right-hand
    /// side's own report.
    pub(crate) fn work_since<F: Rhs<N>>(&self, f: &F, start: &WorkMark) -> u64 {
        let evals = self.stats.rhs_evals.saturating_sub(start.rhs_evals);
        let jacobians = self.stats.jacobians.saturating_sub(start.jacobians);
        let reported = f.work().saturating_sub(start.reported);
        evals.saturating_add(jacobians).saturating_add(reported)
    }

    /// The step to attempt from `t`: the proposal, capped, clipped to land
    /// on `t1` (and split in two rather than leave a sliver). Counts the
    /// attempt against `max_steps`; none starts once the call has `spent`
    /// `max_work` units.
    fn plan(&self, ctl: &mut Control, t: f64, t1: f64, spent: u64) -> Result<Planned, SolverError> {
        if ctl.attempts >= self.max_steps || spent >= self.max_work {
            return Err(SolverError::TooManySteps { t });
        }
        ctl.attempts += 1;
        let h_prop = self.h_max.map_or(self.h, |cap| self.h.min(cap));
        let remaining = t1 - t;
        let (h, last) = if h_prop >= remaining {
            (remaining, true)
        } else if 2.0 * h_prop > remaining {
            (0.5 * remaining, false)
        } else {
            (h_prop, false)
        };
        let hmin = 16.0 * f64::EPSILON * t.abs().max(t1.abs());
        // Negated so that a NaN step also stops here.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let too_small = !(h > hmin);
        if !last && too_small {
            return Err(SolverError::StepTooSmall { t, h });
        }
        Ok(Planned { h_prop, h, last })
    }

    /// The Jacobian for a step from (t, x): the cached one unless there is
    /// none, it is [`Rhs::max_jacobian_age`] steps old, or a stale one was followed
    /// by two rejections in a row.
    fn jacobian<F: Rhs<N>>(
        &mut self,
        f: &mut F,
        ctl: &Control,
        t: f64,
        x: &[f64; N],
        f0: &[f64; N],
        h: f64,
    ) -> Result<Jacobian<N>, SolverError> {
        let stale = self.jac_age > 0;
        let max_age = f.max_jacobian_age().max(1);
        match self.jac {
            Some(j) if self.jac_age < max_age && !(ctl.rejected_in_a_row >= 2 && stale) => Ok(j),
            _ => self
                .fresh_jacobian(f, t, x, f0, h)
                .ok_or(SolverError::NonFinite { t }),
        }
    }

    /// Leaves in `w` the factorised I − h_w γ W for a step of `h`: the one
    /// there if it was made with the same Jacobian (by the count of
    /// Jacobians evaluated) for a step within [`Rhs::factor_reuse`] of h,
    /// else one made for h (`None` if singular: the attempt then fails as
    /// a singular step does).
    fn iteration_matrix<F: Rhs<N>>(
        &self,
        f: &F,
        w: &mut Option<Factorised<N>>,
        jac: &Jacobian<N>,
        h: f64,
    ) {
        let generation = self.stats.jacobians;
        let reuse = f.factor_reuse();
        if let Some(c) = w.as_ref() {
            if kept_serves((c.generation, c.h_w), generation, h, reuse) {
                return;
            }
        }
        *w = ros34pw2::factor(h, jac, &self.nominal).map(|m| Factorised {
            m,
            h_w: h,
            generation,
        });
    }

    /// One attempted step: `Some((x1, Δq))` if accepted, `None` if
    /// rejected (the proposal is then smaller). A step that could not be
    /// computed is retried smaller, but only [`MAX_FAIL_RETRIES`] times per
    /// call. `f0` is (f, g) at (t, x).
    #[allow(clippy::too_many_arguments)]
    fn attempt<F: Quadrature<N, M>, const M: usize>(
        &mut self,
        f: &mut F,
        ctl: &mut Control,
        (t, x): (f64, &[f64; N]),
        f0: &([f64; N], [f64; M]),
        jac: &Jacobian<N>,
        w: &Option<Factorised<N>>,
        plan: Planned,
    ) -> Result<Option<StepAndIntegral<N, M>>, SolverError> {
        let mut n_ev = 0usize;
        // The quadrature integrands at the stages: stage 1 is the step's
        // start, stages 2–4 are the evaluations `step` makes, in order.
        let mut gs = [f0.1; ros34pw2::S];
        let mut fc = |tt: f64, xx: &[f64; N]| {
            n_ev += 1;
            let (v, gi) = f.f_and_g(tt, xx);
            if let Some(slot) = gs.get_mut(n_ev) {
                *slot = gi;
            }
            v
        };
        let res = match w {
            Some(w) => ros34pw2::step_factored(
                &mut fc,
                t,
                x,
                &f0.0,
                (plan.h, w.h_w),
                jac,
                &self.nominal,
                &w.m,
            ),
            None => Err(ros34pw2::StepFailure::Singular),
        };
        self.stats.rhs_evals += n_ev as u64;
        let dq = ros34pw2::quadrature(&gs, plan.h);
        let trial = res.ok().and_then(|r| {
            let err = self.norm(&r.err, x, &r.x1);
            err.is_finite().then_some((r.x1, err))
        });
        match trial {
            Some((x1, err)) => {
                let period = f.error_period(t);
                let accepted = self.control(ctl, err, plan, t, period);
                Ok(accepted.then_some((x1, dq)))
            }
            None => {
                // A too-large step can leave the domain of f or hit a
                // singular I − hγW.
                ctl.fail_retries += 1;
                self.stats.rejected += 1;
                if ctl.fail_retries > MAX_FAIL_RETRIES {
                    return Err(SolverError::NonFinite { t });
                }
                self.h = FAC_FAIL * plan.h;
                ctl.rejected();
                Ok(None)
            }
        }
    }

    /// The periodic controller's factor (see [`Self::control`]) for an
    /// accepted step; the plain one, `plain`, after a rejection. Only
    /// unclipped steps are recorded (a short last step's error can be
    /// rounding, which does not scale with h³), and the peak only
    /// withholds growth: an accepted step never shrinks the next, so an
    /// error estimate that does not follow h³ cannot make the steps collapse.
    // `!(peak > 0.0)` on purpose: NaN must fall back to the plain factor too.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    fn periodic_factor(&mut self, err: f64, plan: Planned, t: f64, period: f64, plain: f64) -> f64 {
        let h3 = plan.h * plan.h * plan.h;
        let unclipped = plan.h >= 0.5 * plan.h_prop && h3 > 0.0;
        let peak = if unclipped {
            self.peak.record(err / h3, t, period)
        } else {
            self.peak.current.max(self.peak.previous)
        };
        if err > 1.0 || !(peak > 0.0) {
            return plain;
        }
        let predicted = SAFETY_PERIODIC / (peak * h3).cbrt();
        predicted.clamp(plain.min(1.0), plain)
    }

    /// Step-size controller (Hairer & Wanner, Solving ODE II, §IV.8,
    /// with the exponent 1/(embedded order + 1)): accepts the step when the
    /// error norm `err` is ≤ 1 and sets the next proposal; no growth right
    /// after a rejection.
    ///
    /// With a periodic forcing of period T ([`Rhs::error_period`]) the
    /// error estimate repeats along the period, and the plain controller
    /// grows the step where it is small only to be rejected where it is
    /// large. There the factor comes from the largest error constant
    /// err/h³ of the last one to two periods instead: a step size that
    /// holds over the whole period.
    pub(crate) fn control(
        &mut self,
        ctl: &mut Control,
        err: f64,
        plan: Planned,
        t: f64,
        period: Option<f64>,
    ) -> bool {
        let fac_max = if ctl.last_rejected { 1.0 } else { FAC_MAX };
        let plain = if err > 0.0 {
            (SAFETY / err.cbrt()).clamp(FAC_MIN, fac_max)
        } else {
            fac_max
        };
        let fac = match period {
            Some(p) if p > 0.0 && p.is_finite() => self.periodic_factor(err, plan, t, p, plain),
            _ => plain,
        };
        let h_new = plan.h * fac;
        if err <= 1.0 {
            self.stats.steps += 1;
            self.jac_age = self.jac_age.saturating_add(1);
            // A clipped step that went well says nothing against the
            // unclipped proposal: keep the larger one.
            self.h = if plan.h < plan.h_prop && fac >= 1.0 {
                h_new.max(plan.h_prop)
            } else {
                h_new
            };
            ctl.last_rejected = false;
            ctl.rejected_in_a_row = 0;
            true
        } else {
            self.stats.rejected += 1;
            self.h = h_new;
            ctl.rejected();
            false
        }
    }
}

/// Whether a factorised matrix made with Jacobian number `made.0` for a step
/// of `made.1` may serve a step of `h` now that `generation` Jacobians have
/// been evaluated: the same Jacobian, and h within `reuse`
/// ([`Rhs::factor_reuse`]; 0 never). It only steers a W-method's or a
/// simplified Newton iteration's convergence, never the result's order.
pub(crate) fn kept_serves(made: (u64, f64), generation: u64, h: f64, reuse: f64) -> bool {
    reuse > 0.0 && made.0 == generation && (h / made.1 - 1.0).abs() <= reuse
}
