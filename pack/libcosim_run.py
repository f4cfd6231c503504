"""Run USMContact (or any FMI 2.0 Co-Simulation FMU) in libcosim, the OSP
co-simulation engine, through its Python binding libcosimpy.

    import math
    from libcosim_run import System

    s = System(step=1e-3)                            # communication step in s
    s.add("target/fmu/USMContact.fmu", "a", contact_mode=2, phi_m=-math.pi / 3, M_L=0.5)
    s.add("target/fmu/USMContact.fmu", "b", contact_mode=2, phi_m=-math.pi / 3)
    s.connect("a.M_R", "b.M_L")                      # output -> input, by "instance.variable"
    r = s.run(0.1, ["a.omega_R", "b.omega_R"])       # dict of numpy arrays, with "time"

Start values are given by variable name; their type (Real, Integer, Boolean)
comes from the FMU, so `contact_mode=2` becomes an fmi2SetInteger call.
libcosim applies them between fmi2EnterInitializationMode and
fmi2ExitInitializationMode, on the first step.  It instantiates every FMU with
loggingOn = true and forwards the FMU's messages to its own log, which
prints to the console at the level set by `log_level` (the default shows
warnings and errors only).

libcosim offers Co-Simulation only (no Model Exchange), with a fixed
communication step; connected inputs take the outputs of the previous
communication point (inputs held over a step).

A start value that the FMU refuses (fmi2SetXxx returns fmi2Error, e.g.
contact_mode = 3) makes libcosim 0.11 (libcosimpy 0.0.6) abort the whole
process from its worker thread ("terminate called after throwing an instance
of 'cosim::error'"), after printing the FMU's message.  So `add` checks each
start value against min/max of the FMU's modelDescription.xml first and
raises ValueError; `check_bounds=False` hands any value to the FMU unchecked.
"""
import math
import time
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy._internal import get_last_error_message

NS = 1_000_000_000  # libcosim's clock: integer nanoseconds


class CosimError(RuntimeError):
    """A libcosim call failed; the message carries libcosim's last error."""


def _ns(seconds):
    n = round(seconds * NS)
    if n <= 0 or not math.isclose(n, seconds * NS, rel_tol=1e-9, abs_tol=0.5):
        raise ValueError(f"{seconds} s is not a positive whole number of nanoseconds")
    return n


def bounds(fmu_path):
    """{variable name: (min or None, max or None)} from the FMU's modelDescription.xml."""
    with zipfile.ZipFile(fmu_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out = {}
    for sv in root.iter("ScalarVariable"):
        typ = next(iter(sv))
        lo, hi = typ.get("min"), typ.get("max")
        out[sv.get("name")] = (None if lo is None else float(lo), None if hi is None else float(hi))
    return out


def _check(ok, what):
    if not ok:
        raise CosimError(f"{what}: {get_last_error_message()}")


class System:
    """One libcosim execution: slaves, start values, connections, stepping."""

    def __init__(self, step, log_level="WARNING", observe=True):
        log_output_level(getattr(CosimLogLevel, log_level))
        self.step_ns = _ns(step)
        self.step = self.step_ns / NS
        self.ex = CosimExecution.from_step_size(step_size=self.step_ns)
        self.index = {}  # instance name -> slave index
        self.vars = {}  # instance name -> {variable name: (value reference, CosimVariableType)}
        self._slaves = []  # keep the local-slave handles alive with the execution
        # The last-value observer reads every variable of every slave after each
        # step; a benchmark of the bare co-simulation goes without it.
        self.observer = None
        if observe:
            self.observer = CosimObserver.create_last_value()
            self.ex.add_observer(self.observer)
        self.steps_done = 0

    def add(self, fmu_path, name, check_bounds=True, **start):
        """Adds an instance of the FMU named `name`; keyword arguments are start values."""
        if check_bounds:
            lim = bounds(fmu_path)
            for var, value in start.items():
                lo, hi = lim.get(var, (None, None))
                if (lo is not None and value < lo) or (hi is not None and value > hi):
                    raise ValueError(f"{name}.{var} = {value!r} is outside its range "
                                     f"[{lo}, {hi}] in modelDescription.xml")
        slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name=name)
        i = self.ex.add_local_slave(slave)
        _check(i >= 0, f"adding {fmu_path} as {name}")
        self._slaves.append(slave)
        self.index[name] = i
        self.vars[name] = {v.name.decode(): (v.reference, CosimVariableType(v.type))
                           for v in self.ex.slave_variables(i)}
        for var, value in start.items():
            self.set_start(name, var, value)
        return i

    def _lookup(self, name, var):
        try:
            return self.vars[name][var]
        except KeyError:
            known = ", ".join(sorted(self.vars.get(name, {})))
            raise KeyError(f"{name}.{var}: no such variable in libcosim's view of {name} "
                           f"(it has: {known})") from None

    def set_start(self, name, var, value):
        """Start (initial) value of one variable, set by libcosim during initialisation."""
        vr, typ = self._lookup(name, var)
        i = self.index[name]
        if typ == CosimVariableType.REAL:
            ok = self.ex.real_initial_value(i, vr, float(value))
        elif typ == CosimVariableType.INTEGER:
            if int(value) != value:
                raise ValueError(f"{name}.{var} is an Integer, not {value!r}")
            ok = self.ex.integer_initial_value(i, vr, int(value))
        elif typ == CosimVariableType.BOOLEAN:
            ok = self.ex.boolean_initial_value(i, vr, bool(value))
        else:
            ok = self.ex.string_initial_value(i, vr, str(value))
        _check(ok, f"start value {name}.{var} = {value!r}")

    def connect(self, output, input_):
        """Connects "a.var" (an output) to "b.var" (an input) of the same type."""
        (a, va), (b, vb) = output.split(".", 1), input_.split(".", 1)
        (vr_a, ta), (vr_b, tb) = self._lookup(a, va), self._lookup(b, vb)
        if ta != tb:
            raise TypeError(f"{output} is {ta.name}, {input_} is {tb.name}")
        connect = {CosimVariableType.REAL: self.ex.connect_real_variables,
                   CosimVariableType.INTEGER: self.ex.connect_integer_variables,
                   CosimVariableType.BOOLEAN: self.ex.connect_boolean_variables,
                   CosimVariableType.STRING: self.ex.connect_string_variables}[ta]
        _check(connect(self.index[a], vr_a, self.index[b], vr_b) == 0,
               f"connecting {output} -> {input_}")

    def advance(self, n=1):
        """n communication steps in one libcosim call (the first one initialises)."""
        _check(self.ex.step(n), f"steps {self.steps_done + 1}..{self.steps_done + n}")
        self.steps_done += n

    def values(self, names):
        """Last values of "instance.variable" names (Real, Integer or Boolean)."""
        if self.observer is None:
            raise CosimError("values() needs System(..., observe=True)")
        out = []
        for full in names:
            name, var = full.split(".", 1)
            vr, typ = self._lookup(name, var)
            get = {CosimVariableType.REAL: self.observer.last_real_values,
                   CosimVariableType.INTEGER: self.observer.last_integer_values,
                   CosimVariableType.BOOLEAN: self.observer.last_boolean_values}[typ]
            out.append(get(self.index[name], [vr])[0])
        return out

    def run(self, stop, observe):
        """Steps until `stop` (s, a whole number of steps from now) and returns the
        observed variables at every communication point after the first step, as
        {"time": array, "a.var": array, ...}."""
        n = round(stop / self.step) - self.steps_done
        if n < 1 or not math.isclose((n + self.steps_done) * self.step, stop, rel_tol=1e-9):
            raise ValueError(f"stop = {stop} s is not a later multiple of the step {self.step} s")
        rows = []
        for _ in range(n):
            self.advance(1)
            rows.append(self.values(observe))
        cols = np.array(rows, dtype=float).T
        out = {"time": (np.arange(self.steps_done - n, self.steps_done) + 1) * self.step}
        out.update(zip(observe, cols))
        return out

    def status(self):
        """libcosim's execution status (current_time in ns, real_time_factor, ...)."""
        return self.ex.status()


def time_steps(fmu_path, step, instances, stop, repeats, log_level="FATAL", **start):
    """Wall time of `stop` simulated seconds in libcosim, without observers:
    `instances` copies of the FMU with the same start values, each one's M_R
    connected to the next one's M_L (a chain, so data moves every step).
    The first step (initialisation) is not timed; the rest run in one
    libcosim call.  Returns {"walls": [s, ...], "steps": n}."""
    n = round(stop / step)
    walls = []
    for _ in range(repeats):
        s = System(step, log_level=log_level, observe=False)
        names = [f"usm{k}" for k in range(instances)]
        for name in names:
            s.add(fmu_path, name, **start)
        for a, b in zip(names, names[1:]):
            s.connect(f"{a}.M_R", f"{b}.M_L")
        s.advance(1)
        t0 = time.perf_counter()
        s.advance(n)
        walls.append(time.perf_counter() - t0)
    return {"walls": walls, "steps": n}
