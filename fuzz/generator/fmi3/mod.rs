//! FMI 3.0 for the driver: the same binaries export the fmi3* functions.
//! The FMU ([`Fmu3`]), its names, the standard's table
//! (shell/tests/fmi3/standard.rs, a transcription of FMI 3.0.2 §2.3, §3.2,
//! §4.2) and the ABI ([`Fmi`] for [`Fmu3`]); its own calls (other types,
//! output derivatives, dependencies, unsupported functions) in `calls.rs`.
//! FMI 3.0 has no input derivatives (no fmi3SetInputDerivatives), so the
//! FMI 2.0 driver's input-derivative case has no counterpart here.

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};

use fmi2_shell::ModelDescription;
use fmi_sys::fmi3::*;

use super::{Call, Driver, Experiment, Fmi, Instance, Source, State, Status, StepResults};
use crate::fmi_api::OptFn;

mod calls;
#[path = "../../../shell/tests/fmi3/standard.rs"]
mod standard;

macro_rules! api3 {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every FMI 3.0 function of an FMU, as function pointers.
        #[allow(non_snake_case)]
        pub struct Api3 { $(pub $f: <$t as OptFn>::F,)* }
    };
}
fmi2_shell::fmi3_functions!(api3);

/// `fmi2_shell::fmi3_functions!(linked_api3)`: the [`Api3`] of the
/// exported functions of the module named `fmi` at the call site (`use
/// usm_contact::fmi3 as fmi;`), for an FMU crate linked into the binary.
#[allow(unused_macros)]
macro_rules! linked_api3 {
    ($($f:ident : $t:ident),* $(,)?) => {
        $crate::generator::fmi3::Api3 { $($f: fmi::$f,)* }
    };
}
#[allow(unused_imports)]
pub(crate) use linked_api3;

/// The FMU under test through FMI 3.0.
pub struct Fmu3 {
    pub api: Api3,
    pub desc: &'static ModelDescription,
    /// The longest finite step asked for (as [`super::Fmu::max_step`]).
    pub max_step: f64,
    /// As [`super::Fmu::at_bounds_accepted`].
    pub at_bounds_accepted: bool,
}

/// Whether the standard allows `f` in `state` (of Model Exchange if `me`).
fn allowed(f: &str, me: bool, state: State) -> bool {
    let (_, me_row, cs_row) = standard::TABLE
        .iter()
        .find(|(name, _, _)| *name == f)
        .unwrap_or_else(|| panic!("{f} is not in the FMI 3.0 table"));
    let row = if me { me_row } else { cs_row };
    // The columns of both versions' tables are in the same order.
    row.as_bytes()[state as usize] == b'x'
}

/// The functions that may return fmi3Discard (FMI 3.0.2 §2.2.3 and the
/// functions' own texts): the value setters, Model Exchange's evaluations,
/// fmi3DoStep.
fn may_discard(f: &str, me: bool) -> bool {
    let setter = f.starts_with("fmi3Set")
        && !matches!(f, "fmi3SetFMUState" | "fmi3SetDebugLogging" | "fmi3SetTime");
    let me_only = [
        "fmi3GetFloat64",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3SetContinuousStates",
    ];
    setter || (me && me_only.contains(&f)) || (!me && f == "fmi3DoStep")
}

/// The importer's logger: reads every message (a message that is not a
/// NUL-terminated string would fault here, under ASan at once).
unsafe extern "C" fn read_message(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    for s in [category, message] {
        if !s.is_null() {
            // SAFETY: the FMU passes NUL-terminated strings.
            std::hint::black_box(unsafe { CStr::from_ptr(s) }.to_bytes().len());
        }
    }
}

impl Fmi for Fmu3 {
    const VERSION: &'static str = "FMI 3.0";
    const INSTANCE_NAMES: [&'static [u8]; 3] =
        [b"fuzz3-\xff\xfe-not-utf8\0", b"fuzz3 %s %n\0", b"fuzz3\0"];
    const EXPERIMENT_AT_INIT: bool = true;
    const HAS_N_VALUES: bool = true;
    const REPORTS_STEP_RESULTS: bool = true;
    const HAS_ADJOINT: bool = true;
    const FREE_INSTANCE: &'static str = "fmi3FreeInstance";

    fn desc(&self) -> &'static ModelDescription {
        self.desc
    }
    fn max_step(&self) -> f64 {
        self.max_step
    }
    fn at_bounds_accepted(&self) -> bool {
        self.at_bounds_accepted
    }

    fn name(call: &Call) -> &'static str {
        match call {
            Call::EnterInitializationMode(_) => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetReal(..) => "fmi3GetFloat64",
            Call::SetReal { .. } => "fmi3SetFloat64",
            Call::DoStep(..) => "fmi3DoStep",
            Call::GetState(_) => "fmi3GetFMUState",
            Call::SetState(_) => "fmi3SetFMUState",
            Call::FreeState(_) => "fmi3FreeFMUState",
            Call::SerializedSize(..) => "fmi3SerializedFMUStateSize",
            Call::Serialize(..) => "fmi3SerializeFMUState",
            Call::Deserialize(..) => "fmi3DeserializeFMUState",
            Call::EnterEventMode => "fmi3EnterEventMode",
            Call::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            Call::SetTime(_) => "fmi3SetTime",
            Call::SetContinuousStates(_) => "fmi3SetContinuousStates",
            Call::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            Call::GetDerivatives(_) => "fmi3GetContinuousStateDerivatives",
            Call::GetContinuousStates(_) => "fmi3GetContinuousStates",
            Call::GetNominals(_) => "fmi3GetNominalsOfContinuousStates",
            Call::Derivative { adjoint: true, .. } => "fmi3GetAdjointDerivative",
            Call::Derivative { .. } => "fmi3GetDirectionalDerivative",
        }
    }
    fn allowed(f: &str, me: bool, state: State) -> bool {
        allowed(f, me, state)
    }
    fn may_discard(f: &str, me: bool) -> bool {
        may_discard(f, me)
    }

    unsafe fn instantiate(&self, name: *const c_char, me: bool, logging: bool) -> Instance {
        let token = std::ffi::CString::new(self.desc.guid).unwrap_or_default();
        let (token, env, f) = (token.as_ptr(), null_mut::<c_void>(), &self.api);
        // SAFETY: valid strings and a callback that outlives the instance.
        unsafe {
            if me {
                let log = Some(read_message as _);
                (f.fmi3InstantiateModelExchange)(name, token, null(), false, logging, env, log)
            } else {
                (f.fmi3InstantiateCoSimulation)(
                    name,
                    token,
                    null(),
                    false,
                    logging,
                    false,
                    false,
                    null(),
                    0,
                    env,
                    Some(read_message),
                    None,
                )
            }
        }
    }

    unsafe fn free_instance(&self, c: Instance) {
        // SAFETY: as the caller's.
        unsafe { (self.api.fmi3FreeInstance)(c) }
    }

    unsafe fn call(&self, c: Instance, call: Call<'_>) -> Status {
        let f = &self.api;
        // SAFETY: as the caller's; every slice passed with its length.
        unsafe {
            match call {
                Call::EnterInitializationMode(e) => {
                    let e = e.unwrap_or(Experiment::NONE);
                    let (td, tol, sd) = (e.tolerance_defined, e.tolerance, e.stop_defined);
                    (f.fmi3EnterInitializationMode)(c, td, tol, e.start, sd, e.stop)
                }
                Call::ExitInitializationMode => (f.fmi3ExitInitializationMode)(c),
                Call::Terminate => (f.fmi3Terminate)(c),
                Call::Reset => (f.fmi3Reset)(c),
                Call::GetReal(vrs, out) => {
                    (f.fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
                }
                Call::SetReal {
                    vrs,
                    values,
                    n_values,
                } => {
                    let n = n_values.min(values.len());
                    (f.fmi3SetFloat64)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n)
                }
                Call::DoStep(t0, h, r) => (f.fmi3DoStep)(
                    c,
                    t0,
                    h,
                    false,
                    &mut r.event_handling_needed,
                    &mut r.terminate_simulation,
                    &mut r.early_return,
                    &mut r.last_successful_time,
                ),
                Call::GetState(slot) => (f.fmi3GetFMUState)(c, slot),
                Call::SetState(s) => (f.fmi3SetFMUState)(c, s),
                Call::FreeState(slot) => (f.fmi3FreeFMUState)(c, slot),
                Call::SerializedSize(s, size) => (f.fmi3SerializedFMUStateSize)(c, s, size),
                Call::Serialize(s, buf) => {
                    (f.fmi3SerializeFMUState)(c, s, buf.as_mut_ptr(), buf.len())
                }
                Call::Deserialize(bytes, out) => {
                    (f.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), out)
                }
                Call::EnterEventMode => (f.fmi3EnterEventMode)(c),
                Call::UpdateDiscreteStates => {
                    let [mut b0, mut b1, mut b2, mut b3, mut b4] = [false; 5];
                    let mut next = 0.0;
                    let (b0, b1, b2, b3, b4) = (&mut b0, &mut b1, &mut b2, &mut b3, &mut b4);
                    (f.fmi3UpdateDiscreteStates)(c, b0, b1, b2, b3, b4, &mut next)
                }
                Call::EnterContinuousTimeMode => (f.fmi3EnterContinuousTimeMode)(c),
                Call::SetTime(t) => (f.fmi3SetTime)(c, t),
                Call::SetContinuousStates(x) => (f.fmi3SetContinuousStates)(c, x.as_ptr(), x.len()),
                Call::CompletedIntegratorStep => {
                    let (mut enter, mut terminate) = (true, true);
                    (f.fmi3CompletedIntegratorStep)(c, true, &mut enter, &mut terminate)
                }
                Call::GetDerivatives(out) => {
                    (f.fmi3GetContinuousStateDerivatives)(c, out.as_mut_ptr(), out.len())
                }
                Call::GetContinuousStates(out) => {
                    (f.fmi3GetContinuousStates)(c, out.as_mut_ptr(), out.len())
                }
                Call::GetNominals(out) => {
                    (f.fmi3GetNominalsOfContinuousStates)(c, out.as_mut_ptr(), out.len())
                }
                Call::Derivative {
                    adjoint,
                    unknowns,
                    knowns,
                    seed,
                    out,
                } => {
                    let g = if adjoint {
                        f.fmi3GetAdjointDerivative
                    } else {
                        f.fmi3GetDirectionalDerivative
                    };
                    g(
                        c,
                        unknowns.as_ptr(),
                        unknowns.len(),
                        knowns.as_ptr(),
                        knowns.len(),
                        seed.as_ptr(),
                        seed.len(),
                        out.as_mut_ptr(),
                        out.len(),
                    )
                }
            }
        }
    }

    fn one_call<S: Source>(d: &mut Driver<'_, '_, Self, S>) {
        d.table_call();
    }
    /// FMI 3.0 has no call of its own in an importer's progress.
    fn own_progress<S: Source>(_: &mut Driver<'_, '_, Self, S>) -> bool {
        false
    }
    /// fmi3DoStep's own result.
    fn last_successful_time<S: Source>(_: &mut Driver<'_, '_, Self, S>, r: &StepResults) -> f64 {
        r.last_successful_time
    }
}
