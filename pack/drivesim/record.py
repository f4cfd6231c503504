"""Run a CS master (cs_fmpy.FmpyDrive or cs_libcosim.CosimDrive) and record
signals at every communication point, with an optional controller called
before each step: controller(t, values) -> commands dict."""
import numpy as np
from tqdm import tqdm


def run(drive, t_end, names, controller=None, every=1, progress=False):
    n = int(round(t_end / drive.h))
    rows, ts = [drive.get(names)], [drive.t]  # values at t = 0 (libcosim: before init, so 0s)
    vals = dict(zip(names, rows[0]))
    for k in tqdm(range(n), disable=not progress, unit="step", mininterval=0.5, leave=False):
        if controller is not None:
            cmd = controller(drive.t, vals)
            if cmd:
                drive.command(**cmd)
        drive.step()
        if controller is not None or (k + 1) % every == 0:
            vals = dict(zip(names, drive.get(names)))
            if (k + 1) % every == 0:
                rows.append([vals[n_] for n_ in names])
                ts.append(drive.t)
    arr = np.array(rows, dtype=float)
    out = {n_: arr[:, i] for i, n_ in enumerate(names)}
    out["time"] = np.array(ts)
    return out
