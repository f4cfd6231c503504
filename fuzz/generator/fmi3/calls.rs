//! FMI 3.0's table of calls, and the calls only FMI 3.0 has: Int32,
//! Int64, Boolean values and types this FMU has no variable of, output
//! derivatives, dependencies, event indicators, debug logging, and the
//! functions this FMU does not support (clocks, Configuration Mode,
//! Scheduled Execution).

use std::ptr::null;

use super::Fmu3;
use crate::generator::{vr, Described, Driver, Source, State, ERROR};

impl<S: Source> Driver<'_, '_, Fmu3, S> {
    /// One random call, half of the time the next call of an importer's
    /// progress.
    pub(super) fn table_call(&mut self) {
        if self.src.chance(50) {
            return self.progress();
        }
        match self.src.below(20) {
            0 => self.enter_init(),
            1 => self.exit_init(),
            2 if self.src.chance(30) => self.terminate(),
            3 if self.src.chance(30) => self.reset(),
            4 | 5 => self.set_real(),
            6 => self.set_other(),
            7 | 8 => self.get_real(),
            9 => self.get_other(),
            10 | 11 => self.do_step(),
            12 => self.get_state(),
            13 => self.set_or_free_state(),
            14 => self.serialise_and_mutate(),
            15 | 16 => self.me_call(),
            17 => self.other_call(),
            _ => self.hostile(),
        }
    }

    /// One of the hostile cases (FMI 2.0's input derivatives have no
    /// counterpart).
    fn hostile(&mut self) {
        match self.src.below(4) {
            0 => self.corner(),
            1 => self.forge_state(),
            2 => self.extreme_seeds(),
            _ => self.foreign_pointer(),
        }
    }

    fn set_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, &self.fmu.api);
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

    fn get_other(&mut self) {
        let v = vr(self.src, self.fmu.n_vars());
        let (c, f) = (self.c, &self.fmu.api);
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

    /// Output derivatives, dependencies, event indicators, debug logging,
    /// and the functions this FMU does not support (clocks, configuration
    /// mode, Scheduled Execution): refused with fmi3Error, nothing else.
    fn other_call(&mut self) {
        let (c, f) = (self.c, &self.fmu.api);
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
                if self.me && self.state != State::Error && n != self.fmu.desc.n_states {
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
        let (c, f) = (self.c, &self.fmu.api);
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
