//! Scenario files for the native runner `cablesim`, and the run loop behind it.
//!
//! A scenario is a TOML file:
//!
//! ```toml
//! name = "paper"
//! stop_time = 20.0          # s
//! output_interval = 0.001   # s: the communication step, and one CSV row per interval
//! input_hold = "exact"      # "exact": the motion is evaluated at every integrator stage;
//!                           # "taylor": sampled once per interval and extrapolated with its
//!                           # rates and accelerations, as an FMI host drives the FMU
//!
//! [params]                  # overrides, by FMU variable name (docs/variables.md): numbers,
//! "control.phi" = 0.1       # flags true or false, options by their number
//! "solver.method" = 2       # (2: Dormand-Prince 5(4)); anything else is refused by name
//!
//! [rotator]                 # the ship motion: kind = "sinusoids", "csv" or "sea"
//! kind = "sinusoids"
//! down = [{ amplitude = 1.0, omega = 1.5707963267948966 }]
//!
//! [targets]                 # set points in A; default: the paper's
//! spreader = [0, 0, 6, 0, 0, 0]
//! effector = [0, 0, 10, 0, 0, 0]
//!
//! [live]                    # optional: cablesim serves the live view (docs/live.md)
//! port = 8765               # 0 = a free port; address = "127.0.0.1", rate = 30.0 (Hz),
//! realtime = 1.0            # pace, a factor of real time (none: as fast as possible)
//! ```
//!
//! `design_sea = "motion"` at the top sets the controller's design sea motion (`sea.amplitude.*`,
//! `sea.frequency.*`, which `[params]` must then leave alone) from the `sea` rotator's own
//! record at its point: per axis the significant amplitude and the frequency that give the
//! significant acceleration ([`crate::sea::ShipMotion::design_sea`], docs/operability.md).
//!
//! Ship to ship (`fixtures/ship-to-ship.toml`, [`crate::transfer`]): in place of `[targets]`,
//! a second ship in the sea of a `sea` rotator and the task over its deck; the set point then
//! follows the deck and is expressed in A at every output interval:
//!
//! ```toml
//! [receiver]                # the second ship, in the same sea (the same wave phases)
//! north = 0.0               # m: its reference point's mean position from the crane ship's
//! east = 30.0
//! heading = 0.0             # rad: its bow from north (the crane ship's bow points north)
//! deck = [0.0, -8.0, -3.0]  # m: the landing point in its ship axes (x fwd, y stbd, z down)
//! # response = { ... }      # its RAOs, the fields of [rotator.sea.response]; default: supply vessel
//!
//! [landing]
//! height = 2.0              # m above the deck point while holding
//! hold = 60.0               # s
//! lowering = 20.0           # s, onto the deck point; then kept there
//! spreader_above = 4.0      # m, the spreader's set point above the end-effector's (default 4)
//! # hover = 0               # 0 follow the deck in A, 1 still in N (hover_clearance = 1.0 m)
//! # strategy = 0            # 0 lower at once, 1 wait at `standby` for a quiet moment
//! # profile = 0             # 0 quintic over `lowering`, 1 constant `descent_speed`
//! ```
//!
//! The keys of both sections are the ShipMotion FMU's parameters `receiver.*` and `landing.*`
//! without the section's name (`deck` holds `receiver.deck.x|y|z`), with their ranges: one list
//! of rows in the core ([`crate::transfer::Receiver::rows`], [`crate::transfer::Landing::rows`]).
//!
//! `[reach]` (optional, a task only) sets what `cablesim reach` checks along it: `margin`
//! (N, at least 0; default `control.allocation_margin`) and the judged `phases` (default all
//! four: `hover`, `lowering`, `touchdown`, `seated`; module [`super::reach_task`]).
//!
//! Unknown or missing keys and values that are not finite are refused with the file's line and
//! the key. Unless `[params]` sets an `initial.*` value, a task's robot starts on its first set
//! point, moving with it (its rates in A; the drives turning with their cables): the case begins
//! with the load already held as the task asks. Without a task, or with `initial.*` set, it
//! starts at rest in A.
//!
//! A `csv` rotator reads `file` (relative to the scenario file): a `time` column and the FMU's
//! rotator input names (`rotator.north`, ..., `rotator.yaw`; optionally the rates
//! `rotator.v_north`, ..., `rotator.yaw_rate` and accelerations `rotator.a_north`, ...,
//! `rotator.yaw_acc`). Missing derivatives are taken from the table by central differences;
//! between rows every column is interpolated linearly. A `sea` rotator takes a wave spectrum
//! (see [`crate::sea`]).

use super::summary::SEATED_WINDOW;
use crate::params::table::param_rows;
use crate::params::{paper_set_point, Params, SetError};
use crate::plant::contact::ContactState;
use crate::rotator::{RotatorMotion, RotatorTrajectory, Sinusoid, SinusoidalMotion, TaylorHold};
use crate::sea::{SeaState, ShipMotion, ShipResponse};
use crate::sim::{Outputs, Simulation, Targets};
use crate::table::Kind;
use nalgebra::Vector3;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use super::error::ScenarioError;
pub use super::motion_table::MotionTable;
pub use super::trajectory::{output_columns, output_values};
pub use super::transfer::Transfer;
use super::transfer::{Section, Source};

/// How the runner feeds the rotator motion to the simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum InputHold {
    /// The motion function is evaluated at every integrator stage.
    #[default]
    Exact,
    /// Sampled at each output interval and extrapolated with constant acceleration, exactly as
    /// the FMU does with inputs set by a host.
    Taylor,
}

/// The rotator section of a scenario.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum RotatorSpec {
    /// Sums of sinusoids per axis.
    Sinusoids {
        /// Constant offsets of north, east, down, roll, pitch, yaw.
        #[serde(default)]
        offset: [f64; 6],
        /// North (m).
        #[serde(default)]
        north: Vec<Sinusoid>,
        /// East (m).
        #[serde(default)]
        east: Vec<Sinusoid>,
        /// Down (m).
        #[serde(default)]
        down: Vec<Sinusoid>,
        /// Roll (rad).
        #[serde(default)]
        roll: Vec<Sinusoid>,
        /// Pitch (rad).
        #[serde(default)]
        pitch: Vec<Sinusoid>,
        /// Yaw (rad).
        #[serde(default)]
        yaw: Vec<Sinusoid>,
    },
    /// A time series.
    Csv {
        /// The table, relative to the scenario file.
        file: PathBuf,
    },
    /// An irregular sea filtered by the vessel's response (see [`crate::sea`]).
    Sea {
        /// The sea state.
        sea: SeaState,
        /// The vessel's RAOs; default: a supply vessel.
        #[serde(default)]
        response: ShipResponse,
        /// Position of the rotator on the ship relative to the motion reference point, in
        /// the ship's axes (m).
        #[serde(default)]
        point: [f64; 3],
    },
}

/// The targets section: set points of B and C in A, [x, y, z, roll, pitch, yaw].
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// Spreader set point.
    pub spreader: [f64; 6],
    /// End-effector set point.
    pub effector: [f64; 6],
}

impl Default for TargetSpec {
    fn default() -> Self {
        let x = paper_set_point();
        let mut t = Self {
            spreader: [0.0; 6],
            effector: [0.0; 6],
        };
        t.spreader.copy_from_slice(&x.as_slice()[..6]);
        t.effector.copy_from_slice(&x.as_slice()[6..]);
        t
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    name: String,
    #[serde(default)]
    description: String,
    stop_time: f64,
    #[serde(default = "default_interval")]
    output_interval: f64,
    #[serde(default)]
    input_hold: InputHold,
    #[serde(default)]
    params: BTreeMap<String, toml::Value>,
    rotator: RotatorSpec,
    #[serde(default)]
    targets: Option<TargetSpec>,
    #[serde(default)]
    receiver: Option<Section>,
    #[serde(default)]
    landing: Option<Section>,
    #[serde(default)]
    live: Option<LiveSpec>,
    #[serde(default)]
    design_sea: Option<DesignSeaRule>,
    #[serde(default)]
    reach: Option<super::reach_task::ReachSection>,
}

/// `design_sea`: where the controller's design sea motion (`sea.amplitude.*`,
/// `sea.frequency.*`) comes from when `[params]` does not give it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
enum DesignSeaRule {
    /// From the crane ship's motion at the rotator's point ([`ShipMotion::design_sea`]).
    Motion,
}

/// The `[live]` section: the live view of `cablesim run` (docs/live.md), with the FMU's
/// `log.live_*` defaults. `cablesim run --live`, `--live-port` and `--speed` override it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiveSpec {
    /// Serve the live view (`log.live`).
    #[serde(default = "default_true")]
    pub enabled: bool,
    /// The port; 0 picks a free one (`log.live_port`).
    #[serde(default = "default_live_port")]
    pub port: u16,
    /// The address to bind (`log.live_address`).
    #[serde(default = "default_live_address")]
    pub address: String,
    /// The most messages per topic per second of wall-clock time (`log.live_rate`).
    #[serde(default = "default_live_rate")]
    pub rate: f64,
    /// The pace, a factor of real time; none: as fast as possible.
    #[serde(default)]
    pub realtime: Option<f64>,
}

impl Default for LiveSpec {
    fn default() -> Self {
        Self {
            enabled: false,
            port: default_live_port(),
            address: default_live_address(),
            rate: default_live_rate(),
            realtime: None,
        }
    }
}

fn default_true() -> bool {
    true
}
fn default_live_port() -> u16 {
    8765
}
fn default_live_address() -> String {
    "127.0.0.1".into()
}
fn default_live_rate() -> f64 {
    30.0
}

fn default_interval() -> f64 {
    1e-3
}

/// The rotator's motion, from any of the scenario's sources.
#[derive(Debug, Clone)]
pub enum Motion {
    /// Sums of sinusoids.
    Sinusoids(SinusoidalMotion),
    /// An interpolated table.
    Table(MotionTable),
    /// A wave-driven ship.
    Sea(Box<ShipMotion>),
}

impl RotatorTrajectory for Motion {
    fn at(&self, t: f64) -> RotatorMotion {
        match self {
            Motion::Sinusoids(m) => m.at(t),
            Motion::Table(m) => m.at(t),
            Motion::Sea(m) => m.at(t),
        }
    }
}

/// A loaded scenario.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Its name.
    pub name: String,
    /// A sentence on what it shows.
    pub description: String,
    /// Stop time (s).
    pub stop_time: f64,
    /// Output interval and communication step (s).
    pub output_interval: f64,
    /// How the motion is fed.
    pub input_hold: InputHold,
    /// The parameters, overrides applied and validated.
    pub params: Params,
    /// The rotator's motion.
    pub motion: Motion,
    /// The set point (for a transfer: at t = 0).
    pub targets: Targets,
    /// A ship-to-ship transfer: the set point follows the receiver's deck ([`Transfer`]).
    pub transfer: Option<Transfer>,
    /// The live view of `cablesim run` (the `[live]` section; off without it).
    pub live: LiveSpec,
    /// What `cablesim reach` checks along a task (the `[reach]` section;
    /// [`super::reach_task`]).
    pub reach: super::reach_task::ReachSpec,
    /// The rates in A B and C start with: a task's set point's at t = 0, unless `[params]` sets
    /// an `initial.*` value; `None`: at rest in A.
    pub start_rates: Option<crate::plant::kinematics::Vector12>,
}

/// The built-in scenarios, by name: the files in `fixtures/`.
pub const BUILT_IN: [(&str, &str); 6] = [
    ("paper", include_str!("../../../fixtures/paper.toml")),
    (
        "sea-state-4",
        include_str!("../../../fixtures/sea-state-4.toml"),
    ),
    (
        "sea-state-5",
        include_str!("../../../fixtures/sea-state-5.toml"),
    ),
    (
        "ship-to-ship",
        include_str!("../../../fixtures/ship-to-ship.toml"),
    ),
    (
        "winch-lab",
        include_str!("../../../fixtures/winch-lab.toml"),
    ),
    (
        "container",
        include_str!("../../../fixtures/container.toml"),
    ),
];

impl Scenario {
    /// Loads a scenario: a built-in name (`paper`, `sea-state-4`, `sea-state-5`, `ship-to-ship`,
    /// `winch-lab`, `container`)
    /// or a TOML file.
    pub fn load(name_or_path: &str) -> Result<Self, ScenarioError> {
        match BUILT_IN.iter().find(|(name, _)| *name == name_or_path) {
            Some((name, text)) => Self::parse(text, Path::new(&format!("fixtures/{name}.toml"))),
            None => {
                let path = name_or_path;
                let path = Path::new(path);
                let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
                    path: path.to_path_buf(),
                    source,
                })?;
                Self::parse(&text, path)
            }
        }
    }

    /// Parses scenario text; `path` locates relative files and names errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self, ScenarioError> {
        let file: ScenarioFile = toml::from_str(text).map_err(|source| ScenarioError::Toml {
            path: path.to_path_buf(),
            source,
        })?;
        let invalid = |message: String| ScenarioError::Invalid {
            path: path.to_path_buf(),
            message,
        };
        if !(file.stop_time.is_finite() && file.stop_time > 0.0) {
            return Err(invalid(format!(
                "stop_time = {} must be finite and positive",
                file.stop_time
            )));
        }
        if !(file.output_interval.is_finite() && file.output_interval > 0.0) {
            return Err(invalid(format!(
                "output_interval = {} must be finite and positive",
                file.output_interval
            )));
        }
        let mut params = Params::default();
        // the table is built once for every override and the validation below
        let rows = param_rows();
        for (name, value) in &file.params {
            let v = match value {
                toml::Value::Float(f) => *f,
                toml::Value::Integer(i) => *i as f64,
                toml::Value::Boolean(b) => {
                    // a flag only: `true` is not 1.0 for a number (an unknown name is said below)
                    let flag = rows
                        .iter()
                        .find(|r| r.name == name.as_str())
                        .is_none_or(|r| r.kind == Kind::Boolean);
                    if !flag {
                        return Err(invalid(format!("[params] {name} = {b} must be a number")));
                    }
                    f64::from(u8::from(*b))
                }
                other => {
                    return Err(invalid(format!(
                        "[params] {name} = {other} must be a number or a Boolean"
                    )))
                }
            };
            params.set_in(&rows, name, v).map_err(|e| match e {
                SetError::Unknown(source) => ScenarioError::UnknownParameter {
                    path: path.to_path_buf(),
                    source,
                },
                value => invalid(format!("[params] {value}")),
            })?;
        }
        let refused = |source| ScenarioError::Params {
            path: path.to_path_buf(),
            source,
        };
        params.validate_in(&rows).map_err(refused)?;
        let mut sea_state = None;
        let motion = match file.rotator {
            RotatorSpec::Sinusoids {
                offset,
                north,
                east,
                down,
                roll,
                pitch,
                yaw,
            } => Motion::Sinusoids(SinusoidalMotion {
                offset,
                axes: [north, east, down, roll, pitch, yaw],
            }),
            RotatorSpec::Csv { file: table } => {
                let table = path.parent().unwrap_or(Path::new(".")).join(table);
                Motion::Table(MotionTable::read(&table)?)
            }
            RotatorSpec::Sea {
                sea,
                response,
                point,
            } => {
                let ship = ShipMotion::new(&sea, &response)
                    .and_then(|m| m.with_point(Vector3::from(point)))
                    .map_err(|e| invalid(format!("[rotator] {e}")))?;
                sea_state = Some(sea);
                Motion::Sea(Box::new(ship))
            }
        };
        if let Some(DesignSeaRule::Motion) = file.design_sea {
            let Motion::Sea(ship) = &motion else {
                return Err(invalid(
                    "design_sea = \"motion\" needs [rotator] kind = \"sea\"".into(),
                ));
            };
            if let Some(k) = file.params.keys().find(|k| k.starts_with("sea.")) {
                return Err(invalid(format!(
                    "[params] {k}: design_sea = \"motion\" sets the design sea; give one or \
                     the other"
                )));
            }
            let d = ship.design_sea();
            let sea = &mut params.control.laws.sliding_mode.sea;
            sea.amplitude = d.amplitude;
            sea.frequency = d.frequency;
            params.validate_in(&rows).map_err(refused)?;
        }
        let transfer = match (&file.receiver, &file.landing, &motion) {
            (None, None, _) => None,
            (Some(_), None, _) => {
                return Err(invalid("[receiver] needs a [landing] section".into()));
            }
            (None, Some(_), _) => {
                return Err(invalid(format!(
                    "line {}: [landing] needs a [receiver] section: the task has no set point",
                    super::reach_task::header_line(text, "landing")
                )));
            }
            (Some(receiver), Some(landing), Motion::Sea(crane)) => {
                if file.targets.is_some() {
                    return Err(invalid(
                        "[targets] and [receiver] both set the set point: give one".into(),
                    ));
                }
                let sea = sea_state.as_ref().expect("a sea rotator has its sea state");
                Some(super::transfer::transfer(
                    crane,
                    sea,
                    receiver,
                    landing,
                    Source { path, text },
                )?)
            }
            (Some(_), Some(_), _) => {
                return Err(invalid(
                    "[receiver] needs [rotator] kind = \"sea\": both ships sail in its sea".into(),
                ));
            }
        };
        let mut start_rates = None;
        let targets = match &transfer {
            Some(t) => {
                let sample = t.sample(0.0);
                // the robot starts on the first set point, moving with it, unless the file says
                if !file.params.keys().any(|k| k.starts_with("initial.")) {
                    params.initial = t.pose(0.0);
                    params.validate_in(&rows).map_err(refused)?;
                    start_rates = Some(sample.v);
                }
                Targets { t0: 0.0, sample }
            }
            None => {
                let spec = file.targets.unwrap_or_default();
                let mut x = paper_set_point();
                x.as_mut_slice()[..6].copy_from_slice(&spec.spreader);
                x.as_mut_slice()[6..].copy_from_slice(&spec.effector);
                Targets::set_point(x)
            }
        };
        let reach = super::reach_task::ReachSpec::read(
            file.reach.as_ref(),
            transfer.is_some(),
            path,
            text,
        )?;
        Ok(Self {
            name: file.name,
            description: file.description,
            stop_time: file.stop_time,
            output_interval: file.output_interval,
            input_hold: file.input_hold,
            params,
            motion,
            targets,
            transfer,
            live: file.live.unwrap_or_default(),
            reach,
            start_rates,
        })
    }

    /// The set point over the interval that starts at `t0`: the scenario's fixed one, or the
    /// transfer's sampled at `t0` and extrapolated with constant acceleration, as an FMU host
    /// sets the target inputs at each communication point. (For `landing.strategy` 1 this is
    /// the task as loaded, its planner not advanced: [`Self::run`] advances a copy of its own.)
    pub fn targets_at(&self, t0: f64) -> Targets {
        self.targets_of(self.transfer.as_ref(), t0)
    }

    /// [`Self::targets_at`] for the task `task` (the run's own, its planner advanced).
    fn targets_of(&self, task: Option<&Transfer>, t0: f64) -> Targets {
        match task {
            Some(t) => Targets {
                t0,
                sample: t.sample(t0),
            },
            None => self.targets,
        }
    }

    /// The receiving deck at `t0` in A, as the task's ShipMotion hands it to the robot's
    /// `deck.*` inputs: None without a task.
    pub fn deck_at(&self, t0: f64) -> Option<crate::deck::DeckMotion> {
        self.transfer.as_ref().map(|t| t.deck(t0))
    }

    /// Runs the scenario, calling `each` with the outputs at t = 0 and after every interval.
    /// With `contact.model` = 1 a task's run ends [`SEATED_WINDOW`] (30 s) after the first
    /// output instant with the box seated (`contact.state` = 2), or at `stop_time` if earlier:
    /// the case's length comes from the task.
    pub fn run(&self, mut each: impl FnMut(&Outputs)) -> Result<RunSummary, ScenarioError> {
        let rotator = self.motion.at(0.0);
        let sim = match &self.start_rates {
            Some(v) => Simulation::new_moving(self.params, 0.0, &rotator, &self.targets, v),
            None => Simulation::new(self.params, 0.0, &rotator, &self.targets),
        };
        let mut sim = sim.map_err(|source| ScenarioError::Params {
            path: PathBuf::from(&self.name),
            source,
        })?;
        let mut summary = RunSummary::new(self.stop_time);
        summary.record(sim.outputs(), 0);
        each(sim.outputs());
        let n = (self.stop_time / self.output_interval - 1e-9).ceil() as u64;
        // the run's own task: strategy 1's planner observes the deck as the run goes
        let mut task = self.transfer.clone();
        let mut seated_at: Option<f64> = None;
        for k in 0..n {
            let t0 = k as f64 * self.output_interval;
            let t1 = ((k + 1) as f64 * self.output_interval).min(self.stop_time);
            let h = t1 - sim.time();
            if let Some(task) = task.as_mut() {
                task.advance(sim.time());
            }
            let targets = self.targets_of(task.as_ref(), sim.time());
            if self.params.deck.connected {
                sim.set_deck(self.deck_at(sim.time()));
            }
            let report = match self.input_hold {
                InputHold::Exact => sim.step(h, &self.motion, &targets)?,
                InputHold::Taylor => {
                    let hold = TaylorHold {
                        t0: sim.time(),
                        sample: self.motion.at(t0),
                    };
                    sim.step(h, &hold, &targets)?
                }
            };
            summary.record(sim.outputs(), report.slack_count);
            summary.steps += u64::from(report.substeps);
            summary.rejected += u64::from(report.rejected);
            each(sim.outputs());
            // with the contact on, a task's case ends SEATED_WINDOW after seating
            if task.is_some() && self.params.contact.enabled() {
                if seated_at.is_none() && sim.contact().state == ContactState::Seated {
                    seated_at = Some(sim.time());
                }
                if seated_at.is_some_and(|s| sim.time() >= s + SEATED_WINDOW - 1e-9) {
                    break;
                }
            }
        }
        summary.gave_up = task.as_ref().and_then(Transfer::gave_up);
        Ok(summary)
    }
}

/// What a run did, for the runner's closing lines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// Lowest applied tension (N).
    pub tension_min: f64,
    /// Highest applied tension (N).
    pub tension_max: f64,
    /// Control evaluations that asked for less than tension_min, summed over cables.
    pub slack_events: u64,
    /// Time of the last output interval with a slack cable (s), if any.
    pub last_slack: Option<f64>,
    /// Time after which the error counts as steady (s): min(5 s, half the run).
    pub settle_time: f64,
    /// Largest |position error| of B or C after settle_time (m).
    pub steady_error_max: f64,
    /// RMS of the end-effector's position error norm after settle_time (m).
    pub steady_error_rms: f64,
    /// Solver steps taken (accepted ones for the error-controlled methods).
    pub steps: u64,
    /// Steps an error-controlled method rejected and retried shorter.
    pub rejected: u64,
    /// When the task gave up (`landing.strategy` 1 without a quiet moment within
    /// `landing.wait_max`: a failed operation), if it did.
    pub gave_up: Option<f64>,
    sum_sq: f64,
    count: u64,
}

impl RunSummary {
    fn new(stop_time: f64) -> Self {
        Self {
            tension_min: f64::INFINITY,
            tension_max: f64::NEG_INFINITY,
            slack_events: 0,
            last_slack: None,
            settle_time: (0.5 * stop_time).min(5.0),
            steady_error_max: 0.0,
            steady_error_rms: 0.0,
            steps: 0,
            rejected: 0,
            gave_up: None,
            sum_sq: 0.0,
            count: 0,
        }
    }

    fn record(&mut self, o: &Outputs, slack: u32) {
        for &t in &o.tension {
            self.tension_min = self.tension_min.min(t);
            self.tension_max = self.tension_max.max(t);
        }
        self.slack_events += u64::from(slack);
        if slack > 0 || o.slack.iter().any(|&s| s) {
            self.last_slack = Some(o.time);
        }
        if o.time >= self.settle_time {
            for i in [0, 1, 2, 6, 7, 8] {
                self.steady_error_max = self.steady_error_max.max(o.error[i].abs());
            }
            let e: Vector3<f64> = o.error.fixed_rows::<3>(6).into_owned();
            self.sum_sq += e.norm_squared();
            self.count += 1;
            self.steady_error_rms = (self.sum_sq / self.count as f64).sqrt();
        }
    }
}
