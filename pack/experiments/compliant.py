"""(e) Beyond the paper: the tangentially compliant contact layer
(contact_law = 2, docs/contact-model.md section 11) against the
paper's rigid layer -- speed, efficiency and stick fraction vs torque at
the rated point (ideal wave, F_N = 400 N) for c_T/c_N = infinity (the rigid
law, contact_law = 1), 1, 0.3 and 0.1.

Every point is a steady state of the FMU (Co-Simulation, contact_mode = 2)
under a load torque M_L, as in (a); the compliant curves come from the FMU
alone (its cT_k = ratio * cN_k), the rigid one is the paper's law
(contact_law = 1), drawn beside the paper's closed forms (13), (14) as in
Figs. 3 and 5.  Three figures (FIGURES): speed, efficiency and stick
fraction vs torque."""
import time

import matplotlib.pyplot as plt
import numpy as np

import idealwave
from .common import eta_of, log, rpm, settle

RATIOS = (None, 1.0, 0.3, 0.1)  # c_T/c_N; None: the rigid law
STYLES = {None: "k", 1.0: "C0", 0.3: "C1", 0.1: "C2"}


def label(ratio):
    return "rigid layer (the paper's), c_T/c_N = ∞" if ratio is None else f"compliant, c_T/c_N = {ratio:g}"


def load_fractions(quick):
    """Load torques as fractions of mu F_N R_w, from no load towards stall."""
    step = 0.1 if quick else 0.05
    light = [] if quick else [0.01, 0.02, 0.03]
    return [0.0] + light + [round(step * i, 2) for i in range(1, int(0.95 / step) + 1)]


def curve(rated, ratio, fracs):
    """One law's steady states over the loads, one instance; stops past stall."""
    law = {} if ratio is None else dict(contact_law=2, cT_k=ratio * rated.motor.cN_k)
    rows = []
    with rated.instance(phi_m=-1.5707963267948966, contact_mode=2, F_N=rated.F_N,
                        M_L=0.0, **law) as inst:
        for f in fracs:
            m_l = f * rated.m_max
            inst.set(M_L=m_l)
            d, ok, tr = settle(inst, m_tol=2e-5 * rated.m_max)
            fric, stick = inst.get("P_fric", "stick_fraction")
            rows.append(dict(cT_cN="inf" if ratio is None else ratio, M_L=m_l, M_R=d["M_R"],
                             omega_R=d["omega_R"], speed_rpm=rpm(d["omega_R"]),
                             P_m=d["P_m"], p_t=d["p_t"], P_fric=fric, stick_fraction=stick,
                             eta=eta_of(d["M_R"], d["omega_R"], d["p_t"]), settled=ok))
            if d["omega_R"] <= 0.0:  # past stall: the layer drags the rotor backwards
                break
    return rows


def run(rated, quick):
    log("(e) beyond the paper: the compliant contact layer (contact_law = 2), ideal wave, "
        f"F_N = {rated.F_N:g} N, c_T/c_N = inf, 1, 0.3, 0.1 (period-averaged contact)")
    rows = []
    for ratio in RATIOS:
        t0 = time.time()
        rr = curve(rated, ratio, load_fractions(quick))
        rows += rr
        log(f"  {label(ratio)}: no-load speed {rr[0]['omega_R']:.3f} rad/s, "
            f"stick fraction {rr[0]['stick_fraction']:.2f} at no load, "
            f"{len(rr)} points [{time.time() - t0:.1f} s]")
    return rows


FIGURES = ("fig_compliant_speed_torque.png", "fig_compliant_efficiency_torque.png",
           "fig_compliant_stick_torque.png")


def _paper_curve(rated):
    """The paper's rigid ideal-wave curve at the rated point, 0 <= v <= 1, as
    Figs. 3 and 5 draw it: (M_R, omega_R, eta) by the closed forms (13), (14)
    where M_R > 0 (pack/idealwave.py; a reference line, not a result)."""
    q = rated.motor.q_of_force(rated.F_N, rated.w_hat)
    v = np.linspace(0, 1, 400)
    m = rated.motor.torque(v, q, rated.w_hat)
    ok = m > 0
    return m[ok], (v * rated.v_h_hat / rated.motor.R_w)[ok], idealwave.eta(v, q)[ok]


def _curves(rows):
    """Per law (RATIOS order): its motoring points, by torque."""
    for ratio in RATIOS:
        key = "inf" if ratio is None else ratio
        yield ratio, [r for r in rows if r["cT_cN"] == key and r["omega_R"] > 0]


def _finish(rated, fig, ax, ylabel, title, out, fname):
    ax.set_xlabel("torque M_R = M_L  [N·m]")
    ax.set_ylabel(ylabel)
    ax.set_title(f"{title}\nideal wave ŵ = {rated.w_hat * 1e6:g} µm, F_N = {rated.F_N:g} N, "
                 f"f_s = {rated.motor.f_s / 1e3:g} kHz, c_N/k = {rated.motor.cN_k:g} N/m",
                 fontsize=10)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / fname, dpi=120)
    plt.close(fig)


def plot(rated, rows, out):
    """Three figures, as the demo's others: speed vs torque (as Fig. 3),
    efficiency vs torque (as Fig. 5), stick fraction vs torque; the FMU's
    curve per c_T/c_N, the rigid one beside the paper's closed form."""
    m_cf, w_cf, eta_cf = _paper_curve(rated)
    panels = (("speed_rpm", "speed  [rpm]", "Compliant layer: speed–torque (cf. Fig. 3)",
               rpm(w_cf)),
              ("eta", "efficiency η_S/R = M_R ω_R / p_t",
               "Compliant layer: efficiency vs torque (cf. Fig. 5)", eta_cf),
              ("stick_fraction", "stick fraction (share of the contact length)",
               "Compliant layer: stick fraction vs torque", None))
    for fname, (key, ylabel, title, paper) in zip(FIGURES, panels):
        fig, ax = plt.subplots(figsize=(7.5, 5.5) if key == "speed_rpm" else (7, 5))
        for ratio, rr in _curves(rows):
            ax.plot([r["M_R"] for r in rr], [r[key] for r in rr], "o-", color=STYLES[ratio],
                    label=("FMU, " + label(ratio)), ms=4)
        if paper is not None:
            ax.plot(m_cf, paper, "k:", lw=1.5,
                    label=f"closed form ({13 if key == 'speed_rpm' else 14}), rigid, ideal wave")
        if key == "speed_rpm":
            ax.axvline(rated.m_max, color="grey", lw=0.8, ls="--")
            ax.text(rated.m_max, 0, " μ F_N R_w", color="grey", fontsize=8, ha="right",
                    va="bottom", rotation=90)
        if key == "stick_fraction":
            ax.set_ylim(top=1.02)
        _finish(rated, fig, ax, ylabel, title, out, fname)
