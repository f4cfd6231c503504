#!/usr/bin/env python3
"""What the compliant contact layer (contact_law = 2) costs at the FMU, beside
the rigid law: medians over interleaved rounds (the machine is shared).

    .venv/bin/python pack/compliant_cost.py [--fmu target/fmu/USMContact.fmu] [--rounds 5]

1. one period-averaged evaluation (contact_mode = 2) through Model Exchange:
   fmi2SetContinuousStates (omega_R moved, so no cache holds) then
   fmi2GetReal of M_R, per call;
2. a Co-Simulation start-up from rest to 50 ms (1 ms steps, M_L = 0.5 N m),
   wall time of the doStep loop.
Each for the ideal wave (phi_m = -90 deg) and a non-ideal one (phi_m = -60 deg),
rigid (contact_law = 1) and compliant at cT_k = 0.3 cN_k."""
import argparse
import math
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fmus import FMU  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [(name, law, phi) for law in (1, 2)
         for name, phi in (("ideal", -math.pi / 2), ("phi_m -60", -math.pi / 3))]


def start(law, phi):
    law_values = dict(contact_law=2, cT_k=0.3 * 8.95e6) if law == 2 else {}
    return dict(contact_mode=2, phi_m=phi, M_L=0.5, **law_values)


def per_evaluation(fmu, law, phi, n=200):
    with fmu.model(**start(law, phi)) as inst:
        x = inst.states().copy()
        t0 = time.perf_counter()
        for k in range(n):
            x[2] = 1.0 + 1e-3 * k
            inst.set_states(x)
            inst.get("M_R")
        return (time.perf_counter() - t0) / n


def startup(fmu, law, phi):
    with fmu.slave(**start(law, phi)) as inst:
        t0 = time.perf_counter()
        for _ in range(50):
            inst.step(1e-3)
        return time.perf_counter() - t0, inst.get("omega_R")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "USMContact.fmu"))
    ap.add_argument("--rounds", type=int, default=5)
    a = ap.parse_args()
    fmu = FMU.open(a.fmu)
    ev, su, om = {}, {}, {}
    for _ in range(a.rounds):
        for name, law, phi in CASES:
            ev.setdefault((name, law), []).append(per_evaluation(fmu, law, phi))
            t, om[(name, law)] = startup(fmu, law, phi)
            su.setdefault((name, law), []).append(t)
    print("case       law  evaluation (us)  ratio   start-up 50 ms (ms)  ratio  omega_R(50 ms)")
    for name, _, _ in CASES[:2]:
        e1, s1 = statistics.median(ev[(name, 1)]), statistics.median(su[(name, 1)])
        for law in (1, 2):
            e, s = statistics.median(ev[(name, law)]), statistics.median(su[(name, law)])
            print(f"{name:10s} {law:3d}  {e * 1e6:15.1f}  {e / e1:5.1f}  {s * 1e3:19.1f}  "
                  f"{s / s1:5.1f}  {om[(name, law)]:.4f}")


if __name__ == "__main__":
    main()
