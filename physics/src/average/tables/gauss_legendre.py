#!/usr/bin/env python3
"""Writes gauss_legendre.txt: the Gauss–Legendre rules of the period average
(physics/src/average/gauss.rs, docs/contact-model.md §7) with their two
Legendre-tail rows, which physics/build.rs turns into Rust consts.

For each n in RULES, on [−1, 1], ascending in x:

- x_i, the roots of the Legendre polynomial P_n, and w_i, the weights;
- ta_i = (2j + 1)/2 · w_i · P_j(x_i) with j = n − 1, and tb_i the same with
  j = n − 2: Σ_i ta_i g(x_i) and Σ_i tb_i g(x_i) are the discrete Legendre
  coefficients a_{n−1}, a_{n−2} of the sampled integrand g, whose size gives
  the pieces' error estimate (`Seg::new`).

How: numpy's `leggauss` (nodes and weights) and `legval` (P_j), in float64,
each entry written as the shortest decimal that reads back to its double
(`repr`). With numpy 2.4.6 (requirements.txt) this reproduces the table the
period average was written and measured with bit for bit, all 872 entries
(`--check`). It is not the correctly rounded table: `--exact` recomputes
every entry in 60-digit decimal arithmetic (Newton on the three-term
recurrence) and reports, measured, that the rounded exact values differ from
these in 16 of 218 nodes by 1 ulp, in 214 of 218 weights by up to 4.1e-14 of
the rule's largest weight, and in the ta/tb rows by up to 1.7e-14 of the
row's largest entry (numpy's float64 recurrences and weight formula). The
table is kept as it is: changing it would move the last bits of every
period average, and of the error estimate's decisions, for no accuracy that
the 1e-10 tolerance could see. Another numpy version may differ in the last
bits: then keep the committed table (`--check` says so).

    .venv/bin/python physics/src/average/tables/gauss_legendre.py          # rewrite
    .venv/bin/python physics/src/average/tables/gauss_legendre.py --check  # compare
    .venv/bin/python physics/src/average/tables/gauss_legendre.py --exact  # vs exact
"""

import math
import sys
from decimal import Decimal, getcontext
from pathlib import Path

# The rules a piece may use, in increasing order (gauss.rs `RULES`).
RULES = (10, 14, 20, 24, 30, 40, 80)
COLUMNS = ("x", "w", "ta", "tb")
TABLE = Path(__file__).with_name("gauss_legendre.txt")

HEADER = """\
# Gauss–Legendre rules on [−1, 1] for the period average's pieces
# (physics/src/average/gauss.rs, docs/contact-model.md §7), written by
# gauss_legendre.py beside this file (its docstring says how, and how far
# from the correctly rounded values), turned into Rust consts by
# physics/build.rs. Each `rule n` is followed by n rows, ascending in x:
#   x_i   w_i   ta_i = (2j + 1)/2·w_i·P_j(x_i), j = n − 1   tb_i (j = n − 2)
"""


def numpy_rule(n):
    """Rows (x, w, ta, tb) of the n-point rule as floats: numpy in float64."""
    import numpy as np
    from numpy.polynomial import legendre

    x, w = legendre.leggauss(n)
    tails = []
    for j in (n - 1, n - 2):
        c = np.zeros(j + 1)
        c[j] = 1.0
        tails.append((2 * j + 1) / 2 * w * legendre.legval(x, c))
    return [tuple(float(v) for v in row) for row in zip(x, w, *tails)]


def legendre_values(n, x):
    """P_n(x), P_{n−1}(x), P_{n−2}(x) (n ≥ 2) by the three-term recurrence."""
    older, prev, cur = Decimal(0), Decimal(1), x  # P_{-1}, P_0, P_1
    for k in range(2, n + 1):
        older, prev, cur = prev, cur, ((2 * k - 1) * x * cur - (k - 1) * prev) / k
    return cur, prev, older


def exact_rule(n):
    """Rows (x, w, ta, tb) of the n-point rule as 60-digit Decimals."""
    getcontext().prec = 60
    eps = Decimal(10) ** -50
    rows = []
    for i in range(1, n + 1):
        x = Decimal(repr(math.cos(math.pi * (i - 0.25) / (n + 0.5))))
        for _ in range(100):
            pn, pn1, _ = legendre_values(n, x)
            dx = pn / (n * (x * pn - pn1) / (x * x - 1))
            x -= dx
            if abs(dx) < eps:
                break
        else:
            raise RuntimeError(f"Newton did not converge: n = {n}, i = {i}")
        pn, pn1, pn2 = legendre_values(n, x)
        dp = n * (x * pn - pn1) / (x * x - 1)
        w = 2 / ((1 - x * x) * dp * dp)
        rows.append((x, w, (2 * n - 1) * w * pn1 / 2, (2 * n - 3) * w * pn2 / 2))
    return sorted(rows, key=lambda r: r[0])


def text():
    """The table file's contents, from numpy."""
    out = [HEADER]
    for n in RULES:
        out.append(f"rule {n}\n")
        out.extend(" ".join(repr(v) for v in row) + "\n" for row in numpy_rule(n))
    return "".join(out)


def read_table():
    """{n: rows of floats} of the committed table."""
    rules, n = {}, None
    for line in TABLE.read_text(encoding="utf-8").splitlines():
        if line.startswith("#") or not line.strip():
            continue
        if line.startswith("rule "):
            n = int(line.split()[1])
            rules[n] = []
        else:
            rules[n].append(tuple(float(v) for v in line.split()))
    return rules


def report_exact():
    """How far the committed table is from the correctly rounded one."""
    table = read_table()
    for c, name in enumerate(COLUMNS):
        differ, total, worst_ulp, worst_rel = 0, 0, 0.0, 0.0
        for n in RULES:
            rows = table[n]
            scale = max(abs(r[c]) for r in rows)
            for row, exact in zip(rows, exact_rule(n)):
                total += 1
                e = float(exact[c])  # correctly rounded
                if e != row[c]:
                    differ += 1
                    worst_ulp = max(worst_ulp, abs(e - row[c]) / math.ulp(row[c]))
                    worst_rel = max(worst_rel, abs(e - row[c]) / scale)
        print(
            f"{name}: {differ} of {total} differ from the correctly rounded value, "
            f"by up to {worst_ulp:.0f} ulp, {worst_rel:.2g} of the row's largest entry"
        )


def main():
    if "--exact" in sys.argv[1:]:
        report_exact()
        return
    new = text()
    if "--check" in sys.argv[1:]:
        old = TABLE.read_text(encoding="utf-8")
        if old != new:
            diff = [(a, b) for a, b in zip(old.splitlines(), new.splitlines()) if a != b]
            print(f"{TABLE.name}: {len(diff)} lines differ, first {diff[:3]}")
            sys.exit(1)
        print(f"{TABLE.name}: identical")
        return
    TABLE.write_text(new, encoding="utf-8")
    print(f"wrote {TABLE}")


if __name__ == "__main__":
    main()
