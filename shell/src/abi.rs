//! The FMI 2.0 C ABI of any [`Model`]: one generic function per function of
//! fmi2Functions.h, Model Exchange and Co-Simulation, and the
//! [`export_fmi2!`](crate::export_fmi2) macro that exports them, under their
//! C names, for one model. The only `unsafe` of the project lives here and
//! in the logger's one call. Each entry point:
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

use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use crate::instance::{Experiment, Instance, Snapshot};
use crate::logger::{Category, Logger};
use crate::machine::{Function, Interface};
use crate::{CallResult, Failure, Model, Value, VarInfo};

/// Marks live components, so a freed or foreign pointer is refused in most
/// cases instead of being used.
const MAGIC: u64 = 0x464d_4932_5368_656c; // "FMI2Shel"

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
    // SAFETY: the importer passes what fmi2Instantiate returned; the magic
    // number catches the commonest misuse (a freed component).
    let comp = unsafe { &mut *p };
    (comp.magic == MAGIC).then_some(comp)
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
            "{what} is NULL but its length is {n}"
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
            "{what} is NULL but its length is {n}"
        )));
    }
    // SAFETY: the importer guarantees n writable elements at p.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn out<'a, T>(p: *mut T, what: &str) -> CallResult<&'a mut T> {
    // SAFETY: non-NULL pointers from the importer point to a writable T.
    unsafe { p.as_mut() }.ok_or_else(|| Failure::Error(format!("{what} is NULL")))
}

fn wrong_type(info: &VarInfo, wanted: &str) -> Failure {
    Failure::Error(format!(
        "{} is of type {:?}: it cannot be accessed with {wanted}",
        info.name, info.ty
    ))
}

// ---- common functions --------------------------------------------------

pub fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion<M: Model>() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetDebugLogging, |comp| {
        let ptrs = unsafe { slice(categories, nCategories, "categories")? };
        let mut names = Vec::with_capacity(ptrs.len());
        for &p in ptrs {
            if p.is_null() {
                return Err(Failure::Error("a category name is NULL".into()));
            }
            // SAFETY: non-NULL category names are NUL-terminated strings.
            names.push(
                unsafe { CStr::from_ptr(p) }
                    .to_str()
                    .map_err(|_| Failure::Error("a category name is not UTF-8".into()))?,
            );
        }
        comp.instance
            .log
            .set_debug_logging(loggingOn != 0, &names)
            .map_err(Failure::Error)
    })
}

pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(|| {
        // SAFETY: a non-NULL callback struct is the importer's, valid for the call.
        let functions = unsafe { functions.as_ref() }?;
        // SAFETY: non-NULL strings from the importer are NUL-terminated.
        let raw = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let utf8 = raw.is_none_or(|r| r.to_str().is_ok());
        let name = raw.map(|r| r.to_string_lossy().into_owned());
        let log = Logger::new(
            functions.logger,
            functions.componentEnvironment,
            name.as_deref().unwrap_or("?"),
            loggingOn != 0,
        );
        let fail = |msg: String| {
            log.error(&format!("fmi2Instantiate: {msg}"));
            None
        };
        let name = match name {
            Some(n) if !n.is_empty() => n,
            _ => return fail("instanceName is NULL or empty".into()),
        };
        // SAFETY: as above.
        let guid = (!fmuGUID.is_null()).then(|| {
            unsafe { CStr::from_ptr(fmuGUID) }
                .to_string_lossy()
                .into_owned()
        });
        let want = M::description().guid;
        if guid.as_deref() != Some(want) {
            return fail(format!("GUID {guid:?} does not match this FMU's {want}: the modelDescription.xml and the binary are from different builds"));
        }
        let interface = match fmuType {
            fmi2Type_fmi2ModelExchange => Interface::ModelExchange,
            fmi2Type_fmi2CoSimulation => Interface::CoSimulation,
            other => {
                return fail(format!(
                    "fmuType = {other} is neither fmi2ModelExchange nor fmi2CoSimulation"
                ))
            }
        };
        if !utf8 {
            log.warning(&format!("fmi2Instantiate: instanceName is not UTF-8; this log shows it as {name:?}, with U+FFFD for each invalid byte"));
        }
        let instance = Instance::<M>::new(interface, log);
        instance.log.log(
            Category::Events,
            &format!("instantiated {name} for {interface:?}"),
        );
        Some(Box::into_raw(Box::new(Component {
            magic: MAGIC,
            instance,
            states: Vec::new(),
        })) as fmi2Component)
    });
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    // SAFETY: see `component`; after this the pointer is dead.
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        return;
    };
    comp.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the component and its states were made by Box::into_raw here.
        let comp = unsafe { Box::from_raw(comp as *mut Component<M>) };
        for s in &comp.states {
            drop(unsafe { Box::from_raw(*s) });
        }
    }));
}

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetupExperiment, |comp| {
        comp.instance.setup_experiment(Experiment {
            tolerance: (toleranceDefined != 0).then_some(tolerance),
            start_time: startTime,
            stop_time: (stopTimeDefined != 0).then_some(stopTime),
        })
    })
}

pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2EnterInitializationMode, |comp| {
        comp.instance.enter_initialization_mode()
    })
}

pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2ExitInitializationMode, |comp| {
        comp.instance.exit_initialization_mode()
    })
}

pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2Terminate, |comp| comp.instance.terminate())
}

pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2Reset, |comp| {
        comp.instance.reset();
        Ok(())
    })
}

// ---- getters and setters -----------------------------------------------

pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetReal, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Real(x) => Ok(x),
            _ => Err(wrong_type(v, "fmi2GetReal")),
        })
    })
}

pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetInteger, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Integer(x) => Ok(x),
            _ => Err(wrong_type(v, "fmi2GetInteger")),
        })
    })
}

pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetBoolean, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Boolean(b) => Ok(b as fmi2Boolean),
            _ => Err(wrong_type(v, "fmi2GetBoolean")),
        })
    })
}

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetString, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance
            .get(vrs, out, |v, _| Err(wrong_type(v, "fmi2GetString")))
    })
}

pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetReal, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&x| Value::Real(x)))
    })
}

pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetInteger, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&x| Value::Integer(x)))
    })
}

pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetBoolean, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&b| Value::Boolean(b != 0)))
    })
}

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetString, |_comp| {
        let vrs = unsafe { slice(vr, nvr, "vr")? };
        let _ = value;
        match vrs.first() {
            None => Ok(()),
            Some(vr) => Err(Failure::Error(format!(
                "value reference {vr}: this FMU has no String variables"
            ))),
        }
    })
}

/// Small batches stay on the stack: setting inputs every step must not allocate.
fn set_all<M: Model>(
    comp: &mut Component<M>,
    vrs: &[u32],
    values: impl Iterator<Item = Value>,
) -> CallResult {
    const STACK: usize = 16;
    if vrs.len() <= STACK {
        let mut buf = [Value::Real(0.0); STACK];
        let mut n = 0;
        for (slot, v) in buf.iter_mut().zip(values) {
            *slot = v;
            n += 1;
        }
        comp.instance.set(vrs, &buf[..n])
    } else {
        let vals: Vec<Value> = values.collect();
        comp.instance.set(vrs, &vals)
    }
}

// ---- FMU state ---------------------------------------------------------

fn owned_state<M: Model>(comp: &Component<M>, state: fmi2FMUstate) -> CallResult<&Snapshot<M>> {
    let p = state as *mut Snapshot<M>;
    if p.is_null() {
        return Err(Failure::Error("FMUstate is NULL".into()));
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
        // fmusim of the Reference FMUs passes the state itself, not its
        // address. A registered state is a Box of ours, never a caller's
        // slot, so the pointer is unambiguous: free it, and say so.
        let given = FMUstate as *mut Snapshot<M>;
        if comp.states.contains(&given) {
            comp.states.retain(|s| *s != given);
            // SAFETY: registered, so made by Box::into_raw here and not yet freed.
            drop(unsafe { Box::from_raw(given) });
            return Err(Failure::Warning("given the FMU state itself instead of its address (fmi2FMUstate* expected, FMI 2.0 section 2.1.8); freed it, but the caller's handle could not be set to NULL".into()));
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
                "buffer of {size} bytes, but the state needs {} (ask fmi2SerializedFMUstateSize)",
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

/// FMI 2.0 semantics: the unknowns are state derivatives or outputs, the
/// knowns continuous states or continuous Real inputs; anything else is
/// refused with a message that names the variable, before the model is
/// asked ([`Model::directional_derivative`]).
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetDirectionalDerivative, |comp| {
        let (unknown, known, dv_known, dv_unknown) = unsafe {
            (
                slice(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                slice(vKnown_ref, nKnown, "vKnown_ref")?,
                slice(dvKnown, nKnown, "dvKnown")?,
                slice_mut(dvUnknown, nUnknown, "dvUnknown")?,
            )
        };
        let d = M::description();
        let info = |vr: u32| {
            d.variables
                .get(vr as usize)
                .ok_or_else(|| Failure::Error(format!("unknown value reference {vr}")))
        };
        for &vr in unknown {
            let v = info(vr)?;
            if !(d.derivatives.contains(&vr) || v.causality == crate::Causality::Output) {
                return Err(Failure::Error(format!(
                    "vUnknown_ref {vr} ({}) is neither a state derivative nor an output",
                    v.name
                )));
            }
        }
        for (&vr, dv) in known.iter().zip(dv_known) {
            let v = info(vr)?;
            let input = v.causality == crate::Causality::Input
                && v.variability == crate::Variability::Continuous
                && v.ty == crate::VarType::Real;
            if !(d.states.contains(&vr) || input) {
                return Err(Failure::Error(format!(
                    "vKnown_ref {vr} ({}) is neither a continuous state nor a continuous Real input",
                    v.name
                )));
            }
            if !dv.is_finite() {
                return Err(Failure::Error(format!("dvKnown for {} is {dv}", v.name)));
            }
        }
        comp.instance
            .model_mut()
            .directional_derivative(unknown, known, dv_known, dv_unknown)
            .map_err(Failure::Error)
    })
}

// ---- Model Exchange ----------------------------------------------------

pub unsafe fn fmi2EnterEventMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2EnterEventMode, |comp| {
        comp.instance.enter_event_mode()
    })
}

pub unsafe fn fmi2NewDiscreteStates<M: Model>(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2NewDiscreteStates, |comp| {
        let info = unsafe { out(fmi2eventInfo, "eventInfo")? };
        // The model's discrete update settles in one call, and it leaves
        // the continuous states and their nominals alone: only the time of
        // the next event is the model's to say.
        let next = comp.instance.new_discrete_states();
        info.newDiscreteStatesNeeded = fmi2False as fmi2Boolean;
        info.terminateSimulation = fmi2False as fmi2Boolean;
        info.nominalsOfContinuousStatesChanged = fmi2False as fmi2Boolean;
        info.valuesOfContinuousStatesChanged = fmi2False as fmi2Boolean;
        info.nextEventTimeDefined = next.is_some() as fmi2Boolean;
        info.nextEventTime = next.unwrap_or(0.0);
        Ok(())
    })
}

pub unsafe fn fmi2EnterContinuousTimeMode<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2EnterContinuousTimeMode, |comp| {
        comp.instance.enter_continuous_time_mode()
    })
}

pub unsafe fn fmi2CompletedIntegratorStep<M: Model>(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2CompletedIntegratorStep, |_| {
        let (enter, term) = unsafe {
            (
                out(enterEventMode, "enterEventMode")?,
                out(terminateSimulation, "terminateSimulation")?,
            )
        };
        *enter = fmi2False as fmi2Boolean;
        *term = fmi2False as fmi2Boolean;
        Ok(())
    })
}

pub unsafe fn fmi2SetTime<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetTime, |comp| {
        comp.instance.set_time(time)
    })
}

pub unsafe fn fmi2SetContinuousStates<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetContinuousStates, |comp| {
        let x = unsafe { slice(x, nx, "x")? };
        comp.instance.set_continuous_states(x)
    })
}

pub unsafe fn fmi2GetDerivatives<M: Model>(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetDerivatives, |comp| {
        let d = unsafe { slice_mut(derivatives, nx, "derivatives")? };
        comp.instance.get_derivatives(d)
    })
}

pub unsafe fn fmi2GetEventIndicators<M: Model>(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetEventIndicators, |comp| {
        comp.instance.check_event_indicators(ni)
    })
}

pub unsafe fn fmi2GetContinuousStates<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetContinuousStates, |comp| {
        let x = unsafe { slice_mut(x, nx, "x")? };
        comp.instance.get_continuous_states(x)
    })
}

pub unsafe fn fmi2GetNominalsOfContinuousStates<M: Model>(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetNominalsOfContinuousStates, |comp| {
        let x = unsafe { slice_mut(x_nominal, nx, "x_nominal")? };
        comp.instance.get_nominals(x)
    })
}

// ---- Co-Simulation -----------------------------------------------------

/// The variable of `vr` if it is a Real of causality `want` and continuous
/// variability, for the input and output derivatives.
fn derivative_var<M: Model>(vr: u32, want: crate::Causality) -> CallResult<M::Var> {
    use crate::Variable;
    let v = M::Var::from_vr(vr)
        .ok_or_else(|| Failure::Error(format!("unknown value reference {vr}")))?;
    let info = v.info();
    let ok = info.causality == want
        && info.ty == crate::VarType::Real
        && info.variability == crate::Variability::Continuous;
    if ok {
        Ok(v)
    } else {
        let want = if want == crate::Causality::Input {
            "input"
        } else {
            "output"
        };
        Err(Failure::Error(format!(
            "{} is not a continuous Real {want}: it has no time derivatives here",
            info.name
        )))
    }
}

/// Inputs follow u + u' (t - t0) + u'' (t - t0)^2 / 2 over the steps from
/// the communication point t0 where they were set; a later fmi2SetReal of
/// an input resets its derivatives (the FMU's rule, documented: FMI 2.0
/// itself states none). Everything is checked before anything is applied.
pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetRealInputDerivatives, |comp| {
        let (vrs, orders, vals) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice(value, nvr, "value")?,
            )
        };
        let max = M::MAX_INPUT_DERIVATIVE_ORDER;
        for ((&r, &k), &x) in vrs.iter().zip(orders).zip(vals) {
            let v = derivative_var::<M>(r, crate::Causality::Input)?;
            let name = crate::Variable::info(v).name;
            if !(1..=max).contains(&k) {
                return Err(Failure::Error(format!(
                    "order {k} for {name}: input derivatives of order 1 to {max} are supported"
                )));
            }
            if !x.is_finite() {
                return Err(Failure::Error(format!(
                    "derivative {k} of {name} = {x} is not finite"
                )));
            }
        }
        for ((&r, &k), &x) in vrs.iter().zip(orders).zip(vals) {
            let v = derivative_var::<M>(r, crate::Causality::Input)?;
            comp.instance.model_mut().set_input_derivative(v, k, x);
        }
        Ok(())
    })
}

/// The outputs' time derivatives at the current time; 0 for an order above
/// maxOutputDerivativeOrder, as the standard says.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetRealOutputDerivatives, |comp| {
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, nvr, "vr")?,
                slice(order, nvr, "order")?,
                slice_mut(value, nvr, "value")?,
            )
        };
        for ((&r, &k), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let v = derivative_var::<M>(r, crate::Causality::Output)?;
            let name = crate::Variable::info(v).name;
            if k < 1 {
                return Err(Failure::Error(format!(
                    "order {k} for {name}: the order must be at least 1"
                )));
            }
            let d = if k > M::MAX_OUTPUT_DERIVATIVE_ORDER {
                0.0
            } else {
                comp.instance.model_mut().output_derivative(v, k)?
            };
            if !d.is_finite() {
                return Err(Failure::Error(format!(
                    "derivative {k} of {name} = {d} is not finite"
                )));
            }
            *slot = d;
        }
        Ok(())
    })
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2DoStep, |comp| {
        comp.instance
            .do_step(currentCommunicationPoint, communicationStepSize)
    })
}

pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, Function::fmi2CancelStep, |_| {
        Err(Failure::Error(
            "no asynchronous step is pending (canRunAsynchronuously = false)".into(),
        ))
    })
}

pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetStatus, |_| {
        Err(Failure::Discard(
            "only meaningful while an asynchronous step is pending, which never happens here"
                .into(),
        ))
    })
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetRealStatus, |comp| {
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return Err(Failure::Discard(format!(
                "status kind {s} has no Real value"
            )));
        }
        *unsafe { out(value, "value")? } = comp.instance.last_successful_time();
        Ok(())
    })
}

pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetIntegerStatus, |_| {
        Err(Failure::Discard(format!(
            "status kind {s} has no Integer value"
        )))
    })
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetBooleanStatus, |_| {
        if s != fmi2StatusKind_fmi2Terminated {
            return Err(Failure::Discard(format!(
                "status kind {s} has no Boolean value"
            )));
        }
        *unsafe { out(value, "value")? } = fmi2False as fmi2Boolean;
        Ok(())
    })
}

pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetStringStatus, |_| {
        Err(Failure::Discard(format!(
            "status kind {s} has no String value"
        )))
    })
}

/// Exports the 44 FMI 2.0 functions, under their C names, for the model
/// type `$model` (which implements [`Model`]). Invoke it once, in the module
/// of the cdylib crate that should hold the exported functions:
/// `pub mod fmi { fmi2_shell::export_fmi2!(crate::model::MyModel); }`.
/// Each function is checked at compile time against the fmi-sys
/// function-pointer type generated from the standard header.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetTypesPlatform::<$model>()
        }
        const _: $crate::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetVersion::<$model>()
        }
        const _: $crate::fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::fmi2::fmi2Component,
            loggingOn: $crate::fmi2::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SetDebugLogging::<$model>(c, loggingOn, nCategories, categories)
            }
        }
        const _: $crate::fmi2::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::fmi2::fmi2String,
            fmuType: $crate::fmi2::fmi2Type,
            fmuGUID: $crate::fmi2::fmi2String,
            fmuResourceLocation: $crate::fmi2::fmi2String,
            functions: *const $crate::fmi2::fmi2CallbackFunctions,
            visible: $crate::fmi2::fmi2Boolean,
            loggingOn: $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Component {
            unsafe {
                $crate::abi::fmi2Instantiate::<$model>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }
        const _: $crate::fmi2::fmi2InstantiateTYPE = Some(fmi2Instantiate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi2::fmi2Component) {
            unsafe { $crate::abi::fmi2FreeInstance::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::fmi2::fmi2Component,
            toleranceDefined: $crate::fmi2::fmi2Boolean,
            tolerance: $crate::fmi2::fmi2Real,
            startTime: $crate::fmi2::fmi2Real,
            stopTimeDefined: $crate::fmi2::fmi2Boolean,
            stopTime: $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SetupExperiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }
        const _: $crate::fmi2::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterInitializationMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2ExitInitializationMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2Terminate::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2TerminateTYPE = Some(fmi2Terminate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2Reset::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2ResetTYPE = Some(fmi2Reset);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetReal::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetRealTYPE = Some(fmi2GetReal);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetInteger::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetBoolean::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetString::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetStringTYPE = Some(fmi2GetString);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetReal::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetRealTYPE = Some(fmi2SetReal);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetInteger::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetBoolean::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetString::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetStringTYPE = Some(fmi2SetString);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2FreeFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SerializedFMUstateSize::<$model>(c, FMUstate, size) }
        }
        const _: $crate::fmi2::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
            serializedState: *mut $crate::fmi2::fmi2Byte,
            size: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SerializeFMUstate::<$model>(c, FMUstate, serializedState, size)
            }
        }
        const _: $crate::fmi2::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::fmi2::fmi2Component,
            serializedState: *const $crate::fmi2::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2DeSerializeFMUstate::<$model>(c, serializedState, size, FMUstate)
            }
        }
        const _: $crate::fmi2::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::fmi2::fmi2Component,
            vUnknown_ref: *const $crate::fmi2::fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const $crate::fmi2::fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const $crate::fmi2::fmi2Real,
            dvUnknown: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2GetDirectionalDerivative::<$model>(
                    c,
                    vUnknown_ref,
                    nUnknown,
                    vKnown_ref,
                    nKnown,
                    dvKnown,
                    dvUnknown,
                )
            }
        }
        const _: $crate::fmi2::fmi2GetDirectionalDerivativeTYPE =
            Some(fmi2GetDirectionalDerivative);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterEventMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi2::fmi2Component,
            fmi2eventInfo: *mut $crate::fmi2::fmi2EventInfo,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2NewDiscreteStates::<$model>(c, fmi2eventInfo) }
        }
        const _: $crate::fmi2::fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterContinuousTimeMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi2::fmi2Component,
            noSetFMUStatePriorToCurrentPoint: $crate::fmi2::fmi2Boolean,
            enterEventMode: *mut $crate::fmi2::fmi2Boolean,
            terminateSimulation: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2CompletedIntegratorStep::<$model>(
                    c,
                    noSetFMUStatePriorToCurrentPoint,
                    enterEventMode,
                    terminateSimulation,
                )
            }
        }
        const _: $crate::fmi2::fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi2::fmi2Component,
            time: $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetTime::<$model>(c, time) }
        }
        const _: $crate::fmi2::fmi2SetTimeTYPE = Some(fmi2SetTime);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x: *const $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetContinuousStates::<$model>(c, x, nx) }
        }
        const _: $crate::fmi2::fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi2::fmi2Component,
            derivatives: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetDerivatives::<$model>(c, derivatives, nx) }
        }
        const _: $crate::fmi2::fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi2::fmi2Component,
            eventIndicators: *mut $crate::fmi2::fmi2Real,
            ni: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetEventIndicators::<$model>(c, eventIndicators, ni) }
        }
        const _: $crate::fmi2::fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetContinuousStates::<$model>(c, x, nx) }
        }
        const _: $crate::fmi2::fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x_nominal: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetNominalsOfContinuousStates::<$model>(c, x_nominal, nx) }
        }
        const _: $crate::fmi2::fmi2GetNominalsOfContinuousStatesTYPE =
            Some(fmi2GetNominalsOfContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::fmi2Integer,
            value: *const $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetRealInputDerivatives::<$model>(c, vr, nvr, order, value) }
        }
        const _: $crate::fmi2::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::fmi2Integer,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetRealOutputDerivatives::<$model>(c, vr, nvr, order, value) }
        }
        const _: $crate::fmi2::fmi2GetRealOutputDerivativesTYPE =
            Some(fmi2GetRealOutputDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi2::fmi2Component,
            currentCommunicationPoint: $crate::fmi2::fmi2Real,
            communicationStepSize: $crate::fmi2::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2DoStep::<$model>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }
        }
        const _: $crate::fmi2::fmi2DoStepTYPE = Some(fmi2DoStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2CancelStep::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2CancelStepTYPE = Some(fmi2CancelStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Status,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetStatusTYPE = Some(fmi2GetStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetRealStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetIntegerStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetBooleanStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetStringStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    };
}
