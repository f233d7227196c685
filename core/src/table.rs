//! The one kind of row every variable table is made of: the core's parameters
//! ([`crate::params::table`]) and outputs ([`crate::sim::table`]), and the FMI layer's own
//! settings, ShipMotion's parameters and the vessel's configuration.
//!
//! A [`Row`] names one scalar of a value `C` (a configuration, or the closed loop's outputs),
//! says what it is (unit, description, causality, variability, kind, range, group) and reaches
//! it through plain function pointers (an index picks the element of an array field). One list
//! of rows drives the FMU's variables and their checks, `Params::set`, the scenario files'
//! names, the trajectory CSV and the docs.
//!
//! Make rows with [`row!`](crate::row) (a field) and [`row_at!`](crate::row_at) (an element of
//! an array field), [`Row::output`] and [`Row::calculated`]. A part of a larger configuration
//! (the sea state, the receiver, the landing task) writes its rows once with
//! [`part_row!`](crate::part_row) and [`part_row_at!`](crate::part_row_at), for any `P` that
//! holds it ([`Part`]): the part itself (a scenario section) or a model's whole configuration
//! (the ShipMotion FMU's parameters).

use std::borrow::Cow;

/// The base type of a row's value (FMI's base types).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// fmi2Real.
    Real,
    /// fmi2Integer (enumerations are integers with a range).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

impl Kind {
    /// The XML element name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    /// Set before initialization ends.
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set by the host at communication points.
    Input,
    /// Computed by the model.
    Output,
    /// Internal, readable.
    Local,
}

impl Causality {
    /// The XML attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points.
    Tunable,
    /// Changes at communication points only.
    Discrete,
    /// Changes continuously.
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// One typed value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// String.
    String(String),
}

impl Value {
    /// Its kind.
    pub fn kind(&self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
            Value::String(_) => Kind::String,
        }
    }

    /// Its kind, by the FMI layer's name for it.
    pub fn var_type(&self) -> Kind {
        self.kind()
    }

    /// The value as a real (flags are 0 or 1, a string is NaN), as written in the trajectory
    /// CSV.
    pub fn as_f64(&self) -> f64 {
        match *self {
            Value::Real(x) => x,
            Value::Integer(i) => f64::from(i),
            Value::Boolean(b) => f64::from(u8::from(b)),
            Value::String(_) => f64::NAN,
        }
    }
}

/// How a row is reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// Read only: an output of the model.
    ReadOnly,
    /// Read and set: a parameter.
    Settable,
    /// Read only, computed from the other rows: a calculated parameter.
    Calculated,
}

/// One scalar of `C`, with its variable's attributes and accessors. The accessors take `C` and
/// the element's index (0 for a field that is no array).
pub struct Row<C> {
    /// Structured name, e.g. `cable[3].tension` (the FMU variable name).
    pub name: Cow<'static, str>,
    /// Unit name as declared in the modelDescription's UnitDefinitions; "" for none.
    pub unit: &'static str,
    /// What it is, with its meaning and frame.
    pub description: Cow<'static, str>,
    /// Its FMI causality.
    pub causality: Causality,
    /// Its FMI variability.
    pub variability: Variability,
    /// The type of its value.
    pub kind: Kind,
    /// Whether it is read only, settable or calculated.
    pub access: Access,
    /// Lowest allowed value, if bounded (checked when set, declared as `min` in the XML).
    pub min: Option<f64>,
    /// Highest allowed value, if bounded (checked when set, declared as `max` in the XML).
    pub max: Option<f64>,
    /// Whether `min` itself is refused (a value that must be positive: the XML's `min` is
    /// inclusive, so the model refuses `min` itself when it validates).
    pub min_exclusive: bool,
    /// The group it belongs to in the docs ("" for the table's own).
    pub group: &'static str,
    /// The element of an array field the accessors pick; 0 otherwise.
    pub at: usize,
    get: Read<C>,
    set: fn(&mut C, usize, Value) -> Result<(), Value>,
}

/// How a row reads its value: as a [`Value`], or, for a Real output, as the number itself
/// (the hosts' hot path, fmi2GetReal on the outputs, without the enum around it).
pub enum Read<C> {
    /// Any kind, as a [`Value`].
    Value(fn(&C, usize) -> Value),
    /// A Real, as the number.
    Real(fn(&C, usize) -> f64),
}

impl<C> Clone for Read<C> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<C> Copy for Read<C> {}

impl<C> Clone for Row<C> {
    fn clone(&self) -> Self {
        Self {
            name: self.name.clone(),
            description: self.description.clone(),
            ..*self
        }
    }
}

impl<C> std::fmt::Debug for Row<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Row")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .field("access", &self.access)
            .finish()
    }
}

/// A row's range when it has none.
pub const NO_RANGE: (Option<f64>, Option<f64>) = (None, None);

/// Why a value was refused for a row: the row's name, the value and what it takes.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {name} = {value}: {rule}")]
pub struct RowError {
    /// The row.
    pub name: String,
    /// The value given, as text.
    pub value: String,
    /// What the row takes.
    pub rule: String,
}

impl<C> Row<C> {
    /// A settable parameter of kind `kind` (use [`row!`](crate::row) or
    /// [`row_at!`](crate::row_at), which write the accessors).
    #[allow(clippy::too_many_arguments)]
    pub const fn new(
        name: &'static str,
        unit: &'static str,
        kind: Kind,
        range: (Option<f64>, Option<f64>),
        description: &'static str,
        get: fn(&C, usize) -> Value,
        set: fn(&mut C, usize, Value) -> Result<(), Value>,
    ) -> Self {
        Self::read_by(name, unit, kind, range, description, Read::Value(get), set)
    }

    /// [`Row::new`] with its reader `get`.
    const fn read_by(
        name: &'static str,
        unit: &'static str,
        kind: Kind,
        range: (Option<f64>, Option<f64>),
        description: &'static str,
        get: Read<C>,
        set: fn(&mut C, usize, Value) -> Result<(), Value>,
    ) -> Self {
        Self {
            name: Cow::Borrowed(name),
            unit,
            description: Cow::Borrowed(description),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            kind,
            access: Access::Settable,
            min: range.0,
            max: range.1,
            min_exclusive: false,
            group: "",
            at: 0,
            get,
            set,
        }
    }

    /// A Real calculated parameter: `get` computes it from `C`.
    pub const fn calculated(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&C, usize) -> Value,
    ) -> Self {
        let mut row = Self::new(
            name,
            unit,
            Kind::Real,
            NO_RANGE,
            description,
            get,
            |_, _, v| Err(v),
        );
        row.causality = Causality::CalculatedParameter;
        row.access = Access::Calculated;
        row
    }

    /// An output of kind `kind`: element `at` of what `get` reads. Reals vary continuously,
    /// the other kinds at communication points.
    pub fn output(
        name: impl Into<Cow<'static, str>>,
        unit: &'static str,
        kind: Kind,
        description: impl Into<Cow<'static, str>>,
        at: usize,
        get: fn(&C, usize) -> Value,
    ) -> Self {
        Self::output_read(name, unit, kind, description, at, Read::Value(get))
    }

    /// An output of kind `kind` read by `get` (a [`Read::Real`] for a Real output is read
    /// without a [`Value`] by [`Row::get_real`]).
    pub fn output_read(
        name: impl Into<Cow<'static, str>>,
        unit: &'static str,
        kind: Kind,
        description: impl Into<Cow<'static, str>>,
        at: usize,
        get: Read<C>,
    ) -> Self {
        debug_assert!(
            kind == Kind::Real || matches!(get, Read::Value(_)),
            "a number is read for a {kind:?} output"
        );
        Self {
            name: name.into(),
            description: description.into(),
            causality: Causality::Output,
            variability: if kind == Kind::Real {
                Variability::Continuous
            } else {
                Variability::Discrete
            },
            access: Access::ReadOnly,
            at,
            ..Self::read_by("", unit, kind, NO_RANGE, "", get, |_, _, v| Err(v))
        }
    }

    /// A settable parameter for element `at` of an array field (use [`row_at!`](crate::row_at)).
    #[allow(clippy::too_many_arguments)]
    pub fn element(
        at: usize,
        name: impl Into<Cow<'static, str>>,
        unit: &'static str,
        kind: Kind,
        range: (Option<f64>, Option<f64>),
        description: impl Into<Cow<'static, str>>,
        get: fn(&C, usize) -> Value,
        set: fn(&mut C, usize, Value) -> Result<(), Value>,
    ) -> Self {
        Self {
            name: name.into(),
            description: description.into(),
            at,
            ..Self::new("", unit, kind, range, "", get, set)
        }
    }

    /// The row made a discrete output that the model writes (read only): for a value a
    /// configuration reports back, such as a port the model bound.
    pub const fn reported(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = Variability::Discrete;
        self.access = Access::ReadOnly;
        self
    }

    /// With the allowed range.
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }

    /// A value that must be finite and greater than 0.
    pub fn positive(mut self) -> Self {
        self.min = Some(0.0);
        self.min_exclusive = true;
        self
    }

    /// A value that must be finite and at least 0.
    pub fn non_negative(mut self) -> Self {
        self.min = Some(0.0);
        self.min_exclusive = false;
        self
    }

    /// In the docs group `group`.
    pub fn group(mut self, group: &'static str) -> Self {
        self.group = group;
        self
    }

    /// Its value in `c`.
    #[inline]
    pub fn get(&self, c: &C) -> Value {
        match self.get {
            Read::Real(real) => Value::Real(real(c, self.at)),
            Read::Value(get) => get(c, self.at),
        }
    }

    /// Its value in `c` when it is a Real, `None` for another kind.
    #[inline]
    pub fn get_real(&self, c: &C) -> Option<f64> {
        match self.get {
            Read::Real(real) => Some(real(c, self.at)),
            Read::Value(get) => match get(c, self.at) {
                Value::Real(x) => Some(x),
                _ => None,
            },
        }
    }

    /// Writes `v` into `c`, unchecked but for its kind: a value of another kind is handed back,
    /// and so is every value for a row that is not settable. [`Row::set_checked`] also checks
    /// the range.
    pub fn set(&self, c: &mut C, v: Value) -> Result<(), Value> {
        if self.access != Access::Settable {
            return Err(v);
        }
        (self.set)(c, self.at, v)
    }

    /// Whether `v` lies within the row's range: a Real must be finite, and within `min` and
    /// `max` where given (above `min` when it is exclusive); a flag or a string always is.
    pub fn in_range(&self, v: &Value) -> bool {
        let x = match *v {
            Value::Real(x) if !x.is_finite() => return false,
            Value::Real(x) => x,
            Value::Integer(i) => f64::from(i),
            Value::Boolean(_) | Value::String(_) => return true,
        };
        let above = |m: f64| if self.min_exclusive { x > m } else { x >= m };
        self.min.is_none_or(above) && self.max.is_none_or(|m| x <= m)
    }

    /// The refusal of `v`, naming the row, the value and its range.
    pub fn range_error(&self, v: &Value) -> RowError {
        let text = match v {
            Value::Real(x) => x.to_string(),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => format!("{s:?}"),
        };
        let open = if self.min_exclusive { "(" } else { "[" };
        let rule = match (self.min, self.max) {
            (Some(lo), Some(hi)) => format!("must be in {open}{lo}, {hi}]"),
            (Some(0.0), None) if self.min_exclusive => "must be finite and positive".to_string(),
            (Some(lo), None) if self.min_exclusive => format!("must be finite and above {lo}"),
            (Some(lo), None) => format!("must be finite and at least {lo}"),
            (None, Some(hi)) => format!("must be finite and at most {hi}"),
            (None, None) => "must be finite".to_string(),
        };
        RowError {
            name: self.name.to_string(),
            value: text,
            rule,
        }
    }

    /// Writes `v` into `c` when it is of the row's kind and within its range.
    pub fn set_checked(&self, c: &mut C, v: Value) -> Result<(), RowError> {
        if !self.in_range(&v) {
            return Err(self.range_error(&v));
        }
        let kind = self.kind;
        self.set(c, v).map_err(|v| RowError {
            name: self.name.to_string(),
            value: format!("{:?}", v),
            rule: format!("takes a {}", kind.name()),
        })
    }

    /// The value `x` read as this row's kind, as a scenario file gives it: an integer takes a
    /// whole number within the row's range, a flag 0 or 1. `Err` says what the row takes.
    pub fn value_from_f64(&self, x: f64) -> Result<Value, String> {
        match self.kind {
            Kind::Real => Ok(Value::Real(x)),
            Kind::Integer => {
                let lo = self.min.unwrap_or(f64::from(i32::MIN));
                let hi = self.max.unwrap_or(f64::from(i32::MAX));
                if x.fract() == 0.0 && (lo..=hi).contains(&x) {
                    Ok(Value::Integer(x as i32))
                } else {
                    Err(format!("must be an integer from {lo} to {hi}"))
                }
            }
            Kind::Boolean if x == 0.0 || x == 1.0 => Ok(Value::Boolean(x == 1.0)),
            Kind::Boolean => Err("must be 0 or 1 (false or true)".into()),
            Kind::String => Err("must be a string".into()),
        }
    }
}

/// Checks every settable row's value in `c` against its range: the first out of range is
/// refused with its name, value and range.
pub fn check_ranges<C>(rows: &[Row<C>], c: &C) -> Result<(), RowError> {
    for row in rows.iter().filter(|r| r.access == Access::Settable) {
        let v = row.get(c);
        if !row.in_range(&v) {
            return Err(row.range_error(&v));
        }
    }
    Ok(())
}

/// A [`Row`] for a field: `row!(Real, "name", "unit", (min, max), "description", |c| c.place)`,
/// where `Real` is the [`Value`] variant of the field's type and `c.place` the field's place in
/// `c`. The place is written once, for the getter and the setter.
#[macro_export]
macro_rules! row {
    ($kind:ident, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident| $place:expr) => {
        $crate::table::Row::new(
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |$c, _| $crate::table::Value::$kind(::core::clone::Clone::clone(&$place)),
            |$c, _, v| match v {
                $crate::table::Value::$kind(x) => {
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

/// A [`Row`] for element `at` of an array field: `row_at!(Real, at, name, "unit", (min, max),
/// description, |c, i| c.array[i])`, where `i` is `at`; `name` and `description` are strings
/// made for the element (`&'static str` or `String`).
#[macro_export]
macro_rules! row_at {
    ($kind:ident, $at:expr, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident, $i:tt| $place:expr) => {
        $crate::table::Row::element(
            $at,
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |$c, $i| $crate::table::Value::$kind(::core::clone::Clone::clone(&$place)),
            |$c, $i, v| match v {
                $crate::table::Value::$kind(x) => {
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

/// A configuration that holds a part `T`: the rows of `T` made with [`part_row!`](crate::part_row)
/// reach it through this, in any `P: Part<T>`. Every `T` is its own part.
pub trait Part<T> {
    /// The part.
    fn part(&self) -> &T;
    /// The part, to set.
    fn part_mut(&mut self) -> &mut T;
}

impl<T> Part<T> for T {
    fn part(&self) -> &T {
        self
    }
    fn part_mut(&mut self) -> &mut T {
        self
    }
}

/// A [`Row`] of a part `T` of any configuration `P:` [`Part<T>`] in scope (the generic
/// parameter must be named `P`): `part_row!(T, Real, "name", "unit", (min, max),
/// "description", |c| c.field)` with `c` the `T`.
#[macro_export]
macro_rules! part_row {
    ($part:ty, $kind:ident, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident| $place:expr) => {
        $crate::table::Row::new(
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |p: &P, _| {
                let $c: &$part = $crate::table::Part::<$part>::part(p);
                $crate::table::Value::$kind(::core::clone::Clone::clone(&$place))
            },
            |p: &mut P, _, v| match v {
                $crate::table::Value::$kind(x) => {
                    let $c: &mut $part = $crate::table::Part::<$part>::part_mut(p);
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

/// A choice among named options, an FMI Integer by its code: its place in [`Choice::ALL`]
/// (0, 1, ...), so that the row's range is the codes ([`Choice::range`]). Make its row with
/// [`part_choice!`](crate::part_choice); a new option is one more entry in `ALL`.
pub trait Choice: Copy + PartialEq + 'static {
    /// Every option, in the order of their codes.
    const ALL: &'static [Self];

    /// Its name, for messages.
    fn name(self) -> &'static str;

    /// Its code.
    fn code(self) -> i32 {
        Self::ALL.iter().position(|&o| o == self).unwrap_or(0) as i32
    }

    /// The option of `code`, if any.
    fn from_code(code: i32) -> Option<Self> {
        usize::try_from(code)
            .ok()
            .and_then(|i| Self::ALL.get(i).copied())
    }

    /// The range of the codes.
    fn range() -> (Option<f64>, Option<f64>) {
        (Some(0.0), Some((Self::ALL.len() - 1) as f64))
    }
}

/// The value of choice `c` (the getter of [`part_choice!`](crate::part_choice)).
pub fn choice_value<T: Choice>(c: &T) -> Value {
    Value::Integer(c.code())
}

/// Sets the choice `place` to the option of the code `v` (the setter of
/// [`part_choice!`](crate::part_choice)): another kind, or a code of no option, is handed back.
pub fn set_choice<T: Choice>(place: &mut T, v: Value) -> Result<(), Value> {
    match v {
        Value::Integer(code) => match T::from_code(code) {
            Some(o) => {
                *place = o;
                Ok(())
            }
            None => Err(v),
        },
        other => Err(other),
    }
}

/// The Integer [`Row`] of a choice ([`Choice`]) of a part `T` of any configuration `P:`
/// [`Part<T>`] in scope: `part_choice!(T, Choice, "name", "description", |c| c.field)`, its
/// range the choice's codes.
#[macro_export]
macro_rules! part_choice {
    ($part:ty, $choice:ty, $name:expr, $desc:expr, |$c:ident| $place:expr) => {
        $crate::table::Row::new(
            $name,
            "",
            $crate::table::Kind::Integer,
            <$choice as $crate::table::Choice>::range(),
            $desc,
            |p: &P, _| {
                let $c: &$part = $crate::table::Part::<$part>::part(p);
                $crate::table::choice_value::<$choice>(&$place)
            },
            |p: &mut P, _, v| {
                let $c: &mut $part = $crate::table::Part::<$part>::part_mut(p);
                $crate::table::set_choice::<$choice>(&mut $place, v)
            },
        )
    };
}

/// [`part_row!`] for element `at` of an array field: `part_row_at!(T, Real, at, name, "unit",
/// (min, max), description, |c, i| c.array[i])`.
#[macro_export]
macro_rules! part_row_at {
    ($part:ty, $kind:ident, $at:expr, $name:expr, $unit:expr, $range:expr, $desc:expr, |$c:ident, $i:tt| $place:expr) => {
        $crate::table::Row::element(
            $at,
            $name,
            $unit,
            $crate::table::Kind::$kind,
            $range,
            $desc,
            |p: &P, $i| {
                let $c: &$part = $crate::table::Part::<$part>::part(p);
                $crate::table::Value::$kind(::core::clone::Clone::clone(&$place))
            },
            |p: &mut P, $i, v| match v {
                $crate::table::Value::$kind(x) => {
                    let $c: &mut $part = $crate::table::Part::<$part>::part_mut(p);
                    $place = x;
                    Ok(())
                }
                other => Err(other),
            },
        )
    };
}

pub use crate::{part_choice, part_row, part_row_at, row, row_at};
