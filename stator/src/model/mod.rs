//! USMStator as a model of the generic FMI shell (`fmi2_shell::Model`):
//! the variables ([`variables`]), the switching events of the square wave
//! in Model Exchange, and Co-Simulation by exact propagation
//! ([`crate::exact`]): with the inputs held over a communication step the
//! stator is linear and time-invariant between switching instants, so a
//! step is a product of matrix exponentials, cached while ω and the step
//! length stay the same. Safe code; the shell does the C ABI.
#![forbid(unsafe_code)]
use fmi2_shell::{
    step_that_fits, CallResult, Category, Derived, Experiment, Failure, Interface, Logger, Mode,
    ModelDescription, Value,
};
use serde::{Deserialize, Serialize};

mod directional;
mod stability;
mod validate;
pub mod variables;
pub mod vars;

use crate::complex::C64;
use crate::exact::{self, Mat, NE, NI};
use crate::ledger;
use crate::params::{PhaseParams, Waveform};
use crate::{envelope, source};
use fmi2_shell::memo::{cached, cached_lru, cached_ref};
pub use variables::{Evaluated, Formulation, Inputs, Variables};
use vars::{state, Var, N_STATES};

/// What a cached transition matrix was computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key {
    omega: f64,
    tau: f64,
    /// Envelope: the contact's force gain g (0 for the instantaneous formulation).
    load: (f64, f64),
    phase: PhaseParams,
}

/// One cached transition matrix.
type Slot<const N: usize> = fmi2_shell::memo::Slot<Key, Mat<N>>;
/// The energy ledger's form matrices cached beside it ([`ledger::inst_forms`]).
type Forms = fmi2_shell::memo::Slot<Key, [Mat<NI>; 5]>;

/// Adds one interval's energies to the running integrals.
fn add(total: &mut ledger::Energies, step: ledger::Energies) {
    for (t, e) in total.iter_mut().zip(step) {
        *t += e;
    }
}

/// Transitions cached per envelope phase ([`cached_lru`]): coupled under a
/// Jacobi schedule, the envelope's steady state settles into a short cycle
/// in the last bits of |W| (periods of 2 and 3 steps seen), so the contact's
/// gain g cycles through a few values; one slot would recompute the
/// exponential on every step.
const ENVELOPE_SLOTS: usize = 4;

/// Most half periods of the square wave one Co-Simulation step may cross
/// (per phase): each is one exact propagation with its energy forms, so the
/// work of a doStep grows with h·f_s. 50 000 is 0.56 s at 45 kHz, 25 ms at
/// the 1 MHz bound of f_s: 10–20 ms of work in a release build (measured:
/// `cargo test --release -p usm_stator --test fuzz_sequences a_long`); with
/// a budget of 200 000 the fuzzer under AddressSanitizer saw a step within it
/// take 1.36 s, over its 1 s per call. Beyond it the step is refused with
/// fmi2Discard before any work, at its start (fmi2LastSuccessfulTime = t0):
/// a hostile or mistaken 300 s step must not hold the importer for seconds.
pub const MAX_SWITCHINGS: f64 = 50_000.0;

/// Derived data, not part of the FMU state (recomputed bit for bit from
/// it): held as a `Derived`, equal whatever it holds.
#[derive(Debug, Clone, Default)]
struct Cache {
    evaluated: Option<Evaluated>,
    /// Per phase (their parameters may differ): the fundamental source
    /// over the step.
    sine: [Slot<NI>; 2],
    sine_forms: [Forms; 2],
    /// Per phase, square wave: the whole step without a switching, and a
    /// whole half period.
    full: [Slot<NI>; 2],
    half: [Slot<NI>; 2],
    full_forms: [Forms; 2],
    half_forms: [Forms; 2],
    /// Envelope, per phase (the contact's gain differs between the modes),
    /// the latest [`ENVELOPE_SLOTS`] gains each ([`cached_lru`]).
    envelope: [[Slot<NE>; ENVELOPE_SLOTS]; 2],
}

/// One USMStator instance's model: everything that decides its future.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UsmStator {
    pub vars: Variables,
    #[serde(skip)]
    cache: Derived<Cache>,
}

impl UsmStator {
    fn invalidate(&mut self) {
        self.cache.0.evaluated = None;
    }

    fn evaluated(&mut self) -> Evaluated {
        if let Some(e) = self.cache.0.evaluated {
            return e;
        }
        let e = self.vars.evaluate();
        self.cache.0.evaluated = Some(e);
        e
    }

    /// The instantaneous formulation over h: each phase on its own (the
    /// phases are independent blocks), θ advanced exactly.
    fn step_instantaneous(&mut self, h: f64) {
        let (v, c) = (&mut self.vars, &mut self.cache.0);
        let d = v.inputs.drive();
        let (omega, theta0, xi) = (d.omega(), v.x[state::theta], v.inst_x());
        let half_period = std::f64::consts::PI / omega;
        for q in 0..2 {
            let ph = v.phase(q);
            let key = |omega, tau| Key {
                omega,
                tau,
                load: (0.0, 0.0),
                phase: ph,
            };
            let mut s = [0, 1, 2, 3].map(|k| xi[4 * q + k]);
            let th = d.phase_of(theta0, q);
            let f_d = v.inputs.f_d()[q];
            match v.waveform() {
                Waveform::Square => {
                    let energy = &mut v.energy;
                    let mut prop = |tau: f64, reuse: bool, z: &[f64; NI]| {
                        let (slot, forms) = match reuse {
                            true if tau == h => (&mut c.full[q], &mut c.full_forms[q]),
                            true if tau == half_period => (&mut c.half[q], &mut c.half_forms[q]),
                            _ => {
                                let (e, z1) = ledger::inst_energies_series(&ph, tau, z);
                                add(energy, e);
                                return z1;
                            }
                        };
                        let w =
                            cached_ref(forms, key(0.0, tau), || ledger::inst_forms(&ph, 0.0, tau));
                        add(energy, ledger::inst_energies_from_forms(w, z));
                        let make = || exact::inst_transition(&ph, 0.0, tau);
                        exact::apply(&cached(slot, key(0.0, tau), make), z)
                    };
                    let v_half = 0.5 * d.v_dc_of(q);
                    exact::square_phase_step(&mut s, f_d, (th, omega, h), v_half, &mut prop);
                }
                Waveform::Fundamental => {
                    let phi = cached(&mut c.sine[q], key(omega, h), || {
                        exact::inst_transition(&ph, omega, h)
                    });
                    let v_hat = source::fundamental_amplitude(d.v_dc_of(q));
                    let z0 = exact::sine_state(&s, f_d, v_hat, th);
                    let w = cached_ref(&mut c.sine_forms[q], key(omega, h), || {
                        ledger::inst_forms(&ph, omega, h)
                    });
                    add(&mut v.energy, ledger::inst_energies_from_forms(w, &z0));
                    exact::sine_phase_step(&mut s, f_d, v_hat, th, &phi);
                }
            }
            v.set_inst_phase(q, &s);
        }
        v.x[state::theta] = theta0 + omega * h;
    }

    /// The envelope formulation over h: the contact's coefficients held,
    /// their force turning with each mode ([`exact::envelope_force`]).
    fn step_envelope(&mut self, h: f64) {
        let (v, c) = (&mut self.vars, &mut self.cache.0);
        let inp = v.inputs.envelope();
        let omega = inp.drive.omega();
        let xe = v.env_x();
        let w0 = envelope::w_phasors(&xe);
        for q in 0..2 {
            let ph = v.phase(q);
            let coeff = C64::new(inp.coeffs.f_sin[q], inp.coeffs.f_cos[q]);
            let (g, f_held) = exact::envelope_force(coeff, w0[q]);
            let key = Key {
                omega,
                tau: h,
                load: (g.re, g.im),
                phase: ph,
            };
            let phi = cached_lru(&mut c.envelope[q], key, || {
                exact::env_transition(&ph, omega, g, h)
            });
            let mut z = [0, 1, 2, 3].map(|k| xe[4 * q + k]);
            let v_s = source::phasor(&inp.drive, q);
            let e = ledger::env_energies_modal(&ph, omega, g, &z, (v_s, f_held), h).unwrap_or_else(
                || {
                    let z0 = [z[0], z[1], z[2], z[3], v_s.re, v_s.im, f_held.re, f_held.im];
                    let m = exact::env_matrix(&ph, omega, g);
                    ledger::env_energies(&ph, omega, g, &m, &ledger::env_gram(&m, h, &z0))
                },
            );
            add(&mut v.energy, e);
            exact::envelope_phase_step(&mut z, v_s, f_held, &phi);
            v.set_env_phase(q, &z);
        }
        v.x[state::theta] = xe[envelope::THETA] + omega * h;
    }
}

impl UsmStator {
    /// [`MAX_SWITCHINGS`] for the square wave of the instantaneous
    /// formulation (the fundamental and the envelope cost the same for any h).
    fn within_switching_budget(&self, h: f64) -> CallResult {
        let v = &self.vars;
        if v.formulation() != Formulation::Instantaneous || v.waveform() != Waveform::Square {
            return Ok(());
        }
        let half_periods = h * v.inputs.drive().omega() / std::f64::consts::PI;
        if half_periods <= MAX_SWITCHINGS {
            return Ok(());
        }
        Err(Failure::Discard(format!(
            "a step of {h} s crosses {half_periods:.3e} half periods of the square wave, more than the {MAX_SWITCHINGS:.0} one doStep may (each is an exact propagation); the step was not taken (fmi2LastSuccessfulTime = its start): use steps of at most {max:e} s",
            max = step_that_fits(MAX_SWITCHINGS * std::f64::consts::PI / v.inputs.drive().omega())
        )))
    }

    /// The longest step whose exponentials stay within
    /// [`exact::MAX_EXPONENT_NORM`] at the current parameters, inputs and
    /// (envelope: the contact's gain) states.
    fn max_exponent_step(&self) -> f64 {
        let v = &self.vars;
        let omega = v.inputs.drive().omega();
        match v.formulation() {
            Formulation::Instantaneous => (0..2)
                .map(|q| exact::inst_max_step(&v.phase(q), v.waveform(), omega))
                .fold(f64::INFINITY, f64::min),
            Formulation::Envelope => exact::env_max_step(
                &v.params().phase,
                omega,
                &v.inputs.envelope().coeffs,
                &v.env_x(),
            ),
        }
    }

    /// Why a step from the current state ended with `name` not finite: the
    /// exponentials were refused beyond [`exact::MAX_EXPONENT_NORM`] (NaN),
    /// or the inputs drive the stator without bound.
    fn unbounded_step(&self, name: &str, h: f64) -> Failure {
        let max = self.max_exponent_step();
        let taken = "the step was not taken (fmi2LastSuccessfulTime = its start, state unchanged)";
        if h > max {
            let gain = match self.vars.formulation() {
                Formulation::Envelope => " (the envelope's contact gain, coefficient/|W| at the step's start, counts: coefficients held at a vanishing amplitude make it unbounded)",
                Formulation::Instantaneous => "",
            };
            return Failure::Discard(format!(
                "a step of {h} s would exponentiate the stator's propagation beyond the balanced norm {:e} (the squarings' rounding would pass 1e-4 of an undamped oscillation); {taken}: use steps of at most {:e} s at these parameters and inputs{gain}",
                exact::MAX_EXPONENT_NORM,
                step_that_fits(max)
            ));
        }
        Failure::Discard(format!(
            "{name} is not finite at the end of a step of {h} s: the inputs drive the stator without bound (a contact coefficient F_d*_cos > 0 feeds the modes energy); {taken}"
        ))
    }

    /// The first state or integrated energy that is not finite after a
    /// step, by name: inputs that drive the stator without bound (an
    /// envelope contact coefficient in phase with the velocity that feeds
    /// the modes energy, F_d*_cos > 0, grows them exponentially).
    fn first_non_finite(&self) -> Option<&'static str> {
        let v = &self.vars;
        let k = v.x.iter().chain(&v.energy).position(|x| !x.is_finite())?;
        let d = &vars::DESCRIPTION;
        Some(match d.states.get(k) {
            Some(&vr) => d.variables[vr as usize].name,
            None => variables::ENERGIES[k - d.states.len()].info().name,
        })
    }

    /// E at a step's start minus E at the last step's end, into E_retune:
    /// the envelope's E = ¼(…+ ω²(L|Q|² + m|W|²)) follows a new f_s at
    /// the same phasors (a jump the envelope equation does not see; the
    /// instantaneous E depends on the states alone, so it never jumps).
    fn book_retune(&mut self) {
        if let Some(end) = self.vars.e_end {
            let now = self.vars.stored_energy();
            self.vars.energy[variables::RETUNE] += now - end;
        }
    }
}

impl fmi2_shell::Model for UsmStator {
    type Var = Var;

    fn description() -> &'static ModelDescription {
        &vars::DESCRIPTION
    }

    fn from_start_values() -> Self {
        UsmStator {
            vars: Variables::from_start_values(),
            cache: Derived::default(),
        }
    }

    fn time(&self) -> f64 {
        self.vars.time
    }

    fn set_time(&mut self, t: f64) {
        self.vars.time = t;
        self.invalidate();
    }

    fn check(v: Var, value: Value) -> Result<(), String> {
        Variables::check(v, value)
    }

    fn get(&mut self, v: Var) -> Result<Value, String> {
        let e = self.evaluated();
        Ok(self.vars.get(v, &e))
    }

    fn set(&mut self, v: Var, value: Value) {
        self.vars.set(v, value);
        self.invalidate();
    }

    fn enter_initialization(&mut self, exp: &Experiment) -> Result<(), String> {
        self.vars.time = exp.start_time;
        self.invalidate();
        Ok(())
    }

    fn exit_initialization(&mut self, _exp: &Experiment, log: &Logger) -> Result<(), String> {
        self.vars.update_levels();
        // E at initialisation: a change of f_s before the first step is a
        // retuning too (E_retune)
        self.vars.e_end = Some(self.vars.stored_energy());
        self.invalidate();
        let v = &self.vars;
        log.log(
            Category::Events,
            &format!(
                "initialised: formulation {:?}, waveform {:?}, f_s = {} Hz, V_dc = {} V, theta = {} rad",
                v.params.formulation, v.params.waveform, v.inputs.f_s, v.inputs.v_dc, v.x[state::theta]
            ),
        );
        Ok(())
    }

    fn continuous_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        x.copy_from_slice(&self.vars.x);
        Ok(())
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.vars.x.copy_from_slice(x);
        self.invalidate();
    }

    fn derivatives(&mut self, dx: &mut [f64]) -> Result<(), String> {
        dx.copy_from_slice(&self.evaluated().dx);
        Ok(())
    }

    /// Exact propagation from `t0` to `t0 + h` with the inputs held.
    fn do_step(&mut self, t0: f64, h: f64, _log: &Logger) -> CallResult {
        if let Err(e) = self.within_switching_budget(h) {
            // the step's start is where it stopped (the shell lets t0 differ
            // from the model's time by rounding)
            self.vars.time = t0;
            return Err(e);
        }
        let before = self.vars.clone();
        if h > 0.0 {
            self.book_retune();
            match self.vars.formulation() {
                Formulation::Instantaneous => self.step_instantaneous(h),
                Formulation::Envelope => self.step_envelope(h),
            }
        }
        // the exponentials refuse beyond exact::MAX_EXPONENT_NORM with NaN:
        // checked on the result, so a step costs no norm beforehand
        if let Some(name) = self.first_non_finite() {
            (self.vars, self.vars.time) = (before, t0);
            self.invalidate();
            return Err(self.unbounded_step(name, h));
        }
        self.vars.time = t0 + h;
        self.vars.update_levels();
        self.invalidate();
        if h > 0.0 {
            self.vars.e_end = Some(self.vars.stored_energy());
        }
        Ok(())
    }

    /// The square wave's switching instants inside the step are its
    /// internal points (FMI 3.0's intermediate update).
    fn do_step_reporting(
        &mut self,
        t0: f64,
        h: f64,
        log: &Logger,
        reached: &mut dyn FnMut(f64),
    ) -> CallResult {
        // (a step beyond the switching budget is refused by do_step)
        let within = self.within_switching_budget(h).is_ok();
        let instants = match within {
            true => self.vars.switching_instants(t0 + h),
            false => Vec::new(),
        };
        self.do_step(t0, h, log)?;
        instants.into_iter().for_each(reached);
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        self.directional(unknown, known, dv_known, dv_unknown)
    }

    fn explicit_step_limit(&mut self) -> Option<f64> {
        self.forward_euler_limit()
    }

    /// The square wave's switching instants are time events: the level
    /// after the current instant, and the next instant.
    fn new_discrete_states(&mut self) -> Option<f64> {
        if !self.vars.switches() {
            return None;
        }
        self.vars.update_levels();
        self.invalidate();
        Some(self.vars.next_switch_time())
    }

    /// Checks every field of a restored or deserialised state and their
    /// consistency (`validate.rs`: `check_fields`); the cached propagators are
    /// dropped (derived data, rebuilt on the next step).
    fn validate(
        &mut self,
        _exp: &Experiment,
        mode: Mode,
        interface: Interface,
    ) -> Result<(), String> {
        self.invalidate();
        validate::check_fields(self, mode, interface)
    }
}

const _: () = assert!(N_STATES == 17);
// No input or output derivatives: the trait's defaults (order 0) are the XML's.
const _: () = assert!(!vars::CAN_INTERPOLATE_INPUTS && vars::MAX_OUTPUT_DERIVATIVE_ORDER == 0);

#[cfg(test)]
mod tests;
