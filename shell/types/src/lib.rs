//! The kinds of an FMI 2.0 ScalarVariable, as modelDescription.xml names
//! them: one definition for the build-time generator (`fmi2_codegen`, which
//! parses them) and the runtime shell (`fmi2_shell`, whose checks and state
//! machine read them from the generated table).
#![forbid(unsafe_code)]

/// The variable's type element (String variables are not supported).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    Enumeration,
}

/// `causality` (default local).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` (default continuous).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
    /// No `initial` attribute.
    None,
}
