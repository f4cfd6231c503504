//! USMContact's own rules of an FMU state after the shell's
//! (docs/architecture.md, "FMU state and serialisation"). No energy has a
//! bound: each is a work of either sign (E_n ≈ -1e-16 J at a held stall).
#![forbid(unsafe_code)]
use fmi2_shell::cosim;
use fmi2_shell::rules::only_in_initialization;
use fmi2_shell::{Experiment, Interface, Mode, Num};

use super::variables::Variables;
use super::vars::{input, state, Var, DEFAULT_TOLERANCE};
use super::UsmContact;

/// The anchor (θ_a, t_a): (0, 0) until a Co-Simulation step, then at a
/// communication point with θ_a in [0, 2π]; θ within 2π f_s,max |t − t_a|.
fn check_phase(v: &Variables, exp: &Experiment, at: (Mode, Interface)) -> Result<(), String> {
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
    let why = "it is (0, 0) until a Co-Simulation step moves it";
    if !cosim::moved_by_a_step(&anchor, initial, at, why)? {
        return Ok(());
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
    let (theta, span) = (v.x[state::theta], (v.time - t_a).abs());
    let [f1, f2] = v.rates.d[input::f_s];
    let since = span + (v.time - v.rates.t_ref[input::f_s]).abs();
    let f_s_max = Var::f_s.info().max.unwrap_or(f64::INFINITY);
    let f_max = f_s_max.max(v.inputs.f_s.abs()) + f1.abs() * since + f2.abs() * since * since;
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
    Ok(())
}

/// The fields of a [`UsmContact`] state; the first that fails.
pub(super) fn check_fields(
    m: &UsmContact,
    exp: &Experiment,
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    let v = &m.vars;
    m.solver.validate()?;
    check_phase(v, exp, (mode, interface))?;
    only_in_initialization("initializing", m.initializing, mode)?;
    cosim::check_hold_in("steady_under", m.steady_under.is_some(), mode, interface)?;
    cosim::check_solver_in(&m.solver, exp, mode, DEFAULT_TOLERANCE, v.rotor_nominals())
}
