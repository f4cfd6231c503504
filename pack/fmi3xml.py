"""The FMI 3.0 modelDescription.xml of an FMU, derived from its FMI 2.0 one.

The FMI 2.0 description (modelDescription.xml of the crate) stays the single
source of truth for the variables: pack/build writes this derivation into the
FMI 3.0 archive, and nothing keeps a second copy by hand.  The mapping
(FMI 3.0.2 chapter 2.4 against FMI 2.0.4 chapter 2.2):

- guid -> instantiationToken; numberOfEventIndicators -> one
  <EventIndicator> per indicator in <ModelStructure> (none here);
- <ModelExchange>/<CoSimulation>: the same capabilities under FMI 3.0's names
  (canGetAndSetFMUState, providesDirectionalDerivatives, needsCompletedIntegratorStep
  = not completedIntegratorStepNotNeeded), plus providesAdjointDerivatives
  (the shell builds the adjoint from the directional derivative) and, for
  Co-Simulation, hasEventMode and mightReturnEarlyFromDoStep false,
  providesIntermediateUpdate and canReturnEarlyAfterIntermediateUpdate true
  (the shell's, at the model's internal points; the outputs get
  intermediateUpdate = "true": they are what the importer may read there)
  (canInterpolateInputs and
  canRunAsynchronuously have no FMI 3.0 counterpart: FMI 3.0 has no input
  derivatives, and no asynchronous step);
- TypeDefinitions: SimpleType + Enumeration -> EnumerationType (the items);
  SimpleType + Real/Integer -> Float64Type/Int32Type;
- an Integer parameter with an Enumeration type of its own name (the
  selectors: FMI 2.0 keeps them Integers, which libcosim needs) -> an
  Enumeration of that type, its min..max the items' values (checked);
- ScalarVariable + Real/Integer/Boolean -> Float64/Int32/Boolean with the same
  name, value reference, causality, variability, initial, unit, displayUnit,
  min, max, nominal and start; derivative="<1-based index of the state>" ->
  derivative="<value reference of the state>";
- <ModelStructure>: Outputs/Derivatives/InitialUnknowns (1-based indices) ->
  Output/ContinuousStateDerivative/InitialUnknown (value references);
- UnitDefinitions, LogCategories, DefaultExperiment: as they are;
  descriptions name the FMI 3.0 statuses (fmi3Error for fmi2Error, ...).

Usage:  python pack/fmi3xml.py IN.xml [OUT.xml]
"""
import sys
import xml.etree.ElementTree as ET

TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
TYPE_ATTRS = ("declaredType", "quantity", "unit", "displayUnit", "relativeQuantity",
              "min", "max", "nominal", "unbounded", "start", "reinit")
VARIABLE_ATTRS = ("name", "valueReference", "description", "causality", "variability",
                  "initial", "canHandleMultipleSetPerTimeInstant")
COMMON_CAPS = ("modelIdentifier", "needsExecutionTool", "canBeInstantiatedOnlyOncePerProcess")
STRUCTURE = (("Outputs", "Output"), ("Derivatives", "ContinuousStateDerivative"),
             ("InitialUnknowns", "InitialUnknown"))


def _copy(src, dst, names):
    for n in names:
        if n in src.attrib:
            dst.set(n, src.attrib[n])


def _interface(src, tag):
    """<ModelExchange>/<CoSimulation> with FMI 3.0's capability names."""
    el = ET.Element(tag)
    _copy(src, el, COMMON_CAPS)
    renamed = {"canGetAndSetFMUstate": "canGetAndSetFMUState",
               "canSerializeFMUstate": "canSerializeFMUState",
               "providesDirectionalDerivative": "providesDirectionalDerivatives"}
    for old, new in renamed.items():
        if old in src.attrib:
            el.set(new, src.attrib[old])
    if src.get("providesDirectionalDerivative") == "true":
        el.set("providesAdjointDerivatives", "true")
    if tag == "ModelExchange":
        needs = src.get("completedIntegratorStepNotNeeded", "false") != "true"
        el.set("needsCompletedIntegratorStep", "true" if needs else "false")
    else:
        _copy(src, el, ("canHandleVariableCommunicationStepSize", "maxOutputDerivativeOrder"))
        for flag in ("hasEventMode", "mightReturnEarlyFromDoStep"):
            el.set(flag, "false")
        # the shell's intermediate update (shell/src/fmi3/intermediate.rs):
        # at the model's internal points, an early return exact there
        for flag in ("providesIntermediateUpdate", "canReturnEarlyAfterIntermediateUpdate"):
            el.set(flag, "true")
    return el


STATUSES = ("OK", "Warning", "Discard", "Error", "Fatal")


def _fmi3_statuses(el):
    """A description's fmi2 statuses (fmi2Error, ...) named as FMI 3.0 names them."""
    text = el.get("description")
    if text:
        for s in STATUSES:
            text = text.replace("fmi2" + s, "fmi3" + s)
        el.set("description", text)


def _enumerations(root2):
    """{type name: [item values]} of the FMI 2.0 Enumeration SimpleTypes."""
    out = {}
    for st in root2.iter("SimpleType"):
        en = st.find("Enumeration")
        if en is not None:
            out[st.get("name")] = [int(i.get("value")) for i in en.findall("Item")]
    return out


def _type_definitions(root2):
    types = root2.find("TypeDefinitions")
    if types is None:
        return None
    el = ET.Element("TypeDefinitions")
    for st in types.findall("SimpleType"):
        (kind,) = list(st)
        if kind.tag == "Enumeration":
            t = ET.SubElement(el, "EnumerationType")
            _copy(st, t, ("name", "description"))
            _copy(kind, t, ("quantity",))
            for item in kind.findall("Item"):
                ET.SubElement(t, "Item", dict(item.attrib))
        else:
            t = ET.SubElement(el, {"Real": "Float64Type", "Integer": "Int32Type"}[kind.tag])
            _copy(st, t, ("name", "description"))
            _copy(kind, t, TYPE_ATTRS)
    return el


def _variable(sv, state_vr_of_index, enumerations):
    (typed,) = [c for c in sv if c.tag in TYPES]
    name = sv.get("name")
    if typed.tag == "Integer" and name in enumerations:
        values = enumerations[name]
        bounds = (int(typed.get("min", min(values))), int(typed.get("max", max(values))))
        if bounds != (min(values), max(values)) or len(values) != bounds[1] - bounds[0] + 1:
            raise ValueError(f"{name}: min/max {bounds} are not its enumeration's items {values}")
        el = ET.Element("Enumeration")
        _copy(sv, el, VARIABLE_ATTRS)
        _fmi3_statuses(el)
        el.set("declaredType", name)
        _copy(typed, el, ("quantity", "min", "max", "start"))
        return el
    el = ET.Element(TYPES[typed.tag])
    _copy(sv, el, VARIABLE_ATTRS)
    _copy(typed, el, TYPE_ATTRS)
    _fmi3_statuses(el)
    if "derivative" in typed.attrib:
        el.set("derivative", state_vr_of_index(int(typed.get("derivative"))))
    if sv.get("causality") == "output":
        el.set("intermediateUpdate", "true")
    return el


def _structure(src, vr_of_index):
    el = ET.Element("ModelStructure")
    for old, new in STRUCTURE:
        section = src.find(old)
        for u in (section if section is not None else []):
            out = ET.SubElement(el, new, valueReference=vr_of_index(int(u.get("index"))))
            if "dependencies" in u.attrib:
                deps = u.get("dependencies").split()
                out.set("dependencies", " ".join(vr_of_index(int(d)) for d in deps))
                if "dependenciesKind" in u.attrib:
                    out.set("dependenciesKind", u.get("dependenciesKind"))
    return el


def derive(fmi2_xml):
    """The FMI 3.0 description (an ElementTree) of the FMI 2.0 file `fmi2_xml`."""
    root2 = ET.parse(fmi2_xml).getroot()
    if root2.get("fmiVersion") != "2.0":
        raise ValueError(f"{fmi2_xml}: fmiVersion {root2.get('fmiVersion')!r}, expected 2.0")
    if int(root2.get("numberOfEventIndicators", "0")) != 0:
        raise ValueError(f"{fmi2_xml}: event indicators are not derived yet")
    variables = root2.find("ModelVariables").findall("ScalarVariable")

    def vr_of_index(i):
        return variables[i - 1].get("valueReference")

    root = ET.Element("fmiModelDescription", fmiVersion="3.0")
    for a in ("modelName", "description", "author", "version", "copyright", "license",
              "generationTool", "generationDateAndTime", "variableNamingConvention"):
        if a in root2.attrib:
            root.set(a, root2.get(a))
    root.set("instantiationToken", root2.get("guid"))
    for tag in ("ModelExchange", "CoSimulation"):
        if root2.find(tag) is not None:
            root.append(_interface(root2.find(tag), tag))
    units = root2.find("UnitDefinitions")
    if units is not None:
        root.append(units)
    types = _type_definitions(root2)
    if types is not None:
        root.append(types)
    cats = root2.find("LogCategories")
    if cats is not None:
        for c in cats:
            _fmi3_statuses(c)
            if "description" in c.attrib:
                c.set("description", c.get("description").replace("fmi2SetDebugLogging",
                                                                  "fmi3SetDebugLogging"))
        root.append(cats)
    exp = root2.find("DefaultExperiment")
    if exp is not None:
        root.append(exp)
    mv = ET.SubElement(root, "ModelVariables")
    enumerations = _enumerations(root2)
    for sv in variables:
        mv.append(_variable(sv, vr_of_index, enumerations))
    root.append(_structure(root2.find("ModelStructure"), vr_of_index))
    tree = ET.ElementTree(root)
    ET.indent(tree, space="  ")
    return tree


def write(fmi2_xml, out_path):
    tree = derive(fmi2_xml)
    with open(out_path, "wb") as f:
        f.write(b'<?xml version="1.0" encoding="UTF-8"?>\n')
        f.write(b"<!-- Derived from the FMU's FMI 2.0 modelDescription.xml (the single source) "
                b"by pack/fmi3xml.py: do not edit. -->\n")
        tree.write(f, encoding="utf-8", xml_declaration=False)
        f.write(b"\n")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    if len(sys.argv) == 3:
        write(sys.argv[1], sys.argv[2])
    else:
        write(sys.argv[1], "/dev/stdout")
