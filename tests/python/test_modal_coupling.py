"""Modal-input mode (excitation = 2) co-simulated with a two-mode stator model.

(The last test compares held inputs with input and output derivatives through
stator_coupling.py; bench_modal_coupling.py beside it
measures all step sizes.)

The stator: two damped oscillators  m w_i'' + d w_i' + c w_i = f_i(t) + F_di,
resonant at f_s = 45 kHz, driven in quadrature (phi_m = -90 deg: positive rotation)
so that the free amplitude is 1 um. A Python master loop couples it with the FMU
(Co-Simulation through pack/fmus.py): at each communication point the stator's w, w_dot go into the FMU,
its F_d1, F_d2 come back and are held over the step while RK4 integrates the stator.

Energy balance of the stator over the run:
    E_in (from f_i) = D (its damping loss) + int (p_n + p_t) dt + Delta E_stored
to within the coupling error, which halving the step must shrink.
"""
import math
import time

import numpy as np
import pytest

from oracle import IdealWave
import stator_coupling as sc

F_S = 45e3
OMEGA = 2 * math.pi * F_S
M_ST = 0.25  # modal mass, kg
Q = 30.0
C_ST = M_ST * OMEGA ** 2  # resonant at f_s
D_ST = M_ST * OMEGA / Q
W_FREE = 1.0e-6
F_HAT = D_ST * OMEGA * W_FREE  # at resonance: w_hat = F_hat / (d omega)
T_END = 3e-3
M_L = 0.3
NAMES = ["F_d1", "F_d2", "p_n", "p_t", "omega_R", "M_R", "P_m", "F_Rz", "w_hat"]


def forcing(t):
    # f1 = F cos(wt) -> w1 = W sin(wt); f2 = F cos(wt - 90 deg) -> w2 = W sin(wt - 90 deg)
    return F_HAT * math.cos(OMEGA * t), F_HAT * math.sin(OMEGA * t)


def rhs(t, y, fd):
    w1, w2, v1, v2 = y[0], y[1], y[2], y[3]
    f1, f2 = forcing(t)
    fd1, fd2 = fd(t)
    a1 = (f1 + fd1 - D_ST * v1 - C_ST * w1) / M_ST
    a2 = (f2 + fd2 - D_ST * v2 - C_ST * w2) / M_ST
    # augmented: energy in from f_i, damping loss, work of the contact forces
    return (v1, v2, a1, a2, f1 * v1 + f2 * v2, D_ST * (v1 * v1 + v2 * v2), fd1 * v1 + fd2 * v2)


def rk4(t, y, h, fd):
    k1 = rhs(t, y, fd)
    k2 = rhs(t + h / 2, [a + h / 2 * b for a, b in zip(y, k1)], fd)
    k3 = rhs(t + h / 2, [a + h / 2 * b for a, b in zip(y, k2)], fd)
    k4 = rhs(t + h, [a + h * b for a, b in zip(y, k3)], fd)
    return [a + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(y, k1, k2, k3, k4)]


def stored(y):
    return 0.5 * M_ST * (y[2] ** 2 + y[3] ** 2) + 0.5 * C_ST * (y[0] ** 2 + y[1] ** 2)


def free_start():
    """The stator's free steady state at t = 0: w1 = W sin, w2 = -W cos."""
    return [0.0, -W_FREE, W_FREE * OMEGA, 0.0, 0.0, 0.0, 0.0]


def cosimulate(model, h, t_end=T_END, coupled=True, hold="linear"):
    """Master loop. Returns a dict of traces and energy integrals.

    hold: how the stator sees F_d over a step: "zero" holds the value at t_j (first-order
    coupling error), "linear" extrapolates from t_(j-1), t_j (second order)."""
    y = free_start()
    n = int(round(t_end / h))
    inst = None
    if coupled:
        inst = model.slave("stator_coupled", excitation=2, F_N=400.0, M_L=M_L,
                           w1=y[0], w2=y[1], w1_dot=y[2], w2_dot=y[3])
    contact = 0.0  # int (p_n + p_t) dt, trapezoid over the communication points
    prev = None
    fd_prev = None
    worst_identity = 0.0
    worst_dissipation = 0.0
    rec_t, rec_w, rec_out = [], [], []
    t = 0.0
    e0 = stored(y)
    try:
        for i in range(n + 1):
            if coupled:
                inst.set_reals(("w1", "w2", "w1_dot", "w2_dot"), y[:4])
                out = inst.get(*NAMES)
                fd1, fd2, p_n, p_t = out[0], out[1], out[2], out[3]
                # §5 at every instant, with the inputs just set (direct feedthrough)
                scale = abs(fd1 * y[2]) + abs(fd2 * y[3]) + abs(p_n) + abs(p_t) + 1e-30
                worst_identity = max(worst_identity,
                                     abs(fd1 * y[2] + fd2 * y[3] + p_n + p_t) / scale)
                # friction only dissipates: p_t - M_R omega_R >= 0
                worst_dissipation = min(worst_dissipation, p_t - out[6])
                if prev is not None:
                    contact += 0.5 * h * (prev + p_n + p_t)
                prev = p_n + p_t
            else:
                fd1 = fd2 = 0.0
                out = [0.0] * len(NAMES)
            if hold == "linear" and fd_prev is not None:
                s1, s2 = (fd1 - fd_prev[0]) / h, (fd2 - fd_prev[1]) / h
            else:
                s1 = s2 = 0.0
            fd_prev = (fd1, fd2)
            tj = t

            def fd(tt, fd1=fd1, fd2=fd2, s1=s1, s2=s2, tj=tj):
                return fd1 + s1 * (tt - tj), fd2 + s2 * (tt - tj)

            if i % 10 == 0:
                rec_t.append(t)
                rec_w.append(math.hypot(y[0], y[1]))
                rec_out.append(out)
            if i == n:
                break
            y = rk4(t, y, h, fd)
            if coupled:
                inst.step(h, t)
            t = (i + 1) * h
    finally:
        if inst is not None:
            inst.free()
    e_in, loss, w_contact = y[4], y[5], y[6]
    return dict(
        t=np.array(rec_t), w_hat=np.array(rec_w), out=np.array(rec_out),
        e_in=e_in, loss=loss, w_contact=w_contact, contact=contact,
        d_stored=stored(y) - e0, worst_identity=worst_identity,
        worst_dissipation=worst_dissipation,
        residual=e_in - loss - contact - (stored(y) - e0),
    )


def _mean_amplitude(r, periods=20):
    last = r["t"] > r["t"][-1] - periods / F_S
    return float(np.mean(r["w_hat"][last]))


@pytest.fixture(scope="module")
def runs(model):
    t0 = time.perf_counter()
    free = cosimulate(model, 0.2e-6, coupled=False)
    r1 = cosimulate(model, 0.2e-6)
    t1 = time.perf_counter()
    r2 = cosimulate(model, 0.1e-6)
    r3 = cosimulate(model, 0.05e-6)
    z1 = cosimulate(model, 0.2e-6, hold="zero")
    z2 = cosimulate(model, 0.1e-6, hold="zero")
    print(f"co-simulation wall time: h=0.2us {t1 - t0:.1f} s, all {time.perf_counter() - t0:.1f} s")
    return free, r1, r2, r3, z1, z2


def test_free_stator_is_the_designed_oscillator(runs):
    free = runs[0]
    assert _mean_amplitude(free) == pytest.approx(W_FREE, rel=1e-4)
    # without the contact: E_in = D + Delta E, to the RK4 error
    assert abs(free["e_in"] - free["loss"] - free["d_stored"]) < 1e-7 * free["e_in"]


def test_rotor_turns_and_stator_amplitude_drops(runs):
    free, r = runs[0], runs[1]
    names = {k: i for i, k in enumerate(NAMES)}
    omega = r["out"][-1][names["omega_R"]]
    w_free, w_loaded = _mean_amplitude(free), _mean_amplitude(r)
    print(f"omega_R = {omega:.4f} rad/s; stator amplitude free {w_free * 1e6:.4f} um, "
          f"loaded {w_loaded * 1e6:.4f} um ({100 * (w_loaded / w_free - 1):+.2f} %)")
    assert omega > 1.0  # phi_m = -90 deg in quadrature: positive rotation
    assert w_loaded < 0.99 * w_free
    assert w_loaded > 0.5 * w_free
    # the FMU's own w_hat agrees with the stator's amplitude it was given
    assert r["out"][-1][names["w_hat"]] == pytest.approx(r["w_hat"][-1], rel=1e-9)
    # the loaded wave is still ideal (both modes alike), so the speed is the closed
    # form (13) at the stator's loaded amplitude; a 2 % wrong amplitude would miss it
    last = r["t"] > r["t"][-1] - 20 / F_S
    assert np.ptp(r["w_hat"][last]) < 1e-3 * w_loaded
    omega_cf = IdealWave(F_N=400.0, w_hat=w_loaded).omega_at_torque(M_L)
    omega_wrong = IdealWave(F_N=400.0, w_hat=1.02 * w_loaded).omega_at_torque(M_L)
    print(f"omega_R {omega:.6f} vs closed form at the loaded amplitude {omega_cf:.6f} "
          f"({100 * (omega / omega_cf - 1):+.2e} %)")
    assert omega == pytest.approx(omega_cf, rel=5e-3)
    assert abs(omega / omega_wrong - 1) > 5e-3
    # the axial force carries F_N on average in steady state
    last = r["t"] > r["t"][-1] - 20 / F_S
    assert np.mean(r["out"][last, names["F_Rz"]]) == pytest.approx(400.0, rel=0.02)


def test_power_identity_and_dissipation_each_step(runs):
    for r in runs[1:]:
        assert r["worst_identity"] < 1e-9
        assert r["worst_dissipation"] > -1e-9


def _report(label, r):
    print(f"{label}: E_in={r['e_in']:.6f} J, damping={r['loss']:.6f} J, "
          f"int(p_n+p_t)={r['contact']:.6f} J, dE={r['d_stored']:.3e} J, "
          f"residual={r['residual']:.3e} J "
          f"({100 * r['residual'] / r['contact']:.4f} % of the contact energy)")


def test_energy_balance_closes_to_the_coupling_error(runs):
    _, r1, r2, r3, z1, z2 = runs
    for label, r in (("linear hold, h=0.2us ", r1), ("linear hold, h=0.1us ", r2),
                     ("linear hold, h=0.05us", r3),
                     ("zero hold,   h=0.2us ", z1), ("zero hold,   h=0.1us ", z2)):
        _report(label, r)
    # the contact takes a real share of the stator's input
    assert r1["contact"] > 0.02 * r1["e_in"]
    # with F_d extrapolated linearly over the step the balance closes to a small
    # fraction of the contact energy ...
    for r in (r1, r2, r3):
        assert abs(r["residual"]) < 2e-3 * r["contact"]
    # ... and the residual is the coupling error: halving the step shrinks it,
    # towards 1/4 with the linear hold (second order: 0.36, then 0.29 measured),
    # by 1/2 with the zero hold (first order)
    assert abs(r2["residual"]) < 0.45 * abs(r1["residual"])
    assert abs(r3["residual"]) < 0.35 * abs(r2["residual"])
    assert 0.4 < z2["residual"] / z1["residual"] < 0.6
    # the zero hold's first-order error is far larger: it is the coupling, not the FMU
    assert abs(z1["residual"]) > 10 * abs(r1["residual"])


@pytest.fixture(scope="module")
def derivative_runs(model):
    ref = sc.monolithic(model, 1e-7)
    return ref, {(h, m): sc.cosimulate(model, h, m)
                 for h, m in ((0.2e-6, "held"), (2e-6, "held"), (2e-6, "deriv2"))}


def test_input_and_output_derivatives_at_2us_beat_held_values_at_0_2us(derivative_runs):
    """The goal of the coupling interface: second-order input derivatives with
    quadratically extrapolated F_d at 2 us communication steps reach the error that
    held values give at 0.2 us, against the Model Exchange reference."""
    ref, r = derivative_runs
    err = {k: (abs(v["omega"] / ref - 1), abs(v["residual"] / v["contact"])) for k, v in r.items()}
    for k, (e_omega, e_energy) in err.items():
        print(f"h = {k[0] * 1e6:g} us, {k[1]}: omega_R error {100 * e_omega:.3f} %, "
              f"energy residual {100 * e_energy:.3f} % of the contact energy")
    held, fast, held_fast = err[(0.2e-6, "held")], err[(2e-6, "deriv2")], err[(2e-6, "held")]
    assert fast[0] < held[0] and fast[1] < held[1]
    # the derivatives do it, not the step: held values at 2 us are far off
    assert held_fast[0] > 5 * held[0] and held_fast[1] > 5 * held[1]
