"""pack/fmus.py, the FMU wrapper everything else uses: the setter follows each
variable's declared type, start values come typed from the model
description, and FMU.from_bytes extracts an FMU once per sha256."""
import hashlib
import os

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
