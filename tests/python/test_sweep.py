"""pack/sweep on a small grid (LocalCluster, 2 workers): resume, retries and
reported failures, and F_N,opt against the core's averaged steady-state
solver (physics::steady, through examples/steady_json) and against the
closed-form ideal-wave results (13), (14) of contact-model.md section 8; and
on a scheduler and workers in separate processes that cannot see the
client's files (--scheduler)."""
import csv
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from distributed import Client

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "pack"))
import sweep  # noqa: E402

W_HATS = [0.8e-6, 0.98e-6]
F_NS = [100.0, 200.0, 300.0, 400.0, 500.0]
LOADS = [i * 0.1 for i in range(10)]  # 0 .. 0.9 of mu F_N R_w
GRID = ["--w-hat", "0.8e-6,0.98e-6", "--f-n", "100:500:5", "--phi-m-deg", "-90",
        "--loads", "0:0.9:10", "--workers", "2", "--no-progress", "--no-plots"]
N_POINTS = len(W_HATS) * len(F_NS) * len(LOADS)


def points(out):
    with open(out / "points.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def swept(fmu_path, tmp_path_factory):
    """The grid swept in two goes: 30 points (--limit), then the rest (resume)."""
    out = tmp_path_factory.mktemp("sweep")
    args = GRID + ["--fmu", str(fmu_path), "--out", str(out)]
    assert sweep.main(args + ["--limit", "30"]) == 0
    first = points(out)
    assert len(first) == 30
    assert sweep.main(args) == 0
    return out, first


@pytest.fixture(scope="module")
def core():
    """The core's steady states on the same grid (examples/steady_json)."""
    subprocess.run(["cargo", "build", "--release", "--example", "steady_json"], cwd=ROOT, check=True)
    exe = ROOT / "target" / "release" / "examples" / "steady_json"
    res = subprocess.run([str(exe), "--w-hat", ",".join(map(repr, W_HATS)),
                          "--f-n", ",".join(map(repr, F_NS)), "--phi-m-deg", "-90",
                          "--loads", ",".join(map(repr, LOADS))],
                         cwd=ROOT, check=True, capture_output=True, text=True)
    data = json.loads(res.stdout)
    assert all(p["ok"] for p in data["points"]), [p for p in data["points"] if not p["ok"]]
    rows = [dict(w_hat=p["w_hat"], F_N=p["F_N"], phi_m_deg=p["phi_m_deg"], load=p["load"],
                 M_L=p["M_L"], omega_R=p["omega_R"], M_R=p["torque"], P_m=p["P_m"], p_t=p["p_t"],
                 eta=p["eta"], kx_0=p["kx0"], steady=1) for p in data["points"]]
    prm = {k: data["params"][k] for k in sweep.MOTOR_PARAMS}
    return rows, prm


def test_resume_runs_only_the_missing_points(swept):
    out, first = swept
    rows = points(out)
    keys = [sweep.key_of({k: float(r[k]) for k in sweep.KEY_FIELDS}) for r in rows]
    assert len(rows) == N_POINTS
    assert len(set(keys)) == N_POINTS, "a point was run twice"
    # the first go's rows are still there, unchanged, at the top
    assert rows[:30] == first
    # nothing more to do: a third run resumes everything
    assert not (out / "failed.csv").exists()


def test_every_point_reached_steady_state(swept):
    out, _ = swept
    rows = points(out)
    assert all(r["steady"] == "1" for r in rows), [r for r in rows if r["steady"] != "1"]


def test_steady_states_match_the_core(swept, core):
    out, _ = swept
    mine = {sweep.key_of({k: float(r[k]) for k in sweep.KEY_FIELDS}): r for r in points(out)}
    rows, _ = core
    for c in rows:
        r = mine[sweep.key_of(c)]
        om = float(r["omega_R"])
        assert math.isclose(om, c["omega_R"], rel_tol=1e-4, abs_tol=1e-4), (c, r)
        assert math.isclose(float(r["M_R"]), c["M_R"], rel_tol=1e-5, abs_tol=1e-6), (c, r)
        assert math.isclose(float(r["eta"]), c["eta"], rel_tol=1e-4, abs_tol=1e-5), (c, r)


def test_fn_opt_matches_the_core(swept, core):
    out, _ = swept
    with open(out / "optimum.csv", newline="") as f:
        opt = {float(o["w_hat"]): o for o in csv.DictReader(f)}
    rows, prm = core
    _, expected = sweep.analyse(rows, prm)
    assert len(expected) == len(W_HATS) == len(opt)
    for e in expected:
        o = opt[e["w_hat"]]
        for k in ("FN_opt_power", "FN_opt_Peta"):
            assert math.isclose(float(o[k]), e[k], rel_tol=5e-3, abs_tol=1.0), (k, o[k], e[k])
        assert math.isclose(float(o["P_m_max"]), e["P_m_max"], rel_tol=1e-3)
        assert math.isclose(float(o["Peta_max"]), e["Peta_max"], rel_tol=1e-3)


def closed_form_optimum(w_hat, prm, what):
    """F_N of the optimum of max_v P_m/P_hat (what='power') or of
    max_v (P_m/P_hat) eta ('Peta') over q = k x0, from (13), (14) and
    F_Rz = 2 n (c_N/k) w_hat (sin q - q cos q) (9), contact-model.md section 8."""
    def pm(v, q):
        a = math.acos(v) if v >= math.cos(q) else q  # case 4: the whole contact drives
        return 2 * v * (2 * math.sin(a) - 2 * a * math.cos(q) - math.sin(q) + q * math.cos(q))

    def eta(v, q):
        a = math.acos(v) if v >= math.cos(q) else q
        den = 2 * a - q + math.sin(2 * a) + 0.5 * math.sin(2 * q) - 4 * math.cos(q) * math.sin(a)
        return pm(v, q) / den if den > 0 else 0.0

    def best(q):
        vs = [i / 400 for i in range(1, 400)]
        if what == "power":
            return max(pm(v, q) for v in vs)
        # motoring only: beyond the no-load speed both P_m and eta turn negative
        return max(pm(v, q) * eta(v, q) if pm(v, q) > 0 and eta(v, q) > 0 else 0.0 for v in vs)

    qs = [math.pi * (0.3 + 0.6 * i / 600) for i in range(601)]
    q = max(qs, key=best)
    return 2 * prm["n"] * prm["cN_k"] * w_hat * (math.sin(q) - q * math.cos(q)), q


def test_fn_opt_near_the_closed_form(swept, core):
    """The 100 N grid only brackets the optimum: within 10 % of the continuous one
    (at 0.98 um: about 421 N for power, 198 N for P.eta)."""
    out, _ = swept
    _, prm = core
    with open(out / "optimum.csv", newline="") as f:
        opt = {float(o["w_hat"]): o for o in csv.DictReader(f)}
    for w in W_HATS:
        for what, col in (("power", "FN_opt_power"), ("Peta", "FN_opt_Peta")):
            f_cf, q = closed_form_optimum(w, prm, what)
            got = float(opt[w][col])
            assert abs(got - f_cf) <= 0.10 * f_cf, (w, what, got, f_cf, q / math.pi)


def test_failed_points_are_retried_then_reported(fmu_path, tmp_path):
    small = ["--w-hat", "0.98e-6", "--f-n", "200,400", "--phi-m-deg", "-90", "--loads", "0:0.6:3",
             "--workers", "2", "--no-progress", "--no-plots", "--fmu", str(fmu_path)]
    # every 2nd point fails once: retried, all succeed
    out1 = tmp_path / "retry"
    assert sweep.main(small + ["--out", str(out1), "--inject-failures", "2:1"]) == 0
    assert len(points(out1)) == 6
    assert max(int(float(r["attempt"])) for r in points(out1)) == 2
    # every 3rd point always fails: after 1 retry it is listed in failed.csv and the exit code is 1
    out2 = tmp_path / "fail"
    assert sweep.main(small + ["--out", str(out2), "--inject-failures", "3:99", "--retries", "1"]) == 1
    with open(out2 / "failed.csv", newline="") as f:
        failed = list(csv.DictReader(f))
    assert len(failed) == 2 and all("injected failure" in r["error"] for r in failed)
    assert all(r["attempts"] == "2" for r in failed)
    assert len(points(out2)) == 4
    # a re-run without the fault tries the failed points again, and only those
    assert sweep.main(small + ["--out", str(out2)]) == 0
    assert len(points(out2)) == 6
    assert not (out2 / "failed.csv").exists()


# A preload for the cluster's processes: refuse to open any file under the
# client's directory, as on a machine that cannot see the client's files.
DENY_CLIENT_FILES = '''
import os, sys
_DENY = os.environ["USM_DENY_PREFIX"]
def _hook(event, args):
    if event == "open" and isinstance(args[0], (str, bytes, os.PathLike)):
        p = os.path.abspath(os.fsdecode(args[0]))
        if p == _DENY or p.startswith(_DENY + os.sep):
            raise PermissionError(f"worker may not read the client's file {p}")
sys.addaudithook(_hook)
'''


def _dask(role, cwd, env, *args):
    """A dask scheduler or worker in its own process (the distributed CLI)."""
    return subprocess.Popen([sys.executable, "-m", f"distributed.cli.dask_{role}", *args],
                            cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                            start_new_session=True)


def _stop(procs):
    """Stops the processes one after the other, last started first (the
    workers while their scheduler still answers): SIGTERM, and SIGKILL to
    the process group (each was started in its own session) after 20 s."""
    for p in reversed(procs):
        p.terminate()
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=10)


@pytest.fixture
def separate_cluster(tmp_path):
    """A scheduler and two workers as separate processes on 127.0.0.1, in
    their own working directory, without pack/ on their path, and unable to
    open anything under the client's directory: (scheduler address, client dir).
    Bounded in time (60-90 s waits), stopped and reaped afterwards."""
    client_dir, cluster_dir = tmp_path / "client", tmp_path / "cluster"
    client_dir.mkdir()
    cluster_dir.mkdir()
    (cluster_dir / "deny_client_files.py").write_text(DENY_CLIENT_FILES)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["USM_DENY_PREFIX"] = str(client_dir)
    sched_file = cluster_dir / "scheduler.json"
    procs = [_dask("scheduler", cluster_dir, env, "--host", "127.0.0.1", "--port", "0",
                   "--no-dashboard", "--scheduler-file", str(sched_file))]
    try:
        deadline = time.monotonic() + 60
        while not sched_file.exists() or not sched_file.read_text().strip():
            assert time.monotonic() < deadline, "the dask scheduler did not start in 60 s"
            assert procs[0].poll() is None, "the dask scheduler exited"
            time.sleep(0.2)
        time.sleep(0.2)  # the file is written whole, but give it a moment
        address = json.loads(sched_file.read_text())["address"]
        procs.append(_dask("worker", cluster_dir, env, address, "--nworkers", "2", "--nthreads", "1",
                           "--host", "127.0.0.1", "--no-dashboard",
                           "--local-directory", str(cluster_dir / "work"),
                           "--preload", str(cluster_dir / "deny_client_files.py")))
        with Client(address, timeout=60) as c:
            c.wait_for_workers(2, timeout=90)
            # the guard works: a worker cannot open a file the client can
            probe = client_dir / "probe.txt"
            probe.write_text("client only")
            with pytest.raises(PermissionError):
                c.submit(open, str(probe), pure=False).result(timeout=60)
        yield address, client_dir
    finally:
        _stop(procs)


def test_sweep_on_a_cluster_that_cannot_see_the_client_files(fmu_path, separate_cluster, core,
                                                             monkeypatch):
    """--scheduler: the workers get the FMU's bytes and the sweep's modules,
    not a path: every point succeeds although no worker may open the client's
    copy of the FMU (or any temporary file the client makes)."""
    address, client_dir = separate_cluster
    fmu = client_dir / "USMContact.fmu"
    shutil.copy(fmu_path, fmu)
    tmp = client_dir / "tmp"
    tmp.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(tmp))  # the client's temporary files too
    out = client_dir / "out"
    args = ["--w-hat", "0.98e-6", "--f-n", "400", "--phi-m-deg", "-90", "--loads", "0:0.6:3",
            "--retries", "0", "--no-progress", "--no-plots", "--scheduler", address,
            "--fmu", str(fmu), "--out", str(out)]
    assert sweep.main(args) == 0
    rows = points(out)
    assert len(rows) == 3 and all(r["steady"] == "1" for r in rows)
    assert all(r["worker"].startswith("tcp://127.0.0.1:") for r in rows)
    # the same steady states as the core's solver (as in test_steady_states_match_the_core)
    ref = {sweep.key_of(c): c for c in core[0]}
    for r in rows:
        c = ref[sweep.key_of({k: float(r[k]) for k in sweep.KEY_FIELDS})]
        assert math.isclose(float(r["omega_R"]), c["omega_R"], rel_tol=1e-4, abs_tol=1e-4), (c, r)
        assert math.isclose(float(r["M_R"]), c["M_R"], rel_tol=1e-5, abs_tol=1e-6), (c, r)
