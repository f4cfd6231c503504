#!/usr/bin/env python3
"""Outputs of an FMU, bit for bit, for a fixed set of USMContact runs: the
before/after check of a refactoring that must not change results.

    .venv/bin/python pack/golden.py OLD.fmu old.txt
    .venv/bin/python pack/golden.py NEW.fmu new.txt
    cmp old.txt new.txt            # or diff, to see which records moved

Each line is one record: interface, case, step number, then every Real
output and local that both builds have (by name, sorted), as hexadecimal
floats. Cases: the ideal wave, the non-ideal wave resolved and
period-averaged, unequal amplitudes averaged, and the modal inputs; each in
Co-Simulation (30 communication steps) and in Model Exchange (50 explicit
Euler steps of 2 µs on the FMU's own derivatives, so that the importer's
solver adds nothing of its own).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fmus import FMU  # noqa: E402

CASES = {
    "ideal": dict(phi_m=-math.pi / 2, M_L=0.5),
    "nonideal": dict(phi_m=-math.pi / 3, M_L=0.5),
    "avg": dict(phi_m=-math.pi / 3, M_L=0.5, contact_mode=2),
    "avg_unequal": dict(phi_m=-1.2, w2_hat=0.6e-6, M_L=0.2, contact_mode=2),
    "modal": dict(excitation=2, w1=0.5e-6, w2=0.3e-6, w1_dot=0.1, w2_dot=-0.2, M_L=0.1),
}
# The variables a record holds: the Real outputs and locals of the contact
# as it was before the carrier phase became a state (so two builds compare).
NAMES = sorted([
    "omega_R", "w_R", "w_R_dot", "der(w_R)", "der(w_R_dot)", "der(omega_R)", "M_R", "F_Rz",
    "p_t", "F_d1", "F_d2", "p_n", "P_m", "kx_0", "kx_c", "d_sp", "w_hat", "v_h_hat", "speed_rpm",
])


def record(out, tag, inst):
    out.write(tag + " " + " ".join(float(x).hex() for x in inst.get(*NAMES)) + "\n")


def co_simulation(fmu, out, name, start):
    h = 1e-4 if name == "nonideal" else 1e-3
    with fmu.slave(instance_name="golden", tolerance=1e-4, **start) as inst:
        for k in range(30):
            inst.step(h)
            record(out, f"cs {name} {k}", inst)


def model_exchange(fmu, out, name, start):
    h = 2e-6
    with fmu.model(instance_name="golden", **start) as inst:
        x = inst.states()
        for k in range(50):
            x = x + h * inst.derivatives()
            inst.set_time(inst.t + h)
            inst.set_states(x)
            record(out, f"me {name} {k}", inst)


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 2
    fmu = FMU.open(argv[0])
    with open(argv[1], "w") as out:
        for name, start in CASES.items():
            co_simulation(fmu, out, name, start)
            model_exchange(fmu, out, name, start)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
