//! The model's part of the one validation of an FMU state (the shell's
//! `Instance::validate`, shared by fmi2SetFMUstate and
//! fmi2DeSerializeFMUstate): every field of [`UsmContact`] in its range and
//! consistent with the others, the mode and the experiment, or a message
//! naming the first field that fails, its value and the rule. The shell has
//! checked the identity, the mode against the interface, the experiment, the
//! time and every parameter and input through the setters' checks.
#![forbid(unsafe_code)]
use fmi2_shell::{Experiment, Interface, Mode, Num};

use super::variables::{Variables, F_S_SLOT, N_ENERGY};
use super::vars::{state, Var};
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

/// The input derivatives (fmi2SetRealInputDerivatives, Co-Simulation only):
/// finite, none in Model Exchange, `active` exactly when one is nonzero, and
/// each set at a time the model has had (t_ref ≤ time, or 0: set before
/// fmi2SetupExperiment moved the time).
fn check_rates(v: &Variables, co_simulation: bool) -> Result<(), String> {
    let r = &v.rates;
    for k in 0..r.d.len() {
        let name = input_name(k);
        for (o, d) in r.d[k].iter().enumerate() {
            if !d.is_finite() || (!co_simulation && *d != 0.0) {
                return Err(format!(
                    "input derivative of order {} of {name} = {}: must be finite, and 0 in Model Exchange (fmi2SetRealInputDerivatives is Co-Simulation's)",
                    o + 1,
                    Num(*d)
                ));
            }
        }
        let t_ref = r.t_ref[k];
        if !t_ref.is_finite() || (r.d[k] != [0.0; 2] && t_ref > v.time && t_ref != 0.0) {
            return Err(format!(
                "the time its derivatives of {name} were set at, t_ref = {} s, is after the model's time {} s (an input derivative is set at the current time)",
                Num(t_ref),
                Num(v.time)
            ));
        }
    }
    if r.active != r.d.iter().flatten().any(|&d| d != 0.0) {
        return Err(format!(
            "the input derivatives' flag rates.active = {} disagrees with them (true exactly when one is nonzero)",
            r.active
        ));
    }
    Ok(())
}

/// The name of input slot `k` (`Inputs::to_array`'s order).
fn input_name(k: usize) -> &'static str {
    Var::ALL
        .into_iter()
        .find(|v| super::Inputs::slot(*v) == Some(k))
        .map_or("?", |v| v.info().name)
}

/// The carrier phase θ and Co-Simulation's held-f_s law θ = θ_a + ω_s
/// (t − t_a) anchored at (θ_a, t_a): (0, 0) until the first Co-Simulation
/// step (initialisation sets it, Model Exchange never moves it); after one,
/// θ_a is reduced modulo 2π and t_a a communication point in [startTime,
/// time]; θ must be 0 before initialisation (its start: it is calculated),
/// and in Co-Simulation within what the carrier can have turned since the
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
        let [f1, f2] = v.rates.d[F_S_SLOT];
        let since = span + (v.time - v.rates.t_ref[F_S_SLOT]).abs();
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
    let integrated = cs && !before_initialisation(mode) && v.integrate_energies;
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
    check_rates(v, cs)?;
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
