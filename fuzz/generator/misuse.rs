//! The hostile cases of issue 23 for every FMU, the ranges and variables
//! taken from its generated table: parameters and inputs at and one ulp
//! beyond the corners of their ranges, input derivatives that carry the
//! extrapolated inputs past their bounds within a step, extreme seeds of
//! directional derivatives, and foreign pointers passed as the component.
//! (Forged FMU states with a valid checksum: `forge.rs`.)

use std::ptr::null_mut;
use std::time::Instant;

use fmi2_shell::{Causality, VarInfo, VarType};
use fmi_sys::fmi2::*;

use super::{beyond, Driver, Source, DISCARD, ERROR, OK, WARNING};
use crate::standard::State;

/// Seeds of a directional derivative: overflowing, denormal, mixed signs.
pub(super) const EXTREME_SEEDS: [f64; 10] = [
    1e300,
    -1e300,
    f64::MAX,
    -f64::MAX,
    4.94e-324,
    -4.94e-324,
    f64::MIN_POSITIVE,
    1e-310,
    1.0,
    -1.0,
];

/// Whether `info` is a Real the importer may set: a parameter or an input.
pub(super) fn settable_real(info: &VarInfo) -> bool {
    info.ty == VarType::Real && matches!(info.causality, Causality::Parameter | Causality::Input)
}

/// `x` within `info`'s range.
fn in_range(info: &VarInfo, x: f64) -> bool {
    info.min.is_none_or(|m| x >= m) && info.max.is_none_or(|m| x <= m)
}

impl<S: Source> Driver<'_, '_, S> {
    /// One of the hostile cases.
    pub(super) fn hostile(&mut self) {
        match self.src.below(5) {
            0 => self.corner(),
            1 => self.input_derivative_overrun(),
            2 => self.forge_state(),
            3 => self.extreme_seeds(),
            _ => self.foreign_pointer(),
        }
    }

    /// The settable Reals with a range (a min or a max).
    fn ranged(&self, inputs_only: bool) -> Vec<u32> {
        let vars = self.fmu.desc.variables.iter().enumerate();
        vars.filter(|(_, i)| settable_real(i) && (i.min.is_some() || i.max.is_some()))
            .filter(|(_, i)| !inputs_only || i.causality == Causality::Input)
            .map(|(v, _)| v as u32)
            .collect()
    }

    fn set_reals(&mut self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        let (c, f) = (self.c, self.api());
        let names: Vec<&str> = vrs
            .iter()
            .map(|&v| self.fmu.desc.variables[v as usize].name)
            .collect();
        self.call("fmi2SetReal", format!("{names:?} = {vals:?}"), || {
            // SAFETY: arrays of nvr elements.
            unsafe { (f.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
        })
    }

    /// Parameters and inputs at the corners of their ranges: one at a bound
    /// or one ulp beyond it (the others as they are, at their defaults in a
    /// fresh instance), or all at their minima or all at their maxima. A
    /// value beyond a bound is refused, never taken (nothing silently
    /// clamped); a value at a bound is accepted before initialisation ends
    /// (Instantiated, Initialization Mode: every parameter may be set).
    pub(super) fn corner(&mut self) {
        let vars = self.ranged(false);
        if vars.is_empty() {
            return;
        }
        let (is_max, before) = (self.src.chance(50), self.state);
        let bound = |i: &VarInfo| if is_max { i.max } else { i.min };
        let settable_now = matches!(before, State::Instantiated | State::Initialization);
        if self.src.chance(60) {
            let v = self.src.pick(&vars);
            let info = &self.fmu.desc.variables[v as usize];
            let Some(b) = bound(info) else { return };
            let outside = self.src.chance(50);
            let x = if outside { beyond(b, is_max) } else { b };
            let s = self.set_reals(&[v], &[x]);
            let side = if is_max { "max" } else { "min" };
            if outside && matches!(s, OK | WARNING) {
                self.fail(&format!(
                    "{} = {x:e}, one ulp beyond its {side} {b:e}, returned {s}",
                    info.name
                ));
            }
            if !outside && settable_now && s != OK {
                self.at_bound_refused(format!(
                    "{} = {x:e}, at its {side}, returned {s} in {before:?}",
                    info.name
                ));
            }
            if outside {
                self.stats.corners_beyond_refused += 1;
            } else if s == OK {
                self.stats.corners_accepted += 1;
            }
        } else {
            let (vrs, xs): (Vec<u32>, Vec<f64>) = vars
                .iter()
                .filter_map(|&v| bound(&self.fmu.desc.variables[v as usize]).map(|b| (v, b)))
                .unzip();
            let s = self.set_reals(&vrs, &xs);
            if settable_now && s != OK {
                let side = if is_max { "maxima" } else { "minima" };
                self.at_bound_refused(format!(
                    "every parameter and input at its {side} returned {s} in {before:?}"
                ));
            }
            if s == OK {
                self.stats.corners_accepted += 1;
            }
        }
    }

    /// A value at a bound of the description was refused: a violation,
    /// or issue 23 item 1's known defect (recorded, clearly marked).
    fn at_bound_refused(&mut self, what: String) {
        if self.fmu.at_bounds_accepted {
            self.fail(&what);
        }
        self.stats.known_defect_item1 += 1;
        self.log.push(format!(
            "KNOWN DEFECT (issue 23 item 1), not failed: {what}"
        ));
    }

    /// Every Real of the model, read without counting the calls (the status
    /// and the values, bit for bit).
    fn all_reals(&self) -> (fmi2Status, Vec<u64>) {
        let vrs = self.fmu.reals();
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: arrays of nvr elements.
        let s = unsafe {
            (self.fmu.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (s, out.iter().map(|x| x.to_bits()).collect())
    }

    /// Input derivatives set at the start of a Co-Simulation step long
    /// enough for the extrapolated input to pass its bound by a factor 1.5
    /// to 4 of the distance: of order 1, of order 2, or both, as a parabola
    /// that peaks past the bound halfway and is back at its value at the
    /// step's end (an end-only check misses it). The step must be refused
    /// (Discard or Error) with the state unchanged, or end where the
    /// extrapolated input stayed within its range (OK, or a Discard that
    /// stopped before the bound). Where an FMU does not bound them
    /// (`Fmu::input_derivatives_bounded` false), a violation is counted in
    /// `Stats::known_defect_item2`, not failed.
    pub(super) fn input_derivative_overrun(&mut self) {
        let inputs = self.ranged(true);
        if self.me || self.state != State::EventOrStepComplete || inputs.is_empty() {
            return;
        }
        let v = self.src.pick(&inputs);
        let info = &self.fmu.desc.variables[v as usize];
        let is_max = self.src.chance(50);
        let (Some(b), Some(t0)) = (if is_max { info.max } else { info.min }, self.time()) else {
            return;
        };
        let (s, u) = self.get_reals(&[v]);
        if s != OK {
            return;
        }
        let u = u[0];
        let gap = if b == u {
            (if is_max { 1.0 } else { -1.0 }) * b.abs().max(1.0) * 1e-3
        } else {
            b - u
        };
        let tau = 10f64.powi(-(self.src.below(3) as i32) - 4);
        let factor = 1.5 + self.src.below(26) as f64 / 10.0;
        let h = tau * factor;
        // [u′, u″]: past the bound by `factor` at the end (orders 1, 2), or
        // at the peak h/2 of u + d1 s − d1 s²/h (both orders)
        let d = match self.src.below(10) {
            0..=5 => [gap / tau, 0.0],
            6..=7 => [0.0, 2.0 * gap / (tau * tau)],
            _ => {
                let d1 = 4.0 * factor * gap / h;
                [d1, -2.0 * d1 / h]
            }
        };
        let at = |t: f64| u + d[0] * (t - t0) + 0.5 * d[1] * (t - t0).powi(2);
        let peak = |t1: f64| {
            let mut ts = vec![t0, t1];
            if d[1] != 0.0 && t0 - d[0] / d[1] < t1 {
                ts.push(t0 - d[0] / d[1]);
            }
            ts.into_iter().map(at).find(|x| !in_range(info, *x))
        };
        let orders: Vec<i32> = [1, 2]
            .into_iter()
            .filter(|&k| d[k as usize - 1] != 0.0)
            .collect();
        let set = |this: &mut Self, values: [f64; 2]| {
            let (c, f) = (this.c, this.api());
            let vrs = vec![v; orders.len()];
            let vals: Vec<f64> = orders.iter().map(|&k| values[k as usize - 1]).collect();
            this.call(
                "fmi2SetRealInputDerivatives",
                format!("[{}], orders {orders:?}, {vals:?}", info.name),
                || {
                    // SAFETY: arrays of orders.len() elements.
                    unsafe {
                        (f.fmi2SetRealInputDerivatives)(
                            c,
                            vrs.as_ptr(),
                            vrs.len(),
                            orders.as_ptr(),
                            vals.as_ptr(),
                        )
                    }
                },
            )
        };
        if set(self, d) != OK {
            return;
        }
        let before = self.all_reals();
        let (s, last) = self.step(t0, h);
        self.stats.overrun_steps += 1;
        let unchanged = || self.all_reals() == before;
        let violation = match s {
            OK => peak(t0 + h).map(|x| {
                format!(
                    "returned OK with {} extrapolated to {x:e} within it",
                    info.name
                )
            }),
            DISCARD if last > t0 => peak(last).map(|x| {
                format!(
                    "stopped at {last:e} with {} extrapolated to {x:e}",
                    info.name
                )
            }),
            DISCARD if last == t0 && !unchanged() => {
                Some("was discarded at its start but changed the state".into())
            }
            ERROR if self.all_reals().0 == OK && !unchanged() => {
                Some("returned Error but changed the state".into())
            }
            _ => None,
        };
        if self.state == State::EventOrStepComplete {
            // Back to a held input, so that the sequence's next steps cost
            // what ordinary steps cost.
            set(self, [0.0; 2]);
        }
        if let Some(what) = violation {
            let what = format!(
                "fmi2DoStep({t0:e}, {h:e}) after [d/dt, d2/dt2] {} = {d:?} {what}",
                info.name
            );
            if self.fmu.input_derivatives_bounded {
                self.fail(&what);
            }
            self.stats.known_defect_item2 += 1;
            self.log.push(format!(
                "KNOWN DEFECT (issue 23 item 2), not failed: {what}"
            ));
        }
    }

    /// fmi2GetDirectionalDerivative of derivatives and outputs with respect
    /// to states and inputs, with seeds of 1e300, denormals, ±f64::MAX and
    /// mixed signs: a non-finite value never comes with OK.
    pub(super) fn extreme_seeds(&mut self) {
        let desc = self.fmu.desc;
        let outputs = (0..self.fmu.n_vars()).filter(|&v| {
            let i = &desc.variables[v as usize];
            i.ty == VarType::Real && i.causality == Causality::Output
        });
        let inputs = (0..self.fmu.n_vars()).filter(|&v| {
            let i = &desc.variables[v as usize];
            i.ty == VarType::Real && i.causality == Causality::Input
        });
        let unknowns: Vec<u32> = desc.derivatives.iter().copied().chain(outputs).collect();
        let knowns: Vec<u32> = desc.states.iter().copied().chain(inputs).collect();
        if unknowns.is_empty() || knowns.is_empty() {
            return;
        }
        let vu: Vec<u32> = (0..1 + self.src.below(3))
            .map(|_| self.src.pick(&unknowns))
            .collect();
        let vk: Vec<u32> = (0..1 + self.src.below(3))
            .map(|_| self.src.pick(&knowns))
            .collect();
        let dv: Vec<f64> = vk.iter().map(|_| self.src.pick(&EXTREME_SEEDS)).collect();
        let mut out = vec![0.0; vu.len()];
        let (c, f) = (self.c, self.api());
        let s = self.call(
            "fmi2GetDirectionalDerivative",
            format!("{vu:?} by {vk:?}, seeds {dv:?}"),
            || {
                // SAFETY: arrays of nUnknown and nKnown elements.
                unsafe {
                    (f.fmi2GetDirectionalDerivative)(
                        c,
                        vu.as_ptr(),
                        vu.len(),
                        vk.as_ptr(),
                        vk.len(),
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
            },
        );
        self.finite("fmi2GetDirectionalDerivative", s, &out);
        if s == OK {
            self.stats.extreme_seeds_ok += 1;
        }
    }

    /// A foreign pointer as the component: a small heap block, a stack
    /// word, or a misaligned pointer into a block. Refused with fmi2Error
    /// (fmi2FreeInstance: ignored), the block neither written nor (under
    /// AddressSanitizer, the cargo-fuzz build) read past its first 8 bytes.
    pub(super) fn foreign_pointer(&mut self) {
        let fill = self.src.pick(&[0u64, u64::MAX, 0xdead_beef_dead_beef, 1]);
        let words = self.src.pick(&[1usize, 2, 4, 64]);
        let mut heap = vec![fill; words].into_boxed_slice();
        let mut word = fill;
        let (ptr, kind): (fmi2Component, &str) = match self.src.below(3) {
            0 => (heap.as_mut_ptr().cast(), "heap block"),
            1 => (std::ptr::addr_of_mut!(word).cast(), "stack word"),
            _ => (
                heap.as_mut_ptr().cast::<u8>().wrapping_add(1).cast(),
                "misaligned",
            ),
        };
        let what = format!("{kind} of {words} words of {fill:#x}");
        let f = self.api();
        let (vr, mut x, mut slot): (u32, f64, fmi2FMUstate) = (0, 0.0, null_mut());
        let which = self.src.below(7);
        let t = Instant::now();
        // SAFETY: the FMU must recognise a foreign component before any use
        // of it other than reading its first 8 bytes (or none, misaligned).
        let (name, s) = unsafe {
            match which {
                0 => ("fmi2GetReal", (f.fmi2GetReal)(ptr, &vr, 1, &mut x)),
                1 => ("fmi2SetReal", (f.fmi2SetReal)(ptr, &vr, 1, &x)),
                2 => ("fmi2DoStep", (f.fmi2DoStep)(ptr, 0.0, 1e-3, 1)),
                3 => (
                    "fmi2EnterInitializationMode",
                    (f.fmi2EnterInitializationMode)(ptr),
                ),
                4 => ("fmi2Reset", (f.fmi2Reset)(ptr)),
                5 => ("fmi2GetFMUstate", (f.fmi2GetFMUstate)(ptr, &mut slot)),
                _ => {
                    (f.fmi2FreeInstance)(ptr);
                    ("fmi2FreeInstance", ERROR)
                }
            }
        };
        self.log.push(format!(
            "{name}(foreign {what}) -> {s} in {:.1?}",
            t.elapsed()
        ));
        self.stats.calls += 1;
        self.stats.foreign_refused += 1;
        if s != ERROR {
            self.fail(&format!(
                "{name} on a foreign pointer ({what}) returned {s}"
            ));
        }
        let untouched = heap.iter().all(|&w| w == fill) && word == fill;
        if !untouched || x != 0.0 || !slot.is_null() {
            self.fail(&format!(
                "{name} on a foreign pointer ({what}) wrote to it or through its arguments"
            ));
        }
        if self.src.chance(50) {
            self.foreign_state(ptr, &what);
        }
    }

    /// A foreign pointer as an FMU state of our live instance: refused by
    /// fmi2SetFMUstate and fmi2FreeFMUstate (never freed nor read).
    fn foreign_state(&mut self, ptr: fmi2Component, what: &str) {
        let (c, f) = (self.c, self.api());
        let s = if self.src.chance(50) {
            self.call("fmi2SetFMUstate", format!("foreign {what}"), || {
                // SAFETY: the FMU checks the handle against its own list.
                unsafe { (f.fmi2SetFMUstate)(c, ptr) }
            })
        } else {
            let mut slot: fmi2FMUstate = ptr;
            self.call("fmi2FreeFMUstate", format!("&foreign {what}"), || {
                // SAFETY: a slot of ours holding a pointer that is not the FMU's.
                unsafe { (f.fmi2FreeFMUstate)(c, &mut slot) }
            })
        };
        if s != ERROR {
            self.fail(&format!(
                "a foreign pointer ({what}) as an FMU state returned {s}"
            ));
        }
    }

    /// After an accepted forged or edited state: every Real is finite with
    /// OK, and a short step (Co-Simulation) or the derivatives (Model
    /// Exchange) keep the properties.
    pub(super) fn behave(&mut self) {
        self.get_reals(&self.fmu.reals());
        match self.state {
            State::EventOrStepComplete if !self.me => {
                if let Some(t) = self.time() {
                    self.step(t, 1e-4);
                }
            }
            State::EventOrStepComplete | State::ContinuousOrStepFailed if self.me => {
                let nx = self.fmu.desc.n_states;
                self.me_read("fmi2GetDerivatives", nx, self.api().fmi2GetDerivatives);
            }
            _ => {}
        }
    }
}
