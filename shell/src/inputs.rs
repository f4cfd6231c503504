//! The Co-Simulation input derivatives of fmi2SetRealInputDerivatives,
//! once for every model: storage, anchoring, reset and the polynomial.
//!
//! Invariants (tested in shell/tests/inputs.rs):
//! - a derivative of input slot k is anchored at the time it was set,
//!   `t_ref[k]` (the beginning of that communication step, where the
//!   importer set the value first): over the following steps the input is
//!   u(t) = u + u′ (t − t_ref) + ½ u″ (t − t_ref)², u the value last set;
//! - it holds until the input's next fmi2SetReal, which resets both of its
//!   orders to 0 (the FMI 2.0 text says only that derivatives are set at the
//!   beginning of a communication step, nothing of when they end: this is
//!   the shell's rule), or a new derivative of the same order, which
//!   re-anchors the input at the new time (the other order is kept);
//! - `active` is true exactly when some derivative is nonzero: then, and
//!   only then, the inputs vary within a step (a model may skip the
//!   polynomial otherwise, and must not hold a steady state);
//! - every stored number is finite (the shell refuses non-finite
//!   derivatives; [`InputRates::check`] refuses them in a restored state).
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};

/// The first and second time derivatives of `N` continuous Real inputs,
/// each about the time it was set (see the module's invariants).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputRates<const N: usize> {
    /// `d[k] = [u′, u″]` of input slot k.
    #[serde(with = "arrays")]
    pub d: [[f64; 2]; N],
    /// The time each input's polynomial starts from.
    #[serde(with = "arrays")]
    pub t_ref: [f64; N],
    /// Whether any derivative is nonzero (the inputs then vary in time).
    pub active: bool,
}

impl<const N: usize> Default for InputRates<N> {
    fn default() -> Self {
        InputRates {
            d: [[0.0; 2]; N],
            t_ref: [0.0; N],
            active: false,
        }
    }
}

impl<const N: usize> InputRates<N> {
    fn refresh(&mut self) {
        self.active = self.d.iter().flatten().any(|&d| d != 0.0);
    }

    /// Sets derivative `order` (1 or 2) of input slot `k` at time `t`, the
    /// beginning of the communication step: the polynomial starts there
    /// from the value last set (set the value first, as the standard's
    /// examples do; the other order is kept).
    pub fn set(&mut self, k: usize, order: usize, value: f64, t: f64) {
        self.t_ref[k] = t;
        self.d[k][order - 1] = value;
        self.refresh();
    }

    /// A fmi2SetReal of input slot `k`: its derivatives are reset.
    pub fn reset(&mut self, k: usize) {
        self.d[k] = [0.0; 2];
        self.refresh();
    }

    /// The inputs `u` (by slot, as last set) at time `t` along their
    /// polynomials; `u` itself while no derivative is set.
    pub fn at(&self, mut u: [f64; N], t: f64) -> [f64; N] {
        if self.active {
            for (k, x) in u.iter_mut().enumerate() {
                *x = self.polynomial(k, *x).value(t);
            }
        }
        u
    }

    /// Input slot `k` along its derivatives from `u`, its value as last set.
    pub fn polynomial(&self, k: usize, u: f64) -> Polynomial {
        Polynomial {
            u,
            d: self.d[k],
            t_ref: self.t_ref[k],
        }
    }

    /// du/dt of input slot `k` at time `t` (0 where no derivative is set).
    pub fn rate(&self, k: usize, t: f64) -> f64 {
        let [d1, d2] = self.d[k];
        d1 + d2 * (t - self.t_ref[k])
    }

    /// du/dt of every input at time `t`.
    pub fn rates_at(&self, t: f64) -> [f64; N] {
        std::array::from_fn(|k| self.rate(k, t))
    }

    /// The invariants a restored state must meet: every number finite, the
    /// flag agreeing with the derivatives.
    pub fn check(&self) -> Result<(), String> {
        if let Some(x) = self
            .d
            .iter()
            .flatten()
            .chain(&self.t_ref)
            .find(|x| !x.is_finite())
        {
            return Err(format!(
                "an input derivative or its anchor is {}",
                crate::Num(*x)
            ));
        }
        if self.active != self.d.iter().flatten().any(|&d| d != 0.0) {
            return Err(format!(
                "the input derivatives' flag rates.active = {} disagrees with them (true exactly when one is nonzero)",
                self.active
            ));
        }
        Ok(())
    }

    /// The semantic check of an FMU state's input derivatives at the
    /// model's `time`: [`Self::check`], then none in Model Exchange
    /// (fmi2SetRealInputDerivatives is Co-Simulation's), and each set at a
    /// time the model has had (`t_ref` ≤ `time`, or 0: set before
    /// fmi2SetupExperiment moved the time). `name(k)` names input slot k.
    pub fn check_at(
        &self,
        time: f64,
        co_simulation: bool,
        name: impl Fn(usize) -> &'static str,
    ) -> Result<(), String> {
        for k in 0..N {
            for (o, d) in self.d[k].iter().enumerate() {
                if !d.is_finite() || (!co_simulation && *d != 0.0) {
                    return Err(format!(
                        "input derivative of order {} of {} = {}: must be finite, and 0 in Model Exchange (fmi2SetRealInputDerivatives is Co-Simulation's)",
                        o + 1,
                        name(k),
                        crate::Num(*d)
                    ));
                }
            }
            let t_ref = self.t_ref[k];
            if !t_ref.is_finite() || (self.d[k] != [0.0; 2] && t_ref > time && t_ref != 0.0) {
                return Err(format!(
                    "the time its derivatives of {} were set at, t_ref = {} s, is after the model's time {} s (an input derivative is set at the current time)",
                    name(k),
                    crate::Num(t_ref),
                    crate::Num(time)
                ));
            }
        }
        self.check()
    }
}

/// One input along its derivatives, as a model uses it within a step:
/// u(t) = u + s (u′ + ½ u″ s), s = t − t_ref (the module's invariants).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polynomial {
    /// The value last set, at `t_ref`.
    pub u: f64,
    /// `[u′, u″]`.
    pub d: [f64; 2],
    /// The time the polynomial starts from.
    pub t_ref: f64,
}

impl Polynomial {
    /// u(t), evaluated as [`InputRates::at`] does (the same rounding).
    pub fn value(&self, t: f64) -> f64 {
        let s = t - self.t_ref;
        self.u + s * (self.d[0] + 0.5 * s * self.d[1])
    }

    /// Whether the input varies in time at all.
    pub fn varies(&self) -> bool {
        self.d != [0.0; 2]
    }

    /// The times of u's extreme values over [t0, t1]: the ends and, for
    /// u″ ≠ 0, the stationary point u′ + u″ s = 0 where it lies inside (a
    /// polynomial of order ≤ 2 has no other).
    pub fn extreme_times(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> {
        let [d1, d2] = self.d;
        let stationary = (d2 != 0.0)
            .then(|| self.t_ref - d1 / d2)
            .filter(|t| *t > t0 && *t < t1);
        [t0, t1].into_iter().chain(stationary)
    }

    /// The first of u's extreme values over [t0, t1] that `check` refuses:
    /// its time, the value and `check`'s message. None: every value of u
    /// over [t0, t1] is accepted (`check` accepting an interval of values,
    /// as min/max and a sign rule do).
    pub fn refused(
        &self,
        t0: f64,
        t1: f64,
        check: impl Fn(f64) -> Result<(), String>,
    ) -> Option<(f64, f64, String)> {
        self.extreme_times(t0, t1).find_map(|t| {
            let u = self.value(t);
            check(u).err().map(|m| (t, u, m))
        })
    }

    /// The longest step from `t0`, at most `h`, over which `check` accepts
    /// every value of u (0 if it refuses u(t0)): by bisection on the step,
    /// each candidate checked as [`Self::refused`] checks, so a retry with
    /// this step passes the same test bit for bit.
    pub fn longest_step(&self, t0: f64, h: f64, check: impl Fn(f64) -> Result<(), String>) -> f64 {
        let ok = |h: f64| self.refused(t0, t0 + h, &check).is_none();
        if ok(h) {
            return h;
        }
        let (mut lo, mut hi) = (0.0, h);
        if !ok(lo) {
            return 0.0;
        }
        // the float halving ends where lo and hi are neighbours (at most
        // some 1 100 halvings, down to the denormals)
        loop {
            let mid = lo + 0.5 * (hi - lo);
            if mid <= lo || mid >= hi {
                return lo;
            }
            if ok(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }
}

/// Before a Co-Simulation step [t0, t0 + h] (docs/reliability.md, "Inputs
/// along their derivatives obey the bounds"): every input
/// with derivatives set keeps, at each of its extreme values over the
/// step ([`Polynomial::extreme_times`]), to what a value set directly must
/// meet ([`crate::instance::check_value`]: the variable table's min/max and
/// the model's own rule, one function for both). Otherwise the step is
/// refused before any work with fmi2Discard (FMI 2.0.4 §4.2.3: the slave
/// did only a part of the step, here none of it, and the master may redo
/// it with a shorter one), the state unchanged; the message names the
/// variable, the value, the time it would reach it, the bound's rule, and
/// the longest step from t0 that stays within it.
pub fn check_step<M: crate::Model>(model: &M, t0: f64, h: f64) -> crate::CallResult {
    use crate::{Num, Value, Variable};
    if M::MAX_INPUT_DERIVATIVE_ORDER == 0 || !model.inputs_vary() {
        // fmi2SetRealInputDerivatives refuses every call, or no derivative
        // is set: no input varies. Asking each Real input for its
        // polynomial regardless cost USMContact's held step 464 of its
        // 1 354 instructions (pack/bench --against 83e687f).
        return Ok(());
    }
    // The Real inputs only: a scan of every variable here cost USMContact's
    // held step 2.8 times its instructions (pack/bench --against 83e687f).
    for &vr in M::description().real_inputs {
        let Some(v) = M::Var::from_vr(vr) else {
            continue;
        };
        let info = v.info();
        let Some(p) = model.input_polynomial(v).filter(Polynomial::varies) else {
            continue;
        };
        let check = |u: f64| crate::instance::check_value::<M>(v, Value::Real(u));
        let Some((t, u, rule)) = p.refused(t0, t0 + h, check) else {
            continue;
        };
        let longest = p.longest_step(t0, h, check);
        let retry = if longest > 0.0 {
            format!(
                "it leaves its range at t = {} s: the longest step from t0 = {} s within it is {} s (restore an FMU state saved before this step and retry with a step up to that)",
                Num(t0 + longest),
                Num(t0),
                Num(longest)
            )
        } else {
            format!(
                "it is out of range from t0 = {} s on: no step from here keeps it (set {} or its derivatives anew from an FMU state saved before)",
                Num(t0),
                info.name
            )
        };
        return Err(crate::Failure::Discard(format!(
            "{name} along its input derivatives (u = {} at t_ref = {} s, du/dt = {}, d2u/dt2 = {}) would be {} at t = {} s within the step [{}, {}] s: {rule}; nothing was computed, the state stays at t = {} s; {retry}",
            Num(p.u),
            Num(p.t_ref),
            Num(p.d[0]),
            Num(p.d[1]),
            Num(u),
            Num(t),
            Num(t0),
            Num(t0 + h),
            Num(t0),
            name = info.name,
        )));
    }
    Ok(())
}

/// serde of `[T; N]` for any N (serde's own stops at 32): a sequence of
/// exactly N elements, as serde writes a fixed-size array.
mod arrays {
    use serde::{de::Error, Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, T: Serialize, const N: usize>(
        a: &[T; N],
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>, T: Deserialize<'de>, const N: usize>(
        d: D,
    ) -> Result<[T; N], D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        let n = v.len();
        v.try_into()
            .map_err(|_| D::Error::custom(format!("{n} elements where {N} are expected")))
    }
}
