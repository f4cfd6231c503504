"""Bad inputs give FMI errors (fmpy raises), never a crash.

Each case runs in a subprocess, so a segfault fails the test instead of pytest."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

CHILD = Path(__file__).with_name("bad_input_child.py")

CASES = {
    # case: (calls at which the error may be reported)
    "nan_F_N_cs": ("setReal(F_N=nan)", "doStep(5)"),
    "nan_F_N_me": ("setReal(F_N=nan)", "getDerivatives(5)", "getReal(5)"),
    "nan_w1_hat_cs": ("setReal(w1_hat=nan)", "doStep(5)"),
    "negative_F_N_cs": ("setReal(F_N<0)", "doStep(5)"),
    "negative_F_N_me": ("setReal(F_N<0)", "getDerivatives(5)", "getReal(5)"),
    "n_half_cs": ("setReal(n)", "enterInitializationMode", "exitInitializationMode"),
    "n_half_me": ("setReal(n)", "enterInitializationMode", "exitInitializationMode"),
    "bogus_guid_cs": ("instantiate",),
    "bogus_guid_me": ("instantiate",),
    "wrong_guid_md": ("simulate_fmu",),
}


def _run_child(unzipdir, case):
    p = subprocess.run([sys.executable, str(CHILD), unzipdir, case], capture_output=True,
                       text=True, timeout=120, cwd=str(CHILD.parent))
    lines = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
    assert p.returncode == 0 and lines, (
        f"{case}: the process died (return code {p.returncode})\n"
        f"stdout:\n{p.stdout[-2000:]}\nstderr:\n{p.stderr[-2000:]}")
    return json.loads(lines[-1][len("RESULT "):])


@pytest.mark.parametrize("case", list(CASES))
def test_bad_input_is_an_error_not_a_crash(model, case):
    r = _run_child(model.unzipdir, case)
    print(case, r)
    assert r["raised"], f"{case}: no error reported (last call {r['where']})"
    assert r["where"] in CASES[case], f"{case}: error at {r['where']}: {r['msg']}"
    if r["where"] not in ("instantiate", "simulate_fmu"):
        # an FMI status: error (3) or fatal (4), or discard (2) for a step
        assert r["status"] in (2, 3, 4), r


def test_good_run_in_child_is_clean(model):
    """The same harness with nothing wrong raises nothing (so the cases above can fail)."""
    r = _run_child(model.unzipdir, "good_cs")
    assert not r["raised"], r
    r = _run_child(model.unzipdir, "good_me")
    assert not r["raised"], r
