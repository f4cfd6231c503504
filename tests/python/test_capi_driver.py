"""The generic C-API driver of pack/bench (examples/cs_driver.rs, driven by
pack/capi.py) does what the case says: the same loop through fmpy
(pack/fmus.py) -- the values set by name, the linear feedback closed before
every step -- ends on the same outputs, bit for bit. A driver that set a
wrong value reference, dropped a feed or fed back with the wrong sign would
time another run than the one its row names (and pack/bench --against would
compare old and new on it).

The driver is built by cargo test (an example of the usm_contact crate) or by
pack/bench (release); the test is skipped when neither has built it."""
import dataclasses
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "pack"))
import capi  # noqa: E402


def _driver():
    found = [p for p in (os.path.join(ROOT, "target", kind, "examples", "cs_driver")
                         for kind in ("release", "debug")) if os.path.isfile(p)]
    if not found:
        pytest.skip("examples/cs_driver is not built (cargo test or pack/bench builds it)")
    return max(found, key=os.path.getmtime)


def _lib(fmu):
    folder = os.path.join(fmu.unzipdir, "binaries")
    plat = os.listdir(folder)[0]
    return os.path.join(folder, plat, os.listdir(os.path.join(folder, plat))[0])


def _fmpy_loop(fmu, case):
    """The driver's loop through fmpy: the case's values, its tolerance, its
    feeds before every step; the reads at the end."""
    tol = dict(zip(*[iter(capi.driver_args(fmu, case))] * 2)).get("--tol")
    inst = fmu.slave(tolerance=None if tol is None else float(tol), **case.values)
    try:
        sources = sorted({s for _, _, terms in case.feeds for _, s in terms})
        for k in range(round(case.stop / case.step)):
            if case.feeds:
                y = dict(zip(sources, inst.get(*sources) if len(sources) > 1
                             else [inst.get(*sources)]))
                inst.set_reals([t for t, _, _ in case.feeds],
                               [c + sum(g * y[s] for g, s in terms) for _, c, terms in case.feeds])
            inst.step(case.step, t=k * case.step)
        return dict(zip(case.reads, inst.get(*case.reads)))
    finally:
        inst.free()


@pytest.mark.parametrize("key", ["env_1ms", "inst_fundamental_2us"])
def test_stator_feedback_as_fmpy(stator, key):
    # shortened: the loop through fmpy is slow, the check is of the wiring
    case = capi.CASES["USMStator"][key]
    case = dataclasses.replace(case, stop=min(case.stop, 400 * case.step))
    r = capi.run(_lib(stator), stator, case, 1, driver=_driver(), verbose=False)
    assert r["reads"] == _fmpy_loop(stator, case)
    # the feedback acted: without it the run ends elsewhere
    free = dataclasses.replace(case, feeds=[])
    assert capi.run(_lib(stator), stator, free, 1, driver=_driver(),
                    verbose=False)["reads"] != r["reads"]


def test_contact_case_as_fmpy(model):
    case = capi.CASES["USMContact"]["averaged"]
    case = dataclasses.replace(case, stop=0.2)
    r = capi.run(_lib(model), model, case, 1, driver=_driver(), verbose=False)
    assert r["reads"] == _fmpy_loop(model, case)
    assert r["reads"]["omega_R"] > 1.0  # started from rest: the rotor turns
