//! Directional and adjoint derivatives, and the outputs' time derivatives
//! ([`crate::sensitivity`], shared with FMI 2.0).
use fmi_sys::fmi3::*;

use super::{guarded, Function};
use crate::guard::{slice, slice_mut};
use crate::sensitivity::{self, ArgNames};
use crate::{CallResult, Failure, Model};

const NAMES: ArgNames = ArgNames {
    unknowns: "unknowns",
    knowns: "knowns",
    seed: "seed",
    result: "sensitivity",
};

/// Scalars only: a seed per known (directional) or per unknown (adjoint),
/// a sensitivity per unknown (directional) or per known (adjoint).
fn check_len(what: &str, n: usize, per: &str, want: usize) -> CallResult {
    if n == want {
        return Ok(());
    }
    Err(Failure::Error(format!(
        "{what} = {n}, but there are {want} {per}: every variable of this FMU is a scalar"
    )))
}

/// The four C arrays of the directional and the adjoint derivative.
type Arrays<'a> = (
    &'a [fmi3ValueReference],
    &'a [fmi3ValueReference],
    &'a [fmi3Float64],
    &'a mut [fmi3Float64],
);

/// # Safety
/// Each pointer is NULL or valid for its length (reads; the last, writes).
unsafe fn arrays<'a>(
    (unknowns, n_unknowns): (*const fmi3ValueReference, usize),
    (knowns, n_knowns): (*const fmi3ValueReference, usize),
    (seed, n_seed): (*const fmi3Float64, usize),
    (sensitivity, n_sensitivity): (*mut fmi3Float64, usize),
) -> CallResult<Arrays<'a>> {
    unsafe {
        Ok((
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
            slice(seed, n_seed, "seed")?,
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?,
        ))
    }
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3GetDirectionalDerivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetDirectionalDerivative, |comp| {
        check_len("nSeed", nSeed, "knowns", nKnowns)?;
        check_len("nSensitivity", nSensitivity, "unknowns", nUnknowns)?;
        let (unknown, known, seed, result) = unsafe {
            arrays(
                (unknowns, nUnknowns),
                (knowns, nKnowns),
                (seed, nSeed),
                (sensitivity, nSensitivity),
            )?
        };
        sensitivity::directional(
            comp.instance.model_mut(),
            unknown,
            known,
            seed,
            result,
            &NAMES,
        )
    })
}

/// `sensitivity` = seedᵀ J, J the Jacobian of fmi3GetDirectionalDerivative
/// ([`sensitivity::adjoint`]).
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3GetAdjointDerivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetAdjointDerivative, |comp| {
        check_len("nSeed", nSeed, "unknowns", nUnknowns)?;
        check_len("nSensitivity", nSensitivity, "knowns", nKnowns)?;
        let (unknown, known, seed, result) = unsafe {
            arrays(
                (unknowns, nUnknowns),
                (knowns, nKnowns),
                (seed, nSeed),
                (sensitivity, nSensitivity),
            )?
        };
        sensitivity::adjoint(
            comp.instance.model_mut(),
            unknown,
            known,
            seed,
            result,
            &NAMES,
        )
    })
}

pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetOutputDerivatives, |comp| {
        check_len("nValues", nValues, "value references", nvr)?;
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice(orders, nvr, "orders")?,
                slice_mut(values, nvr, "values")?,
            )
        };
        super::intermediate::check_get(comp, vrs)?;
        sensitivity::output_derivatives(comp.instance.model_mut(), vrs, orders, out)
    })
}
