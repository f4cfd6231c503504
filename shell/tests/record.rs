//! The generated instance record (`vars::Record<O>`) on the test model's
//! description: its start values are the description's, its set is the
//! description's placement (an input's derivatives dropped, a state's start
//! resetting the states), its serialised form is that of the struct a model
//! wrote by hand with the same fields (field for field and byte for byte,
//! the model's own fields flattened where they stood), and the `Model`
//! defaults on it (get, set with `after_set`, state_view) answer from it.
mod dahlquist;

use dahlquist::vars::{self, Described, Inputs, Parameters, Record, Var};
use dahlquist::Dahlquist;
use fmi2_shell::{InputRates, Interface, Model, Value};
use serde::{Deserialize, Serialize};

/// A model's own fields beside the record (as USMContact's carrier anchor).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Own {
    anchor: (f64, f64),
    anchor_stale: bool,
}

/// The record as a model wrote it by hand before it was generated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct ByHand {
    params: Parameters,
    inputs: Inputs,
    rates: InputRates<1>,
    anchor: (f64, f64),
    anchor_stale: bool,
    start_x: [f64; 1],
    x: [f64; 1],
    time: f64,
    energy: [f64; 0],
}

/// The same without the integrals (a state written before they existed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct WithoutEnergy {
    params: Parameters,
    inputs: Inputs,
    rates: InputRates<1>,
    anchor: (f64, f64),
    anchor_stale: bool,
    start_x: [f64; 1],
    x: [f64; 1],
    time: f64,
}

fn by_hand() -> ByHand {
    let mut rates = InputRates::default();
    rates.set(0, 1, 0.1 + 0.2, 1.0 / 3.0);
    ByHand {
        params: Parameters { lambda: -7.25 },
        inputs: Inputs {
            u: std::f64::consts::PI,
        },
        rates,
        anchor: (1e-300, -0.0),
        anchor_stale: true,
        start_x: [0.5],
        x: [-1.0 / 3.0],
        time: 2.0_f64.sqrt(),
        energy: [],
    }
}

#[test]
fn the_start_values_are_the_descriptions() {
    let r: Record = Record::from_start_values();
    let start = |v: Var| v.info().start.expect("a start value");
    assert_eq!(r.params.lambda, start(Var::lambda));
    assert_eq!(r.inputs.u, start(Var::u));
    assert_eq!((r.start_x, r.x), ([start(Var::x)], [start(Var::x)]));
    assert_eq!((r.time, r.rates, r.own), (0.0, InputRates::default(), ()));
    assert_eq!(Record::<Own>::default().own, Own::default());
}

#[test]
fn a_state_written_by_hand_reads_back_field_for_field_and_writes_the_same_bytes() {
    let old = by_hand();
    let text = serde_json::to_string(&old).expect("JSON");
    let r: Record<Own> = serde_json::from_str(&text).expect("the record reads it");
    assert_eq!(r.params, old.params);
    assert_eq!(r.inputs, old.inputs);
    assert_eq!(r.rates, old.rates);
    assert_eq!((r.own.anchor.0, r.own.anchor_stale), (1e-300, true));
    assert!(r.own.anchor.1 == 0.0 && r.own.anchor.1.is_sign_negative());
    assert_eq!((r.start_x, r.x, r.time), (old.start_x, old.x, old.time));
    assert_eq!(serde_json::to_string(&r).expect("JSON"), text);
    // and the other way: what the record writes, the old struct reads
    let back: ByHand = serde_json::from_str(&text).expect("by hand");
    assert_eq!(back, old);
}

#[test]
fn a_state_without_the_integrals_reads_them_at_their_default() {
    let old = by_hand();
    let without = WithoutEnergy {
        params: old.params,
        inputs: old.inputs,
        rates: old.rates,
        anchor: old.anchor,
        anchor_stale: old.anchor_stale,
        start_x: old.start_x,
        x: old.x,
        time: old.time,
    };
    let text = serde_json::to_string(&without).expect("JSON");
    let r: Record<Own> = serde_json::from_str(&text).expect("read");
    assert_eq!((r.x, r.energy), (old.x, []));
    // a missing described field is still refused, by name
    let no_x = text.replace("\"x\":[-0.3333333333333333],", "");
    assert_ne!(no_x, text);
    let e = serde_json::from_str::<Record<Own>>(&no_x).expect_err("no x");
    assert!(e.to_string().contains("missing field `x`"), "{e}");
}

#[test]
fn a_set_goes_where_the_description_places_it() {
    let mut r: Record = Record::from_start_values();
    r.rates.set(0, 1, 5.0, 0.0);
    assert!(r.rates.active);
    assert_eq!(r.set(Var::lambda, Value::Real(-3.0)), Described::Parameter);
    assert_eq!((r.params.lambda, r.rates.active), (-3.0, true));
    // an input's new value drops its derivatives (the shell's policy)
    assert_eq!(r.set(Var::u, Value::Real(2.0)), Described::Input(0));
    assert_eq!((r.inputs.u, r.rates.active), (2.0, false));
    assert_eq!(r.rates.d, [[0.0; 2]]);
    // a state's start value resets the states to their starts
    r.x = [9.0];
    assert_eq!(r.set(Var::x, Value::Real(4.0)), Described::StateStart(0));
    assert_eq!((r.start_x, r.x), ([4.0], [4.0]));
    assert_eq!(r.set(Var::y, Value::Real(1.0)), Described::Other);
    assert_eq!(r.held_value(Var::u), Some(Value::Real(2.0)));
    assert_eq!(r.held_value(Var::x), None);
}

#[test]
fn the_inputs_now_follow_their_derivatives_from_where_they_were_set() {
    let mut r: Record = Record::from_start_values();
    r.inputs.u = 1.0;
    assert_eq!(r.inputs_now(), r.inputs);
    r.rates.set(0, 1, 2.0, 0.5);
    r.time = 2.0;
    assert_eq!(r.inputs_now().u, 1.0 + 2.0 * 1.5);
}

#[test]
fn the_model_defaults_stand_on_the_record() {
    let mut m = Dahlquist::from_start_values();
    m.vars.rates.set(0, 1, 5.0, 0.0);
    // the default set: into the record, then after_set (the caches dropped)
    Model::set(&mut m, Var::u, Value::Real(0.25));
    assert_eq!((m.vars.inputs.u, m.vars.rates.active), (0.25, false));
    Model::set(&mut m, Var::x, Value::Real(3.0));
    assert_eq!((m.vars.start_x, m.vars.x), ([3.0], [3.0]));
    // time and states through record_access!
    *m.state_mut().time = 1.5;
    m.state_mut().x[0] = -2.0;
    assert_eq!((Model::time(&m), m.vars.x), (1.5, [-2.0]));
    assert_eq!(m.record().map(|r| r.time()), Some(1.5));
    // the default state_view: the record's, integrated in Co-Simulation
    for (interface, integrating) in [
        (Interface::CoSimulation, true),
        (Interface::ModelExchange, false),
    ] {
        let view = m.state_view(interface).expect("a view");
        assert_eq!((view.x, view.start), (&[-2.0][..], &[3.0][..]));
        assert_eq!((view.integrals.len(), view.integrating), (0, integrating));
    }
    assert_eq!(vars::N_INTEGRALS, 0);
}

#[test]
fn the_input_derivatives_go_into_the_record_at_its_time() {
    let mut m = Dahlquist::from_start_values();
    Model::set(&mut m, Var::u, Value::Real(1.0));
    *m.state_mut().time = 0.5;
    let held = m.input_polynomial(Var::u).expect("an input");
    assert_eq!((held.u, held.d), (1.0, [0.0; 2]), "held");
    m.set_input_derivative(Var::u, 1, 4.0);
    assert_eq!((m.vars.rates.d, m.vars.rates.t_ref), ([[4.0, 0.0]], [0.5]));
    let p = m.input_polynomial(Var::u).expect("along its derivative");
    assert_eq!((p.u, p.d, p.t_ref), (1.0, [4.0, 0.0], 0.5));
    assert_eq!(p.value(1.0), 3.0);
    assert_eq!(m.input_polynomial(Var::lambda), None, "no input");
    // a new value drops it again
    Model::set(&mut m, Var::u, Value::Real(2.0));
    let held = m.input_polynomial(Var::u).expect("an input");
    assert_eq!((held.u, held.d), (2.0, [0.0; 2]));
}

/// A model that is its record and nothing else: the trait's defaults alone.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct OnlyRecord {
    vars: Record,
}

impl Model for OnlyRecord {
    type Var = Var;
    const DESCRIPTION: &'static fmi2_shell::ModelDescription = &vars::DESCRIPTION;
    fmi2_shell::record_access!(vars);

    fn from_start_values() -> Self {
        OnlyRecord {
            vars: Record::from_start_values(),
        }
    }

    fn exit_initialization(
        &mut self,
        _exp: &fmi2_shell::Experiment,
        _log: &fmi2_shell::Logger,
    ) -> Result<(), String> {
        Ok(())
    }

    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Ok(())
    }

    fn do_step_reporting(
        &mut self,
        _t0: f64,
        _h: f64,
        _log: &fmi2_shell::Logger,
        _reached: &mut dyn FnMut(f64),
    ) -> fmi2_shell::CallResult {
        Ok(())
    }

    fn validate(
        &mut self,
        _exp: &fmi2_shell::Experiment,
        _mode: fmi2_shell::Mode,
        _interface: Interface,
    ) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn the_default_getter_reads_the_record_and_names_what_it_does_not_hold() {
    let mut m = OnlyRecord::from_start_values();
    Model::set(&mut m, Var::lambda, Value::Real(-2.0));
    Model::set(&mut m, Var::u, Value::Real(0.5));
    assert_eq!(m.get(Var::lambda), Ok(Value::Real(-2.0)));
    assert_eq!(m.get(Var::u), Ok(Value::Real(0.5)));
    assert_eq!(
        m.get(Var::y),
        Err("y: the model computes no value for it".to_string())
    );
    // the default continuous states and time, through record_access!
    m.set_time(0.25);
    m.set_continuous_states(&[7.0]);
    let mut x = [0.0];
    m.continuous_states(&mut x).expect("states");
    assert_eq!((m.vars.time, x, m.vars.start_x), (0.25, [7.0], [1.0]));
}
