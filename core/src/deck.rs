//! The receiving deck as the robot sees it: the pose of the landing point's frame in A, its
//! rates and accelerations, one sample per communication point (the robot's inputs `deck.*`,
//! ShipMotion's outputs of the same names, the runner's task), extrapolated with its rates and
//! accelerations between them (a second-order hold, as the rotator's; with the accelerations
//! left at 0, a first-order one). A deck held to first order jumps at every communication point
//! by its acceleration's share, a_d h^2 / 2: a box resting on it slips by that much each time
//! (about 1.5 mm/s on the study's task at 0.1 s steps), so the contact wants the accelerations.
//!
//! The deck frame D sits at the landing point on the receiving ship's deck, with the ship's
//! axes (x forward, y starboard, z down: z is the deck's downward normal). Its pose in A is the
//! position of its origin in A and the zyx Euler angles of ^A R_D (Eq. 1); its rates are the
//! time derivatives of those six numbers as seen in A (Euler angle rates for the angles).

use crate::euler::rotation_zyx;
use nalgebra::{Matrix3, Vector3};

/// The robot's inputs `deck.*`, in the order of their value references: the pose, then the
/// rates (the accelerations, added after them, are [`DECK_ACCS`]).
pub const DECK_INPUTS: [&str; 12] = [
    "deck.x",
    "deck.y",
    "deck.z",
    "deck.roll",
    "deck.pitch",
    "deck.yaw",
    "deck.v_x",
    "deck.v_y",
    "deck.v_z",
    "deck.roll_rate",
    "deck.pitch_rate",
    "deck.yaw_rate",
];

/// The deck's accelerations in A, as in `deck.<name>` (inputs of the robot and outputs of
/// ShipMotion, after [`DECK_INPUTS`]; 0 by default: a first-order hold).
pub const DECK_ACCS: [&str; 6] = [
    "deck.a_x",
    "deck.a_y",
    "deck.a_z",
    "deck.roll_acc",
    "deck.pitch_acc",
    "deck.yaw_acc",
];

/// Whether a receiving deck is connected to the robot (`deck.connected`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct DeckConfig {
    /// `deck.connected`: the `deck.*` inputs carry a deck (default false: nothing reads them).
    pub connected: bool,
}

/// One sample of the deck frame's motion relative to A, taken at `t0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckMotion {
    /// Time the sample refers to (s).
    pub t0: f64,
    /// x, y, z of the landing point in A (m), roll, pitch, yaw of ^A R_D (rad).
    pub pose: [f64; 6],
    /// Their rates (m/s, rad/s).
    pub rate: [f64; 6],
    /// Their accelerations (m/s2, rad/s2; 0: a first-order hold).
    pub acc: [f64; 6],
}

/// The deck frame at one instant, in A: its origin and rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeckFrame {
    /// The landing point in A (m).
    pub origin: Vector3<f64>,
    /// ^A R_D.
    pub rotation: Matrix3<f64>,
    /// The landing point's velocity relative to A, in A (m/s).
    pub velocity: Vector3<f64>,
}

impl DeckMotion {
    /// A deck at rest at `pose` in A.
    pub fn at_rest(pose: [f64; 6]) -> Self {
        Self {
            t0: 0.0,
            pose,
            rate: [0.0; 6],
            acc: [0.0; 6],
        }
    }

    /// True when every number is finite.
    pub fn is_finite(&self) -> bool {
        self.t0.is_finite()
            && self
                .pose
                .iter()
                .chain(&self.rate)
                .chain(&self.acc)
                .all(|v| v.is_finite())
    }

    /// The first coordinate that is not finite: its input's name (`deck.z`, `deck.v_x`) and
    /// value.
    pub fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        DECK_INPUTS
            .iter()
            .chain(&DECK_ACCS)
            .zip(self.pose.iter().chain(&self.rate).chain(&self.acc))
            .find(|(_, v)| !v.is_finite())
            .map(|(n, &v)| (*n, v))
    }

    /// The sample at `t0` from the eighteen inputs (pose, rates, then accelerations).
    pub fn from_inputs(t0: f64, inputs: &[f64; 18]) -> Self {
        let mut pose = [0.0; 6];
        let mut rate = [0.0; 6];
        let mut acc = [0.0; 6];
        pose.copy_from_slice(&inputs[..6]);
        rate.copy_from_slice(&inputs[6..12]);
        acc.copy_from_slice(&inputs[12..]);
        Self {
            t0,
            pose,
            rate,
            acc,
        }
    }

    /// Input `i` of [`DECK_INPUTS`] then [`DECK_ACCS`] (0..6 pose, 6..12 rates, 12..18
    /// accelerations).
    pub fn input(&self, i: usize) -> f64 {
        match i {
            0..6 => self.pose[i],
            6..12 => self.rate[i - 6],
            _ => self.acc[i - 12],
        }
    }

    /// The pose at `t`, extrapolated with the sample's rates and accelerations.
    #[inline]
    pub fn pose_at(&self, t: f64) -> [f64; 6] {
        let tau = t - self.t0;
        let mut p = self.pose;
        if tau != 0.0 {
            for ((p, r), a) in p.iter_mut().zip(&self.rate).zip(&self.acc) {
                *p += tau * (r + 0.5 * a * tau);
            }
        }
        p
    }

    /// The rates at `t`, extrapolated with the sample's accelerations.
    #[inline]
    pub fn rate_at(&self, t: f64) -> [f64; 6] {
        let tau = t - self.t0;
        let mut r = self.rate;
        if tau != 0.0 {
            for (r, a) in r.iter_mut().zip(&self.acc) {
                *r += a * tau;
            }
        }
        r
    }

    /// The deck frame at `t` ([`Self::pose_at`]).
    #[inline]
    pub fn frame_at(&self, t: f64) -> DeckFrame {
        let p = self.pose_at(t);
        let r = self.rate_at(t);
        DeckFrame {
            origin: Vector3::new(p[0], p[1], p[2]),
            rotation: rotation_zyx(&Vector3::new(p[3], p[4], p[5])),
            velocity: Vector3::new(r[0], r[1], r[2]),
        }
    }
}

impl DeckFrame {
    /// The deck's downward unit normal in A (its z axis).
    #[inline]
    pub fn normal(&self) -> Vector3<f64> {
        self.rotation.column(2).into_owned()
    }

    /// The height of point `p` (in A) above the deck plane, along its normal (m; negative:
    /// below the deck).
    #[inline]
    pub fn height_of(&self, p: &Vector3<f64>) -> f64 {
        -self.normal().dot(&(p - self.origin))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tilted_deck_measures_height_along_its_normal() {
        // a deck 10 m below A's origin (z down), rolled by 0.1 rad
        let d = DeckMotion::at_rest([0.0, 0.0, 10.0, 0.1, 0.0, 0.0]);
        let f = d.frame_at(3.0);
        let above = Vector3::new(0.0, 0.0, 8.0);
        assert!((f.height_of(&above) - 2.0 * 0.1f64.cos()).abs() < 1e-12);
        // a point on the deck's own plane, offset along its y axis
        let on = f.origin + f.rotation.column(1) * 3.0;
        assert!(f.height_of(&on).abs() < 1e-12);
    }

    #[test]
    fn the_pose_extrapolates_with_its_rates_and_names_what_is_not_finite() {
        let mut d = DeckMotion {
            t0: 1.0,
            pose: [0.0, 1.0, 2.0, 0.0, 0.0, 0.0],
            rate: [0.5, 0.0, -1.0, 0.0, 0.0, 0.1],
            acc: [0.0; 6],
        };
        assert_eq!(d.pose_at(3.0), [1.0, 1.0, 0.0, 0.0, 0.0, 0.2]);
        // with an acceleration, a second-order hold
        d.acc[2] = 1.0;
        assert_eq!(d.pose_at(3.0)[2], 2.0);
        assert_eq!(d.rate_at(3.0)[2], 1.0);
        d.acc[2] = 0.0;
        assert!(d.is_finite());
        d.rate[2] = f64::NAN;
        let (name, v) = d.first_non_finite().unwrap();
        assert_eq!(name, "deck.v_z");
        assert!(v.is_nan());
    }
}
