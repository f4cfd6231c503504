"""pack/fmus.py, the FMU wrapper everything else uses: the setter follows each
variable's declared type, start values come typed from the model
description, FMU.from_bytes extracts an FMU once per sha256, and the Model
Exchange vector and derivative helpers reach the FMU."""
import hashlib
import math
import os

import numpy as np
import pytest

from fmus import FMU


class Recorder:
    """Stands in for fmpy's FMU2Slave: records which setter got what."""

    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        return lambda vrs, vals: self.calls.append((name, list(vrs), list(vals)))


def test_setter_follows_the_declared_type(model):
    inst = model.slave("types")
    real = inst.raw
    try:
        inst.raw = Recorder()
        inst.set(F_N=300, contact_mode=2.0, equilibrium_start=0)
        assert inst.raw.calls == [("setReal", [model.vr["F_N"]], [300.0]),
                                  ("setInteger", [model.vr["contact_mode"]], [2]),
                                  ("setBoolean", [model.vr["equilibrium_start"]], [False])]
        assert type(inst.raw.calls[1][2][0]) is int
        # the same parameter declared Integer instead of Enumeration: the same setter
        saved = model.var["contact_mode"].type
        model.var["contact_mode"].type = "Integer" if saved == "Enumeration" else "Enumeration"
        try:
            inst.raw.calls.clear()
            inst.set(contact_mode=1)
            assert inst.raw.calls == [("setInteger", [model.vr["contact_mode"]], [1])]
        finally:
            model.var["contact_mode"].type = saved
        with pytest.raises(KeyError, match="no variable 'nonsense'"):
            inst.set(nonsense=1.0)
    finally:
        inst.raw = real
        inst.free()


def test_start_values_are_typed(model):
    sv = model.start_values("n", "contact_mode", "equilibrium_start", "F_N")
    assert sv["n"] == 11.0 and sv["F_N"] == 400.0
    assert sv["contact_mode"] == 1 and type(sv["contact_mode"]) is int
    assert sv["equilibrium_start"] is True
    with pytest.raises(ValueError, match="no start value"):
        model.start_values("M_R")


def test_from_bytes_extracts_once_per_sha256(fmu_path, tmp_path):
    data = fmu_path.read_bytes()
    a = FMU.from_bytes(data, tmp_path)
    assert os.path.basename(a.unzipdir) == hashlib.sha256(data).hexdigest()
    stamp = os.stat(os.path.join(a.unzipdir, "modelDescription.xml")).st_mtime_ns
    b = FMU.from_bytes(data, tmp_path)
    assert b.unzipdir == a.unzipdir
    assert os.stat(os.path.join(b.unzipdir, "modelDescription.xml")).st_mtime_ns == stamp
    assert sorted(os.listdir(tmp_path)) == [os.path.basename(a.unzipdir)]  # no leftovers
    with b.slave(F_N=400.0, contact_mode=2) as inst:
        inst.step(1e-3)
        assert inst.get("F_Rz") > 0


def test_model_exchange_state_vector_and_output_derivatives(model):
    """The ME vector helpers follow the model description's state order, and
    d omega_R/dt from fmi2GetRealOutputDerivatives is der(omega_R) (the FMU
    gives the state derivative exactly)."""
    m = model.model("me-vector", M_L=0.7)
    try:
        assert model.state_names == ["w_R", "w_R_dot", "omega_R", "theta"]
        x = m.states()
        x[model.state_names.index("omega_R")] = 2.5
        m.set_states(x)
        assert m.get("omega_R") == 2.5
        dx = m.derivatives()
        assert dx[model.state_names.index("omega_R")] == m.get("der(omega_R)")
        assert dx[3] == 2 * np.pi * m.get("f_s")
    finally:
        m.free()
    with model.slave("cs-rates", M_L=0.7) as s:
        s.step(1e-4)
        d1 = s.output_derivatives(("omega_R",), 1)[0]
        assert d1 == s.get("der(omega_R)") and d1 != 0.0
        # one order per name, and a name twice
        both = s.output_derivatives(("omega_R", "omega_R"), (1, 2))
        assert both[0] == d1 and np.isfinite(both[1])
        # the slope of f_s reaches the FMU: theta integrates the ramp
        # (held, it would end 2 pi * 0.5e6 * h^2 = 0.031 rad short)
        s.set(f_s=44e3)
        s.set_input_derivatives(("f_s",), 1, [1e6])
        th0, h = s.get("theta"), 1e-4
        s.step(h)
        want = th0 + 2 * np.pi * (44e3 * h + 0.5 * 1e6 * h * h)
        assert abs(math.remainder(s.get("theta") - want, 2 * math.pi)) < 1e-9
        # USMContact provides directional derivatives: J domega_R/dt = M_R - M_L (10)
        # gives d der(omega_R) / d M_L = -1/J, and M_R does not depend on M_L.
        d_der, d_mr = s.directional_derivative(("der(omega_R)", "M_R"), ("M_L",), [1.0])
        assert d_der == pytest.approx(-1.0 / s.get("J"), rel=1e-12) and d_mr == 0.0
