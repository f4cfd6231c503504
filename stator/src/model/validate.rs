//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): its own fields in range and consistent, or a
//! message naming the first that fails, its value and the rule. The shell
//! has checked the rest: identity, mode, experiment, time, parameters and
//! inputs, and from the description the states and energies (`state_view`).
#![forbid(unsafe_code)]
use fmi2_shell::{Interface, Mode, Num};

use super::variables::{Variables, ENERGIES};

/// Before fmi2ExitInitializationMode: nothing has been integrated yet.
fn before_initialisation(mode: Mode) -> bool {
    matches!(mode, Mode::Instantiated | Mode::InitializationMode)
}

/// The square wave's levels: ±1, and, wherever the model updates them
/// with θ (Co-Simulation after every step, any interface before
/// initialisation, where θ is set only as a start value), the levels of
/// the current θ. Model Exchange moves them at its time events, so there
/// θ may have passed a switching instant the event has not handled yet.
pub(super) fn check_levels(v: &Variables, mode: Mode, interface: Interface) -> Result<(), String> {
    let [l1, l2] = v.level.map(Num);
    if v.level.iter().any(|l| l.abs() != 1.0) {
        return Err(format!(
            "the square-wave levels = [{l1}, {l2}] must be +1 or -1"
        ));
    }
    let mut at_theta = v.clone();
    at_theta.update_levels();
    if at_theta.level != v.level
        && (interface == Interface::CoSimulation || before_initialisation(mode))
    {
        let ([a1, a2], theta) = (at_theta.level.map(Num), Num(v.x[super::vars::state::theta]));
        return Err(format!(
            "the square-wave levels = [{l1}, {l2}] are not those of theta = {theta} rad, [{a1}, {a2}] (in {mode:?} of {interface:?} they follow theta)"
        ));
    }
    Ok(())
}

/// The losses E_copper, E_dielectric, E_damping (integrals of a
/// resistance, a conductance or a damping times a square) not negative
/// beyond the rounding of the ledger's forms (1e-9 of the energies'
/// scale; E_in, E_contact, E_contact_envelope and E_retune take either
/// sign), and the stored energy at the last step's end set from
/// initialisation on.
pub(super) fn check_energies(v: &Variables, mode: Mode) -> Result<(), String> {
    let scale: f64 = v.energy.iter().map(|e| e.abs()).sum();
    let losses = v.energy.iter().zip(ENERGIES).take(4).skip(1);
    if let Some((e, var)) = losses.into_iter().find(|(e, _)| **e < -1e-9 * scale) {
        return Err(format!(
            "{} = {} J is negative: a loss only grows (rounding allows -1e-9 of the energies' scale, {} J)",
            var.info().name,
            Num(*e),
            Num(scale)
        ));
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
