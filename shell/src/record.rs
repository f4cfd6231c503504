//! The instance record: the part of a model's instance that its
//! modelDescription.xml describes — parameters, inputs, the input
//! derivatives where the model declares canInterpolateInputs, the start
//! values of the states, the states, the time and the integrals
//! (`INTEGRALS`) — generated per model by `fmi2_codegen` as `vars::Record`
//! (with the model's own fields beside it, flattened into the same
//! serialised object), so that no model writes it by hand.
//!
//! A model that holds one gives it to the shell through
//! [`Model::record`](crate::Model::record) and
//! [`Model::record_mut`](crate::Model::record_mut) (the macro
//! [`record_access!`](crate::record_access) writes them, with `time` and
//! `state_mut`); on them the trait's defaults of `get` and `set` (a
//! parameter's or an input's field, a state's start value) and of
//! `state_view` stand.
use crate::{Interface, StateMut, StateView, Value, Variable};

/// What a set in the record set ([`InstanceRecord::set_described`]), so
/// that the model adds only its own consequences
/// ([`Model::after_set`](crate::Model::after_set)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Described {
    /// A parameter's field of `Parameters`.
    Parameter,
    /// An input's field of `Inputs`, its slot (its derivatives, if the
    /// record holds any, dropped: the shell's policy, [`crate::inputs`]).
    Input(usize),
    /// The start value of state k (the states reset to their starts).
    StateStart(usize),
    /// A derivative of the input of slot k
    /// ([`InstanceRecord::set_input_derivative`]).
    InputDerivative(usize),
    /// Nothing: the variable is neither a parameter, an input nor a state.
    Other,
}

/// The generated instance record as the shell sees it (object safe: the
/// model hands it out as `&dyn InstanceRecord`).
pub trait InstanceRecord {
    /// The model's generated variable enum.
    type Var: Variable;

    /// The model's time.
    fn time(&self) -> f64;

    /// The time and the continuous states, borrowed mutably.
    fn state_mut(&mut self) -> StateMut<'_>;

    /// The states, their start values and the integrals for the shell's
    /// checks from the description ([`crate::state_check`]), the integrals
    /// integrated where `integrating` (`integrated_where` says where, for
    /// the message).
    fn state_view(&self, integrating: bool, integrated_where: &'static str) -> StateView<'_>;

    /// [`state_view`](Self::state_view), integrated where the description's
    /// model integrates its integrals (in Co-Simulation, or also only
    /// while a Boolean parameter says so: `fmi2_codegen::Build::integrated_when`):
    /// the default of [`Model::state_view`](crate::Model::state_view).
    fn state_view_in(&self, interface: Interface) -> StateView<'_>;

    /// The value of `v` if it is a parameter or an input (their fields).
    fn held_value(&self, v: Self::Var) -> Option<Value>;

    /// The semantic check of an FMU state's input derivatives, if the
    /// record holds any ([`crate::InputRates::check_at`]: finite, none in
    /// Model Exchange, each set at a time the model has had); the shell's,
    /// before the model's own [`validate`](crate::Model::validate).
    fn check_input_rates(&self, interface: Interface) -> Result<(), String>;

    /// fmi2SetRealInputDerivatives of the input `v` into the record's
    /// input derivatives at its time ([`crate::InputRates::set`]): its
    /// slot, or None if the record holds none.
    fn set_input_derivative(&mut self, v: Self::Var, order: usize, value: f64) -> Option<usize>;

    /// The input `v` along its derivatives over the next step (None: held,
    /// or no input).
    fn input_polynomial(&self, v: Self::Var) -> Option<crate::Polynomial>;

    /// Whether some input derivative is set, so that an input varies
    /// within the next step ([`crate::InputRates::active`]; false if the
    /// record holds none): false, and no input's
    /// [`input_polynomial`](Self::input_polynomial) varies.
    fn inputs_vary(&self) -> bool;

    /// Sets `v` to a checked `value` where the description places it in
    /// the record: a parameter's or an input's field (an input's
    /// derivatives dropped), or a state's start value (the states reset to
    /// their starts); what it set.
    fn set_described(&mut self, v: Self::Var, value: Value) -> Described;
}

/// Inside `impl fmi2_shell::Model for M { ... }`: the accessors of the
/// instance record held at `self.PATH` (a field, or a dotted path of
/// fields) — `record`, `record_mut`, and on it `time` and `state_mut`.
///
/// ```ignore
/// impl fmi2_shell::Model for UsmContact {
///     fmi2_shell::record_access!(vars);
///     ...
/// }
/// ```
#[macro_export]
macro_rules! record_access {
    ($($field:ident).+) => {
        fn record(&self) -> Option<&dyn $crate::InstanceRecord<Var = Self::Var>> {
            Some(&self.$($field).+)
        }

        fn record_mut(&mut self) -> Option<&mut dyn $crate::InstanceRecord<Var = Self::Var>> {
            Some(&mut self.$($field).+)
        }

        fn time(&self) -> f64 {
            $crate::InstanceRecord::time(&self.$($field).+)
        }

        fn state_mut(&mut self) -> $crate::StateMut<'_> {
            $crate::InstanceRecord::state_mut(&mut self.$($field).+)
        }
    };
}
