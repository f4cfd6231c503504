//! Unit tests of the kink instants: the edge crossings' cubic against a
//! fine sampling of the edge slip.

use super::kinks::edge_crossings;
use super::*;

/// Slip at the contact edges θ = ±k x0 at half-period fraction x, from
/// `evaluate` (v_h = d_sp v̂_h cos(θ + k x_c), eq. 5), over v̂_h; None
/// unless the contact is partial.
fn edge_slips(p: &ContactParams, e: &Sinusoidal, w_r: f64, om: f64, x: f64) -> Option<[f64; 2]> {
    let c = evaluate(p, &e.at(x * 0.5 / e.f_s), w_r, om);
    if !(c.kx0 > 0.0 && c.kx0 < PI && c.v_h_hat > 0.0) {
        return None;
    }
    let s = |th: f64| (c.d_sp * c.v_h_hat * (th + c.kx_c).cos() - om * p.r_w) / c.v_h_hat;
    Some([s(c.kx0), s(-c.kx0)])
}

/// The cubic finds every edge crossing a fine sampling sees, and each
/// instant it gives is one.
#[test]
fn edge_crossings_are_the_zeros_of_the_edge_slip() {
    let p = ContactParams::TABLE_I;
    let mut st = 0x9e37_79b9_7f4a_7c15u64;
    let mut rnd = || {
        st ^= st << 13;
        st ^= st >> 7;
        st ^= st << 17;
        (st >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut found = 0;
    for _ in 0..200 {
        let e = Sinusoidal {
            w1_hat: 1e-6 * (0.2 + rnd()),
            w2_hat: 1e-6 * (0.2 + rnd()),
            phi_m: (2.0 * rnd() - 1.0) * PI,
            f_s: 40e3,
        };
        let (_, w_max) = amplitude_range(&e);
        let w_r = (2.0 * rnd() - 1.0) * w_max;
        let vh = p.a * p.k() * e.omega_s() * w_max;
        let om = (2.0 * rnd() - 1.0) * vh / p.r_w;
        let (a, h, gamma) = amplitude_ripple(&e);
        let nu = om * p.r_w / (p.a * p.k() * e.omega_s() * w_max);
        let mut cuts = [0.0; 6];
        let mut n = 0;
        edge_crossings(&e, a, h, gamma, w_r / w_max, nu, &mut cuts, &mut n);
        for &x in &cuts[..n] {
            let s = edge_slips(&p, &e, w_r, om, x).expect("partial contact");
            assert!(
                s[0].abs().min(s[1].abs()) < 1e-7,
                "{e:?}: slip {s:?} at {x}"
            );
        }
        // Sign changes of either edge's slip on a fine grid.
        let m = 4000;
        let mut prev: Option<[f64; 2]> = None;
        for j in 0..=m {
            let x = j as f64 / m as f64;
            let cur = edge_slips(&p, &e, w_r, om, x);
            if let (Some(a), Some(b)) = (prev, cur) {
                for k in 0..2 {
                    if a[k] * b[k] < 0.0 {
                        let near = cuts[..n].iter().any(|&c| {
                            (c - x).abs() < 2.0 / m as f64 || (c - x).abs() > 1.0 - 2.0 / m as f64
                        });
                        assert!(
                            near,
                            "{e:?} w_R {w_r:e} ω_R {om}: crossing near {x} missed, cuts {:?}",
                            &cuts[..n]
                        );
                        found += 1;
                    }
                }
            }
            prev = cur;
        }
    }
    assert!(found > 20, "only {found} crossings: the test sees too few");
}
