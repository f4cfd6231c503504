"""USMDrive "right at any step" (docs/drive.md, the section of that name): the
rated start-up from rest
(V_dc 65.3 V, f_s 45 kHz, phase_shift -90 deg, F_N 400 N, M_L 0.5 N m,
20 ms), envelope formulation, tolerance 1e-6, in FMPy's simulate_fmu
(pack/fmus.FMU.simulate) at communication steps of 10 us, 0.1 ms, 1 ms and
10 ms, each waveform; beside it the two-FMU system of today (USMStator +
USMContact) in libcosim's Jacobi at 1 ms and FMPy's Gauss-Seidel at 1 ms and
0.1 ms, and the Model Exchange composition of the two FMUs (me_ref, BDF at
rtol 1e-9) as the reference.

Measured: each run's worst deviation from the reference at the 1 ms points
(of each signal's peak: omega_R, w1_hat, i1_hat), and across USMDrive's
steps the worst spread at their common points (0, 10, 20 ms)."""
import numpy as np

from .cs_fmpy import FmpyDrive
from .cs_libcosim import CosimDrive
from .me_ref import MeDrive
from .usmdrive import RATED, open_fmu

T_END = 0.02
STEPS = (1e-5, 1e-4, 1e-3, 1e-2)
WAVEFORMS = {1: "square", 2: "fundamental"}
# USMDrive's name -> the two-FMU system's
PEAKS = {"omega_R": "contact.omega_R", "w1_hat": "stator.w1_hat", "i1_hat": "stator.i1_hat"}


def usmdrive(h, waveform=1, fmu=None, t_end=T_END):
    """simulate_fmu in Co-Simulation at output_interval h (one doStep per
    output), tolerance 1e-6: {signal: array, "time": array}."""
    fmu = fmu or open_fmu()
    r = fmu.simulate(fmi_type="CoSimulation", stop_time=t_end, output_interval=h,
                     relative_tolerance=1e-6, start_values=dict(RATED, waveform=waveform),
                     output=list(PEAKS))
    return {n: np.asarray(r[n]) for n in ("time", *PEAKS)}


def reference(points, t_end=T_END):
    """The two FMUs composed in Model Exchange at `points`, rtol 1e-9."""
    me = MeDrive("env", **RATED)
    out, _, _ = me.run(t_end, list(PEAKS.values()), points, rtol=1e-9)
    me.free()
    return {"time": out["time"], **{d: out[n] for d, n in PEAKS.items()}}


def two_fmu(master, h, t_end=T_END, **kw):
    """A two-FMU run from t = 0, every step recorded (the start included)."""
    with master("env", h, M_L=RATED["M_L"], **kw) as d:
        rows = [d.get(list(PEAKS.values()))] if master is FmpyDrive else []
        for _ in range(int(round(t_end / h))):
            d.step()
            rows.append(d.get(list(PEAKS.values())))
    rows = np.array(rows)
    t = np.arange(len(rows)) * h + (0.0 if master is FmpyDrive else h)
    return {"time": t, **{d: rows[:, k] for k, d in enumerate(PEAKS)}}


def at(run, points):
    """The run's values at `points` (each a communication point of the run)."""
    idx = [int(np.argmin(np.abs(run["time"] - p))) for p in points]
    assert np.allclose(run["time"][idx], points, atol=1e-9), "not a communication point"
    return {n: run[n][idx] for n in PEAKS}


def worst(a, b, peak=None):
    """max over omega_R, w1_hat, i1_hat of max |a - b| / the signal's peak
    (peak: {signal: value}, by default the peak |b|)."""
    peak = peak or {n: np.max(np.abs(b[n])) for n in PEAKS}
    return max(float(np.max(np.abs(a[n] - b[n])) / peak[n]) for n in PEAKS)


def measure(progress=print):
    """Every run and the figures of merit: (runs, ref, rows) with rows a
    list of (run label, worst deviation from the ME reference at its 1 ms
    points (10 ms: 0, 10, 20 ms), the same from 5 ms on (pack/drive
    experiment 4's window, past the first transient)), each of the peak of
    the reference's signal over the whole start-up (every 0.1 ms)."""
    fmu = open_fmu()
    dense = np.linspace(0.0, T_END, 201)
    ref = reference(dense)
    runs = {}
    for wf, wname in WAVEFORMS.items():
        for h in STEPS:
            runs[f"USMDrive {wname}, {h * 1e3:g} ms"] = usmdrive(h, wf, fmu)
    progress("  USMDrive: 8 runs (4 steps x 2 waveforms) done; the two-FMU system ...")
    runs["two FMUs, libcosim Jacobi, 1 ms"] = two_fmu(CosimDrive, 1e-3)
    runs["two FMUs, FMPy Gauss-Seidel, 1 ms"] = two_fmu(FmpyDrive, 1e-3, order="seidel")
    runs["two FMUs, FMPy Gauss-Seidel, 0.1 ms"] = two_fmu(FmpyDrive, 1e-4, order="seidel")
    rows, peak = [], {n: np.max(np.abs(ref[n])) for n in PEAKS}
    for label, r in runs.items():
        pts = np.linspace(0.0, T_END, 3 if label.endswith(" 10 ms") else 21)
        pts = pts[pts >= r["time"][0] - 1e-12]
        late = pts[pts >= 5e-3 - 1e-12]
        rows.append((label, worst(at(r, pts), at(ref, pts), peak),
                     worst(at(r, late), at(ref, late), peak)))
    return runs, ref, rows


def spread(runs, waveform):
    """USMDrive at its four steps, one waveform: the worst deviation of any
    step from the 10 us run at the common points 0, 10, 20 ms."""
    name = WAVEFORMS[waveform]
    pts = np.linspace(0.0, T_END, 3)
    base = at(runs[f"USMDrive {name}, 0.01 ms"], pts)
    return max(worst(at(runs[f"USMDrive {name}, {h * 1e3:g} ms"], pts), base) for h in STEPS)
