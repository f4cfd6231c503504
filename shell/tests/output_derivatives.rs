//! The shell's rule for the time derivatives of an output that is a
//! continuous state (`sensitivity::through_state_derivative`): the n-th is
//! the (n − 1)-th of its state derivative, the derivative's own value for
//! n = 1, whatever the model; any other variable's are the model's own.
use fmi2_shell::sensitivity::through_state_derivative;
use fmi2_shell::ModelDescription;

/// States at value references 0 and 1, their derivatives at 3 and 2 (not
/// in the states' order, so a mix-up shows), an output 4 that is no state.
static D: ModelDescription = ModelDescription {
    guid: "{test}",
    model_name: "OutputDerivatives",
    variables: &[],
    n_states: 2,
    states: &[0, 1],
    derivatives: &[3, 2],
    n_event_indicators: 0,
    log_categories: &[],
    unknowns: &[],
    initial_unknowns: &[],
    integrals: &[],
    real_inputs: &[],
    max_output_derivative_order: 2,
    can_interpolate_inputs: false,
};

#[test]
fn a_states_derivatives_are_its_derivatives_one_order_lower() {
    assert_eq!(
        through_state_derivative(&D, 0, 1),
        Some((3, 0)),
        "der's value"
    );
    assert_eq!(through_state_derivative(&D, 0, 2), Some((3, 1)));
    assert_eq!(through_state_derivative(&D, 1, 2), Some((2, 1)));
    assert_eq!(
        through_state_derivative(&D, 4, 1),
        None,
        "no state: the model's"
    );
    assert_eq!(
        through_state_derivative(&D, 3, 1),
        None,
        "a derivative: the model's"
    );
}
