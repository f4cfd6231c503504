"""pack/sweep: the paper's design procedure for the axial force, run through the FMU.

For a grid of wave amplitudes w_hat (w1_hat = w2_hat), axial forces F_N and
phases phi_m, and a set of load torques M_L per (w_hat, F_N, phi_m) -- given as
fractions of the Coulomb limit mu F_N R_w, signed in the wave's driving
direction -- every operating point is one Co-Simulation run of the FMU in the
period-averaged contact mode (contact_mode = 2), from rest to steady state.
It returns the steady speed omega_R, torque M_R, output power P_m = M_R omega_R,
tangential input power p_t and efficiency eta = P_m / p_t (11).

From the steady speed-torque curves it finds, per (w_hat, F_N, phi_m), the
maximum output power P_m,max and the maximum of P.eta = P_m/P_hat . eta
(P_hat = mu n c_N a omega_s w_hat^2, (13)), and from those, per (w_hat, phi_m),
F_N,opt for maximum power and for the best power/efficiency compromise
(maximum of P.eta): the paper's "Optimization of stator/rotor-contact
interface".

The points run in parallel on Dask (dask.distributed): a LocalCluster by
default, or an existing cluster given by --scheduler ADDRESS; with a tqdm
progress bar. The client reads the FMU once and sends its bytes to every
worker (a WorkerPlugin, once per worker, extracted into the worker's local
directory under its sha256), and to the workers of an existing cluster also
this module and the two it imports: a worker needs Python with fmpy, numpy
and dask[distributed] installed, never the client's files. Each finished point is appended to points.csv at once, so a
re-run (same --out) resumes: points already in points.csv are not run again.
A failed point is reported and retried (--retries); one that still fails is
written to failed.csv and listed at the end, never silently dropped (and a
re-run tries it again). The exit status is 1 if any point failed.

Outputs in --out (default out/sweep/): points.csv, failed.csv (if any),
summary.csv (per w_hat, F_N, phi_m), optimum.csv (F_N,opt per w_hat, phi_m),
speed_torque.png, power_vs_FN.png, FN_opt.png.

Any other parameter of the FMU is a start value of every point by name:
--set NAME=VALUE, repeated (e.g. the compliant contact layer, --set
contact_law=2 --set cT_k=2.685e6); the grid's own variables (w1_hat, w2_hat,
phi_m, F_N, M_L) and contact_mode are refused there. They are written to
fixed.txt in --out, and a re-run with other --set values into the same --out
is refused (its points.csv holds another FMU set-up).

Usage: pack/sweep [--w-hat 0.6e-6,0.8e-6,0.98e-6,1.2e-6] [--f-n 50:700:50]
                  [--phi-m-deg -90] [--loads 0:0.95:20] [--workers 2]
                  [--set NAME=VALUE ...]
                  [--scheduler tcp://HOST:8786] [--out out/sweep] [--fmu PATH]
Lists are comma-separated values or START:STOP:COUNT (inclusive linspace).
"""
import argparse
import csv
import hashlib
import math
import os
import subprocess
import sys
import tempfile
import time

from distributed.diagnostics.plugin import WorkerPlugin

from fmus import FMU
from idealwave import MOTOR_PARAMS, Motor

PACK = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(PACK)
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "USMContact.fmu")
# what a worker imports by name (run_point, FMUCache, Inject): uploaded to
# the workers of an existing cluster, in this order (each imports the former)
WORKER_MODULES = ("fmus.py", "idealwave.py", "sweep.py")

POINT_FIELDS = ["w_hat", "F_N", "phi_m_deg", "load", "M_L", "omega_R", "M_R", "P_m", "p_t",
                "eta", "kx_0", "t_end", "steady", "attempt", "worker", "wall_s"]
KEY_FIELDS = ("w_hat", "F_N", "phi_m_deg", "load")


def key_of(p):
    """Identity of an operating point, robust to float formatting in the CSV."""
    return tuple(float(f"{float(p[k]):.9g}") for k in KEY_FIELDS)


def parse_list(s):
    s = s.strip()
    if ":" in s:
        a, b, n = s.split(":")
        a, b, n = float(a), float(b), int(n)
        if n == 1:
            return [a]
        return [a + (b - a) * i / (n - 1) for i in range(n)]
    return [float(x) for x in s.split(",") if x.strip()]


def driving_direction(phi_m_rad):
    """Sign of the speed the wave drives: -sgn(sin phi_m) (phi_m = -90 deg: +1)."""
    s = math.sin(phi_m_rad)
    return -1.0 if s > 0 else (1.0 if s < 0 else 0.0)


def p_hat(w_hat, prm):
    """P_hat = mu n c_N a omega_s w_hat^2 (13), prm: the MOTOR_PARAMS by name."""
    return Motor(**{k: prm[k] for k in MOTOR_PARAMS}).p_hat(w_hat)


# ---- the FMU on the workers ------------------------------------------------

class FMUCache(WorkerPlugin):
    """Carries the FMU's bytes to every worker of the cluster, present and
    future (Client.register_plugin sends it once per worker), which extracts
    them once into its local directory under the sha256: a worker never
    needs a path on the client's machine."""

    def __init__(self, data):
        self.data = data
        self.sha256 = hashlib.sha256(data).hexdigest()
        self.name = plugin_name(self.sha256)
        self.fmu = None

    def setup(self, worker):
        cache = os.path.join(worker.local_directory, "usm-fmu-cache")
        self.fmu = FMU.from_bytes(self.data, cache)
        self.data = None  # extracted: the bytes are not needed any more


def plugin_name(sha256):
    return f"usm-fmu-{sha256}"


def worker_fmu(sha256):
    """The FMU that FMUCache extracted on this worker."""
    from distributed import get_worker
    return get_worker().plugins[plugin_name(sha256)].fmu


# ---- one operating point (runs on a Dask worker) --------------------------

def _to_steady(inst, step, t_max, chunk, rtol):
    """DoStep of `step` until steady or t_max: (t reached, steady?)."""
    last, n_steps = None, int(round(t_max / step))
    for i in range(n_steps):
        inst.step(step)
        inst.t = (i + 1) * step  # exact multiples of step, not a running sum that drifts
        if (i + 1) % chunk == 0:
            om, m_r, p_t, wdot = inst.get("omega_R", "M_R", "p_t", "w_R_dot")
            if not all(math.isfinite(v) for v in (om, m_r, p_t)):
                raise RuntimeError(f"non-finite outputs at t = {inst.t}: {om}, {m_r}, {p_t}")
            if last is not None and abs(om - last) <= rtol * max(abs(om), 1.0) and abs(wdot) < 1e-6:
                return (i + 1) * step, True
            last = om
    return n_steps * step, False


def run_point(fmu, point, attempt=1, inject=None, step=2e-3, t_max=0.5, chunk=10, rtol=1e-7,
              fixed=None):
    """One operating point through the FMU (CS, period-averaged), from rest to
    steady state: DoStep of `step` s, every `chunk` steps compare omega_R with
    the previous check; steady when it moved by less than rtol (relative, with
    a floor of 1e-6 rad/s) and the axial velocity is at rest. fmu: a
    fmus.FMU, or the sha256 of one that FMUCache holds on this worker;
    fixed: further start values by name (--set).
    Raises on an FMU error (the caller retries)."""
    if inject and inject(point, attempt):
        raise RuntimeError(f"injected failure (attempt {attempt})")
    t_wall = time.perf_counter()
    if isinstance(fmu, str):
        fmu = worker_fmu(fmu)
    phi = point["phi_m_deg"] * math.pi / 180.0
    # a new instance per point: fmpy's freeInstance unloads the library
    with fmu.slave("sweep", contact_mode=2, F_N=point["F_N"], M_L=point["M_L"],
                   w1_hat=point["w_hat"], w2_hat=point["w_hat"], phi_m=phi,
                   **(fixed or {})) as inst:
        t, steady = _to_steady(inst, step, t_max, chunk, rtol)
        om, m_r, p_t, kx0 = inst.get("omega_R", "M_R", "p_t", "kx_0")
    p_m = m_r * om
    eta = p_m / p_t if p_t != 0 else 0.0
    try:
        from distributed import get_worker
        worker = get_worker().address
    except Exception:  # not on a worker (direct call)
        worker = "local"
    return dict(point, omega_R=om, M_R=m_r, P_m=p_m, p_t=p_t, eta=eta, kx_0=kx0, t_end=t,
                steady=int(steady), attempt=attempt, worker=worker,
                wall_s=time.perf_counter() - t_wall)


class Inject:
    """Test hook (--inject-failures EVERY:TIMES): the points whose index in the
    grid is a multiple of EVERY fail on their first TIMES attempts."""

    def __init__(self, spec, index):
        every, times = spec.split(":")
        self.every, self.times, self.index = int(every), int(times), index

    def __call__(self, point, attempt):
        i = self.index.get(key_of(point), 1)
        return i % self.every == 0 and attempt <= self.times


# ---- the grid, the CSV and the Dask loop -----------------------------------

def grid(w_hats, f_ns, phis, loads, prm):
    pts = []
    for w in w_hats:
        for f in f_ns:
            for ph in phis:
                d = driving_direction(ph * math.pi / 180.0)
                for l in loads:
                    pts.append(dict(w_hat=w, F_N=f, phi_m_deg=ph, load=l,
                                    M_L=d * l * prm["mu"] * f * prm["R_w"]))
    return pts


def read_points(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = []
        for r in csv.DictReader(f):
            try:
                rows.append({k: (float(v) if k != "worker" else v) for k, v in r.items()})
            except (TypeError, ValueError):
                continue  # a line cut off by an interrupted run: the point is run again
        return rows


def fmu_params(fmu_data):
    """Table I parameters and f_s (MOTOR_PARAMS) as the FMU's start values say."""
    with tempfile.TemporaryDirectory(prefix="usm-sweep-md-") as tmp:
        fmu = FMU.from_bytes(fmu_data, tmp)
        return {k: float(v) for k, v in fmu.start_values(*MOTOR_PARAMS).items()}


def build_fmu():
    build = os.path.join(ROOT, "pack", "build")
    subprocess.run([sys.executable, build], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)


def plan(a, prm, points_csv):
    """(grid, rows already in points.csv, points to run, index in the grid)."""
    pts = grid(a.w_hat, a.f_n, a.phi_m_deg, a.loads, prm)
    index = {key_of(p): i for i, p in enumerate(pts)}
    earlier = read_points(points_csv)
    done_rows = [r for r in earlier if key_of(r) in index]
    done = {key_of(r) for r in earlier}
    todo = [p for p in pts if key_of(p) not in done]
    return pts, done_rows, todo, index


def connect(a, fmu_data, log):
    """(client, LocalCluster or None): a cluster whose every worker holds the
    FMU (FMUCache). An existing cluster's workers also get this module and
    the two it imports (upload_file); local ones import them from the
    sys.path they inherit."""
    from dask.distributed import Client, LocalCluster
    cluster = None
    if a.scheduler:
        client = Client(a.scheduler, timeout=60)
        log(f"pack/sweep: on the cluster at {a.scheduler} ({len(client.scheduler_info()['workers'])} workers)")
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
        client = Client(cluster)
        log(f"pack/sweep: local cluster, {a.workers} worker processes")
    try:
        if a.scheduler:
            for name in WORKER_MODULES:
                client.upload_file(os.path.join(PACK, name))
        client.register_plugin(FMUCache(fmu_data))
    except BaseException:
        client.close()
        if cluster is not None:
            cluster.close()
        raise
    return client, cluster


def _say_failed(p, att, msg, final):
    from tqdm import tqdm
    what = f"FAILED after {att} attempts: {msg}" if final else f"failed (attempt {att}): {msg}; retrying"
    tqdm.write(f"pack/sweep: point w_hat={p['w_hat']:g} F_N={p['F_N']:g} "
               f"phi_m={p['phi_m_deg']:g} load={p['load']:g} {what}", file=sys.stderr)


def collect(a, client, todo, run, points_csv):
    """Submits todo, appends each finished point to points_csv at once,
    retries a failed one up to a.retries times: (fresh rows, failed points).
    run(point, attempt) is the task."""
    from dask.distributed import as_completed
    from tqdm import tqdm
    new_file = not os.path.exists(points_csv) or os.path.getsize(points_csv) == 0
    attempts, failed, fresh = {}, [], []

    def submit(p, attempt):
        attempts[key_of(p)] = attempt
        return client.submit(run, p, attempt, pure=False)

    futs = {submit(p, 1): p for p in todo}
    ac = as_completed(list(futs))
    with open(points_csv, "a", newline="") as f, \
            tqdm(total=len(todo), desc="sweep", unit="pt", file=sys.stderr,
                 disable=a.no_progress) as bar:
        w = csv.DictWriter(f, fieldnames=POINT_FIELDS, extrasaction="ignore")
        if new_file:
            w.writeheader()
        for fut in ac:
            p = futs.pop(fut)
            try:
                r = fut.result()
            except Exception as e:  # noqa: BLE001 -- report every failure
                att = attempts[key_of(p)]
                msg = f"{type(e).__name__}: {e}".strip()
                _say_failed(p, att, msg, final=att > a.retries)
                if att <= a.retries:
                    nf = submit(p, att + 1)
                    futs[nf] = p
                    ac.add(nf)
                else:
                    failed.append(dict(p, attempts=att, error=msg))
                    bar.update(1)
                continue
            w.writerow(r)
            f.flush()
            fresh.append(r)
            bar.update(1)
    return fresh, failed


def write_failed(out, failed):
    """failed.csv, or its removal when nothing failed (a resumed run)."""
    failed_csv = os.path.join(out, "failed.csv")
    if failed:
        with open(failed_csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(KEY_FIELDS) + ["M_L", "attempts", "error"],
                               extrasaction="ignore")
            w.writeheader()
            w.writerows(failed)
    elif os.path.exists(failed_csv):
        os.remove(failed_csv)


# set by the grid or the sweep itself, not by --set
GRID_VARIABLES = ("w1_hat", "w2_hat", "phi_m", "F_N", "M_L", "contact_mode")


def parse_fixed(items):
    """{name: value} of the --set NAME=VALUE arguments: an integer, a float,
    or true/false; the FMU's model description decides the setter."""
    fixed = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"pack/sweep: --set {item!r} is not NAME=VALUE")
        if name in GRID_VARIABLES:
            raise SystemExit(f"pack/sweep: --set {name}: the sweep sets {name} itself "
                             "(the grid's options)")
        low = text.strip().lower()
        if low in ("true", "false"):
            fixed[name] = low == "true"
            continue
        try:
            fixed[name] = int(text)
        except ValueError:
            fixed[name] = float(text)
    return fixed


def check_fixed(out, fixed):
    """fixed.txt in out holds the --set values its points.csv was run with: a
    different set-up is refused rather than mixed into the same results."""
    path = os.path.join(out, "fixed.txt")
    text = "".join(f"{k}={fixed[k]!r}\n" for k in sorted(fixed))
    if os.path.exists(path):
        with open(path) as f:
            before = f.read()
        if before != text:
            raise SystemExit(f"pack/sweep: {out} was run with --set {before.split() or 'nothing'}, "
                             f"not {text.split() or 'nothing'}: use another --out")
    elif fixed and os.path.exists(os.path.join(out, "points.csv")):
        # a points.csv from before fixed.txt existed: run without --set
        raise SystemExit(f"pack/sweep: {out} was run without --set: use another --out")
    else:
        with open(path, "w") as f:
            f.write(text)


def run_sweep(a, log=print):
    """Runs the missing points of the grid: (all rows, failed list, counts, prm).
    The FMU is read once, here; the workers get its bytes, never its path."""
    from functools import partial
    os.makedirs(a.out, exist_ok=True)
    with open(a.fmu, "rb") as f:
        fmu_data = f.read()
    prm = fmu_params(fmu_data)
    # --set mu=... moves the Coulomb limit the loads are fractions of
    prm.update({k: float(v) for k, v in a.fixed.items() if k in prm})
    check_fixed(a.out, a.fixed)
    points_csv = os.path.join(a.out, "points.csv")
    pts, done_rows, todo, index = plan(a, prm, points_csv)
    n_resumed = len(pts) - len(todo)
    if a.limit is not None:
        todo = todo[: a.limit]
    log(f"pack/sweep: {len(pts)} points in the grid, {n_resumed} already in {points_csv}, "
        f"{len(todo)} to run")
    inject = Inject(a.inject_failures, index) if a.inject_failures else None
    fresh, failed = [], []
    if todo:
        client, cluster = connect(a, fmu_data, log)
        # the task: run_point(sha256, point, attempt, inject=..., ...)
        run = partial(run_point, hashlib.sha256(fmu_data).hexdigest(), inject=inject,
                      step=a.step, t_max=a.t_max, fixed=a.fixed)
        try:
            fresh, failed = collect(a, client, todo, run, points_csv)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    write_failed(a.out, failed)
    return (done_rows + fresh, failed,
            dict(grid=len(pts), skipped=n_resumed, ran=len(fresh), failed=len(failed)), prm)


# ---- analysis ----------------------------------------------------------------

def _vertex(xs, ys, i):
    """Parabola through (x_{i-1}, x_i, x_{i+1}): (x, y) of its vertex, kept
    inside the bracket; the grid point itself at an end of the grid."""
    if i <= 0 or i >= len(xs) - 1:
        return xs[i], ys[i]
    x0, x1, x2 = xs[i - 1], xs[i], xs[i + 1]
    y0, y1, y2 = ys[i - 1], ys[i], ys[i + 1]
    den = (x0 - x1) * (x0 - x2) * (x1 - x2)
    if den == 0:
        return x1, y1
    A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
    B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
    if A >= 0:
        return x1, y1
    xv = -B / (2 * A)
    xv = min(max(xv, x0), x2)
    C = y1 - A * x1 * x1 - B * x1
    return xv, A * xv * xv + B * xv + C


def analyse(rows, prm):
    """summary rows per (w_hat, F_N, phi_m) and optimum rows per (w_hat, phi_m).

    P_m,max: the largest P_m over the load grid, refined by a parabola in M_L
    through the best point and its neighbours; likewise P.eta = P_m/P_hat . eta
    (motoring points only: P_m > 0 and p_t > 0). F_N,opt: the same refinement
    of P_m,max(F_N) and P.eta_max(F_N) over the F_N grid."""
    groups = {}
    for r in rows:
        groups.setdefault((r["w_hat"], r["F_N"], r["phi_m_deg"]), []).append(r)
    summary = []
    for (w, f, ph), rs in sorted(groups.items()):
        rs = sorted(rs, key=lambda r: abs(r["M_L"]))
        ph_hat = p_hat(w, prm)
        m = [abs(r["M_L"]) for r in rs]
        pm = [r["P_m"] if (r["P_m"] > 0 and r["p_t"] > 0) else 0.0 for r in rs]
        peta = [(r["P_m"] / ph_hat) * r["eta"] if (r["P_m"] > 0 and r["p_t"] > 0) else 0.0 for r in rs]
        ip = max(range(len(pm)), key=lambda i: pm[i])
        ie = max(range(len(peta)), key=lambda i: peta[i])
        m_p, p_max = _vertex(m, pm, ip)
        m_e, pe_max = _vertex(m, peta, ie)
        summary.append(dict(w_hat=w, F_N=f, phi_m_deg=ph, n_loads=len(rs), P_hat=ph_hat,
                            P_m_max=p_max, M_at_P_max=m_p, omega_at_P_max=rs[ip]["omega_R"],
                            eta_at_P_max=rs[ip]["eta"], Peta_max=pe_max, M_at_Peta_max=m_e,
                            eta_at_Peta_max=rs[ie]["eta"], omega_no_load=rs[0]["omega_R"],
                            kx0=rs[0]["kx_0"], all_steady=int(all(r.get("steady", 1) for r in rs))))
    optimum = []
    by = {}
    for s in summary:
        by.setdefault((s["w_hat"], s["phi_m_deg"]), []).append(s)
    for (w, ph), ss in sorted(by.items()):
        ss = sorted(ss, key=lambda s: s["F_N"])
        fs = [s["F_N"] for s in ss]
        ip = max(range(len(ss)), key=lambda i: ss[i]["P_m_max"])
        ie = max(range(len(ss)), key=lambda i: ss[i]["Peta_max"])
        f_p, p = _vertex(fs, [s["P_m_max"] for s in ss], ip)
        f_e, pe = _vertex(fs, [s["Peta_max"] for s in ss], ie)
        optimum.append(dict(w_hat=w, phi_m_deg=ph, FN_opt_power=f_p, P_m_max=p,
                            kx0_at_FN_opt_power=ss[ip]["kx0"],
                            FN_opt_Peta=f_e, Peta_max=pe, kx0_at_FN_opt_Peta=ss[ie]["kx0"],
                            P_m_max_at_FN_opt_Peta=ss[ie]["P_m_max"],
                            at_grid_edge_power=int(ip in (0, len(ss) - 1)),
                            at_grid_edge_Peta=int(ie in (0, len(ss) - 1))))
    return summary, optimum


def write_csv(path, rows):
    if not rows:
        return
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def plots(out, rows, summary, optimum):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = sorted({(r["w_hat"], r["phi_m_deg"]) for r in rows})
    n = len(keys)
    fig, axs = plt.subplots(1, n, figsize=(4.2 * n, 3.6), squeeze=False)
    for ax, (w, ph) in zip(axs[0], keys):
        fns = sorted({r["F_N"] for r in rows if r["w_hat"] == w and r["phi_m_deg"] == ph})
        cmap = plt.get_cmap("viridis")
        for j, f in enumerate(fns):
            rs = sorted((r for r in rows if (r["w_hat"], r["F_N"], r["phi_m_deg"]) == (w, f, ph)),
                        key=lambda r: abs(r["M_L"]))
            ax.plot([abs(r["M_R"]) for r in rs], [abs(r["omega_R"]) * 30 / math.pi for r in rs],
                    ".-", color=cmap(j / max(1, len(fns) - 1)), label=f"{f:g} N", lw=1)
        ax.set_title(f"w_hat = {w * 1e6:.3g} um, phi_m = {ph:g} deg", fontsize=9)
        ax.set_xlabel("|M| / N m")
        ax.set_ylabel("|n| / rpm")
        ax.grid(alpha=0.3)
    axs[0][-1].legend(fontsize=6, title="F_N", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "speed_torque.png"), dpi=110)
    plt.close(fig)

    fig, axs = plt.subplots(1, 2, figsize=(9, 3.6))
    for (w, ph) in keys:
        ss = sorted((s for s in summary if s["w_hat"] == w and s["phi_m_deg"] == ph), key=lambda s: s["F_N"])
        lab = f"{w * 1e6:.3g} um, {ph:g} deg"
        axs[0].plot([s["F_N"] for s in ss], [s["P_m_max"] for s in ss], ".-", label=lab)
        axs[1].plot([s["F_N"] for s in ss], [s["Peta_max"] for s in ss], ".-", label=lab)
    for o in optimum:
        axs[0].plot(o["FN_opt_power"], o["P_m_max"], "kx")
        axs[1].plot(o["FN_opt_Peta"], o["Peta_max"], "kx")
    axs[0].set_ylabel("P_m,max / W")
    axs[1].set_ylabel("max (P_m / P_hat) eta")
    for ax in axs:
        ax.set_xlabel("F_N / N")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "power_vs_FN.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    for ph in sorted({o["phi_m_deg"] for o in optimum}):
        oo = sorted((o for o in optimum if o["phi_m_deg"] == ph), key=lambda o: o["w_hat"])
        ax.plot([o["w_hat"] * 1e6 for o in oo], [o["FN_opt_power"] for o in oo], "o-",
                label=f"max P_m, {ph:g} deg")
        ax.plot([o["w_hat"] * 1e6 for o in oo], [o["FN_opt_Peta"] for o in oo], "s--",
                label=f"max P.eta, {ph:g} deg")
    ax.set_xlabel("w_hat / um")
    ax.set_ylabel("F_N,opt / N")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "FN_opt.png"), dpi=110)
    plt.close(fig)


def parser():
    ap = argparse.ArgumentParser(prog="pack/sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--w-hat", type=parse_list, default=parse_list("0.6e-6,0.8e-6,0.98e-6,1.2e-6"),
                    help="wave amplitudes w1_hat = w2_hat, m")
    ap.add_argument("--f-n", type=parse_list, default=parse_list("50:700:14"), help="axial forces, N")
    ap.add_argument("--phi-m-deg", type=parse_list, default=[-90.0, -60.0], help="phases phi_m, deg")
    ap.add_argument("--loads", type=parse_list, default=parse_list("0:0.95:20"),
                    help="load torques as fractions of mu F_N R_w")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "sweep"))
    ap.add_argument("--fmu", default=None, help="FMU (default: pack/build's target/fmu/USMContact.fmu)")
    ap.add_argument("--no-build", action="store_true", help="do not run pack/build")
    ap.add_argument("--retries", type=int, default=2, help="retries of a failed point")
    ap.add_argument("--step", type=float, default=2e-3, help="communication step, s")
    ap.add_argument("--t-max", type=float, default=0.5, help="longest run to steady state, s")
    ap.add_argument("--limit", type=int, default=None, help="run at most this many new points")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--set", dest="fixed", action="append", default=[], metavar="NAME=VALUE",
                    help="a start value of every point, any parameter by name "
                         "(e.g. --set contact_law=2 --set cT_k=2.685e6); repeatable")
    ap.add_argument("--inject-failures", default=None, help=argparse.SUPPRESS)
    return ap


def main(argv=None):
    a = parser().parse_args(argv)
    a.fixed = parse_fixed(a.fixed)
    if a.fmu is None:
        if not a.no_build:
            build_fmu()
        a.fmu = DEFAULT_FMU
    if not os.path.exists(a.fmu):
        sys.exit(f"pack/sweep: no FMU at {a.fmu}")
    t0 = time.perf_counter()
    # the FMU is read into memory once, so a concurrent pack/build cannot
    # change it under the workers
    rows, failed, counts, prm = run_sweep(a)
    wall = time.perf_counter() - t0
    summary, optimum = analyse(rows, prm) if rows else ([], [])
    write_csv(os.path.join(a.out, "summary.csv"), summary)
    write_csv(os.path.join(a.out, "optimum.csv"), optimum)
    if rows and not a.no_plots:
        plots(a.out, rows, summary, optimum)
    print(f"pack/sweep: {counts['ran']} points run, {counts['skipped']} resumed from points.csv, "
          f"{counts['failed']} failed, in {wall:.1f} s; results in {a.out}")
    not_steady = [r for r in rows if not r.get("steady", 1)]
    if not_steady:
        print(f"pack/sweep: warning: {len(not_steady)} points had not settled by t_max = {a.t_max} s "
              "(steady = 0 in points.csv)")
    for o in optimum:
        edge = " (at the edge of the F_N grid)" if o["at_grid_edge_power"] or o["at_grid_edge_Peta"] else ""
        print(f"  w_hat = {o['w_hat'] * 1e6:.4g} um, phi_m = {o['phi_m_deg']:g} deg: "
              f"F_N,opt(max P_m) = {o['FN_opt_power']:.1f} N (P_m,max = {o['P_m_max']:.3f} W), "
              f"F_N,opt(max P.eta) = {o['FN_opt_Peta']:.1f} N (P.eta = {o['Peta_max']:.4f}){edge}")
    if failed:
        print(f"pack/sweep: {len(failed)} points FAILED (see {os.path.join(a.out, 'failed.csv')}):")
        for p in failed:
            print(f"  w_hat={p['w_hat']:g} F_N={p['F_N']:g} phi_m={p['phi_m_deg']:g} load={p['load']:g}: "
                  f"{p['error']}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
