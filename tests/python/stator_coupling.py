"""A two-mode stator co-simulated with USMContact (excitation = 2), through pack/fmus.py.

The stator of test_modal_coupling.py: m w_i'' + d w_i' + c w_i = f_i(t) + F_di,
resonant at 45 kHz, driven in quadrature. The master integrates it with RK4
substeps of at most 0.1 us inside each communication step h, so what differs
between the methods below is the coupling only:

  held         the FMU holds w, w_dot over the step; the stator holds F_d;
  deriv1       the master also sets the inputs' first time derivatives
               (w_dot, w_ddot) and extrapolates F_d linearly over the step
               with its first derivative (fmi2GetRealOutputDerivatives);
  deriv2       the same to second order: inputs with (w_ddot, w_dddot), F_d
               extrapolated quadratically with its first two derivatives.

Reference: the same system as one ODE through Model Exchange (RK4 on the
stator and the FMU's four states together, no coupling error).
"""
import math
import time

import numpy as np

F_S = 45e3
OMEGA = 2 * math.pi * F_S
M_ST = 0.25
Q = 30.0
C_ST = M_ST * OMEGA ** 2
D_ST = M_ST * OMEGA / Q
W_FREE = 1.0e-6
F_HAT = D_ST * OMEGA * W_FREE
T_END = 3e-3
M_L = 0.3
SUBSTEP = 1e-7
INPUTS = ("w1", "w2", "w1_dot", "w2_dot")


def start_values(y):
    """Modal inputs, the stator's initial motion y[:4] in them."""
    return dict(excitation=2, F_N=400.0, M_L=M_L, **dict(zip(INPUTS, y[:4])))


def forcing(t):
    return F_HAT * math.cos(OMEGA * t), F_HAT * math.sin(OMEGA * t)


def forcing_rate(t):
    return -F_HAT * OMEGA * math.sin(OMEGA * t), F_HAT * OMEGA * math.cos(OMEGA * t)


def stator_rhs(t, y, fd1, fd2):
    w1, w2, v1, v2 = y[0], y[1], y[2], y[3]
    f1, f2 = forcing(t)
    a1 = (f1 + fd1 - D_ST * v1 - C_ST * w1) / M_ST
    a2 = (f2 + fd2 - D_ST * v2 - C_ST * w2) / M_ST
    # energy in from f_i, damping loss, work of the contact forces on the stator
    return np.array([v1, v2, a1, a2, f1 * v1 + f2 * v2, D_ST * (v1 * v1 + v2 * v2),
                     fd1 * v1 + fd2 * v2])


def rk4(f, t, y, h):
    k1 = f(t, y)
    k2 = f(t + h / 2, y + h / 2 * k1)
    k3 = f(t + h / 2, y + h / 2 * k2)
    k4 = f(t + h, y + h * k3)
    return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def stored(y):
    return 0.5 * M_ST * (y[2] ** 2 + y[3] ** 2) + 0.5 * C_ST * (y[0] ** 2 + y[1] ** 2)


def free_start():
    return np.array([0.0, -W_FREE, W_FREE * OMEGA, 0.0, 0.0, 0.0, 0.0])


def cosimulate(fmu, h, method="held", t_end=T_END):
    """Master loop; returns omega_R at the end, the energy residual, the wall
    time of the whole loop and of the FMU calls alone.

    residual = E_in - damping - int(p_n + p_t) dt - Delta E_stored, where the
    contact energy is what the FMU says it took (p_n + p_t by the trapezoid
    over the communication points) and the rest is what the stator saw."""
    y = free_start()
    e0 = stored(y)
    f = fmu.slave(f"stator-{method}", **start_values(y))
    outs = ("F_d1", "F_d2", "p_n", "p_t")
    fd_refs = outs[:2]
    n = int(round(t_end / h))
    sub = max(1, int(math.ceil(h / SUBSTEP - 1e-9)))
    contact, prev = 0.0, None
    wall = time.perf_counter()
    in_fmu = 0.0
    for j in range(n + 1):
        t = j * h
        c0 = time.perf_counter()
        f.set_reals(INPUTS, y[:4])
        fd1, fd2, p_n, p_t = f.get(*outs)
        if prev is not None:
            contact += 0.5 * h * (prev + p_n + p_t)
        prev = p_n + p_t
        if j == n:
            break
        s1 = s2 = q1 = q2 = 0.0
        if method != "held":
            a = stator_rhs(t, y, fd1, fd2)[2:4]
            f.set_input_derivatives(INPUTS, 1, [y[2], y[3], a[0], a[1]])
            s1, s2 = f.output_derivatives(fd_refs, 1)
            if method == "deriv2":
                r1, r2 = forcing_rate(t)
                j1 = (r1 + s1 - D_ST * a[0] - C_ST * y[2]) / M_ST
                j2 = (r2 + s2 - D_ST * a[1] - C_ST * y[3]) / M_ST
                f.set_input_derivatives(INPUTS, 2, [a[0], a[1], j1, j2])
                s1, s2, q1, q2 = f.output_derivatives(fd_refs * 2, (1, 1, 2, 2))
        in_fmu += time.perf_counter() - c0

        def rhs(tt, yy, t=t, fd=(fd1, fd2, s1, s2, q1, q2)):
            u = tt - t
            return stator_rhs(tt, yy, fd[0] + u * (fd[2] + 0.5 * u * fd[4]),
                              fd[1] + u * (fd[3] + 0.5 * u * fd[5]))

        hs = h / sub
        for k in range(sub):
            y = rk4(rhs, t + k * hs, y, hs)
        c0 = time.perf_counter()
        f.step(h, t)
        in_fmu += time.perf_counter() - c0
    wall = time.perf_counter() - wall
    omega = f.get("omega_R")
    f.free()
    residual = y[4] - y[5] - contact - (stored(y) - e0)
    return dict(h=h, method=method, omega=omega, residual=residual, contact=contact,
                w_contact=y[6], wall=wall, in_fmu=in_fmu)


def monolithic(fmu, h=5e-8, t_end=T_END):
    """The coupled system as one ODE through Model Exchange: RK4 on
    (stator, FMU states) with the contact forces evaluated at every stage."""
    y = free_start()
    f = fmu.model("monolithic", **start_values(y))
    z = np.concatenate([y, f.states()])

    def rhs(t, z):
        f.set_time(t)
        f.set_reals(INPUTS, z[:4])
        f.set_states(z[7:])
        fd1, fd2 = f.get("F_d1", "F_d2")
        return np.concatenate([stator_rhs(t, z[:7], fd1, fd2), f.derivatives()])

    n = int(round(t_end / h))
    for j in range(n):
        z = rk4(rhs, j * h, z, h)
    omega = z[7 + fmu.state_names.index("omega_R")]
    f.free()
    return omega
