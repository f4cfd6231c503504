"""pack/drive: the inverter-fed drive, USMStator + USMContact, in libcosim
(from pack/osp/*/OspSystemStructure.xml, or with --ssp from the SSP archive
target/ssp/TwoFmuDrive.ssp), in FMPy (pack/fmus.py) and as the
Model Exchange reference (scipy BDF); figures and CSV into out/drive/.

  1 start-up from rest (instantaneous, carrier resolved; envelope beside it)
  2 frequency characteristic: f_s staircase down through the loaded resonance
    and back up, at two axial forces (envelope, libcosim)
  3 controlled drive, 1.2 s (envelope, libcosim): speed by V_dc with
    F_N = F_N,opt(w_hat), speed step and load step; speed by f_s
  4 envelope vs instantaneous over a common window; ME reference vs CS
  5 USMDrive (the whole motor as one FMU) right at any step: the rated
    start-up at 10 us ... 10 ms, each waveform, beside the two-FMU runs
  6 the paper's control schemes around USMDrive (drivesim/schemes.py)
Each run's energy chain is printed and written to energy.csv: the FMPy runs
from their ledger (both FMUs' integrated outputs, the port's mismatch
withheld), libcosim's from the recorded integrated outputs (the mismatch
withheld there too, through libcosim's override manipulator), the ME
reference's from its quadratures.
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import idealwave  # noqa: E402
from drivesim import control, energy, record, ssp  # noqa: E402
from drivesim.cs_fmpy import FMU, FmpyDrive  # noqa: E402
from drivesim.cs_libcosim import CosimDrive  # noqa: E402
from drivesim.me_ref import MeDrive  # noqa: E402
from drivesim.system import fmu_paths  # noqa: E402
from drivesim import plots  # noqa: E402
from drivesim import anystep, plots_usmdrive, schemes, schemes_stator  # noqa: E402
from drivesim.usmdrive import open_fmu  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "out", "drive")
SHOW = ["stator.i1", "stator.i2", "stator.i1_hat", "stator.w1", "stator.w2", "stator.w1_hat",
        "stator.w2_hat", "stator.phi_m", "contact.w_R", "contact.omega_R", "contact.M_R",
        "stator.V_dc", "stator.f_s", "contact.F_N"]
NAMES = list(dict.fromkeys(SHOW + energy.SIGNALS))
J, M_R_AX = 1e-4, 0.1  # USMContact's J and m_R start values


# where libcosim takes the system from: {} the OSP files, {"archive": path} the SSP archive (--ssp)
COSIM = {}


def write_csv(name, r, every=1):
    with open(os.path.join(OUT, name), "w", newline="") as f:
        w = csv.writer(f)
        keys = ["time"] + [k for k in r if k != "time"]
        w.writerow(keys)
        for i in range(0, len(r["time"]), every):
            w.writerow([f"{r[k][i]:.9g}" for k in keys])


ENERGY_ROWS = []


def chain(tag, r, quad=None, drive=None):
    """Prints and keeps the run's energy chain: from an FMPy run's ledger
    (drive), the ME reference's quadratures (quad) or recorded signals."""
    c = energy.cs_chain(drive, J, M_R_AX) if drive is not None else \
        energy.chain(r["time"], r, J, M_R_AX, quad)
    ENERGY_ROWS.append({"run": tag, **c})
    print(f"  energy {tag}: input {c['input']:.4g} J, residual {c['residual_rel']:+.2e} of it "
          f"(stator {c['stator_residual_rel']:+.1e}, interface {c['interface_mismatch_rel']:+.1e}, "
          f"rotor {c['rotor_residual_rel']:+.1e}; port along W_dot {c['port_envelope'] / c['input']:+.1e}, "
          f"retune {c['retune'] / c['input']:+.1e})")
    return c


# FMPy runs keep the energy ledger: both FMUs' integrated outputs, the
# port's mismatch withheld over the next step (cs_fmpy.FmpyDrive); the
# libcosim runs whose chain is reported withhold it the same way (the
# stator's force inputs overridden, cs_libcosim.CosimDrive)
LEDGER = dict(ledger=True, feedback=True)


def startup(a):
    t_end = 0.002 if a.quick else 0.01
    print(f"1 start-up from rest, {t_end * 1e3:.0f} ms, M_L = 0.5 N.m")
    with FmpyDrive("inst", 0.5e-6, order="midpoint", M_L=0.5, **LEDGER) as d:
        inst = record.run(d, t_end, NAMES, every=1, progress=True)
        chain("startup inst (FMPy midpoint, 0.5 us)", inst, drive=d)
    with FmpyDrive("env", 1e-4, order="seidel", M_L=0.5, **LEDGER) as d:
        env = record.run(d, max(t_end, 0.01), NAMES)
        chain("startup env (FMPy seidel, 0.1 ms)", env, drive=d)
    with CosimDrive("env", 1e-3, **COSIM, M_L=0.5, feedback=True) as d:
        envc = record.run(d, max(t_end, 0.01), NAMES)
    chain("startup env (libcosim, 1 ms)", envc)
    write_csv("startup_instantaneous.csv", inst, every=10)
    write_csv("startup_envelope.csv", env)
    write_csv("startup_envelope_libcosim.csv", envc)
    plots.startup(OUT, inst, env, envc)
    return inst, env


def _staircase(drive, levels, settle):
    """f_s held at each level for `settle`; per level the values at its end and
    the spread of omega_R over its last 10 ms (0 when settled)."""
    steps = [(i * settle, f) for i, f in enumerate(levels)]
    r = record.run(drive, len(levels) * settle, NAMES,
                   controller=lambda t, v: dict(f_s=control.profile(t + 1e-9, steps)))
    n, m = int(round(settle / drive.h)), int(round(0.01 / drive.h))
    idx = [(i + 1) * n - 1 for i in range(len(levels))]
    spread = np.array([np.ptp(r["contact.omega_R"][i - m:i + 1]) for i in idx])
    return r, {"f_s": levels, "spread": spread,
               **{k: r[k][idx] for k in ("contact.omega_R", "stator.w1_hat", "stator.i1_hat")}}


def freq_char(a):
    """FMPy with stator -> contact -> stator in each step (stable at 1 ms over
    the whole range), and libcosim's Jacobi coupling at 1 ms beside it, which
    does not settle on the resonance's upper flank."""
    df = 500.0 if a.quick else 250.0
    settle = 0.02 if a.quick else 0.04
    down = np.arange(48e3, 42.5e3 - 1, -df)
    levels = np.concatenate([down, down[::-1][1:]])
    direction = np.r_[np.full(len(down), -1), np.full(len(down) - 1, 1)]
    res, jac = {}, {}
    for fn in (200.0, 400.0):
        with FmpyDrive("env", 1e-3, order="seidel", M_L=0.3, F_N=fn, f_s=levels[0], **LEDGER) as d:
            r, res[fn] = _staircase(d, levels, settle)
            chain(f"frequency staircase F_N = {fn:.0f} N (FMPy seidel, 1 ms)", r, drive=d)
        write_csv(f"frequency_staircase_FN{fn:.0f}.csv", r)
        with CosimDrive("env", 1e-3, **COSIM, M_L=0.3, F_N=fn, f_s=levels[0]) as d:
            _, jac[fn] = _staircase(d, levels, settle)
        res[fn]["dir"] = jac[fn]["dir"] = direction
    print(f"2 frequency characteristic: {len(levels)} levels, {settle * 1e3:.0f} ms each, M_L = 0.3 N.m")
    for fn, v in res.items():
        up = v["f_s"] > 46e3
        i = int(np.argmax(np.where(up, v["stator.w1_hat"], 0)))
        bad = v["f_s"][jac[fn]["spread"] > 1e-3 * np.max(v["contact.omega_R"])]
        print(f"  F_N = {fn:.0f} N: loaded resonance w_hat {v['stator.w1_hat'][i] * 1e6:.2f} um at "
              f"{v['f_s'][i] / 1e3:.2f} kHz ({'down' if v['dir'][i] < 0 else 'up'}), speed {v['contact.omega_R'][i]:.2f} rad/s; "
              f"unsettled levels: FMPy {int(np.sum(v['spread'] > 1e-3 * np.max(v['contact.omega_R'])))}, "
              f"libcosim {len(bad)} ({', '.join(f'{x / 1e3:.2f}' for x in sorted(set(bad)))} kHz)")
    plots.freq_char(OUT, res, jac)
    return res


def controlled(a):
    t_end = 0.3 if a.quick else 1.2
    ts, tl = t_end / 3, 2 * t_end / 3
    motor = idealwave.Motor.from_fmu(FMU.open(fmu_paths()["contact"]))
    fpw = control.fn_opt_factor(motor)
    speed, load = [(0, 3.0), (ts, 4.5)], [(0, 0.3), (tl, 0.8)]
    runs = {}
    with CosimDrive("env", 1e-3, **COSIM, M_L=0.3, V_dc=40.0, feedback=True) as d:
        runs["V_dc"] = record.run(d, t_end, NAMES, controller=control.amplitude_drive(d.h, speed, load, fpw),
                                  progress=True)
    # on the resonance's upper flank libcosim's Jacobi coupling (inputs one
    # step late) is unstable at 0.5 ms and above, stable at 0.25 ms; the FMPy
    # loop with stator -> contact -> stator in each step is stable at 1 ms
    with CosimDrive("env", 2.5e-4, **COSIM, M_L=0.3, f_s=47.5e3, feedback=True) as d:
        # every point: the chain from the first step on (from rest, where the
        # port's mismatch is still 0), not from a later point, before which
        # a mismatch made is withheld after it
        runs["f_s"] = record.run(d, t_end, NAMES, controller=control.frequency_drive(d.h, speed, load),
                                 progress=True)
    with FmpyDrive("env", 1e-3, order="seidel", M_L=0.3, f_s=47.5e3, **LEDGER) as d:
        seidel = record.run(d, t_end, NAMES, controller=control.frequency_drive(d.h, speed, load))
        chain("controlled by f_s (FMPy seidel, 1 ms)", seidel, drive=d)
    w_fs = runs["f_s"]["contact.omega_R"][3::4]  # at the FMPy run's 1 ms points
    n = min(len(seidel["time"]), len(w_fs))
    late = seidel["time"][:n] > 0.05
    dev = np.max(abs(seidel["contact.omega_R"][:n] - w_fs[:n])[late])
    print(f"  f_s loop: libcosim (Jacobi, 0.25 ms) vs FMPy (stator -> contact -> stator, 1 ms): "
          f"max |d omega_R| {dev:.3g} rad/s after 50 ms")
    print(f"3 controlled drive, {t_end:.1f} s: speed step 3 -> 4.5 rad/s at {ts:.2f} s, load 0.3 -> 0.8 N.m at {tl:.2f} s")
    for k, r in runs.items():
        chain(f"controlled by {k} (libcosim, {'1' if k == 'V_dc' else '0.25'} ms)", r)
        # f_s: the CSV at 1 ms, the points of the FMPy run
        write_csv(f"controlled_{k}.csv", r if k == "V_dc" else {n: v[3::4] for n, v in r.items()})
        end = r["contact.omega_R"][-1]
        print(f"  by {k}: final speed {end:.3f} rad/s, V_dc {r['stator.V_dc'][-1]:.1f} V, "
              f"f_s {r['stator.f_s'][-1] / 1e3:.2f} kHz, F_N {r['contact.F_N'][-1]:.0f} N")
    plots.controlled(OUT, runs, fpw)
    return runs


def agreement(a, inst, env):
    """Envelope vs instantaneous (1 ms means of the instantaneous run against the
    envelope's 1 ms points, after the first ms), ME reference vs libcosim."""
    print("4 agreement")
    # 1 ms windows after the start-up (from 5 ms): the instantaneous run's
    # mean speed and the fundamentals of w1 and i1 (projection on the carrier
    # 2 pi f_s t over the window's 45 periods) against the envelope at the window's end
    rows = []
    te = env["time"]
    for k in range(6, int(round(inst["time"][-1] / 1e-3)) + 1):
        sel = (inst["time"] > (k - 1) * 1e-3) & (inst["time"] <= k * 1e-3)
        j = int(np.argmin(abs(te - k * 1e-3)))
        ph = np.exp(-2j * np.pi * inst["stator.f_s"][sel] * inst["time"][sel])
        rms = [abs(2 * np.mean(inst[s][sel] * ph)) for s in ("stator.w1", "stator.i1")]
        rows.append([k * 1e-3, rms[0] / env["stator.w1_hat"][j] - 1,
                     np.mean(inst["contact.omega_R"][sel]) / env["contact.omega_R"][j] - 1,
                     rms[1] / env["stator.i1_hat"][j] - 1])
    rows = np.array(rows) if rows else np.zeros((0, 4))
    for i, s in enumerate(("w_hat", "omega_R", "i_hat"), 1):
        if len(rows):
            print(f"  envelope (FMPy seidel, 0.1 ms) vs instantaneous (square wave, FMPy midpoint, 0.5 us), {s}: "
                  f"max |relative difference| {np.max(abs(rows[:, i])):.2e} over 5..{rows[-1, 0] * 1e3:.0f} ms")
    t_end = 0.01 if a.quick else 0.02
    me = MeDrive("env", M_L=0.5)
    out, quad, _ = me.run(t_end, NAMES, np.linspace(1e-3, t_end, int(round(t_end / 1e-3))), rtol=1e-8)
    me.free()
    chain("ME reference env (BDF)", out, quad)
    with CosimDrive("env", 1e-3, **COSIM, M_L=0.5) as d:
        cs = record.run(d, t_end, NAMES)
    late = out["time"] >= 5e-3 - 1e-9
    for s in ("stator.w1_hat", "contact.omega_R", "stator.i1_hat"):
        dev = np.max(abs(cs[s][late] - out[s][late])) / np.max(abs(out[s]))
        print(f"  ME reference vs libcosim (1 ms), {s}: max difference {dev:.2e} of its peak (t >= 5 ms)")
    # the Seidel run at 0.1 ms (start-up, experiment 1) at the ME's points up to its end
    k = [int(np.argmin(abs(env["time"] - t))) for t in out["time"]]
    both = late & (out["time"] <= env["time"][-1] + 1e-9)
    for s in ("stator.w1_hat", "contact.omega_R", "stator.i1_hat"):
        dev = np.max(abs(env[s][k][both] - out[s][both])) / np.max(abs(out[s]))
        print(f"  ME reference vs FMPy Seidel (0.1 ms), {s}: max difference {dev:.2e} of its peak "
              f"(5..{env['time'][-1] * 1e3:.0f} ms)")
    return rows


def any_step(a):
    """USMDrive at every step and the two-FMU runs against the ME reference."""
    print("5 USMDrive right at any step: rated start-up, 20 ms, envelope, tolerance 1e-6 "
          "(worst of omega_R, w1_hat, i1_hat, of each peak)")
    runs, ref, rows = anystep.measure()
    for label, w, late in rows:
        print(f"  {label:38s} vs the ME composition: {w:.2e} at every 1 ms point, {late:.2e} from 5 ms")
    for wf, name in anystep.WAVEFORMS.items():
        print(f"  USMDrive {name}: the four steps agree at 0, 10, 20 ms within "
              f"{anystep.spread(runs, wf):.2e} of each peak")
    pts = np.linspace(0.0, anystep.T_END, 21)
    table = {"time": pts, **{f"ME.{n}": v for n, v in anystep.at(ref, pts).items()}}
    for label in plots_usmdrive.STYLE:
        r = runs[label]
        for n in anystep.PEAKS:
            table[f"{label}.{n}"] = np.interp(pts, r["time"], r[n], left=np.nan)
    write_csv("usmdrive_any_step.csv", table)
    plots_usmdrive.any_step(OUT, runs, ref, rows)


def _report_steps(tag, r, name, steps):
    for s_ in schemes.step_response(r["time"], r[name], steps):
        rise = "not reached" if s_["rise"] is None else f"{s_['rise'] * 1e3:.0f} ms"
        print(f"  {tag}: step to {s_['ref']:g} at {s_['t0'] * 1e3:.0f} ms: rise (to 10 %) {rise}, "
              f"overshoot {s_['overshoot']:.2%}, zero crossings of the error after the rise "
              f"{s_['crossings']}, error at the window's end {s_['settled']:.1e}")


def control_schemes(a):
    """Schemes 1, 2, 5 around USMDrive (docs/drive.md, "USMDrive right at any
    step, and the paper's control schemes"), 1 ms samples."""
    print("6 control schemes around USMDrive (sampled at 1 ms)")
    for k, (run, steps, act, title) in {
        1: (schemes.speed_by_vdc, schemes.VDC_SPEED, "V_dc", "Scheme 1: speed by V_dc (PI, 1 ms samples)"),
        2: (schemes.speed_by_fs, schemes.FS_SPEED, "f_s",
            "Scheme 2: speed by f_s on the upper flank (PI, negative gains, 1 ms samples)"),
    }.items():
        one, ten = run(progress=True), run(substeps=10, progress=True)
        _report_steps(f"scheme {k}", one, "omega_R", steps)
        print(f"  scheme {k}: ten 0.1 ms doSteps per sample vs one 1 ms doStep: max |d omega_R| "
              f"{schemes.deviation(ten, one):.1e} of its peak, |d {act}| {schemes.deviation(ten, one, act):.1e}")
        write_csv(f"scheme{k}_speed_by_{act}.csv", one)
        plots_usmdrive.speed(OUT, f"scheme{k}_speed_by_{act}.png", title,
                             {"1 ms doStep": one, "10 x 0.1 ms doSteps": ten}, steps, act)
    pos = schemes.position(progress=True)
    _report_steps("scheme 5", pos, "phi_R", schemes.POS_STEPS[1:])
    write_csv("scheme5_position.csv", pos)
    plots_usmdrive.position(OUT, pos, schemes.POS_STEPS,
                            f"Scheme 5: position by φ_R (P {schemes.POS_KPOS:g}/s around the speed PI, "
                            f"signed drive), M_L {schemes.POS_LOAD} N·m")
    fmu = open_fmu()
    for k, scheme in ((3, frequency_tracking), (4, unsymmetric_stator)):
        why = schemes_stator.needs(fmu, k)
        if why:
            print(f"  {why}: skipped")
        else:
            scheme(fmu)


def frequency_tracking(fmu):
    """Scheme 3: the stiffness drift and the load step, f_s fixed and tracking."""
    if schemes_stator.drift_is_ignored(fmu):
        print("  scheme 3: WARNING: this USMDrive ignores a k_drift step once steady "
              "(its steady hold): the drift below does not reach the stator")
    fixed = schemes_stator.tracking(fmu, closed=False, progress=True)
    track = schemes_stator.tracking(fmu, progress=True)
    lost = schemes_stator.lost_operating_point(fixed, track)
    phi = np.degrees(track["phi_i1"])
    print(f"  scheme 3: {track['signal']} held at {track['target']:.2f} (measured slope "
          f"{track['slope'] * 1e3:.2f} per kHz); after the +3 % drift omega_R moved by "
          f"{lost[0]:.1%} at fixed f_s, {lost[1]:.1%} tracking; f_s {track['f_s'][-1] / 1e3:.3f} kHz at "
          f"the end; final speed fixed {fixed['omega_R'][-1]:.2f}, tracking {track['omega_R'][-1]:.2f} rad/s; "
          f"phi_i1 (not held) {phi.min():.2f} .. {phi.max():.2f} deg while tracking")
    for tag, r in (("fixed", fixed), ("tracking", track)):
        write_csv(f"scheme3_frequency_tracking_{tag}.csv", {n: v for n, v in r.items()
                                                            if isinstance(v, np.ndarray)})
    plots_usmdrive.tracking(OUT, fixed, track)


def unsymmetric_stator(fmu):
    """Scheme 4: modes 0, 1, 3 % apart, and 3 % with the wave-symmetry control."""
    runs = {f"modes {s * 100:g} % apart": schemes_stator.unsymmetric(fmu, s, progress=True)
            for s in schemes_stator.SPLITS}
    runs["3 % apart, wave-symmetry control"] = schemes_stator.unsymmetric(fmu, 0.03, control=True,
                                                                          progress=True)
    for label, r in runs.items():
        s = schemes_stator.summary(r)
        print(f"  scheme 4, {label}: w2_hat/w1_hat {s['ratio']:.3f}, phi_m {s['phi_m']:.1f} deg, "
              f"omega_R {s['omega_R']:.3f} rad/s, P_in {s['P_in']:.2f} W, losses {s['losses']:.2f} W, "
              f"P_load/P_in {s['efficiency']:.3f}")
        write_csv(f"scheme4_{label.replace(' ', '_').replace(',', '').replace('%', 'pc')}.csv", r)
    plots_usmdrive.unsymmetric(OUT, runs)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="short runs (smoke test)")
    p.add_argument("--only", default="123456", help="experiments to run, e.g. 13")
    p.add_argument("--ssp", action="store_true",
                   help=f"libcosim runs from the SSP archive {ssp.ARCHIVE} (pack/build writes it) "
                        "instead of the OSP files: the same system, bit-identical results")
    a = p.parse_args(argv)
    if a.ssp:
        if not ssp.ARCHIVE.is_file():
            sys.exit(f"pack/drive: {ssp.ARCHIVE} is missing: run pack/build")
        COSIM["archive"] = ssp.ARCHIVE
        print(f"libcosim from {ssp.ARCHIVE}")
    os.makedirs(OUT, exist_ok=True)
    inst = env = None
    if "1" in a.only or "4" in a.only:
        inst, env = startup(a)
    if "2" in a.only:
        freq_char(a)
    if "3" in a.only:
        controlled(a)
    if "4" in a.only:
        agreement(a, inst, env)
    if "5" in a.only:
        any_step(a)
    if "6" in a.only:
        control_schemes(a)
    if not ENERGY_ROWS:  # experiments 5 and 6 alone keep no two-FMU energy chain
        print(f"figures and CSV in {OUT}")
        return
    plots.energy(OUT, ENERGY_ROWS)
    with open(os.path.join(OUT, "energy.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(ENERGY_ROWS[0]))
        w.writeheader()
        w.writerows(ENERGY_ROWS)
    print(f"figures and CSV in {OUT}")


if __name__ == "__main__":
    main()
