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
def pairs(fmu_path, stator_fmu, tmp_path_factory):
    """{model: (FMI 2.0 archive, FMI 3.0 archive)}, copied for the session."""
    out = {}
    dest = tmp_path_factory.mktemp("fmi3")
    for name, fmi2 in (("USMContact", fmu_path), ("USMStator", stator_fmu)):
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


@pytest.mark.parametrize("name", ["USMContact", "USMStator"])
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


# ---- intermediate update (FMI 3.0.2 §4.2.4), through FMPy's FMU3Slave ----

def _slave3(path, callback=None, required=(), early=True):
    """An initialised FMI 3.0 Co-Simulation instance (FMPy), with the callback."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback  # noqa: F401
    md = read_model_description(path)
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="iu")
    fmu.instantiate(earlyReturnAllowed=early, intermediateUpdate=callback,
                    requiredIntermediateVariables=list(required))
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    return fmu


def _output_vrs(path):
    md = read_model_description(path)
    return [v.valueReference for v in md.modelVariables if v.causality == "output"]


def _split_run(path, vrs, times):
    """The outputs at each of `times` of a run without callback, split there."""
    fmu, t, out = _slave3(path), 0.0, []
    for t1 in times:
        fmu.doStep(t, t1 - t)
        t = t1
        out.append(fmu.getFloat64(vrs))
    fmu.terminate()
    fmu.freeInstance()
    return out


IU_CASES = [("USMContact", 3e-4), ("USMStator", 3e-5)]


@pytest.mark.parametrize("name,h", IU_CASES)
def test_intermediate_update_at_internal_points_and_an_exact_early_return(pairs, name, h):
    """USMContact calls back at its solver's accepted steps, USMStator at the
    square wave's switching instants, and both at the step's end: increasing
    times inside (0, h], the outputs there bit for bit those of a run split
    at the points, the step itself bit for bit the one without callback; an
    early return at the second point leaves that split run's state, from
    which the next step continues it."""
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

    holder["fmu"] = fmu = _slave3(path, update, vrs)
    _, _, early, last = fmu.doStep(0.0, h)
    times = [s[0] for s in seen]
    assert not early and last == h
    assert len(times) >= 3 and times[-1] == h, times
    assert all(0.0 < a < b for a, b in zip(times, times[1:])), times
    assert all(s[3] and not s[4] and s[5] for s in seen)
    assert [s[2] for s in seen] == [True] * (len(seen) - 1) + [False]
    want = _split_run(path, vrs, times[:3])
    for k in range(3):
        assert np.array_equal(np.array(seen[k][1]).view(np.uint64),
                              np.array(want[k]).view(np.uint64)), (name, k)
    plain = _slave3(path)
    plain.doStep(0.0, h)
    assert np.array_equal(np.array(fmu.getFloat64(vrs)).view(np.uint64),
                          np.array(plain.getFloat64(vrs)).view(np.uint64))
    for f in (fmu, plain):
        f.terminate()
        f.freeInstance()
    # early return at the second point, then on to h
    seen.clear()
    ask["at"] = 1
    holder["fmu"] = fmu = _slave3(path, update, vrs)
    _, _, early, last = fmu.doStep(0.0, h)
    assert early and last == times[1] and len(seen) == 2
    ask.clear()
    want = _split_run(path, vrs, [times[0], times[1], h])
    assert np.array_equal(np.array(fmu.getFloat64(vrs)).view(np.uint64),
                          np.array(want[1]).view(np.uint64))
    fmu.doStep(last, h - last)
    got = np.array(fmu.getFloat64(vrs))
    assert np.array_equal(got.view(np.uint64), np.array(want[2]).view(np.uint64))
    fmu.terminate()
    fmu.freeInstance()
