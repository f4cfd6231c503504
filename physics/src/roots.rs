//! The bracketing root finder shared by the averaging (kink instants) and
//! the steady-state solver (steady speed).

/// Illinois (modified regula falsi) for a root of `f` in [a, b], where
/// f(a) = fa and f(b) = fb have opposite signs. Each iterate x with f(x)
/// replaces the bracket end of the same sign; `done(x, f(x), a, b)` (with
/// the bracket before that update) ends the search. `Ok(x)` when `done` or
/// f(x) = 0; `Err(x)`, the last iterate, when f(x) is not finite or
/// `max_iter` iterations did not end it.
pub fn illinois<F, D>(
    f: &mut F,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
    max_iter: usize,
    done: D,
) -> Result<f64, f64>
where
    F: FnMut(f64) -> f64,
    D: Fn(f64, f64, f64, f64) -> bool,
{
    let mut side = 0i8;
    let mut x = 0.5 * (a + b);
    for _ in 0..max_iter {
        x = (a * fb - b * fa) / (fb - fa);
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        let fx = f(x);
        if !fx.is_finite() {
            return Err(x);
        }
        if fx == 0.0 || done(x, fx, a, b) {
            return Ok(x);
        }
        // Halve the stale end's value when the same end moves twice in a
        // row: that keeps regula falsi from stalling on one side.
        if (fx < 0.0) == (fa < 0.0) {
            a = x;
            fa = fx;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            b = x;
            fb = fx;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
    }
    Err(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_and_reports_failure() {
        let mut f = |x: f64| x * x * x - 2.0;
        let r = illinois(&mut f, 0.0, -2.0, 2.0, 6.0, 100, |_, fx, _, _| {
            fx.abs() < 1e-14
        });
        assert!(
            matches!(r, Ok(x) if (x - 2f64.cbrt()).abs() < 1e-13),
            "{r:?}"
        );
        // Too few iterations: the last iterate, as an error.
        assert!(
            illinois(&mut f, 0.0, -2.0, 2.0, 6.0, 2, |_, fx, _, _| fx.abs()
                < 1e-14)
            .is_err()
        );
        // A non-finite value ends the search as a failure.
        let mut g = |x: f64| if x > 0.5 { f64::NAN } else { x - 1.0 };
        assert!(illinois(&mut g, 0.0, -1.0, 2.0, 1.0, 100, |_, _, _, _| false).is_err());
    }
}
