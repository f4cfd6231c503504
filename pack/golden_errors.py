"""The error paths of pack/golden.py: calls an FMU must refuse (or answer in
a documented way), each in a fresh instance, with the status of the call and
of the calls after it (reading the variables, stepping), and the log
messages apart (Recorder.log), since messages may be reworded while
statuses and values must stay.

Every case is generic: it takes its variables from the model description
(the first continuous Real input, every bound of an input or parameter,
every Integer parameter, ...), so it serves any FMU.
"""
import math
from ctypes import c_int, c_uint

from fmus import status_of
from fmpy.fmi2 import fmi2FMUstate, fmi2Real

INSTANCE = "golden"
GUID_ELSEWHERE = "{00000000-0000-0000-0000-000000000000}"


def _vars(fmu, causality, ty="Real"):
    return [v for v in fmu.md.modelVariables if v.causality == causality and v.type == ty]


def _inputs(fmu):
    return [v for v in _vars(fmu, "input") if v.variability == "continuous"]


def _unknown_vr(fmu):
    return max(v.valueReference for v in fmu.md.modelVariables) + 1000


def _beyond(v):
    """(label, value) of each declared bound of v, exceeded."""
    out = []
    if v.min is not None:
        lo = float(v.min)
        out.append(("below_min", lo - max(1.0, abs(lo))))
    if v.max is not None:
        hi = float(v.max)
        out.append(("above_max", hi + max(1.0, abs(hi))))
    return out


# ---- the actions: each returns [(call, status), ...] ------------------------------

def _set_real(vr, value):
    return lambda inst: [(f"fmi2SetReal({vr})", status_of(inst.raw.setReal, [vr], [value])[0])]


def _then_initialise(first):
    """first, then the initialisation calls one by one (where a bad start
    value may be refused instead)."""
    def act(inst):
        out = first(inst)
        for call in ("setupExperiment", "enterInitializationMode", "exitInitializationMode"):
            out.append((f"fmi2{call[0].upper()}{call[1:]}", status_of(getattr(inst.raw, call))[0]))
        return out
    return act


def _call(label, fn):
    return lambda inst: [(label, status_of(fn, inst)[0])]


def _set_state_null(inst):
    return [("fmi2SetFMUstate(NULL)", status_of(inst.raw.setFMUstate, fmi2FMUstate())[0])]


def _deserialize_garbage(inst):
    return [("fmi2DeSerializeFMUstate(garbage)",
             status_of(inst.raw.deSerializeFMUstate, b"not an FMU state")[0])]


def _directional(unknown, known, seed=1.0):
    def act(inst):
        status, values = status_of(inst.directional_derivative, [unknown], [known], [seed],
                                   declared_only=False)
        return [(f"fmi2GetDirectionalDerivative({unknown},{known})", status)] + \
            ([("value", values[0])] if not status else [])
    return act


def _raw_array_call(fn_name, vrs, orders, values):
    """fmi2SetRealInputDerivatives / fmi2GetRealOutputDerivatives with
    arrays of the caller's (so any order and value reaches the FMU)."""
    def act(inst):
        n = len(vrs)
        args = ((c_uint * n)(*vrs), n, (c_int * n)(*orders), (fmi2Real * n)(*values))
        status, _ = status_of(getattr(inst.raw, fn_name), inst.raw.component, *args)
        return [(f"{fn_name}(order={list(orders)})", status)]
    return act


def _states_count(delta):
    def act(inst):
        nx = len(inst.owner.state_names)
        x = (fmi2Real * (nx + 1))()
        return [(f"fmi2SetContinuousStates(nx{delta:+d})",
                 status_of(inst.raw.setContinuousStates, x, nx + delta)[0])]
    return act


def _terminate_then(inst):
    out = [("fmi2Terminate", status_of(inst.raw.terminate)[0])]
    if inst.is_me:
        out.append(("fmi2GetDerivatives", status_of(inst.derivatives)[0]))
    else:
        out.append(("fmi2DoStep", status_of(inst.raw.doStep, inst.t, 1e-6)[0]))
    return out


# ---- the cases --------------------------------------------------------------------

def _bounds_cases(fmu):
    """(name, where, action): every bound of every continuous Real input set
    after initialisation, of every Real parameter before it."""
    for v in _inputs(fmu):
        for label, value in _beyond(v):
            yield f"{label}_{v.name}", "running", _set_real(v.valueReference, value)
    for v in _vars(fmu, "parameter"):
        for label, value in _beyond(v):
            yield f"{label}_{v.name}", "instantiated", _then_initialise(
                _set_real(v.valueReference, value))
    for v in _vars(fmu, "parameter", "Integer") + _vars(fmu, "parameter", "Enumeration"):
        for label, value in (("above_max", int(v.max) + 1 if v.max else 99),
                             ("below_min", int(v.min) - 1 if v.min else -99)):
            setter = (lambda vr, x: lambda inst: [
                (f"fmi2SetInteger({vr})", status_of(inst.raw.setInteger, [vr], [x])[0])])(
                    v.valueReference, value)
            yield f"{label}_{v.name}", "instantiated", _then_initialise(setter)


def _common_cases(fmu):
    """(name, where, action) for both interfaces."""
    u = _inputs(fmu)[0]
    y = _vars(fmu, "output")[0]
    p = _vars(fmu, "parameter")[0]
    bad = _unknown_vr(fmu)
    yield "nan_input", "running", _set_real(u.valueReference, math.nan)
    yield "unknown_vr_set", "running", _set_real(bad, 1.0)
    yield "unknown_vr_get", "running", _call(f"fmi2GetReal({bad})",
                                             lambda inst: inst.raw.getReal([bad]))
    yield "set_output", "running", _set_real(y.valueReference, 1.0)
    yield "set_fixed_parameter", "running", _set_real(p.valueReference, float(p.start))
    yield "integer_setter_on_real", "running", _call(
        "fmi2SetInteger(real)", lambda inst: inst.raw.setInteger([u.valueReference], [1]))
    yield "boolean_getter_on_real", "running", _call(
        "fmi2GetBoolean(real)", lambda inst: inst.raw.getBoolean([y.valueReference]))
    yield "enter_initialization_twice", "running", _call(
        "fmi2EnterInitializationMode", lambda inst: inst.raw.enterInitializationMode())
    yield "setup_after_initialisation", "running", _call(
        "fmi2SetupExperiment", lambda inst: inst.raw.setupExperiment())
    yield "exit_initialization_uninitialised", "instantiated", _call(
        "fmi2ExitInitializationMode", lambda inst: inst.raw.exitInitializationMode())
    yield "unknown_log_category", "running", _call(
        "fmi2SetDebugLogging", lambda inst: inst.raw.setDebugLogging(True, ["noSuchCategory"]))
    yield "set_state_null", "running", _set_state_null
    yield "deserialize_garbage", "running", _deserialize_garbage
    yield "directional_declared_or_not", "running", _directional(y.name, u.name)
    yield "directional_unknown_is_input", "running", _directional(u.name, u.name)
    yield "directional_known_is_parameter", "running", _directional(y.name, p.name)
    yield "directional_nan_seed", "running", _directional(y.name, u.name, math.nan)
    yield "terminate_then_step", "running", _terminate_then
    yield "reset_then_read", "running", _call("fmi2Reset", lambda inst: inst.raw.reset())
    yield from _bounds_cases(fmu)


def _cs_cases(fmu):
    u, y, bad = _inputs(fmu)[0], _vars(fmu, "output")[0], _unknown_vr(fmu)
    for label, h in (("negative_step", -1e-4), ("zero_step", 0.0), ("nan_step", math.nan)):
        yield label, "running", _call(f"fmi2DoStep(h={h})",
                                      lambda inst, h=h: inst.raw.doStep(inst.t, h))
    yield "wrong_communication_point", "running", _call(
        "fmi2DoStep(t+1)", lambda inst: inst.raw.doStep(inst.t + 1.0, 1e-4))
    yv, uv = y.valueReference, u.valueReference
    for order in (0, 3, -1):
        yield f"output_derivative_order{order}", "running", _raw_array_call(
            "fmi2GetRealOutputDerivatives", [yv], [order], [0.0])
        yield f"input_derivative_order{order}", "running", _raw_array_call(
            "fmi2SetRealInputDerivatives", [uv], [order], [1.0])
    yield "output_derivative_of_input", "running", _raw_array_call(
        "fmi2GetRealOutputDerivatives", [uv], [1], [0.0])
    yield "output_derivative_unknown_vr", "running", _raw_array_call(
        "fmi2GetRealOutputDerivatives", [bad], [1], [0.0])
    yield "input_derivative_of_output", "running", _raw_array_call(
        "fmi2SetRealInputDerivatives", [yv], [1], [1.0])
    yield "input_derivative_nan", "running", _raw_array_call(
        "fmi2SetRealInputDerivatives", [uv], [1], [math.nan])
    yield "input_derivative_before_initialisation", "instantiated", _raw_array_call(
        "fmi2SetRealInputDerivatives", [uv], [1], [1.0])
    yield "cancel_step", "running", _call("fmi2CancelStep", lambda inst: inst.raw.cancelStep())


def _me_cases(fmu):
    yield "states_count_short", "running", _states_count(-1)
    yield "states_count_long", "running", _states_count(+1)
    yield "set_time_nan", "running", _call("fmi2SetTime(nan)",
                                           lambda inst: inst.raw.setTime(math.nan))
    yield "derivatives_before_initialisation", "instantiated", _call(
        "fmi2GetDerivatives", lambda inst: inst.derivatives())
    yield "enter_event_mode_uninitialised", "instantiated", _call(
        "fmi2EnterEventMode", lambda inst: inst.raw.enterEventMode())


# ---- running them ------------------------------------------------------------------

def _instance(fmu, me, where, msgs):
    if where == "instantiated":
        return fmu.instantiate(me, INSTANCE, logging_on=True, messages=msgs)
    make = fmu.model if me else fmu.slave
    return make(instance_name=INSTANCE, logging_on=True, messages=msgs)


def _follow_up(rec, inst, iface, name, names):
    """After the case's calls: the variables `names` (status and values) and
    a step."""
    status, values = status_of(inst.get, *names)
    rec.status(iface, name, 1, "fmi2GetReal(vars)", status)
    if not status:
        rec.add(iface, name, 1, "vars", values)
    if inst.is_me:
        rec.status(iface, name, 2, "fmi2GetDerivatives", status_of(inst.derivatives)[0])
    else:
        rec.status(iface, name, 2, "fmi2DoStep", status_of(inst.raw.doStep, inst.t, 1e-6)[0])


def run_case(fmu, rec, names, me, name, where, action):
    iface = "me" if me else "cs"
    name = f"error_{name}"
    msgs = []
    inst = _instance(fmu, me, where, msgs)
    try:
        for call, status in action(inst):
            if call == "value":
                rec.add(iface, name, 0, "value", [status])
            else:
                rec.status(iface, name, 0, call, status)
        _follow_up(rec, inst, iface, name, names)
    finally:
        status_of(inst.free, terminate=False)
        rec.log(iface, name, msgs)


def wrong_guid(fmu, rec, me):
    iface, name, msgs = ("me" if me else "cs"), "error_wrong_guid", []
    try:
        fmu.instantiate(me, INSTANCE, guid=GUID_ELSEWHERE, messages=msgs).free(terminate=False)
        status = 0
    except Exception:  # noqa: BLE001 - fmpy raises a bare Exception for a NULL instance
        status = -1
    rec.status(iface, name, 0, "fmi2Instantiate", status)
    rec.log(iface, name, msgs)


def error_paths(fmu, rec, names):
    """Every case in both interfaces; `names` the variables a record reads
    (golden.variable_names)."""
    for me, specific in ((False, _cs_cases), (True, _me_cases)):
        wrong_guid(fmu, rec, me)
        for name, where, action in list(_common_cases(fmu)) + list(specific(fmu)):
            run_case(fmu, rec, names, me, name, where, action)
