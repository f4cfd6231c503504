"""(d) The numbers behind the paper's claims, found through the FMU: the
k x0 of maximum power and of maximum power x efficiency, the trade-off
between them, the F_N for k x0 = pi/2, P_m,max at the rated point, the
saturating torque beyond mu F_N R_w and the standstill torque."""
import math

import numpy as np

from . import normalised
from .common import log, settle

GR = (math.sqrt(5) - 1) / 2


def golden_max(f, a, b, n_eval):
    """Maximise a unimodal f on [a, b] with n_eval evaluations (f returns
    (value, payload)); finish with a parabola through the best three points.
    Returns (x*, f(x*) estimate, payload of the best sample)."""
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


def opt_over_load(rated, q, what, n_eval):
    """max over M_L of P_m/P_hat (what='P') or (P_m/P_hat) eta ('Peta') at
    F_N(q): (value, the normalised point there)."""
    f_n = rated.motor.force(q, rated.w_hat)
    m_st = normalised.stall_torque(rated, q)
    with rated.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.45 * m_st) as inst:
        def f(frac):
            r = normalised.point(rated, inst, frac * m_st)
            val = r["P_norm"] if what == "P" else (r["P_norm"] * r["eta"] if r["P_m"] > 0 else -1.0)
            return val, r
        _, y, r = golden_max(f, 0.15, 0.9, n_eval)
    return y, r


def optimal_kx0(rated, res, ne_in, ne_out):
    """res['q_opt_P'], res['q_opt_Peta'] = (k x0 / pi, max, point), golden
    search over k x0 around the closed form's optima."""
    for what, lo, hi in (("P", 0.60, 0.82), ("Peta", 0.42, 0.62)):
        log(f"  optimal k x0 for max {what}: golden search in [{lo}, {hi}] pi")

        def g(qp):
            y, r = opt_over_load(rated, qp * math.pi, what, ne_in)
            log(f"    k x0 = {qp:.4f} pi: max_v {what} = {y:.4f} at v = {r['v']:.3f}")
            return y, r
        qp, y, r = golden_max(g, lo, hi, ne_out)
        res[f"q_opt_{what}"] = (qp, y, r)
        log(f"  -> k x0 = {qp:.4f} pi, max {what} = {y:.4f}")


def kx0_at(rated, f_n):
    """k x0 the FMU reports at axial steady state under F_N = f_n, no load."""
    mo = rated.motor
    with rated.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=f_n, M_L=0.0) as inst:
        d, _, _ = settle(inst, m_tol=1e-4 * mo.mu * f_n * mo.R_w)
        return d["kx_0"]


def half_pi_force(rated, res):
    """res['F_N_half_pi'] (secant on F_N for k x0 = pi/2), res['q_350'], res['q_400']."""
    log("  F_N for k x0 = pi/2 (secant on F_N, kx_0 read from the FMU at axial steady state)")
    f0, f1 = 150.0, 250.0
    k0, k1 = kx0_at(rated, f0) - math.pi / 2, kx0_at(rated, f1) - math.pi / 2
    for _ in range(20):
        if abs(k1) < 1e-10 or k1 == k0:
            break
        f0, f1, k0 = f1, f1 - k1 * (f1 - f0) / (k1 - k0), k1
        k1 = kx0_at(rated, f1) - math.pi / 2
    res["F_N_half_pi"] = f1
    res["q_350"] = kx0_at(rated, 350.0)
    res["q_400"] = kx0_at(rated, 400.0)
    log(f"  -> F_N = {f1:.2f} N; k x0(350 N) = {res['q_350'] / math.pi:.4f} pi, "
        f"k x0(400 N) = {res['q_400'] / math.pi:.4f} pi")


def rated_point_claims(rated, res, n_eval):
    """P_m,max at the rated point (both directions), the saturating torque
    beyond mu F_N R_w and the standstill torque."""
    m_max = rated.m_max
    for phi_deg in (-90, 90):
        s = -1.0 if phi_deg > 0 else 1.0
        log(f"  P_m,max at F_N = {rated.F_N:g} N, phi_m = {phi_deg:+d} deg (golden search on M_L)")
        with rated.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=rated.F_N,
                            M_L=s * 0.5 * m_max) as inst:
            def f(frac):
                inst.set(M_L=s * frac * m_max)
                d, _, _ = settle(inst, m_tol=2e-5 * m_max)
                return d["M_R"] * d["omega_R"], d
            x, y, d = golden_max(f, 0.2, 0.8, n_eval)
        res[f"Pmax_{phi_deg}"] = (y, s * x * m_max, d)
        log(f"  -> P_m,max = {y:.4f} W at M_L = {s * x * m_max:+.4f} N m")
    log("  maximum torque: load beyond mu F_N R_w, the rotor runs away, M_R saturates")
    for s in (1.0, -1.0):
        with rated.instance(phi_m=-math.pi / 2, contact_mode=2, F_N=rated.F_N, M_L=s * 1.25 * m_max) as inst:
            for _ in range(40):
                inst.step(2.5e-4)
            d = inst.getd("M_R", "omega_R", "F_Rz")
        res[f"Msat_{int(s)}"] = d
        log(f"    M_L = {s * 1.25 * m_max:+.3f} N m: after 10 ms omega_R = {d['omega_R']:+.2f} rad/s "
            f"(v = {d['omega_R'] * rated.motor.R_w / rated.v_h_hat:+.2f}), M_R = {d['M_R']:+.4f} N m")
    for phi_deg in (-90, 90):
        with rated.instance(phi_m=math.radians(phi_deg), contact_mode=2, F_N=rated.F_N, omega_R=0.0) as inst:
            res[f"M_standstill_{phi_deg}"] = inst.get("M_R")
    log(f"  standstill torque M_R(omega_R = 0): {res['M_standstill_-90']:+.4f} N m (phi_m = -90 deg), "
        f"{res['M_standstill_90']:+.4f} N m (phi_m = +90 deg)")


def run(rated, quick):
    """Everything the claims table needs from the FMU, as a dict."""
    log("(d) claims: optimisation through the FMU")
    ne_in, ne_out = (7, 6) if quick else (9, 8)
    res = {}
    optimal_kx0(rated, res, ne_in, ne_out)
    log("  trade-off: max-power points at k x0 = q_opt(P) and pi/2")
    yP, rP = opt_over_load(rated, res["q_opt_P"][0] * math.pi, "P", ne_in + 2)
    yH, rH = opt_over_load(rated, math.pi / 2, "P", ne_in + 2)
    res["tradeoff"] = (yP, rP, yH, rH)
    half_pi_force(rated, res)
    rated_point_claims(rated, res, ne_in + 2)
    return res
