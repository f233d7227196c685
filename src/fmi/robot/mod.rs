//! The two-stage cable robot as an FMI model: the glue between its variables (`table`) and
//! the core's [`Params`], rotator and target inputs, [`Simulation`] and [`Outputs`]; its FMU
//! state (`codec` for the outputs); and the step log's wiring.

#![allow(clippy::needless_range_loop)] // one index runs over several parallel arrays

use super::model::{
    Category, Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo,
};
use super::state::{Reader, StateError, Writer};
use super::variables::{Causality, Value, VarType};
use crate::control::{Command, ControllerState, TargetSample, EFFECTOR_RESIDUAL_WARNING};
use crate::log::{safe_file_stem, LogConfig, LogContext, LogLevel, StepLogger};
use crate::params::{paper_set_point, AllocationMethod, Params};
use crate::plant::kinematics::Vector12;
use crate::rotator::estimator::{estimate_window, DerivativeSource, History, HISTORY_CAPACITY};
use crate::rotator::{RotatorMotion, TaylorHold};
use crate::sim::{Outputs, Simulation, SimulationSnapshot, StepError, StepReport, Targets};
use crate::table::Scalar;
use nalgebra::Vector3;
use std::path::PathBuf;

mod codec;
mod table;

use codec::{read_outputs, write_outputs};
use table::{tables, value, Settings, Slot};

pub use table::MODEL_IDENTIFIER;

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
    /// The last step began an episode where the end-effector's wrench was not met.
    allocation_warned: bool,
    /// No rotator input was set before initialization ended: the first step whose rotator
    /// inputs leave their start values (zero) rebinds the initial state to the rotator motion
    /// it is given (one-way coupling in hosts that pass outputs to inputs only from the first
    /// step on).
    bind_at_first_step: bool,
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
            settings: Settings::default(),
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
            allocation_warned: false,
            bind_at_first_step: false,
        }
    }

    fn slot(vr: u32) -> Result<Slot, ModelError> {
        tables().slot(vr).copied()
    }

    fn name(vr: u32) -> String {
        tables().name(vr)
    }

    /// The rotator's motion at communication point `t` from the inputs, per `rotator.derivatives`,
    /// and the pose history including this point.
    fn rotator_at(&self, t: f64) -> (RotatorMotion, History) {
        let mut history = self.history;
        Self::advance(&mut history, &self.rotator_in, self.settings.window, t);
        (self.rotator_motion(&history), history)
    }

    /// Adds the pose inputs at `t` to `history` and drops the points older than the window.
    fn advance(history: &mut History, rotator_in: &[f64], window: f64, t: f64) {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&rotator_in[..6]);
        history.push(t, pose);
        history.keep_since(t - window * (1.0 + 1e-9));
    }

    /// The rotator's motion at the newest point of `history`: the pose inputs, their rates and
    /// accelerations per `rotator.derivatives`.
    fn rotator_motion(&self, history: &History) -> RotatorMotion {
        let mut pose = [0.0; 6];
        pose.copy_from_slice(&self.rotator_in[..6]);
        let mode = DerivativeSource::from_i32(self.settings.derivatives);
        let source = |j: usize| match mode {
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
        // the estimate from the history only when an axis takes it
        let (est_v, est_a) = if (0..6).any(|j| source(j) == DerivativeSource::History) {
            estimate_window(history.points(), self.settings.window)
        } else {
            ([0.0; 6], [0.0; 6])
        };
        let mut rate = [0.0; 6];
        let mut acc = [0.0; 6];
        for j in 0..6 {
            (rate[j], acc[j]) = match source(j) {
                DerivativeSource::Inputs => (self.rotator_in[6 + j], self.rotator_in[12 + j]),
                DerivativeSource::InputDerivatives => (self.input_der[j], self.input_der[6 + j]),
                DerivativeSource::History | DerivativeSource::Auto => (est_v[j], est_a[j]),
            };
        }
        let v3 = |a: &[f64; 6], o: usize| Vector3::new(a[o], a[o + 1], a[o + 2]);
        RotatorMotion {
            position: v3(&pose, 0),
            attitude: v3(&pose, 3),
            velocity: v3(&rate, 0),
            attitude_rate: v3(&rate, 3),
            acceleration: v3(&acc, 0),
            attitude_acc: v3(&acc, 3),
        }
    }

    /// Starts the simulation again at `t`, B and C at rest relative to the rotator motion
    /// given for this first step (their `initial.*` poses in A), and says so.
    fn bind_to_first_step(&mut self, t: f64, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        self.history = History::default();
        self.start_time = t;
        let sim = self.build_sim()?;
        let (rot, history) = self.rotator_at(t);
        self.history = history;
        self.outputs = Some(*sim.outputs());
        self.sim = Some(sim);
        let p = &rot.position;
        let a = &rot.attitude;
        log.message(
            Category::Events,
            &format!(
                "no rotator input was set in initialization mode: the initial state binds to the \
                 rotator motion of the first step at t = {t} s (rotator.north|east|down = \
                 {:.6}|{:.6}|{:.6} m, roll|pitch|yaw = {:.6}|{:.6}|{:.6} rad), B and C at rest \
                 relative to A at their initial.* poses",
                p.x, p.y, p.z, a.x, a.y, a.z
            ),
        );
        Ok(())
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

    /// The log settings; the file: `log.path` as given, or `<instanceName>.mcap` (the name made
    /// one safe file-name component, [`crate::log::safe_file_stem`]) in the working directory,
    /// or in `log.path` when that is a directory (an existing one, or a path ending in `/`).
    fn log_config(&self) -> LogConfig {
        let file = || PathBuf::from(format!("{}.mcap", safe_file_stem(&self.ctx.instance_name)));
        let p = &self.settings.path;
        let path = if p.is_empty() {
            file()
        } else if p.ends_with('/') || p.ends_with('\\') || std::path::Path::new(p).is_dir() {
            PathBuf::from(p).join(file())
        } else {
            PathBuf::from(p)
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
    fn warn_clipping(&mut self, report: &StepReport, log: &mut dyn MessageSink) {
        if self.clip_warnings > CLIP_WARNINGS || !report.clipped() {
            return;
        }
        let o = self.outputs.as_ref().expect("set by the step");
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

    /// A logStatusWarning at each step where an episode begins in which the end-effector's
    /// rows of the wrench cannot be met (its force residual above
    /// [`EFFECTOR_RESIDUAL_WARNING`] at an evaluation of the step) with the feasible
    /// allocation: the time, the cables held at their bounds and the residual; that step
    /// returns fmi2Warning. One per episode, not per step.
    fn warn_allocation(&mut self, report: &StepReport, log: &mut dyn MessageSink) {
        let unmet = |r: &StepReport| r.effector_residual.0 > EFFECTOR_RESIDUAL_WARNING;
        // with the exact allocation the slack and saturation warnings say it
        let feasible = self.params.control.allocation == AllocationMethod::Feasible;
        self.allocation_warned = feasible && unmet(report) && !unmet(&self.report);
        if !self.allocation_warned {
            return;
        }
        let o = self.outputs.as_ref().expect("set by the step");
        let cables = |mask: u16| -> String {
            let v: Vec<String> = (0..12)
                .filter(|i| mask & (1 << i) != 0)
                .map(|i| (i + 1).to_string())
                .collect();
            if v.is_empty() {
                "none".into()
            } else {
                v.join(", ")
            }
        };
        let (p, c) = (&self.params.cable, &self.params.control);
        log.message(
            Category::Warning,
            &format!(
                "t = {:.6} s: the end-effector's wrench cannot be met within the tension bounds: \
                 residual {:.1} N, {:.1} N m (control.residual_effector_force, _moment); cables \
                 at cable.tension_min + control.allocation_margin = {} N: {}; at \
                 cable.tension_max - control.allocation_margin = {} N: {}",
                o.time,
                report.effector_residual.0,
                report.effector_residual.1,
                p.tension_min + c.allocation_margin,
                cables(report.at_lower),
                p.tension_max - c.allocation_margin,
                cables(report.at_upper),
            ),
        );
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
        Category::Warning | Category::Discard => LogLevel::Warning,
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

    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), ModelError> {
        let slots = &tables().slots;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match slots.get(vr as usize) {
                Some(Slot::Out(row)) => {
                    if self.outputs.is_none() {
                        self.outputs()?;
                    }
                    match row.value(self.outputs.as_ref().expect("computed above")) {
                        Scalar::Real(x) => x,
                        _ => self.get_real(vr)?,
                    }
                }
                _ => self.get_real(vr)?,
            };
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        // the inputs a host sets at every step, straight into their arrays (what
        // `write_value` does with a Real for these slots)
        match tables().slots.get(vr as usize) {
            Some(&Slot::Rotator(i)) => {
                self.rotator_in[i] = value;
                self.rotator_set[i] = true;
            }
            Some(&Slot::Target(i)) => self.targets_in[i] = value,
            _ => return self.write_value(vr, Value::Real(value)),
        }
        self.invalidate();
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
        // the host's tolerance replaces the default; a solver.tolerance set as a parameter wins
        if let Some(tol) = experiment.tolerance {
            if self.params.solver.tolerance == crate::params::DEFAULT_TOLERANCE {
                self.params.solver.tolerance = tol;
            }
        }
        self.outputs = None;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        let sim = self.build_sim()?;
        let (_, history) = self.rotator_at(self.start_time);
        self.history = history;
        self.bind_at_first_step = !self.rotator_set.iter().any(|s| *s);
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
            match StepLogger::open_new(&cfg, &ctx) {
                Ok(l) => {
                    let used = l.path().to_path_buf();
                    self.logger = Some(l);
                    // `log.path` reads back the file actually used, as an absolute path.
                    let shown = std::path::absolute(&used).unwrap_or_else(|_| used.clone());
                    self.settings.path = shown.to_string_lossy().into_owned();
                    if used == cfg.path {
                        log.message(
                            Category::Events,
                            &format!("step log opened: {}", used.display()),
                        );
                    } else {
                        log.message(
                            Category::Warning,
                            &format!(
                                "step log opened: {} ({} exists and is left alone)",
                                used.display(),
                                cfg.path.display()
                            ),
                        );
                    }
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
        // Bind at the first step whose rotator inputs leave their start values (all zero): a
        // host may pass zeros before its first outputs arrive (fmpy's SSP simulator does).
        if self.bind_at_first_step && self.rotator_in.iter().any(|x| *x != 0.0) {
            self.bind_at_first_step = false;
            self.bind_to_first_step(t, log)?;
        }
        // the history in place (a 7 kB array: no copy per step); pushing the same t again
        // gives the same history, so a repeated call at t sees what this one saw
        Self::advance(&mut self.history, &self.rotator_in, self.settings.window, t);
        let rot = self.rotator_motion(&self.history);
        let targets = self.targets_at(t);
        let hold = TaylorHold { t0: t, sample: rot };
        let sim = self.sim.as_mut().ok_or(ModelError::NotInitialized)?;
        let report = sim.step(h, &hold, &targets).map_err(step_error)?;
        // one copy of the outputs (they are large)
        let outputs = self.outputs.insert(*sim.outputs());
        if report.floor_steps > 0 && self.report.floor_steps == 0 {
            log.message(
                Category::Warning,
                &format!(
                    "t = {:.6} s: {} solver steps at the floor of {} s did not meet solver.tolerance = {} (sgn switching or a discontinuity?); the results are less accurate there: loosen solver.tolerance or use solver.method = 0 (fixed RK4)",
                    outputs.time,
                    report.floor_steps,
                    crate::sim::solver::MIN_STEP,
                    sim.params().solver.tolerance
                ),
            );
        }
        self.warn_clipping(&report, log);
        self.warn_allocation(&report, log);
        self.report = report;
        self.log_outputs(log);
        Ok(())
    }

    fn step_warned(&self) -> bool {
        self.allocation_warned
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
                w.f64s(&s.controller.encode());
                match s.held {
                    Some(h) => {
                        w.bool(true);
                        w.f64s(&h.encode());
                    }
                    None => w.bool(false),
                }
                w.f64(s.step_hint);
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
        w.f64s(&[
            self.report.effector_residual.0,
            self.report.effector_residual.1,
        ]);
        w.bool(self.bind_at_first_step);
        w.into_bytes()
    }

    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        // every real of the robot's state is finite when saved (inputs and parameters are
        // checked when set, the simulation's state after each step)
        let mut r = Reader::finite_only(payload);
        let mut next = Self::fresh(&self.ctx);
        next.read_params(&mut r)?;
        next.rotator_in = r.f64s()?;
        next.rotator_set = r.bools()?;
        next.input_der = r.f64s()?;
        next.input_der_set = r.bools()?;
        let n = r.u32()?;
        if n as usize > HISTORY_CAPACITY {
            return Err(ModelError::from(StateError::Invalid(format!(
                "pose history of {n} points (at most {HISTORY_CAPACITY})"
            ))));
        }
        for _ in 0..n {
            let t = r.f64()?;
            let p = r.f64s()?;
            next.history.push(t, p);
        }
        next.targets_in = r.f64s()?;
        next.start_time = r.f64()?;
        let snap = if r.bool()? {
            let time = r.f64()?;
            let time_lo = r.f64()?;
            let state: [f64; crate::plant::STATE_LEN] = r.f64s()?;
            let next_sample = r.u64()?;
            let invalid = |e: String| ModelError::from(StateError::Invalid(e));
            let controller = ControllerState::decode(&r.f64s()?).map_err(invalid)?;
            let held = if r.bool()? {
                Some(Command::decode(&r.f64s()?).map_err(invalid)?)
            } else {
                None
            };
            let step_hint = r.f64()?;
            Some(SimulationSnapshot {
                time,
                time_lo,
                state: state.into(),
                next_sample,
                held,
                controller,
                step_hint,
            })
        } else {
            None
        };
        let outputs = if r.bool()? {
            Some(read_outputs(&mut r)?)
        } else {
            None
        };
        next.report.substeps = r.u32()?;
        next.report.slack_count = r.u32()?;
        next.report.saturated_count = r.u32()?;
        next.report.slack = r.bools()?;
        next.report.saturated = r.bools()?;
        let [ef, em] = r.f64s()?;
        next.report.effector_residual = (ef, em);
        next.bind_at_first_step = r.bool()?;
        r.finish()?;
        if let Some(snap) = snap {
            let mut out = outputs.ok_or_else(|| {
                ModelError::from(StateError::Invalid("simulation without outputs".into()))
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
            Slot::Setting(row) => row.get(&self.settings),
            Slot::Rotator(i) => Value::Real(self.rotator_in[i]),
            Slot::Target(i) => Value::Real(self.targets_in[i]),
            Slot::Out(row) => value(row.value(self.outputs()?)),
        })
    }

    /// Writes variable `vr` (already checked by the glue: settable now, in range, finite).
    fn write_value(&mut self, vr: u32, v: Value) -> Result<(), ModelError> {
        let wrong = |v: Value| tables().wrong_type(vr, v.var_type());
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
            Slot::Setting(row) => tables().set_row(vr, row, &mut self.settings, v)?,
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
            Slot::Out(_) => return Err(tables().not_settable(vr)),
        }
        self.invalidate();
        Ok(())
    }

    /// Writes the parameter values in table order.
    fn write_params(&self, w: &mut Writer) {
        for slot in &tables().slots {
            let v = match slot {
                Slot::Param(row) => value(row.get(&self.params)),
                Slot::Setting(row) => row.get(&self.settings),
                Slot::Rotator(_) | Slot::Target(_) | Slot::Out(_) => continue,
            };
            w.value(&v);
        }
    }

    /// Reads the parameter values written by [`Self::write_params`].
    fn read_params(&mut self, r: &mut Reader<'_>) -> Result<(), ModelError> {
        for v in tables().info.table.variables() {
            if v.causality != Causality::Parameter {
                continue;
            }
            let value = r.value(v.var_type)?;
            self.write_value(v.vr, value)?;
        }
        Ok(())
    }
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
