"""Generate the FMU's documentation/index.html from modelDescription.xml.

The variable tables (names, causality, units, start values, descriptions) are
read from modelDescription.xml, the single source of truth, so the page cannot
drift from the FMU.  The prose around them (what the model is, the sign
conventions, where the parameters come from) lives here.

Used by pack/build; can also be run by hand:

    python3 pack/doc/gendoc.py modelDescription.xml out.html
"""
import html
import sys
import xml.etree.ElementTree as ET

# Where each parameter (and the F_N start value) comes from.
SOURCES = {
    "n": "Table I",
    "a": "Table I",
    "cN_k": "Table I (c_N/k = 8950 N/mm)",
    "R_w": "Table I",
    "mu": "Table I",
    "F_N": "Table I (400 N, start value of the input)",
    "w1_hat": "paper text: rated amplitude 0.98 µm",
    "w2_hat": "paper text: rated amplitude 0.98 µm",
    "f_s": "assumed: inferred from the paper's P_m,max ≈ 3.2 W (Fig. 4); not in Table I",
    "m_R": "assumed: aluminium rotor ring at R_w = 44 mm; not in the paper",
    "d_Z": "assumed: about 15 % of critical damping of the axial contact mode; not in the paper",
    "J": "assumed: the rotor ring alone (add the load's inertia); not in the paper",
    "v_lock": "assumed: self-locking treatment of a still stator; not in the paper",
    "excitation": "model option",
    "contact_mode": "model option",
    "contact_law": "model option (beyond the paper: 2 = tangentially compliant layer, docs/contact-model.md section 11)",
    "cT_k": "assumed: 0.3 c_N/k, a thin isotropic layer with Poisson ratio 0.3; not in the paper (its layer is rigid tangentially)",
    "equilibrium_start": "model option",
}

STYLE = """
body { font-family: sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em 0; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; vertical-align: top; text-align: left; }
th { background: #eee; }
code { background: #f4f4f4; padding: 0 0.2em; }
td.num { text-align: right; white-space: nowrap; }
"""


def _esc(s):
    return html.escape(str(s)) if s is not None else ""


def read_variables(md_path):
    root = ET.parse(md_path).getroot()
    units = {}
    for u in root.iter("Unit"):
        units[u.get("name")] = [d.get("name") for d in u.findall("DisplayUnit")]
    enums = {}
    for st in root.iter("SimpleType"):
        en = st.find("Enumeration")
        if en is not None:
            enums[st.get("name")] = [(it.get("value"), it.get("name"), it.get("description", ""))
                                     for it in en.findall("Item")]
    variables = []
    for sv in root.find("ModelVariables").findall("ScalarVariable"):
        typ = list(sv)[0]
        variables.append({
            "name": sv.get("name"),
            "vr": sv.get("valueReference"),
            "causality": sv.get("causality", "local"),
            "variability": sv.get("variability", "continuous"),
            "initial": sv.get("initial", ""),
            "description": sv.get("description", ""),
            "type": typ.tag,
            "unit": typ.get("unit", ""),
            "displayUnit": typ.get("displayUnit", ""),
            "start": typ.get("start", ""),
            "declaredType": typ.get("declaredType", ""),
            "derivative": typ.get("derivative"),
        })
    return root, variables, units, enums


def _table(rows, with_source=False):
    head = ["name", "type", "unit", "display unit", "start", "description"]
    if with_source:
        head.append("source")
    out = ["<table><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for v in rows:
        typ = v["declaredType"] or v["type"]
        cells = [f"<code>{_esc(v['name'])}</code>", _esc(typ), _esc(v["unit"]), _esc(v["displayUnit"]),
                 f"<span>{_esc(v['start'])}</span>", _esc(v["description"])]
        if with_source:
            src = SOURCES.get(v["name"])
            if src is None:
                d = v["description"]
                src = "Table I" if "Table I" in d and "not in Table I" not in d else (
                    "assumed" if "assumed" in d else "")
            cells.append(_esc(src))
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def generate_stator(root, variables):
    """USMStator's page: the prose here, the tables from modelDescription.xml."""
    by = lambda pred: [v for v in variables if pred(v)]
    params = by(lambda v: v["causality"] == "parameter")
    inputs = by(lambda v: v["causality"] == "input")
    outputs = by(lambda v: v["causality"] == "output")
    states = by(lambda v: v["causality"] == "local" and v["initial"] == "exact")
    ders = by(lambda v: v["name"].startswith("der("))
    other = by(lambda v: v["causality"] == "local" and v not in states and v not in ders)
    de = root.find("DefaultExperiment")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>USMStator {_esc(root.get('version'))} — stator and inverter of travelling-wave ultrasonic motors</title>
<style>{STYLE}</style></head><body>
<h1>USMStator {_esc(root.get('version'))}</h1>
<p>{_esc(root.get('description'))}</p>
<p>FMI {_esc(root.get('fmiVersion'))}, Model Exchange and Co-Simulation in one archive;
GUID <code>{_esc(root.get('guid'))}</code>. Default experiment: {_esc(de.get('startTime'))} s to
{_esc(de.get('stopTime'))} s, tolerance {_esc(de.get('tolerance'))}, step {_esc(de.get('stepSize'))} s.</p>

<h2>What the model is</h2>
<p>Two orthogonal bending modes of the stator ring, each a modal oscillator
m ẅ + d ẇ + k w = α u + F_d driven by its phase's ceramic (clamped capacitance C_p, dielectric
loss R_s, force factor α), each ceramic fed by a half bridge through a series coil L, R_L.
Phase 2's carrier leads phase 1's by the phase shift Δ. It gives USMContact its modal motion and takes
back the contact's modal forces.</p>
<ul>
<li><code>formulation = 1</code> (instantaneous): every carrier period resolved; couple to USMContact with
<code>excitation = 2</code>: w1, w2, w1_dot, w2_dot → USMContact, its F_d1, F_d2 → F_d1, F_d2.</li>
<li><code>formulation = 2</code> (envelope): phasors relative to the carrier phase θ, no carrier in the states;
couple to USMContact's period-averaged mode (<code>contact_mode = 2</code>): w1_hat, w2_hat, phi_m → USMContact,
its fundamental coefficients → F_d1_sin, F_d1_cos, F_d2_sin, F_d2_cos; keep the two f_s equal.</li>
<li>The state vector is the union of both formulations' states: the one not selected keeps its
start values, with zero derivatives.</li>
<li>Co-Simulation integrates exactly (matrix exponentials, inputs held over the step). Model Exchange
with the square wave announces every switching instant as a time event.</li>
</ul>

<h2>Parameters</h2>
<p>All assumed (the paper gives none); derived from a stated ring and inverter design in docs/stator.md.</p>
{_table(params)}
<h2>Inputs</h2>
{_table(inputs)}
<h2>Outputs</h2>
{_table(outputs)}
<h2>States</h2>
{_table(states)}
<h2>Derivatives</h2>
{_table(ders)}
<h2>Calculated diagnostics (local variables)</h2>
{_table(other)}
</body></html>
"""


def generate(md_path):
    root, variables, units, enums = read_variables(md_path)
    if root.get("modelName") == "USMStator":
        return generate_stator(root, variables)
    by = lambda pred: [v for v in variables if pred(v)]
    params = by(lambda v: v["causality"] == "parameter")
    inputs = by(lambda v: v["causality"] == "input")
    outputs = by(lambda v: v["causality"] == "output")
    states = by(lambda v: v["causality"] == "local" and (v["name"] in ("w_R", "w_R_dot")
                                                         or v["name"].startswith("der(")))
    other = by(lambda v: v["causality"] == "local" and v not in states)
    de = root.find("DefaultExperiment")
    enum_html = []
    for name, items in enums.items():
        enum_html.append(f"<p><b>{_esc(name)}</b>: " + "; ".join(
            f"{_esc(val)} = <code>{_esc(nm)}</code> ({_esc(desc)})" for val, nm, desc in items) + "</p>")

    body = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>USMContact {_esc(root.get('version'))} — stator/rotor contact of travelling-wave ultrasonic motors</title>
<style>{STYLE}</style></head><body>
<h1>USMContact {_esc(root.get('version'))}</h1>
<p>{_esc(root.get('description'))}</p>
<p>FMI {_esc(root.get('fmiVersion'))}, Model Exchange and Co-Simulation in one archive;
GUID <code>{_esc(root.get('guid'))}</code>; generated by {_esc(root.get('generationTool'))}.
Default experiment: {_esc(de.get('startTime') if de is not None else '')} s to
{_esc(de.get('stopTime') if de is not None else '')} s, tolerance {_esc(de.get('tolerance') if de is not None else '')}.</p>

<h2>What the model is</h2>
<p>The contact between the stator and the rotor of a rotary travelling-wave ultrasonic motor,
after J. Maas, P. Ide, H. Grotstollen, <i>Characteristics of inverter-fed ultrasonic motors —
optimization of stator/rotor-interface</i>. Two standing waves
<i>w</i><sub>1</sub>&nbsp;sin&nbsp;<i>kx̂</i> and <i>w</i><sub>2</sub>&nbsp;cos&nbsp;<i>kx̂</i> (eq. 1, 2)
superpose to a general, non-ideal travelling wave (eq. 3–5). The rotor's contact layer is a linear
spring of stiffness c<sub>N</sub> (normal pressure, eq. 6) with Coulomb friction μ (eq. 7); the
contact is computed in closed form for every case of stick points (cases 1–5b of the paper),
giving the driving torque M_R (8), the axial contact force F_Rz (9), the tangential input power
p_t (12) and the modal reaction forces F_d1, F_d2 on the stator. The rotor has two degrees of
freedom: the axial motion m_R ẅ_R + d_Z ẇ_R = F_Rz − F_N (9) and the rotation
J ω̇_R = M_R − M_L (10).</p>
<p>The stator's modal motion comes either from the FMU's own sinusoidal excitation
(w<sub>1</sub> = ŵ<sub>1</sub> sin ω<sub>s</sub>t, w<sub>2</sub> = ŵ<sub>2</sub> sin(ω<sub>s</sub>t + φ<sub>m</sub>),
ω<sub>s</sub> = 2π f_s; <code>excitation = 1</code>), or from an external stator model through the inputs
w1, w2, w1_dot, w2_dot (<code>excitation = 2</code>); then F_d1, F_d2 are the forces to add to the stator's
modal equations. With sinusoidal excitation the contact can be resolved at every instant
(<code>contact_mode = 1</code>, the carrier ripple at 2 f_s is resolved) or averaged over a carrier
period with w_R and ω_R frozen (<code>contact_mode = 2</code>, fast system-level runs).</p>
{''.join(enum_html)}

<h2>Sign conventions</h2>
<ul>
<li>φ<sub>m</sub> = +90° (the start value) gives the ideal wave with d_sp = −1: the surface points at the
crest move against the wave and the rotor turns in the <b>negative</b> direction: ω_R &lt; 0, and
M_R &lt; 0 when loaded, so a braking load is entered as <b>M_L &lt; 0</b>.</li>
<li>φ<sub>m</sub> = −90° turns the rotor in the positive direction (ω_R &gt; 0, M_R &gt; 0, braking load M_L &gt; 0).</li>
<li>M_L has the same sign as M_R when it brakes: J dω_R/dt = M_R − M_L.</li>
<li>w_R is the separation of the undeformed contact layer from the stator surface at w = 0; the
half contact length follows from w_R = ŵ cos kx<sub>0</sub> (kx_0 = 0 lifted off, π full contact).</li>
<li>F_d1·ẇ1 + F_d2·ẇ2 = −(p_n + p_t): the stator loses exactly what it feeds into the contact.</li>
<li>Efficiency of the interface (11): η_S/R = ⟨M_R ω_R⟩ / ⟨p_t⟩ over a carrier period in steady state.</li>
</ul>

<h2>Parameters and their sources</h2>
<p>Table I of the paper gives n, a, c_N/k, R_w, μ and F_N; the text gives the rated amplitudes
ŵ<sub>1</sub> = ŵ<sub>2</sub> = 0.98 µm. The feeding frequency f_s, the rotor mass m_R, the axial
damping d_Z, the inertia J and the self-locking speed v_lock are not in the paper: their start
values are assumptions (see the source column).</p>
{_table(params, with_source=True)}

<h2>Inputs</h2>
{_table(inputs, with_source=True)}

<h2>Outputs</h2>
{_table(outputs)}

<h2>States and derivatives</h2>
<p>States: w_R, w_R_dot and omega_R (omega_R is also an output).</p>
{_table(states)}

<h2>Calculated diagnostics (local variables)</h2>
{_table(other)}

<h2>Known limits</h2>
<ul>
<li>The stator is rigid and the contact layer has no tangential compliance: no stick zones, which
the paper names as the reason for deviations at high load.</li>
<li>The period-averaged mode needs sinusoidal excitation (excitation = 1).</li>
<li>The paper's optimised axial force F_N,opt ≈ 350 N for kx0 = π/2 does not follow from its
own equation (9) with Table I; this model keeps (9) and gives ≈ 193 N (see the README).</li>
</ul>
</body></html>
"""
    return body


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    with open(argv[2], "w", encoding="utf-8") as f:
        f.write(generate(argv[1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
