//! The square wave's switching instants: each phase p switches where its
//! own carrier phase θ_p = θ (+ Δ for phase 2) crosses a multiple of π
//! (+V_dc/2 on [2kπ, (2k+1)π), −V_dc/2 on the other half); the level
//! between two instants is a discrete state of the instantaneous
//! formulation (a time event in Model Exchange, a split point of the
//! exact propagation in Co-Simulation).
use std::f64::consts::PI;

use crate::exact::{half_period, level};
use crate::source::Drive;

/// The levels (+1 or −1) of both phases at carrier phase θ; a θ on a
/// switching instant takes the level after it ([`half_period`]).
pub fn levels(d: &Drive, theta: f64) -> [f64; 2] {
    [0, 1].map(|p| level(half_period(d.phase_of(theta, p))))
}

/// Time from carrier phase θ to phase p's next switching instant, s.
fn time_to_switch(d: &Drive, theta: f64, p: usize) -> f64 {
    let th = d.phase_of(theta, p);
    ((half_period(th) + 1.0) * PI - th) / d.omega()
}

/// The time of the next switching instant of either phase after the
/// carrier phase θ at time t.
pub fn next_instant(d: &Drive, theta: f64, t: f64) -> f64 {
    t + time_to_switch(d, theta, 0).min(time_to_switch(d, theta, 1))
}

/// The switching instants of either phase after carrier phase θ at time t
/// and before `t_end`, in increasing order: each phase's first, then one
/// every half period π/ω.
pub fn instants(d: &Drive, theta: f64, t: f64, t_end: f64) -> Vec<f64> {
    let half = PI / d.omega();
    let mut instants = Vec::new();
    for p in 0..2 {
        let first = time_to_switch(d, theta, p);
        let mut k = 0.0;
        while t + first + k * half < t_end {
            instants.push(t + first + k * half);
            k += 1.0;
        }
    }
    instants.sort_by(f64::total_cmp);
    instants
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive() -> Drive {
        Drive {
            f_s: 40e3,
            v_dc: 100.0,
            phase_shift: PI / 2.0,
            v_ratio2: 1.0,
        }
    }

    #[test]
    fn the_instants_are_where_each_carrier_crosses_a_multiple_of_pi() {
        let d = drive();
        let (theta, t) = (0.3, 1e-3);
        let period = 1.0 / d.f_s;
        let got = instants(&d, theta, t, t + period);
        // phase 1 at θ = π, 2π; phase 2 (θ + π/2) at θ = π/2, 3π/2
        let at = |th: f64| t + (th - theta) / d.omega();
        let want = [PI / 2.0, PI, 1.5 * PI, 2.0 * PI].map(at);
        assert_eq!(got.len(), 4, "{got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-15, "{g} {w}");
        }
        assert_eq!(next_instant(&d, theta, t), got[0]);
        // the levels flip at each, and a θ on an instant takes the level after it
        assert_eq!(levels(&d, theta), [1.0, 1.0]);
        assert_eq!(levels(&d, PI / 2.0), [1.0, -1.0]);
        assert_eq!(levels(&d, PI), [-1.0, -1.0]);
    }
}
