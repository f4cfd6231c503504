"""Closed-form ideal-wave results of contact-model.md §8, eq. (13), (14).

Written independently of the Rust code: the tests compare the FMU's time-domain
steady state against these numbers.
"""
import math

TABLE_I = dict(n=11.0, a=4.5e-3, cN_k=8.95e6, R_w=0.044, mu=0.12, f_s=45e3)


def contact_half_length(F_N, w_hat, n, cN_k):
    """q = k x0 from F_Rz = 2 n (c_N/k) w_hat (sin q - q cos q) = F_N (bisection).

    F(q) rises monotonically on (0, pi] (dF/dq ~ q sin q > 0)."""
    scale = 2.0 * n * cN_k * w_hat
    if not 0.0 < F_N < scale * math.pi:
        raise ValueError(f"F_N = {F_N} N outside partial contact (0, {scale * math.pi:.1f}) N")
    lo, hi = 0.0, math.pi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if scale * (math.sin(mid) - mid * math.cos(mid)) < F_N:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


class IdealWave:
    """Steady state of an ideal travelling wave of amplitude w_hat at F_Rz = F_N."""

    def __init__(self, F_N=400.0, w_hat=0.98e-6, **params):
        p = dict(TABLE_I)
        p.update(params)
        self.p = p
        self.F_N = F_N
        self.w_hat = w_hat
        n, a, cN_k, R_w, mu, f_s = (p[k] for k in ("n", "a", "cN_k", "R_w", "mu", "f_s"))
        self.k = n / R_w
        self.c_N = cN_k * self.k
        self.omega_s = 2.0 * math.pi * f_s
        self.q = contact_half_length(F_N, w_hat, n, cN_k)
        self.P_hat = mu * n * self.c_N * a * self.omega_s * w_hat ** 2
        self.v_h_hat = a * self.k * self.omega_s * w_hat
        self.R_w = R_w

    def bracket(self, v):
        """2 sin(acos v) - 2 acos v cos q - sin q + q cos q, with the range rules:
        case 4 (0 <= v < cos q): acos v -> q; case 5a (v > 1): all braking."""
        q = self.q
        if v > 1.0:
            return -(math.sin(q) - q * math.cos(q))
        if v < math.cos(q):
            # whole contact drives (case 4, only possible for q < pi/2)
            return math.sin(q) - q * math.cos(q)
        ac = math.acos(v)
        return 2.0 * math.sin(ac) - 2.0 * ac * math.cos(q) - math.sin(q) + q * math.cos(q)

    def power_ratio(self, v):
        """P_m / P_hat, eq. (13)."""
        return 2.0 * v * self.bracket(v)

    def torque(self, v):
        """M_R = P_m / omega_R with omega_R = v v_h_hat / R_w (v > 0: driving direction)."""
        # P_m/omega_R = P_hat * 2 v bracket / (v v_h_hat / R_w) = 2 P_hat R_w bracket / v_h_hat
        return 2.0 * self.P_hat * self.R_w * self.bracket(v) / self.v_h_hat

    def efficiency(self, v):
        """eta_S/R, eq. (14)."""
        q = self.q
        ac = q if v < math.cos(q) else math.acos(min(v, 1.0))
        den = 2 * ac - q + math.sin(2 * ac) + 0.5 * math.sin(2 * q) - 4 * math.cos(q) * math.sin(ac)
        return self.power_ratio(v) / den

    def v_at_torque(self, M_L):
        """Normalised speed v in [0, 1] where M_R(v) = M_L (M_R falls with v)."""
        if not self.torque(1.0) <= M_L <= self.torque(0.0):
            raise ValueError(f"M_L = {M_L} outside the motoring range")
        lo, hi = 0.0, 1.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.torque(mid) > M_L:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def omega_at_torque(self, M_L):
        """|omega_R| in steady state at load |M_L| (rad/s)."""
        return self.v_at_torque(M_L) * self.v_h_hat / self.R_w
