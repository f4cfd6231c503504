"""The FMI 3.0 archives (target/fmu/fmi3/, written by pack/build) against
their FMI 2.0 twins, through FMPy, an importer this project did not write:

- fmpy.validation.validate_fmu finds no problem, and the FMI 3.0
  description has the FMI 2.0 one's variables (names, value references,
  causality, variability, units, start values: the derivation keeps them);
- Co-Simulation: FMPy's simulate_fmu on the same steps gives bit-identical
  results for every output, both FMUs, several cases (other parameters,
  modes and step sizes);
- Model Exchange under FMPy's CVode at rtol 1e-8: within 1e-6 of the FMI 2.0
  run (relative to max(1, |value|)).

The FMI 3.0 archives are taken beside the FMI 2.0 ones pack/build wrote
(skipped with a message when $USMCONTACT_FMU points elsewhere and no FMI 3.0
archive is beside it)."""
import shutil
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu


@pytest.fixture(scope="session")
def pairs(fmu_path, stator_fmu, drive_fmu, tmp_path_factory):
    """{model: (FMI 2.0 archive, FMI 3.0 archive)}, copied for the session."""
    out = {}
    dest = tmp_path_factory.mktemp("fmi3")
    for name, fmi2 in (("USMContact", fmu_path), ("USMStator", stator_fmu),
                       ("USMDrive", drive_fmu)):
        src = Path(fmi2).parent / "fmi3" / f"{name}.fmu"
        if not src.is_file():
            src = Path(__file__).resolve().parents[2] / "target" / "fmu" / "fmi3" / f"{name}.fmu"
        if not src.is_file():
            pytest.skip(f"no FMI 3.0 archive of {name} (pack/build writes target/fmu/fmi3/)")
        shutil.copy(src, dest / f"{name}.fmu")
        out[name] = (fmi2, dest / f"{name}.fmu")
    return out


def outputs(path):
    md = read_model_description(path)
    return [v.name for v in md.modelVariables if v.causality == "output"]


@pytest.mark.parametrize("name", ["USMContact", "USMStator", "USMDrive"])
def test_the_fmi3_archive_is_valid_and_has_the_fmi2_variables(pairs, name):
    fmi2, fmi3 = pairs[name]
    assert validate_fmu(str(fmi3)) == []
    md2, md3 = read_model_description(fmi2), read_model_description(fmi3)
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid
    assert md3.modelExchange is not None and md3.coSimulation is not None
    # the adjoint comes with the directional derivative (the shell builds it from it)
    me2 = md2.modelExchange
    assert md3.modelExchange.providesAdjointDerivatives == me2.providesDirectionalDerivative
    # FMI 3.0 names it providesDirectionalDerivatives (the schema's attribute;
    # FMPy 0.3.32 reads only FMI 2.0's singular name, so read the XML)
    with zipfile.ZipFile(fmi3) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for tag in ("ModelExchange", "CoSimulation"):
        flag = root.find(tag).get("providesDirectionalDerivatives", "false") == "true"
        assert flag == me2.providesDirectionalDerivative, tag
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
    # the selectors: Integers with an Enumeration type of their name in FMI 2.0
    enums = {t.name: [(i.name, i.value) for i in t.items]
             for t in md2.typeDefinitions if t.type == "Enumeration"}
    assert enums, "the selectors' items are TypeDefinitions of the FMI 2.0 description"

    def fmi3_type(v):
        return "Enumeration" if v.type == "Integer" and v.name in enums else types[v.type]

    def key(v, t):
        return (v.name, v.valueReference, v.causality, v.variability, t, v.unit,
                None if v.start is None else str(v.start))

    assert [key(v, v.type) for v in md3.modelVariables] == \
        [key(v, fmi3_type(v)) for v in md2.modelVariables]
    for v in md3.modelVariables:
        if v.type == "Enumeration":
            assert [(i.name, i.value) for i in v.declaredType.items] == enums[v.name]
    assert len(md3.derivatives) == len(md2.derivatives) > 0
    assert [d.variable.derivative.name for d in md3.derivatives] == \
        [d.variable.derivative.name for d in md2.derivatives]


# (model, start values, stop time, communication step)
CS_CASES = [
    ("USMContact", {}, 2e-3, 1e-4),
    ("USMContact", {"contact_mode": 2, "F_N": 250.0, "M_L": 0.05}, 5e-3, 2.5e-4),
    ("USMContact", {"excitation": 2, "equilibrium_start": False}, 1e-3, 3e-5),
    ("USMStator", {}, 2e-4, 1e-5),
    ("USMStator", {"waveform": 2, "V_dc": 40.0, "F_d1": 2.0}, 3e-4, 7e-6),
    # the rated start-up, envelope (the default formulation)
    ("USMDrive", {"phase_shift": -1.5707963267948966, "M_L": 0.5}, 5e-3, 5e-4),
]


@pytest.mark.parametrize("name,start,stop,step", CS_CASES)
def test_co_simulation_is_bit_identical_to_fmi2(pairs, name, start, stop, step):
    fmi2, fmi3 = pairs[name]
    kw = dict(fmi_type="CoSimulation", start_values=start, stop_time=stop,
              output_interval=step, output=outputs(fmi2))
    r2, r3 = simulate_fmu(str(fmi2), **kw), simulate_fmu(str(fmi3), **kw)
    assert len(r2) == len(r3) > 3
    for n in r2.dtype.names:
        assert np.array_equal(r2[n].view(np.uint64) if r2[n].dtype == np.float64 else r2[n],
                              r3[n].view(np.uint64) if r3[n].dtype == np.float64 else r3[n]), n


ME_CASES = [
    ("USMContact", {"contact_mode": 2}, 2e-3, 1e-4),
    ("USMContact", {}, 5e-4, 2e-5),
    ("USMStator", {}, 2e-4, 1e-5),
    ("USMDrive", {"phase_shift": -1.5707963267948966, "M_L": 0.5}, 2e-3, 1e-4),
]


@pytest.mark.parametrize("name,start,stop,step", ME_CASES)
def test_model_exchange_under_cvode_agrees_with_fmi2(pairs, name, start, stop, step):
    fmi2, fmi3 = pairs[name]
    kw = dict(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8,
              start_values=start, stop_time=stop, output_interval=step, output=outputs(fmi2))
    r2, r3 = simulate_fmu(str(fmi2), **kw), simulate_fmu(str(fmi3), **kw)
    assert len(r2) == len(r3) > 3
    for n in r2.dtype.names:
        dev = np.max(np.abs(r2[n] - r3[n]) / np.maximum(1.0, np.abs(r2[n])))
        assert dev <= 1e-6, (n, dev)


# ---- intermediate update (FMI 3.0.2 §4.2.2), through FMPy's FMU3Slave ----

def _slave3(path, callback=None, required=(), early=True, enums=None):
    """An initialised FMI 3.0 Co-Simulation instance (FMPy), with the
    callback; `enums`: start values of Enumeration parameters by name."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback  # noqa: F401
    md = read_model_description(path)
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="iu")
    fmu.instantiate(earlyReturnAllowed=early, intermediateUpdate=callback,
                    requiredIntermediateVariables=list(required))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    for name, value in (enums or {}).items():
        fmu.setInt64([vr[name]], [value])
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    return fmu


def _output_vrs(path):
    md = read_model_description(path)
    return [v.valueReference for v in md.modelVariables if v.causality == "output"]


def _split_run(path, vrs, times, enums=None):
    """The outputs at each of `times` of a run without callback, split there."""
    fmu, t, out = _slave3(path, enums=enums), 0.0, []
    for t1 in times:
        fmu.doStep(t, t1 - t)
        t = t1
        out.append(fmu.getFloat64(vrs))
    fmu.terminate()
    fmu.freeInstance()
    return out


IU_CASES = [("USMContact", 3e-4, None), ("USMStator", 3e-5, None),
            # the envelope from rest: its solver's accepted steps
            ("USMDrive", 1e-4, None),
            # formulation 1, square wave: accepted steps and switching instants
            ("USMDrive", 3e-5, {"formulation": 1})]


@pytest.mark.parametrize("name,h,enums", IU_CASES)
def test_intermediate_update_at_internal_points_and_an_exact_early_return(pairs, name, h, enums):
    """USMContact calls back at its solver's accepted steps, USMStator at the
    square wave's switching instants, USMDrive at its stepper's accepted
    steps (and, formulation 1 with the square wave, the switching instants
    it splits at), and each at the step's end: increasing times inside
    (0, h], the outputs there bit for bit those of a run split at the
    points, the step itself bit for bit the one without callback; an early
    return at the second point leaves that split run's state, from which
    the next step continues it."""
    _, path = pairs[name]
    vrs = _output_vrs(path)
    seen, ask = [], {}
    holder = {}

    def update(env, time, set_requested, get_allowed, finished, can_return, requested, early_time):
        seen.append((time, holder["fmu"].getFloat64(vrs), bool(can_return), bool(get_allowed),
                     bool(set_requested), bool(finished)))
        if ask.get("at") == len(seen) - 1:
            requested[0] = True
            early_time[0] = time

    holder["fmu"] = fmu = _slave3(path, update, vrs, enums=enums)
    _, _, early, last = fmu.doStep(0.0, h)
    times = [s[0] for s in seen]
    assert not early and last == h
    assert len(times) >= 3 and times[-1] == h, times
    assert all(0.0 < a < b for a, b in zip(times, times[1:])), times
    assert all(s[3] and not s[4] and s[5] for s in seen)
    assert [s[2] for s in seen] == [True] * (len(seen) - 1) + [False]
    want = _split_run(path, vrs, times[:3], enums)
    for k in range(3):
        assert np.array_equal(np.array(seen[k][1]).view(np.uint64),
                              np.array(want[k]).view(np.uint64)), (name, k)
    plain = _slave3(path, enums=enums)
    plain.doStep(0.0, h)
    assert np.array_equal(np.array(fmu.getFloat64(vrs)).view(np.uint64),
                          np.array(plain.getFloat64(vrs)).view(np.uint64))
    for f in (fmu, plain):
        f.terminate()
        f.freeInstance()
    # early return at the second point, then on to h
    seen.clear()
    ask["at"] = 1
    holder["fmu"] = fmu = _slave3(path, update, vrs, enums=enums)
    _, _, early, last = fmu.doStep(0.0, h)
    assert early and last == times[1] and len(seen) == 2
    ask.clear()
    want = _split_run(path, vrs, [times[0], times[1], h], enums)
    assert np.array_equal(np.array(fmu.getFloat64(vrs)).view(np.uint64),
                          np.array(want[1]).view(np.uint64))
    fmu.doStep(last, h - last)
    got = np.array(fmu.getFloat64(vrs))
    assert np.array_equal(got.view(np.uint64), np.array(want[2]).view(np.uint64))
    fmu.terminate()
    fmu.freeInstance()


# ---- dependenciesKind (FMI 3.0.2 §2.4.8), checked against the equations ----

def _derivative_structure(path):
    """[(derivative vr, state vr, [(known vr, kind)])] of the FMI 3.0
    description, in the order of the continuous states."""
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    state_of = {int(v.get("valueReference")): int(v.get("derivative"))
                for v in root.find("ModelVariables") if v.get("derivative") is not None}
    out = []
    for u in root.find("ModelStructure").findall("ContinuousStateDerivative"):
        vr = int(u.get("valueReference"))
        deps = [int(d) for d in u.get("dependencies", "").split()]
        kinds = u.get("dependenciesKind", " ".join(["dependent"] * len(deps))).split()
        out.append((vr, state_of[vr], list(zip(deps, kinds))))
    return out


def _me3(path, start):
    from fmpy import extract
    from fmpy.fmi3 import FMU3Model
    md = read_model_description(path)
    fmu = FMU3Model(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="kinds")
    fmu.instantiate()
    vr_of = {v.name: v.valueReference for v in md.modelVariables}
    for name, value in start.items():
        if isinstance(value, int):
            fmu.setInt64([vr_of[name]], [value])
        else:
            fmu.setFloat64([vr_of[name]], [value])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.updateDiscreteStates()
    fmu.enterContinuousTimeMode()
    return fmu


def _x(fmu, n, get=None):
    """The continuous states (or, get="der", their derivatives) as a numpy array."""
    import ctypes
    a = (ctypes.c_double * n)()
    (fmu.getContinuousStateDerivatives if get == "der" else fmu.getContinuousStates)(a, n)
    return np.array(a)


def _set_x(fmu, x):
    import ctypes
    fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))


def _column(fmu, n, x, known, state_vrs, nominal):
    """d(derivatives)/d(known) at states x by a difference, exact up to
    rounding where the derivatives are linear in the known; and that
    rounding's bound."""
    _set_x(fmu, x)
    f0 = _x(fmu, n, "der")
    if known in state_vrs:
        j = state_vrs.index(known)
        dx = 1e-2 * nominal[j]
        xp = np.array(x)
        xp[j] += dx
        _set_x(fmu, list(xp))
        f1 = _x(fmu, n, "der")
    else:
        (u,) = fmu.getFloat64([known])
        dx = 1e-3 * abs(u) if u != 0.0 else 1e-9  # relative: within the bounds
        fmu.setFloat64([known], [u + dx])
        f1 = _x(fmu, n, "der")
        fmu.setFloat64([known], [u])
    return (f1 - f0) / dx, 64 * np.finfo(float).eps * (np.abs(f0) + np.abs(f1)) / dx


def _factors(path, start, pairs, seed=2):
    """The difference column entries of (derivative index, known) `pairs` at
    one random state (within the nominals), with these start values."""
    structure = _derivative_structure(path)
    state_vrs = [s for _, s, _ in structure]
    n = len(structure)
    fmu = _me3(path, start)
    import ctypes
    nom = (ctypes.c_double * n)()
    fmu.getNominalsOfContinuousStates(nom, n)
    nominal = np.array(nom)
    x = list(nominal * np.random.default_rng(seed).uniform(-1, 1, n))
    out = [_column(fmu, n, x, known, state_vrs, nominal)[0][k] for k, known in pairs]
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


def _non_linear_pairs(path, start, seed=1):
    """The (derivative, known, kind) pairs of the description whose
    difference column differs between two random states (each state
    within its nominal): a declared constant/fixed factor must not."""
    structure = _derivative_structure(path)
    state_vrs = [s for _, s, _ in structure]
    n = len(structure)
    fmu = _me3(path, start)
    import ctypes
    nom = (ctypes.c_double * n)()
    fmu.getNominalsOfContinuousStates(nom, n)
    nominal = np.array(nom)
    rng = np.random.default_rng(seed)
    points = [list(nominal * rng.uniform(-1, 1, n)) for _ in range(2)]
    moved = []
    for k, (dvr, _, deps) in enumerate(structure):
        for known, kind in deps:
            (c0, e0), (c1, e1) = [_column(fmu, n, x, known, state_vrs, nominal) for x in points]
            if abs(c0[k] - c1[k]) > 1e-9 * max(abs(c0[k]), abs(c1[k])) + e0[k] + e1[k]:
                moved.append((dvr, known, kind))
    fmu.terminate()
    fmu.freeInstance()
    return moved


@pytest.mark.parametrize("waveform", [1, 2])
def test_the_stators_declared_linear_dependencies_have_state_independent_factors(pairs, waveform):
    """USMStator declares dependenciesKind fixed/constant for the linear
    terms of its instantaneous equations: their difference columns are the
    same at two random states (and the check can fail: with the sine wave
    the source voltage's factor of V_dc moves with theta, declared
    dependent)."""
    _, path = pairs["USMStator"]
    moved = _non_linear_pairs(path, {"waveform": waveform})
    declared = [m for m in moved if m[2] != "dependent"]
    assert declared == [], declared
    if waveform == 2:
        assert any(kind == "dependent" for _, _, kind in moved), "the check sees a nonlinear term"


def test_usmcontacts_declared_linear_dependencies_have_state_independent_factors(pairs):
    """USMContact's fixed and constant factors (dw_R/dt = w_R_dot; F_N,
    w_R_dot and M_L in (9), (10)) are the same at two random states."""
    _, path = pairs["USMContact"]
    moved = _non_linear_pairs(path, {})
    declared = [m for m in moved if m[2] != "dependent"]
    assert declared == [], declared


@pytest.mark.parametrize("name", ["USMContact", "USMStator"])
def test_constant_factors_do_not_move_with_the_fixed_parameters(pairs, name):
    """A "constant" factor is known before initialisation (FMI 3.0.2
    §2.4.8): it stays when every fixed Float64 parameter is set 25 % higher
    in Instantiated, where a "fixed" one may move (and some do: the check can
    fail)."""
    _, path = pairs[name]
    md = read_model_description(path)
    fixed = {v.name: float(v.start) * 1.25 for v in md.modelVariables
             if v.causality == "parameter" and v.variability == "fixed" and v.type == "Float64"
             and v.start is not None and float(v.start) != 0.0}
    kinds = {}
    for k, (_, _, deps) in enumerate(_derivative_structure(path)):
        for known, kind in deps:
            kinds.setdefault(kind, []).append((k, known))
    assert kinds.get("constant"), "a constant factor to check"
    for kind in ("constant", "fixed"):
        a, b = _factors(path, {}, kinds[kind]), _factors(path, fixed, kinds[kind])
        same = np.abs(a - b) <= 1e-9 * np.maximum(np.abs(a), np.abs(b))
        if kind == "constant":
            assert same.all(), [p for p, s in zip(kinds[kind], same) if not s]
        else:
            assert not same.all(), "the fixed parameters move some fixed factor"


def test_variable_dependencies_return_the_descriptions_kinds(pairs):
    """fmi3GetVariableDependencies gives the dependenciesKind of the description."""
    from fmpy.fmi3 import fmi3DependencyKind
    _, path = pairs["USMStator"]
    structure = _derivative_structure(path)
    names = {"dependent": 5, "constant": 1, "fixed": 2, "tunable": 3, "discrete": 4}
    fmu = _me3(path, {})
    import ctypes
    for dvr, _, deps in structure:
        n = ctypes.c_size_t()
        fmu.fmi3GetNumberOfVariableDependencies(fmu.component, dvr, ctypes.byref(n))
        assert n.value == len(deps)
        m = n.value
        e, ind, ei = (ctypes.c_size_t * m)(), (ctypes.c_uint32 * m)(), (ctypes.c_size_t * m)()
        kinds = (fmi3DependencyKind * m)()
        fmu.fmi3GetVariableDependencies(fmu.component, dvr, e, ind, ei, kinds, m)
        assert list(ind) == [d for d, _ in deps]
        assert list(kinds) == [names[k] for _, k in deps]
    fmu.terminate()
    fmu.freeInstance()
