"""Benchmark of the stator coupling (not collected by pytest): energy-balance
error, omega_R error against the Model Exchange reference, and the time spent
in the FMU's calls and in the whole master loop (whose RK4 substeps of the
stator, fixed at 0.1 us, cost the same at every h), for held inputs and for
input derivatives + extrapolated outputs.

    /work/main/.venv/bin/python tests/python/bench_modal_coupling.py [FMU] [repeats]
"""
import statistics
import sys
import time
from pathlib import Path

from stator_coupling import cosimulate, monolithic

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "pack"))
from fmus import FMU  # noqa: E402


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else ROOT / "target" / "fmu" / "USMContact.fmu"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    fmu = FMU.open(path)
    t = time.perf_counter()
    ref = monolithic(fmu, 5e-8)
    print(f"reference (ME, RK4 at 0.05 us on stator + contact): omega_R = {ref:.6f} rad/s "
          f"({time.perf_counter() - t:.1f} s)")
    print("| h (us) | method | residual / contact energy | omega_R error | "
          "FMU calls (median) | whole loop (median) |")
    print("|---|---|---|---|---|---|")
    for h in (0.2e-6, 0.5e-6, 1e-6, 2e-6, 5e-6):
        for method in ("held", "deriv1", "deriv2"):
            runs = [cosimulate(fmu, h, method) for _ in range(repeats)]
            r = runs[0]
            wall = statistics.median(x["wall"] for x in runs)
            in_fmu = statistics.median(x["in_fmu"] for x in runs)
            print(f"| {h * 1e6:g} | {method} | {100 * r['residual'] / r['contact']:+.3f} % | "
                  f"{100 * (r['omega'] / ref - 1):+.3f} % | {in_fmu:.3f} s | {wall:.2f} s |",
                  flush=True)


if __name__ == "__main__":
    main()
