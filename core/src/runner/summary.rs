//! The machine-readable summary of a run: what `cablesim run` writes to `summary.json`.
//!
//! A [`SummaryBuilder`] is fed the outputs after every output interval ([`SummaryBuilder::record`])
//! and, when the simulation's step fails, the reason ([`SummaryBuilder::lost_control`]);
//! [`SummaryBuilder::finish`] gives the serializable [`Summary`].
//!
//! Definitions (all over the recorded output instants, i.e. every `output_interval`):
//!
//! - **tracking error**, per body: the position error is |(x, y, z) - target| (m; with the
//!   contact on, version 5, the end-effector's is its box bottom's, which the set point aims),
//!   the attitude
//!   error |(roll, pitch, yaw) - target| (rad); `max` and `rms` count only instants at or after
//!   `settle_time` (the reaching phase from the initial state is not tracking); `null` when
//!   the run ended before it.
//! - **tension**: `min` and `max` of the applied tensions over all cables; `least_margin` is
//!   the smallest distance of a *commanded* tension to the limits, min(T_cmd - tension_min,
//!   tension_max - T_cmd) (N): negative when the controller asked for more than the winches
//!   can give.
//! - **slack**: `events` counts the instants at which a cable becomes slack (its commanded
//!   tension drops below tension_min after an instant where it did not), summed over cables;
//!   `time` is the time during which at least one cable is slack (s), counting each interval
//!   whose end is slack.
//! - **allocation_active_time**: time during which the feasible allocation's bounds bound (s),
//!   counting each interval whose end has `control.allocation_active` set (0 with the exact
//!   allocation, which never binds).
//! - **allocation**: the least `control.tension_margin_low` and `control.tension_margin_high`
//!   (N), the largest residual per priority level (`control.residual_*`, N and N m, after
//!   `settle_time`), the controller evaluations with the bounds binding, and the episodes in
//!   which the end-effector rows could not be met (effector force residual above
//!   [`EFFECTOR_RESIDUAL_WARNING`]).
//! - **ship_load**: the extremes of the cables' force (N) and moment (N m) on the rotator, per
//!   NED axis (`rotator.force.*`, `rotator.moment.*`), and of their norms.
//! - **placement** (version 3): the end-effector's position error split into the axes of its
//!   set point's frame (with the contact on, version 5: of the box's bottom, which the set
//!   point then aims): for a ship-to-ship task the receiving deck's (x along the receiver,
//!   y across it, z down its normal), otherwise A's (the set point's attitude in A, zero
//!   unless the targets tilt it). `along_max`, `across_max` and `vertical_max` are the largest
//!   |component| (m) from `from` on: the landing instant of a task, otherwise `settle_time`.
//! - **landing** (a task only): the instant the load comes down to the deck's height
//!   (its height above the deck point along the normal, the set point's height less the
//!   error's normal component, crosses zero after the lowering began; interpolated between
//!   samples), and its closing speed there, the relative vertical speed towards the deck
//!   (m/s), from the error's rate and the set point's. `reached` is false when the load had
//!   not come down by the run's end: then the instant is the first sample after the lowering's
//!   end.
//! - **tension.static**: each cable's static tension, the tensions that hold both bodies at
//!   rest at the first set point with A level (J T = gravity's wrench); `static_fraction_min`
//!   the least applied tension over a cable's static one from `settle_time` on (cables with a
//!   static tension above zero), `margin_fraction_min` the least (tension_max - T) / tension_max
//!   of the applied tensions from `settle_time` on.
//! - **drives**: `limit_time`, the time with any drive at a limit (s), `winch.limit_time` at
//!   the end (0 on ideal winches).
//! - **core**: the library's version and the FMU's GUID, so a result names the model it
//!   came from.
//! - **governor** (version 4; `null` with `control.governor` = 0): `active_time`, the time
//!   with `control.governor_active` set (s), `active_share` that over the time completed, and
//!   `reason_time`, per bit of
//!   `control.governor_reason` (`torque`, `speed`, `power`, `reach`, `geometry`) the time it
//!   was set, counting each interval whose end has it. With the governor on, the tracking and
//!   placement errors are from the set point given, not the governed one.
//! - **clearance** (version 4; a task only): the least clearance of the load above the
//!   receiving deck before touchdown ([`ClearanceStats`]).
//! - **control_lost.cause** (version 4): the physical cause a loss of control is put down to
//!   ([`crate::sim::LossCause`]: `reach`, `drive` with its `limit` bits, `slack`, `geometry`).
//! - **contact** (version 5; `null` with `contact.model` = 0): the touchdown, from the contact
//!   monitor at the end of the run: `impact_speed` (`contact.impact_speed`, m/s, the closing
//!   speed at the first contact), `rehits` (`contact.rehits`), `slip` (`contact.slip`, m, the
//!   bottom's travel over the deck while seated), `seated_at` (the first output instant with
//!   `contact.state` = 2, s; `null` if never), and `placement`, the end-effector's position
//!   error in the set point's axes (as **placement** above) over the fixed window
//!   [`SEATED_WINDOW`] = 30 s from `seated_at` on (`null` before seating).
//! - **slack.real_time** (version 5): the time during which at least one cable carries no
//!   tension (`cable[i].carries` false: the tension the cable really carries, not the command),
//!   counting each interval whose end has it. `slack.time` keeps its meaning (commanded slack).
//! - **snatch** (version 5; `null` when no cable went really slack): the peak tension a cable
//!   carries after a slack episode of its own (from the first instant it carries again to the
//!   end of the run), the largest over the cables (`tension_max`, N), against
//!   `cable.tension_max` (`limit_fraction`) and `cable.breaking_force` (`breaking_fraction`;
//!   `null` when the breaking force is not given).
//! - **gave_up** (version 5): the instant a `landing.strategy` 1 task gave up (no quiet moment
//!   within `landing.wait_max`: a failed operation), `null` otherwise.
//!
//! With the contact on, a task's case ends [`SEATED_WINDOW`] after seating: the runner stops the
//! run there ([`crate::runner::scenario::Scenario::run`]), so its length comes from the task;
//! `stop_time` stays the requested one and `time_completed` is where it stopped.

use crate::euler::rotation_zyx;
use crate::names::{BODIES, NED, ROTATOR_AXES};
use crate::params::{AllocationMethod, Params, Switching};
use crate::plant::kinematics::{structure_matrix, Configuration, Vector12, CABLES};
use crate::sim::Outputs;
use crate::transfer::Landing;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Version of the summary's layout; bumped when a field changes meaning.
pub const SUMMARY_VERSION: u32 = 5;

/// The window after seating over which a touchdown's placement is judged, and after which a
/// task's run ends (s).
pub const SEATED_WINDOW: f64 = 30.0;

/// The end-effector force residual (N) above which its rows count as not met.
pub use crate::control::EFFECTOR_RESIDUAL_WARNING;

/// What the tension allocation did over a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AllocationStats {
    /// Least `control.tension_margin_low` (N).
    pub margin_low_min: f64,
    /// Least `control.tension_margin_high` (N).
    pub margin_high_min: f64,
    /// Largest `control.residual_effector_force` after settle_time (N).
    pub residual_effector_force_max: f64,
    /// Largest `control.residual_effector_moment` after settle_time (N m).
    pub residual_effector_moment_max: f64,
    /// Largest `control.residual_spreader_position` after settle_time (N).
    pub residual_spreader_position_max: f64,
    /// Largest `control.residual_spreader_attitude` after settle_time (N m).
    pub residual_spreader_attitude_max: f64,
    /// Controller evaluations with the bounds binding (sum of `control.allocation_count`).
    pub evaluations: u64,
    /// Episodes (after settle_time) in which the end-effector rows were not met.
    pub effector_unmet_episodes: u64,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The run reached its stop time.
    Completed,
    /// The simulation's step failed: the robot is out of control.
    ControlLost,
}

/// The loss of control: when and why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlLoss {
    /// Time of the last completed output interval (s).
    pub time: f64,
    /// The simulation's message.
    pub reason: String,
    /// The physical cause it is put down to (`reach`, `drive`, `slack`, `geometry`:
    /// [`crate::sim::LossCause`]), when the simulation gave one.
    #[serde(default)]
    pub cause: Option<String>,
    /// With a drive's cause, its `winch[i].limit` bits (1 torque, 2 speed, 4 power).
    #[serde(default)]
    pub limit: Option<u8>,
}

/// Largest and RMS value of an error (m or rad).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ErrorStats {
    /// Largest value.
    pub max: f64,
    /// Root mean square.
    pub rms: f64,
}

/// Tracking errors of one body.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyTracking {
    /// Norm of the position error (m).
    pub position: ErrorStats,
    /// Norm of the Euler-angle error (rad).
    pub attitude: ErrorStats,
}

/// Tension extremes (N).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TensionStats {
    /// Lowest applied tension.
    pub min: f64,
    /// Highest applied tension.
    pub max: f64,
    /// Least distance of a commanded tension to [tension_min, tension_max]; negative beyond.
    pub least_margin: f64,
    /// The lower limit cable.tension_min.
    pub limit_min: f64,
    /// The upper limit cable.tension_max.
    pub limit_max: f64,
    /// Each cable's static tension at the first set point (N); `None` at a singular pose.
    #[serde(rename = "static")]
    pub static_: Option<[f64; CABLES]>,
    /// Least applied tension over its cable's static tension, from settle_time on.
    pub static_fraction_min: Option<f64>,
    /// Least (tension_max - T) / tension_max of the applied tensions, from settle_time on.
    pub margin_fraction_min: Option<f64>,
}

/// The frame the placement is judged in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlacementFrame {
    /// The receiving ship's deck (a ship-to-ship task).
    Deck,
    /// The rotator frame A (the set point's attitude in it).
    Rotator,
}

/// The end-effector's position error in the axes of its set point's frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlacementStats {
    /// The frame.
    pub frame: PlacementFrame,
    /// Errors count from this time on (s).
    pub from: f64,
    /// Largest |x component| (m): along the receiver (or A's x).
    pub along_max: f64,
    /// Largest |y component| (m): across it.
    pub across_max: f64,
    /// Largest |z component| (m): along the deck's normal.
    pub vertical_max: f64,
    /// Samples counted.
    pub samples: u64,
}

/// The load's arrival on the deck.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LandingStats {
    /// The load came down to the deck's height before the run ended.
    pub reached: bool,
    /// The instant (s).
    pub time: f64,
    /// Closing speed towards the deck there (m/s; positive: coming down on it).
    pub speed: f64,
}

/// What the reference governor did over a run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct GovernorStats {
    /// Time with `control.governor_active` set (s).
    pub active_time: f64,
    /// `active_time` over the time completed.
    pub active_share: f64,
    /// Per `control.governor_reason` bit, by name, the time it was set (s).
    pub reason_time: BTreeMap<String, f64>,
}

/// The load's clearance above the receiving deck before touchdown (the hover and lowering
/// phases of the task's schedule): the height of the end-effector's origin above the deck
/// plane, less the height the set point given has there at that instant (m; negative: closer
/// to the deck than the task asks).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ClearanceStats {
    /// The least clearance of the end-effector (m).
    pub min: f64,
    /// When (s).
    pub time: f64,
    /// The least clearance of the set point the law tracked (the governed one; 0 without the
    /// governor) (m).
    pub set_point_min: f64,
}

/// The names of `control.governor_reason`'s bits, lowest first.
pub const GOVERNOR_REASONS: [&str; 5] = ["torque", "speed", "power", "reach", "geometry"];

/// The drives over a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DriveStats {
    /// Time with any drive at a limit (s).
    pub limit_time: f64,
}

/// What produced the result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoreInfo {
    /// The library's version.
    pub version: String,
    /// The FMU's GUID (`TwoStageCableRobot`'s model description).
    pub guid: String,
}

/// Slack cables.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SlackStats {
    /// Cables becoming slack, summed over cables.
    pub events: u64,
    /// Time with at least one slack cable (s): commanded slack.
    pub time: f64,
    /// Time with at least one cable carrying no tension (s): real slack (version 5).
    #[serde(default)]
    pub real_time: f64,
}

/// The touchdown (version 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactStats {
    /// `contact.impact_speed` (m/s).
    pub impact_speed: f64,
    /// `contact.rehits`.
    pub rehits: u32,
    /// `contact.slip` (m).
    pub slip: f64,
    /// The first output instant seated (s).
    pub seated_at: Option<f64>,
    /// The placement over [`SEATED_WINDOW`] from seating.
    pub placement: Option<PlacementStats>,
}

/// The snatch after real slack (version 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SnatchStats {
    /// The peak tension carried after a slack episode (N).
    pub tension_max: f64,
    /// `tension_max` / `cable.tension_max`.
    pub limit_fraction: f64,
    /// `tension_max` / `cable.breaking_force`; `None` when not given.
    pub breaking_fraction: Option<f64>,
}

/// Extremes of one quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Range {
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

impl Range {
    fn empty() -> Self {
        Self {
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
    fn add(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
}

/// Extremes of the cables' load on the rotator, i.e. on the ship.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShipLoad {
    /// rotator.force.north, .east, .down (N).
    pub force: BTreeMap<String, Range>,
    /// rotator.moment.north, .east, .down (N m).
    pub moment: BTreeMap<String, Range>,
    /// Largest |force| (N).
    pub force_norm_max: f64,
    /// Largest |moment| (N m).
    pub moment_norm_max: f64,
}

/// The summary of a run (`summary.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// [`SUMMARY_VERSION`].
    pub version: u32,
    /// Scenario name.
    pub scenario: String,
    /// How the run ended.
    pub outcome: Outcome,
    /// The requested stop time (s).
    pub stop_time: f64,
    /// Simulated time completed (s).
    pub time_completed: f64,
    /// Set when control was lost.
    pub control_lost: Option<ControlLoss>,
    /// Errors count from this time on (s).
    pub settle_time: f64,
    /// Tracking errors by body: `spreader`, `effector`; `None` (null) when the run ended
    /// before settle_time.
    pub tracking: Option<BTreeMap<String, BodyTracking>>,
    /// Tension extremes.
    pub tension: TensionStats,
    /// Slack cables.
    pub slack: SlackStats,
    /// Time with the tension allocation active (s).
    pub allocation_active_time: Option<f64>,
    /// What the tension allocation did.
    pub allocation: AllocationStats,
    /// The load on the ship.
    pub ship_load: ShipLoad,
    /// The main parameters, by FMU variable name.
    pub params: BTreeMap<String, f64>,
    /// The wave seed, for a sea-state run.
    pub seed: Option<u64>,
    /// Output instants recorded.
    pub samples: u64,
    /// The end-effector's placement error by axis; `None` when the run ended before it counts.
    pub placement: Option<PlacementStats>,
    /// The landing of a task; `None` without a task or before the lowering ended.
    pub landing: Option<LandingStats>,
    /// The drives.
    pub drives: DriveStats,
    /// The library and the model, when the runner gave them ([`SummaryBuilder::core`]).
    pub core: Option<CoreInfo>,
    /// The reference governor; `None` (null) when it is off.
    #[serde(default)]
    pub governor: Option<GovernorStats>,
    /// The clearance above the receiving deck before touchdown; `None` without a task.
    #[serde(default)]
    pub clearance: Option<ClearanceStats>,
    /// The touchdown; `None` (null) with `contact.model` = 0.
    #[serde(default)]
    pub contact: Option<ContactStats>,
    /// The snatch after real slack; `None` when no cable went really slack.
    #[serde(default)]
    pub snatch: Option<SnatchStats>,
    /// When a `landing.strategy` 1 task gave up (s).
    #[serde(default)]
    pub gave_up: Option<f64>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Accum {
    max: f64,
    sum_sq: f64,
}

/// Collects a [`Summary`] step by step.
#[derive(Debug, Clone)]
pub struct SummaryBuilder {
    scenario: String,
    stop_time: f64,
    settle_time: f64,
    params: Params,
    seed: Option<u64>,
    samples: u64,
    settled: u64,
    last_time: Option<f64>,
    loss: Option<ControlLoss>,
    // [spreader position, spreader attitude, effector position, effector attitude]
    errors: [Accum; 4],
    tension: Range,
    least_margin: f64,
    was_slack: [bool; 12],
    slack_events: u64,
    slack_time: f64,
    allocation_active_time: Option<f64>,
    allocation: AllocationStats,
    effector_unmet: bool,
    governor: Option<GovernorStats>,
    clearance: Option<ClearanceStats>,
    force: [Range; 3],
    moment: [Range; 3],
    force_norm_max: f64,
    moment_norm_max: f64,
    task: Option<Landing>,
    statics: Option<Option<[f64; CABLES]>>,
    static_fraction_min: f64,
    margin_fraction_min: f64,
    placement: Option<PlacementStats>,
    landing: Option<LandingStats>,
    /// The previous sample's time, height above the deck and error rate down the normal.
    descent: Option<(f64, f64, f64)>,
    limit_time: f64,
    core: Option<CoreInfo>,
    slack_real_time: f64,
    /// Per cable: whether it has been really slack, and its peak carried tension since.
    snatch: [(bool, f64); CABLES],
    contact: Option<ContactStats>,
    gave_up: Option<f64>,
}

/// The tensions that hold both bodies at rest at `x` with A level; `None` at a singular pose.
fn static_tensions(params: &Params, x: &Vector12) -> Option<[f64; CABLES]> {
    let j = structure_matrix(&params.geometry, &Configuration::from_coordinates(x)).ok()?;
    let mut w = Vector12::zeros();
    w[2] = -params.spreader.mass * params.gravity;
    w[8] = -params.effector.mass * params.gravity;
    let t = j.solve(&w).ok()?;
    t.iter()
        .all(|v| v.is_finite())
        .then(|| std::array::from_fn(|i| t[i]))
}

/// The effector's position error and its rate in the axes of its set point's frame; with the
/// contact on (`aim` the box's bottom below C's origin, m) the error of the box's bottom, which
/// the set point aims (docs/model.md, "The set point aimed by the box").
fn in_set_point_frame(o: &Outputs, aim: f64) -> (Vector3<f64>, Vector3<f64>) {
    // from the set point given, not the governed one the law tracks
    let attitude = o.given_target_x().fixed_rows::<3>(9).into_owned();
    let r = rotation_zyx(&attitude).transpose();
    let e = o.given_error().fixed_rows::<3>(6).into_owned();
    let e_dot = o.given_error_rate().fixed_rows::<3>(6).into_owned();
    (r * e + Vector3::new(0.0, 0.0, aim), r * e_dot)
}

impl SummaryBuilder {
    /// A builder for a run of `stop_time` seconds with these parameters; errors count from
    /// min(5 s, stop_time / 2) on, as in the runner's closing lines.
    pub fn new(scenario: &str, params: &Params, stop_time: f64) -> Self {
        Self {
            scenario: scenario.to_string(),
            stop_time,
            settle_time: (0.5 * stop_time).min(5.0),
            params: *params,
            seed: None,
            samples: 0,
            settled: 0,
            last_time: None,
            loss: None,
            errors: [Accum::default(); 4],
            tension: Range::empty(),
            least_margin: f64::INFINITY,
            was_slack: [false; 12],
            slack_events: 0,
            slack_time: 0.0,
            allocation_active_time: Some(0.0),
            allocation: AllocationStats {
                margin_low_min: f64::INFINITY,
                margin_high_min: f64::INFINITY,
                residual_effector_force_max: 0.0,
                residual_effector_moment_max: 0.0,
                residual_spreader_position_max: 0.0,
                residual_spreader_attitude_max: 0.0,
                evaluations: 0,
                effector_unmet_episodes: 0,
            },
            effector_unmet: false,
            governor: params.control.governor.enabled.then(|| GovernorStats {
                active_time: 0.0,
                active_share: 0.0,
                reason_time: GOVERNOR_REASONS
                    .iter()
                    .map(|n| (n.to_string(), 0.0))
                    .collect(),
            }),
            clearance: None,
            force: [Range::empty(); 3],
            moment: [Range::empty(); 3],
            force_norm_max: 0.0,
            moment_norm_max: 0.0,
            task: None,
            statics: None,
            static_fraction_min: f64::INFINITY,
            margin_fraction_min: f64::INFINITY,
            placement: None,
            landing: None,
            descent: None,
            limit_time: 0.0,
            core: None,
            slack_real_time: 0.0,
            snatch: [(false, 0.0); CABLES],
            contact: None,
            gave_up: None,
        }
    }

    /// When a `landing.strategy` 1 task gave up ([`crate::runner::scenario::RunSummary::gave_up`]).
    pub fn gave_up(&mut self, at: Option<f64>) {
        self.gave_up = at;
    }

    /// What produced the run.
    pub fn core(mut self, core: CoreInfo) -> Self {
        self.core = Some(core);
        self
    }

    /// A ship-to-ship task: placement is judged in the deck's frame from the landing on.
    pub fn task(mut self, landing: Option<Landing>) -> Self {
        self.task = landing;
        self
    }

    /// Sets the time from which tracking errors count (s).
    pub fn settle_time(mut self, t: f64) -> Self {
        self.settle_time = t;
        self
    }

    /// Records the wave seed of a sea-state run.
    pub fn seed(mut self, seed: Option<u64>) -> Self {
        self.seed = seed;
        self
    }

    /// Records the outputs at `o.time` (at t = 0 and after every output interval).
    pub fn record(&mut self, o: &Outputs) {
        let dt = self.last_time.map_or(0.0, |t| o.time - t);
        self.last_time = Some(o.time);
        self.samples += 1;
        if o.time >= self.settle_time {
            self.settled += 1;
            let error = o.given_error();
            // with the contact on the set point aims the box's bottom, not C's origin: the
            // end-effector's position error is the box bottom's (as the placement's)
            let effector = in_set_point_frame(o, self.aim()).0.norm();
            for (k, acc) in self.errors.iter_mut().enumerate() {
                let e = if k == 2 {
                    effector
                } else {
                    error.fixed_rows::<3>(3 * k).norm()
                };
                acc.max = acc.max.max(e);
                acc.sum_sq += e * e;
            }
        }
        let (lo, hi) = (self.params.cable.tension_min, self.params.cable.tension_max);
        for (&t, &cmd) in o.tension.iter().zip(&o.tension_cmd) {
            self.tension.add(t);
            self.least_margin = self.least_margin.min((cmd - lo).min(hi - cmd));
        }
        let mut any_slack = false;
        for (was, &now) in self.was_slack.iter_mut().zip(&o.slack) {
            if now && !*was {
                self.slack_events += 1;
            }
            *was = now;
            any_slack |= now;
        }
        if any_slack {
            self.slack_time += dt;
        }
        if let Some(g) = self.governor.as_mut() {
            if o.governor_active {
                g.active_time += dt;
            }
            for (bit, name) in GOVERNOR_REASONS.iter().enumerate() {
                if o.governor_reason & (1 << bit) != 0 {
                    *g.reason_time.get_mut(*name).expect("every reason") += dt;
                }
            }
        }
        let a = &mut self.allocation;
        if o.allocation_active {
            if let Some(t) = self.allocation_active_time.as_mut() {
                *t += dt;
            }
        }
        a.evaluations += u64::from(o.allocation_count);
        a.margin_low_min = a.margin_low_min.min(o.tension_margin_low);
        a.margin_high_min = a.margin_high_min.min(o.tension_margin_high);
        if o.time >= self.settle_time {
            let r = &o.residual;
            a.residual_effector_force_max = a.residual_effector_force_max.max(r.effector_force);
            a.residual_effector_moment_max = a.residual_effector_moment_max.max(r.effector_moment);
            a.residual_spreader_position_max =
                a.residual_spreader_position_max.max(r.spreader_position);
            a.residual_spreader_attitude_max =
                a.residual_spreader_attitude_max.max(r.spreader_attitude);
            let unmet = r.effector_force > EFFECTOR_RESIDUAL_WARNING;
            if unmet && !self.effector_unmet {
                a.effector_unmet_episodes += 1;
            }
            self.effector_unmet = unmet;
        }
        for i in 0..3 {
            self.force[i].add(o.rotator_force[i]);
            self.moment[i].add(o.rotator_moment[i]);
        }
        self.force_norm_max = self.force_norm_max.max(o.rotator_force.norm());
        self.moment_norm_max = self.moment_norm_max.max(o.rotator_moment.norm());
        self.limit_time = o.drive.limit_time;
        self.record_touchdown(o, dt);
        self.record_job(o);
    }

    /// The box's bottom below C's origin that the set point aims with the contact on (m), 0
    /// without it.
    fn aim(&self) -> f64 {
        let c = &self.params.contact;
        if c.enabled() {
            c.bottom_centre().z
        } else {
            0.0
        }
    }

    /// Real slack, the snatch after it, and the touchdown (version 5).
    fn record_touchdown(&mut self, o: &Outputs, dt: f64) {
        if o.drive.carries.iter().any(|&c| !c) {
            self.slack_real_time += dt;
        }
        for ((was, peak), (&carries, &t)) in self
            .snatch
            .iter_mut()
            .zip(o.drive.carries.iter().zip(&o.tension))
        {
            if !carries {
                *was = true;
            } else if *was {
                *peak = peak.max(t);
            }
        }
        if !self.params.contact.enabled() {
            return;
        }
        let m = &o.contact.monitor;
        let aim = self.aim();
        let c = self.contact.get_or_insert(ContactStats {
            impact_speed: 0.0,
            rehits: 0,
            slip: 0.0,
            seated_at: None,
            placement: None,
        });
        c.impact_speed = m.impact_speed;
        c.rehits = m.rehits;
        c.slip = m.slip;
        if c.seated_at.is_none() && m.state == crate::plant::contact::ContactState::Seated {
            c.seated_at = Some(o.time);
        }
        if let Some(from) = c.seated_at.filter(|&f| o.time <= f + SEATED_WINDOW) {
            let (e, _) = in_set_point_frame(o, aim);
            let frame = if self.task.is_some() {
                PlacementFrame::Deck
            } else {
                PlacementFrame::Rotator
            };
            let p = c.placement.get_or_insert(PlacementStats {
                frame,
                from,
                along_max: 0.0,
                across_max: 0.0,
                vertical_max: 0.0,
                samples: 0,
            });
            p.along_max = p.along_max.max(e.x.abs());
            p.across_max = p.across_max.max(e.y.abs());
            p.vertical_max = p.vertical_max.max(e.z.abs());
            p.samples += 1;
        }
    }

    /// The job's figures: static tension fractions, margins, the landing and the placement.
    fn record_job(&mut self, o: &Outputs) {
        let statics = *self
            .statics
            .get_or_insert_with(|| static_tensions(&self.params, &o.target.x));
        if o.time >= self.settle_time {
            if let Some(s) = statics {
                for (&t, &s) in o.tension.iter().zip(&s) {
                    if s > 0.0 {
                        self.static_fraction_min = self.static_fraction_min.min(t / s);
                    }
                }
            }
            let hi = self.params.cable.tension_max;
            let t_max = o.tension.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
            self.margin_fraction_min = self.margin_fraction_min.min((hi - t_max) / hi);
        }
        let (e, e_dot) = in_set_point_frame(o, self.aim());
        let from = match self.task {
            None => Some(self.settle_time),
            Some(task) => self.landing_time(&task, o, &e, &e_dot),
        };
        let Some(from) = from.filter(|&from| o.time >= from) else {
            return;
        };
        let frame = if self.task.is_some() {
            PlacementFrame::Deck
        } else {
            PlacementFrame::Rotator
        };
        let p = self.placement.get_or_insert(PlacementStats {
            frame,
            from,
            along_max: 0.0,
            across_max: 0.0,
            vertical_max: 0.0,
            samples: 0,
        });
        p.along_max = p.along_max.max(e.x.abs());
        p.across_max = p.across_max.max(e.y.abs());
        p.vertical_max = p.vertical_max.max(e.z.abs());
        p.samples += 1;
    }

    /// The landing instant once known (and records it at the sample that finds it).
    fn landing_time(
        &mut self,
        task: &Landing,
        o: &Outputs,
        e: &Vector3<f64>,
        e_dot: &Vector3<f64>,
    ) -> Option<f64> {
        if let Some(l) = &self.landing {
            return Some(l.time);
        }
        if o.time < task.hold {
            return None;
        }
        // z is down the deck's normal: the load's height is the set point's less e.z, and its
        // closing speed the error's rate down the normal less the set point's rate of height
        // (the error's rate is interpolated between samples, the set point's is exact)
        let height = task.height_at(o.time) - e.z;
        let previous = self.descent.replace((o.time, height, e_dot.z));
        let found = if height <= 0.0 {
            Some(match previous {
                Some((t0, h0, v0)) if h0 > 0.0 => {
                    let f = h0 / (h0 - height);
                    (t0 + f * (o.time - t0), true, v0 + f * (e_dot.z - v0))
                }
                _ => (o.time, true, e_dot.z),
            })
        } else if o.time >= task.landed_at() + task.lowering.max(1.0) {
            // not down by a lowering's time after the set point was: it hovers above the deck
            Some((o.time, false, e_dot.z))
        } else {
            None
        };
        let (time, reached, error_rate) = found?;
        self.landing = Some(LandingStats {
            reached,
            time,
            speed: error_rate - task.rate_at(time),
        });
        Some(time)
    }

    /// Records the clearance above the receiving deck at `deck` (in A, at the outputs' time)
    /// before the task's touchdown ([`ClearanceStats`]); nothing without a task.
    pub fn record_deck(&mut self, o: &Outputs, deck: &crate::deck::DeckFrame) {
        use crate::transfer::Phase;
        let Some(task) = &self.task else {
            return;
        };
        if !matches!(task.phase_at(o.time), Phase::Hover | Phase::Lowering) {
            return;
        }
        let c = |x: &Vector12| Vector3::new(x[6], x[7], x[8]);
        let given = deck.height_of(&c(&o.given_target_x()));
        let actual = deck.height_of(&c(&o.x)) - given;
        let tracked = deck.height_of(&c(&o.target.x)) - given;
        let s = self.clearance.get_or_insert(ClearanceStats {
            min: f64::INFINITY,
            time: o.time,
            set_point_min: f64::INFINITY,
        });
        if actual < s.min {
            (s.min, s.time) = (actual, o.time);
        }
        s.set_point_min = s.set_point_min.min(tracked);
    }

    /// Records the loss of control after the last recorded instant.
    pub fn lost_control(&mut self, reason: impl Into<String>) {
        self.loss = Some(ControlLoss {
            time: self.last_time.unwrap_or(0.0),
            reason: reason.into(),
            cause: None,
            limit: None,
        });
    }

    /// Records the loss of control after the last recorded instant from the simulation's
    /// error, with its cause when it has one.
    pub fn lost_control_by(&mut self, error: &crate::sim::StepError) {
        self.lost_control(error.to_string());
        if let (Some(loss), crate::sim::StepError::Geometry { cause: Some(c), .. }) =
            (self.loss.as_mut(), error)
        {
            loss.cause = Some(c.name().to_string());
            if let crate::sim::LossCause::Drive { limit } = c {
                loss.limit = Some(*limit);
            }
        }
    }

    /// The summary.
    pub fn finish(self) -> Summary {
        let n = self.settled as f64;
        let stats = |a: &Accum| ErrorStats {
            max: a.max,
            rms: (a.sum_sq / n).sqrt(),
        };
        let mut tracking = BTreeMap::new();
        for (k, body) in BODIES.iter().enumerate() {
            tracking.insert(
                body.to_string(),
                BodyTracking {
                    position: stats(&self.errors[2 * k]),
                    attitude: stats(&self.errors[2 * k + 1]),
                },
            );
        }
        let axes = |r: &[Range; 3]| -> BTreeMap<String, Range> {
            NED.iter()
                .zip(r)
                .map(|(a, r)| (a.to_string(), *r))
                .collect()
        };
        let none_if_inf = |v: f64| if v.is_finite() { v } else { f64::NAN };
        let p = &self.params;
        let c = &p.control;
        let mut params: BTreeMap<String, f64> = [
            ("spreader.mass", p.spreader.mass),
            ("effector.mass", p.effector.mass),
            ("control.phi", c.laws.sliding_mode.phi),
            ("control.period", c.period),
            (
                "control.auto_gains",
                f64::from(u8::from(c.laws.sliding_mode.auto_gains)),
            ),
            ("control.law", f64::from(c.law.code())),
            (
                "control.switching",
                f64::from(u8::from(c.laws.sliding_mode.switching == Switching::Sign)),
            ),
            (
                "control.allocation",
                f64::from(u8::from(c.allocation.method == AllocationMethod::Feasible)),
            ),
            ("control.allocation_margin", c.allocation.margin),
            (
                "control.allocation_weight_effector",
                c.allocation.weights[0],
            ),
            (
                "control.allocation_weight_spreader_position",
                c.allocation.weights[1],
            ),
            (
                "control.allocation_weight_spreader_attitude",
                c.allocation.weights[2],
            ),
            ("control.spreader_lean_x", c.spreader_lean[0]),
            ("control.spreader_lean_y", c.spreader_lean[1]),
            ("cable.tension_min", p.cable.tension_min),
            ("cable.tension_max", p.cable.tension_max),
            ("solver.step", p.solver.step),
            ("gravity", p.gravity),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
        for (i, axis) in ROTATOR_AXES.iter().enumerate() {
            params.insert(
                format!("sea.amplitude.{axis}"),
                c.laws.sliding_mode.sea.amplitude[i],
            );
            params.insert(
                format!("sea.frequency.{axis}"),
                c.laws.sliding_mode.sea.frequency[i],
            );
        }
        Summary {
            version: SUMMARY_VERSION,
            scenario: self.scenario,
            outcome: if self.loss.is_some() {
                Outcome::ControlLost
            } else {
                Outcome::Completed
            },
            stop_time: self.stop_time,
            time_completed: self.last_time.unwrap_or(0.0),
            control_lost: self.loss,
            settle_time: self.settle_time,
            tracking: (self.settled > 0).then_some(tracking),
            tension: TensionStats {
                min: none_if_inf(self.tension.min),
                max: none_if_inf(self.tension.max),
                least_margin: none_if_inf(self.least_margin),
                limit_min: p.cable.tension_min,
                limit_max: p.cable.tension_max,
                static_: self.statics.flatten(),
                static_fraction_min: Some(self.static_fraction_min).filter(|v| v.is_finite()),
                margin_fraction_min: Some(self.margin_fraction_min).filter(|v| v.is_finite()),
            },
            slack: SlackStats {
                events: self.slack_events,
                time: self.slack_time,
                real_time: self.slack_real_time,
            },
            allocation_active_time: self.allocation_active_time,
            allocation: AllocationStats {
                margin_low_min: none_if_inf(self.allocation.margin_low_min),
                margin_high_min: none_if_inf(self.allocation.margin_high_min),
                ..self.allocation
            },
            ship_load: ShipLoad {
                force: axes(&self.force),
                moment: axes(&self.moment),
                force_norm_max: self.force_norm_max,
                moment_norm_max: self.moment_norm_max,
            },
            params,
            seed: self.seed,
            samples: self.samples,
            clearance: self.clearance,
            governor: self.governor.map(|mut g| {
                let span = self.last_time.unwrap_or(0.0);
                g.active_share = if span > 0.0 {
                    g.active_time / span
                } else {
                    0.0
                };
                g
            }),
            placement: self.placement,
            landing: self.landing,
            drives: DriveStats {
                limit_time: self.limit_time,
            },
            core: self.core,
            contact: self.contact,
            snatch: self.snatch.iter().any(|(was, _)| *was).then(|| {
                let peak = self.snatch.iter().fold(0.0_f64, |a, (_, t)| a.max(*t));
                SnatchStats {
                    tension_max: peak,
                    limit_fraction: peak / p.cable.tension_max,
                    breaking_fraction: (p.cable.breaking_force > 0.0)
                        .then(|| peak / p.cable.breaking_force),
                }
            }),
            gave_up: self.gave_up,
        }
    }
}

impl Summary {
    /// The summary as pretty-printed JSON (non-finite numbers become `null`).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotator::RotatorMotion;
    use crate::sim::Simulation;
    use crate::Targets;

    fn outputs() -> Outputs {
        let params = Params::default();
        let targets = Targets::set_point(crate::params::paper_set_point());
        *Simulation::new(params, 0.0, &RotatorMotion::at_rest(), &targets)
            .unwrap()
            .outputs()
    }

    #[test]
    fn errors_count_after_the_settle_time_and_extremes_are_kept() {
        let params = Params::default();
        let mut b = SummaryBuilder::new("t", &params, 10.0).settle_time(1.0);
        let mut o = outputs();
        o.error.fill(0.0);
        o.error[0] = 100.0; // before settling: ignored
        o.time = 0.0;
        o.rotator_force = nalgebra::Vector3::new(-1.0, 2.0, 0.0);
        b.record(&o);
        o.error.fill(0.0);
        for (k, e) in [3.0, 4.0].into_iter().enumerate() {
            o.time = 1.0 + k as f64;
            o.error[8] = e; // effector z
            o.error[9] = 0.1; // effector roll
            o.rotator_force = nalgebra::Vector3::new(-1.0 - k as f64, 2.0, 5.0 * k as f64);
            b.record(&o);
        }
        let s = b.finish();
        assert_eq!(s.outcome, Outcome::Completed);
        assert_eq!(s.time_completed, 2.0);
        assert_eq!(s.samples, 3);
        let tracking = s.tracking.unwrap();
        let c = tracking["effector"];
        assert_eq!(c.position.max, 4.0);
        assert!((c.position.rms - (12.5f64).sqrt()).abs() < 1e-12);
        assert!((c.attitude.max - 0.1).abs() < 1e-12);
        assert_eq!(tracking["spreader"].position.max, 0.0);
        let f = &s.ship_load.force;
        assert_eq!((f["north"].min, f["north"].max), (-2.0, -1.0));
        assert_eq!((f["down"].min, f["down"].max), (0.0, 5.0));
        assert_eq!(s.allocation_active_time, Some(0.0));
        assert_eq!(s.allocation.evaluations, 0);
        assert_eq!(s.allocation.margin_low_min, o.tension_margin_low);
        assert_eq!(s.params["effector.mass"], 500.0);
    }

    #[test]
    fn slack_events_are_transitions_and_slack_time_sums_intervals() {
        let params = Params::default();
        let mut b = SummaryBuilder::new("t", &params, 1.0);
        let mut o = outputs();
        let pattern = [
            [false, false],
            [true, false],
            [true, true],
            [false, true],
            [false, false],
            [true, false],
        ];
        for (k, p) in pattern.iter().enumerate() {
            o.time = 0.1 * k as f64;
            o.slack = [false; 12];
            o.slack[0] = p[0];
            o.slack[5] = p[1];
            b.record(&o);
        }
        let s = b.finish();
        // cable 1 goes slack twice, cable 6 once
        assert_eq!(s.slack.events, 3);
        // slack at t = 0.1, 0.2, 0.3, 0.5: four intervals of 0.1 s
        assert!((s.slack.time - 0.4).abs() < 1e-12, "{}", s.slack.time);
    }

    /// Real slack is read from what the cables carry, not from the command; the snatch is the
    /// peak carried after a cable's own slack episode, against the limit and the breaking force.
    #[test]
    fn real_slack_and_the_snatch_after_it_come_from_the_carried_tensions() {
        let mut params = Params::default();
        params.cable.breaking_force = 40_000.0;
        let mut b = SummaryBuilder::new("t", &params, 1.0);
        let mut o = outputs();
        // cable 3: carries, slack for two intervals, then snatches to 2 kN, then 1 kN; cable 4
        // peaks at 3 kN without ever going slack
        let carried = [500.0, 0.0, 0.0, 2000.0, 1000.0];
        for (k, &t) in carried.iter().enumerate() {
            o.time = 0.1 * k as f64;
            o.tension[2] = t;
            o.drive.carries[2] = t > 0.0;
            o.tension[3] = if k == 0 { 3000.0 } else { 600.0 };
            o.slack = [false; 12];
            b.record(&o);
        }
        let s = b.finish();
        assert_eq!(s.slack.time, 0.0, "commanded slack: none");
        assert!(
            (s.slack.real_time - 0.2).abs() < 1e-12,
            "{}",
            s.slack.real_time
        );
        let n = s.snatch.unwrap();
        assert_eq!(n.tension_max, 2000.0);
        assert_eq!(n.limit_fraction, 2000.0 / params.cable.tension_max);
        assert_eq!(n.breaking_fraction, Some(0.05));
        // no contact: no touchdown figures; no task: no give-up
        assert_eq!((s.contact, s.gave_up), (None, None));
        let json = s.to_json();
        assert!(json.contains("\"real_time\"") && json.contains("\"breaking_fraction\""));
    }

    #[test]
    fn least_margin_goes_negative_beyond_a_limit() {
        let mut params = Params::default();
        params.cable.tension_min = 10.0;
        params.cable.tension_max = 1000.0;
        let mut b = SummaryBuilder::new("t", &params, 1.0);
        let mut o = outputs();
        o.tension_cmd = [500.0; 12];
        o.tension_cmd[3] = 30.0;
        b.record(&o);
        assert_eq!(b.clone().finish().tension.least_margin, 20.0);
        o.tension_cmd[7] = 1200.0;
        b.record(&o);
        let s = b.finish();
        assert_eq!(s.tension.least_margin, -200.0);
        assert_eq!((s.tension.limit_min, s.tension.limit_max), (10.0, 1000.0));
    }

    #[test]
    fn a_loss_of_control_is_recorded_with_its_time_and_reason_and_serializes() {
        let params = Params::default();
        let mut b = SummaryBuilder::new("rough", &params, 100.0).seed(Some(7));
        let mut o = outputs();
        o.time = 0.0;
        b.record(&o);
        o.time = 12.5;
        b.record(&o);
        b.lost_control("at t = 12.5 s: J is singular");
        let s = b.finish();
        assert_eq!(s.outcome, Outcome::ControlLost);
        let loss = s.control_lost.as_ref().unwrap();
        assert_eq!(loss.time, 12.5);
        assert!(loss.reason.contains("singular"));
        let json = s.to_json();
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["outcome"], "control_lost");
        assert_eq!(v["seed"], 7);
        assert_eq!(v["time_completed"], 12.5);
        assert_eq!(v["allocation_active_time"], 0.0);
        assert!(v["allocation"]["margin_low_min"].is_number());
        // the paper's initial state is 2 m below the set point
        assert_eq!(v["tracking"]["effector"]["position"]["max"], 2.0);
        assert!(v["ship_load"]["moment"]["east"]["max"].is_number());
        let back: Summary = serde_json::from_str(&json).unwrap();
        assert_eq!(back.control_lost, s.control_lost);
    }

    #[test]
    fn placement_is_split_into_the_set_points_axes_after_the_settle_time() {
        let params = Params::default();
        let mut b = SummaryBuilder::new("t", &params, 10.0).settle_time(1.0);
        let mut o = outputs();
        o.error.fill(0.0);
        o.error[6] = 5.0; // before settling: ignored
        o.time = 0.5;
        b.record(&o);
        o.error[6] = 0.01;
        o.error[7] = -0.02;
        o.error[8] = 0.03;
        o.time = 1.5;
        b.record(&o);
        let s = b.finish();
        let p = s.placement.unwrap();
        assert_eq!(p.frame, PlacementFrame::Rotator);
        assert_eq!((p.from, p.samples), (1.0, 1));
        assert_eq!(
            (p.along_max, p.across_max, p.vertical_max),
            (0.01, 0.02, 0.03)
        );
        assert!(s.landing.is_none());
    }

    #[test]
    fn a_task_is_judged_from_its_landing_in_the_decks_axes() {
        let params = Params::default();
        let task = Landing {
            height: 2.0,
            hold: 1.0,
            lowering: 1.0,
            spreader_above: 4.0,
            ..Landing::default()
        };
        let mut b = SummaryBuilder::new("t", &params, 10.0)
            .settle_time(0.5)
            .task(Some(task));
        let mut o = outputs();
        o.error.fill(0.0);
        // the deck is turned by 90 degrees in A: A's x is across it
        o.target.x[11] = std::f64::consts::FRAC_PI_2;
        o.target.v.fill(0.0);
        o.x_dot.fill(0.0);
        for k in 0..=30 {
            o.time = 0.1 * k as f64;
            // a large error along A's x while holding, none after the landing
            o.error[6] = if o.time < 1.95 { 0.5 } else { 0.004 };
            // the load 1 cm below its set point, coming down at 0.2 m/s relative to it
            o.error[8] = 0.01;
            o.x_dot[8] = 0.2;
            b.record(&o);
        }
        let s = b.finish();
        let l = s.landing.unwrap();
        assert!(l.reached);
        // the height 2 (1 - smoothstep) - 0.01 crosses zero shortly before t = 2
        assert!(l.time > 1.8 && l.time < 2.0, "{l:?}");
        assert!(l.time == task.hold + task.lowering || task.height_at(l.time) > 0.0);
        // closing speed: the error's rate down the normal plus the set point's descent
        let expected = 0.2 - task.rate_at(l.time);
        assert!((l.speed - expected).abs() < 1e-12, "{l:?}, {expected}");
        let p = s.placement.unwrap();
        assert_eq!(p.frame, PlacementFrame::Deck);
        assert_eq!(p.from, l.time);
        assert!((p.across_max - 0.004).abs() < 1e-12, "{p:?}");
        assert!(p.along_max < 1e-12, "{p:?}");
        assert!((p.vertical_max - 0.01).abs() < 1e-12, "{p:?}");
    }

    #[test]
    fn static_fractions_and_margins_are_of_the_applied_tensions() {
        let mut params = Params::default();
        params.cable.tension_max = 10_000.0;
        let mut b = SummaryBuilder::new("t", &params, 10.0).settle_time(0.0);
        let mut o = outputs();
        let statics = static_tensions(&params, &o.target.x).unwrap();
        assert!(statics.iter().all(|&s| s > 0.0), "{statics:?}");
        o.tension = statics.map(|s| 0.5 * s);
        o.tension[3] = 0.25 * statics[3];
        o.tension[0] = 7_500.0;
        b.record(&o);
        let s = b.finish();
        assert_eq!(s.tension.static_, Some(statics));
        assert_eq!(s.tension.static_fraction_min, Some(0.25));
        assert_eq!(s.tension.margin_fraction_min, Some(0.25));
    }
}
