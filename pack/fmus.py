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

Beyond that: input and output derivatives of a Co-Simulation step
(set_input_derivatives, output_derivatives), the state vector of Model
Exchange for a solver loop of the caller's own (states, set_states,
derivatives, set_time, next_event_time, event_update), FMU states (save_state,
restore_state, serialize, deserialize), fmi2GetRealStatus (real_status), the
FMU's log messages kept in a list of the caller's (messages=), the status of a
call that may be refused (status_of), and FMU.instantiate for tests that drive
the initialisation themselves, e.g. with bad input. Whatever is not wrapped is
on Instance.raw, fmpy's object, so no script or test opens an FMU another way.
"""
import hashlib
import os
import shutil
import tempfile
from ctypes import byref

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException, printLogMessage
from fmpy.fmi2 import (FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                       fmi2LastSuccessfulTime, fmi2Real)
from fmpy.fmi2 import defaultCallbacks as _fmpy_callbacks
from fmpy.logging import addLoggerProxy

# setter/getter of fmpy's FMU2 classes per model-description type
_ACCESS = {
    "Real": ("setReal", "getReal", float),
    "Integer": ("setInteger", "getInteger", int),
    "Enumeration": ("setInteger", "getInteger", int),
    "Boolean": ("setBoolean", "getBoolean", bool),
    "String": ("setString", "getString", str),
}


def status_of(call, *args, **kw):
    """(status, result) of a call that may be refused: the status is 0
    (fmi2OK) when it returns, else the status of fmpy's FMICallException
    (2 discard, 3 error, 4 fatal), result then None."""
    try:
        return 0, call(*args, **kw)
    except FMICallException as e:
        return e.status, None


class _LogRouter:
    """The FMUs' log messages, routed by componentEnvironment to the list of
    the instance that asked for them (FMU.instantiate(messages=...)).

    fmpy formats a message (the variadic arguments cannot reach Python) in a
    native proxy that calls ONE process-wide Python logger, the last one
    given to its addLoggerProxy: a logger per instance would take over the
    messages of every instance and crash once collected. So there is one,
    made on first use and kept for the process; the messages of instances
    not routed here go to fmpy's own printLogMessage, as before."""

    def __init__(self):
        self.lists = {}
        self._next = 0
        self._thunk = fmi2CallbackLoggerTYPE(self._log)  # alive as long as the router
        proxied = fmi2CallbackFunctions()
        proxied.logger = self._thunk
        addLoggerProxy(byref(proxied))  # now proxied.logger is the native proxy
        self._proxy = proxied.logger

    def _log(self, env, instance_name, status, category, message):
        messages = self.lists.get(env)
        if messages is None:
            printLogMessage(env, instance_name, status, category, message)
            return
        messages.append((int(status), category.decode("utf-8", "replace"),
                         message.decode("utf-8", "replace")))

    def callbacks(self, messages):
        """(fmi2CallbackFunctions for one instance, its key for release).

        The router's logger is given to addLoggerProxy again each time: an
        fmpy simulate_fmu(logger=...) in between makes its own the one
        process-wide logger, and once that is collected the native proxy
        would call freed memory (a segmentation fault at the next
        instance's first message)."""
        proxied = fmi2CallbackFunctions()
        proxied.logger = self._thunk
        addLoggerProxy(byref(proxied))
        self._next += 1
        self.lists[self._next] = messages
        cb = fmi2CallbackFunctions()
        cb.logger = self._proxy
        cb.allocateMemory = _fmpy_callbacks.allocateMemory
        cb.freeMemory = _fmpy_callbacks.freeMemory
        cb.componentEnvironment = self._next
        return cb, self._next

    def release(self, key):
        self.lists.pop(key, None)


_ROUTER = []  # the one _LogRouter, once made


def _capturing_callbacks(messages):
    """fmi2CallbackFunctions whose logger appends (status, category, message)
    to the list `messages`, and the key that stops it (_release_callbacks)."""
    if not _ROUTER:
        _ROUTER.append(_LogRouter())
    return _ROUTER[0].callbacks(messages)


def _release_callbacks(key):
    if key is not None:
        _ROUTER[0].release(key)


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
        # Model Exchange: the continuous states in the order of the state vector
        self.state_names = [d.variable.derivative.name for d in md.derivatives]
        self._n_instances = 0
        self._real_vrs = {}

    @classmethod
    def open(cls, fmu_path, unzipdir=None):
        """Extract fmu_path (into unzipdir, or a new temporary directory)."""
        unzipdir = extract(str(fmu_path), unzipdir=None if unzipdir is None else str(unzipdir))
        return cls(unzipdir, read_model_description(unzipdir), fmu_path)

    @classmethod
    def unzipped(cls, unzipdir):
        """An FMU already extracted into unzipdir (its model description read
        from there, so an edited copy is taken as it is)."""
        return cls(unzipdir, read_model_description(str(unzipdir)))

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

    def instantiate(self, me=False, instance_name=None, guid=None, logging_on=False,
                    messages=None):
        """fmi2Instantiate only (Model Exchange if me, else Co-Simulation):
        an Instance with nothing set and not initialised, for a caller that
        goes on with Instance.initialize, or with the raw calls one by one
        (hostile-input tests that must know which call refused). messages: a
        list that receives the FMU's log messages as (status, category,
        message) instead of fmpy printing them."""
        return Instance(self, FMU2Model if me else FMU2Slave, instance_name, guid, logging_on,
                        messages)

    def slave(self, instance_name=None, guid=None, tolerance=None, start_time=0.0,
              logging_on=False, messages=None, **start):
        """A Co-Simulation instance with the start values set, initialised."""
        inst = self.instantiate(False, instance_name, guid, logging_on, messages)
        return inst.initialize(tolerance, start_time, **start)

    def model(self, instance_name=None, guid=None, tolerance=None, start_time=0.0,
              logging_on=False, messages=None, **start):
        """A Model Exchange instance with the start values set, initialised,
        in continuous-time mode."""
        inst = self.instantiate(True, instance_name, guid, logging_on, messages)
        return inst.initialize(tolerance, start_time, **start)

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
    the calls this class does not wrap), `t` the time the caller has stepped
    to, `values` everything set by name so far, `messages` the list the log
    messages go to (None: fmpy prints them)."""

    def __init__(self, fmu, cls, instance_name=None, guid=None, logging_on=False,
                 messages=None):
        self.owner = fmu
        self.is_me = cls is FMU2Model
        kind = fmu.md.modelExchange if self.is_me else fmu.md.coSimulation
        if kind is None:
            raise ValueError(f"{fmu.md.modelName} has no {'ME' if self.is_me else 'CS'} interface")
        self.raw = cls(guid=fmu.md.guid if guid is None else guid, unzipDirectory=fmu.unzipdir,
                       modelIdentifier=kind.modelIdentifier,
                       instanceName=instance_name or fmu._next_name())
        self.values = {}
        self.t = 0.0
        # Model Exchange: the next time event the FMU announced at the end of
        # its last event iteration (fmi2NewDiscreteStates), None if none
        self.next_event_time = None
        # the ME state vector and its derivatives, as ctypes arrays and numpy views
        nx = len(fmu.state_names)
        self._x, self._dx = (fmi2Real * nx)(), (fmi2Real * nx)()
        self._xv, self._dxv = (np.ctypeslib.as_array(a) if nx else np.zeros(0)
                               for a in (self._x, self._dx))
        self.messages = messages
        # kept on the instance: the FMU calls the logger until it is freed
        self._callbacks, self._log_key = (None, None) if messages is None else \
            _capturing_callbacks(messages)
        try:
            self.raw.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        except Exception:
            _release_callbacks(self._log_key)
            raise

    def initialize(self, tolerance=None, start_time=0.0, **start):
        """Set the start values, set up the experiment and initialise; Model
        Exchange then iterates the events (USMContact has none; USMStator's
        square wave announces time events, see next_event_time) and enters
        continuous-time mode. Frees the instance if any of it fails.
        Returns self."""
        self.t = start_time
        try:
            self.set(**start)
            self.raw.setupExperiment(tolerance=tolerance, startTime=start_time)
            self.raw.enterInitializationMode()
            self.raw.exitInitializationMode()
            if self.is_me:
                self._iterate_events()
                self.raw.enterContinuousTimeMode()
        except Exception:
            self.raw.freeInstance()
            raise
        return self

    def _iterate_events(self):
        """Model Exchange, in initialisation or event mode: fmi2NewDiscreteStates
        until the FMU needs no further iteration; the last call's time event is
        kept as self.next_event_time (None when it announces none)."""
        while True:
            info = self.raw.newDiscreteStates()
            # fmpy's tuple: (newDiscreteStatesNeeded, terminateSimulation,
            # nominalsChanged, valuesChanged, nextEventTimeDefined, nextEventTime)
            self.next_event_time = info[5] if info[4] else None
            if not info[0]:
                return

    def event_update(self):
        """Model Exchange, at a time event (t = next_event_time): enter event
        mode, iterate the events (next_event_time follows) and go back to
        continuous-time mode."""
        self.raw.enterEventMode()
        self._iterate_events()
        self.raw.enterContinuousTimeMode()

    def set(self, **values):
        """Set variables by name, each with the setter of its declared type."""
        for name, value in values.items():
            setter, _, conv = _ACCESS[self.owner.variable(name).type]
            getattr(self.raw, setter)([self.owner.vr[name]], [conv(value)])
            self.values[name] = value

    def set_reals(self, names, values):
        """Real variables in one fmi2SetReal call: names a tuple (its value
        references are looked up once per tuple), values in the same order.
        For master loops that set the same inputs at every step."""
        vrs = self._reals(names)
        self.raw.setReal(vrs, [float(v) for v in values])
        self.values.update(zip(names, values))

    def _reals(self, names):
        vrs = self.owner.real_vrs(tuple(names))
        if vrs is None:
            raise TypeError(f"not all of {names} are Real")
        return vrs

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

    def step(self, h, t=None):
        """One Co-Simulation step of h from t, by default from self.t (a
        master with a clock of its own, e.g. i * h, passes it: a running sum
        of h rounds differently)."""
        if t is not None:
            self.t = t
        self.raw.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def set_input_derivatives(self, names, order, values):
        """fmi2SetRealInputDerivatives (Co-Simulation): the order-th time
        derivatives of the named Real inputs at the current communication
        point, with which the FMU extrapolates them over the next doStep.
        order is one int for all names or one per name (orders 1 and 2 may be
        mixed in one call)."""
        orders = [order] * len(names) if isinstance(order, int) else list(order)
        self.raw.setRealInputDerivatives(self._reals(names), orders, [float(v) for v in values])

    def output_derivatives(self, names, order):
        """fmi2GetRealOutputDerivatives (Co-Simulation): the order-th time
        derivatives of the named Real outputs at the current communication
        point, as a list; order as in set_input_derivatives (a name may
        appear twice, once per order)."""
        orders = [order] * len(names) if isinstance(order, int) else list(order)
        return list(self.raw.getRealOutputDerivatives(self._reals(names), orders))

    def directional_derivative(self, unknowns, knowns, seed, declared_only=True):
        """fmi2GetDirectionalDerivative: sum over j of d unknown_i / d known_j
        times seed_j, for Real variables by name, as a list. Refused here,
        before any C call, unless the model description declares
        providesDirectionalDerivative for this interface (declared_only=False
        makes the call anyway: to see how the FMU refuses it)."""
        kind = self.owner.md.modelExchange if self.is_me else self.owner.md.coSimulation
        if declared_only and not kind.providesDirectionalDerivative:
            raise NotImplementedError(
                f"{self.owner.md.modelName} does not provide directional derivatives")
        return list(self.raw.getDirectionalDerivative(
            self._reals(unknowns), self._reals(knowns), [float(v) for v in seed]))

    def real_status(self, kind=fmi2LastSuccessfulTime):
        """fmi2GetRealStatus (Co-Simulation), by default of
        fmi2LastSuccessfulTime: where a discarded doStep stopped."""
        return self.raw.getRealStatus(kind)

    # FMU states: an fmi2FMUstate handle of fmpy, to be freed by free_state.

    def save_state(self):
        """fmi2GetFMUstate: a new handle holding the instance's state now."""
        return self.raw.getFMUstate()

    def restore_state(self, state, t):
        """fmi2SetFMUstate; self.t becomes t, the time the state was saved at."""
        self.raw.setFMUstate(state)
        self.t = t

    def free_state(self, state):
        self.raw.freeFMUstate(state)

    def serialize(self, state):
        """The bytes of fmi2SerializeFMUstate of a handle of save_state."""
        return self.raw.serializeFMUstate(state)

    def deserialize(self, blob, t):
        """fmi2DeSerializeFMUstate of bytes of serialize (from any instance
        of the FMU), set into this instance (fmi2SetFMUstate) and freed."""
        state = self.raw.deSerializeFMUstate(blob)
        try:
            self.restore_state(state, t)
        finally:
            self.free_state(state)

    # Model Exchange, for a solver loop of the caller's own: the vectors are
    # in the order of FMU.state_names.

    def set_time(self, t):
        """fmi2SetTime; self.t follows."""
        self.raw.setTime(t)
        self.t = t

    def states(self):
        """The continuous states (fmi2GetContinuousStates), a new numpy array."""
        self.raw.getContinuousStates(self._x, len(self._x))
        return self._xv.copy()

    def set_states(self, x):
        """fmi2SetContinuousStates from any sequence of len(state_names) numbers."""
        self._xv[:] = x
        self.raw.setContinuousStates(self._x, len(self._x))

    def nominals(self):
        """The nominal values of the continuous states
        (fmi2GetNominalsOfContinuousStates), a new numpy array."""
        x = (fmi2Real * len(self._x))()
        self.raw.getNominalsOfContinuousStates(x, len(x))
        return np.array(x[:], dtype=float)

    def derivatives(self):
        """The state derivatives at the time, states and inputs set
        (fmi2GetDerivatives), a new numpy array."""
        self.raw.getDerivatives(self._dx, len(self._dx))
        return self._dxv.copy()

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

    def free(self, terminate=True):
        """terminate and freeInstance (fmpy also unloads the library then, so
        an instance is used for one run only); terminate=False frees only,
        for an instance that an error left in no state to terminate, or
        one never initialised."""
        try:
            if terminate:
                self.raw.terminate()
        finally:
            self.raw.freeInstance()
            _release_callbacks(self._log_key)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
