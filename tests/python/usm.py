"""Small helpers around fmpy for the USMContact tests."""
import math

import numpy as np
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave

DEG = math.pi / 180.0
ENUMS = {"excitation", "contact_mode"}
BOOLS = {"equilibrium_start"}


class Model:
    """The FMU extracted once per session: its directory and model description."""

    def __init__(self, fmu_path, unzipdir, md):
        self.fmu_path = str(fmu_path)
        self.unzipdir = str(unzipdir)
        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.var = {v.name: v for v in md.modelVariables}

    def simulate(self, start_values=None, output=None, **kw):
        """fmpy.simulate_fmu on the extracted FMU; result as a structured array."""
        kw.setdefault("validate", False)  # validated once in test_validate
        return simulate_fmu(
            self.unzipdir,
            model_description=self.md,
            start_values=dict(start_values or {}),
            output=output,
            **kw,
        )

    def slave(self, instance_name="usm", guid=None, tolerance=None, **start):
        """A Co-Simulation instance, instantiated, start values set, initialized."""
        return Instance(self, FMU2Slave, instance_name, guid, start, tolerance)

    def model(self, instance_name="usm", guid=None, **start):
        """A Model Exchange instance, instantiated, start values set, initialized,
        in continuous-time mode."""
        return Instance(self, FMU2Model, instance_name, guid, start)


class Instance:
    def __init__(self, model, cls, instance_name, guid, start, tolerance=None, start_time=0.0):
        self.m = model
        self.fmu = cls(
            guid=model.md.guid if guid is None else guid,
            unzipDirectory=model.unzipdir,
            modelIdentifier=model.md.coSimulation.modelIdentifier
            if cls is FMU2Slave
            else model.md.modelExchange.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate()
        self.t = start_time
        self.set(**start)
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.is_me = cls is FMU2Model
        if self.is_me:
            # event iteration (none expected), then continuous-time mode
            while self.fmu.newDiscreteStates()[0]:
                pass
            self.fmu.enterContinuousTimeMode()

    def set(self, **values):
        for name, value in values.items():
            vr = [self.m.vr[name]]
            if name in ENUMS:
                self.fmu.setInteger(vr, [int(value)])
            elif name in BOOLS:
                self.fmu.setBoolean(vr, [bool(value)])
            else:
                self.fmu.setReal(vr, [float(value)])

    def get(self, *names):
        vals = self.fmu.getReal([self.m.vr[n] for n in names])
        return vals[0] if len(names) == 1 else vals

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def run(self, t_end, h, names, every=1):
        """doStep with step h to t_end, recording names after each step: (t, array)."""
        n = int(round((t_end - self.t) / h))
        ts, rows = [], []
        for i in range(n):
            self.step(h)
            if (i + 1) % every == 0:
                ts.append(self.t)
                rows.append(self.get(*names) if len(names) > 1 else [self.get(*names)])
        return np.array(ts), np.array(rows)

    def free(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def ideal_inputs(phi_m_deg=-90.0, F_N=400.0, M_L=0.0, w_hat=0.98e-6, **extra):
    d = dict(F_N=F_N, M_L=M_L, w1_hat=w_hat, w2_hat=w_hat, phi_m=phi_m_deg * DEG)
    d.update(extra)
    return d


def period_mean(t, y, f_s, periods):
    """Mean of uniformly sampled y over the last `periods` whole carrier periods."""
    T = 1.0 / f_s
    mask = t > t[-1] - periods * T + 1e-12
    return float(np.mean(y[mask], axis=0))
