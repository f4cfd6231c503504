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
        let exc = i.model().vars.sinusoidal();
        let want = steady_state(&i.model().vars.contact, &exc, 400.0, Operating::Torque(0.5))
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
        let ws = i.model().vars.sinusoidal().omega_s();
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
        let exc = i.model().vars.sinusoidal();
        let want = steady_state(&i.model().vars.contact, &exc, 400.0, Operating::Torque(1.0))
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
        // A drift that adds up past the rounding (1e-9 relative) releases it.
        assert_eq!(
            i.set(&[Var::w1_hat.vr()], &[Value::Real(w * (1.0 + 1e-9))]),
            Ok(())
        );
        assert_eq!(i.do_step(0.041, 1e-3), Ok(()));
        assert!(
            i.model().solver.stats().steps > steps,
            "a real change must be integrated"
        );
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
}
