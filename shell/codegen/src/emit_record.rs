//! [`Description`] → `Record<O>`, the instance record every model held by
//! hand: the parameters, the inputs, their Co-Simulation derivatives where
//! the description says canInterpolateInputs (`rates`), the model's own
//! fields `O` (flattened, so that they serialise beside the others as one
//! object: a state written before the record was generated reads back),
//! the states' start values (`start_x`), the states (`x`), the time and the
//! integrals (`energy`: the description's `INTEGRALS`, in these models
//! energies); its start values, its getter and setter of the described
//! variables (`Var::value`, `Var::set_described`, an input's set dropping
//! its derivatives), and `fmi2_shell::InstanceRecord`, on which the
//! `Model` trait's defaults stand.
use std::fmt::Write as _;

use crate::{Causality, Description, VarType};

/// That `name` of [`crate::Build::integrated_when`] is a Boolean parameter.
pub fn check_integrated_when(d: &Description, name: &str) -> Result<(), String> {
    match d.variables.iter().find(|v| v.name == name) {
        Some(v) if v.causality == Causality::Parameter && v.ty == VarType::Boolean => Ok(()),
        _ => Err(format!(
            "integrated_when: {name} is no Boolean parameter of the description"
        )),
    }
}

/// Where the record's integrals are integrated: (the condition's code, the
/// words of the shell's message).
fn integrating(d: &Description, when: Option<&str>) -> (String, String) {
    let cs = "interface == fmi2_shell::Interface::CoSimulation";
    match when.and_then(|n| d.variables.iter().find(|v| v.name == n)) {
        Some(v) => (
            format!("{cs} && self.params.{}", v.field()),
            format!("in Co-Simulation with {} = true", v.name),
        ),
        None => (cs.to_string(), "in Co-Simulation".to_string()),
    }
}

/// The bodies of `InstanceRecord`'s `check_input_rates`,
/// `set_input_derivative`, `input_polynomial` and `inputs_vary`, with the
/// record's input derivatives (`rates`) or without.
fn rate_bodies(rates: bool) -> [&'static str; 4] {
    if rates {
        [
            "self.rates.check_at(self.time, interface == fmi2_shell::Interface::CoSimulation, |k| INPUTS[k].info().name)",
            "let k = Inputs::slot(v)?; self.rates.set(k, order, value, self.time); Some(k)",
            "self.inputs.polynomial(&self.rates, v)",
            "self.rates.active",
        ]
    } else {
        [
            "let _ = interface; Ok(())",
            "let _ = (v, order, value); None",
            "let _ = v; None",
            "false",
        ]
    }
}

/// `Record<O>` with its methods and its `fmi2_shell::InstanceRecord`; its
/// integrals integrated in Co-Simulation where `integrated_when` (a Boolean
/// parameter, checked) is true, if given.
pub fn emit_record(c: &mut String, d: &Description, integrated_when: Option<&str>) {
    let (integrating, integrated_where) = integrating(d, integrated_when);
    let rates = d.can_interpolate_inputs;
    let [check, set_rate, polynomial, vary] = rate_bodies(rates);
    let (field, start, reset, now) = if rates {
        (
            "    /// The input derivatives of Co-Simulation, by input slot (the shell's\n\
             \x20   /// policy, `fmi2_shell::inputs`).\n\
             \x20   pub rates: InputRates,\n",
            "rates: Default::default(), ",
            "\n        if let Described::Input(k) = d { self.rates.reset(k); }",
            "self.inputs.at(&self.rates, self.time)",
        )
    } else {
        ("", "", "", "self.inputs")
    };
    if rates {
        let _ = writeln!(
            c,
            "\n/// The input derivatives of Co-Simulation, by input slot (the shell's\n\
             /// policy, `fmi2_shell::inputs`).\n\
             pub type InputRates = fmi2_shell::InputRates<N_INPUTS>;"
        );
    }
    let _ = writeln!(
        c,
        "
/// The instance record of modelDescription.xml: everything it describes of
/// one instance, and the model's own fields `own` beside them (flattened:
/// one serialised object).
#[allow(dead_code)]
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Record<O = ()> {{
    pub params: Parameters,
    pub inputs: Inputs,
{field}    /// The model's own fields.
    #[serde(flatten)]
    pub own: O,
    /// The states' start values (set before initialisation).
    pub start_x: [f64; N_STATES],
    /// The continuous states, in the order of [`STATES`] (index with `state`).
    pub x: [f64; N_STATES],
    pub time: f64,
    /// The integrals ([`INTEGRALS`]), by index (`Var::integral`).
    #[serde(default)]
    pub energy: [f64; N_INTEGRALS],
}}

#[allow(dead_code)]
impl<O: Default> Record<O> {{
    /// Every variable at its start value in modelDescription.xml, time 0,
    /// the model's own fields at their `Default`.
    pub fn from_start_values() -> Self {{
        let start = |v: Var| v.info().start.unwrap_or(0.0);
        let x = STATES.map(start);
        Record {{ params: Parameters::from_start_values(), inputs: Inputs::from_start_values(), {start}own: O::default(), start_x: x, x, time: 0.0, energy: INTEGRALS.map(start) }}
    }}
}}

impl<O: Default> Default for Record<O> {{ fn default() -> Self {{ Self::from_start_values() }} }}

#[allow(dead_code)]
impl<O> Record<O> {{
    /// The inputs at the current time (along their derivatives, if any is set).
    #[inline]
    pub fn inputs_now(&self) -> Inputs {{ {now} }}

    /// The value of `v` where the description places it ([`Var::value`]): `dx`
    /// the state derivatives now, `computed` what the model computes.
    #[inline]
    pub fn value(&self, v: Var, dx: &[f64], computed: impl FnOnce(Computed) -> f64) -> fmi2_shell::Value {{
        v.value(&self.params, &self.inputs, (self.time, &self.x[..], dx, &self.energy[..]), computed)
    }}

    /// The states, their start values and the integrals for the shell's
    /// checks (`Model::state_view`), integrated where `integrating`.
    pub fn state_view(&self, integrating: bool, integrated_where: &'static str) -> fmi2_shell::StateView<'_> {{
        fmi2_shell::StateView {{ x: &self.x, start: &self.start_x, integrals: &self.energy, integrating, integrated_where }}
    }}

    /// The states, their start values and the integrals for the shell's
    /// checks in `interface`, the integrals integrated {integrated_where}.
    pub fn state_view_in(&self, interface: fmi2_shell::Interface) -> fmi2_shell::StateView<'_> {{
        self.state_view({integrating}, {integrated_where:?})
    }}

    /// The value of `v` if it is a parameter or an input: no evaluation.
    #[inline]
    pub fn held_value(&self, v: Var) -> Option<fmi2_shell::Value> {{ self.params.get(v).or_else(|| self.inputs.get(v)) }}

    /// The declared parameter rules (`RULES`, [`fmi2_shell::rules::check_requires`])
    /// at the parameters and inputs as set: the first broken, in Initialization Mode too.
    pub fn check_rules(&self) -> Result<(), String> {{
        let held = |vr| <Var as fmi2_shell::Variable>::from_vr(vr).and_then(|v| self.held_value(v));
        fmi2_shell::rules::check_requires(&DESCRIPTION, &RULES, |vr| held(vr).map(|v| v.as_f64()).ok_or_else(|| format!(\"no parameter {{vr}}\")))
    }}

    /// Sets `v` to a checked `value` where the description places it
    /// ([`Var::set_described`]; an input's derivatives dropped); what it set.
    #[allow(clippy::let_and_return)]
    pub fn set(&mut self, v: Var, value: fmi2_shell::Value) -> Described {{
        let d = v.set_described(value, &mut self.params, &mut self.inputs, &mut self.start_x, &mut self.x);{reset}
        d
    }}
}}

/// The model's own fields read as the record's (`record.anchor` for
/// `record.own.anchor`): the record extends them with what the description holds.
impl<O> std::ops::Deref for Record<O> {{ type Target = O; fn deref(&self) -> &O {{ &self.own }} }}
impl<O> std::ops::DerefMut for Record<O> {{ fn deref_mut(&mut self) -> &mut O {{ &mut self.own }} }}

impl<O> fmi2_shell::InstanceRecord for Record<O> {{
    type Var = Var;
    fn time(&self) -> f64 {{ self.time }}
    fn state_mut(&mut self) -> fmi2_shell::StateMut<'_> {{ fmi2_shell::StateMut {{ time: &mut self.time, x: &mut self.x }} }}
    fn state_view(&self, integrating: bool, integrated_where: &'static str) -> fmi2_shell::StateView<'_> {{ Record::state_view(self, integrating, integrated_where) }}
    fn held_value(&self, v: Var) -> Option<fmi2_shell::Value> {{ Record::held_value(self, v) }}
    fn state_view_in(&self, interface: fmi2_shell::Interface) -> fmi2_shell::StateView<'_> {{ Record::state_view_in(self, interface) }}
    fn check_input_rates(&self, interface: fmi2_shell::Interface) -> Result<(), String> {{ {check} }}
    fn set_input_derivative(&mut self, v: Var, order: usize, value: f64) -> Option<usize> {{ {set_rate} }}
    fn input_polynomial(&self, v: Var) -> Option<fmi2_shell::Polynomial> {{ {polynomial} }}
    fn inputs_vary(&self) -> bool {{ {vary} }}
    fn set_described(&mut self, v: Var, value: fmi2_shell::Value) -> Described {{ self.set(v, value) }}
}}"
    );
}
