//! The two-stage cable robot as an FMI model: its variable table and the mapping of variables to
//! the core's [`Params`], rotator and target inputs, and [`Outputs`].

#![allow(clippy::needless_range_loop)] // one index runs over several parallel arrays

use super::model::{
    Category, Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo,
};
use super::osp::{Osp, OspGroup};
use super::state::{Reader, StateError, Writer};
use super::variables::{Causality, Value, VarType, Variable, VariableTable};
use crate::control::TargetSample;
use crate::log::{LogConfig, LogContext, LogLevel, StepLogger};
use crate::params::table::{param_rows, ParamAccess, ParamRow};
use crate::params::{paper_set_point, Params};
use crate::plant::kinematics::Vector12;
use crate::rotator::estimator::{estimate, DerivativeSource, History};
use crate::rotator::{RotatorMotion, TaylorHold};
use crate::sim::table::{output_rows, Kind, OutputRow};
use crate::sim::{Outputs, Simulation, SimulationSnapshot, StepError, StepReport, Targets};
use crate::table::Scalar;
use nalgebra::Vector3;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The model identifier: the .fmu and .so base name.
pub const MODEL_IDENTIFIER: &str = "TwoStageCableRobot";

use crate::names::{
    BODIES, POSE, POSE_ACCS as POSE_ACC, POSE_RATES as POSE_RATE, ROTATOR_ACCS as ACCS,
    ROTATOR_AXES as AXES, ROTATOR_RATES as RATES,
};

/// Where a variable lives: a row of the core's parameter or output table, a setting of this
/// model (rotator derivatives, step log), or an input.
#[derive(Debug, Clone, Copy)]
enum Slot {
    /// A parameter of the core ([`param_rows`]).
    Param(&'static ParamRow),
    /// A setting of the FMU itself ([`SETTINGS`]).
    Setting(&'static SettingRow),
    /// rotator input: 0..6 pose, 6..12 rates, 12..18 accelerations.
    Rotator(usize),
    /// target input: 0..12 x, 12..24 v, 24..36 a.
    Target(usize),
    /// An output of the core ([`output_rows`]).
    Out(&'static OutputRow),
}

struct Tables {
    info: ModelInfo,
    slots: Vec<Slot>,
}

/// The FMU's own settings: how the rotator's derivatives are obtained and the step log.
#[derive(Debug, Clone, PartialEq, Default)]
struct Settings {
    /// `rotator.derivatives` (a [`DerivativeSource`] code).
    derivatives: i32,
    enabled: bool,
    path: String,
    decimation: i32,
    compression: i32,
    scene_rate: f64,
    epoch: f64,
}

impl Settings {
    /// Every setting at its row's start value.
    fn at_start() -> Self {
        let mut s = Self::default();
        for row in &SETTINGS {
            (row.set)(&mut s, row.start()).expect("a start of the row's kind");
        }
        s
    }
}

/// One setting of the FMU: its variable and accessors.
struct SettingRow {
    name: &'static str,
    unit: &'static str,
    start: fn() -> Value,
    range: (Option<f64>, Option<f64>),
    description: &'static str,
    get: fn(&Settings) -> Value,
    set: fn(&mut Settings, Value) -> Result<(), Value>,
}

impl std::fmt::Debug for SettingRow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SettingRow")
            .field("name", &self.name)
            .finish()
    }
}

impl SettingRow {
    fn start(&self) -> Value {
        (self.start)()
    }

    fn variable(&self) -> Variable {
        let v = match self.start() {
            Value::Real(_) => Variable::real(self.name, Causality::Parameter),
            Value::Integer(_) => Variable::integer(self.name, Causality::Parameter),
            Value::Boolean(_) => Variable::boolean(self.name, Causality::Parameter),
            Value::String(_) => Variable::string(self.name, Causality::Parameter),
        }
        .start(self.start())
        .range(self.range.0, self.range.1)
        .describe(self.description);
        if self.unit.is_empty() {
            v
        } else {
            v.unit(self.unit)
        }
    }
}

macro_rules! setting {
    ($name:literal, $kind:ident, $start:expr, $unit:literal, $range:expr, $field:ident, $desc:expr) => {
        SettingRow {
            name: $name,
            unit: $unit,
            start: || Value::$kind($start),
            range: $range,
            description: $desc,
            get: |s| Value::$kind(s.$field.clone()),
            set: |s, v| match v {
                Value::$kind(x) => {
                    s.$field = x;
                    Ok(())
                }
                other => Err(other),
            },
        }
    };
}

/// The FMU's settings, in table order after the core's parameters.
static SETTINGS: [SettingRow; 7] = [
    setting!("rotator.derivatives", Integer, DerivativeSource::Auto as i32, "", (Some(0.0), Some(3.0)), derivatives, "Source of the rotator's rates and accelerations: 0 = the rate/acceleration inputs as given; 1 = fmi2SetRealInputDerivatives on the pose inputs; 2 = finite differences of the pose history; 3 = auto, per axis: inputs if the host set any rate/acceleration input of that axis, else input derivatives if set, else the pose history"),
    setting!("log.enabled", Boolean, true, "", (None, None), enabled, "Write the MCAP step log"),
    setting!("log.path", String, String::new(), "", (None, None), path, "Step log file; empty = <instanceName>.mcap in the working directory"),
    setting!("log.decimation", Integer, 1, "", (Some(1.0), None), decimation, "Log every Nth communication step"),
    setting!("log.compression", Integer, 0, "", (Some(0.0), Some(1.0)), compression, "Chunk compression of the step log: 0 = none (cheapest to write, about 1.1 kB per logged step), 1 = LZ4 (about a third smaller, about three times the logger's cost)"),
    setting!("log.scene_rate", Real, 30.0, "Hz", (Some(0.0), None), scene_rate, "Rate of the /scene topic (3D view) in the step log"),
    setting!("log.epoch", Real, 0.0, "s", (Some(0.0), None), epoch, "Unix time (s) that simulation time 0 maps to in the log; 0 = the wall-clock time at instantiation"),
];

fn value(s: Scalar) -> Value {
    match s {
        Scalar::Real(x) => Value::Real(x),
        Scalar::Integer(i) => Value::Integer(i),
        Scalar::Boolean(b) => Value::Boolean(b),
    }
}

fn add(t: &mut VariableTable, slots: &mut Vec<Slot>, v: Variable, s: Slot) {
    t.add(v);
    slots.push(s);
}

fn build() -> Tables {
    let d = Params::default();
    let mut t = VariableTable::new();
    let mut slots = Vec::new();
    // Inputs: rotator motion in N.
    for (k, groups) in [(0, AXES), (6, RATES), (12, ACCS)] {
        for (i, n) in groups.iter().enumerate() {
            let unit = match (k, i < 3) {
                (0, true) => "m",
                (0, false) => "rad",
                (6, true) => "m/s",
                (6, false) => "rad/s",
                (_, true) => "m/s2",
                (_, false) => "rad/s2",
            };
            let what = match k {
                0 if i < 3 => format!("Rotator origin O_A, {} coordinate in N (NED)", AXES[i]),
                0 => format!("Rotator {} angle (zyx Euler, Eq. 1)", AXES[i]),
                6 => format!("Rate of rotator.{} (see rotator.derivatives)", AXES[i]),
                _ => format!(
                    "Acceleration of rotator.{} (see rotator.derivatives)",
                    AXES[i]
                ),
            };
            add(
                &mut t,
                &mut slots,
                Variable::real(format!("rotator.{n}"), Causality::Input)
                    .start(Value::Real(0.0))
                    .unit(unit)
                    .describe(what),
                Slot::Rotator(k + i),
            );
        }
    }
    // Inputs: targets in A.
    let sp = paper_set_point();
    for (k, names) in [(0, POSE), (12, POSE_RATE), (24, POSE_ACC)] {
        for (b, body) in BODIES.iter().enumerate() {
            for (i, n) in names.iter().enumerate() {
                let unit = match (k, i < 3) {
                    (0, true) => "m",
                    (0, false) => "rad",
                    (12, true) => "m/s",
                    (12, false) => "rad/s",
                    (_, true) => "m/s2",
                    (_, false) => "rad/s2",
                };
                let idx = 6 * b + i;
                let start = if k == 0 { sp[idx] } else { 0.0 };
                let kind = [
                    "Desired",
                    "Feed-forward rate of the desired",
                    "Feed-forward acceleration of the desired",
                ][k / 12];
                // generous physical bounds: the cables are about 10 m long; a target beyond
                // them is refused with its name instead of overflowing the error norms
                let bound = [1e3, 1e2, 1e3][k / 12] * if i < 3 { 1.0 } else { 0.1 };
                add(
                    &mut t,
                    &mut slots,
                    Variable::real(format!("target.{body}.{n}"), Causality::Input)
                        .start(Value::Real(start))
                        .unit(unit)
                        .range(Some(-bound), Some(bound))
                        .describe(format!("{kind} {body} {} in A", POSE[i])),
                    Slot::Target(k + idx),
                );
            }
        }
    }
    // Outputs: the core's output table.
    for row in output_rows() {
        let m = &row.meta;
        let v = match row.kind {
            Kind::Real => Variable::real(m.name.clone(), Causality::Output),
            Kind::Integer => Variable::integer(m.name.clone(), Causality::Output),
            Kind::Boolean => Variable::boolean(m.name.clone(), Causality::Output),
        }
        .describe(m.description.clone());
        let v = if m.unit.is_empty() { v } else { v.unit(m.unit) };
        add(&mut t, &mut slots, v, Slot::Out(row));
    }
    // Parameters: the core's parameter table, then the FMU's settings.
    for row in param_rows() {
        let m = &row.meta;
        let v = match row.access {
            ParamAccess::Real { .. } => Variable::real(m.name.clone(), Causality::Parameter),
            ParamAccess::Integer { .. } => Variable::integer(m.name.clone(), Causality::Parameter),
            ParamAccess::Boolean { .. } => Variable::boolean(m.name.clone(), Causality::Parameter),
        }
        .start(value(row.get(&d)))
        .range(m.min, m.max)
        .describe(m.description.clone());
        let v = if m.unit.is_empty() { v } else { v.unit(m.unit) };
        add(&mut t, &mut slots, v, Slot::Param(row));
    }
    for row in &SETTINGS {
        add(&mut t, &mut slots, row.variable(), Slot::Setting(row));
    }
    let info = ModelInfo::new(
        MODEL_IDENTIFIER,
        "NIST two-stage cable robot (spreader B and end-effector C hung by 12 cables from a rotator on a moving ship) with the paper's sliding-mode controller",
        t,
        (0.0, 20.0, 0.001),
        true,
    )
    .with_documentation(DOCUMENTATION)
    .with_osp(OSP);
    Tables { info, slots }
}

/// The robot's sections of documentation/index.html.
const DOCUMENTATION: &str = r#"<h2>Frames</h2>
<ul>
<li>N: inertial NED frame (north, east, down; gravity +9.81 m/s2 along down).</li>
<li>A: the rotator, fixed to the ship; its pose in N is the input <code>rotator.*</code> (zyx Euler angles roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), Eq. 1).</li>
<li>B: the upper spreader; C: the end-effector. Their states x = [x_b, Psi_b, x_c, Psi_c] are relative to A, in A.</li>
</ul>
<h2>Model</h2>
<p>Cables 1-6 run from rotator point A_i to spreader point B_i; cables 7-12 run from A_i over a pulley at end-effector point C_(i-6) up to B_i (one tension on both segments). The plant integrates the inertial Newton-Euler equations of B and C (quaternions) with a fixed-step RK4 of at most <code>solver.step</code>; a cable cannot push: commanded tensions are clipped to [<code>cable.tension_min</code>, <code>cable.tension_max</code>] and flagged (<code>cable[i].slack</code>, <code>cable[i].saturated</code>).</p>
<p>Controller (sliding mode, errata fixed): s = (x_dot - x_dot_d) + Lambda (x - x_d) (Eq. 27, 12 rows);
T = J^-1 [ F + D_known + M ( x_ddot_d - Lambda (x_dot - x_dot_d) - K sat(s / Phi) ) ], with k_i = sum_j |M^-1_ij| D_bar_j + eta_i (j = 1..12) from the design sea motion <code>sea.*</code> (Eq. 31, 35) when <code>control.auto_gains</code> is true.</p>
<p>Paper scenario (Sec. 4, the default parameters): m_b = 100 kg, m_c = 500 kg, inertias diag(33.67, 8.66, 41.66) and diag(1550, 180, 1727) kg m2, Table I geometry, lambda = eta = 5, Phi = 0.1, rotator heave z_A = 1 m sin(0.5 pi t), set point z_b = 6 m, z_c = 10 m, start z_b = 5 m, z_c = 8 m at rest. At the set point the static tensions are T1 = T2 = 568.5 N, T3 = T6 = 333.6 N, T4 = T5 = 907.2 N, T7 = T8 = 327.3 N, T9 = T11 = 354.1 N, T10 = T12 = 643.5 N; the condition number of J is about 31.</p>
<h2>Errata of the printed paper (implemented correctly here)</h2>
<ol>
<li>Eq. 27: the sliding surface s is 12x1, not 6x1 (Lambda, K, sgn are 12-dimensional).</li>
<li>Eq. 29: s_dot = x_ddot + Lambda x_dot (for a set point), not x_dot + Lambda x_dot.</li>
<li>Eqs. 30/33: the law needs the desired acceleration, the Lambda x_dot_d term and the known gravity term.</li>
<li>Eq. 31: the gain sum k_i runs over j = 1..12, not 1..6.</li>
<li>Sec. 4 / Eq. 35: D_bar uses omega^2 = (0.5 pi)^2 for the heave sin(0.5 pi t), not (2 pi)^2.</li>
<li>Eq. 17 vs Eq. 34: the disturbance is D = m x_ddot_A - m g (in A); Eq. 34's sign is flipped (the bound is the same).</li>
<li>Eq. 18: cables 7-12 carry -r x w_hat (as Eqs. 16 and 19), not +r x w_hat.</li>
<li>Phi (boundary layer) is never given; Phi = 0.1 is the default.</li>
<li>With sat() the error is bounded, not zero: asymptotic stability holds only for sgn() and only while every cable is taut.</li>
<li>Fig. 2's caption names z_c; the perturbation is the rotator heave z_A = sin(0.5 pi t).</li>
<li>The controller regulates B and C relative to the rotator; holding a target off the ship needs a moving x_d(t) with its rates: the targets are inputs.</li>
<li>Eq. 24 gives J_c the column pattern of J_b; the pulley cables 7-12 act on C as T_i (v_hat + w_hat) and on B as -T_i w_hat (block upper-triangular J).</li>
</ol>
<h2>Stepping</h2>
<p>fmi2DoStep(t, h) holds the rotator motion given at t with its rates and accelerations (second-order hold) and the targets with their feed-forward terms, and takes ceil(h / solver.step) equal RK4 sub-steps. Rates and accelerations come from <code>rotator.derivatives</code>: 0 = the rate/acceleration inputs, 1 = fmi2SetRealInputDerivatives (orders 1 and 2) on the pose inputs, 2 = finite differences of the pose at the last three communication points, 3 (default) = per axis, inputs if the host set any, else input derivatives if set, else the history. Outputs are the values at the end of the step (no direct feedthrough). A step that breaks the geometry returns fmi2Discard; a non-finite state returns fmi2Error; fmi2GetRealStatus(fmi2LastSuccessfulTime) gives the last good time.</p>
<h2>Logging</h2>
<p>Messages go to the FMI logger under logEvents, logStatusWarning, logStatusError, logStatusFatal and logDebug (fmi2SetDebugLogging filters them; warnings and errors are always sent when debug logging is off). With <code>log.enabled</code> the instance writes an MCAP step log to <code>log.path</code> (empty: &lt;instanceName&gt;.mcap in the working directory), every <code>log.decimation</code>-th step, with the 3D scene at <code>log.scene_rate</code> Hz; <code>log.epoch</code> is the Unix time of t = 0 (0: the wall-clock time at instantiation).</p>
"#;

/// The OSP variable groups (examples/osp/TwoStageCableRobot_OspModelDescription.xml).
const OSP: Osp = Osp {
    comment: " OSP extended model description of TwoStageCableRobot.fmu.
     Inputs: the rotator's (ship's) motion in N, grouped like ShipMotion's outputs so that one
     VariableGroupConnection per group couples them.
     Outputs: the cables' load on the ship at the rotator (force in N, moment about the rotator
     origin O_A in N), for two-way coupling to a vessel model, and the end-effector position in
     N for coupling to a target ship. libcosim finds this file next to the FMU or next to
     OspSystemStructure.xml. ",
    groups: &[
        OspGroup {
            element: "LinearDisplacement",
            name: "rotator linear displacement",
            refs: ["rotator.north", "rotator.east", "rotator.down"],
        },
        OspGroup {
            element: "AngularDisplacement",
            name: "rotator angular displacement",
            refs: ["rotator.roll", "rotator.pitch", "rotator.yaw"],
        },
        OspGroup {
            element: "LinearVelocity",
            name: "rotator linear velocity",
            refs: ["rotator.v_north", "rotator.v_east", "rotator.v_down"],
        },
        OspGroup {
            element: "AngularVelocity",
            name: "rotator angular velocity",
            refs: [
                "rotator.roll_rate",
                "rotator.pitch_rate",
                "rotator.yaw_rate",
            ],
        },
        OspGroup {
            element: "LinearAcceleration",
            name: "rotator linear acceleration",
            refs: ["rotator.a_north", "rotator.a_east", "rotator.a_down"],
        },
        OspGroup {
            element: "AngularAcceleration",
            name: "rotator angular acceleration",
            refs: ["rotator.roll_acc", "rotator.pitch_acc", "rotator.yaw_acc"],
        },
        OspGroup {
            element: "Force",
            name: "rotator force",
            refs: [
                "rotator.force.north",
                "rotator.force.east",
                "rotator.force.down",
            ],
        },
        OspGroup {
            element: "Torque",
            name: "rotator moment",
            refs: [
                "rotator.moment.north",
                "rotator.moment.east",
                "rotator.moment.down",
            ],
        },
        OspGroup {
            element: "LinearDisplacement",
            name: "effector position",
            refs: ["effector.north", "effector.east", "effector.down"],
        },
    ],
};

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(build)
}

/// One instance of the cable robot model.
#[derive(Debug)]
pub struct CableRobot {
    ctx: InstanceContext,
    params: Params,
    settings: Settings,
    rotator_in: [f64; 18],
    rotator_set: [bool; 18],
    /// Input derivatives of the pose inputs: [order 1 ×6, order 2 ×6].
    input_der: [f64; 12],
    input_der_set: [bool; 6],
    /// Poses at the last communication points (time, pose), newest last, at most 3.
    history: History,
    targets_in: [f64; 36],
    start_time: f64,
    sim: Option<Simulation>,
    outputs: Option<Outputs>,
    report: StepReport,
    logger: Option<StepLogger>,
    pending_warnings: Vec<String>,
    /// Slack and saturation warnings sent so far.
    clip_warnings: u32,
}

impl CableRobot {
    fn fresh(ctx: &InstanceContext) -> Self {
        let t = tables();
        let mut targets_in = [0.0; 36];
        targets_in[..12].copy_from_slice(paper_set_point().as_slice());
        let _ = &t.info;
        Self {
            ctx: ctx.clone(),
            params: Params::default(),
            settings: Settings::at_start(),
            rotator_in: [0.0; 18],
            rotator_set: [false; 18],
            input_der: [0.0; 12],
            input_der_set: [false; 6],
            history: History::default(),
            targets_in,
            start_time: 0.0,
            sim: None,
            outputs: None,
            report: StepReport::default(),
            logger: None,
            pending_warnings: Vec::new(),
            clip_warnings: 0,
        }
    }

    fn slot(vr: u32) -> Result<Slot, ModelError> {
        tables()
            .slots
            .get(vr as usize)
            .copied()
            .ok_or(ModelError::UnknownReference(vr))
    }

    fn name(vr: u32) -> String {
        tables().info.table.name(vr)
    }

    /// The rotator's motion at communication point `t` from the inputs, per `rotator.derivatives`,
    /// and the pose history including this point.
    fn rotator_at(&self, t: f64) -> (RotatorMotion, History) {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&self.rotator_in[..6]);
        let mut history = self.history;
        history.push(t, pose);
        let (est_v, est_a) = estimate(history.points());
        let mode = DerivativeSource::from_i32(self.settings.derivatives);
        let mut rate = [0.0; 6];
        let mut acc = [0.0; 6];
        for j in 0..6 {
            let src = match mode {
                DerivativeSource::Auto => {
                    if self.rotator_set[6 + j] || self.rotator_set[12 + j] {
                        DerivativeSource::Inputs
                    } else if self.input_der_set[j] {
                        DerivativeSource::InputDerivatives
                    } else {
                        DerivativeSource::History
                    }
                }
                m => m,
            };
            (rate[j], acc[j]) = match src {
                DerivativeSource::Inputs => (self.rotator_in[6 + j], self.rotator_in[12 + j]),
                DerivativeSource::InputDerivatives => (self.input_der[j], self.input_der[6 + j]),
                DerivativeSource::History | DerivativeSource::Auto => (est_v[j], est_a[j]),
            };
        }
        let v3 = |a: &[f64; 6], o: usize| Vector3::new(a[o], a[o + 1], a[o + 2]);
        (
            RotatorMotion {
                position: v3(&pose, 0),
                attitude: v3(&pose, 3),
                velocity: v3(&rate, 0),
                attitude_rate: v3(&rate, 3),
                acceleration: v3(&acc, 0),
                attitude_acc: v3(&acc, 3),
            },
            history,
        )
    }

    fn targets_at(&self, t: f64) -> Targets {
        let v = |o: usize| Vector12::from_column_slice(&self.targets_in[o..o + 12]);
        Targets {
            t0: t,
            sample: TargetSample {
                x: v(0),
                v: v(12),
                a: v(24),
            },
        }
    }

    fn build_sim(&self) -> Result<Simulation, ModelError> {
        let p = self.params;
        let (rot, _) = self.rotator_at(self.start_time);
        Simulation::new(p, self.start_time, &rot, &self.targets_at(self.start_time))
            .map_err(ModelError::Params)
    }

    /// The outputs, building a provisional simulation in initialization mode.
    fn outputs(&mut self) -> Result<&Outputs, ModelError> {
        if self.outputs.is_none() {
            let sim = self.build_sim()?;
            self.outputs = Some(*sim.outputs());
        }
        Ok(self.outputs.as_ref().expect("set above"))
    }

    /// Parameters changed: drop a provisional simulation built before initialization ended.
    fn invalidate(&mut self) {
        if self.sim.is_none() {
            self.outputs = None;
        }
    }

    fn log_config(&self) -> LogConfig {
        let path = if self.settings.path.is_empty() {
            PathBuf::from(format!("{}.mcap", self.ctx.instance_name))
        } else {
            PathBuf::from(&self.settings.path)
        };
        let epoch_ns = if self.settings.epoch == 0.0 {
            self.ctx.instantiated_at_ns
        } else {
            (self.settings.epoch * 1e9) as u64
        };
        LogConfig {
            enabled: self.settings.enabled,
            path,
            decimation: self.settings.decimation.max(1) as u32,
            scene_rate: self.settings.scene_rate,
            epoch_ns,
            compression: if self.settings.compression == 1 {
                crate::log::LogCompression::Lz4
            } else {
                crate::log::LogCompression::None
            },
        }
    }

    fn parameter_texts(&mut self) -> Vec<(String, String)> {
        let vars = tables().info.table.variables();
        let mut out = Vec::new();
        for v in vars.iter().filter(|v| v.causality == Causality::Parameter) {
            let text = match v.var_type {
                VarType::Real => self.get_real(v.vr).map(super::variables::format_real),
                VarType::Integer => self.get_integer(v.vr).map(|i| i.to_string()),
                VarType::Boolean => self.get_boolean(v.vr).map(|b| b.to_string()),
                VarType::String => self.get_string(v.vr),
            };
            out.push((v.name.clone(), text.unwrap_or_default()));
        }
        out
    }

    /// A logStatusWarning when a cable goes slack or saturates (a transition from the previous
    /// step), so that a lost tension is never silent; the first [`CLIP_WARNINGS`] transitions
    /// are reported, then one note says that the rest are only in the outputs.
    fn warn_clipping(&mut self, report: &StepReport, o: &Outputs, log: &mut dyn MessageSink) {
        if self.clip_warnings > CLIP_WARNINGS {
            return;
        }
        let limits = &self.params.cable;
        let mut parts = Vec::new();
        for i in 0..12 {
            if report.slack[i] && !self.report.slack[i] {
                parts.push(format!(
                    "cable[{}] went slack (commanded {:.1} N, below cable.tension_min = {} N)",
                    i + 1,
                    o.tension_cmd[i],
                    limits.tension_min
                ));
            }
            if report.saturated[i] && !self.report.saturated[i] {
                parts.push(format!(
                    "cable[{}] saturated (commanded {:.1} N, above cable.tension_max = {} N)",
                    i + 1,
                    o.tension_cmd[i],
                    limits.tension_max
                ));
            }
        }
        if parts.is_empty() {
            return;
        }
        self.clip_warnings += 1;
        let mut text = format!(
            "t = {:.6} s: {}; the plant applies the clipped tension",
            o.time,
            parts.join(", ")
        );
        if self.clip_warnings > CLIP_WARNINGS {
            text.push_str(
                " (further slack and saturation warnings are not sent; see cable[i].slack, \
                 cable[i].saturated and control.slack_count)",
            );
        }
        log.message(Category::Warning, &text);
    }

    fn flush_warnings(&mut self, log: &mut dyn MessageSink) {
        for w in self.pending_warnings.drain(..) {
            log.message(Category::Warning, &w);
        }
    }

    fn log_outputs(&mut self, log: &mut dyn MessageSink) {
        if let (Some(l), Some(o)) = (self.logger.as_mut(), self.outputs.as_ref()) {
            if let Err(e) = l.log_step(o) {
                self.logger = None;
                log.message(
                    Category::Warning,
                    &format!("{e}; the step log is closed, the simulation goes on"),
                );
            }
        }
    }

    fn finish_log(&mut self) -> Option<String> {
        let mut l = self.logger.take()?;
        l.finish().err().map(|e| format!("{e}"))
    }
}

impl Drop for CableRobot {
    fn drop(&mut self) {
        let _ = self.finish_log();
    }
}

/// Severity on the step log's `/log` topic of a message sent under `category`.
fn level(category: Category) -> LogLevel {
    match category {
        Category::Events => LogLevel::Info,
        Category::Warning => LogLevel::Warning,
        Category::Error => LogLevel::Error,
        Category::Fatal => LogLevel::Fatal,
        Category::Debug => LogLevel::Debug,
    }
}

/// How many slack or saturation transitions are reported through the FMI logger.
const CLIP_WARNINGS: u32 = 50;

fn step_error(e: StepError) -> ModelError {
    ModelError::Step(e)
}

fn state_error(e: StateError) -> ModelError {
    ModelError::State(e)
}

impl Model for CableRobot {
    fn info() -> &'static ModelInfo {
        &tables().info
    }

    fn instantiate(ctx: &InstanceContext) -> Result<Self, ModelError> {
        Ok(Self::fresh(ctx))
    }

    fn model_info(&self) -> &'static ModelInfo {
        &tables().info
    }

    fn get_value(&mut self, vr: u32) -> Result<Value, ModelError> {
        self.value_of(vr)
    }

    fn set_value(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        self.write_value(vr, value)
    }

    fn set_input_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        match (Self::slot(vr)?, order) {
            (Slot::Rotator(i), 1 | 2) if i < 6 => {
                self.input_der[i + 6 * (order as usize - 1)] = value;
                self.input_der_set[i] = true;
                self.invalidate();
                Ok(())
            }
            (Slot::Rotator(i), _) if i < 6 => Err(ModelError::DerivativeOrder {
                name: Self::name(vr),
                order,
            }),
            (Slot::Rotator(_) | Slot::Target(_) | Slot::Param(_) | Slot::Setting(_), _)
            | (Slot::Out(_), _) => Err(ModelError::NoInputDerivatives(Self::name(vr))),
        }
    }

    fn enter_initialization(
        &mut self,
        experiment: &Experiment,
        _log: &mut dyn MessageSink,
    ) -> Result<(), ModelError> {
        self.start_time = experiment.start_time;
        self.outputs = None;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        let sim = self.build_sim()?;
        let (_, history) = self.rotator_at(self.start_time);
        self.history = history;
        self.outputs = Some(*sim.outputs());
        self.report = StepReport::default();
        self.sim = Some(sim);
        if self.settings.enabled && self.logger.is_none() {
            let cfg = self.log_config();
            let xml = super::xml::model_description(&tables().info);
            let parameters = self.parameter_texts();
            let params = *self.sim.as_ref().expect("set above").params();
            let ctx = LogContext {
                instance_name: &self.ctx.instance_name,
                guid: &tables().info.guid,
                model_description: &xml,
                parameters,
                params: &params,
            };
            match StepLogger::open(&cfg, &ctx) {
                Ok(l) => {
                    self.logger = Some(l);
                    log.message(
                        Category::Events,
                        &format!("step log opened: {}", cfg.path.display()),
                    );
                }
                Err(e) => log.message(
                    Category::Warning,
                    &format!("{e}; the simulation goes on without a step log"),
                ),
            }
        }
        self.log_outputs(log);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        self.flush_warnings(log);
        let (rot, history) = self.rotator_at(t);
        let targets = self.targets_at(t);
        let hold = TaylorHold { t0: t, sample: rot };
        let sim = self.sim.as_mut().ok_or(ModelError::NotInitialized)?;
        let report = sim.step(h, &hold, &targets).map_err(step_error)?;
        let outputs = *sim.outputs();
        self.warn_clipping(&report, &outputs, log);
        self.outputs = Some(outputs);
        self.report = report;
        self.history = history;
        self.log_outputs(log);
        Ok(())
    }

    fn terminate(&mut self, log: &mut dyn MessageSink) {
        self.flush_warnings(log);
        if let Some(e) = self.finish_log() {
            log.message(Category::Warning, &e);
        }
    }

    fn reset(&mut self, log: &mut dyn MessageSink) {
        if let Some(e) = self.finish_log() {
            log.message(Category::Warning, &e);
        }
        *self = Self::fresh(&self.ctx);
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = Writer::new();
        self.write_params(&mut w);
        w.f64s(&self.rotator_in);
        w.bools(&self.rotator_set);
        w.f64s(&self.input_der);
        w.bools(&self.input_der_set);
        w.u32(self.history.points().len() as u32);
        for (t, p) in self.history.points() {
            w.f64(*t);
            w.f64s(p);
        }
        w.f64s(&self.targets_in);
        w.f64(self.start_time);
        match &self.sim {
            Some(sim) => {
                w.bool(true);
                let s = sim.snapshot();
                w.f64(s.time);
                w.f64(s.time_lo);
                w.f64s(s.state.as_slice());
                w.u64(s.next_sample);
                match s.held {
                    Some(h) => {
                        w.bool(true);
                        for v in h {
                            w.f64s(v.as_slice());
                        }
                    }
                    None => w.bool(false),
                }
            }
            None => w.bool(false),
        }
        match (&self.sim, &self.outputs) {
            (Some(_), Some(o)) => {
                w.bool(true);
                write_outputs(&mut w, o);
            }
            _ => w.bool(false),
        }
        w.u32(self.report.substeps);
        w.u32(self.report.slack_count);
        w.u32(self.report.saturated_count);
        w.bools(&self.report.slack);
        w.bools(&self.report.saturated);
        w.into_bytes()
    }

    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        // every real of the robot's state is finite when saved (inputs and parameters are
        // checked when set, the simulation's state after each step)
        let mut r = Reader::finite_only(payload);
        let mut next = Self::fresh(&self.ctx);
        next.read_params(&mut r)?;
        next.rotator_in = r.f64s().map_err(state_error)?;
        next.rotator_set = r.bools().map_err(state_error)?;
        next.input_der = r.f64s().map_err(state_error)?;
        next.input_der_set = r.bools().map_err(state_error)?;
        let n = r.u32().map_err(state_error)?;
        if n > 3 {
            return Err(state_error(StateError::Invalid(format!(
                "pose history of {n} points (at most 3)"
            ))));
        }
        for _ in 0..n {
            let t = r.f64().map_err(state_error)?;
            let p = r.f64s().map_err(state_error)?;
            next.history.push(t, p);
        }
        next.targets_in = r.f64s().map_err(state_error)?;
        next.start_time = r.f64().map_err(state_error)?;
        let snap = if r.bool().map_err(state_error)? {
            let time = r.f64().map_err(state_error)?;
            let time_lo = r.f64().map_err(state_error)?;
            let state: [f64; crate::plant::STATE_LEN] = r.f64s().map_err(state_error)?;
            let next_sample = r.u64().map_err(state_error)?;
            let held = if r.bool().map_err(state_error)? {
                let a: [f64; 12] = r.f64s().map_err(state_error)?;
                let b: [f64; 12] = r.f64s().map_err(state_error)?;
                let c: [f64; 12] = r.f64s().map_err(state_error)?;
                Some([a.into(), b.into(), c.into()])
            } else {
                None
            };
            Some(SimulationSnapshot {
                time,
                time_lo,
                state: state.into(),
                next_sample,
                held,
            })
        } else {
            None
        };
        let outputs = if r.bool().map_err(state_error)? {
            Some(read_outputs(&mut r).map_err(state_error)?)
        } else {
            None
        };
        next.report.substeps = r.u32().map_err(state_error)?;
        next.report.slack_count = r.u32().map_err(state_error)?;
        next.report.saturated_count = r.u32().map_err(state_error)?;
        next.report.slack = r.bools().map_err(state_error)?;
        next.report.saturated = r.bools().map_err(state_error)?;
        r.finish().map_err(state_error)?;
        if let Some(snap) = snap {
            let mut out = outputs.ok_or_else(|| {
                state_error(StateError::Invalid("simulation without outputs".into()))
            })?;
            out.slack_count = next.report.slack_count;
            out.saturated_count = next.report.saturated_count;
            let mut sim = next.build_sim()?;
            sim.restore(
                &snap,
                &out.rotator,
                &Targets {
                    t0: snap.time,
                    sample: out.target,
                },
            )
            .map_err(ModelError::Restore)?;
            next.sim = Some(sim);
            next.outputs = Some(out);
        }
        // Keep the open step log (and its warnings) of this instance.
        next.logger = self.logger.take();
        next.pending_warnings = std::mem::take(&mut self.pending_warnings);
        // `next` replaces `self`; the old value's Drop has no logger left to finish.
        *self = next;
        Ok(())
    }

    fn on_message(&mut self, time: f64, category: Category, text: &str) {
        if let Some(l) = self.logger.as_mut() {
            if let Err(e) = l.log_message(time, level(category), category.name(), text) {
                self.logger = None;
                self.pending_warnings.push(format!(
                    "{e}; the step log is closed, the simulation goes on"
                ));
            }
        }
    }
}

impl CableRobot {
    /// The value of variable `vr`: the one dispatch over where variables live.
    fn value_of(&mut self, vr: u32) -> Result<Value, ModelError> {
        Ok(match Self::slot(vr)? {
            Slot::Param(row) => value(row.get(&self.params)),
            Slot::Setting(row) => (row.get)(&self.settings),
            Slot::Rotator(i) => Value::Real(self.rotator_in[i]),
            Slot::Target(i) => Value::Real(self.targets_in[i]),
            Slot::Out(row) => value(row.value(self.outputs()?)),
        })
    }

    /// Writes variable `vr` (already checked by the glue: settable now, in range, finite).
    fn write_value(&mut self, vr: u32, v: Value) -> Result<(), ModelError> {
        let actual = tables()
            .info
            .table
            .get(vr)
            .map_or(VarType::Real, |v| v.var_type);
        let wrong = |v: Value| ModelError::WrongType {
            name: Self::name(vr),
            wanted: v.var_type(),
            actual,
        };
        match Self::slot(vr)? {
            Slot::Param(row) => {
                let s = match v {
                    Value::Real(x) => Scalar::Real(x),
                    Value::Integer(i) => Scalar::Integer(i),
                    Value::Boolean(b) => Scalar::Boolean(b),
                    Value::String(_) => return Err(wrong(v)),
                };
                row.set(&mut self.params, s).map_err(|s| wrong(value(s)))?;
            }
            Slot::Setting(row) => (row.set)(&mut self.settings, v).map_err(wrong)?,
            Slot::Rotator(i) => {
                let Value::Real(x) = v else {
                    return Err(wrong(v));
                };
                self.rotator_in[i] = x;
                self.rotator_set[i] = true;
            }
            Slot::Target(i) => {
                let Value::Real(x) = v else {
                    return Err(wrong(v));
                };
                self.targets_in[i] = x;
            }
            Slot::Out(_) => return Err(ModelError::NotSettable(Self::name(vr))),
        }
        self.invalidate();
        Ok(())
    }

    /// Writes the parameter values in table order.
    fn write_params(&self, w: &mut Writer) {
        for slot in &tables().slots {
            let v = match slot {
                Slot::Param(row) => value(row.get(&self.params)),
                Slot::Setting(row) => (row.get)(&self.settings),
                Slot::Rotator(_) | Slot::Target(_) | Slot::Out(_) => continue,
            };
            match v {
                Value::Real(x) => w.f64(x),
                Value::Integer(i) => w.i32(i),
                Value::Boolean(b) => w.bool(b),
                Value::String(s) => w.str(&s),
            }
        }
    }

    /// Reads the parameter values written by [`Self::write_params`].
    fn read_params(&mut self, r: &mut Reader<'_>) -> Result<(), ModelError> {
        let e = state_error;
        for v in tables().info.table.variables() {
            if v.causality != Causality::Parameter {
                continue;
            }
            let value = match v.var_type {
                VarType::Real => Value::Real(r.f64().map_err(e)?),
                VarType::Integer => Value::Integer(r.i32().map_err(e)?),
                VarType::Boolean => Value::Boolean(r.bool().map_err(e)?),
                VarType::String => Value::String(r.str().map_err(e)?.to_owned()),
            };
            self.write_value(v.vr, value)?;
        }
        Ok(())
    }
}

fn write_outputs(w: &mut Writer, o: &Outputs) {
    w.f64(o.time);
    w.f64s(&o.tension);
    w.f64s(&o.tension_cmd);
    w.f64s(&o.length);
    w.f64s(&o.length_rate);
    w.bools(&o.slack);
    w.bools(&o.saturated);
    for v in [&o.x, &o.x_dot, &o.error, &o.surface] {
        w.f64s(v.as_slice());
    }
    for v in [&o.effector_ned, &o.rotator_force, &o.rotator_moment] {
        w.f64s(v.as_slice());
    }
    let r = &o.rotator;
    for v in [
        &r.position,
        &r.attitude,
        &r.velocity,
        &r.attitude_rate,
        &r.acceleration,
        &r.attitude_acc,
    ] {
        w.f64s(v.as_slice());
    }
    for v in [&o.target.x, &o.target.v, &o.target.a] {
        w.f64s(v.as_slice());
    }
}

fn read_outputs(r: &mut Reader<'_>) -> Result<Outputs, StateError> {
    let time = r.f64()?;
    let tension = r.f64s()?;
    let tension_cmd = r.f64s()?;
    let length = r.f64s()?;
    let length_rate = r.f64s()?;
    let slack = r.bools()?;
    let saturated = r.bools()?;
    let mut v12 = || -> Result<Vector12, StateError> { Ok(r.f64s::<12>()?.into()) };
    let (x, x_dot, error, surface) = (v12()?, v12()?, v12()?, v12()?);
    let mut v3 = || -> Result<Vector3<f64>, StateError> { Ok(r.f64s::<3>()?.into()) };
    let (effector_ned, rotator_force, rotator_moment) = (v3()?, v3()?, v3()?);
    let rotator = RotatorMotion {
        position: v3()?,
        attitude: v3()?,
        velocity: v3()?,
        attitude_rate: v3()?,
        acceleration: v3()?,
        attitude_acc: v3()?,
    };
    let mut v12 = || -> Result<Vector12, StateError> { Ok(r.f64s::<12>()?.into()) };
    let target = TargetSample {
        x: v12()?,
        v: v12()?,
        a: v12()?,
    };
    Ok(Outputs {
        time,
        tension,
        tension_cmd,
        length,
        length_rate,
        slack,
        saturated,
        x,
        x_dot,
        effector_ned,
        rotator_force,
        rotator_moment,
        error,
        surface,
        rotator,
        target,
        slack_count: 0,
        saturated_count: 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> InstanceContext {
        InstanceContext {
            instance_name: "t".into(),
            resource_dir: None,
            instantiated_at_ns: 0,
        }
    }

    #[test]
    fn every_variable_has_a_slot_and_units_are_known() {
        let t = tables();
        assert_eq!(t.slots.len(), t.info.table.len());
        for v in t.info.table.variables() {
            if let Some(u) = v.unit {
                assert!(super::super::variables::base_units(u).is_some(), "{u}");
            }
        }
    }

    #[test]
    fn starts_match_the_core_defaults_and_round_trip_through_state() {
        let mut m = CableRobot::instantiate(&ctx()).unwrap();
        let table = &tables().info.table;
        for v in table.variables() {
            if let (Some(Value::Real(s)), Causality::Parameter | Causality::Input) =
                (&v.start, v.causality)
            {
                assert_eq!(m.get_real(v.vr).unwrap(), *s, "{}", v.name);
            }
        }
        m.set_boolean(table.vr("log.enabled"), false).unwrap();
        let mut log = Vec::new();
        m.enter_initialization(&Experiment::default(), &mut log)
            .unwrap();
        m.exit_initialization(&mut log).unwrap();
        m.do_step(0.0, 0.01, &mut log).unwrap();
        let blob = m.save_state();
        m.do_step(0.01, 0.01, &mut log).unwrap();
        let a = m.get_real(table.vr("cable[4].tension")).unwrap();
        m.restore_state(&blob).unwrap();
        m.do_step(0.01, 0.01, &mut log).unwrap();
        assert_eq!(
            m.get_real(table.vr("cable[4].tension")).unwrap().to_bits(),
            a.to_bits()
        );
        for n in [0, 10, blob.len() - 1] {
            assert!(m.restore_state(&blob[..n]).is_err());
        }
    }
}
