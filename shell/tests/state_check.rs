//! The generic FMU-state checks from the description
//! (`fmi2_shell::state_check`), rule by rule, on a description of two
//! states (one settable with bounds, one calculated) and two integrals (one
//! a loss declared non-negative, one of either sign): each rule refuses its
//! own violation with a message naming the number, and passes the states
//! a call sequence can make.
use fmi2_shell::state_check::check;
use fmi2_shell::{
    Causality, Initial, Interface, Mode, ModelDescription, StateView, VarInfo, VarType, Variability,
};

const fn var(
    name: &'static str,
    causality: Causality,
    initial: Initial,
    min: Option<f64>,
    max: Option<f64>,
) -> VarInfo {
    VarInfo {
        name,
        ty: VarType::Real,
        causality,
        variability: Variability::Continuous,
        initial,
        is_state: false,
        start: None,
        min,
        max,
        nominal: None,
    }
}

static VARIABLES: [VarInfo; 4] = [
    VarInfo {
        start: Some(0.5),
        is_state: true,
        ..var("s", Causality::Local, Initial::Exact, Some(0.0), Some(1.0))
    },
    VarInfo {
        is_state: true,
        ..var("phase", Causality::Local, Initial::Calculated, None, None)
    },
    var("E_loss", Causality::Output, Initial::Exact, Some(0.0), None),
    var("E_work", Causality::Output, Initial::Exact, None, None),
];

static D: ModelDescription = ModelDescription {
    guid: "{test}",
    model_name: "StateCheck",
    variables: &VARIABLES,
    n_states: 2,
    states: &[0, 1],
    derivatives: &[],
    n_event_indicators: 0,
    log_categories: &[],
    unknowns: &[],
    initial_unknowns: &[],
    integrals: &[2, 3],
    real_inputs: &[],
    max_output_derivative_order: 0,
    can_interpolate_inputs: false,
};

const CS: Interface = Interface::CoSimulation;
const ME: Interface = Interface::ModelExchange;

/// The view of states `x`, starts `start`, integrals `q`, integrated in CS
/// only (`StateView::integrated_in_co_simulation`, USMStator's and USMDrive's).
fn run(
    x: [f64; 2],
    start: [f64; 2],
    q: [f64; 2],
    mode: Mode,
    interface: Interface,
) -> Result<(), String> {
    let view = StateView::integrated_in_co_simulation(&x, &start, &q, interface);
    check(&D, &view, mode, interface)
}

fn refused(r: Result<(), String>, words: &[&str]) {
    let m = r.expect_err("refused");
    for w in words {
        assert!(m.contains(w), "{w:?} not in {m:?}");
    }
}

const START: [f64; 2] = [0.5, 0.0];

#[test]
fn the_states_a_call_sequence_makes_pass() {
    run(START, START, [0.0; 2], Mode::Instantiated, CS).unwrap();
    // Initialization Mode may compute the states (an equilibrium, a phase).
    run(
        [0.25, 3.0],
        [0.2, 0.0],
        [0.0; 2],
        Mode::InitializationMode,
        CS,
    )
    .unwrap();
    run([0.9, 7.0], START, [1.5, -2.0], Mode::StepComplete, CS).unwrap();
    run([0.9, 7.0], START, [0.0; 2], Mode::ContinuousTimeMode, ME).unwrap();
    // Model Exchange's importer sets the states: its solver may leave the bounds.
    run([1.5, 7.0], START, [0.0; 2], Mode::ContinuousTimeMode, ME).unwrap();
}

#[test]
fn states_and_starts_finite_and_in_their_bounds() {
    refused(
        run([f64::NAN, 0.0], START, [0.0; 2], Mode::StepComplete, CS),
        &["x[0] (s) = NaN is not finite"],
    );
    refused(
        run(
            START,
            [0.5, f64::INFINITY],
            [0.0; 2],
            Mode::StepComplete,
            CS,
        ),
        &["start_x[1] (start of phase) = inf is not finite"],
    );
    refused(
        run([1.5, 0.0], START, [0.0; 2], Mode::StepComplete, CS),
        &["x[0] (s) = 1.5 is above its maximum 1.0"],
    );
    refused(
        run([0.5, 0.0], [-0.1, 0.0], [0.0; 2], Mode::StepComplete, CS),
        &["start_x[0] (start of s) = -0.1 is below its minimum 0.0"],
    );
    refused(
        run([-0.1, 0.0], [-0.1, 0.0], [0.0; 2], Mode::Instantiated, ME),
        &["x[0] (s) = -0.1 is below its minimum 0.0"],
    );
}

#[test]
fn a_calculated_state_keeps_the_descriptions_start() {
    refused(
        run([0.5, 2.0], [0.5, 2.0], [0.0; 2], Mode::Instantiated, CS),
        &[
            "start_x[1] (start of phase) = 2.0",
            "calculated",
            "which is 0.0",
        ],
    );
}

#[test]
fn instantiated_states_are_their_starts_and_the_first_that_differs_is_named() {
    refused(
        run([0.5, 1.0], START, [0.0; 2], Mode::Instantiated, CS),
        &["x[1] (phase) = 1.0 differs from its start value 0.0 in Instantiated"],
    );
    refused(
        run([0.25, 1.0], START, [0.0; 2], Mode::Instantiated, CS),
        &["x[0] (s) = 0.25 differs from its start value 0.5"],
    );
}

#[test]
fn integrals_finite_in_their_bounds_and_at_their_starts_where_nothing_integrates_them() {
    refused(
        run(
            START,
            START,
            [0.0, f64::NEG_INFINITY],
            Mode::StepComplete,
            CS,
        ),
        &["E_work = -inf is not finite"],
    );
    refused(
        run(START, START, [-1e-30, 0.0], Mode::StepComplete, CS),
        &["E_loss = -1e-30 is below its minimum 0.0"],
    );
    refused(
        run(START, START, [0.0, 2.0], Mode::InitializationMode, CS),
        &[
            "E_work = 2.0 in InitializationMode of CoSimulation",
            "stays at its start 0.0",
        ],
    );
    refused(
        run(START, START, [1.0, 0.0], Mode::EventMode, ME),
        &[
            "E_loss = 1.0 in EventMode of ModelExchange",
            "integrated from fmi2ExitInitializationMode on, in Co-Simulation",
        ],
    );
}

#[test]
fn lengths_other_than_the_descriptions_are_refused() {
    let view = StateView {
        x: &[0.5],
        start: &[0.5],
        integrals: &[],
        integrating: true,
        integrated_where: "in Co-Simulation",
    };
    refused(
        check(&D, &view, Mode::StepComplete, CS),
        &["1 states", "the description has 2 states and 2 integrals"],
    );
}
