//! The controller: the rotator-frame model it knows ([`model`]), the desired trajectory
//! ([`target`]) and the control law ([`sliding_mode`]).

pub mod model;
pub mod sliding_mode;
pub mod target;

pub use sliding_mode::{disturbance_bound, SlidingModeController};
pub use target::{TargetSample, Targets};

use crate::plant::kinematics::Vector12;

/// One evaluation of the control law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Commanded tensions (N), before any clipping.
    pub tension: Vector12,
    /// Sliding surface s.
    pub surface: Vector12,
    /// Tracking error x - x_d.
    pub error: Vector12,
}
