"""The drive as a system: which FMU is which, their start values and the
connections of each formulation (the same lists the OSP files hold).

Formulation "inst": USMStator formulation = 1 (carrier resolved) with
USMContact excitation = 2 (modal inputs); "env": USMStator formulation = 2
(envelope) with USMContact contact_mode = 2 (period-averaged), coupled
through the amplitudes and the fundamental coefficients of the modal forces.
f_s is an input of both FMUs: the master sets the same value on both.
"""
import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
OSP_DIR = ROOT / "pack" / "osp"

# phase_shift = -90 deg gives phi_m near -90 deg near resonance: the rotor
# turns positive and a braking load is M_L > 0 (README, sign conventions).
PHASE_SHIFT = -math.pi / 2

LINKS = {
    "inst": [(f"stator.{v}", f"contact.{v}") for v in ("w1", "w2", "w1_dot", "w2_dot")]
    + [(f"contact.{v}", f"stator.{v}") for v in ("F_d1", "F_d2")],
    "env": [(f"stator.{v}", f"contact.{v}") for v in ("w1_hat", "w2_hat", "phi_m")]
    + [(f"contact.{v}", f"stator.{v}") for v in ("F_d1_sin", "F_d1_cos", "F_d2_sin", "F_d2_cos")],
}

# the master's inputs: where each command goes (f_s to both FMUs)
COMMANDS = {"V_dc": ["stator.V_dc"], "f_s": ["stator.f_s", "contact.f_s"],
            "phase_shift": ["stator.phase_shift"], "F_N": ["contact.F_N"], "M_L": ["contact.M_L"]}


def start_values(form, waveform=1):
    """{"stator": {...}, "contact": {...}} start values for formulation form."""
    if form == "inst":
        return {"stator": dict(formulation=1, waveform=waveform, phase_shift=PHASE_SHIFT),
                "contact": dict(excitation=2, contact_mode=1)}
    if form == "env":
        return {"stator": dict(formulation=2, phase_shift=PHASE_SHIFT),
                "contact": dict(excitation=1, contact_mode=2)}
    raise ValueError(f"formulation {form!r}: 'inst' or 'env'")


def fmu_paths():
    return {"stator": FMU_DIR / "USMStator.fmu", "contact": FMU_DIR / "USMContact.fmu"}


def osp_file(form):
    return OSP_DIR / form / "OspSystemStructure.xml"


def split(full):
    """'stator.w1' -> ('stator', 'w1')."""
    inst, var = full.split(".", 1)
    return inst, var
