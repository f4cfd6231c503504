"""Controllers of the drive, called by record.run before each step:
PI on V_dc (speed by the amplitude, |phi_m| = 90 deg) with the axial force
at F_N,opt(w_hat) of the design procedure, and PI on f_s (speed by the
frequency, above the loaded resonance)."""
import math
import sys

from .system import ROOT

sys.path.insert(0, str(ROOT / "pack"))
import idealwave  # noqa: E402


def fn_opt_factor(motor):
    """F_N,opt / w_hat for maximum power: (9) at the k x0 of max (13), linear in w_hat."""
    q, _ = idealwave.opt_q("P")
    return motor.force(q, 1.0)


class PI:
    """u = u0 + kp e + ki ∫e, clamped to [lo, hi] with the integral frozen
    while clamped (anti-windup)."""

    def __init__(self, kp, ki, u0, lo, hi, h):
        self.kp, self.ki, self.u0, self.lo, self.hi, self.h = kp, ki, u0, lo, hi, h
        self.i = 0.0

    def __call__(self, e):
        u = self.u0 + self.kp * e + self.ki * (self.i + e * self.h)
        if self.lo < u < self.hi:
            self.i += e * self.h
        return min(max(u, self.lo), self.hi)


def profile(t, steps):
    """The value of a staircase [(t0, v0), (t1, v1), ...] at t."""
    v = steps[0][1]
    for t0, v0 in steps:
        if t >= t0:
            v = v0
    return v


def amplitude_drive(h, speed_steps, load_steps, fn_per_w, fn_min=100.0):
    """Speed loop on V_dc; F_N = F_N,opt(w_hat) with w_hat measured (floor fn_min)."""
    pi = PI(kp=8.0, ki=400.0, u0=40.0, lo=0.0, hi=200.0, h=h)

    def ctl(t, v):
        e = profile(t, speed_steps) - v["contact.omega_R"]
        w_hat = 0.5 * (v["stator.w1_hat"] + v["stator.w2_hat"])
        return dict(V_dc=pi(e), M_L=profile(t, load_steps), F_N=max(fn_min, fn_per_w * w_hat))
    return ctl


def frequency_drive(h, speed_steps, load_steps, f0=47.5e3, lo=46.8e3, hi=49e3):
    """Speed loop on f_s at fixed V_dc on the upper flank of the loaded resonance (about 46.5 kHz, pack/drive experiment 2): raising f_s slows."""
    pi = PI(kp=-40.0, ki=-3000.0, u0=f0, lo=lo, hi=hi, h=h)

    def ctl(t, v):
        e = profile(t, speed_steps) - v["contact.omega_R"]
        return dict(f_s=pi(e), M_L=profile(t, load_steps))
    return ctl


DEG = math.pi / 180
