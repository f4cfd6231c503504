"""pack/bench's drive section: the real-time factor of each formulation in
each master (libcosim from the OSP file, the FMPy loop, the ME reference),
start-up from rest at M_L = 0.5 N.m; the first step (initialisation) is not
timed; libcosim runs without observer, all steps in one call. The cases run
in interleaved rounds (one run of each case per round), so a change of the
machine's load falls on all of them alike.

libcosim runs each case twice: as it comes, and with the process's calling
thread pinned to one CPU before the execution is made, so that libcosim's
worker thread, which inherits the affinity, runs on the same CPU (a
deployment choice: `taskset -c 0 ...` does the same for a whole run; see
cs_libcosim.one_cpu and docs/drive.md, speed).

A narrower command than pack/bench --drive-only (from pack/, no build):

    python -m drivesim.bench [--rows SUBSTRING] [--repeats N] [--quick]
"""
import argparse
import os
import statistics
import sys
import time

from .cs_fmpy import FMU, FmpyDrive
from .cs_libcosim import CosimDrive, one_cpu
from .me_ref import MeDrive
from .system import fmu_paths

# key: (master, formulation, step or None, simulated seconds); master
# "libcosim-1cpu" is libcosim with the process on one CPU (cs_libcosim.one_cpu)
CASES = {
    "drive_libcosim_env_1ms": ("libcosim", "env", 1e-3, 1.0),
    "drive_libcosim_env_1ms_1cpu": ("libcosim-1cpu", "env", 1e-3, 1.0),
    "drive_libcosim_env_2ms": ("libcosim", "env", 2e-3, 1.0),
    "drive_libcosim_env_2ms_1cpu": ("libcosim-1cpu", "env", 2e-3, 1.0),
    "drive_libcosim_env_5ms": ("libcosim", "env", 5e-3, 1.0),
    "drive_libcosim_env_5ms_1cpu": ("libcosim-1cpu", "env", 5e-3, 1.0),
    "drive_libcosim_inst_0.2us": ("libcosim", "inst", 2e-7, 2e-3),
    "drive_libcosim_inst_0.2us_1cpu": ("libcosim-1cpu", "inst", 2e-7, 2e-3),
    "drive_fmpy_env_1ms": ("fmpy", "env", 1e-3, 1.0),
    "drive_fmpy_inst_0.5us": ("fmpy", "inst", 5e-7, 2e-3),
    "drive_me_env_bdf": ("me", "env", None, 0.02),
    "drive_me_inst_bdf": ("me", "inst", None, 4e-4),
}
TARGETS = {"drive_libcosim_env_1ms": ("rtf", 100.0),
           "drive_libcosim_env_1ms_1cpu": ("rtf", 100.0)}


def _me(form, stop, fmus):
    me = MeDrive(form, fmus=fmus, M_L=0.5)
    t0 = time.perf_counter()
    me.run(stop, ["contact.omega_R"], [stop], rtol=1e-6)
    wall = time.perf_counter() - t0
    me.free()
    return wall


def _libcosim(form, h, n):
    d = CosimDrive(form, h, observe=False, M_L=0.5)
    d.step()
    t0 = time.perf_counter()
    d.step(n - 1)
    wall = time.perf_counter() - t0
    d.free()
    return wall


def _once(master, form, h, stop, fmus):
    """(wall-clock seconds, timed steps or None) of one run."""
    if master == "me":
        return _me(form, stop, fmus), None
    n = int(round(stop / h))
    if master == "libcosim":
        return _libcosim(form, h, n), n - 1
    if master == "libcosim-1cpu":
        with one_cpu():
            return _libcosim(form, h, n), n - 1
    d = FmpyDrive(form, h, fmus=fmus, order="seidel" if form == "inst" else "jacobi", M_L=0.5)
    d.step()
    t0 = time.perf_counter()
    for _ in range(n - 1):
        d.step()
    wall = time.perf_counter() - t0
    d.free()
    return wall, n - 1


def _label(master, form, h):
    where = {"libcosim-1cpu": "libcosim on one CPU"}.get(master, master)
    return f"drive, {'envelope' if form == 'env' else 'instantaneous'}, {where}" + \
        (f" step {h:g} s" if h else " solve_ivp BDF rtol 1e-6")


def section(add_row, repeats=3, quick=False, rows=None):
    """Rows drive_<master>_<formulation>_<step>[_1cpu]: median rtf over
    `repeats` interleaved rounds; `rows`: only the keys containing it."""
    fmus = {k: FMU.open(p) for k, p in fmu_paths().items()}
    cases = {k: c for k, c in CASES.items() if rows is None or rows in k}
    walls = {k: [] for k in cases}
    steps = {}
    for _ in range(repeats):
        for key, (master, form, h, stop) in cases.items():
            if quick and stop >= 1.0:
                stop = 0.2
            w, steps[key] = _once(master, form, h, stop, fmus)
            walls[key].append(w)
    for key, (master, form, h, stop) in cases.items():
        if quick and stop >= 1.0:
            stop = 0.2
        n = steps[key]
        stats = dict(median=statistics.median(walls[key]), min=min(walls[key]),
                     max=max(walls[key]), n=len(walls[key]), stop=n * h if n else stop)
        add_row(key, _label(master, form, h), f"drive {master}", stats, steps=n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rows", help="only the rows whose key contains this")
    ap.add_argument("--repeats", type=int, default=5, help="interleaved rounds (median taken)")
    ap.add_argument("--quick", action="store_true", help="0.2 s instead of 1 s simulated")
    a = ap.parse_args()

    def add_row(key, what, master, stats, steps=None):
        rtf = stats["stop"] / stats["median"]
        per_step = f", {stats['median'] / steps * 1e6:.3g} us/step" if steps else ""
        mark = ""
        if key in TARGETS:
            mark = "  target >= 100x: " + ("met" if rtf >= TARGETS[key][1] else "MISSED")
        print(f"{key:32s} rtf {rtf:10.2f}  (median of {stats['n']}, "
              f"min {stats['stop'] / stats['max']:.3g}, max {stats['stop'] / stats['min']:.3g}"
              f"{per_step}){mark}", flush=True)

    _load("before")
    section(add_row, a.repeats, a.quick, a.rows)
    _load("after")


def _load(when):
    """The machine's load average (1, 5, 15 min), where the OS tells it."""
    try:
        print(f"load average {when}: " + " ".join(f"{x:.2f}" for x in os.getloadavg()), file=sys.stderr)
    except (AttributeError, OSError):
        pass


if __name__ == "__main__":
    main()
