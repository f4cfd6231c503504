//! Numbers in messages: one form for every value a message names.
#![forbid(unsafe_code)]
use std::fmt;

/// A floating-point value in its shortest round-trip form, switching to an
/// exponent where plain digits would run long: `1e-310` and `1e300`, where
/// `{}` would print some 330 or 300 digits; `0.30000000000000004` tells
/// itself from `0.3`. (Rust's `{:?}` of an f64, given a name so that every
/// message of the shell uses the same.)
#[derive(Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&self.0, f)
    }
}

impl fmt::Debug for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

/// `max` rounded down to 4 significant digits, for a message's "use steps
/// of at most": the printed step must itself pass (rounded to nearest, it
/// could print a step a little longer than the one that fits).
/// A `max` that is not positive and finite is returned as it is.
pub fn step_that_fits(max: f64) -> f64 {
    if !(max > 0.0 && max.is_finite()) {
        return max;
    }
    let exponent = max.log10().floor() as i32 - 3;
    let digits = (max * (1.0 - 1e-12) / 10f64.powi(exponent)).floor();
    // parsed from its decimal text, the step prints as those 4 digits
    // (digits × 10^exponent in floating point can print as 2.2889999999999998e-4)
    format!("{digits}e{exponent}").parse().unwrap_or(max)
}

#[cfg(test)]
mod tests {
    use super::{step_that_fits, Num};

    #[test]
    fn a_step_that_fits_is_at_most_the_limit_with_4_digits() {
        for (max, fits) in [
            (5.7629e-4, 5.762e-4),
            (4.472e-4, 4.471e-4),
            (2.3e6, 2.299e6),
        ] {
            let s = step_that_fits(max);
            assert!(s <= max && (s - fits).abs() <= 1e-12 * fits, "{max}: {s}");
        }
        assert_eq!(step_that_fits(0.0), 0.0);
        // printed as its 4 digits, not as the product's rounding error
        assert_eq!(format!("{:e}", step_that_fits(2.28999e-4)), "2.289e-4");
    }

    #[test]
    fn shortest_round_trip_with_an_exponent_for_the_extremes() {
        let cases = [
            (0.3, "0.3"),
            (0.1 + 0.2, "0.30000000000000004"),
            (1.0, "1.0"),
            (-2.5e-3, "-0.0025"),
            (1e-310, "1e-310"),
            (5e-324, "5e-324"),
            (1e300, "1e300"),
            (f64::MAX, "1.7976931348623157e308"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, want) in cases {
            let text = Num(x).to_string();
            assert_eq!(text, want);
            if x.is_finite() {
                assert_eq!(text.parse::<f64>().map(f64::to_bits), Ok(x.to_bits()));
            }
        }
    }
}
