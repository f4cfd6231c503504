//! The functions of Model Exchange only.
use fmi_sys::fmi3::*;

use super::{guarded, Function};
use crate::guard::{out, slice, slice_mut};
use crate::Model;

/// The model's discrete update settles in one call and leaves the
/// continuous states and their nominals alone: only the time of the next
/// event is the model's to say ([`Model::new_discrete_states`]).
pub unsafe fn fmi3UpdateDiscreteStates<M: Model>(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3UpdateDiscreteStates, |comp| {
        let flags = unsafe {
            [
                out(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                )?,
                out(
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                )?,
            ]
        };
        let (defined, time) = unsafe {
            (
                out(nextEventTimeDefined, "nextEventTimeDefined")?,
                out(nextEventTime, "nextEventTime")?,
            )
        };
        let next = comp.instance.new_discrete_states();
        for f in flags {
            *f = false;
        }
        *defined = next.is_some();
        *time = next.unwrap_or(0.0);
        Ok(())
    })
}

/// Nothing to evaluate: the discrete states change only at the time
/// events fmi3UpdateDiscreteStates handles.
pub unsafe fn fmi3EvaluateDiscreteStates<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EvaluateDiscreteStates, |_| Ok(()))
}

pub unsafe fn fmi3EnterContinuousTimeMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EnterContinuousTimeMode, |comp| {
        comp.instance.enter_continuous_time_mode()
    })
}

pub unsafe fn fmi3CompletedIntegratorStep<M: Model>(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3CompletedIntegratorStep, |_| {
        let (enter, term) = unsafe {
            (
                out(enterEventMode, "enterEventMode")?,
                out(terminateSimulation, "terminateSimulation")?,
            )
        };
        *enter = false;
        *term = false;
        Ok(())
    })
}

pub unsafe fn fmi3SetTime<M: Model>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetTime, |comp| {
        comp.instance.set_time(time)
    })
}

pub unsafe fn fmi3SetContinuousStates<M: Model>(
    c: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetContinuousStates, |comp| {
        let x = unsafe { slice(continuousStates, nContinuousStates, "continuousStates")? };
        comp.instance.set_continuous_states(x)
    })
}

pub unsafe fn fmi3GetContinuousStateDerivatives<M: Model>(
    c: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetContinuousStateDerivatives, |comp| {
        let d = unsafe { slice_mut(derivatives, nContinuousStates, "derivatives")? };
        comp.instance.get_derivatives(d)
    })
}

pub unsafe fn fmi3GetEventIndicators<M: Model>(
    c: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetEventIndicators, |comp| {
        comp.instance.check_event_indicators(nEventIndicators)
    })
}

pub unsafe fn fmi3GetContinuousStates<M: Model>(
    c: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetContinuousStates, |comp| {
        let x = unsafe { slice_mut(continuousStates, nContinuousStates, "continuousStates")? };
        comp.instance.get_continuous_states(x)
    })
}

pub unsafe fn fmi3GetNominalsOfContinuousStates<M: Model>(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetNominalsOfContinuousStates, |comp| {
        let x = unsafe { slice_mut(nominals, nContinuousStates, "nominals")? };
        comp.instance.get_nominals(x)
    })
}

pub unsafe fn fmi3GetNumberOfEventIndicators<M: Model>(
    c: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetNumberOfEventIndicators, |_| {
        *unsafe { out(nEventIndicators, "nEventIndicators")? } =
            M::description().n_event_indicators;
        Ok(())
    })
}

pub unsafe fn fmi3GetNumberOfContinuousStates<M: Model>(
    c: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetNumberOfContinuousStates, |_| {
        *unsafe { out(nContinuousStates, "nContinuousStates")? } = M::description().n_states;
        Ok(())
    })
}
