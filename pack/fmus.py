"""Open an FMI 2.0 FMU with FMPy, set variables by name and step it.

The one wrapper that pack/demo.py, pack/sweep.py and tests/python use, so
that they agree on how an instance is set up (start values before
initialisation, then Co-Simulation steps or Model Exchange in
continuous-time mode) and on which setter a variable takes: the type in the
model description decides (Real, Integer/Enumeration, Boolean, String), never
a list of names, so the module serves any FMU (USMContact, USMStator, ...)
and survives a parameter changing type.

    fmu = FMU.open("target/fmu/USMContact.fmu")
    with fmu.slave(F_N=400.0, contact_mode=2) as inst:
        inst.step(1e-3)
        omega, torque = inst.get("omega_R", "M_R")
"""
import hashlib
import os
import shutil
import tempfile

from ctypes import POINTER, c_double

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave

# setter/getter of fmpy's FMU2 classes per model-description type
_ACCESS = {
    "Real": ("setReal", "getReal", float),
    "Integer": ("setInteger", "getInteger", int),
    "Enumeration": ("setInteger", "getInteger", int),
    "Boolean": ("setBoolean", "getBoolean", bool),
    "String": ("setString", "getString", str),
}


def _parse(typ, text):
    """A start value as the model description writes it, as a Python value."""
    if typ == "Boolean":
        return str(text).lower() in ("true", "1")
    return _ACCESS[typ][2](text)


class FMU:
    """An FMU extracted once; instances are made from it per run.

    fmu_path is the archive (or None when opened from an extracted
    directory), unzipdir the extracted directory, md fmpy's model
    description, var / vr the variables and value references by name."""

    def __init__(self, unzipdir, md, fmu_path=None):
        self.fmu_path = None if fmu_path is None else str(fmu_path)
        self.unzipdir = str(unzipdir)
        self.md = md
        self.var = {v.name: v for v in md.modelVariables}
        self.vr = {name: v.valueReference for name, v in self.var.items()}
        self._n_instances = 0
        self._real_vrs = {}

    @classmethod
    def open(cls, fmu_path, unzipdir=None):
        """Extract fmu_path (into unzipdir, or a new temporary directory)."""
        unzipdir = extract(str(fmu_path), unzipdir=None if unzipdir is None else str(unzipdir))
        return cls(unzipdir, read_model_description(unzipdir), fmu_path)

    @classmethod
    def from_bytes(cls, data, cache_dir):
        """The FMU whose archive is `data`, extracted once into
        cache_dir/<sha256> and reused from there by every later call (also
        from other processes: the extraction is renamed into place whole)."""
        sha = hashlib.sha256(data).hexdigest()
        final = os.path.join(cache_dir, sha)
        if not os.path.isfile(os.path.join(final, "modelDescription.xml")):
            os.makedirs(cache_dir, exist_ok=True)
            tmp = tempfile.mkdtemp(prefix=f".{sha[:12]}-", dir=cache_dir)
            archive = os.path.join(tmp, "model.fmu")
            with open(archive, "wb") as f:
                f.write(data)
            extract(archive, unzipdir=os.path.join(tmp, "x"))
            try:
                os.rename(os.path.join(tmp, "x"), final)
            except OSError:  # another process was first: use its copy
                pass
            shutil.rmtree(tmp, ignore_errors=True)
        return cls(final, read_model_description(final))

    def start_values(self, *names):
        """The model description's start values of the named variables,
        converted by their type: {name: value}. A missing start is an error,
        not a silent default."""
        out = {}
        for name in names:
            v = self.variable(name)
            if v.start is None:
                raise ValueError(f"{name} has no start value in the model description")
            out[name] = _parse(v.type, v.start)
        return out

    def variable(self, name):
        try:
            return self.var[name]
        except KeyError:
            raise KeyError(f"{self.md.modelName} has no variable {name!r}") from None

    def real_vrs(self, names):
        """The value references of names if all are Real (one getReal call
        reads them), else None; remembered per tuple of names, because the
        experiments read the same few outputs after every step."""
        try:
            return self._real_vrs[names]
        except KeyError:
            pass
        all_real = all(self.variable(n).type == "Real" for n in names)
        vrs = [self.vr[n] for n in names] if all_real else None
        self._real_vrs[names] = vrs
        return vrs

    def slave(self, instance_name=None, guid=None, tolerance=None, start_time=0.0, **start):
        """A Co-Simulation instance with the start values set, initialised."""
        return Instance(self, FMU2Slave, instance_name, guid, start, tolerance, start_time)

    def model(self, instance_name=None, guid=None, tolerance=None, start_time=0.0, **start):
        """A Model Exchange instance with the start values set, initialised,
        in continuous-time mode."""
        return Instance(self, FMU2Model, instance_name, guid, start, tolerance, start_time)

    def simulate(self, start_values=None, output=None, **kw):
        """fmpy.simulate_fmu on the extracted FMU; the result as a structured
        array. validate defaults to False (the tests validate once on their own)."""
        kw.setdefault("validate", False)
        return simulate_fmu(self.unzipdir, model_description=self.md,
                            start_values=dict(start_values or {}), output=output, **kw)

    def _next_name(self):
        self._n_instances += 1
        return f"{self.md.modelName}{self._n_instances}"


class Instance:
    """One instance of an FMU: `raw` is fmpy's FMU2Slave / FMU2Model (for
    the calls this class does not wrap, e.g. FMU states), `t` the time the
    caller has stepped to, `values` everything set by name so far."""

    def __init__(self, fmu, cls, instance_name, guid, start, tolerance=None, start_time=0.0):
        self.owner = fmu
        self.is_me = cls is FMU2Model
        kind = fmu.md.modelExchange if self.is_me else fmu.md.coSimulation
        if kind is None:
            raise ValueError(f"{fmu.md.modelName} has no {'ME' if self.is_me else 'CS'} interface")
        self.raw = cls(guid=fmu.md.guid if guid is None else guid, unzipDirectory=fmu.unzipdir,
                       modelIdentifier=kind.modelIdentifier,
                       instanceName=instance_name or fmu._next_name())
        self.values = {}
        self.t = start_time
        self.raw.instantiate()
        try:
            self.set(**start)
            self.raw.setupExperiment(tolerance=tolerance, startTime=start_time)
            self.raw.enterInitializationMode()
            self.raw.exitInitializationMode()
            if self.is_me:
                # event iteration (USMContact has no events), then continuous time
                while self.raw.newDiscreteStates()[0]:
                    pass
                self.raw.enterContinuousTimeMode()
        except Exception:
            self.raw.freeInstance()
            raise

    def set(self, **values):
        """Set variables by name, each with the setter of its declared type."""
        for name, value in values.items():
            setter, _, conv = _ACCESS[self.owner.variable(name).type]
            getattr(self.raw, setter)([self.owner.vr[name]], [conv(value)])
            self.values[name] = value

    def get(self, *names):
        """Values by name, each read with the getter of its type: a list,
        or the value itself when one name is given."""
        real_vrs = self.owner.real_vrs(names)
        if real_vrs is not None:  # the common case, in one call
            vals = list(self.raw.getReal(real_vrs))
        else:
            vals = [getattr(self.raw, _ACCESS[self.owner.var[n].type][1])([self.owner.vr[n]])[0]
                    for n in names]
        return vals[0] if len(names) == 1 else vals

    def getd(self, *names):
        """{name: value} of the named variables."""
        vals = self.get(*names)
        return dict(zip(names, vals if len(names) > 1 else [vals]))

    def step(self, h):
        """One Co-Simulation step of h from self.t."""
        self.raw.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    # Model Exchange: the continuous states and their derivatives as numpy
    # arrays, for an importer's own solver (e.g. scipy's solve_ivp)
    @property
    def n_states(self):
        return self.owner.md.numberOfContinuousStates

    def states(self):
        x = np.empty(self.n_states)
        self.raw.getContinuousStates(x.ctypes.data_as(POINTER(c_double)), x.size)
        return x

    def set_states(self, x, t=None):
        """Set the continuous states (and the time t, when given)."""
        if t is not None:
            self.raw.setTime(t)
            self.t = t
        x = np.ascontiguousarray(x, dtype=float)
        self.raw.setContinuousStates(x.ctypes.data_as(POINTER(c_double)), x.size)

    def derivatives(self):
        dx = np.empty(self.n_states)
        self.raw.getDerivatives(dx.ctypes.data_as(POINTER(c_double)), dx.size)
        return dx

    def run(self, t_end, h, names, every=1):
        """Steps of h up to t_end, recording names after every `every`-th
        step: (times, array of shape (samples, len(names)))."""
        n = int(round((t_end - self.t) / h))
        ts, rows = [], []
        for i in range(n):
            self.step(h)
            if (i + 1) % every == 0:
                ts.append(self.t)
                rows.append(self.get(*names) if len(names) > 1 else [self.get(*names)])
        return np.array(ts), np.array(rows)

    def free(self):
        """terminate and freeInstance (fmpy also unloads the library then, so
        an instance is used for one run only)."""
        try:
            self.raw.terminate()
        finally:
            self.raw.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
