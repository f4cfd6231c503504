//! [`export_fmi2!`](crate::export_fmi2): the 44 functions under their C
//! names for one model.

/// Exports the 44 FMI 2.0 functions, under their C names, for the model
/// type `$model` (which implements [`Model`](crate::Model)). Invoke it once, in the module
/// of the cdylib crate that should hold the exported functions:
/// `pub mod fmi { fmi2_shell::export_fmi2!(crate::model::MyModel); }`.
/// Each function is checked at compile time against the fmi-sys
/// function-pointer type generated from the standard header.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        const _: () = assert!(
            $crate::input_orders_agree::<$model>(),
            "MAX_INPUT_DERIVATIVE_ORDER > 0 exactly where canInterpolateInputs"
        );
        #[no_mangle]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetTypesPlatform::<$model>()
        }
        const _: $crate::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
        #[no_mangle]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::abi::fmi2GetVersion::<$model>()
        }
        const _: $crate::fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::fmi2::fmi2Component,
            loggingOn: $crate::fmi2::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SetDebugLogging::<$model>(c, loggingOn, nCategories, categories)
            }
        }
        const _: $crate::fmi2::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::fmi2::fmi2String,
            fmuType: $crate::fmi2::fmi2Type,
            fmuGUID: $crate::fmi2::fmi2String,
            fmuResourceLocation: $crate::fmi2::fmi2String,
            functions: *const $crate::fmi2::fmi2CallbackFunctions,
            visible: $crate::fmi2::fmi2Boolean,
            loggingOn: $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Component {
            unsafe {
                $crate::abi::fmi2Instantiate::<$model>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }
        }
        const _: $crate::fmi2::fmi2InstantiateTYPE = Some(fmi2Instantiate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi2::fmi2Component) {
            unsafe { $crate::abi::fmi2FreeInstance::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::fmi2::fmi2Component,
            toleranceDefined: $crate::fmi2::fmi2Boolean,
            tolerance: $crate::fmi2::fmi2Real,
            startTime: $crate::fmi2::fmi2Real,
            stopTimeDefined: $crate::fmi2::fmi2Boolean,
            stopTime: $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SetupExperiment::<$model>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }
        }
        const _: $crate::fmi2::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterInitializationMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2ExitInitializationMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2Terminate::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2TerminateTYPE = Some(fmi2Terminate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2Reset::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2ResetTYPE = Some(fmi2Reset);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetReal::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetRealTYPE = Some(fmi2GetReal);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetInteger::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetBoolean::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetString::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2GetStringTYPE = Some(fmi2GetString);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetReal::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetRealTYPE = Some(fmi2SetReal);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetInteger::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetBoolean::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetString::<$model>(c, vr, nvr, value) }
        }
        const _: $crate::fmi2::fmi2SetStringTYPE = Some(fmi2SetString);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2FreeFMUstate::<$model>(c, FMUstate) }
        }
        const _: $crate::fmi2::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SerializedFMUstateSize::<$model>(c, FMUstate, size) }
        }
        const _: $crate::fmi2::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::fmi2::fmi2Component,
            FMUstate: $crate::fmi2::fmi2FMUstate,
            serializedState: *mut $crate::fmi2::fmi2Byte,
            size: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2SerializeFMUstate::<$model>(c, FMUstate, serializedState, size)
            }
        }
        const _: $crate::fmi2::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::fmi2::fmi2Component,
            serializedState: *const $crate::fmi2::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::fmi2::fmi2FMUstate,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2DeSerializeFMUstate::<$model>(c, serializedState, size, FMUstate)
            }
        }
        const _: $crate::fmi2::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::fmi2::fmi2Component,
            vUnknown_ref: *const $crate::fmi2::fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const $crate::fmi2::fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const $crate::fmi2::fmi2Real,
            dvUnknown: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2GetDirectionalDerivative::<$model>(
                    c,
                    vUnknown_ref,
                    nUnknown,
                    vKnown_ref,
                    nKnown,
                    dvKnown,
                    dvUnknown,
                )
            }
        }
        const _: $crate::fmi2::fmi2GetDirectionalDerivativeTYPE =
            Some(fmi2GetDirectionalDerivative);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterEventMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi2::fmi2Component,
            fmi2eventInfo: *mut $crate::fmi2::fmi2EventInfo,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2NewDiscreteStates::<$model>(c, fmi2eventInfo) }
        }
        const _: $crate::fmi2::fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2EnterContinuousTimeMode::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi2::fmi2Component,
            noSetFMUStatePriorToCurrentPoint: $crate::fmi2::fmi2Boolean,
            enterEventMode: *mut $crate::fmi2::fmi2Boolean,
            terminateSimulation: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2CompletedIntegratorStep::<$model>(
                    c,
                    noSetFMUStatePriorToCurrentPoint,
                    enterEventMode,
                    terminateSimulation,
                )
            }
        }
        const _: $crate::fmi2::fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi2::fmi2Component,
            time: $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetTime::<$model>(c, time) }
        }
        const _: $crate::fmi2::fmi2SetTimeTYPE = Some(fmi2SetTime);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x: *const $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetContinuousStates::<$model>(c, x, nx) }
        }
        const _: $crate::fmi2::fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi2::fmi2Component,
            derivatives: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetDerivatives::<$model>(c, derivatives, nx) }
        }
        const _: $crate::fmi2::fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi2::fmi2Component,
            eventIndicators: *mut $crate::fmi2::fmi2Real,
            ni: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetEventIndicators::<$model>(c, eventIndicators, ni) }
        }
        const _: $crate::fmi2::fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetContinuousStates::<$model>(c, x, nx) }
        }
        const _: $crate::fmi2::fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi2::fmi2Component,
            x_nominal: *mut $crate::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetNominalsOfContinuousStates::<$model>(c, x_nominal, nx) }
        }
        const _: $crate::fmi2::fmi2GetNominalsOfContinuousStatesTYPE =
            Some(fmi2GetNominalsOfContinuousStates);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::fmi2Integer,
            value: *const $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2SetRealInputDerivatives::<$model>(c, vr, nvr, order, value) }
        }
        const _: $crate::fmi2::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi2::fmi2Component,
            vr: *const $crate::fmi2::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::fmi2Integer,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetRealOutputDerivatives::<$model>(c, vr, nvr, order, value) }
        }
        const _: $crate::fmi2::fmi2GetRealOutputDerivativesTYPE =
            Some(fmi2GetRealOutputDerivatives);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi2::fmi2Component,
            currentCommunicationPoint: $crate::fmi2::fmi2Real,
            communicationStepSize: $crate::fmi2::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe {
                $crate::abi::fmi2DoStep::<$model>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }
        }
        const _: $crate::fmi2::fmi2DoStepTYPE = Some(fmi2DoStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi2::fmi2Component,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2CancelStep::<$model>(c) }
        }
        const _: $crate::fmi2::fmi2CancelStepTYPE = Some(fmi2CancelStep);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Status,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetStatusTYPE = Some(fmi2GetStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Real,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetRealStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Integer,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetIntegerStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2Boolean,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetBooleanStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
        #[no_mangle]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi2::fmi2Component,
            s: $crate::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi2::fmi2String,
        ) -> $crate::fmi2::fmi2Status {
            unsafe { $crate::abi::fmi2GetStringStatus::<$model>(c, s, value) }
        }
        const _: $crate::fmi2::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    };
}
