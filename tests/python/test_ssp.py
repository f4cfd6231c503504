"""The drive as an SSP 1.0 archive (pack/drivesim/ssp.py, target/ssp/TwoFmuDrive.ssp):

- its .ssd and .ssv files are valid against the SSP 1.0 schemas (FMPy ships
  them), and a broken copy is not (the validation is real);
- it holds the FMUs pack/build wrote, the OSP files' connections and start
  values (both made from drivesim/system.py), and the connectors' units as
  the FMUs define them;
- libcosim runs it (CosimExecution.from_ssp_file) bit-identical to the OSP
  file, at the annotated base step and at another one, with commands;
- FMPy's simulate_ssp runs it (given the parameter set, which it does not
  take from the .ssd) and agrees with libcosim at the same step.
"""
import os
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("libcosimpy")
etree = pytest.importorskip("lxml.etree")
fmpy = pytest.importorskip("fmpy")
PACK = Path(__file__).resolve().parents[2] / "pack"
sys.path.insert(0, str(PACK))
from drivesim import osp, record, ssp  # noqa: E402
from drivesim.cs_libcosim import CosimDrive  # noqa: E402
from drivesim.system import LINKS, ROOT, fmu_paths, start_values  # noqa: E402
from fmpy.ssp.simulation import simulate_ssp  # noqa: E402

SCHEMA = Path(fmpy.__file__).parent / "ssp" / "schema"
Q = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
C = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
V = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
SIGNALS = {"env": ["stator.w1_hat", "stator.w2_hat", "stator.phi_m", "contact.F_d1_cos",
                   "contact.F_d2_sin", "contact.omega_R", "stator.P_in"],
           "inst": ["stator.w1", "stator.w2_dot", "contact.F_d1", "contact.omega_R", "stator.i1"]}


@pytest.fixture(scope="module")
def archive(fmu_path, tmp_path_factory):
    """The archive made from the FMUs pack/build wrote (conftest's fmu_path
    runs pack/build, which writes target/ssp/TwoFmuDrive.ssp too)."""
    assert all(p.is_file() for p in fmu_paths().values()), "pack/build did not write both FMUs"
    if not os.environ.get("USMCONTACT_FMU"):  # else conftest ran no pack/build
        assert (ROOT / "target" / "ssp" / "TwoFmuDrive.ssp").is_file(), "pack/build did not write the SSP archive"
    return Path(ssp.write(tmp_path_factory.mktemp("ssp") / "TwoFmuDrive.ssp"))


def _members(archive, suffix):
    with zipfile.ZipFile(archive) as z:
        return {n: z.read(n) for n in z.namelist() if n.endswith(suffix)}


def _schema(name):
    return etree.XMLSchema(etree.parse(str(SCHEMA / name)))


def test_archive_holds_what_it_should(archive):
    with zipfile.ZipFile(archive) as z:
        names = set(z.namelist())
        assert names == {"SystemStructure.ssd", "Instantaneous.ssd", "resources/USMStator.fmu",
                         "resources/USMContact.fmu"} | {ssp.ssv_name(i, f) for i in fmu_paths() for f in LINKS}
        for inst, path in fmu_paths().items():
            assert z.read(ssp.resource(inst)) == path.read_bytes(), f"{inst}: not the FMU pack/build wrote"


@pytest.mark.parametrize("suffix, xsd", [(".ssd", "SystemStructureDescription.xsd"),
                                         (".ssv", "SystemStructureParameterValues.xsd")])
def test_valid_against_the_ssp_schemas(archive, suffix, xsd):
    schema = _schema(xsd)
    files = _members(archive, suffix)
    assert len(files) == (2 if suffix == ".ssd" else 4)
    for name, text in files.items():
        assert schema.validate(etree.fromstring(text)), (name, [str(e) for e in schema.error_log])
    # the schema checks: a connector of a kind SSP does not know, a parameter
    # without its type, are refused
    broken = next(iter(files.values())).decode()
    broken = broken.replace('kind="input"', 'kind="sideways"', 1) if suffix == ".ssd" else \
        broken.replace('<ssv:Integer value="2"/>', "", 1)
    assert broken != next(iter(files.values())).decode()
    assert not schema.validate(etree.fromstring(broken.encode()))


def _osp(form):
    """(connections, {simulator: {variable: value text}}) of the committed OSP file."""
    root = ET.parse(osp.osp_file(form)).getroot()
    ns = "{" + osp.NS + "}"
    links = [tuple(f"{v.get('simulator')}.{v.get('name')}" for v in c.iter(ns + "Variable"))
             for c in root.iter(ns + "VariableConnection")]
    start = {s.get("name"): {iv.get("variable"): next(iter(iv)).get("value") for iv in s.iter(ns + "InitialValue")}
             for s in root.iter(ns + "Simulator")}
    return links, start


@pytest.mark.parametrize("form", sorted(LINKS))
def test_same_system_as_the_osp_file(archive, form):
    """Connections, start values and the base step of the OSP file; every
    connector's unit declared with the base units of the FMU's definition."""
    with zipfile.ZipFile(archive) as z:
        root = ET.fromstring(z.read(ssp.SSD_FILE[form]))
        ssv = {i: ET.fromstring(z.read(ssp.ssv_name(i, form))) for i in fmu_paths()}
    links, start = _osp(form)
    assert [(f"{c.get('startElement')}.{c.get('startConnector')}", f"{c.get('endElement')}.{c.get('endConnector')}")
            for c in root.iter(Q + "Connection")] == links == LINKS[form]
    for inst, ps in ssv.items():
        got = {p.get("name"): next(iter(p)).get("value") for p in ps.iter(V + "Parameter")}
        assert got == start[inst] and set(got) == set(start_values(form)[inst])
    fixed = root.find(f"{Q}DefaultExperiment/{Q}Annotations/{C}Annotation")[0][0]
    assert float(fixed.get("baseStepSize")) == osp.BASE_STEP[form]
    units = {u.get("name"): {k: int(v) for k, v in u.find(C + "BaseUnit").attrib.items()}
             for u in root.iter(C + "Unit")}
    seen = set()
    for comp in root.iter(Q + "Component"):
        variables, fmu_units = ssp.describe(fmu_paths()[comp.get("name")])
        for con in comp.iter(Q + "Connector"):
            unit = next(iter(con)).get("unit")
            assert unit == variables[con.get("name")][2] and unit in units, (comp.get("name"), con.get("name"))
            assert units[unit] == {k: int(v) for k, v in fmu_units[unit].items()}
            seen.add(unit)
    assert seen == set(units) == {"env": {"m", "rad", "N", "rad/s"}, "inst": {"m", "m/s", "N", "rad/s"}}[form]


def _libcosim(form, step, archive=None, command=None):
    """n steps of libcosim's drive (OSP file, or the archive), a command at half time."""
    h = step or osp.BASE_STEP[form]
    n = 60 if form == "env" else 400
    with CosimDrive(form, step, archive=archive) as d:
        return record.run(d, n * h, SIGNALS[form], controller=None if command is None else (
            lambda t, v: command if abs(t - n * h / 2) < h / 2 else {}))


@pytest.mark.parametrize("form, step", [("env", None), ("env", 5e-4), ("inst", None)])
def test_libcosim_runs_it_bit_identical_to_the_osp_file(archive, form, step):
    """libcosim from the archive (the .ssp itself for SystemStructure.ssd, the
    unpacked .ssd for Instantaneous.ssd) and from the OSP file: every recorded
    signal equal bit for bit, a command changed halfway through."""
    cmd = {"V_dc": 50.0} if form == "env" else {"f_s": 44e3}
    a = _libcosim(form, step, command=cmd)
    b = _libcosim(form, step, archive=archive, command=cmd)
    w = a["contact.omega_R"]
    assert np.max(abs(w)) > (1.0 if form == "env" else 1e-3)  # the drive moved: the parameters acted
    for s in SIGNALS[form]:
        assert np.array_equal(a[s], b[s]), s


def _fmpy(archive, h, t_end, parameters=True, extra=None):
    """FMPy's simulate_ssp of SystemStructure.ssd, given the archive's parameter
    set (and extra {hierarchical name: Real value}); its row k holds the values
    after the step from k h (its time column: k h)."""
    from fmpy.ssp.ssd import Parameter
    ps = ssp.fmpy_parameter_set(archive) if parameters else None
    for name, value in (extra or {}).items():
        p = Parameter(name=name)
        p.type, p.value = "Real", repr(value)
        ps.parameters.append(p)
    return simulate_ssp(str(archive), stop_time=t_end, step_size=h, parameter_set=ps)


def _stator_initial_outputs():
    """{"contact.<input>": value} of the stator's connected outputs after its
    initialisation (what libcosim hands the contact in initialisation mode)."""
    from drivesim.cs_fmpy import FMU
    s = FMU.open(fmu_paths()["stator"]).slave(**start_values("env")["stator"])
    out = {f"contact.{b.split('.')[1]}": s.get(a.split(".")[1])
           for a, b in LINKS["env"] if a.startswith("stator.")}
    s.free()
    return out


def _deviation(got, ref, h):
    """{signal: |got - ref| / peak |ref| per communication point}."""
    n = len(ref["time"])
    assert np.allclose(got["time"][:n] + h, ref["time"], rtol=0, atol=1e-12)
    return {s: abs(got[s][:n] - ref[s]) / np.max(abs(ref[s])) for s in SIGNALS["env"] if s in got.dtype.names}


def test_fmpy_simulate_ssp_agrees_with_libcosim(archive):
    """FMPy's simulate_ssp (Jacobi, like libcosim) against libcosim at the same
    1 ms step over 60 ms, both from the archive: the connectors' signals
    within 1e-5 of each one's peak (measured 7.5e-7, F_d1_cos after the
    second step), 1e-7 from the 5th step on (measured 5.2e-9). The difference
    is the contact's initialisation: libcosim hands it the stator's initial
    outputs (w_hat = 0) in initialisation mode, FMPy sets connected inputs
    before each step only, so the contact's equilibrium_start solves for its
    start values (0.98 um); given those outputs as start values too, FMPy
    is libcosim's run to 1e-13 (measured 4.0e-15). Without the parameter set
    (FMPy takes none from the .ssd) the stator runs its default formulation
    and omega_R is off by 1.9 times its peak."""
    h, t_end = 1e-3, 0.06
    ref = _libcosim("env", h, archive=archive)
    d = _deviation(_fmpy(archive, h, t_end), ref, h)
    assert set(d) >= {"stator.w1_hat", "contact.F_d1_cos", "contact.omega_R"}
    worst, late = ({s: v.max() for s, v in d.items()}, {s: v[4:].max() for s, v in d.items()})
    assert max(worst.values()) < 1e-5, worst
    assert max(late.values()) < 1e-7, late
    init = _stator_initial_outputs()
    assert set(init) == {"contact.w1_hat", "contact.w2_hat", "contact.phi_m"}
    same = {s: v.max() for s, v in _deviation(_fmpy(archive, h, t_end, extra=init), ref, h).items()}
    assert max(same.values()) < 1e-13, same
    off = _fmpy(archive, h, 0.01, parameters=False)
    k = len(off)
    assert np.max(abs(off["contact.omega_R"][4:k] - ref["contact.omega_R"][4:k])) > \
        0.1 * np.max(abs(ref["contact.omega_R"][:k]))
