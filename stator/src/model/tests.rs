//! Unit tests of the USMStator model: variables, the wiring of both
//! formulations onto the physics (Co-Simulation's exact steps against RK4
//! of the Model Exchange derivatives), the energy identity, switching
//! events and the FMU state.
use fmi2_shell::{Causality, Experiment, Instance, Interface, Logger, Model, VarType};

use super::vars::{state, Var, ENV, N_STATES};
use super::*;
use crate::envelope;

const EXP: Experiment = Experiment {
    tolerance: None,
    start_time: 0.0,
    stop_time: None,
};

fn model(formulation: i32, waveform: i32) -> UsmStator {
    let mut m = UsmStator::from_start_values();
    m.set(Var::formulation, Value::Integer(formulation));
    m.set(Var::waveform, Value::Integer(waveform));
    m.set(Var::F_d1, Value::Real(50.0));
    m.set(Var::F_d2, Value::Real(-30.0));
    m.enter_initialization(&EXP).unwrap();
    m.exit_initialization(&EXP, &Logger::disabled()).unwrap();
    m
}

fn real(m: &mut UsmStator, v: Var) -> f64 {
    m.get(v).unwrap().as_f64()
}

fn rk4(m: &mut UsmStator, h: f64) {
    let t = m.time();
    let x0 = m.vars.x;
    let mut k = [[0.0; N_STATES]; 4];
    let coef = [0.0, 0.5, 0.5, 1.0];
    for s in 0..4 {
        let mut x = x0;
        if s > 0 {
            for i in 0..N_STATES {
                x[i] += coef[s] * h * k[s - 1][i];
            }
        }
        m.set_time(t + coef[s] * h);
        m.set_continuous_states(&x);
        m.derivatives(&mut k[s]).unwrap();
    }
    let mut x = x0;
    for i in 0..N_STATES {
        x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
    m.set_time(t + h);
    m.set_continuous_states(&x);
}

/// Largest difference of the states relative to each state's peak.
fn worst(a: &[[f64; N_STATES]], b: &[[f64; N_STATES]]) -> f64 {
    (0..N_STATES)
        .filter(|&s| s != state::theta)
        .map(|s| {
            let peak = a.iter().map(|x| x[s].abs()).fold(0.0, f64::max);
            let d = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x[s] - y[s]).abs())
                .fold(0.0, f64::max);
            if peak > 0.0 {
                d / peak
            } else {
                d
            }
        })
        .fold(0.0, f64::max)
}

/// Co-Simulation (exact, `coarse` steps per period) against RK4 of the
/// Model Exchange derivatives (`fine` steps per period, the square wave's
/// levels updated by fmi2NewDiscreteStates at every step boundary, where
/// all switching instants fall).
fn cs_against_me(
    formulation: i32,
    waveform: i32,
    periods: usize,
    coarse: usize,
    fine: usize,
) -> f64 {
    let (mut cs, mut me) = (model(formulation, waveform), model(formulation, waveform));
    let period = 1.0 / cs.vars.inputs.f_s;
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let log = Logger::disabled();
    for n in 0..periods * coarse {
        cs.do_step(cs.time(), period / coarse as f64, &log).unwrap();
        for _ in 0..fine / coarse {
            rk4(&mut me, period / fine as f64);
            me.new_discrete_states();
        }
        assert!((cs.time() - (n + 1) as f64 * period / coarse as f64).abs() < 1e-15);
        a.push(me.vars.x);
        b.push(cs.vars.x);
    }
    worst(&a, &b)
}

#[test]
fn instantaneous_fundamental_cs_is_exact() {
    let e = cs_against_me(1, 2, 20, 7, 2800);
    println!("instantaneous, fundamental: CS (T/7) vs RK4 of ME (T/2800): {e:.2e}");
    assert!(e < 1e-9, "{e}");
}

#[test]
fn instantaneous_square_cs_is_exact_and_me_switches_at_events() {
    let e = cs_against_me(1, 1, 20, 7, 2800);
    println!("instantaneous, square: CS (T/7) vs RK4 of ME with events (T/2800): {e:.2e}");
    assert!(e < 1e-9, "{e}");
}

#[test]
fn envelope_cs_is_exact_without_contact_forces() {
    // zero coefficients: the held force phasor is exact; 0.1 ms steps
    let (mut cs, mut me) = (model(2, 1), model(2, 1));
    let log = Logger::disabled();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..40 {
        cs.do_step(cs.time(), 1e-4, &log).unwrap();
        for _ in 0..200 {
            rk4(&mut me, 5e-7);
        }
        a.push(me.vars.x);
        b.push(cs.vars.x);
    }
    let e = worst(&a, &b);
    println!("envelope: CS (0.1 ms) vs RK4 of ME (0.5 us): {e:.2e}");
    assert!(e < 1e-9, "{e}");
}

#[test]
fn instantaneous_energy_identity_holds() {
    for w in [1, 2] {
        let mut m = model(1, w);
        for _ in 0..123 {
            m.do_step(m.time(), 1.3e-6, &Logger::disabled()).unwrap();
        }
        let p_in = real(&mut m, Var::P_in);
        let rest =
            real(&mut m, Var::P_loss) + real(&mut m, Var::P_contact) + real(&mut m, Var::dE_dt);
        let scale = real(&mut m, Var::P_copper).abs() + p_in.abs() + real(&mut m, Var::P_damping);
        assert!((p_in - rest).abs() < 1e-12 * scale, "{p_in} vs {rest}");
        assert!(real(&mut m, Var::P_contact) != 0.0);
    }
}

/// E_in + E_retune − losses − E_contact − (E − E(0)) over CS steps,
/// relative to E_in, and E_in; the contact's forces (or coefficients) and
/// f_s change every few steps, as a master's would.
fn ledger(mut m: UsmStator, h: f64, n: usize) -> (f64, f64) {
    let e0 = real(&mut m, Var::E);
    // a retuning before the first step is booked too (it moves E where the
    // envelope does not start from rest)
    m.set(Var::f_s, Value::Real(44.9e3));
    for k in 0..n {
        let s = (k / 7) as f64;
        m.set(Var::F_d1, Value::Real(50.0 - 3.0 * s));
        m.set(Var::F_d1_sin, Value::Real(20.0 + s));
        m.set(Var::F_d1_cos, Value::Real(60.0 - 2.0 * s));
        m.set(Var::F_d2_cos, Value::Real(40.0 + s));
        m.set(Var::f_s, Value::Real(44.9e3 + 20.0 * s));
        m.do_step(m.time(), h, &Logger::disabled()).unwrap();
    }
    let e: Vec<f64> = super::vars::INTEGRALS
        .iter()
        .map(|v| real(&mut m, *v))
        .collect();
    let stored = real(&mut m, Var::E) - e0;
    let rest = e[1] + e[2] + e[3] + e[4] + stored - e[6];
    assert!(e[..5].iter().all(|x| *x != 0.0), "{e:?}");
    // the envelope's E retunes with f_s; the instantaneous E never jumps
    let envelope = m.vars.params.formulation == Formulation::Envelope;
    assert_eq!(e[5] != 0.0, envelope, "{e:?}");
    assert_eq!(e[6] != 0.0, envelope, "{e:?}");
    ((e[0] - rest) / e[0], e[0])
}

#[test]
fn co_simulation_energy_ledger_closes() {
    // the envelope from a moving state: W1 = 1 µm at initialisation
    let mut moving = UsmStator::from_start_values();
    moving.set(Var::formulation, Value::Integer(2));
    moving.set(Var::env_w1_s, Value::Real(1e-6));
    moving.enter_initialization(&EXP).unwrap();
    moving
        .exit_initialization(&EXP, &Logger::disabled())
        .unwrap();
    let (r, _) = ledger(moving, 1e-4, 50);
    assert!(r.abs() < 1e-9, "from a moving state: {r}");
    // square wave (switchings inside steps), fundamental, envelope
    for (form, wave, h, n) in [(1, 1, 1.3e-6, 400), (1, 2, 1.3e-6, 400), (2, 1, 1e-4, 200)] {
        let (r, e_in) = ledger(model(form, wave), h, n);
        println!(
            "formulation {form}, waveform {wave}: E_in {e_in:.4e} J, ledger residual {r:.2e} of it"
        );
        assert!(r.abs() < 1e-9, "{form} {wave}: {r}");
    }
}

/// The control schemes' inputs keep the ledger closed: k_drift (the
/// stiffness, so E's potential part, jumps at held states: booked in
/// E_retune in both formulations) and V_ratio2 changed every few steps,
/// modes 3 % apart.
#[test]
fn the_ledger_closes_while_k_drift_and_v_ratio2_move() {
    for (form, wave, h, n) in [(1, 1, 1.3e-6, 400), (1, 2, 1.3e-6, 400), (2, 1, 1e-4, 200)] {
        let mut m = model(form, wave);
        let k2 = real(&mut m, Var::k2) * 1.03f64.powi(2);
        m.set(Var::k2, Value::Real(k2));
        let e0 = real(&mut m, Var::E);
        for k in 0..n {
            let s = (k / 7) as f64;
            m.set(Var::k_drift, Value::Real(0.002 * (s * 0.7).sin()));
            m.set(Var::V_ratio2, Value::Real(1.0 - 0.01 * s.min(20.0)));
            m.do_step(m.time(), h, &Logger::disabled()).unwrap();
        }
        let e: Vec<f64> = super::vars::INTEGRALS
            .iter()
            .map(|v| real(&mut m, *v))
            .collect();
        let stored = real(&mut m, Var::E) - e0;
        let rest = e[1] + e[2] + e[3] + e[4] + stored - e[6];
        let r = (e[0] - rest) / e[0];
        println!("formulation {form}, waveform {wave}: E_retune {:.3e} J of E_in {:.3e} J, ledger residual {r:.2e}", e[6], e[0]);
        assert!(e[6] != 0.0, "{form} {wave}: the drift's jumps are booked");
        assert!(r.abs() < 1e-9, "{form} {wave}: {r}");
    }
}

/// The integrated input energy against the trapezoids of P_in over steps
/// 100 times shorter: the integral is the step's, not a sample's.
#[test]
fn integrated_input_energy_matches_fine_trapezoids() {
    for (form, h) in [(1, 2e-6), (2, 2e-4)] {
        let mut a = model(form, 2);
        let mut b = a.clone();
        for _ in 0..20 {
            a.do_step(a.time(), h, &Logger::disabled()).unwrap();
        }
        let mut trap = 0.0;
        let mut p0 = real(&mut b, Var::P_in);
        for _ in 0..2000 {
            b.do_step(b.time(), h / 100.0, &Logger::disabled()).unwrap();
            let p1 = real(&mut b, Var::P_in);
            trap += 0.5 * (p0 + p1) * h / 100.0;
            p0 = p1;
        }
        let e = real(&mut a, Var::E_in);
        println!("formulation {form}: E_in {e:.6e} J, fine trapezoids {trap:.6e} J");
        assert!((e / trap - 1.0).abs() < 1e-5, "{e} vs {trap}");
    }
}

#[test]
fn next_switch_is_the_earlier_phase_crossing() {
    let mut m = model(1, 1);
    let f = m.vars.inputs.f_s;
    // θ = 0.1 rad: phase 2 (θ + π/2) switches at π, phase 1 at π: 2 meets π first
    m.set_continuous_states(&{
        let mut x = m.vars.x;
        x[state::theta] = 0.1;
        x
    });
    let t = m.new_discrete_states().unwrap();
    let expect = (std::f64::consts::PI - 0.1 - std::f64::consts::FRAC_PI_2)
        / (2.0 * std::f64::consts::PI * f);
    assert!((t - expect).abs() < 1e-18, "{t} vs {expect}");
    assert_eq!(m.vars.own.level, [1.0, 1.0]);
    assert_eq!(model(1, 2).new_discrete_states(), None);
    assert_eq!(model(2, 1).new_discrete_states(), None);
}

#[test]
fn every_variable_reads_back_what_was_set() {
    let mut m = UsmStator::from_start_values();
    for v in Var::ALL {
        let info = v.info();
        if matches!(info.causality, Causality::Parameter | Causality::Input) || info.is_state {
            let value = match (info.ty, m.get(v).unwrap()) {
                (VarType::Real, Value::Real(x)) => Value::Real(x * 0.5 + 0.25),
                (_, other) => other,
            };
            m.set(v, value);
            assert_eq!(m.get(v).unwrap(), value, "{}", info.name);
        }
    }
}

#[test]
fn every_output_is_finite_in_both_formulations() {
    for (f, w) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        let mut m = model(f, w);
        m.do_step(0.0, 1e-5, &Logger::disabled()).unwrap();
        for v in Var::ALL {
            let x = real(&mut m, v);
            assert!(
                x.is_finite(),
                "{} = {x} (formulation {f}, waveform {w})",
                v.info().name
            );
        }
    }
}

#[test]
fn serialised_state_continues_bit_for_bit() {
    type Inst = Instance<UsmStator>;
    let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 3e-6).unwrap();
    let bytes = Inst::serialize(&i.snapshot()).unwrap();
    let restored = Inst::deserialize(&bytes).unwrap();
    let mut j = Inst::new(Interface::CoSimulation, Logger::disabled());
    j.restore(&restored).unwrap();
    for n in 1..50 {
        let t = n as f64 * 3e-6;
        i.do_step(t, 3e-6).unwrap();
        j.do_step(t, 3e-6).unwrap();
    }
    assert_eq!(i.model().vars, j.model().vars);
    let json = String::from_utf8(bytes).unwrap();
    assert!(json.contains("\"level\":[1.0,"), "{json:.300}");
    let bad = json.replace("\"level\":[1.0,", "\"level\":[0.5,");
    // The checksum recomputed, so that the invariant check must refuse it.
    let (_, payload) = bad.split_once('\n').unwrap();
    let crc = fmi2_shell::instance::crc32(payload.as_bytes());
    let bad = format!("fmi2_shell FMU state crc32={crc:08x}\n{payload}");
    let err = Inst::deserialize(bad.as_bytes()).unwrap_err();
    assert!(format!("{err:?}").contains("levels"), "{err:?}");
}

/// A state serialised before the generated record (the hand-written
/// `Variables`: params, inputs, start_x, x, time, level, energy, e_end)
/// reads back field for field, and the record writes the same fields.
#[test]
fn a_state_of_the_hand_written_variables_reads_back() {
    #[derive(serde::Serialize)]
    struct Before {
        params: vars::Parameters,
        inputs: Inputs,
        start_x: [f64; N_STATES],
        x: [f64; N_STATES],
        time: f64,
        level: [f64; 2],
        energy: [f64; 7],
        e_end: Option<f64>,
    }
    let mut m = model(1, 1);
    m.set(Var::inst_w1_dot, Value::Real(-0.0));
    for n in 0..7 {
        m.do_step(n as f64 * 3e-6, 3e-6, &Logger::disabled())
            .unwrap();
    }
    let v = &m.vars;
    let before = serde_json::json!({ "vars": Before {
        params: v.params,
        inputs: v.inputs,
        start_x: v.start_x,
        x: v.x,
        time: v.time,
        level: v.own.level,
        energy: v.energy,
        e_end: v.own.e_end,
    }});
    let back: UsmStator = serde_json::from_value(before.clone()).unwrap();
    assert_eq!(back.vars, m.vars);
    assert_eq!(serde_json::to_value(&m).unwrap(), before);
    assert!(m.vars.own.e_end.is_some() && m.vars.energy[0] != 0.0);
}

/// The envelope's contact force turns with the mode within a step: a
/// linear load fed back through its coefficients every 0.2 ms converges to
/// the closed-form steady state of that load (an explicitly held force
/// phasor would be unstable at this step).
#[test]
fn envelope_linear_load_reaches_the_closed_form_steady_state() {
    let (k_c, d_c) = (2.61e8, 100.9);
    let mut m = model(2, 1);
    let log = Logger::disabled();
    let omega = m.vars.inputs.drive().omega();
    for _ in 0..300 {
        for (q, (s, c)) in [
            (Var::F_d1_sin, Var::F_d1_cos),
            (Var::F_d2_sin, Var::F_d2_cos),
        ]
        .into_iter()
        .enumerate()
        {
            let w_hat = envelope::modal_amplitudes(&ENV.gather(&m.vars.x)).w_hat[q];
            m.set(s, Value::Real(-k_c * w_hat));
            m.set(c, Value::Real(-d_c * omega * w_hat));
        }
        m.do_step(m.time(), 2e-4, &log).unwrap();
    }
    let p = m.vars.params();
    let x = envelope::steady_state_linear_load(&p, &m.vars.inputs.drive(), k_c, d_c, 0.0);
    let xe = ENV.gather(&m.vars.x);
    for k in 0..8 {
        assert!(
            (xe[k] - x[k]).abs() < 1e-9 * 2e-6,
            "{k}: {} vs {}",
            xe[k],
            x[k]
        );
    }
}

/// The envelope's cached transitions (several per phase) are derived data: a
/// step that alternates between two of them (f_s switched every step, the
/// contact's force zero so the gain stays 0), with every third step a new
/// f_s that evicts the least recently used, gives the states bit for bit as
/// a model whose cache is dropped before every step.
#[test]
fn envelope_transition_cache_is_derived_data() {
    let log = Logger::disabled();
    let (mut a, mut b) = (model(2, 1), model(2, 1));
    for n in 0..60 {
        let f_s = match n % 3 {
            2 => 44e3 + f64::from(n),
            _ if n % 2 == 0 => 45e3,
            _ => 46e3,
        };
        for m in [&mut a, &mut b] {
            m.set(Var::f_s, Value::Real(f_s));
        }
        b.cache = Derived::default();
        let t = a.time();
        a.do_step(t, 1e-4, &log).unwrap();
        b.do_step(t, 1e-4, &log).unwrap();
    }
    assert_eq!(a.vars, b.vars);
    assert!(a.vars.x.iter().any(|x| *x != 0.0));
}

/// The record's `switches` is the physics' `Formulated::switches`.
#[test]
fn the_record_switches_where_the_physics_does() {
    for (formulation, waveform) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        let m = model(formulation, waveform);
        let physics = m.vars.formulated().switches(&m.vars.params());
        assert_eq!(m.vars.switches(), physics, "{formulation}, {waveform}");
        assert_eq!(physics, (formulation, waveform) == (1, 1));
    }
}

/// The kept stator (`Cache::params`) follows a parameter and k_drift set
/// between steps, and stays through the other inputs: each step and
/// output equal to an instance that rebuilds its whole cache every time.
#[test]
fn the_kept_stator_follows_parameters_and_k_drift() {
    let log = Logger::disabled();
    for formulation in [1, 2] {
        let (mut a, mut b) = (model(formulation, 2), model(formulation, 2));
        for n in 0..12 {
            let sets = match n % 4 {
                0 => (Var::k_drift, 0.004 * f64::from(n)),
                1 => (Var::k1, 2.0e8 * (1.0 + 0.01 * f64::from(n))),
                2 => (Var::F_d1, 40.0 + f64::from(n)),
                _ => (Var::f_s, 44.5e3 + f64::from(n)),
            };
            for m in [&mut a, &mut b] {
                m.set(sets.0, Value::Real(sets.1));
            }
            b.cache = Derived::default();
            let t = a.time();
            a.do_step(t, 2e-5, &log).unwrap();
            b.do_step(t, 2e-5, &log).unwrap();
            b.cache.0.params = None;
            assert_eq!(real(&mut a, Var::E), real(&mut b, Var::E), "step {n}");
        }
        assert_eq!(a.vars, b.vars);
        assert_eq!(a.cache.0.params, Some(a.vars.params()));
    }
}

#[test]
fn the_limits_at_the_defaults() {
    let mut m = UsmStator::from_start_values();
    let h = m.explicit_step_limit().unwrap();
    println!("USMStator forward Euler limit, instantaneous: {h:e} s");
    // the lower of the two coupled resonances, -876 +- 264 470i 1/s
    // (42.1 kHz; the upper, -1 560 +- 290 337i, allows 3.7e-8 s)
    assert!((2.50e-8..2.51e-8).contains(&h), "{h:e}");
    m.set(Var::formulation, Value::Integer(2));
    let h = m.explicit_step_limit().unwrap();
    println!("USMStator forward Euler limit, envelope: {h:e} s");
    // the envelope's pair -821 +- 17 684i 1/s (the lower resonance seen
    // from the carrier, 2.8 kHz away): 2 * 821 / |lambda|^2
    assert!((5.23e-6..5.25e-6).contains(&h), "{h:e}");
}
