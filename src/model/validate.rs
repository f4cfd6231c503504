//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): every field of [`UsmContact`] in its range and
//! consistent with the others, the mode and the experiment, or a message
//! naming the first field that fails, its value and the rule. The shell has
//! checked the identity, the mode against the interface, the experiment, the
//! time and every parameter and input through the setters' checks.
#![forbid(unsafe_code)]
use fmi2_shell::{Experiment, Interface, Mode, Num};

use super::variables::{Variables, N_ENERGY};
use super::vars::{input, state, Var, INPUTS};
use super::UsmContact;

/// Before fmi2ExitInitializationMode: nothing has been integrated yet.
fn before_initialisation(mode: Mode) -> bool {
    matches!(mode, Mode::Instantiated | Mode::InitializationMode)
}

/// The first non-finite number of the states, their start values and the time.
fn check_finite(v: &Variables) -> Result<(), String> {
    let names = super::vars::STATES.map(|s| s.info().name);
    for (k, x) in v.x.iter().enumerate() {
        if !x.is_finite() {
            return Err(format!("x[{k}] ({}) = {} is not finite", names[k], Num(*x)));
        }
    }
    for (k, x) in v.start_x.iter().enumerate() {
        if !x.is_finite() {
            return Err(format!(
                "start_x[{k}] (start of {}) = {} is not finite",
                names[k],
                Num(*x)
            ));
        }
    }
    Ok(())
}

/// anchor (2π f_s at most over |time − t_a|, f_s along its derivatives).
fn check_phase(v: &Variables, exp: &Experiment, mode: Mode, cs: bool) -> Result<(), String> {
    let (theta_a, t_a) = v.anchor;
    let anchor = format!(
        "the carrier anchor (theta_a, t_a) = ({} rad, {} s)",
        Num(theta_a),
        Num(t_a)
    );
    if !(theta_a.is_finite() && t_a.is_finite()) {
        return Err(format!("{anchor} is not finite"));
    }
    let initial = v.anchor == (0.0, 0.0);
    if (!cs || before_initialisation(mode)) && !initial {
        return Err(format!(
            "{anchor} in {mode:?}: it is (0, 0) until a Co-Simulation step moves it"
        ));
    }
    let tau = std::f64::consts::TAU;
    let at_a_communication_point =
        (0.0..=tau).contains(&theta_a) && t_a >= exp.start_time && t_a <= v.time;
    if !(initial || at_a_communication_point) {
        return Err(format!(
            "{anchor} does not match the time {} s: theta_a must be in [0, 2 pi] and t_a a communication point in [startTime = {} s, time]",
            Num(v.time),
            Num(exp.start_time)
        ));
    }
    let theta = v.x[state::theta];
    if v.start_x[state::theta] != 0.0 || (mode == Mode::Instantiated && theta != 0.0) {
        return Err(format!(
            "theta = {} rad, its start {} rad: theta is calculated (0 before initialisation)",
            Num(theta),
            Num(v.start_x[state::theta])
        ));
    }
    if cs && !before_initialisation(mode) {
        let span = (v.time - t_a).abs();
        let [f1, f2] = v.rates.d[input::f_s];
        let since = span + (v.time - v.rates.t_ref[input::f_s]).abs();
        let f_max = Var::f_s
            .info()
            .max
            .unwrap_or(f64::INFINITY)
            .max(v.inputs.f_s.abs())
            + f1.abs() * since
            + f2.abs() * since * since;
        let bound = tau * f_max * span * (1.0 + 1e-9) + tau;
        if (theta - theta_a).abs() > bound {
            return Err(format!(
                "theta = {} rad is not where the carrier can be: {} rad from the anchor theta_a = {} rad after {} s, more than 2 pi f_s,max |time - t_a| = {} rad",
                Num(theta),
                Num(theta - theta_a),
                Num(theta_a),
                Num(span),
                Num(bound)
            ));
        }
    }
    Ok(())
}

/// E_n, E_t, E_m, E_load: finite, and 0 where nothing integrates them (Model
/// Exchange, before initialisation, `integrate_energies` = false). Each is a
/// work that takes either sign (E_n is about -1e-16 J at a held ideal-wave
/// stall, E_m and E_load negative under a driving load), so no sign is checked.
fn check_energies(v: &Variables, mode: Mode, cs: bool) -> Result<(), String> {
    const NAMES: [&str; N_ENERGY] = ["E_n", "E_t", "E_m", "E_load"];
    let integrated = cs && !before_initialisation(mode) && v.params.integrate_energies;
    for (e, name) in v.energy.iter().zip(NAMES) {
        if !e.is_finite() {
            return Err(format!("{name} = {} J is not finite", Num(*e)));
        }
        if !integrated && *e != 0.0 {
            return Err(format!(
                "{name} = {} J in {mode:?} of {}: it is 0 where nothing integrates it (Model Exchange, before initialisation, integrate_energies = false)",
                Num(*e),
                if cs { "Co-Simulation" } else { "Model Exchange" }
            ));
        }
    }
    Ok(())
}

/// The fields of a [`UsmContact`] state, in order; the first that fails.
pub(super) fn check_fields(
    m: &UsmContact,
    exp: &Experiment,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    let v = &m.vars;
    let cs = interface == Interface::CoSimulation;
    check_finite(v)?;
    m.solver.validate()?;
    v.rates.check_at(v.time, cs, |k| INPUTS[k].info().name)?;
    check_phase(v, exp, mode, cs)?;
    check_energies(v, mode, cs)?;
    v.check_consistency()?;
    if m.initializing != (mode == Mode::InitializationMode) {
        return Err(format!(
            "initializing = {} in {mode:?} (true exactly in Initialization Mode)",
            m.initializing
        ));
    }
    if mode == Mode::Instantiated && v.x != v.start_x {
        return Err(format!(
            "the states x = {:?} differ from their start values {:?} in Instantiated (they are the start values until initialisation)",
            v.x, v.start_x
        ));
    }
    if m.steady_under.is_some() && (!cs || before_initialisation(mode)) {
        return Err(format!(
            "steady_under is set in {mode:?}: only a Co-Simulation step sets a steady-state hold"
        ));
    }
    m.check_solver(exp, mode)
}
