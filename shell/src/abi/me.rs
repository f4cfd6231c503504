//! The functions of Model Exchange only.
use fmi_sys::fmi2::*;

use super::{guarded, out, slice, slice_mut};
use crate::machine::Function;
use crate::Model;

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
