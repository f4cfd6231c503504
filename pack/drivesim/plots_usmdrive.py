"""Figures of USMDrive in pack/drive (PNG into out/drive/): right at any
step (experiment 5) and the control schemes (experiment 6)."""
import numpy as np

from .plots import _save, plt

LABELS = {"omega_R": "ω_R / (rad/s)", "w1_hat": "ŵ1 / µm", "i1_hat": "î1 / A"}
SCALE = {"omega_R": 1.0, "w1_hat": 1e6, "i1_hat": 1.0}
STYLE = {"USMDrive square, 1 ms": dict(color="C0", marker="o", ls="none", ms=5),
         "two FMUs, libcosim Jacobi, 1 ms": dict(color="C3", marker="x", ls="-", lw=0.8),
         "two FMUs, FMPy Gauss-Seidel, 1 ms": dict(color="C1", marker="+", ls="-", lw=0.8),
         "two FMUs, FMPy Gauss-Seidel, 0.1 ms": dict(color="C2", ls="-", lw=0.8)}


def any_step(out, runs, ref, rows):
    """Top: omega_R, w1_hat, i1_hat of USMDrive at 1 ms, the two-FMU runs
    and the ME reference; bottom: |run - reference| / peak at the 1 ms points."""
    fig, ax = plt.subplots(2, 3, figsize=(14, 7.5), sharex=True)
    pts = np.linspace(0.0, 0.02, 21)
    worst = {label: (w, late) for label, w, late in rows}
    for j, n in enumerate(LABELS):
        ax[0, j].plot(ref["time"] * 1e3, ref[n] * SCALE[n], "k-", lw=1.2,
                      label="two FMUs composed in ME (BDF, rtol 1e-9)")
        peak = np.max(np.abs(ref[n]))
        r_at = {round(t, 9): v for t, v in zip(ref["time"], ref[n])}
        for label, st in STYLE.items():
            r = runs[label]
            ax[0, j].plot(r["time"] * 1e3, r[n] * SCALE[n], label=label, **st)
            sel = [i for i, t in enumerate(r["time"]) if np.min(np.abs(pts - t)) < 1e-9]
            dev = [abs(r[n][i] - r_at[round(r["time"][i], 9)]) / peak for i in sel]
            ax[1, j].semilogy(r["time"][sel] * 1e3, np.maximum(dev, 1e-12),
                              label=f"{label}: {worst[label][1]:.1e} from 5 ms", **st)
        ax[0, j].set_ylabel(LABELS[n])
        ax[1, j].set_ylabel(f"|Δ{n}| / peak")
        ax[1, j].axhline(1e-4, color="k", ls=":", lw=0.8)
        ax[1, j].set_xlabel("t / ms")
        for a in ax[:, j]:
            a.grid(alpha=0.3)
    ax[0, 0].legend(fontsize=7)
    ax[1, 0].legend(fontsize=6, loc="lower right")
    fig.suptitle("Right at any step: rated start-up from rest (V_dc 65.3 V, f_s 45 kHz, Δ −90°, F_N 400 N, "
                 "M_L 0.5 N·m), envelope\nUSMDrive in FMPy's simulate_fmu at 1 ms (tolerance 1e-6) beside "
                 "the two-FMU co-simulation; dotted: 1e-4")
    _save(fig, out, "usmdrive_any_step.png")


def speed(out, name, title, runs, ref_steps, actuator):
    """Scheme 1 or 2: omega_R with its reference, the amplitudes, the actuator
    (V_dc or f_s), M_R and M_L; runs {label: run}, the first drawn full."""
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    styles = [dict(lw=1.5), dict(ls="--", lw=1.0)]
    for (label, r), st in zip(runs.items(), styles):
        t = r["time"] * 1e3
        ax[0].plot(t, r["omega_R"], label=f"ω_R, {label}", **st)
        ax[2].plot(t, r[actuator] * (1e-3 if actuator == "f_s" else 1.0), label=label, **st)
    first = next(iter(runs.values()))
    t = first["time"] * 1e3
    h = first["time"][1] - first["time"][0]
    ref = [_profile(x - h, ref_steps) for x in first["time"]]
    ax[0].step(t, ref, "k:", where="post", label="reference (at the sample)")
    ax[1].plot(t, first["w1_hat"] * 1e6, label="ŵ1")
    ax[1].plot(t, first["w2_hat"] * 1e6, "--", label="ŵ2")
    ax[3].plot(t, first["M_R"], label="M_R")
    ax[3].plot(t, first["M_L"], "k:", label="M_L")
    for a, y in zip(ax, ("ω_R / (rad/s)", "ŵ / µm", "f_s / kHz" if actuator == "f_s" else "V_dc / V",
                         "torque / N·m")):
        a.set_ylabel(y)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[3].set_xlabel("t / ms")
    fig.suptitle(title)
    _save(fig, out, name)


def position(out, r, steps, title):
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    t = r["time"] * 1e3
    ax[0].plot(t, r["phi_R"], label="φ_R")
    ax[0].step(t, [_profile(x - 1e-3, steps) for x in r["time"]], "k:", where="post", label="φ_ref")
    ax[1].plot(t, r["omega_R"], label="ω_R")
    ax[2].plot(t, r["V_dc"], label="V_dc")
    ax[3].plot(t, np.degrees(r["phase_shift"]), label="phase_shift")
    ax[3].plot(t, np.degrees(r["phi_m"]), "--", label="φ_m")
    for a, y in zip(ax, ("φ_R / rad", "ω_R / (rad/s)", "V_dc / V", "angle / °")):
        a.set_ylabel(y)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[3].set_xlabel("t / ms")
    fig.suptitle(title)
    _save(fig, out, "scheme5_position.png")


def _profile(t, steps):
    v = steps[0][1]
    for t0, v0 in steps:
        if t >= t0 - 1e-12:
            v = v0
    return v



def tracking(out, open_run, closed_run):
    """Scheme 3: fixed f_s against the phase-tracking loop."""
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    sig = closed_run["signal"]
    for label, r, st in (("fixed f_s", open_run, dict(ls="--")), (f"holding {sig}", closed_run, {})):
        t = r["time"] * 1e3
        ax[0].plot(t, r["omega_R"], label=label, **st)
        ax[1].plot(t, r["f_s"] * 1e-3, label=label, **st)
        ax[2].plot(t, r[sig], label=label, **st)
    ax[2].axhline(closed_run["target"], color="k", ls=":", label="set point")
    t = closed_run["time"] * 1e3
    ax[3].plot(t, closed_run["k_drift"] * 100, label="k_drift / %")
    ax[3].plot(t, closed_run["M_L"], label="M_L / N·m")
    for a, y in zip(ax, ("ω_R / (rad/s)", "f_s / kHz", f"{sig} / V", "")):
        a.set_ylabel(y)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[3].set_xlabel("t / ms")
    fig.suptitle("Scheme 3: frequency tracking after Furuya — the modal stiffness drifts +3 %, "
                 "then a load step\nf_s fixed (the operating point lost) against f_s holding the sensor amplitude")
    _save(fig, out, "scheme3_frequency_tracking.png")


def unsymmetric(out, runs):
    """Scheme 4: runs {label: run} of the split stators, controlled or not."""
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for label, r in runs.items():
        t = r["time"] * 1e3
        st = dict(ls="--") if "control" in label else {}
        ax[0].plot(t, r["w2_hat"] / r["w1_hat"], label=label, **st)
        ax[1].plot(t, np.degrees(r["phi_m"]), label=label, **st)
        ax[2].plot(t, r["omega_R"], label=label, **st)
        loss = r["P_copper"] + r["P_dielectric"] + r["P_damping"] + r["P_friction"]
        ax[3].plot(t, loss, label=label, **st)
    for a, y in zip(ax, ("ŵ2 / ŵ1", "φ_m / °", "ω_R / (rad/s)", "losses / W")):
        a.set_ylabel(y)
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    ax[3].set_xlabel("t / ms")
    fig.suptitle("Scheme 4: the unsymmetric stator (modes 1 % and 3 % apart) and the wave-symmetry "
                 "control\n(V_ratio2 and phase_shift from the sensor signals, from 100 ms)")
    _save(fig, out, "scheme4_unsymmetric_stator.png")
