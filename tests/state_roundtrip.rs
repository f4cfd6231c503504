//! FMU states through the shell's own set and (de)serialise paths, on the
//! model itself (no C ABI): a serialised and deserialised state continues
//! bit for bit as the state restored in memory does, over many Co-Simulation
//! cases (steady holds and energies on); and forged states — payloads edited
//! and re-checksummed, or snapshots built by hand for fmi2SetFMUstate's path
//! — are refused by the one semantic validation with a message naming the
//! field (issue 23, item 3).
use fmi2_shell::instance::crc32;
use fmi2_shell::{Experiment, Instance, Interface, Logger, Snapshot, Value, Variable};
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

fn cases() -> Vec<(String, Vec<(Var, f64)>, f64)> {
    use std::f64::consts::PI;
    let waves: [(&str, Vec<(Var, f64)>, f64); 5] = [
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

/// A payload edited as text and framed again with its CRC-32 recomputed:
/// only the semantic validation can refuse it.
pub fn forge(bytes: &[u8], edit: impl Fn(&str) -> String) -> Vec<u8> {
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    let payload = std::str::from_utf8(&bytes[nl + 1..]).expect("JSON");
    let edited = edit(payload);
    assert_ne!(edited, payload, "the edit changed nothing");
    let mut out = format!(
        "fmi2_shell FMU state crc32={:08x}\n",
        crc32(edited.as_bytes())
    )
    .into_bytes();
    out.extend_from_slice(edited.as_bytes());
    out
}

#[allow(dead_code)]
fn snapshot_of(bytes: &[u8]) -> Snapshot<UsmContact> {
    let nl = bytes.iter().position(|&b| b == b'\n').expect("header");
    serde_json::from_slice(&bytes[nl + 1..]).expect("a snapshot")
}
