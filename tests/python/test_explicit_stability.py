"""Model Exchange under explicit importers: the FMU knows its own stiffness
(docs/importers.md, "The warning: `logExplicitStability`").

With FMPy's forward Euler (simulate_fmu(solver='Euler'), what the FMU
Compliance Checker's default Model Exchange run and fmusim's default solver
do) at a step above the explicit stability limit the runs end wrong:
USMContact's axial contact mode grows until lift-off bounds it, USMStator
overflows. The shell watches the importer's steps in Model Exchange and logs
ONE message in the category logExplicitStability (status fmi2Warning in the
logger, every call still answers fmi2OK) when they are forward Euler steps
above the limit the model computes from its Jacobian AND the states diverge;
none at a step below the limit, none under CVode (FMPy, rtol 1e-4 and 1e-8),
scipy's LSODA and Radau driving the ME interface, nor the FMUs' own
Co-Simulation. The limits quoted: forward Euler is stable while
|1 + h lambda| < 1 for every eigenvalue lambda of the Jacobian,
h < min -2 Re(lambda)/|lambda|^2 (docs/importers.md).
"""
import re

import numpy as np
import pytest
from scipy.integrate import solve_ivp

CATEGORY = "logExplicitStability"

# per FMU: start values, the forward Euler limit at them (printed by the
# model's own tests: src/model/stability.rs, stator/src/model/stability.rs),
# a run length for Euler above and below it
CASES = {
    "USMContact": dict(start={}, limit=4.653e-6, above=2.0, stop=20e-3),
    "USMStator": dict(start={"waveform": 2}, limit=2.504e-8, above=4.0, stop=4e-3),
    # the envelope (default): the still rotor's self-locking creep sets it
    # (drive/src/model/tests.rs); the warning names the limit where it looks,
    # after the first step (the creep's slope has steepened: 1.317e-7 s)
    "USMDrive": dict(start={}, limit=2.152e-7, above=2.0, stop=1e-3, seen=1.317e-7),
}


@pytest.fixture(scope="module")
def fmus(model, stator, usm_drive):
    return {"USMContact": model, "USMStator": stator, "USMDrive": usm_drive}


def logged(messages):
    """The messages of the explicit-stability category."""
    return [m for m in messages if m[1] == CATEGORY]


def simulate(fmu, solver, messages, **kw):
    """FMPy's simulate_fmu in Model Exchange, the FMU's messages into `messages`
    as (status, category, text). An instance that ends in an error
    (USMStator's states overflowing under Euler) is not a failure here."""
    def logger(env, name, status, category, message):
        messages.append((int(status), category.decode(), message.decode()))
    try:
        return fmu.simulate(fmi_type="ModelExchange", solver=solver, debug_logging=True,
                            logger=logger, **kw)
    except Exception as e:  # noqa: BLE001 - the diverged run may be refused by the FMU
        print(f"  the run ended with {type(e).__name__}: {e}")
        return None


@pytest.mark.parametrize("name", CASES)
def test_euler_above_the_limit_is_warned_once(fmus, name):
    case = CASES[name]
    h = case["above"] * case["limit"]
    messages = []
    r = simulate(fmus[name], "Euler", messages, start_values=case["start"], step_size=h,
                 output_interval=h, stop_time=case["stop"])
    if r is not None:
        print(f"  {name}, Euler h = {h:.3g} s: at t = {r['time'][-1]:.6g} s",
              {k: r[k][-1] for k in r.dtype.names[1:4]})
    warned = logged(messages)
    for m in warned:
        print(m)
    assert len(warned) == 1, f"{len(warned)} messages in {CATEGORY}: {warned}"
    status, _, text = warned[0]
    assert status == 1  # fmi2Warning in the logger; the calls answered fmi2OK
    seen = re.search(r"steps of h = (\S+) s", text)
    assert seen and float(seen.group(1)) == pytest.approx(h, rel=1e-5), text  # the step it saw
    limit = re.search(r"stability limit: (\S+) s at t", text)
    seen_limit = case.get("seen", case["limit"])
    assert limit and float(limit.group(1)) == pytest.approx(seen_limit, rel=2e-3), text


# the runs that once failed silently: forward Euler at the default experiment's
# output interval
# (fmusim's default; USMContact 1e-4 s = 21 limits, USMStator's square wave at
# its stepSize 2e-6 s = 80 limits): USMContact ended at -12.19 rad/s, USMStator
# overflows
# USMDrive's DefaultExperiment stepSize 1e-3 s is 4600 limits
DEFAULT_RUNS = {"USMContact": (1e-4, 0.05), "USMStator": (2e-6, 0.02), "USMDrive": (1e-3, 0.02)}


@pytest.mark.parametrize("name", CASES)
def test_the_issues_default_runs_are_warned_once(fmus, name):
    h, stop = DEFAULT_RUNS[name]
    messages = []
    simulate(fmus[name], "Euler", messages, step_size=h, output_interval=h, stop_time=stop)
    warned = logged(messages)
    print(warned)
    assert len(warned) == 1 and warned[0][0] == 1, warned
    assert float(re.search(r"steps of h = (\S+) s", warned[0][2]).group(1)) == pytest.approx(h, rel=1e-5)


@pytest.mark.parametrize("name", CASES)
def test_euler_below_the_limit_is_not_warned(fmus, name):
    case = CASES[name]
    h = 0.5 * case["limit"]
    messages = []
    r = simulate(fmus[name], "Euler", messages, start_values=case["start"], step_size=h,
                 output_interval=h, stop_time=case["stop"] / 4)
    assert r is not None
    assert logged(messages) == []


@pytest.mark.parametrize("rtol", [1e-4, 1e-8])
@pytest.mark.parametrize("name", CASES)
def test_cvode_is_not_warned(fmus, name, rtol):
    case = CASES[name]
    messages = []
    r = simulate(fmus[name], "CVode", messages, start_values=case["start"],
                 relative_tolerance=rtol, output_interval=case["stop"] / 100,
                 stop_time=case["stop"])
    assert r is not None
    assert logged(messages) == []


@pytest.mark.parametrize("method", ["LSODA", "Radau"])
@pytest.mark.parametrize("name", CASES)
def test_scipy_on_the_me_interface_is_not_warned(fmus, name, method):
    """solve_ivp drives the ME interface as pack/drivesim/me_ref.py does:
    set_time, set_states, derivatives per right-hand side evaluation."""
    case = CASES[name]
    messages = []
    f = fmus[name].model(logging_on=True, messages=messages, **case["start"])

    def rhs(t, y):
        f.set_time(t)
        f.set_states(y)
        return f.derivatives().copy()

    y0 = f.states().copy()
    atol = 1e-8 * f.nominals()
    sol = solve_ivp(rhs, (0.0, case["stop"]), y0, method=method, rtol=1e-6, atol=atol)
    f.free()
    assert sol.success, sol.message
    assert logged(messages) == []


@pytest.mark.parametrize("name", CASES)
def test_co_simulation_is_not_warned(fmus, name):
    case = CASES[name]
    messages = []
    with fmus[name].slave(logging_on=True, messages=messages, **case["start"]) as s:
        for _ in range(20):
            s.step(case["stop"] / 20)
    assert logged(messages) == []


def test_the_category_is_declared_in_every_description(fmus):
    for name, fmu in fmus.items():
        assert CATEGORY in [c.name for c in fmu.md.logCategories], name
