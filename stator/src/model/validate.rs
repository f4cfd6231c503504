//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): every field of [`UsmStator`] in its range and
//! consistent with the others, the mode and the interface, or a message
//! naming the first field that fails, its value and the rule. The shell has
//! checked the identity, the mode against the interface, the experiment, the
//! time, every parameter and input through the setters' checks, and the
//! states and integrated energies from the description (`state_view`).
#![forbid(unsafe_code)]
use fmi2_shell::{Interface, Mode, Num};

use super::variables::{Variables, ENERGIES};
use super::UsmStator;

/// Before fmi2ExitInitializationMode: nothing has been integrated yet.
fn before_initialisation(mode: Mode) -> bool {
    matches!(mode, Mode::Instantiated | Mode::InitializationMode)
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

/// The losses E_copper, E_dielectric, E_damping (integrals of a
/// resistance, a conductance or a damping times a square) not negative
/// beyond the rounding of the ledger's forms (1e-9 of the energies'
/// scale; E_in, E_contact, E_contact_envelope and E_retune take either
/// sign), and the stored energy at the last step's end set from
/// initialisation on. The shell has checked that they are finite and at
/// their start values where nothing integrates them ([`UsmStator`]'s
/// `state_view`).
fn check_energies(v: &Variables, mode: Mode) -> Result<(), String> {
    let scale: f64 = v.energy.iter().map(|e| e.abs()).sum();
    for (k, (e, var)) in v.energy.iter().zip(ENERGIES).enumerate() {
        let loss = (1..=3).contains(&k);
        if loss && *e < -1e-9 * scale {
            return Err(format!(
                "{} = {} J is negative: a loss only grows (rounding allows -1e-9 of the energies' scale, {} J)",
                var.info().name,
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

/// The fields of a [`UsmStator`] state, in order; the first that fails
/// (the shell has checked the states and energies from the description).
pub(super) fn check_fields(m: &UsmStator, mode: Mode, interface: Interface) -> Result<(), String> {
    check_levels(&m.vars, mode, interface)?;
    check_energies(&m.vars, mode)
}
