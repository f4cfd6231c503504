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
/// follow the step (shell/src/fmi3/intermediate.rs).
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
    // the intermediate update's part (model at the start, reported
    // points), boxed: the step without callback carries one pointer
    let mut watched: Option<Box<Watched<M>>> = None;
    let status = guarded::<M>(c, Function::fmi3DoStep, |comp| {
        let (event, term, early, last) = unsafe {
            results(
                eventHandlingNeeded,
                terminateSimulation,
                earlyReturn,
                lastSuccessfulTime,
            )?
        };
        let result = if comp.intermediate.is_some() {
            step_watched(comp, t0, h, &mut watched)
        } else {
            comp.instance.do_step(t0, h)
        };
        *event = false;
        *term = false;
        *early = false;
        *last = comp.instance.last_successful_time();
        result
    });
    match watched {
        // SAFETY: the result pointers were checked non-NULL by the step.
        Some(w) if status == fmi3Status_fmi3OK => unsafe {
            let Watched { start, points } = *w;
            intermediate::visit::<M>(c, start, &points, earlyReturn, lastSuccessfulTime)
        },
        _ => status,
    }
}

/// fmi3DoStep's four result arguments, one test on the hot path.
///
/// # Safety
/// Each pointer is NULL or points to writable memory.
#[inline]
#[allow(clippy::type_complexity)]
unsafe fn results<'a>(
    e: *mut fmi3Boolean,
    t: *mut fmi3Boolean,
    r: *mut fmi3Boolean,
    l: *mut fmi3Float64,
) -> crate::CallResult<(&'a mut bool, &'a mut bool, &'a mut bool, &'a mut f64)> {
    if e.is_null() || t.is_null() || r.is_null() || l.is_null() {
        return unsafe { null_result(e, t, r, l) };
    }
    // SAFETY: non-NULL pointers from the importer point to writable memory.
    Ok(unsafe { (&mut *e, &mut *t, &mut *r, &mut *l) })
}

/// The message naming the first NULL result argument.
#[cold]
#[allow(clippy::type_complexity)]
unsafe fn null_result<'a>(
    e: *mut fmi3Boolean,
    t: *mut fmi3Boolean,
    r: *mut fmi3Boolean,
    l: *mut fmi3Float64,
) -> crate::CallResult<(&'a mut bool, &'a mut bool, &'a mut bool, &'a mut f64)> {
    unsafe {
        Ok((
            out(e, "eventHandlingNeeded")?,
            out(t, "terminateSimulation")?,
            out(r, "earlyReturn")?,
            out(l, "lastSuccessfulTime")?,
        ))
    }
}

/// The model at a step's start and the internal points it reported.
struct Watched<M> {
    start: M,
    points: Vec<f64>,
}

/// The step for an importer with an intermediate update callback.
#[cold]
#[inline(never)]
fn step_watched<M: Model>(
    comp: &mut super::Component<M>,
    t0: f64,
    h: f64,
    watched: &mut Option<Box<Watched<M>>>,
) -> crate::CallResult {
    let w = watched.insert(Box::new(Watched {
        start: comp.instance.model().clone(),
        points: Vec::new(),
    }));
    let mut reached = |t: f64| w.points.push(t);
    comp.instance.do_step_with(t0, h, Some(&mut reached))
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
