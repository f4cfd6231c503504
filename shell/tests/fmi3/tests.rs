//! The FMI 3.0 tests of the shell (see tests/fmi3.rs).
use std::ptr::{null, null_mut};

use fmi2_shell::fmi3::machine::{allowed, Function};
use fmi2_shell::{Interface, Mode};

use crate::dahlquist::vars::{Var, GUID};
use crate::dahlquist::{phi1, Dahlquist};
use crate::fmi;
use crate::harness::*;
use crate::standard::TABLE;

const TIME: u32 = Var::time as u32;
const LAMBDA: u32 = Var::lambda as u32;
const U: u32 = Var::u as u32;
const X: u32 = Var::x as u32;
const DER_X: u32 = Var::der_x as u32;
const Y: u32 = Var::y as u32;

// ---- state machine -----------------------------------------------------

const ME_MODES: [Mode; 6] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::Terminated,
    Mode::Error,
];
const CS_MODES: [Mode; 7] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepFailed,
    Mode::Terminated,
    Mode::Error,
    Mode::IntermediateUpdate,
];

#[test]
fn every_function_follows_the_standards_table_in_every_mode() {
    assert_eq!(
        TABLE.len(),
        Function::ALL.len(),
        "one row per exported function"
    );
    for &f in Function::ALL {
        let row = TABLE.iter().find(|r| r.0 == f.name());
        let (_, me, cs) =
            row.unwrap_or_else(|| panic!("{} is not in the standard's table", f.name()));
        for (interface, modes, row) in [
            (Interface::ModelExchange, &ME_MODES[..], me),
            (Interface::CoSimulation, &CS_MODES[..], cs),
        ] {
            for (m, want) in modes.iter().zip(row.chars()) {
                assert_eq!(
                    allowed(f, interface).contains(*m),
                    want == 'x',
                    "{} in {m:?} of {interface:?}",
                    f.name()
                );
            }
            // The other interface's own modes are never allowed.
            for m in ALL_MODES.iter().filter(|m| !m.belongs_to(interface)) {
                assert!(!allowed(f, interface).contains(*m), "{} in {m:?}", f.name());
            }
        }
    }
}

const ALL_MODES: [Mode; 9] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::StepComplete,
    Mode::StepFailed,
    Mode::Terminated,
    Mode::Error,
    Mode::IntermediateUpdate,
];

#[test]
fn a_refused_call_names_the_mode_and_an_error_leaves_only_the_terminated_calls() {
    let i = Inst::new(Kind::CS);
    let (s, _) = i.step(0.0, 0.1);
    i.expect_error(
        s,
        &["fmi3DoStep is not allowed in Instantiated", "Step Mode"],
    );
    // After fmi3Error: Terminated's calls (read, FMU state, reset), no step.
    assert_eq!(i.get(&[X]), vec![1.0]);
    assert_eq!(i.enter_init(None), ERROR);
    i.messages();
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    i.initialize();
    i.ok(i.step(0.0, 0.1).0, "step after reset");
    let s = unsafe { fmi::fmi3SetTime(i.c, 1.0) };
    i.expect_error(
        s,
        &["fmi3SetTime is a ModelExchange function", "CoSimulation"],
    );
    let j = Inst::new(Kind::ME);
    let s = unsafe { fmi::fmi3EnterConfigurationMode(j.c) };
    i.messages();
    j.expect_error(
        s,
        &[
            "fmi3EnterConfigurationMode is not supported",
            "no structural parameters",
        ],
    );
}

// ---- guards ------------------------------------------------------------

#[test]
fn null_and_foreign_instances_are_refused_without_a_crash() {
    assert_eq!(unsafe { fmi::fmi3Terminate(null_mut()) }, ERROR);
    unsafe { fmi::fmi3FreeInstance(null_mut()) };
    let mut block = [0u64; 4];
    let foreign = block.as_mut_ptr().cast();
    assert_eq!(unsafe { fmi::fmi3Reset(foreign) }, ERROR);
    let v = unsafe { std::ffi::CStr::from_ptr(fmi::fmi3GetVersion()) };
    assert_eq!(v.to_str(), Ok("3.0"));
}

/// One binary exports both versions: an FMI 2.0 component (its own magic
/// number) is refused by the FMI 3.0 functions, and the other way round.
#[test]
fn a_component_of_the_other_fmi_version_is_refused() {
    use fmi2_shell::abi;
    let name = std::ffi::CString::new("fmi2").unwrap();
    let guid = std::ffi::CString::new(GUID).unwrap();
    let callbacks = fmi_sys::fmi2::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let c2 = unsafe {
        abi::fmi2Instantiate::<Dahlquist>(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0)
    };
    assert!(!c2.is_null());
    assert_eq!(unsafe { fmi::fmi3Reset(c2) }, ERROR);
    unsafe { fmi::fmi3FreeInstance(c2) }; // not ours: ignored
    assert_eq!(
        unsafe { abi::fmi2Reset::<Dahlquist>(c2) },
        0,
        "still alive for FMI 2.0"
    );
    let i = Inst::new(Kind::CS);
    assert_eq!(unsafe { abi::fmi2Reset::<Dahlquist>(i.c) }, 3);
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "still alive for FMI 3.0");
    unsafe { abi::fmi2FreeInstance::<Dahlquist>(c2) };
}

#[test]
fn instantiation_checks_token_name_and_the_interfaces_options() {
    let i = instantiate(Kind::CS, "a", "{not-the-token}", false);
    assert!(i.c.is_null());
    assert!(i.messages().contains("instantiationToken"));
    let i = instantiate(Kind::ME, "  ", GUID, false);
    assert!(i.c.is_null());
    assert!(i.messages().contains("instanceName"));
    let i = instantiate(Kind::CS, "a", GUID, true);
    assert!(i.c.is_null());
    assert!(i.messages().contains("hasEventMode = false"));
}

#[test]
fn arrays_lengths_and_types_are_checked_before_the_model_is_asked() {
    let i = Inst::new(Kind::CS);
    let mut out = [0.0; 2];
    let s = unsafe { fmi::fmi3GetFloat64(i.c, [X].as_ptr(), 1, out.as_mut_ptr(), 2) };
    i.expect_error(s, &["nValues = 2", "nValueReferences = 1"]);
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    let mut n = [0i32; 1];
    let s = unsafe { fmi::fmi3GetInt32(i.c, [X].as_ptr(), 1, n.as_mut_ptr(), 1) };
    i.expect_error(s, &["x is of type Real", "fmi3GetInt32"]);
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    let mut f = [0f32; 1];
    i.ok(
        unsafe { fmi::fmi3GetFloat32(i.c, null(), 0, f.as_mut_ptr(), 0) },
        "no references: nothing to do",
    );
    let s = unsafe { fmi::fmi3GetFloat32(i.c, [U].as_ptr(), 1, f.as_mut_ptr(), 1) };
    i.expect_error(s, &["u is of type Real", "fmi3GetFloat32"]);
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    let s = unsafe { fmi::fmi3SetFloat64(i.c, [LAMBDA].as_ptr(), 1, null(), 1) };
    i.expect_error(s, &["values is NULL but its length is 1"]);
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    i.expect_error(
        i.set(&[LAMBDA], &[1e9]),
        &["lambda = 1000000000.0 is above its maximum 100.0"],
    );
    i.ok(unsafe { fmi::fmi3Reset(i.c) }, "reset");
    i.expect_error(i.set(&[99], &[1.0]), &["value reference 99"]);
}

// ---- dynamics ----------------------------------------------------------

#[test]
fn co_simulation_steps_as_the_closed_form_and_reports_where_it_ended() {
    let i = Inst::new(Kind::CS);
    i.ok(i.set(&[LAMBDA, U, X], &[-0.7, 0.3, 2.0]), "set");
    i.ok(i.enter_init(Some(0.2)), "enter");
    i.ok(i.exit_init(), "exit");
    let (s, last) = i.step(0.0, 0.1);
    i.ok(s, "step");
    assert_eq!(last, 0.1);
    let z: f64 = -0.07;
    let want = z.exp() * 2.0 + 0.1 * phi1(z) * 0.3;
    let [t, x, y] = i.get(&[TIME, X, Y])[..] else {
        unreachable!()
    };
    assert_eq!(t, 0.1);
    assert!((x - want).abs() <= 1e-15 * want.abs(), "{x} vs {want}");
    assert_eq!(x, y);
    let (s, _) = i.step(0.1, 0.2);
    i.expect_error(s, &["past stopTime"]);
}

#[test]
fn model_exchange_gives_the_derivative_and_no_time_event() {
    let i = Inst::new(Kind::ME);
    i.ok(i.set(&[LAMBDA, U], &[-0.7, 0.3]), "set");
    i.initialize();
    let (mut need, mut term, mut nom, mut val, mut defined, mut next) =
        (true, true, true, true, true, 1.0);
    let s = unsafe {
        fmi::fmi3UpdateDiscreteStates(
            i.c,
            &mut need,
            &mut term,
            &mut nom,
            &mut val,
            &mut defined,
            &mut next,
        )
    };
    i.ok(s, "update");
    assert!(!(need || term || nom || val || defined));
    i.ok(unsafe { fmi::fmi3EnterContinuousTimeMode(i.c) }, "ct");
    i.ok(unsafe { fmi::fmi3SetTime(i.c, 0.5) }, "time");
    i.ok(
        unsafe { fmi::fmi3SetContinuousStates(i.c, [3.0].as_ptr(), 1) },
        "x",
    );
    let mut dx = [0.0];
    i.ok(
        unsafe { fmi::fmi3GetContinuousStateDerivatives(i.c, dx.as_mut_ptr(), 1) },
        "dx",
    );
    assert_eq!(dx[0], -0.7 * 3.0 + 0.3);
    let mut n = 0usize;
    i.ok(
        unsafe { fmi::fmi3GetNumberOfContinuousStates(i.c, &mut n) },
        "n",
    );
    assert_eq!(n, 1);
    let s = unsafe { fmi::fmi3GetContinuousStates(i.c, dx.as_mut_ptr(), 2) };
    i.expect_error(s, &["nx = 2 but the model has 1 states"]);
}

// ---- FMU state ---------------------------------------------------------

/// The bits of time, x and y after `n` steps of 0.1 from `t`.
fn record(i: &Inst, mut t: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for _ in 0..n {
        i.ok(i.step(t, 0.1).0, "step");
        t += 0.1;
        out.extend(i.get(&[TIME, X, Y]).iter().map(|v| v.to_bits()));
    }
    out
}

#[test]
fn fmu_states_and_their_serialisation_continue_bit_for_bit() {
    let i = Inst::new(Kind::CS);
    i.ok(i.set(&[LAMBDA, U], &[-0.7, 0.3]), "set");
    i.initialize();
    let t = 0.1 + 0.1 + 0.1;
    record(&i, 0.0, 3);
    let state = i.get_state();
    let first = record(&i, t, 5);
    i.ok(unsafe { fmi::fmi3SetFMUState(i.c, state) }, "restore");
    assert_eq!(record(&i, t, 5), first, "restored");
    let bytes = i.serialize(state);
    let j = Inst::new(Kind::CS);
    let mut restored: fmi3FMUState = null_mut();
    j.ok(
        unsafe { fmi::fmi3DeserializeFMUState(j.c, bytes.as_ptr(), bytes.len(), &mut restored) },
        "deserialise",
    );
    j.ok(unsafe { fmi::fmi3SetFMUState(j.c, restored) }, "set");
    assert_eq!(record(&j, t, 5), first, "deserialised in another instance");
    let mut state = state;
    i.ok(unsafe { fmi::fmi3FreeFMUState(i.c, &mut state) }, "free");
    assert!(state.is_null());
    let s = unsafe { fmi::fmi3SetFMUState(j.c, restored.cast::<u8>().wrapping_add(8).cast()) };
    j.expect_error(s, &["fmi3SetFMUState", "not made by this instance"]);
    let k = Inst::new(Kind::ME);
    let mut other: fmi3FMUState = null_mut();
    let s = unsafe { fmi::fmi3DeserializeFMUState(k.c, bytes.as_ptr(), bytes.len(), &mut other) };
    k.expect_error(
        s,
        &["interface = CoSimulation, but this instance is ModelExchange"],
    );
}

// ---- derivatives -------------------------------------------------------

#[test]
fn the_adjoint_is_the_transpose_of_the_directional_derivative_bit_for_bit() {
    let i = Inst::new(Kind::ME);
    i.ok(i.set(&[LAMBDA, U], &[-0.7, 0.3]), "set");
    i.initialize();
    let (unknowns, knowns) = ([DER_X, Y], [X, U]);
    // J[r][k] from unit seeds of the directional derivative.
    let mut jac = [[0.0; 2]; 2];
    for k in 0..2 {
        let mut e = [0.0; 2];
        e[k] = 1.0;
        let (s, col) = i.directional(&unknowns, &knowns, &e);
        i.ok(s, "directional");
        for r in 0..2 {
            jac[r][k] = col[r];
        }
    }
    assert_eq!(jac, [[-0.7, 1.0], [1.0, 0.0]], "the closed form");
    for r in 0..2 {
        let mut e = [0.0; 2];
        e[r] = 1.0;
        let (s, row) = i.adjoint(&unknowns, &knowns, &e);
        i.ok(s, "adjoint");
        assert_eq!(
            row.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            jac[r].map(f64::to_bits)
        );
    }
    let w = [0.3, -1.7];
    let (s, got) = i.adjoint(&unknowns, &knowns, &w);
    i.ok(s, "adjoint");
    let want: Vec<f64> = (0..2)
        .map(|k| w[0] * jac[0][k] + w[1] * jac[1][k])
        .collect();
    assert_eq!(got, want);
    let (s, _) = i.adjoint(&unknowns, &[X, LAMBDA], &w);
    i.expect_error(
        s,
        &["knowns 1 (lambda) is neither a continuous state nor a continuous Real input"],
    );
}

fn dependencies(i: &Inst, vr: u32) -> (fmi3Status, Vec<u32>) {
    let (s, ind, _) = dependencies_and_kinds(i, vr);
    (s, ind)
}

fn dependencies_and_kinds(i: &Inst, vr: u32) -> (fmi3Status, Vec<u32>, Vec<fmi3DependencyKind>) {
    let mut n = 0usize;
    let s = unsafe { fmi::fmi3GetNumberOfVariableDependencies(i.c, vr, &mut n) };
    if s != OK {
        return (s, vec![], vec![]);
    }
    let (mut e, mut ind, mut ei, mut kinds) = (vec![9; n], vec![0; n], vec![9; n], vec![0; n]);
    let s = unsafe {
        fmi::fmi3GetVariableDependencies(
            i.c,
            vr,
            e.as_mut_ptr(),
            ind.as_mut_ptr(),
            ei.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    assert!(e.iter().chain(&ei).all(|&x| x == 0), "scalars");
    (s, ind, kinds)
}

/// The description's dependenciesKind, and what they claim: dx/dt =
/// lambda x + u is linear in u with the constant factor 1 and in x with
/// the fixed factor lambda (the directional derivatives are those factors
/// at any state and input); y = x has the constant factor 1.
#[test]
fn the_dependency_kinds_are_the_descriptions_and_the_factors_hold() {
    const DEPENDENT: fmi3DependencyKind = fmi3DependencyKind_fmi3Dependent;
    const CONSTANT: fmi3DependencyKind = fmi3DependencyKind_fmi3Constant;
    const FIXED: fmi3DependencyKind = fmi3DependencyKind_fmi3Fixed;
    let i = Inst::new(Kind::ME);
    i.ok(i.set(&[LAMBDA], &[-0.7]), "set");
    i.ok(i.enter_init(None), "enter");
    // during initialisation: no kind given for der(x), the default
    assert_eq!(dependencies_and_kinds(&i, DER_X).2, [DEPENDENT; 3]);
    assert_eq!(dependencies_and_kinds(&i, Y).2, [CONSTANT]);
    i.ok(i.exit_init(), "exit");
    assert_eq!(
        dependencies_and_kinds(&i, DER_X),
        (OK, vec![U, X], vec![CONSTANT, FIXED])
    );
    assert_eq!(dependencies_and_kinds(&i, Y), (OK, vec![X], vec![CONSTANT]));
    i.ok(unsafe { fmi::fmi3EnterContinuousTimeMode(i.c) }, "ct");
    for (x, u) in [(2.0, 0.3), (-5.0, 7.0)] {
        i.ok(i.set(&[U], &[u]), "u");
        i.ok(unsafe { fmi::fmi3SetContinuousStates(i.c, &x, 1) }, "x");
        assert_eq!(i.directional(&[DER_X], &[U], &[1.0]), (OK, vec![1.0]));
        assert_eq!(i.directional(&[DER_X], &[X], &[1.0]), (OK, vec![-0.7]));
        assert_eq!(i.directional(&[Y], &[X], &[1.0]), (OK, vec![1.0]));
    }
}

#[test]
fn the_dependencies_are_the_model_structures() {
    use fmi2_shell::Model;
    let i = Inst::new(Kind::ME);
    i.ok(i.enter_init(None), "enter");
    // InitialUnknowns during initialisation.
    let d = Dahlquist::description();
    assert_eq!(dependencies(&i, DER_X), (OK, vec![LAMBDA, U, X]));
    i.ok(i.exit_init(), "exit");
    assert_eq!(dependencies(&i, DER_X), (OK, vec![U, X]));
    assert_eq!(dependencies(&i, Y), (OK, vec![X]));
    let (s, _) = dependencies(&i, TIME);
    i.expect_error(s, &["time (value reference 0) is not an unknown"]);
    assert_eq!(d.unknowns.len(), 2);
}
