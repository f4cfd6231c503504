"""The claims table: each of the paper's checkable claims with the paper's
value, the closed form's, the FMU's, and verdicts computed from the numbers.
Printed, and written to claims.txt, claims.csv and claims.md."""
import math

import idealwave
from .common import write_csv

HEAD = ("claim", "paper", "closed form", "FMU (measured)", "FMU vs closed form", "model vs paper")


def verdict(model, paper, tol_agree=0.03, tol_close=0.10):
    rel = (model - paper) / paper
    word = "agrees" if abs(rel) <= tol_agree else ("close" if abs(rel) <= tol_close else "DIFFERS")
    return f"{word} ({rel * 100:+.1f} %)"


def vs_cf(fmu_val, cf_val, tol=2e-3):
    rel = abs(fmu_val - cf_val) / max(abs(cf_val), 1e-12)
    return "= closed form" if rel <= tol else f"≠ closed form ({rel * 100:.2f} %)"


def _cf_point(q):
    """At k x0 = q, the closed form's max-power point: (P/P_hat, losses/P_hat, eta)."""
    v, p = idealwave.opt_over_v(q, "P")
    e = float(idealwave.eta(v, q))
    return p, p / e - p, e


def _optimum_rows(rated, res, add):
    """The optimal k x0, the rated F_N's k x0 and the F_N for pi/2."""
    mo = rated.motor
    q400_cf = mo.q_of_force(rated.F_N, rated.w_hat)
    qP_cf, _ = idealwave.opt_q("P")
    qE_cf, _ = idealwave.opt_q("Peta", 0.3, 0.9)
    qP, yP, rP = res["q_opt_P"]
    qE, yE, rE = res["q_opt_Peta"]
    add("k·x0 of max power (Fig. 6)", "√2/2·π = 0.707π", f"{qP_cf / math.pi:.3f}π",
        f"{qP:.3f}π (P/P̂ {yP:.3f}, v {rP['v']:.2f})", vs_cf(qP, qP_cf / math.pi),
        verdict(qP, math.sqrt(2) / 2))
    add("k·x0 of max P·η (Fig. 8)", "π/2 = 0.500π", f"{qE_cf / math.pi:.3f}π",
        f"{qE:.3f}π (Pη {yE:.3f}, v {rE['v']:.2f})", vs_cf(qE, qE_cf / math.pi), verdict(qE, 0.5))
    add(f"k·x0 at F_N = {rated.F_N:g} N", "≈ 0.707π ('optimised')", f"{q400_cf / math.pi:.3f}π",
        f"{res['q_400'] / math.pi:.3f}π", vs_cf(res["q_400"], q400_cf),
        verdict(res["q_400"] / math.pi, math.sqrt(2) / 2))
    f_half = mo.force(math.pi / 2, rated.w_hat)
    add("F_N for k·x0 = π/2", "≈ 350 N", f"{f_half:.1f} N",
        f"{res['F_N_half_pi']:.1f} N (350 N → {res['q_350'] / math.pi:.3f}π)",
        vs_cf(res["F_N_half_pi"], f_half), verdict(res["F_N_half_pi"], 350.0))
    return qP_cf


def _rated_rows(rated, res, add):
    """Maximum and standstill torque, P_m,max and the torque there."""
    mo, m_max = rated.motor, rated.m_max
    q400_cf = mo.q_of_force(rated.F_N, rated.w_hat)
    vP_cf, _ = idealwave.opt_over_v(q400_cf, "P")
    pmax_cf = float(idealwave.power(vP_cf, q400_cf)) * rated.p_hat
    mpmax_cf = float(mo.torque(vP_cf, q400_cf, rated.w_hat))
    m0_cf = float(mo.torque(0.0, q400_cf, rated.w_hat))
    msat = min(abs(res["Msat_1"]["M_R"]), abs(res["Msat_-1"]["M_R"]))
    add("max torque μ F_N R_w (non-motoring)", f"{m_max:.3f} N·m", f"{m_max:.3f} N·m",
        f"{res['Msat_1']['M_R']:+.3f} / {res['Msat_-1']['M_R']:+.3f} N·m", vs_cf(msat, m_max),
        verdict(msat, m_max))
    add("standstill torque (φm = ∓90°)", "—", f"{m0_cf:.3f} N·m",
        f"{res['M_standstill_-90']:+.3f} / {res['M_standstill_90']:+.3f} N·m",
        vs_cf(abs(res["M_standstill_-90"]), m0_cf), "(no claim)")
    p90, m90, _ = res["Pmax_-90"]
    p90b, m90b, _ = res["Pmax_90"]
    add("P_m,max, |φm| = 90° (Fig. 4)", "3.2 W", f"{pmax_cf:.2f} W",
        f"{p90:.3f} W (φm = +90°: {p90b:.3f} W)", vs_cf(p90, pmax_cf),
        verdict(p90, 3.2) + f"; f_s = {mo.f_s / 1e3:g} kHz was chosen for it")
    add("torque at P_m,max (Fig. 4)", "1.1 N·m", f"{mpmax_cf:.2f} N·m",
        f"{m90:+.3f} N·m (φm = +90°: {m90b:+.3f})", vs_cf(m90, mpmax_cf), verdict(m90, 1.1))


def _tradeoff_rows(res, qP_cf, add):
    """Power lost and losses saved going from the k x0 of max power to pi/2."""
    pa, la, ea = _cf_point(qP_cf)
    pb, lb, eb = _cf_point(math.pi / 2)
    yPa, rPa, yH, rH = res["tradeoff"]
    dP_f = 1 - yH / yPa
    lossA, lossH = rPa["p_t"] - rPa["P_m"], rH["p_t"] - rH["P_m"]
    dL_f = 1 - lossH / lossA
    dLf_f = 1 - (1 - rH["eta"]) / (1 - rPa["eta"])
    add("power lost, k·x0 opt → π/2 (max-P points)", "≈ 18 %", f"{(1 - pb / pa) * 100:.1f} %",
        f"{dP_f * 100:.1f} %", vs_cf(dP_f, 1 - pb / pa, 5e-3), verdict(dP_f, 0.18))
    add("losses ⟨p_t⟩−P_m saved, same points", "≈ 39 %", f"{(1 - lb / la) * 100:.1f} %",
        f"{dL_f * 100:.1f} %", vs_cf(dL_f, 1 - lb / la, 5e-3), verdict(dL_f, 0.39))
    add("  … as loss fraction 1−η instead", "≈ 39 %", f"{(1 - (1 - eb) / (1 - ea)) * 100:.1f} %",
        f"{dLf_f * 100:.1f} %", vs_cf(dLf_f, 1 - (1 - eb) / (1 - ea), 5e-3), verdict(dLf_f, 0.39))


def _qualitative_rows(summary, add):
    """The shape claims of Figs. 3-5 and the sign convention, from the sweep."""
    sm = {s["phi_m_deg"]: s for s in summary}
    order = [p for p in (-90, -75, -60, -45) if p in sm]
    if len(order) == 4:
        def dec(key):
            return all(sm[a][key] > sm[b][key] for a, b in zip(order, order[1:]))
        add("curves lowered as |φm| leaves 90° (Fig. 3)", "yes",
            "—", "no-load " + "/".join(f"{sm[p]['no_load_rpm']:.1f}" for p in order) + " rpm",
            "—", "agrees" if dec("no_load_rpm") and dec("standstill_torque") else "DIFFERS")
        add("P_m,max drops, moves in torque (Fig. 4)", "yes",
            "—", "/".join(f"{sm[p]['P_max']:.2f} W@{sm[p]['M_at_P_max']:.2f}" for p in order),
            "—", "agrees" if dec("P_max") else "DIFFERS")
        add("η best for the ideal wave (Fig. 5)", "yes", "—",
            "η_max " + "/".join(f"{sm[p]['eta_max']:.3f}" for p in order), "—",
            "agrees" if dec("eta_max") else "DIFFERS")
    if 90 in sm and -90 in sm:
        s90, sm90 = sm[90], sm[-90]
        ok = s90["no_load_omega"] < 0 < sm90["no_load_omega"] and s90["standstill_torque"] < 0
        add("φm = +90° turns negative (M_R < 0 loaded)", "sign convention", "—",
            f"{s90['no_load_rpm']:+.1f} rpm, standstill {s90['standstill_torque']:+.3f} N·m", "—",
            "as documented" if ok else "WRONG SIGN")


def _model_check_rows(rated, inst_rows, norm_rows, add):
    """Instantaneous vs averaged contact, and Figs. 6-8 vs (13), (14)."""
    if inst_rows:
        w_ref = rated.v_h_hat / rated.motor.R_w
        dw = max(abs(r["omega_R_inst"] - r["omega_R_avg"]) for r in inst_rows) / w_ref
        de = max((abs(r["eta_inst"] - r["eta_avg"]) for r in inst_rows
                  if not (math.isnan(r["eta_inst"]) or math.isnan(r["eta_avg"]))), default=float("nan"))
        add("instantaneous vs period-averaged contact", "—", "—",
            f"{len(inst_rows)} points: max |Δω|/(v̂_h/R_w) {dw:.1e}, max |Δη| {de:.1e}", "—", "(model check)")
    if norm_rows:
        pts = [r for r in norm_rows if r["P_m"] > 0 and 0 < r["v"] <= 1]
        dp = max(abs(r["P_norm"] - r["P_norm_cf"]) for r in pts)
        de = max(abs(r["eta"] - r["eta_cf"]) for r in pts)
        add("Figs. 6–8: FMU steady states vs (13), (14)", "—", "—",
            f"{len(pts)} points: max |ΔP/P̂| {dp:.1e}, max |Δη| {de:.1e}", "—", "(model check)")


def claims_table(rated, res, summary, inst_rows, norm_rows):
    """Rows (claim, paper, closed form, FMU, FMU vs closed form, model vs paper),
    every verdict computed from the numbers."""
    rows = []

    def add(*r):
        rows.append(tuple(str(x) for x in r))
    qP_cf = _optimum_rows(rated, res, add)
    _rated_rows(rated, res, add)
    _tradeoff_rows(res, qP_cf, add)
    _qualitative_rows(summary, add)
    _model_check_rows(rated, inst_rows, norm_rows, add)
    return rows


def print_table(rows, out):
    """The table on stdout and as claims.txt, claims.csv, claims.md in out."""
    widths = [max(len(str(r[i])) for r in rows + [HEAD]) for i in range(len(HEAD))]
    sep = "-+-".join("-" * w for w in widths)
    lines = [" | ".join(h.ljust(w) for h, w in zip(HEAD, widths)).rstrip(), sep]
    for r in rows:
        lines.append(" | ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip())
    text = "\n".join(lines)
    print(text, flush=True)
    (out / "claims.txt").write_text(text + "\n", encoding="utf-8")
    write_csv(out / "claims.csv", [dict(zip(HEAD, r)) for r in rows])
    md = ["| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    md += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
    (out / "claims.md").write_text("\n".join(md) + "\n", encoding="utf-8")
