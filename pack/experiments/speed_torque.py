"""(a) Figs. 3-5: speed, output power and efficiency vs torque at the rated
point, for |phi_m| = 90, 75, 60, 45 deg (and +90 deg, the mirrored curve
that checks the sign convention).

Every point is a steady state of the FMU (Co-Simulation, contact_mode = 2,
period-averaged) under a load torque M_L; a few are repeated with the
carrier resolved (contact_mode = 1) beside the averaged one at the same load."""
import math
import time

import numpy as np
import matplotlib.pyplot as plt

import idealwave
from .common import eta_of, log, period_mean, rpm, settle

PHIS = (-90, -75, -60, -45, 90)
STYLES = {90: "C0", 75: "C1", 60: "C2", 45: "C3"}


def direction(phi_deg):
    """Sign of the driving direction: phi_m = +90 deg turns negative."""
    return -1.0 if phi_deg > 0 else 1.0


def load_fractions(quick):
    """Load torques as fractions of mu F_N R_w, in the driving direction."""
    if quick:
        return [-0.6, -0.3, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 0.97]
    return ([-0.95, -0.8, -0.6, -0.4, -0.2, -0.1] + [round(0.05 * i, 2) for i in range(19)]
            + [0.94, 0.97, 0.99])


def averaged_curve(rated, phi_deg, fracs):
    """One speed-torque curve: steady states over the loads, one instance."""
    m_max = rated.m_max
    s = direction(phi_deg)
    rows = []
    log(f"  phi_m = {phi_deg:+d} deg: {len(fracs)} load points")
    with rated.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=rated.F_N,
                        M_L=s * fracs[0] * m_max) as inst:
        for f in sorted(fracs):
            m_l = s * f * m_max
            inst.set(M_L=m_l)
            try:
                d, ok, tr = settle(inst, m_tol=2e-5 * m_max)
            except Exception as e:  # report, don't hide
                log(f"    M_L = {m_l:+.3f} N m: FMU error {e}")
                continue
            eta = eta_of(d["M_R"], d["omega_R"], d["p_t"])
            rows.append(dict(phi_m_deg=phi_deg, mode="averaged", M_L=m_l, M_R=d["M_R"],
                             omega_R=d["omega_R"], speed_rpm=rpm(d["omega_R"]),
                             P_m=d["M_R"] * d["omega_R"], p_t=d["p_t"], eta=eta,
                             F_Rz=d["F_Rz"], kx_0=d["kx_0"], settled=ok, t_run=tr))
            log(f"    M_L = {m_l:+.3f} N m -> omega_R = {d['omega_R']:+8.4f} rad/s "
                f"({rpm(d['omega_R']):+7.2f} rpm), M_R = {d['M_R']:+.4f} N m, "
                f"P_m = {d['M_R'] * d['omega_R']:+.3f} W, eta = {eta:.3f}"
                + ("" if ok else f"  [NOT settled after {tr * 1e3:.0f} ms]"))
    return rows


def instantaneous_check(rated, phi_deg, f):
    """The carrier-resolved contact (mean over 20 periods) beside the
    period-averaged steady state at the same load: (check row, sweep row)."""
    m_l = direction(phi_deg) * f * rated.m_max
    phi = math.radians(phi_deg)
    with rated.instance(phi_m=phi, contact_mode=2, F_N=rated.F_N, M_L=m_l) as inst:
        ref, _, _ = settle(inst, m_tol=2e-5 * rated.m_max)
    ref_eta = eta_of(ref["M_R"], ref["omega_R"], ref["p_t"])
    with rated.instance(phi_m=phi, contact_mode=1, F_N=rated.F_N, M_L=m_l,
                        omega_R=ref["omega_R"]) as inst:
        t0 = time.time()
        r = period_mean(inst, rated.t_s, t_settle=4e-3)
        cpu = time.time() - t0
    eta = eta_of(r["M_R"], r["omega_R"], r["p_t"])
    check = dict(phi_m_deg=phi_deg, M_L=m_l, M_R_inst=r["M_R"], omega_R_inst=r["omega_R"],
                 P_m_inst=r["P_m"], p_t_inst=r["p_t"], eta_inst=eta, F_Rz_inst=r["F_Rz"],
                 M_R_ripple_pp=r["M_R_ripple_pp"], omega_drift=r["omega_drift"],
                 M_R_avg=ref["M_R"], omega_R_avg=ref["omega_R"], p_t_avg=ref["p_t"],
                 eta_avg=ref_eta, cpu_s=cpu)
    row = dict(phi_m_deg=phi_deg, mode="instantaneous", M_L=m_l, M_R=r["M_R"],
               omega_R=r["omega_R"], speed_rpm=rpm(r["omega_R"]),
               P_m=r["P_m"], p_t=r["p_t"], eta=eta, F_Rz=r["F_Rz"], kx_0=r["kx_0"],
               settled=True, t_run=4e-3 + 20 * rated.t_s)
    log(f"    phi_m = {phi_deg:+d} deg, M_L = {m_l:+.3f} N m: omega_R = {r['omega_R']:+.4f} "
        f"(averaged {ref['omega_R']:+.4f}) rad/s, <p_t> = {r['p_t']:.3f} ({ref['p_t']:.3f}) W, "
        f"eta = {eta:.4f} ({ref_eta:.4f}), M_R ripple {r['M_R_ripple_pp']:.3f} N m p-p  [{cpu:.1f} s]")
    return check, row


def run(rated, quick):
    """All curves and the instantaneous checks: (rows, check rows)."""
    log("(a) Figs. 3-5: speed, power, efficiency vs torque at F_N = "
        f"{rated.F_N:g} N, w1_hat = w2_hat = {rated.w_hat * 1e6:g} um, "
        f"f_s = {rated.motor.f_s / 1e3:g} kHz (period-averaged contact)")
    fr = load_fractions(quick)
    rows = []
    for phi_deg in PHIS:
        rows += averaged_curve(rated, phi_deg, fr)
    checks = ([(-90, 0.45), (-60, 0.3)] if quick else
              [(phi, f) for phi in (-90, -75, -60, -45) for f in (0.2, 0.45, 0.7)] + [(90, 0.45)])
    inst_rows = []
    log(f"  {len(checks)} check points in instantaneous mode (carrier resolved, mean over 20 periods)")
    for phi_deg, f in checks:
        try:
            check, row = instantaneous_check(rated, phi_deg, f)
        except Exception as e:
            log(f"    phi_m = {phi_deg:+d} deg, M_L = {direction(phi_deg) * f * rated.m_max:+.3f}: "
                f"FMU error {e}")
            continue
        inst_rows.append(check)
        rows.append(row)
    return rows, inst_rows


def _curve(avg, phi):
    return sorted((r for r in avg if r["phi_m_deg"] == phi), key=lambda r: r["M_L"])


def _closed_form(rated):
    """The ideal wave's speed-torque curve at the rated point, 0 <= v <= 1:
    (v, M_R, omega_R, where M_R > 0)."""
    q = rated.motor.q_of_force(rated.F_N, rated.w_hat)
    v = np.linspace(0, 1, 400)
    m = rated.motor.torque(v, q, rated.w_hat)
    return v, q, m, v * rated.v_h_hat / rated.motor.R_w, m > 0


def plot_fig3(rated, rows, out):
    """Fig. 3: speed vs torque, all curves, closed form and the checks."""
    avg = [r for r in rows if r["mode"] == "averaged"]
    ins = [r for r in rows if r["mode"] == "instantaneous"]
    _, _, m_cf, w_cf, ok = _closed_form(rated)
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    for phi in PHIS:
        rr = _curve(avg, phi)
        if rr:
            ax.plot([r["M_R"] for r in rr], [r["speed_rpm"] for r in rr],
                    "o-" if phi < 0 else "s--", color=STYLES[abs(phi)], ms=4,
                    label=f"FMU, φm = {phi:+d}°")
    ax.plot(m_cf[ok], rpm(w_cf[ok]), "k:", lw=1.5, label="closed form (13), ideal wave")
    ax.plot(-m_cf[ok], rpm(-w_cf[ok]), "k:", lw=1.5)
    if ins:
        ax.plot([r["M_R"] for r in ins], [r["speed_rpm"] for r in ins], "kx", ms=9, mew=2,
                label="FMU, instantaneous contact")
    m_max = rated.m_max
    for s in (1, -1):
        ax.axvline(s * m_max, color="grey", lw=0.8, ls="--")
    ylo = ax.get_ylim()[0]
    ax.text(m_max, ylo, " μ F_N R_w", color="grey", fontsize=8, ha="right", va="bottom", rotation=90)
    ax.text(-m_max, ylo, " −μ F_N R_w", color="grey", fontsize=8, ha="left", va="bottom", rotation=90)
    ax.axhline(0, color="k", lw=0.5)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("torque M_R = M_L  [N·m]")
    ax.set_ylabel("speed  [rpm]")
    ax.set_title(f"Fig. 3: speed–torque, ŵ1 = ŵ2 = {rated.w_hat * 1e6:g} µm, F_N = {rated.F_N:g} N, "
                 f"f_s = {rated.motor.f_s / 1e3:g} kHz")
    ax.legend(fontsize=8, loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "fig3_speed_torque.png", dpi=120)
    plt.close(fig)


def plot_fig4_5(rated, rows, out):
    """Figs. 4, 5: output power and efficiency vs |torque|, motoring points."""
    avg = [r for r in rows if r["mode"] == "averaged"]
    ins = [r for r in rows if r["mode"] == "instantaneous"]
    v, q, m_cf, w_cf, ok = _closed_form(rated)
    for fname, key, ylabel, title in (
            ("fig4_power_torque.png", "P_m", "output power P_m  [W]", "Fig. 4: output power vs torque"),
            ("fig5_efficiency_torque.png", "eta", "efficiency η_S/R", "Fig. 5: efficiency vs torque")):
        fig, ax = plt.subplots(figsize=(7, 5))
        for phi in (-90, -75, -60, -45):
            rr = [r for r in _curve(avg, phi) if r["M_R"] * r["omega_R"] > 0]
            if rr:
                ax.plot([abs(r["M_R"]) for r in rr], [r[key] for r in rr], "o-", ms=4,
                        color=STYLES[abs(phi)], label=f"FMU, |φm| = {abs(phi)}°")
        rr = [r for r in _curve(avg, 90) if r["M_R"] * r["omega_R"] > 0]
        if rr:
            ax.plot([abs(r["M_R"]) for r in rr], [r[key] for r in rr], "s", mfc="none", ms=7,
                    color="C0", label="FMU, φm = +90° (|M_R|)")
        if key == "P_m":
            ax.plot(m_cf[ok], (m_cf * w_cf)[ok], "k:", lw=1.5, label="closed form (13), ideal wave")
            ax.plot([1.1], [3.2], "r*", ms=12, label="paper: 3.2 W at 1.1 N·m")
        else:
            ax.plot(m_cf[ok], idealwave.eta(v, q)[ok], "k:", lw=1.5, label="closed form (14), ideal wave")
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
        fig.savefig(out / fname, dpi=120)
        plt.close(fig)


def _crossing(by_m, key_x, key_y):
    """key_x where key_y changes sign along the curve (linear between points)."""
    for r0, r1 in zip(by_m, by_m[1:]):
        y0, y1 = r0[key_y], r1[key_y]
        if (y0 > 0) != (y1 > 0) or y0 == 0:
            return r0[key_x] + (r1[key_x] - r0[key_x]) * (0 - y0) / (y1 - y0)
    return float("nan")


def _p_max(mot):
    """(P_m,max, M_R there): the best motoring point, refined by a parabola
    through it and its neighbours."""
    if not mot:
        return float("nan"), float("nan")
    i = max(range(len(mot)), key=lambda j: mot[j]["P_m"])
    pmax, mpmax = mot[i]["P_m"], mot[i]["M_R"]
    if 0 < i < len(mot) - 1:
        x = np.array([mot[j]["M_R"] for j in (i - 1, i, i + 1)])
        y = np.array([mot[j]["P_m"] for j in (i - 1, i, i + 1)])
        A = np.polyfit(x, y, 2)
        if A[0] < 0:
            mpmax = float(-A[1] / (2 * A[0]))
            pmax = float(np.polyval(A, mpmax))
    return pmax, mpmax


def summary(rows):
    """Per phi_m: no-load speed, standstill torque, P_m,max (parabola through
    the best 3 sweep points) and the torque there, max efficiency."""
    out = []
    for phi in PHIS:
        rr = sorted((r for r in rows if r["phi_m_deg"] == phi and r["mode"] == "averaged"),
                    key=lambda r: abs(r["M_L"]))
        if len(rr) < 3:
            continue
        s = 1 if phi < 0 else -1
        by_m = sorted(rr, key=lambda r: s * r["M_L"])
        w0 = _crossing(by_m, "omega_R", "M_L")
        m0 = _crossing(by_m, "M_R", "omega_R")
        mot = [r for r in by_m if r["P_m"] > 0]
        pmax, mpmax = _p_max(mot)
        etamax = max((r["eta"] for r in mot if not math.isnan(r["eta"])), default=float("nan"))
        out.append(dict(phi_m_deg=phi, no_load_omega=w0, no_load_rpm=rpm(w0),
                        standstill_torque=m0, P_max=pmax, M_at_P_max=mpmax, eta_max=etamax,
                        M_R_min=min(r["M_R"] for r in rr), M_R_max=max(r["M_R"] for r in rr)))
    return out


def print_summary(rows):
    log("  per-curve summary (from the sweep points):")
    print(f"    {'phi_m':>6} | {'no-load speed':>14} | {'standstill M_R':>14} | "
          f"{'P_m,max':>8} | {'at M_R':>8} | {'eta max':>7}")
    for s in rows:
        print(f"    {s['phi_m_deg']:+5d}° | {s['no_load_rpm']:+10.2f} rpm | {s['standstill_torque']:+10.3f} N·m |"
              f" {s['P_max']:6.3f} W | {s['M_at_P_max']:+6.3f} | {s['eta_max']:7.3f}")
