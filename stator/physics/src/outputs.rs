//! What the stator shows at one instant, in either formulation: the
//! modes' displacements and velocities with their amplitudes and φm, each
//! phase's current, source and terminal voltage with their amplitudes and
//! the current's phase, the powers, the stored energy E and its rate, and
//! the state's rate — everything USMStator outputs, from the state alone.
//!
//! Instantaneous: the amplitudes are quadrature estimates from each signal
//! and its derivative over ω ([`crate::estimates`]), E the four stored
//! energies ½(L i² + C_p u_C² + m ẇ² + k w²) of each phase. Envelope: the
//! instantaneous values reconstructed at θ from the phasors, the
//! amplitudes their moduli, the powers and E carrier-period means.
use crate::complex::C64;
use crate::envelope;
use crate::estimates::{current_ratio, quadrature, ratio_phase};
use crate::instantaneous::{self as inst, idx, I_L, U_C, W, W_DOT};
use crate::params::{StatorParams, Waveform};
use crate::source;

/// Everything the stator shows at one (t, x).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Outputs {
    pub w: [f64; 2],
    pub w_dot: [f64; 2],
    pub w_hat: [f64; 2],
    pub phi_m: f64,
    pub i: [f64; 2],
    pub v_s: [f64; 2],
    pub u: [f64; 2],
    pub i_hat: [f64; 2],
    pub u_hat: [f64; 2],
    /// I U* of each phase ([`current_ratio`]; instantaneous: of the
    /// quadrature phasors): its argument, [`Outputs::phi_i`], taken only
    /// when read (two `atan2` an evaluation saves when nobody reads φ_i).
    pub current_ratio: [C64; 2],
    pub p_in: f64,
    pub p_copper: f64,
    pub p_dielectric: f64,
    pub p_damping: f64,
    pub p_contact: f64,
    /// Envelope: −½Re{F̂ Ẇ*}, the part of p_contact along Ẇ (0 instantaneous).
    pub p_contact_envelope: f64,
    /// Stored energy E, J, and dE/dt, W.
    pub e: f64,
    pub de_dt: f64,
    /// The state's rate, in the formulation's own order
    /// ([`inst`]'s or [`mod@envelope`]'s).
    pub dx: [f64; 9],
}

impl Outputs {
    fn add_powers(&mut self, p: &inst::Powers) {
        self.p_in += p.p_in;
        self.p_copper += p.p_copper;
        self.p_dielectric += p.p_dielectric;
        self.p_damping += p.p_damping;
        self.p_contact += p.p_contact;
    }
    /// arg I − arg U of phase q, rad ([`current_phase`](crate::estimates::current_phase): the argument of
    /// [`current_ratio`](Self::current_ratio), bit for bit).
    pub fn phi_i(&self, q: usize) -> f64 {
        ratio_phase(self.current_ratio[q])
    }
    /// P_copper + P_dielectric + P_damping.
    pub fn p_loss(&self) -> f64 {
        self.p_copper + self.p_dielectric + self.p_damping
    }
}

/// Source voltage of phase q in the instantaneous formulation: the square
/// wave at its held `level` (a discrete state, moved at the switching
/// instants), or the fundamental at θ.
pub fn source_voltage(
    p: &StatorParams,
    inputs: &inst::Inputs,
    level: [f64; 2],
    theta: f64,
    q: usize,
) -> f64 {
    match p.waveform {
        Waveform::Square => level[q] * 0.5 * inputs.drive.v_dc_of(q),
        Waveform::Fundamental => source::voltage(Waveform::Fundamental, &inputs.drive, theta, q),
    }
}

/// The instantaneous formulation at state `x` with the square wave's
/// levels `level`.
pub fn instantaneous(
    p: &StatorParams,
    x: &[f64; 9],
    inputs: &inst::Inputs,
    level: [f64; 2],
) -> Outputs {
    let omega = inputs.drive.omega();
    let theta = x[inst::THETA];
    let (sn, cs) = theta.sin_cos();
    let mut e = Outputs::default();
    // quadrature phasors W = (w sin θ + (ẇ/ω) cos θ) + j(w cos θ − (ẇ/ω) sin θ)
    let mut phasors = [0.0; 9];
    for q in 0..2 {
        let ph = &p.phase[q];
        let (v_s, f_d) = (source_voltage(p, inputs, level, theta, q), inputs.f_d[q]);
        let d = inst::phase_rhs(ph, x, q, v_s, f_d);
        let [i, u_c, w, wd] = [I_L, U_C, W, W_DOT].map(|k| x[idx(q, k)]);
        let u = u_c + ph.r_s * (i - ph.alpha * wd);
        let du = d[1] + ph.r_s * (d[0] - ph.alpha * d[3]);
        (e.i[q], e.v_s[q], e.u[q], e.w[q], e.w_dot[q]) = (i, v_s, u, w, wd);
        e.i_hat[q] = i.hypot(d[0] / omega);
        e.u_hat[q] = u.hypot(du / omega);
        e.w_hat[q] = w.hypot(wd / omega);
        let quad = |x, x_dot| quadrature(x, x_dot, omega, (sn, cs));
        e.current_ratio[q] = current_ratio(quad(i, d[0]), quad(u, du));
        phasors[idx(q, envelope::W_S)] = w * sn + wd / omega * cs;
        phasors[idx(q, envelope::W_C)] = w * cs - wd / omega * sn;
        e.add_powers(&inst::phase_powers(ph, x, q, v_s, f_d));
        e.e += 0.5 * (ph.l * i * i + ph.c_p * u_c * u_c + ph.m * wd * wd + ph.k * w * w);
        e.de_dt += ph.l * i * d[0] + ph.c_p * u_c * d[1] + ph.m * wd * d[3] + ph.k * w * d[2];
        e.dx[4 * q..4 * q + 4].copy_from_slice(&d);
    }
    e.phi_m = envelope::modal_amplitudes(&phasors).phi_m;
    e.dx[inst::THETA] = omega;
    e
}

/// The envelope formulation at state `x`: instantaneous values
/// reconstructed at θ, amplitudes the phasors' moduli, powers and energy
/// carrier-period means.
pub fn envelope(p: &StatorParams, x: &[f64; 9], inputs: &envelope::Inputs) -> Outputs {
    let theta = x[envelope::THETA];
    let ph = envelope::phasors(p, x, inputs);
    let a = envelope::modal_amplitudes(x);
    let mut e = Outputs {
        w_hat: a.w_hat,
        phi_m: a.phi_m,
        ..Outputs::default()
    };
    for (q, z) in ph.iter().enumerate() {
        e.w[q] = envelope::at(z.w, theta);
        e.w_dot[q] = envelope::at(z.w_dot, theta);
        e.i[q] = envelope::at(z.i_l, theta);
        e.v_s[q] = envelope::at(z.v_s, theta);
        e.u[q] = envelope::at(z.u, theta);
        e.i_hat[q] = z.i_l.abs();
        e.u_hat[q] = z.u.abs();
        e.current_ratio[q] = current_ratio(z.i_l, z.u);
        let w_rate = z.w_dot - C64::new(0.0, inputs.drive.omega()) * z.w;
        e.p_contact_envelope -= 0.5 * (z.f_d * w_rate.conj()).re;
    }
    for pw in envelope::powers(p, x, inputs) {
        e.add_powers(&pw);
    }
    e.e = envelope::stored_energy(p, x, inputs).iter().sum();
    e.de_dt = e.p_in - e.p_loss() - e.p_contact;
    e.dx = envelope::rhs(p, x, inputs);
    e
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Drive;

    fn drive() -> Drive {
        Drive {
            f_s: 42e3,
            v_dc: 120.0,
            phase_shift: 1.3,
            v_ratio2: 0.9,
        }
    }

    /// dE/dt from the states' rates closes the power balance
    /// P_in = P_loss + P_contact + dE/dt (the instantaneous formulation; the
    /// envelope's dE/dt is that balance by definition).
    #[test]
    fn the_stored_energy_changes_by_the_powers() {
        let p = StatorParams::default().with_waveform(Waveform::Fundamental);
        let x = [0.3, -40.0, 1.1e-6, 0.2, -0.1, 25.0, -0.7e-6, 0.35, 0.9];
        let inputs = inst::Inputs {
            drive: drive(),
            f_d: [-300.0, 150.0],
        };
        let e = instantaneous(&p, &x, &inputs, [1.0, -1.0]);
        let balance = e.p_in - e.p_loss() - e.p_contact;
        assert!(
            (e.de_dt - balance).abs() < 1e-12 * e.p_in.abs(),
            "{} {balance}",
            e.de_dt
        );
    }

    /// The square wave's source is its held level times V_dc/2 (phase 2 on
    /// its own DC link), whatever θ.
    #[test]
    fn the_square_source_is_the_held_level() {
        let p = StatorParams::default();
        let inputs = inst::Inputs {
            drive: drive(),
            f_d: [0.0; 2],
        };
        assert_eq!(source_voltage(&p, &inputs, [-1.0, 1.0], 0.1, 0), -60.0);
        assert_eq!(source_voltage(&p, &inputs, [-1.0, 1.0], 0.1, 1), 60.0 * 0.9);
    }
}
