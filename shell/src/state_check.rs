//! The generic half of a model's FMU-state validation, from its
//! modelDescription.xml alone: what every model's `validate` would
//! otherwise restate about its continuous states and its integrals
//! (`INTEGRALS`, the outputs with `dependencies=""`: a ledger's energies).
//!
//! A model hands the shell a [`StateView`] of its FMU state
//! ([`crate::Model::state_view`]); [`check`] refuses, naming the first
//! number that fails, its value and the rule:
//!
//! - a state or a state's start value that is not finite;
//! - a state or a start value outside the state's declared min/max (the
//!   current states are not bounded in Model Exchange after
//!   initialisation: there the importer's solver sets them with
//!   fmi2SetContinuousStates, which checks only their finiteness);
//! - the start value of a state with `initial="calculated"` (no importer
//!   can set it) other than the description's (0 where it gives none);
//! - in Instantiated, a state that differs from its start value (nothing
//!   has computed the states yet; Initialization Mode may already have);
//! - an integral that is not finite or outside its declared min/max, or
//!   not at its start value (0 where none is given) where nothing
//!   integrates it: before fmi2ExitInitializationMode, and wherever the
//!   model says it does not ([`StateView::integrating`]).
//!
//! The model's own `validate` then checks only its own consistency rules.
#![forbid(unsafe_code)]

use crate::{Initial, Interface, Mode, ModelDescription, Num, VarInfo};

/// What the shell checks of a model's FMU state, borrowed from it.
#[derive(Debug, Clone, Copy)]
pub struct StateView<'a> {
    /// The continuous states, in the order of the description's states.
    pub x: &'a [f64],
    /// Their start values: the description's, or as an importer set them
    /// before initialisation (a model that keeps none gives `x`).
    pub start: &'a [f64],
    /// The integrals, in the order of the description's `INTEGRALS`.
    pub integrals: &'a [f64],
    /// Whether the model integrates them in this state's interface and
    /// with its parameters once initialised (Co-Simulation, say): where it
    /// does not, they stay at their start values.
    pub integrating: bool,
    /// Where the model integrates them, for the message that refuses one
    /// off its start ("in Co-Simulation with integrate_energies = true").
    pub integrated_where: &'static str,
}

impl<'a> StateView<'a> {
    /// The view of a model that integrates its integrals in Co-Simulation
    /// only (its Model Exchange leaves them at their start values).
    pub fn integrated_in_co_simulation(
        x: &'a [f64],
        start: &'a [f64],
        integrals: &'a [f64],
        interface: Interface,
    ) -> Self {
        StateView {
            x,
            start,
            integrals,
            integrating: interface == Interface::CoSimulation,
            integrated_where: "in Co-Simulation",
        }
    }
}

/// Before fmi2ExitInitializationMode: nothing has been integrated yet.
pub fn before_initialisation(mode: Mode) -> bool {
    matches!(mode, Mode::Instantiated | Mode::InitializationMode)
}

/// The description's start value of `v` (0 where it gives none), the
/// value a model's `from_start_values` gives it.
fn start_of(v: &VarInfo) -> f64 {
    v.start.unwrap_or(0.0)
}

/// `what` = `x` finite and within `v`'s declared min/max, if `bounded`.
fn in_range(what: &str, v: &VarInfo, x: f64, bounded: bool) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("{what} = {} is not finite", Num(x)));
    }
    if !bounded {
        return Ok(());
    }
    if let Some(min) = v.min.filter(|&m| x < m) {
        return Err(format!(
            "{what} = {} is below its minimum {} (min in modelDescription.xml)",
            Num(x),
            Num(min)
        ));
    }
    if let Some(max) = v.max.filter(|&m| x > m) {
        return Err(format!(
            "{what} = {} is above its maximum {} (max in modelDescription.xml)",
            Num(x),
            Num(max)
        ));
    }
    Ok(())
}

fn lengths(d: &ModelDescription, view: &StateView) -> Result<(), String> {
    let n = d.states.len();
    if view.x.len() != n || view.start.len() != n || view.integrals.len() != d.integrals.len() {
        return Err(format!(
            "{} states, {} start values and {} integrals, but the description has {n} states and {} integrals",
            view.x.len(),
            view.start.len(),
            view.integrals.len(),
            d.integrals.len()
        ));
    }
    Ok(())
}

/// The states and their start values (the module's first four rules).
fn check_states(
    d: &ModelDescription,
    view: &StateView,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    let bounded = interface == Interface::CoSimulation || before_initialisation(mode);
    for (k, (&x, &x0)) in view.x.iter().zip(view.start).enumerate() {
        let v = &d.variables[d.states[k] as usize];
        let name = v.name;
        in_range(&format!("x[{k}] ({name})"), v, x, bounded)?;
        in_range(&format!("start_x[{k}] (start of {name})"), v, x0, true)?;
        if v.initial == Initial::Calculated && x0 != start_of(v) {
            return Err(format!(
                "start_x[{k}] (start of {name}) = {}: {name} is calculated (initial = \"calculated\"), so no importer sets its start, which is {}",
                Num(x0),
                Num(start_of(v))
            ));
        }
    }
    let off_start = view.x.iter().zip(view.start).position(|(x, x0)| x != x0);
    if let (Mode::Instantiated, Some(k)) = (mode, off_start) {
        return Err(format!(
            "x[{k}] ({}) = {} differs from its start value {} in Instantiated (the states are their start values until initialisation)",
            d.variables[d.states[k] as usize].name,
            Num(view.x[k]),
            Num(view.start[k])
        ));
    }
    Ok(())
}

/// The integrals (the module's last rule).
fn check_integrals(
    d: &ModelDescription,
    view: &StateView,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    let integrated = view.integrating && !before_initialisation(mode);
    for (&vr, &q) in d.integrals.iter().zip(view.integrals) {
        let v = &d.variables[vr as usize];
        in_range(v.name, v, q, true)?;
        if !integrated && q != start_of(v) {
            return Err(format!(
                "{} = {} in {mode:?} of {interface:?}: it stays at its start {} where nothing integrates it (it is integrated from fmi2ExitInitializationMode on, {})",
                v.name,
                Num(q),
                Num(start_of(v)),
                view.integrated_where
            ));
        }
    }
    Ok(())
}

/// The generic checks of an FMU state of `d` in `mode` of `interface`
/// (the module's rules), the first that fails.
pub fn check(
    d: &ModelDescription,
    view: &StateView,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    lengths(d, view)?;
    check_states(d, view, mode, interface)?;
    check_integrals(d, view, mode, interface)
}
