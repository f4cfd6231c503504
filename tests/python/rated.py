"""The tests' input values: the paper's rated point with an ideal wave."""
import math

DEG = math.pi / 180.0


def ideal_inputs(phi_m_deg=-90.0, F_N=400.0, M_L=0.0, w_hat=0.98e-6, **extra):
    """Start values of the rated point (Table I: F_N = 400 N; w1_hat = w2_hat
    = 0.98 um, phi_m = -90 deg: the ideal travelling wave), plus any extra."""
    d = dict(F_N=F_N, M_L=M_L, w1_hat=w_hat, w2_hat=w_hat, phi_m=phi_m_deg * DEG)
    d.update(extra)
    return d
