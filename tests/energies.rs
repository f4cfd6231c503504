//! The integrated energies E_n, E_t, E_m, E_load of Co-Simulation (the
//! solver's quadrature components, and the held powers times the step in a
//! held steady state) against closed forms and the rotor's own ledger
//! (10): E_m − E_load = Δ(½ J ω_R²).
use fmi2_shell::{Experiment, Instance, Interface, Logger, Value};
use std::f64::consts::PI;
use usm_contact::model::vars::Var;
use usm_contact::model::UsmContact;

type Inst = Instance<UsmContact>;

const ENERGIES: [Var; 4] = [Var::E_n, Var::E_t, Var::E_m, Var::E_load];

fn start(interface: Interface, tol: f64, values: &[(Var, f64)]) -> Inst {
    let mut i = Inst::new(interface, Logger::disabled());
    let exp = Experiment {
        tolerance: Some(tol),
        start_time: 0.0,
        stop_time: None,
    };
    assert_eq!(i.setup_experiment(exp), Ok(()));
    for &(v, x) in values {
        let value = match v {
            Var::contact_mode => Value::Integer(x as i32),
            Var::integrate_energies => Value::Boolean(x != 0.0),
            _ => Value::Real(x),
        };
        assert_eq!(i.set(&[v.vr()], &[value]), Ok(()), "{}", v.info().name);
    }
    assert_eq!(i.enter_initialization_mode(), Ok(()));
    assert_eq!(i.exit_initialization_mode(), Ok(()));
    i
}

fn get(i: &mut Inst, v: Var) -> f64 {
    let mut out = [0.0];
    let r = i.get(&[v.vr()], &mut out, |_, value| Ok(value.as_f64()));
    assert_eq!(r, Ok(()), "{}", v.info().name);
    out[0]
}

fn energies(i: &mut Inst) -> [f64; 4] {
    ENERGIES.map(|v| get(i, v))
}

/// `n` steps of `h` from `t0`; returns the end time.
fn steps(i: &mut Inst, t0: f64, h: f64, n: u32) -> f64 {
    for k in 0..n {
        assert_eq!(i.do_step(t0 + f64::from(k) * h, h), Ok(()));
    }
    t0 + f64::from(n) * h
}

/// Ideal wave in its held steady state: the energies grow at the held
/// powers, E_t at p_t, E_m at M_R ω_R = M_L ω_R (E_load's rate), E_n at
/// p_n ≈ 0 (constant w_R: the layer's stored energy does not change). Held
/// twice, at M_L = 0.3 and then at 0.5: the second hold must grow at its own
/// powers, not at those remembered from the first.
#[test]
fn ideal_wave_steady_state_energies_grow_at_the_powers() {
    let mut i = start(
        Interface::CoSimulation,
        1e-6,
        &[(Var::phi_m, -PI / 2.0), (Var::M_L, 0.3)],
    );
    let t = steps(&mut i, 0.0, 1e-3, 300);
    assert!(i.model().steady_under.is_some(), "no steady state by {t} s");
    let first = (get(&mut i, Var::p_t), get(&mut i, Var::omega_R));
    let t = steps(&mut i, t, 1e-3, 50);
    assert_eq!(i.set(&[Var::M_L.vr()], &[Value::Real(0.5)]), Ok(()));
    let t = steps(&mut i, t, 1e-3, 300);
    assert!(i.model().steady_under.is_some(), "no steady state by {t} s");
    let e0 = energies(&mut i);
    let (p_t, p_n) = (get(&mut i, Var::p_t), get(&mut i, Var::p_n));
    let (m_r, om) = (get(&mut i, Var::M_R), get(&mut i, Var::omega_R));
    let dt = steps(&mut i, t, 1e-3, 200) - t;
    let e1 = energies(&mut i);
    let rate = |k: usize| (e1[k] - e0[k]) / dt;
    let want = [p_n, p_t, m_r * om, 0.5 * om];
    for k in 1..4 {
        assert!(
            (rate(k) - want[k]).abs() <= 1e-9 * want[k].abs(),
            "{}: rate {} vs power {}",
            ENERGIES[k].info().name,
            rate(k),
            want[k]
        );
    }
    assert!((m_r - 0.5).abs() < 1e-6, "M_R = {m_r} at steady state");
    assert!(p_n.abs() <= 1e-9 * p_t, "p_n = {p_n}, p_t = {p_t}");
    assert!((rate(0) - p_n).abs() <= 1e-9 * p_t);
    // a load of 0.5 N·m slows the rotor: other powers than the first hold's
    assert!(
        om < first.1 && (p_t - first.0).abs() > 1e-3 * p_t,
        "{first:?}: {p_t}, {om}"
    );
    // Friction only dissipates, over the whole run too.
    assert!(e1[1] > e1[2] && e1[2] > 0.0, "{e1:?}");
}

/// A start-up: its name, the tolerance and the values set.
type Case = (&'static str, f64, Vec<(Var, f64)>);

/// Over a start-up from rest, E_m − E_load = ½ J ω_R(t)² (the rotor's ledger
/// (10)), to the solver's tolerance; E_t − E_m (friction) ≥ 0.
#[test]
fn rotor_ledger_closes_over_a_start_up() {
    let cases: [Case; 4] = [
        (
            "ideal",
            1e-6,
            vec![(Var::phi_m, -PI / 2.0), (Var::M_L, 0.3)],
        ),
        (
            "ideal tight",
            1e-9,
            vec![(Var::phi_m, -PI / 2.0), (Var::M_L, 0.3)],
        ),
        (
            "non-ideal, resolved",
            1e-6,
            vec![(Var::phi_m, -PI / 3.0), (Var::F_N, 400.0), (Var::M_L, 0.5)],
        ),
        (
            "non-ideal, averaged",
            1e-6,
            vec![
                (Var::phi_m, -PI / 3.0),
                (Var::contact_mode, 2.0),
                (Var::M_L, 0.5),
            ],
        ),
    ];
    for (case, tol, values) in cases {
        let mut i = start(Interface::CoSimulation, tol, &values);
        let j = get(&mut i, Var::J);
        let om0 = get(&mut i, Var::omega_R);
        assert_eq!(energies(&mut i), [0.0; 4], "{case}");
        steps(&mut i, 0.0, 1e-3, 10);
        let e = energies(&mut i);
        let om = get(&mut i, Var::omega_R);
        let kinetic = 0.5 * j * (om * om - om0 * om0);
        let residual = e[2] - e[3] - kinetic;
        println!(
            "{case}: E = {e:?}, ½JΔω² = {kinetic:e}, residual {:e} of E_m",
            residual / e[2]
        );
        assert!(kinetic > 0.0, "{case}: the rotor did not start");
        assert!(
            residual.abs() <= 10.0 * tol * e[2],
            "{case}: E_m − E_load = {:e}, ½ J Δω_R² = {kinetic:e}",
            e[2] - e[3]
        );
        assert!(e[1] - e[2] > 0.0, "{case}: friction {:e}", e[1] - e[2]);
    }
}

/// The energies are part of the FMU state: a restored copy continues bit
/// for bit; Model Exchange does not integrate them.
#[test]
fn energies_are_restored_with_the_fmu_state_and_zero_in_model_exchange() {
    let values = [(Var::phi_m, -PI / 3.0), (Var::F_N, 400.0), (Var::M_L, 0.5)];
    let mut a = start(Interface::CoSimulation, 1e-6, &values);
    let t = steps(&mut a, 0.0, 1e-3, 2);
    let bytes = Inst::serialize(&a.snapshot()).unwrap_or_default();
    let snap = Inst::deserialize(&bytes).unwrap_or_else(|e| panic!("{e:?}"));
    let mut b = Inst::new(Interface::CoSimulation, Logger::disabled());
    assert_eq!(b.restore(&snap), Ok(()));
    assert_eq!(energies(&mut a), energies(&mut b));
    assert!(energies(&mut a)[1] > 0.0);
    steps(&mut a, t, 1e-3, 2);
    steps(&mut b, t, 1e-3, 2);
    assert_eq!(
        energies(&mut a).map(f64::to_bits),
        energies(&mut b).map(f64::to_bits)
    );
    let mut me = start(Interface::ModelExchange, 1e-6, &values);
    assert_eq!(energies(&mut me), [0.0; 4]);
}

/// integrate_energies = false: the same states bit for bit (the quadrature
/// rides outside the error control), the energies stay at 0 through the
/// start-up and the held steady state; true (the default) integrates them.
#[test]
fn integrate_energies_false_leaves_them_at_zero_and_the_states_unchanged() {
    for mode in [1.0, 2.0] {
        let case = [
            (Var::phi_m, -PI / 3.0),
            (Var::M_L, 0.5),
            (Var::contact_mode, mode),
        ];
        let mut off = case.to_vec();
        off.push((Var::integrate_energies, 0.0));
        let mut on = start(Interface::CoSimulation, 1e-4, &case);
        let mut without = start(Interface::CoSimulation, 1e-4, &off);
        let t = steps(&mut on, 0.0, 1e-3, 30);
        steps(&mut without, 0.0, 1e-3, 30);
        assert_eq!(energies(&mut without), [0.0; 4], "contact_mode {mode}");
        assert!(
            energies(&mut on)[1] > 0.0,
            "contact_mode {mode}: E_t not integrated"
        );
        for v in [Var::w_R, Var::w_R_dot, Var::omega_R] {
            assert_eq!(
                get(&mut on, v),
                get(&mut without, v),
                "{} at {t}",
                v.info().name
            );
        }
    }
}
