//! FMI 2.0's table of calls, and the calls only FMI 2.0 has:
//! fmi2SetupExperiment, Integer and Boolean values, the status functions,
//! fmi2CancelStep, single-seed directional and output derivatives.

use fmi_sys::fmi2::*;

use super::Fmu;
use crate::generator::{vr, Described, Driver, Experiment, Source, State, OK};

impl<S: Source> Driver<'_, '_, Fmu, S> {
    /// One random call, half of the time the next call of an importer's
    /// progress.
    pub(super) fn table_call(&mut self) {
        if self.src.chance(50) {
            return self.progress();
        }
        match self.src.below(22) {
            0 => self.setup_experiment(),
            1 => self.enter_init(),
            2 => self.exit_init(),
            3 if self.src.chance(30) => self.terminate(),
            4 if self.src.chance(30) => self.reset(),
            5 | 6 => self.set_real(),
            7 => self.set_other(),
            8 | 9 => self.get_real(),
            10 => self.get_other(),
            11 | 12 => self.do_step(),
            13 => self.status_calls(),
            14 => self.get_state(),
            15 => self.set_or_free_state(),
            16 => self.serialise_and_mutate(),
            17 | 18 => self.me_call(),
            19 => self.unsupported_call(),
            _ => self.hostile(),
        }
    }

    /// One of the hostile cases.
    fn hostile(&mut self) {
        match self.src.below(5) {
            0 => self.corner(),
            1 => self.input_derivative_overrun(),
            2 => self.forge_state(),
            3 => self.extreme_seeds(),
            _ => self.foreign_pointer(),
        }
    }

    /// fmi2SetupExperiment before initialisation, input derivatives that
    /// carry an input past its bound before a Co-Simulation step.
    pub(super) fn own_progress(&mut self) -> bool {
        match self.state {
            State::Instantiated if self.src.chance(30) => self.setup_experiment(),
            State::EventOrStepComplete if !self.me && self.src.chance(10) => {
                self.input_derivative_overrun()
            }
            _ => return false,
        }
        true
    }

    /// After a Discard: fmi2GetRealStatus(fmi2LastSuccessfulTime), a
    /// counted call that must answer OK.
    pub(super) fn last_successful_time(&mut self) -> f64 {
        let (c, f, mut last) = (self.c, &self.fmu.api, f64::NAN);
        let s = self.call("fmi2GetRealStatus", "fmi2LastSuccessfulTime".into(), || {
            // SAFETY: our live instance, one writable Real.
            unsafe { (f.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) }
        });
        if s != OK {
            self.fail(&format!(
                "after a Discard, fmi2GetRealStatus(fmi2LastSuccessfulTime) returned {s}"
            ));
        }
        last
    }

    fn setup_experiment(&mut self) {
        let e = Experiment::draw(self.src);
        let (c, f) = (self.c, &self.fmu.api);
        self.call("fmi2SetupExperiment", e.to_string(), || {
            let (td, sd) = (e.tolerance_defined.into(), e.stop_defined.into());
            // SAFETY: our live instance.
            unsafe { (f.fmi2SetupExperiment)(c, td, e.tolerance, e.start, sd, e.stop) }
        });
    }

    fn set_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, &self.fmu.api);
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

    fn get_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, &self.fmu.api);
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

    /// fmi2Get*Status of every kind and one that does not exist.
    fn status_calls(&mut self) {
        let (c, f) = (self.c, &self.fmu.api);
        let kind = self.src.pick(&[
            fmi2StatusKind_fmi2DoStepStatus,
            fmi2StatusKind_fmi2PendingStatus,
            fmi2StatusKind_fmi2LastSuccessfulTime,
            fmi2StatusKind_fmi2Terminated,
            77,
        ]);
        let (mut r, mut b, mut i, mut st) = (0.0, 0, 0, 0);
        let mut sp: fmi2String = std::ptr::null();
        let detail = format!("{kind}");
        // SAFETY (each): our live instance, one writable value.
        match self.src.below(5) {
            0 => {
                let s = self.call("fmi2GetRealStatus", detail, || unsafe {
                    (f.fmi2GetRealStatus)(c, kind, &mut r)
                });
                self.finite("fmi2GetRealStatus", s, &[r]);
            }
            1 => {
                self.call("fmi2GetBooleanStatus", detail, || unsafe {
                    (f.fmi2GetBooleanStatus)(c, kind, &mut b)
                });
            }
            2 => {
                self.call("fmi2GetIntegerStatus", detail, || unsafe {
                    (f.fmi2GetIntegerStatus)(c, kind, &mut i)
                });
            }
            3 => {
                self.call("fmi2GetStatus", detail, || unsafe {
                    (f.fmi2GetStatus)(c, kind, &mut st)
                });
            }
            _ => {
                self.call("fmi2GetStringStatus", detail, || unsafe {
                    (f.fmi2GetStringStatus)(c, kind, &mut sp)
                });
            }
        }
    }

    /// A directional derivative of seed 1, an input derivative, an output
    /// derivative, fmi2CancelStep (no asynchronous steps: refused),
    /// event indicators (none), debug logging.
    fn unsupported_call(&mut self) {
        let (c, f) = (self.c, &self.fmu.api);
        let v = vr(self.src, self.fmu.n_vars());
        let (order, mut x, dv) = (1, 0.0, 1.0);
        // SAFETY (each): our live instance, arrays of one element (none
        // for the event indicators and the categories).
        match self.src.below(6) {
            0 => {
                let s = self.call(
                    "fmi2GetDirectionalDerivative",
                    format!("[{v}]"),
                    || unsafe { (f.fmi2GetDirectionalDerivative)(c, &v, 1, &v, 1, &dv, &mut x) },
                );
                self.finite("fmi2GetDirectionalDerivative", s, &[x]);
            }
            1 => {
                self.call("fmi2SetRealInputDerivatives", format!("[{v}]"), || unsafe {
                    (f.fmi2SetRealInputDerivatives)(c, &v, 1, &order, &dv)
                });
            }
            2 => {
                let s = self.call(
                    "fmi2GetRealOutputDerivatives",
                    format!("[{v}]"),
                    || unsafe { (f.fmi2GetRealOutputDerivatives)(c, &v, 1, &order, &mut x) },
                );
                self.finite("fmi2GetRealOutputDerivatives", s, &[x]);
            }
            3 => {
                self.call("fmi2CancelStep", String::new(), || unsafe {
                    (f.fmi2CancelStep)(c)
                });
            }
            4 => {
                let mut e = [0.0f64; 1];
                self.call("fmi2GetEventIndicators", "0".into(), || unsafe {
                    (f.fmi2GetEventIndicators)(c, e.as_mut_ptr(), 0)
                });
            }
            _ => {
                let on = i32::from(self.src.chance(50));
                self.call("fmi2SetDebugLogging", format!("{on}, all"), || unsafe {
                    (f.fmi2SetDebugLogging)(c, on, 0, std::ptr::null())
                });
            }
        }
    }
}
