"""Ideal wave run to steady state against the closed form of §8, eq. (13), (14).

phi_m = -90 deg, w1_hat = w2_hat = 0.98 um, F_N = 400 N, f_s = 45 kHz: the rotor turns
positive, the load M_L > 0 brakes it. In steady state M_R = M_L and F_Rz = F_N, so
omega_R must be the root of M_R(v) = M_L of the closed form.
"""
import math

import pytest

from oracle import IdealWave
from rated import ideal_inputs

W_HAT = 0.98e-6
LOADS = [0.3, 0.6, 0.9, 1.2]
TOL = 5e-3  # 0.5 % on the speed
OUT = ["omega_R", "M_R", "F_Rz", "p_t", "P_m", "kx_0", "d_sp", "w_hat", "v_h_hat",
       "speed_rpm", "kx_c"]
T_END = 0.02  # mechanical time constant here J/|dM/domega| ~ 0.3 ms; axial mode ~0.1 ms

ORACLE = IdealWave(F_N=400.0, w_hat=W_HAT)
WRONG = IdealWave(F_N=400.0, w_hat=W_HAT * 1.02)  # a 2 % wrong amplitude

RUNS = {
    "ME-CVode": dict(fmi_type="ModelExchange", solver="CVode", output_interval=1e-4),
    "CS": dict(fmi_type="CoSimulation", output_interval=1e-4),
    "CS-averaged": dict(fmi_type="CoSimulation", output_interval=1e-4, contact_mode=2),
}

MEASURED = {}


def _steady(model, how, M_L, phi_m_deg=-90.0):
    kw = dict(RUNS[how])
    sv = ideal_inputs(phi_m_deg=phi_m_deg, M_L=M_L, w_hat=W_HAT)
    if "contact_mode" in kw:
        sv["contact_mode"] = kw.pop("contact_mode")
    res = model.simulate(sv, output=OUT, stop_time=T_END, **kw)
    return {name: float(res[name][-1]) for name in OUT}, res


@pytest.mark.parametrize("how", list(RUNS))
@pytest.mark.parametrize("M_L", LOADS)
def test_steady_speed_matches_closed_form(model, how, M_L):
    end, res = _steady(model, how, M_L)
    omega_cf = ORACLE.omega_at_torque(M_L)
    omega = end["omega_R"]
    MEASURED[(how, M_L)] = omega
    err = omega / omega_cf - 1.0
    print(f"{how} M_L={M_L}: omega_R={omega:.6f} rad/s, closed form {omega_cf:.6f}, "
          f"error {100 * err:+.2e} %")
    assert abs(err) < TOL, f"omega_R = {omega} rad/s vs closed form {omega_cf} rad/s"
    # the oracle can fail: a 2 % wrong amplitude moves the closed form by more than TOL
    assert abs(omega / WRONG.omega_at_torque(M_L) - 1.0) > TOL

    # steady state reached: the last 2 ms move the speed by < 0.01 %
    t = res["time"]
    i2 = int((t < T_END - 0.002).sum())
    assert abs(res["omega_R"][i2] / omega - 1.0) < 1e-4
    # the rest of the steady state
    assert end["M_R"] == pytest.approx(M_L, rel=1e-3)
    assert end["F_Rz"] == pytest.approx(400.0, rel=1e-3)
    assert end["P_m"] == pytest.approx(end["M_R"] * omega, rel=1e-9)
    assert end["kx_0"] == pytest.approx(ORACLE.q, rel=1e-3)
    assert end["d_sp"] == 1.0
    assert end["w_hat"] == pytest.approx(W_HAT, rel=1e-9)
    assert end["v_h_hat"] == pytest.approx(ORACLE.v_h_hat, rel=1e-9)
    assert end["speed_rpm"] == pytest.approx(omega * 30.0 / math.pi, rel=1e-9)
    # tangential input power through the efficiency (14)
    v = omega * ORACLE.R_w / ORACLE.v_h_hat
    assert end["P_m"] / end["p_t"] == pytest.approx(ORACLE.efficiency(v), rel=TOL)


def test_model_exchange_euler_steady_speed(model):
    """Explicit Euler with a small fixed step lands on the same steady state."""
    M_L = 0.6
    res = model.simulate(ideal_inputs(M_L=M_L, w_hat=W_HAT), output=["omega_R", "M_R"],
                         fmi_type="ModelExchange", solver="Euler", step_size=1e-6,
                         stop_time=0.006, output_interval=1e-6)  # the Euler step, see test_basic
    omega_cf = ORACLE.omega_at_torque(M_L)
    omega = float(res["omega_R"][-1])
    print(f"ME-Euler M_L={M_L}: omega_R={omega:.6f}, closed form {omega_cf:.6f}")
    assert abs(omega / omega_cf - 1.0) < TOL
    assert abs(omega / WRONG.omega_at_torque(M_L) - 1.0) > TOL


@pytest.mark.parametrize("M_L", [0.6])
def test_mirror_ideal(model, M_L):
    """phi_m -> -phi_m (with the load reversed) mirrors the speed: the paper's sign,
    phi_m = +90 deg turns the rotor negative."""
    pos, _ = _steady(model, "CS-averaged", M_L, phi_m_deg=-90.0)
    neg, _ = _steady(model, "CS-averaged", -M_L, phi_m_deg=+90.0)
    assert pos["omega_R"] > 0 and neg["omega_R"] < 0
    assert neg["omega_R"] == pytest.approx(-pos["omega_R"], rel=1e-6)
    assert neg["M_R"] == pytest.approx(-pos["M_R"], rel=1e-6)
    assert neg["d_sp"] == -1.0
