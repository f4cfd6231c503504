//! The common functions, the values and the Co-Simulation calls of the driver.

use fmi_sys::fmi2::*;

use super::{real, vr, Driver, Source, DISCARD, OK};
use crate::standard::State;

impl<S: Source> Driver<'_, '_, S> {
    // ---- common functions ----------------------------------------------

    pub(super) fn setup_experiment(&mut self) {
        let (td, tol) = (self.src.chance(70), real(self.src, None) * 1e-1);
        let start = if self.src.chance(60) {
            0.0
        } else {
            real(self.src, None)
        };
        let (sd, stop) = (self.src.chance(50), start + real(self.src, None));
        let (c, f) = (self.c, self.api());
        self.call(
            "fmi2SetupExperiment",
            format!("{td}, {tol:e}, {start:e}, {sd}, {stop:e}"),
            // SAFETY: our live instance.
            || unsafe { (f.fmi2SetupExperiment)(c, td.into(), tol, start, sd.into(), stop) },
        );
    }

    pub(super) fn enter_init(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2EnterInitializationMode", String::new(), || unsafe {
            (f.fmi2EnterInitializationMode)(c)
        });
        if s == OK && self.state != State::Error {
            self.state = State::Initialization;
        }
    }

    pub(super) fn exit_init(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2ExitInitializationMode", String::new(), || unsafe {
            (f.fmi2ExitInitializationMode)(c)
        });
        if s == OK {
            self.state = State::EventOrStepComplete;
            // Every Real is finite right after a successful initialisation.
            self.get_reals(&self.fmu.reals());
        }
    }

    pub(super) fn terminate(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2Terminate", String::new(), || unsafe {
            (f.fmi2Terminate)(c)
        });
        if s == OK {
            self.state = State::Terminated;
        }
    }

    pub(super) fn reset(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi2Reset", String::new(), || unsafe { (f.fmi2Reset)(c) });
        if s == OK {
            self.state = State::Instantiated;
        }
    }

    // ---- values --------------------------------------------------------

    pub(super) fn set_real(&mut self) {
        let n = 1 + self.src.below(3);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        let vals: Vec<f64> = vrs
            .iter()
            .map(|&v| real(self.src, self.fmu.info(v)))
            .collect();
        let (c, f) = (self.c, self.api());
        self.call("fmi2SetReal", format!("{vrs:?}, {vals:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
        });
    }

    pub(super) fn set_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        if self.src.chance(50) {
            let x = self.src.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN]);
            self.call("fmi2SetInteger", format!("[{v}], [{x}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2SetInteger)(c, &v, 1, &x) }
            });
        } else {
            let b = self.src.pick(&[0, 1, 2, -1]);
            self.call("fmi2SetBoolean", format!("[{v}], [{b}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2SetBoolean)(c, &v, 1, &b) }
            });
        }
    }

    pub(super) fn get_reals(&mut self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi2GetReal", format!("{vrs:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
        });
        self.finite("fmi2GetReal", s, &out);
        (s, out)
    }

    pub(super) fn get_real(&mut self) {
        let n = 1 + self.src.below(6);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        self.get_reals(&vrs);
    }

    pub(super) fn get_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        let mut x = 0;
        if self.src.chance(50) {
            self.call("fmi2GetInteger", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2GetInteger)(c, &v, 1, &mut x) }
            });
        } else {
            self.call("fmi2GetBoolean", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi2GetBoolean)(c, &v, 1, &mut x) }
            });
        }
    }

    // ---- Co-Simulation -------------------------------------------------

    /// The model's time, read without counting it as a call of the sequence.
    pub(super) fn time(&self) -> Option<f64> {
        let (vr, mut t) = (self.fmu.time_vr(), 0.0);
        // SAFETY: arrays of one element.
        let s = unsafe { (self.fmu.api.fmi2GetReal)(self.c, &vr, 1, &mut t) };
        (s == OK).then_some(t)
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
        let h = if h > self.fmu.max_step && within {
            self.fmu.max_step
        } else {
            h
        };
        self.step(t0, h);
    }

    /// fmi2DoStep(t0, h), counted, with the checks after a Discard: the
    /// instance is in stepFailed and fmi2LastSuccessfulTime lies in the step
    /// (returned with the status).
    pub(super) fn step(&mut self, t0: f64, h: f64) -> (fmi2Status, f64) {
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi2DoStep", format!("{t0:e}, {h:e}"), || {
            // SAFETY: our live instance.
            unsafe { (f.fmi2DoStep)(c, t0, h, 0) }
        });
        match s {
            OK if h >= 1e-3 => {
                self.stats.steps_ok += 1;
                self.stats.long_steps_ok += 1;
            }
            OK => self.stats.steps_ok += 1,
            DISCARD => self.stats.steps_discarded += 1,
            _ => {}
        }
        if s == DISCARD {
            self.state = State::ContinuousOrStepFailed;
            let mut last = f64::NAN;
            let s = self.call("fmi2GetRealStatus", "fmi2LastSuccessfulTime".into(), || {
                // SAFETY: our live instance, one writable Real.
                unsafe {
                    (f.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last)
                }
            });
            if s != OK || !(t0 <= last && last <= t0 + h) {
                self.fail(&format!("after a Discard, fmi2LastSuccessfulTime = {last} (status {s}) is not in [{t0}, {}]", t0 + h));
            }
            return (DISCARD, last);
        }
        (s, f64::NAN)
    }

    pub(super) fn status_calls(&mut self) {
        let (c, f) = (self.c, self.api());
        let kind = self.src.pick(&[
            fmi2StatusKind_fmi2DoStepStatus,
            fmi2StatusKind_fmi2PendingStatus,
            fmi2StatusKind_fmi2LastSuccessfulTime,
            fmi2StatusKind_fmi2Terminated,
            77,
        ]);
        let (mut r, mut b, mut i, mut st) = (0.0, 0, 0, 0);
        let mut sp: fmi2String = std::ptr::null();
        match self.src.below(5) {
            0 => {
                let s = self.call("fmi2GetRealStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetRealStatus)(c, kind, &mut r) }
                });
                self.finite("fmi2GetRealStatus", s, &[r]);
            }
            1 => {
                self.call("fmi2GetBooleanStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetBooleanStatus)(c, kind, &mut b) }
                });
            }
            2 => {
                self.call("fmi2GetIntegerStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetIntegerStatus)(c, kind, &mut i) }
                });
            }
            3 => {
                self.call("fmi2GetStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetStatus)(c, kind, &mut st) }
                });
            }
            _ => {
                self.call("fmi2GetStringStatus", format!("{kind}"), || {
                    // SAFETY: one writable value.
                    unsafe { (f.fmi2GetStringStatus)(c, kind, &mut sp) }
                });
            }
        }
    }
}
