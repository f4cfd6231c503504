//! The FMI 2.0 C ABI of any [`Model`]: one generic function per function of
//! fmi2Functions.h, Model Exchange and Co-Simulation, and the
//! [`export_fmi2!`](crate::export_fmi2) macro that exports them, under their
//! C names, for one model. Split by interface: this module holds what every
//! entry point shares (the component check, the guard, the C arrays);
//! `common` the functions of both interfaces (instantiation, set-up and
//! modes, variable access, directional derivatives), `state` the FMU state
//! and its serialisation, `me` Model Exchange, `cs` Co-Simulation, `export`
//! the macro. A second FMI version would sit beside this module with its own
//! guard over the same [`Instance`].
//!
//! The only `unsafe` of the project lives here and in the logger's one
//! call. Each entry point:
//! - checks its pointers (a NULL component or array is an error, not a crash),
//! - asks the state-machine table whether the call is allowed now
//!   ([`crate::machine::rule`]),
//! - catches any panic, logs it and returns fmi2Error,
//! - logs failures through the importer's logger, naming the function.
//!
//! Each exported function is checked at compile time against the fmi-sys
//! function-pointer type generated from the standard header.
#![allow(non_snake_case)]
#![allow(non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use crate::instance::{Instance, Snapshot};
use crate::logger::Category;
use crate::machine::Function;
use crate::{CallResult, Failure, Model, VarInfo};

/// Marks live components, so a freed or foreign pointer is refused in most
/// cases instead of being used.
const MAGIC: u64 = 0x464d_4932_5368_656c; // "FMI2Shel"

/// `repr(C)`, the magic number first: the component check reads these 8
/// bytes, at offset 0, and nothing else before the pointer is known to be
/// one of ours, so a foreign pointer to a small block is not read past it.
#[repr(C)]
struct Component<M: Model> {
    magic: u64,
    instance: Instance<M>,
    /// FMU states handed out by this instance and not yet freed.
    states: Vec<*mut Snapshot<M>>,
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const WARNING: fmi2Status = fmi2Status_fmi2Warning;

/// The component behind `c`, if it is one of ours and alive.
unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    let p = c as *mut Component<M>;
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Component<M>>()) {
        return None;
    }
    // SAFETY: the importer passes what fmi2Instantiate returned, or at
    // least (a foreign pointer) a block of 8 readable bytes: only the magic
    // number, the first field of the repr(C) Component, is read before it
    // is known to be ours. It catches the commonest misuses (a freed or a
    // foreign component).
    let magic = unsafe { p.cast::<u64>().read() };
    if magic != MAGIC {
        return None;
    }
    // SAFETY: a live component of ours, made by fmi2Instantiate.
    Some(unsafe { &mut *p })
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The single entry guard: runs `body` for the component `c` if the
/// state-machine table allows `f` now, turning failures and panics into a
/// logged status.
fn guarded<M: Model>(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Component<M>) -> CallResult,
) -> fmi2Status {
    // SAFETY: see `component`.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        return ERROR;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        comp.instance.allow(f)?;
        body(&mut *comp)
    }));
    report(&mut comp.instance, f.name(), result)
}

/// The status of a call, its failure logged (and a success, under logAll).
#[inline]
fn report<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    result: std::thread::Result<CallResult>,
) -> fmi2Status {
    match result {
        Ok(Ok(())) if !inst.log.enabled(Category::All) => OK,
        other => report_logged(inst, function, other),
    }
}

#[cold]
fn report_logged<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    result: std::thread::Result<CallResult>,
) -> fmi2Status {
    match result {
        Ok(Ok(())) => {
            inst.log.log(Category::All, &format!("{function}: ok"));
            OK
        }
        Ok(Err(Failure::Warning(msg))) => {
            inst.log.warning(&format!("{function}: {msg}"));
            WARNING
        }
        Ok(Err(Failure::Discard(msg))) => {
            inst.log.discard(&format!("{function}: {msg}"));
            DISCARD
        }
        Ok(Err(Failure::Error(msg))) => {
            inst.log.error(&format!("{function}: {msg}"));
            inst.fail();
            ERROR
        }
        Err(payload) => {
            inst.log.error(&format!(
                "{function}: internal error (caught panic: {}); the instance is in the Error state",
                panic_message(payload.as_ref())
            ));
            inst.fail();
            ERROR
        }
    }
}

/// A slice from a C array; NULL is allowed only for length 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Failure::Error(format!(
            "{what} is NULL but its length is {n} (NULL only with length 0)"
        )));
    }
    // SAFETY: the importer guarantees n readable elements at p.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Failure::Error(format!(
            "{what} is NULL but its length is {n} (NULL only with length 0)"
        )));
    }
    // SAFETY: the importer guarantees n writable elements at p.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn out<'a, T>(p: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: non-NULL pointers from the importer point to a writable T.
    unsafe { p.as_mut() }.ok_or_else(|| {
        Failure::Error(format!(
            "{what} is NULL (the result is written there: it must point to memory)"
        ))
    })
}

fn wrong_type(info: &VarInfo, wanted: &str) -> Failure {
    Failure::Error(format!(
        "{} is of type {:?}: it cannot be accessed with {wanted}",
        info.name, info.ty
    ))
}

mod common;
mod cs;
mod export;
mod me;
mod state;

pub use common::*;
pub use cs::*;
pub use me::*;
pub use state::*;
