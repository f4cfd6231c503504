"""Non-ideal waves, mirror symmetry, start-up, and the period-averaged mode."""
import numpy as np
import pytest

from oracle import IdealWave
from rated import ideal_inputs

F_S = 45e3
T_S = 1.0 / F_S


def _avg_steady(model, phi_m_deg, M_L, t_end=0.02, **extra):
    res = model.simulate(ideal_inputs(phi_m_deg=phi_m_deg, M_L=M_L, contact_mode=2, **extra),
                         output=["omega_R", "M_R", "F_Rz", "p_t"], fmi_type="CoSimulation",
                         stop_time=t_end, output_interval=1e-4)
    return {k: float(res[k][-1]) for k in ("omega_R", "M_R", "F_Rz", "p_t")}


def test_nonideal_wave_is_slower(model):
    ideal = _avg_steady(model, -90.0, 0.6)
    non = _avg_steady(model, -60.0, 0.6)
    print(f"M_L=0.6: ideal {ideal['omega_R']:.5f} rad/s, phi_m=-60 deg {non['omega_R']:.5f} rad/s")
    assert non["omega_R"] > 0
    assert non["omega_R"] < 0.99 * ideal["omega_R"]
    # the ideal one is still on the closed form in this mode
    assert ideal["omega_R"] == pytest.approx(IdealWave().omega_at_torque(0.6), rel=5e-3)


@pytest.mark.parametrize("phi_deg, rel", [(90.0, 1e-6), (60.0, 1e-4), (30.0, 1e-4)])
def test_phase_reversal_mirrors_speed(model, phi_deg, rel):
    """phi_m -> -phi_m with M_L -> -M_L gives omega_R -> -omega_R (the modes swap roles
    under x -> pi/(2k) - x, a carrier time shift only, invisible in the averages)."""
    fwd = _avg_steady(model, -phi_deg, 0.3)
    rev = _avg_steady(model, +phi_deg, -0.3)
    print(f"phi_m=-/+{phi_deg}: {fwd['omega_R']:.8f} / {rev['omega_R']:.8f} rad/s")
    assert fwd["omega_R"] > 0.5
    assert rev["omega_R"] == pytest.approx(-fwd["omega_R"], rel=rel)
    assert rev["p_t"] == pytest.approx(fwd["p_t"], rel=rel)


def test_start_up_from_rest(model):
    """From rest (omega_R = 0, axial equilibrium) the ideal-wave rotor runs up
    monotonically to the closed-form speed, with a first-order-like time constant
    J/|dM_R/domega| of a fraction of a millisecond."""
    M_L = 0.6
    res = model.simulate(ideal_inputs(M_L=M_L), output=["omega_R", "M_R"],
                         fmi_type="ModelExchange", solver="CVode", stop_time=0.01,
                         output_interval=2e-5, relative_tolerance=1e-6)
    t, w = res["time"], res["omega_R"]
    target = IdealWave().omega_at_torque(M_L)
    assert w[0] == 0.0
    # monotonic, no overshoot (to the integrator's tolerance, rtol 1e-6)
    assert np.all(np.diff(w) > -1e-5 * target), "run-up is not monotonic"
    assert np.max(w) < target * (1 + 1e-4)
    assert w[-1] == pytest.approx(target, rel=5e-3)
    t63 = t[np.argmax(w > 0.632 * w[-1])]
    t99 = t[np.argmax(w > 0.99 * w[-1])]
    print(f"start-up: t63 = {t63 * 1e3:.3f} ms, t99 = {t99 * 1e3:.3f} ms")
    assert 0.02e-3 < t63 < 2e-3
    assert t99 < 5e-3
    # while running up, the contact torque exceeds the load (it accelerates)
    assert np.all(res["M_R"][1:np.argmax(w > 0.9 * w[-1])] > M_L)


def test_still_stator_holds_the_load(model):
    """Self-locking: no vibration (w1_hat = w2_hat = 0), a holding load below
    mu F_N R_w: the rotor creeps at most v_lock / R_w."""
    res = model.simulate(ideal_inputs(M_L=1.0, w_hat=0.0), output=["omega_R", "M_R", "F_Rz"],
                         fmi_type="CoSimulation", stop_time=0.01, output_interval=1e-4)
    v_lock, R_w = 1e-4, 0.044
    assert np.all(np.abs(res["omega_R"]) <= 1.01 * v_lock / R_w)
    assert res["M_R"][-1] == pytest.approx(1.0, rel=1e-3)
    assert res["F_Rz"][-1] == pytest.approx(400.0, rel=1e-3)


def test_averaged_mode_matches_running_average(model):
    """Non-ideal wave (phi_m = -60 deg): the steady state of the period-averaged mode
    agrees with the running average of the instantaneous mode within 0.5 %."""
    M_L, t_end, periods = 0.6, 0.008, 40
    h = T_S / 16
    names = ["omega_R", "p_t", "F_Rz", "M_R", "p_n", "F_d1", "F_d2", "w_R"]
    sv = ideal_inputs(phi_m_deg=-60.0, M_L=M_L)
    inst = model.simulate(dict(sv, contact_mode=1), output=names, fmi_type="CoSimulation",
                          stop_time=t_end, output_interval=h)
    avg = model.simulate(dict(sv, contact_mode=2), output=names, fmi_type="CoSimulation",
                         stop_time=t_end, output_interval=h)
    t = inst["time"]
    last = t > t[-1] - periods * T_S + 1e-12
    assert last.sum() == 16 * periods
    ma = {k: float(np.mean(inst[k][last])) for k in names}
    end = {k: float(avg[k][-1]) for k in names}
    print("instantaneous running means:", ma)
    print("period-averaged at the end:  ", end)
    assert end["omega_R"] == pytest.approx(ma["omega_R"], rel=5e-3)
    assert end["p_t"] == pytest.approx(ma["p_t"], rel=5e-3)
    assert end["F_Rz"] == pytest.approx(ma["F_Rz"], rel=5e-3)
    assert end["M_R"] == pytest.approx(ma["M_R"], rel=5e-3)
    # the averaged mode's outputs have no ripple
    ta = avg["time"] > avg["time"][-1] - periods * T_S + 1e-12
    assert np.ptp(avg["F_Rz"][ta]) < 1e-3 * 400.0
    assert np.ptp(inst["F_Rz"][last]) > 10.0
    # p_n averages to ~0 against its instantaneous swing
    assert abs(ma["p_n"]) < 5e-3 * np.ptp(inst["p_n"][last])
    # F_d1, F_d2 of the averaged mode are the fundamentals of the instantaneous ones
    ph = 2 * np.pi * F_S * t[last]
    for k in ("F_d1", "F_d2"):
        y = inst[k][last]
        fund = 2 * np.mean(y * np.cos(ph)) * np.cos(ph) + 2 * np.mean(y * np.sin(ph)) * np.sin(ph)
        amp = np.max(np.abs(fund))
        err = np.max(np.abs(avg[k][ta] - fund))
        print(f"{k}: fundamental amplitude {amp:.3f} N, averaged-mode deviation {err:.4f} N")
        assert err < 5e-3 * amp


@pytest.mark.parametrize("phi_m_deg, contact_mode, h_long",
                         [(-90.0, 1, 1.0), (-60.0, 1, 1e-2), (-60.0, 2, 1.0)])
def test_long_communication_steps_match_millisecond_steps(model, phi_m_deg, contact_mode, h_long):
    """From 1 ms to long communication steps the result is the same within the
    tolerance: doSteps of h_long against doSteps of 1 ms, from rest, over 1 s.
    With the carrier ripple resolved (non-ideal wave, instantaneous contact)
    the long step is 10 ms (450 carrier periods): a 1 s step there needs more
    solver steps than the work budget of one doStep (see the next test)."""
    start = ideal_inputs(phi_m_deg=phi_m_deg, M_L=0.5, contact_mode=contact_mode)
    ends = []
    for h in (h_long, 1e-3):
        inst = model.slave(instance_name=f"long-{h}", **start)
        try:
            inst.run(1.0, h, ["omega_R"])
            ends.append(inst.get("omega_R", "w_R", "w_R_dot"))
        finally:
            inst.free()
    (w_long, x_long, v_long), (w_ms, x_ms, v_ms) = ends
    print(f"phi_m={phi_m_deg} mode {contact_mode}: omega_R {w_long:.9f} (1 s step) vs {w_ms:.9f} (1 ms steps)")
    assert w_ms > 2.0, "the rotor did not run up"
    tol = 1e-4  # the FMU's default tolerance
    assert abs(w_long - w_ms) <= 10 * tol * (1.0 + abs(w_ms))
    assert abs(x_long - x_ms) <= 10 * tol * (1e-6 + abs(x_ms))


def test_a_step_beyond_the_work_budget_is_discarded_and_can_be_retried(model):
    """One doStep of 1 s with the carrier resolved (45 000 periods, about a
    million solver steps) exceeds the work budget of a call: fmi2Discard, and
    fmi2LastSuccessfulTime says where the FMU stopped (FMI 2.0 section 4.2.3);
    from an FMU state saved before, shorter steps succeed."""
    from fmpy.fmi1 import FMICallException
    start = ideal_inputs(phi_m_deg=-60.0, M_L=0.5, contact_mode=1)
    inst = model.slave(instance_name="budget", **start)
    try:
        state = inst.raw.getFMUstate()
        with pytest.raises(FMICallException) as e:
            inst.raw.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
        assert e.value.status == 2  # fmi2Discard
        last = inst.raw.getRealStatus(2)  # fmi2LastSuccessfulTime
        assert 0.0 < last < 1.0
        assert inst.raw.getReal([model.vr["time"]])[0] == last
        inst.raw.setFMUstate(state)
        inst.raw.freeFMUstate(state)
        for k in range(3):
            inst.raw.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    finally:
        inst.free()
