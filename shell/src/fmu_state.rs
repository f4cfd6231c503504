//! The FMU state operations of every FMI version on a [`Component`]: get
//! (a new state, or an update in place), set, free, and serialisation. The
//! version's ABI checks the pointers it can (in its guard) and names its
//! own functions in `names`; the states themselves are [`Snapshot`]s,
//! captured and serialised by [`Instance`].
use std::ffi::c_void;

use crate::guard::{out, slice, slice_mut, Component};
use crate::instance::{Instance, Snapshot};
use crate::{CallResult, Failure, Model};

/// The C names of one version's FMU-state functions, for messages.
pub struct Names {
    pub get: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub deserialize: &'static str,
    /// Where the standard says what Free expects.
    pub free_section: &'static str,
}

fn made_by(n: &Names) -> String {
    format!("{} or {}", n.get, n.deserialize)
}

/// Get: a new state in `*slot`, or the live state of ours already there
/// updated in place.
///
/// # Safety
/// `slot` is NULL or points to a writable state pointer.
pub unsafe fn get<M: Model>(comp: &mut Component<M>, slot: *mut *mut c_void) -> CallResult {
    let slot = unsafe { out(slot, "FMUstate")? };
    let snapshot = comp.instance.snapshot();
    let existing = *slot as *mut Snapshot<M>;
    if !existing.is_null() && comp.states.contains(&existing) {
        // SAFETY: a registered, live state of ours: update it in place.
        unsafe { *existing = snapshot };
    } else {
        let p = Box::into_raw(Box::new(snapshot));
        comp.states.push(p);
        *slot = p as *mut c_void;
    }
    Ok(())
}

pub fn set<M: Model>(comp: &mut Component<M>, state: *mut c_void, n: &Names) -> CallResult {
    let s = comp.owned_state(state, &made_by(n))?.clone();
    comp.instance.restore(&s)
}

/// Free: the state at `*slot`, and `*slot` set to NULL.
///
/// # Safety
/// `slot` is NULL, a state of ours (fmusim's mistake, see below) or points
/// to a writable state pointer.
pub unsafe fn free<M: Model>(
    comp: &mut Component<M>,
    slot: *mut *mut c_void,
    n: &Names,
) -> CallResult {
    if slot.is_null() {
        return Err(Failure::Error("FMUstate is NULL".into()));
    }
    // fmusim of the Reference FMUs (v0.0.39) passes the state itself,
    // not its address, and stops on any status but OK. A registered
    // state is a Box of ours, never a caller's slot, so comparing the
    // pointer with the states handed out (without reading through it)
    // is unambiguous: free it, answer OK, and log the mistake.
    let given = slot as *mut Snapshot<M>;
    if comp.states.contains(&given) {
        comp.states.retain(|s| *s != given);
        // SAFETY: registered, so made by Box::into_raw here and not yet freed.
        drop(unsafe { Box::from_raw(given) });
        comp.instance.log.warning(&format!("{}: given the FMU state itself instead of its address ({} expects a pointer to the state); freed it and returned OK, but the caller's handle could not be set to NULL: do not use it again", n.free, n.free_section));
        return Ok(());
    }
    let slot = unsafe { out(slot, "FMUstate")? };
    if slot.is_null() {
        return Ok(());
    }
    comp.owned_state(*slot, &made_by(n))?;
    let p = *slot as *mut Snapshot<M>;
    comp.states.retain(|s| *s != p);
    // SAFETY: registered, so made by Box::into_raw and not yet freed.
    drop(unsafe { Box::from_raw(p) });
    *slot = std::ptr::null_mut();
    Ok(())
}

/// # Safety
/// `size` is NULL or writable.
pub unsafe fn size<M: Model>(
    comp: &Component<M>,
    state: *mut c_void,
    size: *mut usize,
    n: &Names,
) -> CallResult {
    let size = unsafe { out(size, "size")? };
    *size = Instance::<M>::serialize(comp.owned_state(state, &made_by(n))?)?.len();
    Ok(())
}

/// # Safety
/// `buf` is NULL or `size` writable bytes.
pub unsafe fn serialize<M: Model>(
    comp: &Component<M>,
    state: *mut c_void,
    buf: *mut u8,
    size: usize,
    n: &Names,
) -> CallResult {
    let bytes = Instance::<M>::serialize(comp.owned_state(state, &made_by(n))?)?;
    if bytes.len() > size {
        return Err(Failure::Error(format!(
            "size = {size} bytes, but the serialised state needs {} ({} tells)",
            bytes.len(),
            n.size
        )));
    }
    let buf = unsafe { slice_mut(buf, bytes.len(), "serializedState")? };
    buf.copy_from_slice(&bytes);
    Ok(())
}

/// # Safety
/// `bytes` is NULL or `size` readable bytes; `slot` NULL or writable.
pub unsafe fn deserialize<M: Model>(
    comp: &mut Component<M>,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> CallResult {
    let bytes = unsafe { slice(bytes, size, "serializedState")? };
    let slot = unsafe { out(slot, "FMUstate")? };
    // The interface is checked in the one validation fmi2SetFMUstate runs too.
    let s = Instance::<M>::deserialize_into(bytes, Some(comp.instance.interface()))?;
    let p = Box::into_raw(Box::new(s));
    comp.states.push(p);
    *slot = p as *mut c_void;
    Ok(())
}
