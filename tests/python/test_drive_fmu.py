"""USMDrive, the whole motor as one FMU (docs/drive.md, "The USMDrive FMU"),
against the two-FMU Model Exchange composition of USMStator and USMContact
(pack/drivesim/me_ref.py: both FMUs' states integrated together by scipy's BDF,
the coupling exact at every right-hand side), over the rated start-up from rest
(V_dc 65.3 V, f_s 45 kHz, phase_shift -90 deg, F_N 400 N, M_L 0.5 N m):

- (i) envelope, Co-Simulation at 1 ms and 10 ms communication steps: within
  1e-4 of each signal's peak (omega_R, w1_hat, i1_hat) at every point;
- (ii) envelope, Model Exchange under FMPy's CVode: the same;
- (iii) instantaneous (fundamental waveform), Co-Simulation, 1 ms from rest
  against USMStator formulation 1 + USMContact excitation 2 in ME;
- (iv) FMI 3.0 Co-Simulation bit-identical to FMI 2.0;
- (v) "right at any step" (docs/drive.md, the section of that name) in FMPy's
  simulate_fmu, each waveform:
  communication steps of 10 us, 0.1 ms, 1 ms and 10 ms agree at their common
  points (0, 10, 20 ms) within 1e-4 of each peak, and the 1 ms run is the ME
  composition within 1e-4 of each peak at every 1 ms point;
- fmpy validation of both archives; the ledger closes in Co-Simulation.

The longer studies (communication steps of 10 us and 0.1 ms, 2 ms of the
instantaneous formulation): USMDRIVE_LONG=1 pytest tests/python/test_drive_fmu.py.
"""
import math
import os
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

pytest.importorskip("scipy")
ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "pack"))
from drivesim import anystep  # noqa: E402
from drivesim.cs_fmpy import FMU as DriveFMU  # noqa: E402
from drivesim.me_ref import MeDrive  # noqa: E402
from drivesim.system import fmu_paths  # noqa: E402
from fmus import FMU  # noqa: E402

LONG = bool(os.environ.get("USMDRIVE_LONG"))
RATED = dict(phase_shift=-math.pi / 2, M_L=0.5)
PEAKS = [("omega_R", "contact.omega_R"), ("w1_hat", "stator.w1_hat"), ("i1_hat", "stator.i1_hat")]
T_END = 0.02


@pytest.fixture(scope="module")
def paths(fmu_path, tmp_path_factory):
    """USMDrive's two archives (conftest's fmu_path runs pack/build), copied."""
    dest = tmp_path_factory.mktemp("drive")
    out = {}
    for version, sub in (("fmi2", ""), ("fmi3", "fmi3")):
        src = ROOT / "target" / "fmu" / sub / "USMDrive.fmu"
        assert src.is_file(), f"{src} is missing: run pack/build"
        (dest / version).mkdir()
        out[version] = shutil.copy(src, dest / version / "USMDrive.fmu")
    return out


@pytest.fixture(scope="module")
def drive(paths, tmp_path_factory):
    return FMU.open(paths["fmi2"], unzipdir=tmp_path_factory.mktemp("drive_unzipped"))


def me_reference(form, t_end, points):
    """The two-FMU ME composition at `points`: {drive output name: array}."""
    fmus = {k: DriveFMU.open(p) for k, p in fmu_paths().items()}
    me = MeDrive(form, fmus=fmus, **RATED)
    out, _, _ = me.run(t_end, [n for _, n in PEAKS], points, rtol=1e-9)
    me.free()
    return {d: out[n] for d, n in PEAKS}


@pytest.fixture(scope="module")
def envelope_reference():
    return me_reference("env", T_END, np.linspace(0.0, T_END, 21))


def cs_run(drive, h, t_end=T_END, **start):
    """USMDrive in Co-Simulation at steps of h: {output: array at 0, h, ...}."""
    names = [d for d, _ in PEAKS]
    with drive.slave(tolerance=1e-6, **RATED, **start) as inst:
        first = np.array([inst.get(*names)])
        _, rows = inst.run(t_end, h, names)
    rows = np.vstack([first, rows])
    return {n: rows[:, k] for k, n in enumerate(names)}


def worst(run, ref, every=1):
    """max over the signals of max |run - ref| / peak(ref), ref sampled every `every`."""
    return max(np.max(np.abs(run[n] - ref[n][::every])) / np.max(np.abs(ref[n])) for n, _ in PEAKS)


def test_both_archives_are_valid(paths):
    for p in paths.values():
        assert validate_fmu(str(p)) == []


@pytest.mark.parametrize("h", [1e-3, 1e-2])
def test_envelope_co_simulation_is_the_two_fmu_me_composition(drive, envelope_reference, h):
    """(i): measured 1 ms: see docs/drive.md; within 1e-4 of each peak."""
    every = int(round(h / 1e-3))
    run = cs_run(drive, h)
    err = worst(run, envelope_reference, every)
    print(f"USMDrive CS at {h} s vs the ME composition: {err:.2e} of the peak")
    assert err < 1e-4


def test_envelope_model_exchange_under_cvode(drive, envelope_reference):
    """(ii): FMPy's CVode at rtol 1e-8 (output every 0.1 ms: CVode's 500
    steps per output interval), within 1e-4 of each peak."""
    r = drive.simulate(fmi_type="ModelExchange", stop_time=T_END, output_interval=1e-4,
                       relative_tolerance=1e-8, start_values=RATED, output=[d for d, _ in PEAKS])
    run = {n: r[n][::10] for n, _ in PEAKS}
    err = worst(run, envelope_reference)
    print(f"USMDrive ME (CVode) vs the ME composition: {err:.2e} of the peak")
    assert err < 1e-4


def test_instantaneous_co_simulation_is_the_two_fmu_me_composition(drive):
    """(iii): formulation 1, fundamental waveform (the reference's), 1 ms from
    rest (2 ms with USMDRIVE_LONG) at steps of 0.1 ms, within 1e-4 of each peak."""
    t_end = 2e-3 if LONG else 1e-3
    points = np.linspace(0.0, t_end, int(round(t_end / 1e-4)) + 1)
    ref = me_reference("inst", t_end, points)
    run = cs_run(drive, 1e-4, t_end, formulation=1, waveform=2)
    err = worst(run, ref)
    print(f"USMDrive formulation 1 CS vs the ME composition over {t_end} s: {err:.2e} of the peak")
    assert err < 1e-4


@pytest.mark.parametrize("waveform", sorted(anystep.WAVEFORMS))
def test_right_at_any_step_in_simulate_fmu(drive, envelope_reference, waveform):
    """(v): one simulate_fmu run per step (output_interval = the step, one
    doStep per output), tolerance 1e-6; the peaks those of the ME
    composition. The envelope takes the fundamental of either waveform: the
    runs of both waveforms are the same bit for bit (checked at 1 ms)."""
    runs = {h: anystep.usmdrive(h, waveform, drive) for h in anystep.STEPS}
    peak = {n: np.max(np.abs(envelope_reference[n])) for n, _ in PEAKS}
    common = np.linspace(0.0, T_END, 3)
    finest = anystep.at(runs[min(runs)], common)
    spread = max(anystep.worst(anystep.at(r, common), finest, peak) for r in runs.values())
    one_ms = anystep.at(runs[1e-3], np.linspace(0.0, T_END, 21))
    err = anystep.worst(one_ms, envelope_reference, peak)
    print(f"USMDrive {anystep.WAVEFORMS[waveform]}: steps 10 us .. 10 ms spread {spread:.2e}, "
          f"1 ms vs the ME composition {err:.2e} of each peak")
    assert spread < 1e-4 and err < 1e-4
    other = anystep.usmdrive(1e-3, 3 - waveform, drive)
    assert all(np.array_equal(other[n], runs[1e-3][n]) for n in ("time", *anystep.PEAKS))


def test_fmi3_co_simulation_is_bit_identical_to_fmi2(paths):
    """(iv): FMPy's simulate_fmu on the same steps, every output."""
    kw = dict(fmi_type="CoSimulation", stop_time=T_END, output_interval=1e-3,
              start_values=RATED, validate=False)
    r2, r3 = simulate_fmu(str(paths["fmi2"]), **kw), simulate_fmu(str(paths["fmi3"]), **kw)
    assert r2.dtype.names == r3.dtype.names
    for n in r2.dtype.names:
        assert np.array_equal(r2[n], r3[n]), n


@pytest.mark.parametrize("formulation, tolerance, t_end, h", [
    (2, 1e-6, T_END, 1e-3),
    # formulation 1 (Gauss-Legendre collocation) at its equal-accuracy
    # tolerance and at the default, 0.5 ms from rest
    (1, 5e-3, 5e-4, 1e-4), (1, 1e-6, 5e-4, 1e-4)])
def test_the_ledger_closes_in_co_simulation(drive, formulation, tolerance, t_end, h):
    """E_in + E_retune = every loss + load + layer/port + E_stored - E_stored(0)
    over the start-up, to 1e-8 of the input; every term named."""
    with drive.slave(tolerance=tolerance, formulation=formulation, **RATED) as inst:
        e0 = inst.get("E_stored")
        inst.run(t_end, h, ["E_in"])
        g = dict(zip(NAMES, inst.get(*NAMES)))
    inp = g["E_in"] + g["E_retune"]
    terms = (g["E_copper"] + g["E_dielectric"] + g["E_damping"] + g["E_t"] - g["E_m"] + g["E_load"]
             + g["E_axial_damping"] + g["E_preload"] + g["E_contact_envelope"] + g["E_n"] - g["E_axial"]
             + g["E_stored"] - e0)
    print(f"ledger residual {(inp - terms) / inp:.2e} of the input {inp:.4f} J")
    assert abs(inp - terms) < 1e-8 * inp
    assert g["E_t"] - g["E_m"] > 0 and g["E_load"] > 0


NAMES = ["E_in", "E_retune", "E_copper", "E_dielectric", "E_damping", "E_t", "E_m", "E_load",
         "E_axial_damping", "E_preload", "E_contact_envelope", "E_n", "E_axial", "E_stored"]


@pytest.mark.skipif(not LONG, reason="USMDRIVE_LONG=1: the 10 us and 0.1 ms communication steps")
@pytest.mark.parametrize("h", [1e-5, 1e-4])
def test_envelope_short_steps_agree(drive, envelope_reference, h):
    every = int(round(1e-3 / h))
    run = cs_run(drive, h)
    run = {n: v[::every] for n, v in run.items()}
    err = worst(run, envelope_reference)
    print(f"USMDrive CS at {h} s vs the ME composition: {err:.2e} of the peak")
    assert err < 1e-4


def test_square_wave_time_events_in_model_exchange(drive):
    """Formulation 1 with the square wave: Model Exchange under CVode
    (rtol 1e-8), the switching instants time events, against Co-Simulation
    at tolerance 1e-8 (the switchings step boundaries) over 0.2 ms at every 10 us, within 1e-5
    of each peak."""
    start = dict(RATED, formulation=1)
    names = [d for d, _ in PEAKS]
    me = drive.simulate(fmi_type="ModelExchange", stop_time=2e-4, output_interval=1e-6,
                        relative_tolerance=1e-8, start_values=start, output=names)
    # both at 1e-8: formulation 1 takes the experiment's tolerance as given
    cs = drive.simulate(fmi_type="CoSimulation", stop_time=2e-4, output_interval=1e-5,
                        relative_tolerance=1e-8, start_values=start, output=names)
    assert len(me) > 200  # the events' own points besides the 201 outputs
    err = 0.0
    for n in names:
        at = np.interp(cs["time"], me["time"], me[n])
        err = max(err, np.max(np.abs(at - cs[n])) / np.max(np.abs(cs[n])))
    print(f"USMDrive formulation 1, square wave: ME (time events) vs CS {err:.2e} of the peak")
    assert err < 1e-5


def test_the_parameters_and_inputs_are_the_two_fmus(paths):
    """Every parameter and input of USMStator and USMContact keeps its name,
    type, unit, start value and range in USMDrive, except those formulation
    fixes (excitation, contact_mode), the ledger's switch integrate_energies
    (always integrated) and formulation's default (2, envelope)."""
    from fmpy import read_model_description
    drive = {v.name: v for v in read_model_description(str(paths["fmi2"])).modelVariables}
    skip = {"excitation", "contact_mode", "integrate_energies", "formulation",
            "F_d1", "F_d2", "F_d1_sin", "F_d1_cos", "F_d2_sin", "F_d2_cos",
            "w1_hat", "w2_hat", "phi_m", "w1", "w2", "w1_dot", "w2_dot"}  # coupling inputs
    checked = 0
    for p in fmu_paths().values():
        for v in read_model_description(str(p)).modelVariables:
            if v.causality not in ("parameter", "input") or v.name in skip:
                continue
            d = drive.get(v.name)
            assert d is not None, f"{v.name} is missing"
            for attr in ("type", "causality", "variability", "unit"):
                assert getattr(d, attr) == getattr(v, attr), (v.name, attr)
            for attr in ("start", "min", "max"):  # as numbers: 1e3 and 1000 alike
                a, b = getattr(d, attr), getattr(v, attr)
                assert (a is None) == (b is None), (v.name, attr)
                if a is not None and v.type == "Real":
                    assert float(a) == float(b), (v.name, attr, a, b)
                elif a is not None:
                    assert a == b, (v.name, attr, a, b)
            checked += 1
    # f_s of both; USMStator per mode and phase, sensor_gain, k_drift, V_ratio2;
    # USMContact's contact_law, cT_k
    assert checked == 38
    assert drive["formulation"].start == "2"
