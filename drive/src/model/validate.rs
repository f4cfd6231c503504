//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): its own consistency rules, or a message naming
//! the first field that fails, its value and the rule. The shell has
//! checked the identity, the mode against the interface, the experiment, the
//! time, every parameter and input through the setters' checks, and from
//! the description (`fmi2_shell::state_check`, on [`UsmDrive`]'s
//! `state_view`) the states and their start values (finite, in range, at
//! their start in Instantiated) and the energies (finite, 0 where nothing
//! integrates them), and the rules drive/build.rs declares
//! (`fmi2_shell::rules`: the compliant law's formulation, the losses that
//! only grow, the other formulation's states unstepped in Co-Simulation).
#![forbid(unsafe_code)]
use fmi2_shell::rules::{only_in_initialization, set_from_initialisation};
use fmi2_shell::state_check::before_initialisation;
use fmi2_shell::{Experiment, Interface, Mode, Num};

use super::vars::state;
use super::{solver_tolerance, UsmDrive};

/// The square wave's levels: ±1, and those of the current θ wherever the
/// model updates them with θ (Co-Simulation after every step, before
/// initialisation); Model Exchange moves them at its time events.
fn check_levels(m: &UsmDrive, mode: Mode, interface: Interface) -> Result<(), String> {
    let (l, theta) = (m.vars.own.level, m.vars.x[state::theta]);
    if l.iter().any(|l| l.abs() != 1.0) {
        return Err(format!("the square-wave levels = {l:?} must be +1 or -1"));
    }
    let at_theta = crate::levels_at(&m.drive_inputs().drive(), theta);
    if (interface == Interface::CoSimulation || before_initialisation(mode)) && at_theta != l {
        return Err(format!(
            "the square-wave levels = {l:?} are not those of theta = {} rad, {at_theta:?} (in {mode:?} of {interface:?} they follow theta)",
            Num(theta)
        ));
    }
    Ok(())
}

/// The stored energy at the last step's end (finite) and the stepper (at
/// the experiment's tolerance): both set from fmi2ExitInitializationMode on;
/// `initializing` exactly in Initialization Mode.
fn check_initialised(m: &UsmDrive, exp: &Experiment, mode: Mode) -> Result<(), String> {
    let own = &m.vars.own;
    if let Some(e) = own.e_end.filter(|e| !e.is_finite()) {
        return Err(format!("e_end = {} J is not finite", Num(e)));
    }
    set_from_initialisation("e_end", own.e_end.is_some(), mode)?;
    set_from_initialisation("stepper", own.stepper.is_some(), mode)?;
    only_in_initialization("initializing", own.initializing, mode)?;
    match &own.stepper {
        Some(s) => {
            let formulation = m.drive_params().formulation;
            s.validate(solver_tolerance(exp, formulation), formulation)
        }
        None => Ok(()),
    }
}

/// The fields of a [`UsmDrive`] state, in order; the first that fails.
pub(super) fn check_fields(
    m: &UsmDrive,
    exp: &Experiment,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    check_levels(m, mode, interface)?;
    check_initialised(m, exp, mode)
}
