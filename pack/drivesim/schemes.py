"""The paper's control schemes around USMDrive (docs/drive.md, "USMDrive right at any
step, and the paper's control schemes"), Python
controllers sampled every h that command the FMU's inputs through
usmdrive.UsmDrive (pack/fmus.py underneath):

1. speed by V_dc (PI, 1 ms): the FMU stepped once per sample or in ten
   doSteps per sample gives the same closed loop; its ringing measured;
2. speed by f_s (PI on the upper flank of the loaded resonance, where the
   speed falls as f_s rises: negative gains);
5. position by phi_R: a P position loop around the speed loop on a signed
   drive command (V_dc its magnitude, phase_shift -+90 deg its direction).

Each returns its run ({signal: array, "time": array}); pack/drive.py writes
the CSV and figures (plots_schemes.py)."""
import math

import numpy as np

from . import record
from .control import PI, profile
from .usmdrive import UsmDrive

SIGNALS = ["omega_R", "phi_R", "w1_hat", "w2_hat", "phi_m", "i1_hat", "i2_hat", "M_R", "P_in",
           "V_dc", "f_s", "phase_shift", "M_L"]

# speed by V_dc: reference 3 rad/s from rest, 6 rad/s, then a load step
VDC_SPEED = [(0.0, 3.0), (0.15, 6.0)]
VDC_LOAD = [(0.0, 0.5), (0.3, 0.8)]
VDC_T_END = 0.45
# speed by f_s at V_dc 65.3 V from 48 kHz (1.4 rad/s at 0.5 N m)
FS_SPEED = [(0.0, 3.0), (0.15, 6.0)]
FS_LOAD = [(0.0, 0.5), (0.3, 0.8)]
FS_T_END = 0.45
FS_START, FS_LO, FS_HI = 48e3, 46.8e3, 49e3
# position: 0.5 rad forward, back to 0.2 rad, against a 0.2 N m load
POS_STEPS = [(0.0, 0.0), (0.01, 0.5), (0.25, 0.2)]
POS_LOAD = 0.2
POS_T_END = 0.5
POS_KPOS = 40.0


def speed_pi(h):
    """PI of V_dc on the speed error. The plant is nearly static at 1 ms
    (omega_R settles in about 0.4 ms after a V_dc step at 0.1 rad/s per V):
    kp K and ki K h of about 0.2 keep every pole of the sampled loop on the
    positive real axis (kp K > 1 alone would alternate the sign each sample)."""
    return PI(kp=2.0, ki=2000.0, u0=0.0, lo=0.0, hi=200.0, h=h)


def speed_by_vdc(h=1e-3, substeps=1, t_end=VDC_T_END, progress=False, fmu=None):
    """Scheme 1: PI on V_dc, f_s 45 kHz, phase_shift -90 deg, F_N 400 N."""
    pi = speed_pi(h)

    def ctl(t, v):
        return dict(V_dc=pi(profile(t, VDC_SPEED) - v["omega_R"]), M_L=profile(t, VDC_LOAD))
    with UsmDrive(h, substeps, fmu=fmu, phase_shift=-math.pi / 2, V_dc=0.0) as d:
        return record.run(d, t_end, SIGNALS, controller=ctl, progress=progress)


def speed_by_fs(h=1e-3, substeps=1, t_end=FS_T_END, progress=False, fmu=None):
    """Scheme 2: PI on f_s at V_dc 65.3 V on the upper flank (about -9 rad/s
    per kHz at 47 kHz, -25 at 46.8 kHz: the negative gains keep ki K h
    between 0.1 and 0.25); f_s held in [46.8, 49] kHz, above the loaded
    resonance near 46.4 kHz, so the loop never crosses to the lower flank
    where the sign of the plant turns."""
    pi = PI(kp=-10.0, ki=-10000.0, u0=FS_START, lo=FS_LO, hi=FS_HI, h=h)

    def ctl(t, v):
        return dict(f_s=pi(profile(t, FS_SPEED) - v["omega_R"]), M_L=profile(t, FS_LOAD))
    with UsmDrive(h, substeps, fmu=fmu, phase_shift=-math.pi / 2, f_s=FS_START) as d:
        return record.run(d, t_end, SIGNALS, controller=ctl, progress=progress)


def position(h=1e-3, t_end=POS_T_END, kpos=POS_KPOS, omega_max=6.0, progress=False, fmu=None):
    """Scheme 5: omega_ref = kpos (phi_ref - phi_R) limited to +-omega_max;
    the inner PI gives a signed command u: V_dc = |u|, phase_shift = -90 deg
    for u >= 0 (the rotor turns positive), +90 deg for u < 0."""
    pi = PI(kp=2.0, ki=2000.0, u0=0.0, lo=-200.0, hi=200.0, h=h)

    def ctl(t, v):
        w_ref = min(max(kpos * (profile(t, POS_STEPS) - v["phi_R"]), -omega_max), omega_max)
        u = pi(w_ref - v["omega_R"])
        return dict(V_dc=abs(u), phase_shift=math.copysign(math.pi / 2, -u))
    with UsmDrive(h, fmu=fmu, phase_shift=-math.pi / 2, V_dc=0.0, M_L=POS_LOAD) as d:
        return record.run(d, t_end, SIGNALS, controller=ctl, progress=progress)


def step_response(t, y, steps, band=1e-3):
    """Per reference step (t0, r) of `steps`, over [t0, next step): the
    overshoot past r in units of the step |r - r_before| (0 if none), the
    rise time (first sample within 10 % of the step from r), and the
    ringing: the number of zero crossings of the error r - y after the rise, counted with a
    hysteresis of band * |step| (a crossing is a change from beyond +band
    to beyond -band or back), and the settled error at the window's end."""
    out, before = [], 0.0
    ends = [s[0] for s in steps[1:]] + [t[-1] + 1.0]
    for (t0, r), t1 in zip(steps, ends):
        sel = (t > t0) & (t < t1)
        e = (r - y[sel]) * math.copysign(1.0, r - before)
        size = abs(r - before)
        past = np.nonzero(e <= 0.1 * size)[0]
        rise = past[0] if len(past) else None
        crossings, sign = 0, 0
        for x in (e[rise:] if rise is not None else []):
            s = 1 if x > band * size else -1 if x < -band * size else 0
            if s and sign and s != sign:
                crossings += 1
            sign = s or sign
        out.append(dict(t0=t0, ref=r, overshoot=max(0.0, -e.min()) / size,
                        rise=None if rise is None else t[sel][rise] - t0,
                        crossings=crossings, settled=abs(e[-1])))
        before = r
    return out


def deviation(a, b, name="omega_R"):
    """max |a - b| of one signal over the run, of b's peak."""
    return float(np.max(np.abs(a[name] - b[name])) / np.max(np.abs(b[name])))
