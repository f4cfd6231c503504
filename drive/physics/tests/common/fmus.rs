//! The two FMUs' models driven through the shell's `Model` trait as an
//! importer drives them, and the drive's parameters read from their start
//! values. Only the equivalence test links them: their FMI symbols clash
//! when both rlibs are linked into one optimised binary.
#![allow(dead_code)]
use fmi2_shell::{Model, Value, Variable};
use usm_contact::model::UsmContact;
use usm_drive_physics::{
    state, ContactParams, DriveParams, Formulation, Inputs, Law, Layer, RotorParams, StatorParams,
    Waveform, N,
};
use usm_stator::model::UsmStator;
use usm_stator_physics::PhaseParams;

/// The variable `name` of model M.
pub fn var<M: Model>(name: &str) -> M::Var {
    let vr = M::description()
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    M::Var::from_vr(vr as u32).unwrap()
}

pub fn get<M: Model>(m: &mut M, name: &str) -> f64 {
    m.get(var::<M>(name)).unwrap().as_f64()
}

pub fn set<M: Model>(m: &mut M, name: &str, v: f64) {
    m.set(var::<M>(name), Value::Real(v));
}

pub fn set_int<M: Model>(m: &mut M, name: &str, v: i32) {
    m.set(var::<M>(name), Value::Integer(v));
}

/// Position of state `name` in M's state vector.
pub fn state_index<M: Model>(name: &str) -> usize {
    let vr = M::description()
        .variables
        .iter()
        .position(|v| v.name == name)
        .unwrap() as u32;
    M::description()
        .states
        .iter()
        .position(|s| *s == vr)
        .unwrap()
}

/// The drive's parameters from the two FMUs' start values (each phase
/// from USMStator's per-phase ones), with `formulation` and `waveform`.
pub fn params_from_fmus(formulation: Formulation, waveform: Waveform) -> DriveParams {
    let mut s = UsmStator::from_start_values();
    let mut c = UsmContact::from_start_values();
    let mut phase = |i: usize| PhaseParams {
        m: get(&mut s, &format!("m{i}")),
        k: get(&mut s, &format!("k{i}")),
        d: get(&mut s, &format!("d{i}")),
        alpha: get(&mut s, &format!("alpha{i}")),
        c_p: get(&mut s, &format!("C_p{i}")),
        r_s: get(&mut s, &format!("R_s{i}")),
        l: get(&mut s, &format!("L{i}")),
        r_l: get(&mut s, &format!("R_L{i}")),
    };
    let ph = [phase(1), phase(2)];
    DriveParams {
        stator: StatorParams {
            phase: ph,
            waveform,
        },
        contact: ContactParams {
            n: get(&mut c, "n"),
            a: get(&mut c, "a"),
            cn_k: get(&mut c, "cN_k"),
            r_w: get(&mut c, "R_w"),
            mu: get(&mut c, "mu"),
            v_lock: get(&mut c, "v_lock"),
        },
        rotor: RotorParams {
            m_r: get(&mut c, "m_R"),
            d_z: get(&mut c, "d_Z"),
            j: get(&mut c, "J"),
        },
        formulation,
        law: match c.get(var::<UsmContact>("contact_law")).unwrap() {
            Value::Integer(1) => Law::Rigid,
            _ => Law::Compliant(Layer {
                ct_k: get(&mut c, "cT_k"),
            }),
        },
    }
}

/// The two FMUs set up for formulation f of the drive, with its
/// parameters (as pack/drivesim/system.py's start values).
pub struct TwoFmus {
    pub stator: UsmStator,
    pub contact: UsmContact,
    pub formulation: Formulation,
}

impl TwoFmus {
    pub fn new(p: &DriveParams) -> TwoFmus {
        let mut s = UsmStator::from_start_values();
        let mut c = UsmContact::from_start_values();
        for (i, ph) in p.stator.phase.iter().enumerate() {
            for (n, v) in [
                ("m", ph.m),
                ("k", ph.k),
                ("d", ph.d),
                ("alpha", ph.alpha),
                ("C_p", ph.c_p),
                ("R_s", ph.r_s),
                ("L", ph.l),
                ("R_L", ph.r_l),
            ] {
                set(&mut s, &format!("{n}{}", i + 1), v);
            }
        }
        let wf = match p.stator.waveform {
            Waveform::Square => 1,
            Waveform::Fundamental => 2,
        };
        set_int(&mut s, "waveform", wf);
        set_int(&mut s, "formulation", p.formulation as i32);
        let (excitation, mode) = match p.formulation {
            Formulation::Envelope => (1, 2),
            Formulation::Instantaneous => (2, 1),
        };
        set_int(&mut c, "excitation", excitation);
        set_int(&mut c, "contact_mode", mode);
        if let Law::Compliant(layer) = p.law {
            set_int(&mut c, "contact_law", 2);
            set(&mut c, "cT_k", layer.ct_k);
        }
        TwoFmus {
            stator: s,
            contact: c,
            formulation: p.formulation,
        }
    }

    /// Sets the drive's inputs and state x on both FMUs, couples them
    /// (stator → contact first: no loop, as pack/drivesim/me_ref.py) and
    /// returns the drive-ordered derivatives of both models' ME equations.
    pub fn derivatives(&mut self, u: &Inputs, x: &[f64; N]) -> [f64; N] {
        let (s, c) = (&mut self.stator, &mut self.contact);
        set(s, "f_s", u.f_s);
        set(s, "V_dc", u.v_dc);
        set(s, "phase_shift", u.phase_shift);
        set(c, "f_s", u.f_s);
        set(c, "F_N", u.f_n);
        set(c, "M_L", u.m_l);
        let prefix = match self.formulation {
            Formulation::Envelope => "env_",
            Formulation::Instantaneous => "inst_",
        };
        let names = stator_state_names(self.formulation);
        let mut xs = [0.0; 17];
        for (k, n) in names.iter().enumerate() {
            xs[state_index::<UsmStator>(&format!("{prefix}{n}"))] = x[k];
        }
        xs[state_index::<UsmStator>("theta")] = x[state::THETA];
        s.set_continuous_states(&xs);
        // the square wave's levels at θ (a time event in ME)
        s.new_discrete_states();
        let xc = [x[state::W_R], x[state::W_R_DOT], x[state::OMEGA_R], 0.0];
        c.set_continuous_states(&xc);
        let (to_contact, to_stator): (&[&str], &[&str]) = match self.formulation {
            Formulation::Envelope => (
                &["w1_hat", "w2_hat", "phi_m"],
                &["F_d1_sin", "F_d1_cos", "F_d2_sin", "F_d2_cos"],
            ),
            Formulation::Instantaneous => (&["w1", "w2", "w1_dot", "w2_dot"], &["F_d1", "F_d2"]),
        };
        for n in to_contact {
            let v = get(s, n);
            set(c, n, v);
        }
        for n in to_stator {
            let v = get(c, n);
            set(s, n, v);
        }
        let mut ds = [0.0; 17];
        s.derivatives(&mut ds).unwrap();
        let mut dc = [0.0; 4];
        c.derivatives(&mut dc).unwrap();
        let mut dx = [0.0; N];
        for (k, n) in names.iter().enumerate() {
            dx[k] = ds[state_index::<UsmStator>(&format!("{prefix}{n}"))];
        }
        dx[state::THETA] = ds[state_index::<UsmStator>("theta")];
        dx[state::W_R..state::W_R + 3].copy_from_slice(&dc[..3]);
        dx[state::PHI_R] = x[state::OMEGA_R];
        dx
    }
}

/// The stator's states in the drive's order, without the FMU's prefix.
pub fn stator_state_names(f: Formulation) -> [&'static str; 8] {
    match f {
        Formulation::Envelope => [
            "q1_s", "q1_c", "w1_s", "w1_c", "q2_s", "q2_c", "w2_s", "w2_c",
        ],
        Formulation::Instantaneous => ["i1", "uC1", "w1", "w1_dot", "i2", "uC2", "w2", "w2_dot"],
    }
}
