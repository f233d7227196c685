//! The kinds of rows the per-model variable tables are made of, shared by the core tables
//! ([`crate::params::table`], [`crate::sim::table`]) and the FMI glue that turns them into
//! model variables. A row names one scalar, says what it is, and reaches it through plain
//! function pointers (an index picks the element of an array field), so that one list drives
//! the FMU's value references, `Params::set`, the scenario names, the trajectory CSV and the
//! docs.

/// One scalar value of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    /// A real number.
    Real(f64),
    /// An integer (enumerations are integers).
    Integer(i32),
    /// A flag.
    Boolean(bool),
}

impl Scalar {
    /// The value as a real (flags are 0 or 1), as written in the trajectory CSV.
    pub fn as_f64(self) -> f64 {
        match self {
            Scalar::Real(x) => x,
            Scalar::Integer(i) => f64::from(i),
            Scalar::Boolean(b) => f64::from(u8::from(b)),
        }
    }
}

/// Its unit ("" for none) and what the row means.
#[derive(Debug, Clone, PartialEq)]
pub struct Meta {
    /// Structured name, e.g. `cable[3].tension` (the FMU variable name).
    pub name: String,
    /// Unit name as declared in the modelDescription's UnitDefinitions; "" for none.
    pub unit: &'static str,
    /// What it is, with its meaning and frame.
    pub description: String,
    /// Lowest allowed value, if bounded.
    pub min: Option<f64>,
    /// Highest allowed value, if bounded.
    pub max: Option<f64>,
}

impl Meta {
    /// A row's description without bounds.
    pub fn new(
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Self {
            name: name.into(),
            unit,
            description: description.into(),
            min: None,
            max: None,
        }
    }

    /// With the allowed range.
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
}
