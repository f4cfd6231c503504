"""The FMU validates and runs in every interface fmpy offers."""
import math

from fmpy.validation import validate_fmu
import numpy as np
import pytest

from rated import ideal_inputs

OUT = ["omega_R", "M_R", "F_Rz", "p_t", "F_d1", "F_d2", "w_R"]


def test_validate_fmu(fmu_path):
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_model_description_contract(model):
    """The interface's names, causalities, states and units (README, Variables; in full
    docs/parameters.md) are all there."""
    md = model.md
    assert md.fmiVersion == "2.0"
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "USMContact"
    want = {
        "parameter": ["n", "a", "cN_k", "R_w", "mu", "m_R", "d_Z", "J", "v_lock",
                      "excitation", "contact_mode", "equilibrium_start"],
        "input": ["F_N", "M_L", "w1_hat", "w2_hat", "phi_m", "w1", "w2", "w1_dot", "w2_dot",
                  "f_s"],
        "output": ["omega_R", "M_R", "F_Rz", "p_t", "F_d1", "F_d2",
                   "F_d1_sin", "F_d1_cos", "F_d2_sin", "F_d2_cos"],
        "local": ["w_R", "w_R_dot", "p_n", "P_m", "kx_0", "kx_c", "d_sp", "w_hat",
                  "v_h_hat", "speed_rpm", "theta"],
    }
    for causality, names in want.items():
        for name in names:
            assert name in model.var, name
            assert model.var[name].causality == causality, (name, model.var[name].causality)
    states = sorted(d.variable.name for d in md.derivatives)
    assert states == ["der(omega_R)", "der(theta)", "der(w_R)", "der(w_R_dot)"]
    units = {"F_N": "N", "M_L": "N.m", "w1_hat": "m", "phi_m": "rad", "omega_R": "rad/s",
             "M_R": "N.m", "p_t": "W", "w_R": "m"}
    for name, unit in units.items():
        assert model.var[name].unit == unit, name


def _check_run(res, t_end):
    assert res["time"][-1] == pytest.approx(t_end, rel=1e-9)
    for name in OUT:
        assert np.all(np.isfinite(res[name])), name
    # phi_m = -90 deg turns the rotor positive, and the axial force carries F_N
    assert res["omega_R"][-1] > 1.0
    assert res["F_Rz"][-1] == pytest.approx(400.0, rel=1e-3)


def test_model_exchange_cvode(model):
    res = model.simulate(ideal_inputs(M_L=0.6), output=OUT, fmi_type="ModelExchange",
                         solver="CVode", stop_time=0.005, output_interval=5e-5)
    _check_run(res, 0.005)


def test_model_exchange_euler(model):
    # explicit Euler: stable below h ~ 2 zeta / omega_axial ~ 5 us; take 1 us.
    # fmpy's Euler steps from output point to output point (step_size only has to
    # divide output_interval), so the output interval is the Euler step.
    res = model.simulate(ideal_inputs(M_L=0.6), output=OUT, fmi_type="ModelExchange",
                         solver="Euler", step_size=1e-6, stop_time=0.005, output_interval=1e-6)
    _check_run(res, 0.005)


@pytest.mark.parametrize("contact_mode", [1, 2], ids=["instantaneous", "period_averaged"])
def test_co_simulation(model, contact_mode):
    res = model.simulate(ideal_inputs(M_L=0.6, contact_mode=contact_mode), output=OUT,
                         fmi_type="CoSimulation", stop_time=0.005, output_interval=5e-5)
    _check_run(res, 0.005)


def test_co_simulation_nonideal_instantaneous_ripple(model):
    """A non-ideal wave ripples at 2 f_s in instantaneous mode: the internal solver
    resolves it (F_Rz swings, its mean carries F_N)."""
    f_s = 45e3
    res = model.simulate(ideal_inputs(phi_m_deg=-60.0, M_L=0.3), output=OUT,
                         fmi_type="CoSimulation", stop_time=0.004,
                         output_interval=1.0 / f_s / 16)
    t, F = res["time"], res["F_Rz"]
    last = t > t[-1] - 20.0 / f_s + 1e-12
    assert np.ptp(F[last]) > 10.0  # visible ripple
    assert np.mean(F[last]) == pytest.approx(400.0, rel=5e-3)
    assert np.all(np.isfinite(res["omega_R"])) and res["omega_R"][-1] > 0


def test_start_time_sets_carrier_phase(model):
    """Sinusoidal excitation uses the FMU's own time: started at t0 = T_s/4 the ideal
    wave has turned by a quarter period, so the modal reaction (F_d1, F_d2) of the same
    contact (rotor at rest, axial equilibrium) is the one at t0 = 0 rotated by 90 deg."""
    T = 1.0 / 45e3
    fd = []
    for t0 in (0.0, T / 4):
        inst = model.slave("t0", start_time=t0, **ideal_inputs())
        try:
            fd.append(inst.get("F_d1", "F_d2"))
        finally:
            inst.free()
    (a1, a2), (c1, c2) = fd
    mag_a, mag_c = math.hypot(a1, a2), math.hypot(c1, c2)
    assert mag_a > 100.0
    assert mag_c == pytest.approx(mag_a, rel=1e-6)
    assert abs(a1 * c1 + a2 * c2) / (mag_a * mag_c) < 1e-6
