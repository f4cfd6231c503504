//! Every FMI 2.0 function of an FMU binary, from the one list of the shell
//! (`fmi2_functions!`): looked up by name in a loaded library with the
//! fmi-sys function-pointer types ([`Api::load`]), or taken from the `fmi`
//! module of an FMU crate linked into the test ([`linked_api!`]). Shared by
//! the ABI tests, the fuzz generator and the benchmark driver.
#![allow(non_snake_case, dead_code)]
use fmi_sys::fmi2::*;
use libloading::Library;

/// `Option<F>` -> `F`: the fmi-sys types are `Option<unsafe extern "C" fn ..>`.
pub trait OptFn {
    type F;
}
impl<F> OptFn for Option<F> {
    type F = F;
}

macro_rules! api {
    ($($f:ident : $t:ident),* $(,)?) => {
        /// Every FMI 2.0 function of the cdylib, looked up by name.
        pub struct Api { $(pub $f: <$t as OptFn>::F,)* }
        impl Api {
            /// # Safety
            /// `lib` must be an FMI 2.0 binary: each symbol of that name has the standard's type.
            pub unsafe fn load(lib: &Library) -> Api {
                Api { $($f: {
                    let sym = unsafe { lib.get::<$t>(stringify!($f).as_bytes()) }
                        .unwrap_or_else(|e| panic!("{} is not exported: {e}", stringify!($f)));
                    (*sym).unwrap_or_else(|| panic!("{} resolves to NULL", stringify!($f)))
                },)* }
            }
        }
    };
}

fmi2_shell::fmi2_functions!(api);

/// `fmi2_shell::fmi2_functions!(linked_api)`: the [`Api`] of the exported
/// functions of the module named `fmi` at the call site (`use
/// usm_stator::fmi;`), for an FMU crate linked into the binary. Only one FMU
/// crate per binary: each exports `fmi2DoStep` and the rest under the same C
/// names, and the linker resolves all of them to one crate's.
#[allow(unused_macros)]
macro_rules! linked_api {
    ($($f:ident : $t:ident),* $(,)?) => {
        Api { $($f: fmi::$f,)* }
    };
}
#[allow(unused_imports)]
pub(crate) use linked_api;

/// Calls every function of `a` that takes a component (40 of them) with `c`
/// and otherwise valid arguments (value reference `vr`, state vectors of
/// `n_states`); returns (function, status). For the NULL, foreign and
/// misaligned components the shell must refuse, whatever the FMU.
pub fn call_all(
    a: &Api,
    c: fmi2Component,
    vr: fmi2ValueReference,
    n_states: usize,
) -> Vec<(&'static str, fmi2Status)> {
    let vr = [vr];
    let mut r = vec![0.0f64; n_states.max(3)];
    let mut i = [0i32; 3];
    let mut s: [fmi2String; 1] = [std::ptr::null()];
    let mut st: fmi2Status = fmi2Status_fmi2OK;
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    let mut bytes = [0 as fmi2Byte; 16];
    let mut info = fmi2EventInfo::default();
    let (mut b1, mut b2) = (0, 0);
    let cat = std::ffi::CString::new("logAll").unwrap_or_default();
    let cats = [cat.as_ptr()];
    let order = [1i32];
    // SAFETY: the caller's component is one the shell must refuse before it
    // reads anything else; every other pointer is valid for its length.
    unsafe {
        vec![
            (
                "fmi2SetDebugLogging",
                (a.fmi2SetDebugLogging)(c, 1, 1, cats.as_ptr()),
            ),
            (
                "fmi2SetupExperiment",
                (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                (a.fmi2EnterInitializationMode)(c),
            ),
            (
                "fmi2ExitInitializationMode",
                (a.fmi2ExitInitializationMode)(c),
            ),
            ("fmi2Terminate", (a.fmi2Terminate)(c)),
            ("fmi2Reset", (a.fmi2Reset)(c)),
            (
                "fmi2GetReal",
                (a.fmi2GetReal)(c, vr.as_ptr(), 1, r.as_mut_ptr()),
            ),
            (
                "fmi2GetInteger",
                (a.fmi2GetInteger)(c, vr.as_ptr(), 1, i.as_mut_ptr()),
            ),
            (
                "fmi2GetBoolean",
                (a.fmi2GetBoolean)(c, vr.as_ptr(), 1, i.as_mut_ptr()),
            ),
            (
                "fmi2GetString",
                (a.fmi2GetString)(c, vr.as_ptr(), 1, s.as_mut_ptr()),
            ),
            (
                "fmi2SetReal",
                (a.fmi2SetReal)(c, vr.as_ptr(), 1, r.as_ptr()),
            ),
            (
                "fmi2SetInteger",
                (a.fmi2SetInteger)(c, vr.as_ptr(), 1, i.as_ptr()),
            ),
            (
                "fmi2SetBoolean",
                (a.fmi2SetBoolean)(c, vr.as_ptr(), 1, i.as_ptr()),
            ),
            (
                "fmi2SetString",
                (a.fmi2SetString)(c, vr.as_ptr(), 1, s.as_ptr()),
            ),
            ("fmi2GetFMUstate", (a.fmi2GetFMUstate)(c, &mut state)),
            ("fmi2SetFMUstate", (a.fmi2SetFMUstate)(c, state)),
            ("fmi2FreeFMUstate", (a.fmi2FreeFMUstate)(c, &mut state)),
            (
                "fmi2SerializedFMUstateSize",
                (a.fmi2SerializedFMUstateSize)(c, state, &mut size),
            ),
            (
                "fmi2SerializeFMUstate",
                (a.fmi2SerializeFMUstate)(c, state, bytes.as_mut_ptr(), 16),
            ),
            (
                "fmi2DeSerializeFMUstate",
                (a.fmi2DeSerializeFMUstate)(c, bytes.as_ptr(), 16, &mut state),
            ),
            (
                "fmi2GetDirectionalDerivative",
                (a.fmi2GetDirectionalDerivative)(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    r.as_ptr(),
                    r.as_mut_ptr(),
                ),
            ),
            ("fmi2EnterEventMode", (a.fmi2EnterEventMode)(c)),
            (
                "fmi2NewDiscreteStates",
                (a.fmi2NewDiscreteStates)(c, &mut info),
            ),
            (
                "fmi2EnterContinuousTimeMode",
                (a.fmi2EnterContinuousTimeMode)(c),
            ),
            (
                "fmi2CompletedIntegratorStep",
                (a.fmi2CompletedIntegratorStep)(c, 1, &mut b1, &mut b2),
            ),
            ("fmi2SetTime", (a.fmi2SetTime)(c, 0.0)),
            (
                "fmi2SetContinuousStates",
                (a.fmi2SetContinuousStates)(c, r.as_ptr(), n_states),
            ),
            (
                "fmi2GetDerivatives",
                (a.fmi2GetDerivatives)(c, r.as_mut_ptr(), n_states),
            ),
            (
                "fmi2GetEventIndicators",
                (a.fmi2GetEventIndicators)(c, r.as_mut_ptr(), 0),
            ),
            (
                "fmi2GetContinuousStates",
                (a.fmi2GetContinuousStates)(c, r.as_mut_ptr(), n_states),
            ),
            (
                "fmi2GetNominalsOfContinuousStates",
                (a.fmi2GetNominalsOfContinuousStates)(c, r.as_mut_ptr(), n_states),
            ),
            (
                "fmi2SetRealInputDerivatives",
                (a.fmi2SetRealInputDerivatives)(c, vr.as_ptr(), 1, order.as_ptr(), r.as_ptr()),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                (a.fmi2GetRealOutputDerivatives)(c, vr.as_ptr(), 1, order.as_ptr(), r.as_mut_ptr()),
            ),
            ("fmi2DoStep", (a.fmi2DoStep)(c, 0.0, 1e-6, 1)),
            ("fmi2CancelStep", (a.fmi2CancelStep)(c)),
            (
                "fmi2GetStatus",
                (a.fmi2GetStatus)(c, fmi2StatusKind_fmi2DoStepStatus, &mut st),
            ),
            (
                "fmi2GetRealStatus",
                (a.fmi2GetRealStatus)(c, fmi2StatusKind_fmi2LastSuccessfulTime, r.as_mut_ptr()),
            ),
            (
                "fmi2GetIntegerStatus",
                (a.fmi2GetIntegerStatus)(c, fmi2StatusKind_fmi2DoStepStatus, i.as_mut_ptr()),
            ),
            (
                "fmi2GetBooleanStatus",
                (a.fmi2GetBooleanStatus)(c, fmi2StatusKind_fmi2Terminated, i.as_mut_ptr()),
            ),
            (
                "fmi2GetStringStatus",
                (a.fmi2GetStringStatus)(c, fmi2StatusKind_fmi2PendingStatus, s.as_mut_ptr()),
            ),
        ]
    }
}
