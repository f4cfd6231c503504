//! The FMI 2.0 C ABI of any [`Model`]: one generic function per function of
//! fmi2Functions.h, Model Exchange and Co-Simulation, and the
//! [`export_fmi2!`](crate::export_fmi2) macro that exports them, under their
//! C names, for one model. Split by interface: this module holds the FMI
//! 2.0 magic number and guard (on [`crate::guard`], shared with FMI 3.0);
//! `common` the functions of both interfaces (instantiation, set-up and
//! modes, variable access, directional derivatives), `state` the FMU state
//! and its serialisation, `me` Model Exchange, `cs` Co-Simulation, `export`
//! the macro. FMI 3.0 ([`crate::fmi3`]) sits beside this module, on the
//! same guard ([`crate::guard`]) and [`Instance`](crate::Instance).
//!
//! The only `unsafe` of the project lives here, in [`crate::fmi3`],
//! [`crate::guard`], [`crate::fmu_state`] and in the logger's calls.
//! Each entry point:
//! - checks its pointers (a NULL component or array is an error, not a crash),
//! - asks the state-machine table whether the call is allowed now
//!   ([`crate::machine::rule`]),
//! - catches any panic, logs it and returns fmi2Error,
//! - logs failures through the importer's logger, naming the function.
//!
//! Each exported function is checked at compile time against the fmi-sys
//! function-pointer type generated from the standard header.
#![allow(non_snake_case)]
#![allow(non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2::*;

pub(crate) use crate::guard::{out, slice, slice_mut, wrong_type, Component};
use crate::machine::Function;
use crate::{CallResult, Model};

/// Marks live FMI 2.0 components, so a freed or foreign pointer (or an
/// FMI 3.0 instance of the same binary) is refused in most cases instead
/// of being used.
const MAGIC: u64 = 0x464d_4932_5368_656c; // "FMI2Shel"

/// The FMI 2.0 component behind `c`, if it is one of ours and alive.
unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    // SAFETY: see crate::guard::component.
    unsafe { crate::guard::component::<M>(c, MAGIC) }
}

/// The single entry guard ([`crate::guard::guarded`]) with the FMI 2.0 table.
#[inline]
fn guarded<M: Model>(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Component<M>) -> CallResult,
) -> fmi2Status {
    // SAFETY: see crate::guard::component.
    unsafe { crate::guard::guarded::<M, Function>(c, MAGIC, f, body) }
}

mod common;
mod cs;
mod export;
mod me;
mod state;

pub use common::*;
pub use cs::*;
pub use me::*;
pub use state::*;
