//! The variable table as the generated code gives it, and the checks every
//! value passes before a model sees it.
#![forbid(unsafe_code)]

pub use fmi2_types::{Causality, Initial, VarType, Variability};

use crate::Num;

/// What modelDescription.xml says of one variable.
#[derive(Debug)]
pub struct VarInfo {
    pub name: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    /// A continuous state (it has a `der(...)` in the XML).
    pub is_state: bool,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub nominal: Option<f64>,
}

/// What the shell needs of a whole modelDescription.xml.
#[derive(Debug)]
pub struct ModelDescription {
    pub guid: &'static str,
    pub model_name: &'static str,
    /// By value reference (the generator makes them equal to the position).
    pub variables: &'static [VarInfo],
    pub n_states: usize,
    /// Value references of the states, in the order of the state vector.
    pub states: &'static [u32],
    /// Value references of their derivatives, in the same order.
    pub derivatives: &'static [u32],
    pub n_event_indicators: usize,
    pub log_categories: &'static [&'static str],
    /// `<ModelStructure>`'s Outputs and Derivatives, by value reference.
    pub unknowns: &'static [Unknown],
    /// `<ModelStructure>`'s InitialUnknowns, by value reference.
    pub initial_unknowns: &'static [Unknown],
    /// The outputs whose dependencies are empty (`dependencies=""`): the
    /// integrals over a run (`INTEGRALS` of the generated code), by value
    /// reference in the XML's order.
    pub integrals: &'static [u32],
    /// The Real inputs, by value reference in the XML's order: the
    /// variables whose input derivatives every step checks
    /// ([`crate::inputs::check_step`]), without a scan of every variable.
    pub real_inputs: &'static [u32],
    /// `<CoSimulation maxOutputDerivativeOrder>` (0 where not given).
    pub max_output_derivative_order: i32,
    /// `<CoSimulation canInterpolateInputs>`.
    pub can_interpolate_inputs: bool,
}

/// One unknown of `<ModelStructure>` and the knowns it depends on (value
/// references; None: no list given, it may depend on every known).
#[derive(Debug)]
pub struct Unknown {
    pub vr: u32,
    pub dependencies: Option<&'static [u32]>,
    /// `dependenciesKind`, one per dependency (None: every one dependent).
    pub kinds: Option<&'static [DependencyKind]>,
}

/// How a known enters an unknown (FMI 2.0.4 §2.2.8 dependenciesKind, FMI
/// 3.0.2 §2.4.8): `Dependent` no particular structure; the others linear,
/// the factor a constant (`Constant`), fixed after initialisation
/// (`Fixed`), changed only with tunable parameters (`Tunable`) or at events
/// (`Discrete`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    Dependent,
    Constant,
    Fixed,
    Tunable,
    Discrete,
}

/// The generated variable enum of a model.
pub trait Variable: Copy + std::fmt::Debug + PartialEq + 'static {
    fn from_vr(vr: u32) -> Option<Self>;
    fn info(self) -> &'static VarInfo;
}

/// A scalar value of any FMI type, as it crosses the API.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

impl Value {
    pub fn as_f64(self) -> f64 {
        match self {
            Value::Real(v) => v,
            Value::Integer(v) => f64::from(v),
            Value::Boolean(v) => f64::from(u8::from(v)),
        }
    }
}

/// The refusal of a value reference that is not one of the `n` variables.
pub(crate) fn unknown_reference(vr: u32, n: usize) -> String {
    format!(
        "unknown value reference {vr}: this FMU's are 0 to {} (modelDescription.xml)",
        n.saturating_sub(1)
    )
}

impl VarInfo {
    /// `x` as this variable's type shows it: a Real in its shortest
    /// round-trip form, an Integer, enumeration or Boolean as an integer.
    fn show(&self, x: f64) -> String {
        match self.ty {
            VarType::Real => Num(x).to_string(),
            _ => format!("{}", x as i64),
        }
    }

    /// Type, finiteness and the XML's min/max; nothing is clamped.
    pub fn check(&self, value: Value) -> Result<(), String> {
        let name = self.name;
        let type_ok = matches!(
            (self.ty, value),
            (VarType::Real, Value::Real(_))
                | (VarType::Integer | VarType::Enumeration, Value::Integer(_))
                | (VarType::Boolean, Value::Boolean(_))
        );
        if !type_ok {
            return Err(format!(
                "{name} is of type {:?}: the value {value:?} is of another type",
                self.ty
            ));
        }
        let x = value.as_f64();
        if !x.is_finite() {
            return Err(format!(
                "{name} = {} is not a finite number (every value must be finite)",
                Num(x)
            ));
        }
        if let Some(min) = self.min.filter(|&m| x < m) {
            return Err(format!(
                "{name} = {} is below its minimum {} (min in modelDescription.xml; nothing is clamped)",
                self.show(x),
                self.show(min)
            ));
        }
        if let Some(max) = self.max.filter(|&m| x > m) {
            return Err(format!(
                "{name} = {} is above its maximum {} (max in modelDescription.xml; nothing is clamped)",
                self.show(x),
                self.show(max)
            ));
        }
        Ok(())
    }
}
