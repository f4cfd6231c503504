//! What every entry point of every FMI version shares: the component (the
//! instance behind the importer's opaque pointer, its magic number and the
//! FMU states it handed out), the single entry guard (component check,
//! state-machine table, panic barrier, logged status), and the C arrays.
//! FMI 2.0 ([`crate::abi`]) and FMI 3.0 ([`crate::fmi3`]) differ in their
//! function tables and magic numbers only; their statuses have the same
//! numbers (OK 0, Warning 1, Discard 2, Error 3), so one `c_uint` serves
//! both.
use std::ffi::{c_uint, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::instance::{Instance, Snapshot};
use crate::logger::Category;
use crate::machine::{Interface, Mode};
use crate::{CallResult, Failure, Model, VarInfo};

/// fmi2Status / fmi3Status: the same C enum values.
pub type Status = c_uint;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;

/// A function of one FMI version's table: its C name, and whether its row
/// of the state-machine table allows it now.
pub trait Entry: Copy {
    fn name(self) -> &'static str;
    fn allowed_now(self, mode: Mode, interface: Interface) -> bool;
    /// Why it is not allowed now (None: it is).
    fn refusal(self, mode: Mode, interface: Interface) -> Option<String>;
}

/// `repr(C)`, the magic number first: the component check reads these 8
/// bytes, at offset 0, and nothing else before the pointer is known to be
/// one of ours, so a foreign pointer to a small block is not read past it.
/// Each FMI version has its own magic number, so a component of one is
/// refused by the functions of the other.
#[repr(C)]
pub struct Component<M: Model> {
    pub magic: u64,
    pub instance: Instance<M>,
    /// FMU states handed out by this instance and not yet freed.
    pub states: Vec<*mut Snapshot<M>>,
    /// FMI 3.0 Co-Simulation: the importer's intermediate update callback
    /// and what it asked for (None: no callback, or FMI 2.0).
    pub intermediate: Option<crate::fmi3::Intermediate>,
}

impl<M: Model> Component<M> {
    /// A new component on the heap, as the importer's opaque pointer.
    pub fn into_raw(magic: u64, instance: Instance<M>) -> *mut c_void {
        Self::into_raw_with(magic, instance, None)
    }

    /// The same with FMI 3.0's intermediate update.
    pub fn into_raw_with(
        magic: u64,
        instance: Instance<M>,
        intermediate: Option<crate::fmi3::Intermediate>,
    ) -> *mut c_void {
        Box::into_raw(Box::new(Component {
            magic,
            instance,
            states: Vec::new(),
            intermediate,
        })) as *mut c_void
    }

    /// The state `state` if this component handed it out and it is alive.
    pub fn owned_state(&self, state: *mut c_void, made_by: &str) -> CallResult<&Snapshot<M>> {
        let p = state as *mut Snapshot<M>;
        if p.is_null() {
            return Err(Failure::Error(format!(
                "FMUstate is NULL (a state made by {made_by} is expected)"
            )));
        }
        if !self.states.contains(&p) {
            return Err(Failure::Error(
                "FMUstate was not made by this instance, or was freed".into(),
            ));
        }
        // SAFETY: `p` is one of ours, alive (registered and not freed).
        Ok(unsafe { &*p })
    }
}

/// The component behind `c`, if it is one of ours (of the version whose
/// magic number is `magic`) and alive.
///
/// # Safety
/// `c` is NULL, what the version's instantiate returned, or at least a
/// block of 8 readable bytes.
pub unsafe fn component<'a, M: Model>(c: *mut c_void, magic: u64) -> Option<&'a mut Component<M>> {
    let p = c as *mut Component<M>;
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Component<M>>()) {
        return None;
    }
    // SAFETY: only the magic number, the first field of the repr(C)
    // Component, is read before the pointer is known to be ours. It catches
    // the commonest misuses (a freed or a foreign component).
    if unsafe { p.cast::<u64>().read() } != magic {
        return None;
    }
    // SAFETY: a live component of ours, made by Component::into_raw.
    Some(unsafe { &mut *p })
}

/// Frees a component and the FMU states it still holds.
///
/// # Safety
/// As [`component`]; after this the pointer is dead.
pub unsafe fn free<M: Model>(c: *mut c_void, magic: u64) {
    // SAFETY: see `component`.
    let Some(comp) = (unsafe { component::<M>(c, magic) }) else {
        return;
    };
    comp.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the component and its states were made by Box::into_raw.
        let comp = unsafe { Box::from_raw(comp as *mut Component<M>) };
        for s in &comp.states {
            drop(unsafe { Box::from_raw(*s) });
        }
    }));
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
///
/// # Safety
/// As [`component`].
#[inline]
pub unsafe fn guarded<M: Model, F: Entry>(
    c: *mut c_void,
    magic: u64,
    f: F,
    body: impl FnOnce(&mut Component<M>) -> CallResult,
) -> Status {
    // SAFETY: see `component`.
    let Some(comp) = (unsafe { component::<M>(c, magic) }) else {
        return ERROR;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        comp.instance.allow(f)?;
        body(&mut *comp)
    }));
    report(&mut comp.instance, f, result)
}

/// The status of a call, its failure logged (and a success, under logAll);
/// the function's name is looked up only for a message.
#[inline]
fn report<M: Model, F: Entry>(
    inst: &mut Instance<M>,
    f: F,
    result: std::thread::Result<CallResult>,
) -> Status {
    match result {
        Ok(Ok(())) if !inst.log.enabled(Category::All) => OK,
        other => report_logged(inst, f.name(), other),
    }
}

#[cold]
fn report_logged<M: Model>(
    inst: &mut Instance<M>,
    function: &str,
    result: std::thread::Result<CallResult>,
) -> Status {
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

/// The category names of fmi2SetDebugLogging / fmi3SetDebugLogging: `n`
/// C strings at `p`, each non-NULL and UTF-8 (one reading for both versions).
///
/// # Safety
/// `p` is NULL or points to `n` pointers, each NULL or a NUL-terminated string.
pub unsafe fn category_names<'a>(
    p: *const *const std::ffi::c_char,
    n: usize,
) -> CallResult<Vec<&'a str>> {
    let ptrs = unsafe { slice(p, n, "categories")? };
    let mut names = Vec::with_capacity(ptrs.len());
    for (i, &c) in ptrs.iter().enumerate() {
        if c.is_null() {
            return Err(Failure::Error(format!(
                "categories[{i}] is NULL (each of the nCategories category names must be a string)"
            )));
        }
        // SAFETY: non-NULL category names are NUL-terminated strings.
        names.push(
            unsafe { std::ffi::CStr::from_ptr(c) }
                .to_str()
                .map_err(|_| {
                    Failure::Error(format!(
                        "categories[{i}] is not UTF-8 (the category names are ASCII)"
                    ))
                })?,
        );
    }
    Ok(names)
}

/// A slice from a C array; NULL is allowed only for length 0.
///
/// # Safety
/// A non-NULL `p` points to `n` readable elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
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

/// # Safety
/// A non-NULL `p` points to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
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

/// # Safety
/// A non-NULL `p` points to a writable T.
pub unsafe fn out<'a, T>(p: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: non-NULL pointers from the importer point to a writable T.
    unsafe { p.as_mut() }.ok_or_else(|| {
        Failure::Error(format!(
            "{what} is NULL (the result is written there: it must point to memory)"
        ))
    })
}

pub fn wrong_type(info: &VarInfo, wanted: &str) -> Failure {
    Failure::Error(format!(
        "{} is of type {:?}: it cannot be accessed with {wanted}",
        info.name, info.ty
    ))
}
