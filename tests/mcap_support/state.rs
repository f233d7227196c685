//! An independent reading of `/state` for the tests: the message `cablerobot.State` written
//! out by hand as prost structs, and filled from the outputs field by field. The logger derives
//! its message from the output rows (`core/src/log/state.rs`); these structs decode what it writes
//! and must agree with it, field for field and bit for bit.

#![allow(dead_code, missing_docs)]

use cablerobot::sim::Outputs;
use prost::Message;

/// Pose and rates of a platform (B or C) in A: x, y, z (m), zyx Euler roll, pitch, yaw (rad),
/// and their time derivatives (m/s, rad/s; Euler angle rates).
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Platform {
    #[prost(double, tag = "1")]
    pub x: f64,
    #[prost(double, tag = "2")]
    pub y: f64,
    #[prost(double, tag = "3")]
    pub z: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_x: f64,
    #[prost(double, tag = "8")]
    pub v_y: f64,
    #[prost(double, tag = "9")]
    pub v_z: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
}

/// A desired trajectory sample for one platform in A: pose, rates and accelerations.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Target {
    #[prost(double, tag = "1")]
    pub x: f64,
    #[prost(double, tag = "2")]
    pub y: f64,
    #[prost(double, tag = "3")]
    pub z: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_x: f64,
    #[prost(double, tag = "8")]
    pub v_y: f64,
    #[prost(double, tag = "9")]
    pub v_z: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
    #[prost(double, tag = "13")]
    pub a_x: f64,
    #[prost(double, tag = "14")]
    pub a_y: f64,
    #[prost(double, tag = "15")]
    pub a_z: f64,
    #[prost(double, tag = "16")]
    pub roll_acc: f64,
    #[prost(double, tag = "17")]
    pub pitch_acc: f64,
    #[prost(double, tag = "18")]
    pub yaw_acc: f64,
}

/// The rotator's motion in N, named as the FMU's `rotator.*` inputs.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Rotator {
    #[prost(double, tag = "1")]
    pub north: f64,
    #[prost(double, tag = "2")]
    pub east: f64,
    #[prost(double, tag = "3")]
    pub down: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_north: f64,
    #[prost(double, tag = "8")]
    pub v_east: f64,
    #[prost(double, tag = "9")]
    pub v_down: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
    #[prost(double, tag = "13")]
    pub a_north: f64,
    #[prost(double, tag = "14")]
    pub a_east: f64,
    #[prost(double, tag = "15")]
    pub a_down: f64,
    #[prost(double, tag = "16")]
    pub roll_acc: f64,
    #[prost(double, tag = "17")]
    pub pitch_acc: f64,
    #[prost(double, tag = "18")]
    pub yaw_acc: f64,
}

/// A vector in N: north, east, down.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Ned {
    #[prost(double, tag = "1")]
    pub north: f64,
    #[prost(double, tag = "2")]
    pub east: f64,
    #[prost(double, tag = "3")]
    pub down: f64,
}

/// One logged step: the FMU's outputs and inputs at one communication point.
#[derive(Clone, PartialEq, Message, serde::Serialize)]
pub struct State {
    /// Simulation time (s).
    #[prost(double, tag = "1")]
    pub time: f64,
    /// Rotator motion inputs, in N.
    #[prost(message, optional, tag = "2")]
    pub rotator: Option<Rotator>,
    /// Desired trajectory of B in A.
    #[prost(message, optional, tag = "3")]
    pub target_spreader: Option<Target>,
    /// Desired trajectory of C in A.
    #[prost(message, optional, tag = "4")]
    pub target_effector: Option<Target>,
    /// Applied tensions (N), cable 1..12 at index 0..11.
    #[prost(double, repeated, tag = "5")]
    pub tension: Vec<f64>,
    /// Commanded tensions (N).
    #[prost(double, repeated, tag = "6")]
    pub tension_cmd: Vec<f64>,
    /// Cable lengths (m).
    #[prost(double, repeated, tag = "7")]
    pub length: Vec<f64>,
    /// Cable length rates (m/s).
    #[prost(double, repeated, tag = "8")]
    pub length_rate: Vec<f64>,
    /// Commanded tension below tension_min.
    #[prost(bool, repeated, tag = "9")]
    pub slack: Vec<bool>,
    /// Commanded tension above tension_max.
    #[prost(bool, repeated, tag = "10")]
    pub saturated: Vec<bool>,
    /// B in A.
    #[prost(message, optional, tag = "11")]
    pub spreader: Option<Platform>,
    /// C in A.
    #[prost(message, optional, tag = "12")]
    pub effector: Option<Platform>,
    /// Tracking error x - x_d, in the order of x = [x_b, Psi_b, x_c, Psi_c].
    #[prost(double, repeated, tag = "13")]
    pub error: Vec<f64>,
    /// Sliding surface s (Eq. 27), same order.
    #[prost(double, repeated, tag = "14")]
    pub surface: Vec<f64>,
    /// |x - x_d|.
    #[prost(double, tag = "18")]
    pub error_norm: f64,
    /// |s|.
    #[prost(double, tag = "19")]
    pub surface_norm: f64,
    /// O_C in N (m).
    #[prost(message, optional, tag = "15")]
    pub effector_ned: Option<Ned>,
    /// The cables' force on the rotator, in N (N).
    #[prost(message, optional, tag = "16")]
    pub rotator_force: Option<Ned>,
    /// The cables' moment on the rotator about O_A, in N (N m).
    #[prost(message, optional, tag = "17")]
    pub rotator_moment: Option<Ned>,
    /// control.slack_count.
    #[prost(int32, tag = "20")]
    pub slack_count: i32,
    /// control.saturated_count.
    #[prost(int32, tag = "21")]
    pub saturated_count: i32,
    /// control.tension_margin_low (N).
    #[prost(double, tag = "22")]
    pub tension_margin_low: f64,
    /// control.tension_margin_high (N).
    #[prost(double, tag = "23")]
    pub tension_margin_high: f64,
    /// control.allocation_active.
    #[prost(bool, tag = "24")]
    pub allocation_active: bool,
    /// control.allocation_count.
    #[prost(int32, tag = "25")]
    pub allocation_count: i32,
    /// control.residual_effector_force (N).
    #[prost(double, tag = "26")]
    pub residual_effector_force: f64,
    /// control.residual_effector_moment (N m).
    #[prost(double, tag = "27")]
    pub residual_effector_moment: f64,
    /// control.residual_spreader_position (N).
    #[prost(double, tag = "28")]
    pub residual_spreader_position: f64,
    /// control.residual_spreader_attitude (N m).
    #[prost(double, tag = "29")]
    pub residual_spreader_attitude: f64,
}

fn platform(x: &[f64], v: &[f64]) -> Platform {
    Platform {
        x: x[0],
        y: x[1],
        z: x[2],
        roll: x[3],
        pitch: x[4],
        yaw: x[5],
        v_x: v[0],
        v_y: v[1],
        v_z: v[2],
        roll_rate: v[3],
        pitch_rate: v[4],
        yaw_rate: v[5],
    }
}

fn target(x: &[f64], v: &[f64], a: &[f64]) -> Target {
    Target {
        x: x[0],
        y: x[1],
        z: x[2],
        roll: x[3],
        pitch: x[4],
        yaw: x[5],
        v_x: v[0],
        v_y: v[1],
        v_z: v[2],
        roll_rate: v[3],
        pitch_rate: v[4],
        yaw_rate: v[5],
        a_x: a[0],
        a_y: a[1],
        a_z: a[2],
        roll_acc: a[3],
        pitch_acc: a[4],
        yaw_acc: a[5],
    }
}

fn ned(v: &nalgebra::Vector3<f64>) -> Ned {
    Ned {
        north: v.x,
        east: v.y,
        down: v.z,
    }
}

impl State {
    /// The state message of one step.
    pub fn from_outputs(o: &Outputs) -> Self {
        let mut s = Self::default();
        s.fill(o);
        s
    }

    /// Overwrites this message with the step `o`, reusing the arrays' memory.
    pub fn fill(&mut self, o: &Outputs) {
        fn set<T: Copy>(v: &mut Vec<T>, from: &[T]) {
            v.clear();
            v.extend_from_slice(from);
        }
        let r = &o.rotator;
        let (x, xd) = (o.x.as_slice(), o.x_dot.as_slice());
        let (tx, tv, ta) = (
            o.target.x.as_slice(),
            o.target.v.as_slice(),
            o.target.a.as_slice(),
        );
        self.time = o.time;
        self.rotator = Some(Rotator {
            north: r.position.x,
            east: r.position.y,
            down: r.position.z,
            roll: r.attitude.x,
            pitch: r.attitude.y,
            yaw: r.attitude.z,
            v_north: r.velocity.x,
            v_east: r.velocity.y,
            v_down: r.velocity.z,
            roll_rate: r.attitude_rate.x,
            pitch_rate: r.attitude_rate.y,
            yaw_rate: r.attitude_rate.z,
            a_north: r.acceleration.x,
            a_east: r.acceleration.y,
            a_down: r.acceleration.z,
            roll_acc: r.attitude_acc.x,
            pitch_acc: r.attitude_acc.y,
            yaw_acc: r.attitude_acc.z,
        });
        self.target_spreader = Some(target(&tx[0..6], &tv[0..6], &ta[0..6]));
        self.target_effector = Some(target(&tx[6..12], &tv[6..12], &ta[6..12]));
        set(&mut self.tension, &o.tension);
        set(&mut self.tension_cmd, &o.tension_cmd);
        set(&mut self.length, &o.length);
        set(&mut self.length_rate, &o.length_rate);
        set(&mut self.slack, &o.slack);
        set(&mut self.saturated, &o.saturated);
        self.spreader = Some(platform(&x[0..6], &xd[0..6]));
        self.effector = Some(platform(&x[6..12], &xd[6..12]));
        set(&mut self.error, o.error.as_slice());
        set(&mut self.surface, o.signal.as_slice());
        self.error_norm = o.error_norm();
        self.surface_norm = o.signal_norm();
        self.effector_ned = Some(ned(&o.effector_ned));
        self.rotator_force = Some(ned(&o.rotator_force));
        self.rotator_moment = Some(ned(&o.rotator_moment));
        self.tension_margin_low = o.tension_margin_low;
        self.tension_margin_high = o.tension_margin_high;
        self.allocation_active = o.allocation_active;
        self.allocation_count = o.allocation_count as i32;
        self.slack_count = o.slack_count.min(i32::MAX as u32) as i32;
        self.saturated_count = o.saturated_count.min(i32::MAX as u32) as i32;
        self.residual_effector_force = o.residual.effector_force;
        self.residual_effector_moment = o.residual.effector_moment;
        self.residual_spreader_position = o.residual.spreader_position;
        self.residual_spreader_attitude = o.residual.spreader_attitude;
    }
}
