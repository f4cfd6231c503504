//! Validation rules as data: what a model's variables must satisfy beyond
//! each one's type and min/max (the description's, [`crate::VarInfo::check`]),
//! declared once (a model crate's build.rs, `fmi2_codegen::Build::requires`
//! and `::grows`, generated as `vars::RULES`, handed to the shell as
//! [`crate::Model::RULES`]) and checked by the shell, with one standard
//! message per kind of rule, wherever they must hold:
//!
//! - [`Rule::Requires`], a combination of parameters the model cannot run
//!   (USMDrive's compliant contact law needs the envelope formulation):
//!   refused at fmi2ExitInitializationMode before the model's own
//!   initialisation (before it, an importer may pass through such a
//!   combination while it sets one parameter after the other), and in a
//!   restored FMU state from initialisation on;
//! - [`Rule::Grows`], an integral that only grows (a loss of a ledger):
//!   a restored FMU state whose integral is negative beyond the rounding
//!   of [`GROWS_ROUNDING`] of the integrals' scale (Σ|q|) is refused;
//! - [`Rule::Unstepped`], the states another formulation of a union state
//!   vector holds: a restored Co-Simulation state from initialisation on
//!   with one off its start value is refused.
//!
//! Beside them, the standard messages of two rules of a model's own
//! fields: [`set_from_initialisation`] and [`only_in_initialization`].
#![forbid(unsafe_code)]

use crate::state_check::before_initialisation;
use crate::{Interface, Mode, Model, ModelDescription, Num, StateView, Variable};

/// One value of an Integer, enumeration or Boolean parameter, with the
/// name of its item for the message (`contact_law = 2 (compliant)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Item {
    /// The parameter's value reference.
    pub vr: u32,
    pub value: i32,
    /// The item's name in the description ("" for a plain Integer).
    pub item: &'static str,
}

/// A rule of the model's variables (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// `when` needs `needs`: with the parameter of `when` at its value, the
    /// parameter of `needs` must be at its own; `why` says what the model
    /// cannot do otherwise and what to use instead.
    Requires {
        when: Item,
        needs: Item,
        why: &'static str,
    },
    /// The integral of this value reference (one of the description's
    /// `integrals`) only grows: a loss, not negative beyond rounding.
    Grows(u32),
    /// With the selector at `when`, Co-Simulation steps none of `states`
    /// (indices in the state vector: another formulation's of a union
    /// state vector): from initialisation on they stay at their start
    /// values (Model Exchange's importer may set them).
    Unstepped {
        when: Item,
        states: &'static [usize],
    },
}

/// The rounding a [`Rule::Grows`] integral may be negative by, relative to
/// the scale of all integrals (Σ|q|): the quadratures' sums of positive
/// and negative powers leave a few ulps of the largest.
pub const GROWS_ROUNDING: f64 = 1e-9;

impl Item {
    fn show(&self, d: &ModelDescription) -> String {
        let name = d.variables[self.vr as usize].name;
        match self.item {
            "" => format!("{name} = {}", self.value),
            item => format!("{name} = {} ({item})", self.value),
        }
    }
}

/// The standard message of a broken [`Rule::Requires`].
pub fn requires_message(d: &ModelDescription, when: &Item, needs: &Item, why: &str) -> String {
    format!("{} needs {}: {why}", when.show(d), needs.show(d))
}

/// The parameters' rules ([`Rule::Requires`]) among `rules` of a model of
/// description `d` whose parameters' values `value_of` gives by value
/// reference: the first broken, in the standard message.
pub fn check_requires(
    d: &ModelDescription,
    rules: &[Rule],
    mut value_of: impl FnMut(u32) -> Result<f64, String>,
) -> Result<(), String> {
    for rule in rules {
        if let Rule::Requires { when, needs, why } = rule {
            let mut holds = |i: &Item| value_of(i.vr).map(|x| x == f64::from(i.value));
            if holds(when)? && !holds(needs)? {
                return Err(requires_message(d, when, needs, why));
            }
        }
    }
    Ok(())
}

/// The value of model `m`'s variable of value reference `vr` now.
fn value_of<M: Model>(m: &mut M, vr: u32) -> Result<f64, String> {
    let v = M::Var::from_vr(vr).ok_or_else(|| format!("rule on unknown value reference {vr}"))?;
    Ok(m.get(v)?.as_f64())
}

/// [`check_requires`] of model `m`'s [`Model::RULES`] at its values now.
pub fn check_parameters<M: Model>(m: &mut M) -> Result<(), String> {
    check_requires(M::DESCRIPTION, M::RULES, |vr| value_of(m, vr))
}

/// The states' rules ([`Rule::Unstepped`]) of model `m`'s state in `mode`
/// of `interface` (its [`Model::state_view`]): the first broken, in the
/// standard message.
pub fn check_unstepped<M: Model>(
    m: &mut M,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    if interface != Interface::CoSimulation || before_initialisation(mode) {
        return Ok(());
    }
    let d = M::DESCRIPTION;
    for rule in M::RULES {
        let Rule::Unstepped { when, states } = rule else {
            continue;
        };
        if value_of(m, when.vr)? != f64::from(when.value) {
            continue;
        }
        let Some(view) = m.state_view(interface) else {
            continue;
        };
        if let Some(&k) = states.iter().find(|&&k| view.x[k] != view.start[k]) {
            return Err(format!(
                "x[{k}] ({}) = {} differs from its start value {}: with {} Co-Simulation does not step it",
                d.variables[d.states[k] as usize].name,
                Num(view.x[k]),
                Num(view.start[k]),
                when.show(d)
            ));
        }
    }
    Ok(())
}

/// A field the model sets at fmi2ExitInitializationMode (its solver, the
/// stored energy at the last step's end): set exactly from then on.
pub fn set_from_initialisation(name: &str, set: bool, mode: Mode) -> Result<(), String> {
    if set == before_initialisation(mode) {
        let state = if set { "set" } else { "missing" };
        return Err(format!(
            "{name} {state} in {mode:?}: it is set from fmi2ExitInitializationMode on"
        ));
    }
    Ok(())
}

/// A flag the model holds exactly in Initialization Mode.
pub fn only_in_initialization(name: &str, flag: bool, mode: Mode) -> Result<(), String> {
    if flag != (mode == Mode::InitializationMode) {
        return Err(format!(
            "{name} = {flag} in {mode:?} (true exactly in Initialization Mode)"
        ));
    }
    Ok(())
}

/// The integrals' rules ([`Rule::Grows`]) of a state `view`: the first
/// broken, in the standard message.
pub fn check_integrals(
    d: &ModelDescription,
    rules: &[Rule],
    view: &StateView,
) -> Result<(), String> {
    let scale: f64 = view.integrals.iter().map(|q| q.abs()).sum();
    for rule in rules {
        let Rule::Grows(vr) = rule else { continue };
        let k = d
            .integrals
            .iter()
            .position(|i| i == vr)
            .ok_or_else(|| format!("rule on value reference {vr}, which is no integral"))?;
        let q = view.integrals[k];
        if q < -GROWS_ROUNDING * scale {
            return Err(format!(
                "{} = {} is negative: a loss only grows (rounding allows -{GROWS_ROUNDING:e} of the integrals' scale, {})",
                d.variables[*vr as usize].name,
                Num(q),
                Num(scale)
            ));
        }
    }
    Ok(())
}
