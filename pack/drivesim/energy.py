"""The energy chain of the drive over a run, from recorded signals:

  ∫P_in = ∫P_loss (inverter, stator) + ∫(p_t − P_m) (friction) + ∫p_n (axial path)
          + ∫M_L ω_R (load) + ΔE (stator) + Δ(½ J ω_R²)  + residual,

with P_contact = p_n + p_t at the interface (their integrals differ by the
coupling error of a held communication step) and ½ m_R ẇ_R² shown as the
part of the axial path that is stored. Integrals: the trapezoid rule over
the communication points, or the ME reference's quadratures."""
import numpy as np

SIGNALS = ["stator.P_in", "stator.P_loss", "stator.P_contact", "stator.E",
           "contact.p_n", "contact.p_t", "contact.P_m", "contact.omega_R",
           "contact.M_L", "contact.w_R_dot"]


def _trap(t, y):
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


def chain(t, s, J, m_R, quad=None):
    """{term: J} over the run; s: {signal: array} at times t (SIGNALS);
    quad: the ME reference's integrals (stator.P_in, ...) instead of trapezoids."""
    def integral(name):
        return quad[name][-1] - quad[name][0] if quad is not None else _trap(t, s[name])
    e_in = integral("stator.P_in")
    p_t, p_m = integral("contact.p_t"), integral("contact.P_m")
    load = quad["M_L*omega_R"][-1] if quad is not None else _trap(t, s["contact.M_L"] * s["contact.omega_R"])
    w = s["contact.omega_R"]
    out = {"input": e_in, "stator_losses": integral("stator.P_loss"),
           "friction": p_t - p_m, "axial_path": integral("contact.p_n"), "load": load,
           "d_E_stator": s["stator.E"][-1] - s["stator.E"][0],
           "d_E_rotor": 0.5 * J * (w[-1] ** 2 - w[0] ** 2),
           "d_E_axial (in axial_path)": 0.5 * m_R * (s["contact.w_R_dot"][-1] ** 2 - s["contact.w_R_dot"][0] ** 2)}
    out["residual"] = e_in - sum(out[k] for k in ("stator_losses", "friction", "axial_path", "load",
                                                  "d_E_stator", "d_E_rotor"))
    # the three places it can fail: the stator's own balance, the interface
    # (held inputs over a step: the coupling error) and the rotor's equation
    out["stator_residual"] = e_in - out["stator_losses"] - integral("stator.P_contact") - out["d_E_stator"]
    out["interface_mismatch"] = integral("stator.P_contact") - integral("contact.p_n") - p_t
    out["rotor_residual"] = p_m - load - out["d_E_rotor"]
    for k in ("residual", "stator_residual", "interface_mismatch", "rotor_residual"):
        out[k + "_rel"] = out[k] / e_in
    return out
