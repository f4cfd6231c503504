//! Unit tests of the USMContact model inside the generic shell's instance.
use fmi2_shell::{Failure, Instance, Interface, Logger, Mode, Value};

use super::vars::{state, Var, DEFAULT_TOLERANCE};
use super::UsmContact;

type Inst = Instance<UsmContact>;

mod instance {
    use super::*;

    fn instance() -> Inst {
        Inst::new(Interface::CoSimulation, Logger::disabled())
    }

    #[test]
    fn serialised_state_round_trips() {
        let i = instance();
        let bytes = Inst::serialize(&i.snapshot()).unwrap_or_default();
        assert_eq!(Inst::deserialize(&bytes), Ok(i.snapshot()));
    }

    /// The generated record writes the fields the hand-written `Variables`
    /// wrote, in its order (the carrier anchor flattened where it stood):
    /// a state serialised before the record was generated is the same
    /// text, and reads back.
    #[test]
    fn the_variables_serialise_as_they_always_did() {
        let i = instance();
        let json = String::from_utf8(Inst::serialize(&i.snapshot()).unwrap_or_default())
            .unwrap_or_default();
        let vars = json.find("\"vars\":{").expect("vars");
        let fields = [
            "params",
            "inputs",
            "rates",
            "anchor",
            "anchor_stale",
            "start_x",
            "x",
            "time",
            "energy",
            "solver",
        ];
        let at: Vec<usize> = fields
            .iter()
            .map(|f| vars + json[vars..].find(&format!("\"{f}\":")).expect(f))
            .collect();
        assert!(
            at.windows(2).all(|w| w[0] < w[1]),
            "{fields:?} at {at:?}: {json}"
        );
    }

    #[test]
    fn deserialising_refuses_garbage_and_impossible_values() {
        let i = instance();
        let json = String::from_utf8(Inst::serialize(&i.snapshot()).unwrap_or_default())
            .unwrap_or_default();
        assert!(json.contains("\"m_r\":0.1"), "{json}");
        // The checksum recomputed after an edit, so that the invariant
        // checks, not the CRC, must refuse it.
        let reframe = |t: String| {
            let (_, payload) = t.split_once('\n').unwrap_or_default();
            let crc = fmi2_shell::instance::crc32(payload.as_bytes());
            format!("fmi2_shell FMU state crc32={crc:08x}\n{payload}")
        };
        for bad in [
            reframe(json.replace("\"m_r\":0.1", "\"m_r\":-0.1")),
            reframe(json.replace("\"version\":3", "\"version\":4")),
            json.replace("\"m_r\":0.1", "\"m_r\":0.2"),
            json[..json.len() / 2].to_string(),
            "\u{0}\u{ff}garbage".into(),
            String::new(),
        ] {
            assert!(
                matches!(Inst::deserialize(bad.as_bytes()), Err(Failure::Error(_))),
                "accepted {bad:.80}"
            );
        }
    }

    #[test]
    fn input_derivatives_and_the_phase_anchor_are_part_of_the_state() {
        use fmi2_shell::Model;
        let mut i = instance();
        i.model_mut().set_input_derivative(Var::f_s, 1, -2e6);
        i.model_mut().set_input_derivative(Var::w1, 2, 3.0);
        let bytes = Inst::serialize(&i.snapshot()).unwrap_or_default();
        let back = Inst::deserialize(&bytes);
        assert_eq!(back, Ok(i.snapshot()));
        let json = String::from_utf8(bytes).unwrap_or_default();
        let bad = json.replace("\"active\":true", "\"active\":false");
        assert_ne!(bad, json);
        // The checksum recomputed, so that the invariant check must refuse it.
        let (_, payload) = bad.split_once('\n').unwrap_or_default();
        let crc = fmi2_shell::instance::crc32(payload.as_bytes());
        let bad = format!("fmi2_shell FMU state crc32={crc:08x}\n{payload}");
        assert!(
            matches!(Inst::deserialize(bad.as_bytes()), Err(Failure::Error(m)) if m.contains("flag"))
        );
    }

    #[test]
    fn a_refused_set_changes_nothing() {
        let mut i = instance();
        let before = i.snapshot();
        // F_N valid, n impossible: neither may be applied.
        let r = i.set(
            &[Var::F_N.vr(), Var::n.vr()],
            &[Value::Real(300.0), Value::Real(0.5)],
        );
        assert!(matches!(r, Err(Failure::Error(m)) if m.contains("n = 0.5")));
        assert_eq!(i.snapshot(), before);
    }

    #[test]
    fn fixed_parameters_are_frozen_after_initialisation() {
        let mut i = instance();
        assert_eq!(i.set(&[Var::mu.vr()], &[Value::Real(0.2)]), Ok(()));
        i.enter_initialization_mode().unwrap_or_default();
        i.exit_initialization_mode().unwrap_or_default();
        assert_eq!(i.mode(), Mode::StepComplete);
        assert!(
            matches!(i.set(&[Var::mu.vr()], &[Value::Real(0.3)]), Err(Failure::Error(m)) if m.contains("mu is a fixed parameter"))
        );
        assert_eq!(i.set(&[Var::M_L.vr()], &[Value::Real(0.3)]), Ok(()));
    }
}

mod steady_hold {
    use super::*;
    use crate::physics::steady::{steady_state, Operating};

    /// Co-Simulation in period-averaged mode at φm = −60°, M_L = 0.5 N·m,
    /// 1 ms steps for `ms` ms.
    fn run(ms: u32) -> Inst {
        let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
        let set = [
            (Var::contact_mode, Value::Integer(2)),
            (Var::phi_m, Value::Real(-60f64.to_radians())),
            (Var::M_L, Value::Real(0.5)),
        ];
        for (v, x) in set {
            assert_eq!(i.set(&[v.vr()], &[x]), Ok(()));
        }
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(i.exit_initialization_mode(), Ok(()));
        for k in 0..ms {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        i
    }

    #[test]
    fn a_steady_state_is_held_where_the_core_puts_it() {
        let mut i = run(40);
        assert!(
            i.model().steady_under.is_some(),
            "no steady state found in 40 ms"
        );
        let exc = i.model().vars.inputs.sinusoidal();
        let want = steady_state(
            &i.model().vars.params.contact(),
            &exc,
            400.0,
            Operating::Torque(0.5),
        )
        .map(|s| s.omega_r)
        .unwrap_or(f64::NAN);
        let got = i.model().vars.x[state::omega_R];
        // The hold may leave the state 1e-3 tolerance off the equilibrium;
        // the steady solver is good to about 1e-8.
        assert!(
            (got - want).abs() <= 2.0 * DEFAULT_TOLERANCE * want.abs(),
            "omega_R {got} vs steady {want}"
        );
        // Held: further steps take no solver step and leave the state.
        // The carrier phase θ goes on turning (θ = ω_s t, f_s held).
        let (x, steps) = (
            i.model().vars.rotor_states(),
            i.model().solver.stats().steps,
        );
        assert_eq!(i.do_step(0.04, 1e-3), Ok(()));
        assert_eq!(
            (
                i.model().vars.rotor_states(),
                i.model().solver.stats().steps
            ),
            (x, steps)
        );
        assert_eq!(i.model().vars.time, 0.041);
        let ws = i.model().vars.inputs.sinusoidal().omega_s();
        assert_eq!(i.model().vars.x[state::theta], ws * 0.041);
    }

    #[test]
    fn a_changed_input_releases_the_hold() {
        let mut i = run(40);
        let omega_before = i.model().vars.x[state::omega_R];
        assert_eq!(i.set(&[Var::M_L.vr()], &[Value::Real(1.0)]), Ok(()));
        for k in 40..80 {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        let exc = i.model().vars.inputs.sinusoidal();
        let want = steady_state(
            &i.model().vars.params.contact(),
            &exc,
            400.0,
            Operating::Torque(1.0),
        )
        .map(|s| s.omega_r)
        .unwrap_or(f64::NAN);
        let got = i.model().vars.x[state::omega_R];
        assert!(
            got < omega_before - 0.1,
            "the heavier load did not slow the rotor: {got} vs {omega_before}"
        );
        assert!(
            (got - want).abs() <= 2.0 * DEFAULT_TOLERANCE * want.abs(),
            "omega_R {got} vs steady {want}"
        );
    }

    #[test]
    fn a_last_bit_change_keeps_the_hold_and_a_drift_releases_it() {
        let mut i = run(40);
        assert!(i.model().steady_under.is_some());
        let held_out = outputs(&mut i);
        let (x, steps) = (
            i.model().vars.rotor_states(),
            i.model().solver.stats().steps,
        );
        // One unit in the last place of w1_hat, as another FMU's output
        // changes in steady state: still held, no solver step.
        let w = i.model().vars.inputs.w1_hat;
        let bumped = f64::from_bits(w.to_bits() + 1);
        assert_eq!(i.set(&[Var::w1_hat.vr()], &[Value::Real(bumped)]), Ok(()));
        assert_eq!(i.do_step(0.04, 1e-3), Ok(()));
        let now = (
            i.model().vars.rotor_states(),
            i.model().solver.stats().steps,
        );
        assert_eq!(now, (x, steps));
        // and the outputs are those of the held inputs, bit for bit: a
        // master's last-bit noise does not come back from the contact.
        assert_eq!(outputs(&mut i), held_out);
        // A drift that adds up past the rounding (1e-9 relative) releases it.
        assert_eq!(
            i.set(&[Var::w1_hat.vr()], &[Value::Real(w * (1.0 + 1e-9))]),
            Ok(())
        );
        assert_ne!(
            outputs(&mut i),
            held_out,
            "the outputs follow a real change"
        );
        assert_eq!(i.do_step(0.041, 1e-3), Ok(()));
        assert!(
            i.model().solver.stats().steps > steps,
            "a real change must be integrated"
        );
    }

    /// At a held steady state the outputs take their period average from the
    /// memo of the last one: step after step they equal, bit for bit, a
    /// fresh evaluation at the held inputs.
    #[test]
    fn the_outputs_memo_is_derived_data() {
        let mut i = run(40);
        let held = i.model().steady_under.expect("held after 40 ms");
        for k in 0..3 {
            let got = outputs(&mut i);
            let mut v = i.model().vars.clone();
            v.inputs = held;
            let e = v.evaluate().unwrap();
            let want: Vec<Value> = OUTPUTS.iter().map(|o| v.get(*o, &e)).collect();
            assert_eq!(got, want, "step {k}");
            assert_eq!(i.do_step(0.04 + f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
    }

    /// The envelope of the modal forces (what a stator reads) and the torque.
    const OUTPUTS: [Var; 5] = [
        Var::F_d1_sin,
        Var::F_d1_cos,
        Var::F_d2_sin,
        Var::F_d2_cos,
        Var::M_R,
    ];

    /// [`OUTPUTS`] as the shell reads them.
    fn outputs(i: &mut Inst) -> Vec<Value> {
        use fmi2_shell::Model;
        OUTPUTS
            .into_iter()
            .map(|v| i.model_mut().get(v).unwrap())
            .collect()
    }

    #[test]
    fn a_rippling_right_hand_side_is_never_held() {
        let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
        assert_eq!(
            i.set(&[Var::phi_m.vr()], &[Value::Real(-60f64.to_radians())]),
            Ok(())
        );
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(i.exit_initialization_mode(), Ok(()));
        for k in 0..10 {
            assert_eq!(i.do_step(f64::from(k) * 1e-3, 1e-3), Ok(()));
        }
        assert!(i.model().steady_under.is_none());
    }
}

mod values {
    use super::*;

    /// Sets one variable through the shell's checks.
    fn set(i: &mut Inst, v: Var, x: Value) -> Result<(), Failure> {
        i.set(&[v.vr()], &[x])
    }

    #[test]
    fn impossible_values_are_refused_not_clamped() {
        let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
        let before = i.snapshot();
        let bad = [
            (Var::n, Value::Real(0.5)),
            (Var::a, Value::Real(0.0)),
            (Var::mu, Value::Real(-0.1)),
            (Var::F_N, Value::Real(-1.0)),
            (Var::F_N, Value::Real(f64::NAN)),
            (Var::M_L, Value::Real(f64::INFINITY)),
            (Var::excitation, Value::Integer(3)),
            (Var::M_R, Value::Real(1.0)),
            (Var::F_N, Value::Integer(1)),
        ];
        for (v, x) in bad {
            assert!(set(&mut i, v, x).is_err(), "{v:?} = {x:?} accepted");
        }
        assert_eq!(i.snapshot(), before);
        assert_eq!(set(&mut i, Var::F_N, Value::Real(300.0)), Ok(()));
        assert_eq!(i.model().vars.inputs.f_n, 300.0);
    }

    /// The period average needs the carrier (build.rs, `vars::RULES`): an
    /// importer may pass through the combination while it sets one
    /// parameter after the other, so it is refused at exit from
    /// initialisation (by the shell, in its standard message), and in a
    /// restored state from then on, not before.
    #[test]
    fn the_period_average_without_a_carrier_is_refused_where_the_rule_holds() {
        use fmi2_shell::Experiment;
        let words = "contact_mode = 2 (period_averaged) needs excitation = 1 (sinusoidal): there is no carrier period to average over with modal inputs";
        let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
        assert_eq!(set(&mut i, Var::contact_mode, Value::Integer(2)), Ok(()));
        assert_eq!(set(&mut i, Var::excitation, Value::Integer(2)), Ok(()));
        let passing_through = i.snapshot();
        assert_eq!(i.restore(&passing_through), Ok(()));
        let exp = Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        };
        assert_eq!(i.setup_experiment(exp), Ok(()));
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(
            i.exit_initialization_mode(),
            Err(Failure::Error(words.into()))
        );
        // a state after initialisation with the combination forged in
        let mut j = Inst::new(Interface::CoSimulation, Logger::disabled());
        assert_eq!(j.setup_experiment(exp), Ok(()));
        assert_eq!(j.enter_initialization_mode(), Ok(()));
        assert_eq!(j.exit_initialization_mode(), Ok(()));
        let mut forged = j.snapshot();
        forged.model.vars.params.contact_mode = super::super::ContactMode::PeriodAveraged;
        forged.model.vars.params.excitation = super::super::Excitation::ModalInputs;
        match j.restore(&forged) {
            Err(Failure::Error(m)) => assert!(m.contains(words), "{m}"),
            other => panic!("restored: {other:?}"),
        }
    }
    /// The compliant layer needs the carrier too (build.rs, `vars::RULES`):
    /// the same standard message, from the shell at exit from
    /// initialisation and in a restored state from then on; the law's own
    /// check (`law.rs`) refuses an evaluation with it already in
    /// Initialization Mode, where the shell does not check the rules yet.
    #[test]
    fn the_compliant_layer_without_a_carrier_is_refused_where_the_rule_holds() {
        use fmi2_shell::Experiment;
        let words = "contact_law = 2 (compliant) needs excitation = 1 (sinusoidal): the layer's deflection depends on the contact's history over the carrier period, which the modal inputs of excitation = 2 do not give; use contact_law = 1 with a stator model";
        let mut i = Inst::new(Interface::ModelExchange, Logger::disabled());
        assert_eq!(set(&mut i, Var::contact_law, Value::Integer(2)), Ok(()));
        assert_eq!(set(&mut i, Var::excitation, Value::Integer(2)), Ok(()));
        let passing_through = i.snapshot();
        assert_eq!(i.restore(&passing_through), Ok(()));
        let exp = Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        };
        assert_eq!(i.setup_experiment(exp), Ok(()));
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(
            fmi2_shell::Model::get(i.model_mut(), Var::M_R),
            Err(words.to_string()),
            "an evaluation in Initialization Mode"
        );
        assert_eq!(
            i.exit_initialization_mode(),
            Err(Failure::Error(words.into()))
        );
        let mut j = Inst::new(Interface::ModelExchange, Logger::disabled());
        assert_eq!(j.setup_experiment(exp), Ok(()));
        assert_eq!(j.enter_initialization_mode(), Ok(()));
        assert_eq!(j.exit_initialization_mode(), Ok(()));
        let mut forged = j.snapshot();
        forged.model.vars.params.contact_law = super::super::ContactLaw::Compliant;
        forged.model.vars.params.excitation = super::super::Excitation::ModalInputs;
        match j.restore(&forged) {
            Err(Failure::Error(m)) => assert!(m.contains(words), "{m}"),
            other => panic!("restored: {other:?}"),
        }
    }
}

/// The Co-Simulation right-hand side's closed-form Jacobian against fourth-order
/// differences of its own f: ∂f/∂x, and ∂f/∂t along the carrier phase law
/// and the input derivatives (f_s, the amplitudes, φm, F_N, M_L, the modal
/// inputs all moving).
mod rhs_jacobian {
    use super::super::variables::{Excitation, Variables};
    use super::super::vars::input;
    use super::*;
    use crate::solver::Rhs;

    fn fd4(f: &mut impl FnMut(f64) -> [f64; 3], h: f64) -> [f64; 3] {
        let (p1, m1, p2, m2) = (f(h), f(-h), f(2.0 * h), f(-2.0 * h));
        std::array::from_fn(|i| (8.0 * (p1[i] - m1[i]) - (p2[i] - m2[i])) / (12.0 * h))
    }

    fn check(v: &Variables, t: f64, x: [f64; 3], case: &str) {
        let law = v.phase_law();
        let mut r = v.course(law);
        let j = r
            .jacobian(t, &x)
            .unwrap_or_else(|| panic!("{case}: no Jacobian"));
        let steps = [1e-11, 1e-5, 1e-5];
        // Row scales: the largest change of f_i over any column's step.
        let mut cols = Vec::new();
        for (c, h) in steps.into_iter().enumerate() {
            let fd = fd4(
                &mut |d| {
                    let mut y = x;
                    y[c] += d;
                    r.f(t, &y)
                },
                h,
            );
            cols.push((h, fd, std::array::from_fn::<f64, 3, _>(|i| j.dfdx[i][c])));
        }
        let ht = 1e-9;
        let fd_t = fd4(&mut |d| r.f(t + d, &x), ht);
        cols.push((ht, fd_t, j.dfdt));
        for i in 0..3 {
            let scale = cols
                .iter()
                .map(|(h, fd, _)| (fd[i] * h).abs())
                .fold(0.0, f64::max);
            for (k, (h, fd, ex)) in cols.iter().enumerate() {
                assert!(
                    ((ex[i] - fd[i]) * h).abs() <= 1e-6 * scale,
                    "{case}: row {i} column {k}: exact {:e}, differences {:e}",
                    ex[i],
                    fd[i]
                );
            }
        }
    }

    fn rated() -> Variables {
        let mut v = Variables::from_start_values();
        v.inputs.phi_m = (-60.0f64).to_radians();
        v.inputs.m_l = 0.5;
        v.x[state::w_R] = v.initial_state().map(|x| x[0]).unwrap_or(0.0);
        v.x[state::omega_R] = 2.5;
        v
    }

    #[test]
    fn sinusoidal_with_held_inputs() {
        let v = rated();
        for t in [0.0, 3.3e-6, 1e-3, 2.0] {
            check(&v, t, v.rotor_states(), &format!("held, t = {t}"));
        }
    }

    #[test]
    fn sinusoidal_with_every_input_moving() {
        let mut v = rated();
        let t0 = 1e-3;
        v.time = t0;
        for (k, d) in [
            (input::F_N, [2e4, -1e6]),
            (input::M_L, [3.0, 10.0]),
            (input::w1_hat, [1e-4, 0.0]),
            (input::w2_hat, [-2e-4, 1e-2]),
            (input::phi_m, [50.0, 0.0]),
            (input::f_s, [-2e6, 1e8]),
        ] {
            v.rates.set(k, 1, d[0], t0);
            v.rates.set(k, 2, d[1], t0);
        }
        for t in [t0, t0 + 7e-6, t0 + 1e-4] {
            check(&v, t, v.rotor_states(), &format!("moving, t = {t}"));
        }
    }

    #[test]
    fn modal_inputs_moving() {
        let mut v = rated();
        v.params.excitation = Excitation::ModalInputs;
        v.inputs.w1 = 0.4e-6;
        v.inputs.w2 = 0.7e-6;
        v.inputs.w1_dot = 0.2;
        v.inputs.w2_dot = -0.1;
        for (k, d) in [
            (input::w1, 0.2),
            (input::w2, -0.1),
            (input::w1_dot, -1e4),
            (input::w2_dot, 2e4),
            (input::F_N, 1e3),
        ] {
            v.rates.set(k, 1, d, 0.0);
        }
        check(&v, 1e-6, v.rotor_states(), "modal inputs");
    }
}

/// The resolved ripple under the periodic step controller: ω_R after a
/// non-ideal start-up (F_N = 400 N, M_L = 0.5 N·m, 1 ms steps) within the
/// tolerance of a 1e-8 reference, at φm = −45° (full contact during part
/// of the period), −60°, −75°, −85° and −89° (nearly ideal), and fewer
/// than 5 % of the steps rejected (the plain controller, following the
/// periodic error estimate, rejects 30–43 % from −45° to −85°).
mod resolved_ripple {
    use super::*;
    use fmi2_shell::Experiment;

    /// `n` communication steps of `h` s.
    fn run(phi_deg: f64, tol: f64, h: f64, n: u32) -> Inst {
        let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
        for (v, x) in [
            (Var::phi_m, phi_deg.to_radians()),
            (Var::F_N, 400.0),
            (Var::M_L, 0.5),
        ] {
            assert_eq!(i.set(&[v.vr()], &[Value::Real(x)]), Ok(()));
        }
        let exp = Experiment {
            tolerance: Some(tol),
            start_time: 0.0,
            stop_time: None,
        };
        assert_eq!(i.setup_experiment(exp), Ok(()));
        assert_eq!(i.enter_initialization_mode(), Ok(()));
        assert_eq!(i.exit_initialization_mode(), Ok(()));
        for k in 0..n {
            assert_eq!(i.do_step(f64::from(k) * h, h), Ok(()));
        }
        i
    }

    #[test]
    fn omega_r_within_the_tolerance_of_a_tight_reference() {
        for phi in [-45.0, -60.0, -75.0, -85.0, -89.0] {
            // The tight reference in 0.1 ms steps: a 1 ms step at 1e-8 would
            // spend more than one doStep's work budget.
            let reference = run(phi, 1e-8, 1e-4, 50).model().vars.x[state::omega_R];
            let i = run(phi, 1e-4, 1e-3, 5);
            let m = i.model();
            let om = m.vars.x[state::omega_R];
            let tol = m.solver.atol()[state::omega_R] + m.solver.rtol() * reference.abs();
            assert!(
                (om - reference).abs() <= tol,
                "phi_m {phi}: omega_R {om} vs reference {reference} ({:.2} tolerances)",
                (om - reference).abs() / tol
            );
            let s = m.solver.stats();
            println!(
                "phi_m {phi}: omega_R {om} vs {reference}: {:.3} tol, {s:?}",
                (om - reference).abs() / tol
            );
            assert!(
                s.rejected * 20 < s.steps,
                "phi_m {phi}: {} rejections in {} steps",
                s.rejected,
                s.steps
            );
        }
    }
}

/// The generated parameter and input structs as the variables hold them.
mod variables {
    use super::super::variables::*;
    use super::super::vars::Var;
    use crate::physics::{ContactParams, RotorParams};
    use fmi2_shell::Value;
    use fmi2_shell::{Causality, Initial, VarType};

    #[test]
    fn start_values_are_the_papers() {
        let m = Variables::from_start_values();
        assert_eq!(m.params.contact(), ContactParams::TABLE_I);
        assert_eq!(m.params.rotor(), RotorParams::DEFAULT);
        assert_eq!(m.inputs.f_s, 45e3);
        assert_eq!(m.inputs.f_n, 400.0);
        assert_eq!(m.params.excitation, Excitation::Sinusoidal);
    }

    #[test]
    fn every_variable_reads_back_what_was_set() {
        let mut m = Variables::from_start_values();
        let e = Evaluated::default();
        for v in Var::ALL {
            let info = v.info();
            let settable_state = info.is_state && info.initial != Initial::Calculated;
            if matches!(info.causality, Causality::Parameter | Causality::Input) || settable_state {
                let value = match (info.ty, m.get(v, &e)) {
                    (VarType::Real, Value::Real(x)) => Value::Real(x * 1.5 + 1.0),
                    (_, other) => other,
                };
                m.set(v, value);
                assert_eq!(m.get(v, &e), value, "{}", info.name);
            }
        }
    }

    #[test]
    fn setting_an_input_drops_its_derivatives_and_a_state_start_resets_the_states() {
        use super::super::vars::{input, state};
        use fmi2_shell::Model;
        // through the model: the record's set, then its own after_set
        let mut model = super::super::UsmContact::from_start_values();
        let m = &mut model.vars;
        m.rates.set(input::f_s, 1, 2.0, 0.0);
        m.rates.set(input::F_N, 1, 3.0, 0.0);
        model.set(Var::f_s, Value::Real(40e3));
        let m = &mut model.vars;
        assert_eq!(
            m.rates.d[input::f_s],
            [0.0; 2],
            "f_s set: its derivatives dropped"
        );
        assert_eq!(m.rates.d[input::F_N], [3.0, 0.0], "F_N's kept");
        assert!(m.anchor_stale, "a new f_s re-anchors the phase");
        m.anchor_stale = false;
        model.set(Var::F_N, Value::Real(300.0));
        let m = &mut model.vars;
        assert!(!m.anchor_stale, "only f_s moves the phase law");
        m.x[state::omega_R] = 5.0;
        model.set(Var::w_R, Value::Real(-1e-7));
        let m = &model.vars;
        assert_eq!(m.start_x[state::w_R], -1e-7);
        assert_eq!(m.x, m.start_x, "a state's start resets the states");
    }
}

mod stability {
    use fmi2_shell::{Experiment, Logger, Model};

    use super::UsmContact;

    #[test]
    fn the_limit_at_the_defaults_is_d_z_over_the_contact_stiffness() {
        let mut m = UsmContact::from_start_values();
        let exp = Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        };
        m.enter_initialization(&exp).unwrap();
        m.exit_initialization(&exp, &Logger::disabled()).unwrap();
        let h = m.explicit_step_limit().unwrap();
        println!("USMContact forward Euler limit at the defaults: {h:e} s");
        // d_Z / k_c of tests/python/test_euler_stability.py: 4.65 us; the
        // friction's coupling to omega_R moves it little
        assert!((4.6e-6..4.7e-6).contains(&h), "{h:e}");
    }
}
