"""(b) Figs. 6-8: normalised output power P_m/P_hat, efficiency eta_S/R and
their product vs the speed ratio v for several k x0, phi_m = -90 deg. F_N
is chosen for each k x0 by (9) at steady state; the closed forms (13), (14)
are drawn beside the FMU's steady states."""
import math

import numpy as np
import matplotlib.pyplot as plt

import idealwave
from .common import eta_of, log, settle

Q_FIGS = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]


def stall_torque(rated, q):
    """The closed-form standstill torque at k x0 = q: only to pick loads."""
    return float(rated.motor.torque(0.0, q, rated.w_hat))


def point(rated, inst, m_l):
    """The steady state of inst under the load m_l, in the normalised
    quantities of Figs. 6-8 (v, P_m/P_hat, eta); P_hat and v_h_hat from the
    FMU's own w_hat and v_h_hat outputs where it reports them."""
    mo = rated.motor
    inst.set(M_L=m_l)
    d, ok, tr = settle(inst, m_tol=2e-5 * mo.mu * inst.values["F_N"] * mo.R_w)
    vh = d["v_h_hat"] if d["v_h_hat"] > 0 else rated.v_h_hat
    w_hat = d["w_hat"] if d["w_hat"] > 0 else rated.w_hat
    p_m = d["M_R"] * d["omega_R"]
    return dict(M_L=m_l, M_R=d["M_R"], omega_R=d["omega_R"], v=d["omega_R"] * mo.R_w / vh,
                P_norm=p_m / mo.p_hat(w_hat), P_m=p_m, p_t=d["p_t"],
                eta=eta_of(d["M_R"], d["omega_R"], d["p_t"]),
                kx_0=d["kx_0"], F_Rz=d["F_Rz"], settled=ok, t_run=tr)


def run(rated, quick):
    """The steady states of every k x0 in Q_FIGS over a range of loads."""
    log("(b) Figs. 6-8: normalised power and efficiency vs v for several k x0 "
        "(phi_m = -90 deg, F_N from (9) for each k x0, period-averaged contact)")
    fracs = [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9] if quick else \
        [round(0.0625 * i, 4) for i in range(16)] + [0.97]
    rows = []
    for qp in Q_FIGS:
        q = qp * math.pi
        f_n = rated.motor.force(q, rated.w_hat)
        m_st = stall_torque(rated, q)
        log(f"  k x0 = {qp:.2f} pi: F_N = {f_n:.1f} N, {len(fracs)} load points")
        with rated.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.0) as inst:
            for fr in fracs:
                try:
                    r = point(rated, inst, fr * m_st)
                except Exception as e:
                    log(f"    M_L = {fr * m_st:.3f}: FMU error {e}")
                    continue
                r.update(q_over_pi=qp, F_N=f_n, P_norm_cf=float(idealwave.power(r["v"], q)),
                         eta_cf=float(idealwave.eta(r["v"], q)))
                rows.append(r)
                log(f"    M_L = {fr * m_st:.3f} N m: k x0 = {r['kx_0'] / math.pi:.4f} pi, v = {r['v']:.4f}, "
                    f"P_m/P^ = {r['P_norm']:.4f} (13: {r['P_norm_cf']:.4f}), "
                    f"eta = {r['eta']:.4f} (14: {r['eta_cf']:.4f})"
                    + ("" if r["settled"] else "  [NOT settled]"))
    return rows


def deviations(rows):
    """(|dP/P_hat|, |d eta|) lists: FMU vs (13), (14), motoring points 0 < v <= 1."""
    pts = [r for r in rows if r["P_m"] > 0 and 0 < r["v"] <= 1]
    dp = [abs(r["P_norm"] - r["P_norm_cf"]) for r in pts if not math.isnan(r["P_norm_cf"])]
    de = [abs(r["eta"] - r["eta_cf"]) for r in pts if not math.isnan(r["eta_cf"])]
    return dp, de


def plot(rows, out):
    """Figs. 6, 7, 8: the FMU's points on the closed-form curves."""
    v = np.linspace(0, 1, 500)
    figs = (("fig6_power_vs_v.png", "P_m / P̂", "Fig. 6: normalised output power vs v"),
            ("fig7_efficiency_vs_v.png", "η_S/R", "Fig. 7: efficiency vs v"),
            ("fig8_power_efficiency_vs_v.png", "(P_m / P̂)·η_S/R", "Fig. 8: power × efficiency vs v"))
    for i, (fname, ylabel, title) in enumerate(figs):
        fig, ax = plt.subplots(figsize=(7, 5))
        for j, qp in enumerate(Q_FIGS):
            q = qp * math.pi
            c = plt.cm.viridis(j / max(1, len(Q_FIGS) - 1))
            p = idealwave.power(v, q)
            e = idealwave.eta(v, q)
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
        fig.savefig(out / fname, dpi=120)
        plt.close(fig)
