//! The FMU-state calls of the driver, both versions: get, set, free,
//! serialise, bit flips and hand edits.

use std::ptr::null_mut;

use super::{real, Call, Driver, Fmi, FmuState, Handle, Source, State, Status, ERROR, OK};

impl<F: Fmi, S: Source> Driver<'_, '_, F, S> {
    pub(super) fn get_state(&mut self) {
        let live = self.live_handles();
        let reuse = (!live.is_empty() && self.src.chance(30)).then(|| self.src.pick(&live));
        let mut slot: FmuState = reuse.map_or(null_mut(), |k| self.handles[k].ptr);
        let before = self.state;
        let s = self.invoke(format!("reuse {reuse:?}"), Call::GetState(&mut slot));
        if s == OK {
            match reuse {
                Some(k) => self.handles[k].state = before,
                None => self.push_handle(slot, before),
            }
        }
    }

    fn live_handles(&self) -> Vec<usize> {
        (0..self.handles.len())
            .filter(|&k| self.handles[k].live)
            .collect()
    }

    pub(super) fn set_or_free_state(&mut self) {
        if self.handles.is_empty() {
            return;
        }
        let k = self.src.below(self.handles.len());
        let Handle { ptr, live, state } = self.handles[k];
        match self.src.below(3) {
            0 => {
                let s = self.invoke(format!("#{k} live {live}"), Call::SetState(ptr));
                if live && s == OK {
                    self.state = state;
                } else if !live && s != ERROR {
                    self.fail("a freed FMU state was accepted");
                }
            }
            1 => {
                let mut slot = ptr;
                let s = self.invoke(format!("&#{k} live {live}"), Call::FreeState(&mut slot));
                if live && s == OK {
                    self.handles[k].live = false;
                }
            }
            // A freed state passed as if it were a slot is a dangling
            // pointer: the FMU has to read through it and cannot tell it
            // from a caller's slot that the allocator put there (the
            // standard asks for a valid pointer), so only live states.
            _ if !live => {}
            _ => {
                // The fmusim misuse: the state itself instead of its address.
                let call = Call::FreeState(ptr as *mut FmuState);
                let f = F::name(&call);
                let s = self.invoke(format!("#{k} itself, live {live}"), call);
                if F::allowed(f, self.me, self.state) && s != OK {
                    self.fail(&format!(
                        "{f}(state itself) returned {s}, not OK (fmusim stops on anything else)"
                    ));
                }
                if s == OK {
                    self.handles[k].live = false;
                }
            }
        }
    }

    pub(super) fn serialise(&mut self, ptr: FmuState) -> Option<Vec<u8>> {
        let mut size = 0usize;
        if self.invoke(String::new(), Call::SerializedSize(ptr, &mut size)) != OK {
            return None;
        }
        let mut buf = vec![0u8; size];
        let s = self.invoke(format!("{size}"), Call::Serialize(ptr, &mut buf));
        (s == OK).then_some(buf)
    }

    pub(super) fn deserialise(&mut self, bytes: &[u8], what: &str) -> (Status, FmuState) {
        let mut out: FmuState = null_mut();
        let s = self.invoke(what.into(), Call::Deserialize(bytes, &mut out));
        (s, out)
    }

    /// A live state serialised and offered back unchanged (accepted),
    /// with one bit flipped (refused) or one number edited (the checksum
    /// recomputed: accepted or refused, then behaving).
    pub(super) fn serialise_and_mutate(&mut self) {
        let live = self.live_handles();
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
                let healthy = state != State::Error && self.state != State::Error;
                if healthy && s != OK {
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
            _ => self.hand_edit(&bytes),
        }
    }

    /// Replaces one number of the JSON payload with a hostile one and
    /// recomputes the checksum: only the invariant checks stand in the way.
    fn hand_edit(&mut self, bytes: &[u8]) {
        let Some(text) = payload(bytes) else { return };
        let Some((edited, what)) = hand_edited(self.src, &text) else {
            return;
        };
        if self.try_edited(&edited, &what) {
            self.stats.edits_accepted += 1;
        } else {
            self.stats.edits_refused += 1;
        }
    }

    /// Frames an edited JSON payload with its recomputed checksum (as the
    /// shell does: the header, the CRC-32 in 8 hex digits, a newline) and
    /// deserialises it; an accepted state is set, must then behave (every
    /// Real finite with OK, a short step or the derivatives), and must
    /// survive a round trip. Whether it was accepted.
    pub(super) fn try_edited(&mut self, edited: &str, what: &str) -> bool {
        let mode = json_mode(edited);
        let (s, p) = self.deserialise(&framed(edited), what);
        if s != OK {
            return false;
        }
        let Some(state) = mode else {
            self.fail("accepted a state without a mode");
        };
        let set = self.invoke("the edited state".into(), Call::SetState(p));
        self.adopt(s, p, state);
        if set == OK {
            self.state = state;
            self.behave();
            self.round_trip_current();
        }
        true
    }

    /// The current state taken (and kept as a handle): None if refused.
    pub(super) fn take_state(&mut self, why: &str) -> Option<FmuState> {
        let (mut slot, state): (FmuState, State) = (null_mut(), self.state);
        let s = self.invoke(why.into(), Call::GetState(&mut slot));
        self.adopt(s, slot, state);
        (s == OK).then_some(slot)
    }

    /// An accepted state, once set, serialises to one that is accepted again.
    fn round_trip_current(&mut self) {
        let state = self.state;
        let Some(slot) = self.take_state("of the edited state") else {
            return;
        };
        if let Some(bytes) = self.serialise(slot) {
            let (s, p) = self.deserialise(&bytes, "round trip of the edited state");
            if s != OK && state != State::Error {
                self.fail("an accepted edited state did not survive a round trip");
            }
            self.adopt(s, p, state);
        }
    }

    pub(super) fn adopt(&mut self, s: Status, p: FmuState, state: State) {
        if s == OK && !p.is_null() && !self.handles.iter().any(|h| h.ptr == p && h.live) {
            self.push_handle(p, state);
        }
    }

    /// A new state; the allocator may reuse the address of a freed one,
    /// which then is no longer dead.
    fn push_handle(&mut self, ptr: FmuState, state: State) {
        self.handles.retain(|h| h.ptr != ptr);
        self.handles.push(Handle {
            ptr,
            state,
            live: true,
        });
    }
}

/// The JSON payload of a serialised state (after the header's newline).
pub(super) fn payload(bytes: &[u8]) -> Option<String> {
    let nl = bytes.iter().position(|&b| b == b'\n')?;
    Some(String::from_utf8_lossy(&bytes[nl + 1..]).into_owned())
}

/// `text` (a JSON payload) with one number replaced by a hostile one, and
/// the description of the edit; None: no number in it.
fn hand_edited(src: &mut impl Source, text: &str) -> Option<(String, String)> {
    let numbers: Vec<(usize, usize)> = number_spans(text);
    if numbers.is_empty() {
        return None;
    }
    let (a, b) = src.pick(&numbers);
    let replacement = match src.below(4) {
        0 => format!(
            "{}",
            src.pick(&[
                0u64,
                1,
                2,
                u64::MAX,
                0x7ff8_0000_0000_0000,
                0x7ff0_0000_0000_0000
            ])
        ),
        1 => format!("{:e}", real(src, None))
            .replace("inf", "1e999")
            .replace("NaN", "0"),
        2 => "null".into(),
        _ => format!("{}", src.below(1000)),
    };
    let edited = format!("{}{replacement}{}", &text[..a], &text[b..]);
    let what = format!("edited {:?} -> {replacement}", &text[a..b]);
    Some((edited, what))
}

/// The payload `edited` framed as the shell frames a serialised state:
/// the header, the CRC-32 of the payload in 8 hex digits, a newline.
fn framed(edited: &str) -> Vec<u8> {
    let mut framed = b"fmi2_shell FMU state crc32=".to_vec();
    framed.extend_from_slice(
        format!("{:08x}\n", fmi2_shell::instance::crc32(edited.as_bytes())).as_bytes(),
    );
    framed.extend_from_slice(edited.as_bytes());
    framed
}

/// The spans of the JSON numbers in `text`.
pub(super) fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = (b[i] == b'-' || b[i].is_ascii_digit())
            && (i == 0 || matches!(b[i - 1], b':' | b',' | b'['));
        if starts {
            let j = (i + 1..b.len())
                .find(|&j| !matches!(b[j], b'0'..=b'9' | b'.' | b'e' | b'E' | b'-' | b'+'))
                .unwrap_or(b.len());
            spans.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    spans
}

/// The mode a serialised state's JSON names, as a column of the table.
fn json_mode(text: &str) -> Option<State> {
    let at = text.find("\"mode\":\"")? + 8;
    Some(match &text[at..at + text[at..].find('"')?] {
        "Instantiated" => State::Instantiated,
        "InitializationMode" => State::Initialization,
        "EventMode" | "StepComplete" => State::EventOrStepComplete,
        "ContinuousTimeMode" | "StepFailed" => State::ContinuousOrStepFailed,
        "Terminated" => State::Terminated,
        _ => State::Error,
    })
}
