"""USMContact in libcosim (OSP's co-simulation engine, via libcosimpy).

libcosim (FMI Library underneath) ignores FMI 2.0 Enumeration variables, so
excitation and contact_mode are Integer parameters with min 1, max 2.  These
tests set them in libcosim and compare each run with the same run driven
step by step through fmpy (Co-Simulation instances of pack/fmus.py): the
same binary, inputs and steps, so
the results must agree to the solver tolerance (in fact they are identical).
Each comparison also checks that the other value of the mode gives a result
far outside that tolerance, so a mode libcosim dropped would fail the test.
"""
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from fmpy.validation import validate_fmu

pytest.importorskip("libcosimpy", reason="libcosimpy is not installed (pip install -r requirements.txt)")
from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType  # noqa: E402

PACK = Path(__file__).resolve().parents[2] / "pack"
sys.path.insert(0, str(PACK))
from fmus import FMU  # noqa: E402
from libcosim_run import System  # noqa: E402

DEG = math.pi / 180.0
H = 1e-3  # communication step, s
NONIDEAL_AVERAGED = dict(contact_mode=2, phi_m=-60.0 * DEG, M_L=0.5)


@pytest.fixture(scope="module")
def fmu(fmu_path, tmp_path_factory):
    """(fmu path, the FMU opened by pack/fmus.py, its model description)."""
    model = FMU.open(fmu_path, unzipdir=tmp_path_factory.mktemp("libcosim"))
    return str(fmu_path), model, model.md


def rtol(md):
    return float(md.defaultExperiment.tolerance)


def fmpy_run(fmu, instances, links, n, observe):
    """The libcosim schedule through fmpy: before each step, every input linked
    to an output takes that output's value at the current communication point;
    then all instances step by H.  instances: {name: start values};
    links: [("a.M_R", "b.M_L")]; observe: ["a.omega_R", ...] after each step."""
    model = fmu[1]
    slaves = {name: model.slave(name, **start) for name, start in instances.items()}

    def get(full):
        name, var = full.split(".")
        return slaves[name].get(var)

    rows = []
    try:
        for k in range(n):
            held = [(dst, get(src)) for src, dst in links]
            for dst, x in held:
                name, var = dst.split(".")
                slaves[name].set(**{var: x})
            for s in slaves.values():
                s.step(H, k * H)
            rows.append([get(o) for o in observe])
    finally:
        for s in slaves.values():
            s.free()
    return dict(zip(observe, np.array(rows).T))


def assert_agree(got, ref, tol, what):
    """|got - ref| within tol relative to the largest |ref| of the run."""
    scale = np.max(np.abs(ref))
    err = np.max(np.abs(got - ref))
    assert err <= tol * scale, f"{what}: libcosim and fmpy differ by {err:.3g} (scale {scale:.3g})"


def assert_differ(a, b, tol, what):
    scale = np.max(np.abs(b))
    assert np.max(np.abs(a - b)) > 100 * tol * scale, f"{what}: the other mode gives the same result"


def test_libcosim_offers_the_modes_as_integer_parameters(fmu):
    """The defect fixed: with Enumeration, libcosim dropped both variables
    (docs/importers.md, "Other FMI tools")."""
    s = System(H)
    i = s.add(fmu[0], "usm")
    seen = {v.name.decode(): v for v in s.ex.slave_variables(i)}
    for name in ("excitation", "contact_mode"):
        assert name in seen, f"libcosim ignores {name}"
        assert CosimVariableType(seen[name].type) == CosimVariableType.INTEGER
        assert CosimVariableCausality(seen[name].causality) == CosimVariableCausality.PARAMETER


def test_fmpy_validation_accepts_the_integer_form(fmu):
    assert validate_fmu(fmu[0]) == []


def test_period_averaged_contact_set_in_libcosim_agrees_with_fmpy(fmu):
    n = 40
    obs = ["usm.omega_R", "usm.M_R", "usm.w_R"]
    s = System(H)
    s.add(fmu[0], "usm", **NONIDEAL_AVERAGED)
    got = s.run(n * H, obs + ["usm.contact_mode"])
    assert np.all(got["usm.contact_mode"] == 2)
    ref = fmpy_run(fmu, {"usm": NONIDEAL_AVERAGED}, [], n, obs)
    inst = fmpy_run(fmu, {"usm": dict(NONIDEAL_AVERAGED, contact_mode=1)}, [], n, obs)
    for o in obs:
        assert_agree(got[o], ref[o], rtol(fmu[2]), o)
    # The instantaneous contact samples the ripple at 2 f_s: M_R far from the average.
    assert_differ(got["usm.M_R"], inst["usm.M_R"], rtol(fmu[2]), "contact_mode")


def test_modal_inputs_set_in_libcosim_agree_with_fmpy(fmu):
    """excitation = 2 with a held snapshot of the ideal wave at t = 0
    (w1 = 0, w2 = -w_hat, w1_dot = w_hat omega_s, w2_dot = 0, phi_m = -90 deg).
    A travelling wave's contact depends only on w_hat and the crest speed, so
    the held snapshot drives the rotor as the sinusoidal ideal wave does:
    the two excitations agree too, to the solver tolerance."""
    n = 40
    w_hat, om_s = 0.98e-6, 2 * math.pi * 45e3
    modal = dict(excitation=2, w1=0.0, w2=-w_hat, w1_dot=w_hat * om_s, w2_dot=0.0, M_L=0.5)
    sinus = dict(excitation=1, phi_m=-90.0 * DEG, M_L=0.5)
    obs = ["usm.omega_R", "usm.M_R"]
    s = System(H)
    s.add(fmu[0], "usm", **modal)
    got = s.run(n * H, obs + ["usm.excitation"])
    assert np.all(got["usm.excitation"] == 2)
    ref = fmpy_run(fmu, {"usm": modal}, [], n, obs)
    for o in obs:
        assert_agree(got[o], ref[o], rtol(fmu[2]), o)
    s1 = System(H)
    s1.add(fmu[0], "usm", **sinus)
    ideal = s1.run(n * H, obs)
    assert_agree(got["usm.omega_R"], ideal["usm.omega_R"], rtol(fmu[2]), "excitation 2 vs 1")
    # Without the modal inputs (w1 = w2 = 0 by default), excitation = 2 stands still.
    still = fmpy_run(fmu, {"usm": dict(excitation=2, M_L=0.5)}, [], n, obs)
    assert_differ(got["usm.omega_R"], still["usm.omega_R"], rtol(fmu[2]), "excitation")


def test_two_instances_connected_agree_with_fmpy(fmu):
    """a drives against M_L = 0.5 N.m; b, a weaker ideal wave, is braked by a's torque
    (a.M_R -> b.M_L, held over each communication step as libcosim does)."""
    n = 30
    a = NONIDEAL_AVERAGED
    b = dict(contact_mode=2, phi_m=-90.0 * DEG, w1_hat=0.8e-6, w2_hat=0.8e-6)
    obs = ["a.omega_R", "a.M_R", "b.omega_R", "b.M_R"]
    s = System(H)
    s.add(fmu[0], "a", **a)
    s.add(fmu[0], "b", **b)
    s.connect("a.M_R", "b.M_L")
    got = s.run(n * H, obs)
    ref = fmpy_run(fmu, {"a": a, "b": b}, [("a.M_R", "b.M_L")], n, obs)
    for o in obs:
        assert_agree(got[o], ref[o], rtol(fmu[2]), o)
    free = fmpy_run(fmu, {"a": a, "b": b}, [], n, obs)
    assert_differ(got["b.omega_R"], free["b.omega_R"], rtol(fmu[2]), "the connection")
    # b ends where its own torque balances a's: M_R(b) = M_L(b) = M_R(a) = 0.5 N.m.
    assert abs(got["b.M_R"][-1] - 0.5) < 1e-3 * 0.5


@pytest.mark.parametrize("var", ["excitation", "contact_mode"])
def test_value_3_is_refused_by_the_module(fmu, var):
    s = System(H)
    with pytest.raises(ValueError, match=f"usm.{var} = 3 is outside its range"):
        s.add(fmu[0], "usm", **{var: 3})


@pytest.mark.parametrize("var", ["excitation", "contact_mode"])
def test_value_3_is_refused_by_the_fmu_in_libcosim(fmu, var):
    """Unchecked, the value reaches fmi2SetInteger and the FMU refuses it with a
    message naming the variable.  libcosim 0.11 then aborts the process, so
    this runs in a child process."""
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(PACK)!r})
        from libcosim_run import System
        s = System({H})
        s.add({fmu[0]!r}, "usm", check_bounds=False, {var}=3)
        try:
            s.advance(1)
            print("STEPPED")
        except Exception as e:
            print("REFUSED", e)
    """)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    out = p.stdout + p.stderr
    assert "STEPPED" not in out, f"libcosim stepped with {var} = 3:\n{out}"
    assert f"{var} = 3 is above its maximum 2" in out, out


@pytest.mark.parametrize("var", ["excitation", "contact_mode"])
def test_value_3_is_refused_by_the_fmu_in_fmpy(fmu, var, capfd):
    s = fmu[1].instantiate(instance_name="usm", logging_on=True)
    try:
        with pytest.raises(Exception, match="fmi2SetInteger failed"):
            s.set(**{var: 3})
    finally:
        s.free(terminate=False)
    out = capfd.readouterr()
    assert f"{var} = 3 is above its maximum 2" in out.out + out.err
