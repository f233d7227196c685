//! What the three models' variable tables share: where each variable lives ([`Tables`], one
//! slot per value reference, built with [`Builder`]) and a model's own parameters as [`Row`]s,
//! each one field of the model's configuration with its variable's attributes and accessors.
//!
//! The robot's FMU settings, the Vessel's and the ShipMotion's parameters are rows. The
//! robot's core parameters and outputs have tables of their own
//! ([`cablerobot_core::params::table`], [`cablerobot_core::sim::table`]), shared with
//! `cablesim`, which knows nothing of FMI.

use super::model::{ModelError, ModelInfo};
use super::state::{Reader, StateError, Writer};
use super::variables::{Initial, Kind, Value, Variable, VariableTable};
pub(crate) use cablerobot_core::table::{row, row_at, Access, Row, NO_RANGE};
use std::sync::Arc;

/// A model's variable table and, per value reference, where the variable lives (`S`, the
/// model's own slot type).
pub(crate) struct Tables<S> {
    /// The model description, shared with the instances ([`crate::fmi::model::Model::info`]).
    pub(crate) info: Arc<ModelInfo>,
    pub(crate) slots: Vec<S>,
}

impl<S> std::fmt::Debug for Tables<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Tables")
            .field("model", &self.info.model_identifier)
            .field("slots", &self.slots.len())
            .finish_non_exhaustive()
    }
}

impl<S> Tables<S> {
    /// Where variable `vr` lives.
    #[inline]
    pub(crate) fn slot(&self, vr: u32) -> Result<&S, ModelError> {
        self.slots
            .get(vr as usize)
            .ok_or(ModelError::UnknownReference(vr))
    }

    /// The name of variable `vr`, for messages.
    pub(crate) fn name(&self, vr: u32) -> String {
        self.info.table.name(vr)
    }

    /// The refusal of a value of type `given` for variable `vr` (of another type).
    #[cold]
    pub(crate) fn wrong_type(&self, vr: u32, given: Kind) -> ModelError {
        ModelError::WrongType {
            name: self.name(vr),
            wanted: given,
            actual: self.info.table.get(vr).map_or(given, |v| v.var_type),
        }
    }

    /// The refusal of a value for variable `vr`, which no call sets (an output or a calculated
    /// parameter).
    #[cold]
    pub(crate) fn not_settable(&self, vr: u32) -> ModelError {
        ModelError::NotSettable(self.name(vr))
    }

    /// Sets `row`, the parameter of variable `vr`, in `c`: a calculated parameter is refused
    /// as not settable, a value of another type as such.
    pub(crate) fn set_row<C>(
        &self,
        vr: u32,
        row: &Row<C>,
        c: &mut C,
        v: Value,
    ) -> Result<(), ModelError> {
        if row.access != Access::Settable {
            return Err(self.not_settable(vr));
        }
        row.set(c, v).map_err(|v| self.wrong_type(vr, v.var_type()))
    }
}

/// [`Tables`] under construction: each variable added with its slot, so the two cannot go out
/// of step.
pub(crate) struct Builder<S> {
    vars: Vec<(Variable, S)>,
}

impl<S> Builder<S> {
    /// No variables yet.
    pub(crate) fn new() -> Self {
        Self { vars: Vec::new() }
    }

    /// The next variable and where it lives. Its value reference is given by
    /// [`Builder::finish`].
    pub(crate) fn add(&mut self, v: Variable, slot: S) {
        self.vars.push((v, slot));
    }

    /// The finished tables, with the model description `info` makes of the variable table.
    ///
    /// Value references are pinned, not positions: a variable named in `pins` (the model's
    /// released value references, [`Pins`]) keeps its reference; every other variable gets the
    /// next free one after the highest pinned, in the order it was added. The table is kept in
    /// value-reference order, which is also the order of `ModelVariables` in the XML.
    ///
    /// Panics (a programming error that every test catches) when a pinned variable is gone:
    /// removing a released variable is a major version change, and its reference stays taken.
    pub(crate) fn finish(
        self,
        pins: &Pins,
        info: impl FnOnce(VariableTable) -> ModelInfo,
    ) -> Tables<S> {
        let mut next = pins.next();
        let mut numbered: Vec<(u32, Variable, S)> = self
            .vars
            .into_iter()
            .map(|(v, s)| {
                let vr = pins.get(&v.name).unwrap_or_else(|| {
                    next += 1;
                    next - 1
                });
                (vr, v, s)
            })
            .collect();
        numbered.sort_by_key(|(vr, ..)| *vr);
        let mut table = VariableTable::new();
        let mut slots = Vec::with_capacity(numbered.len());
        for (vr, v, s) in numbered {
            let name = v.name.clone();
            let got = table.add(v);
            assert!(
                got == vr,
                "{}: variable {name} has the pinned value reference {vr}, but the table is dense \
                 up to {got}: a released variable is missing (removing one is a major version \
                 change; see docs/fmi.md)",
                pins.model
            );
            slots.push(s);
        }
        Tables {
            info: Arc::new(info(table)),
            slots,
        }
    }
}

/// A model's released value references: the `vr name` lines of
/// `modelDescription/value-references/<model>.txt`, one per variable of the last release.
/// New variables are appended to that file when a version is released (docs/fmi.md).
#[derive(Debug)]
pub(crate) struct Pins {
    model: &'static str,
    by_name: std::collections::HashMap<&'static str, u32>,
}

impl Pins {
    /// The pins of `model` from the text of its file (`#` starts a comment line). Panics on a
    /// malformed line or a reference given twice: the file is committed and tested.
    pub(crate) fn parse(model: &'static str, text: &'static str) -> Self {
        let mut by_name = std::collections::HashMap::new();
        let mut taken = std::collections::HashSet::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let (vr, name) = line
                .split_once(char::is_whitespace)
                .and_then(|(vr, name)| Some((vr.parse::<u32>().ok()?, name.trim())))
                .unwrap_or_else(|| panic!("{model} value references, line {}: {line:?}", n + 1));
            assert!(
                taken.insert(vr),
                "{model}: value reference {vr} pinned twice"
            );
            assert!(
                by_name.insert(name, vr).is_none(),
                "{model}: {name} pinned twice"
            );
        }
        Self { model, by_name }
    }

    /// The pinned reference of `name`.
    fn get(&self, name: &str) -> Option<u32> {
        self.by_name.get(name).copied()
    }

    /// The first reference after every pinned one.
    fn next(&self) -> u32 {
        self.by_name.values().max().map_or(0, |m| m + 1)
    }
}

/// A [`Row`] as a model variable.
pub(crate) trait RowVariable<C> {
    /// The row's variable; a parameter starts at its value in `defaults`.
    fn variable(&self, defaults: &C) -> Variable;
}

impl<C> RowVariable<C> for Row<C> {
    fn variable(&self, defaults: &C) -> Variable {
        let start = (self.access == Access::Settable).then(|| self.get(defaults));
        declare(self, start)
    }
}

/// An output row's variable (outputs have no start value).
pub(crate) fn output_variable<C>(row: &Row<C>) -> Variable {
    declare(row, None)
}

fn declare<C>(row: &Row<C>, start: Option<Value>) -> Variable {
    let name = row.name.clone().into_owned();
    let mut v = match row.kind {
        Kind::Real => Variable::real(name, row.causality),
        Kind::Integer => Variable::integer(name, row.causality),
        Kind::Boolean => Variable::boolean(name, row.causality),
        Kind::String => Variable::string(name, row.causality),
    };
    v.variability = row.variability;
    if row.access == Access::Calculated {
        v = v.initial(Initial::Calculated);
    }
    if let Some(start) = start {
        v = v.start(start);
    }
    let v = v
        .range(row.min, row.max)
        .describe(row.description.clone().into_owned());
    if row.unit.is_empty() {
        v
    } else {
        v.unit(row.unit)
    }
}

/// Writes the values in `c` of the settable `rows`, in order (an FMU state's parameters).
pub(crate) fn save<'r, C: 'r>(rows: impl IntoIterator<Item = &'r Row<C>>, c: &C, w: &mut Writer) {
    for row in rows.into_iter().filter(|r| r.access == Access::Settable) {
        w.value(&row.get(c));
    }
}

/// Reads what [`save`] wrote of the same `rows` into `c`, each value of its row's type.
pub(crate) fn restore<'r, C: 'r>(
    rows: impl IntoIterator<Item = &'r Row<C>>,
    c: &mut C,
    r: &mut Reader<'_>,
) -> Result<(), StateError> {
    for row in rows.into_iter().filter(|r| r.access == Access::Settable) {
        let v = r.value(row.get(c).var_type())?;
        row.set(c, v).map_err(|_| {
            StateError::Invalid(format!(
                "internal: {} refused a value of its own type",
                row.name
            ))
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::Causality;

    #[test]
    fn pinned_references_stay_and_new_variables_get_new_ones() {
        let pins = Pins::parse("M", "# released\n0 a\n1 b\n");
        let mut t = Builder::new();
        // A new variable added first, and the released ones in another order.
        t.add(Variable::real("new", Causality::Output), 'n');
        t.add(Variable::real("b", Causality::Output), 'b');
        t.add(Variable::real("a", Causality::Output), 'a');
        let t = t.finish(&pins, |table| {
            ModelInfo::new("M", "", table, (0.0, 1.0, 0.1), false)
        });
        let vr = |n| t.info.table.vr(n);
        assert_eq!((vr("a"), vr("b"), vr("new")), (0, 1, 2));
        // Each slot stays with its variable.
        assert_eq!((t.slot(0).unwrap(), t.slot(2).unwrap()), (&'a', &'n'));
    }

    #[test]
    #[should_panic(expected = "a released variable is missing")]
    fn a_released_variable_cannot_disappear() {
        let pins = Pins::parse("M", "0 a\n1 b\n");
        let mut t = Builder::new();
        t.add(Variable::real("b", Causality::Output), ());
        let _ = t.finish(&pins, |table| {
            ModelInfo::new("M", "", table, (0.0, 1.0, 0.1), false)
        });
    }

    #[derive(Debug, Default, PartialEq)]
    struct Config {
        mass: f64,
        count: i32,
        on: bool,
        path: String,
        point: [f64; 3],
    }

    fn rows() -> Vec<Row<Config>> {
        let mut rows: Vec<Row<Config>> = vec![
            row!(Real, "mass", "kg", (Some(0.0), None), "Mass", |c| c.mass),
            row!(Integer, "count", "", (Some(1.0), Some(9.0)), "Count", |c| c
                .count),
            row!(Boolean, "on", "", NO_RANGE, "On", |c| c.on),
            row!(String, "path", "", NO_RANGE, "Path", |c| c.path),
            Row::calculated("twice", "kg", "Twice the mass", |c, _| {
                Value::Real(2.0 * c.mass)
            }),
        ];
        for i in 0..3 {
            let (name, what) = (format!("point.{i}"), format!("Point, axis {i}"));
            rows.push(row_at!(Real, i, name, "m", NO_RANGE, what, |c, i| c.point[i]));
        }
        rows
    }

    #[test]
    fn rows_get_set_and_refuse_another_type() {
        let rows = rows();
        let mut c = Config::default();
        rows[0].set(&mut c, Value::Real(2.5)).unwrap();
        rows[6].set(&mut c, Value::Real(-1.0)).unwrap();
        assert_eq!((c.mass, c.point), (2.5, [0.0, -1.0, 0.0]));
        assert_eq!(rows[4].get(&c), Value::Real(5.0));
        assert_eq!(rows[1].set(&mut c, Value::Real(1.0)), Err(Value::Real(1.0)));
        assert_eq!(rows[4].set(&mut c, Value::Real(1.0)), Err(Value::Real(1.0)));
        assert_eq!(rows[7].variable(&c).name, "point.2");
    }

    #[test]
    fn tables_refuse_a_calculated_parameter_as_not_settable_and_another_type_by_name() {
        let rows = rows();
        let d = Config::default();
        let mut t = Builder::new();
        for (i, row) in rows.iter().enumerate() {
            t.add(row.variable(&d), i);
        }
        let t = t.finish(&Pins::parse("T", ""), |table| {
            ModelInfo::new("T", "rows", table, (0.0, 1.0, 0.1), false)
        });
        let mut c = Config::default();
        let set = |c: &mut Config, vr: u32, v: Value| {
            let row = &rows[*t.slot(vr).unwrap()];
            t.set_row(vr, row, c, v)
        };
        assert_eq!(set(&mut c, 0, Value::Real(3.0)), Ok(()));
        assert_eq!(c.mass, 3.0);
        assert_eq!(
            set(&mut c, 4, Value::Real(1.0)),
            Err(ModelError::NotSettable("twice".into()))
        );
        assert_eq!(
            set(&mut c, 1, Value::Real(1.0)),
            Err(ModelError::WrongType {
                name: "count".into(),
                wanted: Kind::Real,
                actual: Kind::Integer
            })
        );
        assert_eq!(t.slot(99).unwrap_err(), ModelError::UnknownReference(99));
    }

    #[test]
    fn variables_carry_the_rows_attributes() {
        let rows = rows();
        let d = Config {
            count: 3,
            ..Config::default()
        };
        let count = rows[1].variable(&d);
        assert_eq!(
            (count.var_type, count.causality, count.start.clone()),
            (Kind::Integer, Causality::Parameter, Some(Value::Integer(3)))
        );
        assert_eq!((count.min, count.max), (Some(1.0), Some(9.0)));
        let twice = rows[4].variable(&d);
        assert_eq!(
            (twice.causality, twice.start, twice.unit),
            (Causality::CalculatedParameter, None, Some("kg"))
        );
        assert_eq!(rows[7].variable(&d).description, "Point, axis 2");
    }

    #[test]
    fn save_and_restore_round_trip_and_refuse_a_short_blob() {
        let rows = rows();
        let c = Config {
            mass: 1.5,
            count: 7,
            on: true,
            path: "a.mcap".into(),
            point: [1.0, 2.0, 3.0],
        };
        let mut w = Writer::new();
        save(&rows, &c, &mut w);
        let bytes = w.into_bytes();
        let mut back = Config::default();
        restore(&rows, &mut back, &mut Reader::new(&bytes)).unwrap();
        assert_eq!(back, c);
        let mut short = Config::default();
        assert!(restore(
            &rows,
            &mut short,
            &mut Reader::new(&bytes[..bytes.len() - 1])
        )
        .is_err());
    }
}
