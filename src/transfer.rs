//! Ship-to-ship transfer: the set point on a second ship's deck, expressed in A at any time.
//!
//! The crane ship carries the rotator A (the scenario's `[rotator]`, a `sea` motion with its
//! `point` at the crane top). A second ship, the receiver, lies alongside in the same sea
//! (`[receiver]` of a scenario, `receiver.*` of the ShipMotion FMU: its mean position and
//! heading, its RAOs, the landing point on its deck). The load is held a height above that
//! point along the deck's normal, then lowered onto it. At every communication point the
//! runner (`src/runner/transfer.rs`) or the ShipMotion FMU (its `target.*` outputs) expresses
//! that pose in A and hands it to the robot as the end-effector's set point, with its rates and
//! accelerations:
//!
//! ```text
//! q     = p_2 + R_2 (d - h(t) e_z)          the load's target in N (d: the deck point, ship axes)
//! x_c   = R_A^T (q - p_A)                   its position in A
//! Psi_c = euler_zyx(R_A^T R_2)              the deck's attitude in A
//! x_b   = x_c - s e_z, Psi_b = (0, 0, yaw of Psi_c)   the spreader s above it, level in A
//! ```
//!
//! The rates and accelerations are the five-point central differences of that pose, with a
//! step of 1/32 s: for wave motion up to 3 rad/s their truncation error is below 1e-6 of the
//! motion's amplitude (`tests/ship_to_ship.rs` checks the rate of x_c against the exact
//! relative velocity R_A^T (v_q - v_A) - omega_A x x_c). The robot's target inputs keep their
//! meaning, set points in A: this computes them, as a host would.

use crate::control::TargetSample;
use crate::euler::{euler_zyx, rotation_zyx};
use crate::plant::kinematics::Vector12;
use crate::sea::ShipMotion;
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::{PI, TAU};

/// The landing task, in plain numbers (the FMU's `landing.*` parameters, the scenario's
/// `[landing]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Landing {
    /// Height above the deck point while holding (m, >= 0).
    pub height: f64,
    /// Holding time (s, >= 0).
    pub hold: f64,
    /// Duration of the lowering (s, > 0).
    pub lowering: f64,
    /// The spreader's set point above the end-effector's, in A (m, > 0).
    pub spreader_above: f64,
}

impl Landing {
    /// The set point's height above the deck point at `t` (m): `height` while holding, then a
    /// quintic smoothstep down to 0 over `lowering` (zero rate and acceleration at both ends;
    /// its peak speed is 15/8 height / lowering, at mid-lowering), then 0.
    pub fn height_at(&self, t: f64) -> f64 {
        let tau = ((t - self.hold) / self.lowering).clamp(0.0, 1.0);
        let smooth = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
        self.height * (1.0 - smooth)
    }

    /// The rate of [`Self::height_at`] (m/s).
    pub fn rate_at(&self, t: f64) -> f64 {
        let tau = (t - self.hold) / self.lowering;
        if !(0.0..=1.0).contains(&tau) {
            return 0.0;
        }
        let u = tau * (1.0 - tau);
        -self.height * 30.0 * u * u / self.lowering
    }

    /// The end of the lowering (s): the set point is on the deck from then on.
    pub fn landed_at(&self) -> f64 {
        self.hold + self.lowering
    }

    /// The first value out of range: its key, the value and the rule.
    pub fn refused(&self) -> Option<(&'static str, f64, &'static str)> {
        [
            ("height", self.height, self.height >= 0.0, "finite and >= 0"),
            ("hold", self.hold, self.hold >= 0.0, "finite and >= 0"),
            (
                "lowering",
                self.lowering,
                self.lowering > 0.0,
                "finite and > 0",
            ),
            (
                "spreader_above",
                self.spreader_above,
                self.spreader_above > 0.0,
                "finite and > 0",
            ),
        ]
        .into_iter()
        .find(|&(_, v, ok, _)| !(ok && v.is_finite()))
        .map(|(key, v, _, rule)| (key, v, rule))
    }
}

/// The phases of the landing task's schedule, one vocabulary for the runner, `cablesim reach`
/// and cableops. Until the model has deck contact they are read off the set point's schedule
/// alone ([`Landing::phase_at`]): **hover** while it holds `height` above the deck point;
/// **lowering** while it comes down; **touchdown** the [`TOUCHDOWN`] seconds either side of the
/// instant it reaches the deck point ([`Landing::landed_at`]; before it, at most half the
/// lowering); **seated** from then on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Phase {
    /// Holding above the deck point.
    Hover,
    /// Coming down onto it.
    Lowering,
    /// Around the instant the set point reaches the deck.
    Touchdown,
    /// On the deck.
    Seated,
}

/// Half-width of the touchdown phase around the set point's arrival on the deck (s).
pub const TOUCHDOWN: f64 = 1.0;

impl Phase {
    /// Every phase, in the schedule's order.
    pub const ALL: [Phase; 4] = [
        Phase::Hover,
        Phase::Lowering,
        Phase::Touchdown,
        Phase::Seated,
    ];

    /// Its name: `hover`, `lowering`, `touchdown` or `seated`.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Hover => "hover",
            Phase::Lowering => "lowering",
            Phase::Touchdown => "touchdown",
            Phase::Seated => "seated",
        }
    }

    /// The phase of a name of [`Self::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }
}

impl Landing {
    /// The phase of the schedule at `t` ([`Phase`]).
    pub fn phase_at(&self, t: f64) -> Phase {
        let landed = self.landed_at();
        if t < self.hold {
            Phase::Hover
        } else if t < landed - TOUCHDOWN.min(0.5 * self.lowering) {
            Phase::Lowering
        } else if t < landed + TOUCHDOWN {
            Phase::Touchdown
        } else {
            Phase::Seated
        }
    }
}

/// A refused part of a transfer, for the caller to name by its own keys (the scenario's
/// `[landing] hold`, the FMU's `landing.hold`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TransferError {
    /// A landing value ([`Landing::refused`]).
    Landing {
        /// Its key: `height`, `hold`, `lowering` or `spreader_above`.
        key: &'static str,
        /// The value.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// A coordinate of the deck point (0 x, 1 y, 2 z) that is not finite.
    Deck {
        /// The coordinate.
        index: usize,
        /// The value.
        value: f64,
    },
}

/// The receiver, its deck point and the landing task: the set point in A at any time.
#[derive(Debug, Clone)]
pub struct Transfer {
    crane: ShipMotion,
    receiver: ShipMotion,
    deck: Vector3<f64>,
    landing: Landing,
}

/// Step of the central differences (s).
const STEP: f64 = 1.0 / 32.0;

impl Transfer {
    /// The transfer from the crane ship's motion (the rotator at its crane top), the
    /// receiver's (placed in the same sea, [`ShipMotion::placed`]), the deck point in the
    /// receiver's axes and the task. Errors with the key, value and rule of a refused value.
    pub fn with_parts(
        crane: ShipMotion,
        receiver: ShipMotion,
        deck: Vector3<f64>,
        landing: Landing,
    ) -> Result<Self, TransferError> {
        if let Some((key, value, rule)) = landing.refused() {
            return Err(TransferError::Landing { key, value, rule });
        }
        if let Some(index) = (0..3).find(|&i| !deck[i].is_finite()) {
            let value = deck[index];
            return Err(TransferError::Deck { index, value });
        }
        Ok(Self {
            crane,
            receiver,
            deck,
            landing,
        })
    }

    /// The receiver's motion (its reference point).
    pub fn receiver(&self) -> &ShipMotion {
        &self.receiver
    }

    /// The load's height above the deck point at `t` (m): [`Landing::height_at`].
    pub fn height(&self, t: f64) -> f64 {
        self.landing.height_at(t)
    }

    /// The task.
    pub fn landing(&self) -> &Landing {
        &self.landing
    }

    /// The load's target in N at `t`: the deck point raised by [`Self::height`] along the
    /// deck's normal (m).
    pub fn target_in_n(&self, t: f64) -> Vector3<f64> {
        self.receiver_at(t).0
    }

    /// The load's target in N at `t` and the receiver's rotation ^N R_2 there, from one
    /// evaluation of its motion.
    fn receiver_at(&self, t: f64) -> (Vector3<f64>, Matrix3<f64>) {
        let m = self.receiver.reference_at(t);
        let r_2 = rotation_zyx(&m.attitude);
        let lever = self.deck - Vector3::new(0.0, 0.0, self.height(t));
        (m.position + r_2 * lever, r_2)
    }

    /// The set point of B and C in A at `t`: [x_b, Psi_b, x_c, Psi_c].
    pub fn pose(&self, t: f64) -> Vector12 {
        let a = self.crane.at(t);
        let r_a = rotation_zyx(&a.attitude);
        let (q, r_2) = self.receiver_at(t);
        let x_c = r_a.transpose() * (q - a.position);
        let psi_c = euler_zyx(&(r_a.transpose() * r_2));
        let mut x = Vector12::zeros();
        x.fixed_rows_mut::<3>(0)
            .copy_from(&(x_c - Vector3::new(0.0, 0.0, self.landing.spreader_above)));
        x[5] = psi_c.z;
        x.fixed_rows_mut::<3>(6).copy_from(&x_c);
        x.fixed_rows_mut::<3>(9).copy_from(&psi_c);
        x
    }

    /// The set point with its rates and accelerations at `t` (five-point central differences
    /// of [`Self::pose`]; angles unwrapped against the pose at `t`).
    pub fn sample(&self, t: f64) -> TargetSample {
        let x = self.pose(t);
        let near = |dt: f64| {
            let mut y = self.pose(t + dt);
            for i in [3, 4, 5, 9, 10, 11] {
                y[i] = x[i] + wrap(y[i] - x[i]);
            }
            y
        };
        let (m2, m1, p1, p2) = (near(-2.0 * STEP), near(-STEP), near(STEP), near(2.0 * STEP));
        TargetSample {
            x,
            v: (m2 - p2 + (p1 - m1) * 8.0) / (12.0 * STEP),
            a: ((p1 + m1) * 16.0 - (p2 + m2) - x * 30.0) / (12.0 * STEP * STEP),
        }
    }
}

/// An angle difference in (-pi, pi].
fn wrap(d: f64) -> f64 {
    let w = (d + PI).rem_euclid(TAU) - PI;
    if w == -PI {
        PI
    } else {
        w
    }
}
