//! The FMI 3.0 driver's ordinary calls: modes, values of every type this
//! FMU has (and some it has not), steps, Model Exchange, derivatives and
//! the functions this FMU does not support.

use std::ptr::null;

use fmi_sys::fmi3::*;

use super::{Driver3, Source, State3, DISCARD, ERROR, OK};
use crate::generator::{real, vr};
use fmi2_shell::VarType;

impl<S: Source> Driver3<'_, '_, S> {
    // ---- modes ---------------------------------------------------------

    pub(super) fn enter_init(&mut self) {
        let (td, tol) = (self.src.chance(70), real(self.src, None) * 1e-1);
        let start = if self.src.chance(60) {
            0.0
        } else {
            real(self.src, None)
        };
        let (sd, stop) = (self.src.chance(50), start + real(self.src, None));
        let (c, f) = (self.c, self.api());
        let s = self.call(
            "fmi3EnterInitializationMode",
            format!("{td}, {tol:e}, {start:e}, {sd}, {stop:e}"),
            // SAFETY: our live instance.
            || unsafe { (f.fmi3EnterInitializationMode)(c, td, tol, start, sd, stop) },
        );
        if s == OK && self.state != State3::Error {
            self.state = State3::Initialization;
        }
    }

    pub(super) fn exit_init(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi3ExitInitializationMode", String::new(), || unsafe {
            (f.fmi3ExitInitializationMode)(c)
        });
        if s == OK {
            // Model Exchange: Event Mode; Co-Simulation: Step Mode.
            self.state = State3::EventOrStep;
            // Every Float64 is finite right after a successful initialisation.
            self.get_float64s(&self.fmu.of_type(VarType::Real));
        }
    }

    pub(super) fn terminate(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi3Terminate", String::new(), || unsafe {
            (f.fmi3Terminate)(c)
        });
        if s == OK {
            self.state = State3::Terminated;
        }
    }

    pub(super) fn reset(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi3Reset", String::new(), || unsafe { (f.fmi3Reset)(c) });
        if s == OK {
            self.state = State3::Instantiated;
        }
    }

    pub(super) fn enter_continuous_time_mode(&mut self) {
        let (c, f) = (self.c, self.api());
        // SAFETY: our live instance.
        let s = self.call("fmi3EnterContinuousTimeMode", String::new(), || unsafe {
            (f.fmi3EnterContinuousTimeMode)(c)
        });
        if s == OK {
            self.state = State3::ContinuousOrDiscarded;
        }
    }

    // ---- values --------------------------------------------------------

    /// fmi3SetFloat64 of `vals` with nValues = `n_values` (the length of
    /// `vals` or, to be refused, one more).
    pub(super) fn set_float64s(
        &mut self,
        vrs: &[u32],
        vals: &[f64],
        n_values: usize,
    ) -> fmi3Status {
        let (c, f) = (self.c, self.api());
        let names: Vec<&str> = vrs
            .iter()
            .map(|&v| self.fmu.info(v).map_or("?", |i| i.name))
            .collect();
        let mut buf = vals.to_vec();
        buf.push(0.0);
        self.call(
            "fmi3SetFloat64",
            format!("{names:?} = {vals:?}, nValues {n_values}"),
            || {
                // SAFETY: arrays of nvr elements (buf one more).
                unsafe { (f.fmi3SetFloat64)(c, vrs.as_ptr(), vrs.len(), buf.as_ptr(), n_values) }
            },
        )
    }

    pub(super) fn set_float64(&mut self) {
        let n = 1 + self.src.below(3);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        let vals: Vec<f64> = vrs
            .iter()
            .map(|&v| real(self.src, self.fmu.info(v)))
            .collect();
        // nValues = nvr, or now and then a wrong count (refused)
        let n_values = vals.len() + usize::from(self.src.chance(3));
        self.set_float64s(&vrs, &vals, n_values);
    }

    pub(super) fn set_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        match self.src.below(4) {
            0 => {
                let x = self.src.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN]);
                self.call("fmi3SetInt32", format!("[{v}], [{x}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3SetInt32)(c, &v, 1, &x, 1) }
                });
            }
            1 => {
                let x = self
                    .src
                    .pick(&[0i64, 1, 2, 3, -1, i64::MAX, i64::MIN, 1 << 40]);
                self.call("fmi3SetInt64", format!("[{v}], [{x}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3SetInt64)(c, &v, 1, &x, 1) }
                });
            }
            2 => {
                let b = self.src.chance(50);
                self.call("fmi3SetBoolean", format!("[{v}], [{b}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3SetBoolean)(c, &v, 1, &b, 1) }
                });
            }
            _ => {
                // a type this FMU has no variable of
                let x = 1.5f32;
                self.call("fmi3SetFloat32", format!("[{v}], [{x}]"), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3SetFloat32)(c, &v, 1, &x, 1) }
                });
            }
        }
    }

    pub(super) fn get_float64s(&mut self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi3GetFloat64", format!("{vrs:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) }
        });
        self.finite("fmi3GetFloat64", s, &out);
        (s, out)
    }

    pub(super) fn get_float64(&mut self) {
        let n = 1 + self.src.below(6);
        let vrs: Vec<u32> = (0..n).map(|_| vr(self.src, self.fmu.n_vars())).collect();
        self.get_float64s(&vrs);
    }

    pub(super) fn get_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, self.api());
        let (mut i, mut j, mut b, mut u) = (0i32, 0i64, false, 0u8);
        match self.src.below(4) {
            0 => self.call("fmi3GetInt32", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi3GetInt32)(c, &v, 1, &mut i, 1) }
            }),
            1 => self.call("fmi3GetInt64", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi3GetInt64)(c, &v, 1, &mut j, 1) }
            }),
            2 => self.call("fmi3GetBoolean", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi3GetBoolean)(c, &v, 1, &mut b, 1) }
            }),
            _ => self.call("fmi3GetUInt8", format!("[{v}]"), || {
                // SAFETY: arrays of one element.
                unsafe { (f.fmi3GetUInt8)(c, &v, 1, &mut u, 1) }
            }),
        };
    }

    // ---- Co-Simulation -------------------------------------------------

    /// The model's time, read without counting it as a call of the sequence.
    pub(super) fn time(&self) -> Option<f64> {
        let (vr, mut t) = (self.fmu.time_vr(), 0.0);
        // SAFETY: arrays of one element.
        let s = unsafe { (self.fmu.api.fmi3GetFloat64)(self.c, &vr, 1, &mut t, 1) };
        (s == OK).then_some(t)
    }

    pub(super) fn do_step(&mut self) {
        let t_now = if self.state == State3::EventOrStep && !self.me {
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

    /// fmi3DoStep(t0, h), counted, with its results checked: no event,
    /// termination or early return; lastSuccessfulTime the step's end
    /// after OK (to the rounding of the shell's communication-point check)
    /// and within the step after a Discard.
    pub(super) fn step(&mut self, t0: f64, h: f64) -> (fmi3Status, f64) {
        let (c, f) = (self.c, self.api());
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = self.call("fmi3DoStep", format!("{t0:e}, {h:e}"), || {
            // SAFETY: our live instance, four writable results.
            unsafe { (f.fmi3DoStep)(c, t0, h, false, &mut ev, &mut term, &mut early, &mut last) }
        });
        let end = t0 + h;
        let near_end = (last - end).abs() <= 1e-9 * (1.0 + end.abs());
        match s {
            OK if !near_end || ev || term || early => self.fail(&format!(
                "fmi3DoStep OK with lastSuccessfulTime {last:e} (end {end:e}), event {ev}, terminate {term}, early {early}"
            )),
            DISCARD if !(t0 <= last && last <= end) => self.fail(&format!(
                "after a Discard, lastSuccessfulTime = {last} is not in [{t0}, {end}]"
            )),
            OK if h >= 1e-3 => {
                self.stats.steps_ok += 1;
                self.stats.long_steps_ok += 1;
            }
            OK => self.stats.steps_ok += 1,
            DISCARD => {
                self.stats.steps_discarded += 1;
                self.state = State3::ContinuousOrDiscarded;
            }
            _ => {}
        }
        (s, last)
    }

    // ---- Model Exchange ------------------------------------------------

    fn nx(&mut self) -> usize {
        if self.src.chance(5) {
            self.src.pick(&[0, 1, 7, 1000])
        } else {
            self.fmu.desc.n_states
        }
    }

    pub(super) fn me_call(&mut self) {
        let (c, f) = (self.c, self.api());
        match self.src.below(9) {
            0 => {
                // SAFETY: our live instance.
                let s = self.call("fmi3EnterEventMode", String::new(), || unsafe {
                    (f.fmi3EnterEventMode)(c)
                });
                if s == OK {
                    self.state = State3::EventOrStep;
                }
            }
            1 => {
                let mut b = [false; 5];
                let mut next = 0.0;
                let [b0, b1, b2, b3, b4] = &mut b;
                self.call("fmi3UpdateDiscreteStates", String::new(), || {
                    // SAFETY: six writable results.
                    unsafe { (f.fmi3UpdateDiscreteStates)(c, b0, b1, b2, b3, b4, &mut next) }
                });
            }
            2 => self.enter_continuous_time_mode(),
            3 => {
                let t = real(self.src, None);
                // SAFETY: our live instance.
                self.call("fmi3SetTime", format!("{t:e}"), || unsafe {
                    (f.fmi3SetTime)(c, t)
                });
            }
            4 => self.set_continuous_states(),
            5 => {
                let (mut enter, mut term) = (true, true);
                self.call("fmi3CompletedIntegratorStep", String::new(), || {
                    // SAFETY: two writable results.
                    unsafe { (f.fmi3CompletedIntegratorStep)(c, true, &mut enter, &mut term) }
                });
            }
            6 => {
                let nx = self.nx();
                self.me_read(
                    "fmi3GetContinuousStateDerivatives",
                    nx,
                    f.fmi3GetContinuousStateDerivatives,
                );
            }
            7 => {
                let nx = self.nx();
                self.me_read("fmi3GetContinuousStates", nx, f.fmi3GetContinuousStates);
            }
            _ => {
                let nx = self.nx();
                self.me_read(
                    "fmi3GetNominalsOfContinuousStates",
                    nx,
                    f.fmi3GetNominalsOfContinuousStates,
                );
            }
        }
    }

    fn set_continuous_states(&mut self) {
        let nx = self.nx();
        let states = self.fmu.desc.states;
        let x: Vec<f64> = (0..nx)
            .map(|k| real(self.src, states.get(k).and_then(|&v| self.fmu.info(v))))
            .collect();
        let (c, f) = (self.c, self.api());
        let s = self.call("fmi3SetContinuousStates", format!("{x:?}"), || {
            // SAFETY: an array of nx elements.
            unsafe { (f.fmi3SetContinuousStates)(c, x.as_ptr(), x.len()) }
        });
        if s == OK {
            self.stats.state_vectors_ok += 1;
        }
    }

    fn me_read(
        &mut self,
        name: &str,
        nx: usize,
        read: unsafe extern "C" fn(fmi3Instance, *mut f64, usize) -> fmi3Status,
    ) {
        let mut out = vec![0.0; nx];
        let c = self.c;
        let s = self.call(name, format!("nx {nx}"), || {
            // SAFETY: an array of nx elements.
            unsafe { read(c, out.as_mut_ptr(), nx) }
        });
        self.finite(name, s, &out);
        if s == OK && nx > 0 {
            self.stats.state_vectors_ok += 1;
        }
    }

    // ---- the rest ------------------------------------------------------

    /// Output derivatives, dependencies, event indicators, debug logging,
    /// and the functions this FMU does not support (clocks, configuration
    /// mode, Scheduled Execution): refused with fmi3Error, nothing else.
    pub(super) fn other_call(&mut self) {
        let (c, f) = (self.c, self.api());
        let v = vr(self.src, self.fmu.n_vars());
        match self.src.below(8) {
            0 => {
                let order = self.src.pick(&[0, 1, 2, 3, -1]);
                let mut x = 0.0;
                let s = self.call(
                    "fmi3GetOutputDerivatives",
                    format!("[{v}], order {order}"),
                    || {
                        // SAFETY: arrays of one element.
                        unsafe { (f.fmi3GetOutputDerivatives)(c, &v, 1, &order, &mut x, 1) }
                    },
                );
                self.finite("fmi3GetOutputDerivatives", s, &[x]);
            }
            1 => {
                let mut n = 0usize;
                self.call(
                    "fmi3GetNumberOfVariableDependencies",
                    format!("{v}"),
                    || {
                        // SAFETY: one writable count.
                        unsafe { (f.fmi3GetNumberOfVariableDependencies)(c, v, &mut n) }
                    },
                );
            }
            2 => {
                let ni = self.fmu.desc.n_event_indicators + usize::from(self.src.chance(10));
                let mut out = vec![0.0; ni];
                let s = self.call("fmi3GetEventIndicators", format!("ni {ni}"), || {
                    // SAFETY: an array of ni elements.
                    unsafe { (f.fmi3GetEventIndicators)(c, out.as_mut_ptr(), ni) }
                });
                self.finite("fmi3GetEventIndicators", s, &out);
            }
            3 => {
                let on = self.src.chance(50);
                let cat = self.src.pick(&[
                    c"logAll".as_ptr(),
                    c"logStatusError".as_ptr(),
                    c"bogus".as_ptr(),
                ]);
                self.call("fmi3SetDebugLogging", format!("{on}"), || {
                    // SAFETY: one category string.
                    unsafe { (f.fmi3SetDebugLogging)(c, on, 1, &cat) }
                });
            }
            4 => {
                let mut n = 0usize;
                self.call("fmi3GetNumberOfContinuousStates", String::new(), || {
                    // SAFETY: one writable count.
                    unsafe { (f.fmi3GetNumberOfContinuousStates)(c, &mut n) }
                });
                if self.me && self.state != State3::Error && n != self.fmu.desc.n_states {
                    self.fail(&format!("fmi3GetNumberOfContinuousStates = {n}"));
                }
            }
            5 => self.unsupported(),
            6 => {
                // SAFETY: our live instance.
                self.call("fmi3EnterStepMode", String::new(), || unsafe {
                    (f.fmi3EnterStepMode)(c)
                });
            }
            _ => {
                let mut x = 0.0;
                self.call("fmi3GetIntervalDecimal", format!("[{v}]"), || {
                    let mut q = 0;
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3GetIntervalDecimal)(c, &v, 1, &mut x, &mut q) }
                });
            }
        }
    }

    fn unsupported(&mut self) {
        let (c, f) = (self.c, self.api());
        let s = match self.src.below(3) {
            // SAFETY: our live instance.
            0 => self.call("fmi3EnterConfigurationMode", String::new(), || unsafe {
                (f.fmi3EnterConfigurationMode)(c)
            }),
            // SAFETY: our live instance.
            1 => self.call("fmi3ActivateModelPartition", String::new(), || unsafe {
                (f.fmi3ActivateModelPartition)(c, 0, 0.0)
            }),
            _ => {
                let mut bin: *const u8 = null();
                let mut size = 0usize;
                let v = 0u32;
                self.call("fmi3GetBinary", String::new(), || {
                    // SAFETY: arrays of one element.
                    unsafe { (f.fmi3GetBinary)(c, &v, 1, &mut size, &mut bin, 1) }
                })
            }
        };
        if s != ERROR {
            self.fail(&format!("an unsupported function returned {s}"));
        }
    }
}
