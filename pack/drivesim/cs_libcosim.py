"""The drive in libcosim, loaded from its OSP system-structure file or from
the SSP archive (ssp.py, the same system): libcosim's fixed-step Jacobi
master does the coupling; this module only
sets the commands (an override manipulator) and reads values (a last-value
observer) between steps, with the interface of cs_fmpy.FmpyDrive.

libcosim 0.11's fixed-step algorithm hands every slave's doStep to a pool
of hardware_concurrency() - 1 worker threads (one on a 2-core machine) and
waits for them, each communication step; its C API (and so libcosimpy
0.0.6) has no way to set that number. Where the CPU the worker runs on is
idle, waking it costs more than the envelope drive's step itself: one_cpu()
puts the calling thread, and with it the worker libcosim creates with the
execution, on one CPU (as `taskset -c 0` does for a whole process)."""
import contextlib
import os
import tempfile

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver

from . import osp, ssp
from .energy import WITHHOLD, withhold
from .system import COMMANDS, split, start_values


@contextlib.contextmanager
def one_cpu(cpu=None):
    """Within: the calling thread runs on one CPU (default: the lowest it
    may use now), and so does every thread it starts, such as libcosim's
    worker (made with the CosimExecution: make and run the execution
    within). A deployment choice for the user's process; restored after."""
    if not hasattr(os, "sched_setaffinity"):
        yield  # not on this OS: unpinned
        return
    before = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(before) if cpu is None else cpu})
    try:
        yield
    finally:
        os.sched_setaffinity(0, before)


# the envelope's correction at most half the force it corrects (energy.withhold)
ENV_CAP = 0.5


class CosimDrive:
    """set by command(), step(), get('fmu.var'); step None = the file's base step.

    feedback (needs the observer; default off): the port's energy is kept
    consistent as in cs_fmpy.FmpyDrive(ledger=True, feedback=True), with
    libcosim still stepping and connecting both FMUs: before each step the
    mismatch so far (the stator's work on the contact, E_contact −
    E_contact_envelope, minus the contact's E_n + E_t: all integrals from
    initialisation, read through the observer) is withheld over that step
    by overriding the stator's velocity-proportional force inputs with the
    contact's observed outputs plus energy.withhold's correction. Jacobi:
    the connected value the stator would take is the contact's output at
    the last communication point, the observer's value; the override
    replaces it for the next step and is renewed every step (measured: the
    same run as FmpyDrive(order="jacobi", ledger=True, feedback=True) to
    1e-15 without the cap, test_drive). The envelope's correction is capped
    at ENV_CAP of the force: the rest stays in the mismatch for later steps."""

    def __init__(self, form, step=None, waveform=1, observe=True, log_level="ERROR",
                 feedback=False, archive=None, **commands):
        if feedback and not observe:
            raise ValueError("feedback reads the FMUs' integrals through the observer")
        log_output_level(getattr(CosimLogLevel, log_level))
        self.form, self.t, self.feedback, self.mismatch = form, 0.0, feedback, 0.0
        self._f_s = commands.get("f_s")  # the stator's f_s as last commanded
        self.h = step or osp.BASE_STEP[form]
        self.ex = self._execution(form, step, archive)
        self.index = {s.name.decode(): s.index for s in self.ex.slave_infos()}
        self.vars = {n: {v.name.decode(): (v.reference, CosimVariableType(v.type))
                         for v in self.ex.slave_variables(i)} for n, i in self.index.items()}
        self.man = CosimManipulator.create_override()
        self.ex.add_manipulator(self.man)
        self.obs = CosimObserver.create_last_value() if observe else None
        if self.obs is not None:
            self.ex.add_observer(self.obs)
        if waveform != start_values(form)["stator"].get("waveform", 1):
            self._initial("stator", "waveform", waveform)
        for cmd, value in commands.items():
            for full in COMMANDS[cmd]:
                self._initial(*split(full), value)

    def _execution(self, form, step, archive):
        """From the OSP file (archive None), else from the SSP archive at that
        path: libcosim opens an .ssp's SystemStructure.ssd (formulation env)
        itself; Instantaneous.ssd it takes from the unpacked archive. The
        .ssd's annotated base step is osp.BASE_STEP; another step is libcosim's
        fixed step of the execution."""
        if archive is None:
            path = osp.osp_file(form) if step is None else self._temp_file(form, step)
            return CosimExecution.from_osp_config_file(str(path))
        path = str(archive)
        if ssp.SSD_FILE[form] != "SystemStructure.ssd":
            self._tmp = tempfile.TemporaryDirectory()
            path = ssp.extract(archive, form, self._tmp.name)
        return CosimExecution.from_ssp_file(path, step_size=None if step is None else round(step * 1e9))

    def _temp_file(self, form, step):
        self._tmp = tempfile.TemporaryDirectory()
        return osp.write(form, step, self._tmp.name)

    def _initial(self, inst, var, value):
        vr, typ = self.vars[inst][var]
        if typ == CosimVariableType.INTEGER:
            self.ex.integer_initial_value(self.index[inst], vr, int(value))
        else:
            self.ex.real_initial_value(self.index[inst], vr, float(value))

    def command(self, **commands):
        """Override inputs from the next step on (V_dc, f_s, phase_shift, F_N, M_L)."""
        for cmd, value in commands.items():
            for full in COMMANDS[cmd]:
                inst, var = split(full)
                self.man.slave_real_values(self.index[inst], [self.vars[inst][var][0]], [float(value)])
        if "f_s" in commands:
            self._f_s = float(commands["f_s"])

    def step(self, n=1):
        if self.feedback:
            for _ in range(n):
                self._withhold()
                self._step(1)
        else:
            self._step(n)

    def _step(self, n):
        if not self.ex.step(n):
            raise RuntimeError(f"libcosim step failed at t = {self.t}")
        self.t += n * self.h

    def _withhold(self):
        """Overrides the stator's force inputs for the next step: the
        contact's outputs at the last point, corrected to withhold the
        port's mismatch so far (the observer has values after the first
        step; before it the mismatch is 0, the connections act alone)."""
        if self.t == 0.0:
            return
        names, vel = WITHHOLD[self.form]
        e = self.get(["stator.E_contact", "stator.E_contact_envelope", "contact.E_n", "contact.E_t"])
        self.mismatch = e[0] - e[1] - e[2] - e[3]
        f_s = self._f_s if self._f_s is not None else self.get(["stator.f_s"])[0]
        f = withhold(self.form, self.h, self.mismatch, self.get([f"contact.{n}" for n in names]),
                     self.get([f"stator.{v}" for v in vel]), f_s, env_cap=ENV_CAP)
        refs = [self.vars["stator"][n][0] for n in names]
        self.man.slave_real_values(self.index["stator"], refs, f)

    def get(self, names):
        out = []
        for full in names:
            inst, var = split(full)
            out.append(self.obs.last_real_values(self.index[inst], [self.vars[inst][var][0]])[0])
        return out

    def free(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()
