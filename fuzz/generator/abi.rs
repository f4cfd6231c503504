//! What the driver needs of one FMI version: the [`Fmi`] trait, the calls
//! both versions have ([`Call`]) and their arguments.

use std::ffi::{c_char, c_void};
use std::fmt;

use fmi2_shell::ModelDescription;

use super::{Driver, Source, State};

/// An instance: `fmi2Component`, `fmi3Instance`.
pub type Instance = *mut c_void;
/// An FMU state: `fmi2FMUstate`, `fmi3FMUState`.
pub type FmuState = *mut c_void;
/// A status: `fmi2Status`, `fmi3Status` (both C unsigned ints, the same
/// numbers for OK, Warning, Discard, Error and Fatal).
pub type Status = u32;

/// The experiment: fmi2SetupExperiment's arguments, or those of
/// fmi3EnterInitializationMode.
#[derive(Debug, Clone, Copy)]
pub struct Experiment {
    pub tolerance_defined: bool,
    pub tolerance: f64,
    pub start: f64,
    pub stop_defined: bool,
    pub stop: f64,
}

impl Experiment {
    /// No tolerance, no stop time, start 0 (what a caller passes that has
    /// none, e.g. to a foreign pointer).
    pub const NONE: Experiment = Experiment {
        tolerance_defined: false,
        tolerance: 0.0,
        start: 0.0,
        stop_defined: false,
        stop: 0.0,
    };

    /// A random experiment, hostile values included.
    pub fn draw(src: &mut impl Source) -> Self {
        let (tolerance_defined, tolerance) = (src.chance(70), super::real(src, None) * 1e-1);
        let start = if src.chance(60) {
            0.0
        } else {
            super::real(src, None)
        };
        let (stop_defined, stop) = (src.chance(50), start + super::real(src, None));
        Experiment {
            tolerance_defined,
            tolerance,
            start,
            stop_defined,
            stop,
        }
    }
}

impl fmt::Display for Experiment {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let e = self;
        let (td, sd) = (e.tolerance_defined, e.stop_defined);
        write!(
            f,
            "{td}, {:e}, {:e}, {sd}, {:e}",
            e.tolerance, e.start, e.stop
        )
    }
}

/// What fmi3DoStep reports besides its status (FMI 2.0's fmi2DoStep
/// reports nothing: the values stay as the caller set them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepResults {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// A call both versions have, with its arguments (slices of the lengths
/// passed; `n_values` of a set is FMI 3.0's nValues, ignored by FMI 2.0).
pub enum Call<'a> {
    EnterInitializationMode(Option<Experiment>),
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal(&'a [u32], &'a mut [f64]),
    SetReal {
        vrs: &'a [u32],
        values: &'a [f64],
        n_values: usize,
    },
    DoStep(f64, f64, &'a mut StepResults),
    GetState(&'a mut FmuState),
    SetState(FmuState),
    /// The slot (or, fmusim's misuse, the state itself as if it were one).
    FreeState(*mut FmuState),
    SerializedSize(FmuState, &'a mut usize),
    Serialize(FmuState, &'a mut [u8]),
    Deserialize(&'a [u8], &'a mut FmuState),
    EnterEventMode,
    /// fmi2NewDiscreteStates, fmi3UpdateDiscreteStates.
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    SetTime(f64),
    SetContinuousStates(&'a [f64]),
    CompletedIntegratorStep,
    GetDerivatives(&'a mut [f64]),
    GetContinuousStates(&'a mut [f64]),
    GetNominals(&'a mut [f64]),
    /// Directional derivatives (seed per known), or FMI 3.0's adjoint ones
    /// (seed per unknown, out per known).
    Derivative {
        adjoint: bool,
        unknowns: &'a [u32],
        knowns: &'a [u32],
        seed: &'a [f64],
        out: &'a mut [f64],
    },
}

/// An FMU through one FMI version: its table, the version's names and
/// table of allowed calls, its ABI, and the calls only this version has.
pub trait Fmi: Sized {
    /// "FMI 2.0", "FMI 3.0", for the reports.
    const VERSION: &'static str;
    /// Instance names: one not UTF-8, one with format directives, a plain
    /// one (NUL-terminated).
    const INSTANCE_NAMES: [&'static [u8]; 3];
    /// Whether the experiment is an argument of EnterInitializationMode
    /// (FMI 3.0) rather than of a call of its own (fmi2SetupExperiment).
    const EXPERIMENT_AT_INIT: bool;
    /// Whether the value functions take nValues (FMI 3.0).
    const HAS_N_VALUES: bool;
    /// Whether DoStep reports [`StepResults`] (FMI 3.0).
    const REPORTS_STEP_RESULTS: bool;
    /// Whether the FMU gives adjoint derivatives (FMI 3.0).
    const HAS_ADJOINT: bool;
    /// The name of FreeInstance (which returns no status).
    const FREE_INSTANCE: &'static str;

    fn desc(&self) -> &'static ModelDescription;
    /// The longest finite step the generator asks for (longer ones, which
    /// the shell would pass to the model, are cut to it).
    fn max_step(&self) -> f64;
    /// Whether a value exactly at a bound must be accepted before
    /// initialisation ends ([`super::Fmu::at_bounds_accepted`]).
    fn at_bounds_accepted(&self) -> bool;

    /// The function `call` calls, by its name in this version.
    fn name(call: &Call) -> &'static str;
    /// Whether this version's standard allows `f` in `state` (of Model
    /// Exchange if `me`).
    fn allowed(f: &str, me: bool, state: State) -> bool;
    /// Whether this version's standard lets `f` return Discard.
    fn may_discard(f: &str, me: bool) -> bool;

    /// A new instance (Model Exchange if `me`) named `name`.
    unsafe fn instantiate(&self, name: *const c_char, me: bool, logging: bool) -> Instance;
    unsafe fn free_instance(&self, c: Instance);
    /// `call` on `c`: an instance of this FMU, or a pointer it must refuse.
    unsafe fn call(&self, c: Instance, call: Call<'_>) -> Status;

    /// One random call of this version's table (which calls, how often).
    fn one_call<S: Source>(d: &mut Driver<'_, '_, Self, S>);
    /// A call only this version makes at this point of an importer's
    /// progress (FMI 2.0: fmi2SetupExperiment before initialisation, input
    /// derivatives before a step), if it makes one now.
    fn own_progress<S: Source>(d: &mut Driver<'_, '_, Self, S>) -> bool;
    /// After fmiDoStep returned Discard with `results`: the last successful
    /// time, as this version tells it.
    fn last_successful_time<S: Source>(
        d: &mut Driver<'_, '_, Self, S>,
        results: &StepResults,
    ) -> f64;
}
