"""pack/bench --against REV: the binaries of revision REV against this tree's,
the same Co-Simulation cases through the C API, interleaved in one run.

1. builds this tree's cdylibs and the generic driver (cargo build --release
   -p <crate>... --example cs_driver), and REV's cdylibs in a temporary git
   worktree (/tmp/perf-old-<rev>, its own target directory, under nice);
   each binary is copied beside its own modelDescription.xml into a temporary
   folder laid out as an extracted FMU, and the worktree and its target
   directory are removed (unless --keep-build, which reuses them next time);
   a model that REV does not have is skipped with a message;
2. wall clock: N rounds, each running every case of pack/capi.py once on the
   old binary and then once on the new one (a driver process each, old, new,
   old, new ...); a process repeats its case so that it runs >= 0.1 s;
   prints and writes (out/against.csv) the medians over the rounds and the
   ratio new/old of the medians per case, with the median and the quartiles
   of the per-round ratios (the machine is shared: read them as the noise);
3. instructions: each case once per binary under valgrind --tool=callgrind,
   counting the driver's timed loop alone (--toggle-collect='*timed_loop*'),
   deterministic where the wall clock is not (skipped when valgrind is
   missing, or with --no-callgrind); the slow cases over a shorter run
   (pack/capi.py's callgrind_stop), the same for both binaries;
4. checks that the outputs read at the end (pack/capi.py's reads) are equal
   bit for bit on both binaries (column `same`), since the two are meant to
   behave alike.
"""
import csv
import importlib.machinery
import importlib.util
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "pack"))
import capi  # noqa: E402
from fmus import FMU  # noqa: E402


def _pack_build():
    """pack/build as a module (its MODELS and fmi_platform: one list of the models)."""
    loader = importlib.machinery.SourceFileLoader("pack_build", os.path.join(ROOT, "pack", "build"))
    spec = importlib.util.spec_from_loader("pack_build", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def sh(cmd, cwd=ROOT, env=None, **kw):
    print("+ " + " ".join(cmd), file=sys.stderr, flush=True)
    return subprocess.run(cmd, cwd=cwd, check=True, env=env, **kw)


def layout(dest, model, xml, lib):
    """dest/model laid out as an extracted FMU: modelDescription.xml and
    binaries/<platform>/<model>.<ext> (copies, so that later builds of the
    target directories do not change what is timed)."""
    build = _pack_build()
    plat, _, ext = build.fmi_platform("x")
    folder = os.path.join(dest, model)
    os.makedirs(os.path.join(folder, "binaries", plat))
    shutil.copyfile(xml, os.path.join(folder, "modelDescription.xml"))
    so = os.path.join(folder, "binaries", plat, model + ext)
    shutil.copyfile(lib, so)
    return dict(fmu=FMU.unzipped(folder), lib=so)


def build_new(dest, env):
    """This tree's cdylibs and the driver; {model: layout}."""
    build = _pack_build()
    crates = [c for _, _, c in build.MODELS]
    # two calls: with --example, cargo builds the example alone (the
    # cdylibs it links are not copied to target/release)
    sh(["cargo", "build", "--release"] + [x for c in crates for x in ("-p", c)], env=env)
    sh(["cargo", "build", "--release", "--example", "cs_driver"], env=env)
    tdir = build.target_dir()
    out = {}
    for model, folder, crate in build.MODELS:
        lib = os.path.join(tdir, "release", build.fmi_platform(crate)[1])
        out[model] = layout(os.path.join(dest, "new"), model,
                            os.path.join(ROOT, folder, "modelDescription.xml"), lib)
    return out


def build_old(rev, dest, env, keep):
    """REV's cdylibs, built in a temporary worktree; {model: layout} of the
    models REV has (a message for each it has not)."""
    build = _pack_build()
    sha = sh(["git", "rev-parse", "--short", rev + "^{commit}"], capture_output=True,
             text=True).stdout.strip()
    tree, tdir = f"/tmp/perf-old-{sha}", f"/tmp/perf-old-{sha}-target"
    if not os.path.isdir(tree):
        sh(["git", "worktree", "add", "--detach", tree, sha])
    try:
        have = [(m, f, c) for m, f, c in build.MODELS
                if os.path.isfile(os.path.join(tree, f, "modelDescription.xml"))]
        for model, _, _ in build.MODELS:
            if model not in [m for m, _, _ in have]:
                print(f"pack/bench --against: {model} skipped: {rev} ({sha}) has no {model}",
                      file=sys.stderr)
        sh(["nice", "cargo", "build", "--release"] + [x for _, _, c in have for x in ("-p", c)],
           cwd=tree, env=dict(env, CARGO_TARGET_DIR=tdir))
        return {model: layout(os.path.join(dest, "old"), model,
                              os.path.join(tree, folder, "modelDescription.xml"),
                              os.path.join(tdir, "release", build.fmi_platform(crate)[1]))
                for model, folder, crate in have}, sha
    finally:
        if not keep:
            sh(["git", "worktree", "remove", "--force", tree])
            shutil.rmtree(tdir, ignore_errors=True)


def cases(old, new):
    """(model, key, Case) of every case both binaries can run (a message for the rest)."""
    out = []
    for model, model_cases in capi.CASES.items():
        if model not in old or model not in new:
            continue
        for key, case in model_cases.items():
            try:
                for side in (old, new):
                    capi.driver_args(side[model]["fmu"], case)
            except KeyError as e:
                print(f"pack/bench --against: {model} {key} skipped: {e}", file=sys.stderr)
                continue
            out.append((model, key, case))
    return out


def wall_rounds(todo, old, new, rounds):
    """Medians over `rounds` interleaved rounds: {(model, key): result}."""
    walls = {(m, k): ([], []) for m, k, _ in todo}
    reads = {}
    inner = {}
    for r in range(rounds):
        for model, key, case in todo:
            for side, w in zip((old, new), walls[model, key]):
                x = side[model]
                res = capi.run(x["lib"], x["fmu"], case, inner.get((model, key), 1),
                               verbose=False)
                if (model, key) not in inner:  # the first run sets the repeats per process
                    inner[model, key] = max(1, min(20, round(0.1 / max(res["median"], 1e-6))))
                w.append(res["median"])
                reads.setdefault((model, key), [None, None])[side is new] = res["reads"]
        print(f"pack/bench --against: round {r + 1} of {rounds} done", file=sys.stderr, flush=True)
    out = {}
    for mk, (w_old, w_new) in walls.items():
        ratios = sorted(n / o for o, n in zip(w_old, w_new))
        q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else [ratios[0]] * 3
        out[mk] = dict(old=statistics.median(w_old), new=statistics.median(w_new),
                       ratio=statistics.median(w_new) / statistics.median(w_old),
                       paired=statistics.median(ratios), q1=q[0], q3=q[2], per_process=inner[mk],
                       same=reads[mk][0] == reads[mk][1], reads=reads[mk])
    return out


def instructions(side, case, tmp):
    """Instructions of the driver's timed loop under callgrind (one run)."""
    out_file = os.path.join(tmp, "callgrind.out")
    capi.run(side["lib"], side["fmu"], case, 1, stop=case.callgrind_stop, verbose=False,
             prefix=["valgrind", "--tool=callgrind", "--toggle-collect=*timed_loop*",
                     f"--callgrind-out-file={out_file}"])
    with open(out_file) as f:
        for line in f:
            if line.startswith("totals:") or line.startswith("summary:"):
                count = int(line.split()[1])
    os.remove(out_file)
    return count


def main(rev, rounds=11, callgrind=True, keep=False, out=None):
    t_start = time.time()
    head = head_rev()  # what is built now (the tree may move while the rounds run)
    env = dict(os.environ, CARGO_INCREMENTAL="0")
    with tempfile.TemporaryDirectory(prefix="usm-against-") as tmp:
        new = build_new(tmp, env)
        old, sha = build_old(rev, tmp, env, keep)
        todo = cases(old, new)
        results = wall_rounds(todo, old, new, rounds)
        if callgrind and shutil.which("valgrind"):
            for model, key, case in todo:
                r = results[model, key]
                r["ir_old"], r["ir_new"] = (instructions(s[model], case, tmp) for s in (old, new))
                print(f"pack/bench --against: callgrind {model} {key}: {r['ir_old']} -> "
                      f"{r['ir_new']}", file=sys.stderr, flush=True)
        elif callgrind:
            print("pack/bench --against: no valgrind: instruction counts skipped", file=sys.stderr)
    report(todo, results, (rev, sha, head), rounds,
           out or os.path.join(ROOT, "out", "against.csv"), time.time() - t_start)


def report(todo, results, revs, rounds, out, elapsed):
    rev, sha, head = revs
    rows = []
    for model, key, case in todo:
        r = results[model, key]
        stop_cg = case.callgrind_stop or case.stop
        ir = (f"{r['ir_old'] / 1e6:.1f} -> {r['ir_new'] / 1e6:.1f} M "
              f"({r['ir_new'] / r['ir_old']:.4f}, {stop_cg:g} s)") if "ir_old" in r else ""
        rows.append(dict(model=model, case=key, what=case.what, simulated_s=case.stop,
                         step_s=case.step, per_process=r["per_process"],
                         old_median_s=f"{r['old']:.6g}", new_median_s=f"{r['new']:.6g}",
                         ratio=f"{r['ratio']:.3f}", paired=f"{r['paired']:.3f}",
                         ratio_q1=f"{r['q1']:.3f}",
                         ratio_q3=f"{r['q3']:.3f}", ir_old=r.get("ir_old", ""),
                         ir_new=r.get("ir_new", ""),
                         ir_ratio=f"{r['ir_new'] / r['ir_old']:.4f}" if "ir_old" in r else "",
                         callgrind_s=stop_cg if "ir_old" in r else "",
                         same="yes" if r["same"] else "NO", ir=ir))
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fields = [k for k in rows[0] if k != "ir"] if rows else []
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    print(f"\nold = {rev} ({sha}), new = this tree ({head}); {rounds} interleaved rounds, "
          f"medians of the wall time of the timed loop; {os.cpu_count()} cores, load "
          f"{os.getloadavg()[0]:.1f}")
    print("new/old: the ratio of the medians; paired: the median of the rounds' ratios "
          "(q1-q3 their quartiles)")
    print(f"{'model':10s} {'case':22s} {'old s':>10s} {'new s':>10s} {'new/old':>7s} "
          f"{'paired':>6s} {'q1-q3':>11s} {'same':4s}  instructions old -> new (ratio, simulated)")
    for r in rows:
        print(f"{r['model']:10s} {r['case']:22s} {r['old_median_s']:>10s} {r['new_median_s']:>10s} "
              f"{r['ratio']:>7s} {r['paired']:>6s} {r['ratio_q1'] + '-' + r['ratio_q3']:>11s} "
              f"{r['same']:4s}  {r['ir']}")
    print(f"\nwritten: {os.path.relpath(out, ROOT)}; the command took {elapsed / 60:.1f} min")


def head_rev():
    """HEAD's short hash, "+" when the tree has changes not committed."""
    def git(*args):
        return subprocess.run(["git", *args], cwd=ROOT, check=True, capture_output=True,
                              text=True).stdout.strip()
    try:
        dirty = git("status", "--porcelain", "--untracked-files=no")
        return git("rev-parse", "--short", "HEAD") + ("+" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "?"
