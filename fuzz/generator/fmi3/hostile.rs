//! The FMI 3.0 driver's hostile cases (issue 23) and FMU-state calls:
//! parameter and input corners, forged and bit-flipped FMU states,
//! extreme seeds, foreign pointers; get, set, free and serialise.

use std::ptr::null_mut;
use std::time::Instant;

use fmi_sys::fmi3::*;

use super::{allowed, Driver3, Handle, Source, State3, ERROR, OK, WARNING};
use crate::generator::beyond;
use crate::generator::forge::forge_payload;
use crate::generator::misuse::{settable_real, EXTREME_SEEDS};
use crate::generator::state::{framed, hand_edited, json_mode_name};
use fmi2_shell::{Causality, VarInfo, VarType};

/// The state of the table a serialised state's mode puts the instance in.
fn json_state(text: &str) -> Option<State3> {
    Some(match json_mode_name(text)? {
        "Instantiated" => State3::Instantiated,
        "InitializationMode" => State3::Initialization,
        "EventMode" | "StepComplete" => State3::EventOrStep,
        "ContinuousTimeMode" | "StepFailed" => State3::ContinuousOrDiscarded,
        "Terminated" => State3::Terminated,
        _ => State3::Error,
    })
}

impl<S: Source> Driver3<'_, '_, S> {
    /// One of the hostile cases.
    pub(super) fn hostile(&mut self) {
        match self.src.below(4) {
            0 => self.corner(),
            1 => self.forge_state(),
            2 => self.extreme_seeds(),
            _ => self.foreign_pointer(),
        }
    }

    /// The settable Float64s with a range (a min or a max).
    fn ranged(&self) -> Vec<u32> {
        let vars = self.fmu.desc.variables.iter().enumerate();
        vars.filter(|(_, i)| settable_real(i) && (i.min.is_some() || i.max.is_some()))
            .map(|(v, _)| v as u32)
            .collect()
    }

    /// As the FMI 2.0 driver's corner: one parameter or input at a bound
    /// or one ulp beyond it, or all at their minima or maxima; beyond is
    /// refused, at a bound accepted before initialisation ends.
    pub(super) fn corner(&mut self) {
        let vars = self.ranged();
        if vars.is_empty() {
            return;
        }
        let (is_max, before) = (self.src.chance(50), self.state);
        let bound = |i: &VarInfo| if is_max { i.max } else { i.min };
        let settable_now = matches!(before, State3::Instantiated | State3::Initialization);
        let side = if is_max { "max" } else { "min" };
        if self.src.chance(60) {
            let v = self.src.pick(&vars);
            let info = &self.fmu.desc.variables[v as usize];
            let Some(b) = bound(info) else { return };
            let outside = self.src.chance(50);
            let x = if outside { beyond(b, is_max) } else { b };
            let s = self.set_float64s(&[v], &[x], 1);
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
            let s = self.set_float64s(&vrs, &xs, xs.len());
            if settable_now && s != OK {
                self.at_bound_refused(format!(
                    "every parameter and input at its {side} returned {s} in {before:?}"
                ));
            }
            if s == OK {
                self.stats.corners_accepted += 1;
            }
        }
    }

    fn at_bound_refused(&mut self, what: String) {
        if self.fmu.at_bounds_accepted {
            self.fail(&what);
        }
        self.stats.known_defect_item1 += 1;
        self.log.push(format!(
            "KNOWN DEFECT (issue 23 item 1), not failed: {what}"
        ));
    }

    /// fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative of state
    /// derivatives and outputs by states and inputs with seeds of 1e300,
    /// ±f64::MAX, denormals and mixed signs: never a non-finite with OK.
    pub(super) fn extreme_seeds(&mut self) {
        let desc = self.fmu.desc;
        let of = |c: Causality| {
            (0..self.fmu.n_vars()).filter(move |&v| {
                let i = &desc.variables[v as usize];
                i.ty == VarType::Real && i.causality == c
            })
        };
        let unknowns: Vec<u32> = desc
            .derivatives
            .iter()
            .copied()
            .chain(of(Causality::Output))
            .collect();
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
        let adjoint = self.src.chance(50);
        let n_seed = if adjoint { vu.len() } else { vk.len() };
        let seed: Vec<f64> = (0..n_seed).map(|_| self.src.pick(&EXTREME_SEEDS)).collect();
        let mut out = vec![0.0; if adjoint { vk.len() } else { vu.len() }];
        let (c, f) = (self.c, self.api());
        let name = if adjoint {
            "fmi3GetAdjointDerivative"
        } else {
            "fmi3GetDirectionalDerivative"
        };
        let g = if adjoint {
            f.fmi3GetAdjointDerivative
        } else {
            f.fmi3GetDirectionalDerivative
        };
        let s = self.call(name, format!("{vu:?} by {vk:?}, seeds {seed:?}"), || {
            // SAFETY: arrays of the lengths passed.
            unsafe {
                g(
                    c,
                    vu.as_ptr(),
                    vu.len(),
                    vk.as_ptr(),
                    vk.len(),
                    seed.as_ptr(),
                    seed.len(),
                    out.as_mut_ptr(),
                    out.len(),
                )
            }
        });
        self.finite(name, s, &out);
        if s == OK {
            self.stats.extreme_seeds_ok += 1;
        }
    }

    /// A foreign pointer as the instance (a small heap block, a stack
    /// word, a misaligned pointer): fmi3Error (fmi3FreeInstance: ignored),
    /// the block neither written nor freed; then, now and then, as an FMU
    /// state of our instance.
    pub(super) fn foreign_pointer(&mut self) {
        let fill = self.src.pick(&[0u64, u64::MAX, 0xdead_beef_dead_beef, 1]);
        let words = self.src.pick(&[1usize, 2, 4, 64]);
        let mut heap = vec![fill; words].into_boxed_slice();
        let mut word = fill;
        let (ptr, kind): (fmi3Instance, &str) = match self.src.below(3) {
            0 => (heap.as_mut_ptr().cast(), "heap block"),
            1 => (std::ptr::addr_of_mut!(word).cast(), "stack word"),
            _ => (
                heap.as_mut_ptr().cast::<u8>().wrapping_add(1).cast(),
                "misaligned",
            ),
        };
        let what = format!("{kind} of {words} words of {fill:#x}");
        let f = self.api();
        let (vr, mut x, mut slot): (u32, f64, fmi3FMUState) = (0, 0.0, null_mut());
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        let which = self.src.below(7);
        let t = Instant::now();
        // SAFETY: the FMU must recognise a foreign instance before any use
        // of it other than reading its first 8 bytes (or none, misaligned).
        let (name, s) = unsafe {
            match which {
                0 => ("fmi3GetFloat64", (f.fmi3GetFloat64)(ptr, &vr, 1, &mut x, 1)),
                1 => ("fmi3SetFloat64", (f.fmi3SetFloat64)(ptr, &vr, 1, &x, 1)),
                2 => (
                    "fmi3DoStep",
                    (f.fmi3DoStep)(
                        ptr, 0.0, 1e-3, false, &mut ev, &mut term, &mut early, &mut last,
                    ),
                ),
                3 => (
                    "fmi3EnterInitializationMode",
                    (f.fmi3EnterInitializationMode)(ptr, false, 0.0, 0.0, false, 0.0),
                ),
                4 => ("fmi3Reset", (f.fmi3Reset)(ptr)),
                5 => ("fmi3GetFMUState", (f.fmi3GetFMUState)(ptr, &mut slot)),
                _ => {
                    (f.fmi3FreeInstance)(ptr);
                    ("fmi3FreeInstance", ERROR)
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
        if !untouched || x != 0.0 || !slot.is_null() || ev || term || early || last != 0.0 {
            self.fail(&format!(
                "{name} on a foreign pointer ({what}) wrote to it or through its arguments"
            ));
        }
        if self.src.chance(50) {
            let (c, f) = (self.c, self.api());
            let s = if self.src.chance(50) {
                self.call("fmi3SetFMUState", format!("foreign {what}"), || {
                    // SAFETY: the FMU checks the handle against its own list.
                    unsafe { (f.fmi3SetFMUState)(c, ptr) }
                })
            } else {
                let mut slot: fmi3FMUState = ptr;
                self.call("fmi3FreeFMUState", format!("&foreign {what}"), || {
                    // SAFETY: a slot of ours holding a pointer that is not the FMU's.
                    unsafe { (f.fmi3FreeFMUState)(c, &mut slot) }
                })
            };
            if s != ERROR {
                self.fail(&format!(
                    "a foreign pointer ({what}) as an FMU state returned {s}"
                ));
            }
        }
    }

    // ---- FMU states ----------------------------------------------------

    pub(super) fn get_state(&mut self) {
        let live: Vec<usize> = (0..self.handles.len())
            .filter(|&k| self.handles[k].live)
            .collect();
        let reuse = (!live.is_empty() && self.src.chance(30)).then(|| self.src.pick(&live));
        let mut slot: fmi3FMUState = reuse.map_or(null_mut(), |k| self.handles[k].ptr);
        let (c, f, before) = (self.c, self.api(), self.state);
        let s = self.call("fmi3GetFMUState", format!("reuse {reuse:?}"), || {
            // SAFETY: a slot of ours.
            unsafe { (f.fmi3GetFMUState)(c, &mut slot) }
        });
        if s == OK {
            match reuse {
                Some(k) => self.handles[k].state = before,
                None => self.push_handle(slot, before),
            }
        }
    }

    pub(super) fn set_or_free_state(&mut self) {
        if self.handles.is_empty() {
            return;
        }
        let k = self.src.below(self.handles.len());
        let Handle { ptr, live, state } = self.handles[k];
        let (c, f) = (self.c, self.api());
        match self.src.below(3) {
            0 => {
                let s = self.call("fmi3SetFMUState", format!("#{k} live {live}"), || {
                    // SAFETY: the FMU checks the handle against its own list.
                    unsafe { (f.fmi3SetFMUState)(c, ptr) }
                });
                if live && s == OK {
                    self.state = state;
                } else if !live && s != ERROR {
                    self.fail("a freed FMU state was accepted");
                }
            }
            1 => {
                let mut slot = ptr;
                let s = self.call("fmi3FreeFMUState", format!("&#{k} live {live}"), || {
                    // SAFETY: a slot of ours.
                    unsafe { (f.fmi3FreeFMUState)(c, &mut slot) }
                });
                if live && s == OK {
                    self.handles[k].live = false;
                }
            }
            // a freed state given as a slot would be a dangling pointer
            _ if !live => {}
            _ => {
                // fmusim's misuse: the state itself instead of its address
                let s = self.call("fmi3FreeFMUState", format!("#{k} itself"), || {
                    // SAFETY: the FMU recognises its own states before any use.
                    unsafe { (f.fmi3FreeFMUState)(c, ptr as *mut fmi3FMUState) }
                });
                if allowed("fmi3FreeFMUState", self.me, self.state) && s != OK {
                    self.fail(&format!("FreeFMUState(state itself) returned {s}, not OK"));
                }
                if s == OK {
                    self.handles[k].live = false;
                }
            }
        }
    }

    fn serialise(&mut self, ptr: fmi3FMUState) -> Option<Vec<u8>> {
        let (c, f) = (self.c, self.api());
        let mut size = 0usize;
        let s = self.call("fmi3SerializedFMUStateSize", String::new(), || {
            // SAFETY: one writable size.
            unsafe { (f.fmi3SerializedFMUStateSize)(c, ptr, &mut size) }
        });
        if s != OK {
            return None;
        }
        let mut buf = vec![0u8; size];
        let s = self.call("fmi3SerializeFMUState", format!("{size}"), || {
            // SAFETY: a buffer of `size` bytes.
            unsafe { (f.fmi3SerializeFMUState)(c, ptr, buf.as_mut_ptr(), size) }
        });
        (s == OK).then_some(buf)
    }

    fn deserialise(&mut self, bytes: &[u8], what: &str) -> (fmi3Status, fmi3FMUState) {
        let (c, f) = (self.c, self.api());
        let mut out: fmi3FMUState = null_mut();
        let s = self.call("fmi3DeserializeFMUState", what.into(), || {
            // SAFETY: `bytes.len()` readable bytes, one slot.
            unsafe { (f.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), &mut out) }
        });
        (s, out)
    }

    /// A live state serialised and offered back unchanged (accepted),
    /// with one bit flipped (refused) or one number edited (the checksum
    /// recomputed: accepted or refused, then behaving).
    pub(super) fn serialise_and_mutate(&mut self) {
        let live: Vec<usize> = (0..self.handles.len())
            .filter(|&k| self.handles[k].live)
            .collect();
        if live.is_empty() {
            return;
        }
        let k = self.src.pick(&live);
        let (ptr, state) = (self.handles[k].ptr, self.handles[k].state);
        let Some(bytes) = self.serialise(ptr) else {
            return;
        };
        match self.src.below(3) {
            0 => {
                let (s, p) = self.deserialise(&bytes, "unchanged");
                if state != State3::Error && self.state != State3::Error && s != OK {
                    self.fail("the FMU refused a state it serialised itself");
                }
                self.adopt(s, p, state);
            }
            1 => {
                let mut b = bytes.clone();
                let bit = self.src.below(b.len() * 8);
                b[bit / 8] ^= 1 << (bit % 8);
                let (s, p) = self.deserialise(&b, &format!("bit {bit} flipped"));
                if s == OK {
                    self.fail(&format!("a state with bit {bit} flipped was accepted"));
                }
                self.stats.bit_flips_refused += 1;
                self.adopt(s, p, state);
            }
            _ => {
                let Some(text) = payload(&bytes) else { return };
                let Some((edited, what)) = hand_edited(self.src, &text) else {
                    return;
                };
                if self.try_edited(&edited, &what) {
                    self.stats.edits_accepted += 1;
                } else {
                    self.stats.edits_refused += 1;
                }
            }
        }
    }

    /// The current state with one named field forged, the checksum
    /// recomputed, offered to fmi3DeserializeFMUState.
    pub(super) fn forge_state(&mut self) {
        let mut slot: fmi3FMUState = null_mut();
        let (c, f, state) = (self.c, self.api(), self.state);
        let s = self.call("fmi3GetFMUState", "to forge".into(), || {
            // SAFETY: a slot of ours.
            unsafe { (f.fmi3GetFMUState)(c, &mut slot) }
        });
        if s != OK {
            return;
        }
        self.adopt(s, slot, state);
        let Some(text) = self.serialise(slot).and_then(|b| payload(&b)) else {
            return;
        };
        let Some((edited, key, what)) = forge_payload(self.src, &text) else {
            return;
        };
        let accepted = self.try_edited(&edited, &what);
        let counts = self.stats.forged.entry(key).or_default();
        if accepted {
            counts.0 += 1;
        } else {
            counts.1 += 1;
        }
    }

    /// Frames an edited payload with its checksum and deserialises it; an
    /// accepted state is set, must behave, and survive a round trip.
    fn try_edited(&mut self, edited: &str, what: &str) -> bool {
        let mode = json_state(edited);
        let (s, p) = self.deserialise(&framed(edited), what);
        if s != OK {
            return false;
        }
        let Some(state) = mode else {
            self.fail("accepted a state without a mode");
        };
        let (c, f) = (self.c, self.api());
        let set = self.call("fmi3SetFMUState", "the edited state".into(), || {
            // SAFETY: a state the FMU just handed out.
            unsafe { (f.fmi3SetFMUState)(c, p) }
        });
        self.adopt(s, p, state);
        if set == OK {
            self.state = state;
            self.behave();
            self.round_trip_current();
        }
        true
    }

    /// After an accepted edited state: every Float64 finite with OK, and
    /// a short step (Co-Simulation) or the derivatives (Model Exchange).
    fn behave(&mut self) {
        self.get_float64s(&self.fmu.of_type(VarType::Real));
        match self.state {
            State3::EventOrStep if !self.me => {
                if let Some(t) = self.time() {
                    self.step(t, 1e-4);
                }
            }
            State3::EventOrStep | State3::ContinuousOrDiscarded if self.me => {
                let (c, f, nx) = (self.c, self.api(), self.fmu.desc.n_states);
                let mut dx = vec![0.0; nx];
                let s = self.call(
                    "fmi3GetContinuousStateDerivatives",
                    "after the edit".into(),
                    || {
                        // SAFETY: an array of nx elements.
                        unsafe { (f.fmi3GetContinuousStateDerivatives)(c, dx.as_mut_ptr(), nx) }
                    },
                );
                self.finite("fmi3GetContinuousStateDerivatives", s, &dx);
            }
            _ => {}
        }
    }

    fn round_trip_current(&mut self) {
        let mut slot: fmi3FMUState = null_mut();
        let (c, f, state) = (self.c, self.api(), self.state);
        let s = self.call("fmi3GetFMUState", "of the edited state".into(), || {
            // SAFETY: a slot of ours.
            unsafe { (f.fmi3GetFMUState)(c, &mut slot) }
        });
        if s != OK {
            return;
        }
        self.adopt(s, slot, state);
        if let Some(bytes) = self.serialise(slot) {
            let (s, p) = self.deserialise(&bytes, "round trip of the edited state");
            if s != OK && state != State3::Error {
                self.fail("an accepted edited state did not survive a round trip");
            }
            self.adopt(s, p, state);
        }
    }

    fn adopt(&mut self, s: fmi3Status, p: fmi3FMUState, state: State3) {
        if s == OK && !p.is_null() && !self.handles.iter().any(|h| h.ptr == p && h.live) {
            self.push_handle(p, state);
        }
    }

    /// A new state; the allocator may reuse the address of a freed one.
    fn push_handle(&mut self, ptr: fmi3FMUState, state: State3) {
        self.handles.retain(|h| h.ptr != ptr);
        self.handles.push(Handle {
            ptr,
            state,
            live: true,
        });
    }
}

/// The JSON payload of a serialised state (after the header's newline).
fn payload(bytes: &[u8]) -> Option<String> {
    let nl = bytes.iter().position(|&b| b == b'\n')?;
    Some(String::from_utf8_lossy(&bytes[nl + 1..]).into_owned())
}
