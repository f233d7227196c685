//! The columns of `cablesim`'s trajectory CSV: every output of [`crate::sim::table`], in its
//! order.

use crate::sim::table::output_rows;
use crate::sim::Outputs;
use crate::table::Row;
use std::sync::OnceLock;

/// The output rows, built once per process: the runner never runs inside the FMU's library,
/// so this static is never left behind by an unload.
fn rows() -> &'static [Row<Outputs>] {
    static ROWS: OnceLock<Vec<Row<Outputs>>> = OnceLock::new();
    ROWS.get_or_init(output_rows)
}

/// The names of the trajectory CSV's columns after `time`: the FMU's output names.
pub fn output_columns() -> Vec<String> {
    columns_of(rows())
}

/// The columns a table of output rows makes: their names, in order.
pub fn columns_of(rows: &[Row<Outputs>]) -> Vec<String> {
    rows.iter().map(|r| r.name.to_string()).collect()
}

/// The values of [`output_columns`] at one instant (flags as 0 or 1).
pub fn output_values(o: &Outputs, out: &mut Vec<f64>) {
    values_of(rows(), o, out);
}

/// The values of [`columns_of`] at one instant (flags as 0 or 1).
pub fn values_of(rows: &[Row<Outputs>], o: &Outputs, out: &mut Vec<f64>) {
    out.clear();
    out.extend(rows.iter().map(|r| r.get(o).as_f64()));
}
