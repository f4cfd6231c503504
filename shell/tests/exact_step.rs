//! The Co-Simulation policy of a model without a solver
//! (`fmi2_shell::exact_step`): a work bound known before the step, refused
//! at its start naming a step that passes; the first non-finite state or
//! integral named from the description.
use fmi2_shell::exact_step::{first_non_finite, within_bound};
use fmi2_shell::{Causality, Failure, Initial, ModelDescription, VarInfo, VarType, Variability};

const fn var(name: &'static str, causality: Causality, is_state: bool) -> VarInfo {
    VarInfo {
        name,
        ty: VarType::Real,
        causality,
        variability: Variability::Continuous,
        initial: Initial::Exact,
        is_state,
        start: None,
        min: None,
        max: None,
        nominal: None,
    }
}

static VARIABLES: [VarInfo; 4] = [
    var("a", Causality::Local, true),
    var("E", Causality::Output, false),
    var("b", Causality::Local, true),
    var("y", Causality::Output, false),
];

static D: ModelDescription = ModelDescription {
    guid: "{test}",
    model_name: "ExactStep",
    variables: &VARIABLES,
    n_states: 2,
    states: &[0, 2],
    derivatives: &[],
    n_event_indicators: 0,
    log_categories: &[],
    unknowns: &[],
    initial_unknowns: &[],
    integrals: &[1],
    real_inputs: &[],
    max_output_derivative_order: 0,
    can_interpolate_inputs: false,
};

#[test]
fn a_step_beyond_its_bound_is_refused_naming_a_step_that_passes() {
    let rate = 3.0e4; // units of work per second of step
    let max = 1000.0;
    assert!(within_bound(max / rate, max, max, "pieces", max / rate).is_ok());
    let h = 0.1;
    let Err(Failure::Discard(m)) = within_bound(h, h * rate, max, "pieces", max / rate) else {
        panic!("not a discard");
    };
    assert!(
        m.contains("crosses 3.000e3 pieces, more than the 1000"),
        "{m}"
    );
    assert!(m.contains("fmi2LastSuccessfulTime = its start"), "{m}");
    let fits: f64 = m
        .split("use steps of at most ")
        .nth(1)
        .and_then(|s| s.trim_end_matches(" s").parse().ok())
        .expect("the step that fits");
    assert!(fits <= max / rate && fits > 0.999 * max / rate, "{fits}");
    assert!(within_bound(fits, fits * rate, max, "pieces", max / rate).is_ok());
}

#[test]
fn the_first_non_finite_number_is_named_states_first() {
    assert_eq!(first_non_finite(&D, &[1.0, 2.0], &[3.0]), None);
    assert_eq!(
        first_non_finite(&D, &[1.0, f64::NAN], &[f64::INFINITY]),
        Some("b")
    );
    assert_eq!(first_non_finite(&D, &[1.0, 2.0], &[f64::NAN]), Some("E"));
    assert_eq!(
        first_non_finite(&D, &[f64::NEG_INFINITY, 2.0], &[0.0]),
        Some("a")
    );
}
