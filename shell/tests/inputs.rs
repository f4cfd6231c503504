//! The Co-Simulation input-derivative policy of `fmi2_shell::inputs`, on its
//! own: the invariants its module documentation states, each checked
//! against a closed form or a count.
use fmi2_shell::InputRates;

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
    let mut bad = Rates::default();
    bad.active = true;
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
