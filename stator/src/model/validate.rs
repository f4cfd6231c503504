//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): every field of [`UsmStator`] in its range and
//! consistent with the others, the mode and the interface, or a message
//! naming the first field that fails, its value and the rule. The shell has
//! checked the identity, the mode against the interface, the experiment, the
//! time and every parameter and input through the setters' checks.
#![forbid(unsafe_code)]
use fmi2_shell::{Interface, Mode, Num};

use super::variables::{Variables, ENERGIES};
use super::vars::STATES;
use super::UsmStator;

/// Before fmi2ExitInitializationMode: nothing has been integrated yet.
fn before_initialisation(mode: Mode) -> bool {
    matches!(mode, Mode::Instantiated | Mode::InitializationMode)
}

/// The first non-finite number of the states and their start values.
fn check_finite(v: &Variables) -> Result<(), String> {
    for (k, (x, x0)) in v.x.iter().zip(&v.start_x).enumerate() {
        let name = STATES[k].info().name;
        if !x.is_finite() {
            return Err(format!("x[{k}] ({name}) = {} is not finite", Num(*x)));
        }
        if !x0.is_finite() {
            return Err(format!(
                "start_x[{k}] (start of {name}) = {} is not finite",
                Num(*x0)
            ));
        }
    }
    Ok(())
}

/// The square wave's levels: ±1, and, wherever the model updates them
/// with θ (Co-Simulation after every step, any interface before
/// initialisation, where θ is set only as a start value), the levels of
/// the current θ. Model Exchange moves them at its time events, so there
/// θ may have passed a switching instant the event has not handled yet.
fn check_levels(v: &Variables, mode: Mode, interface: Interface) -> Result<(), String> {
    if v.level.iter().any(|l| l.abs() != 1.0) {
        return Err(format!(
            "the square-wave levels = [{}, {}] must be +1 or -1",
            Num(v.level[0]),
            Num(v.level[1])
        ));
    }
    if interface == Interface::CoSimulation || before_initialisation(mode) {
        let mut at_theta = v.clone();
        at_theta.update_levels();
        if at_theta.level != v.level {
            return Err(format!(
                "the square-wave levels = [{}, {}] are not those of theta = {} rad, [{}, {}] (in {mode:?} of {interface:?} they follow theta)",
                Num(v.level[0]),
                Num(v.level[1]),
                Num(v.x[super::vars::state::theta]),
                Num(at_theta.level[0]),
                Num(at_theta.level[1])
            ));
        }
    }
    Ok(())
}

/// The integrated energies: finite; at their start values where nothing
/// integrates them (Model Exchange, before initialisation); the losses
/// E_copper, E_dielectric, E_damping (integrals of a resistance, a
/// conductance or a damping times a square) not negative beyond the
/// rounding of the ledger's forms (1e-9 of the energies' scale); E_in,
/// E_contact, E_contact_envelope and E_retune take either sign.
fn check_energies(v: &Variables, mode: Mode, interface: Interface) -> Result<(), String> {
    let integrated = interface == Interface::CoSimulation && !before_initialisation(mode);
    let scale: f64 = v.energy.iter().map(|e| e.abs()).sum();
    for (k, (e, var)) in v.energy.iter().zip(ENERGIES).enumerate() {
        let name = var.info().name;
        if !e.is_finite() {
            return Err(format!("{name} = {} J is not finite", Num(*e)));
        }
        let start = var.info().start.unwrap_or(0.0);
        if !integrated && *e != start {
            return Err(format!(
                "{name} = {} J in {mode:?} of {interface:?}: it stays at its start {} J where nothing integrates it (Model Exchange, before initialisation)",
                Num(*e),
                Num(start)
            ));
        }
        let loss = (1..=3).contains(&k);
        if loss && *e < -1e-9 * scale {
            return Err(format!(
                "{name} = {} J is negative: a loss only grows (rounding allows -1e-9 of the energies' scale, {} J)",
                Num(*e),
                Num(scale)
            ));
        }
    }
    match v.e_end {
        Some(e) if !e.is_finite() => Err(format!("e_end = {} J is not finite", Num(e))),
        Some(e) if before_initialisation(mode) => Err(format!(
            "e_end = {} J in {mode:?}: the stored energy at the last step's end is set from fmi2ExitInitializationMode on",
            Num(e)
        )),
        None if !before_initialisation(mode) => Err(format!(
            "e_end = None in {mode:?}: fmi2ExitInitializationMode sets the stored energy at the last step's end"
        )),
        _ => Ok(()),
    }
}

/// The fields of a [`UsmStator`] state, in order; the first that fails.
pub(super) fn check_fields(m: &UsmStator, mode: Mode, interface: Interface) -> Result<(), String> {
    let v = &m.vars;
    check_finite(v)?;
    check_levels(v, mode, interface)?;
    check_energies(v, mode, interface)?;
    if mode == Mode::Instantiated && v.x != v.start_x {
        return Err(format!(
            "the states x = {:?} differ from their start values {:?} in Instantiated (they are the start values until initialisation)",
            v.x, v.start_x
        ));
    }
    Ok(())
}
