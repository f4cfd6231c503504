"""The three FMUs in Reference-FMUs' fmusim (v0.0.39), an importer this project did
not write: Co-Simulation, Model Exchange with its CVode, and its FMU state
round trip through a file, each with the FMI 2.0 archive (target/fmu/) and
the FMI 3.0 one (target/fmu/fmi3/). Run where the environment variable FMUSIM names
an fmusim binary (docs/importers.md says how to build one); skipped otherwise.

- `--interface-type cs`: the FMU's own solver at fmusim's output interval;
  FMPy's simulate_fmu at the same communication step gives the same run
  (fmusim prints 16 significant digits: agreement to 1e-14 of each output's peak);
- `--interface-type me --solver cvode --tolerance 1e-8`: fmusim's CVode
  (SUNDIALS BDF, Debian's 6.4) against FMPy's CVode at the same relative
  tolerance and output points, each output to 1e-6 of its peak (measured
  3e-16: the same integrator with the same settings takes the same steps;
  another SUNDIALS version may not, hence 100 rtol);
- the state round trip, in both interfaces: a run to T/2 ends with
  `--final-fmu-state-file`, a second from T/2 starts with
  `--initial-fmu-state-file`; its outputs are the one run's to T. fmusim
  v0.0.39 hands the state itself, not its address, to fmi2FreeFMUstate and
  stops on any status but fmi2OK (docs/importers.md, "fmusim"): the FMUs recognise
  their own state by its pointer, free it and answer fmi2OK.
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

FMUSIM = os.environ.get("FMUSIM")
pytestmark = pytest.mark.skipif(
    not FMUSIM, reason="FMUSIM is not set: these tests run Reference-FMUs' fmusim v0.0.39 where "
    "FMUSIM names its binary (built by hand from source: docs/importers.md)")
fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
# per FMU: a stop time, a communication (and output) interval, start values
# (--start-value), the outputs compared. fmusim ends a run at the first
# output point within 1e-5 s of the stop time (its FMIIsClose is absolute):
# an interval above 1e-5 s, or its last points, and a saved state, come early
CASES = {
    "USMContact": dict(stop=0.01, interval=1e-4, start={}, outputs=["omega_R", "M_R", "F_Rz"]),
    "USMStator": dict(stop=1e-3, interval=2.5e-5, start={"waveform": 2},
                      outputs=["w1", "w2", "i1", "w1_hat", "P_in"]),
    # the envelope (default), its start-up from rest: the amplitudes rise
    "USMDrive": dict(stop=2e-3, interval=1e-4, start={},
                     outputs=["w1_hat", "i1_hat", "F_Rz", "w_R", "P_in"]),
}


class FreeStateRefused(AssertionError):
    """fmusim stopped because the FMU did not answer its fmi2FreeFMUstate(state
    itself) with fmi2OK (docs/importers.md, "fmusim")."""


@pytest.fixture(scope="module")
def fmusim():
    path = Path(FMUSIM)
    assert path.is_file() and os.access(path, os.X_OK), f"FMUSIM={FMUSIM} is not an executable"
    out = subprocess.run([str(path), "--version"], capture_output=True, text=True, check=True).stdout
    assert "0.0.39" in out, f"FMUSIM={FMUSIM} is {out.strip()!r}, not fmusim v0.0.39"
    return path


VERSIONS = ["2.0", "3.0"]


@pytest.fixture(scope="module")
def fmus(fmu_path):
    """The FMUs in both FMI versions as pack/build wrote them (conftest's
    fmu_path runs pack/build): {(model, version): path}."""
    folder = {"2.0": ROOT / "target" / "fmu", "3.0": ROOT / "target" / "fmu" / "fmi3"}
    paths = {(m, v): folder[v] / f"{m}.fmu" for m in CASES for v in VERSIONS}
    assert all(p.is_file() for p in paths.values()), paths
    return paths


def run_fmusim(fmusim, fmu, out, *options, start=None, logs=None):
    """Runs fmusim, returns the output CSV as a structured array; a failing
    run raises with fmusim's log (FreeStateRefused: fmusim's fmi2FreeFMUstate
    given the state itself). logs: a list that receives fmusim's log (stdout and
    stderr) as one string."""
    cmd = [str(fmusim), "--logging-on", "--log-level", "warning", *options, "--output-file", str(out)]
    for name, value in (start or {}).items():
        cmd += ["--start-value", name, repr(value)]
    cmd.append(str(fmu))
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    log = p.stdout + p.stderr
    if logs is not None:
        logs.append(log)
    if p.returncode != 0:
        exc = FreeStateRefused if "FreeFMUstate" in log else AssertionError
        raise exc(f"{' '.join(cmd)} ended with {p.returncode}:\n{log[-3000:]}")
    r = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    return r


def _fmpy(fmu, case, fmi_type, **kw):
    return simulate_fmu(str(fmu), fmi_type=fmi_type, stop_time=case["stop"],
                        output_interval=case["interval"], start_values=case["start"],
                        output=case["outputs"], **kw)


def _worst(a, b, names, peak_of=None):
    """{name: max |a - b| / peak |b| (or of peak_of's)} at the common time points."""
    assert len(a) == len(b) and np.allclose(a["time"], b["time"], rtol=1e-12, atol=1e-15)
    out = {}
    for n in names:
        assert np.all(np.isfinite(a[n])), n
        peak = np.max(abs((b if peak_of is None else peak_of)[n]))
        assert peak > 0, n
        out[n] = float(np.max(abs(a[n] - b[n])) / peak)
    return out


@pytest.mark.parametrize("model", sorted(CASES))
@pytest.mark.parametrize("version", VERSIONS)
def test_cs_equals_fmpy(fmusim, fmus, model, version, tmp_path):
    case = CASES[model]
    r = run_fmusim(fmusim, fmus[model, version], tmp_path / "cs.csv", "--interface-type", "cs",
                   "--stop-time", repr(case["stop"]), "--output-interval", repr(case["interval"]),
                   start=case["start"])
    ref = _fmpy(fmus[model, version], case, "CoSimulation")
    worst = _worst(r, ref, case["outputs"])
    assert max(worst.values()) < 1e-14, worst


@pytest.mark.parametrize("model", sorted(CASES))
@pytest.mark.parametrize("version", VERSIONS)
def test_me_cvode_close_to_fmpy(fmusim, fmus, model, version, tmp_path):
    case = CASES[model]
    logs = []
    r = run_fmusim(fmusim, fmus[model, version], tmp_path / "me.csv", "--interface-type", "me", "--solver", "cvode",
                   "--tolerance", "1e-8", "--stop-time", repr(case["stop"]),
                   "--output-interval", repr(case["interval"]), start=case["start"], logs=logs)
    assert "forward Euler steps" not in logs[0]  # no logExplicitStability under CVode
    ref = _fmpy(fmus[model, version], case, "ModelExchange", solver="CVode", relative_tolerance=1e-8)
    worst = _worst(r, ref, case["outputs"])
    assert max(worst.values()) < 1e-6, worst


# the state round trip's bound per interface, of each output's peak, measured
# (first with a copy of fmusim whose fmi2FreeFMUstate call was corrected by hand):
# Co-Simulation continues the same run (USMContact 0, USMStator 9.6e-14: the
# second run's communication points T/2 + k h differ from the whole run's
# k h in their last bits); Model Exchange restarts CVode (rtol 1e-8) at T/2
# (USMContact 1.2e-7, USMStator 2.3e-6). Not restoring the state: order 1.
# The FMI 3.0 archives measure the same figures to the digit (the same
# binary: fmi3GetFMUState/fmi3SerializeFMUState are the FMI 2.0 ones).
ROUND_TRIP = {"cs": 1e-12, "me": 1e-5}


@pytest.mark.parametrize("interface", sorted(ROUND_TRIP))
@pytest.mark.parametrize("model", sorted(CASES))
@pytest.mark.parametrize("version", VERSIONS)
def test_state_round_trip(fmusim, fmus, model, version, interface, tmp_path):
    """To T/2 saving the state, then T/2..T from it: the outputs of the one
    run to T after T/2."""
    case = CASES[model]
    half = case["stop"] / 2
    common = ["--interface-type", interface, "--output-interval", repr(case["interval"])]
    if interface == "me":
        common += ["--solver", "cvode", "--tolerance", "1e-8"]
    whole = run_fmusim(fmusim, fmus[model, version], tmp_path / "whole.csv", *common,
                       "--stop-time", repr(case["stop"]), start=case["start"])
    state = tmp_path / "state.bin"
    run_fmusim(fmusim, fmus[model, version], tmp_path / "first.csv", *common, "--stop-time", repr(half),
               "--final-fmu-state-file", str(state), start=case["start"])
    assert state.stat().st_size > 0
    # no start values now: the state holds the parameters and the state
    # machine's level (fmusim sets start values after restoring the state, and
    # a fixed parameter is refused there)
    second = run_fmusim(fmusim, fmus[model, version], tmp_path / "second.csv", *common, "--start-time", repr(half),
                        "--stop-time", repr(case["stop"]), "--initial-fmu-state-file", str(state))
    tail = whole[whole["time"] >= half - 1e-12]
    worst = _worst(second, tail, case["outputs"], peak_of=whole)
    assert max(worst.values()) < ROUND_TRIP[interface], worst


# fmusim's default Model Exchange solver, forward Euler at the output interval
# (docs/importers.md, "The warning: `logExplicitStability`"): per FMU the
# forward Euler limit at its start values
# (tests/python/test_explicit_stability.py), a multiple above it, a stop time
EULER = {
    "USMContact": dict(limit=4.653e-6, above=2.0, stop=0.02),
    "USMStator": dict(limit=2.504e-8, above=4.0, stop=4e-3),
    "USMDrive": dict(limit=2.152e-7, above=2.0, stop=1e-3),
}


@pytest.mark.parametrize("factor", ["above", 0.5])
@pytest.mark.parametrize("model", sorted(CASES))
@pytest.mark.parametrize("version", VERSIONS)
def test_me_euler_is_warned_above_the_limit_only(fmusim, fmus, model, version, factor, tmp_path):
    """fmusim --interface-type me (its default --solver euler): one message in
    logExplicitStability (a logged warning; every call answered fmi2OK, or fmusim
    would have stopped) at a step above the limit, none below it."""
    e = EULER[model]
    h = e["limit"] * (e["above"] if factor == "above" else factor)
    stop = e["stop"] if factor == "above" else e["stop"] / 8
    logs = []
    run_fmusim(fmusim, fmus[model, version], tmp_path / "euler.csv", "--interface-type", "me",
               "--stop-time", repr(stop), "--output-interval", repr(h), start=CASES[model]["start"],
               logs=logs)
    warned = [line for line in logs[0].splitlines() if "forward Euler steps" in line]
    print(f"{model}, fmusim euler at h = {h:.4g} s:", warned)
    if factor == "above":
        assert len(warned) == 1 and warned[0].startswith("[Warning]"), logs[0][-2000:]
    else:
        assert warned == [], warned
