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

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "pack"))
from fmus import FMU  # noqa: E402


def main(unzipdir, case):
    """Through pack/fmus.py as far as it goes: FMU.instantiate, then fmpy's
    raw calls one by one, so that the step that refused is known."""
    model = FMU.unzipped(unzipdir)
    md = model.md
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
            FMU.unzipped(dst).simulate(fmi_type="CoSimulation", stop_time=1e-4)
            return dict(raised=False, where=where, msg="", status=None)
        except Exception as e:  # noqa: BLE001 - the point is that it raises
            return dict(raised=True, where=where, msg=str(e), status=getattr(e, "status", None))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    me = case.endswith("_me")
    guid = "{deadbeef-0000-0000-0000-000000000000}" if case.startswith("bogus_guid") else md.guid
    inst = None
    try:
        where = "instantiate"
        inst = model.instantiate(me, "bad", guid)
        fmu = inst.raw
        if case.startswith("n_half"):
            where = "setReal(n)"
            inst.set(n=0.5)
        where = "setupExperiment"
        fmu.setupExperiment(startTime=0.0)
        where = "enterInitializationMode"
        fmu.enterInitializationMode()
        where = "exitInitializationMode"
        fmu.exitInitializationMode()
        if me:
            fmu.newDiscreteStates()
            fmu.enterContinuousTimeMode()
        t = 0.0
        h = 1e-6
        for i in range(20):
            if i == 5:
                if case.startswith("nan_F_N"):
                    where = "setReal(F_N=nan)"
                    inst.set(F_N=math.nan)
                elif case.startswith("negative_F_N"):
                    where = "setReal(F_N<0)"
                    inst.set(F_N=-50.0)
                elif case.startswith("nan_w1_hat"):
                    where = "setReal(w1_hat=nan)"
                    inst.set(w1_hat=math.nan)
            if not me:
                where = f"doStep({i})"
                inst.step(h, t)
            else:
                where = f"getDerivatives({i})"
                dx = inst.derivatives()
                x = inst.states() + h * dx
                where = f"setTime({i})"
                inst.set_time(t + h)
                inst.set_states(x)
                where = f"getReal({i})"
                inst.get("M_R", "F_d1")
            t += h
        return dict(raised=False, where=where, msg="", status=None)
    except Exception as e:  # noqa: BLE001
        return dict(raised=True, where=where, msg=str(e), status=getattr(e, "status", None))
    finally:
        if inst is not None:
            inst.free(terminate=False)


if __name__ == "__main__":
    result = main(sys.argv[1], sys.argv[2])
    print("RESULT " + json.dumps(result), flush=True)
