//! The landing predictor: an autoregressive model of one channel of the relative deck motion,
//! fitted online by least squares to that channel's past samples only (it never sees the wave
//! components), and iterated forward to forecast it.
//!
//! The samples are taken at [`RATE`] on the grid t_k = k / RATE; the model is fitted to the
//! last [`WINDOW`] of them (60 s), its order is [`ORDER`] (4 s of lags):
//!
//! ```text
//! y_k = x_k - mean (the window's),   y_k = a_1 y_{k-1} + ... + a_p y_{k-p} + e_k
//! a   = argmin sum_k e_k^2 + lambda |a|^2          (lambda = 1e-9 of the mean lag variance)
//! ```
//!
//! The tiny ridge term only makes the normal equations solvable on a record with fewer
//! independent motions than lags (a pure sinusoid satisfies an AR(2) exactly, so its p x p
//! normal matrix has rank 2); on a sea record it changes nothing measurable. A forecast iterates
//! the recursion from the last `p` samples with the future errors set to zero. Its figures on
//! sea state 4 are in docs/studies/landing/ (`cargo test --test suite
//! ship_to_ship::the_landing_predictor -- --nocapture` prints them).

use nalgebra::{DMatrix, DVector};

/// Sampling rate of the relative deck motion (Hz).
pub const RATE: f64 = 4.0;

/// Sampling interval (s), 1 / [`RATE`].
pub const STEP: f64 = 1.0 / RATE;

/// Samples the model is fitted to: the last 60 s.
pub const WINDOW: usize = 240;

/// The model's order: 4 s of lags, about half the peak wave period of sea state 4.
pub const ORDER: usize = 16;

/// An autoregressive model of one channel, fitted to a window of its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct ArModel {
    /// The window's mean, the level the model works around.
    mean: f64,
    /// a_1 .. a_p: a_i multiplies the sample i steps back.
    coef: Vec<f64>,
}

impl ArModel {
    /// The model of order `order` fitted to `history` (evenly spaced, oldest first). `None`
    /// when the history is shorter than `2 order + 1` samples, not finite, or the fit fails.
    pub fn fit(history: &[f64], order: usize) -> Option<Self> {
        let n = history.len();
        if order == 0 || n < 2 * order + 1 || history.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let mean = history.iter().sum::<f64>() / n as f64;
        let y: Vec<f64> = history.iter().map(|x| x - mean).collect();
        let mut g = DMatrix::<f64>::zeros(order, order);
        let mut b = DVector::<f64>::zeros(order);
        for k in order..n {
            for i in 0..order {
                let yi = y[k - 1 - i];
                b[i] += yi * y[k];
                for j in 0..=i {
                    g[(i, j)] += yi * y[k - 1 - j];
                }
            }
        }
        for i in 0..order {
            for j in 0..i {
                g[(j, i)] = g[(i, j)];
            }
        }
        let scale = g.trace() / order as f64;
        if scale == 0.0 {
            // a constant record: the forecast is the constant
            return Some(Self {
                mean,
                coef: vec![0.0; order],
            });
        }
        for i in 0..order {
            g[(i, i)] += 1e-9 * scale;
        }
        let a = g.cholesky()?.solve(&b);
        a.iter().all(|v| v.is_finite()).then(|| Self {
            mean,
            coef: a.iter().copied().collect(),
        })
    }

    /// The forecasts 1, 2, ..., `steps` samples after the last of `history` (the record the
    /// model was fitted to, or a later one of the same channel; at least `order` samples).
    pub fn forecast(&self, history: &[f64], steps: usize) -> Vec<f64> {
        let p = self.coef.len();
        let mut y: Vec<f64> = history[history.len().saturating_sub(p)..]
            .iter()
            .map(|x| x - self.mean)
            .collect();
        let start = y.len();
        for _ in 0..steps {
            let k = y.len();
            let next: f64 = self
                .coef
                .iter()
                .enumerate()
                .filter(|(i, _)| *i < k)
                .map(|(i, a)| a * y[k - 1 - i])
                .sum();
            y.push(next);
        }
        y[start..].iter().map(|v| v + self.mean).collect()
    }
}

/// The value at `s` steps ahead (fractional) of a forecast `ahead` (1, 2, ... steps) of a
/// record whose last sample is `now`: linear between the samples; 0 steps is `now`.
pub fn at_steps(now: f64, ahead: &[f64], s: f64) -> f64 {
    let s = s.max(0.0);
    let i = s.floor() as usize;
    let value = |j: usize| {
        if j == 0 {
            now
        } else {
            ahead[(j - 1).min(ahead.len() - 1)]
        }
    };
    let f = s - i as f64;
    let v0 = value(i);
    if f == 0.0 {
        v0
    } else {
        v0 + f * (value(i + 1) - v0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sinusoid_is_forecast_exactly_and_a_constant_stays() {
        let w = 0.7;
        let x: Vec<f64> = (0..WINDOW)
            .map(|k| 0.3 + (w * k as f64 * STEP + 0.4).sin())
            .collect();
        let m = ArModel::fit(&x, ORDER).unwrap();
        let f = m.forecast(&x, 32);
        for (j, v) in f.iter().enumerate() {
            let t = (WINDOW + j) as f64 * STEP;
            let truth = 0.3 + (w * t + 0.4).sin();
            assert!((v - truth).abs() < 1e-3, "{j}: {v} vs {truth}");
        }
        let c = ArModel::fit(&[2.0; 40], 4).unwrap();
        assert_eq!(c.forecast(&[2.0; 40], 3), [2.0, 2.0, 2.0]);
        assert!(ArModel::fit(&[1.0; 8], 4).is_none());
        assert_eq!(at_steps(1.0, &[2.0, 4.0], 1.5), 3.0);
        assert_eq!(at_steps(1.0, &[2.0, 4.0], 0.5), 1.5);
    }
}
