//! A rotator motion read from a CSV time series (the `csv` rotator of a scenario).

use super::error::ScenarioError;
use crate::rotator::RotatorMotion;
use nalgebra::Vector3;
use std::path::Path;

use crate::names::{
    ROTATOR_ACCS as ACC_NAMES, ROTATOR_AXES as AXIS_NAMES, ROTATOR_RATES as RATE_NAMES,
};

/// A rotator motion time series, interpolated linearly.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionTable {
    time: Vec<f64>,
    /// Per row: pose, rates, accelerations (18 values).
    rows: Vec<[f64; 18]>,
}

impl MotionTable {
    /// Reads a table with a `time` column and rotator input names (module doc).
    pub fn read(path: &Path) -> Result<Self, ScenarioError> {
        let fail = |message: String| ScenarioError::Csv {
            path: path.to_path_buf(),
            message,
        };
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(path)
            .map_err(|e| fail(e.to_string()))?;
        let headers = reader.headers().map_err(|e| fail(e.to_string()))?.clone();
        let find = |name: &str| headers.iter().position(|h| h == name);
        let time_col = find("time").ok_or_else(|| fail("no `time` column".into()))?;
        let mut cols = [None; 18];
        for i in 0..6 {
            cols[i] = find(&format!("rotator.{}", AXIS_NAMES[i]));
            cols[6 + i] = find(&format!("rotator.{}", RATE_NAMES[i]));
            cols[12 + i] = find(&format!("rotator.{}", ACC_NAMES[i]));
        }
        let mut time = Vec::new();
        let mut rows = Vec::new();
        for (line, record) in reader.records().enumerate() {
            let record = record.map_err(|e| fail(e.to_string()))?;
            let value = |col: usize| -> Result<f64, ScenarioError> {
                let text = record.get(col).unwrap_or("");
                let v: f64 = text.parse().map_err(|_| {
                    fail(format!(
                        "row {}: column {:?} = {text:?} is not a number",
                        line + 2,
                        &headers[col]
                    ))
                })?;
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(fail(format!(
                        "row {}: column {:?} is not finite",
                        line + 2,
                        &headers[col]
                    )))
                }
            };
            let t = value(time_col)?;
            if let Some(&last) = time.last() {
                if t <= last {
                    return Err(fail(format!(
                        "row {}: time {t} does not increase (previous {last})",
                        line + 2
                    )));
                }
            }
            let mut row = [0.0; 18];
            for (i, c) in cols.iter().enumerate() {
                if let Some(c) = *c {
                    row[i] = value(c)?;
                }
            }
            time.push(t);
            rows.push(row);
        }
        if time.len() < 2 {
            return Err(fail("needs at least two rows".into()));
        }
        // missing derivatives: central differences of the level below
        for order in 1..3 {
            for i in 0..6 {
                let col = 6 * order + i;
                if cols[col].is_none() {
                    let src = col - 6;
                    let n = time.len();
                    let diffs: Vec<f64> = (0..n)
                        .map(|k| {
                            let (a, b) = (k.saturating_sub(1), (k + 1).min(n - 1));
                            (rows[b][src] - rows[a][src]) / (time[b] - time[a])
                        })
                        .collect();
                    for (row, d) in rows.iter_mut().zip(diffs) {
                        row[col] = d;
                    }
                }
            }
        }
        Ok(Self { time, rows })
    }

    /// The motion at time `t`, interpolated linearly (held at the ends).
    pub fn at(&self, t: f64) -> RotatorMotion {
        let k = self.time.partition_point(|&x| x <= t);
        let row = if k == 0 {
            self.rows[0]
        } else if k >= self.time.len() {
            self.rows[self.time.len() - 1]
        } else {
            let (t0, t1) = (self.time[k - 1], self.time[k]);
            let w = (t - t0) / (t1 - t0);
            let (a, b) = (&self.rows[k - 1], &self.rows[k]);
            std::array::from_fn(|i| a[i] + w * (b[i] - a[i]))
        };
        let v = |o: usize| Vector3::new(row[o], row[o + 1], row[o + 2]);
        RotatorMotion {
            position: v(0),
            attitude: v(3),
            velocity: v(6),
            attitude_rate: v(9),
            acceleration: v(12),
            attitude_acc: v(15),
        }
    }
}
