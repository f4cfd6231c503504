"""USMDrive (the whole motor as one FMU, target/fmu/USMDrive.fmu) as a
master of record.run: h, t, command(), step(), get() like cs_fmpy.FmpyDrive,
its signals named as the FMU names them (omega_R, w1_hat, ...).

A controller sampled at h steps the FMU once per sample (substeps=1) or in
`substeps` doSteps of h/substeps with the inputs held: the FMU's error
control inside each doStep makes both the same trajectory (docs/drive.md,
"USMDrive right at any step, and the paper's control schemes")."""
import math
import os
import sys
from pathlib import Path

from .system import FMU_DIR, ROOT

sys.path.insert(0, str(ROOT / "pack"))
from fmus import FMU  # noqa: E402

# $USMDRIVE_FMU: another build of USMDrive (as $USMCONTACT_FMU for the tests)
PATH = Path(os.environ.get("USMDRIVE_FMU", FMU_DIR / "USMDrive.fmu"))
# the rated start-up (docs/drive.md, "USMDrive right at any step"; V_dc 65.3 V,
# f_s 45 kHz, F_N 400 N are the start values)
RATED = dict(phase_shift=-math.pi / 2, M_L=0.5)


def open_fmu(path=PATH):
    """USMDrive extracted once (pack/fmus.FMU); a missing archive says what builds it."""
    if not path.is_file():
        raise FileNotFoundError(f"{path} is missing: run pack/build")
    return FMU.open(path)


def missing(fmu, names):
    """The names of `names` that the FMU does not declare (its model description)."""
    return [n for n in names if n not in fmu.var]


class UsmDrive:
    """One Co-Simulation instance of USMDrive at tolerance 1e-6 (the
    drive's DefaultExperiment),
    sampled every h, each sample `substeps` doSteps of h / substeps."""

    def __init__(self, h, substeps=1, fmu=None, tolerance=1e-6, **start):
        self.fmu = fmu or open_fmu()
        self.h, self.t, self.substeps = h, 0.0, int(substeps)
        self.inst = self.fmu.slave(tolerance=tolerance, **start)

    def command(self, **inputs):
        """Set the FMU's inputs by name (V_dc, f_s, phase_shift, F_N, M_L, ...)."""
        self.inst.set(**inputs)

    def step(self):
        for _ in range(self.substeps):
            self.inst.step(self.h / self.substeps)
        self.t += self.h

    def get(self, names):
        return list(self.inst.get(*names)) if len(names) > 1 else [self.inst.get(*names)]

    def free(self):
        self.inst.free()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
