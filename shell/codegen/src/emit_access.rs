//! [`Description`] → the one getter and setter dispatch of a model's
//! variables by where the description places them, so that a model's own
//! `get` and `set` hold only what is its own:
//!
//! - `Var::value`: a parameter's or an input's field (`Parameters::get`,
//!   `Inputs::get`), the independent variable, a state, a state derivative
//!   or an integral (`Var::standard_value`), and a computed variable as the
//!   model's closure gives it (`Computed`);
//! - `Var::set_described`: a parameter's or an input's field, or a state's
//!   start value (which resets the states to their starts: what a state set
//!   before initialisation means); it returns what it set
//!   (`Described`), so that the model adds its own consequences (an input's
//!   derivatives dropped, a phase re-anchored).
use std::fmt::Write as _;

use crate::Description;

/// `Described`, `Var::value` and `Var::set_described`.
pub fn emit_access(c: &mut String, _d: &Description) {
    let _ = writeln!(
        c,
        "
/// What [`Var::set_described`] set (`fmi2_shell::Described`, of its `InstanceRecord`).
#[allow(unused_imports)]
pub use fmi2_shell::Described;

impl Var {{
    /// This variable's value where the description places it: a parameter's or an
    /// input's field, time, a state, a state derivative or an integral (from the
    /// model's `(time, x, dx, q)`, [`Var::standard_value`]); a computed variable as
    /// `computed` gives it.
    #[allow(dead_code)]
    #[inline]
    pub fn value(
        self,
        p: &Parameters,
        i: &Inputs,
        (time, x, dx, q): (f64, &[f64], &[f64], &[f64]),
        computed: impl FnOnce(Computed) -> f64,
    ) -> fmi2_shell::Value {{
        if let Some(value) = p.get(self).or_else(|| i.get(self)) {{ return value; }}
        if let Some(value) = self.standard_value(time, x, dx, q) {{ return fmi2_shell::Value::Real(value); }}
        match self.computed() {{
            Some(c) => fmi2_shell::Value::Real(computed(c)),
            None => unreachable!(\"{{self:?}}: every variable is a parameter, an input, a standard one or computed\"),
        }}
    }}

    /// Sets this variable to `value` where the description places it: a parameter's
    /// or an input's field, or a state's start value `start[k]`, which resets the
    /// states `x` to their starts; what it set.
    #[allow(dead_code)]
    pub fn set_described(
        self,
        value: fmi2_shell::Value,
        p: &mut Parameters,
        i: &mut Inputs,
        start: &mut [f64],
        x: &mut [f64],
    ) -> Described {{
        if p.set(self, value) {{ return Described::Parameter; }}
        if i.set(self, value) {{ return Inputs::slot(self).map_or(Described::Other, Described::Input); }}
        if let Some(k) = self.state() {{
            start[k] = value.as_f64();
            x.copy_from_slice(start);
            return Described::StateStart(k);
        }}
        Described::Other
    }}
}}"
    );
}
