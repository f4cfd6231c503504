#!/usr/bin/env python3
"""USMContact main demo: the paper's experiments, run through the FMU with FMPy.

    python pack/demo.py [--fmu target/fmu/USMContact.fmu] [--out out] [--quick]

(pack/demo sets up .venv, builds the FMU and runs this.)

Experiments (Maas, Ide, Grotstollen, "Characteristics of inverter-fed
ultrasonic motors - optimization of stator/rotor-interface"):

  (a) Figs. 3-5: speed, output power and efficiency vs torque for
      |phi_m| = 90, 75, 60, 45 deg at the rated point (w1_hat = w2_hat =
      0.98 um, F_N = 400 N, f_s = 45 kHz).  Every point is a steady state of
      the FMU (Co-Simulation, contact_mode = 2 period-averaged) under a load
      torque M_L; a few points are repeated in instantaneous mode.
  (b) Figs. 6-8: normalised power P_m/P_hat, efficiency eta_S/R and their
      product vs the speed ratio v for several k x0, F_N chosen for each
      k x0 by (9) at steady state, and the closed forms (13), (14) beside.
  (c) A start-up transient from rest in instantaneous mode (~20 ms).
  (d) The paper's checkable claims beside what the FMU gives (and the
      closed forms).

Outputs: PNG figures and CSV data in out/, the claims table on stdout and in
out/claims.csv / out/claims.txt.

Everything measured here comes out of the FMU: the closed forms (13), (14)
and F_Rz(q) are used only to draw the reference curves, to print the
'closed form' column, and to choose input values (F_N for a k x0, a range of
load torques) -- never as a result.
"""
import argparse
import csv
import math
import os
import sys
import time

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
T0 = time.time()

# --------------------------------------------------------------------------
# Parameters of the rated point (Table I, the paper's text, parameters.md)
# --------------------------------------------------------------------------
N_WAVES = 11.0          # n (Table I)
A_SURF = 4.5e-3         # a, m (Table I)
CN_K = 8.95e6           # c_N/k, N/m (Table I: 8950 N/mm)
R_W = 0.044             # R_w, m (Table I)
MU = 0.12               # mu (Table I)
F_N_RATED = 400.0       # F_N, N (Table I)
W_HAT = 0.98e-6         # w1_hat = w2_hat, m (paper text)
F_S = 45e3              # f_s, Hz (assumed, parameters.md)
K = N_WAVES / R_W
C_N = CN_K * K
OMEGA_S = 2 * math.pi * F_S
T_S = 1.0 / F_S
P_HAT = MU * N_WAVES * C_N * A_SURF * OMEGA_S * W_HAT**2      # (13)
V_H_HAT = A_SURF * OMEGA_S * K * W_HAT                         # (14)
M_MAX = MU * F_N_RATED * R_W                                   # mu F_N R_w


def log(msg):
    print(f"[{time.time() - T0:6.1f} s] {msg}", flush=True)


# --------------------------------------------------------------------------
# Closed forms (13), (14), F_Rz(q): references only
# --------------------------------------------------------------------------
def _acos_eff(v, q):
    v = np.asarray(v, dtype=float)
    # case 4 (0 <= v < cos q): the whole contact drives, acos v -> q
    return np.where(v < math.cos(q), q, np.arccos(np.clip(v, -1.0, 1.0)))


def cf_bracket(v, q):
    ac = _acos_eff(v, q)
    return 2 * np.sin(ac) - 2 * ac * math.cos(q) - math.sin(q) + q * math.cos(q)


def cf_power(v, q):
    """(13): P_m / P_hat."""
    return 2 * np.asarray(v) * cf_bracket(v, q)


def cf_eta(v, q):
    """(14): eta_S/R."""
    ac = _acos_eff(v, q)
    den = 2 * ac - q + np.sin(2 * ac) + 0.5 * math.sin(2 * q) - 4 * math.cos(q) * np.sin(ac)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, 2 * np.asarray(v) * cf_bracket(v, q) / den, np.nan)


def cf_torque(v, q, w_hat=W_HAT):
    """M_R = P_m / omega_R = 2 mu n (c_N/k) w_hat R_w * bracket."""
    return 2 * MU * N_WAVES * CN_K * w_hat * R_W * cf_bracket(v, q)


def cf_force(q, w_hat=W_HAT):
    """F_Rz = 2 n (c_N/k) w_hat (sin q - q cos q): (9) at steady state."""
    return 2 * N_WAVES * CN_K * w_hat * (math.sin(q) - q * math.cos(q))


def cf_q_of_force(f_n, w_hat=W_HAT):
    lo, hi = 1e-9, math.pi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if cf_force(mid, w_hat) < f_n:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def cf_opt_over_v(q, what="P"):
    v = np.linspace(0.0, 1.0, 20001)
    p = cf_power(v, q)
    y = p if what == "P" else np.where(p > 0, p * cf_eta(v, q), -np.inf)
    i = int(np.nanargmax(y))
    return float(v[i]), float(y[i])


def cf_opt_q(what="P", lo=0.3, hi=0.99):
    qs = np.linspace(lo, hi, 1401) * math.pi
    vals = [cf_opt_over_v(q, what)[1] for q in qs]
    i = int(np.argmax(vals))
    return float(qs[i]), float(vals[i])


# --------------------------------------------------------------------------
# The FMU
# --------------------------------------------------------------------------
class FMU:
    """One extracted FMU; instances are made per run."""

    def __init__(self, path, tolerance):
        self.path = path
        self.md = read_model_description(path)
        self.unzipdir = extract(path)
        self.tolerance = tolerance
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.n_instances = 0

    def instance(self, **values):
        return Instance(self, values)


class Instance:
    """A Co-Simulation instance, initialised with the given start values."""

    def __init__(self, fmu, values):
        self.fmu = fmu
        fmu.n_instances += 1
        self.slave = FMU2Slave(guid=fmu.md.guid, unzipDirectory=fmu.unzipdir,
                               modelIdentifier=fmu.md.coSimulation.modelIdentifier,
                               instanceName=f"demo{fmu.n_instances}")
        self.slave.instantiate()
        self.slave.setupExperiment(tolerance=fmu.tolerance, startTime=0.0)
        self.inputs = {}
        for name, value in values.items():
            self.set(name, value)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.t = 0.0

    def _var(self, name):
        try:
            return self.fmu.vars[name]
        except KeyError:
            raise KeyError(f"the FMU has no variable {name!r}") from None

    def set(self, name, value):
        v = self._var(name)
        if v.type == "Real":
            self.slave.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.slave.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.slave.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError(f"{name}: type {v.type}")
        self.inputs[name] = value

    def get(self, *names):
        vrs = [self._var(n).valueReference for n in names]
        return self.slave.getReal(vrs)

    def getd(self, *names):
        return dict(zip(names, self.get(*names)))

    def step(self, h):
        self.slave.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def close(self):
        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


OUT_NAMES = ("omega_R", "M_R", "F_Rz", "p_t", "kx_0", "w_R", "w_hat", "v_h_hat", "P_m", "speed_rpm")


def settle(inst, m_tol, h=2e-4, t_min=1.0e-3, t_max=40e-3):
    """Step until the rotor is in steady state: |M_R - M_L| < m_tol and
    |F_Rz - F_N| < 1e-4 F_N, and omega_R no longer moves.  For the
    period-averaged contact (no ripple).  Returns (values, settled?, time run)."""
    m_l = inst.inputs.get("M_L", 0.0)
    f_n = inst.inputs.get("F_N", F_N_RATED)
    w_prev = inst.get("omega_R")[0]
    t_run = 0.0
    ok = False
    while t_run < t_max:
        inst.step(h)
        t_run += h
        w, m, f = inst.get("omega_R", "M_R", "F_Rz")
        if (t_run >= t_min and abs(m - m_l) < m_tol and abs(f - f_n) < 1e-4 * f_n
                and abs(w - w_prev) < 1e-6 * max(1.0, abs(w))):
            ok = True
            break
        w_prev = w
    return inst.getd(*OUT_NAMES), ok, t_run


def period_mean(inst, t_settle, n_periods=20, per_period=32):
    """Instantaneous contact: run t_settle, then sample n_periods carrier
    periods at per_period points each and average (the ripple is at 2 f_s)."""
    h = 5e-5
    t = 0.0
    while t < t_settle - 1e-12:
        hh = min(h, t_settle - t)
        inst.step(hh)
        t += hh
    dt = T_S / per_period
    acc = {k: 0.0 for k in ("M_R", "P_m", "p_t", "F_Rz", "omega_R", "kx_0")}
    ripple = []
    n = n_periods * per_period
    w_start = inst.get("omega_R")[0]
    for _ in range(n):
        inst.step(dt)
        d = inst.getd("M_R", "omega_R", "p_t", "F_Rz", "kx_0")
        acc["M_R"] += d["M_R"]
        acc["P_m"] += d["M_R"] * d["omega_R"]
        acc["p_t"] += d["p_t"]
        acc["F_Rz"] += d["F_Rz"]
        acc["omega_R"] += d["omega_R"]
        acc["kx_0"] += d["kx_0"]
        ripple.append(d["M_R"])
    res = {k: v / n for k, v in acc.items()}
    res["M_R_ripple_pp"] = max(ripple) - min(ripple)
    res["omega_drift"] = inst.get("omega_R")[0] - w_start
    return res


def eta_of(m_r, omega, p_t):
    p_m = m_r * omega
    return p_m / p_t if (p_t > 1e-9 and p_m > 0) else float("nan")


# --------------------------------------------------------------------------
# (a) Figs. 3-5
# --------------------------------------------------------------------------
def exp_speed_torque(fmu, quick):
    log("(a) Figs. 3-5: speed, power, efficiency vs torque at F_N = 400 N, "
        "w1_hat = w2_hat = 0.98 um, f_s = 45 kHz (period-averaged contact)")
    # Load torques as fractions of mu F_N R_w, in the driving direction.
    fr = ([-0.6, -0.3, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 0.97] if quick else
          [-0.95, -0.8, -0.6, -0.4, -0.2, -0.1] + [round(0.05 * i, 2) for i in range(19)]
          + [0.94, 0.97, 0.99])
    # phi_m = +90 deg: the same curve mirrored, the check of the sign convention
    curves = [(-90, fr), (-75, fr), (-60, fr), (-45, fr), (+90, fr)]
    rows = []
    for phi_deg, fracs in curves:
        direction = -1.0 if phi_deg > 0 else 1.0   # phi_m = +90 deg turns negative
        log(f"  phi_m = {phi_deg:+d} deg: {len(fracs)} load points")
        with fmu.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=F_N_RATED,
                          M_L=direction * fracs[0] * M_MAX) as inst:
            for f in sorted(fracs):
                m_l = direction * f * M_MAX
                inst.set("M_L", m_l)
                try:
                    d, ok, tr = settle(inst, m_tol=2e-5 * M_MAX)
                except Exception as e:  # report, don't hide
                    log(f"    M_L = {m_l:+.3f} N m: FMU error {e}")
                    continue
                eta = eta_of(d["M_R"], d["omega_R"], d["p_t"])
                rows.append(dict(phi_m_deg=phi_deg, mode="averaged", M_L=m_l, M_R=d["M_R"],
                                 omega_R=d["omega_R"], speed_rpm=d["omega_R"] * 30 / math.pi,
                                 P_m=d["M_R"] * d["omega_R"], p_t=d["p_t"], eta=eta,
                                 F_Rz=d["F_Rz"], kx_0=d["kx_0"], settled=ok, t_run=tr))
                log(f"    M_L = {m_l:+.3f} N m -> omega_R = {d['omega_R']:+8.4f} rad/s "
                    f"({d['omega_R'] * 30 / math.pi:+7.2f} rpm), M_R = {d['M_R']:+.4f} N m, "
                    f"P_m = {d['M_R'] * d['omega_R']:+.3f} W, eta = {eta:.3f}"
                    + ("" if ok else f"  [NOT settled after {tr * 1e3:.0f} ms]"))
    # check points in instantaneous mode (carrier resolved), each beside a
    # period-averaged steady state at exactly the same load
    checks = ([(-90, 0.45), (-60, 0.3)] if quick else
              [(phi, f) for phi in (-90, -75, -60, -45) for f in (0.2, 0.45, 0.7)] + [(90, 0.45)])
    inst_rows = []
    log(f"  {len(checks)} check points in instantaneous mode (carrier resolved, mean over 20 periods)")
    for phi_deg, f in checks:
        m_l = (-1.0 if phi_deg > 0 else 1.0) * f * M_MAX
        try:
            with fmu.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=F_N_RATED, M_L=m_l) as inst:
                ref, ok, _ = settle(inst, m_tol=2e-5 * M_MAX)
            ref_eta = eta_of(ref["M_R"], ref["omega_R"], ref["p_t"])
            with fmu.instance(phi_m=math.radians(phi_deg), contact_mode=1, F_N=F_N_RATED,
                              M_L=m_l, omega_R=ref["omega_R"]) as inst:
                t0 = time.time()
                r = period_mean(inst, t_settle=4e-3)
                cpu = time.time() - t0
        except Exception as e:
            log(f"    phi_m = {phi_deg:+d} deg, M_L = {m_l:+.3f}: FMU error {e}")
            continue
        eta = eta_of(r["M_R"], r["omega_R"], r["p_t"])
        row = dict(phi_m_deg=phi_deg, M_L=m_l, M_R_inst=r["M_R"], omega_R_inst=r["omega_R"],
                   P_m_inst=r["P_m"], p_t_inst=r["p_t"], eta_inst=eta, F_Rz_inst=r["F_Rz"],
                   M_R_ripple_pp=r["M_R_ripple_pp"], omega_drift=r["omega_drift"],
                   M_R_avg=ref["M_R"], omega_R_avg=ref["omega_R"], p_t_avg=ref["p_t"],
                   eta_avg=ref_eta, cpu_s=cpu)
        inst_rows.append(row)
        rows.append(dict(phi_m_deg=phi_deg, mode="instantaneous", M_L=m_l, M_R=r["M_R"],
                         omega_R=r["omega_R"], speed_rpm=r["omega_R"] * 30 / math.pi,
                         P_m=r["P_m"], p_t=r["p_t"], eta=eta, F_Rz=r["F_Rz"], kx_0=r["kx_0"],
                         settled=True, t_run=4e-3 + 20 * T_S))
        log(f"    phi_m = {phi_deg:+d} deg, M_L = {m_l:+.3f} N m: omega_R = {r['omega_R']:+.4f} "
            f"(averaged {ref['omega_R']:+.4f}) rad/s, <p_t> = {r['p_t']:.3f} ({ref['p_t']:.3f}) W, "
            f"eta = {eta:.4f} ({ref_eta:.4f}), M_R ripple {r['M_R_ripple_pp']:.3f} N m p-p  [{cpu:.1f} s]")
    return rows, inst_rows


def plot_speed_torque(rows, out):
    q400 = cf_q_of_force(F_N_RATED)
    styles = {90: "C0", 75: "C1", 60: "C2", 45: "C3"}
    avg = [r for r in rows if r["mode"] == "averaged"]
    ins = [r for r in rows if r["mode"] == "instantaneous"]

    def curve(phi):
        rr = sorted((r for r in avg if r["phi_m_deg"] == phi), key=lambda r: r["M_L"])
        return rr

    # closed form (ideal wave, case 1/4 range 0 <= v <= 1 only)
    vcf = np.linspace(0, 1, 400)
    m_cf = cf_torque(vcf, q400)
    w_cf = vcf * V_H_HAT / R_W

    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for phi in (-90, -75, -60, -45, 90):
        rr = curve(phi)
        if not rr:
            continue
        c = styles[abs(phi)]
        ax.plot([r["M_R"] for r in rr], [r["speed_rpm"] for r in rr], "o-" if phi < 0 else "s--",
                color=c, ms=4, label=f"FMU, φm = {phi:+d}°")
    ok = m_cf > 0
    ax.plot(m_cf[ok], w_cf[ok] * 30 / math.pi, "k:", lw=1.5, label="closed form (13), ideal wave")
    ax.plot(-m_cf[ok], -w_cf[ok] * 30 / math.pi, "k:", lw=1.5)
    if ins:
        ax.plot([r["M_R"] for r in ins], [r["speed_rpm"] for r in ins], "kx", ms=9, mew=2,
                label="FMU, instantaneous contact")
    for s in (1, -1):
        ax.axvline(s * M_MAX, color="grey", lw=0.8, ls="--")
    ylo = ax.get_ylim()[0]
    ax.text(M_MAX, ylo, " μ F_N R_w", color="grey", fontsize=8, ha="right", va="bottom", rotation=90)
    ax.text(-M_MAX, ylo, " −μ F_N R_w", color="grey", fontsize=8, ha="left", va="bottom", rotation=90)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("torque M_R = M_L  [N·m]")
    ax.set_ylabel("speed  [rpm]")
    ax.set_title("Fig. 3: speed–torque, ŵ1 = ŵ2 = 0.98 µm, F_N = 400 N, f_s = 45 kHz")
    ax.legend(fontsize=8, loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_speed_torque.png"), dpi=120)
    plt.close(fig)

    for fname, key, ylabel, title in (
            ("fig4_power_torque.png", "P_m", "output power P_m  [W]", "Fig. 4: output power vs torque"),
            ("fig5_efficiency_torque.png", "eta", "efficiency η_S/R", "Fig. 5: efficiency vs torque")):
        fig, ax = plt.subplots(figsize=(7, 5))
        for phi in (-90, -75, -60, -45):
            rr = [r for r in curve(phi) if r["M_R"] * r["omega_R"] > 0]
            if not rr:
                continue
            ax.plot([abs(r["M_R"]) for r in rr], [r[key] for r in rr], "o-", ms=4,
                    color=styles[abs(phi)], label=f"FMU, |φm| = {abs(phi)}°")
        rr = [r for r in curve(90) if r["M_R"] * r["omega_R"] > 0]
        if rr:
            ax.plot([abs(r["M_R"]) for r in rr], [r[key] for r in rr], "s", mfc="none", ms=7,
                    color="C0", label="FMU, φm = +90° (|M_R|)")
        if key == "P_m":
            ax.plot(m_cf[ok], (m_cf * w_cf)[ok], "k:", lw=1.5, label="closed form (13), ideal wave")
            ax.plot([1.1], [3.2], "r*", ms=12, label="paper: 3.2 W at 1.1 N·m")
        else:
            ax.plot(m_cf[ok], cf_eta(vcf, q400)[ok], "k:", lw=1.5, label="closed form (14), ideal wave")
        if ins:
            ax.plot([abs(r["M_R"]) for r in ins], [r[key] for r in ins], "kx", ms=9, mew=2,
                    label="FMU, instantaneous contact")
        ax.set_xlabel("torque |M_R|  [N·m]  (motoring)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fname), dpi=120)
        plt.close(fig)


# --------------------------------------------------------------------------
# (b) Figs. 6-8
# --------------------------------------------------------------------------
Q_FIGS = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]


def stall_torque_cf(q):
    return float(cf_torque(0.0, q))


def normalised_point(inst, m_l):
    inst.set("M_L", m_l)
    d, ok, tr = settle(inst, m_tol=2e-5 * MU * inst.inputs["F_N"] * R_W)
    vh = d["v_h_hat"] if d["v_h_hat"] > 0 else V_H_HAT
    w_hat = d["w_hat"] if d["w_hat"] > 0 else W_HAT
    p_hat = MU * N_WAVES * C_N * A_SURF * OMEGA_S * w_hat**2
    p_m = d["M_R"] * d["omega_R"]
    return dict(M_L=m_l, M_R=d["M_R"], omega_R=d["omega_R"], v=d["omega_R"] * R_W / vh,
                P_norm=p_m / p_hat, P_m=p_m, p_t=d["p_t"], eta=eta_of(d["M_R"], d["omega_R"], d["p_t"]),
                kx_0=d["kx_0"], F_Rz=d["F_Rz"], settled=ok, t_run=tr)


def exp_normalised(fmu, quick):
    log("(b) Figs. 6-8: normalised power and efficiency vs v for several k x0 "
        "(phi_m = -90 deg, F_N from (9) for each k x0, period-averaged contact)")
    fracs = [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9] if quick else \
        [round(0.0625 * i, 4) for i in range(16)] + [0.97]
    rows = []
    for qp in Q_FIGS:
        q = qp * math.pi
        f_n = cf_force(q)
        m_st = stall_torque_cf(q)   # only to pick the load range
        log(f"  k x0 = {qp:.2f} pi: F_N = {f_n:.1f} N, {len(fracs)} load points")
        with fmu.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.0) as inst:
            for fr in fracs:
                try:
                    r = normalised_point(inst, fr * m_st)
                except Exception as e:
                    log(f"    M_L = {fr * m_st:.3f}: FMU error {e}")
                    continue
                r.update(q_over_pi=qp, F_N=f_n,
                         P_norm_cf=float(cf_power(r["v"], q)), eta_cf=float(cf_eta(r["v"], q)))
                rows.append(r)
                log(f"    M_L = {fr * m_st:.3f} N m: k x0 = {r['kx_0'] / math.pi:.4f} pi, v = {r['v']:.4f}, "
                    f"P_m/P^ = {r['P_norm']:.4f} (13: {r['P_norm_cf']:.4f}), "
                    f"eta = {r['eta']:.4f} (14: {r['eta_cf']:.4f})"
                    + ("" if r["settled"] else "  [NOT settled]"))
    return rows


def plot_normalised(rows, out):
    v = np.linspace(0, 1, 500)
    figs = (("fig6_power_vs_v.png", "P_m / P̂", "Fig. 6: normalised output power vs v"),
            ("fig7_efficiency_vs_v.png", "η_S/R", "Fig. 7: efficiency vs v"),
            ("fig8_power_efficiency_vs_v.png", "(P_m / P̂)·η_S/R", "Fig. 8: power × efficiency vs v"))
    for i, (fname, ylabel, title) in enumerate(figs):
        fig, ax = plt.subplots(figsize=(7, 5))
        for j, qp in enumerate(Q_FIGS):
            q = qp * math.pi
            c = plt.cm.viridis(j / max(1, len(Q_FIGS) - 1))
            p = cf_power(v, q)
            e = cf_eta(v, q)
            y = (p, e, p * e)[i]
            m = p > 0
            ax.plot(v[m], y[m], "-", color=c, lw=1.2)
            rr = [r for r in rows if r["q_over_pi"] == qp and r["P_m"] > 0 and r["v"] > 0]
            yy = [(r["P_norm"], r["eta"], r["P_norm"] * r["eta"])[i] for r in rr]
            ax.plot([r["v"] for r in rr], yy, "o", color=c, ms=4, label=f"k x0 = {qp:.1f}π")
        ax.plot([], [], "k-", lw=1.2, label="closed forms (13), (14)")
        ax.plot([], [], "ko", ms=4, label="FMU steady states")
        ax.set_xlabel("v = v_R / v̂_h")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.set_xlim(0, 1)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7, ncol=2)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, fname), dpi=120)
        plt.close(fig)


# --------------------------------------------------------------------------
# (c) Start-up transient
# --------------------------------------------------------------------------
def exp_startup(fmu, quick):
    t_end = 20e-3
    t_step = 10e-3
    h = 10e-6
    f_n = F_N_RATED
    w_rest = -f_n * K / (2 * math.pi * N_WAVES * C_N)   # rotor resting on the still stator
    log(f"(c) start-up from rest: phi_m = +90 deg (negative rotation), stator switched on at t = 0, "
        f"rotor at rest on it (w_R = {w_rest * 1e6:.3f} um), M_L = -0.5 N m, step to -1.0 N m at "
        f"{t_step * 1e3:.0f} ms; instantaneous contact, {t_end * 1e3:.0f} ms")
    series = {}
    for mode, name in ((1, "instantaneous"), (2, "averaged")):
        rec = []
        t0 = time.time()
        try:
            with fmu.instance(phi_m=math.pi / 2, contact_mode=mode, F_N=f_n, M_L=-0.5,
                              equilibrium_start=False, w_R=w_rest, w_R_dot=0.0, omega_R=0.0) as inst:
                d = inst.getd("w_R", "omega_R", "M_R", "F_Rz", "kx_0", "p_t")
                rec.append((0.0, d))
                nsteps = int(round(t_end / h))
                for i in range(nsteps):
                    if abs(inst.t - t_step) < h / 2:
                        inst.set("M_L", -1.0)
                    inst.step(h)
                    d = inst.getd("w_R", "omega_R", "M_R", "F_Rz", "kx_0", "p_t")
                    rec.append((inst.t, d))
                    if (i + 1) % (nsteps // 4) == 0:
                        log(f"  {name}: t = {inst.t * 1e3:5.1f} ms, omega_R = {d['omega_R']:+.4f} rad/s, "
                            f"M_R = {d['M_R']:+.4f} N m, F_Rz = {d['F_Rz']:.2f} N")
        except Exception as e:
            log(f"  {name}: FMU error {e}")
        series[name] = rec
        log(f"  {name}: {len(rec)} samples in {time.time() - t0:.1f} s")
    # the same start with a non-ideal wave (phi_m = +60 deg), first 1 ms sampled
    # finely enough to see the carrier ripple at 2 f_s
    log("  non-ideal wave phi_m = +60 deg, first 1 ms at T_s/32 (the ripple at 2 f_s)")
    for mode, name in ((1, "instantaneous"), (2, "averaged")):
        rec = []
        try:
            with fmu.instance(phi_m=math.radians(60), contact_mode=mode, F_N=f_n, M_L=-0.5,
                              equilibrium_start=False, w_R=w_rest, w_R_dot=0.0, omega_R=0.0) as inst:
                rec.append((0.0, inst.getd("w_R", "omega_R", "M_R", "F_Rz", "kx_0", "p_t")))
                dt = T_S / 32
                for _ in range(int(round(1e-3 / dt))):
                    inst.step(dt)
                    rec.append((inst.t, inst.getd("w_R", "omega_R", "M_R", "F_Rz", "kx_0", "p_t")))
        except Exception as e:
            log(f"  {name}: FMU error {e}")
        series[f"{name}, phi_m = +60 deg"] = rec
        if rec:
            log(f"  {name}: {len(rec)} samples, at 1 ms omega_R = {rec[-1][1]['omega_R']:+.4f} rad/s, "
                f"M_R = {rec[-1][1]['M_R']:+.4f} N m")
    return series


STARTUP_KEYS = (("w_R", 1e6, "w_R  [µm]"), ("omega_R", 30 / math.pi, "ω_R  [rpm]"),
                ("M_R", 1.0, "M_R  [N·m]"), ("F_Rz", 1.0, "F_Rz  [N]"))


def plot_transients(series, runs, out, filename, title, lw, load_lines=()):
    """w_R, ω_R, M_R, F_Rz over time for the recorded runs [(name, style)]."""
    fig, axs = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for name, style in runs:
        rec = series.get(name) or []
        if not rec:
            continue
        t = np.array([r[0] for r in rec]) * 1e3
        for ax, (k, s, lab) in zip(axs, STARTUP_KEYS):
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
    fig.savefig(os.path.join(out, filename), dpi=120)
    plt.close(fig)


def plot_startup(series, out):
    plot_transients(series, (("instantaneous", "C0-"), ("averaged", "C1--")), out,
                    "startup_transient.png",
                    "Start-up from rest, φm = +90°, F_N = 400 N; M_L = −0.5 → −1.0 N·m at 10 ms",
                    lw=1, load_lines=(-0.5, -1.0))
    plot_transients(series, (("instantaneous, phi_m = +60 deg", "C0-"),
                             ("averaged, phi_m = +60 deg", "C1--")), out,
                    "startup_nonideal_1ms.png",
                    "Start-up, non-ideal wave φm = +60°: the first ms (ripple at 2 f_s = 90 kHz)",
                    lw=0.8)


# --------------------------------------------------------------------------
# (d) Claims: optimisation through the FMU
# --------------------------------------------------------------------------
GR = (math.sqrt(5) - 1) / 2


def golden_max(f, a, b, n_eval):
    """Maximise a unimodal f on [a, b] with n_eval evaluations; finish with a
    parabola through the best three points.  Returns (x*, f(x*) estimate, best sample)."""
    pts = {}

    def ev(x):
        if x not in pts:
            pts[x] = f(x)
        return pts[x][0]

    c, d = b - GR * (b - a), a + GR * (b - a)
    fc, fd = ev(c), ev(d)
    for _ in range(max(0, n_eval - 2)):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - GR * (b - a)
            fc = ev(c)
        else:
            a, c, fc = c, d, fd
            d = a + GR * (b - a)
            fd = ev(d)
    xs = sorted(pts, key=lambda x: pts[x][0], reverse=True)[:3]
    best = xs[0]
    x_star, y_star = best, pts[best][0]
    if len(xs) == 3:
        x = np.array(sorted(xs))
        y = np.array([pts[xx][0] for xx in x])
        A = np.polyfit(x, y, 2)
        if A[0] < 0:
            xv = -A[1] / (2 * A[0])
            if x[0] <= xv <= x[-1]:
                x_star, y_star = float(xv), float(np.polyval(A, xv))
    return x_star, y_star, pts[best][1]


def fmu_opt_over_load(fmu, q, what, n_eval):
    """max over M_L of P_m/P_hat (what='P') or (P_m/P_hat)*eta ('Peta') at F_N(q)."""
    f_n = cf_force(q)
    m_st = stall_torque_cf(q)
    with fmu.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.45 * m_st) as inst:
        def f(frac):
            r = normalised_point(inst, frac * m_st)
            val = r["P_norm"] if what == "P" else (r["P_norm"] * r["eta"] if r["P_m"] > 0 else -1.0)
            return val, r
        x, y, r = golden_max(f, 0.15, 0.9, n_eval)
    return y, r


def exp_claims(fmu, st_rows, quick):
    log("(d) claims: optimisation through the FMU")
    ne_in, ne_out = (7, 6) if quick else (9, 8)
    res = {}

    # optimal k x0 for power and for power x efficiency
    for what, lo, hi in (("P", 0.60, 0.82), ("Peta", 0.42, 0.62)):
        log(f"  optimal k x0 for max {what}: golden search in [{lo}, {hi}] pi")
        trace = []

        def g(qp):
            y, r = fmu_opt_over_load(fmu, qp * math.pi, what, ne_in)
            trace.append((qp, y, r))
            log(f"    k x0 = {qp:.4f} pi: max_v {what} = {y:.4f} at v = {r['v']:.3f}")
            return y, r
        qp, y, r = golden_max(g, lo, hi, ne_out)
        res[f"q_opt_{what}"] = (qp, y, r)
        log(f"  -> k x0 = {qp:.4f} pi, max {what} = {y:.4f}")

    # power and loss trade-off between q_opt_P and pi/2, at the max-power points
    log("  trade-off: max-power points at k x0 = q_opt(P) and pi/2")
    qP = res["q_opt_P"][0] * math.pi
    yP, rP = fmu_opt_over_load(fmu, qP, "P", ne_in + 2)
    yH, rH = fmu_opt_over_load(fmu, math.pi / 2, "P", ne_in + 2)
    res["tradeoff"] = (yP, rP, yH, rH)

    # F_N giving k x0 = pi/2, and k x0 at 350 N and 400 N
    log("  F_N for k x0 = pi/2 (secant on F_N, kx_0 read from the FMU at axial steady state)")

    def kx0_at(f_n):
        with fmu.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.0) as inst:
            d, ok, _ = settle(inst, m_tol=1e-4 * MU * f_n * R_W)
            return d["kx_0"]
    f0, f1 = 150.0, 250.0
    k0, k1 = kx0_at(f0) - math.pi / 2, kx0_at(f1) - math.pi / 2
    for _ in range(20):
        if abs(k1) < 1e-10 or k1 == k0:
            break
        f0, f1, k0 = f1, f1 - k1 * (f1 - f0) / (k1 - k0), k1
        k1 = kx0_at(f1) - math.pi / 2
    res["F_N_half_pi"] = f1
    res["q_350"] = kx0_at(350.0)
    res["q_400"] = kx0_at(400.0)
    log(f"  -> F_N = {f1:.2f} N; k x0(350 N) = {res['q_350'] / math.pi:.4f} pi, "
        f"k x0(400 N) = {res['q_400'] / math.pi:.4f} pi")

    # P_m,max at the rated point, both directions
    for phi_deg in (-90, 90):
        s = -1.0 if phi_deg > 0 else 1.0
        log(f"  P_m,max at F_N = 400 N, phi_m = {phi_deg:+d} deg (golden search on M_L)")
        with fmu.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=F_N_RATED,
                          M_L=s * 0.5 * M_MAX) as inst:
            def f(frac):
                inst.set("M_L", s * frac * M_MAX)
                d, ok, _ = settle(inst, m_tol=2e-5 * M_MAX)
                return d["M_R"] * d["omega_R"], d
            x, y, d = golden_max(f, 0.2, 0.8, ne_in + 2)
        res[f"Pmax_{phi_deg}"] = (y, s * x * M_MAX, d)
        log(f"  -> P_m,max = {y:.4f} W at M_L = {s * x * M_MAX:+.4f} N m")

    # maximum torque: run-away beyond mu F_N R_w in both directions
    log("  maximum torque: load beyond mu F_N R_w, the rotor runs away, M_R saturates")
    for s in (1.0, -1.0):
        with fmu.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=F_N_RATED, M_L=s * 1.25 * M_MAX) as inst:
            for _ in range(40):
                inst.step(2.5e-4)
            d = inst.getd("M_R", "omega_R", "F_Rz")
        res[f"Msat_{int(s)}"] = d
        log(f"    M_L = {s * 1.25 * M_MAX:+.3f} N m: after 10 ms omega_R = {d['omega_R']:+.2f} rad/s "
            f"(v = {d['omega_R'] * R_W / V_H_HAT:+.2f}), M_R = {d['M_R']:+.4f} N m")

    # standstill torque at 400 N: M_R at omega_R = 0 (start value), both directions
    for phi_deg in (-90, 90):
        with fmu.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=F_N_RATED, omega_R=0.0) as inst:
            res[f"M_standstill_{phi_deg}"] = inst.get("M_R")[0]
    log(f"  standstill torque M_R(omega_R = 0): {res['M_standstill_-90']:+.4f} N m (phi_m = -90 deg), "
        f"{res['M_standstill_90']:+.4f} N m (phi_m = +90 deg)")
    return res


def sweep_summary(rows):
    """Per phi_m: no-load speed, standstill torque, P_m,max (parabola through the
    best 3 sweep points) and the torque there, max efficiency."""
    out = []
    for phi in (-90, -75, -60, -45, 90):
        rr = sorted((r for r in rows if r["phi_m_deg"] == phi and r["mode"] == "averaged"),
                    key=lambda r: abs(r["M_L"]))
        if len(rr) < 3:
            continue
        s = 1 if phi < 0 else -1
        by_m = sorted(rr, key=lambda r: s * r["M_L"])

        def cross(key_x, key_y):
            for r0, r1 in zip(by_m, by_m[1:]):
                y0, y1 = r0[key_y], r1[key_y]
                if (y0 > 0) != (y1 > 0) or y0 == 0:
                    return r0[key_x] + (r1[key_x] - r0[key_x]) * (0 - y0) / (y1 - y0)
            return float("nan")
        w0 = cross("omega_R", "M_L")
        m0 = cross("M_R", "omega_R")
        mot = [r for r in by_m if r["P_m"] > 0]
        i = max(range(len(mot)), key=lambda j: mot[j]["P_m"]) if mot else None
        pmax, mpmax = float("nan"), float("nan")
        if i is not None:
            pmax, mpmax = mot[i]["P_m"], mot[i]["M_R"]
            if 0 < i < len(mot) - 1:
                x = np.array([mot[j]["M_R"] for j in (i - 1, i, i + 1)])
                y = np.array([mot[j]["P_m"] for j in (i - 1, i, i + 1)])
                A = np.polyfit(x, y, 2)
                if A[0] < 0:
                    mpmax = float(-A[1] / (2 * A[0]))
                    pmax = float(np.polyval(A, mpmax))
        etamax = max((r["eta"] for r in mot if not math.isnan(r["eta"])), default=float("nan"))
        out.append(dict(phi_m_deg=phi, no_load_omega=w0, no_load_rpm=w0 * 30 / math.pi,
                        standstill_torque=m0, P_max=pmax, M_at_P_max=mpmax, eta_max=etamax,
                        M_R_min=min(r["M_R"] for r in rr), M_R_max=max(r["M_R"] for r in rr)))
    return out


# --------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------
def fmt_pi(q):
    return f"{q / math.pi:.3f}π"


def verdict(model, paper, tol_agree=0.03, tol_close=0.10):
    rel = (model - paper) / paper
    word = "agrees" if abs(rel) <= tol_agree else ("close" if abs(rel) <= tol_close else "DIFFERS")
    return f"{word} ({rel * 100:+.1f} %)"


def vs_cf(fmu_val, cf_val, tol=2e-3):
    rel = abs(fmu_val - cf_val) / max(abs(cf_val), 1e-12)
    return "= closed form" if rel <= tol else f"≠ closed form ({rel * 100:.2f} %)"


def claims_table(res, summary, inst_rows, norm_rows):
    """Rows (claim, paper, closed form, FMU, FMU vs closed form, model vs paper),
    every verdict computed from the numbers."""
    q400_cf = cf_q_of_force(F_N_RATED)
    qP_cf, yP_cf = cf_opt_q("P")
    qE_cf, yE_cf = cf_opt_q("Peta", 0.3, 0.9)
    vP_cf, _ = cf_opt_over_v(q400_cf, "P")
    pmax_cf = float(cf_power(vP_cf, q400_cf)) * P_HAT
    mpmax_cf = float(cf_torque(vP_cf, q400_cf))
    m0_cf = float(cf_torque(0.0, q400_cf))

    def cf_pt(q):
        v, p = cf_opt_over_v(q, "P")
        e = float(cf_eta(v, q))
        return p, p / e - p, e
    pa, la, ea = cf_pt(qP_cf)
    pb, lb, eb = cf_pt(math.pi / 2)

    rows = []
    add = lambda *r: rows.append(tuple(str(x) for x in r))
    qP, yP, rP = res["q_opt_P"]
    qE, yE, rE = res["q_opt_Peta"]
    add("k·x0 of max power (Fig. 6)", "√2/2·π = 0.707π", f"{qP_cf / math.pi:.3f}π",
        f"{qP:.3f}π (P/P̂ {yP:.3f}, v {rP['v']:.2f})", vs_cf(qP, qP_cf / math.pi),
        verdict(qP, math.sqrt(2) / 2))
    add("k·x0 of max P·η (Fig. 8)", "π/2 = 0.500π", f"{qE_cf / math.pi:.3f}π",
        f"{qE:.3f}π (Pη {yE:.3f}, v {rE['v']:.2f})", vs_cf(qE, qE_cf / math.pi), verdict(qE, 0.5))
    add("k·x0 at F_N = 400 N", "≈ 0.707π ('optimised')", f"{q400_cf / math.pi:.3f}π",
        f"{res['q_400'] / math.pi:.3f}π", vs_cf(res["q_400"], q400_cf), verdict(res["q_400"] / math.pi, math.sqrt(2) / 2))
    add("F_N for k·x0 = π/2", "≈ 350 N", f"{cf_force(math.pi / 2):.1f} N",
        f"{res['F_N_half_pi']:.1f} N (350 N → {res['q_350'] / math.pi:.3f}π)",
        vs_cf(res["F_N_half_pi"], cf_force(math.pi / 2)), verdict(res["F_N_half_pi"], 350.0))
    msat = min(abs(res["Msat_1"]["M_R"]), abs(res["Msat_-1"]["M_R"]))
    add("max torque μ F_N R_w (non-motoring)", f"{M_MAX:.3f} N·m", f"{M_MAX:.3f} N·m",
        f"{res['Msat_1']['M_R']:+.3f} / {res['Msat_-1']['M_R']:+.3f} N·m", vs_cf(msat, M_MAX),
        verdict(msat, M_MAX))
    add("standstill torque (φm = ∓90°)", "—", f"{m0_cf:.3f} N·m",
        f"{res['M_standstill_-90']:+.3f} / {res['M_standstill_90']:+.3f} N·m",
        vs_cf(abs(res["M_standstill_-90"]), m0_cf), "(no claim)")
    p90, m90, _ = res["Pmax_-90"]
    p90b, m90b, _ = res["Pmax_90"]
    add("P_m,max, |φm| = 90° (Fig. 4)", "3.2 W", f"{pmax_cf:.2f} W",
        f"{p90:.3f} W (φm = +90°: {p90b:.3f} W)", vs_cf(p90, pmax_cf),
        verdict(p90, 3.2) + "; f_s = 45 kHz was chosen for it")
    add("torque at P_m,max (Fig. 4)", "1.1 N·m", f"{mpmax_cf:.2f} N·m",
        f"{m90:+.3f} N·m (φm = +90°: {m90b:+.3f})", vs_cf(m90, mpmax_cf), verdict(m90, 1.1))
    yPa, rPa, yH, rH = res["tradeoff"]
    dP_f = 1 - yH / yPa
    lossA, lossH = rPa["p_t"] - rPa["P_m"], rH["p_t"] - rH["P_m"]
    dL_f = 1 - lossH / lossA
    dLf_f = 1 - (1 - rH["eta"]) / (1 - rPa["eta"])
    add("power lost, k·x0 opt → π/2 (max-P points)", "≈ 18 %", f"{(1 - pb / pa) * 100:.1f} %",
        f"{dP_f * 100:.1f} %", vs_cf(dP_f, 1 - pb / pa, 5e-3), verdict(dP_f, 0.18))
    add("losses ⟨p_t⟩−P_m saved, same points", "≈ 39 %", f"{(1 - lb / la) * 100:.1f} %",
        f"{dL_f * 100:.1f} %", vs_cf(dL_f, 1 - lb / la, 5e-3), verdict(dL_f, 0.39))
    add("  … as loss fraction 1−η instead", "≈ 39 %", f"{(1 - (1 - eb) / (1 - ea)) * 100:.1f} %",
        f"{dLf_f * 100:.1f} %", vs_cf(dLf_f, 1 - (1 - eb) / (1 - ea), 5e-3), verdict(dLf_f, 0.39))
    # qualitative claims of Figs. 3-5, from the sweep
    sm = {s["phi_m_deg"]: s for s in summary}
    order = [p for p in (-90, -75, -60, -45) if p in sm]
    if len(order) == 4:
        dec = lambda key: all(sm[a][key] > sm[b][key] for a, b in zip(order, order[1:]))
        add("curves lowered as |φm| leaves 90° (Fig. 3)", "yes",
            "—", "no-load " + "/".join(f"{sm[p]['no_load_rpm']:.1f}" for p in order) + " rpm",
            "—", "agrees" if dec("no_load_rpm") and dec("standstill_torque") else "DIFFERS")
        add("P_m,max drops, moves in torque (Fig. 4)", "yes",
            "—", "/".join(f"{sm[p]['P_max']:.2f} W@{sm[p]['M_at_P_max']:.2f}" for p in order),
            "—", "agrees" if dec("P_max") else "DIFFERS")
        add("η best for the ideal wave (Fig. 5)", "yes", "—",
            "η_max " + "/".join(f"{sm[p]['eta_max']:.3f}" for p in order), "—",
            "agrees" if dec("eta_max") else "DIFFERS")
    if 90 in sm and -90 in sm:
        s90, sm90 = sm[90], sm[-90]
        ok = s90["no_load_omega"] < 0 < sm90["no_load_omega"] and s90["standstill_torque"] < 0
        add("φm = +90° turns negative (M_R < 0 loaded)", "sign convention", "—",
            f"{s90['no_load_rpm']:+.1f} rpm, standstill {s90['standstill_torque']:+.3f} N·m", "—",
            "as documented" if ok else "WRONG SIGN")
    if inst_rows:
        w_ref = V_H_HAT / R_W
        dw = max(abs(r["omega_R_inst"] - r["omega_R_avg"]) for r in inst_rows) / w_ref
        de = max((abs(r["eta_inst"] - r["eta_avg"]) for r in inst_rows
                  if not (math.isnan(r["eta_inst"]) or math.isnan(r["eta_avg"]))), default=float("nan"))
        add("instantaneous vs period-averaged contact", "—", "—",
            f"{len(inst_rows)} points: max |Δω|/(v̂_h/R_w) {dw:.1e}, max |Δη| {de:.1e}", "—", "(model check)")
    if norm_rows:
        pts = [r for r in norm_rows if r["P_m"] > 0 and 0 < r["v"] <= 1]
        dp = max(abs(r["P_norm"] - r["P_norm_cf"]) for r in pts)
        de = max(abs(r["eta"] - r["eta_cf"]) for r in pts)
        add("Figs. 6–8: FMU steady states vs (13), (14)", "—", "—",
            f"{len(pts)} points: max |ΔP/P̂| {dp:.1e}, max |Δη| {de:.1e}", "—", "(model check)")
    return rows


def print_table(rows, out):
    head = ("claim", "paper", "closed form", "FMU (measured)", "FMU vs closed form", "model vs paper")
    widths = [max(len(str(r[i])) for r in rows + [head]) for i in range(len(head))]
    lines = []
    sep = "-+-".join("-" * w for w in widths)
    lines.append(" | ".join(h.ljust(w) for h, w in zip(head, widths)).rstrip())
    lines.append(sep)
    for r in rows:
        lines.append(" | ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip())
    text = "\n".join(lines)
    print(text, flush=True)
    with open(os.path.join(out, "claims.txt"), "w", encoding="utf-8") as f:
        f.write(text + "\n")
    write_csv(os.path.join(out, "claims.csv"), [dict(zip(head, r)) for r in rows])
    md = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    md += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
    with open(os.path.join(out, "claims.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(md) + "\n")


def write_csv(path, rows):
    if not rows:
        return
    keys = list(rows[0].keys())
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow(r)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "USMContact.fmu"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out"))
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--quick", action="store_true", help="fewer points (a smoke run)")
    ap.add_argument("--only", default="abcd", help="experiments to run, e.g. 'ac'")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if not os.path.isfile(args.fmu):
        sys.exit(f"demo: {args.fmu} not found: run pack/build first")
    fmu = FMU(args.fmu, args.tolerance)
    log(f"FMU {args.fmu}: {fmu.md.modelName} {fmu.md.generationTool or ''}, GUID {fmu.md.guid}")
    log(f"rated point: P_hat = {P_HAT:.3f} W, v_h_hat = {V_H_HAT:.4f} m/s, mu F_N R_w = {M_MAX:.3f} N m, "
        f"k x0(400 N) by (9) = {cf_q_of_force(F_N_RATED) / math.pi:.4f} pi")

    st_rows, inst_rows, norm_rows, res, summary = [], [], [], None, []
    if "a" in args.only:
        st_rows, inst_rows = exp_speed_torque(fmu, args.quick)
        write_csv(os.path.join(args.out, "fig3_5_speed_torque.csv"), st_rows)
        write_csv(os.path.join(args.out, "instantaneous_check.csv"), inst_rows)
        plot_speed_torque(st_rows, args.out)
        summary = sweep_summary(st_rows)
        write_csv(os.path.join(args.out, "fig3_5_summary.csv"), summary)
        log("  per-curve summary (from the sweep points):")
        print(f"    {'phi_m':>6} | {'no-load speed':>14} | {'standstill M_R':>14} | "
              f"{'P_m,max':>8} | {'at M_R':>8} | {'eta max':>7}")
        for s in summary:
            print(f"    {s['phi_m_deg']:+5d}° | {s['no_load_rpm']:+10.2f} rpm | {s['standstill_torque']:+10.3f} N·m |"
                  f" {s['P_max']:6.3f} W | {s['M_at_P_max']:+6.3f} | {s['eta_max']:7.3f}")
        sys.stdout.flush()
    if "b" in args.only:
        norm_rows = exp_normalised(fmu, args.quick)
        write_csv(os.path.join(args.out, "fig6_8_normalised.csv"), norm_rows)
        plot_normalised(norm_rows, args.out)
        dev = [abs(r["P_norm"] - r["P_norm_cf"]) for r in norm_rows
               if r["P_m"] > 0 and 0 < r["v"] <= 1 and not math.isnan(r["P_norm_cf"])]
        deve = [abs(r["eta"] - r["eta_cf"]) for r in norm_rows
                if r["P_m"] > 0 and 0 < r["v"] <= 1 and not math.isnan(r["eta_cf"])]
        if dev:
            log(f"  FMU vs closed forms over {len(dev)} points: max |ΔP/P̂| = {max(dev):.2e}, "
                f"max |Δη| = {max(deve):.2e}")
    if "c" in args.only:
        series = exp_startup(fmu, args.quick)
        rows = []
        for name, rec in series.items():
            for t, d in rec:
                rows.append(dict(mode=name, t=t, **d))
        write_csv(os.path.join(args.out, "startup_transient.csv"), rows)
        plot_startup(series, args.out)
    if "d" in args.only:
        if not st_rows:
            st_rows, inst_rows = exp_speed_torque(fmu, True)
            summary = sweep_summary(st_rows)
        res = exp_claims(fmu, st_rows, args.quick)
        print()
        print("Paper's checkable claims (Maas, Ide, Grotstollen) beside the model:")
        print_table(claims_table(res, summary, inst_rows, norm_rows), args.out)
    print()
    log(f"done: figures and CSV in {args.out}")


if __name__ == "__main__":
    main()
