//! The Model Exchange calls of the driver, and the functions this FMU does not support.

use fmi_sys::fmi2::*;

use super::{real, vr, Driver, Source, ERROR, OK};
use crate::standard::State;

impl<S: Source> Driver<'_, '_, S> {
    // ---- Model Exchange ------------------------------------------------

    pub(super) fn me_call(&mut self) {
        let (c, f) = (self.c, self.api());
        let nx = self.nx();
        match self.src.below(9) {
            0 => {
                let s = self.call("fmi2EnterEventMode", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2EnterEventMode)(c) }
                });
                if s == OK {
                    self.state = State::EventOrStepComplete;
                }
            }
            1 => {
                let mut info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 0,
                    terminateSimulation: 0,
                    nominalsOfContinuousStatesChanged: 0,
                    valuesOfContinuousStatesChanged: 0,
                    nextEventTimeDefined: 0,
                    nextEventTime: 0.0,
                };
                self.call("fmi2NewDiscreteStates", String::new(), || {
                    // SAFETY: one writable event info.
                    unsafe { (f.fmi2NewDiscreteStates)(c, &mut info) }
                });
            }
            2 => {
                let s = self.call("fmi2EnterContinuousTimeMode", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2EnterContinuousTimeMode)(c) }
                });
                if s == OK {
                    self.state = State::ContinuousOrStepFailed;
                }
            }
            3 => {
                let t = real(self.src, None);
                self.call("fmi2SetTime", format!("{t:e}"), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2SetTime)(c, t) }
                });
            }
            4 => {
                let states = self.fmu.desc.states;
                let x: Vec<f64> = (0..nx)
                    .map(|k| {
                        let info = states.get(k).and_then(|&v| self.fmu.info(v));
                        real(self.src, info)
                    })
                    .collect();
                let s = self.call("fmi2SetContinuousStates", format!("{x:?}"), || {
                    // SAFETY: nx readable Reals.
                    unsafe { (f.fmi2SetContinuousStates)(c, x.as_ptr(), nx) }
                });
                self.right_length("fmi2SetContinuousStates", nx, s);
            }
            5 => self.me_read("fmi2GetDerivatives", nx, f.fmi2GetDerivatives),
            6 => self.me_read("fmi2GetContinuousStates", nx, f.fmi2GetContinuousStates),
            7 => self.me_read(
                "fmi2GetNominalsOfContinuousStates",
                nx,
                f.fmi2GetNominalsOfContinuousStates,
            ),
            _ => {
                let (mut e, mut t) = (0, 0);
                self.call("fmi2CompletedIntegratorStep", String::new(), || {
                    // SAFETY: two writable Booleans.
                    unsafe { (f.fmi2CompletedIntegratorStep)(c, 1, &mut e, &mut t) }
                });
            }
        }
    }

    /// The length of a state vector: mostly the model's, sometimes one
    /// off or zero (which the FMU must refuse).
    pub(super) fn nx(&mut self) -> usize {
        let n = self.fmu.desc.n_states;
        match self.src.below(10) {
            0 => n + 1,
            1 => n.saturating_sub(1),
            2 => 0,
            _ => n,
        }
    }

    /// A state vector of the wrong length is refused, whatever the state.
    pub(super) fn right_length(&mut self, f: &str, nx: usize, s: fmi2Status) {
        if nx != self.fmu.desc.n_states && s != ERROR {
            self.fail(&format!("{f} with nx = {nx} returned {s}"));
        }
        if s == OK {
            self.stats.state_vectors_ok += 1;
        }
    }

    pub(super) fn me_read(
        &mut self,
        f: &str,
        nx: usize,
        func: unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status,
    ) {
        let c = self.c;
        let mut buf = vec![0.0; nx];
        // SAFETY: nx writable Reals.
        let s = self.call(f, format!("nx = {nx}"), || unsafe {
            func(c, buf.as_mut_ptr(), nx)
        });
        self.finite(f, s, &buf);
        self.right_length(f, nx, s);
    }

    pub(super) fn unsupported_call(&mut self) {
        let (c, f) = (self.c, self.api());
        let v = vr(self.src, self.fmu.n_vars());
        let (order, mut x, dv) = (1, 0.0, 1.0);
        match self.src.below(6) {
            0 => {
                let s = self.call("fmi2GetDirectionalDerivative", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2GetDirectionalDerivative)(c, &v, 1, &v, 1, &dv, &mut x) }
                });
                self.finite("fmi2GetDirectionalDerivative", s, &[x]);
            }
            1 => {
                self.call("fmi2SetRealInputDerivatives", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2SetRealInputDerivatives)(c, &v, 1, &order, &dv) }
                });
            }
            2 => {
                let s = self.call("fmi2GetRealOutputDerivatives", format!("[{v}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi2GetRealOutputDerivatives)(c, &v, 1, &order, &mut x) }
                });
                self.finite("fmi2GetRealOutputDerivatives", s, &[x]);
            }
            3 => {
                self.call("fmi2CancelStep", String::new(), || {
                    // SAFETY: our live instance.
                    unsafe { (f.fmi2CancelStep)(c) }
                });
            }
            4 => {
                let mut e = [0.0f64; 1];
                self.call("fmi2GetEventIndicators", "0".into(), || {
                    // SAFETY: zero elements.
                    unsafe { (f.fmi2GetEventIndicators)(c, e.as_mut_ptr(), 0) }
                });
            }
            _ => {
                let on = i32::from(self.src.chance(50));
                self.call("fmi2SetDebugLogging", format!("{on}, all"), || {
                    // SAFETY: no categories.
                    unsafe { (f.fmi2SetDebugLogging)(c, on, 0, std::ptr::null()) }
                });
            }
        }
    }
}
