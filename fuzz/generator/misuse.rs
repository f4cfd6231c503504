//! The hostile cases (docs/reliability.md) for every FMU and both versions, the
//! ranges and variables taken from its generated table: parameters and
//! inputs at and one ulp beyond the corners of their ranges, extreme seeds
//! of directional (and FMI 3.0's adjoint) derivatives, and foreign
//! pointers passed as the instance and as FMU states. (Forged FMU states
//! with a valid checksum: `forge.rs`; input derivatives that carry an
//! input past its bound, FMI 2.0 only: `fmi2/overrun.rs`.)

use std::ptr::null_mut;
use std::time::Instant;

use fmi2_shell::{Causality, VarInfo, VarType};

use super::me::Vector;
use super::{beyond, Call, Described, Driver, Fmi, FmuState, Instance, Source, State, StepResults};
use super::{ERROR, OK, WARNING};

/// Seeds of a directional derivative: overflowing, denormal, mixed signs.
const EXTREME_SEEDS: [f64; 10] = [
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
fn settable_real(info: &VarInfo) -> bool {
    info.ty == VarType::Real && matches!(info.causality, Causality::Parameter | Causality::Input)
}

impl<F: Fmi, S: Source> Driver<'_, '_, F, S> {
    /// The settable Reals with a range (a min or a max).
    pub(super) fn ranged(&self, inputs_only: bool) -> Vec<u32> {
        let vars = self.fmu.desc().variables.iter().enumerate();
        vars.filter(|(_, i)| settable_real(i) && (i.min.is_some() || i.max.is_some()))
            .filter(|(_, i)| !inputs_only || i.causality == Causality::Input)
            .map(|(v, _)| v as u32)
            .collect()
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
        let desc = self.fmu.desc();
        if self.src.chance(60) {
            let v = self.src.pick(&vars);
            let info = &desc.variables[v as usize];
            let Some(b) = bound(info) else { return };
            let outside = self.src.chance(50);
            let x = if outside { beyond(b, is_max) } else { b };
            let s = self.set_reals(&[v], &[x], 1);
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
                .filter_map(|&v| bound(&desc.variables[v as usize]).map(|b| (v, b)))
                .unzip();
            let s = self.set_reals(&vrs, &xs, xs.len());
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
    /// or the known defect of description bounds the model refuses (recorded,
    /// clearly marked).
    fn at_bound_refused(&mut self, what: String) {
        if self.fmu.at_bounds_accepted() {
            self.fail(&what);
        }
        self.stats.known_defect_item1 += 1;
        self.log.push(format!(
            "KNOWN DEFECT (a value at a described bound refused), not failed: {what}"
        ));
    }

    /// Directional derivatives (and, where the version has them, adjoint
    /// ones, half of the time) of state derivatives and outputs by states
    /// and inputs, with seeds of 1e300, ±f64::MAX, denormals and mixed
    /// signs: a non-finite value never comes with OK.
    pub(super) fn extreme_seeds(&mut self) {
        let desc = self.fmu.desc();
        let of = |c: Causality| {
            (0..self.fmu.n_vars()).filter(move |&v| {
                let i = &desc.variables[v as usize];
                i.ty == VarType::Real && i.causality == c
            })
        };
        let outputs = of(Causality::Output);
        let unknowns: Vec<u32> = desc.derivatives.iter().copied().chain(outputs).collect();
        let knowns: Vec<u32> = desc
            .states
            .iter()
            .copied()
            .chain(of(Causality::Input))
            .collect();
        if unknowns.is_empty() || knowns.is_empty() {
            return;
        }
        let vu: Vec<u32> = (0..1 + self.src.below(3))
            .map(|_| self.src.pick(&unknowns))
            .collect();
        let vk: Vec<u32> = (0..1 + self.src.below(3))
            .map(|_| self.src.pick(&knowns))
            .collect();
        let adjoint = F::HAS_ADJOINT && self.src.chance(50);
        let n_seed = if adjoint { vu.len() } else { vk.len() };
        let seed: Vec<f64> = (0..n_seed).map(|_| self.src.pick(&EXTREME_SEEDS)).collect();
        let mut out = vec![0.0; if adjoint { vk.len() } else { vu.len() }];
        let detail = format!("{vu:?} by {vk:?}, seeds {seed:?}");
        let call = Call::Derivative {
            adjoint,
            unknowns: &vu,
            knowns: &vk,
            seed: &seed,
            out: &mut out,
        };
        let name = F::name(&call);
        let s = self.invoke(detail, call);
        self.finite(name, s, &out);
        if s == OK {
            self.stats.extreme_seeds_ok += 1;
        }
    }

    /// A foreign pointer as the instance: a small heap block, a stack
    /// word, or a misaligned pointer into a block. Refused with Error
    /// (FreeInstance: ignored), the block neither written nor (under
    /// AddressSanitizer, the cargo-fuzz build) read past its first 8 bytes;
    /// then, now and then, as an FMU state of our instance.
    pub(super) fn foreign_pointer(&mut self) {
        let fill = self.src.pick(&[0u64, u64::MAX, 0xdead_beef_dead_beef, 1]);
        let words = self.src.pick(&[1usize, 2, 4, 64]);
        let mut heap = vec![fill; words].into_boxed_slice();
        let mut word = fill;
        let (ptr, kind): (Instance, &str) = match self.src.below(3) {
            0 => (heap.as_mut_ptr().cast(), "heap block"),
            1 => (std::ptr::addr_of_mut!(word).cast(), "stack word"),
            _ => (
                heap.as_mut_ptr().cast::<u8>().wrapping_add(1).cast(),
                "misaligned",
            ),
        };
        let what = format!("{kind} of {words} words of {fill:#x}");
        let (mut x, mut slot): ([f64; 1], FmuState) = ([0.0], null_mut());
        let untouched_results = StepResults {
            event_handling_needed: false,
            terminate_simulation: false,
            early_return: false,
            last_successful_time: 0.0,
        };
        let mut r = untouched_results;
        let call = match self.src.below(7) {
            0 => Some(Call::GetReal(&[0], &mut x)),
            1 => Some(Call::SetReal {
                vrs: &[0],
                values: &[0.0],
                n_values: 1,
            }),
            2 => Some(Call::DoStep(0.0, 1e-3, &mut r)),
            3 => Some(Call::EnterInitializationMode(None)),
            4 => Some(Call::Reset),
            5 => Some(Call::GetState(&mut slot)),
            _ => None,
        };
        let name = call.as_ref().map_or(F::FREE_INSTANCE, F::name);
        let t = Instant::now();
        // SAFETY: the FMU must recognise a foreign instance before any use
        // of it other than reading its first 8 bytes (or none, misaligned).
        let s = unsafe {
            match call {
                Some(call) => self.fmu.call(ptr, call),
                None => {
                    self.fmu.free_instance(ptr);
                    ERROR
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
        if !untouched || x[0] != 0.0 || !slot.is_null() || r != untouched_results {
            self.fail(&format!(
                "{name} on a foreign pointer ({what}) wrote to it or through its arguments"
            ));
        }
        if self.src.chance(50) {
            self.foreign_state(ptr, &what);
        }
    }

    /// A foreign pointer as an FMU state of our live instance: refused by
    /// SetFMUstate and FreeFMUstate (never freed nor read).
    fn foreign_state(&mut self, ptr: FmuState, what: &str) {
        let s = if self.src.chance(50) {
            self.invoke(format!("foreign {what}"), Call::SetState(ptr))
        } else {
            let mut slot: FmuState = ptr;
            self.invoke(format!("&foreign {what}"), Call::FreeState(&mut slot))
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
                self.me_read(self.fmu.desc().n_states, Vector::Derivatives);
            }
            _ => {}
        }
    }
}
