//! The FMU state: get, set, free, and its serialisation
//! ([`crate::fmu_state`], shared with FMI 2.0).
use fmi_sys::fmi3::*;

use super::{guarded, Function};
use crate::fmu_state::{self, Names};
use crate::Model;

const NAMES: Names = Names {
    get: "fmi3GetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    deserialize: "fmi3DeserializeFMUState",
    free_section: "FMI 3.0.2 section 2.2.9 (Getting and Setting the Complete FMU State)",
};

pub unsafe fn fmi3GetFMUState<M: Model>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3GetFMUState, |comp| unsafe {
        fmu_state::get(comp, FMUState)
    })
}

pub unsafe fn fmi3SetFMUState<M: Model>(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SetFMUState, |comp| {
        fmu_state::set(comp, FMUState, &NAMES)
    })
}

pub unsafe fn fmi3FreeFMUState<M: Model>(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3FreeFMUState, |comp| unsafe {
        fmu_state::free(comp, FMUState, &NAMES)
    })
}

pub unsafe fn fmi3SerializedFMUStateSize<M: Model>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SerializedFMUStateSize, |comp| unsafe {
        fmu_state::size(comp, FMUState, size, &NAMES)
    })
}

pub unsafe fn fmi3SerializeFMUState<M: Model>(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3SerializeFMUState, |comp| unsafe {
        fmu_state::serialize(comp, FMUState, serializedState, size, &NAMES)
    })
}

pub unsafe fn fmi3DeserializeFMUState<M: Model>(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    guarded::<M>(c, Function::fmi3DeserializeFMUState, |comp| unsafe {
        fmu_state::deserialize(comp, serializedState, size, FMUState)
    })
}
