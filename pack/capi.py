"""The Co-Simulation cases timed through the C API, and the one function that
runs them with the generic driver (examples/cs_driver.rs).

A case names its variables; run() resolves the names to value references and
types from the FMU's own modelDescription.xml, so one case runs on any build
of the model, also one from another revision whose value references differ
(pack/bench --against REV). Used by pack/bench (USMContact's cs_capi_* rows)
and pack/against.py (old against new binaries, all three models).
"""
import math
import os
import subprocess
import sys
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DRIVER = os.path.join(ROOT, "target", "release", "examples", "cs_driver")
DEG = math.pi / 180.0

# The linear stand-in for USMContact on USMStator's modal ports (as
# stator/examples/rtf.rs): contact stiffness k_c and damping d_c at the rated
# point, and the carrier's angular frequency for the envelope's cosine part.
K_C = 2.61e8
D_C = 100.9
OMEGA_CARRIER = 2.0 * math.pi * 45e3


@dataclass
class Case:
    """One timed Co-Simulation run from rest: `values` set by name before
    fmi2SetupExperiment (typed by the model description), `feeds` closed
    before every step (input = offset + sum of gain * output), `stop`
    simulated seconds at communication steps `step`; tol "default" is the
    DefaultExperiment's (what fmpy passes), None the FMU's own default;
    `reads` are read at the end (old and new must agree); `callgrind_stop`
    the shorter run counted under callgrind where the full one takes long."""
    what: str
    values: dict
    stop: float = 1.0
    step: float = 1e-3
    tol: object = None
    feeds: list = field(default_factory=list)
    reads: tuple = ()
    callgrind_stop: float = None


def _contact(what, phi_m_deg, contact_mode, energies=True):
    values = dict(F_N=400.0, M_L=0.5, phi_m=phi_m_deg * DEG, contact_mode=contact_mode)
    if not energies:  # set only when false: builds before the parameter run the other cases
        values["integrate_energies"] = False
    slow = contact_mode == 1 and phi_m_deg != -90.0
    return Case(what, values, tol="default", reads=("omega_R", "M_R"),
                callgrind_stop=0.25 if slow else None)


def _stator(what, formulation, waveform, step, stop, fed_back=True):
    if formulation == 1:
        feeds = [(f"F_d{m}", 0.0, [(-K_C, f"w{m}"), (-D_C, f"w{m}_dot")]) for m in (1, 2)]
    else:
        feeds = [(f"F_d{m}_sin", 0.0, [(-K_C, f"w{m}_hat")]) for m in (1, 2)]
        feeds += [(f"F_d{m}_cos", 0.0, [(-D_C * OMEGA_CARRIER, f"w{m}_hat")]) for m in (1, 2)]
    return Case(what, dict(formulation=formulation, waveform=waveform), stop=stop, step=step,
                feeds=feeds if fed_back else [], reads=("w1", "w2", "E"))


def _drive(what, formulation, step, stop):
    # A controller's traffic every step, as drive/examples/drive_rtf.rs: omega_R read, V_dc set.
    return Case(what, dict(formulation=formulation, phase_shift=-math.pi / 2, M_L=0.5),
                stop=stop, step=step, feeds=[("V_dc", 65.3, [(1e-9, "omega_R")])],
                reads=("omega_R", "M_R"))


# model -> case -> Case. USMContact's are pack/bench's cs_capi_* rows; USMStator's
# and USMDrive's those of their rtf examples, through the C API.
CASES = {
    "USMContact": {
        "ideal": _contact("ideal wave, phi_m = -90 deg", -90.0, 1),
        "nonideal": _contact("non-ideal wave, phi_m = -60 deg, instantaneous", -60.0, 1),
        "averaged": _contact("non-ideal wave, phi_m = -60 deg, period-averaged", -60.0, 2),
        "nonideal_noenergy": _contact("non-ideal wave, phi_m = -60 deg, instantaneous, "
                                      "integrate_energies = false", -60.0, 1, energies=False),
    },
    "USMStator": {
        "inst_square_2us": _stator("instantaneous, square wave, 2 us, contact fed back",
                                   1, 1, 2e-6, 0.02),
        # At 5 us the contact's stiffness fed back one step late makes the loop
        # unstable (F_d runs past its +-1e6 N range within 20 ms): no contact there.
        "inst_square_5us": _stator("instantaneous, square wave, 5 us, no contact",
                                   1, 1, 5e-6, 0.02, fed_back=False),
        "inst_fundamental_2us": _stator("instantaneous, fundamental, 2 us, contact fed back",
                                        1, 2, 2e-6, 0.02),
        "inst_fundamental_5us": _stator("instantaneous, fundamental, 5 us, no contact",
                                        1, 2, 5e-6, 0.02, fed_back=False),
        "env_0.1ms": _stator("envelope, 0.1 ms, contact fed back", 2, 1, 1e-4, 1.0),
        "env_0.1ms_free": _stator("envelope, 0.1 ms, no contact", 2, 1, 1e-4, 1.0,
                                  fed_back=False),
        "env_1ms": _stator("envelope, 1 ms, contact fed back", 2, 1, 1e-3, 5.0),
    },
    "USMDrive": {
        "env_1ms": _drive("envelope, 1 ms, V_dc set every step", 2, 1e-3, 1.0),
        "inst_0.1ms": _drive("formulation 1 (instantaneous), 0.1 ms, V_dc set every step",
                             1, 1e-4, 1e-3),
    },
}


def driver_args(fmu, case):
    """The driver's arguments for `case` on `fmu` (a pack/fmus.FMU); KeyError
    naming the variable when the model has no variable of that name."""
    args = ["--guid", fmu.md.guid]
    for name, value in case.values.items():
        kind = fmu.variable(name).type
        flag = {"Real": "--real", "Integer": "--integer", "Enumeration": "--integer",
                "Boolean": "--boolean"}[kind]
        value = int(value) if kind != "Real" else float(value)
        args += [flag, f"{fmu.vr[name]}={value!r}"]
    for target, offset, terms in case.feeds:
        numbers = [fmu.variable(target).valueReference, offset]
        for gain, source in terms:
            numbers += [gain, fmu.variable(source).valueReference]
        args += ["--feed", ",".join(repr(x) for x in numbers)]
    if case.reads:
        args += ["--read", ",".join(str(fmu.variable(n).valueReference) for n in case.reads)]
    tol = case.tol
    if tol == "default":
        de = fmu.md.defaultExperiment
        tol = float(de.tolerance) if de is not None and de.tolerance is not None else None
    if tol is not None:
        args += ["--tol", repr(tol)]
    return args


def run(lib, fmu, case, repeats, stop=None, prefix=(), driver=DRIVER, verbose=True):
    """One driver process: `repeats` timed runs of `case` on the binary `lib`
    (stop: the case's unless given; prefix: a command the driver runs under,
    e.g. valgrind). Returns dict(median, min, max, n, stop, reads={name: value})."""
    stop = case.stop if stop is None else stop
    cmd = list(prefix) + [driver, "--lib", lib, "--repeats", str(repeats), "--stop", repr(stop),
                          "--step", repr(case.step)] + driver_args(fmu, case)
    if verbose:
        print("+ " + " ".join(cmd), file=sys.stderr, flush=True)
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True)
    lines = out.stdout.strip().splitlines()
    row = dict(zip(lines[0].split(","), lines[1].split(",")))
    reads = {name: float(row[f"vr{fmu.vr[name]}"]) for name in case.reads}
    return dict(median=float(row["median_s"]), min=float(row["min_s"]), max=float(row["max_s"]),
                n=int(row["repeats"]), stop=stop, reads=reads)
