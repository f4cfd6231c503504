"""(c) Start-up transients from rest: the stator switched on at t = 0 with
the rotor resting on it, phi_m = +90 deg (negative rotation), a load step
at 10 ms; both contact modes. Then the same start with a non-ideal wave
(phi_m = +60 deg), its first millisecond sampled finely enough to show the
carrier ripple at 2 f_s."""
import math
import time

import numpy as np
import matplotlib.pyplot as plt

from .common import log

RECORD = ("w_R", "omega_R", "M_R", "F_Rz", "kx_0", "p_t")
MODES = ((1, "instantaneous"), (2, "averaged"))


def _start(rated, phi, mode, w_rest):
    """An instance at rest on the still stator (no axial equilibrium start)."""
    return rated.instance(phi_m=phi, contact_mode=mode, F_N=rated.F_N, M_L=-0.5,
                          equilibrium_start=False, w_R=w_rest, w_R_dot=0.0, omega_R=0.0)


def _ideal_run(rated, mode, name, w_rest, rec, t_end=20e-3, t_step=10e-3, h=10e-6):
    """phi_m = +90 deg for t_end, M_L from -0.5 to -1.0 N m at t_step,
    appending (t, values) to rec (so that an error keeps what was run)."""
    with _start(rated, math.pi / 2, mode, w_rest) as inst:
        rec.append((0.0, inst.getd(*RECORD)))
        nsteps = int(round(t_end / h))
        for i in range(nsteps):
            if abs(inst.t - t_step) < h / 2:
                inst.set(M_L=-1.0)
            inst.step(h)
            d = inst.getd(*RECORD)
            rec.append((inst.t, d))
            if (i + 1) % (nsteps // 4) == 0:
                log(f"  {name}: t = {inst.t * 1e3:5.1f} ms, omega_R = {d['omega_R']:+.4f} rad/s, "
                    f"M_R = {d['M_R']:+.4f} N m, F_Rz = {d['F_Rz']:.2f} N")


def _nonideal_run(rated, mode, w_rest, rec):
    """phi_m = +60 deg, the first 1 ms at T_s/32, appending (t, values) to rec."""
    with _start(rated, math.radians(60), mode, w_rest) as inst:
        rec.append((0.0, inst.getd(*RECORD)))
        dt = rated.t_s / 32
        for _ in range(int(round(1e-3 / dt))):
            inst.step(dt)
            rec.append((inst.t, inst.getd(*RECORD)))


def run(rated, quick):
    """All four runs: {series name: [(t, values)]}; an FMU error is logged
    and leaves that series short, it does not stop the demo."""
    mo = rated.motor
    w_rest = -rated.F_N * mo.k / (2 * math.pi * mo.n * mo.c_N)   # rotor resting on the still stator
    log(f"(c) start-up from rest: phi_m = +90 deg (negative rotation), stator switched on at t = 0, "
        f"rotor at rest on it (w_R = {w_rest * 1e6:.3f} um), M_L = -0.5 N m, step to -1.0 N m at "
        f"{10e-3 * 1e3:.0f} ms; instantaneous contact, {20e-3 * 1e3:.0f} ms")
    series = {}
    for mode, name in MODES:
        t0 = time.time()
        series[name] = []
        try:
            _ideal_run(rated, mode, name, w_rest, series[name])
        except Exception as e:
            log(f"  {name}: FMU error {e}")
        log(f"  {name}: {len(series[name])} samples in {time.time() - t0:.1f} s")
    log("  non-ideal wave phi_m = +60 deg, first 1 ms at T_s/32 (the ripple at 2 f_s)")
    for mode, name in MODES:
        rec = series[f"{name}, phi_m = +60 deg"] = []
        try:
            _nonideal_run(rated, mode, w_rest, rec)
        except Exception as e:
            log(f"  {name}: FMU error {e}")
        if rec:
            log(f"  {name}: {len(rec)} samples, at 1 ms omega_R = {rec[-1][1]['omega_R']:+.4f} rad/s, "
                f"M_R = {rec[-1][1]['M_R']:+.4f} N m")
    return series


def rows(series):
    """The series as CSV rows (mode, t, values)."""
    return [dict(mode=name, t=t, **d) for name, rec in series.items() for t, d in rec]


PLOT_KEYS = (("w_R", 1e6, "w_R  [µm]"), ("omega_R", 30 / math.pi, "ω_R  [rpm]"),
             ("M_R", 1.0, "M_R  [N·m]"), ("F_Rz", 1.0, "F_Rz  [N]"))


def plot_transients(series, runs, out, filename, title, lw, load_lines=()):
    """w_R, omega_R, M_R, F_Rz over time for the recorded runs [(name, style)]."""
    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for name, style in runs:
        rec = series.get(name) or []
        if not rec:
            continue
        t = np.array([r[0] for r in rec]) * 1e3
        for ax, (k, s, lab) in zip(axs, PLOT_KEYS):
            ax.plot(t, np.array([r[1][k] for r in rec]) * s, style, lw=lw,
                    label=f"contact_mode = {name.split(',')[0]}")
            ax.set_ylabel(lab)
            ax.grid(alpha=0.3)
    for m in load_lines:
        axs[2].axhline(m, color="grey", lw=0.6, ls=":")
    axs[0].legend(fontsize=8)
    axs[-1].set_xlabel("time  [ms]")
    axs[0].set_title(title)
    fig.tight_layout()
    fig.savefig(out / filename, dpi=120)
    plt.close(fig)


def plot(rated, series, out):
    plot_transients(series, (("instantaneous", "C0-"), ("averaged", "C1--")), out,
                    "startup_transient.png",
                    f"Start-up from rest, φm = +90°, F_N = {rated.F_N:g} N; M_L = −0.5 → −1.0 N·m at 10 ms",
                    lw=1, load_lines=(-0.5, -1.0))
    plot_transients(series, (("instantaneous, phi_m = +60 deg", "C0-"),
                             ("averaged, phi_m = +60 deg", "C1--")), out,
                    "startup_nonideal_1ms.png",
                    "Start-up, non-ideal wave φm = +60°: the first ms "
                    f"(ripple at 2 f_s = {2 * rated.motor.f_s / 1e3:g} kHz)", lw=0.8)
