//! Model Exchange under an explicit importer: forward Euler steps above the
//! model's explicit stability limit, and states that diverge (docs/importers.md,
//! "The warning: `logExplicitStability`").
//!
//! Forward Euler, x_{k+1} = x_k + h f(t_k, x_k), multiplies a mode of the
//! Jacobian ∂f/∂x with eigenvalue λ by 1 + hλ per step: it is stable while
//! |1 + hλ| ≤ 1 for every λ, i.e. (with Re λ < 0)
//!
//! ```text
//!     h ≤ h* = min over λ of −2 Re λ / |λ|²
//! ```
//!
//! (2/|λ| for a real λ; d/k for the mode m s² + d s + k = 0).
//! [`forward_euler_limit`] is that formula; a model gives h* at its current
//! point through [`crate::Model::explicit_step_limit`].
//!
//! [`Monitor`] watches what the importer does, from the derivatives it asks
//! for: a *point* is each new (time, states) at which fmi2GetDerivatives is
//! called, a *step* the move from one point to the next. (FMPy and fmusim
//! set the time and states, then ask for the derivatives; the descriptions
//! say completedIntegratorStepNotNeeded, so fmi2CompletedIntegratorStep is
//! not called.) It logs ONE message, under `logExplicitStability`, when
//! all three hold:
//!
//! 1. *Forward Euler steps*: each step is x_k = x_{k−1} + h ẋ_{k−1} to a
//!    relative [`EULER_IDENTITY`], with ẋ_{k−1} the derivatives this FMU
//!    returned at the previous point (h may vary: a fixed-step importer
//!    shortens the step that ends at a time event). An implicit, multistep, Runge–Kutta or
//!    error-controlled solver (CVode, LSODA, Radau, the FMU's own
//!    Co-Simulation) does not step like that, except by rounding where
//!    nothing moves (then 3 cannot hold): it is never warned.
//! 2. *Above the limit*: h > h*, h the longest step of the run of such
//!    steps, h* the least limit the model gave at its first step and at the
//!    start of each window of [`WINDOW`] steps.
//! 3. *Diverging*: the growth of the unstable mode, seen in the second
//!    difference of the states, D_k = max_i |x_k − 2x_{k−1} + x_{k−2}|_i /
//!    nominal_i (for forward Euler h(ẋ_{k−1} − ẋ_{k−2}): ≈ h²ẍ where the
//!    step resolves the motion, (hλ)² times the mode's amplitude where it
//!    does not). The run is cut into windows (of [`WINDOW`] steps, doubled
//!    whenever [`MAX_WINDOWS`] are full, so the memory stays bounded) and
//!    each window's maximum of D is kept. The states diverge when
//!    - either D grew in each of the last [`SUSTAINED`] steps, by
//!      [`GROWTH`] in all (a mode amplified many times per step, which
//!      lift-off or an overflow ends within a window),
//!    - or the last [`SUSTAINED`] windows' maxima all exceed [`GROWTH`]
//!      times the largest D of the run's first 1/[`FIRST_PART`] (from
//!      [`FIRST_PART`] windows on),
//!
//!    and D is at least [`VISIBLE`]. A bounded motion has its first eighth
//!    as large as the rest once that eighth spans its period, a ramp from
//!    rest ∝ t grows eightfold, a single jump (a switching of the source) is
//!    in one window only; the unstable mode grows by |1 + hλ| per step until
//!    the model's nonlinearity bounds it (USMContact's lift-off: from the
//!    0.02 µm offset of tests/python/test_euler_stability.py at 1.05 times
//!    the limit it grows about thirtyfold, mostly in the run's later part).
//!    Forward Euler above h* is unstable whatever the start; the rule only
//!    waits until the divergence shows (from an exact equilibrium it may
//!    never: tests/python/test_euler_stability.py's 5 µs run lands on the
//!    closed form, and is not warned).
//!
//! The cost in every importer: per fmi2GetDerivatives a copy of the states
//! and a comparison (n operations); the model's limit only at a window's
//! start during a run of forward Euler steps; nothing once warned.

use crate::logger::{Category, Logger};
use crate::{Model, Num};

/// Forward Euler's limit h* = min −2 Re λ / |λ|² over the eigenvalues
/// `(Re λ, Im λ)` with Re λ < 0. Modes with Re λ ≥ 0 (a neutral phase,
/// an undamped or a growing mode) give no limit: no step keeps forward
/// Euler bounded on them, and nor does the model's own motion decay there.
/// `None` if no eigenvalue has Re λ < 0.
pub fn forward_euler_limit(eigenvalues: impl IntoIterator<Item = (f64, f64)>) -> Option<f64> {
    eigenvalues
        .into_iter()
        .filter(|&(re, im)| re < 0.0 && re.is_finite() && im.is_finite())
        .map(|(re, im)| -2.0 * re / (re * re + im * im))
        .min_by(f64::total_cmp)
}

/// Relative agreement of x_k with x_{k−1} + h ẋ_{k−1} that makes a step a
/// forward Euler step: the importer's own x + h·dx is the same expression
/// in double precision (bit for bit in FMPy and fmusim; 1e-9 leaves room
/// for an h computed another way), while any other method differs by
/// O(h² ẍ) or by its Newton tolerance.
pub const EULER_IDENTITY: f64 = 1e-9;

/// Steps per window of the divergence test at the start of a run.
pub const WINDOW: u32 = 8;

/// Windows kept: when full, neighbours merge and the window doubles.
pub const MAX_WINDOWS: usize = 512;

/// Factor by which D must have grown over its largest in the run's first
/// 1/[`FIRST_PART`].
pub const GROWTH: f64 = 10.0;

/// The part of the run D's growth is measured from: its first eighth.
pub const FIRST_PART: usize = 8;

/// Consecutive windows that must all show that growth.
pub const SUSTAINED: usize = 3;

/// Least D (per-step change of the states' increments, relative to their
/// nominals) that counts as visible divergence.
pub const VISIBLE: f64 = 1e-3;

/// One evaluation point of the importer: time, states, the derivatives
/// returned there.
#[derive(Debug, Clone, Default)]
struct Point {
    t: f64,
    x: Vec<f64>,
    dx: Vec<f64>,
}

/// A run of forward Euler steps.
#[derive(Debug, Clone, Default)]
struct Run {
    /// The longest step of the run (a fixed-step importer shortens the
    /// steps that end at a time event).
    h: f64,
    t0: f64,
    steps: u64,
    /// Steps per window now.
    window: u64,
    /// The first limit the model gave in this run and the least, each
    /// with its time.
    first_limit: Option<(f64, f64)>,
    limit: Option<(f64, f64)>,
    nominals: Vec<f64>,
    /// States two points back, for the second difference.
    x_before: Vec<f64>,
    /// This window's maximum of D and the state that gave it.
    window_max: (f64, usize),
    /// The windows' maxima so far (with their states).
    maxima: Vec<(f64, usize)>,
    /// D of the last [`SUSTAINED`] + 1 steps, the newest last.
    recent: [f64; SUSTAINED + 1],
}

/// What the shell saw of the importer's steps in Model Exchange (not part
/// of the FMU state: it describes the importer, not the model).
#[derive(Debug, Clone, Default)]
pub struct Monitor {
    warned: bool,
    last: Option<Point>,
    run: Option<Run>,
}

impl Monitor {
    /// Forgets the importer's history (fmi2Reset, a restored FMU state):
    /// the next message may come again.
    pub fn reset(&mut self) {
        *self = Monitor::default();
    }

    /// fmi2GetDerivatives returned `dx` at the model's time and states.
    pub fn observe<M: Model>(&mut self, model: &mut M, dx: &[f64], log: &Logger) {
        if self.warned || !log.enabled(Category::ExplicitStability) {
            return;
        }
        let t = model.time();
        let mut x = vec![0.0; dx.len()];
        if model.continuous_states(&mut x).is_err() {
            return;
        }
        let Some(last) = self.last.as_mut() else {
            self.last = Some(Point {
                t,
                x,
                dx: dx.to_vec(),
            });
            return;
        };
        if t == last.t && x == last.x {
            // the same point again: the importer uses the latest derivatives
            last.dx.copy_from_slice(dx);
            return;
        }
        let h = t - last.t;
        let euler = h > 0.0 && is_euler_step(&last.x, &last.dx, h, &x);
        let previous = std::mem::replace(
            last,
            Point {
                t,
                x,
                dx: dx.to_vec(),
            },
        );
        if !euler {
            self.run = None;
            return;
        }
        self.step(model, previous, h, log);
    }

    /// One forward Euler step of length `h`, from `previous` to `self.last`.
    fn step<M: Model>(&mut self, model: &mut M, previous: Point, h: f64, log: &Logger) {
        let now = self.last.as_ref().map_or(&[][..], |p| &p.x[..]);
        let Some(run) = self.run.as_mut() else {
            let mut nominals = vec![1.0; now.len()];
            model.nominals(&mut nominals);
            let mut run = Run {
                h,
                t0: previous.t,
                nominals,
                x_before: previous.x,
                window: u64::from(WINDOW),
                ..Run::default()
            };
            run.note_limit(model);
            self.run = Some(run);
            return;
        };
        if run.steps % run.window == 0 {
            run.note_limit(model);
        }
        run.h = run.h.max(h);
        run.steps += 1;
        let d = second_difference(&run.x_before, &previous.x, now, &run.nominals);
        run.x_before = previous.x;
        if d.0 > run.window_max.0 {
            run.window_max = d;
        }
        run.recent.rotate_left(1);
        run.recent[SUSTAINED] = d.0;
        let closes = run.steps % run.window == 0;
        if closes {
            run.close_window();
        }
        let growth = run
            .fast_growth()
            .or_else(|| closes.then(|| run.slow_growth()).flatten());
        if let Some(growth) = growth {
            if let Some(message) = run.diverging::<M>(model.time(), d, &growth) {
                log.warn_in(Category::ExplicitStability, &message);
                self.warned = true;
                self.run = None;
                self.last = None;
            }
        }
    }
}

impl Run {
    /// The model's limit now, kept if it is the first or the least.
    fn note_limit<M: Model>(&mut self, model: &mut M) {
        if let Some(limit) = model.explicit_step_limit() {
            let at = Some((limit, model.time()));
            self.first_limit = self.first_limit.or(at);
            if self.limit.is_none_or(|(l, _)| limit < l) {
                self.limit = at;
            }
        }
    }

    /// Keeps this window's maximum; merges neighbours when the windows are
    /// full (their maxima are those of windows twice as long).
    fn close_window(&mut self) {
        self.maxima.push(std::mem::take(&mut self.window_max));
        if self.maxima.len() == MAX_WINDOWS {
            let merged = self
                .maxima
                .chunks(2)
                .map(|p| {
                    if p.len() == 2 && p[1].0 > p[0].0 {
                        p[1]
                    } else {
                        p[0]
                    }
                })
                .collect();
            self.maxima = merged;
            self.window *= 2;
        }
    }

    /// Rule 3 within a few steps: D grew in each of the last [`SUSTAINED`]
    /// steps, by [`GROWTH`] in all, to [`VISIBLE`] (a mode amplified many
    /// times per step, which lift-off or overflow ends within a window).
    fn fast_growth(&self) -> Option<String> {
        let r = &self.recent;
        let (first, last) = (r[0], r[SUSTAINED]);
        let rising = r.windows(2).all(|p| p[1] > p[0]);
        (self.steps > SUSTAINED as u64 && rising && last >= (GROWTH * first).max(VISIBLE)).then(
            || {
                format!(
                    "{:.0} times what it was {SUSTAINED} steps before",
                    last / first
                )
            },
        )
    }

    /// Rule 3 over the run: the last [`SUSTAINED`] windows' maxima all
    /// [`GROWTH`] times the largest D of the run's first 1/[`FIRST_PART`],
    /// and [`VISIBLE`].
    fn slow_growth(&self) -> Option<String> {
        let n = self.maxima.len();
        if n < FIRST_PART.max(2 * SUSTAINED) {
            return None;
        }
        let recent = &self.maxima[n - SUSTAINED..];
        let first_part = self.maxima[..n / FIRST_PART]
            .iter()
            .map(|m| m.0)
            .fold(0.0, f64::max);
        let threshold = (GROWTH * first_part).max(VISIBLE);
        if !recent.iter().all(|m| m.0 >= threshold) {
            return None;
        }
        let d = recent[SUSTAINED - 1].0;
        Some(if first_part > 0.0 {
            format!(
                "{:.0} times its largest in the first 1/{FIRST_PART} of those steps",
                d / first_part
            )
        } else {
            format!("from 0 in the first 1/{FIRST_PART} of those steps")
        })
    }

    /// The message, if the run's steps exceed the limit (rule 2) and D,
    /// now `(d, i)`, grew (rule 3) as `growth` says.
    fn diverging<M: Model>(&self, t: f64, (d, i): (f64, usize), growth: &str) -> Option<String> {
        let (least, t_least) = self.limit.filter(|&(l, _)| self.h > l)?;
        let (first, t_first) = self.first_limit?;
        let md = M::description();
        let state = md.variables[md.states[i] as usize].name;
        let limit = if format!("{least:.3e}") == format!("{first:.3e}") {
            format!("{first:.3e} s at t = {} s", Num(t_first))
        } else {
            format!(
                "{first:.3e} s at t = {} s, and {least:.3e} s at t = {} s (the least along those steps)",
                Num(t_first),
                Num(t_least)
            )
        };
        Some(format!(
            "the importer's steps of h = {:.5e} s since t = {} s are forward Euler steps (x + h dx/dt) above this FMU's explicit stability limit: {limit} (forward Euler is stable while h < min -2 Re(lambda)/|lambda|^2 over the eigenvalues lambda of the Jacobian). The states diverge: at t = {} s the second difference of {state} is {d:.3} of its nominal after {} steps, {growth}. The results are not a solution of the model: take steps below {least:.3e} s, or an implicit or error-controlled solver such as CVode (logged once)",
            self.h,
            Num(self.t0),
            Num(t),
            self.steps,
        ))
    }
}

/// Whether `x` = `x0` + `h` · `dx0` to [`EULER_IDENTITY`] in every state.
fn is_euler_step(x0: &[f64], dx0: &[f64], h: f64, x: &[f64]) -> bool {
    x0.iter().zip(dx0).zip(x).all(|((&a, &da), &b)| {
        let inc = h * da;
        (b - (a + inc)).abs() <= EULER_IDENTITY * (a.abs() + inc.abs())
    })
}

/// max_i |x2 − 2 x1 + x0|_i / nominal_i, and the i.
fn second_difference(x0: &[f64], x1: &[f64], x2: &[f64], nominals: &[f64]) -> (f64, usize) {
    let mut best = (0.0, 0);
    for (i, (((&a, &b), &c), &n)) in x0.iter().zip(x1).zip(x2).zip(nominals).enumerate() {
        let d = (c - 2.0 * b + a).abs() / n.abs().max(f64::MIN_POSITIVE);
        if d > best.0 {
            best = (d, i);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_limit_is_two_over_lambda_for_a_real_mode_and_d_over_k_for_a_damped_pair() {
        assert_eq!(forward_euler_limit([(-4.0, 0.0), (-1.0, 0.0)]), Some(0.5));
        // m s^2 + d s + k = 0 with m = 1, d = 2, k = 101: lambda = -1 +- 10i
        let h = forward_euler_limit([(-1.0, 10.0), (-1.0, -10.0)]).unwrap();
        assert!((h - 2.0 / 101.0).abs() < 1e-15, "{h}");
        // neutral and growing modes give none
        assert_eq!(forward_euler_limit([(0.0, 0.0), (1.0, 3.0)]), None);
    }

    #[test]
    fn an_euler_step_is_recognised_and_a_backward_euler_step_is_not() {
        let (x0, dx0, h) = ([1.0, 2.0], [-3.0, 0.5], 0.1);
        let x1 = [x0[0] + h * dx0[0], x0[1] + h * dx0[1]];
        assert!(is_euler_step(&x0, &dx0, h, &x1));
        // backward Euler on x' = -3x: x1 = x0/(1 + 3h)
        let implicit = [x0[0] / (1.0 + 3.0 * h), x1[1]];
        assert!(!is_euler_step(&x0, &dx0, h, &implicit));
    }
}
