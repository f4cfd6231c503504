//! [`System::directional`] against an independent reference: central
//! differences of [`System::evaluate`] along the same direction.
use super::*;
use crate::system::Evaluated;
use crate::{ContactParams, ModalMotion, RotorParams};

/// A non-ideal wave at 40 kHz, a stator model's motion, F_N = 300 N.
fn drive() -> Drive {
    let wave = Sinusoidal {
        w1_hat: 1.1e-6,
        w2_hat: 0.9e-6,
        phi_m: 1.4,
        f_s: 40e3,
    };
    let modal = wave.carrier().at_phase(0.7);
    Drive {
        wave,
        modal,
        f_n: 300.0,
        m_l: 0.05,
    }
}

/// A direction of every input.
fn direction() -> Drive {
    Drive {
        wave: Sinusoidal {
            w1_hat: 1e-8,
            w2_hat: -2e-8,
            phi_m: 0.01,
            f_s: 100.0,
        },
        modal: ModalMotion {
            w1: 1e-8,
            w2: -1e-8,
            w1_dot: 1e-3,
            w2_dot: 2e-3,
        },
        f_n: 1.0,
        m_l: 0.01,
    }
}

fn moved(d: &Drive, dd: &Drive, s: f64) -> Drive {
    let (w, dw) = (d.wave, dd.wave);
    let (m, dm) = (d.modal, dd.modal);
    Drive {
        wave: Sinusoidal {
            w1_hat: w.w1_hat + s * dw.w1_hat,
            w2_hat: w.w2_hat + s * dw.w2_hat,
            phi_m: w.phi_m + s * dw.phi_m,
            f_s: w.f_s + s * dw.f_s,
        },
        modal: ModalMotion {
            w1: m.w1 + s * dm.w1,
            w2: m.w2 + s * dm.w2,
            w1_dot: m.w1_dot + s * dm.w1_dot,
            w2_dot: m.w2_dot + s * dm.w2_dot,
        },
        f_n: d.f_n + s * dd.f_n,
        m_l: d.m_l + s * dd.m_l,
    }
}

/// The rows before the envelope, from an evaluation.
fn rows(e: &Evaluated, x: &[f64; 4]) -> [f64; FIRST_ENVELOPE] {
    let dx = e.dx;
    [
        dx[0], dx[1], dx[2], dx[3], x[2], e.m_r, e.f_rz, e.p_t, e.f_d1, e.f_d2,
    ]
}

#[test]
fn the_instantaneous_rows_are_central_differences_of_the_evaluation() {
    let (d, dd) = (drive(), direction());
    let x = [-1.0e-6, 1e-4, 8.0, 0.7];
    let dx = [1e-8, 1e-3, 1.0, 0.1];
    for source in [Source::Sinusoidal, Source::ModalInputs] {
        let s = System {
            law: Law::Rigid,
            mode: Mode::Instantaneous,
            source,
            contact: ContactParams::default(),
            rotor: RotorParams::default(),
        };
        let got = s.directional(&d, &x, &dx, &dd, false).unwrap();
        let h = 1e-4;
        let at = |k: f64| {
            let xs = std::array::from_fn(|i| x[i] + k * h * dx[i]);
            rows(&s.evaluate(&moved(&d, &dd, k * h), &xs, None).unwrap(), &xs)
        };
        let (p, m) = (at(1.0), at(-1.0));
        for r in 0..FIRST_ENVELOPE {
            let fd = (p[r] - m[r]) / (2.0 * h);
            let tol = 1e-4 * fd.abs().max(got[r].abs()) + 1e-12;
            assert!(
                (got[r] - fd).abs() <= tol,
                "{source:?} row {r}: {} vs {fd}",
                got[r]
            );
        }
        assert!(got[6] != 0.0, "in contact: F_Rz moves");
        assert_eq!(got[FIRST_ENVELOPE..], [0.0; 4], "no envelope asked");
    }
}

#[test]
fn the_contact_rates_are_central_differences_along_the_motion() {
    let (d, rate) = (drive(), direction());
    let x = [-1.0e-6, 1e-4, 8.0, 0.7];
    for source in [Source::Sinusoidal, Source::ModalInputs] {
        let s = System {
            law: Law::Rigid,
            mode: Mode::Instantaneous,
            source,
            contact: ContactParams::default(),
            rotor: RotorParams::default(),
        };
        // The states move at their own derivatives, θ at 2π f_s.
        let dx = s.evaluate(&d, &x, None).unwrap().dx;
        let got = s
            .contact_rates(&d, &rate, &x, &dx)
            .expect("rigid, instantaneous");
        let averaged = System {
            mode: Mode::PeriodAveraged,
            ..s
        };
        assert_eq!(
            averaged.contact_rates(&d, &rate, &x, &dx),
            None,
            "no closed form"
        );
        let h = 1e-9;
        let at = |k: f64| {
            let xs = std::array::from_fn(|i| x[i] + k * h * dx[i]);
            let e = s.evaluate(&moved(&d, &rate, k * h), &xs, None).unwrap();
            [e.f_rz, e.m_r, e.p_t, e.p_n, e.f_d1, e.f_d2]
        };
        let (p, m) = (at(1.0), at(-1.0));
        for r in 0..6 {
            let fd = (p[r] - m[r]) / (2.0 * h);
            let tol = 1e-4 * fd.abs().max(got[r].abs()) + 1e-9;
            assert!(
                (got[r] - fd).abs() <= tol,
                "{source:?} rate {r}: {} vs {fd}",
                got[r]
            );
        }
    }
}

/// The compliant law's instantaneous field (the ideal wave's) has rows
/// along the directions that keep the wave ideal alone; every other
/// system along every direction.
#[test]
fn the_compliant_instantaneous_rows_hold_only_where_the_wave_stays_ideal() {
    let system = |law, mode| System {
        law,
        mode,
        source: Source::Sinusoidal,
        contact: ContactParams::default(),
        rotor: RotorParams::default(),
    };
    let layer = crate::compliant::Layer { ct_k: 2.685e6 };
    let along = |w1_hat, w2_hat, phi_m| {
        let mut dd = direction();
        dd.wave = Sinusoidal {
            w1_hat,
            w2_hat,
            phi_m,
            f_s: 100.0,
        };
        dd
    };
    let (equal, apart, turned) = (
        along(1e-8, 1e-8, 0.0),
        along(1e-8, 0.0, 0.0),
        along(0.0, 0.0, 0.01),
    );
    let compliant = system(Law::Compliant(layer), Mode::Instantaneous);
    assert!(
        compliant.directional_along(&equal),
        "ŵ1, ŵ2 equally, F_N, M_L, f_s"
    );
    assert!(!compliant.directional_along(&apart), "ŵ1 alone");
    assert!(!compliant.directional_along(&turned), "φm");
    for s in [
        system(Law::Compliant(layer), Mode::PeriodAveraged),
        system(Law::Rigid, Mode::Instantaneous),
        system(Law::Rigid, Mode::PeriodAveraged),
    ] {
        for dd in [equal, apart, turned, direction()] {
            assert!(s.directional_along(&dd), "{:?} {:?}", s.law, s.mode);
        }
    }
}
