//! The generated dispatch of fmi2GetDirectionalDerivative onto the rows of
//! the description's UNKNOWNS (`vars::directional_rows`), on the test
//! model's table (rows [der(x), y], knowns x and u): the unknowns answered
//! in the call's order, the model asked once and told which rows are
//! wanted, the seeds of a known named twice added, what is no known or no
//! unknown refused by name before the model is asked.
mod dahlquist;

use dahlquist::vars::{self, Computed, Var, UNKNOWNS};

const X: u32 = Var::x as u32;
const U: u32 = Var::u as u32;
const DER_X: u32 = Var::der_x as u32;
const Y: u32 = Var::y as u32;

#[test]
fn the_rows_are_the_descriptions_and_answered_in_the_calls_order() {
    assert_eq!(UNKNOWNS, [Var::der_x, Var::y]);
    let mut asked = Vec::new();
    let mut out = [0.0; 3];
    vars::directional_rows(
        &[Y, DER_X, Y],
        &[U, X, X],
        &[3.0, 2.0, 0.5],
        &mut out,
        |d, w| {
            asked.push(*w);
            // a known named twice counts twice
            assert_eq!((d.dx, d.du), ([2.5], [3.0]));
            Ok([10.0, 20.0])
        },
    )
    .unwrap();
    assert_eq!(out, [20.0, 10.0, 20.0]);
    assert_eq!(
        asked.len(),
        1,
        "the model's rows are asked for once per call"
    );
    assert!(asked[0].any_derivative() && asked[0].contains(Var::y));
}

#[test]
fn the_model_is_told_the_rows_wanted_and_not_asked_for_none() {
    let mut out = [0.0];
    vars::directional_rows(&[Y], &[X], &[1.0], &mut out, |_, w| {
        assert!(!w.any_derivative() && !w.contains(Var::der_x));
        assert_eq!(w.computed().collect::<Vec<_>>(), [(1, Computed::y)]);
        Ok([f64::NAN, 7.0])
    })
    .unwrap();
    assert_eq!(out, [7.0], "a row not wanted is not read");
    let none = vars::directional_rows(&[], &[X], &[1.0], &mut [], |_, _| {
        panic!("no row wanted: the model must not be asked")
    });
    assert_eq!(none, Ok(()));
}

#[test]
fn what_is_no_known_or_no_unknown_is_refused_by_name_before_the_model() {
    let never = |_: &vars::Direction, _: &vars::Wanted| -> Result<[f64; 2], String> {
        panic!("refused calls must not reach the model")
    };
    let lambda = Var::lambda as u32;
    let e = vars::directional_rows(&[Y], &[lambda], &[1.0], &mut [0.0], never).unwrap_err();
    assert!(e.contains("lambda") && e.contains("known"), "{e}");
    let e = vars::directional_rows(&[U], &[X], &[1.0], &mut [0.0], never).unwrap_err();
    assert!(
        e.contains("u is neither a state derivative nor an output"),
        "{e}"
    );
    let e = vars::directional_rows(&[Y], &[99], &[1.0], &mut [0.0], never).unwrap_err();
    assert!(e.contains("99"), "{e}");
    let e = vars::directional_rows(&[99], &[X], &[1.0], &mut [0.0], never).unwrap_err();
    assert!(e.contains("99"), "{e}");
}

#[test]
fn a_model_errors_message_is_passed_on() {
    let e = vars::directional_rows(&[DER_X], &[X], &[1.0], &mut [0.0], |_, _| {
        Err("no derivative here".to_string())
    });
    assert_eq!(e, Err("no derivative here".to_string()));
}

#[test]
fn the_difference_step_scales_the_largest_component_and_displaces_along_it() {
    // x's nominal is 1 (none given), u's scale its magnitude, at least 1
    let d = vars::Direction {
        dx: [0.5],
        du: [-8.0],
    };
    // |du| / max(|u|, 1) = 8 / 4 over |dx| / 1 = 0.5
    assert_eq!(d.difference_step(&[4.0], 1e-6), 1e-6 / 2.0);
    // below 1 the input's scale is 1: 8 / 1
    assert_eq!(d.difference_step(&[0.25], 1e-6), 1e-6 / 8.0);
    assert_eq!(
        vars::Direction::default().difference_step(&[4.0], 1e-6),
        1.0
    );
    assert_eq!(d.displaced(&[1.0], &[4.0], -0.25), ([0.875], [6.0]));
}
