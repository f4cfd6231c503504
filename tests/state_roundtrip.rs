//! FMU states through the shell's own set and (de)serialise paths, on the
//! model itself (no C ABI): a serialised and deserialised state continues
//! bit for bit as the state restored in memory does, over many Co-Simulation
//! cases (steady holds and energies on); and forged states — payloads edited
//! and re-checksummed, or snapshots built by hand for fmi2SetFMUstate's path
//! — are refused by the one semantic validation with a message naming the
//! field (docs/reliability.md, "FMU states").
use fmi2_shell::instance::crc32;
use fmi2_shell::{Experiment, Instance, Interface, Logger, Snapshot, Value};
use usm_contact::model::vars::Var;
use usm_contact::model::UsmContact;

type Inst = Instance<UsmContact>;

fn vr(v: Var) -> u32 {
    Var::ALL.iter().position(|w| *w == v).expect("a variable") as u32
}

/// Every Real variable's bits now.
fn all_reals(i: &mut Inst) -> Vec<(Var, u64)> {
    let mut out = Vec::new();
    for v in Var::ALL {
        let mut x = [0.0];
        i.get(&[vr(v)], &mut x, |_, value| match value {
            Value::Real(x) => Ok(x),
            other => Ok(other.as_f64()),
        })
        .unwrap_or_else(|e| panic!("get {}: {e:?}", v.info().name));
        out.push((v, x[0].to_bits()));
    }
    out
}

/// A Co-Simulation instance with `start` values set, initialised at
/// tolerance `tol`.
fn initialised(start: &[(Var, f64)], tol: f64, integrate: bool) -> Inst {
    let mut i = Inst::new(Interface::CoSimulation, Logger::disabled());
    for &(v, x) in start {
        let value = match v {
            Var::excitation | Var::contact_mode => Value::Integer(x as i32),
            _ => Value::Real(x),
        };
        i.set(&[vr(v)], &[value]).expect("start value");
    }
    i.set(&[vr(Var::integrate_energies)], &[Value::Boolean(integrate)])
        .expect("integrate_energies");
    i.setup_experiment(Experiment {
        tolerance: Some(tol),
        start_time: 0.0,
        stop_time: None,
    })
    .expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    i
}

/// `n` steps of `h` from the instance's time, every Real's bits after each.
fn record(i: &mut Inst, h: f64, n: usize) -> Vec<Vec<(Var, u64)>> {
    (0..n)
        .map(|_| {
            let t = i.last_successful_time();
            i.do_step(t, h).expect("step");
            all_reals(i)
        })
        .collect()
}

/// The first record and variable where `b` differs from `a`.
fn first_difference(a: &[Vec<(Var, u64)>], b: &[Vec<(Var, u64)>]) -> Option<String> {
    for (k, (ra, rb)) in a.iter().zip(b).enumerate() {
        for ((v, xa), (_, xb)) in ra.iter().zip(rb) {
            if xa != xb {
                return Some(format!(
                    "step {k}: {} = {:e} in memory, {:e} deserialised",
                    v.info().name,
                    f64::from_bits(*xa),
                    f64::from_bits(*xb)
                ));
            }
        }
    }
    None
}

/// A case: its name, the values set before initialisation, and its step.
type Case<Name> = (Name, Vec<(Var, f64)>, f64);

fn cases() -> Vec<Case<String>> {
    use std::f64::consts::PI;
    let waves: [Case<&str>; 5] = [
        (
            "ideal",
            vec![(Var::phi_m, -PI / 2.0), (Var::M_L, 0.5)],
            1e-3,
        ),
        (
            "nonideal",
            vec![(Var::phi_m, -PI / 3.0), (Var::M_L, 0.5)],
            1e-4,
        ),
        (
            "avg",
            vec![
                (Var::phi_m, -PI / 3.0),
                (Var::M_L, 0.5),
                (Var::contact_mode, 2.0),
            ],
            1e-3,
        ),
        (
            "avg_unequal",
            vec![
                (Var::phi_m, -1.2),
                (Var::w2_hat, 0.6e-6),
                (Var::M_L, 0.2),
                (Var::contact_mode, 2.0),
            ],
            1e-3,
        ),
        (
            "modal",
            vec![
                (Var::excitation, 2.0),
                (Var::w1, 0.5e-6),
                (Var::w2, 0.3e-6),
                (Var::w1_dot, 0.1),
                (Var::w2_dot, -0.2),
                (Var::M_L, 0.1),
            ],
            1e-3,
        ),
    ];
    let mut out = Vec::new();
    for (name, start, h) in waves {
        for (load, m_l) in [("", None), ("_unloaded", Some(0.0)), ("_braked", Some(1.0))] {
            let mut s = start.clone();
            if let Some(m) = m_l {
                s.retain(|(v, _)| *v != Var::M_L);
                s.push((Var::M_L, m));
            }
            out.push((format!("{name}{load}"), s, h));
        }
    }
    out
}

/// For every case and save point: steps on from a state restored in memory
/// and from the same state serialised, deserialised (into a fresh
/// instance) and restored; every Real of every step must agree bit for bit.
#[test]
fn a_deserialised_state_continues_bit_for_bit_as_in_memory() {
    let mut failed = Vec::new();
    let mut n = 0;
    for (name, start, h) in cases() {
        let tol = 1e-6;
        let mut i = initialised(&start, tol, true);
        let (steps_to, saves) = if h < 1e-3 { (1, 3) } else { (20, 3) };
        for save in 0..saves {
            record(&mut i, h, steps_to * (save + 1));
            let s = i.snapshot();
            let mem = {
                let mut j = Inst::new(Interface::CoSimulation, Logger::disabled());
                j.restore(&s).expect("restore");
                record(&mut j, h, 12)
            };
            let bytes = Inst::serialize(&s).expect("serialise");
            let back = Inst::deserialize(&bytes).expect("deserialise");
            let ser = {
                let mut j = Inst::new(Interface::CoSimulation, Logger::disabled());
                j.restore(&back).expect("restore deserialised");
                record(&mut j, h, 12)
            };
            n += 1;
            if let Some(d) = first_difference(&mem, &ser) {
                failed.push(format!(
                    "{name}, saved at t = {}: {d}",
                    i.last_successful_time()
                ));
            }
        }
    }
    eprintln!("{n} cases");
    assert!(n >= 25);
    assert!(
        failed.is_empty(),
        "{} of {n} cases differ:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

/// A JSON payload framed with its CRC-32 computed: only the semantic
/// validation can refuse it.
fn frame(payload: &str) -> Vec<u8> {
    let mut out = format!(
        "fmi2_shell FMU state crc32={:08x}\n",
        crc32(payload.as_bytes())
    )
    .into_bytes();
    out.extend_from_slice(payload.as_bytes());
    out
}

/// The serialised state of `i` as JSON, to edit.
fn json_of(i: &Inst) -> serde_json::Value {
    let bytes = Inst::serialize(&i.snapshot()).expect("serialise");
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    serde_json::from_slice(&bytes[nl + 1..]).expect("JSON")
}

/// `json` with the numbers at `pointer` replaced by `value`.
fn edited(json: &serde_json::Value, pointer: &str, value: serde_json::Value) -> serde_json::Value {
    let mut j = json.clone();
    *j.pointer_mut(pointer)
        .unwrap_or_else(|| panic!("{pointer} not in the state")) = value;
    j
}

/// Framed with a recomputed CRC-32, deserialised; and, as a snapshot built
/// by hand, given to fmi2SetFMUstate's path: both must refuse it with the
/// same message, which contains every one of `words`.
fn assert_refused(what: &str, forged: &serde_json::Value, interface: Interface, words: &[&str]) {
    let text = serde_json::to_string(forged).expect("JSON");
    let by_bytes = match Inst::deserialize(&frame(&text)) {
        Ok(_) => panic!("{what}: deserialised"),
        Err(e) => format!("{e:?}"),
    };
    let snapshot: Snapshot<UsmContact> =
        serde_json::from_value(forged.clone()).expect("a snapshot");
    let mut i = Inst::new(interface, Logger::disabled());
    let before = i.snapshot();
    let by_set = match i.restore(&snapshot) {
        Ok(()) => panic!("{what}: fmi2SetFMUstate took it"),
        Err(e) => format!("{e:?}"),
    };
    assert_eq!(
        i.snapshot(),
        before,
        "{what}: a refused state changed the instance"
    );
    assert_eq!(by_bytes, by_set, "{what}: the two paths disagree");
    for w in words {
        assert!(by_set.contains(w), "{what}: {w:?} not in {by_set}");
    }
    eprintln!("{what}: {by_set}");
}

fn ideal() -> Vec<(Var, f64)> {
    vec![(Var::phi_m, -std::f64::consts::FRAC_PI_2), (Var::M_L, 0.5)]
}

#[test]
fn forged_co_simulation_states_are_refused_by_both_paths() {
    use fmi2_shell::Model;
    use serde_json::json;
    let mut i = initialised(&ideal(), 1e-6, true);
    record(&mut i, 1e-4, 5);
    i.model_mut().set_input_derivative(Var::M_L, 1, 30.0);
    record(&mut i, 1e-4, 2);
    let t = i.last_successful_time();
    let good = json_of(&i);
    // The untouched state passes both paths.
    let snapshot: Snapshot<UsmContact> = serde_json::from_value(good.clone()).expect("snapshot");
    Inst::new(Interface::CoSimulation, Logger::disabled())
        .restore(&snapshot)
        .expect("the honest state");
    let cs = Interface::CoSimulation;
    let cases = [
        (
            "anchor in the future",
            edited(&good, "/model/vars/anchor", json!([0.5, t + 1e-3])),
            vec!["carrier anchor", "does not match the time"],
        ),
        (
            "anchor before the start",
            edited(&good, "/model/vars/anchor", json!([0.5, -1.0])),
            vec!["carrier anchor", "startTime"],
        ),
        (
            "anchor phase 10 rad",
            edited(&good, "/model/vars/anchor", json!([10.0, t])),
            vec!["carrier anchor", "[0, 2 pi]"],
        ),
        (
            "theta = 1e15",
            edited(&good, "/model/vars/x/3", json!(1e15)),
            vec!["theta = 1000000000000000.0 rad", "2 pi f_s,max"],
        ),
        (
            "an input derivative set in the future",
            edited(&good, "/model/vars/rates/t_ref/2", json!(t + 1.0)),
            vec!["M_L", "t_ref", "after the model's time"],
        ),
        (
            "energies without integrate_energies",
            edited(&good, "/model/vars/params/integrate_energies", json!(false)),
            vec!["E_n", "in Co-Simulation with integrate_energies = true"],
        ),
        (
            "mode of Model Exchange",
            edited(&good, "/mode", json!("ContinuousTimeMode")),
            vec!["mode = ContinuousTimeMode", "not a mode of CoSimulation"],
        ),
        (
            "time past the stop time",
            edited(&good, "/experiment/stop_time", json!(t / 2.0)),
            vec!["stopTime"],
        ),
        (
            "parameter out of range",
            edited(&good, "/model/vars/params/mu", json!(-0.1)),
            vec!["mu"],
        ),
        (
            "initialising after initialisation",
            edited(&good, "/model/initializing", json!(true)),
            vec!["initializing = true"],
        ),
    ];
    for (what, forged, words) in cases {
        assert_refused(what, &forged, cs, &words);
    }
    // Non-finite energies cannot be written in JSON: a hand-built snapshot.
    let mut s = snapshot.clone();
    s.model.vars.energy[1] = f64::NAN;
    let e = Inst::new(cs, Logger::disabled())
        .restore(&s)
        .expect_err("NaN E_t");
    assert!(
        format!("{e:?}").contains("E_t = NaN is not finite"),
        "{e:?}"
    );
    s.model.vars.energy[1] = f64::NEG_INFINITY;
    let e = Inst::new(cs, Logger::disabled())
        .restore(&s)
        .expect_err("-inf E_t");
    assert!(
        format!("{e:?}").contains("E_t = -inf is not finite"),
        "{e:?}"
    );
    // A state of the other interface, by fmi2SetFMUstate's path.
    let e = Inst::new(Interface::ModelExchange, Logger::disabled())
        .restore(&snapshot)
        .expect_err("CS into ME");
    assert!(
        format!("{e:?}").contains("interface = CoSimulation"),
        "{e:?}"
    );
}

#[test]
fn forged_model_exchange_and_instantiated_states_are_refused_by_both_paths() {
    use serde_json::json;
    let me = Interface::ModelExchange;
    let mut i = Inst::new(me, Logger::disabled());
    let fresh = json_of(&i);
    assert_refused(
        "states other than the start values in Instantiated",
        &edited(&fresh, "/model/vars/x/0", json!(1e-7)),
        me,
        &["x[0] (w_R) = 1e-7 differs from its start value 0.0 in Instantiated"],
    );
    assert_refused(
        "theta before initialisation",
        &edited(
            &edited(&fresh, "/model/vars/x/3", json!(1e15)),
            "/model/vars/start_x/3",
            json!(1e15),
        ),
        me,
        &[
            "start_x[3] (start of theta) = 1000000000000000.0",
            "calculated",
        ],
    );
    assert_refused(
        "energy before initialisation",
        &edited(&fresh, "/model/vars/energy/0", json!(-1.0)),
        me,
        &["E_n = -1.0 in Instantiated", "stays at its start 0.0"],
    );
    i.setup_experiment(Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    })
    .expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    i.enter_continuous_time_mode().expect("ct");
    i.set_time(0.01).expect("time");
    let good = json_of(&i);
    let cases = [
        (
            "a negative energy in Model Exchange",
            edited(&good, "/model/vars/energy/1", json!(-1e-3)),
            vec!["E_t = -0.001 in ContinuousTimeMode of ModelExchange"],
        ),
        (
            "an input derivative in Model Exchange",
            edited(
                &edited(&good, "/model/vars/rates/d/1/0", json!(5.0)),
                "/model/vars/rates/active",
                json!(true),
            ),
            vec!["F_N", "0 in Model Exchange"],
        ),
        (
            "a carrier anchor in Model Exchange",
            edited(&good, "/model/vars/anchor", json!([1.0, 0.005])),
            vec!["carrier anchor", "(0, 0) until a Co-Simulation step"],
        ),
        (
            "a steady hold in Model Exchange",
            edited(
                &good,
                "/model/steady_under",
                good.pointer("/model/vars/inputs").expect("inputs").clone(),
            ),
            vec!["steady_under", "only a Co-Simulation step"],
        ),
        (
            "a Co-Simulation mode",
            edited(&good, "/mode", json!("StepComplete")),
            vec!["mode = StepComplete", "not a mode of ModelExchange"],
        ),
    ];
    for (what, forged, words) in cases {
        assert_refused(what, &forged, me, &words);
    }
    // θ is the importer's in Model Exchange (fmi2SetContinuousStates): any finite one.
    let big = edited(&good, "/model/vars/x/3", json!(1e15));
    let snapshot: Snapshot<UsmContact> = serde_json::from_value(big).expect("snapshot");
    Inst::new(me, Logger::disabled())
        .restore(&snapshot)
        .expect("theta = 1e15 in ME");
}
