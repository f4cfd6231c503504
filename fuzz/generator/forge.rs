//! Forged FMU states: a serialised state of the FMU whose fields (the
//! time, θ and the other states, the carrier and input-derivative anchors,
//! the integrated energies, the square-wave levels, the mode, the
//! experiment) are edited to impossible or inconsistent values, framed with
//! a checksum recomputed as the shell does, so that only the FMU's semantic
//! checks stand in the way. Refused, or accepted and then behaving (no
//! non-finite value with OK, no crash, a round trip that is accepted).
//! The fields are found by name in the payload, whatever the model and
//! the FMI version.

use super::state::payload;
use super::{Driver, Fmi, Source};

/// Payload fields worth forging, by their JSON names in either FMU's state
/// (a name a model does not have is skipped; any other field of the payload
/// is edited now and then, see [`Driver::forge_state`]).
pub(super) const FIELDS: &[&str] = &[
    "time",
    "x",
    "start_x",
    "anchor",
    "t_ref",
    "d",
    "energy",
    "e_end",
    "level",
    "mode",
    "interface",
    "start_time",
    "stop_time",
    "tolerance",
    "steady_under",
    "anchor_stale",
];

/// Every mode the shell's states name, and one it does not.
const MODES: &[&str] = &[
    "Instantiated",
    "InitializationMode",
    "EventMode",
    "ContinuousTimeMode",
    "StepComplete",
    "StepFailed",
    "Terminated",
    "Error",
    "Bogus",
];

/// Where the JSON value starting at byte `i` of `b` ends (exclusive).
fn value_end(b: &[u8], i: usize) -> usize {
    let (mut depth, mut j, mut in_str) = (0i32, i, false);
    while j < b.len() {
        let ch = b[j];
        if in_str {
            if ch == b'\\' {
                j += 1;
            } else if ch == b'"' {
                in_str = false;
                if depth == 0 {
                    return j + 1;
                }
            }
        } else {
            match ch {
                b'"' => in_str = true,
                b'[' | b'{' => depth += 1,
                b']' | b'}' if depth == 0 => return j,
                b']' | b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        return j + 1;
                    }
                }
                b',' if depth == 0 => return j,
                _ => {}
            }
        }
        j += 1;
    }
    b.len()
}

/// The (key, value span) of every `"key":value` in `text`.
pub(super) fn fields(text: &str) -> Vec<(String, usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while let Some(k) = text[i..].find("\":") {
        let end = i + k;
        let start = text[..end].rfind('"').map_or(end, |s| s + 1);
        let v = end + 2;
        out.push((text[start..end].to_string(), v, value_end(b, v)));
        i = v;
    }
    out
}

/// A value to put in place of `old` (a number, string, array, null...).
pub(super) fn forged_value(src: &mut impl Source, key: &str, old: &str) -> String {
    if old.starts_with('"') || key == "mode" || key == "interface" {
        return format!("\"{}\"", src.pick(MODES));
    }
    if old == "true" || old == "false" {
        return if old == "true" {
            "false".into()
        } else {
            "true".into()
        };
    }
    let x: f64 = old.parse().unwrap_or(0.0);
    match src.below(14) {
        0 => "1e15".into(),
        1 => "-1e15".into(),
        2 => "-1.0".into(),
        3 => "-1e-300".into(),
        4 => "1e308".into(),
        5 => "1e999".into(),
        6 => "null".into(),
        7 => format!("{:?}", x * (1.0 + 1e-9) + 1e-12),
        8 => format!("{:?}", x + 1.0),
        9 => format!("{:?}", x - 1.0),
        10 => format!("{:?}", -x - 1e-3),
        11 => "4.94e-324".into(),
        12 => "0.5".into(),
        _ => "0".into(),
    }
}

/// One forged field of the JSON payload `text` (a named field mostly, or
/// one element of an array field): (the edited payload, the key, the
/// description of the edit). None: nothing to edit.
pub(super) fn forge_payload(src: &mut impl Source, text: &str) -> Option<(String, String, String)> {
    let all = fields(text);
    let named: Vec<usize> = (0..all.len())
        .filter(|&k| FIELDS.contains(&all[k].0.as_str()))
        .collect();
    let k = if !named.is_empty() && src.chance(85) {
        src.pick(&named)
    } else if !all.is_empty() {
        src.below(all.len())
    } else {
        return None;
    };
    let (key, mut a, mut b) = all[k].clone();
    if text[a..b].starts_with('[') {
        // One element of an array (θ is one of "x"): the k-th number.
        let numbers = super::state::number_spans(&text[a..b]);
        if !numbers.is_empty() {
            let (p, q) = src.pick(&numbers);
            (a, b) = (a + p, a + q);
        }
    }
    let old = text[a..b].to_string();
    let new = forged_value(src, &key, &old);
    let edited = format!("{}{new}{}", &text[..a], &text[b..]);
    let what = format!("forged {key}: {old} -> {new}");
    Some((edited, key, what))
}

impl<F: Fmi, S: Source> Driver<'_, '_, F, S> {
    /// Takes the current state, forges one field (or one element of an
    /// array field) and offers it back through DeserializeFMUstate.
    pub(super) fn forge_state(&mut self) {
        let Some(slot) = self.take_state("to forge") else {
            return;
        };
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
}
