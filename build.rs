//! Reads modelDescription.xml — the single source of truth for the FMU's
//! variables — checks it, and generates `$OUT_DIR/variables.rs`: the `Var`
//! enum (one variant per ScalarVariable, named as in the XML), its value
//! references, types, causalities, start/min/max/nominal, the state and
//! derivative lists, and the GUID. The FMI shell matches exhaustively on
//! `Var`, so a variable without code, or code without a variable, does not
//! compile.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=modelDescription.xml");
    println!("cargo:rerun-if-changed=build.rs");
    let manifest =
        PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let xml = std::fs::read_to_string(manifest.join("modelDescription.xml"))
        .expect("modelDescription.xml must exist at the top of the crate");
    let code = match generate(&xml) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("modelDescription.xml: {e}");
            std::process::exit(1);
        }
    };
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("variables.rs");
    std::fs::write(out, code).expect("writing variables.rs");
}

struct Variable {
    name: String,
    ident: String,
    vr: u32,
    ty: &'static str,
    causality: &'static str,
    variability: &'static str,
    initial: &'static str,
    start: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
    nominal: Option<f64>,
    derivative_of: Option<usize>,
    description: String,
}

fn attr_f64(node: roxmltree::Node, name: &str) -> Result<Option<f64>, String> {
    match node.attribute(name) {
        None => Ok(None),
        Some("true") => Ok(Some(1.0)),
        Some("false") => Ok(Some(0.0)),
        Some(s) => s
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|e| format!("attribute {name}=\"{s}\": {e}")),
    }
}

fn pick(
    value: Option<&str>,
    allowed: &[&'static str],
    default: &'static str,
    what: &str,
) -> Result<&'static str, String> {
    let v = value.unwrap_or(default);
    allowed
        .iter()
        .copied()
        .find(|a| *a == v)
        .ok_or_else(|| format!("{what}=\"{v}\" is not one of {allowed:?}"))
}

/// "der(w_R)" → "der_w_R": the XML name, made a Rust identifier.
fn ident(name: &str) -> Result<String, String> {
    let id = if let Some(inner) = name.strip_prefix("der(").and_then(|s| s.strip_suffix(')')) {
        format!("der_{inner}")
    } else {
        name.to_string()
    };
    if id.is_empty()
        || !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        || id.starts_with(|c: char| c.is_ascii_digit())
    {
        return Err(format!(
            "variable name \"{name}\" cannot be made an identifier"
        ));
    }
    Ok(id)
}

fn opt(v: Option<f64>) -> String {
    match v {
        Some(x) => format!("Some({x:?}_f64)"),
        None => "None".into(),
    }
}

fn generate(xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    if root.attribute("fmiVersion") != Some("2.0") {
        return Err("fmiVersion must be 2.0".into());
    }
    let guid = root.attribute("guid").ok_or("no guid")?;
    let model_name = root.attribute("modelName").ok_or("no modelName")?;
    let n_events: usize = root
        .attribute("numberOfEventIndicators")
        .unwrap_or("0")
        .parse()
        .map_err(|e| format!("numberOfEventIndicators: {e}"))?;
    let mut identifiers = BTreeSet::new();
    for kind in ["ModelExchange", "CoSimulation"] {
        let node = root
            .children()
            .find(|n| n.has_tag_name(kind))
            .ok_or(format!(
                "no <{kind}> element: the FMU offers both interfaces"
            ))?;
        identifiers.insert(
            node.attribute("modelIdentifier")
                .ok_or(format!("<{kind}> has no modelIdentifier"))?
                .to_string(),
        );
    }
    if identifiers.len() != 1 {
        return Err(format!(
            "ModelExchange and CoSimulation must share one modelIdentifier, found {identifiers:?}"
        ));
    }
    let model_identifier = identifiers.into_iter().next().unwrap_or_default();

    // The tolerance an importer is told to use is also the solver's default.
    let default_tolerance: f64 = root
        .children()
        .find(|n| n.has_tag_name("DefaultExperiment"))
        .and_then(|n| n.attribute("tolerance"))
        .ok_or(
            "DefaultExperiment needs a tolerance: it is also the Co-Simulation solver's default",
        )?
        .parse()
        .map_err(|e| format!("DefaultExperiment tolerance: {e}"))?;
    if !(default_tolerance > 0.0 && default_tolerance < 1.0) {
        return Err(format!(
            "DefaultExperiment tolerance {default_tolerance} must be in (0, 1)"
        ));
    }

    let categories: Vec<String> = root
        .children()
        .find(|n| n.has_tag_name("LogCategories"))
        .map(|lc| {
            lc.children()
                .filter(|n| n.has_tag_name("Category"))
                .filter_map(|n| n.attribute("name").map(String::from))
                .collect()
        })
        .unwrap_or_default();

    let mv = root
        .children()
        .find(|n| n.has_tag_name("ModelVariables"))
        .ok_or("no ModelVariables")?;
    let mut vars: Vec<Variable> = Vec::new();
    for sv in mv.children().filter(|n| n.has_tag_name("ScalarVariable")) {
        let name = sv
            .attribute("name")
            .ok_or("ScalarVariable without name")?
            .to_string();
        let ctx = |e: String| format!("variable {name}: {e}");
        let vr: u32 = sv
            .attribute("valueReference")
            .ok_or_else(|| ctx("no valueReference".into()))?
            .parse()
            .map_err(|e| ctx(format!("valueReference: {e}")))?;
        let tnode = sv
            .children()
            .find(|n| n.is_element())
            .ok_or_else(|| ctx("no type element".into()))?;
        let ty = pick(
            Some(tnode.tag_name().name()),
            &["Real", "Integer", "Boolean", "Enumeration"],
            "",
            "type",
        )
        .map_err(ctx)?;
        let causality = pick(
            sv.attribute("causality"),
            &[
                "parameter",
                "calculatedParameter",
                "input",
                "output",
                "local",
                "independent",
            ],
            "local",
            "causality",
        )
        .map_err(ctx)?;
        let variability = pick(
            sv.attribute("variability"),
            &["constant", "fixed", "tunable", "discrete", "continuous"],
            "continuous",
            "variability",
        )
        .map_err(ctx)?;
        let initial = pick(
            sv.attribute("initial"),
            &["exact", "approx", "calculated", "none"],
            "none",
            "initial",
        )
        .map_err(ctx)?;
        let derivative_of = match tnode.attribute("derivative") {
            Some(s) => Some(
                s.parse::<usize>()
                    .map_err(|e| ctx(format!("derivative: {e}")))?,
            ),
            None => None,
        };
        let start = attr_f64(tnode, "start").map_err(ctx)?;
        if matches!(causality, "parameter" | "input") && start.is_none() {
            return Err(ctx("parameters and inputs need a start value".into()));
        }
        if initial == "calculated" && start.is_some() {
            return Err(ctx(
                "initial=\"calculated\" must not have a start value".into()
            ));
        }
        vars.push(Variable {
            ident: ident(&name)?,
            name: name.clone(),
            vr,
            ty,
            causality,
            variability,
            initial,
            start,
            min: attr_f64(tnode, "min").map_err(ctx)?,
            max: attr_f64(tnode, "max").map_err(ctx)?,
            nominal: attr_f64(tnode, "nominal").map_err(ctx)?,
            derivative_of,
            description: sv.attribute("description").unwrap_or("").to_string(),
        });
    }
    // Value references: unique across types and equal to the 0-based index,
    // so lookup is a bounds check and the XML reads in order.
    for (i, v) in vars.iter().enumerate() {
        if v.vr as usize != i {
            return Err(format!(
                "variable {} has valueReference {} but is number {} (0-based): keep them in order",
                v.name, v.vr, i
            ));
        }
        if v.ident == "time" && v.causality != "independent" {
            return Err("time must be the independent variable".into());
        }
    }
    let mut derivatives = Vec::new();
    for (i, v) in vars.iter().enumerate() {
        if let Some(s) = v.derivative_of {
            let state = vars
                .get(s.wrapping_sub(1))
                .ok_or(format!("{}: derivative index {s} out of range", v.name))?;
            if state.ty != "Real" || state.variability != "continuous" {
                return Err(format!(
                    "{}: derivative of a variable that is not a continuous Real",
                    v.name
                ));
            }
            derivatives.push((i, s - 1));
        }
    }
    // ModelStructure: every output listed, every derivative listed, indices valid.
    let ms = root
        .children()
        .find(|n| n.has_tag_name("ModelStructure"))
        .ok_or("no ModelStructure")?;
    let listed = |section: &str| -> Result<Vec<usize>, String> {
        let mut out = Vec::new();
        if let Some(sec) = ms.children().find(|n| n.has_tag_name(section)) {
            for u in sec.children().filter(|n| n.has_tag_name("Unknown")) {
                let idx: usize = u
                    .attribute("index")
                    .ok_or(format!("{section}: Unknown without index"))?
                    .parse()
                    .map_err(|e| format!("{section}: {e}"))?;
                if idx == 0 || idx > vars.len() {
                    return Err(format!("{section}: index {idx} out of range"));
                }
                if let Some(deps) = u.attribute("dependencies") {
                    for d in deps.split_whitespace() {
                        let d: usize = d
                            .parse()
                            .map_err(|e| format!("{section}: dependency {d}: {e}"))?;
                        let dv = vars
                            .get(d.wrapping_sub(1))
                            .ok_or(format!("{section}: dependency {d} out of range"))?;
                        let known = matches!(dv.causality, "input" | "independent")
                            || derivatives.iter().any(|&(_, s)| s == d - 1)
                            || dv.causality == "parameter";
                        if !known {
                            return Err(format!("{section}: index {idx} depends on {} which is not a state or input", dv.name));
                        }
                    }
                }
                out.push(idx - 1);
            }
        }
        Ok(out)
    };
    let outputs = listed("Outputs")?;
    let ders = listed("Derivatives")?;
    listed("InitialUnknowns")?;
    let declared_outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == "output")
        .map(|(i, _)| i)
        .collect();
    if outputs != declared_outputs {
        return Err(format!("ModelStructure/Outputs {outputs:?} must list exactly the outputs {declared_outputs:?} in order"));
    }
    let der_indices: Vec<usize> = derivatives.iter().map(|&(d, _)| d).collect();
    if ders != der_indices {
        return Err(format!("ModelStructure/Derivatives {ders:?} must list exactly the derivatives {der_indices:?} in order"));
    }

    let mut c = String::new();
    let w = &mut c;
    let _ = writeln!(
        w,
        "// Generated by build.rs from modelDescription.xml: do not edit."
    );
    let _ = writeln!(
        w,
        "/// GUID of modelDescription.xml; fmi2Instantiate refuses any other."
    );
    let _ = writeln!(w, "pub const GUID: &str = {guid:?};");
    let _ = writeln!(w, "pub const MODEL_NAME: &str = {model_name:?};");
    let _ = writeln!(
        w,
        "pub const MODEL_IDENTIFIER: &str = {model_identifier:?};"
    );
    let _ = writeln!(w, "pub const N_EVENT_INDICATORS: usize = {n_events};");
    let _ = writeln!(
        w,
        "/// DefaultExperiment's tolerance: the solver's when fmi2SetupExperiment gives none."
    );
    let _ = writeln!(
        w,
        "pub const DEFAULT_TOLERANCE: f64 = {default_tolerance:?};"
    );
    let _ = writeln!(w, "pub const N_STATES: usize = {};", derivatives.len());
    let _ = writeln!(w, "/// Log categories of <LogCategories>, in order.");
    let _ = writeln!(
        w,
        "pub const LOG_CATEGORIES: [&str; {}] = {:?};",
        categories.len(),
        categories
    );
    let _ = writeln!(
        w,
        "\n/// One variant per ScalarVariable, named as in the XML (`der(x)` → `der_x`)."
    );
    let _ = writeln!(w, "#[allow(non_camel_case_types)]\n#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]\n#[repr(u32)]\npub enum Var {{");
    for v in &vars {
        let _ = writeln!(
            w,
            "    /// {}\n    {} = {},",
            v.description.replace('\n', " "),
            v.ident,
            v.vr
        );
    }
    let _ = writeln!(w, "}}\n");
    let _ = writeln!(w, "impl Var {{");
    let _ = writeln!(
        w,
        "    pub const ALL: [Var; {}] = [{}];",
        vars.len(),
        vars.iter()
            .map(|v| format!("Var::{}", v.ident))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(w, "    /// The variable with value reference `vr`, if any.");
    let _ = writeln!(
        w,
        "    pub fn from_vr(vr: u32) -> Option<Var> {{ Self::ALL.get(vr as usize).copied() }}"
    );
    let _ = writeln!(w, "    pub fn vr(self) -> u32 {{ self as u32 }}");
    let _ = writeln!(
        w,
        "    pub fn info(self) -> &'static VarInfo {{ &VARIABLES[self as usize] }}"
    );
    let _ = writeln!(w, "}}\n");
    let _ = writeln!(
        w,
        "/// States in the order of the state vector, and their derivatives."
    );
    let _ = writeln!(
        w,
        "pub const STATES: [Var; {}] = [{}];",
        derivatives.len(),
        derivatives
            .iter()
            .map(|&(_, s)| format!("Var::{}", vars[s].ident))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        w,
        "pub const DERIVATIVES: [Var; {}] = [{}];",
        derivatives.len(),
        derivatives
            .iter()
            .map(|&(d, _)| format!("Var::{}", vars[d].ident))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        w,
        "/// Nominal values of the states (for absolute tolerances)."
    );
    let _ = writeln!(
        w,
        "pub const STATE_NOMINALS: [f64; {}] = [{}];",
        derivatives.len(),
        derivatives
            .iter()
            .map(|&(_, s)| format!("{:?}_f64", vars[s].nominal.unwrap_or(1.0)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(w, "\npub static VARIABLES: [VarInfo; {}] = [", vars.len());
    for v in &vars {
        let cap = |s: &str| {
            let mut cs = s.chars();
            cs.next()
                .map(|f| f.to_ascii_uppercase().to_string() + cs.as_str())
                .unwrap_or_default()
        };
        let _ = writeln!(
            w,
            "    VarInfo {{ name: {:?}, ty: VarType::{}, causality: Causality::{}, variability: Variability::{}, initial: Initial::{}, start: {}, min: {}, max: {}, nominal: {} }},",
            v.name,
            v.ty,
            cap(v.causality),
            cap(v.variability),
            cap(v.initial),
            opt(v.start),
            opt(v.min),
            opt(v.max),
            opt(v.nominal)
        );
    }
    let _ = writeln!(w, "];");
    Ok(c)
}
