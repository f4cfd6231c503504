"""What the experiments share: the rated point read from the FMU, running an
instance to steady state or averaging it over carrier periods, CSV output
and the timestamped log."""
import csv
import math
import time
from dataclasses import dataclass

from idealwave import Motor

T0 = time.time()


def log(msg):
    print(f"[{time.time() - T0:6.1f} s] {msg}", flush=True)


@dataclass(frozen=True)
class Rated:
    """The FMU and its rated point, all from the model description's start
    values: Table I and f_s (motor), F_N and w1_hat (= w2_hat)."""
    fmu: object
    motor: Motor
    F_N: float
    w_hat: float
    tolerance: float

    @classmethod
    def of(cls, fmu, tolerance):
        sv = fmu.start_values("F_N", "w1_hat")
        return cls(fmu, Motor.from_fmu(fmu), float(sv["F_N"]), float(sv["w1_hat"]), tolerance)

    @property
    def p_hat(self):
        return self.motor.p_hat(self.w_hat)

    @property
    def v_h_hat(self):
        return self.motor.v_h_hat(self.w_hat)

    @property
    def m_max(self):
        """mu F_N R_w at the rated F_N."""
        return self.motor.m_max(self.F_N)

    @property
    def t_s(self):
        """Carrier period T_s = 1 / f_s."""
        return 1.0 / self.motor.f_s

    def instance(self, **values):
        """A Co-Simulation instance with these start values, initialised."""
        return self.fmu.slave(tolerance=self.tolerance, **values)


OUT_NAMES = ("omega_R", "M_R", "F_Rz", "p_t", "kx_0", "w_R", "w_hat", "v_h_hat", "P_m", "speed_rpm")


def settle(inst, m_tol, h=2e-4, t_min=1.0e-3, t_max=40e-3):
    """Step until the rotor is in steady state: |M_R - M_L| < m_tol and
    |F_Rz - F_N| < 1e-4 F_N, and omega_R no longer moves.  For the
    period-averaged contact (no ripple).  Returns (values, settled?, time run)."""
    m_l, f_n = inst.get("M_L", "F_N")
    w_prev = inst.get("omega_R")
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


def period_mean(inst, t_s, t_settle, n_periods=20, per_period=32):
    """Instantaneous contact: run t_settle, then sample n_periods carrier
    periods (t_s each) at per_period points each and average (the ripple is
    at 2 f_s)."""
    h = 5e-5
    t = 0.0
    while t < t_settle - 1e-12:
        hh = min(h, t_settle - t)
        inst.step(hh)
        t += hh
    dt = t_s / per_period
    acc = {k: 0.0 for k in ("M_R", "P_m", "p_t", "F_Rz", "omega_R", "kx_0")}
    ripple = []
    n = n_periods * per_period
    w_start = inst.get("omega_R")
    for _ in range(n):
        inst.step(dt)
        d = inst.getd("M_R", "omega_R", "p_t", "F_Rz", "kx_0")
        for k in ("M_R", "p_t", "F_Rz", "omega_R", "kx_0"):
            acc[k] += d[k]
        acc["P_m"] += d["M_R"] * d["omega_R"]
        ripple.append(d["M_R"])
    res = {k: v / n for k, v in acc.items()}
    res["M_R_ripple_pp"] = max(ripple) - min(ripple)
    res["omega_drift"] = inst.get("omega_R") - w_start
    return res


def eta_of(m_r, omega, p_t):
    """eta = P_m / p_t for a motoring point, NaN otherwise."""
    p_m = m_r * omega
    return p_m / p_t if (p_t > 1e-9 and p_m > 0) else float("nan")


def write_csv(path, rows):
    """rows (dicts) to path; the columns are the union of the rows' keys, in
    order of first appearance."""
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


def rpm(omega):
    """rad/s to rpm."""
    return omega * 30 / math.pi
