//! Formulation 1: the stator's instantaneous states
//! (`usm_stator_physics::instantaneous`, every carrier period resolved)
//! with the instantaneous contact (`usm_contact_physics::evaluate`) driven
//! by the modal motion w1, w2, ẇ1, ẇ2: USMStator formulation 1 and
//! USMContact excitation 2 as pack/drivesim links them (stator → contact:
//! w1, w2, w1_dot, w2_dot; contact → stator: F_d1, F_d2), inside one
//! right-hand side.
use crate::ledger::{self, Powers};
use crate::{rotor_x, state, stator_x, DriveParams, Inputs, N};
use usm_contact_physics::{contact, rotor_rhs, Contact, ModalMotion};
use usm_stator_physics::instantaneous::{self as inst, idx, W, W_DOT};
use usm_stator_physics::{source, Waveform};

/// The modal motion the contact is given: the stator's w_i, ẇ_i (states).
pub fn modal_motion(x: &[f64; N]) -> ModalMotion {
    ModalMotion {
        w1: x[idx(0, W)],
        w2: x[idx(1, W)],
        w1_dot: x[idx(0, W_DOT)],
        w2_dot: x[idx(1, W_DOT)],
    }
}

/// The instantaneous contact at the modal motion and the rotor's w_R, ω_R:
/// the rigid law, the only one this formulation takes
/// (the FMU's rule `contact_law = 2 needs formulation = 2`, drive/build.rs,
/// refuses the other at initialisation).
pub fn contact(p: &DriveParams, x: &[f64; N]) -> Contact {
    contact::evaluate(
        &p.contact,
        &modal_motion(x),
        x[state::W_R],
        x[state::OMEGA_R],
    )
}

/// Phase q's source voltage, as USMStator's model takes it: the square
/// wave at its held level (a discrete state, moved at switching instants
/// only), the fundamental at θ.
pub fn source_voltage(p: &DriveParams, u: &Inputs, level: &[f64; 2], theta: f64, q: usize) -> f64 {
    match p.stator.waveform {
        Waveform::Square => level[q] * 0.5 * u.drive().v_dc_of(q),
        Waveform::Fundamental => source::voltage(Waveform::Fundamental, &u.drive(), theta, q),
    }
}

/// Everything one evaluation computes: dx and the contact.
fn evaluate(p: &DriveParams, u: &Inputs, level: &[f64; 2], x: &[f64; N]) -> ([f64; N], Contact) {
    let xs = stator_x(x);
    let c = contact(p, x);
    let f_d = [c.f_d1, c.f_d2];
    let mut dx = [0.0; N];
    for (q, f) in f_d.iter().enumerate() {
        let v_s = source_voltage(p, u, level, xs[state::THETA], q);
        let d = inst::phase_rhs(&p.stator.phase[q], &xs, q, v_s, *f);
        dx[4 * q..4 * q + 4].copy_from_slice(&d);
    }
    dx[state::THETA] = u.drive().omega();
    let dr = rotor_rhs(&p.rotor, &rotor_x(x), c.f_rz, c.m_r, u.f_n, u.m_l);
    dx[state::W_R..state::W_R + 3].copy_from_slice(&dr);
    dx[state::PHI_R] = x[state::OMEGA_R];
    (dx, c)
}

/// dx/dt of the coupled instantaneous system.
pub fn rhs(p: &DriveParams, u: &Inputs, level: &[f64; 2], x: &[f64; N]) -> [f64; N] {
    evaluate(p, u, level, x).0
}

/// [`rhs`] and the powers of the ledger: the stator's instantaneous powers
/// (`instantaneous::phase_powers`), the contact's p_t, p_n and the rotor's.
pub fn rhs_and_powers(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
) -> ([f64; N], Powers) {
    let (dx, c) = evaluate(p, u, level, x);
    let xs = stator_x(x);
    let f_d = [c.f_d1, c.f_d2];
    let mut pw = [0.0; ledger::NQ];
    for (q, f) in f_d.iter().enumerate() {
        let v_s = source_voltage(p, u, level, xs[state::THETA], q);
        let s = inst::phase_powers(&p.stator.phase[q], &xs, q, v_s, *f);
        ledger::add_stator(&mut pw, &s);
    }
    ledger::add_contact(&mut pw, &p.rotor, u, x, (c.f_rz, c.m_r, c.p_t, c.p_n));
    (dx, pw)
}
