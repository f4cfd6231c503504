"""The ideal travelling wave in closed form (the paper's (9), (13), (14)).

Written once for pack/demo.py and pack/sweep.py; they use it for reference
curves, the 'closed form' column of the claims table and to choose input
values (F_N for a given k x0, the range of load torques), never as a
result of the FMU. tests/python/oracle.py is a separate, independent
implementation on purpose: a test must not share its oracle with the code
it checks.

Symbols: q = k x0 (half contact length in wave angle), v = v_R / v_h_hat
(the speed ratio), n, a, c_N/k, R_w, mu of Table I and the carrier f_s.
"""
import math
from dataclasses import dataclass

import numpy as np

# the FMU parameters that make up the motor (Table I and f_s)
MOTOR_PARAMS = ("n", "a", "cN_k", "R_w", "mu", "f_s")


def _acos_eff(v, q):
    """acos v, replaced by q where 0 <= v < cos q (case 4: the whole contact
    drives the rotor)."""
    v = np.asarray(v, dtype=float)
    return np.where(v < math.cos(q), q, np.arccos(np.clip(v, -1.0, 1.0)))


def bracket(v, q):
    """The bracket of (13): P_m / P_hat = 2 v [...]."""
    ac = _acos_eff(v, q)
    return 2 * np.sin(ac) - 2 * ac * math.cos(q) - math.sin(q) + q * math.cos(q)


def power(v, q):
    """(13): normalised output power P_m / P_hat."""
    return 2 * np.asarray(v) * bracket(v, q)


def eta(v, q):
    """(14): efficiency eta_S/R of the contact; NaN where undefined."""
    ac = _acos_eff(v, q)
    den = 2 * ac - q + np.sin(2 * ac) + 0.5 * math.sin(2 * q) - 4 * math.cos(q) * np.sin(ac)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, 2 * np.asarray(v) * bracket(v, q) / den, np.nan)


def opt_over_v(q, what="P"):
    """(v, value) of the maximum over 0 <= v <= 1 of P_m/P_hat (what='P') or
    of (P_m/P_hat) eta (motoring only, what='Peta'), on a fine grid."""
    v = np.linspace(0.0, 1.0, 20001)
    p = power(v, q)
    y = p if what == "P" else np.where(p > 0, p * eta(v, q), -np.inf)
    i = int(np.nanargmax(y))
    return float(v[i]), float(y[i])


def opt_q(what="P", lo=0.3, hi=0.99):
    """(q, value): the k x0 in [lo, hi] pi whose opt_over_v is largest."""
    qs = np.linspace(lo, hi, 1401) * math.pi
    vals = [opt_over_v(q, what)[1] for q in qs]
    i = int(np.argmax(vals))
    return float(qs[i]), float(vals[i])


@dataclass(frozen=True)
class Motor:
    """Table I and f_s; the dimensional closed forms."""
    n: float
    a: float
    cN_k: float
    R_w: float
    mu: float
    f_s: float

    @classmethod
    def from_fmu(cls, fmu):
        """The motor as the FMU's start values say (pack/fmus.FMU)."""
        return cls(**{k: float(v) for k, v in fmu.start_values(*MOTOR_PARAMS).items()})

    @property
    def k(self):
        """Wave number k = n / R_w."""
        return self.n / self.R_w

    @property
    def c_N(self):
        return self.cN_k * self.k

    @property
    def omega_s(self):
        return 2 * math.pi * self.f_s

    def p_hat(self, w_hat):
        """P_hat = mu n c_N a omega_s w_hat^2, the power scale of (13)."""
        return self.mu * self.n * self.c_N * self.a * self.omega_s * w_hat**2

    def v_h_hat(self, w_hat):
        """v_h_hat = a omega_s k w_hat, the peak surface speed of (14)."""
        return self.a * self.omega_s * self.k * w_hat

    def m_max(self, f_n):
        """mu F_N R_w: the largest torque friction can transmit."""
        return self.mu * f_n * self.R_w

    def torque(self, v, q, w_hat):
        """M_R = P_m / omega_R = 2 mu n (c_N/k) w_hat R_w [...]."""
        return 2 * self.mu * self.n * self.cN_k * w_hat * self.R_w * bracket(v, q)

    def force(self, q, w_hat):
        """F_Rz = 2 n (c_N/k) w_hat (sin q - q cos q): (9) at steady state."""
        return 2 * self.n * self.cN_k * w_hat * (math.sin(q) - q * math.cos(q))

    def q_of_force(self, f_n, w_hat):
        """The k x0 at which force() = f_n (bisection on (0, pi])."""
        lo, hi = 1e-9, math.pi
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.force(mid, w_hat) < f_n:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)
