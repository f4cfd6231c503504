"""The control schemes (docs/drive.md, "USMDrive right at any step, and the
paper's control schemes") that need the stator as built
(USMDrive's per-mode parameters, the stiffness-drift input, phase 2's
amplitude ratio, the current-to-voltage phase and the sensor electrode):

3. frequency tracking after Furuya (the paper's ref. [3]): f_s follows the
   resonance as the modal stiffness drifts (input k_drift) and the load
   steps, by holding the sensor electrode's amplitude (u_sensor_hat) at its
   value at the operating point (the phase of phase 1's current against its
   voltage, phi_i1, is recorded beside it: too flat in this motor to hold,
   see TRACK_SIGNAL); beside it the same run at fixed f_s, which loses the
   operating point;
4. the unsymmetric stator: the two modes' frequencies 1 % and 3 % apart
   (k1, k2), what it does to w1_hat / w2_hat, phi_m, the speed and the
   losses; and a wave-symmetry control that restores the travelling wave
   from the sensor signals: phase 2's amplitude (V_ratio2) and the phase
   shift, integral loops on w2_hat / w1_hat -> 1 and phi_m -> -90 deg.

The variables are the ones fixed in docs/drive.md ("The motor as built");
each scheme first checks that the FMU declares them (`needs`) and is
skipped with a message naming what is missing when it does not."""
import math

import numpy as np

from . import record
from .control import profile
from .usmdrive import UsmDrive, missing

SIGNALS = ["omega_R", "w1_hat", "w2_hat", "phi_m", "i1_hat", "i2_hat", "P_in", "P_copper",
           "P_dielectric", "P_damping", "P_friction", "P_load", "f_s", "phase_shift", "M_L"]
NEEDS = {3: ["k_drift", "u_sensor_hat", "phi_i1"], 4: ["k1", "k2", "V_ratio2", "u_sensor_hat", "sensor_gain"]}

# scheme 3: from the upper flank at 47 kHz (M_L 0.5 N m, V_dc 65.3 V, about
# 0.6 kHz above the loaded resonance), the stiffness drifts up by 3 %
# (the resonance up by 1.5 %, about 0.7 kHz: past the fixed f_s), then a load step
TRACK_F0 = 47e3
TRACK_DRIFT = [(0.1, 0.0), (0.4, 0.03)]   # k_drift ramps linearly between these
TRACK_LOAD = [(0.0, 0.5), (0.5, 0.8)]
TRACK_T_END = 0.6
TRACK_SETTLE = 0.08                      # the operating point settled, its phase taken
TRACK_GAIN = 0.2                         # of the measured slope, per sample
# the tracked signal: the sensor amplitude, monotonic on the upper flank
# (86.6 V at 46.75 kHz, 61.6 at 47, 21.2 at 48); phi_i1 (current against
# the piezo's terminal voltage u1) is dominated by C_p's current, about 25
# times the motional one: 89.35 .. 89.62 deg over 45.5 .. 48.5 kHz, its
# extremum near the resonance, 0.1 deg/kHz on the upper flank (steady
# states at 0.5 N m, pack/drive prints its range): too flat to hold
TRACK_SIGNAL = "u_sensor_hat"
# scheme 4: mode splits f2 / f1 - 1, the rated inputs, the control's start
SPLITS = (0.0, 0.01, 0.03)
SYM_T_END = 0.3
SYM_START = 0.1
SYM_GAIN = 0.2


def needs(fmu, scheme):
    """None if the FMU has every variable the scheme needs, else the message
    "needs USMDrive with <variables>"."""
    lack = missing(fmu, NEEDS[scheme])
    return None if not lack else f"scheme {scheme} needs USMDrive with {', '.join(lack)}"


def drift_is_ignored(fmu, h=1e-3):
    """True if USMDrive ignores a k_drift step made once the motor is
    steady (47 kHz, 0.5 N m: omega_R 8.16 rad/s, 12.94 with k_drift 3 %
    from the start): main's build at d55a930, whose steady hold (usm_solver
    Integrator::is_steady) does not count k_drift as a change of the inputs,
    does; V_dc steps are taken."""
    def run(kd):
        with UsmDrive(h, fmu=fmu, phase_shift=-math.pi / 2, f_s=TRACK_F0, M_L=0.5) as d:
            r = record.run(d, 0.12, ["omega_R"], controller=lambda t, v: dict(k_drift=kd(t)))
        return r["omega_R"][-1]
    at_start, stepped = run(lambda t: 0.03), run(lambda t: 0.0 if t < 0.1 else 0.03)
    return abs(stepped - at_start) > 0.5 * abs(at_start - run(lambda t: 0.0))


def ramp(t, points):
    """Piecewise linear through [(t0, v0), (t1, v1)], constant outside."""
    (t0, v0), (t1, v1) = points
    return v0 if t <= t0 else v1 if t >= t1 else v0 + (v1 - v0) * (t - t0) / (t1 - t0)


def wrap(x):
    """An angle difference into (-pi, pi]."""
    return math.atan2(math.sin(x), math.cos(x))


def slope(fmu, h, f0, signal=None, df=50.0):
    """(the tracked signal at f0, its derivative d signal / d f_s) at the
    steady operating point: the loop's gain is set from the slope measured
    on the plant (its sign included), not assumed."""
    signal = signal or TRACK_SIGNAL
    values = []
    for f in (f0, f0 + df):
        with UsmDrive(h, fmu=fmu, phase_shift=-math.pi / 2, f_s=f, M_L=TRACK_LOAD[0][1]) as d:
            record.run(d, TRACK_SETTLE, [signal])
            values.append(d.get([signal])[0])
    return values[0], _difference(signal, values[1], values[0]) / df


def _difference(signal, a, b):
    """a - b, wrapped into (-pi, pi] for a phase."""
    return wrap(a - b) if signal.startswith("phi") else a - b


def tracking(fmu, h=1e-3, closed=True, signal=None, progress=False):
    """Scheme 3: the drift and the load step with f_s fixed (closed=False)
    or, from TRACK_SETTLE on, f_s moved each sample by TRACK_GAIN of the
    signal's error over its measured slope (an integral loop, about 5
    samples' time constant), holding the signal at its value there."""
    signal = signal or TRACK_SIGNAL
    target, gain = slope(fmu, h, TRACK_F0, signal)
    state = dict(f_s=TRACK_F0)

    def ctl(t, v):
        cmd = dict(k_drift=ramp(t, TRACK_DRIFT), M_L=profile(t, TRACK_LOAD))
        if closed and t >= TRACK_SETTLE:
            state["f_s"] += TRACK_GAIN * _difference(signal, target, v[signal]) / gain
            cmd["f_s"] = state["f_s"]
        return cmd
    with UsmDrive(h, fmu=fmu, phase_shift=-math.pi / 2, f_s=TRACK_F0) as d:
        r = record.run(d, TRACK_T_END, SIGNALS + ["phi_i1", "u_sensor_hat", "k_drift"],
                       controller=ctl, progress=progress)
    r["signal"], r["target"], r["slope"] = signal, target, gain
    return r


def split_stiffness(fmu, split):
    """k1, k2 for modes split * 100 % apart in frequency about the nominal:
    f1 = f0 / sqrt(1 + split), f2 = f0 sqrt(1 + split)."""
    k = fmu.start_values("k1")["k1"]
    return dict(k1=k / (1.0 + split), k2=k * (1.0 + split))


def unsymmetric(fmu, split, control=False, h=1e-3, progress=False):
    """Scheme 4: the rated inputs on a stator whose modes are `split` apart;
    with control, from SYM_START on, V_ratio2 and phase_shift integrate
    SYM_GAIN of the errors of w2_hat / w1_hat (w1_hat from the sensor
    electrode, u_sensor_hat / sensor_gain) and of phi_m against -90 deg."""
    gain = fmu.start_values("sensor_gain")["sensor_gain"]
    state = dict(V_ratio2=1.0, phase_shift=-math.pi / 2)

    def ctl(t, v):
        if not control or t < SYM_START:
            return None
        w1 = v["u_sensor_hat"] / gain
        state["V_ratio2"] = min(max(state["V_ratio2"] + SYM_GAIN * (1.0 - v["w2_hat"] / w1), 0.0), 2.0)
        state["phase_shift"] += SYM_GAIN * wrap(-math.pi / 2 - v["phi_m"])
        return dict(state)
    with UsmDrive(h, fmu=fmu, phase_shift=-math.pi / 2, M_L=0.5, **split_stiffness(fmu, split)) as d:
        return record.run(d, SYM_T_END, SIGNALS + ["u_sensor_hat", "V_ratio2"], controller=ctl,
                          progress=progress)


def summary(r, at=-1):
    """The figures of merit of scheme 4 at sample `at`: amplitudes' ratio,
    phi_m, speed, input and losses."""
    losses = sum(r[k][at] for k in ("P_copper", "P_dielectric", "P_damping", "P_friction"))
    return dict(ratio=r["w2_hat"][at] / r["w1_hat"][at], phi_m=math.degrees(r["phi_m"][at]),
                omega_R=r["omega_R"][at], P_in=r["P_in"][at], losses=losses,
                efficiency=r["P_load"][at] / r["P_in"][at] if r["P_in"][at] else float("nan"))


def lost_operating_point(open_run, closed_run):
    """max |omega_R - its value before the drift| of each run after the
    drift's end (before the load step), over that value."""
    t = open_run["time"]
    ref = int(np.argmin(np.abs(t - TRACK_DRIFT[0][0])))
    sel = (t >= TRACK_DRIFT[1][0]) & (t < TRACK_LOAD[1][0])
    return tuple(float(np.max(np.abs(r["omega_R"][sel] - r["omega_R"][ref])) / abs(r["omega_R"][ref]))
                 for r in (open_run, closed_run))
