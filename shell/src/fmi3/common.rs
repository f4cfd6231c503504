//! The functions of every interface: version, logging, instantiation, the
//! modes, and the variable dependencies.
use std::ffi::{c_char, CStr};
use std::panic::catch_unwind;

use fmi_sys::fmi3::*;

use super::{guarded, Component, Function, MAGIC};
use crate::guard::{out, slice_mut};
use crate::instance::{Experiment, Instance};
use crate::logger::{Category, Logger};
use crate::machine::Interface;
use crate::variables::unknown_reference;
use crate::{CallResult, DependencyKind, Failure, Model};

pub fn fmi3GetVersion<M: Model>() -> *const c_char {
    c"3.0".as_ptr()
}

pub unsafe fn fmi3SetDebugLogging<M: Model>(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetDebugLogging, |comp| {
        let names = unsafe { crate::guard::category_names(categories, nCategories)? };
        comp.instance
            .log
            .set_debug_logging(loggingOn, &names)
            .map_err(Failure::Error)
    })
}

/// What every fmi3Instantiate* receives, and what one interface adds
/// (`prepare`: Co-Simulation's intermediate update, or a reason to refuse
/// the instantiation, e.g. eventModeUsed).
struct Request {
    name: fmi3String,
    token: fmi3String,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    interface: Interface,
}

/// # Safety
/// The strings are NULL or NUL-terminated.
unsafe fn instantiate<M: Model>(
    r: Request,
    function: &str,
    prepare: impl FnOnce() -> Result<Option<super::Intermediate>, String>,
) -> fmi3Instance {
    let made = catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: non-NULL strings from the importer are NUL-terminated.
        let raw = (!r.name.is_null()).then(|| unsafe { CStr::from_ptr(r.name) });
        let utf8 = raw.is_none_or(|s| s.to_str().is_ok());
        let name = raw.map(|s| s.to_string_lossy().into_owned());
        let log = Logger::new_fmi3(
            r.log_message,
            r.environment,
            name.as_deref().unwrap_or("?"),
            r.logging_on,
        );
        let fail = |msg: String| {
            log.error(&format!("{function}: {msg}"));
            None
        };
        let name = match name {
            Some(n) if !n.trim().is_empty() => n,
            _ => return fail("instanceName is NULL, empty or white space only".into()),
        };
        // SAFETY: as above.
        let token = (!r.token.is_null()).then(|| {
            unsafe { CStr::from_ptr(r.token) }
                .to_string_lossy()
                .into_owned()
        });
        let want = M::description().guid;
        if token.as_deref() != Some(want) {
            return fail(format!("instantiationToken {token:?} does not match this FMU's {want}: the modelDescription.xml and the binary are from different builds"));
        }
        let intermediate = match prepare() {
            Ok(i) => i,
            Err(msg) => return fail(msg),
        };
        if !utf8 {
            log.warning(&format!("{function}: instanceName is not UTF-8; this log shows it as {name:?}, with U+FFFD for each invalid byte"));
        }
        let instance = Instance::<M>::new(r.interface, log);
        instance.log.log(
            Category::Events,
            &format!("instantiated {name} for {:?} (FMI 3.0)", r.interface),
        );
        Some(Component::into_raw_with(MAGIC, instance, intermediate))
    }));
    made.ok().flatten().unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let r = Request {
        name: instanceName,
        token: instantiationToken,
        logging_on: loggingOn,
        environment: instanceEnvironment,
        log_message: logMessage,
        interface: Interface::ModelExchange,
    };
    unsafe { instantiate::<M>(r, "fmi3InstantiateModelExchange", || Ok(None)) }
}

/// eventModeUsed is refused (hasEventMode = false: the time events of
/// Co-Simulation are the model's own, inside the step). With an
/// intermediateUpdate callback, the required intermediate variables must
/// be outputs (intermediateUpdate = true); earlyReturnAllowed lets the
/// importer ask for an early return in that callback.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let r = Request {
        name: instanceName,
        token: instantiationToken,
        logging_on: loggingOn,
        environment: instanceEnvironment,
        log_message: logMessage,
        interface: Interface::CoSimulation,
    };
    let prepare = || {
        if eventModeUsed {
            return Err("eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation (hasEventMode = false)".to_string());
        }
        // SAFETY: the importer's array of n value references.
        unsafe {
            super::Intermediate::from_arguments::<M>(
                intermediateUpdate,
                instanceEnvironment,
                earlyReturnAllowed,
                (
                    requiredIntermediateVariables,
                    nRequiredIntermediateVariables,
                ),
            )
        }
    };
    unsafe { instantiate::<M>(r, "fmi3InstantiateCoSimulation", prepare) }
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let r = Request {
        name: instanceName,
        token: instantiationToken,
        logging_on: loggingOn,
        environment: instanceEnvironment,
        log_message: logMessage,
        interface: Interface::CoSimulation,
    };
    unsafe {
        instantiate::<M>(r, "fmi3InstantiateScheduledExecution", || {
            Err("this FMU offers Model Exchange and Co-Simulation, not Scheduled Execution (no <ScheduledExecution> in modelDescription.xml)".into())
        })
    }
}

/// Refused inside the intermediate update callback (the fmi3DoStep that
/// called it still runs on this instance): logged, nothing freed.
pub unsafe fn fmi3FreeInstance<M: Model>(c: fmi3Instance) {
    // SAFETY: see crate::guard::component; the reference ends here.
    if let Some(comp) = unsafe { crate::guard::component::<M>(c, MAGIC) } {
        if comp.instance.mode() == crate::Mode::IntermediateUpdate {
            comp.instance.log.error("fmi3FreeInstance is not allowed in Intermediate Update Mode (inside fmi3DoStep): the instance is not freed");
            return;
        }
    }
    // SAFETY: see crate::guard::free.
    unsafe { crate::guard::free::<M>(c, MAGIC) }
}

/// FMI 3.0 joins FMI 2.0's fmi2SetupExperiment and
/// fmi2EnterInitializationMode: the same checks, then the same mode.
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EnterInitializationMode, |comp| {
        comp.instance.setup_experiment(Experiment {
            tolerance: toleranceDefined.then_some(tolerance),
            start_time: startTime,
            stop_time: stopTimeDefined.then_some(stopTime),
        })?;
        comp.instance.enter_initialization_mode()
    })
}

pub unsafe fn fmi3ExitInitializationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3ExitInitializationMode, |comp| {
        comp.instance.exit_initialization_mode()
    })
}

pub unsafe fn fmi3EnterEventMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EnterEventMode, |comp| {
        comp.instance.enter_event_mode()
    })
}

pub unsafe fn fmi3Terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3Terminate, |comp| comp.instance.terminate())
}

pub unsafe fn fmi3Reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3Reset, |comp| {
        comp.instance.reset();
        Ok(())
    })
}

/// Never allowed (no structural parameters): the table refuses it.
pub unsafe fn fmi3EnterConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EnterConfigurationMode, |_| Ok(()))
}

/// Never allowed (no structural parameters): the table refuses it.
pub unsafe fn fmi3ExitConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3ExitConfigurationMode, |_| Ok(()))
}

/// The `<ModelStructure>` entry of `dependent` in the current mode: the
/// InitialUnknown in Instantiated and Initialization Mode where it has
/// one, else its Output or ContinuousStateDerivative. None: depends on
/// every known (no dependencies listed); an error if it is no unknown.
fn dependencies_of<M: Model>(
    comp: &Component<M>,
    dependent: u32,
) -> CallResult<&'static crate::Unknown> {
    use crate::machine::Mode;
    let d = M::description();
    let var = d
        .variables
        .get(dependent as usize)
        .ok_or_else(|| Failure::Error(unknown_reference(dependent, d.variables.len())))?;
    let initial = matches!(
        comp.instance.mode(),
        Mode::Instantiated | Mode::InitializationMode
    );
    let find = |list: &'static [crate::Unknown]| list.iter().find(|u| u.vr == dependent);
    let entry = initial
        .then(|| find(d.initial_unknowns))
        .flatten()
        .or_else(|| find(d.unknowns));
    match entry {
        Some(u) => Ok(u),
        None => Err(Failure::Error(format!(
            "{} (value reference {dependent}) is not an unknown of <ModelStructure> (an output, a state derivative or, during initialisation, an initial unknown)",
            var.name
        ))),
    }
}

/// The knowns of a dependent without a dependency list: every state and
/// input (the FMI 3.0 knowns of the continuous-time equations).
fn all_knowns<M: Model>() -> Vec<u32> {
    let d = M::description();
    (0..d.variables.len() as u32)
        .filter(|&vr| {
            d.states.contains(&vr) || d.variables[vr as usize].causality == crate::Causality::Input
        })
        .collect()
}

pub unsafe fn fmi3GetNumberOfVariableDependencies<M: Model>(
    c: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetNumberOfVariableDependencies, |comp| {
        let n = unsafe { out(nDependencies, "nDependencies")? };
        *n = match dependencies_of(comp, valueReference)?.dependencies {
            Some(list) => list.len(),
            None => all_knowns::<M>().len(),
        };
        Ok(())
    })
}

/// The dependencies of the description with their dependenciesKind
/// (fmi3Dependent where it gives none), on scalars (element index 0).
pub unsafe fn fmi3GetVariableDependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetVariableDependencies, |comp| {
        let unknown = dependencies_of(comp, dependent)?;
        let list: Vec<u32> = match unknown.dependencies {
            Some(list) => list.to_vec(),
            None => all_knowns::<M>(),
        };
        let kind_of = |i: usize| unknown.kinds.map_or(DependencyKind::Dependent, |k| k[i]);
        if nDependencies != list.len() {
            return Err(Failure::Error(format!(
                "nDependencies = {nDependencies}, but value reference {dependent} has {} (fmi3GetNumberOfVariableDependencies tells)",
                list.len()
            )));
        }
        let n = list.len();
        let (e_dep, ind, e_ind, kinds) = unsafe {
            (
                slice_mut(elementIndicesOfDependent, n, "elementIndicesOfDependent")?,
                slice_mut(independents, n, "independents")?,
                slice_mut(
                    elementIndicesOfIndependents,
                    n,
                    "elementIndicesOfIndependents",
                )?,
                slice_mut(dependencyKinds, n, "dependencyKinds")?,
            )
        };
        for (i, &vr) in list.iter().enumerate() {
            e_dep[i] = 0;
            ind[i] = vr;
            e_ind[i] = 0;
            kinds[i] = match kind_of(i) {
                DependencyKind::Dependent => fmi3DependencyKind_fmi3Dependent,
                DependencyKind::Constant => fmi3DependencyKind_fmi3Constant,
                DependencyKind::Fixed => fmi3DependencyKind_fmi3Fixed,
                DependencyKind::Tunable => fmi3DependencyKind_fmi3Tunable,
                DependencyKind::Discrete => fmi3DependencyKind_fmi3Discrete,
            };
        }
        Ok(())
    })
}
