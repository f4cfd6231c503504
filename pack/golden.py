#!/usr/bin/env python3
"""Golden records: what an FMU computes and answers, bit for bit, over a fixed
set of runs -- the proof that a change which must not move results (a
restructuring, such as thinning the model layers onto the shell) did not.

    .venv/bin/python pack/golden.py --check [FMU ...]  # against tests/golden/ (default:
                                                       # target/fmu/*.fmu); exit 1 if moved
    .venv/bin/python pack/golden.py FMU OUT [--messages MSG]
    .venv/bin/python pack/golden.py --baseline [MODEL ...]  # rewrite tests/golden/ from
                                                            # target/fmu/ (every model or those named)
    .venv/bin/python pack/golden.py --common [OLD [NEW]]  # the values of OLD's names unchanged?

--check prints, per case, the first record that differs from the committed
baseline (and which values moved, by name). The second form writes the
records of one FMU (USMContact.fmu, USMStator.fmu or USMDrive.fmu, or any build of them)
to OUT, and the log messages of its refused calls to MSG; `cmp` or `diff`
two such files to compare two builds.
--common compares records by variable name where they name their values
(vars, restored, deserialized: a new variable adds a name to each), and
line for line elsewhere: it shows that a change which only adds variables
moved none of the old values (OLD: a records file, default the committed
baseline of each FMU; NEW: a records file or an FMU, default
target/fmu/<model>.fmu). It prints the names and the cases added (a new
parameter's error paths) and every old record whose common values differ
or that is gone; exit 1 if any.
tests/python/test_golden.py compares the FMUs under test with the committed
baseline tests/golden/<model>.txt.gz on every pytest run.

Regenerating the baseline -- only when a change of results is deliberate:
build the FMUs (pack/build), run `.venv/bin/python pack/golden.py --baseline`
(it writes tests/golden/<model>.txt.gz with the commit, platform and rustc
it ran on in its header lines, and tests/golden/<model>.messages.txt), run
`git diff --stat tests/golden` and the test, and commit the new records with
the change that moved them, in a commit whose message says which records
moved and why. Messages alone may be reworded (docs/reliability.md): their file is
informational and no test compares it.

A record is one line: FMU, interface (cs, me), case, step, what, values.
The first records (interface -, case `names`) name the values of the others.
`what` names the values: `vars` (every variable of the model description
-- outputs, locals, states and their derivatives, inputs, parameters, time --
by name, sorted), `der1`/`der2`/...
(fmi2GetRealOutputDerivatives of every Real output; the order one above
maxOutputDerivativeOrder, which the standard answers with 0, too), `dd:NAME`
(fmi2GetDirectionalDerivative of every Outputs and Derivatives unknown of
the ModelStructure for the seed 1 on the known NAME, every known in turn),
`restored` and `deserialized` (vars after fmi2SetFMUstate back to a saved
point, and after deserialising it into a fresh instance; restored must
equal `vars` at the same step, test_golden.py checks it; see there for
deserialized), `status CALL` (the status an FMI call returned:
0 ok, 1 warning, 2 discard, 3 error, 4 fatal, -1 instantiate gave NULL) and
`event`, `last_successful_time`. Reals are written with float.hex(),
Integers and Booleans as integers. Nothing timed, no paths, no addresses.

What the runs cover, per FMU (CASES, INPUT_DERIVATIVES, INPUTS, DISCARD):
- the variables (and directional derivatives) in Initialization Mode and
  right after it, for every case in both interfaces;
- Co-Simulation steps and a hand-made explicit-Euler Model Exchange loop
  (the importer's solver adds nothing of its own; time events handled at
  their instants) for every case (USMContact: ideal and non-ideal wave,
  resolved and period-averaged, unequal amplitudes, modal inputs;
  USMStator: each formulation and waveform, with and without modal forces);
- output derivatives after every Co-Simulation step, directional
  derivatives at a few steps in both interfaces (an FMU that provides none:
  its refusal, among the error paths);
- an FMU state saved mid-run, restored and serialised into a fresh instance;
- steps with input derivatives of orders 1 and 2, set once or at every step;
- inputs changed before every step in both interfaces (INPUTS), with input
  derivatives that a later fmi2SetReal of the same input resets;
- a discarded step (USMContact's work budget, USMStator's switching
  budget): its status, fmi2LastSuccessfulTime, the variables where it
  stopped, the retry from a saved state, and a step after a discard;
- the error paths (pack/golden_errors.py): the status of each refused call
  and of the calls after it, in a fresh instance each.
"""
import gzip
import math
import os
import platform
import subprocess
import sys
from contextlib import contextmanager

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fmus import FMU, status_of  # noqa: E402
from golden_errors import error_paths  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GOLDEN_DIR = os.path.join(ROOT, "tests", "golden")
INSTANCE = "golden"
# the case of the records that name the values of the others (first_differences)
NAMES_CASE = "names"


# USMDrive's envelope states after the rigid start-up's 30 ms (the carrier phase left at 0)
_DRIVE_RUNNING = dict(
    env_q1_s=1.6993327767191603e-06, env_q1_c=-1.0144856354707494e-06,
    env_w1_s=-9.802911218037814e-07, env_w1_c=3.446548419441715e-08,
    env_q2_s=-1.0144856354707505e-06, env_q2_c=-1.6993327767191596e-06,
    env_w2_s=3.446548419441691e-08, env_w2_c=9.802911218037816e-07,
    w_R=-5.628665870995935e-07, w_R_dot=2.6208104288372545e-15, omega_R=4.495620910386942)


class Case:
    """A run: start values, Co-Simulation step h_cs (n_cs steps), Model
    Exchange Euler step h_me (n_me steps)."""

    def __init__(self, start, h_cs, h_me, n_cs=30, n_me=50):
        self.start, self.h_cs, self.h_me, self.n_cs, self.n_me = start, h_cs, h_me, n_cs, n_me


def _stator_cases():
    forces = dict(F_d1=-4.0, F_d2=2.5, F_d1_sin=-30.0, F_d1_cos=-6.0, F_d2_sin=-25.0,
                  F_d2_cos=-5.0)
    cases = {}
    for form, fname, h_cs, h_me, n_me in ((1, "inst", 2e-6, 1e-7, 150),
                                          (2, "env", 1e-4, 2e-6, 50)):
        for wave, wname in ((1, "square"), (2, "fundamental")):
            start = dict(formulation=form, waveform=wave)
            cases[f"{fname}_{wname}"] = Case(start, h_cs, h_me, n_me=n_me)
            cases[f"{fname}_{wname}_forces"] = Case(dict(start, **forces), h_cs, h_me, n_me=n_me)
    return cases


CASES = {
    "USMContact": {
        "ideal": Case(dict(phi_m=-math.pi / 2, M_L=0.5), 1e-3, 2e-6),
        "nonideal": Case(dict(phi_m=-math.pi / 3, M_L=0.5), 1e-4, 2e-6),
        "avg": Case(dict(phi_m=-math.pi / 3, M_L=0.5, contact_mode=2), 1e-3, 2e-6),
        "avg_unequal": Case(dict(phi_m=-1.2, w2_hat=0.6e-6, M_L=0.2, contact_mode=2), 1e-3, 2e-6),
        "modal": Case(dict(excitation=2, w1=0.5e-6, w2=0.3e-6, w1_dot=0.1, w2_dot=-0.2, M_L=0.1),
                      1e-3, 2e-6),
        # contact_law = 2, averaged: the ideal wave (closed form in the wave frame) and a
        # non-ideal one (passages); its instantaneous mode refuses the directional
        # derivatives along phi_m, w1_hat, w2_hat that these records take
        "compliant_ideal": Case(dict(phi_m=-math.pi / 2, M_L=0.5, contact_mode=2, contact_law=2,
                                     cT_k=8.95e6), 1e-3, 2e-6),
        "compliant_avg": Case(dict(phi_m=-1.2, w2_hat=0.6e-6, M_L=0.2, contact_mode=2,
                                   contact_law=2, cT_k=0.1 * 8.95e6), 1e-3, 2e-6),
    },
    "USMStator": _stator_cases(),
    # the rated start-up (phase_shift -90 deg, M_L 0.5 N m) in each formulation; the
    # compliant law (contact_law = 2, envelope only) from the rigid envelope start-up's
    # state at 30 ms (Co-Simulation at 1 ms): it has no answer at rest (w_hat = 0)
    "USMDrive": {
        "env": Case(dict(phase_shift=-math.pi / 2, M_L=0.5), 1e-3, 2e-6, n_cs=20),
        "inst_square": Case(dict(formulation=1, phase_shift=-math.pi / 2, M_L=0.5), 2e-6, 1e-8,
                            n_cs=20, n_me=100),
        "inst_fundamental": Case(dict(formulation=1, waveform=2, phase_shift=-math.pi / 2),
                                 2e-6, 1e-8, n_cs=20, n_me=100),
        "env_compliant": Case(dict(phase_shift=-math.pi / 2, M_L=0.5, contact_law=2,
                                   equilibrium_start=False, **_DRIVE_RUNNING), 1e-3, 2e-6,
                              n_cs=20),
    },
}

# Co-Simulation with input derivatives: (start, h, steps, set at every step
# (else once, at the start), [(input, order, value)]); a refusal is recorded
# and ends the case.
INPUT_DERIVATIVES = {
    "USMContact": {
        "avg_once": (dict(phi_m=-math.pi / 3, M_L=0.5, contact_mode=2), 1e-3, 15, False,
                     [("M_L", 1, 40.0), ("F_N", 2, -2e5), ("f_s", 1, 2e6), ("w2_hat", 1, 1e-4)]),
        "ideal_every": (dict(phi_m=-math.pi / 2, M_L=0.2), 1e-3, 15, True,
                        [("M_L", 1, 30.0), ("M_L", 2, -1e3), ("F_N", 1, 5e3)]),
        "modal_every": (dict(excitation=2, w1=0.5e-6, w2=0.3e-6, w1_dot=0.1, w2_dot=-0.2),
                        1e-4, 15, True, [("w1", 1, 1e-3), ("w2", 2, -5.0), ("w1_dot", 1, 10.0)]),
    },
    "USMStator": {
        "inst_order1": (dict(formulation=1), 2e-6, 5, False, [("V_dc", 1, 100.0)]),
        "env_order2": (dict(formulation=2), 1e-4, 5, False, [("f_s", 2, 1e6)]),
    },
    # canInterpolateInputs = false: the refusal
    "USMDrive": {
        "refused": (dict(), 1e-3, 2, False, [("V_dc", 1, 100.0)]),
    },
}

# Inputs set before every step (CS) or Euler step (ME): (start, h_cs, h_me,
# steps, values(k) -> {input: value}, CS input derivatives set once before
# the first step: a later fmi2SetReal of the same input resets them).
INPUTS = {
    "USMContact": {
        "ramp_resolved": (dict(phi_m=-math.pi / 3), 1e-4, 2e-6, 15, lambda k: dict(
            M_L=0.02 * k, F_N=400.0 - 5.0 * k, f_s=45e3 + 200.0 * k), []),
        "ramp_avg": (dict(phi_m=-1.2, contact_mode=2), 1e-3, 2e-6, 15, lambda k: dict(
            M_L=0.03 * k, w1_hat=0.98e-6 - 1e-8 * k, phi_m=-1.2 + 0.01 * k),
            [("M_L", 1, 30.0), ("F_N", 1, 1e4)]),
        "modal_driven": (dict(excitation=2), 1e-4, 2e-6, 15, lambda k: dict(
            w1=0.5e-6 * math.sin(0.7 * k), w2=0.5e-6 * math.cos(0.7 * k),
            w1_dot=0.2 * math.cos(0.7 * k), w2_dot=-0.2 * math.sin(0.7 * k)), []),
    },
    "USMStator": {
        "inst_driven": (dict(formulation=1, waveform=1), 2e-6, 1e-7, 15, lambda k: dict(
            V_dc=65.3 + k, f_s=45e3 + 100.0 * k, phase_shift=1.57 - 0.01 * k, F_d1=-1.0 * k,
            F_d2=0.5 * k), []),
        "env_driven": (dict(formulation=2), 1e-4, 2e-6, 15, lambda k: dict(
            V_dc=65.3 + k, f_s=45e3 + 100.0 * k, F_d1_sin=-1.0 * k, F_d1_cos=-0.2 * k,
            F_d2_sin=-1.0 * k, F_d2_cos=0.1 * k), []),
    },
    "USMDrive": {
        "env_driven": (dict(phase_shift=-math.pi / 2), 1e-3, 2e-6, 10, lambda k: dict(
            V_dc=65.3 + k, f_s=45e3 + 100.0 * k, F_N=400.0 - 5.0 * k, M_L=0.05 * k), []),
    },
}

# A discarded step: (start, short step, the long step that is discarded)
DISCARD = {
    "USMContact": (dict(phi_m=-math.pi / 3, M_L=0.5), 1e-4, 1.0),
    "USMStator": (dict(formulation=1, waveform=1), 2e-6, 1.0),
    "USMDrive": (dict(formulation=1, phase_shift=-math.pi / 2), 1e-5, 1.0),
}


def _hex(v):
    if isinstance(v, bool):
        return str(int(v))
    if isinstance(v, int):
        return str(v)
    return float(v).hex()


class Recorder:
    """The records (and the log messages) of one FMU, as lines."""

    def __init__(self, model_name):
        self.model = model_name
        self.lines, self.messages = [], []

    def add(self, iface, case, step, what, values):
        self.lines.append(" ".join([self.model, iface, case, str(step), what]
                                   + [_hex(v) for v in values]))

    def status(self, iface, case, step, call, status):
        self.add(iface, case, step, f"status {call}", [int(status)])

    def log(self, iface, case, messages):
        """The messages of one run, then forgets them (the list is the
        instance's, so it is emptied in place)."""
        for status, category, text in messages:
            self.messages.append(f"{self.model} {iface} {case} {status} {category} {text}")
        del messages[:]


@contextmanager
def running(rec, iface, case, me=False, **kw):
    """An initialised instance (fmu.slave or fmu.model with kw) whose log
    messages go to rec; terminated if it can be and freed at the end, also
    when a call on it was refused."""
    fmu = kw.pop("fmu")
    msgs = []
    inst = (fmu.model if me else fmu.slave)(instance_name=INSTANCE, messages=msgs, **kw)
    try:
        yield inst
    finally:
        status_of(inst.raw.terminate)
        inst.free(terminate=False)
        rec.log(iface, case, msgs)


# ---- what a record reads ------------------------------------------------------

def variable_names(fmu):
    return sorted(v.name for v in fmu.md.modelVariables)


def real_outputs(fmu):
    return sorted(v.name for v in fmu.md.modelVariables
                  if v.causality == "output" and v.type == "Real")


def max_output_order(fmu):
    cs = fmu.md.coSimulation
    return int(cs.maxOutputDerivativeOrder or 0) if cs is not None else 0


def provides_dd(fmu, me):
    kind = fmu.md.modelExchange if me else fmu.md.coSimulation
    return bool(kind.providesDirectionalDerivative)


def structure(fmu):
    """(unknowns, knowns) of fmi2GetDirectionalDerivative from the
    ModelStructure: the Outputs and Derivatives unknowns in their order there,
    the union of their dependencies by name, sorted."""
    listed = list(fmu.md.outputs) + list(fmu.md.derivatives)
    unknowns = [u.variable.name for u in listed]
    knowns = sorted({d.name for u in listed for d in (u.dependencies or [])})
    return unknowns, knowns


def record_vars(rec, inst, iface, case, step, what="vars"):
    names = variable_names(inst.owner)
    rec.add(iface, case, step, what, inst.get(*names))


def record_output_derivatives(rec, inst, case, step):
    names = real_outputs(inst.owner)
    for order in range(1, max_output_order(inst.owner) + 2):
        status, values = status_of(inst.output_derivatives, names, order)
        if status:
            rec.status("cs", case, step, f"fmi2GetRealOutputDerivatives(order={order})", status)
        else:
            rec.add("cs", case, step, f"der{order}", values)


def record_directional_derivatives(rec, inst, iface, case, step):
    unknowns, knowns = structure(inst.owner)
    for known in knowns:
        status, values = status_of(inst.directional_derivative, unknowns, [known], [1.0])
        if status:
            rec.status(iface, case, step, f"fmi2GetDirectionalDerivative({known})", status)
        else:
            rec.add(iface, case, step, f"dd:{known}", values)


def dd_steps(n):
    return {0, n // 2, n - 1}


# ---- Co-Simulation --------------------------------------------------------------

def cs_steps(rec, inst, case, steps, h, what, dd_at=None):
    """doStep of h for each step index, recording after each; unless dd_at
    is None the output derivatives too, and the directional derivatives at
    the steps of dd_at. False if a step was refused (its status recorded)."""
    for k in steps:
        status, _ = status_of(inst.step, h)
        if status:
            rec.status("cs", case, k, "fmi2DoStep", status)
            return False
        record_vars(rec, inst, "cs", case, k, what)
        if dd_at is not None:
            record_output_derivatives(rec, inst, case, k)
            if provides_dd(inst.owner, False) and k in dd_at:
                record_directional_derivatives(rec, inst, "cs", case, k)
    return True


def tolerance(fmu):
    d = fmu.md.defaultExperiment
    return None if d is None or d.tolerance is None else float(d.tolerance)


def co_simulation(fmu, rec, name, case):
    """The run, then from a state saved a third of the way: restored in
    the same instance, and deserialised into a fresh one (default start
    values: the state must carry everything)."""
    save_at = case.n_cs // 3
    tol = tolerance(fmu)
    with running(rec, "cs", name, fmu=fmu, tolerance=tol, **case.start) as inst:
        dd_at = dd_steps(case.n_cs)
        if not cs_steps(rec, inst, name, range(save_at + 1), case.h_cs, "vars", dd_at):
            return
        t_save, state = inst.t, inst.save_state()
        blob = inst.serialize(state)
        rest = range(save_at + 1, case.n_cs)
        if not cs_steps(rec, inst, name, rest, case.h_cs, "vars", dd_at):
            return
        inst.restore_state(state, t_save)
        inst.free_state(state)
        cs_steps(rec, inst, name, rest, case.h_cs, "restored")
    with running(rec, "cs", name, fmu=fmu, tolerance=tol) as fresh:
        fresh.deserialize(blob, t_save)
        cs_steps(rec, fresh, name, rest, case.h_cs, "deserialized")


def input_derivatives(fmu, rec, name, spec):
    start, h, n, every, ders = spec
    case = f"inputder_{name}"
    names, orders, values = zip(*ders)
    with running(rec, "cs", case, fmu=fmu, tolerance=tolerance(fmu), **start) as inst:
        for k in range(n):
            if every or k == 0:
                status, _ = status_of(inst.set_input_derivatives, names, list(orders), values)
                rec.status("cs", case, k, "fmi2SetRealInputDerivatives", status)
                if status:
                    return
            if not cs_steps(rec, inst, case, [k], h, "vars"):
                return
            record_output_derivatives(rec, inst, case, k)


def _set_inputs(rec, inst, iface, case, k, values):
    """The inputs of step k; False (the status recorded) if refused."""
    status, _ = status_of(inst.set, **values)
    if status:
        rec.status(iface, case, k, "fmi2SetReal(inputs)", status)
    return not status


def driven_cs(fmu, rec, name, spec):
    start, h, _, n, values, ders = spec
    case = f"inputs_{name}"
    with running(rec, "cs", case, fmu=fmu, tolerance=tolerance(fmu), **start) as inst:
        for k in range(n):
            if not _set_inputs(rec, inst, "cs", case, k, values(k)):
                return
            if k == 0 and ders:
                names, orders, vals = zip(*ders)
                status, _ = status_of(inst.set_input_derivatives, names, list(orders), vals)
                rec.status("cs", case, k, "fmi2SetRealInputDerivatives", status)
                if status:
                    return
            if not cs_steps(rec, inst, case, [k], h, "vars"):
                return
            record_output_derivatives(rec, inst, case, k)


def driven_me(fmu, rec, name, spec):
    start, _, h, n, values, _ = spec
    case = f"inputs_{name}"
    with running(rec, "me", case, me=True, fmu=fmu, **start) as inst:
        for k in range(n):
            if not _set_inputs(rec, inst, "me", case, k, values(k)):
                return
            euler_steps(rec, inst, case, [k], h, "vars")


def record_slave_status(rec, inst, case, step):
    """fmi2GetStatus and its Integer, Boolean and String kin, of every kind
    (fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime,
    fmi2Terminated): status, and the value where it is given."""
    for getter in ("getStatus", "getIntegerStatus", "getBooleanStatus", "getStringStatus"):
        for kind in range(4):
            status, value = status_of(getattr(inst.raw, getter), kind)
            rec.status("cs", case, step, f"fmi2{getter[0].upper()}{getter[1:]}({kind})", status)
            if not status and getter != "getStringStatus":
                rec.add("cs", case, step, f"{getter}({kind})", [value])


def discarded_step(fmu, rec, spec):
    """Two short steps, the long one (discarded), where it stopped, the retry
    from the state saved before it, and a step right after a second discard."""
    start, h, h_long = spec
    case = "discard"
    with running(rec, "cs", case, fmu=fmu, tolerance=tolerance(fmu), logging_on=True,
                 **start) as inst:
        cs_steps(rec, inst, case, range(2), h, "vars")
        t_save, state = inst.t, inst.save_state()
        for attempt in (2, 3):
            status, _ = status_of(inst.raw.doStep, inst.t, h_long)
            rec.status("cs", case, attempt, f"fmi2DoStep(h={h_long})", status)
            st, last = status_of(inst.real_status)
            rec.status("cs", case, attempt, "fmi2GetRealStatus(fmi2LastSuccessfulTime)", st)
            if not st:
                rec.add("cs", case, attempt, "last_successful_time", [last])
            record_vars(rec, inst, "cs", case, attempt)
            if attempt == 2:
                record_slave_status(rec, inst, case, attempt)
                inst.restore_state(state, t_save)
                cs_steps(rec, inst, case, range(10, 13), h, "vars")
        status, _ = status_of(inst.raw.doStep, inst.t, h)
        rec.status("cs", case, 4, "fmi2DoStep(after_the_discard)", status)
        rec.status("cs", case, 4, "fmi2FreeFMUstate", status_of(inst.free_state, state)[0])


# ---- Model Exchange -------------------------------------------------------------

def euler_steps(rec, inst, case, steps, h, what, dd_at=()):
    """Explicit Euler steps of h on the FMU's own derivatives, each ended at
    the next time event if one comes first (then the event is handled and
    recorded); the states are re-read after each step, so a run restored
    from an FMU state starts from that state's states."""
    for k in steps:
        x = inst.states()
        t_event = inst.next_event_time
        event = t_event is not None and inst.t + h >= t_event
        t_next = t_event if event else inst.t + h
        x = x + (t_next - inst.t) * inst.derivatives()
        inst.set_time(t_next)
        inst.set_states(x)
        if event:
            inst.event_update()
            rec.add("me", case, k, "event", [t_next, -1.0 if inst.next_event_time is None
                                             else inst.next_event_time])
        record_vars(rec, inst, "me", case, k, what)
        if k in dd_at and provides_dd(inst.owner, True):
            record_directional_derivatives(rec, inst, "me", case, k)


def model_exchange(fmu, rec, name, case):
    save_at = case.n_me // 3
    with running(rec, "me", name, me=True, fmu=fmu, **case.start) as inst:
        dd_at = dd_steps(case.n_me)
        euler_steps(rec, inst, name, range(save_at + 1), case.h_me, "vars", dd_at)
        t_save, state, event_save = inst.t, inst.save_state(), inst.next_event_time
        blob = inst.serialize(state)
        rest = range(save_at + 1, case.n_me)
        euler_steps(rec, inst, name, rest, case.h_me, "vars", dd_at)
        inst.restore_state(state, t_save)
        inst.free_state(state)
        inst.next_event_time = event_save  # the importer's, not in the FMU state
        euler_steps(rec, inst, name, rest, case.h_me, "restored")
    with running(rec, "me", name, me=True, fmu=fmu) as fresh:
        fresh.deserialize(blob, t_save)
        fresh.next_event_time = event_save
        euler_steps(rec, fresh, name, rest, case.h_me, "deserialized")


def initialisation(fmu, rec, name, case, me):
    """The variables (and directional derivatives) in Initialization Mode
    and right after it, before any step or Euler step."""
    iface, msgs = ("me" if me else "cs"), []
    inst = fmu.instantiate(me, INSTANCE, messages=msgs)
    try:
        inst.set(**case.start)
        calls = (("fmi2SetupExperiment", lambda: inst.raw.setupExperiment(tolerance(fmu))),
                 ("fmi2EnterInitializationMode", inst.raw.enterInitializationMode))
        for step, (call, fn) in enumerate(calls):
            rec.status(iface, f"init_{name}", step, call, status_of(fn)[0])
        record_vars(rec, inst, iface, f"init_{name}", 2)
        if provides_dd(fmu, me):
            record_directional_derivatives(rec, inst, iface, f"init_{name}", 2)
        status, _ = status_of(inst.raw.exitInitializationMode)
        rec.status(iface, f"init_{name}", 3, "fmi2ExitInitializationMode", status)
        record_vars(rec, inst, iface, f"init_{name}", 3)
        if me:  # the vectors in the order of the state vector, in Event Mode
            for what, fn in (("states", inst.states), ("derivatives", inst.derivatives),
                             ("nominals", inst.nominals)):
                status, values = status_of(fn)
                rec.add(iface, f"init_{name}", 3, what, values if not status else [status])
    finally:
        status_of(inst.raw.terminate)
        inst.free(terminate=False)
        rec.log(iface, f"init_{name}", msgs)


def record_all(fmu):
    """Every record of one FMU (extracted, pack/fmus.FMU): a Recorder."""
    name = fmu.md.modelName
    rec = Recorder(name)
    unknowns, knowns = structure(fmu)
    for what, names in (("vars", variable_names(fmu)), ("der", real_outputs(fmu)),
                        ("dd", unknowns), ("dd_knowns", knowns)):
        rec.lines.append(" ".join([name, "-", NAMES_CASE, "0", what] + names))
    for case_name, case in CASES[name].items():
        for me in (False, True):
            initialisation(fmu, rec, case_name, case, me)
        co_simulation(fmu, rec, case_name, case)
        model_exchange(fmu, rec, case_name, case)
    for case_name, spec in INPUT_DERIVATIVES[name].items():
        input_derivatives(fmu, rec, case_name, spec)
    for case_name, spec in INPUTS[name].items():
        driven_cs(fmu, rec, case_name, spec)
        driven_me(fmu, rec, case_name, spec)
    discarded_step(fmu, rec, DISCARD[name])
    error_paths(fmu, rec, variable_names(fmu))
    return rec


# ---- files and comparison -------------------------------------------------------

def write_records(path, lines, header=()):
    """lines to path after the header lines, gzipped if it ends in .gz
    (deterministically: no time or name in the gzip header)."""
    text = "".join(line + "\n" for line in list(header) + list(lines))
    if path.endswith(".gz"):
        with open(path, "wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0,
                                                    filename="") as z:
            z.write(text.encode())
    else:
        with open(path, "w") as f:
            f.write(text)


def platform_tag():
    """Where records are bit-identical at most: the FMUs call the platform's
    libm (sin, exp, ...), which another C library or version may round
    differently in the last bit."""
    libc = "-".join(platform.libc_ver()) or "no-libc-version"
    return f"{sys.platform} {platform.machine()} {libc}"


def read_header(path):
    """{key: value} of the "# key: value" header lines of a records file."""
    opener = gzip.open if path.endswith(".gz") else open
    out = {}
    with opener(path, "rt") as f:
        for line in f:
            if not line.startswith("#"):
                break
            key, sep, value = line[1:].strip().partition(": ")
            if sep:
                out[key] = value
    return out


def read_records(path):
    """The records of a file of write_records, without its # header lines."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return [line.rstrip("\n") for line in f if not line.startswith("#")]


def _case_key(line):
    return tuple(line.split(" ", 3)[:3])  # FMU, interface, case


def _value_names(lines):
    """{what: names of its values} from the NAMES_CASE records: vars,
    restored and deserialized name the variables, derN the outputs, dd:*
    the unknowns."""
    named = {}
    for line in lines:
        fields = line.split(" ")
        if fields[2] == NAMES_CASE:
            named[fields[4]] = fields[5:]
    named["restored"] = named["deserialized"] = named.get("vars", [])
    return named


def _where_they_differ(exp, new, named, most=6):
    """The values of two records of one kind that differ, by name."""
    a, b = exp.split(" "), new.split(" ")
    if a[:5] != b[:5] or len(a) != len(b):
        return ""
    what = a[4]
    names = named.get("der" if what.startswith("der") else "dd" if what.startswith("dd:")
                      else what, [])
    diff = [(names[i] if i < len(names) else f"#{i}", x, y)
            for i, (x, y) in enumerate(zip(a[5:], b[5:])) if x != y]
    shown = ", ".join(f"{n}: {x} -> {y}" for n, x, y in diff[:most])
    return f"\n  {len(diff)} values differ: {shown}" + (", ..." if len(diff) > most else "")


def first_differences(expected, got):
    """Per case (FMU, interface, case): the first record that differs, as
    text (with the values that moved, by name); empty when the records are
    equal line for line."""
    by_case = {}
    for lines, side in ((expected, 0), (got, 1)):
        for line in lines:
            by_case.setdefault(_case_key(line), ([], []))[side].append(line)
    named = _value_names(expected)
    out = []
    for key, (exp, new) in by_case.items():
        if exp == new:
            continue
        i = next((j for j, (a, b) in enumerate(zip(exp, new)) if a != b), min(len(exp), len(new)))
        e, n = (exp[i] if i < len(exp) else "(none)"), (new[i] if i < len(new) else "(none)")
        out.append(f"{' '.join(key)}: record {i} of {len(exp)} expected / {len(new)} got\n"
                   f"  expected: {e[:200]}\n  got:      {n[:200]}"
                   + _where_they_differ(e, n, named))
    return out


FMU_SOURCES = ("src", "stator", "drive", "shell", "build.rs", "modelDescription.xml", "Cargo.toml",
               "Cargo.lock", "pack/build")


def source_commit():
    """The commit checked out, the last commit that changed the FMUs'
    sources, and whether they have changes not committed, for the
    baseline's header."""
    def git(*args):
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout.strip()
    head = git("rev-parse", "HEAD")
    last = git("log", "-1", "--format=%H", "--", *FMU_SOURCES)
    dirty = git("status", "--porcelain", "--", *FMU_SOURCES)
    return (f"{head} (the FMUs' sources last changed in {last})"
            + (", with uncommitted changes to them" if dirty else ""))


def baseline_paths(model):
    return (os.path.join(GOLDEN_DIR, f"{model}.txt.gz"),
            os.path.join(GOLDEN_DIR, f"{model}.messages.txt"))


def baseline(models=None):
    """tests/golden/<model>.txt.gz and .messages.txt from target/fmu/, for
    every model or those named (a new FMU's baseline leaves the others'
    files, header included, as they are)."""
    os.makedirs(GOLDEN_DIR, exist_ok=True)
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout
    header = ["# golden records of pack/golden.py (tests/python/test_golden.py compares them)",
              f"# commit: {source_commit()}",
              f"# platform: {platform_tag()}",
              f"# rustc: {rustc.strip() or 'unknown'}"]
    for model in models or CASES:
        rec = record_all(FMU.open(os.path.join(ROOT, "target", "fmu", model + ".fmu")))
        records, messages = baseline_paths(model)
        write_records(records, rec.lines, header)
        write_records(messages, rec.messages, header)
        print(f"{records}: {len(rec.lines)} records; {messages}: {len(rec.messages)} messages")


def check(paths):
    """The FMUs at paths (default target/fmu/) against the baseline: prints
    the first differing record per case; 1 if any differs."""
    paths = paths or [os.path.join(ROOT, "target", "fmu", m + ".fmu") for m in CASES]
    failed = 0
    for path in paths:
        fmu = FMU.open(path)
        expected = read_records(baseline_paths(fmu.md.modelName)[0])
        diffs = first_differences(expected, record_all(fmu).lines)
        print(f"{path}: {len(expected)} records, "
              + (f"{len(diffs)} case(s) differ" if diffs else "all equal to the baseline"))
        print("\n".join(diffs))
        failed |= bool(diffs)
    return int(failed)


def _by_name(line, names):
    """{name: value} of a name-bearing record (vars, restored, deserialized)."""
    fields = line.split(" ")
    return dict(zip(names, fields[5:]))


def _compare_line(a, b, var_old, var_new, common_names):
    """None if record b of the new run keeps record a's values (by name for
    vars, restored and deserialized, whole otherwise), else what moved."""
    fa, fb = a.split(" "), b.split(" ")
    if fa[4:5] and fa[4] in ("vars", "restored", "deserialized") and fa[:5] == fb[:5]:
        va, vb = _by_name(a, var_old), _by_name(b, var_new)
        diff = [n for n in common_names if va.get(n) != vb.get(n)]
        return f"{' '.join(fa[:5])}: {', '.join(diff[:6])}" if diff else None
    return None if a == b else f"expected: {a[:160]}\n  got:      {b[:160]}"


def common_differences(old, new):
    """(names added, cases added, what moved): the records of `old` against
    those of `new`, case by case; by variable name on the names both have
    where a record names its values by the variables, line for line
    otherwise. A case only in `new` (the error paths of a new parameter)
    is added; one only in `old` has moved."""
    var_old = _value_names(old).get("vars", [])
    var_new = _value_names(new).get("vars", [])
    common_names = [n for n in var_old if n in set(var_new)]
    cases_old, cases_new = {}, {}
    for lines, cases in ((old, cases_old), (new, cases_new)):
        for line in lines:
            if line.split(" ")[2] == NAMES_CASE and line.split(" ")[4] == "vars":
                continue
            cases.setdefault(_case_key(line), []).append(line)
    moved = []
    for key, exp in cases_old.items():
        got = cases_new.get(key)
        if got is None or len(got) != len(exp):
            moved.append(f"{' '.join(key)}: {len(exp)} records before, "
                         f"{len(got or [])} now")
            continue
        moved.extend(m for a, b in zip(exp, got)
                     if (m := _compare_line(a, b, var_old, var_new, common_names)))
    added = [n for n in var_new if n not in set(var_old)]
    if [n for n in var_old if n not in set(var_new)]:
        moved.append("names removed: " + " ".join(n for n in var_old if n not in set(var_new)))
    new_cases = [" ".join(k) for k in cases_new if k not in cases_old]
    return added, new_cases, moved


def common(argv):
    """--common [OLD [NEW]]: see the module's docstring."""
    if argv:
        pairs = [(argv[0], argv[1] if len(argv) > 1 else None)]
    else:
        pairs = [(baseline_paths(m)[0], None) for m in CASES]
    failed = 0
    for old_path, new_path in pairs:
        old = read_records(old_path)
        model = old[0].split(" ")[0]
        new_path = new_path or os.path.join(ROOT, "target", "fmu", model + ".fmu")
        new = (record_all(FMU.open(new_path)).lines if new_path.endswith(".fmu")
               else read_records(new_path))
        added, new_cases, moved = common_differences(old, new)
        print(f"{old_path} against {new_path}: names added {added or 'none'}; "
              f"cases added {new_cases or 'none'}; {len(old)} records, "
              + (f"{len(moved)} with values moved" if moved else
                 "every value of the old names unchanged"))
        print("\n".join(moved[:20]))
        failed |= bool(moved)
    return int(failed)


def main(argv):
    if argv[:1] == ["--common"]:
        return common(argv[1:])
    if argv[:1] == ["--baseline"]:
        baseline(argv[1:])
        return 0
    if argv[:1] == ["--check"]:
        return check(argv[1:])
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--messages"):
        print(__doc__)
        return 2
    rec = record_all(FMU.open(argv[0]))
    write_records(argv[1], rec.lines)
    if len(argv) == 4:
        write_records(argv[3], rec.messages)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
