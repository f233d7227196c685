//! The rotator's rates and accelerations when a host gives only its pose: where they come from
//! ([`DerivativeSource`]) and the estimate from the pose at the last communication points
//! ([`History`], [`estimate`]).

#![allow(clippy::needless_range_loop)] // one index runs over the six axes of several arrays

/// How the rotator's rates and accelerations are obtained (`rotator.derivatives`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DerivativeSource {
    /// 0: the rate and acceleration inputs as given (zero when not connected).
    Inputs = 0,
    /// 1: from `fmi2SetRealInputDerivatives` on the pose inputs (orders 1 and 2).
    InputDerivatives = 1,
    /// 2: estimated from the pose inputs at the last three communication points (finite
    /// differences of the quadratic through them).
    History = 2,
    /// 3 (default): per axis, the rate/acceleration inputs when the host has set either,
    /// else input derivatives when set, else the pose history.
    Auto = 3,
}

impl DerivativeSource {
    /// The source with this code; an unknown code is [`Self::Auto`].
    pub fn from_i32(v: i32) -> Self {
        match v {
            0 => Self::Inputs,
            1 => Self::InputDerivatives,
            2 => Self::History,
            _ => Self::Auto,
        }
    }
}

/// The pose inputs at the last (up to) three communication points, times increasing.
#[derive(Debug, Clone, Copy, Default)]
pub struct History {
    pts: [(f64, [f64; 6]); 3],
    len: usize,
}

impl History {
    /// The points held, oldest first.
    pub fn points(&self) -> &[(f64, [f64; 6])] {
        &self.pts[..self.len]
    }

    /// Adds the pose at `t`, dropping points at or after `t` (a restart or a repeated point).
    pub fn push(&mut self, t: f64, pose: [f64; 6]) {
        while self.len > 0 {
            let tl = self.pts[self.len - 1].0;
            if tl < t && (t - tl) > 1e-12 * t.abs().max(1.0) {
                break;
            }
            self.len -= 1;
        }
        if self.len == 3 {
            self.pts.rotate_left(1);
            self.len = 2;
        }
        self.pts[self.len] = (t, pose);
        self.len += 1;
    }
}

/// Rates and accelerations at the newest point of `h` (up to 3 points, times increasing) from
/// the quadratic through them.
pub fn estimate(h: &[(f64, [f64; 6])]) -> ([f64; 6], [f64; 6]) {
    let mut v = [0.0; 6];
    let mut a = [0.0; 6];
    match h.len() {
        2 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            for j in 0..6 {
                v[j] = (p1[j] - p0[j]) / (t1 - t0);
            }
        }
        3 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            let (t2, p2) = h[2];
            for j in 0..6 {
                let d01 = (p1[j] - p0[j]) / (t1 - t0);
                let d12 = (p2[j] - p1[j]) / (t2 - t1);
                let d012 = (d12 - d01) / (t2 - t0);
                a[j] = 2.0 * d012;
                v[j] = d12 + d012 * (t2 - t1);
            }
        }
        _ => {}
    }
    (v, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_estimate_is_exact_for_a_quadratic() {
        let p = |t: f64| [0.0, 0.0, 1.0 + 2.0 * t + 1.5 * t * t, 0.0, 0.0, 0.0];
        let h = [(0.0, p(0.0)), (0.1, p(0.1)), (0.25, p(0.25))];
        let (v, a) = estimate(&h);
        assert!((v[2] - (2.0 + 3.0 * 0.25)).abs() < 1e-12);
        assert!((a[2] - 3.0).abs() < 1e-12);
    }
}
