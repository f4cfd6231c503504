"""The compliant contact layer (contact_law = 2, docs/contact-model.md section 11) through
the FMU.

The expected figures (docs/contact-model.md section 11.5): the no-load speed at
F_N = 400 N, the ideal wave
(phi_m = -90 deg, 0.98 um, 45 kHz), reached from rest in Co-Simulation:
5.45 rad/s for the rigid law (c_T/c_N = infinity), 4.685, 3.563 and 2.663 rad/s
for c_T/c_N = 1, 0.3, 0.1 (docs/contact-model.md section 11.5, the physics'
method and its brute-force reference agree on them). The tolerance (1e-3 of
the speed) fails a cT_k 2 % off (about 5e-3 at c_T/c_N = 0.3), and the
figures differ between the laws by 15 % and more. Then the power balance of
the periodic field p_t = M_R omega_R + P_fric in the FMU's own outputs, the
stick fraction, and the combinations the FMU refuses.
"""
import math

import pytest

from fmus import status_of
from rated import ideal_inputs

CN_K = 8.95e6
# c_T/c_N -> no-load speed, rad/s (docs/contact-model.md section 11.5)
NO_LOAD = {None: 5.453, 1.0: 4.685, 0.3: 3.563, 0.1: 2.663}
TOL = 1e-3


def law(ratio):
    """The parameters of the law: rigid for None, else compliant at c_T/c_N."""
    return {} if ratio is None else dict(contact_law=2, cT_k=ratio * CN_K)


def run_to_steady(model, ratio, t_end=0.03, h=1e-3, **extra):
    """From rest (omega_R = 0) to t_end in CS steps of h; the last values."""
    sv = ideal_inputs(**extra)
    sv.setdefault("contact_mode", 2)
    sv.update(law(ratio))
    names = ("omega_R", "M_R", "F_Rz", "p_t", "P_m", "P_fric", "stick_fraction", "v_h_hat")
    with model.slave(**sv) as inst:
        t, prev = 0.0, None
        while t < t_end - 1e-12:
            prev = inst.get("omega_R")
            inst.step(h)
            t += h
        out = dict(zip(names, inst.get(*names)))
    out["last_step_change"] = abs(out["omega_R"] - prev)
    return out


@pytest.mark.parametrize("ratio", list(NO_LOAD))
def test_no_load_speed_of_the_issue(model, ratio):
    end = run_to_steady(model, ratio)
    want = NO_LOAD[ratio]
    err = end["omega_R"] / want - 1.0
    print(f"c_T/c_N = {ratio or 'inf'}: omega_R = {end['omega_R']:.5f} rad/s, figure {want}, "
          f"error {err:+.2e}, stick fraction {end['stick_fraction']:.3f}")
    assert abs(err) < TOL
    assert end["last_step_change"] < 1e-6 * want, "not yet in steady state"
    assert abs(end["M_R"]) < 1e-6 and end["F_Rz"] == pytest.approx(400.0, rel=1e-6)
    if ratio is None:
        assert end["stick_fraction"] == 0.0
    else:
        assert 0.3 < end["stick_fraction"] <= 1.0


@pytest.mark.parametrize("mode", [2, 1])
def test_model_exchange_reaches_the_figure(model, mode):
    """The state derivatives of law 2 under FMPy's CVode (Model Exchange),
    averaged and (the ideal wave) instantaneous: the same no-load speed."""
    sv = dict(ideal_inputs(), contact_mode=mode, **law(0.3))
    res = model.simulate(sv, output=["omega_R", "stick_fraction"], fmi_type="ModelExchange",
                         solver="CVode", stop_time=0.03, output_interval=1e-3)
    assert float(res["omega_R"][-1]) == pytest.approx(NO_LOAD[0.3], rel=TOL)
    assert float(res["stick_fraction"][-1]) == pytest.approx(0.71, abs=0.01)


def test_a_slightly_wrong_stiffness_misses_the_figure(model):
    """The tolerance above can fail: cT_k 2 % off moves the speed by more."""
    end = run_to_steady(model, 0.3 * 1.02)
    assert abs(end["omega_R"] / NO_LOAD[0.3] - 1.0) > 2 * TOL


def test_instantaneous_ideal_wave_reaches_the_averaged_speed(model):
    """contact_mode = 1 with the ideal wave: the steady field of the wave
    frame at every instant, the same no-load speed as the average."""
    end = run_to_steady(model, 0.3, contact_mode=1)
    assert end["omega_R"] == pytest.approx(NO_LOAD[0.3], rel=TOL)


@pytest.mark.parametrize("ratio, mode, phi_deg, w2", [
    (None, 2, -90.0, 0.98e-6), (0.3, 2, -90.0, 0.98e-6), (0.3, 1, -90.0, 0.98e-6),
    (1.0, 2, -60.0, 0.98e-6), (0.1, 2, -60.0, 0.7e-6)])
def test_power_balance_under_load(model, ratio, mode, phi_deg, w2):
    """p_t = M_R omega_R + P_fric: the layer's stored energy is periodic (for
    the ideal wave constant), so the tangential input power is the
    mechanical power plus the friction loss, to the accuracy 1e-3
    (docs/contact-model.md section 11.4) of mu F_Rz v_h_hat (the loss is
    integrated on its own by the physics)."""
    end = run_to_steady(model, ratio, t_end=0.02, M_L=0.4, phi_m_deg=phi_deg, w2_hat=w2,
                        contact_mode=mode)
    tol = 1e-3 * 0.12 * end["F_Rz"] * end["v_h_hat"]
    gap = end["p_t"] - end["P_m"] - end["P_fric"]
    print(f"{ratio} {mode} {phi_deg}: p_t {end['p_t']:.4f} W, P_m {end['P_m']:.4f} W, "
          f"P_fric {end['P_fric']:.4f} W, gap {gap / tol:.2e} of the tolerance")
    assert abs(gap) <= tol
    assert end["P_fric"] > 0.0 and end["P_m"] > 0.0
    assert end["M_R"] == pytest.approx(0.4, rel=1e-4)


def test_stick_fraction_grows_as_the_layer_softens(model):
    fractions = [run_to_steady(model, r, t_end=0.02, M_L=0.4)["stick_fraction"]
                 for r in (None, 1.0, 0.3, 0.1)]
    assert fractions[0] == 0.0
    assert fractions == sorted(fractions) and fractions[-1] <= 1.0


@pytest.mark.parametrize("start, words", [
    (dict(contact_law=2, excitation=2), ("contact_law", "excitation")),
    (dict(contact_law=2, phi_m=-1.0), ("contact_law", "contact_mode", "phi_m")),
])
def test_refused_combinations_name_the_parameters(model, start, words):
    messages = []
    inst = model.instantiate(messages=messages, logging_on=True)
    try:
        inst.set(**start)
        inst.raw.setupExperiment()
        inst.raw.enterInitializationMode()
        status, _ = status_of(inst.raw.exitInitializationMode)
        assert status == 3
        errors = [m for s, _, m in messages if s == 3]
        assert any(all(w in m for w in words) for m in errors), errors
    finally:
        inst.free(terminate=False)


def test_the_sweep_takes_the_law_by_name(model, tmp_path):
    """pack/sweep --set contact_law=2 --set cT_k=...: one point run directly
    (no cluster) lands on the figure; the grid's own variables are refused,
    and so is a re-run into the same --out with another set-up."""
    import sweep
    fixed = sweep.parse_fixed(["contact_law=2", f"cT_k={0.3 * CN_K!r}"])
    assert fixed == dict(contact_law=2, cT_k=0.3 * CN_K)
    point = dict(w_hat=0.98e-6, F_N=400.0, phi_m_deg=-90.0, load=0.0, M_L=0.0)
    r = sweep.run_point(model, point, fixed=fixed)
    assert r["omega_R"] == pytest.approx(NO_LOAD[0.3], rel=TOL)
    with pytest.raises(SystemExit):
        sweep.parse_fixed(["F_N=300"])
    sweep.check_fixed(str(tmp_path), fixed)
    with pytest.raises(SystemExit):
        sweep.check_fixed(str(tmp_path), {})
