//! The functions of Co-Simulation only (and the clock functions, which
//! this FMU without clocks refuses through its table).
use fmi_sys::fmi3::*;

use super::{guarded, intermediate, Function};
use crate::guard::out;
use crate::{Failure, Model};

/// Never allowed: Co-Simulation has no Event Mode here (hasEventMode = false).
pub unsafe fn fmi3EnterStepMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    guarded::<M>(c, Function::fmi3EnterStepMode, |_| Ok(()))
}

/// The step of FMI 2.0's fmi2DoStep (the same checks, the same model
/// call, so the same numbers), with FMI 3.0's results: no event handling,
/// no termination request, and `lastSuccessfulTime`, the time the model
/// reached: the step's end, where a discarded step stopped, or where the
/// importer asked for an early return. With an intermediateUpdate
/// callback, the model reports its internal points and the callbacks
/// follow the step ([`super::intermediate`]).
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3DoStep<M: Model>(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let (t0, h) = (currentCommunicationPoint, communicationStepSize);
    let mut points = Vec::new();
    let mut start = None;
    let status = guarded::<M>(c, Function::fmi3DoStep, |comp| {
        let (event, term, early, last) = unsafe {
            (
                out(eventHandlingNeeded, "eventHandlingNeeded")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(earlyReturn, "earlyReturn")?,
                out(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        let result = if comp.intermediate.is_some() {
            start = Some(comp.instance.model().clone());
            let mut reached = |t: f64| points.push(t);
            comp.instance.do_step_with(t0, h, Some(&mut reached))
        } else {
            comp.instance.do_step(t0, h)
        };
        *event = false;
        *term = false;
        *early = false;
        *last = comp.instance.last_successful_time();
        result
    });
    match start {
        // SAFETY: the result pointers were checked non-NULL by the step.
        Some(start) if status == fmi3Status_fmi3OK => unsafe {
            intermediate::visit::<M>(c, start, &points, earlyReturn, lastSuccessfulTime)
        },
        _ => status,
    }
}

/// Scheduled Execution only: refused by the table.
pub unsafe fn fmi3ActivateModelPartition<M: Model>(
    c: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3ActivateModelPartition, |_| Ok(()))
}

macro_rules! no_clocks {
    ($($f:ident ( $($arg:ident : $t:ty),* );)*) => {$(
        /// This FMU has no clocks: refused by the table.
        pub unsafe fn $f<M: Model>(c: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            guarded::<M>(c, Function::$f, |_| {
                Err(Failure::Error("this FMU has no clocks".into()))
            })
        }
    )*};
}

no_clocks! {
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64);
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64);
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64);
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
}
