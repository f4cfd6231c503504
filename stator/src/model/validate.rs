//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): its own fields in range and consistent, or a
//! message naming the first that fails, its value and the rule. The shell
//! has checked the rest: identity, mode, experiment, time, parameters and
//! inputs, and from the description the states and energies (`state_view`)
//! and the losses' signs (`vars::RULES`).
#![forbid(unsafe_code)]
use fmi2_shell::rules::set_from_initialisation;
use fmi2_shell::state_check::before_initialisation;
use fmi2_shell::{Interface, Mode, Num};

use super::variables::Variables;

/// The square wave's levels: ±1, and, wherever the model updates them
/// with θ (Co-Simulation after every step, any interface before
/// initialisation, where θ is set only as a start value), the levels of
/// the current θ. Model Exchange moves them at its time events, so there
/// θ may have passed a switching instant the event has not handled yet.
pub(super) fn check_levels(v: &Variables, mode: Mode, interface: Interface) -> Result<(), String> {
    let [l1, l2] = v.own.level.map(Num);
    if v.own.level.iter().any(|l| l.abs() != 1.0) {
        return Err(format!(
            "the square-wave levels = [{l1}, {l2}] must be +1 or -1"
        ));
    }
    let mut at_theta = v.clone();
    at_theta.update_levels();
    if at_theta.own.level != v.own.level
        && (interface == Interface::CoSimulation || before_initialisation(mode))
    {
        let [a1, a2] = at_theta.own.level.map(Num);
        let theta = Num(v.x[super::vars::state::theta]);
        return Err(format!(
            "the square-wave levels = [{l1}, {l2}] are not those of theta = {theta} rad, [{a1}, {a2}] (in {mode:?} of {interface:?} they follow theta)"
        ));
    }
    Ok(())
}

/// The stored energy at the last step's end: finite, and set from
/// initialisation on (the shell's standard rule; the losses' signs are
/// the shell's rules too, `vars::RULES`).
pub(super) fn check_e_end(v: &Variables, mode: Mode) -> Result<(), String> {
    if let Some(e) = v.own.e_end.filter(|e| !e.is_finite()) {
        return Err(format!("e_end = {} J is not finite", Num(e)));
    }
    set_from_initialisation("e_end", v.own.e_end.is_some(), mode)
}
