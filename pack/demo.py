#!/usr/bin/env python3
"""USMContact main demo: the paper's experiments, run through the FMU with FMPy.

    python pack/demo.py [--fmu target/fmu/USMContact.fmu] [--out out] [--quick]

(pack/demo sets up .venv, builds the FMU and runs this.)

Experiments (Maas, Ide, Grotstollen, "Characteristics of inverter-fed
ultrasonic motors - optimization of stator/rotor-interface"), one module
each in pack/experiments/:

  (a) Figs. 3-5: speed, output power and efficiency vs torque for
      |phi_m| = 90, 75, 60, 45 deg at the rated point (speed_torque).
  (b) Figs. 6-8: normalised power P_m/P_hat, efficiency eta_S/R and their
      product vs the speed ratio v for several k x0 (normalised).
  (c) A start-up transient from rest (startup).
  (d) The paper's checkable claims beside what the FMU gives and the
      closed forms (claims, report).
  (e) Beyond the paper: the tangentially compliant contact layer
      (contact_law = 2) against the rigid one, speed, efficiency and stick
      fraction vs torque for c_T/c_N = inf, 1, 0.3, 0.1, one figure each
      (compliant).

The rated point (Table I, f_s, F_N, w_hat) is the FMU's start values.
Outputs: PNG figures and CSV data in out/, the claims table on stdout and in
out/claims.csv / out/claims.txt / out/claims.md.

Everything measured here comes out of the FMU: the closed forms (13), (14)
and F_Rz(q) (pack/idealwave.py) are used only to draw the reference curves,
to print the 'closed form' column, and to choose input values (F_N for a
k x0, a range of load torques) -- never as a result.
"""
import argparse
import math
import os
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")

from fmus import FMU  # noqa: E402
from experiments import claims, compliant, normalised, report, speed_torque, startup  # noqa: E402
from experiments.common import Rated, log, write_csv  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def parse_args():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "USMContact.fmu"))
    ap.add_argument("--out", default=str(ROOT / "out"))
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--quick", action="store_true", help="fewer points (a smoke run)")
    ap.add_argument("--only", default="abcde", help="experiments to run, e.g. 'ac'")
    return ap.parse_args()


def run_a(rated, quick, out):
    rows, inst_rows = speed_torque.run(rated, quick)
    write_csv(out / "fig3_5_speed_torque.csv", rows)
    write_csv(out / "instantaneous_check.csv", inst_rows)
    speed_torque.plot_fig3(rated, rows, out)
    speed_torque.plot_fig4_5(rated, rows, out)
    summary = speed_torque.summary(rows)
    write_csv(out / "fig3_5_summary.csv", summary)
    speed_torque.print_summary(summary)
    sys.stdout.flush()
    return rows, inst_rows, summary


def run_b(rated, quick, out):
    rows = normalised.run(rated, quick)
    write_csv(out / "fig6_8_normalised.csv", rows)
    normalised.plot(rows, out)
    dev, deve = normalised.deviations(rows)
    if dev:
        log(f"  FMU vs closed forms over {len(dev)} points: max |ΔP/P̂| = {max(dev):.2e}, "
            f"max |Δη| = {max(deve):.2e}")
    return rows


def run_c(rated, quick, out):
    series = startup.run(rated, quick)
    write_csv(out / "startup_transient.csv", startup.rows(series))
    startup.plot(rated, series, out)


def run_e(rated, quick, out):
    rows = compliant.run(rated, quick)
    write_csv(out / "compliant_layer.csv", rows)
    compliant.plot(rated, rows, out)


def main():
    args = parse_args()
    out = Path(args.out)
    os.makedirs(out, exist_ok=True)
    if not os.path.isfile(args.fmu):
        sys.exit(f"demo: {args.fmu} not found: run pack/build first")
    fmu = FMU.open(args.fmu)
    rated = Rated.of(fmu, args.tolerance)
    log(f"FMU {args.fmu}: {fmu.md.modelName} {fmu.md.generationTool or ''}, GUID {fmu.md.guid}")
    log(f"rated point: P_hat = {rated.p_hat:.3f} W, v_h_hat = {rated.v_h_hat:.4f} m/s, "
        f"mu F_N R_w = {rated.m_max:.3f} N m, k x0({rated.F_N:g} N) by (9) = "
        f"{rated.motor.q_of_force(rated.F_N, rated.w_hat) / math.pi:.4f} pi")
    st_rows, inst_rows, norm_rows, summary = [], [], [], []
    if "a" in args.only:
        st_rows, inst_rows, summary = run_a(rated, args.quick, out)
    if "b" in args.only:
        norm_rows = run_b(rated, args.quick, out)
    if "c" in args.only:
        run_c(rated, args.quick, out)
    if "e" in args.only:
        run_e(rated, args.quick, out)
    if "d" in args.only:
        if not st_rows:
            st_rows, inst_rows = speed_torque.run(rated, True)
            summary = speed_torque.summary(st_rows)
        res = claims.run(rated, args.quick)
        print()
        print("Paper's checkable claims (Maas, Ide, Grotstollen) beside the model:")
        report.print_table(report.claims_table(rated, res, summary, inst_rows, norm_rows), out)
    print()
    log(f"done: figures and CSV in {args.out}")


if __name__ == "__main__":
    main()
