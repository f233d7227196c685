//! What the closed loop reports at one instant: the FMU's outputs.

use super::{ContactOutputs, DriveOutputs};
use crate::control::allocation::Residuals;
use crate::control::TargetSample;
use crate::plant::kinematics::{Vector12, CABLES};
use crate::rotator::RotatorMotion;
use nalgebra::Vector3;

/// Everything the simulation reports at one instant: the FMU's outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    /// Simulation time (s).
    pub time: f64,
    /// Tension applied by the plant (N), in [tension_min, tension_max].
    pub tension: [f64; CABLES],
    /// Tension the controller asked for (N).
    pub tension_cmd: [f64; CABLES],
    /// Cable lengths (m).
    pub length: [f64; CABLES],
    /// Cable length rates (m/s).
    pub length_rate: [f64; CABLES],
    /// Commanded tension below tension_min.
    pub slack: [bool; CABLES],
    /// Commanded tension above tension_max.
    pub saturated: [bool; CABLES],
    /// x = [x_b, Psi_b, x_c, Psi_c] in A.
    pub x: Vector12,
    /// dx/dt (Euler angle rates for the angles).
    pub x_dot: Vector12,
    /// O_C in N (north, east, down).
    pub effector_ned: Vector3<f64>,
    /// The cables' force on the rotator, in N (N).
    pub rotator_force: Vector3<f64>,
    /// The cables' moment on the rotator about O_A, in N (N m).
    pub rotator_moment: Vector3<f64>,
    /// Tracking error x - x_d.
    pub error: Vector12,
    /// The control law's 12-row signal ([`crate::control::Demand::signal`]; the sliding
    /// surface s of Eq. 27 for both laws of `control.law`), at this state and memory.
    pub signal: Vector12,
    /// The rotator's motion at this instant.
    pub rotator: RotatorMotion,
    /// The desired trajectory at this instant.
    pub target: TargetSample,
    /// Control evaluations in the last step whose command was below tension_min, summed over
    /// cables (0 before the first step).
    pub slack_count: u32,
    /// The same above tension_max.
    pub saturated_count: u32,
    /// Least T - tension_min over the cables' commanded tensions (N; negative: slack).
    pub tension_margin_low: f64,
    /// Least tension_max - T over the cables' commanded tensions (N; negative: saturated).
    pub tension_margin_high: f64,
    /// The wrench residual per priority level of the applied tensions (N, N m).
    pub residual: Residuals,
    /// The feasible allocation's bounds bound at an evaluation of the last step (or at this
    /// instant).
    pub allocation_active: bool,
    /// Control evaluations in the last step where the allocation's bounds bound.
    pub allocation_count: u32,
    /// The cables' stretch and the winches' payout, speed, torque, power and limits.
    pub drive: DriveOutputs,
    /// `control.governor_active`: the governed set point differs from the given one, or a
    /// bound shaped it at the last sample.
    pub governor_active: bool,
    /// `control.governor_reason`: what shaped it (bits, [`crate::control::governor`]).
    pub governor_reason: u8,
    /// The governed end-effector set point less the given one (x, y, z, roll, pitch, yaw in A).
    pub governor_offset: crate::plant::kinematics::Vector6,
    /// Its rate.
    pub governor_offset_rate: crate::plant::kinematics::Vector6,
    /// The load's contact with the deck (`contact.*`; zero without contact).
    pub contact: ContactOutputs,
}

/// Euclidean norm computed without overflow: scaled by the largest component, so that huge
/// but finite errors (a target 1e300 m away) give a finite norm.
fn scaled_norm(v: &Vector12) -> f64 {
    let m = v.amax();
    if m == 0.0 || !m.is_finite() {
        m
    } else {
        m * (v / m).norm()
    }
}

impl Outputs {
    /// Norm of the position and attitude tracking error.
    pub fn error_norm(&self) -> f64 {
        scaled_norm(&self.error)
    }
    /// The error from the set point given (`target.*`), not the one the law tracks: the same
    /// as [`Self::error`] unless the governor moved the set point (`control.governor`).
    pub fn given_error(&self) -> Vector12 {
        let mut e = self.error;
        crate::control::governor::shift(&mut e, &self.governor_offset);
        e
    }

    /// The rate of [`Self::given_error`].
    pub fn given_error_rate(&self) -> Vector12 {
        let mut e = self.x_dot - self.target.v;
        crate::control::governor::shift(&mut e, &self.governor_offset_rate);
        e
    }

    /// The set point given, x_d less the governor's offset.
    pub fn given_target_x(&self) -> Vector12 {
        let mut x = self.target.x;
        crate::control::governor::shift(&mut x, &(-self.governor_offset));
        x
    }

    /// Norm of the control law's signal (`control.surface_norm`).
    pub fn signal_norm(&self) -> f64 {
        scaled_norm(&self.signal)
    }
}

/// Outputs of nothing yet, at time `t` (replaced by the first evaluation).
pub(crate) fn blank_outputs(t: f64) -> Outputs {
    Outputs {
        time: t,
        tension: [0.0; CABLES],
        tension_cmd: [0.0; CABLES],
        length: [0.0; CABLES],
        length_rate: [0.0; CABLES],
        slack: [false; CABLES],
        saturated: [false; CABLES],
        x: Vector12::zeros(),
        x_dot: Vector12::zeros(),
        effector_ned: Vector3::zeros(),
        rotator_force: Vector3::zeros(),
        rotator_moment: Vector3::zeros(),
        error: Vector12::zeros(),
        signal: Vector12::zeros(),
        rotator: RotatorMotion::at_rest(),
        target: TargetSample {
            x: Vector12::zeros(),
            v: Vector12::zeros(),
            a: Vector12::zeros(),
        },
        slack_count: 0,
        saturated_count: 0,
        tension_margin_low: 0.0,
        tension_margin_high: 0.0,
        residual: Residuals::default(),
        allocation_active: false,
        allocation_count: 0,
        drive: DriveOutputs::default(),
        governor_active: false,
        governor_reason: 0,
        governor_offset: crate::plant::kinematics::Vector6::zeros(),
        governor_offset_rate: crate::plant::kinematics::Vector6::zeros(),
        contact: ContactOutputs::default(),
    }
}
