//! What the cables and the drives can reach along a task whose set point moves (`cablesim reach`
//! on a scenario with `[receiver]` and `[landing]`; docs/control.md, "Reach along a task").
//!
//! No closed loop runs. At every output instant t the set point x_d(t), its rates v_d and
//! accelerations a_d in A come from the task ([`crate::transfer::Transfer::sample`]), and A's
//! motion from the scenario's rotator. The bodies that follow the set point exactly need the
//! wrench (Eq. 25 solved for the cables' part)
//!
//! ```text
//! w = M(x_d) a_d + F(x_d, v_d) + D(x_d, v_d, A)
//! ```
//!
//! D holding gravity and every term of A's motion: the set point's own acceleration in N, which
//! is A's at the lever arm plus the relative one. Where the law leans the spreader
//! (`control.spreader_lean_x`, `_y`; module [`crate::control::lean`]) the spreader's set point
//! is leaned first, as the law runs it. J being square, w is within the cables' reach exactly
//! when T = J^-1 w lies in [T_min + margin, T_max - margin] for all twelve cables; the sample's
//! **margin** is the least distance of T from those bounds (N, negative: out of reach), and its
//! **residual** the end-effector force residual of the feasible allocation (N, the least
//! violation in the allocation's weighted sense; 0 where w is reachable).
//!
//! **The drive band** (drives on, `winch.model` = 1): the quasi-static demand of the set point on
//! each winch. The line moves at the rate of the cable's geometric length L_i(x_d(t)) (pulley
//! cables both segments), taken by central differences across the output instants, so the drum
//! turns at w = -dL/dt / r with dw/dt = -d2L/dt2 / r, and holds the allocation's tension T with
//! the torque tau = r T + b w + J dw/dt. The band is |dL/dt| <= `winch.speed_max`,
//! |tau| <= `winch.torque_max` and |tau w| <= `winch.power_max`. It leaves out what the drive's
//! inner loop adds: the torque lag of `winch.bandwidth` (the drive reaches a torque 1/(2 pi f)
//! late), the tension loop's correction of the cable's stretch (the payout differs from L by
//! T / k and its rate), the closed loop's own tracking error and its rates, and the governor's
//! margin below the speed limit. A sample inside the band can still put a drive at a limit in
//! closed loop; one outside it puts a drive at a limit whatever the law does.
//!
//! The figures are kept per phase of the task's schedule ([`Phase`]): the share of samples out
//! of reach, the least margin, the largest residual, the first time out of reach and the cables
//! that bind, and the same for the drive band with the limits that bind. The judged phases
//! (`[reach] phases`, all four by default) are summed once more.

use super::error::ScenarioError;
use super::scenario::Scenario;
use crate::control::allocation::{Allocator, Residuals, WarmStart};
use crate::control::lean;
use crate::control::model::{disturbance, RotatorFrameModel};
use crate::control::TargetSample;
use crate::plant::kinematics::{cable_lengths, Configuration, Vector12, CABLES};
use crate::plant::winch::WinchModel;
use crate::rotator::{RotatorFrame, RotatorMotion};
use crate::transfer::{Phase, Transfer};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};
use std::path::Path;

/// The scenario's `[reach]` section as written (the lines of its values kept for errors).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReachSection {
    /// Margin from the tension limits (N, >= 0).
    #[serde(default)]
    margin: Option<toml::Spanned<f64>>,
    /// The judged phases, by name.
    #[serde(default)]
    phases: Option<Vec<toml::Spanned<String>>>,
}

/// What `cablesim reach` checks along a task.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachSpec {
    /// Margin from the tension limits (N); `None`: `control.allocation_margin`.
    pub margin: Option<f64>,
    /// The judged phases.
    pub phases: Vec<Phase>,
}

impl Default for ReachSpec {
    fn default() -> Self {
        Self {
            margin: None,
            phases: Phase::ALL.to_vec(),
        }
    }
}

/// The 1-based line of the header `[table]` in `text` (1 when there is none).
pub fn header_line(text: &str, table: &str) -> usize {
    let header = format!("[{table}]");
    text.lines()
        .position(|l| l.trim_start().starts_with(&header))
        .map_or(1, |i| i + 1)
}

/// The 1-based line of byte `offset` in `text`.
fn line_at(text: &str, offset: usize) -> usize {
    1 + text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

impl ReachSpec {
    /// Checks the `[reach]` section of the scenario at `path` (`text`): a margin below 0, an
    /// unknown phase and a section on a scenario without a task (`task`) are refused with the
    /// line and the key.
    pub fn read(
        section: Option<&ReachSection>,
        task: bool,
        path: &Path,
        text: &str,
    ) -> Result<Self, ScenarioError> {
        let invalid = |message: String| ScenarioError::Invalid {
            path: path.to_path_buf(),
            message,
        };
        let Some(s) = section else {
            return Ok(Self::default());
        };
        if !task {
            return Err(invalid(format!(
                "line {}: [reach] needs a task whose set point moves ([receiver] and [landing]); \
                 a set point fixed in A takes no [reach]",
                header_line(text, "reach")
            )));
        }
        let mut spec = Self::default();
        if let Some(m) = &s.margin {
            let v = *m.get_ref();
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(format!(
                    "line {}: [reach] margin = {v} must be finite and >= 0 (N)",
                    line_at(text, m.span().start)
                )));
            }
            spec.margin = Some(v);
        }
        if let Some(names) = &s.phases {
            let mut phases = Vec::new();
            for n in names {
                let Some(p) = Phase::from_name(n.get_ref()) else {
                    let known: Vec<&str> = Phase::ALL.iter().map(|p| p.name()).collect();
                    return Err(invalid(format!(
                        "line {}: [reach] phases: unknown phase {:?} (one of {})",
                        line_at(text, n.span().start),
                        n.get_ref(),
                        known.join(", ")
                    )));
                };
                if !phases.contains(&p) {
                    phases.push(p);
                }
            }
            spec.phases = phases;
        }
        Ok(spec)
    }
}

/// What one output instant asks of the cables and drives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSample {
    /// Time (s).
    pub time: f64,
    /// The schedule's phase.
    pub phase: Phase,
    /// Least distance of J^-1 w from the bounds over the twelve cables (N; < 0 out of reach).
    pub margin: f64,
    /// Cables below the lower bound (bit i - 1 for cable i).
    pub below: u16,
    /// Cables above the upper bound.
    pub above: u16,
    /// End-effector force residual of the feasible allocation (N).
    pub residual: f64,
    /// Spreader force residual of the feasible allocation (N): the force it misses.
    pub spreader_residual: f64,
    /// The allocation's tensions (N).
    pub tension: Vector12,
    /// The sideways share of the force the cables must give the end-effector, |f_xy| / |f_z|
    /// of the needed wrench's rows 6-8 (in A): the tangent of the lean of its specific force.
    pub lateral: f64,
    /// The set point, the spreader's leaned (x_b, Psi_b, x_c, Psi_c in A).
    pub pose: Vector12,
    /// The cables' geometric lengths at the (leaned) set point (m).
    pub length: [f64; CABLES],
    /// The drive band, drives on.
    pub drive: Option<DriveSample>,
}

/// The quasi-static drive band at one instant, per cable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSample {
    /// Line speed |dL/dt| (m/s).
    pub speed: [f64; CABLES],
    /// Torque r T + b w + J dw/dt (N m).
    pub torque: [f64; CABLES],
    /// Power |tau w| (W).
    pub power: [f64; CABLES],
}

/// The drive limits, for [`DriveSample::ratios`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveLimits {
    /// `winch.speed_max` (m/s).
    pub speed_max: f64,
    /// `winch.torque_max` (N m).
    pub torque_max: f64,
    /// `winch.power_max` (W).
    pub power_max: f64,
}

/// The drive limits' names, in the order of [`DriveSample::ratios`].
pub const DRIVE_LIMITS: [&str; 3] = ["speed", "torque", "power"];

impl DriveSample {
    /// Per limit (speed, torque, power) the largest ratio to the limit over the cables and the
    /// cables beyond it (bit i - 1 for cable i).
    pub fn ratios(&self, l: &DriveLimits) -> [(f64, u16); 3] {
        let per = |v: &[f64; CABLES], max: f64| {
            let mut r = 0.0f64;
            let mut over = 0u16;
            for (i, &x) in v.iter().enumerate() {
                let q = x.abs() / max;
                r = r.max(q);
                if q > 1.0 {
                    over |= 1 << i;
                }
            }
            (r, over)
        };
        [
            per(&self.speed, l.speed_max),
            per(&self.torque, l.torque_max),
            per(&self.power, l.power_max),
        ]
    }
}

/// A cable that bound, and how often.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Binding {
    /// Cable, 1-12.
    pub cable: usize,
    /// `low` or `high` (the tension bound), `speed`, `torque` or `power` (the drive limit).
    pub limit: &'static str,
    /// Samples at which it was beyond.
    pub samples: u64,
}

/// The cables' reach over some samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WrenchStats {
    /// Share of the samples out of reach.
    pub infeasible_share: f64,
    /// Samples out of reach.
    pub infeasible_samples: u64,
    /// First time out of reach (s).
    pub first_infeasible: Option<f64>,
    /// Least margin (N; negative: the worst violation of a tension bound).
    pub least_margin: f64,
    /// Largest end-effector force residual of the feasible allocation (N).
    pub residual_max: f64,
    /// Largest spreader force residual of the feasible allocation (N).
    pub spreader_residual_max: f64,
    /// The same over the spreader's weight m_B g: the largest share of its weight its cables
    /// could not give.
    pub spreader_shortfall_max: f64,
    /// Largest tension of the allocation (N).
    pub tension_max: f64,
    /// Largest sideways share of the end-effector's needed force ([`TaskSample::lateral`]).
    pub lateral_max: f64,
    /// The cables beyond a bound, most often first.
    pub binding: Vec<Binding>,
}

/// The drive band over some samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriveStats {
    /// Share of the samples outside the band.
    pub infeasible_share: f64,
    /// Samples outside the band.
    pub infeasible_samples: u64,
    /// First time outside (s).
    pub first_infeasible: Option<f64>,
    /// Largest ratio of the line speed to `winch.speed_max`.
    pub speed_ratio_max: f64,
    /// ... of the torque to `winch.torque_max`.
    pub torque_ratio_max: f64,
    /// ... of the power to `winch.power_max`.
    pub power_ratio_max: f64,
    /// The cables and limits beyond, most often first.
    pub binding: Vec<Binding>,
}

/// The figures of one phase, or of the judged phases together.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PhaseReach {
    /// The phase's name, or `judged`.
    pub name: String,
    /// Whether it is judged.
    pub judged: bool,
    /// First and last sample time (s); `None` with no sample.
    pub from: Option<f64>,
    /// Last sample time (s).
    pub to: Option<f64>,
    /// Samples.
    pub samples: u64,
    /// The cables' reach.
    pub wrench: WrenchStats,
    /// The drive band (drives on).
    pub drives: Option<DriveStats>,
}

/// `cablesim reach` on a task.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskReach {
    /// The scenario's name.
    pub scenario: String,
    /// What was computed.
    pub kind: &'static str,
    /// Samples (one per output interval, t = 0 included).
    pub samples: u64,
    /// The output interval (s).
    pub interval: f64,
    /// Margin from the tension limits (N).
    pub margin: f64,
    /// The tension bounds [T_min + margin, T_max - margin] (N).
    pub bounds: [f64; 2],
    /// The lean factors (x, y) the spreader's set point was leaned with.
    pub lean: [f64; 2],
    /// The drive limits (drives on).
    pub drive_limits: Option<DriveLimits>,
    /// The judged phases' names.
    pub judged_phases: Vec<&'static str>,
    /// Per phase, in the schedule's order (phases without samples too).
    pub phases: Vec<PhaseReach>,
    /// The judged phases together.
    pub judged: PhaseReach,
}

#[derive(Debug, Clone)]
struct Accum {
    name: String,
    judged: bool,
    from: Option<f64>,
    to: Option<f64>,
    n: u64,
    bad: u64,
    first: Option<f64>,
    least: f64,
    residual: f64,
    spreader_residual: f64,
    tension_max: f64,
    lateral: f64,
    weight: f64,
    low: [u64; CABLES],
    high: [u64; CABLES],
    drive: Option<DriveAccum>,
}

#[derive(Debug, Clone, Default)]
struct DriveAccum {
    bad: u64,
    first: Option<f64>,
    ratio: [f64; 3],
    over: [[u64; CABLES]; 3],
}

impl Accum {
    fn new(name: &str, judged: bool, drives: bool, weight: f64) -> Self {
        Self {
            name: name.into(),
            judged,
            from: None,
            to: None,
            n: 0,
            bad: 0,
            first: None,
            least: f64::INFINITY,
            residual: 0.0,
            spreader_residual: 0.0,
            tension_max: 0.0,
            lateral: 0.0,
            weight,
            low: [0; CABLES],
            high: [0; CABLES],
            drive: drives.then(DriveAccum::default),
        }
    }

    fn record(&mut self, s: &TaskSample, limits: Option<&DriveLimits>) {
        self.from.get_or_insert(s.time);
        self.to = Some(s.time);
        self.n += 1;
        if s.margin < 0.0 {
            self.bad += 1;
            self.first.get_or_insert(s.time);
        }
        self.least = self.least.min(s.margin);
        self.residual = self.residual.max(s.residual);
        self.spreader_residual = self.spreader_residual.max(s.spreader_residual);
        self.tension_max = self.tension_max.max(s.tension.max());
        self.lateral = self.lateral.max(s.lateral);
        for i in 0..CABLES {
            self.low[i] += u64::from(s.below >> i & 1);
            self.high[i] += u64::from(s.above >> i & 1);
        }
        if let (Some(d), Some(ds), Some(l)) = (self.drive.as_mut(), s.drive.as_ref(), limits) {
            let r = ds.ratios(l);
            if r.iter().any(|&(_, over)| over != 0) {
                d.bad += 1;
                d.first.get_or_insert(s.time);
            }
            for (k, &(ratio, over)) in r.iter().enumerate() {
                d.ratio[k] = d.ratio[k].max(ratio);
                for (i, n) in d.over[k].iter_mut().enumerate() {
                    *n += u64::from(over >> i & 1);
                }
            }
        }
    }

    fn finish(&self) -> PhaseReach {
        let share = |k: u64| {
            if self.n == 0 {
                0.0
            } else {
                k as f64 / self.n as f64
            }
        };
        let sorted = |mut b: Vec<Binding>| {
            b.sort_by(|x, y| y.samples.cmp(&x.samples).then(x.cable.cmp(&y.cable)));
            b
        };
        let mut binding = Vec::new();
        for i in 0..CABLES {
            for (limit, count) in [("low", self.low[i]), ("high", self.high[i])] {
                if count > 0 {
                    binding.push(Binding {
                        cable: i + 1,
                        limit,
                        samples: count,
                    });
                }
            }
        }
        PhaseReach {
            name: self.name.clone(),
            judged: self.judged,
            from: self.from,
            to: self.to,
            samples: self.n,
            wrench: WrenchStats {
                infeasible_share: share(self.bad),
                infeasible_samples: self.bad,
                first_infeasible: self.first,
                least_margin: if self.n == 0 { 0.0 } else { self.least },
                residual_max: self.residual,
                spreader_residual_max: self.spreader_residual,
                spreader_shortfall_max: self.spreader_residual / self.weight,
                tension_max: self.tension_max,
                lateral_max: self.lateral,
                binding: sorted(binding),
            },
            drives: self.drive.as_ref().map(|d| {
                let mut binding = Vec::new();
                for (k, limit) in DRIVE_LIMITS.into_iter().enumerate() {
                    for i in 0..CABLES {
                        if d.over[k][i] > 0 {
                            binding.push(Binding {
                                cable: i + 1,
                                limit,
                                samples: d.over[k][i],
                            });
                        }
                    }
                }
                DriveStats {
                    infeasible_share: share(d.bad),
                    infeasible_samples: d.bad,
                    first_infeasible: d.first,
                    speed_ratio_max: d.ratio[0],
                    torque_ratio_max: d.ratio[1],
                    power_ratio_max: d.ratio[2],
                    binding: sorted(binding),
                }
            }),
        }
    }
}

/// Why reach along a task could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum TaskReachError {
    /// The scenario has no task: its set point is fixed in A.
    NoTask,
    /// The margin leaves no band between the tension limits.
    Margin(f64),
    /// The allocator refused its settings.
    Settings(String),
}

impl std::fmt::Display for TaskReachError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoTask => f.write_str("the scenario has no task ([receiver] and [landing])"),
            Self::Margin(m) => write!(
                f,
                "[reach] margin = {m} N leaves no band between cable.tension_min and cable.tension_max"
            ),
            Self::Settings(e) => write!(f, "the allocation's settings: {e}"),
        }
    }
}

impl std::error::Error for TaskReachError {}

/// The samples of `scenario`'s task at every output instant, and the figures.
pub fn task_reach(scenario: &Scenario) -> Result<(TaskReach, Vec<TaskSample>), TaskReachError> {
    task_reach_by(scenario, Sampling::Swept)
}

/// The set point and A's motion at one output instant.
type Instant = (Vector12, RotatorMotion);

/// The set point with its rates at an instant on its own ([`Transfer::sample_sweep`]).
type Endpoint = fn(&Transfer, f64) -> TargetSample;

/// How [`task_reach`] evaluates the two ships' motion.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Sampling {
    /// Once per output instant along the grid ([`motion_on`], [`Transfer::sample_sweep`]).
    Swept,
    /// At each instant on its own through the windows ([`Transfer::pose`], the scenario's
    /// motion, [`Transfer::sample`]): what the swept figures are checked against.
    #[cfg(test)]
    Windows,
}

/// [`task_reach`] with the ships' motion evaluated by `sampling`.
fn task_reach_by(
    scenario: &Scenario,
    sampling: Sampling,
) -> Result<(TaskReach, Vec<TaskSample>), TaskReachError> {
    // the schedule as the run decides it (strategy 1's planner, advanced over the whole run:
    // its decisions are the same however the time is split)
    let planned = scenario
        .transfer
        .as_ref()
        .ok_or(TaskReachError::NoTask)?
        .planned(scenario.stop_time);
    let transfer = &planned;
    let p = &scenario.params;
    let mut settings = crate::control::allocation_settings(p);
    if let Some(m) = scenario.reach.margin {
        settings.margin = m;
    }
    let (lo, hi) = settings.bounds();
    if lo >= hi {
        return Err(TaskReachError::Margin(settings.margin));
    }
    let allocator =
        Allocator::new(settings).map_err(|e| TaskReachError::Settings(e.to_string()))?;
    let drives = p.winch.model == WinchModel::Drive;
    let limits = drives.then_some(DriveLimits {
        speed_max: p.winch.speed_max,
        torque_max: p.winch.torque_max,
        power_max: p.winch.power_max,
    });
    let dt = scenario.output_interval;
    let n = (scenario.stop_time / dt + 1e-9).floor() as usize;
    let times: Vec<f64> = (0..=n)
        .map(|k| (k as f64 * dt).min(scenario.stop_time))
        .collect();
    let len = times.len();
    let mut samples = Vec::with_capacity(len);
    let mut warm = WarmStart::default();
    // the set point and A's motion at the instants k - 2 ..= k + 2, instant j at j % 5: the
    // motion streams through, nothing of it is kept for the whole task
    let (mut motion, endpoint): (Box<dyn Iterator<Item = Instant>>, Endpoint) = match sampling {
        Sampling::Swept => (
            Box::new(motion_on(transfer, &times, dt)),
            Transfer::sample_sweep,
        ),
        #[cfg(test)]
        Sampling::Windows => {
            use crate::rotator::RotatorTrajectory;
            let per_instant = times
                .iter()
                .map(|&t| (transfer.pose(t), scenario.motion.at(t)));
            (Box::new(per_instant), Transfer::sample)
        }
    };
    let mut near = [(Vector12::zeros(), RotatorMotion::default()); 5];
    let mut loaded = 0;
    for (k, &t) in times.iter().enumerate() {
        while loaded < (k + 3).min(len) {
            near[loaded % 5] = motion.next().expect("one set point an instant");
            loaded += 1;
        }
        let target = target_at(transfer, &times, dt, k, |j| near[j % 5].0, endpoint);
        let rotator = &near[k % 5].1;
        samples.push(sample_at(
            scenario, transfer, &allocator, &mut warm, t, &target, rotator, lo, hi,
        ));
    }
    if drives {
        drive_band(&mut samples, dt, p);
    }
    let judged = &scenario.reach.phases;
    let weight = p.spreader.mass * p.gravity;
    let mut per: Vec<Accum> = Phase::ALL
        .iter()
        .map(|ph| Accum::new(ph.name(), judged.contains(ph), drives, weight))
        .collect();
    let mut all = Accum::new("judged", true, drives, weight);
    for s in &samples {
        let i = Phase::ALL.iter().position(|&ph| ph == s.phase).unwrap_or(0);
        per[i].record(s, limits.as_ref());
        if judged.contains(&s.phase) {
            all.record(s, limits.as_ref());
        }
    }
    let report = TaskReach {
        scenario: scenario.name.clone(),
        kind: "task",
        samples: samples.len() as u64,
        interval: dt,
        margin: settings.margin,
        bounds: [lo, hi],
        lean: p.control.spreader_lean,
        drive_limits: limits,
        judged_phases: judged.iter().map(|ph| ph.name()).collect(),
        phases: per.iter().map(Accum::finish).collect(),
        judged: all.finish(),
    };
    Ok((report, samples))
}

/// The longest output interval on which the set point's rates are taken from its poses at the
/// output instants (s); beyond it, and at the first and last two instants, from
/// [`Transfer::sample_sweep`] ([`Transfer::sample`]'s differences).
pub const GRID_DIFFERENCES_MAX: f64 = 0.1;

/// The set point ([`Transfer::pose`]) and A's motion (the crane ship's at the rotator, the
/// scenario's `[rotator]`) at `times` (k `dt`), each ship's motion summed once per instant along
/// the grid ([`Transfer::pose_sweep`]; within 1e-12 of the windows' [`Transfer::pose`] and
/// [`ShipMotion::at`](crate::sea::ShipMotion::at)): reach asks for no other instant, so it builds
/// no window, and the crane ship's motion serves both the set point and A's frame. An instant
/// off the grid (the last, held to the stop time) is taken on its own.
fn motion_on<'a>(
    transfer: &'a Transfer,
    times: &'a [f64],
    dt: f64,
) -> impl Iterator<Item = Instant> + 'a {
    transfer
        .pose_sweep(0.0, dt, times.len())
        .zip(times)
        .enumerate()
        .map(move |(k, (on_grid, &t))| {
            if t == k as f64 * dt {
                on_grid
            } else {
                transfer.pose_sweep(t, dt, 1).next().unwrap_or(on_grid)
            }
        })
}

/// The set point with its rates and accelerations at `times[k]` (every `dt`; `pose(j)` the set
/// point at `times[j]` for j within 2 of k): the five-point central differences of the poses
/// over the output instants themselves where `dt` is at most [`GRID_DIFFERENCES_MAX`] (one pose
/// per instant instead of five: for wave motion up to 3 rad/s, 0.1 s steps leave a truncation
/// error below 3e-4 of the motion's rate and acceleration amplitudes), otherwise, and at the
/// first and last two instants, `endpoint`'s ([`Transfer::sample_sweep`]).
fn target_at(
    transfer: &Transfer,
    times: &[f64],
    dt: f64,
    k: usize,
    pose: impl Fn(usize) -> Vector12,
    endpoint: Endpoint,
) -> TargetSample {
    let n = times.len();
    if dt > GRID_DIFFERENCES_MAX || n < 5 || k < 2 || k + 2 >= n {
        return endpoint(transfer, times[k]);
    }
    let x = pose(k);
    let near = |j: usize| {
        let mut y = pose(j);
        for i in [3, 4, 5, 9, 10, 11] {
            y[i] = x[i] + unwrapped(y[i] - x[i]);
        }
        y
    };
    let (m2, m1, p1, p2) = (near(k - 2), near(k - 1), near(k + 1), near(k + 2));
    TargetSample {
        x,
        v: (m2 - p2 + (p1 - m1) * 8.0) / (12.0 * dt),
        a: ((p1 + m1) * 16.0 - (p2 + m2) - x * 30.0) / (12.0 * dt * dt),
    }
}

/// An angle difference d moved by a multiple of 2 pi into [-pi, pi): (d + pi).rem_euclid(2 pi) - pi,
/// bit for bit, without the division where d + pi is already in [0, 2 pi) (every step of a
/// smooth set point).
fn unwrapped(d: f64) -> f64 {
    let u = d + PI;
    if (0.0..TAU).contains(&u) {
        u - PI
    } else {
        u.rem_euclid(TAU) - PI
    }
}

/// One instant: the wrench the set point's motion needs and its reach.
#[allow(clippy::too_many_arguments)]
fn sample_at(
    scenario: &Scenario,
    transfer: &Transfer,
    allocator: &Allocator,
    warm: &mut WarmStart,
    t: f64,
    target: &TargetSample,
    rotator: &RotatorMotion,
    lo: f64,
    hi: f64,
) -> TaskSample {
    let p = &scenario.params;
    let frame = RotatorFrame::new(rotator);
    let target = lean::leaned(p, target, &frame);
    let (x, v, a) = (target.x, target.v, target.a);
    let config = Configuration::from_coordinates(&x);
    let length = cable_lengths(&p.geometry, &config);
    let mut s = TaskSample {
        time: t,
        phase: transfer.landing().phase_at(t),
        margin: f64::NEG_INFINITY,
        below: 0,
        above: 0,
        residual: f64::INFINITY,
        spreader_residual: f64::INFINITY,
        tension: Vector12::zeros(),
        lateral: 0.0,
        pose: x,
        length,
        drive: None,
    };
    let Ok(model) = RotatorFrameModel::with_configuration(p, &config, &x, &v, &frame) else {
        // a singular J: out of reach of any tension
        s.below = (1 << CABLES) - 1;
        return s;
    };
    let w = model.m_mul(&a) + model.f + disturbance(p, &config, &x, &v, &frame);
    s.lateral = w.fixed_rows::<2>(6).norm() / w[8].abs();
    let exact = model.j.solve(&w).ok();
    if let Some(t_exact) = exact {
        let mut m = f64::INFINITY;
        for (i, &ti) in t_exact.iter().enumerate() {
            m = m.min(ti - lo).min(hi - ti);
            if ti < lo {
                s.below |= 1 << i;
            } else if ti > hi {
                s.above |= 1 << i;
            }
        }
        s.margin = m;
    } else {
        s.below = (1 << CABLES) - 1;
    }
    if let (Some(t_exact), 0, 0) = (exact, s.below, s.above) {
        // within reach: the allocation is J^-1 w itself, with no residual
        s.residual = 0.0;
        s.spreader_residual = 0.0;
        s.tension = t_exact;
    } else if let Ok(alloc) = allocator.tensions_with(warm, &model.j, &w) {
        let r = Residuals::of(&model.j, &alloc.tensions, &w);
        s.residual = r.effector_force;
        s.spreader_residual = r.spreader_position;
        s.tension = alloc.tensions;
    }
    s
}

/// Fills in the drive band of every sample from the lengths' central differences.
fn drive_band(samples: &mut [TaskSample], dt: f64, p: &crate::params::Params) {
    let w = &p.winch;
    let (r, b, j) = (w.drum_radius, w.friction, w.inertia);
    let n = samples.len();
    for k in 0..n {
        let (km, kp) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let mut d = DriveSample {
            speed: [0.0; CABLES],
            torque: [0.0; CABLES],
            power: [0.0; CABLES],
        };
        for i in 0..CABLES {
            let (lm, l0, lp) = (
                samples[km].length[i],
                samples[k].length[i],
                samples[kp].length[i],
            );
            let rate = if kp > km {
                (lp - lm) / ((kp - km) as f64 * dt)
            } else {
                0.0
            };
            let acc = if km < k && k < kp {
                (lp - 2.0 * l0 + lm) / (dt * dt)
            } else {
                0.0
            };
            // the drum's speed, positive hauling in: dl/dt = -r w
            let (omega, omega_dot) = (-rate / r, -acc / r);
            let tau = r * samples[k].tension[i] + b * omega + j * omega_dot;
            d.speed[i] = rate.abs();
            d.torque[i] = tau;
            d.power[i] = (tau * omega).abs();
        }
        samples[k].drive = Some(d);
    }
}

/// The set point's columns of [`samples_csv`] (the spreader's leaned), in A.
pub const POSE_COLUMNS: [&str; 12] = [
    "spreader.x",
    "spreader.y",
    "spreader.z",
    "spreader.roll",
    "spreader.pitch",
    "spreader.yaw",
    "effector.x",
    "effector.y",
    "effector.z",
    "effector.roll",
    "effector.pitch",
    "effector.yaw",
];

/// The samples as CSV: time, phase, margin, residual, the out-of-reach flag, the largest tension,
/// the set point ([`POSE_COLUMNS`]) and, drives on, the largest ratio of each drive limit and
/// the out-of-band flag.
pub fn samples_csv(samples: &[TaskSample], limits: Option<&DriveLimits>) -> String {
    let mut out = String::from("time,phase,margin,residual,infeasible,tension_max,lateral");
    for name in POSE_COLUMNS {
        out.push(',');
        out.push_str(name);
    }
    if limits.is_some() {
        out.push_str(",speed_ratio,torque_ratio,power_ratio,drive_infeasible");
    }
    out.push('\n');
    for s in samples {
        out.push_str(&format!(
            "{},{},{},{},{}",
            (s.time * 1e9).round() / 1e9,
            s.phase.name(),
            s.margin,
            s.residual,
            u8::from(s.margin < 0.0)
        ));
        out.push_str(&format!(",{},{}", s.tension.max(), s.lateral));
        for v in s.pose.iter() {
            out.push_str(&format!(",{v}"));
        }
        if let (Some(l), Some(d)) = (limits, s.drive.as_ref()) {
            let r = d.ratios(l);
            out.push_str(&format!(
                ",{},{},{},{}",
                r[0].0,
                r[1].0,
                r[2].0,
                u8::from(r.iter().any(|x| x.1 != 0))
            ));
        }
        out.push('\n');
    }
    out
}

/// A plot of the samples (SVG): the least tension margin over time and, drives on, the largest
/// ratio to a drive limit, the phases marked, samples out of reach or out of the band in red.
pub fn samples_svg(report: &TaskReach, samples: &[TaskSample]) -> String {
    let (w, h, left, top) = (900.0, 220.0, 70.0, 30.0);
    let panels: Vec<(&str, Vec<f64>, f64)> = {
        let mut v = vec![(
            "least tension margin (kN); below 0: out of the cables' reach",
            samples.iter().map(|s| s.margin / 1e3).collect::<Vec<_>>(),
            0.0,
        )];
        if let Some(l) = &report.drive_limits {
            v.push((
                "largest ratio to a drive limit (speed, torque, power); above 1: out of the band",
                samples
                    .iter()
                    .map(|s| {
                        s.drive
                            .map_or(0.0, |d| d.ratios(l).iter().fold(0.0f64, |m, r| m.max(r.0)))
                    })
                    .collect(),
                1.0,
            ));
        }
        v
    };
    let t0 = samples.first().map_or(0.0, |s| s.time);
    let t1 = samples.last().map_or(1.0, |s| s.time).max(t0 + 1e-9);
    let total = top + panels.len() as f64 * (h + 50.0);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{total}\" font-family=\"sans-serif\" font-size=\"12\">\n<text x=\"{left}\" y=\"18\">{}: reach along the task</text>\n",
        w + left + 20.0,
        escape(&report.scenario)
    );
    let x_of = |t: f64| left + (t - t0) / (t1 - t0) * w;
    for (k, (title, y, line)) in panels.iter().enumerate() {
        let y_top = top + k as f64 * (h + 50.0) + 20.0;
        let finite: Vec<f64> = y.iter().copied().filter(|v| v.is_finite()).collect();
        let mut lo = finite.iter().fold(*line, |m, &v| m.min(v));
        let mut hi = finite.iter().fold(*line, |m, &v| m.max(v));
        if hi - lo < 1e-9 {
            hi += 1.0;
            lo -= 1.0;
        }
        let y_of = |v: f64| y_top + (hi - v.clamp(lo, hi)) / (hi - lo) * h;
        svg.push_str(&format!(
            "<text x=\"{left}\" y=\"{}\">{}</text>\n<rect x=\"{left}\" y=\"{y_top}\" width=\"{w}\" height=\"{h}\" fill=\"none\" stroke=\"#888\"/>\n",
            y_top - 6.0,
            escape(title)
        ));
        for (v, anchor) in [(hi, y_top + 10.0), (lo, y_top + h)] {
            svg.push_str(&format!(
                "<text x=\"{}\" y=\"{anchor}\" text-anchor=\"end\">{}</text>\n",
                left - 4.0,
                fmt_tick(v)
            ));
        }
        svg.push_str(&format!(
            "<line x1=\"{left}\" x2=\"{}\" y1=\"{y}\" y2=\"{y}\" stroke=\"#c00\" stroke-dasharray=\"4 3\"/>\n",
            left + w,
            y = y_of(*line)
        ));
        // phase boundaries
        let mut last = None;
        for s in samples {
            if last != Some(s.phase) {
                let x = x_of(s.time);
                svg.push_str(&format!(
                    "<line x1=\"{x}\" x2=\"{x}\" y1=\"{y_top}\" y2=\"{}\" stroke=\"#bbb\"/><text x=\"{}\" y=\"{}\" fill=\"#666\">{}</text>\n",
                    y_top + h,
                    x + 3.0,
                    y_top + 14.0,
                    s.phase.name()
                ));
                last = Some(s.phase);
            }
        }
        // at most one point per pixel column: its worst value
        let cols = w as usize;
        let mut pts = Vec::new();
        let mut bad = Vec::new();
        let mut col = vec![None::<f64>; cols + 1];
        for (s, &v) in samples.iter().zip(y) {
            if !v.is_finite() {
                continue;
            }
            let c = (((s.time - t0) / (t1 - t0)) * cols as f64) as usize;
            let worse = |old: f64| if k == 0 { v < old } else { v > old };
            if col[c.min(cols)].is_none_or(worse) {
                col[c.min(cols)] = Some(v);
            }
        }
        for (c, v) in col.iter().enumerate() {
            if let Some(v) = *v {
                let x = left + c as f64 / cols as f64 * w;
                pts.push(format!("{x:.1},{:.1}", y_of(v)));
                if (k == 0 && v < *line) || (k == 1 && v > *line) {
                    bad.push((x, y_of(v)));
                }
            }
        }
        svg.push_str(&format!(
            "<polyline fill=\"none\" stroke=\"#246\" stroke-width=\"1\" points=\"{}\"/>\n",
            pts.join(" ")
        ));
        for (x, y) in bad {
            svg.push_str(&format!(
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"1.5\" fill=\"#c00\"/>\n"
            ));
        }
        svg.push_str(&format!(
            "<text x=\"{left}\" y=\"{}\">{t0:.0} s</text><text x=\"{}\" y=\"{}\" text-anchor=\"end\">{t1:.0} s</text>\n",
            y_top + h + 16.0,
            left + w,
            y_top + h + 16.0
        ));
    }
    svg.push_str("</svg>\n");
    svg
}

fn fmt_tick(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.2}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The crane-top design (fixtures/container-crane-top.toml) on the study's task: waves from
    /// 90 degrees, Tp 10.9 s, Hs 2 m, seed 1, `stop` s at 0.1 s, `winch.model` = `drives`;
    /// hold 2 m over a deck 30 m abeam for 60 s, lower in 18.75 s, land.
    fn crane_top_task(stop: f64, drives: u8) -> Scenario {
        let fixture = include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/container-crane-top.toml"
        ));
        let mut text = String::new();
        let mut skip = false;
        for line in fixture.lines() {
            if line.starts_with('[') {
                skip = line == "[targets]";
            }
            let key = line.split(" = ").next().unwrap_or("");
            if skip || key == "\"winch.model\"" {
                continue;
            }
            let line = match key {
                "stop_time" => format!("stop_time = {stop:?}"),
                "output_interval" => "output_interval = 0.1".into(),
                "hs" => "hs = 2.0".into(),
                "tp" => "tp = 10.9".into(),
                "heading" => format!("heading = {:?}", 90f64.to_radians()),
                "seed" => "seed = 1".into(),
                _ => line.to_string(),
            };
            text.push_str(&line);
            text.push('\n');
            if line == "[params]" {
                text.push_str(&format!("\"winch.model\" = {drives}\n"));
            }
        }
        text.push_str(
            "\n[receiver]\nnorth = 0.0\neast = 30.0\nheading = 0.0\ndeck = [0.0, -8.0, -8.0]\n\n\
             [landing]\nheight = 2.0\nhold = 60.0\nlowering = 18.75\n",
        );
        Scenario::parse(&text, Path::new("crane-top-task.toml")).unwrap()
    }

    /// `a` within 1e-9 of `b` relative to `scale` or to `b` itself, whichever is larger.
    fn close_at(a: f64, b: f64, scale: f64) -> bool {
        a == b || (a - b).abs() <= 1e-9 * b.abs().max(scale)
    }

    /// A pose, a length or a ratio: within 1e-9 of `b` (relative; absolute below 1).
    fn close(a: f64, b: f64) -> bool {
        close_at(a, b, 1.0)
    }

    /// The ships' motion swept along the grid (the exact sums, one complex product per component
    /// and instant) against the windows at each instant (the closed loop's): on the crane-top
    /// task, ideal drives and the preset's, the same samples out of reach and out of the band,
    /// at the same instants, with the same cables and limits; the forces (margins, residuals,
    /// tensions), per sample and per phase, within 1e-9 of the upper tension bound (0.15 mN;
    /// they differ by 2e-7 N at most, 4e-12 of the tensions), the poses, lengths and ratios within 1e-9 (relative,
    /// absolute below 1).
    #[test]
    fn the_swept_motion_gives_the_figures_of_the_windows() {
        for drives in [0, 1] {
            let s = crane_top_task(150.0, drives);
            let (swept, a) = task_reach_by(&s, Sampling::Swept).unwrap();
            let (windows, b) = task_reach_by(&s, Sampling::Windows).unwrap();
            let hi = swept.bounds[1];
            assert_eq!(a.len(), b.len());
            assert!(
                b.iter().any(|x| x.margin < 0.0),
                "some samples out of reach"
            );
            for (x, y) in a.iter().zip(&b) {
                let at = y.time;
                assert_eq!((x.time, x.phase), (y.time, y.phase));
                assert_eq!((x.below, x.above), (y.below, y.above), "{at} s");
                let forces = [
                    (x.margin, y.margin),
                    (x.residual, y.residual),
                    (x.spreader_residual, y.spreader_residual),
                ]
                .into_iter()
                .chain(x.tension.iter().copied().zip(y.tension.iter().copied()));
                for (u, v) in forces {
                    assert!(close_at(u, v, hi), "{at} s: {u} N against {v} N");
                }
                let others = [(x.lateral, y.lateral)]
                    .into_iter()
                    .chain(x.pose.iter().copied().zip(y.pose.iter().copied()))
                    .chain(x.length.iter().copied().zip(y.length.iter().copied()));
                for (u, v) in others {
                    assert!(close(u, v), "{at} s: {u} against {v}");
                }
                assert_eq!(x.drive.is_some(), drives == 1);
                if let (Some(d), Some(e), Some(l)) = (x.drive, y.drive, swept.drive_limits) {
                    for (r, q) in d.ratios(&l).iter().zip(e.ratios(&l)) {
                        assert_eq!(r.1, q.1, "{at} s: the limits beyond");
                        assert!(close(r.0, q.0), "{at} s: ratio {} against {}", r.0, q.0);
                    }
                }
            }
            for (p, q) in swept
                .phases
                .iter()
                .chain([&swept.judged])
                .zip(windows.phases.iter().chain([&windows.judged]))
            {
                let (w, v) = (&p.wrench, &q.wrench);
                assert_eq!(
                    (
                        p.samples,
                        w.infeasible_samples,
                        w.first_infeasible,
                        &w.binding
                    ),
                    (
                        q.samples,
                        v.infeasible_samples,
                        v.first_infeasible,
                        &v.binding
                    ),
                    "{}",
                    p.name
                );
                for (u, v) in [
                    (w.least_margin, v.least_margin),
                    (w.residual_max, v.residual_max),
                    (w.spreader_residual_max, v.spreader_residual_max),
                    (w.tension_max, v.tension_max),
                ] {
                    assert!(close_at(u, v, hi), "{}: {u} N against {v} N", p.name);
                }
                assert!(close(w.lateral_max, v.lateral_max), "{}", p.name);
                assert_eq!(
                    p.drives.as_ref().map(|d| (
                        d.infeasible_samples,
                        d.first_infeasible,
                        &d.binding
                    )),
                    q.drives.as_ref().map(|d| (
                        d.infeasible_samples,
                        d.first_infeasible,
                        &d.binding
                    )),
                    "{}",
                    p.name
                );
            }
        }
    }
}
