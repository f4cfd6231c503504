//! The shell's test model: Dahlquist's test equation with an input,
//!
//!   dx/dt = λ x + u,  y = x,
//!
//! on the shell as any model is (its variable table generated from
//! tests/dahlquist/modelDescription.xml by shell/build.rs). Model Exchange
//! gives the derivative; Co-Simulation steps exactly, with the input
//! following u + u'(t − t0) over the step when fmi2SetRealInputDerivatives
//! gave u' (order 1):
//!
//!   x(t0 + h) = e^{λh} x + h φ1(λh) u + h² φ2(λh) u',
//!   φ1(z) = (e^z − 1)/z,  φ2(z) = (e^z − 1 − z)/z².
//!
//! A step whose result would not be finite (λ h beyond about 709) is
//! discarded with the state unchanged: the shell's Discard path.
#![allow(dead_code)]

use fmi2_shell::{
    CallResult, Experiment, Failure, Interface, Logger, Mode, ModelDescription, Value,
};
use serde::{Deserialize, Serialize};

/// The generated variable table of tests/dahlquist/modelDescription.xml.
pub mod vars {
    #![allow(clippy::all)]
    include!(concat!(env!("OUT_DIR"), "/variables.rs"));
}
use vars::Var;

/// The test model: its instance record (generated from the description,
/// `vars::Record`: λ, u with its derivatives, x's start, x, time) and
/// nothing of its own.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dahlquist {
    pub vars: vars::Record,
}

/// φ1(z) = (e^z − 1)/z, 1 at z = 0.
pub fn phi1(z: f64) -> f64 {
    if z == 0.0 {
        1.0
    } else {
        z.exp_m1() / z
    }
}

/// φ2(z) = (e^z − 1 − z)/z², by its series Σ z^k/(k+2)! near 0 (where
/// the difference cancels).
pub fn phi2(z: f64) -> f64 {
    if z.abs() > 0.5 {
        return (z.exp_m1() - z) / (z * z);
    }
    let (mut term, mut sum) = (0.5, 0.5);
    for k in 1..30 {
        term *= z / f64::from(k + 2);
        sum += term;
    }
    sum
}

impl Dahlquist {
    /// dx/dt = λ x + u, u along its derivative now.
    pub fn rate(&self) -> f64 {
        self.lambda() * self.x() + self.vars.inputs_now().u
    }

    /// The state x.
    pub fn x(&self) -> f64 {
        self.vars.x[vars::state::x]
    }

    /// λ.
    pub fn lambda(&self) -> f64 {
        self.vars.params.lambda
    }
}

impl fmi2_shell::Model for Dahlquist {
    type Var = Var;

    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 1;
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;

    fmi2_shell::record_access!(vars);

    fn from_start_values() -> Self {
        Dahlquist {
            vars: vars::Record::from_start_values(),
        }
    }

    fn check(_v: Var, _value: Value) -> Result<(), String> {
        Ok(())
    }

    /// λ from the record; u as it stands now along its derivative (where
    /// a step left it); x, its rate and time.
    fn get(&mut self, v: Var) -> Result<Value, String> {
        if v == Var::u {
            return Ok(Value::Real(self.vars.inputs_now().u));
        }
        if let Some(value) = self.vars.held_value(v) {
            return Ok(value);
        }
        Ok(Value::Real(match v {
            Var::time => self.vars.time,
            Var::x | Var::y => self.x(),
            Var::der_x => self.rate(),
            Var::lambda | Var::u => unreachable!("{v:?} is in the record"),
        }))
    }

    fn enter_initialization(&mut self, _exp: &Experiment) -> Result<(), String> {
        Ok(())
    }

    fn exit_initialization(&mut self, _exp: &Experiment, _log: &Logger) -> Result<(), String> {
        Ok(())
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx[vars::derivative::der_x] = self.rate();
        Ok(())
    }

    fn nominals(&self, out: &mut [f64]) {
        out.copy_from_slice(&vars::STATE_NOMINALS);
    }

    fn do_step(&mut self, t0: f64, h: f64, _log: &Logger) -> CallResult {
        let z = self.lambda() * h;
        let (u, du) = (self.vars.inputs_now().u, self.vars.rates.rate(0, t0));
        let x = z.exp() * self.x() + h * phi1(z) * u + h * h * phi2(z) * du;
        if !x.is_finite() {
            return Err(Failure::Discard(format!(
                "x would be {x:?} at t = {:?} (lambda h = {z:?}); the state stays at t = {t0:?}",
                t0 + h
            )));
        }
        self.vars.x[vars::state::x] = x;
        self.vars.time = t0 + h;
        Ok(())
    }

    /// Exact for any step: its "internal points" are the quarters of the
    /// step, for the intermediate update tests.
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        self.do_step(t0, h, log)?;
        for k in 1..4 {
            reached(t0 + h * f64::from(k) / 4.0);
        }
        Ok(())
    }

    /// Everything of it is the shell's: x, its start and the time (the
    /// record's `state_view`, the trait's default), u's derivative (the
    /// record's `check_input_rates`).
    fn validate(
        &mut self,
        _exp: &Experiment,
        _mode: Mode,
        _interface: Interface,
    ) -> Result<(), String> {
        Ok(())
    }

    fn output_derivative(&mut self, _v: Var, _order: i32) -> Result<f64, String> {
        Ok(self.rate())
    }

    /// Forward Euler's limit on dx/dt = λ x: 2/|λ| for λ < 0.
    fn explicit_step_limit(&mut self) -> Option<f64> {
        fmi2_shell::stability::forward_euler_limit([(self.lambda(), 0.0)])
    }

    /// The rows of the description's UNKNOWNS, [der(x), y]: the Jacobian
    /// [[λ, 1], [1, 0]] along the direction (the generated dispatch picks
    /// the rows the call asks for).
    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        vars::directional_rows(unknown, known, dv_known, dv_unknown, |d, _| {
            let (dx, du) = (d.dx[vars::state::x], d.du[vars::input::u]);
            Ok([self.lambda() * dx + du, dx])
        })
    }
}
