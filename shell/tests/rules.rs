//! The validation rules as data (`fmi2_shell::rules`), rule by rule, on a
//! description of a selector, a Boolean and two integrals (a loss, a work
//! of either sign): each rule refuses its own violation in the standard
//! message, and passes what a call sequence can make.
use fmi2_shell::rules::{check_integrals, check_requires, Item, GROWS_ROUNDING};
use fmi2_shell::{
    Causality, Initial, Interface, ModelDescription, Rule, StateView, VarInfo, VarType, Variability,
};

const fn var(name: &'static str, ty: VarType, causality: Causality) -> VarInfo {
    VarInfo {
        name,
        ty,
        causality,
        variability: Variability::Fixed,
        initial: Initial::Exact,
        is_state: false,
        start: None,
        min: None,
        max: None,
        nominal: None,
    }
}

static VARIABLES: [VarInfo; 4] = [
    var("law", VarType::Integer, Causality::Parameter),
    var("fast", VarType::Boolean, Causality::Parameter),
    var("E_loss", VarType::Real, Causality::Output),
    var("E_work", VarType::Real, Causality::Output),
];

static D: ModelDescription = ModelDescription {
    guid: "{test}",
    model_name: "Rules",
    variables: &VARIABLES,
    n_states: 0,
    states: &[],
    derivatives: &[],
    n_event_indicators: 0,
    log_categories: &[],
    unknowns: &[],
    initial_unknowns: &[],
    integrals: &[2, 3],
    max_output_derivative_order: 0,
    can_interpolate_inputs: false,
    real_inputs: &[],
};

const RULES: [Rule; 2] = [
    Rule::Requires {
        when: Item {
            vr: 0,
            value: 2,
            item: "compliant",
        },
        needs: Item {
            vr: 1,
            value: 1,
            item: "",
        },
        why: "the layer needs the fast path",
    },
    Rule::Grows(2),
];

fn requires(law: f64, fast: f64) -> Result<(), String> {
    check_requires(&D, &RULES, |vr| Ok([law, fast][vr as usize]))
}

#[test]
fn a_combination_the_model_cannot_run_is_refused_in_the_standard_message() {
    assert_eq!(
        requires(2.0, 0.0).unwrap_err(),
        "law = 2 (compliant) needs fast = 1: the layer needs the fast path"
    );
    // the rule binds only where its condition holds, and is kept where it binds
    for (law, fast) in [(1.0, 0.0), (1.0, 1.0), (2.0, 1.0)] {
        assert_eq!(requires(law, fast), Ok(()), "law {law}, fast {fast}");
    }
    // a value that cannot be read is the check's error, not a pass
    let e = check_requires(&D, &RULES, |vr| Err(format!("vr {vr} unreadable")));
    assert_eq!(e.unwrap_err(), "vr 0 unreadable");
}

fn grows(q: [f64; 2]) -> Result<(), String> {
    let view = StateView::integrated_in_co_simulation(&[], &[], &q, Interface::CoSimulation);
    check_integrals(&D, &RULES, &view)
}

#[test]
fn a_loss_that_shrank_beyond_rounding_is_refused_and_a_work_may_take_either_sign() {
    let e = grows([-1e-6, 1.0]).unwrap_err();
    assert_eq!(
        e,
        "E_loss = -1e-6 is negative: a loss only grows (rounding allows -1e-9 of the integrals' scale, 1.000001)"
    );
    // within the rounding of the integrals' scale, at 0, growing: passes
    for q in [[-0.5 * GROWS_ROUNDING, 1.0], [0.0, 0.0], [3.0, -2.0]] {
        assert_eq!(grows(q), Ok(()), "{q:?}");
    }
    // just beyond the rounding of the scale is refused
    assert!(grows([-2.0 * GROWS_ROUNDING, 1.0]).is_err());
    // a work (no rule) may be negative
    assert_eq!(grows([1.0, -5.0]), Ok(()));
}

#[test]
fn a_rule_on_a_value_reference_that_is_no_integral_is_an_error() {
    let view =
        StateView::integrated_in_co_simulation(&[], &[], &[0.0, 0.0], Interface::CoSimulation);
    let e = check_integrals(&D, &[Rule::Grows(1)], &view).unwrap_err();
    assert!(e.contains("value reference 1, which is no integral"), "{e}");
}

#[test]
fn a_field_set_at_initialisation_and_a_flag_of_initialization_mode_have_their_mode() {
    use fmi2_shell::rules::{only_in_initialization, set_from_initialisation};
    use fmi2_shell::Mode;
    for mode in [Mode::Instantiated, Mode::InitializationMode] {
        assert_eq!(set_from_initialisation("stepper", false, mode), Ok(()));
        assert_eq!(
            set_from_initialisation("stepper", true, mode).unwrap_err(),
            format!("stepper set in {mode:?}: it is set from fmi2ExitInitializationMode on")
        );
    }
    for mode in [
        Mode::StepComplete,
        Mode::ContinuousTimeMode,
        Mode::EventMode,
    ] {
        assert_eq!(set_from_initialisation("stepper", true, mode), Ok(()));
        assert!(set_from_initialisation("stepper", false, mode)
            .unwrap_err()
            .starts_with("stepper missing"));
    }
    assert_eq!(
        only_in_initialization("initializing", true, Mode::InitializationMode),
        Ok(())
    );
    assert_eq!(
        only_in_initialization("initializing", false, Mode::StepComplete),
        Ok(())
    );
    assert_eq!(
        only_in_initialization("initializing", true, Mode::StepComplete).unwrap_err(),
        "initializing = true in StepComplete (true exactly in Initialization Mode)"
    );
    assert!(only_in_initialization("initializing", false, Mode::InitializationMode).is_err());
}
