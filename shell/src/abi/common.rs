//! The functions of both interfaces: instantiation, set-up and modes,
//! variable access, directional derivatives.
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2::*;

use super::{component, guarded, slice, slice_mut, wrong_type, Component, MAGIC};
use crate::instance::{Experiment, Instance};
use crate::logger::{Category, Logger};
use crate::machine::{Function, Interface};
use crate::{CallResult, Failure, Model, Value};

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
        let names = unsafe { crate::guard::category_names(categories, nCategories)? };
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
        Some(Component::into_raw(MAGIC, instance) as fmi2Component)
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

fn set_all<M: Model>(
    comp: &mut Component<M>,
    vrs: &[u32],
    values: impl Iterator<Item = Value>,
) -> CallResult {
    comp.instance.set_values(vrs, values)
}

/// FMI 2.0 semantics ([`crate::sensitivity::directional`]): the unknowns
/// are state derivatives or outputs, the knowns continuous states or
/// continuous Real inputs; anything else is refused with a message that
/// names the variable, before the model is asked.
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
        crate::sensitivity::directional(
            comp.instance.model_mut(),
            unknown,
            known,
            dv_known,
            dv_unknown,
            &crate::sensitivity::ArgNames {
                unknowns: "vUnknown_ref",
                knowns: "vKnown_ref",
                seed: "dvKnown",
                result: "dvUnknown",
            },
        )
    })
}
