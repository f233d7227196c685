//! The two-stage cable robot as an FMI model: its variable table and the mapping of variables to
//! the core's [`Params`], rotator and target inputs, and [`Outputs`].

#![allow(clippy::needless_range_loop)] // one index runs over several parallel arrays

use super::model::{
    Category, Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo,
};
use super::state::{Reader, StateError, Writer};
use super::variables::{Causality, Value, VarType, Variable, VariableTable};
use crate::control::TargetSample;
use crate::kinematics::{Vector12, CABLES};
use crate::log::{LogConfig, LogContext, StepLogger};
use crate::params::{paper_set_point, Params, Switching};
use crate::rotator::{RotatorMotion, TaylorHold};
use crate::sim::{Outputs, Simulation, SimulationSnapshot, StepError, StepReport, Targets};
use nalgebra::Vector3;
use std::path::PathBuf;
use std::sync::OnceLock;

/// The model identifier: the .fmu and .so base name.
pub const MODEL_IDENTIFIER: &str = "TwoStageCableRobot";

use crate::names::{
    BODIES, NED, POSE, POSE_ACCS as POSE_ACC, POSE_RATES as POSE_RATE, ROTATOR_ACCS as ACCS,
    ROTATOR_AXES as AXES, ROTATOR_RATES as RATES, XYZ,
};

/// How the rotator's rates and accelerations are obtained (`rotator.derivatives`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DerivativeSource {
    /// 0: the rate and acceleration inputs as given (zero when not connected).
    Inputs = 0,
    /// 1: from `fmi2SetRealInputDerivatives` on the pose inputs (orders 1 and 2).
    InputDerivatives = 1,
    /// 2: estimated from the pose inputs at the last three communication points (finite
    /// differences of the quadratic through them).
    History = 2,
    /// 3 (default): per axis, the rate/acceleration inputs when the host has set either,
    /// else input derivatives when set, else the pose history.
    Auto = 3,
}

impl DerivativeSource {
    fn from_i32(v: i32) -> Self {
        match v {
            0 => Self::Inputs,
            1 => Self::InputDerivatives,
            2 => Self::History,
            _ => Self::Auto,
        }
    }
}

/// Where a variable lives.
#[derive(Debug, Clone, Copy)]
enum Slot {
    /// A Real parameter of the core, by accessor.
    Param(fn(&mut Params, usize) -> &mut f64, usize),
    Switching,
    AutoGains,
    Derivatives,
    LogEnabled,
    LogPath,
    LogDecimation,
    LogCompression,
    LogSceneRate,
    LogEpoch,
    /// rotator input: 0..6 pose, 6..12 rates, 12..18 accelerations.
    Rotator(usize),
    /// target input: 0..12 x, 12..24 v, 24..36 a.
    Target(usize),
    Out(Out),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Out {
    Tension(usize),
    TensionCmd(usize),
    Length(usize),
    LengthRate(usize),
    Slack(usize),
    Saturated(usize),
    X(usize),
    XDot(usize),
    EffectorNed(usize),
    Force(usize),
    Moment(usize),
    ErrorNorm,
    SurfaceNorm,
    SlackCount,
    SaturatedCount,
}

struct Tables {
    info: ModelInfo,
    slots: Vec<Slot>,
}

fn p_real(name: String, unit: &'static str, value: f64, desc: String) -> Variable {
    let v = Variable::real(name, Causality::Parameter)
        .start(Value::Real(value))
        .describe(desc);
    if unit.is_empty() {
        v
    } else {
        v.unit(unit)
    }
}

fn build() -> Tables {
    let d = Params::default();
    let mut t = VariableTable::new();
    let mut slots = Vec::new();
    let mut add = |t: &mut VariableTable, v: Variable, s: Slot| {
        t.add(v);
        slots.push(s);
    };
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
    // Outputs.
    let out = |name: String, ty: VarType, unit: &'static str, desc: String| {
        let v = match ty {
            VarType::Real => Variable::real(name, Causality::Output),
            VarType::Integer => Variable::integer(name, Causality::Output),
            _ => Variable::boolean(name, Causality::Output),
        }
        .describe(desc);
        if unit.is_empty() {
            v
        } else {
            v.unit(unit)
        }
    };
    for i in 0..CABLES {
        let c = i + 1;
        add(&mut t, out(format!("cable[{c}].tension"), VarType::Real, "N", format!("Tension of cable {c} applied by the plant, clipped to [cable.tension_min, cable.tension_max]")), Slot::Out(Out::Tension(i)));
        add(
            &mut t,
            out(
                format!("cable[{c}].tension_cmd"),
                VarType::Real,
                "N",
                format!("Tension of cable {c} commanded by the sliding-mode controller"),
            ),
            Slot::Out(Out::TensionCmd(i)),
        );
        add(
            &mut t,
            out(
                format!("cable[{c}].length"),
                VarType::Real,
                "m",
                format!("Length of cable {c} (over the pulley for cables 7-12)"),
            ),
            Slot::Out(Out::Length(i)),
        );
        add(
            &mut t,
            out(
                format!("cable[{c}].length_rate"),
                VarType::Real,
                "m/s",
                format!("Pay-out rate of cable {c}"),
            ),
            Slot::Out(Out::LengthRate(i)),
        );
        add(
            &mut t,
            out(
                format!("cable[{c}].slack"),
                VarType::Boolean,
                "",
                format!(
                    "Cable {c}: commanded tension below cable.tension_min during the last step"
                ),
            ),
            Slot::Out(Out::Slack(i)),
        );
        add(
            &mut t,
            out(
                format!("cable[{c}].saturated"),
                VarType::Boolean,
                "",
                format!(
                    "Cable {c}: commanded tension above cable.tension_max during the last step"
                ),
            ),
            Slot::Out(Out::Saturated(i)),
        );
    }
    for (b, body) in BODIES.iter().enumerate() {
        for i in 0..6 {
            let unit = if i < 3 { "m" } else { "rad" };
            add(
                &mut t,
                out(
                    format!("{body}.{}", POSE[i]),
                    VarType::Real,
                    unit,
                    format!("{body} {} relative to the rotator, in A", POSE[i]),
                ),
                Slot::Out(Out::X(6 * b + i)),
            );
        }
        for i in 0..6 {
            let unit = if i < 3 { "m/s" } else { "rad/s" };
            add(
                &mut t,
                out(
                    format!("{body}.{}", POSE_RATE[i]),
                    VarType::Real,
                    unit,
                    format!("Rate of {body}.{} relative to the rotator, in A", POSE[i]),
                ),
                Slot::Out(Out::XDot(6 * b + i)),
            );
        }
    }
    for i in 0..3 {
        add(
            &mut t,
            out(
                format!("effector.{}", NED[i]),
                VarType::Real,
                "m",
                format!(
                    "End-effector origin O_C, {} coordinate in the inertial frame N",
                    NED[i]
                ),
            ),
            Slot::Out(Out::EffectorNed(i)),
        );
    }
    for i in 0..3 {
        add(
            &mut t,
            out(
                format!("rotator.force.{}", NED[i]),
                VarType::Real,
                "N",
                format!(
                    "Cables' force on the rotator (ship), {} component in N",
                    NED[i]
                ),
            ),
            Slot::Out(Out::Force(i)),
        );
    }
    for i in 0..3 {
        add(
            &mut t,
            out(
                format!("rotator.moment.{}", NED[i]),
                VarType::Real,
                "N.m",
                format!(
                    "Cables' moment on the rotator about O_A, {} component in N",
                    NED[i]
                ),
            ),
            Slot::Out(Out::Moment(i)),
        );
    }
    add(
        &mut t,
        out(
            "control.error_norm".into(),
            VarType::Real,
            "",
            "Norm of the tracking error x - x_d (m and rad mixed)".into(),
        ),
        Slot::Out(Out::ErrorNorm),
    );
    add(
        &mut t,
        out(
            "control.surface_norm".into(),
            VarType::Real,
            "",
            "Norm of the sliding surface s (Eq. 27)".into(),
        ),
        Slot::Out(Out::SurfaceNorm),
    );
    add(&mut t, out("control.slack_count".into(), VarType::Integer, "", "Controller evaluations in the last step whose command was below cable.tension_min, summed over cables".into()), Slot::Out(Out::SlackCount));
    add(&mut t, out("control.saturated_count".into(), VarType::Integer, "", "Controller evaluations in the last step whose command was above cable.tension_max, summed over cables".into()), Slot::Out(Out::SaturatedCount));

    // Parameters.
    add(
        &mut t,
        p_real(
            "spreader.mass".into(),
            "kg",
            d.spreader.mass,
            "Mass of the upper spreader B (Table I)".into(),
        ),
        Slot::Param(|p, _| &mut p.spreader.mass, 0),
    );
    add(
        &mut t,
        p_real(
            "effector.mass".into(),
            "kg",
            d.effector.mass,
            "Mass of the end-effector C with its load (Table I)".into(),
        ),
        Slot::Param(|p, _| &mut p.effector.mass, 0),
    );
    for i in 0..3 {
        add(
            &mut t,
            p_real(
                format!("spreader.inertia[{}]", i + 1),
                "kg.m2",
                d.spreader.inertia[i],
                format!(
                    "Principal moment of inertia {} of B about its body axes",
                    i + 1
                ),
            ),
            Slot::Param(|p, i| &mut p.spreader.inertia[i], i),
        );
    }
    for i in 0..3 {
        add(
            &mut t,
            p_real(
                format!("effector.inertia[{}]", i + 1),
                "kg.m2",
                d.effector.inertia[i],
                format!(
                    "Principal moment of inertia {} of C about its body axes",
                    i + 1
                ),
            ),
            Slot::Param(|p, i| &mut p.effector.inertia[i], i),
        );
    }
    for i in 0..12 {
        for k in 0..3 {
            add(
                &mut t,
                p_real(
                    format!("anchor.rotator[{}].{}", i + 1, XYZ[k]),
                    "m",
                    d.geometry.rotator[i][k],
                    format!(
                        "Rotator attachment point A_{} of cable {}, {} in A (Table I)",
                        i + 1,
                        i + 1,
                        XYZ[k]
                    ),
                ),
                Slot::Param(|p, j| &mut p.geometry.rotator[j / 3][j % 3], 3 * i + k),
            );
        }
    }
    for i in 0..12 {
        for k in 0..3 {
            add(
                &mut t,
                p_real(
                    format!("anchor.spreader[{}].{}", i + 1, XYZ[k]),
                    "m",
                    d.geometry.spreader[i][k],
                    format!(
                        "Spreader attachment point B_{} of cable {}, {} in B (Table I)",
                        i + 1,
                        i + 1,
                        XYZ[k]
                    ),
                ),
                Slot::Param(|p, j| &mut p.geometry.spreader[j / 3][j % 3], 3 * i + k),
            );
        }
    }
    for i in 0..6 {
        for k in 0..3 {
            add(
                &mut t,
                p_real(
                    format!("anchor.effector[{}].{}", i + 1, XYZ[k]),
                    "m",
                    d.geometry.effector[i][k],
                    format!(
                        "End-effector pulley point C_{} (cable {} runs over it), {} in C (Table I)",
                        i + 1,
                        i + 7,
                        XYZ[k]
                    ),
                ),
                Slot::Param(|p, j| &mut p.geometry.effector[j / 3][j % 3], 3 * i + k),
            );
        }
    }
    for i in 0..12 {
        add(
            &mut t,
            p_real(
                format!("control.lambda[{}]", i + 1),
                "1/s",
                d.control.lambda[i],
                format!("Sliding surface slope Lambda_{} (Eq. 27)", i + 1),
            ),
            Slot::Param(|p, i| &mut p.control.lambda[i], i),
        );
    }
    for i in 0..12 {
        add(
            &mut t,
            p_real(
                format!("control.eta[{}]", i + 1),
                "",
                d.control.eta[i],
                format!(
                    "Reaching margin eta_{} (Eq. 31; m/s2 for positions, rad/s2 for angles)",
                    i + 1
                ),
            ),
            Slot::Param(|p, i| &mut p.control.eta[i], i),
        );
    }
    for i in 0..12 {
        add(
            &mut t,
            p_real(
                format!("control.k[{}]", i + 1),
                "",
                d.control.k[i],
                format!(
                    "Switching gain k_{} used when control.auto_gains is false (m/s2 or rad/s2)",
                    i + 1
                ),
            ),
            Slot::Param(|p, i| &mut p.control.k[i], i),
        );
    }
    add(&mut t, Variable::boolean("control.auto_gains", Causality::Parameter).start(Value::Boolean(d.control.auto_gains)).describe("Derive the gains k_i from the sea bound (Eq. 31, 35) when true; use control.k otherwise"), Slot::AutoGains);
    add(
        &mut t,
        p_real(
            "control.phi".into(),
            "",
            d.control.phi,
            "Boundary layer thickness Phi of sat(s/Phi) (Eq. 32; the paper gives none)".into(),
        ),
        Slot::Param(|p, _| &mut p.control.phi, 0),
    );
    add(&mut t, Variable::integer("control.switching", Causality::Parameter).start(Value::Integer(0)).range(Some(0.0), Some(1.0)).describe("Switching function: 0 = sat(s/Phi) boundary layer (Eq. 32), 1 = sgn(s) (Eq. 30, chatters)"), Slot::Switching);
    add(
        &mut t,
        p_real(
            "control.period".into(),
            "s",
            d.control.period,
            "Controller sample period; 0 = continuous (evaluated at every integrator stage)".into(),
        ),
        Slot::Param(|p, _| &mut p.control.period, 0),
    );
    for i in 0..6 {
        let unit = if i < 3 { "m" } else { "rad" };
        add(&mut t, p_real(format!("sea.amplitude.{}", AXES[i]), unit, d.control.sea.amplitude[i], format!("Design sea motion: amplitude of the rotator's {} motion behind the disturbance bound (Eq. 35)", AXES[i])), Slot::Param(|p, i| &mut p.control.sea.amplitude[i], i));
    }
    for i in 0..6 {
        add(
            &mut t,
            p_real(
                format!("sea.frequency.{}", AXES[i]),
                "rad/s",
                d.control.sea.frequency[i],
                format!(
                    "Design sea motion: angular frequency of the rotator's {} motion (Eq. 35)",
                    AXES[i]
                ),
            ),
            Slot::Param(|p, i| &mut p.control.sea.frequency[i], i),
        );
    }
    add(
        &mut t,
        p_real(
            "cable.tension_min".into(),
            "N",
            d.cable.tension_min,
            "Lowest tension a cable holds; commands below it are clipped and flagged slack".into(),
        ),
        Slot::Param(|p, _| &mut p.cable.tension_min, 0),
    );
    add(
        &mut t,
        p_real(
            "cable.tension_max".into(),
            "N",
            d.cable.tension_max,
            "Highest tension a winch applies; commands above it are clipped and flagged saturated"
                .into(),
        ),
        Slot::Param(|p, _| &mut p.cable.tension_max, 0),
    );
    add(&mut t, p_real("solver.step".into(), "s", d.solver.step, "Largest internal RK4 step; each communication step is split into equal sub-steps no longer than this".into()), Slot::Param(|p, _| &mut p.solver.step, 0));
    add(
        &mut t,
        p_real(
            "solver.max_condition".into(),
            "",
            d.solver.max_condition,
            "Largest accepted condition number of the structure matrix J at the initial state"
                .into(),
        ),
        Slot::Param(|p, _| &mut p.solver.max_condition, 0),
    );
    add(
        &mut t,
        p_real(
            "gravity".into(),
            "m/s2",
            d.gravity,
            "Gravitational acceleration, +down in N".into(),
        ),
        Slot::Param(|p, _| &mut p.gravity, 0),
    );
    for (b, body) in BODIES.iter().enumerate() {
        for i in 0..6 {
            let unit = if i < 3 { "m" } else { "rad" };
            add(
                &mut t,
                p_real(
                    format!("initial.{body}.{}", POSE[i]),
                    unit,
                    d.initial[6 * b + i],
                    format!(
                        "Initial {body} {} relative to the rotator, in A (at rest relative to A)",
                        POSE[i]
                    ),
                ),
                Slot::Param(|p, j| &mut p.initial[j], 6 * b + i),
            );
        }
    }
    add(&mut t, Variable::integer("rotator.derivatives", Causality::Parameter).start(Value::Integer(DerivativeSource::Auto as i32)).range(Some(0.0), Some(3.0)).describe("Source of the rotator's rates and accelerations: 0 = the rate/acceleration inputs as given; 1 = fmi2SetRealInputDerivatives on the pose inputs; 2 = finite differences of the pose history; 3 = auto, per axis: inputs if the host set any rate/acceleration input of that axis, else input derivatives if set, else the pose history"), Slot::Derivatives);
    add(
        &mut t,
        Variable::boolean("log.enabled", Causality::Parameter)
            .start(Value::Boolean(true))
            .describe("Write the MCAP step log"),
        Slot::LogEnabled,
    );
    add(
        &mut t,
        Variable::string("log.path", Causality::Parameter)
            .start(Value::String(String::new()))
            .describe("Step log file; empty = <instanceName>.mcap in the working directory"),
        Slot::LogPath,
    );
    add(
        &mut t,
        Variable::integer("log.decimation", Causality::Parameter)
            .start(Value::Integer(1))
            .range(Some(1.0), None)
            .describe("Log every Nth communication step"),
        Slot::LogDecimation,
    );
    add(
        &mut t,
        Variable::integer("log.compression", Causality::Parameter)
            .start(Value::Integer(0))
            .range(Some(0.0), Some(1.0))
            .describe("Chunk compression of the step log: 0 = none (cheapest to write, about 1.1 kB per logged step), 1 = LZ4 (about a third smaller, about three times the logger's cost)"),
        Slot::LogCompression,
    );
    add(
        &mut t,
        Variable::real("log.scene_rate", Causality::Parameter)
            .start(Value::Real(30.0))
            .unit("Hz")
            .range(Some(0.0), None)
            .describe("Rate of the /scene topic (3D view) in the step log"),
        Slot::LogSceneRate,
    );
    add(&mut t, Variable::real("log.epoch", Causality::Parameter).start(Value::Real(0.0)).unit("s").range(Some(0.0), None).describe("Unix time (s) that simulation time 0 maps to in the log; 0 = the wall-clock time at instantiation"), Slot::LogEpoch);
    let info = ModelInfo::new(
        MODEL_IDENTIFIER,
        "NIST two-stage cable robot (spreader B and end-effector C hung by 12 cables from a rotator on a moving ship) with the paper's sliding-mode controller",
        t,
        (0.0, 20.0, 0.001),
        true,
    );
    Tables { info, slots }
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(build)
}

/// Log settings as set through the `log.*` parameters.
#[derive(Debug, Clone, PartialEq)]
struct LogSettings {
    enabled: bool,
    path: String,
    decimation: i32,
    compression: i32,
    scene_rate: f64,
    epoch: f64,
}

/// One instance of the cable robot model.
#[derive(Debug)]
pub struct CableRobot {
    ctx: InstanceContext,
    params: Params,
    switching: i32,
    derivatives: i32,
    log: LogSettings,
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
            switching: 0,
            derivatives: DerivativeSource::Auto as i32,
            log: LogSettings {
                enabled: true,
                path: String::new(),
                decimation: 1,
                compression: 0,
                scene_rate: 30.0,
                epoch: 0.0,
            },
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
            .ok_or_else(|| ModelError::error(format!("unknown value reference {vr}")))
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
        let mode = DerivativeSource::from_i32(self.derivatives);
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
                _ => (est_v[j], est_a[j]),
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
        let mut p = self.params;
        p.control.switching = if self.switching == 1 {
            Switching::Sign
        } else {
            Switching::Saturation
        };
        let (rot, _) = self.rotator_at(self.start_time);
        Simulation::new(p, self.start_time, &rot, &self.targets_at(self.start_time))
            .map_err(|e| ModelError::error(format!("parameters refused: {e}")))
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
        let path = if self.log.path.is_empty() {
            PathBuf::from(format!("{}.mcap", self.ctx.instance_name))
        } else {
            PathBuf::from(&self.log.path)
        };
        let epoch_ns = if self.log.epoch == 0.0 {
            self.ctx.instantiated_at_ns
        } else {
            (self.log.epoch * 1e9) as u64
        };
        LogConfig {
            enabled: self.log.enabled,
            path,
            decimation: self.log.decimation.max(1) as u32,
            scene_rate: self.log.scene_rate,
            epoch_ns,
            compression: if self.log.compression == 1 {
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

/// The pose inputs at the last (up to) three communication points, times increasing.
#[derive(Debug, Clone, Copy, Default)]
struct History {
    pts: [(f64, [f64; 6]); 3],
    len: usize,
}

impl History {
    fn points(&self) -> &[(f64, [f64; 6])] {
        &self.pts[..self.len]
    }

    /// Adds the pose at `t`, dropping points at or after `t` (a restart or a repeated point).
    fn push(&mut self, t: f64, pose: [f64; 6]) {
        while self.len > 0 {
            let tl = self.pts[self.len - 1].0;
            if tl < t && (t - tl) > 1e-12 * t.abs().max(1.0) {
                break;
            }
            self.len -= 1;
        }
        if self.len == 3 {
            self.pts.rotate_left(1);
            self.len = 2;
        }
        self.pts[self.len] = (t, pose);
        self.len += 1;
    }
}

/// Rates and accelerations at the newest point of `h` (up to 3 points, times increasing) from
/// the quadratic through them.
fn estimate(h: &[(f64, [f64; 6])]) -> ([f64; 6], [f64; 6]) {
    let mut v = [0.0; 6];
    let mut a = [0.0; 6];
    match h.len() {
        2 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            for j in 0..6 {
                v[j] = (p1[j] - p0[j]) / (t1 - t0);
            }
        }
        3 => {
            let (t0, p0) = h[0];
            let (t1, p1) = h[1];
            let (t2, p2) = h[2];
            for j in 0..6 {
                let d01 = (p1[j] - p0[j]) / (t1 - t0);
                let d12 = (p2[j] - p1[j]) / (t2 - t1);
                let d012 = (d12 - d01) / (t2 - t0);
                a[j] = 2.0 * d012;
                v[j] = d12 + d012 * (t2 - t1);
            }
        }
        _ => {}
    }
    (v, a)
}

/// How many slack or saturation transitions are reported through the FMI logger.
const CLIP_WARNINGS: u32 = 50;

fn step_error(e: StepError) -> ModelError {
    match e {
        StepError::Geometry { .. } => ModelError::Discard(e.to_string()),
        other => ModelError::Error(other.to_string()),
    }
}

fn state_error(e: StateError) -> ModelError {
    ModelError::Error(e.to_string())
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

    fn get_real(&mut self, vr: u32) -> Result<f64, ModelError> {
        Ok(match Self::slot(vr)? {
            Slot::Param(f, i) => {
                let mut p = self.params;
                *f(&mut p, i)
            }
            Slot::LogSceneRate => self.log.scene_rate,
            Slot::LogEpoch => self.log.epoch,
            Slot::Rotator(i) => self.rotator_in[i],
            Slot::Target(i) => self.targets_in[i],
            Slot::Out(o) => {
                let out = self.outputs()?;
                match o {
                    Out::Tension(i) => out.tension[i],
                    Out::TensionCmd(i) => out.tension_cmd[i],
                    Out::Length(i) => out.length[i],
                    Out::LengthRate(i) => out.length_rate[i],
                    Out::X(i) => out.x[i],
                    Out::XDot(i) => out.x_dot[i],
                    Out::EffectorNed(i) => out.effector_ned[i],
                    Out::Force(i) => out.rotator_force[i],
                    Out::Moment(i) => out.rotator_moment[i],
                    Out::ErrorNorm => out.error_norm(),
                    Out::SurfaceNorm => out.surface_norm(),
                    _ => {
                        return Err(ModelError::error(format!(
                            "{} is not a Real",
                            Self::name(vr)
                        )))
                    }
                }
            }
            _ => {
                return Err(ModelError::error(format!(
                    "{} is not a Real",
                    Self::name(vr)
                )))
            }
        })
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, ModelError> {
        Ok(match Self::slot(vr)? {
            Slot::Switching => self.switching,
            Slot::Derivatives => self.derivatives,
            Slot::LogDecimation => self.log.decimation,
            Slot::LogCompression => self.log.compression,
            Slot::Out(Out::SlackCount) => {
                self.outputs()?;
                self.report.slack_count.min(i32::MAX as u32) as i32
            }
            Slot::Out(Out::SaturatedCount) => {
                self.outputs()?;
                self.report.saturated_count.min(i32::MAX as u32) as i32
            }
            _ => {
                return Err(ModelError::error(format!(
                    "{} is not an Integer",
                    Self::name(vr)
                )))
            }
        })
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, ModelError> {
        Ok(match Self::slot(vr)? {
            Slot::AutoGains => self.params.control.auto_gains,
            Slot::LogEnabled => self.log.enabled,
            Slot::Out(Out::Slack(i)) => self.outputs()?.slack[i],
            Slot::Out(Out::Saturated(i)) => self.outputs()?.saturated[i],
            _ => {
                return Err(ModelError::error(format!(
                    "{} is not a Boolean",
                    Self::name(vr)
                )))
            }
        })
    }

    fn get_string(&mut self, vr: u32) -> Result<String, ModelError> {
        match Self::slot(vr)? {
            Slot::LogPath => Ok(self.log.path.clone()),
            _ => Err(ModelError::error(format!(
                "{} is not a String",
                Self::name(vr)
            ))),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        match Self::slot(vr)? {
            Slot::Param(f, i) => {
                *f(&mut self.params, i) = value;
                self.invalidate();
            }
            Slot::LogSceneRate => self.log.scene_rate = value,
            Slot::LogEpoch => self.log.epoch = value,
            Slot::Rotator(i) => {
                self.rotator_in[i] = value;
                self.rotator_set[i] = true;
                self.invalidate();
            }
            Slot::Target(i) => {
                self.targets_in[i] = value;
                self.invalidate();
            }
            _ => {
                return Err(ModelError::error(format!(
                    "{} cannot be set",
                    Self::name(vr)
                )))
            }
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        match Self::slot(vr)? {
            Slot::Switching => self.switching = value,
            Slot::Derivatives => self.derivatives = value,
            Slot::LogDecimation => self.log.decimation = value,
            Slot::LogCompression => self.log.compression = value,
            _ => {
                return Err(ModelError::error(format!(
                    "{} cannot be set",
                    Self::name(vr)
                )))
            }
        }
        self.invalidate();
        Ok(())
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        match Self::slot(vr)? {
            Slot::AutoGains => self.params.control.auto_gains = value,
            Slot::LogEnabled => self.log.enabled = value,
            _ => {
                return Err(ModelError::error(format!(
                    "{} cannot be set",
                    Self::name(vr)
                )))
            }
        }
        self.invalidate();
        Ok(())
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError> {
        match Self::slot(vr)? {
            Slot::LogPath => self.log.path = value.to_owned(),
            _ => {
                return Err(ModelError::error(format!(
                    "{} cannot be set",
                    Self::name(vr)
                )))
            }
        }
        Ok(())
    }

    fn set_input_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        match (Self::slot(vr)?, order) {
            (Slot::Rotator(i), 1 | 2) if i < 6 => {
                self.input_der[i + 6 * (order as usize - 1)] = value;
                self.input_der_set[i] = true;
                self.invalidate();
                Ok(())
            }
            (Slot::Rotator(i), _) if i < 6 => Err(ModelError::error(format!(
                "derivative order {order} of {} is not supported (orders 1 and 2 are)",
                Self::name(vr)
            ))),
            _ => Err(ModelError::error(format!(
                "input derivatives are accepted only for the rotator pose inputs, not {}",
                Self::name(vr)
            ))),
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
        if self.log.enabled && self.logger.is_none() {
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
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("fmi2DoStep before initialization"))?;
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
            let out = outputs.ok_or_else(|| {
                state_error(StateError::Invalid("simulation without outputs".into()))
            })?;
            let mut sim = next.build_sim()?;
            sim.restore(
                &snap,
                &out.rotator,
                &Targets {
                    t0: snap.time,
                    sample: out.target,
                },
            )
            .map_err(|e| ModelError::error(format!("serialized FMU state refused: {e}")))?;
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
            if let Err(e) = l.log_message(time, category.level(), category.name(), text) {
                self.logger = None;
                self.pending_warnings.push(format!(
                    "{e}; the step log is closed, the simulation goes on"
                ));
            }
        }
    }
}

impl CableRobot {
    /// Writes the parameter values in table order.
    fn write_params(&self, w: &mut Writer) {
        let m = self;
        for (v, s) in tables().info.table.variables().iter().zip(&tables().slots) {
            if v.causality != Causality::Parameter {
                continue;
            }
            match *s {
                Slot::Param(f, i) => {
                    let mut p = m.params;
                    w.f64(*f(&mut p, i));
                }
                Slot::Switching => w.i32(m.switching),
                Slot::AutoGains => w.bool(m.params.control.auto_gains),
                Slot::Derivatives => w.i32(m.derivatives),
                Slot::LogEnabled => w.bool(m.log.enabled),
                Slot::LogPath => w.str(&m.log.path),
                Slot::LogDecimation => w.i32(m.log.decimation),
                Slot::LogCompression => w.i32(m.log.compression),
                Slot::LogSceneRate => w.f64(m.log.scene_rate),
                Slot::LogEpoch => w.f64(m.log.epoch),
                _ => {}
            }
        }
    }
}

impl CableRobot {
    /// Reads the parameter values written by [`Self::write_params`].
    fn read_params(&mut self, r: &mut Reader<'_>) -> Result<(), ModelError> {
        let e = state_error;
        for (v, s) in tables().info.table.variables().iter().zip(&tables().slots) {
            if v.causality != Causality::Parameter {
                continue;
            }
            match *s {
                Slot::Param(f, i) => *f(&mut self.params, i) = r.f64().map_err(e)?,
                Slot::Switching => self.switching = r.i32().map_err(e)?,
                Slot::AutoGains => self.params.control.auto_gains = r.bool().map_err(e)?,
                Slot::Derivatives => self.derivatives = r.i32().map_err(e)?,
                Slot::LogEnabled => self.log.enabled = r.bool().map_err(e)?,
                Slot::LogPath => self.log.path = r.str().map_err(e)?.to_owned(),
                Slot::LogDecimation => self.log.decimation = r.i32().map_err(e)?,
                Slot::LogCompression => self.log.compression = r.i32().map_err(e)?,
                Slot::LogSceneRate => self.log.scene_rate = r.f64().map_err(e)?,
                Slot::LogEpoch => self.log.epoch = r.f64().map_err(e)?,
                _ => {}
            }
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

    #[test]
    fn history_estimate_is_exact_for_a_quadratic() {
        let p = |t: f64| [0.0, 0.0, 1.0 + 2.0 * t + 1.5 * t * t, 0.0, 0.0, 0.0];
        let h = [(0.0, p(0.0)), (0.1, p(0.1)), (0.25, p(0.25))];
        let (v, a) = estimate(&h);
        assert!((v[2] - (2.0 + 3.0 * 0.25)).abs() < 1e-12);
        assert!((a[2] - 3.0).abs() < 1e-12);
    }
}
