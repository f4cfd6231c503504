"""USMStator.fmu through fmpy: validation, both interfaces, free-decay closed
forms, the energy chain, hostile inputs, and the FMU state.

Opens the FMU through pack/fmus.py like every other test: the FMU is
$USMSTATOR_FMU, or target/fmu/USMStator.fmu as pack/build writes it
(conftest's `stator`); USMContact for the coupled test is conftest's `model`.
"""
import math

import numpy as np
import pytest
from fmpy.validation import validate_fmu

F_S = 45e3
# the linear stand-in for the contact at the rated point (as stator/tests/common)
K_C, D_C = 2.61e8, 100.9


def test_validate_fmu(stator_fmu):
    assert validate_fmu(str(stator_fmu)) == []


def test_model_exchange_announces_switching_events(stator):
    # the initialisation's event iteration ends with the square wave's first time event
    with stator.model() as m:
        # θ = 0, Δ = 90°: phase 2 (at π/2) switches first, a quarter period on
        assert m.next_event_time is not None, "square wave: nextEventTimeDefined"
        assert abs(m.next_event_time - 0.25 / F_S) < 1e-15
        assert len(stator.state_names) == 17
        dx = m.derivatives()
        assert dx[0] == pytest.approx(2 * math.pi * F_S, rel=1e-15)
        # at rest the square wave drives both coil currents: +V_dc/2 / L
        assert dx[1] == pytest.approx(0.5 * 65.3 / m.get("L1"), rel=1e-12)


@pytest.mark.parametrize("form,wave", [(1, 1), (1, 2), (2, 1)])
def test_model_exchange_follows_co_simulation(stator, form, wave):
    """CVode through fmpy (square wave: every switching a time event) against
    the exact Co-Simulation at the same output points, 1 ms from rest."""
    names = ["w1", "w2", "i1", "i2", "w1_hat", "i1_hat"]
    kw = dict(start_values={"formulation": form, "waveform": wave, "F_d1": 40.0},
              stop_time=1e-3, output_interval=2e-6, output=names)
    me = stator.simulate(fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-9, **kw)
    cs = stator.simulate(fmi_type="CoSimulation", **kw)
    for n in names:
        peak = np.max(np.abs(cs[n]))
        err = np.max(np.abs(np.interp(cs["time"], me["time"], me[n]) - cs[n])) / peak
        assert peak > 0 and err < 1e-4, (n, err)


def damped(x0, sigma, omega0, t):
    """x'' + 2σx' + ω0² x = 0 from (x0, 0)."""
    wd = math.sqrt(omega0 ** 2 - sigma ** 2)
    return x0 * np.exp(-sigma * t) * (np.cos(wd * t) + sigma / wd * np.sin(wd * t))


def crossings(t, x):
    """Zero crossings, linearly interpolated."""
    i = np.nonzero(np.sign(x[:-1]) != np.sign(x[1:]))[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


@pytest.mark.parametrize("domain", ["mechanical", "electrical"])
def test_unloaded_free_decay_is_the_closed_form(stator, domain):
    """α = 0 decouples mode and circuit: each rings down as a damped
    oscillator, f and Q the closed forms, the trajectory the exact solution."""
    s = stator.slave(V_dc=0.0, alpha1=0.0,
              **({"inst_w1": 1e-6} if domain == "mechanical" else {"inst_uC1": 100.0}))
    names = ["m", "k", "d", "C_p", "R_s", "L", "R_L"]
    p = dict(zip(names, s.get(*(n + "1" for n in names))))
    if domain == "mechanical":
        sigma, omega0, q = p["d"] / (2 * p["m"]), math.sqrt(p["k"] / p["m"]), math.sqrt(p["k"] * p["m"]) / p["d"]
        x0, name = 1e-6, "inst_w1"
    else:
        r = p["R_L"] + p["R_s"]
        sigma, omega0, q = r / (2 * p["L"]), 1 / math.sqrt(p["L"] * p["C_p"]), math.sqrt(p["L"] / p["C_p"]) / r
        x0, name = 100.0, "inst_uC1"
    period = 2 * math.pi / omega0
    h = period / 256
    ts, xs = [0.0], [s.get(name)]
    for _ in range(256 * 100):
        s.step(h)
        ts.append(s.t)
        xs.append(s.get(name))
    s.free()
    t, x = np.array(ts), np.array(xs)
    assert np.max(np.abs(x - damped(x0, sigma, omega0, t))) < 1e-9 * x0
    c = crossings(t, x)
    f_meas = (len(c) - 1) / 2 / (c[-1] - c[0])
    f_damped = math.sqrt(omega0 ** 2 - sigma ** 2) / (2 * math.pi)
    assert f_meas == pytest.approx(f_damped, rel=1e-7)
    # Q from the decay of the local peaks |x| (one per half period)
    peaks = [np.max(np.abs(x[(t > a) & (t < b)])) for a, b in zip(c[:-1], c[1:])]
    sigma_meas = -np.polyfit(0.5 * (c[:-1] + c[1:]), np.log(peaks), 1)[0]
    q_meas = math.hypot(2 * math.pi * f_meas, sigma_meas) / (2 * sigma_meas)
    assert q_meas == pytest.approx(q, rel=1e-3)


def loaded_run(stator, form, wave, h, periods):
    """The linear contact stand-in fed back every communication step.
    Returns the outputs at each step's start (after the feedback was set)
    and at its end (before the next), so that a held input is seen as held."""
    s = stator.slave(formulation=form, waveform=wave)
    omega = 2 * math.pi * F_S
    names = ["P_in", "P_loss", "P_contact", "dE_dt", "E", "w1_hat", "w2_hat"]
    starts, ends = [], []
    for _ in range(int(round(periods / F_S / h))):
        if form == 1:
            w = s.get("w1", "w2", "w1_dot", "w2_dot")
            s.set(F_d1=-K_C * w[0] - D_C * w[2], F_d2=-K_C * w[1] - D_C * w[3])
        else:
            w_hat = s.get("w1_hat", "w2_hat")
            s.set(F_d1_sin=-K_C * w_hat[0], F_d2_sin=-K_C * w_hat[1],
                  F_d1_cos=-D_C * omega * w_hat[0], F_d2_cos=-D_C * omega * w_hat[1])
        starts.append(s.get(*names))
        s.step(h)
        ends.append(s.get(*names))
    s.free()
    return np.array(starts), np.array(ends)


@pytest.mark.parametrize("wave", [1, 2])
def test_energy_chain_closes_instantaneous(stator, wave):
    h = 1 / F_S / 400
    a, b = loaded_run(stator, 1, wave, h, 60)
    for r in (a, b):
        p_in, p_loss, p_contact, de_dt = r.T[:4]
        # at every point: P_in = losses + P_contact + dE/dt from the state derivatives
        scale = np.max(np.abs(p_in))
        assert np.max(np.abs(p_in - p_loss - p_contact - de_dt)) < 1e-9 * scale
    # along the run: ∫(P_in − P_loss − P_contact) dt = ΔE, trapezoid per step
    # (the square wave's P_in jumps inside steps, so only the fundamental)
    if wave == 2:
        net = lambda r: r[:, 0] - r[:, 1] - r[:, 2]
        integral = np.sum(0.5 * h * (net(a) + net(b)))
        e0, e1 = a[0, 4], b[-1, 4]
        p_in = np.sum(0.5 * h * (a[:, 0] + b[:, 0]))
        assert abs(integral - (e1 - e0)) < 1e-4 * p_in, (integral, e1 - e0, p_in)
        assert np.mean(b[-400:, 2]) > 1.0


def test_energy_chain_closes_envelope_steady_state(stator):
    _, r = loaded_run(stator, 2, 1, 1e-4, 1800)  # 40 ms
    p_in, p_loss, p_contact, de_dt, e, w1, w2 = r[-1]
    assert abs(p_in - p_loss - p_contact) < 1e-6 * p_in
    omega = 2 * math.pi * F_S
    assert p_contact == pytest.approx(0.5 * D_C * omega ** 2 * (w1 ** 2 + w2 ** 2), rel=1e-6)
    # the rated point: V_dc = 65.3 V gives ŵ = 0.98 µm with this load
    assert w1 == pytest.approx(0.98e-6, rel=1e-3)


@pytest.mark.parametrize("name,value", [
    ("f_s", float("nan")), ("V_dc", float("inf")), ("f_s", 0.0), ("f_s", 2e6),
    ("V_dc", -1.0), ("F_d1", float("nan")), ("k1", 0.0), ("C_p2", -1e-9),
])
def test_hostile_reals_are_errors(stator, name, value):
    s = stator.slave()
    before = s.get("w1", "i1")
    with pytest.raises(Exception):
        s.set(**{name: value})
    s.free(terminate=False)
    assert np.all(np.isfinite(before))


@pytest.mark.parametrize("name,value", [("formulation", 3), ("waveform", 0)])
def test_hostile_items_are_errors(stator, name, value):
    # refused in initialisation mode, the call driven one by one
    s = stator.instantiate()
    s.raw.setupExperiment(startTime=0.0)
    s.raw.enterInitializationMode()
    with pytest.raises(Exception):
        s.set(**{name: value})
    s.free(terminate=False)


def run_outputs(s, n, h):
    names = ["w1", "w2", "w1_dot", "w2_dot", "i1", "u2", "P_in", "theta"]
    out = []
    for _ in range(n):
        s.set(F_d1=-K_C * s.get("w1"))
        s.step(h)
        out.append(s.get(*names))
    return np.array(out)


@pytest.mark.parametrize("form", [1, 2])
def test_fmu_state_round_trip_bit_for_bit(stator, form):
    h = 2e-6 if form == 1 else 1e-4
    a = stator.slave("a", formulation=form)
    run_outputs(a, 300, h)
    t1 = a.t
    state = a.raw.getFMUstate()
    blob = a.raw.serializeFMUstate(state)
    first = run_outputs(a, 200, h)
    # get/set in the same instance
    a.raw.setFMUstate(state)
    a.t = t1
    again = run_outputs(a, 200, h)
    a.raw.freeFMUstate(state)
    # deserialise into a fresh instance
    b = stator.slave("b", formulation=form)
    st = b.raw.deSerializeFMUstate(blob)
    b.raw.setFMUstate(st)
    b.raw.freeFMUstate(st)
    b.t = t1
    third = run_outputs(b, 200, h)
    a.free()
    b.free()
    assert np.array_equal(first, again)
    assert np.array_equal(first, third)


def test_coupled_to_usmcontact_instantaneous(stator, model):
    """USMStator (instantaneous) drives USMContact (excitation = 2) at 1 µs
    steps: the power the stator gives the contact is the contact's
    p_n + p_t at every communication point, and Δ = +90° turns the rotor
    negative (USMContact's sign convention for φm = +90°)."""
    c = model.slave("c", excitation=2, equilibrium_start=False)
    s = stator.slave()
    modal = ("w1", "w2", "w1_dot", "w2_dot")
    h, worst, scale = 1e-6, 0.0, 0.0
    for _ in range(5000):
        c.set_reals(modal, s.get(*modal))
        f = c.get("F_d1", "F_d2")
        s.set(F_d1=f[0], F_d2=f[1])
        p_n, p_t = c.get("p_n", "p_t")
        p_contact = s.get("P_contact")
        worst = max(worst, abs(p_contact - (p_n + p_t)))
        scale = max(scale, abs(p_contact))
        c.step(h)
        s.step(h)
    omega_r = c.get("omega_R")
    c.free()
    s.free()
    assert scale > 1.0
    assert worst < 1e-9 * scale, worst
    assert omega_r < -1.0, omega_r
