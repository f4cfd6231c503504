//! USMStator's FMU states through the shell's own set and (de)serialise
//! paths (no C ABI): a deserialised state continues bit for bit as the one
//! restored in memory, over every formulation, waveform and load at several
//! save points; forged states (payload edited, CRC-32 recomputed; or a
//! snapshot built by hand for fmi2SetFMUstate's path) are refused by the one
//! validation with a message naming the field (docs/reliability.md, "FMU states").
use fmi2_shell::instance::crc32;
use fmi2_shell::{Experiment, Instance, Interface, Logger, Snapshot, Value};
use serde_json::json;
use usm_stator::model::vars::Var;
use usm_stator::model::UsmStator;

type Inst = Instance<UsmStator>;

fn vr(v: Var) -> u32 {
    Var::ALL.iter().position(|w| *w == v).expect("a variable") as u32
}

fn all_reals(i: &mut Inst) -> Vec<(Var, u64)> {
    Var::ALL
        .iter()
        .map(|&v| {
            let mut x = [0.0];
            i.get(&[vr(v)], &mut x, |_, value| Ok(value.as_f64()))
                .unwrap_or_else(|e| panic!("get {v:?}: {e:?}"));
            (v, x[0].to_bits())
        })
        .collect()
}

fn instance(interface: Interface, start: &[(Var, f64)]) -> Inst {
    let mut i = Inst::new(interface, Logger::disabled());
    for &(v, x) in start {
        let value = match v {
            Var::formulation | Var::waveform => Value::Integer(x as i32),
            _ => Value::Real(x),
        };
        i.set(&[vr(v)], &[value]).expect("start value");
    }
    i
}

fn initialised(interface: Interface, start: &[(Var, f64)]) -> Inst {
    let mut i = instance(interface, start);
    i.setup_experiment(Experiment {
        tolerance: None,
        start_time: 0.0,
        stop_time: None,
    })
    .expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    i
}

fn record(i: &mut Inst, h: f64, n: usize) -> Vec<Vec<(Var, u64)>> {
    (0..n)
        .map(|_| {
            let t = i.last_successful_time();
            i.do_step(t, h).expect("step");
            all_reals(i)
        })
        .collect()
}

/// A case: its name, the values set before initialisation, and its step.
type Case = (String, Vec<(Var, f64)>, f64);

fn cases() -> Vec<Case> {
    let forces = [
        (Var::F_d1, -4.0),
        (Var::F_d2, 2.5),
        (Var::F_d1_sin, -30.0),
        (Var::F_d1_cos, -6.0),
        (Var::F_d2_sin, -25.0),
        (Var::F_d2_cos, -5.0),
    ];
    let mut out = Vec::new();
    for (form, fname, h) in [(1.0, "inst", 2e-6), (2.0, "env", 1e-4)] {
        for (wave, wname) in [(1.0, "square"), (2.0, "fundamental")] {
            let start = vec![(Var::formulation, form), (Var::waveform, wave)];
            out.push((format!("{fname}_{wname}"), start.clone(), h));
            let mut loaded = start.clone();
            loaded.extend(forces);
            out.push((format!("{fname}_{wname}_forces"), loaded.clone(), h));
            loaded.push((Var::phase_shift, 1.2));
            out.push((format!("{fname}_{wname}_forces_shifted"), loaded, h));
        }
    }
    out
}

#[test]
fn a_deserialised_state_continues_bit_for_bit_as_in_memory() {
    let (mut n, mut failed) = (0, Vec::new());
    for (name, start, h) in cases() {
        let mut i = initialised(Interface::CoSimulation, &start);
        for save in 0..3 {
            record(&mut i, h, 3 * save + 1);
            let s = i.snapshot();
            let mut mem = Inst::new(Interface::CoSimulation, Logger::disabled());
            mem.restore(&s).expect("restore");
            let back = Inst::deserialize(&Inst::serialize(&s).expect("ser")).expect("de");
            let mut ser = Inst::new(Interface::CoSimulation, Logger::disabled());
            ser.restore(&back).expect("restore deserialised");
            n += 1;
            let (a, b) = (record(&mut mem, h, 8), record(&mut ser, h, 8));
            if let Some((k, (v, _))) =
                a.iter().zip(&b).enumerate().find_map(|(k, (ra, rb))| {
                    ra.iter().zip(rb).find(|(x, y)| x != y).map(|d| (k, d.0))
                })
            {
                failed.push(format!(
                    "{name} saved at step {}: {v:?} differs at step {k}",
                    3 * save + 1
                ));
            }
        }
    }
    assert!(n >= 25, "{n} cases");
    assert!(
        failed.is_empty(),
        "{} of {n} differ:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

fn json_of(i: &Inst) -> serde_json::Value {
    let bytes = Inst::serialize(&i.snapshot()).expect("serialise");
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    serde_json::from_slice(&bytes[nl + 1..]).expect("JSON")
}

fn edited(json: &serde_json::Value, pointer: &str, value: serde_json::Value) -> serde_json::Value {
    let mut j = json.clone();
    *j.pointer_mut(pointer)
        .unwrap_or_else(|| panic!("{pointer} not in the state")) = value;
    j
}

/// Refused by deserialisation (CRC-32 recomputed) and by fmi2SetFMUstate's
/// path (a hand-built snapshot) with the same message, containing `words`.
fn assert_refused(what: &str, forged: &serde_json::Value, interface: Interface, words: &[&str]) {
    let text = serde_json::to_string(forged).expect("JSON");
    let mut bytes = format!(
        "fmi2_shell FMU state crc32={:08x}\n",
        crc32(text.as_bytes())
    )
    .into_bytes();
    bytes.extend_from_slice(text.as_bytes());
    let by_bytes = format!("{:?}", Inst::deserialize(&bytes).expect_err(what));
    let snapshot: Snapshot<UsmStator> = serde_json::from_value(forged.clone()).expect("snapshot");
    let mut i = Inst::new(interface, Logger::disabled());
    let before = i.snapshot();
    let by_set = format!("{:?}", i.restore(&snapshot).expect_err(what));
    assert_eq!(
        i.snapshot(),
        before,
        "{what}: the refused state changed the instance"
    );
    assert_eq!(by_bytes, by_set, "{what}: the two paths disagree");
    for w in words {
        assert!(by_set.contains(w), "{what}: {w:?} not in {by_set}");
    }
    eprintln!("{what}: {by_set}");
}

#[test]
fn forged_stator_states_are_refused_by_both_paths() {
    let cs = Interface::CoSimulation;
    let start = [(Var::formulation, 1.0), (Var::waveform, 1.0)];
    let mut i = initialised(cs, &start);
    record(&mut i, 2e-6, 3);
    let good = json_of(&i);
    let level = good
        .pointer("/model/vars/level/0")
        .and_then(|l| l.as_f64())
        .expect("level");
    let cases = [
        (
            "a level not of theta",
            edited(&good, "/model/vars/level/0", json!(-level)),
            vec!["square-wave levels", "not those of theta"],
        ),
        (
            "a level of 0",
            edited(&good, "/model/vars/level/1", json!(0.0)),
            vec!["square-wave levels", "+1 or -1"],
        ),
        (
            "a negative copper loss",
            edited(&good, "/model/vars/energy/1", json!(-1.0)),
            vec!["E_copper = -1.0 is negative", "a loss only grows"],
        ),
        (
            "a negative damping loss",
            edited(&good, "/model/vars/energy/3", json!(-1e-3)),
            vec!["E_damping = -0.001 is negative", "a loss only grows"],
        ),
        (
            "no stored energy after initialisation",
            edited(&good, "/model/vars/e_end", json!(null)),
            vec!["e_end missing in", "set from fmi2ExitInitializationMode on"],
        ),
        (
            "a parameter out of range",
            edited(&good, "/model/vars/params/c_p2", json!(-1.0)),
            vec!["C_p2"],
        ),
    ];
    for (what, forged, words) in cases {
        assert_refused(what, &forged, cs, &words);
    }
    let snapshot: Snapshot<UsmStator> = serde_json::from_value(good).expect("snapshot");
    let mut s = snapshot.clone();
    s.model.vars.energy[0] = f64::NAN;
    let e = format!(
        "{:?}",
        Inst::new(cs, Logger::disabled())
            .restore(&s)
            .expect_err("NaN")
    );
    assert!(e.contains("E_in = NaN is not finite"), "{e}");

    let me = Interface::ModelExchange;
    let fresh = json_of(&instance(me, &start));
    assert_refused(
        "states other than the start values in Instantiated",
        &edited(&fresh, "/model/vars/x/0", json!(1e-3)),
        me,
        &["differs from its start value", "Instantiated"],
    );
    assert_refused(
        "energy before initialisation",
        &edited(&fresh, "/model/vars/energy/0", json!(2.0)),
        me,
        &["E_in = 2.0 in Instantiated", "stays at its start"],
    );
    assert_refused(
        "stored energy before initialisation",
        &edited(&fresh, "/model/vars/e_end", json!(1.0)),
        me,
        &[
            "e_end set in Instantiated",
            "set from fmi2ExitInitializationMode on",
        ],
    );
    let mut m = initialised(me, &start);
    m.enter_continuous_time_mode().expect("ct");
    let good = json_of(&m);
    assert_refused(
        "an energy in Model Exchange",
        &edited(&good, "/model/vars/energy/0", json!(1e-3)),
        me,
        &["E_in = 0.001", "ModelExchange", "in Co-Simulation"],
    );
}
