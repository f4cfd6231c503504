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

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Dahlquist {
    pub t: f64,
    pub lambda: f64,
    pub u: f64,
    pub x: f64,
    /// du/dt from fmi2SetRealInputDerivatives (0 after fmi2SetReal of u).
    pub du: f64,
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
    /// dx/dt = λ x + u.
    pub fn rate(&self) -> f64 {
        self.lambda * self.x + self.u
    }
}

impl fmi2_shell::Model for Dahlquist {
    type Var = Var;

    const MAX_INPUT_DERIVATIVE_ORDER: i32 = 1;
    const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

    const DESCRIPTION: &'static ModelDescription = &vars::DESCRIPTION;

    fn from_start_values() -> Self {
        let start = |v: Var| v.info().start.unwrap_or(0.0);
        Dahlquist {
            t: 0.0,
            lambda: start(Var::lambda),
            u: start(Var::u),
            x: start(Var::x),
            du: 0.0,
        }
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn state_mut(&mut self) -> fmi2_shell::StateMut<'_> {
        fmi2_shell::StateMut {
            time: &mut self.t,
            x: std::slice::from_mut(&mut self.x),
        }
    }

    fn check(_v: Var, _value: Value) -> Result<(), String> {
        Ok(())
    }

    fn get(&mut self, v: Var) -> Result<Value, String> {
        Ok(Value::Real(match v {
            Var::time => self.t,
            Var::lambda => self.lambda,
            Var::u => self.u,
            Var::x | Var::y => self.x,
            Var::der_x => self.rate(),
        }))
    }

    fn set(&mut self, v: Var, value: Value) {
        let x = value.as_f64();
        match v {
            Var::lambda => self.lambda = x,
            Var::u => {
                self.u = x;
                self.du = 0.0;
            }
            Var::x => self.x = x,
            Var::time | Var::der_x | Var::y => unreachable!("{v:?} is not settable"),
        }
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
        let z = self.lambda * h;
        let x = z.exp() * self.x + h * phi1(z) * self.u + h * h * phi2(z) * self.du;
        if !x.is_finite() {
            return Err(Failure::Discard(format!(
                "x would be {x:?} at t = {:?} (lambda h = {z:?}); the state stays at t = {t0:?}",
                t0 + h
            )));
        }
        self.x = x;
        self.u += self.du * h;
        self.t = t0 + h;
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

    /// Its one state is its own start value before initialisation (the
    /// setter sets x itself); no integrals.
    fn state_view(&self, _interface: Interface) -> Option<fmi2_shell::StateView<'_>> {
        let x = std::slice::from_ref(&self.x);
        Some(fmi2_shell::StateView {
            x,
            start: x,
            integrals: &[],
            integrating: false,
            integrated_where: "nowhere",
        })
    }

    /// x is the shell's ([`Self::state_view`]).
    fn validate(
        &mut self,
        _exp: &Experiment,
        _mode: Mode,
        _interface: Interface,
    ) -> Result<(), String> {
        for (name, v) in [("t", self.t), ("du", self.du)] {
            if !v.is_finite() {
                return Err(format!("{name} = {v:?} is not finite"));
            }
        }
        Ok(())
    }

    fn set_input_derivative(&mut self, _v: Var, _order: i32, value: f64) {
        self.du = value;
    }

    /// u over the step from the current time t0: u + u′ (t − t0).
    fn input_polynomial(&self, v: Var) -> Option<fmi2_shell::Polynomial> {
        (v == Var::u).then_some(fmi2_shell::Polynomial {
            u: self.u,
            d: [self.du, 0.0],
            t_ref: self.t,
        })
    }

    fn output_derivative(&mut self, _v: Var, _order: i32) -> Result<f64, String> {
        Ok(self.rate())
    }

    /// Forward Euler's limit on dx/dt = λ x: 2/|λ| for λ < 0.
    fn explicit_step_limit(&mut self) -> Option<f64> {
        fmi2_shell::stability::forward_euler_limit([(self.lambda, 0.0)])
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
            Ok([self.lambda * dx + du, dx])
        })
    }
}
