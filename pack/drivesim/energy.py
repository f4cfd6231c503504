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


def _trap(t, y, pre=None):
    """Trapezoids between the communication points; with pre (the values at
    each step's start, inputs set) per step from pre to the next point."""
    if pre is not None:  # pre[k] at t[k] - h, post at t[k]
        h = t[1] - t[0]
        return float(np.sum(0.5 * (pre + y)) * h)
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


def chain(t, s, J, m_R, quad=None):
    """{term: J} over the run; s: {signal: array} at times t (SIGNALS);
    quad: the ME reference's integrals (stator.P_in, ...) instead of trapezoids."""
    def integral(name):
        if quad is not None:
            return quad[name][-1] - quad[name][0]
        return _trap(t, s[name], s.get("pre:" + name))
    e_in = integral("stator.P_in")
    p_t, p_m = integral("contact.p_t"), integral("contact.P_m")
    if quad is not None:
        load = quad["M_L*omega_R"][-1] - quad["M_L*omega_R"][0]
    else:
        pre = s.get("pre:contact.M_L")
        load = _trap(t, s["contact.M_L"] * s["contact.omega_R"],
                     None if pre is None else pre * s["pre:contact.omega_R"])
    w = s["contact.omega_R"]
    e0 = {k: s.get("pre:" + k, s[k])[0] for k in ("stator.E", "contact.omega_R", "contact.w_R_dot")}
    out = {"input": e_in, "stator_losses": integral("stator.P_loss"),
           "friction": p_t - p_m, "axial_path": integral("contact.p_n"), "load": load,
           "d_E_stator": s["stator.E"][-1] - e0["stator.E"],
           "d_E_rotor": 0.5 * J * (w[-1] ** 2 - e0["contact.omega_R"] ** 2),
           "d_E_axial (in axial_path)": 0.5 * m_R * (s["contact.w_R_dot"][-1] ** 2 - e0["contact.w_R_dot"] ** 2)}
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
