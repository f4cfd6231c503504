//! The Co-Simulation input-derivative policy of `fmi2_shell::inputs`, on its
//! own: the invariants its module documentation states, each checked
//! against a closed form or a count; and the bounds along the derivatives
//! (docs/reliability.md, "Inputs along their derivatives obey the bounds"), on
//! [`Polynomial`] and through the C ABI of the test model (Dahlquist's
//! equation, its input u within [-1e6, 1e6]).
use fmi2_shell::{InputRates, Polynomial};

mod common;
mod dahlquist;

/// The test model's functions under their C names (this test binary's own).
pub mod fmi {
    fmi2_shell::export_fmi2!(crate::dahlquist::Dahlquist);
}

fn api() -> &'static common::Api {
    static API: std::sync::OnceLock<common::Api> = std::sync::OnceLock::new();
    API.get_or_init(|| fmi2_shell::fmi2_functions!(linked_api))
}

use common::{linked_api, Inst, CS, DISCARD, ERROR, OK};
use dahlquist::vars::Var;

const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const TIME: u32 = Var::time as u32;

type Rates = InputRates<3>;

#[test]
fn no_derivative_leaves_the_inputs_as_set() {
    let r = Rates::default();
    assert!(!r.active);
    let u = [1.5, -2.0, 3.25];
    for t in [0.0, 1e-3, 7.0] {
        assert_eq!(r.at(u, t), u);
        assert_eq!(r.rates_at(t), [0.0; 3]);
    }
}

#[test]
fn the_polynomial_starts_where_the_derivative_was_set() {
    let mut r = Rates::default();
    let (t_ref, d1, d2) = (0.25, 3.0, -8.0);
    r.set(1, 1, d1, t_ref);
    r.set(1, 2, d2, t_ref);
    assert!(r.active);
    let u = [1.0, 2.0, 4.0];
    for t in [0.25, 0.3, 0.5, 1.75] {
        let s = t - t_ref;
        let want = 2.0 + d1 * s + 0.5 * d2 * s * s;
        let got = r.at(u, t);
        assert!(
            (got[1] - want).abs() <= 1e-15 * want.abs().max(1.0),
            "t = {t}"
        );
        // the other inputs do not move
        assert_eq!((got[0], got[2]), (1.0, 4.0));
        assert_eq!(r.rate(1, t), d1 + d2 * s);
    }
    // at its anchor the input is the value set, bit for bit
    assert_eq!(r.at(u, t_ref), u);
}

#[test]
fn a_derivative_holds_over_later_steps_until_reset() {
    let mut r = Rates::default();
    r.set(0, 1, 2.0, 1.0);
    // steps 1 → 2 → 3 without a new call: the same line from t_ref = 1
    assert_eq!(r.at([0.0; 3], 2.0)[0], 2.0);
    assert_eq!(r.at([0.0; 3], 3.0)[0], 4.0);
    r.reset(0);
    assert!(!r.active);
    assert_eq!(r.at([0.0; 3], 3.0)[0], 0.0);
}

#[test]
fn a_reset_drops_only_that_inputs_derivatives() {
    let mut r = Rates::default();
    r.set(0, 1, 1.0, 0.0);
    r.set(2, 2, 5.0, 0.0);
    r.reset(0);
    assert_eq!((r.d[0], r.d[2], r.active), ([0.0; 2], [0.0, 5.0], true));
    r.reset(2);
    assert!(!r.active);
}

#[test]
fn a_new_order_re_anchors_and_keeps_the_other() {
    let mut r = Rates::default();
    r.set(1, 2, 4.0, 0.0);
    r.set(1, 1, 1.0, 2.0);
    assert_eq!((r.d[1], r.t_ref[1]), ([1.0, 4.0], 2.0));
    // from the new anchor: u + 1 s + 2 s²
    assert_eq!(r.at([0.0; 3], 3.0)[1], 3.0);
}

#[test]
fn a_zero_derivative_is_not_active() {
    let mut r = Rates::default();
    r.set(0, 1, 0.0, 1.0);
    assert!(!r.active);
    assert_eq!(r.at([7.0; 3], 5.0), [7.0; 3]);
}

#[test]
fn check_refuses_what_no_call_sequence_makes() {
    let mut r = Rates::default();
    r.set(0, 1, 1.0, 0.5);
    assert_eq!(r.check(), Ok(()));
    let mut bad = r;
    bad.d[2][1] = f64::NAN;
    assert!(bad.check().is_err());
    let mut bad = r;
    bad.t_ref[1] = f64::INFINITY;
    assert!(bad.check().is_err());
    let mut bad = r;
    bad.active = false;
    assert!(bad.check().unwrap_err().contains("flag"));
    let bad = Rates {
        active: true,
        ..Rates::default()
    };
    assert!(bad.check().is_err());
}

#[test]
fn serialised_rates_come_back_bit_for_bit_and_of_their_length() {
    let mut r = InputRates::<40>::default();
    r.set(39, 2, 0.1 + 0.2, 1.0 / 3.0);
    r.set(0, 1, -1e-300, 2.5e-7);
    let text = serde_json::to_string(&r).expect("serialises");
    let back: InputRates<40> = serde_json::from_str(&text).expect("deserialises");
    assert_eq!(back, r);
    assert_eq!(back.d[39][1].to_bits(), (0.1f64 + 0.2).to_bits());
    // a state of another length is refused, not padded or cut
    assert!(serde_json::from_str::<InputRates<41>>(&text).is_err());
}

// ---- an input along its derivatives obeys its bounds (docs/reliability.md) ----

/// The rule of a value within [-1, 1] (as the variable table's min/max).
fn within_one(u: f64) -> Result<(), String> {
    if (-1.0..=1.0).contains(&u) {
        Ok(())
    } else {
        Err(format!("{u} is outside [-1, 1]"))
    }
}

#[test]
fn a_line_is_checked_at_its_ends_and_its_longest_step_is_where_it_meets_the_bound() {
    // u = 0.5 + 4 (t − 1): meets 1 at t = 1.125
    let p = Polynomial {
        u: 0.5,
        d: [4.0, 0.0],
        t_ref: 1.0,
    };
    assert_eq!(p.extreme_times(1.0, 1.1).count(), 2);
    assert!(p.refused(1.0, 1.1, within_one).is_none());
    let (t, u, rule) = p.refused(1.0, 1.2, within_one).expect("1.3 at the end");
    assert_eq!((t, u), (1.2, p.value(1.2)));
    assert!(rule.contains("outside"));
    let h = p.longest_step(1.0, 0.2, within_one);
    assert!((h - 0.125).abs() <= 4.0 * f64::EPSILON, "h = {h}");
    // the step given passes, one ulp longer does not
    assert!(p.refused(1.0, 1.0 + h, within_one).is_none());
    let longer = f64::from_bits(h.to_bits() + 1);
    assert!(p.refused(1.0, 1.0 + longer, within_one).is_some() || longer + 1.0 == 1.0 + h);
    // a step within: itself
    assert_eq!(p.longest_step(1.0, 0.1, within_one), 0.1);
}

#[test]
fn a_parabola_is_checked_at_its_interior_extreme_too() {
    // u = s (4 − 4 s) = 4 s − 4 s²: 0 at both ends of [0, 1], 1 at s = ½,
    // and past 1 for 4.4 s − 4.4 s² (1.1 at s = ½), in range at both ends
    let p = Polynomial {
        u: 0.0,
        d: [4.4, -8.8],
        t_ref: 0.0,
    };
    assert_eq!(
        p.extreme_times(0.0, 1.0).collect::<Vec<_>>(),
        [0.0, 1.0, 0.5]
    );
    assert!(within_one(p.value(0.0)).is_ok() && within_one(p.value(1.0)).is_ok());
    let (t, u, _) = p
        .refused(0.0, 1.0, within_one)
        .expect("the peak is refused");
    assert_eq!(t, 0.5);
    assert!((u - 1.1).abs() < 1e-15);
    // the first crossing of 1: 4.4 s − 4.4 s² = 1, s = (1 − √(1 − 4/4.4))/2
    let first = 0.5 * (1.0 - (1.0 - 4.0 / 4.4f64).sqrt());
    let h = p.longest_step(0.0, 1.0, within_one);
    assert!((h - first).abs() <= 1e-9 * first, "h = {h}, root {first}");
    // the stationary point outside the step: the ends alone
    assert_eq!(p.extreme_times(0.0, 0.25).count(), 2);
    // and the same parabola at its peak exactly 1 is accepted
    let at_one = Polynomial {
        d: [4.0, -8.0],
        ..p
    };
    assert!(at_one.refused(0.0, 1.0, within_one).is_none());
}

#[test]
fn an_exclusive_rule_is_the_callers_check_a_start_out_of_range_has_no_step() {
    let positive = |u: f64| {
        if u > 0.0 {
            Ok(())
        } else {
            Err(format!("{u} must be > 0"))
        }
    };
    // 1 − 10 s: 0 at s = 0.1, refused there (exclusive)
    let p = Polynomial {
        u: 1.0,
        d: [-10.0, 0.0],
        t_ref: 0.0,
    };
    assert!(p.refused(0.0, 0.1, positive).is_some());
    let h = p.longest_step(0.0, 1.0, positive);
    assert!(h < 0.1 && h > 0.1 - 1e-15, "h = {h}");
    // from a start already out of range: no step at all
    assert_eq!(p.longest_step(0.2, 1.0, positive), 0.0);
}

#[test]
fn the_polynomial_is_the_one_at_evaluates() {
    let mut r = Rates::default();
    r.set(1, 1, 0.1, 0.3);
    r.set(1, 2, -7.0, 0.3);
    let p = r.polynomial(1, 2.0);
    for t in [0.3, 0.4, 1.0 / 3.0, 2.0] {
        assert_eq!(r.at([0.0, 2.0, 0.0], t)[1].to_bits(), p.value(t).to_bits());
    }
}

/// A Co-Simulation instance of the test model at t = 0 with u = `u`.
fn started(u: f64) -> Inst {
    let i = Inst::with_logging(api(), CS, "bounds", true);
    i.ok(i.set_real(U, u), "u");
    i.initialize(None);
    i
}

#[test]
fn a_step_that_would_carry_the_input_past_its_bound_is_discarded_unchanged() {
    // u = 0 + 1e9 t reaches its max 1e6 at t = 1e-3; the step asks 2e-3
    let i = started(0.0);
    let mut before: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
    i.ok(i.get_state(&mut before), "fmi2GetFMUstate");
    i.ok(i.set_input_derivative(U, 1, 1e9), "du/dt");
    let (_, was) = i.get_reals(&[TIME, U, X]);
    assert_eq!(i.do_step(0.0, 2e-3), DISCARD);
    let msg: String = i.logs().iter().map(|e| e.message.clone() + "\n").collect();
    for w in [
        "fmi2DoStep",
        "u along its input derivatives",
        "would be 2000000.0 at t = 0.002 s",
        "above its maximum 1000000.0",
        "leaves its range at t = 0.001 s",
        "the longest step from t0 = 0.0 s within it is 0.001 s",
    ] {
        assert!(msg.contains(w), "{w:?} not in {msg:?}");
    }
    // nothing computed: the time and every value as before the call
    assert_eq!(i.get_reals(&[TIME, U, X]), (OK, was));
    let mut t = f64::NAN;
    let s = unsafe {
        (api().fmi2GetRealStatus)(
            i.c,
            fmi_sys::fmi2::fmi2StatusKind_fmi2LastSuccessfulTime,
            &mut t,
        )
    };
    assert_eq!((s, t), (OK, 0.0));
    // the retry the message names succeeds, ending at the bound exactly
    i.ok(i.set_state(before), "fmi2SetFMUstate");
    i.ok(i.set_input_derivative(U, 1, 1e9), "du/dt again");
    i.ok(i.do_step(0.0, 1e-3), "the longest step");
    assert_eq!(i.real(U), 1e6);
}

#[test]
fn a_step_within_the_bounds_is_untouched_by_the_check() {
    let i = started(-1e6);
    i.ok(i.set_input_derivative(U, 1, 1e9), "du/dt");
    for k in 0..4 {
        i.ok(i.do_step(k as f64 * 5e-4, 5e-4), "a step within");
    }
    assert_eq!(i.real(U), 1e6);
    // the next step starts at the bound and would leave it at once
    assert_eq!(i.do_step(2e-3, 1e-6), DISCARD);
    assert_eq!(i.real(U), 1e6);
    // stepFailed: no more steps until a state is restored
    assert_eq!(i.do_step(2e-3, 1e-6), ERROR);
}
