"""The paper's control schemes around USMDrive (docs/drive.md, "USMDrive right at any
step, and the paper's control schemes"; pack/drivesim/schemes.py),
each closed loop checked on what it is for, in about 10 s:

- scheme 1, speed by V_dc sampled at 1 ms: one 1 ms doStep per sample and
  ten 0.1 ms doSteps per sample give the same trajectory within 1e-3 of
  its peak (the FMU's error control inside each doStep), and no ringing:
  after each reference step an overshoot under 1 % and no zero crossing of
  the error after the rise (hysteresis 1e-3 of the step), the reference
  reached to 1e-6 before the next step; after the load step the speed back
  at its reference;
- scheme 2, speed by f_s: the loop holds its reference with f_s above the
  loaded resonance, and a higher speed takes a lower f_s (the sign of the loop);
- scheme 5, a position step forward and back by phi_R: the angle reached
  within 1e-2 of the step, overshoot under 2 %, the way back through the
  reversed travelling wave (phase_shift +90 deg, omega_R < 0);
- schemes 3 (frequency tracking on the sensor amplitude) and 4 (the unsymmetric stator and the
  wave-symmetry control), pack/drivesim/schemes_stator.py: skipped, naming
  the variables, while USMDrive lacks the stator-as-built variables.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "pack"))
from drivesim import schemes, schemes_stator  # noqa: E402
from drivesim.usmdrive import open_fmu  # noqa: E402


@pytest.fixture(scope="module")
def fmu(fmu_path):
    """USMDrive, built by conftest's pack/build."""
    return open_fmu()


@pytest.fixture(scope="module")
def vdc_runs(fmu):
    return schemes.speed_by_vdc(fmu=fmu), schemes.speed_by_vdc(substeps=10, fmu=fmu)


def _at(r, t):
    return int(np.argmin(np.abs(r["time"] - t)))


def test_speed_by_vdc_is_the_same_at_ten_doSteps_per_sample(vdc_runs):
    one, ten = vdc_runs
    for name in ("omega_R", "V_dc", "w1_hat"):
        dev = schemes.deviation(ten, one, name)
        print(f"scheme 1: 10 x 0.1 ms vs 1 ms doSteps, {name}: {dev:.1e} of its peak")
        assert dev < 1e-3


def test_speed_by_vdc_does_not_ring(vdc_runs):
    one, _ = vdc_runs
    for s in schemes.step_response(one["time"], one["omega_R"], schemes.VDC_SPEED):
        print(s)
        assert s["rise"] is not None and s["rise"] < 0.05
        assert s["overshoot"] < 0.01
        assert s["crossings"] == 0
        assert s["settled"] < 1e-6
    t_load = schemes.VDC_LOAD[1][0]
    w = one["omega_R"]
    assert w[_at(one, t_load + 2e-3)] < 6.0 - 0.1  # the load step is felt ...
    assert abs(w[-1] - 6.0) < 1e-6                   # ... and regulated away
    assert one["V_dc"][-1] > one["V_dc"][_at(one, t_load - 1e-3)] + 1.0  # by more V_dc


def test_speed_by_fs_holds_the_reference_above_resonance(fmu):
    r = schemes.speed_by_fs(fmu=fmu)
    for s in schemes.step_response(r["time"], r["omega_R"], schemes.FS_SPEED):
        print(s)
        assert s["overshoot"] < 0.01 and s["crossings"] == 0
    slow, fast = _at(r, schemes.FS_SPEED[1][0] - 1e-3), _at(r, schemes.FS_LOAD[1][0] - 1e-3)
    assert abs(r["omega_R"][slow] - 3.0) < 1e-2 and abs(r["omega_R"][fast] - 6.0) < 1e-3
    # faster by a lower f_s: the upper flank, where the speed falls as f_s rises
    assert r["f_s"][fast] < r["f_s"][slow] - 100.0
    assert np.all(r["f_s"] > schemes.FS_LO) and np.all(r["f_s"] < schemes.FS_HI)


def test_position_step_forward_and_back(fmu):
    r = schemes.position(fmu=fmu)
    steps = schemes.POS_STEPS[1:]
    for s in schemes.step_response(r["time"], r["phi_R"], steps):
        print(s)
        assert s["overshoot"] < 0.02
        assert s["settled"] < 1e-2 * 0.3
    back = (r["time"] > steps[1][0]) & (r["time"] < steps[1][0] + 0.05)
    assert np.min(r["omega_R"][back]) < -1.0 and np.max(r["phase_shift"][back]) > 1.5


def _needs(fmu, scheme):
    why = schemes_stator.needs(fmu, scheme)
    if why:
        pytest.skip(why)


def test_frequency_tracking_holds_the_operating_point(fmu):
    """Scheme 3: the stiffness drifts +3 % (the resonance up towards the
    fixed f_s of 47 kHz on its upper flank): at fixed f_s the speed moves by
    more than 20 % of its value before the drift; holding the sensor
    amplitude, by less than 5 %, f_s following the resonance up, the
    amplitude at its set point to 1 % before the load step and after it."""
    _needs(fmu, 3)
    assert not schemes_stator.drift_is_ignored(fmu), \
        "a k_drift change once steady must reach the stator (the steady hold is released)"
    fixed = schemes_stator.tracking(fmu, closed=False)
    track = schemes_stator.tracking(fmu)
    lost = schemes_stator.lost_operating_point(fixed, track)
    print(f"omega_R moved by {lost[0]:.1%} at fixed f_s, {lost[1]:.1%} tracking")
    assert lost[0] > 0.2 and lost[1] < 0.05
    assert track["f_s"][-1] > schemes_stator.TRACK_F0 + 200.0
    for t in (schemes_stator.TRACK_LOAD[1][0] - 1e-3, schemes_stator.TRACK_T_END):
        err = track["u_sensor_hat"][_at(track, t)] / track["target"] - 1.0
        assert abs(err) < 1e-2, (t, err)


def test_unsymmetric_stator_and_wave_symmetry_control(fmu):
    """Scheme 4: equal modes give equal amplitudes (k1 = k2 to the bit);
    3 % apart the wave is no longer symmetric (amplitudes or phi_m off by
    more than 2 % or 2 deg); the wave-symmetry control restores w2_hat /
    w1_hat to 1e-3 and phi_m to -90 deg within 0.1 deg."""
    _needs(fmu, 4)
    sym = schemes_stator.summary(schemes_stator.unsymmetric(fmu, 0.0))
    assert abs(sym["ratio"] - 1.0) < 1e-9
    off = schemes_stator.summary(schemes_stator.unsymmetric(fmu, 0.03))
    print("3 % apart:", off)
    assert abs(off["ratio"] - 1.0) > 0.02 or abs(off["phi_m"] + 90.0) > 2.0
    on = schemes_stator.summary(schemes_stator.unsymmetric(fmu, 0.03, control=True))
    print("3 % apart, controlled:", on)
    assert abs(on["ratio"] - 1.0) < 1e-3 and abs(on["phi_m"] + 90.0) < 0.1
