"""Model Exchange under forward Euler: the step limit of the axial contact mode.

Linearised at its equilibrium the axial mode is m_R s^2 + d_Z s + k_c = 0 with the
contact stiffness k_c = -dF_Rz/dw_R = 2 n (c_N/k) q, q = k x0 (9). Forward Euler is
stable while |1 + h lambda| < 1 for both eigenvalues, i.e. h < -2 Re(lambda)/|lambda|^2
= (d_Z/m_R)/(k_c/m_R) = d_Z/k_c: 4.65 us with the default parameters at F_N = 400 N.
Below it the rotor lands on the closed-form speed (13); above it the axial mode grows
(here from an axial offset of 0.02 um) and the run ends elsewhere or not at all.
The Euler loop is this test's own, on pack/fmus.py's Model Exchange state vector;
above the limit the FMU logs one message in logExplicitStability, below it none.
"""
import math

import numpy as np
import pytest

from oracle import TABLE_I, IdealWave, contact_half_length

M_R, D_Z, F_N, W_HAT = 0.1, 2000.0, 400.0, 0.98e-6
T_END = 30e-3


def euler_limit():
    q = contact_half_length(F_N, W_HAT, TABLE_I["n"], TABLE_I["cN_k"])
    k_c = 2 * TABLE_I["n"] * TABLE_I["cN_k"] * q
    lam = np.roots([M_R, D_Z, k_c])
    h = float(min(-2 * l.real / abs(l) ** 2 for l in lam))
    assert h == pytest.approx(D_Z / k_c, rel=1e-12)
    return h, k_c, lam


def euler(model, h, messages=None):
    f = model.model("euler", phi_m=-math.pi / 2, logging_on=messages is not None,
                    messages=messages)
    order = model.state_names
    x = f.states()
    x[order.index("w_R")] += 0.02e-6  # off the axial equilibrium: the mode is excited
    f.set_states(x)
    omega = math.nan
    try:
        for i in range(int(round(T_END / h))):
            x = x + h * f.derivatives()
            f.set_time((i + 1) * h)
            f.set_states(x)
        omega = x[order.index("omega_R")]
    except Exception:  # noqa: BLE001 - the FMU refusing a diverged state is a failure too
        pass
    f.free(terminate=False)
    return omega


def test_the_limit_is_d_z_over_the_contact_stiffness():
    h, k_c, lam = euler_limit()
    print(f"k_c = {k_c:.4e} N/m, eigenvalues {lam[0]:.5g}, {lam[1]:.5g} 1/s "
          f"({abs(lam[0]) / 2 / math.pi:.0f} Hz, damping {-lam[0].real / abs(lam[0]):.3f}): "
          f"forward Euler needs h < d_Z/k_c = {h * 1e6:.3f} us")
    assert 4.6e-6 < h < 4.7e-6  # the figure the README and modelDescription.xml state


@pytest.mark.parametrize("factor", [0.5, 0.95, 1.05, 2.0])
def test_euler_lands_on_the_closed_form_only_below_the_limit(model, factor):
    h_lim = euler_limit()[0]
    h = factor * h_lim
    messages = []
    omega = euler(model, h, messages)
    warned = [m for m in messages if m[1] == "logExplicitStability"]
    want = IdealWave(F_N=F_N, w_hat=W_HAT).omega_at_torque(0.0)
    print(f"Euler h = {h * 1e6:.3f} us ({factor} x limit): omega_R = {omega:.6f} rad/s, "
          f"closed form {want:.6f}")
    print("  logExplicitStability:", [m[2][:160] for m in warned])
    if factor < 1:
        # a steady state of the ODE is a fixed point of Euler: no O(h) error left
        assert omega == pytest.approx(want, rel=1e-6)
        assert warned == []
    else:
        assert not abs(omega / want - 1) < 1e-2
        # the FMU saw the forward Euler steps above its limit diverge
        # (docs/importers.md, logExplicitStability)
        assert len(warned) == 1, warned
