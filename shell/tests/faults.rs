//! A model that fails the way model code can: it panics, or computes
//! non-finite results. The shell must turn a panic into fmi2Error with the
//! instance in the Error state (and the process alive), and never hand a
//! non-finite number to the importer with fmi2OK.
//!
//! `Faulty` is the test model of tests/dahlquist with a fault switch in its
//! input u (a test model only: u = 13 makes the model methods below panic,
//! u = 42 makes their results NaN; set after initialisation, whose checks
//! would otherwise meet the fault first).

mod common;
mod dahlquist;

use dahlquist::vars::{Var, DESCRIPTION};
use dahlquist::Dahlquist;
use fmi2_shell::{CallResult, Experiment, Logger, Mode, Model, ModelDescription, Value};
use serde::{Deserialize, Serialize};

const PANICS: f64 = 13.0;
const NAN: f64 = 42.0;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Faulty(Dahlquist);

impl Faulty {
    /// Panics under u = 13; under u = 42 gives NaN instead of `x`.
    fn fault(&self, what: &str, x: f64) -> f64 {
        if self.0.vars.inputs.u == PANICS {
            panic!("the model's {what} panics");
        }
        if self.0.vars.inputs.u == NAN {
            f64::NAN
        } else {
            x
        }
    }
}

impl Model for Faulty {
    type Var = Var;
    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 1;
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

    const DESCRIPTION: &'static ModelDescription = &DESCRIPTION;

    fn from_start_values() -> Self {
        Faulty(Dahlquist::from_start_values())
    }
    fn time(&self) -> f64 {
        self.0.time()
    }
    fn state_mut(&mut self) -> fmi2_shell::StateMut<'_> {
        self.0.state_mut()
    }
    fn check(v: Var, value: Value) -> Result<(), String> {
        Dahlquist::check(v, value)
    }
    fn get(&mut self, v: Var) -> Result<Value, String> {
        let x = self.0.get(v)?.as_f64();
        Ok(Value::Real(match v {
            Var::y | Var::der_x => self.fault("get", x),
            _ => x,
        }))
    }
    fn set(&mut self, v: Var, value: Value) {
        self.0.set(v, value)
    }
    fn enter_initialization(&mut self, exp: &Experiment) -> Result<(), String> {
        self.0.enter_initialization(exp)
    }
    fn exit_initialization(&mut self, exp: &Experiment, log: &Logger) -> Result<(), String> {
        self.0.exit_initialization(exp, log)
    }
    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        self.0.continuous_states(x)?;
        x[0] = self.fault("continuous_states", x[0]);
        Ok(())
    }
    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        self.0.derivatives(dx)?;
        dx[0] = self.fault("derivatives", dx[0]);
        Ok(())
    }
    fn nominals(&self, out: &mut [f64]) {
        self.0.nominals(out);
        out[0] = self.fault("nominals", out[0]);
    }
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        _reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        self.fault("do_step", 0.0);
        self.0.do_step(t0, h, log)
    }
    fn validate(
        &mut self,
        exp: &Experiment,
        mode: Mode,
        interface: fmi2_shell::Interface,
    ) -> Result<(), String> {
        self.0.validate(exp, mode, interface)
    }
    fn set_input_derivative(&mut self, v: Var, order: i32, value: f64) {
        self.0.set_input_derivative(v, order, value)
    }
    fn input_polynomial(&self, v: Var) -> Option<fmi2_shell::Polynomial> {
        self.0.input_polynomial(v)
    }
    fn output_derivative(&mut self, v: Var, order: i32) -> Result<f64, String> {
        let d = self.0.output_derivative(v, order)?;
        Ok(self.fault("output_derivative", d))
    }
    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        self.0
            .directional_derivative(unknown, known, dv_known, dv_unknown)?;
        for d in dv_unknown.iter_mut() {
            *d = self.fault("directional_derivative", *d);
        }
        Ok(())
    }
}

/// The faulty model's 44 functions under their C names.
pub mod fmi {
    fmi2_shell::export_fmi2!(crate::Faulty);
}

use common::*;

pub fn api() -> &'static Api {
    static API: std::sync::OnceLock<Api> = std::sync::OnceLock::new();
    API.get_or_init(|| fmi2_shell::fmi2_functions!(linked_api))
}

const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const Y: u32 = Var::y as u32;
const DER_X: u32 = Var::der_x as u32;

/// An initialised instance of `kind` with the fault `u` switched on.
fn faulty(kind: fmi2Type, u: f64) -> Inst {
    let i = Inst::with_logging(api(), kind, "faulty", true);
    i.initialize(None);
    if kind == ME {
        i.to_continuous_time();
    }
    i.ok(i.set_real(U, u), "u");
    i.clear_logs();
    i
}

/// A call of an interface, by name.
type Call = (fmi2Type, &'static str, fn(&Inst) -> fmi2Status);

/// Each call that reaches a faulty model method.
fn calls() -> Vec<Call> {
    vec![
        (CS, "fmi2DoStep", |i| i.do_step(0.0, 0.1)),
        (CS, "fmi2GetReal", |i| i.get_reals(&[Y]).0),
        (ME, "fmi2GetReal", |i| i.get_reals(&[DER_X]).0),
        (ME, "fmi2GetContinuousStates", |i| i.get_states(1).0),
        (ME, "fmi2GetDerivatives", |i| i.get_derivatives(1).0),
        (ME, "fmi2GetNominalsOfContinuousStates", |i| {
            let mut n = [0.0];
            unsafe { (i.api.fmi2GetNominalsOfContinuousStates)(i.c, n.as_mut_ptr(), 1) }
        }),
        (CS, "fmi2GetRealOutputDerivatives", |i| {
            let mut d = 0.0;
            unsafe { (i.api.fmi2GetRealOutputDerivatives)(i.c, &Y, 1, &1, &mut d) }
        }),
        (ME, "fmi2GetDirectionalDerivative", |i| {
            i.directional(&[DER_X], &[X], &[1.0]).0
        }),
        (CS, "fmi2GetDirectionalDerivative", |i| {
            i.directional(&[Y], &[U], &[1.0]).0
        }),
    ]
}

#[test]
fn a_panicking_model_gives_an_error_and_the_error_state() {
    for (kind, f, call) in calls() {
        let i = faulty(kind, PANICS);
        let status = call(&i);
        let errors = i.messages(log::Level::Error);
        assert_eq!(status, ERROR, "{f}: {}", status_name(status));
        assert!(
            errors.starts_with(&format!("{f}: internal error (caught panic: the model's "))
                && errors.contains("the instance is in the Error state"),
            "{f}: {errors}"
        );
        // In the Error state: only what the table allows there.
        assert_eq!(i.terminate(), ERROR, "{f}: fmi2Terminate after the panic");
        assert!(i
            .messages(log::Level::Error)
            .contains("not allowed in Error"));
        i.ok(i.reset(), "fmi2Reset out of the Error state");
    }
}

#[test]
fn no_non_finite_result_comes_with_ok() {
    // (fmi2DoStep returns no number; its results are read with the getters.)
    for (kind, f, call) in calls().into_iter().filter(|c| c.1 != "fmi2DoStep") {
        let i = faulty(kind, NAN);
        let status = call(&i);
        let logs = i.logs();
        assert!(
            status == ERROR || status == DISCARD,
            "{f}: NaN with {} {logs:?}",
            status_name(status)
        );
        assert!(
            logs.iter()
                .any(|e| e.message.starts_with(f) && e.message.contains("NaN")),
            "{f}: the message names the function and the value: {logs:?}"
        );
    }
}

#[test]
fn the_same_calls_succeed_without_the_fault() {
    for (kind, f, call) in calls() {
        let i = faulty(kind, -1.0);
        i.ok(call(&i), f);
    }
}
