//! The driver's ordinary calls of both versions: modes, Real values,
//! Co-Simulation steps.

use super::{
    real, vr, Call, Described, Driver, Experiment, Fmi, Source, State, Status, StepResults,
};
use super::{DISCARD, OK};

impl<F: Fmi, S: Source> Driver<'_, '_, F, S> {
    // ---- modes ---------------------------------------------------------

    /// With a random experiment where the version passes it here (FMI 3.0;
    /// FMI 2.0 passes it to fmi2SetupExperiment before, `fmi2/calls.rs`).
    pub(super) fn enter_init(&mut self) {
        let experiment = F::EXPERIMENT_AT_INIT.then(|| Experiment::draw(self.src));
        let detail = experiment.map_or(String::new(), |e| e.to_string());
        let s = self.invoke(detail, Call::EnterInitializationMode(experiment));
        if s == OK && self.state != State::Error {
            self.state = State::Initialization;
        }
    }

    pub(super) fn exit_init(&mut self) {
        if self.invoke(String::new(), Call::ExitInitializationMode) == OK {
            // Model Exchange: Event Mode; Co-Simulation: Step Mode.
            self.state = State::EventOrStepComplete;
            // Every Real is finite right after a successful initialisation.
            self.get_reals(&self.fmu.reals());
        }
    }

    pub(super) fn terminate(&mut self) {
        if self.invoke(String::new(), Call::Terminate) == OK {
            self.state = State::Terminated;
        }
    }

    pub(super) fn reset(&mut self) {
        if self.invoke(String::new(), Call::Reset) == OK {
            self.state = State::Instantiated;
        }
    }

    pub(super) fn enter_continuous_time_mode(&mut self) {
        if self.invoke(String::new(), Call::EnterContinuousTimeMode) == OK {
            self.state = State::ContinuousOrStepFailed;
        }
    }

    // ---- values --------------------------------------------------------

    /// Sets `vals` with nValues = `n_values` (FMI 3.0: the length of `vals`
    /// or, to be refused, one more; FMI 2.0 has no nValues).
    pub(super) fn set_reals(&mut self, vrs: &[u32], vals: &[f64], n_values: usize) -> Status {
        let names: Vec<&str> = vrs
            .iter()
            .map(|&v| self.fmu.info(v).map_or("?", |i| i.name))
            .collect();
        let mut buf = vals.to_vec();
        buf.push(0.0);
        let detail = format!("{names:?} = {vals:?}, nValues {n_values}");
        let call = Call::SetReal {
            vrs,
            values: &buf,
            n_values,
        };
        self.invoke(detail, call)
    }

    /// A few Reals, mostly of the table, hostile values among them; where
    /// the version has nValues, now and then a wrong count (refused).
    pub(super) fn set_real(&mut self) {
        let n = 1 + self.src.below(3);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        let vals: Vec<f64> = vrs
            .iter()
            .map(|&v| real(self.src, self.fmu.info(v)))
            .collect();
        let n_values = vals.len() + usize::from(F::HAS_N_VALUES && self.src.chance(3));
        self.set_reals(&vrs, &vals, n_values);
    }

    pub(super) fn get_reals(&mut self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = self.invoke(format!("{vrs:?}"), Call::GetReal(vrs, &mut out));
        self.finite(F::name(&Call::GetReal(&[], &mut [])), s, &out);
        (s, out)
    }

    pub(super) fn get_real(&mut self) {
        let n = 1 + self.src.below(6);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        self.get_reals(&vrs);
    }

    // ---- Co-Simulation -------------------------------------------------

    /// The model's time, read without counting it as a call of the sequence.
    pub(super) fn time(&self) -> Option<f64> {
        let (vr, mut t) = (self.fmu.time_vr(), [0.0]);
        // SAFETY: our live instance, arrays of one element.
        let s = unsafe { self.fmu.call(self.c, Call::GetReal(&[vr], &mut t)) };
        (s == OK).then_some(t[0])
    }

    pub(super) fn do_step(&mut self) {
        let t_now = if self.state == State::EventOrStepComplete && !self.me {
            self.time()
        } else {
            None
        };
        let t0 = match t_now {
            Some(t) if self.src.chance(90) => t,
            _ => real(self.src, None),
        };
        let h = match self.src.below(10) {
            0..=5 => 10f64.powi(-(self.src.below(6) as i32) - 3),
            6 => self
                .src
                .pick(&[0.0, -1e-3, f64::NAN, f64::INFINITY, 1e300, 4.94e-324]),
            _ => real(self.src, None).abs(),
        };
        let within = (t0 + h).abs() <= fmi2_shell::instance::MAX_TIME;
        let h = if h > self.fmu.max_step() && within {
            self.fmu.max_step()
        } else {
            h
        };
        self.step(t0, h);
    }

    /// DoStep(t0, h), counted, with its results checked: after OK, what
    /// FMI 3.0 reports ([`StepResults`]: the step's end, to the rounding of
    /// the shell's communication-point check, and no event, termination or
    /// early return); after Discard, the instance in stepFailed and the
    /// last successful time within the step (returned with the status).
    pub(super) fn step(&mut self, t0: f64, h: f64) -> (Status, f64) {
        // Set so that a version that reports nothing is recognised.
        let mut r = StepResults {
            event_handling_needed: true,
            terminate_simulation: true,
            early_return: true,
            last_successful_time: f64::NAN,
        };
        let s = self.invoke(format!("{t0:e}, {h:e}"), Call::DoStep(t0, h, &mut r));
        let end = t0 + h;
        match s {
            OK if F::REPORTS_STEP_RESULTS => {
                let last = r.last_successful_time;
                let near_end = (last - end).abs() <= 1e-9 * (1.0 + end.abs());
                if !near_end || r.event_handling_needed || r.terminate_simulation || r.early_return
                {
                    self.fail(&format!("DoStep OK with {r:?} (end {end:e})"));
                }
            }
            DISCARD => self.state = State::ContinuousOrStepFailed,
            _ => {}
        }
        match s {
            OK if h >= 1e-3 => {
                self.stats.steps_ok += 1;
                self.stats.long_steps_ok += 1;
            }
            OK => self.stats.steps_ok += 1,
            DISCARD => self.stats.steps_discarded += 1,
            _ => {}
        }
        if s != DISCARD {
            return (s, r.last_successful_time);
        }
        let last = F::last_successful_time(self, &r);
        if !(t0 <= last && last <= end) {
            self.fail(&format!(
                "after a Discard, the last successful time {last} is not in [{t0}, {end}]"
            ));
        }
        (DISCARD, last)
    }
}
