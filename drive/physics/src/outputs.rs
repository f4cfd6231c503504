//! The drive's outputs at one state, as the two FMUs define them:
//! USMStator's (amplitudes, phase, the instantaneous waveforms; envelope:
//! reconstructed at θ from the phasors, instantaneous: the states and
//! their quadrature estimates) and USMContact's (M_R, F_Rz, the rotor),
//! with every power of the ledger.
use crate::ledger::Powers;
use crate::{envelope, instantaneous, rhs_and_powers, state, stator_x};
use crate::{DriveParams, Formulation, Inputs, N};
use usm_stator_physics::envelope as env;
use usm_stator_physics::estimates;
use usm_stator_physics::instantaneous::{idx, I_L, W, W_DOT};

/// What the drive outputs (SI units).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Outputs {
    pub omega_r: f64,
    pub phi_r: f64,
    pub w_r: f64,
    /// Driving torque M_R and axial force F_Rz of the contact (averages in
    /// formulation 2), N·m and N.
    pub m_r: f64,
    pub f_rz: f64,
    /// ŵ1, ŵ2 (m), φm (rad), î, û per phase (A, V).
    pub w_hat: [f64; 2],
    pub phi_m: f64,
    pub i_hat: [f64; 2],
    pub u_hat: [f64; 2],
    /// arg I − arg U per phase, rad (USMStator's phi_i1, phi_i2:
    /// [`estimates::current_phase`]).
    pub phi_i: [f64; 2],
    /// Instantaneous source voltage v_s, terminal voltage u, inverter
    /// current i, modal displacement w and velocity ẇ per phase.
    pub v_s: [f64; 2],
    pub u: [f64; 2],
    pub i: [f64; 2],
    pub w: [f64; 2],
    pub w_dot: [f64; 2],
    /// The ledger's powers (P_in, each loss, ...; [`crate::ledger`] indices).
    pub powers: Powers,
    /// Share of the contact length where the layer sticks (the compliant
    /// law's period average, USMContact's stick_fraction; 0 with the rigid
    /// law, which slides everywhere but at isolated points).
    pub stick_fraction: f64,
}

impl Outputs {
    /// The friction loss p_t − P_m: the contact's dissipation (≥ 0).
    pub fn p_friction(&self) -> f64 {
        self.powers[crate::ledger::E_T] - self.powers[crate::ledger::E_M]
    }
}

/// [`outputs`] and the stored energy ([`crate::ledger::stored`]), J.
pub fn with_stored(p: &DriveParams, u: &Inputs, level: &[f64; 2], x: &[f64; N]) -> (Outputs, f64) {
    let e = crate::ledger::stored(p, u, x).total();
    (outputs(p, u, level, x), e)
}

/// The outputs at state x (`level`: the square wave's, formulation 1).
pub fn outputs(p: &DriveParams, u: &Inputs, level: &[f64; 2], x: &[f64; N]) -> Outputs {
    let (dx, powers) = rhs_and_powers(p, u, level, x);
    let mut o = Outputs {
        omega_r: x[state::OMEGA_R],
        phi_r: x[state::PHI_R],
        w_r: x[state::W_R],
        powers,
        ..Outputs::default()
    };
    match p.formulation {
        Formulation::Envelope => envelope_outputs(p, u, x, &mut o),
        Formulation::Instantaneous => instantaneous_outputs(p, u, level, x, &dx, &mut o),
    }
    o
}

/// USMStator formulation 2's reconstruction at θ and the averages.
fn envelope_outputs(p: &DriveParams, u: &Inputs, x: &[f64; N], o: &mut Outputs) {
    let xs = stator_x(x);
    let a = env::modal_amplitudes(&xs);
    let contact = envelope::contact_with_loss(p, u, x);
    let avg = contact.avg;
    o.stick_fraction = contact.stick_fraction;
    let inp = envelope::stator_inputs(u, envelope::coefficients(&avg, a.phi_m));
    let theta = x[state::THETA];
    (o.m_r, o.f_rz, o.w_hat, o.phi_m) = (avg.m_r, avg.f_rz, a.w_hat, a.phi_m);
    for (q, z) in env::phasors(&p.stator, &xs, &inp).iter().enumerate() {
        o.w[q] = env::at(z.w, theta);
        o.w_dot[q] = env::at(z.w_dot, theta);
        o.i[q] = env::at(z.i_l, theta);
        o.v_s[q] = env::at(z.v_s, theta);
        o.u[q] = env::at(z.u, theta);
        o.i_hat[q] = z.i_l.abs();
        o.u_hat[q] = z.u.abs();
        o.phi_i[q] = estimates::current_phase(z.i_l, z.u);
    }
}

/// USMStator formulation 1's states and estimates, the instantaneous contact.
fn instantaneous_outputs(
    p: &DriveParams,
    u: &Inputs,
    level: &[f64; 2],
    x: &[f64; N],
    dx: &[f64; N],
    o: &mut Outputs,
) {
    let xs = stator_x(x);
    let c = instantaneous::contact(p, x);
    let theta = x[state::THETA];
    let v_s = [0, 1].map(|q| instantaneous::source_voltage(p, u, level, theta, q));
    let e = estimates::instantaneous(&p.stator, &xs, v_s, [c.f_d1, c.f_d2], dx[state::THETA]);
    (o.m_r, o.f_rz, o.v_s, o.u) = (c.m_r, c.f_rz, v_s, e.u);
    (o.w_hat, o.phi_m, o.i_hat, o.u_hat) = (e.w_hat, e.phi_m, e.i_hat, e.u_hat);
    o.phi_i = e.phi_i;
    for q in 0..2 {
        o.i[q] = xs[idx(q, I_L)];
        o.w[q] = xs[idx(q, W)];
        o.w_dot[q] = xs[idx(q, W_DOT)];
    }
}
