"""pack/bench's drive section: the real-time factor of each formulation in
each master (libcosim from the OSP file, the FMPy loop, the ME reference),
start-up from rest at M_L = 0.5 N.m; the first step (initialisation) is not
timed; libcosim runs without observer, all steps in one call."""
import statistics
import time

from .cs_fmpy import FMU, FmpyDrive
from .cs_libcosim import CosimDrive
from .me_ref import MeDrive
from .system import fmu_paths

# key: (what, master, formulation, step or None, simulated seconds)
CASES = {
    "drive_libcosim_env_1ms": ("libcosim", "env", 1e-3, 1.0),
    "drive_libcosim_env_2ms": ("libcosim", "env", 2e-3, 1.0),
    "drive_libcosim_env_5ms": ("libcosim", "env", 5e-3, 1.0),
    "drive_libcosim_inst_0.2us": ("libcosim", "inst", 2e-7, 2e-3),
    "drive_fmpy_env_1ms": ("fmpy", "env", 1e-3, 1.0),
    "drive_fmpy_inst_0.5us": ("fmpy", "inst", 5e-7, 2e-3),
    "drive_me_env_bdf": ("me", "env", None, 0.02),
    "drive_me_inst_bdf": ("me", "inst", None, 4e-4),
}
TARGETS = {"drive_libcosim_env_1ms": ("rtf", 100.0)}


def _once(master, form, h, stop, fmus):
    if master == "me":
        me = MeDrive(form, fmus=fmus, M_L=0.5)
        t0 = time.perf_counter()
        me.run(stop, ["contact.omega_R"], [stop], rtol=1e-6)
        wall = time.perf_counter() - t0
        me.free()
        return wall, None
    n = int(round(stop / h))
    if master == "libcosim":
        d = CosimDrive(form, h, observe=False, M_L=0.5)
        d.step()
        t0 = time.perf_counter()
        d.step(n - 1)
    else:
        d = FmpyDrive(form, h, fmus=fmus, order="seidel" if form == "inst" else "jacobi", M_L=0.5)
        d.step()
        t0 = time.perf_counter()
        for _ in range(n - 1):
            d.step()
    wall = time.perf_counter() - t0
    d.free()
    return wall, n - 1


def section(add_row, repeats=3, quick=False):
    """Rows drive_<master>_<formulation>_<step>: median rtf over repeats."""
    fmus = {k: FMU.open(p) for k, p in fmu_paths().items()}
    for key, (master, form, h, stop) in CASES.items():
        if quick and stop >= 1.0:
            stop = 0.2
        walls, steps = [], None
        for _ in range(repeats):
            w, steps = _once(master, form, h, stop, fmus)
            walls.append(w)
        stats = dict(median=statistics.median(walls), min=min(walls), max=max(walls),
                     n=len(walls), stop=steps * h if steps else stop)
        what = f"drive, {'envelope' if form == 'env' else 'instantaneous'}, {master}" + \
            (f" step {h:g} s" if h else " solve_ivp BDF rtol 1e-6")
        add_row(key, what, f"drive {master}", stats, steps=steps)
