"""f_s as a continuous input: the carrier phase theta = theta(t0) + int 2 pi f_s dt.

A frequency ramp run three ways must give one trajectory:
  CS, excitation = 1, f_s set at each communication point with its slope
      (fmi2SetRealInputDerivatives, order 1: exact for a ramp);
  ME, excitation = 1, the importer's RK4 carrying theta as the 4th state;
  CS, excitation = 2, the modal inputs w1, w2, w1_dot, w2_dot computed here from
      the closed-form phase, with their first and second derivatives.
Plus: no phase jump at a step of f_s, and the ideal-wave steady speed (13) with
v_h_hat proportional to f_s at each stair of a staircase.
Uses fmpy directly.
"""
import math
import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2Real

from oracle import IdealWave

ROOT = Path(__file__).resolve().parents[2]
FMU = Path(os.environ.get("USMCONTACT_FMU", ROOT / "target" / "fmu" / "USMContact.fmu"))

F0, RATE = 45e3, -2.5e6  # f_s(t) = F0 + RATE t: 45 -> 40 kHz in 2 ms
T_END = 2e-3
PHI_M = -math.pi / 3  # non-ideal wave: the contact depends on the phase
W_HAT = 0.98e-6
M_L = 0.3
TOL = 1e-6


@pytest.fixture(scope="module")
def fmu():
    d = extract(str(FMU))
    md = read_model_description(d)
    return d, md, {v.name: v.valueReference for v in md.modelVariables}


def theta(t):
    return 2 * math.pi * (F0 * t + 0.5 * RATE * t * t)


def start(fmu, cls, name, **values):
    d, md, vr = fmu
    f = cls(guid=md.guid, unzipDirectory=d, modelIdentifier="USMContact", instanceName=name)
    f.instantiate()
    for k, x in values.items():
        if k in ("excitation", "contact_mode"):
            f.setInteger([vr[k]], [int(x)])
        elif k == "equilibrium_start":
            f.setBoolean([vr[k]], [bool(x)])
        else:
            f.setReal([vr[k]], [float(x)])
    f.setupExperiment(tolerance=TOL, startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    return f


def common(w_r):
    return dict(phi_m=PHI_M, M_L=M_L, equilibrium_start=False, w_R=w_r)


def cs_sinusoidal(fmu, w_r, h=1e-5, ramp=True):
    vr = fmu[2]
    f = start(fmu, FMU2Slave, "cs-ramp", **common(w_r))
    out = []
    for i in range(int(round(T_END / h))):
        t = i * h
        if ramp:
            f.setReal([vr["f_s"]], [F0 + RATE * t])
            f.setRealInputDerivatives([vr["f_s"]], [1], [RATE])
        f.doStep(t, h)
        out.append(f.getReal([vr["omega_R"], vr["w_R"], vr["theta"]]))
    f.terminate()
    f.freeInstance()
    return np.array(out)


def modal(t, ph):
    """w, w_dot of one mode at phase theta + ph, and their first two derivatives."""
    th, th1, th2 = theta(t) + ph, 2 * math.pi * (F0 + RATE * t), 2 * math.pi * RATE
    s, c = math.sin(th), math.cos(th)
    w = W_HAT * np.array([s, th1 * c, th2 * c - th1 ** 2 * s])
    w_dot = W_HAT * np.array([th1 * c, th2 * c - th1 ** 2 * s, -3 * th1 * th2 * s - th1 ** 3 * c])
    return w, w_dot


def cs_modal(fmu, w_r, h=5e-7):
    vr = fmu[2]
    names = ["w1", "w2", "w1_dot", "w2_dot"]
    refs = [vr[k] for k in names]

    def inputs(t):
        (w1, v1), (w2, v2) = modal(t, 0.0), modal(t, PHI_M)
        return [w1, w2, v1, v2]

    x0 = [q[0] for q in inputs(0.0)]
    f = start(fmu, FMU2Slave, "cs-modal", excitation=2, **dict(zip(names, x0)), **common(w_r))
    out, every = [], int(round(1e-5 / h))
    for i in range(int(round(T_END / h))):
        t = i * h
        q = inputs(t)
        f.setReal(refs, [x[0] for x in q])
        f.setRealInputDerivatives(refs + refs, [1] * 4 + [2] * 4,
                                  [x[1] for x in q] + [x[2] for x in q])
        f.doStep(t, h)
        if (i + 1) % every == 0:
            out.append(f.getReal([vr["omega_R"], vr["w_R"]]))
    f.terminate()
    f.freeInstance()
    return np.array(out)


def me_rk4(fmu, w_r, h=2.5e-7):
    _, md, vr = fmu
    f = start(fmu, FMU2Model, "me-ramp", **common(w_r))
    f.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    order = [d.variable.derivative.name for d in md.derivatives]
    assert order[3] == "theta"
    x = (fmi2Real * nx)()
    dx = (fmi2Real * nx)()
    f.getContinuousStates(x, nx)
    y = np.array(x[:])

    def der(t, y):
        f.setTime(t)
        f.setReal([vr["f_s"]], [F0 + RATE * t])
        f.setContinuousStates((fmi2Real * nx)(*y), nx)
        f.getDerivatives(dx, nx)
        return np.array(dx[:])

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
    f.terminate()
    f.freeInstance()
    return np.array(out)


@pytest.fixture(scope="module")
def ramp_runs(fmu):
    vr = fmu[2]
    f = start(fmu, FMU2Slave, "w_R0", phi_m=PHI_M)
    w_r = f.getReal([vr["w_R"]])[0]  # the axial equilibrium of the sinusoidal wave
    f.freeInstance()
    return dict(cs=cs_sinusoidal(fmu, w_r), me=me_rk4(fmu, w_r), modal=cs_modal(fmu, w_r),
                held=cs_sinusoidal(fmu, w_r, ramp=False))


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


def test_no_phase_jump_at_a_step_of_f_s(fmu):
    vr = fmu[2]
    f = start(fmu, FMU2Slave, "step", phi_m=PHI_M, contact_mode=2)
    refs = [vr[k] for k in ("theta", "F_d1", "F_d1_sin", "F_d1_cos")]
    h, t = 1e-6, 0.0
    for _ in range(1000):
        f.doStep(t, h)
        t += h
    th_before, fd1_before, s, c = f.getReal(refs)
    assert fd1_before == pytest.approx(s * math.sin(th_before) + c * math.cos(th_before), abs=1e-9)
    f.setReal([vr["f_s"]], [38.3e3])
    th_set = f.getReal(refs)[0]
    assert th_set == th_before  # setting f_s does not move the phase
    f.doStep(t, h)
    th_after, fd1_after = f.getReal(refs)[:2]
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
    f.freeInstance()


@pytest.mark.parametrize("mode", [1, 2])
def test_steady_speed_follows_13_on_a_staircase_of_f_s(fmu, mode):
    vr = fmu[2]
    f = start(fmu, FMU2Slave, "stairs", phi_m=-math.pi / 2, M_L=0.5, contact_mode=mode)
    t, h = 0.0, 1e-3
    for f_s in (45e3, 40e3, 30e3, 50e3):
        f.setReal([vr["f_s"]], [f_s])
        for _ in range(40):
            f.doStep(t, h)
            t += h
        omega, v_h = f.getReal([vr["omega_R"], vr["v_h_hat"]])
        want = IdealWave(F_N=400.0, w_hat=W_HAT, f_s=f_s)
        print(f"contact_mode {mode}, f_s = {f_s / 1e3:.0f} kHz: omega_R = {omega:.6f} rad/s, "
              f"(13) {want.omega_at_torque(0.5):.6f}; v_h_hat {v_h:.6f} m/s")
        assert v_h == pytest.approx(want.v_h_hat, rel=1e-12)
        assert omega == pytest.approx(want.omega_at_torque(0.5), rel=1e-4)
        # at 45 kHz the speed would be another: the check can fail
        if f_s != 45e3:
            other = IdealWave(F_N=400.0, w_hat=W_HAT).omega_at_torque(0.5)
            assert abs(omega / other - 1) > 1e-2
    f.freeInstance()
