//! The rotator A: the robot's base, rigidly fixed to a moving ship (or helicopter).
//!
//! Its motion is prescribed from outside the robot (the paper's "prescribed motion"): position
//! of O_A in the inertial NED frame N and the zyx Euler attitude of Eq. (1), with their first and
//! second time derivatives. [`RotatorMotion`] holds one sample of that motion; a
//! [`RotatorTrajectory`] gives it at any time, which is what the integrator asks for at each
//! Runge-Kutta stage.

pub mod estimator;

use crate::euler::{rotation_zyx, rotation_zyx_with_trig};
use nalgebra::{Matrix3, Vector3};

/// One sample of the rotator's motion, all in the inertial NED frame N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotatorMotion {
    /// Position of O_A: north, east, down (m).
    pub position: Vector3<f64>,
    /// Attitude Psi_A = (roll psi, pitch theta, yaw phi) (rad), zyx sequence of Eq. (1).
    pub attitude: Vector3<f64>,
    /// Velocity of O_A in N (m/s).
    pub velocity: Vector3<f64>,
    /// Euler angle rates d(Psi_A)/dt (rad/s). Not the body angular velocity: see [`Self::omega`].
    pub attitude_rate: Vector3<f64>,
    /// Acceleration of O_A in N (m/s^2).
    pub acceleration: Vector3<f64>,
    /// Euler angle accelerations (rad/s^2).
    pub attitude_acc: Vector3<f64>,
}

impl RotatorMotion {
    /// A rotator at rest at the origin of N, level.
    pub fn at_rest() -> Self {
        Self::default()
    }

    /// The six vectors in their declared order: position, attitude, velocity, attitude rate,
    /// acceleration, attitude acceleration (the order of the FMUs' motion variables).
    pub fn fields(&self) -> [Vector3<f64>; 6] {
        [
            self.position,
            self.attitude,
            self.velocity,
            self.attitude_rate,
            self.acceleration,
            self.attitude_acc,
        ]
    }

    /// The rotation ^N R_A of Eq. (1).
    pub fn rotation(&self) -> Matrix3<f64> {
        rotation_zyx(&self.attitude)
    }

    /// Angular velocity of A relative to N, in A coordinates: P_A * dPsi_A/dt (Eq. 2). Where
    /// the rotation is wanted too, [`RotatorFrame::new`] gives all three at once.
    pub fn omega(&self) -> Vector3<f64> {
        RotatorFrame::new(self).omega
    }

    /// Angular acceleration of A relative to N, in A coordinates: dP_A dPsi_A + P_A ddPsi_A (Eq. 7).
    pub fn alpha(&self) -> Vector3<f64> {
        RotatorFrame::new(self).alpha
    }

    /// True when every component is finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        // x * 0 is 0 for a finite x and NaN for an infinite or NaN one: the sum is 0 exactly
        // when every component is finite (one branch-free pass)
        let mut z = 0.0;
        for v in [
            &self.position,
            &self.attitude,
            &self.velocity,
            &self.attitude_rate,
            &self.acceleration,
            &self.attitude_acc,
        ] {
            z += v.x * 0.0 + v.y * 0.0 + v.z * 0.0;
        }
        z == 0.0
    }

    /// The motion a time `tau` later, extrapolated with constant second derivatives: the
    /// second-order hold an FMI host gives when it sets pose, rates and accelerations (or input
    /// derivatives of order 1 and 2) at a communication point.
    pub fn extrapolate(&self, tau: f64) -> Self {
        let half_tau2 = 0.5 * tau * tau;
        Self {
            position: self.position + self.velocity * tau + self.acceleration * half_tau2,
            attitude: self.attitude + self.attitude_rate * tau + self.attitude_acc * half_tau2,
            velocity: self.velocity + self.acceleration * tau,
            attitude_rate: self.attitude_rate + self.attitude_acc * tau,
            acceleration: self.acceleration,
            attitude_acc: self.attitude_acc,
        }
    }
}

/// A rotator sample with its derived kinematics, computed once and shared by the plant, the
/// model and the controller at one integrator stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotatorFrame {
    /// The sample.
    pub motion: RotatorMotion,
    /// ^N R_A (Eq. 1).
    pub rotation: Matrix3<f64>,
    /// Angular velocity of A in A coordinates (Eq. 2).
    pub omega: Vector3<f64>,
    /// Angular acceleration of A in A coordinates (Eq. 7).
    pub alpha: Vector3<f64>,
}

impl RotatorFrame {
    /// Derives the kinematics of a sample.
    #[inline]
    pub fn new(motion: &RotatorMotion) -> Self {
        // Eqs. 1, 2 and 7 from one set of sines and cosines
        let (rotation, trig) = rotation_zyx_with_trig(&motion.attitude);
        let p = trig.p();
        Self {
            motion: *motion,
            rotation,
            omega: p * motion.attitude_rate,
            alpha: trig.p_dot(&motion.attitude_rate) * motion.attitude_rate
                + p * motion.attitude_acc,
        }
    }

    /// Angular velocity of A in N coordinates.
    pub fn omega_n(&self) -> Vector3<f64> {
        self.rotation * self.omega
    }
}

impl From<&RotatorMotion> for RotatorFrame {
    fn from(m: &RotatorMotion) -> Self {
        Self::new(m)
    }
}

/// The rotator's motion as a function of absolute simulation time (s).
pub trait RotatorTrajectory {
    /// The rotator's motion at time `t`.
    fn at(&self, t: f64) -> RotatorMotion;
}

/// A rotator that does not move.
impl RotatorTrajectory for RotatorMotion {
    fn at(&self, _t: f64) -> RotatorMotion {
        *self
    }
}

impl<F: Fn(f64) -> RotatorMotion> RotatorTrajectory for F {
    fn at(&self, t: f64) -> RotatorMotion {
        self(t)
    }
}

/// A second-order hold: the motion sampled at `t0`, extrapolated with its rates and
/// accelerations. This is what the FMU uses inside a communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaylorHold {
    /// Time of the sample (s).
    pub t0: f64,
    /// The sample.
    pub sample: RotatorMotion,
}

impl RotatorTrajectory for TaylorHold {
    fn at(&self, t: f64) -> RotatorMotion {
        self.sample.extrapolate(t - self.t0)
    }
}

/// One sinusoid `amplitude * sin(omega * t + phase)` and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct Sinusoid {
    /// Amplitude (m or rad).
    pub amplitude: f64,
    /// Angular frequency (rad/s).
    pub omega: f64,
    /// Phase (rad).
    #[serde(default)]
    pub phase: f64,
}

impl Sinusoid {
    /// Value, first and second time derivative at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let arg = self.omega * t + self.phase;
        let (s, c) = arg.sin_cos();
        (
            self.amplitude * s,
            self.amplitude * self.omega * c,
            -self.amplitude * self.omega * self.omega * s,
        )
    }
}

/// Rotator motion as a sum of sinusoids per axis: north, east, down, roll, pitch, yaw.
#[derive(Debug, Clone, Default, PartialEq, serde::Deserialize, serde::Serialize)]
pub struct SinusoidalMotion {
    /// Constant offset of each axis (m, m, m, rad, rad, rad).
    #[serde(default)]
    pub offset: [f64; 6],
    /// The sinusoids of each axis, in the order north, east, down, roll, pitch, yaw.
    #[serde(default)]
    pub axes: [Vec<Sinusoid>; 6],
}

impl SinusoidalMotion {
    /// The paper's Sec. 4 heave: z_A = 1 m * sin(0.5 pi t), nothing else moves.
    pub fn paper_heave() -> Self {
        let mut m = Self::default();
        m.axes[2].push(Sinusoid {
            amplitude: 1.0,
            omega: 0.5 * std::f64::consts::PI,
            phase: 0.0,
        });
        m
    }
}

impl RotatorTrajectory for SinusoidalMotion {
    fn at(&self, t: f64) -> RotatorMotion {
        let mut q = [0.0; 6];
        let mut qd = [0.0; 6];
        let mut qdd = [0.0; 6];
        for axis in 0..6 {
            q[axis] = self.offset[axis];
            for s in &self.axes[axis] {
                let (x, v, a) = s.eval(t);
                q[axis] += x;
                qd[axis] += v;
                qdd[axis] += a;
            }
        }
        RotatorMotion {
            position: Vector3::new(q[0], q[1], q[2]),
            attitude: Vector3::new(q[3], q[4], q[5]),
            velocity: Vector3::new(qd[0], qd[1], qd[2]),
            attitude_rate: Vector3::new(qd[3], qd[4], qd[5]),
            acceleration: Vector3::new(qdd[0], qdd[1], qdd[2]),
            attitude_acc: Vector3::new(qdd[3], qdd[4], qdd[5]),
        }
    }
}
