//! The columns of `cablesim`'s trajectory CSV: every output of [`crate::sim::table`], in its
//! order.

use crate::sim::table::output_rows;
use crate::sim::Outputs;

/// The names of the trajectory CSV's columns after `time`: the FMU's output names.
pub fn output_columns() -> Vec<String> {
    output_rows().iter().map(|r| r.meta.name.clone()).collect()
}

/// The values of [`output_columns`] at one instant (flags as 0 or 1).
pub fn output_values(o: &Outputs, out: &mut Vec<f64>) {
    out.clear();
    out.extend(output_rows().iter().map(|r| r.value(o).as_f64()));
}
