//! The variable table: one list per model that drives value references, get/set dispatch and
//! its checks, the generated modelDescription.xml, the GUID and the documentation tables.

use sha2::{Digest, Sha256};
use std::fmt::Write as _;

pub use cablerobot_core::table::{Causality, Kind, Value, Variability};

/// FMI `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// The start value is a guess.
    Approx,
    /// Computed during initialization.
    Calculated,
}

impl Initial {
    /// The XML attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The value as written in the XML `start` attribute (Reals round-trip exactly).
pub fn xml_value(v: &Value) -> String {
    match v {
        Value::Real(x) => format_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

/// Shortest text that parses back to the same f64 (Rust's `{:?}` without a trailing `.0`
/// quirk for XML readers: `1e-3` stays `0.001`).
pub fn format_real(x: f64) -> String {
    let s = format!("{x:?}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}

/// One model variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Structured FMI name, e.g. `cable[3].tension`.
    pub name: String,
    /// Value reference (= its index in the table).
    pub vr: u32,
    /// Base type.
    pub var_type: Kind,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, when declared.
    pub initial: Option<Initial>,
    /// Start value (parameters and inputs).
    pub start: Option<Value>,
    /// Unit name (declared in UnitDefinitions).
    pub unit: Option<&'static str>,
    /// Lowest allowed value (Real and Integer).
    pub min: Option<f64>,
    /// Highest allowed value (Real and Integer).
    pub max: Option<f64>,
    /// What it is, with its meaning and frame.
    pub description: String,
}

impl Variable {
    fn new(name: impl Into<String>, var_type: Kind, causality: Causality) -> Self {
        let variability = match (causality, var_type) {
            (Causality::Parameter | Causality::CalculatedParameter, _) => Variability::Fixed,
            (_, Kind::Real) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Self {
            name: name.into(),
            vr: u32::MAX,
            var_type,
            causality,
            variability,
            initial: None,
            start: None,
            unit: None,
            min: None,
            max: None,
            description: String::new(),
        }
    }

    /// A Real variable.
    pub fn real(name: impl Into<String>, causality: Causality) -> Self {
        Self::new(name, Kind::Real, causality)
    }
    /// An Integer variable.
    pub fn integer(name: impl Into<String>, causality: Causality) -> Self {
        Self::new(name, Kind::Integer, causality)
    }
    /// A Boolean variable.
    pub fn boolean(name: impl Into<String>, causality: Causality) -> Self {
        Self::new(name, Kind::Boolean, causality)
    }
    /// A String variable.
    pub fn string(name: impl Into<String>, causality: Causality) -> Self {
        Self::new(name, Kind::String, causality)
    }

    /// Sets the start value (and `initial="exact"` for parameters).
    pub fn start(mut self, v: Value) -> Self {
        assert_eq!(v.var_type(), self.var_type, "start of {}", self.name);
        if self.causality == Causality::Parameter {
            self.initial = Some(Initial::Exact);
        }
        self.start = Some(v);
        self
    }
    /// Sets the unit.
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// Sets the description.
    pub fn describe(mut self, text: impl Into<String>) -> Self {
        self.description = text.into();
        self
    }
    /// Sets the allowed range.
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
    /// Sets the variability.
    pub fn variability(mut self, v: Variability) -> Self {
        self.variability = v;
        self
    }
    /// Sets `initial`.
    pub fn initial(mut self, i: Initial) -> Self {
        self.initial = Some(i);
        self
    }

    /// The start value written in the XML, if any.
    pub fn start_xml(&self) -> Option<String> {
        self.start.as_ref().map(xml_value)
    }

    /// Whether `fmi2Set*` may write this variable in `phase` (FMI 2.0 CS, sec. 4.2.4).
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        let initial = self.initial.unwrap_or(match self.causality {
            Causality::Parameter | Causality::Input => Initial::Exact,
            _ => Initial::Calculated,
        });
        if self.variability == Variability::Constant {
            return false;
        }
        match self.causality {
            Causality::Output | Causality::CalculatedParameter | Causality::Local => false,
            Causality::Input => true,
            Causality::Parameter => match phase {
                SetPhase::Instantiated => initial != Initial::Calculated,
                SetPhase::Initialization => initial == Initial::Exact,
                SetPhase::Stepping => self.variability == Variability::Tunable,
            },
        }
    }
}

/// The phases that decide which variables `fmi2Set*` may write.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    /// After instantiation, before initialization mode.
    Instantiated,
    /// In initialization mode.
    Initialization,
    /// Between steps.
    Stepping,
}

/// A model's variables, in value-reference order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VariableTable {
    vars: Vec<Variable>,
    /// The names so far (the duplicate check of `add` without a pass over the table).
    names: std::collections::HashSet<String>,
}

impl VariableTable {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a variable, giving it the next value reference, and returns that reference.
    /// Panics on a duplicate name (a programming error caught by every test).
    pub fn add(&mut self, mut v: Variable) -> u32 {
        assert!(
            self.names.insert(v.name.clone()),
            "duplicate variable {}",
            v.name
        );
        let vr = self.vars.len() as u32;
        v.vr = vr;
        self.vars.push(v);
        vr
    }

    /// Every variable, in value-reference order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.vars.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    /// The variable with this value reference.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The variable's name, or `"value reference N"` when unknown (for messages).
    pub fn name(&self, vr: u32) -> String {
        self.get(vr)
            .map(|v| v.name.clone())
            .unwrap_or_else(|| format!("value reference {vr}"))
    }

    /// The variable with this name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Value reference of a name. Panics when absent (for the model's own constant lookups).
    pub fn vr(&self, name: &str) -> u32 {
        self.by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    /// The canonical text the GUID hashes: one line per variable with every attribute that a
    /// host relies on.
    pub fn canonical_text(&self, model_identifier: &str) -> String {
        let mut s = format!("fmi2 cosim {model_identifier}\n");
        for v in &self.vars {
            let _ = writeln!(
                s,
                "{}|{}|{}|{}|{}|{}|{}|{}|{}|{}",
                v.name,
                v.vr,
                v.var_type.name(),
                v.causality.name(),
                v.variability.name(),
                v.initial.map(Initial::name).unwrap_or(""),
                v.start_xml().unwrap_or_default(),
                v.unit.unwrap_or(""),
                v.min.map(format_real).unwrap_or_default(),
                v.max.map(format_real).unwrap_or_default(),
            );
        }
        s
    }

    /// The GUID: the first 128 bits of SHA-256 over [`Self::canonical_text`], written as
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
    pub fn guid(&self, model_identifier: &str) -> String {
        let d = Sha256::digest(self.canonical_text(model_identifier).as_bytes());
        let h: String = d[..16].iter().map(|b| format!("{b:02x}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &h[0..8],
            &h[8..12],
            &h[12..16],
            &h[16..20],
            &h[20..32]
        )
    }
}

/// SI base-unit exponents of every unit a table may use, for UnitDefinitions:
/// (kg, m, s, rad). `None` for an unknown unit.
pub fn base_units(unit: &str) -> Option<[i32; 4]> {
    Some(match unit {
        "m" => [0, 1, 0, 0],
        "m/s" => [0, 1, -1, 0],
        "m/s2" => [0, 1, -2, 0],
        "m/s3" => [0, 1, -3, 0],
        "s/m" => [0, -1, 1, 0],
        "rad" => [0, 0, 0, 1],
        "rad/s" => [0, 0, -1, 1],
        "rad/s2" => [0, 0, -2, 1],
        "rad/s3" => [0, 0, -3, 1],
        "N" => [1, 1, -2, 0],
        "N.m" => [1, 2, -2, 0],
        "N/s" => [1, 1, -3, 0],
        "N.m.s" => [1, 2, -1, 0],
        "W" => [1, 2, -3, 0],
        "J" => [1, 2, -2, 0],
        "kg" => [1, 0, 0, 0],
        "kg.m2" => [1, 2, 0, 0],
        "kg/m3" => [1, -3, 0, 0],
        "m2" => [0, 2, 0, 0],
        "s" => [0, 0, 1, 0],
        "1/s" => [0, 0, -1, 0],
        "Hz" => [0, 0, -1, 0],
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_changes_with_any_attribute() {
        let mut a = VariableTable::new();
        a.add(Variable::real("x", Causality::Parameter).start(Value::Real(1.0)));
        let mut b = VariableTable::new();
        b.add(Variable::real("x", Causality::Parameter).start(Value::Real(2.0)));
        let ga = a.guid("M");
        assert_eq!(ga.len(), 38);
        assert!(ga.starts_with('{') && ga.ends_with('}'));
        assert_ne!(ga, b.guid("M"));
        assert_ne!(ga, a.guid("N"));
    }

    #[test]
    fn set_rules_follow_causality_and_variability() {
        let p = Variable::real("p", Causality::Parameter).start(Value::Real(1.0));
        let i = Variable::real("u", Causality::Input).start(Value::Real(0.0));
        let o = Variable::real("y", Causality::Output);
        assert!(p.settable_in(SetPhase::Instantiated));
        assert!(p.settable_in(SetPhase::Initialization));
        assert!(!p.settable_in(SetPhase::Stepping));
        assert!(i.settable_in(SetPhase::Stepping));
        assert!(!o.settable_in(SetPhase::Instantiated));
    }

    #[test]
    fn reals_round_trip_through_text() {
        for x in [0.001, 1.0, -3.1, 1e-300, 0.1 + 0.2, 2.0f64.sqrt()] {
            assert_eq!(format_real(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(format_real(5.0), "5");
    }
}
