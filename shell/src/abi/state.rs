//! The FMU state: get, set, free, and its serialisation
//! ([`crate::fmu_state`], shared with FMI 3.0).
use fmi_sys::fmi2::*;

use super::guarded;
use crate::fmu_state::{self, Names};
use crate::machine::Function;
use crate::Model;

const NAMES: Names = Names {
    get: "fmi2GetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    deserialize: "fmi2DeSerializeFMUstate",
    free_section: "FMI 2.0.4 section 2.1.8",
};

pub unsafe fn fmi2GetFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2GetFMUstate, |comp| unsafe {
        fmu_state::get(comp, FMUstate)
    })
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SetFMUstate, |comp| {
        fmu_state::set(comp, FMUstate, &NAMES)
    })
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2FreeFMUstate, |comp| unsafe {
        fmu_state::free(comp, FMUstate, &NAMES)
    })
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SerializedFMUstateSize, |comp| unsafe {
        fmu_state::size(comp, FMUstate, size, &NAMES)
    })
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2SerializeFMUstate, |comp| unsafe {
        fmu_state::serialize(comp, FMUstate, serializedState as *mut u8, size, &NAMES)
    })
}

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, Function::fmi2DeSerializeFMUstate, |comp| unsafe {
        fmu_state::deserialize(comp, serializedState as *const u8, size, FMUstate)
    })
}
