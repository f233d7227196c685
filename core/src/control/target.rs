//! The desired trajectory in A: one sample (x_d, x_dot_d, x_ddot_d) and its extrapolation over a
//! step.

use crate::plant::kinematics::Vector12;

/// The desired trajectory at one instant, in A: x_d, x_dot_d, x_ddot_d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetSample {
    /// Desired coordinates x_d.
    pub x: Vector12,
    /// Desired rates.
    pub v: Vector12,
    /// Desired accelerations.
    pub a: Vector12,
}

/// The targets in A over a step: x_d, x_dot_d and x_ddot_d at the step's start, extrapolated
/// with constant acceleration inside the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Targets {
    /// Time the sample refers to (s).
    pub t0: f64,
    /// The sample at `t0`.
    pub sample: TargetSample,
}

impl Targets {
    /// A fixed set point.
    pub fn set_point(x: Vector12) -> Self {
        Self {
            t0: 0.0,
            sample: TargetSample {
                x,
                v: Vector12::zeros(),
                a: Vector12::zeros(),
            },
        }
    }

    /// The desired trajectory at time `t`.
    #[inline]
    pub fn at(&self, t: f64) -> TargetSample {
        let tau = t - self.t0;
        let s = &self.sample;
        if tau == 0.0 || (s.v.iter().all(|&v| v == 0.0) && s.a.iter().all(|&a| a == 0.0)) {
            return *s;
        }
        TargetSample {
            x: s.x + s.v * tau + s.a * (0.5 * tau * tau),
            v: s.v + s.a * tau,
            a: s.a,
        }
    }
}
