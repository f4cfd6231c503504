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
                let s = t - self.t_ref[k];
                *x += s * (self.d[k][0] + 0.5 * s * self.d[k][1]);
            }
        }
        u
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
