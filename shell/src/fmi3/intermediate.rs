//! FMI 3.0's intermediate update (FMI 3.0.2 §4.2.2, Intermediate Update
//! Mode) for any [`Model`]: inside fmi3DoStep the shell calls the
//! importer's fmi3IntermediateUpdateCallback at the internal points of the
//! step the model reports ([`Model::do_step_reporting`]) and at the step's
//! end, and honours an early return there.
//!
//! The step itself runs first, undisturbed (the same numbers as without a
//! callback, as FMI 2.0's). The values the importer reads at an internal
//! point t_k are those of a copy of the model taken at the step's start
//! and stepped with communication points at t_1, ..., t_k (the reported
//! points up to t_k): a state the model reaches exactly, with every output
//! consistent, that the importer can reproduce (doSteps split at those
//! points), and the state an early return at t_k leaves — so
//! canReturnEarlyAfterIntermediateUpdate holds for every model. The copy
//! is what the component holds while the callback runs (no borrow of the
//! model is alive across the importer's code, whose fmi3Get calls come
//! back through the guard); it costs a step split at the reported points,
//! only for an importer that gave the callback.
//!
//! The importer may read the variables it named in
//! requiredIntermediateVariables: outputs only (the FMI 3.0 description
//! marks the outputs intermediateUpdate = "true"); it may not set inputs
//! (intermediateVariableSetRequested = false).
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi3::*;

use super::MAGIC;
use crate::guard::{component, slice, Component, Status, ERROR, OK};
use crate::variables::unknown_reference;
use crate::{CallResult, Causality, Failure, Logger, Mode, Model, Num, Variable};

/// What fmi3InstantiateCoSimulation was given for intermediate update.
pub struct Intermediate {
    callback: fmi3IntermediateUpdateCallback,
    environment: fmi3InstanceEnvironment,
    /// requiredIntermediateVariables, sorted.
    required: Vec<u32>,
    early_return_allowed: bool,
}

impl Intermediate {
    /// The arguments of fmi3InstantiateCoSimulation, checked: None without
    /// a callback; every required variable must be an output.
    ///
    /// # Safety
    /// `required` is NULL or holds `n` value references.
    pub(super) unsafe fn from_arguments<M: Model>(
        callback: fmi3IntermediateUpdateCallback,
        environment: fmi3InstanceEnvironment,
        early_return_allowed: bool,
        (required, n): (*const fmi3ValueReference, usize),
    ) -> Result<Option<Self>, String> {
        if callback.is_none() {
            if n > 0 {
                return Err(format!("nRequiredIntermediateVariables = {n}, but intermediateUpdate is NULL (the variables are read inside that callback)"));
            }
            return Ok(None);
        }
        // SAFETY: as the caller guarantees.
        let vrs =
            unsafe { slice(required, n, "requiredIntermediateVariables") }.map_err(
                |f| match f {
                    Failure::Error(m) | Failure::Discard(m) | Failure::Warning(m) => m,
                },
            )?;
        for &vr in vrs {
            let v = M::Var::from_vr(vr)
                .ok_or_else(|| unknown_reference(vr, M::description().variables.len()))?;
            if v.info().causality != Causality::Output {
                return Err(format!("requiredIntermediateVariables: {} (value reference {vr}) is not an output; only the outputs have intermediateUpdate = true, and no input is set inside an intermediate update", v.info().name));
            }
        }
        let mut required = vrs.to_vec();
        required.sort_unstable();
        Ok(Some(Intermediate {
            callback,
            environment,
            required,
            early_return_allowed,
        }))
    }
}

/// In Intermediate Update Mode only the required intermediate variables
/// may be read (§4.2.2); elsewhere this costs one comparison.
#[inline]
pub(super) fn check_get<M: Model>(comp: &Component<M>, vrs: &[u32]) -> CallResult {
    if comp.instance.mode() != Mode::IntermediateUpdate {
        return Ok(());
    }
    check_required(comp, vrs)
}

#[cold]
fn check_required<M: Model>(comp: &Component<M>, vrs: &[u32]) -> CallResult {
    let required = comp.intermediate.as_ref().map_or(&[][..], |i| &i.required);
    match vrs.iter().find(|vr| required.binary_search(vr).is_err()) {
        None => Ok(()),
        Some(&vr) => Err(Failure::Error(format!(
            "value reference {vr} is not among the requiredIntermediateVariables of fmi3InstantiateCoSimulation {required:?}: only those may be read in Intermediate Update Mode"
        ))),
    }
}

/// The callbacks of an fmi3DoStep that completed with fmi3OK: `start` is
/// the model at the step's start, `points` what it reported; `early` and
/// `last` are the importer's (checked non-NULL) result arguments.
///
/// # Safety
/// `c` is a live FMI 3.0 Co-Simulation component with a callback; the
/// pointers are valid for writes.
pub(super) unsafe fn visit<M: Model>(
    c: fmi3Instance,
    start: M,
    points: &[f64],
    early: *mut fmi3Boolean,
    last: *mut fmi3Float64,
) -> Status {
    let run = catch_unwind(AssertUnwindSafe(|| unsafe {
        visit_points::<M>(c, start, points, early, last)
    }));
    match run {
        Ok(status) => status,
        Err(_) => {
            // SAFETY: as the caller guarantees.
            if let Some(comp) = unsafe { component::<M>(c, MAGIC) } {
                comp.instance.log.error("fmi3DoStep: internal error (caught panic) while serving the intermediate updates; the instance is in the Error state");
                comp.instance.fail();
            }
            ERROR
        }
    }
}

/// The loop of [`visit`]: one callback per reported point inside the
/// step, then one at its end.
unsafe fn visit_points<M: Model>(
    c: fmi3Instance,
    start: M,
    points: &[f64],
    early: *mut fmi3Boolean,
    last: *mut fmi3Float64,
) -> Status {
    let quiet = Logger::disabled();
    // SAFETY (every `component` below): as the caller of `visit`
    // guarantees; no reference to the component outlives its block.
    let Some(t_end) = (unsafe { component::<M>(c, MAGIC) }).map(|c| c.instance.model().time())
    else {
        return ERROR;
    };
    let mut at = start;
    for &t in points {
        if !(t > at.time() && t < t_end) {
            continue;
        }
        let mut view = at.clone();
        if view.do_step(at.time(), t - at.time(), &quiet).is_err() {
            // the split run does not reach t: no more points inside
            break;
        }
        match unsafe { callback::<M>(c, Some(view), &at) } {
            Answer::Continue(Some(view)) => at = view,
            Answer::Continue(None) => return OK,
            Answer::Returned(t) => {
                // SAFETY: checked non-NULL by fmi3DoStep.
                unsafe { (*early, *last) = (true, t) };
                return OK;
            }
            Answer::Failed => return ERROR,
        }
    }
    match unsafe { callback::<M>(c, None, &at) } {
        Answer::Failed => ERROR,
        _ => OK,
    }
}

enum Answer<M> {
    /// Go on, with the view served (None: that was the step's end).
    Continue(Option<M>),
    /// Early return at this time: the component holds the model there.
    Returned(f64),
    /// A call inside the callback failed (logged, the instance in Error).
    Failed,
}

/// One callback: `view` (None at the step's end: the component's own
/// model) is what the component holds while it runs; `before` is the model
/// at the previous point, from which an early return before `view`'s time
/// is stepped.
unsafe fn callback<M: Model>(c: fmi3Instance, mut view: Option<M>, before: &M) -> Answer<M> {
    let Some(comp) = (unsafe { component::<M>(c, MAGIC) }) else {
        return Answer::Failed;
    };
    let Some(iu) = comp.intermediate.as_ref() else {
        return Answer::Failed;
    };
    let can_return = view.is_some() && iu.early_return_allowed;
    let (callback, env) = (iu.callback, iu.environment);
    if let Some(v) = view.as_mut() {
        std::mem::swap(comp.instance.model_mut(), v);
    }
    comp.instance.set_intermediate_update(true);
    let time = comp.instance.model().time();
    let (mut requested, mut early_time) = (false, time);
    if let Some(f) = callback {
        // SAFETY: the importer's callback, with valid result pointers; no
        // reference into the component is alive while it runs.
        unsafe {
            f(
                env,
                time,
                false,
                true,
                true,
                can_return,
                &mut requested,
                &mut early_time,
            )
        };
    }
    let Some(comp) = (unsafe { component::<M>(c, MAGIC) }) else {
        return Answer::Failed;
    };
    if let Some(v) = view.as_mut() {
        std::mem::swap(comp.instance.model_mut(), v);
    }
    if comp.instance.mode() != Mode::IntermediateUpdate {
        comp.instance.log.error(&format!("fmi3DoStep: a call of the importer inside the intermediate update at t = {} s failed; the step is abandoned", Num(time)));
        comp.instance.fail();
        return Answer::Failed;
    }
    comp.instance.set_intermediate_update(false);
    if !(requested && can_return) {
        return Answer::Continue(view);
    }
    let Some(view) = view else {
        return Answer::Continue(None);
    };
    match returned_at(view, before, early_time) {
        Ok(model) => {
            let t = model.time();
            *comp.instance.model_mut() = model;
            Answer::Returned(t)
        }
        Err(msg) => {
            comp.instance.log.error(&format!("fmi3DoStep: {msg}"));
            comp.instance.fail();
            Answer::Failed
        }
    }
}

/// Where an early return requested with earlyReturnTime `t` leaves the
/// model: at `view` (the intermediate point) when `t` is at or after it
/// (the FMU "may compute up to" t, §4.2.2: it stops at the point; so for
/// a NaN), else at
/// `t` exactly, stepped from the previous point `before`.
fn returned_at<M: Model>(view: M, before: &M, t: f64) -> Result<M, String> {
    if t.is_nan() || t >= view.time() {
        return Ok(view);
    }
    if t < before.time() {
        return Err(format!(
            "earlyReturnTime = {} s is before the previous intermediate update at {} s: the FMU has gone on from there and cannot return to it",
            Num(t),
            Num(before.time())
        ));
    }
    let mut m = before.clone();
    m.do_step(before.time(), t - before.time(), &Logger::disabled())
        .map_err(|f| match f {
            Failure::Error(m) | Failure::Discard(m) | Failure::Warning(m) => {
                format!(
                    "the early return at earlyReturnTime = {} s failed: {m}",
                    Num(t)
                )
            }
        })?;
    Ok(m)
}
