//! Ship-to-ship transfer: the set point on a second ship's deck, expressed in A at any time.
//!
//! The crane ship carries the rotator A (the scenario's `[rotator]`, a `sea` motion with its
//! `point` at the crane top). A second ship, the receiver, lies alongside in the same sea
//! (`[receiver]` of a scenario, `receiver.*` of the ShipMotion FMU: its mean position and
//! heading, its RAOs, the landing point on its deck). The load is held a height above that
//! point along the deck's normal, then lowered onto it. At every communication point the
//! runner (`core/src/runner/transfer.rs`) or the ShipMotion FMU (its `target.*` outputs,
//! [`set_point`]) expresses that pose in A and hands it to the robot as the end-effector's set
//! point, with its rates and accelerations:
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
//!
//! The task's configuration is two parts with their own rows, shared by the ShipMotion FMU
//! (its parameters `receiver.*`, `landing.*`) and the scenario (its sections `[receiver]`,
//! `[landing]`, whose keys are the rows' names without the section): [`Receiver`], where the
//! second ship lies and the deck point on it, and [`Landing`], what the set point does over the
//! deck. A new figure or choice of the task is one row in [`Landing::rows`] or
//! [`Receiver::rows`] (with its field and default): both the FMU and the scenario then take it.
//! [`Transfer::new`] builds the set point from them and the crane ship's motion; its schedule
//! has the phases of [`Phase`] ([`Landing::phase_at`]); [`set_point`] is what a run hands the
//! robot at any time, with or without a task.

use crate::control::TargetSample;
use crate::euler::{euler_zyx, rotation_zyx};
use crate::params::paper_set_point;
use crate::plant::kinematics::Vector12;
use crate::rotator::RotatorMotion;
use crate::sea::{Placement, SeaError, SeaState, ShipMotion, ShipResponse};
use crate::table::{
    check_ranges, part_choice, part_row, part_row_at, Choice, Part, Row, RowError, NO_RANGE,
};
use nalgebra::{Matrix3, Vector3};
use std::collections::VecDeque;
use std::f64::consts::{PI, TAU};

pub mod predictor;

use predictor::ArModel;

/// The second ship, the receiver: where it lies in the crane ship's sea and the landing point
/// on its deck (the FMU's `receiver.*` parameters, the scenario's `[receiver]`). Its RAOs are
/// given apart: the FMU's `rao.*` (both ships alike), the scenario's `[receiver] response`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Receiver {
    /// Its reference point's mean position from the crane ship's, and its heading.
    pub placement: Placement,
    /// The landing point on its deck, in its ship axes (x forward, y starboard, z down) from
    /// its reference point (m).
    pub deck: [f64; 3],
}

impl Default for Receiver {
    /// Alongside to starboard, 30 m east, the same heading; the deck point 8 m to port of its
    /// reference point and 3 m above it (`fixtures/ship-to-ship.toml`).
    fn default() -> Self {
        Self {
            placement: Placement {
                north: 0.0,
                east: 30.0,
                heading: 0.0,
            },
            deck: [0.0, -8.0, -3.0],
        }
    }
}

impl Receiver {
    /// The keys of [`Self::rows`] that a scenario's `[receiver]` must give: all (where the
    /// second ship lies is the scenario's own choice).
    pub const SCENARIO_REQUIRED: [&'static str; 4] = ["north", "east", "heading", "deck"];

    /// The rows `receiver.*` of any configuration that holds a receiver.
    pub fn rows<P: Part<Receiver>>() -> Vec<Row<P>> {
        let mut rows = vec![
            part_row!(Receiver, Real, "receiver.north", "m", NO_RANGE, "The receiver's reference point north of this ship's (its mean position in N)", |c| c.placement.north),
            part_row!(Receiver, Real, "receiver.east", "m", NO_RANGE, "The receiver's reference point east of this ship's (30 m: alongside to starboard, fixtures/ship-to-ship.toml)", |c| c.placement.east),
            part_row!(Receiver, Real, "receiver.heading", "rad", NO_RANGE, "The receiver's bow from north, positive towards east (this ship's bow points north); it meets the waves from sea.heading - receiver.heading with the RAOs rao.*", |c| c.placement.heading),
        ];
        for (i, axis) in crate::names::XYZ.iter().enumerate() {
            let name = format!("receiver.deck.{axis}");
            let what = format!("The landing point on the receiver's deck, {axis} in its ship axes (x forward, y starboard, z down) from its reference point");
            rows.push(part_row_at!(
                Receiver,
                Real,
                i,
                name,
                "m",
                NO_RANGE,
                what,
                |c, i| c.deck[i]
            ));
        }
        rows
    }

    /// The first value out of its row's range ([`Self::rows`]), by the row's name.
    pub fn refused(&self) -> Option<RowError> {
        check_ranges(&Self::rows::<Self>(), self).err()
    }
}

/// `landing.hover`: where the load is held while it hovers above the deck.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Hover {
    /// 0: at its height above the deck point along the deck's normal, following the deck in A.
    #[default]
    Follow,
    /// 1: still in N above the deck point's mean position, level with the receiver's mean
    /// heading, kept `hover_clearance` above the deck.
    Still,
}

impl Choice for Hover {
    const ALL: &'static [Self] = &[Self::Follow, Self::Still];

    fn name(self) -> &'static str {
        match self {
            Self::Follow => "follow the deck in A",
            Self::Still => "still in N",
        }
    }
}

/// `landing.strategy`: when the load comes down onto the deck.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Strategy {
    /// 0: lowered at once when the hold ends.
    #[default]
    AtOnce,
    /// 1: lowered to `standby` above the deck, then down at `descent_speed` once the predictor
    /// forecasts a quiet arrival.
    Quiet,
}

impl Choice for Strategy {
    const ALL: &'static [Self] = &[Self::AtOnce, Self::Quiet];

    fn name(self) -> &'static str {
        match self {
            Self::AtOnce => "at once",
            Self::Quiet => "wait for a quiet moment",
        }
    }
}

/// `landing.profile`: the shape of the lowering.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Profile {
    /// 0: a quintic smoothstep over `lowering`.
    #[default]
    Quintic,
    /// 1: `descent_speed`, reached and left over [`BLEND`] s (smooth: the rate and the
    /// acceleration are continuous).
    ConstantSpeed,
}

impl Choice for Profile {
    const ALL: &'static [Self] = &[Self::Quintic, Self::ConstantSpeed];

    fn name(self) -> &'static str {
        match self {
            Self::Quintic => "quintic",
            Self::ConstantSpeed => "constant speed",
        }
    }
}

/// The planner's decision for strategy 1 (none of the rows: it is made during the run,
/// [`Transfer::advance`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Decision {
    /// Not yet made (strategy 0 needs none).
    #[default]
    Pending,
    /// The final descent starts at this time (s).
    Descend(f64),
    /// No quiet moment came within `wait_max`: the task gave up at this time (s).
    GaveUp(f64),
}

/// The task's blends at both ends of a constant-speed descent (s): long enough that the
/// acceleration they ask, about 1.9 `descent_speed` / BLEND (0.3 m/s2 at 0.08 m/s), is a
/// small part of what the robot tracks at sea, short enough to leave the descent at its speed
/// for all but a second.
pub const BLEND: f64 = 0.5;

/// Width of the smooth minimum that keeps the still hover `hover_clearance` above the deck (m):
/// the set point starts rising when the deck comes within this of eating the clearance, with
/// an acceleration of about (relative speed)^2 / GUARD_BLEND, 0.2 m/s2 at 0.3 m/s.
pub const GUARD_BLEND: f64 = 0.5;

/// The landing task, in plain numbers (the FMU's `landing.*` parameters, the scenario's
/// `[landing]`; [`Landing::rows`]).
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
    /// Where the load hovers (`landing.hover`).
    pub hover: Hover,
    /// Least height above the deck of the still hover (m, >= 0; `landing.hover_clearance`).
    pub hover_clearance: f64,
    /// When it comes down (`landing.strategy`).
    pub strategy: Strategy,
    /// The lowering's shape (`landing.profile`).
    pub profile: Profile,
    /// Strategy 1's standby height above the deck (m, >= 0, at most `height`).
    pub standby: f64,
    /// The constant-speed descent's speed (m/s, > 0).
    pub descent_speed: f64,
    /// Strategy 1: the least forecast closing speed at arrival (m/s).
    pub impact_speed_min: f64,
    /// Strategy 1: the largest forecast closing speed at arrival (m/s).
    pub impact_speed_max: f64,
    /// Strategy 1: the largest forecast lateral offset at arrival (m, >= 0).
    pub lateral_max: f64,
    /// Strategy 1: the longest wait at the standby height before the task gives up (s, > 0).
    pub wait_max: f64,
    /// Strategy 1: the planner's decision (no row; made during the run).
    pub decision: Decision,
}

impl Default for Landing {
    /// 2 m above the deck point for 60 s, lowered over 20 s; the spreader 4 m above the
    /// end-effector, as in the paper's set points (`fixtures/ship-to-ship.toml`). Following the
    /// deck and lowered at once with the quintic (the task as it was before the hover choices
    /// and strategies); the other figures are the rows' stated defaults.
    fn default() -> Self {
        Self {
            height: 2.0,
            hold: 60.0,
            lowering: 20.0,
            spreader_above: 4.0,
            hover: Hover::Follow,
            hover_clearance: 1.0,
            strategy: Strategy::AtOnce,
            profile: Profile::Quintic,
            standby: 0.5,
            descent_speed: 0.08,
            impact_speed_min: 0.0,
            impact_speed_max: 0.16,
            lateral_max: 0.3,
            wait_max: 120.0,
            decision: Decision::Pending,
        }
    }
}

impl Landing {
    /// The keys of [`Self::rows`] that a scenario's `[landing]` must give (the others take
    /// their defaults): the task's own figures.
    pub const SCENARIO_REQUIRED: [&'static str; 3] = ["height", "hold", "lowering"];

    /// The rows `landing.*` of any configuration that holds a landing task: the one list of the
    /// task's figures and choices, with their ranges (checked by [`Self::refused`]).
    pub fn rows<P: Part<Landing>>() -> Vec<Row<P>> {
        vec![
            part_row!(Landing, Real, "landing.height", "m", (Some(0.0), None), "Height of the end-effector's set point above the deck point, along the deck's normal, while holding", |c| c.height),
            part_row!(Landing, Real, "landing.hold", "s", (Some(0.0), None), "Time from the start the load holds at landing.height", |c| c.hold),
            part_row!(Landing, Real, "landing.lowering", "s", (Some(0.0), None), "Duration of the lowering onto the deck point (> 0; a quintic smoothstep), after which the set point stays on it", |c| c.lowering).positive(),
            part_row!(Landing, Real, "landing.spreader_above", "m", (Some(0.0), None), "Height of the spreader's set point above the end-effector's, in A (> 0; the paper's set points: 4)", |c| c.spreader_above).positive(),
            part_choice!(Landing, Hover, "landing.hover", "Where the load hovers: 0 = at landing.height above the deck point along its normal, following the deck in A (the default); 1 = still in N above the deck point's mean position (the receiver's placement with the deck lever, at the mean deck height raised by landing.height), level with the receiver's mean heading, kept landing.hover_clearance above the deck plane (rising with it, smoothly, when its heave would eat the clearance); the lowering then comes down from that hover onto the deck point (docs/control.md, landing)", |c| c.hover),
            part_row!(Landing, Real, "landing.hover_clearance", "m", (Some(0.0), None), "landing.hover 1: the least height of the still hover above the deck plane, along its normal (at most the hover's own height; default 1 m, a task choice: half the default landing.height, so that at sea state 4, a relative heave of about 0.4 m standard deviation, the load holds still but for crests of more than 2.5 standard deviations, and it stays far above a tracking error of centimetres)", |c| c.hover_clearance),
            part_choice!(Landing, Strategy, "landing.strategy", "When the load comes down: 0 = lowered at once when landing.hold ends (the default); 1 = lowered to landing.standby, held there, and brought down at landing.descent_speed only when the predictor (fitted online to the relative deck motion's past) forecasts a closing speed at arrival within landing.impact_speed_min..max and a lateral offset within landing.lateral_max; after landing.wait_max without one the task gives up (landing.gave_up)", |c| c.strategy),
            part_choice!(Landing, Profile, "landing.profile", "Shape of the lowering (for strategy 1: of the lowering to landing.standby; its final descent is at constant speed): 0 = quintic smoothstep over landing.lowering (the default); 1 = constant landing.descent_speed with 0.5 s smooth blends at both ends (continuous rate and acceleration), the speed held down to the deck plane so that the load meets the deck at it and the closing blend past the deck (the set point comes to rest landing.descent_speed x 0.25 s below it, where the set-down mode has taken over), landing.lowering then unused", |c| c.profile),
            part_row!(Landing, Real, "landing.standby", "m", (Some(0.0), None), "Strategy 1: the height above the deck the load waits at before the final descent (at most landing.height; default 0.5 m, a task choice: with landing.descent_speed the final descent takes 5-8 s, short enough for the predictor's forecast)", |c| c.standby),
            part_row!(Landing, Real, "landing.descent_speed", "m/s", (Some(0.0), None), "The constant speed of strategy 1's final descent and of landing.profile 1 (> 0; default 0.08 m/s, a task choice: from the 0.5 m standby onto the deck in 6.5 s with the first blend, within the 5-8 s of the final descent)", |c| c.descent_speed).positive(),
            part_row!(Landing, Real, "landing.impact_speed_min", "m/s", (Some(0.0), None), "Strategy 1: the least closing speed between the load and the deck at arrival the forecast may give (the deck not falling away from the load; default 0: the deck's relative vertical speed at most landing.descent_speed downwards)", |c| c.impact_speed_min),
            part_row!(Landing, Real, "landing.impact_speed_max", "m/s", (Some(0.0), None), "Strategy 1: the largest closing speed between the load and the deck at arrival the forecast may give (> landing.impact_speed_min; default 0.16 m/s: the deck's relative vertical speed at most landing.descent_speed upwards, a task choice)", |c| c.impact_speed_max).positive(),
            part_row!(Landing, Real, "landing.lateral_max", "m", (Some(0.0), None), "Strategy 1: the largest horizontal offset at arrival the forecast may give, of the deck point from where the load is held (landing.hover 1: its still point; 0: the deck point's mean in A over the predictor's window); default 0.3 m, a task choice", |c| c.lateral_max),
            part_row!(Landing, Real, "landing.wait_max", "s", (Some(0.0), None), "Strategy 1: the longest wait at landing.standby before the task gives up, a failed operation (finite, > 0; default 120 s, a task choice: about 14 peak periods of sea state 4, some 28 quiet instants of the relative heave)", |c| c.wait_max).positive(),
        ]
    }

    /// The descent from `height` when the hold ends: onto the deck (strategy 0) or to the
    /// standby height (strategy 1), with the profile's shape.
    pub fn first_descent(&self) -> Descent {
        let to = match self.strategy {
            Strategy::AtOnce => 0.0,
            Strategy::Quiet => self.standby,
        };
        match self.profile {
            Profile::Quintic => Descent::quintic(self.hold, self.height, to, self.lowering),
            Profile::ConstantSpeed if to == 0.0 => {
                Descent::onto_deck(self.hold, self.height, self.descent_speed)
            }
            Profile::ConstantSpeed => {
                Descent::constant_speed(self.hold, self.height, to, self.descent_speed)
            }
        }
    }

    /// The descent that ends on the deck: the first one for strategy 0, the final one from
    /// the standby height for strategy 1 once the planner has decided it (`None` before, or
    /// when the task gave up).
    pub fn final_descent(&self) -> Option<Descent> {
        match (self.strategy, self.decision) {
            (Strategy::AtOnce, _) => Some(self.first_descent()),
            (Strategy::Quiet, Decision::Descend(t0)) => {
                Some(Descent::onto_deck(t0, self.standby, self.descent_speed))
            }
            (Strategy::Quiet, _) => None,
        }
    }

    /// The time from the start of strategy 1's final descent to its arrival on the deck (s):
    /// from `standby` at `descent_speed` ([`Descent::onto_deck`]).
    pub fn final_arrival(&self) -> f64 {
        Descent::onto_deck(0.0, self.standby, self.descent_speed).arrival()
    }

    /// Strategy 1: when the load reaches the standby height and the wait begins (s).
    pub fn standby_from(&self) -> f64 {
        self.first_descent().end()
    }

    /// The time the task gave up (strategy 1 without a quiet moment within `wait_max`).
    pub fn gave_up_at(&self) -> Option<f64> {
        match self.decision {
            Decision::GaveUp(t) => Some(t),
            _ => None,
        }
    }

    /// The start of the descent that ends on the deck (s), once known.
    pub fn descent_start(&self) -> Option<f64> {
        self.final_descent().map(|d| d.t0)
    }

    /// The set point's height above the deck point at `t` (m): `height` while holding, then
    /// the lowering: a quintic smoothstep down to 0 over `lowering` (zero rate and acceleration
    /// at both ends; its peak speed is 15/8 height / lowering, at mid-lowering) or the
    /// constant-speed profile; for strategy 1 down to `standby`, held there until the planner's
    /// decision, then down to 0 at `descent_speed`; then 0.
    pub fn height_at(&self, t: f64) -> f64 {
        match self.final_descent() {
            Some(d) if t >= d.t0 => d.height(t),
            _ => self.first_descent().height(t),
        }
    }

    /// The rate of [`Self::height_at`] (m/s).
    pub fn rate_at(&self, t: f64) -> f64 {
        match self.final_descent() {
            Some(d) if t >= d.t0 => d.rate(t),
            _ => self.first_descent().rate(t),
        }
    }

    /// The height the still hover (`hover` 1) is held at, at `t`: [`Self::height_at`] until
    /// the final descent begins, its start height after.
    pub fn hold_height_at(&self, t: f64) -> f64 {
        match self.final_descent() {
            Some(d) if t >= d.t0 => d.from,
            _ => self.height_at(t),
        }
    }

    /// How far the final descent has come at `t`, from 0 (at its start height) to 1: the weight
    /// of the deck point against the still hover in the set point of `hover` 1.
    ///
    /// - The quintic's weight is its fall, 1 - height / start height: 1 on the deck, where the
    ///   quintic's rate is 0.
    /// - A descent that meets the deck at its speed ([`Descent::onto_deck`]) has merged by half
    ///   its start height: the weight is the quintic smoothstep of its fall over that first
    ///   half. A weight still moving at the touch would add its rate times the hold's height
    ///   above the deck point to the closing speed (with the linear weight, twice the descent's
    ///   speed with the deck at its mean); merged, the set point follows the deck point down at
    ///   the descent's speed.
    pub fn merge_at(&self, t: f64) -> f64 {
        match self.final_descent() {
            Some(d) if t > d.t0 => {
                if t >= d.arrival() || d.from <= 0.0 {
                    return 1.0;
                }
                let fall = 1.0 - d.height(t).max(0.0) / d.from;
                if d.to < 0.0 {
                    smoothstep((2.0 * fall).min(1.0))
                } else {
                    fall
                }
            }
            _ => 0.0,
        }
    }

    /// The set point's arrival on the deck (s): the end of the quintic lowering, the instant the
    /// constant-speed descent crosses the deck plane ([`Descent::onto_deck`]); infinite while
    /// strategy 1's planner has not decided, or when it gave up.
    pub fn landed_at(&self) -> f64 {
        self.final_descent().map_or(f64::INFINITY, |d| d.arrival())
    }

    /// The first value out of its row's range ([`Self::rows`]), by the row's name; then a
    /// standby above the hover height and speed limits that leave no band (strategy 1).
    pub fn refused(&self) -> Option<RowError> {
        if let Err(e) = check_ranges(&Self::rows::<Self>(), self) {
            return Some(e);
        }
        if self.strategy == Strategy::Quiet {
            if self.standby > self.height {
                return Some(RowError {
                    name: "landing.standby".into(),
                    value: self.standby.to_string(),
                    rule: format!(
                        "must be at most landing.height = {} (strategy 1 comes down to it)",
                        self.height
                    ),
                });
            }
            if self.impact_speed_max <= self.impact_speed_min {
                return Some(RowError {
                    name: "landing.impact_speed_max".into(),
                    value: self.impact_speed_max.to_string(),
                    rule: format!(
                        "must be above landing.impact_speed_min = {}",
                        self.impact_speed_min
                    ),
                });
            }
        }
        None
    }
}

/// One descent of the set point's height: from `from` to `to` (m) starting at `t0` (s), over
/// `duration`, with a profile's shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Descent {
    /// Its start (s).
    pub t0: f64,
    /// The height it starts from (m).
    pub from: f64,
    /// The height it ends at (m).
    pub to: f64,
    /// How long it takes (s).
    pub duration: f64,
    /// Its speed between the blends (m/s; 0 for the quintic).
    pub speed: f64,
    /// The quintic's shape, else the constant speed's.
    quintic: bool,
}

impl Descent {
    /// A quintic smoothstep over `duration` (zero rate and acceleration at both ends).
    pub fn quintic(t0: f64, from: f64, to: f64, duration: f64) -> Self {
        Self {
            t0,
            from,
            to,
            duration,
            speed: 0.0,
            quintic: true,
        }
    }

    /// At `speed` between two [`BLEND`]s that bring the rate from 0 to `-speed` and back as a
    /// quintic smoothstep of the time (the rate and the acceleration stay continuous); each
    /// blend covers speed BLEND / 2, so the whole takes (from - to) / speed + BLEND. A drop
    /// shorter than speed BLEND is made in 2 BLEND at the speed that covers it.
    pub fn constant_speed(t0: f64, from: f64, to: f64, speed: f64) -> Self {
        let drop = (from - to).max(0.0);
        let (speed, duration) = if drop == 0.0 {
            (0.0, 0.0)
        } else if drop >= speed * BLEND {
            (speed, drop / speed + BLEND)
        } else {
            (drop / BLEND, 2.0 * BLEND)
        };
        Self {
            t0,
            from,
            to,
            duration,
            speed,
            quintic: false,
        }
    }

    /// A constant-speed descent from `from` that meets the deck (height 0) at `speed`: the
    /// speed is held down to the deck plane and the closing blend lies past it, so the set
    /// point comes to rest speed BLEND / 2 below the deck (2 cm at 0.08 m/s). A load that
    /// touches when its set point does hits at the descent's speed, as a landing at constant
    /// speed means; the robot's set-down mode stops the vertical tracking at the touch, so the
    /// set point below the deck never presses the load into it (`contact.model` 1). A drop
    /// shorter than speed BLEND is made in two blends, as [`Self::constant_speed`]'s.
    pub fn onto_deck(t0: f64, from: f64, speed: f64) -> Self {
        Self::constant_speed(t0, from, -0.5 * speed * BLEND, speed)
    }

    /// Its end (s).
    pub fn end(&self) -> f64 {
        self.t0 + self.duration
    }

    /// When the height first reaches the deck (0; s): its start for one that starts on it, the
    /// end for one that ends on or above it; for one that goes past it ([`Self::onto_deck`]),
    /// where the constant speed crosses the deck, from / speed + BLEND / 2 after the start
    /// (the first blend covers speed BLEND / 2), when the first blend ends above the deck;
    /// else (a drop made in two blends) the crossing found by bisection (the height falls
    /// monotonically).
    pub fn arrival(&self) -> f64 {
        if self.from <= 0.0 {
            return self.t0;
        }
        if self.to >= 0.0 {
            return self.end();
        }
        if !self.quintic && self.from >= 0.5 * self.speed * BLEND {
            return self.t0 + self.from / self.speed + 0.5 * BLEND;
        }
        let (mut lo, mut hi) = (self.t0, self.end());
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.height(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    }

    /// The height at `t` (m).
    pub fn height(&self, t: f64) -> f64 {
        if self.quintic {
            let tau = ((t - self.t0) / self.duration).clamp(0.0, 1.0);
            let smooth = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
            return self.to + (self.from - self.to) * (1.0 - smooth);
        }
        let tau = t - self.t0;
        let (v, b, d) = (self.speed, BLEND, self.duration);
        if tau <= 0.0 {
            self.from
        } else if tau >= d {
            self.to
        } else if tau < b {
            self.from - v * b * blend_integral(tau / b)
        } else if tau <= d - b {
            self.from - v * (0.5 * b + (tau - b))
        } else {
            self.to + v * b * blend_integral((d - tau) / b)
        }
    }

    /// The rate of [`Self::height`] (m/s).
    pub fn rate(&self, t: f64) -> f64 {
        if self.quintic {
            let tau = (t - self.t0) / self.duration;
            if !(0.0..=1.0).contains(&tau) {
                return 0.0;
            }
            let u = tau * (1.0 - tau);
            return -(self.from - self.to) * 30.0 * u * u / self.duration;
        }
        let tau = t - self.t0;
        let (v, b, d) = (self.speed, BLEND, self.duration);
        if tau <= 0.0 || tau >= d {
            0.0
        } else if tau < b {
            -v * smoothstep(tau / b)
        } else if tau <= d - b {
            -v
        } else {
            -v * smoothstep((d - tau) / b)
        }
    }
}

/// The quintic smoothstep 10 u^3 - 15 u^4 + 6 u^5.
fn smoothstep(u: f64) -> f64 {
    u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
}

/// Its integral from 0 to `u`: 5/2 u^4 - 3 u^5 + u^6 (1/2 at u = 1).
fn blend_integral(u: f64) -> f64 {
    u * u * u * u * (2.5 + u * (-3.0 + u))
}

/// A smooth minimum of `a` and `b` over a width `k`: min(a, b) - k h^3 / 6 with
/// h = max(k - |a - b|, 0) / k. Never above min(a, b), equal to it where |a - b| >= k, twice
/// continuously differentiable.
fn smooth_min(a: f64, b: f64, k: f64) -> f64 {
    let h = (k - (a - b).abs()).max(0.0) / k;
    a.min(b) - k * h * h * h / 6.0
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
    /// The phase of the schedule at `t` ([`Phase`]): for strategy 1, hover while it waits at
    /// the standby height (and after it gave up), lowering while it comes down to it and in
    /// the final descent.
    pub fn phase_at(&self, t: f64) -> Phase {
        let first = self.first_descent();
        if t < first.t0 {
            return Phase::Hover;
        }
        if self.strategy == Strategy::Quiet && t < first.end() {
            return Phase::Lowering;
        }
        let Some(d) = self.final_descent() else {
            return Phase::Hover;
        };
        if t < d.t0 {
            return Phase::Hover;
        }
        let landed = d.arrival();
        if t < landed - TOUCHDOWN.min(0.5 * (landed - d.t0)) {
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
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransferError {
    /// A value of [`Receiver::rows`] or [`Landing::rows`] out of its range, by the row's name
    /// (`landing.lowering`, `receiver.deck.z`).
    #[error(transparent)]
    Refused(RowError),
    /// The receiver's motion cannot be made in that sea with those RAOs.
    #[error(transparent)]
    Sea(#[from] SeaError),
}

/// The receiver, its deck point and the landing task: the set point in A at any time.
#[derive(Debug, Clone)]
pub struct Transfer {
    crane: ShipMotion,
    receiver: ShipMotion,
    deck: Vector3<f64>,
    landing: Landing,
    /// Strategy 1's planner: the relative deck motion observed so far.
    planner: Option<Planner>,
}

/// Step of the central differences (s).
const STEP: f64 = 1.0 / 32.0;

/// What strategy 1's planner has observed: the relative deck motion ([`Transfer::relative_deck`])
/// at the predictor's sampling instants k / [`predictor::RATE`] from its first observation on,
/// the last [`predictor::WINDOW`] of them kept.
#[derive(Debug, Clone, PartialEq)]
struct Planner {
    /// Index of the first sample observed.
    first: i64,
    /// Index of the next sample to observe.
    next: i64,
    /// The last samples of x, y, z (oldest first).
    history: [VecDeque<f64>; 3],
}

/// Strategy 1's planner as saved in an FMU state: the index of its first and next samples and
/// its decision ([`Transfer::planner_state`], [`Transfer::restore_planner`]); what it observed is
/// a function of time, taken again on restore.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerState {
    /// Index of the first sample observed (t = index / RATE), `None` before any.
    pub first: Option<i64>,
    /// Index of the next sample to observe.
    pub next: i64,
    /// The decision.
    pub decision: Decision,
}

/// The predictor's forecast at one sampling instant (strategy 1's planner).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forecast {
    /// The sampling instant (s).
    pub time: f64,
    /// The arrival on the deck if the final descent started now (s).
    pub arrival: f64,
    /// The closing speed between the load and the deck at arrival (m/s, positive: they
    /// approach): the descent's speed less the deck's forecast rate down in the hold frame.
    pub impact_speed: f64,
    /// The deck point's forecast horizontal offset at arrival from where the load is held (m).
    pub lateral: f64,
}

impl Transfer {
    /// The transfer from the crane ship's motion (the rotator at its crane top), the sea both
    /// ships sail in, the receiver's RAOs and where it lies, and the task. Errors with the row
    /// of a refused value, or the sea's refusal of the receiver's motion.
    pub fn new(
        crane: ShipMotion,
        sea: &SeaState,
        response: &ShipResponse,
        receiver: &Receiver,
        landing: Landing,
    ) -> Result<Self, TransferError> {
        if let Some(e) = receiver.refused() {
            return Err(TransferError::Refused(e));
        }
        let ship = ShipMotion::placed(sea, response, receiver.placement)?;
        let [x, y, z] = receiver.deck;
        Self::with_parts(crane, ship, Vector3::new(x, y, z), landing)
    }

    /// The transfer from the crane ship's motion (the rotator at its crane top), the
    /// receiver's (placed in the same sea, [`ShipMotion::placed`]), the deck point in the
    /// receiver's axes and the task. Errors with the row of a refused value.
    pub fn with_parts(
        crane: ShipMotion,
        receiver: ShipMotion,
        deck: Vector3<f64>,
        landing: Landing,
    ) -> Result<Self, TransferError> {
        if let Some(e) = landing.refused() {
            return Err(TransferError::Refused(e));
        }
        let at = Receiver {
            placement: Placement::default(),
            deck: [deck.x, deck.y, deck.z],
        };
        if let Some(e) = at.refused() {
            return Err(TransferError::Refused(e));
        }
        let landing = Landing {
            decision: Decision::Pending,
            ..landing
        };
        let planner = (landing.strategy == Strategy::Quiet).then(|| Planner {
            first: 0,
            next: i64::MIN,
            history: Default::default(),
        });
        Ok(Self {
            crane,
            receiver,
            deck,
            landing,
            planner,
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

    /// The task, with the planner's decision so far.
    pub fn landing(&self) -> &Landing {
        &self.landing
    }

    /// The phase of the task's schedule at `t` ([`Landing::phase_at`]).
    pub fn phase(&self, t: f64) -> Phase {
        self.landing.phase_at(t)
    }

    /// The time the task gave up (strategy 1: no quiet moment within `landing.wait_max`), as
    /// far as the planner has been advanced: a failed operation.
    pub fn gave_up(&self) -> Option<f64> {
        self.landing.gave_up_at()
    }

    /// The load's target in N at `t`: the deck point raised by [`Self::height`] along the
    /// deck's normal (m), or for `hover` 1 the still hover merging into it.
    pub fn target_in_n(&self, t: f64) -> Vector3<f64> {
        match self.landing.hover {
            Hover::Follow => self.receiver_at(t).0,
            Hover::Still => self.still_from(t, &self.receiver.reference_at(t)).0,
        }
    }

    /// The load's target in N at `t` and the receiver's rotation ^N R_2 there, from one
    /// evaluation of its motion.
    fn receiver_at(&self, t: f64) -> (Vector3<f64>, Matrix3<f64>) {
        self.receiver_from(t, &self.receiver.reference_at(t))
    }

    /// [`Self::receiver_at`] from the receiver's motion `m` at `t` (its pose).
    fn receiver_from(&self, t: f64, m: &RotatorMotion) -> (Vector3<f64>, Matrix3<f64>) {
        let r_2 = rotation_zyx(&m.attitude);
        let lever = self.deck - Vector3::new(0.0, 0.0, self.height(t));
        (m.position + r_2 * lever, r_2)
    }

    /// The deck point's mean position in N: the receiver's placement (its mean position at the
    /// mean water level, its heading) with the deck lever.
    pub fn mean_deck_point(&self) -> Vector3<f64> {
        let at = self.receiver.placement();
        let r = rotation_zyx(&Vector3::new(0.0, 0.0, at.heading));
        Vector3::new(at.north, at.east, 0.0) + r * self.deck
    }

    /// `hover` 1: the load's target in N at `t` and its attitude ^N R_C. The still point: above
    /// [`Self::mean_deck_point`] by [`Landing::hold_height_at`], lifted by a smooth minimum
    /// ([`GUARD_BLEND`]) to stay min(`hover_clearance`, that height) above the deck plane
    /// along its normal, level with the receiver's heading; during the final descent it moves
    /// to the deck point raised by [`Self::height`] with the weight [`Landing::merge_at`] (the
    /// position in N and the zyx angles in N both); `m` is the receiver's motion at `t` (its
    /// pose).
    fn still_from(&self, t: f64, m: &RotatorMotion) -> (Vector3<f64>, Matrix3<f64>) {
        let l = &self.landing;
        let r_2 = rotation_zyx(&m.attitude);
        let w = l.merge_at(t);
        let deck_point = m.position + r_2 * self.deck;
        let normal = r_2.column(2).into_owned();
        let follow = deck_point - normal * self.height(t);
        if w >= 1.0 {
            return (follow, r_2);
        }
        let mean = self.mean_deck_point();
        let h = l.hold_height_at(t);
        let clearance = l.hover_clearance.min(h);
        // the down coordinate at which the point above the mean is `clearance` above the deck
        // plane: -n . (q - p_d) = clearance
        let (dx, dy) = (mean.x - deck_point.x, mean.y - deck_point.y);
        let limit = deck_point.z - (clearance + normal.x * dx + normal.y * dy) / normal.z;
        let hold = Vector3::new(mean.x, mean.y, smooth_min(mean.z - h, limit, GUARD_BLEND));
        let level = Vector3::new(0.0, 0.0, self.receiver.placement().heading);
        if w <= 0.0 {
            return (hold, rotation_zyx(&level));
        }
        let deck_angles = euler_zyx(&r_2);
        let mut psi = level;
        for i in 0..3 {
            psi[i] += w * wrap(deck_angles[i] - level[i]);
        }
        (hold + (follow - hold) * w, rotation_zyx(&psi))
    }

    /// The set point of B and C in A at `t`: [x_b, Psi_b, x_c, Psi_c].
    pub fn pose(&self, t: f64) -> Vector12 {
        self.pose_from(t, &self.crane.at(t), &self.receiver.reference_at(t))
    }

    /// The set point at t0 + k dt for k < n with the crane ship's motion at the rotator there
    /// (its rates and accelerations too: A's motion), for a reader that samples on a grid only
    /// (`cablesim reach`): [`Self::pose`] from each ship's motion summed once per instant
    /// along the grid ([`ShipMotion::sweep`], [`ShipMotion::reference_sweep`]; the receiver's
    /// pose only), no window built. Within about 1e-12 of [`Self::pose`] and of the crane's
    /// [`ShipMotion::at`] (the windows' own agreement with the exact sum).
    pub fn pose_sweep(
        &self,
        t0: f64,
        dt: f64,
        n: usize,
    ) -> impl ExactSizeIterator<Item = (Vector12, RotatorMotion)> + '_ {
        self.crane
            .sweep(t0, dt, n)
            .zip(self.receiver.reference_sweep(t0, dt, n, false))
            .enumerate()
            .map(move |(k, (a, m))| (self.pose_from(t0 + k as f64 * dt, &a, &m), a))
    }

    /// [`Self::pose`] from the crane ship's motion at the rotator `a` and the receiver's `m`
    /// (their poses) at `t`.
    fn pose_from(&self, t: f64, a: &RotatorMotion, m: &RotatorMotion) -> Vector12 {
        let r_a = rotation_zyx(&a.attitude);
        let (q, r_c) = match self.landing.hover {
            Hover::Follow => self.receiver_from(t, m),
            Hover::Still => self.still_from(t, m),
        };
        let x_c = r_a.transpose() * (q - a.position);
        let psi_c = euler_zyx(&(r_a.transpose() * r_c));
        let mut x = Vector12::zeros();
        x.fixed_rows_mut::<3>(0)
            .copy_from(&(x_c - Vector3::new(0.0, 0.0, self.landing.spreader_above)));
        x[5] = psi_c.z;
        x.fixed_rows_mut::<3>(6).copy_from(&x_c);
        x.fixed_rows_mut::<3>(9).copy_from(&psi_c);
        x
    }

    /// The deck frame's pose in A at `t` (module [`crate::deck`]): the landing point and the
    /// zyx Euler angles of ^A R_2.
    pub fn deck_pose(&self, t: f64) -> [f64; 6] {
        let a = self.crane.at(t);
        let r_a = rotation_zyx(&a.attitude);
        let m = self.receiver.reference_at(t);
        let r_2 = rotation_zyx(&m.attitude);
        let p = r_a.transpose() * (m.position + r_2 * self.deck - a.position);
        let psi = euler_zyx(&(r_a.transpose() * r_2));
        [p.x, p.y, p.z, psi.x, psi.y, psi.z]
    }

    /// The deck's motion in A at `t`: [`Self::deck_pose`] with its rates and accelerations
    /// (five-point central differences, angles unwrapped), what the robot's `deck.*` inputs take.
    pub fn deck(&self, t: f64) -> crate::deck::DeckMotion {
        let x = self.deck_pose(t);
        let near = |dt: f64| {
            let mut y = self.deck_pose(t + dt);
            for i in 3..6 {
                y[i] = x[i] + wrap(y[i] - x[i]);
            }
            y
        };
        let (m2, m1, p1, p2) = (near(-2.0 * STEP), near(-STEP), near(STEP), near(2.0 * STEP));
        let (mut rate, mut acc) = ([0.0; 6], [0.0; 6]);
        for i in 0..6 {
            rate[i] = (m2[i] - p2[i] + (p1[i] - m1[i]) * 8.0) / (12.0 * STEP);
            acc[i] =
                ((p1[i] + m1[i]) * 16.0 - (p2[i] + m2[i]) - x[i] * 30.0) / (12.0 * STEP * STEP);
        }
        crate::deck::DeckMotion {
            t0: t,
            pose: x,
            rate,
            acc,
        }
    }

    /// The relative deck motion strategy 1's predictor sees at `t`: the deck point in the frame
    /// the load is held in, A for `hover` 0 (as the robot on the crane ship must follow it), N
    /// for `hover` 1 (m).
    pub fn relative_deck(&self, t: f64) -> Vector3<f64> {
        match self.landing.hover {
            Hover::Follow => {
                let p = self.deck_pose(t);
                Vector3::new(p[0], p[1], p[2])
            }
            Hover::Still => {
                let m = self.receiver.reference_at(t);
                m.position + rotation_zyx(&m.attitude) * self.deck
            }
        }
    }

    /// Advances strategy 1's planner to `t` (nothing for strategy 0): it observes the relative
    /// deck motion at every sampling instant up to `t` it has not seen, and at each one, once
    /// the load waits at the standby height and a full window is observed, asks the predictor
    /// ([`Self::forecast`]); the first forecast within the limits starts the final descent at
    /// that instant, the first instant `wait_max` after the wait began without one gives up.
    /// It observes from the schedule's origin t = 0 on, so the decision is the same however
    /// the calls split the time, and however late the first (a first call at 100 s observes
    /// the 400 instants since 0 at once, deciding at each as it would have then): a host
    /// advances it at each communication point before it samples the set point (the runner,
    /// ShipMotion), so the set point never depends on the motion after `t`.
    pub fn advance(&mut self, t: f64) {
        let Some(mut p) = self.planner.take() else {
            return;
        };
        if p.next == i64::MIN {
            // from the schedule's origin t = 0 (or an earlier first instant): the decision is a
            // function of the configuration alone, however late the first call
            p.first = ((t * predictor::RATE - 1e-6).ceil() as i64).min(0);
            p.next = p.first;
        }
        while self.landing.decision == Decision::Pending
            && p.next as f64 * predictor::STEP <= t + 1e-6
        {
            let tk = p.next as f64 * predictor::STEP;
            let x = self.relative_deck(tk);
            for (h, v) in p.history.iter_mut().zip(x.iter()) {
                if h.len() == predictor::WINDOW {
                    h.pop_front();
                }
                h.push_back(*v);
            }
            p.next += 1;
            let from = self.landing.standby_from();
            if tk < from {
                continue;
            }
            if tk >= from + self.landing.wait_max {
                self.landing.decision = Decision::GaveUp(tk);
            } else if let Some(f) = self.forecast_from(&p, tk) {
                let l = &self.landing;
                let quiet = (l.impact_speed_min..=l.impact_speed_max).contains(&f.impact_speed)
                    && f.lateral <= l.lateral_max;
                if quiet {
                    self.landing.decision = Decision::Descend(tk);
                }
            }
        }
        self.planner = Some(p);
    }

    /// A copy of this transfer with its planner advanced to `t` ([`Self::advance`]): the
    /// schedule as a run up to `t` decides it, for a reader that takes the whole schedule at
    /// once (`cablesim reach`, the summary).
    pub fn planned(&self, t: f64) -> Self {
        let mut c = self.clone();
        c.advance(t);
        c
    }

    /// The predictor's forecast at the last instant the planner observed, if it has a full
    /// window (strategy 1 only).
    pub fn forecast(&self) -> Option<Forecast> {
        let p = self.planner.as_ref()?;
        self.forecast_from(p, (p.next - 1) as f64 * predictor::STEP)
    }

    /// The forecast from the planner's history, its last sample taken at `now`.
    fn forecast_from(&self, p: &Planner, now: f64) -> Option<Forecast> {
        if p.history[2].len() < predictor::WINDOW {
            return None;
        }
        let l = &self.landing;
        let duration = l.final_arrival();
        let s = duration / predictor::STEP;
        let steps = s.ceil() as usize + 2;
        let mut at = [0.0; 3];
        let mut rate = 0.0;
        for (i, h) in p.history.iter().enumerate() {
            let h: Vec<f64> = h.iter().copied().collect();
            let h = h.as_slice();
            let model = ArModel::fit(h, predictor::ORDER)?;
            let ahead = model.forecast(h, steps);
            let last = h[h.len() - 1];
            at[i] = predictor::at_steps(last, &ahead, s);
            if i == 2 {
                let up = predictor::at_steps(last, &ahead, s + 1.0);
                let down = predictor::at_steps(last, &ahead, (s - 1.0).max(0.0));
                rate = (up - down) / (predictor::STEP * (s + 1.0 - (s - 1.0).max(0.0)));
            }
        }
        let reference = match l.hover {
            Hover::Still => self.mean_deck_point(),
            Hover::Follow => {
                let mean = |h: &VecDeque<f64>| h.iter().sum::<f64>() / h.len() as f64;
                Vector3::new(mean(&p.history[0]), mean(&p.history[1]), 0.0)
            }
        };
        Some(Forecast {
            time: now,
            arrival: now + duration,
            impact_speed: l.descent_speed - rate,
            lateral: (at[0] - reference.x).hypot(at[1] - reference.y),
        })
    }

    /// Strategy 1's planner for an FMU state (`None` for strategy 0).
    pub fn planner_state(&self) -> Option<PlannerState> {
        self.planner.as_ref().map(|p| PlannerState {
            first: (p.next != i64::MIN).then_some(p.first),
            next: p.next,
            decision: self.landing.decision,
        })
    }

    /// Restores what [`Self::planner_state`] gave, observing again the samples it held (the
    /// relative deck motion is a function of time). Ignored for strategy 0.
    pub fn restore_planner(&mut self, state: &PlannerState) {
        let Some(p) = self.planner.as_mut() else {
            return;
        };
        self.landing.decision = state.decision;
        p.history = Default::default();
        let Some(first) = state.first else {
            p.next = i64::MIN;
            return;
        };
        p.first = first;
        p.next = state.next.max(first);
        let from = first.max(p.next - predictor::WINDOW as i64);
        let mut history: [VecDeque<f64>; 3] = Default::default();
        for k in from..p.next {
            let x = self.relative_deck(k as f64 * predictor::STEP);
            for (h, v) in history.iter_mut().zip(x.iter()) {
                h.push_back(*v);
            }
        }
        if let Some(p) = self.planner.as_mut() {
            p.history = history;
        }
    }

    /// The set point with its rates and accelerations at `t` (five-point central differences
    /// of [`Self::pose`]; angles unwrapped against the pose at `t`).
    pub fn sample(&self, t: f64) -> TargetSample {
        let x = self.pose(t);
        differenced(
            x,
            [-2.0 * STEP, -STEP, STEP, 2.0 * STEP].map(|dt| self.pose(t + dt)),
        )
    }

    /// [`Self::sample`] from the poses of [`Self::pose_sweep`] (at t, t + h, t + 2 h and back,
    /// h = 1/32 s), for a reader that samples a few instants only (`cablesim reach`): no window
    /// built. The pose within about 1e-12 of [`Self::sample`]'s (the windows' agreement with
    /// the exact sum), its rates and accelerations that over h and h^2.
    pub fn sample_sweep(&self, t: f64) -> TargetSample {
        let poses =
            |h: f64| -> Vec<Vector12> { self.pose_sweep(t, h, 3).map(|(x, _)| x).collect() };
        let (ahead, behind) = (poses(STEP), poses(-STEP));
        differenced(ahead[0], [behind[2], behind[1], ahead[1], ahead[2]])
    }
}

/// The set point `x` with its rates and accelerations from its poses at -2 h, -h, h and 2 h
/// (h = [`STEP`]): five-point central differences, the angles unwrapped against `x`.
fn differenced(x: Vector12, near: [Vector12; 4]) -> TargetSample {
    let [m2, m1, p1, p2] = near.map(|mut y| {
        for i in [3, 4, 5, 9, 10, 11] {
            y[i] = x[i] + wrap(y[i] - x[i]);
        }
        y
    });
    TargetSample {
        x,
        v: (m2 - p2 + (p1 - m1) * 8.0) / (12.0 * STEP),
        a: ((p1 + m1) * 16.0 - (p2 + m2) - x * 30.0) / (12.0 * STEP * STEP),
    }
}

/// The set point a run hands the robot at `t`, with its rates and accelerations: the task's
/// ([`Transfer::sample`]) when there is one, else the paper's, at rest. `None` when a value is
/// not finite (the caller names the time).
pub fn set_point(task: Option<&Transfer>, t: f64) -> Option<TargetSample> {
    let s = match task {
        Some(task) => task.sample(t),
        None => TargetSample {
            x: paper_set_point(),
            v: Vector12::zeros(),
            a: Vector12::zeros(),
        },
    };
    s.x.iter()
        .chain(&s.v)
        .chain(&s.a)
        .all(|v| v.is_finite())
        .then_some(s)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Value;

    #[test]
    fn the_rows_reach_their_fields_and_refuse_by_name() {
        let mut l = Landing::default();
        assert_eq!(l.refused(), None);
        let rows = Landing::rows::<Landing>();
        let names: Vec<&str> = rows.iter().map(|r| &*r.name).collect();
        assert_eq!(
            names,
            [
                "landing.height",
                "landing.hold",
                "landing.lowering",
                "landing.spreader_above",
                "landing.hover",
                "landing.hover_clearance",
                "landing.strategy",
                "landing.profile",
                "landing.standby",
                "landing.descent_speed",
                "landing.impact_speed_min",
                "landing.impact_speed_max",
                "landing.lateral_max",
                "landing.wait_max"
            ]
        );
        rows[1].set(&mut l, Value::Real(5.0)).unwrap();
        assert_eq!(l.hold, 5.0);
        l.lowering = 0.0;
        let e = l.refused().unwrap();
        assert_eq!(
            (e.name.as_str(), e.value.as_str()),
            ("landing.lowering", "0")
        );
        let mut r = Receiver::default();
        let rows = Receiver::rows::<Receiver>();
        rows[5].set(&mut r, Value::Real(f64::NAN)).unwrap();
        assert!(r.deck[2].is_nan());
        assert_eq!(r.refused().unwrap().name, "receiver.deck.z");
        for key in Receiver::SCENARIO_REQUIRED {
            assert!(rows
                .iter()
                .any(|row| row.name.starts_with(&format!("receiver.{key}"))));
        }
    }

    #[test]
    fn the_phases_follow_the_schedule() {
        let l = Landing::default();
        let at = |t| l.phase_at(t).name();
        assert_eq!(
            [at(0.0), at(60.0), at(78.9), at(79.0), at(80.9), at(81.0)],
            [
                "hover",
                "lowering",
                "lowering",
                "touchdown",
                "touchdown",
                "seated"
            ]
        );
        for p in Phase::ALL {
            assert_eq!(Phase::from_name(p.name()), Some(p));
        }
        assert_eq!(Phase::from_name("landed"), None);
    }

    #[test]
    fn the_constant_speed_profile_keeps_its_speed_between_smooth_blends() {
        let l = Landing {
            profile: Profile::ConstantSpeed,
            ..Landing::default()
        };
        // 2 m at 0.08 m/s onto the deck, and the closing blend's 2 cm past it: 25.25 s and the
        // blends' 0.5 s; on the deck at the speed, 0.5 s before the end
        let d = l.first_descent();
        assert_eq!((d.t0, d.speed), (60.0, 0.08));
        assert!((d.duration - 25.75).abs() < 1e-12, "{}", d.duration);
        assert!((l.landed_at() - 85.25).abs() < 1e-12, "{}", l.landed_at());
        assert!(l.height_at(l.landed_at()).abs() < 1e-12);
        assert_eq!(l.rate_at(l.landed_at()), -0.08);
        assert_eq!(l.rate_at(70.0), -0.08);
        assert_eq!(l.height_at(59.0), 2.0);
        assert!((l.height_at(86.0) + 0.02).abs() < 1e-15);
        let (h, mut last_rate, mut last_h) = (1e-4, 0.0, 2.0);
        for k in 0..=(30.0 / h) as usize {
            let t = 58.0 + k as f64 * h;
            let (x, r) = (l.height_at(t), l.rate_at(t));
            // continuous height and rate, the rate the height's
            assert!((x - last_h).abs() <= 0.08 * h + 1e-12, "t = {t}");
            assert!((r - last_rate).abs() < 0.08 * 2.0 * h / BLEND, "t = {t}");
            if k > 0 {
                assert!(
                    ((x - last_h) / h - 0.5 * (r + last_rate)).abs() < 1e-6,
                    "t = {t}"
                );
            }
            (last_h, last_rate) = (x, r);
        }
        // the phases of that schedule
        assert_eq!(l.phase_at(84.24), Phase::Lowering);
        assert_eq!(l.phase_at(84.26), Phase::Touchdown);
        assert_eq!(l.phase_at(86.24), Phase::Touchdown);
        assert_eq!(l.phase_at(86.26), Phase::Seated);
        // a descent that ends above the deck arrives at its end, the quintic too
        let above = Descent::constant_speed(0.0, 2.0, 0.5, 0.08);
        assert_eq!(above.arrival(), above.end());
        assert_eq!(Landing::default().landed_at(), 80.0);
        // one shorter than the blends meets the deck inside them, found by bisection
        let short = Descent::onto_deck(0.0, 0.005, 0.08);
        assert!(short.height(short.arrival()).abs() < 1e-12);
        assert!(short.arrival() > 0.0 && short.arrival() < short.end());
        // a drop shorter than the blends' own is made in two blends
        let short = Descent::constant_speed(0.0, 0.01, 0.0, 0.08);
        assert_eq!(short.duration, 2.0 * BLEND);
        assert!((short.height(BLEND) - 0.005).abs() < 1e-15);
    }

    #[test]
    fn strategy_1_waits_at_the_standby_height_until_its_decision() {
        let mut l = Landing {
            strategy: Strategy::Quiet,
            ..Landing::default()
        };
        assert_eq!(l.standby_from(), 80.0);
        assert_eq!((l.height_at(90.0), l.landed_at()), (0.5, f64::INFINITY));
        assert_eq!(l.phase_at(70.0), Phase::Lowering);
        assert_eq!(l.phase_at(500.0), Phase::Hover);
        l.decision = Decision::Descend(100.0);
        // on the deck at the descent's speed after 0.5 / 0.08 s and the first blend's half
        assert!((l.final_arrival() - (0.5 / 0.08 + 0.5 * BLEND)).abs() < 1e-12);
        assert_eq!(l.landed_at(), 100.0 + l.final_arrival());
        assert_eq!(l.height_at(100.0), 0.5);
        assert_eq!(l.rate_at(103.0), -0.08);
        assert!(l.height_at(l.landed_at()).abs() < 1e-12);
        assert_eq!(l.rate_at(l.landed_at()), -0.08);
        assert_eq!(l.merge_at(99.0), 0.0);
        assert_eq!(l.merge_at(110.0), 1.0);
        let at = |t: f64| l.phase_at(t);
        assert_eq!(
            [at(99.9), at(100.1), at(106.0), at(108.0)],
            [
                Phase::Hover,
                Phase::Lowering,
                Phase::Touchdown,
                Phase::Seated
            ]
        );
        l.decision = Decision::GaveUp(200.0);
        assert_eq!((l.gave_up_at(), l.height_at(300.0)), (Some(200.0), 0.5));
        assert_eq!(l.phase_at(300.0), Phase::Hover);
    }

    #[test]
    fn bad_strategy_figures_are_refused_by_name_value_and_range() {
        let refused = |f: fn(&mut Landing)| {
            let mut l = Landing {
                strategy: Strategy::Quiet,
                ..Landing::default()
            };
            f(&mut l);
            let e = l.refused().expect("refused");
            format!("{e}")
        };
        let e = refused(|l| l.wait_max = f64::INFINITY);
        assert_eq!(
            e,
            "invalid landing.wait_max = inf: must be finite and positive"
        );
        let e = refused(|l| l.wait_max = 0.0);
        assert_eq!(
            e,
            "invalid landing.wait_max = 0: must be finite and positive"
        );
        let e = refused(|l| l.wait_max = f64::NAN);
        assert!(e.contains("landing.wait_max = NaN"), "{e}");
        let e = refused(|l| l.standby = -0.1);
        assert_eq!(
            e,
            "invalid landing.standby = -0.1: must be finite and at least 0"
        );
        let e = refused(|l| l.standby = 2.5);
        assert!(
            e.contains("landing.standby = 2.5: must be at most landing.height = 2"),
            "{e}"
        );
        let e = refused(|l| l.descent_speed = 0.0);
        assert_eq!(
            e,
            "invalid landing.descent_speed = 0: must be finite and positive"
        );
        let e = refused(|l| l.descent_speed = -1.0);
        assert!(e.contains("landing.descent_speed = -1"), "{e}");
        let e = refused(|l| l.impact_speed_max = 0.0);
        assert!(e.contains("landing.impact_speed_max = 0"), "{e}");
        let e = refused(|l| l.hover_clearance = -1.0);
        assert!(e.contains("landing.hover_clearance = -1"), "{e}");
        // a choice outside its list: its row's range names it
        let rows = Landing::rows::<Landing>();
        let hover = rows.iter().find(|r| r.name == "landing.hover").unwrap();
        let e = hover.set_checked(&mut Landing::default(), Value::Integer(2));
        assert_eq!(
            e.unwrap_err().to_string(),
            "invalid landing.hover = 2: must be in [0, 1]"
        );
    }

    #[test]
    fn without_a_task_the_set_point_is_the_papers_at_rest() {
        let s = set_point(None, 12.5).unwrap();
        assert_eq!(s.x, paper_set_point());
        assert!(s.v.iter().chain(&s.a).all(|&v| v == 0.0));
    }
}
