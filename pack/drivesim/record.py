"""Run a CS master (cs_fmpy.FmpyDrive or cs_libcosim.CosimDrive) and record
signals at every communication point, with an optional controller called
before each step: controller(t, values) -> commands dict."""
import numpy as np
from tqdm import tqdm


def run(drive, t_end, names, controller=None, every=1, progress=False, pre=None):
    """{name: array, "time": array}; with pre (names, FMPy master only), also
    "pre:<name>": the values at the start of each step with its inputs set,
    so that a power held-input-exact over the step integrates per step as
    ½(pre + post)·h (energy.chain uses them)."""
    n = int(round(t_end / drive.h))
    pre_rows = []
    # rows from the first communication point after t = 0 on: libcosim's
    # observer has no values before its first step (which initialises)
    rows, ts = [], []
    vals = dict(zip(names, drive.get(names)))
    for k in tqdm(range(n), disable=not progress, unit="step", mininterval=0.5, leave=False):
        if controller is not None:
            cmd = controller(drive.t, vals)
            if cmd:
                drive.command(**cmd)
        if pre:
            drive.exchange()
            pre_rows.append(drive.get(pre))
            drive.advance()
        else:
            drive.step()
        if controller is not None or (k + 1) % every == 0:
            vals = dict(zip(names, drive.get(names)))
            if (k + 1) % every == 0:
                rows.append([vals[n_] for n_ in names])
                ts.append(drive.t)
    arr = np.array(rows, dtype=float)
    out = {n_: arr[:, i] for i, n_ in enumerate(names)}
    out["time"] = np.array(ts)
    if pre:
        p = np.array(pre_rows, dtype=float)
        out.update({f"pre:{n_}": p[:, i] for i, n_ in enumerate(pre)})
    return out
