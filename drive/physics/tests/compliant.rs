//! The compliant contact layer (USMContact's contact_law = 2) in the
//! envelope: the ledger still closes, the friction loss booked as the
//! contact's dissipation; formulation 1 refuses the law.
mod common;
use common::{params, run};
use usm_drive_physics::ledger::{closure, stored};
use usm_drive_physics::{state, DriveParams, Formulation, Inputs, Law, Layer, Stepper, Waveform};

const TOL: f64 = 1e-6;

/// USMContact's default c_T/k (0.3 c_N/k).
const LAYER: Layer = Layer { ct_k: 2.685e6 };

/// 20 ms of the compliant law from the rigid start-up's state at 30 ms
/// (the compliant law has no answer at rest, ŵ = 0): the ledger closes
/// to 5·tol of the input, each identity on its own, with a positive
/// friction loss (p_t − M_R ω_R, the layer's energy constant in the
/// period average) booked, and the rotor running.
#[test]
fn the_ledger_closes_with_the_compliant_law() {
    let rigid = params(Formulation::Envelope, Waveform::Square);
    let u = Inputs::RATED;
    let s0 = run(&rigid, &u, TOL, 1e-3, 30e-3).pop().unwrap().1;
    let p = DriveParams {
        law: Law::Compliant(LAYER),
        ..rigid
    };
    let mut st = Stepper::new(TOL, p.formulation).unwrap();
    let mut s = s0;
    for k in 0..20 {
        st.advance(&p, &u, &mut s, 30e-3 + k as f64 * 1e-3, 1e-3)
            .unwrap();
    }
    let c = closure(
        &s0.energy,
        &stored(&p, &u, &s0.x),
        &s.energy,
        &stored(&p, &u, &s.x),
    );
    let rel = |v: f64| v / c.input;
    println!(
        "omega_R {} -> {} rad/s; residual {:.2e} of the input {:.4e} J, friction {:.4}, load {:.4}",
        s0.x[state::OMEGA_R],
        s.x[state::OMEGA_R],
        rel(c.residual),
        c.input,
        rel(c.friction),
        rel(c.load)
    );
    for r in [
        c.residual,
        c.stator_residual,
        c.port_residual,
        c.rotor_residual,
        c.axial_residual,
    ] {
        assert!(rel(r).abs() < 5.0 * TOL, "{c:?}");
    }
    assert!(c.friction > 0.0 && c.load > 0.0, "{c:?}");
}
