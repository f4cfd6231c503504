//! USMStator's variables mapped onto the stator physics: parameters,
//! inputs, the union state vector of both formulations, and what they
//! compute. The exhaustive matches over [`Var`] keep modelDescription.xml
//! and the code together.
#![forbid(unsafe_code)]
use fmi2_shell::Value;
use serde::{Deserialize, Serialize};

use super::vars::{state, Computed, Var, N_STATES};
pub use super::vars::{Formulation, Inputs, Parameters};
use crate::complex::C64;
use crate::envelope::{self, Coefficients};
use crate::estimates::{current_phase, quadrature};
use crate::exact;
use crate::instantaneous::{self as inst, idx, I_L, U_C, W, W_DOT};
use crate::ledger;
use crate::params::{PhaseParams, StatorParams, Waveform};
use crate::source::{self, Drive};

/// Positions in the FMU's state vector of the instantaneous model's nine
/// states, in [`inst`]'s order (per phase i, u_C, w, ẇ; then θ).
const INST: [usize; 9] = [
    state::inst_i1,
    state::inst_uC1,
    state::inst_w1,
    state::inst_w1_dot,
    state::inst_i2,
    state::inst_uC2,
    state::inst_w2,
    state::inst_w2_dot,
    state::theta,
];
/// The same for the envelope model (per phase Q_s, Q_c, W_s, W_c; then θ).
const ENV: [usize; 9] = [
    state::env_q1_s,
    state::env_q1_c,
    state::env_w1_s,
    state::env_w1_c,
    state::env_q2_s,
    state::env_q2_c,
    state::env_w2_s,
    state::env_w2_c,
    state::theta,
];

/// The integrated energies: the XML's integrals (outputs without
/// dependencies), in the order of [`ledger::Energies`].
pub use super::vars::INTEGRALS as ENERGIES;
const _: () = assert!(matches!(
    ENERGIES,
    [
        Var::E_in,
        Var::E_copper,
        Var::E_dielectric,
        Var::E_damping,
        Var::E_contact,
        Var::E_contact_envelope,
        Var::E_retune,
    ]
));
/// Index of the retuning jumps in [`ledger::Energies`].
pub const RETUNE: usize = 6;

impl Inputs {
    /// Instantaneous modal forces F_d1, F_d2 (formulation 1).
    pub fn f_d(&self) -> [f64; 2] {
        [self.f_d1, self.f_d2]
    }
    pub fn drive(&self) -> Drive {
        Drive {
            f_s: self.f_s,
            v_dc: self.v_dc,
            phase_shift: self.phase_shift,
            v_ratio2: self.v_ratio2,
        }
    }
    pub fn instantaneous(&self) -> inst::Inputs {
        inst::Inputs {
            drive: self.drive(),
            f_d: self.f_d(),
        }
    }
    pub fn envelope(&self) -> envelope::Inputs {
        envelope::Inputs {
            drive: self.drive(),
            coeffs: Coefficients {
                f_sin: [self.f_d1_sin, self.f_d2_sin],
                f_cos: [self.f_d1_cos, self.f_d2_cos],
            },
        }
    }
}

/// Everything the model computes at one (t, x): outputs and derivatives.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Evaluated {
    pub w: [f64; 2],
    pub w_dot: [f64; 2],
    pub w_hat: [f64; 2],
    pub phi_m: f64,
    pub i: [f64; 2],
    pub v_s: [f64; 2],
    pub u: [f64; 2],
    pub i_hat: [f64; 2],
    pub u_hat: [f64; 2],
    /// arg I − arg U of each phase, rad ([`current_phase`]; instantaneous:
    /// of the quadrature phasors).
    pub phi_i: [f64; 2],
    pub p_in: f64,
    pub p_copper: f64,
    pub p_dielectric: f64,
    pub p_damping: f64,
    pub p_contact: f64,
    /// Envelope: −½Re{F̂ Ẇ*}, the part of p_contact along Ẇ (0 instantaneous).
    pub p_contact_envelope: f64,
    pub e: f64,
    pub de_dt: f64,
    pub dx: [f64; N_STATES],
}

impl Evaluated {
    fn add_powers(&mut self, p: &inst::Powers) {
        self.p_in += p.p_in;
        self.p_copper += p.p_copper;
        self.p_dielectric += p.p_dielectric;
        self.p_damping += p.p_damping;
        self.p_contact += p.p_contact;
    }
    pub fn p_loss(&self) -> f64 {
        self.p_copper + self.p_dielectric + self.p_damping
    }
}

/// Parameters, inputs, states and time of one instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variables {
    pub params: Parameters,
    pub inputs: Inputs,
    /// States as the importer gave them before initialisation.
    pub start_x: [f64; N_STATES],
    /// Current states, indexed with `vars::state`.
    pub x: [f64; N_STATES],
    pub time: f64,
    /// Square-wave level (+1 or −1) of each phase: discrete states, moved
    /// only at switching instants (events in Model Exchange, the exact
    /// propagation's split points in Co-Simulation).
    pub level: [f64; 2],
    /// E_in, E_copper, E_dielectric, E_damping, E_contact,
    /// E_contact_envelope, E_retune since initialisation (J): integrated by
    /// the Co-Simulation steps ([`crate::ledger`]), not in Model Exchange.
    pub energy: ledger::Energies,
    /// E at the end of the last Co-Simulation step or at initialisation
    /// (None before): a step that starts elsewhere adds the jump to E_retune.
    pub e_end: Option<f64>,
}

impl Variables {
    /// Every variable at its start value from modelDescription.xml.
    pub fn from_start_values() -> Self {
        let start = |v: Var| v.info().start.unwrap_or(0.0);
        let x = super::vars::STATES.map(start);
        let mut v = Variables {
            params: Parameters::from_start_values(),
            inputs: Inputs::from_start_values(),
            start_x: x,
            x,
            time: 0.0,
            level: [1.0; 2],
            energy: ENERGIES.map(start),
            e_end: None,
        };
        v.update_levels();
        v
    }

    /// The stator of these parameters and inputs: the generated per-phase
    /// family onto [`StatorParams::drifted`] (k_i (1 + k_drift)), the
    /// mapping USMDrive shares.
    pub fn params(&self) -> StatorParams {
        let p = &self.params;
        StatorParams::drifted(p.phase(), p.waveform.into(), self.inputs.k_drift)
    }

    /// The parameters of phase q (0 or 1) and its mode.
    pub fn phase(&self, q: usize) -> PhaseParams {
        self.params().phase[q]
    }

    /// The inverter's waveform.
    pub fn waveform(&self) -> Waveform {
        self.params.waveform.into()
    }

    /// The formulation.
    pub fn formulation(&self) -> Formulation {
        self.params.formulation
    }

    /// The FMU state of each entry of the chosen formulation's physics
    /// state vector ([`inst`]'s or [`envelope`]'s order).
    pub fn state_map(&self) -> &'static [usize; 9] {
        match self.formulation() {
            Formulation::Instantaneous => &INST,
            Formulation::Envelope => &ENV,
        }
    }

    /// The instantaneous model's state vector.
    pub fn inst_x(&self) -> [f64; 9] {
        INST.map(|i| self.x[i])
    }

    /// The envelope model's state vector.
    pub fn env_x(&self) -> [f64; 9] {
        ENV.map(|i| self.x[i])
    }

    pub fn set_inst_phase(&mut self, q: usize, s: &[f64; 4]) {
        for (k, v) in s.iter().enumerate() {
            self.x[INST[4 * q + k]] = *v;
        }
    }

    pub fn set_env_phase(&mut self, q: usize, s: &[f64; 4]) {
        for (k, v) in s.iter().enumerate() {
            self.x[ENV[4 * q + k]] = *v;
        }
    }

    /// Whether the instantaneous square wave switches (the only discrete
    /// behaviour of the model).
    pub fn switches(&self) -> bool {
        self.formulation() == Formulation::Instantaneous && self.waveform() == Waveform::Square
    }

    /// The square-wave levels for the current θ (a θ on a switching
    /// instant takes the level after it).
    pub fn update_levels(&mut self) {
        let d = self.inputs.drive();
        let theta = self.x[state::theta];
        self.level = [0, 1].map(|p| exact::level(exact::half_period(d.phase_of(theta, p))));
    }

    /// Time of the next switching instant of either phase.
    pub fn next_switch_time(&self) -> f64 {
        let d = self.inputs.drive();
        let theta = self.x[state::theta];
        let to = |p: usize| {
            let th = d.phase_of(theta, p);
            ((exact::half_period(th) + 1.0) * std::f64::consts::PI - th) / d.omega()
        };
        self.time + to(0).min(to(1))
    }

    /// The switching instants of either phase after the current time and
    /// before `t_end`, in increasing order (none without switching).
    pub fn switching_instants(&self, t_end: f64) -> Vec<f64> {
        let mut instants = Vec::new();
        if !self.switches() {
            return instants;
        }
        let d = self.inputs.drive();
        let half = std::f64::consts::PI / d.omega();
        for p in 0..2 {
            let th = d.phase_of(self.x[state::theta], p);
            let first = ((exact::half_period(th) + 1.0) * std::f64::consts::PI - th) / d.omega();
            let mut k = 0.0;
            while self.time + first + k * half < t_end {
                instants.push(self.time + first + k * half);
                k += 1.0;
            }
        }
        instants.sort_by(f64::total_cmp);
        instants
    }

    /// Source voltage of phase p (instantaneous formulation).
    fn v_s(&self, theta: f64, p: usize) -> f64 {
        match self.waveform() {
            Waveform::Square => self.level[p] * 0.5 * self.inputs.drive().v_dc_of(p),
            Waveform::Fundamental => {
                source::voltage(Waveform::Fundamental, &self.inputs.drive(), theta, p)
            }
        }
    }

    /// The stored energy E alone (the E output without the rest of
    /// [`Self::evaluate`]): what the retuning ledger compares.
    pub fn stored_energy(&self) -> f64 {
        let p = self.params();
        match self.formulation() {
            Formulation::Instantaneous => inst::stored_energy(&p, &self.inst_x()).iter().sum(),
            Formulation::Envelope => {
                let inp = self.inputs.envelope();
                envelope::stored_energy(&p, &self.env_x(), &inp)
                    .iter()
                    .sum()
            }
        }
    }

    /// Outputs and derivatives at the current time and states.
    pub fn evaluate(&self) -> Evaluated {
        match self.formulation() {
            Formulation::Instantaneous => self.evaluate_instantaneous(),
            Formulation::Envelope => self.evaluate_envelope(),
        }
    }

    /// The instantaneous formulation; the amplitudes are quadrature
    /// estimates from each signal and its derivative over ω.
    fn evaluate_instantaneous(&self) -> Evaluated {
        let xi = self.inst_x();
        let omega = self.inputs.drive().omega();
        let theta = xi[inst::THETA];
        let (sn, cs) = theta.sin_cos();
        let mut e = Evaluated::default();
        // quadrature phasors W = (w sin θ + (ẇ/ω) cos θ) + j(w cos θ − (ẇ/ω) sin θ)
        let mut phasors = [0.0; 9];
        for q in 0..2 {
            let ph = &self.phase(q);
            let (v_s, f_d) = (self.v_s(theta, q), self.inputs.f_d()[q]);
            let d = inst::phase_rhs(ph, &xi, q, v_s, f_d);
            let s = [I_L, U_C, W, W_DOT].map(|k| xi[idx(q, k)]);
            let (i, u_c, w, wd) = (s[0], s[1], s[2], s[3]);
            let u = u_c + ph.r_s * (i - ph.alpha * wd);
            let du = d[1] + ph.r_s * (d[0] - ph.alpha * d[3]);
            (e.i[q], e.v_s[q], e.u[q], e.w[q], e.w_dot[q]) = (i, v_s, u, w, wd);
            e.i_hat[q] = i.hypot(d[0] / omega);
            e.u_hat[q] = u.hypot(du / omega);
            e.w_hat[q] = w.hypot(wd / omega);
            let quad = |x, x_dot| quadrature(x, x_dot, omega, (sn, cs));
            e.phi_i[q] = current_phase(quad(i, d[0]), quad(u, du));
            phasors[idx(q, envelope::W_S)] = w * sn + wd / omega * cs;
            phasors[idx(q, envelope::W_C)] = w * cs - wd / omega * sn;
            e.add_powers(&inst::phase_powers(ph, &xi, q, v_s, f_d));
            e.e += 0.5 * (ph.l * i * i + ph.c_p * u_c * u_c + ph.m * wd * wd + ph.k * w * w);
            e.de_dt += ph.l * i * d[0] + ph.c_p * u_c * d[1] + ph.m * wd * d[3] + ph.k * w * d[2];
            for k in 0..4 {
                e.dx[INST[4 * q + k]] = d[k];
            }
        }
        e.phi_m = envelope::modal_amplitudes(&phasors).phi_m;
        e.dx[state::theta] = omega;
        e
    }

    /// The envelope formulation: instantaneous values reconstructed at θ,
    /// amplitudes the phasors' moduli, powers and energy carrier-period means.
    fn evaluate_envelope(&self) -> Evaluated {
        let (p, xe, inp) = (self.params(), self.env_x(), self.inputs.envelope());
        let theta = xe[envelope::THETA];
        let ph = envelope::phasors(&p, &xe, &inp);
        let a = envelope::modal_amplitudes(&xe);
        let mut e = Evaluated {
            w_hat: a.w_hat,
            phi_m: a.phi_m,
            ..Evaluated::default()
        };
        for (q, z) in ph.iter().enumerate() {
            e.w[q] = envelope::at(z.w, theta);
            e.w_dot[q] = envelope::at(z.w_dot, theta);
            e.i[q] = envelope::at(z.i_l, theta);
            e.v_s[q] = envelope::at(z.v_s, theta);
            e.u[q] = envelope::at(z.u, theta);
            e.i_hat[q] = z.i_l.abs();
            e.u_hat[q] = z.u.abs();
            e.phi_i[q] = current_phase(z.i_l, z.u);
            let w_rate = z.w_dot - C64::new(0.0, inp.drive.omega()) * z.w;
            e.p_contact_envelope -= 0.5 * (z.f_d * w_rate.conj()).re;
        }
        for pw in envelope::powers(&p, &xe, &inp) {
            e.add_powers(&pw);
        }
        e.e = envelope::stored_energy(&p, &xe, &inp).iter().sum();
        e.de_dt = e.p_in - e.p_loss() - e.p_contact;
        let dxe = envelope::rhs(&p, &xe, &inp);
        for (k, d) in dxe.iter().enumerate() {
            e.dx[ENV[k]] = *d;
        }
        e
    }

    /// The value of variable `v`; `e` holds what was computed at (time, x).
    pub fn get(&self, v: Var, e: &Evaluated) -> Value {
        if let Some(value) = self.params.get(v).or_else(|| self.inputs.get(v)) {
            return value;
        }
        Value::Real(if let Some(k) = v.state() {
            self.x[k]
        } else if let Some(k) = v.derivative() {
            e.dx[k]
        } else if let Some(k) = v.integral() {
            self.energy[k]
        } else if let Some(c) = v.computed() {
            get_output(c, e, self.params.sensor_gain)
        } else {
            // time: every other kind is answered above
            self.time
        })
    }

    /// The physical bounds the XML's inclusive min cannot say (a mass, a
    /// stiffness, a capacitance or an inductance of 0); the shell has
    /// checked type, finiteness and min/max. Nothing is clamped.
    pub fn check(v: Var, value: Value) -> Result<(), String> {
        let (name, x) = (v.info().name, value.as_f64());
        let positive = [
            Var::m1,
            Var::m2,
            Var::k1,
            Var::k2,
            Var::C_p1,
            Var::C_p2,
            Var::L1,
            Var::L2,
        ];
        if positive.contains(&v) && x <= 0.0 {
            return Err(format!("{name} = {x} must be > 0"));
        }
        Ok(())
    }

    /// Sets `v` to a checked `value`; which variables may be set in which
    /// mode is the shell's business. A state's start value resets the
    /// states; the current half period follows θ and the phase shift.
    pub fn set(&mut self, v: Var, value: Value) {
        if !self.params.set(v, value) && !self.inputs.set(v, value) {
            if let Some(k) = v.state() {
                self.start_x[k] = value.as_f64();
                self.x = self.start_x;
            }
        }
        if matches!(v, Var::phase_shift | Var::theta) {
            self.update_levels();
        }
    }
}

/// The outputs and calculated locals; the sensor voltage is `sensor_gain`
/// times mode 1's displacement.
pub fn get_output(c: Computed, e: &Evaluated, sensor_gain: f64) -> f64 {
    match c {
        Computed::w1 => e.w[0],
        Computed::w2 => e.w[1],
        Computed::w1_dot => e.w_dot[0],
        Computed::w2_dot => e.w_dot[1],
        Computed::w1_hat => e.w_hat[0],
        Computed::w2_hat => e.w_hat[1],
        Computed::phi_m => e.phi_m,
        Computed::i1 => e.i[0],
        Computed::i2 => e.i[1],
        Computed::v_s1 => e.v_s[0],
        Computed::v_s2 => e.v_s[1],
        Computed::u1 => e.u[0],
        Computed::u2 => e.u[1],
        Computed::i1_hat => e.i_hat[0],
        Computed::i2_hat => e.i_hat[1],
        Computed::u1_hat => e.u_hat[0],
        Computed::u2_hat => e.u_hat[1],
        Computed::P_in => e.p_in,
        Computed::P_copper => e.p_copper,
        Computed::P_dielectric => e.p_dielectric,
        Computed::P_damping => e.p_damping,
        Computed::P_contact => e.p_contact,
        Computed::P_loss => e.p_loss(),
        Computed::P_contact_envelope => e.p_contact_envelope,
        Computed::E => e.e,
        Computed::dE_dt => e.de_dt,
        Computed::u_sensor => sensor_gain * e.w[0],
        Computed::u_sensor_hat => sensor_gain * e.w_hat[0],
        Computed::phi_i1 => e.phi_i[0],
        Computed::phi_i2 => e.phi_i[1],
    }
}
