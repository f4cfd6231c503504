//! The FMU state: get, set, free, and its serialisation.
use fmi_sys::fmi2::*;

use super::{guarded, out, slice, slice_mut, Component};
use crate::instance::{Instance, Snapshot};
use crate::machine::Function;
use crate::{CallResult, Failure, Model};

// ---- FMU state ---------------------------------------------------------

fn owned_state<M: Model>(comp: &Component<M>, state: fmi2FMUstate) -> CallResult<&Snapshot<M>> {
    let p = state as *mut Snapshot<M>;
    if p.is_null() {
        return Err(Failure::Error(
            "FMUstate is NULL (a state made by fmi2GetFMUstate or fmi2DeSerializeFMUstate is expected)".into(),
        ));
    }
    if !comp.states.contains(&p) {
        return Err(Failure::Error(
            "FMUstate was not made by this instance, or was freed".into(),
        ));
    }
    // SAFETY: `p` is one of ours, alive (registered and not freed).
    Ok(unsafe { &*p })
}

pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetFMUstate, |comp| {
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        let snapshot = comp.instance.snapshot();
        let existing = *slot as *mut Snapshot<M>;
        if !existing.is_null() && comp.states.contains(&existing) {
            // SAFETY: a registered, live state of ours: update it in place.
            unsafe { *existing = snapshot };
        } else {
            let p = Box::into_raw(Box::new(snapshot));
            comp.states.push(p);
            *slot = p as fmi2FMUstate;
        }
        Ok(())
    })
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetFMUstate, |comp| {
        let s = owned_state(comp, FMUstate)?.clone();
        comp.instance.restore(&s)
    })
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2FreeFMUstate, |comp| {
        if FMUstate.is_null() {
            return Err(Failure::Error("FMUstate is NULL".into()));
        }
        // fmusim of the Reference FMUs (v0.0.39) passes the state itself,
        // not its address, and stops on any status but fmi2OK. A registered
        // state is a Box of ours, never a caller's slot, so comparing the
        // pointer with the states handed out (without reading through it)
        // is unambiguous: free it, answer fmi2OK, and log the mistake.
        let given = FMUstate as *mut Snapshot<M>;
        if comp.states.contains(&given) {
            comp.states.retain(|s| *s != given);
            // SAFETY: registered, so made by Box::into_raw here and not yet freed.
            drop(unsafe { Box::from_raw(given) });
            comp.instance.log.warning("fmi2FreeFMUstate: given the FMU state itself instead of its address (FMI 2.0.4 section 2.1.8 expects an fmi2FMUstate*); freed it and returned fmi2OK, but the caller's handle could not be set to NULL: do not use it again");
            return Ok(());
        }
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        if slot.is_null() {
            return Ok(());
        }
        owned_state(comp, *slot)?;
        let p = *slot as *mut Snapshot<M>;
        comp.states.retain(|s| *s != p);
        // SAFETY: registered, so made by Box::into_raw above and not yet freed.
        drop(unsafe { Box::from_raw(p) });
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SerializedFMUstateSize, |comp| {
        let size = unsafe { out(size, "size")? };
        *size = Instance::<M>::serialize(owned_state(comp, FMUstate)?)?.len();
        Ok(())
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SerializeFMUstate, |comp| {
        let bytes = Instance::<M>::serialize(owned_state(comp, FMUstate)?)?;
        if bytes.len() > size {
            return Err(Failure::Error(format!(
                "size = {size} bytes, but the serialised state needs {} (fmi2SerializedFMUstateSize tells)",
                bytes.len()
            )));
        }
        let buf = unsafe { slice_mut(serializedState as *mut u8, bytes.len(), "serializedState")? };
        buf.copy_from_slice(&bytes);
        Ok(())
    })
}

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2DeSerializeFMUstate, |comp| {
        let bytes = unsafe { slice(serializedState as *const u8, size, "serializedState")? };
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        let s = Instance::<M>::deserialize(bytes)?;
        if s.interface != comp.instance.interface() {
            return Err(Failure::Error(format!(
                "serialised state of a {:?} instance given to a {:?} instance",
                s.interface,
                comp.instance.interface()
            )));
        }
        let p = Box::into_raw(Box::new(s));
        comp.states.push(p);
        *slot = p as fmi2FMUstate;
        Ok(())
    })
}
