//! The functions of Co-Simulation only: the input and output derivatives,
//! the step and the status queries.
use fmi_sys::fmi2::*;

use super::{guarded, out, slice, slice_mut};
use crate::machine::Function;
use crate::sensitivity::derivative_var;
use crate::{Failure, Model, Num};

// ---- Co-Simulation -----------------------------------------------------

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
            if max == 0 {
                return Err(Failure::Error(format!(
                    "order {k} for {name}: this FMU takes no input derivatives (canInterpolateInputs = false in its description)"
                )));
            }
            if !(1..=max).contains(&k) {
                return Err(Failure::Error(format!(
                    "order {k} for {name}: input derivatives of order 1 to {max} are supported"
                )));
            }
            if !x.is_finite() {
                return Err(Failure::Error(format!(
                    "derivative {k} of {name} = {} is not finite (every value must be finite)",
                    Num(x)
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
        crate::sensitivity::output_derivatives(comp.instance.model_mut(), vrs, orders, out)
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
                "status kind {s} has no Real value (only fmi2LastSuccessfulTime = {} has)",
                fmi2StatusKind_fmi2LastSuccessfulTime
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
            "status kind {s} has no Integer value (none has)"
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
                "status kind {s} has no Boolean value (only fmi2Terminated = {} has)",
                fmi2StatusKind_fmi2Terminated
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
            "status kind {s} has no String value (none has)"
        )))
    })
}
