"""f_s as a continuous input: the carrier phase theta = theta(t0) + int 2 pi f_s dt.

A frequency ramp run three ways must give one trajectory:
  CS, excitation = 1, f_s set at each communication point with its slope
      (fmi2SetRealInputDerivatives, order 1: exact for a ramp);
  ME, excitation = 1, the importer's RK4 carrying theta as the 4th state;
  CS, excitation = 2, the modal inputs w1, w2, w1_dot, w2_dot computed here from
      the closed-form phase, with their first and second derivatives.
Plus: no phase jump at a step of f_s, and the ideal-wave steady speed (13) with
v_h_hat proportional to f_s at each stair of a staircase.
The FMU through pack/fmus.py (the `model` fixture); the RK4 loop is this test's own.
"""
import math

import numpy as np
import pytest

from oracle import IdealWave

F0, RATE = 45e3, -2.5e6  # f_s(t) = F0 + RATE t: 45 -> 40 kHz in 2 ms
T_END = 2e-3
PHI_M = -math.pi / 3  # non-ideal wave: the contact depends on the phase
W_HAT = 0.98e-6
M_L = 0.3
TOL = 1e-6


def theta(t):
    return 2 * math.pi * (F0 * t + 0.5 * RATE * t * t)


def start(model, me, name, **values):
    """An instance at the tolerance TOL: Model Exchange if me, else Co-Simulation."""
    return (model.model if me else model.slave)(name, tolerance=TOL, **values)


def common(w_r):
    return dict(phi_m=PHI_M, M_L=M_L, equilibrium_start=False, w_R=w_r)


def cs_sinusoidal(model, w_r, h=1e-5, ramp=True):
    f = start(model, False, "cs-ramp", **common(w_r))
    out = []
    for i in range(int(round(T_END / h))):
        t = i * h
        if ramp:
            f.set(f_s=F0 + RATE * t)
            f.set_input_derivatives(("f_s",), 1, [RATE])
        f.step(h, t)
        out.append(f.get("omega_R", "w_R", "theta"))
    f.free()
    return np.array(out)


def modal(t, ph):
    """w, w_dot of one mode at phase theta + ph, and their first two derivatives."""
    th, th1, th2 = theta(t) + ph, 2 * math.pi * (F0 + RATE * t), 2 * math.pi * RATE
    s, c = math.sin(th), math.cos(th)
    w = W_HAT * np.array([s, th1 * c, th2 * c - th1 ** 2 * s])
    w_dot = W_HAT * np.array([th1 * c, th2 * c - th1 ** 2 * s, -3 * th1 * th2 * s - th1 ** 3 * c])
    return w, w_dot


def cs_modal(model, w_r, h=5e-7):
    names = ("w1", "w2", "w1_dot", "w2_dot")

    def inputs(t):
        (w1, v1), (w2, v2) = modal(t, 0.0), modal(t, PHI_M)
        return [w1, w2, v1, v2]

    x0 = [q[0] for q in inputs(0.0)]
    f = start(model, False, "cs-modal", excitation=2, **dict(zip(names, x0)), **common(w_r))
    out, every = [], int(round(1e-5 / h))
    for i in range(int(round(T_END / h))):
        t = i * h
        q = inputs(t)
        f.set_reals(names, [x[0] for x in q])
        f.set_input_derivatives(names + names, [1] * 4 + [2] * 4,
                                [x[1] for x in q] + [x[2] for x in q])
        f.step(h, t)
        if (i + 1) % every == 0:
            out.append(f.get("omega_R", "w_R"))
    f.free()
    return np.array(out)


def me_rk4(model, w_r, h=2.5e-7):
    f = start(model, True, "me-ramp", **common(w_r))
    order = model.state_names
    assert order[3] == "theta"
    y = f.states()

    def der(t, y):
        f.set_time(t)
        f.set(f_s=F0 + RATE * t)
        f.set_states(y)
        return f.derivatives()

    out, every = [], int(round(1e-5 / h))
    for i in range(int(round(T_END / h))):
        t = i * h
        k1 = der(t, y)
        k2 = der(t + h / 2, y + h / 2 * k1)
        k3 = der(t + h / 2, y + h / 2 * k2)
        k4 = der(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (i + 1) % every == 0:
            out.append([y[order.index("omega_R")], y[order.index("w_R")], y[3]])
    f.free()
    return np.array(out)


@pytest.fixture(scope="module")
def ramp_runs(model):
    f = start(model, False, "w_R0", phi_m=PHI_M)
    w_r = f.get("w_R")  # the axial equilibrium of the sinusoidal wave
    f.free()
    return dict(cs=cs_sinusoidal(model, w_r), me=me_rk4(model, w_r), modal=cs_modal(model, w_r),
                held=cs_sinusoidal(model, w_r, ramp=False))


def test_ramp_same_trajectory_in_cs_me_and_through_the_modal_inputs(ramp_runs):
    cs, me, mo, held = (ramp_runs[k] for k in ("cs", "me", "modal", "held"))
    t = np.arange(1, len(cs) + 1) * 1e-5
    # the phase the FMU integrated is the closed form
    th = np.array([theta(x) for x in t])
    assert np.max(np.abs(np.mod(cs[:, 2] - th + math.pi, 2 * math.pi) - math.pi)) < 1e-9
    assert np.max(np.abs(me[:, 2] - th)) < 1e-9 * th[-1]
    scale = np.max(np.abs(cs[:, 0]))
    d_me = np.max(np.abs(me[:, 0] - cs[:, 0])) / scale
    d_mo = np.max(np.abs(mo[:, 0] - cs[:, 0])) / scale
    d_held = np.max(np.abs(held[:, 0] - cs[:, 0])) / scale
    w_scale = np.max(np.abs(cs[:, 1]))
    dw_me = np.max(np.abs(me[:, 1] - cs[:, 1])) / w_scale
    dw_mo = np.max(np.abs(mo[:, 1] - cs[:, 1])) / w_scale
    print(f"omega_R end: CS {cs[-1, 0]:.6f}, ME {me[-1, 0]:.6f}, modal {mo[-1, 0]:.6f}, "
          f"f_s held {held[-1, 0]:.6f} rad/s; max |d omega_R|/max|omega_R|: ME {d_me:.2e}, "
          f"modal {d_mo:.2e}, held {d_held:.2e}; max |d w_R|/max|w_R|: ME {dw_me:.2e}, "
          f"modal {dw_mo:.2e}")
    assert d_me < 1e-4 and d_mo < 1e-4
    assert dw_me < 1e-4 and dw_mo < 1e-4
    # the ramp matters: holding f_s at 45 kHz is far outside that tolerance
    assert d_held > 100 * max(d_me, d_mo)


def test_no_phase_jump_at_a_step_of_f_s(model):
    f = start(model, False, "step", phi_m=PHI_M, contact_mode=2)
    refs = ("theta", "F_d1", "F_d1_sin", "F_d1_cos")
    h, t = 1e-6, 0.0
    for _ in range(1000):
        f.step(h, t)
        t += h
    th_before, fd1_before, s, c = f.get(*refs)
    assert fd1_before == pytest.approx(s * math.sin(th_before) + c * math.cos(th_before), abs=1e-9)
    f.set(f_s=38.3e3)
    th_set = f.get(*refs)[0]
    assert th_set == th_before  # setting f_s does not move the phase
    f.step(h, t)
    th_after, fd1_after = f.get(*refs)[:2]
    want = th_before + 2 * math.pi * 38.3e3 * h
    jump = abs(math.remainder(th_after - want, 2 * math.pi))
    # the old phase omega_s t would have jumped by 2 pi (45 - 38.3) kHz t = 13.4 pi rad here
    old_jump = abs(math.remainder(2 * math.pi * (38.3e3 - 45e3) * t, 2 * math.pi))
    print(f"theta after the step: {th_after:.15f} (reduced modulo 2 pi), closed form "
          f"{math.remainder(want, 2 * math.pi):.15f}: off by {jump:.1e} rad; "
          f"omega_s t would have jumped {old_jump:.2f} rad")
    assert 0.0 <= th_after < 2 * math.pi
    assert jump < 1e-9 and old_jump > 0.1
    # F_d1 turns on smoothly with the phase: one step of 1 us at 38.3 kHz moves it
    # by at most |F_d1| * 2 pi f_s h (0.24 of its amplitude), not a jump
    amp = math.hypot(s, c)
    assert abs(fd1_after - fd1_before) < 1.05 * amp * 2 * math.pi * 38.3e3 * h
    f.free()


@pytest.mark.parametrize("mode", [1, 2])
def test_steady_speed_follows_13_on_a_staircase_of_f_s(model, mode):
    f = start(model, False, "stairs", phi_m=-math.pi / 2, M_L=0.5, contact_mode=mode)
    t, h = 0.0, 1e-3
    for f_s in (45e3, 40e3, 30e3, 50e3):
        f.set(f_s=f_s)
        for _ in range(40):
            f.step(h, t)
            t += h
        omega, v_h = f.get("omega_R", "v_h_hat")
        want = IdealWave(F_N=400.0, w_hat=W_HAT, f_s=f_s)
        print(f"contact_mode {mode}, f_s = {f_s / 1e3:.0f} kHz: omega_R = {omega:.6f} rad/s, "
              f"(13) {want.omega_at_torque(0.5):.6f}; v_h_hat {v_h:.6f} m/s")
        assert v_h == pytest.approx(want.v_h_hat, rel=1e-12)
        assert omega == pytest.approx(want.omega_at_torque(0.5), rel=1e-4)
        # at 45 kHz the speed would be another: the check can fail
        if f_s != 45e3:
            other = IdealWave(F_N=400.0, w_hat=W_HAT).omega_at_torque(0.5)
            assert abs(omega / other - 1) > 1e-2
    f.free()
