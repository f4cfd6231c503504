"""USMDrive's instantaneous speed target (formulation 1 at least 10x the
two-FMU co-simulation; docs/measurements.md, "USMDrive: where the time
goes") measured at equal
accuracy: today's two-FMU instantaneous co-simulation (USMStator formulation
1 + USMContact excitation 2, square wave, libcosim's fixed-step Jacobi at
0.2 us, as pack/bench's row drive_libcosim_inst_0.2us runs it) against
USMDrive formulation 1 (the same system as one FMU), both from rest at the
rated inputs (M_L 0.5 N m) over the bench's window (2 ms).

The error of a run: max over the signals (omega_R, w1, i1) of
max |run - ref| / peak |ref| at the common points (every 10 us). The
reference: USMDrive formulation 1 at tolerance 1e-11 (square wave), after
checking (`check_reference`) that 1e-11 and 1e-12 agree far below the
errors compared and (`--check-me`, slow) that USMDrive at 1e-11 with the
fundamental waveform is the two FMUs composed in Model Exchange
(me_ref.py, BDF at rtol 1e-10, the fundamental waveform: its switchings
would be time events) over the same window.

USMDrive's FMU takes the experiment's tolerance as given in formulation 1
(in the envelope it caps it at 1e-8, where the ledger closes to 1e-8 of the
input: drive/physics ledger::solver_tolerance). The ladder of tolerances is
tried on the same `Stepper` through drive/physics/examples/inst_window.rs (a
Rust driver of the physics, what fmi2DoStep calls minus the shell; at 1e-8
it gives the FMU's errors to every printed digit); the loosest whose error
is no larger than the two-FMU run's is then run and timed through the FMU
too (FMPy's doStep at 10 us steps), beside the FMU at 1e-8.

Beside libcosim, pack/bench's other two-FMU row, FMPy's Gauss-Seidel loop at
0.5 us (cs_fmpy): the physics' tolerance is the loosest whose error is no
larger than either two-FMU run's, and the baseline the faster of them.

The timing: interleaved rounds, one run of each case per round, medians;
libcosim as pack/bench times it (no observer, the first step untimed; as it
comes and on one CPU, cs_libcosim.one_cpu), FMPy's loop likewise, the
FMU through FMPy's doStep at 10 us steps (no gets in the timed loop), the
physics example's own timing of its step loop. Deterministic counts beside:
the solver's steps, right-hand sides and Jacobians (the example's).

    python -m drivesim.equal_accuracy [--repeats N] [--check-me]   (from pack/)
    pack/bench --equal-accuracy
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

from .cs_fmpy import FmpyDrive
from .cs_libcosim import CosimDrive, one_cpu
from .me_ref import MeDrive
from .system import ROOT
from .usmdrive import RATED, open_fmu

T_END = 2e-3
EVERY = 1e-5  # the common points
SIGNALS = {"omega_R": "contact.omega_R", "w1": "stator.w1", "i1": "stator.i1"}
REF_TOL = 1e-11
LIBCOSIM_STEP = 2e-7
FMPY_STEP = 5e-7  # pack/bench's drive_fmpy_inst_0.5us: FMPy's Gauss-Seidel loop
# the physics' tolerances tried (the loosest first)
LADDER = (5e-3, 3e-3, 2e-3, 1.5e-3, 1e-3, 5e-4, 2e-4, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8)
INST_WINDOW = str(ROOT / "target" / "release" / "examples" / "inst_window")


def points():
    return np.linspace(EVERY, T_END, int(round(T_END / EVERY)))


def usmdrive(tol, h=EVERY, waveform=1, fmu=None, t_end=T_END, record=True):
    """USMDrive formulation 1 in Co-Simulation at steps of h (a divisor of
    EVERY's multiples), tolerance tol: ({signal: values at points()} or
    None, wall seconds of the doStep loop)."""
    fmu = fmu or open_fmu()
    names = list(SIGNALS)
    every = int(round(EVERY / h)) if h <= EVERY else 1
    n = int(round(t_end / h))
    with fmu.slave(tolerance=tol, formulation=1, waveform=waveform, **RATED) as inst:
        step, t = inst.raw.doStep, 0.0
        rows = []
        t0 = time.perf_counter()
        for k in range(n):
            step(t, h)
            t = (k + 1) * h
            if record and (k + 1) % every == 0:
                rows.append(inst.get(*names))
        wall = time.perf_counter() - t0
    if not record:
        return None, wall
    rows = np.array(rows)
    return {s: rows[:, k] for k, s in enumerate(names)}, wall


def libcosim(record=True, t_end=T_END):
    """The two FMUs in libcosim at 0.2 us: ({signal: values at points()} or
    None, wall seconds). Timed as pack/bench's drive section times it (no
    observer, the first step untimed); recorded with the last-value observer
    (it reads, never changes a value)."""
    n = int(round(t_end / LIBCOSIM_STEP))
    d = CosimDrive("inst", LIBCOSIM_STEP, observe=record, M_L=RATED["M_L"])
    if not record:
        d.step()
        t0 = time.perf_counter()
        d.step(n - 1)
        return None, time.perf_counter() - t0
    per = int(round(EVERY / LIBCOSIM_STEP))
    rows = []
    t0 = time.perf_counter()
    for _ in range(n // per):
        d.step(per)
        rows.append(d.get(list(SIGNALS.values())))
    wall = time.perf_counter() - t0
    rows = np.array(rows)
    return {s: rows[:, k] for k, s in enumerate(SIGNALS)}, wall


def fmpy_seidel(record=True, t_end=T_END):
    """The two FMUs in FMPy's Gauss-Seidel loop at 0.5 us (cs_fmpy), timed as
    pack/bench times it (the first step untimed): as libcosim()."""
    n = int(round(t_end / FMPY_STEP))
    per = int(round(EVERY / FMPY_STEP))
    d = FmpyDrive("inst", FMPY_STEP, order="seidel", M_L=RATED["M_L"])
    rows = []
    try:
        if not record:
            d.step()
            t0 = time.perf_counter()
            for _ in range(n - 1):
                d.step()
            return None, time.perf_counter() - t0
        t0 = time.perf_counter()
        for k in range(n):
            d.step()
            if (k + 1) % per == 0:
                rows.append(d.get(list(SIGNALS.values())))
        wall = time.perf_counter() - t0
    finally:
        d.free()
    rows = np.array(rows)
    return {s: rows[:, k] for k, s in enumerate(SIGNALS)}, wall


def me_composition(t_end=T_END, rtol=1e-10):
    """The two FMUs composed in Model Exchange (fundamental waveform, BDF)."""
    me = MeDrive("inst", M_L=RATED["M_L"])
    pts = np.minimum(points()[points() <= t_end * (1 + 1e-9)], t_end)
    out, _, _ = me.run(t_end, list(SIGNALS.values()), pts, rtol=rtol)
    me.free()
    return {s: out[n] for s, n in SIGNALS.items()}


def error(run, ref):
    """Per signal max |run - ref| / peak |ref|, and their max."""
    per = {s: float(np.max(np.abs(run[s] - ref[s])) / np.max(np.abs(ref[s]))) for s in SIGNALS}
    return max(per.values()), per


def physics(tol, t_end=T_END, h=EVERY):
    """The inst_window example at tol (built by build_physics): ({signal:
    values at points()}, {"wall": s, "steps", "rejected", "rhs",
    "jacobians", "ledger_residual"})."""
    with tempfile.TemporaryDirectory(prefix="usm-eq-") as tmp:
        csv_path = os.path.join(tmp, "run.csv")
        out = subprocess.run([INST_WINDOW, repr(tol), repr(t_end), repr(h), "1", csv_path],
                             check=True, capture_output=True, text=True).stdout.split()
        d = np.genfromtxt(csv_path, delimiter=",", names=True)
    kv = dict(zip(out[::2], out[1::2]))
    counts = {k: float(kv[k]) for k in ("steps", "rejected", "rhs", "jacobians", "ledger_residual")}
    counts["wall"] = float(kv["wall_s"])
    return {s: np.asarray(d[s]) for s in SIGNALS}, counts


def build_physics():
    subprocess.run(["cargo", "build", "--release", "-p", "usm_drive_physics", "--example",
                    "inst_window"], cwd=ROOT, check=True)


def _fmt(per):
    return ", ".join(f"{s} {v:.1e}" for s, v in per.items())


def check_reference(fmu, check_me=False, me_t_end=T_END):
    """REF_TOL against REF_TOL/10 over the window (square wave), and with
    check_me USMDrive at REF_TOL (fundamental waveform) against the ME
    composition over me_t_end: the reference (REF_TOL) and the figures."""
    ref, _ = usmdrive(REF_TOL, fmu=fmu)
    tighter, _ = usmdrive(REF_TOL / 10, fmu=fmu)
    found = {"ref_vs_tighter": error(ref, tighter)[0]}
    print(f"reference: USMDrive formulation 1 at {REF_TOL:g} vs {REF_TOL / 10:g} over "
          f"{T_END * 1e3:g} ms: {found['ref_vs_tighter']:.2e} of the peak", flush=True)
    if check_me:
        me = me_composition(me_t_end)
        k = len(me["omega_R"])
        fund, _ = usmdrive(REF_TOL, waveform=2, fmu=fmu, t_end=me_t_end)
        found["ref_vs_me"], per = error({s: v[:k] for s, v in fund.items()}, me)
        print(f"reference: USMDrive at {REF_TOL:g} (fundamental waveform) vs the ME composition "
              f"(BDF rtol 1e-10) over {me_t_end * 1e3:g} ms: {found['ref_vs_me']:.2e} ({_fmt(per)})",
              flush=True)
    return ref, found


def loosest(ref, target, tolerances):
    """The loosest tolerance of `tolerances` (tried loosest first) whose
    physics run's error is no larger than target: (tol, error, counts) or None."""
    for tol in sorted(tolerances, reverse=True):
        run, counts = physics(tol)
        e, per = error(run, ref)
        print(f"USMDrive's physics at tolerance {tol:g}: error {e:.3e} ({_fmt(per)}), "
              f"{counts['steps']:.0f} steps, {counts['rhs']:.0f} right-hand sides, "
              f"{counts['jacobians']:.0f} Jacobians, ledger residual {counts['ledger_residual']:.1e} "
              f"of the input", flush=True)
        if e <= target:
            return tol, e, counts
    return None


def timed(fmu, tol, repeats):
    """Interleaved rounds: libcosim as it comes and on one CPU (pack/bench's
    two rows), the FMU at 1e-8 and at tol, the physics at tol."""
    walls = {"libcosim": [], "libcosim_1cpu": [], "fmpy_seidel": [], "fmu_1e-8": [],
             "fmu": [], "physics": []}
    for _ in range(repeats):
        walls["libcosim"].append(libcosim(record=False)[1])
        with one_cpu():
            walls["libcosim_1cpu"].append(libcosim(record=False)[1])
        walls["fmpy_seidel"].append(fmpy_seidel(record=False)[1])
        walls["fmu_1e-8"].append(usmdrive(1e-8, fmu=fmu, record=False)[1])
        walls["fmu"].append(usmdrive(tol, fmu=fmu, record=False)[1])
        walls["physics"].append(physics(tol)[1]["wall"])
    return walls


def measure(repeats=5, tolerances=LADDER, check_me=False):
    """The comparison, printed as it goes; returns a dict of the figures."""
    build_physics()
    fmu = open_fmu()
    ref, found = check_reference(fmu, check_me)
    two, _ = libcosim()
    e_two, per_two = error(two, ref)
    found["error_two_fmu"] = e_two
    print(f"two-FMU libcosim at {LIBCOSIM_STEP * 1e6:g} us: error {e_two:.3e} ({_fmt(per_two)}), "
          f"{int(round(T_END / LIBCOSIM_STEP))} communication steps", flush=True)
    seidel, _ = fmpy_seidel()
    found["error_fmpy_seidel"], per = error(seidel, ref)
    print(f"two-FMU FMPy Gauss-Seidel at {FMPY_STEP * 1e6:g} us: error "
          f"{found['error_fmpy_seidel']:.3e} ({_fmt(per)}), {int(round(T_END / FMPY_STEP))} "
          f"communication steps", flush=True)
    fmu_run, _ = usmdrive(1e-8, fmu=fmu)
    found["error_fmu"], per = error(fmu_run, ref)
    _, c8 = physics(1e-8)
    found["counts_1e-8"] = c8
    print(f"USMDrive FMU at 1e-8: error {found['error_fmu']:.2e} ({_fmt(per)}), "
          f"{c8['steps']:.0f} steps, {c8['rhs']:.0f} right-hand sides, {c8['jacobians']:.0f} "
          f"Jacobians", flush=True)
    # the stricter of the two-FMU errors: the physics' run is no less accurate than either
    hit = loosest(ref, min(e_two, found["error_fmpy_seidel"]), tolerances)
    if hit is None:
        print("no tolerance of the ladder reaches the two-FMU error")
        return found
    tol, found["error_physics"], found["counts"] = hit
    found["tol"] = tol
    fmu_tol, _ = usmdrive(tol, fmu=fmu)
    found["error_fmu_tol"], per = error(fmu_tol, ref)
    print(f"USMDrive FMU at {tol:g}: error {found['error_fmu_tol']:.3e} ({_fmt(per)})", flush=True)
    walls = timed(fmu, tol, repeats)
    med = {k: statistics.median(v) for k, v in walls.items()}
    found["per_ms"] = {k: v / (T_END * 1e3) * 1e3 for k, v in med.items()}
    found["walls"] = walls
    ms = found["per_ms"]
    # the fastest two-FMU run is the baseline
    two_fmu = min(med["libcosim"], med["libcosim_1cpu"], med["fmpy_seidel"])
    found["ratio"] = two_fmu / med["physics"]
    found["ratio_fmu"] = two_fmu / med["fmu_1e-8"]
    found["ratio_fmu_tol"] = two_fmu / med["fmu"]
    print(f"wall ms per simulated ms, medians of {repeats} interleaved rounds: two-FMU libcosim "
          f"{ms['libcosim']:.2f}, on one CPU {ms['libcosim_1cpu']:.2f}, FMPy Seidel at {FMPY_STEP * 1e6:g} us {ms['fmpy_seidel']:.2f} (error "
          f"{found['error_fmpy_seidel']:.2e}) (the fastest of the three is the baseline), "
          f"USMDrive FMU at 1e-8 {ms['fmu_1e-8']:.2f} "
          f"({found['ratio_fmu']:.2f}x the two-FMU speed, error {found['error_fmu']:.1e}), "
          f"USMDrive FMU at {tol:g} {ms['fmu']:.2f} ({found['ratio_fmu_tol']:.1f}x, error "
          f"{found['error_fmu_tol']:.2e}; target >= 10x: "
          f"{'met' if found['ratio_fmu_tol'] >= 10 else 'MISSED'}), "
          f"USMDrive's physics at {tol:g} {ms['physics']:.2f} ({found['ratio']:.1f}x, error "
          f"{found['error_physics']:.2e} <= both two-FMU errors; target >= 10x: "
          f"{'met' if found['ratio'] >= 10 else 'MISSED'})", flush=True)
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5, help="interleaved rounds (medians)")
    ap.add_argument("--tolerances", type=float, nargs="*", default=list(LADDER),
                    help="the ladder of the physics' tolerances tried, loosest first")
    ap.add_argument("--check-me", action="store_true",
                    help="also the reference against the ME composition (BDF, slow)")
    a = ap.parse_args()
    measure(a.repeats, tuple(a.tolerances), a.check_me)


if __name__ == "__main__":
    main()
