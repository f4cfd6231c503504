//! The FMI 2.0 C ABI: every function of fmi2Functions.h for Model Exchange
//! and Co-Simulation. The only `unsafe` of the crate lives here and in the
//! logger's one call. Each entry point:
//! - checks its pointers (a NULL component or array is an error, not a crash),
//! - checks the state machine ([`Instance::require`]),
//! - catches any panic, logs it and returns fmi2Error,
//! - logs failures through the importer's logger, naming the function.
//!
//! Each exported function is checked at compile time against the fmi-sys
//! function-pointer type generated from the standard header (`check!`).
#![allow(non_snake_case)]
#![allow(non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use super::instance::{
    CallResult, Failure, Instance, Interface, Mode, Snapshot, READABLE, STATEFUL, TERMINABLE,
};
use super::logger::{Category, Logger};
use super::model::Value;
use super::vars::{GUID, N_EVENT_INDICATORS};
use Mode::*;

/// Marks live components, so a freed or foreign pointer is refused in most
/// cases instead of being used.
const MAGIC: u64 = 0x5553_4d43_6f6e_7463; // "USMContc"

struct Component {
    magic: u64,
    instance: Instance,
    /// FMU states handed out by this instance and not yet freed.
    states: Vec<*mut Snapshot>,
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;

/// The component behind `c`, if it is one of ours and alive.
unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Component> {
    let p = c as *mut Component;
    if p.is_null() || !(p as usize).is_multiple_of(std::mem::align_of::<Component>()) {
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

/// Runs `body` for the component `c` if the state machine allows `function`
/// in its mode, turning failures and panics into a logged status.
fn guarded(
    c: fmi2Component,
    function: &str,
    allowed: &[Mode],
    body: impl FnOnce(&mut Component) -> CallResult,
) -> fmi2Status {
    // SAFETY: see `component`.
    let Some(comp) = (unsafe { component(c) }) else {
        return ERROR;
    };
    let result = catch_unwind(AssertUnwindSafe(|| {
        comp.instance.require(function, allowed)?;
        body(&mut *comp)
    }));
    let inst = &mut comp.instance;
    match result {
        Ok(Ok(())) => {
            if inst.log.enabled(Category::All) {
                inst.log.log(Category::All, &format!("{function}: ok"));
            }
            OK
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

fn wrong_type(v: super::vars::Var, wanted: &str) -> Failure {
    let info = v.info();
    Failure::Error(format!(
        "{} is of type {:?}: it cannot be accessed with {wanted}",
        info.name, info.ty
    ))
}

macro_rules! check {
    ($($f:ident : $t:ident),* $(,)?) => { $(const _: $t = Some($f);)* };
}

crate::fmi2_functions!(check);

// ---- common functions --------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetDebugLogging", STATEFUL, |comp| {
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

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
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
        let name = (!instanceName.is_null()).then(|| {
            unsafe { CStr::from_ptr(instanceName) }
                .to_string_lossy()
                .into_owned()
        });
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
        if guid.as_deref() != Some(GUID) {
            return fail(format!("GUID {guid:?} does not match this FMU's {GUID}: the modelDescription.xml and the binary are from different builds"));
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
        let instance = Instance::new(interface, log);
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

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: see `component`; after this the pointer is dead.
    let Some(comp) = (unsafe { component(c) }) else {
        return;
    };
    comp.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the component and its states were made by Box::into_raw here.
        let comp = unsafe { Box::from_raw(comp as *mut Component) };
        for s in &comp.states {
            drop(unsafe { Box::from_raw(*s) });
        }
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetupExperiment", &[Instantiated], |comp| {
        comp.instance.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2EnterInitializationMode", &[Instantiated], |comp| {
        comp.instance.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        |comp| comp.instance.exit_initialization_mode(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Terminate", TERMINABLE, |comp| {
        comp.instance.terminate()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Reset", STATEFUL, |comp| {
        comp.instance.reset();
        Ok(())
    })
}

// ---- getters and setters -----------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetReal", READABLE, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Real(x) => Ok(x),
            _ => Err(wrong_type(v, "fmi2GetReal")),
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetInteger", READABLE, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Integer(x) => Ok(x),
            _ => Err(wrong_type(v, "fmi2GetInteger")),
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBoolean", READABLE, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance.get(vrs, out, |v, x| match x {
            Value::Boolean(b) => Ok(b as fmi2Boolean),
            _ => Err(wrong_type(v, "fmi2GetBoolean")),
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetString", READABLE, |comp| {
        let (vrs, out) = unsafe { (slice(vr, nvr, "vr")?, slice_mut(value, nvr, "value")?) };
        comp.instance
            .get(vrs, out, |v, _| Err(wrong_type(v, "fmi2GetString")))
    })
}

/// Modes in which some variable can be set (which one, `Instance::set` decides).
const SETTABLE: &[Mode] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    StepComplete,
];

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetReal", SETTABLE, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&x| Value::Real(x)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2SetInteger", SETTABLE, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&x| Value::Integer(x)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2SetBoolean", SETTABLE, |comp| {
        let (vrs, vals) = unsafe { (slice(vr, nvr, "vr")?, slice(value, nvr, "value")?) };
        set_all(comp, vrs, vals.iter().map(|&b| Value::Boolean(b != 0)))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetString", SETTABLE, |_comp| {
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
fn set_all(comp: &mut Component, vrs: &[u32], values: impl Iterator<Item = Value>) -> CallResult {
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

fn owned_state(comp: &Component, state: fmi2FMUstate) -> CallResult<&Snapshot> {
    let p = state as *mut Snapshot;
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

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2GetFMUstate", STATEFUL, |comp| {
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        let snapshot = comp.instance.snapshot();
        let existing = *slot as *mut Snapshot;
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

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded(c, "fmi2SetFMUstate", STATEFUL, |comp| {
        let s = owned_state(comp, FMUstate)?.clone();
        comp.instance.restore(&s)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2FreeFMUstate", STATEFUL, |comp| {
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        if slot.is_null() {
            return Ok(());
        }
        owned_state(comp, *slot)?;
        let p = *slot as *mut Snapshot;
        comp.states.retain(|s| *s != p);
        // SAFETY: registered, so made by Box::into_raw above and not yet freed.
        drop(unsafe { Box::from_raw(p) });
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(c, "fmi2SerializedFMUstateSize", STATEFUL, |comp| {
        let size = unsafe { out(size, "size")? };
        *size = Instance::serialize(owned_state(comp, FMUstate)?)?.len();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(c, "fmi2SerializeFMUstate", STATEFUL, |comp| {
        let bytes = Instance::serialize(owned_state(comp, FMUstate)?)?;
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

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(c, "fmi2DeSerializeFMUstate", STATEFUL, |comp| {
        let bytes = unsafe { slice(serializedState as *const u8, size, "serializedState")? };
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        let s = Instance::deserialize(bytes)?;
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

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetDirectionalDerivative", STATEFUL, |_| {
        Err(Failure::Error(
            "not provided (providesDirectionalDerivative = false)".into(),
        ))
    })
}

// ---- Model Exchange ----------------------------------------------------

fn me(comp: &Component, function: &str) -> CallResult {
    comp.instance
        .require_interface(function, Interface::ModelExchange)
}

fn cs(comp: &Component, function: &str) -> CallResult {
    comp.instance
        .require_interface(function, Interface::CoSimulation)
}

const ME_READABLE: &[Mode] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        "fmi2EnterEventMode",
        &[EventMode, ContinuousTimeMode],
        |comp| {
            me(comp, "fmi2EnterEventMode")?;
            comp.instance.s.mode = EventMode;
            Ok(())
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    guarded(c, "fmi2NewDiscreteStates", &[EventMode], |comp| {
        me(comp, "fmi2NewDiscreteStates")?;
        let info = unsafe { out(fmi2eventInfo, "eventInfo")? };
        // No discrete states, no time events: the contact is continuous.
        info.newDiscreteStatesNeeded = fmi2False as fmi2Boolean;
        info.terminateSimulation = fmi2False as fmi2Boolean;
        info.nominalsOfContinuousStatesChanged = fmi2False as fmi2Boolean;
        info.valuesOfContinuousStatesChanged = fmi2False as fmi2Boolean;
        info.nextEventTimeDefined = fmi2False as fmi2Boolean;
        info.nextEventTime = 0.0;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2EnterContinuousTimeMode", &[EventMode], |comp| {
        me(comp, "fmi2EnterContinuousTimeMode")?;
        comp.instance.s.mode = ContinuousTimeMode;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(
        c,
        "fmi2CompletedIntegratorStep",
        &[ContinuousTimeMode],
        |comp| {
            me(comp, "fmi2CompletedIntegratorStep")?;
            let (enter, term) = unsafe {
                (
                    out(enterEventMode, "enterEventMode")?,
                    out(terminateSimulation, "terminateSimulation")?,
                )
            };
            *enter = fmi2False as fmi2Boolean;
            *term = fmi2False as fmi2Boolean;
            Ok(())
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guarded(c, "fmi2SetTime", &[EventMode, ContinuousTimeMode], |comp| {
        me(comp, "fmi2SetTime")?;
        comp.instance.set_time(time)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded(
        c,
        "fmi2SetContinuousStates",
        &[EventMode, ContinuousTimeMode],
        |comp| {
            me(comp, "fmi2SetContinuousStates")?;
            let x = unsafe { slice(x, nx, "x")? };
            comp.instance.set_continuous_states(x)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded(c, "fmi2GetDerivatives", ME_READABLE, |comp| {
        me(comp, "fmi2GetDerivatives")?;
        let d = unsafe { slice_mut(derivatives, nx, "derivatives")? };
        comp.instance.get_derivatives(d)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    guarded(c, "fmi2GetEventIndicators", ME_READABLE, |comp| {
        me(comp, "fmi2GetEventIndicators")?;
        if ni != N_EVENT_INDICATORS {
            return Err(Failure::Error(format!(
                "ni = {ni}, but the model has {N_EVENT_INDICATORS} event indicators"
            )));
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded(c, "fmi2GetContinuousStates", ME_READABLE, |comp| {
        me(comp, "fmi2GetContinuousStates")?;
        let x = unsafe { slice_mut(x, nx, "x")? };
        comp.instance.get_continuous_states(x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    guarded(c, "fmi2GetNominalsOfContinuousStates", STATEFUL, |comp| {
        me(comp, "fmi2GetNominalsOfContinuousStates")?;
        let x = unsafe { slice_mut(x_nominal, nx, "x_nominal")? };
        comp.instance.get_nominals(x)
    })
}

// ---- Co-Simulation -----------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetRealInputDerivatives", STATEFUL, |_| {
        Err(Failure::Error(
            "not supported (canInterpolateInputs = false): inputs are held constant over a step"
                .into(),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealOutputDerivatives", STATEFUL, |_| {
        Err(Failure::Error(
            "not supported (maxOutputDerivativeOrder = 0)".into(),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2DoStep", &[StepComplete], |comp| {
        cs(comp, "fmi2DoStep")?;
        comp.instance
            .do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2CancelStep", STATEFUL, |_| {
        Err(Failure::Error(
            "no asynchronous step is pending (canRunAsynchronuously = false)".into(),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded(c, "fmi2GetStatus", READABLE, |comp| {
        cs(comp, "fmi2GetStatus")?;
        Err(Failure::Discard(
            "only meaningful while an asynchronous step is pending, which never happens here"
                .into(),
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealStatus", READABLE, |comp| {
        cs(comp, "fmi2GetRealStatus")?;
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return Err(Failure::Discard(format!(
                "status kind {s} has no Real value"
            )));
        }
        *unsafe { out(value, "value")? } = comp.instance.s.model.time;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetIntegerStatus", READABLE, |comp| {
        cs(comp, "fmi2GetIntegerStatus")?;
        Err(Failure::Discard(format!(
            "status kind {s} has no Integer value"
        )))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBooleanStatus", READABLE, |comp| {
        cs(comp, "fmi2GetBooleanStatus")?;
        if s != fmi2StatusKind_fmi2Terminated {
            return Err(Failure::Discard(format!(
                "status kind {s} has no Boolean value"
            )));
        }
        *unsafe { out(value, "value")? } = fmi2False as fmi2Boolean;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetStringStatus", READABLE, |comp| {
        cs(comp, "fmi2GetStringStatus")?;
        Err(Failure::Discard(format!(
            "status kind {s} has no String value"
        )))
    })
}
