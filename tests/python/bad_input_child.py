"""Run one bad-input case against the FMU in its own process (see test_errors.py).

Prints one JSON line: {"raised": bool, "where": step name, "msg": str, "status": int|null}.
A crash (segfault, abort) shows as a non-zero return code without that line.
"""
import json
import math
import shutil
import sys
import tempfile
from pathlib import Path

from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave


def main(unzipdir, case):
    md = read_model_description(unzipdir)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    where = "setup"

    if case == "wrong_guid_md":
        # a copy of the FMU whose modelDescription.xml carries another GUID
        tmp = Path(tempfile.mkdtemp())
        try:
            dst = tmp / "fmu"
            shutil.copytree(unzipdir, dst)
            xml = (dst / "modelDescription.xml").read_text()
            xml = xml.replace(md.guid, "{00000000-1111-2222-3333-444444444444}")
            (dst / "modelDescription.xml").write_text(xml)
            where = "simulate_fmu"
            simulate_fmu(str(dst), fmi_type="CoSimulation", stop_time=1e-4, validate=False)
            return dict(raised=False, where=where, msg="", status=None)
        except Exception as e:  # noqa: BLE001 - the point is that it raises
            return dict(raised=True, where=where, msg=str(e), status=getattr(e, "status", None))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    cls = FMU2Model if case.endswith("_me") else FMU2Slave
    guid = "{deadbeef-0000-0000-0000-000000000000}" if case.startswith("bogus_guid") else md.guid
    fmu = cls(guid=guid, unzipDirectory=unzipdir, modelIdentifier="USMContact",
              instanceName="bad")
    instantiated = False
    try:
        where = "instantiate"
        fmu.instantiate()
        instantiated = True
        if case.startswith("n_half"):
            where = "setReal(n)"
            fmu.setReal([vr["n"]], [0.5])
        where = "setupExperiment"
        fmu.setupExperiment(startTime=0.0)
        where = "enterInitializationMode"
        fmu.enterInitializationMode()
        where = "exitInitializationMode"
        fmu.exitInitializationMode()
        if cls is FMU2Model:
            fmu.newDiscreteStates()
            fmu.enterContinuousTimeMode()
        t = 0.0
        h = 1e-6
        for i in range(20):
            if i == 5:
                if case.startswith("nan_F_N"):
                    where = "setReal(F_N=nan)"
                    fmu.setReal([vr["F_N"]], [math.nan])
                elif case.startswith("negative_F_N"):
                    where = "setReal(F_N<0)"
                    fmu.setReal([vr["F_N"]], [-50.0])
                elif case.startswith("nan_w1_hat"):
                    where = "setReal(w1_hat=nan)"
                    fmu.setReal([vr["w1_hat"]], [math.nan])
            if cls is FMU2Slave:
                where = f"doStep({i})"
                fmu.doStep(t, h)
            else:
                from fmpy.fmi2 import fmi2Real
                where = f"getDerivatives({i})"
                nx = 4  # w_R, w_R_dot, omega_R, theta
                dx = (fmi2Real * nx)()
                fmu.getDerivatives(dx, nx)
                x = (fmi2Real * nx)()
                fmu.getContinuousStates(x, nx)
                for j in range(nx):
                    x[j] += h * dx[j]
                where = f"setTime({i})"
                fmu.setTime(t + h)
                fmu.setContinuousStates(x, nx)
                where = f"getReal({i})"
                fmu.getReal([vr["M_R"], vr["F_d1"]])
            t += h
        return dict(raised=False, where=where, msg="", status=None)
    except Exception as e:  # noqa: BLE001
        return dict(raised=True, where=where, msg=str(e), status=getattr(e, "status", None))
    finally:
        if instantiated:
            fmu.freeInstance()


if __name__ == "__main__":
    result = main(sys.argv[1], sys.argv[2])
    print("RESULT " + json.dumps(result), flush=True)
