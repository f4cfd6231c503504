//! FMI 2.0 for the driver: the FMU ([`Fmu`]), its names, the standard's
//! table ([`crate::standard`]) and the ABI ([`Fmi`] for [`Fmu`]); its own
//! calls in `calls.rs` and `overrun.rs`.

use std::ffi::c_char;
use std::ptr::null_mut;

use fmi2_shell::ModelDescription;
use fmi_sys::fmi2::*;

use super::{Call, Driver, Fmi, Instance, Source, State, Status, StepResults};
use crate::fmi_api::Api;

mod calls;
mod overrun;

/// The FMU under test through FMI 2.0: its exported functions and its
/// generated table.
pub struct Fmu {
    pub api: Api,
    pub desc: &'static ModelDescription,
    /// The longest finite step the generator asks for (longer ones, which
    /// the shell would pass to the model, are cut to it): `f64::INFINITY`,
    /// unless the model is known not to bound a doStep's work (then the
    /// test that names the defect says so).
    pub max_step: f64,
    /// Whether a step whose input derivatives carry an input past its
    /// bound must be refused (docs/reliability.md, "Inputs along their
    /// derivatives obey the bounds"; fixed in the shell: true for
    /// every FMU on it); false counts such steps in
    /// [`super::Stats::known_defect_item2`] instead of failing.
    pub input_derivatives_bounded: bool,
    /// Whether a parameter or input exactly at its min or max must be
    /// accepted before initialisation ends: false while the description's
    /// bounds are not those the model checks (the documented ranges,
    /// docs/reliability.md, "Bounded doStep": USMStator's m, k, C_p and L have
    /// min="0" and refuse 0 until the `ranges` branch lands); the refusals are
    /// then counted in [`super::Stats::known_defect_item1`].
    pub at_bounds_accepted: bool,
}

/// The functions the standard lets return fmi2Discard (§2.1.3, §2.1.7, §4.2.2).
fn may_discard(f: &str, me: bool) -> bool {
    let common = f.starts_with("fmi2Set") && f != "fmi2SetFMUstate" && f != "fmi2SetupExperiment";
    let me_only = [
        "fmi2GetReal",
        "fmi2GetDerivatives",
        "fmi2GetContinuousStates",
        "fmi2GetEventIndicators",
    ];
    let cs_only = [
        "fmi2DoStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    common
        || (me && me_only.contains(&f))
        || (!me && cs_only.contains(&f))
        // Documented in fmi2Functions.h for SetContinuousStates (ME).
        || (me && f == "fmi2SetContinuousStates")
}

impl Fmi for Fmu {
    const VERSION: &'static str = "FMI 2.0";
    const INSTANCE_NAMES: [&'static [u8]; 3] =
        [b"fuzz-\xff\xfe-not-utf8\0", b"fuzz %s %n\0", b"fuzz\0"];
    const EXPERIMENT_AT_INIT: bool = false;
    const HAS_N_VALUES: bool = false;
    const REPORTS_STEP_RESULTS: bool = false;
    const HAS_ADJOINT: bool = false;
    const FREE_INSTANCE: &'static str = "fmi2FreeInstance";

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
            Call::EnterInitializationMode(_) => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal(..) => "fmi2GetReal",
            Call::SetReal { .. } => "fmi2SetReal",
            Call::DoStep(..) => "fmi2DoStep",
            Call::GetState(_) => "fmi2GetFMUstate",
            Call::SetState(_) => "fmi2SetFMUstate",
            Call::FreeState(_) => "fmi2FreeFMUstate",
            Call::SerializedSize(..) => "fmi2SerializedFMUstateSize",
            Call::Serialize(..) => "fmi2SerializeFMUstate",
            Call::Deserialize(..) => "fmi2DeSerializeFMUstate",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::UpdateDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::SetTime(_) => "fmi2SetTime",
            Call::SetContinuousStates(_) => "fmi2SetContinuousStates",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::GetDerivatives(_) => "fmi2GetDerivatives",
            Call::GetContinuousStates(_) => "fmi2GetContinuousStates",
            Call::GetNominals(_) => "fmi2GetNominalsOfContinuousStates",
            Call::Derivative { .. } => "fmi2GetDirectionalDerivative",
        }
    }
    fn allowed(f: &str, me: bool, state: State) -> bool {
        crate::standard::allowed(f, me, state)
    }
    fn may_discard(f: &str, me: bool) -> bool {
        may_discard(f, me)
    }

    unsafe fn instantiate(&self, name: *const c_char, me: bool, logging: bool) -> Instance {
        let cb = fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let guid = std::ffi::CString::new(self.desc.guid).unwrap_or_default();
        let kind = if me {
            fmi2Type_fmi2ModelExchange
        } else {
            fmi2Type_fmi2CoSimulation
        };
        // SAFETY: valid strings and callbacks for the call (the shell
        // copies what it keeps).
        let (guid, dir) = (guid.as_ptr(), c"file:///tmp".as_ptr());
        unsafe { (self.api.fmi2Instantiate)(name, kind, guid, dir, &cb, 0, logging.into()) }
    }

    unsafe fn free_instance(&self, c: Instance) {
        // SAFETY: as the caller's.
        unsafe { (self.api.fmi2FreeInstance)(c) }
    }

    unsafe fn call(&self, c: Instance, call: Call<'_>) -> Status {
        let f = &self.api;
        // SAFETY: as the caller's; every slice passed with its length.
        unsafe {
            match call {
                // the experiment went to fmi2SetupExperiment before
                Call::EnterInitializationMode(_) => (f.fmi2EnterInitializationMode)(c),
                Call::ExitInitializationMode => (f.fmi2ExitInitializationMode)(c),
                Call::Terminate => (f.fmi2Terminate)(c),
                Call::Reset => (f.fmi2Reset)(c),
                Call::GetReal(vrs, out) => {
                    (f.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                }
                // no nValues in FMI 2.0: one value per reference
                Call::SetReal { vrs, values, .. } => {
                    (f.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
                }
                // nothing reported besides the status: results untouched
                Call::DoStep(t0, h, _) => (f.fmi2DoStep)(c, t0, h, 0),
                Call::GetState(slot) => (f.fmi2GetFMUstate)(c, slot),
                Call::SetState(s) => (f.fmi2SetFMUstate)(c, s),
                Call::FreeState(slot) => (f.fmi2FreeFMUstate)(c, slot),
                Call::SerializedSize(s, size) => (f.fmi2SerializedFMUstateSize)(c, s, size),
                Call::Serialize(s, buf) => {
                    (f.fmi2SerializeFMUstate)(c, s, buf.as_mut_ptr().cast(), buf.len())
                }
                Call::Deserialize(bytes, out) => {
                    (f.fmi2DeSerializeFMUstate)(c, bytes.as_ptr().cast(), bytes.len(), out)
                }
                Call::EnterEventMode => (f.fmi2EnterEventMode)(c),
                Call::UpdateDiscreteStates => {
                    let mut info = fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: 0,
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    (f.fmi2NewDiscreteStates)(c, &mut info)
                }
                Call::EnterContinuousTimeMode => (f.fmi2EnterContinuousTimeMode)(c),
                Call::SetTime(t) => (f.fmi2SetTime)(c, t),
                Call::SetContinuousStates(x) => (f.fmi2SetContinuousStates)(c, x.as_ptr(), x.len()),
                Call::CompletedIntegratorStep => {
                    let (mut enter, mut terminate) = (0, 0);
                    (f.fmi2CompletedIntegratorStep)(c, 1, &mut enter, &mut terminate)
                }
                Call::GetDerivatives(out) => (f.fmi2GetDerivatives)(c, out.as_mut_ptr(), out.len()),
                Call::GetContinuousStates(out) => {
                    (f.fmi2GetContinuousStates)(c, out.as_mut_ptr(), out.len())
                }
                Call::GetNominals(out) => {
                    (f.fmi2GetNominalsOfContinuousStates)(c, out.as_mut_ptr(), out.len())
                }
                // FMI 2.0 has no adjoint derivatives (HAS_ADJOINT false)
                Call::Derivative {
                    unknowns,
                    knowns,
                    seed,
                    out,
                    ..
                } => (f.fmi2GetDirectionalDerivative)(
                    c,
                    unknowns.as_ptr(),
                    unknowns.len(),
                    knowns.as_ptr(),
                    knowns.len(),
                    seed.as_ptr(),
                    out.as_mut_ptr(),
                ),
            }
        }
    }

    fn one_call<S: Source>(d: &mut Driver<'_, '_, Self, S>) {
        d.table_call();
    }
    fn own_progress<S: Source>(d: &mut Driver<'_, '_, Self, S>) -> bool {
        d.own_progress()
    }
    fn last_successful_time<S: Source>(d: &mut Driver<'_, '_, Self, S>, _: &StepResults) -> f64 {
        d.last_successful_time()
    }
}
