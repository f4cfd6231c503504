//! The coupled right-hand side is the composition of the two FMUs' models:
//! USMStator formulation 2 + USMContact contact_mode 2 (envelope) and
//! USMStator formulation 1 + USMContact excitation 2 (instantaneous),
//! set up and coupled as pack/drivesim couples them in Model Exchange,
//! give the drive's derivatives bit for bit at states along a start-up,
//! for the stator as designed and as built (mode 2 3 % above mode 1, every
//! per-phase value of phase 2 a few percent off: the per-phase parameters
//! reach both sides alike).
//!
//! The two FMU crates both export the FMI symbols: build.rs links the
//! tests allowing a symbol defined twice (the tests call none of them).
//! Debug builds only (the composition is checked bit for bit in debug).
#![cfg(debug_assertions)]
mod common;
#[path = "common/fmus.rs"]
mod fmus;
use common::run;
use fmus::{get, params_from_fmus, TwoFmus};
use usm_drive_physics::ledger::{self, E_CONTACT, E_CONTACT_ENVELOPE, E_IN, E_N, E_T};
use usm_drive_physics::{
    rhs, rhs_and_powers, state, DriveParams, Formulation, Inputs, Law, Layer, Waveform, N,
};

fn states_along(p: &DriveParams, t_end: f64, h: f64) -> Vec<[f64; N]> {
    run(p, &Inputs::RATED, 1e-6, h, t_end)
        .into_iter()
        .map(|(_, s)| s.x)
        .collect()
}

/// The FMUs' defaults, or (`built`) phase 2 as a stator as built.
fn params(f: Formulation, w: Waveform, built: bool) -> DriveParams {
    let mut p = params_from_fmus(f, w);
    if built {
        let ph = &mut p.stator.phase[1];
        ph.k *= 1.03f64.powi(2);
        (ph.d, ph.alpha, ph.c_p) = (1.2 * ph.d, 0.97 * ph.alpha, 1.02 * ph.c_p);
        (ph.r_s, ph.l, ph.r_l) = (1.1 * ph.r_s, 0.99 * ph.l, 1.05 * ph.r_l);
    }
    p
}

fn check(f: Formulation, w: Waveform, t_end: f64, h: f64) {
    for built in [false, true] {
        check_params(&params(f, w, built), t_end, h);
    }
}

fn check_params(p: &DriveParams, t_end: f64, h: f64) {
    check_at(p, &states_along(p, t_end, h));
}

/// The drive's right-hand side, powers and outputs against the two FMUs'
/// at the states `xs`, bit for bit.
fn check_at(p: &DriveParams, xs: &[[f64; N]]) {
    let (p, f, w) = (*p, p.formulation, p.stator.waveform);
    let mut two = TwoFmus::new(&p);
    let u = Inputs::RATED;
    assert!(xs.len() > 5);
    let mut worst = 0.0f64;
    for x in xs {
        let level = usm_drive_physics::levels_at(&u.drive(), x[state::THETA]);
        let want = two.derivatives(&u, x);
        let got = rhs(&p, &u, &level, x);
        for k in 0..N {
            assert_eq!(
                got[k].to_bits(),
                want[k].to_bits(),
                "{f:?} {w:?}: dx[{k}] {} vs the two FMUs' {} at {x:?}",
                got[k],
                want[k]
            );
        }
        // the powers: the stator's outputs and the contact's, bit for bit
        let (_, pw) = rhs_and_powers(&p, &u, &level, x);
        let (s, c) = (&mut two.stator, &mut two.contact);
        let pairs = [
            (pw[E_IN], get(s, "P_in")),
            (pw[E_CONTACT], get(s, "P_contact")),
            (pw[E_CONTACT_ENVELOPE], get(s, "P_contact_envelope")),
            (pw[E_T], get(c, "p_t")),
            (pw[E_N], get(c, "p_n")),
            (pw[ledger::E_M], get(c, "P_m")),
        ];
        for (k, (a, b)) in pairs.iter().enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "{f:?}: power {k}: {a} vs {b}");
        }
        // the outputs: USMStator's and USMContact's, bit for bit
        let o = usm_drive_physics::outputs(&p, &u, &level, x);
        let mut pairs = vec![
            (o.m_r, get(c, "M_R")),
            (o.f_rz, get(c, "F_Rz")),
            (o.omega_r, get(c, "omega_R")),
            (o.phi_m, get(s, "phi_m")),
            (o.phi_i[0], get(s, "phi_i1")),
            (o.phi_i[1], get(s, "phi_i2")),
        ];
        if f == Formulation::Envelope {
            pairs.push((o.stick_fraction, get(c, "stick_fraction")));
            // USMDrive's P_friction is the ledger's p_t - P_m; USMContact's
            // P_fric the compliant law's own quadrature of the friction
            // loss (the rigid law's: p_t - P_m exactly), which agrees with
            // p_t - P_m to the periodic field's accuracy: measured 3.6e-8 of
            // p_t for the ideal wave, 3.6e-6 for the stator as built
            let (a, b) = (pw[E_T] - pw[ledger::E_M], get(c, "P_fric"));
            let d = (a - b).abs();
            if pw[E_T] != 0.0 {
                worst = worst.max(d / pw[E_T].abs());
            }
            assert!(d <= 1e-5 * pw[E_T].abs(), "P_friction {a} vs P_fric {b}");
            if p.law == usm_drive_physics::Law::Rigid {
                assert_eq!(a.to_bits(), b.to_bits());
            }
        }
        for (q, n) in ["1", "2"].iter().enumerate() {
            for (v, name) in [
                (o.w_hat[q], "w{}_hat"),
                (o.i_hat[q], "i{}_hat"),
                (o.u_hat[q], "u{}_hat"),
                (o.v_s[q], "v_s{}"),
                (o.u[q], "u{}"),
                (o.i[q], "i{}"),
                (o.w[q], "w{}"),
                (o.w_dot[q], "w{}_dot"),
            ] {
                pairs.push((v, get(s, &name.replace("{}", n))));
            }
        }
        for (k, (a, b)) in pairs.iter().enumerate() {
            assert_eq!(a.to_bits(), b.to_bits(), "{f:?}: output {k}: {a} vs {b}");
        }
    }
    if f == Formulation::Envelope {
        println!(
            "{:?}: P_friction against USMContact's P_fric to {worst:.2e} of p_t",
            p.law
        );
    }
}

#[test]
fn envelope_is_usmstator_2_with_usmcontact_mode_2() {
    check(Formulation::Envelope, Waveform::Square, 4e-3, 2e-4);
}

/// The compliant law (USMContact's default c_T/k): USMStator formulation 2
/// with USMContact contact_mode 2, contact_law 2, bit for bit, for the
/// ideal wave's defaults and the stator as built (a non-ideal wave), at
/// the states of the rigid start-up once the wave runs (at rest, ŵ = 0,
/// the compliant law has no answer in either: a standing wave).
#[test]
fn envelope_with_the_compliant_law_is_usmcontact_contact_law_2() {
    for built in [false, true] {
        let rigid = params(Formulation::Envelope, Waveform::Square, built);
        let xs = states_along(&rigid, 4e-3, 2e-4);
        let p = DriveParams {
            law: Law::Compliant(Layer { ct_k: 2.685e6 }),
            ..rigid
        };
        check_at(&p, &xs[1..]);
        // not the rigid law's: the torque differs where the layer sticks
        let (u, x) = (Inputs::RATED, xs[xs.len() - 1]);
        let level = usm_drive_physics::levels_at(&u.drive(), x[state::THETA]);
        let (a, b) = (rhs(&p, &u, &level, &x), rhs(&rigid, &u, &level, &x));
        println!(
            "domega_R/dt: compliant {}, rigid {}",
            a[state::OMEGA_R],
            b[state::OMEGA_R]
        );
        assert!((a[state::OMEGA_R] - b[state::OMEGA_R]).abs() > 1e-3 * b[state::OMEGA_R].abs());
    }
}

#[test]
fn instantaneous_is_usmstator_1_with_usmcontact_excitation_2() {
    check(
        Formulation::Instantaneous,
        Waveform::Fundamental,
        2e-4,
        1.3e-5,
    );
    check(Formulation::Instantaneous, Waveform::Square, 2e-4, 1.3e-5);
}

/// The drive's defaults are the two FMUs' start values (to the digits the
/// model descriptions print: 1e-6 relative), so the other tests, which take
/// the defaults, run the motor the FMUs run.
#[test]
fn defaults_are_the_fmus_start_values() {
    let a = params_from_fmus(Formulation::Envelope, Waveform::Square);
    let b = common::params(Formulation::Envelope, Waveform::Square);
    let (pa, pb) = (a.stator.phase[0], b.stator.phase[0]);
    let pairs = [
        (pa.m, pb.m),
        (pa.k, pb.k),
        (pa.d, pb.d),
        (pa.alpha, pb.alpha),
        (pa.c_p, pb.c_p),
        (pa.r_s, pb.r_s),
        (pa.l, pb.l),
        (pa.r_l, pb.r_l),
    ];
    for (k, (x, y)) in pairs.iter().enumerate() {
        assert!(
            (x - y).abs() <= 1e-6 * y.abs(),
            "stator parameter {k}: {x} vs {y}"
        );
    }
    assert_eq!(a.contact, b.contact);
    assert_eq!(a.rotor, b.rotor);
}
