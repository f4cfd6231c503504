//! modelDescription.xml → [`Description`]: typed, nothing checked beyond
//! what reading needs (see `validate` for the rules).
use roxmltree::Node;

use crate::{Causality, Description, Initial, Unknown, VarType, Variability, Variable};

type R<T> = Result<T, String>;

/// Parses the text of a modelDescription.xml.
pub fn parse(xml: &str) -> R<Description> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    let ms = child(root, "ModelStructure").ok_or("no ModelStructure")?;
    Ok(Description {
        fmi_version: root.attribute("fmiVersion").unwrap_or("").into(),
        guid: required(root, "guid")?.into(),
        model_name: required(root, "modelName")?.into(),
        model_identifiers: model_identifiers(root)?,
        n_event_indicators: number(root, "numberOfEventIndicators")?.unwrap_or(0),
        default_tolerance: child(root, "DefaultExperiment")
            .map(|n| float(n, "tolerance"))
            .transpose()?
            .flatten(),
        max_output_derivative_order: child(root, "CoSimulation")
            .map(|cs| number(cs, "maxOutputDerivativeOrder"))
            .transpose()?
            .flatten()
            .unwrap_or(0),
        can_interpolate_inputs: child(root, "CoSimulation")
            .and_then(|cs| cs.attribute("canInterpolateInputs"))
            == Some("true"),
        log_categories: log_categories(root),
        variables: variables(root)?,
        outputs: unknowns(ms, "Outputs")?,
        derivatives: unknowns(ms, "Derivatives")?,
        initial_unknowns: unknowns(ms, "InitialUnknowns")?,
    })
}

fn child<'a, 'i>(node: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|n| n.has_tag_name(tag))
}

fn required<'a>(node: Node<'a, '_>, name: &str) -> R<&'a str> {
    node.attribute(name)
        .ok_or_else(|| format!("<{}> has no {name}", node.tag_name().name()))
}

fn number(node: Node, name: &str) -> R<Option<usize>> {
    node.attribute(name)
        .map(|s| s.trim().parse().map_err(|e| format!("{name}=\"{s}\": {e}")))
        .transpose()
}

/// A Real attribute; `true`/`false` (Boolean start values) read as 1 and 0.
fn float(node: Node, name: &str) -> R<Option<f64>> {
    match node.attribute(name) {
        None => Ok(None),
        Some("true") => Ok(Some(1.0)),
        Some("false") => Ok(Some(0.0)),
        Some(s) => s
            .trim()
            .parse()
            .map(Some)
            .map_err(|e| format!("{name}=\"{s}\": {e}")),
    }
}

fn model_identifiers(root: Node) -> R<Vec<String>> {
    ["ModelExchange", "CoSimulation"]
        .iter()
        .map(|kind| {
            let node =
                child(root, kind).ok_or(format!("no <{kind}>: the FMU offers both interfaces"))?;
            Ok(required(node, "modelIdentifier")?.to_string())
        })
        .collect()
}

fn log_categories(root: Node) -> Vec<String> {
    child(root, "LogCategories")
        .map(|lc| {
            lc.children()
                .filter(|n| n.has_tag_name("Category"))
                .filter_map(|n| n.attribute("name").map(String::from))
                .collect()
        })
        .unwrap_or_default()
}

fn variables(root: Node) -> R<Vec<Variable>> {
    child(root, "ModelVariables")
        .ok_or("no ModelVariables")?
        .children()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .map(variable)
        .collect()
}

fn variable(sv: Node) -> R<Variable> {
    let name = required(sv, "name")?.to_string();
    let ctx = |e: String| format!("variable {name}: {e}");
    let tnode = sv
        .children()
        .find(|n| n.is_element())
        .ok_or_else(|| ctx("no type element".into()))?;
    let ty = var_type(tnode.tag_name().name()).map_err(ctx)?;
    let description = sv.attribute("description").unwrap_or("");
    Ok(Variable {
        ident: ident(&name).map_err(ctx)?,
        vr: number(sv, "valueReference")
            .and_then(|v| v.ok_or_else(|| "no valueReference".into()))
            .and_then(|v| u32::try_from(v).map_err(|e| e.to_string()))
            .map_err(ctx)?,
        ty,
        causality: causality(sv.attribute("causality")).map_err(ctx)?,
        variability: variability(sv.attribute("variability")).map_err(ctx)?,
        initial: initial(sv.attribute("initial")).map_err(ctx)?,
        start: float(tnode, "start").map_err(ctx)?,
        min: float(tnode, "min").map_err(ctx)?,
        max: float(tnode, "max").map_err(ctx)?,
        nominal: float(tnode, "nominal").map_err(ctx)?,
        derivative_of: number(tnode, "derivative").map_err(ctx)?,
        description: description.into(),
        items: if ty == VarType::Integer {
            items(description)
        } else {
            Vec::new()
        },
        name,
    })
}

/// Every `k = item_name` of a description (k an integer, the name lower
/// case): the items of a selector, as its description states them.
fn items(description: &str) -> Vec<(i32, String)> {
    let mut found = Vec::new();
    for (at, _) in description.match_indices(" = ") {
        let before = &description[..at];
        let digits = before.len() - before.trim_end_matches(|c: char| c.is_ascii_digit()).len();
        let after = &description[at + 3..];
        let name_len = after
            .find(|c: char| !(c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'))
            .unwrap_or(after.len());
        let token = &before[..before.len() - digits];
        // a whole number, not the end of a name (`w1 = ...`)
        let whole = !token.ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_');
        let value = before[before.len() - digits..]
            .parse::<i32>()
            .ok()
            .filter(|_| whole);
        if let (Some(value), true) = (value, name_len > 0) {
            found.push((value, after[..name_len].to_string()));
        }
    }
    found
}

/// "der(w_R)" → "der_w_R": the XML name, made a Rust identifier.
fn ident(name: &str) -> R<String> {
    let id = match name.strip_prefix("der(").and_then(|s| s.strip_suffix(')')) {
        Some(inner) => format!("der_{inner}"),
        None => name.to_string(),
    };
    let valid = !id.is_empty()
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !id.starts_with(|c: char| c.is_ascii_digit());
    if valid {
        Ok(id)
    } else {
        Err(format!("the name \"{name}\" cannot be made an identifier"))
    }
}

fn var_type(tag: &str) -> R<VarType> {
    Ok(match tag {
        "Real" => VarType::Real,
        "Integer" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "Enumeration" => VarType::Enumeration,
        other => return Err(format!("type <{other}> is not supported")),
    })
}

fn causality(s: Option<&str>) -> R<Causality> {
    Ok(match s.unwrap_or("local") {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        other => return Err(format!("causality=\"{other}\" is not an FMI 2.0 causality")),
    })
}

fn variability(s: Option<&str>) -> R<Variability> {
    Ok(match s.unwrap_or("continuous") {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => {
            return Err(format!(
                "variability=\"{other}\" is not an FMI 2.0 variability"
            ))
        }
    })
}

fn initial(s: Option<&str>) -> R<Initial> {
    Ok(match s {
        None => Initial::None,
        Some("exact") => Initial::Exact,
        Some("approx") => Initial::Approx,
        Some("calculated") => Initial::Calculated,
        Some(other) => return Err(format!("initial=\"{other}\" is not an FMI 2.0 initial")),
    })
}

fn unknowns(ms: Node, section: &str) -> R<Vec<Unknown>> {
    let Some(sec) = child(ms, section) else {
        return Ok(Vec::new());
    };
    sec.children()
        .filter(|n| n.has_tag_name("Unknown"))
        .map(|u| {
            let ctx = |e: String| format!("ModelStructure/{section}: {e}");
            let index = number(u, "index")
                .and_then(|i| i.ok_or_else(|| "Unknown without index".into()))
                .map_err(ctx)?;
            let dependencies = u
                .attribute("dependencies")
                .unwrap_or("")
                .split_whitespace()
                .map(|d| d.parse().map_err(|e| ctx(format!("dependency {d}: {e}"))))
                .collect::<R<_>>()?;
            let kinds = u
                .attribute("dependenciesKind")
                .map(|k| k.split_whitespace().map(str::to_string).collect());
            Ok(Unknown {
                index,
                listed: u.attribute("dependencies").is_some(),
                dependencies,
                dependencies_given: u.attribute("dependencies").is_some(),
                kinds,
            })
        })
        .collect()
}
