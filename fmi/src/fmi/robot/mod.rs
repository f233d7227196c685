//! The two-stage cable robot as an FMI model: the glue between its variables (`table`) and
//! the core's [`Params`], rotator and target inputs (`inputs`), [`Simulation`] and
//! [`Outputs`]; its FMU state (`saved`, with `codec` for the outputs); and the step log and
//! its warnings (`logging`).

#![allow(clippy::needless_range_loop)] // one index runs over several parallel arrays

use super::model::{
    Category, Experiment, InstanceContext, MessageSink, Model, ModelError, ModelInfo,
};
use super::variables::Value;
use cablerobot_core::log::live::LiveView;
use cablerobot_core::log::{LogContext, StepLogger};
use cablerobot_core::params::{paper_set_point, Params};
use cablerobot_core::rotator::estimator::History;
use cablerobot_core::rotator::TaylorHold;
use cablerobot_core::sim::{Outputs, Simulation, StepError, StepReport};

mod codec;
mod inputs;
mod logging;
mod saved;
mod table;

use logging::level;
use std::sync::Arc;
use table::{tables, RobotSlot, RobotTables, Settings};

pub use table::MODEL_IDENTIFIER;

/// One instance of the cable robot model.
#[derive(Debug)]
pub struct CableRobot {
    /// The variable tables, shared by the instances (taken at instantiation: the calls read
    /// them through this field).
    tables: Arc<RobotTables>,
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
    /// The deck inputs `deck.*` (pose, rates; read when `deck.connected`).
    deck_in: [f64; 18],
    start_time: f64,
    sim: Option<Simulation>,
    outputs: Option<Outputs>,
    report: StepReport,
    logger: Option<StepLogger>,
    /// The live view (`log.live`): kept across fmi2Reset, stopped when the instance is freed.
    live: Option<LiveView>,
    /// A non-loopback `log.live_address` was warned about.
    live_address_warned: bool,
    pending_warnings: Vec<String>,
    /// Slack and saturation warnings sent so far.
    clip_warnings: u32,
    /// The last step began an episode where the end-effector's wrench was not met.
    allocation_warned: bool,
    /// The limits of each winch already warned about (bits of `winch[i].limit`).
    limits_warned: [u8; 12],
    /// No rotator input was set before initialization ended: the first step whose rotator
    /// inputs leave their start values (zero) rebinds the initial state to the rotator motion
    /// it is given (one-way coupling in hosts that pass outputs to inputs only from the first
    /// step on).
    bind_at_first_step: bool,
}

impl CableRobot {
    fn fresh(ctx: &InstanceContext, tables: Arc<RobotTables>) -> Self {
        let mut targets_in = [0.0; 36];
        targets_in[..12].copy_from_slice(paper_set_point().as_slice());
        Self {
            tables,
            ctx: ctx.clone(),
            params: Params::default(),
            settings: Settings::default(),
            rotator_in: [0.0; 18],
            rotator_set: [false; 18],
            input_der: [0.0; 12],
            input_der_set: [false; 6],
            history: History::default(),
            targets_in,
            deck_in: [0.0; 18],
            start_time: 0.0,
            sim: None,
            outputs: None,
            report: StepReport::default(),
            logger: None,
            live: None,
            live_address_warned: false,
            pending_warnings: Vec::new(),
            clip_warnings: 0,
            allocation_warned: false,
            limits_warned: [0; 12],
            bind_at_first_step: false,
        }
    }

    fn slot(&self, vr: u32) -> Result<RobotSlot, ModelError> {
        self.tables.slot(vr).copied()
    }

    fn name(&self, vr: u32) -> String {
        self.tables.name(vr)
    }

    /// The simulation from the start: B and C at their `initial.*` poses, moving with the
    /// targets' rates given for the start (`target.*.v_*`; at rest relative to A when none is
    /// given, all zero), as `cablesim` starts a task's case (`Simulation::new_moving`, which
    /// scales the rates down to what the drives carry).
    fn build_sim(&self) -> Result<Simulation, ModelError> {
        let p = self.params;
        let (rot, _) = self.rotator_at(self.start_time);
        let targets = self.targets_at(self.start_time);
        let sim = if self.starts_moving() {
            Simulation::new_moving(p, self.start_time, &rot, &targets, &targets.sample.v)
        } else {
            Simulation::new(p, self.start_time, &rot, &targets)
        };
        sim.map_err(|e| ModelError::refused(format!("parameters refused: {e}")))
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
}

impl Drop for CableRobot {
    fn drop(&mut self) {
        let _ = self.finish_log();
    }
}

/// How many slack or saturation transitions are reported through the FMI logger.
const CLIP_WARNINGS: u32 = 50;

/// A geometry breakdown leaves the robot intact (`fmi2Discard`); any other failure is refused.
fn step_error(e: StepError) -> ModelError {
    match e {
        StepError::Geometry { .. } => ModelError::discarded(e),
        _ => ModelError::refused(e),
    }
}

impl Model for CableRobot {
    fn info() -> Arc<ModelInfo> {
        Arc::clone(&tables().info)
    }

    fn instantiate(ctx: &InstanceContext) -> Result<Self, ModelError> {
        Ok(Self::fresh(ctx, tables()))
    }

    fn model_info(&self) -> &ModelInfo {
        &self.tables.info
    }

    fn get_value(&mut self, vr: u32) -> Result<Value, ModelError> {
        self.value_of(vr)
    }

    fn set_value(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        self.write_value(vr, value)
    }

    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), ModelError> {
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match self.tables.slots.get(vr as usize) {
                Some(&RobotSlot::Out(i)) => {
                    if self.outputs.is_none() {
                        self.outputs()?;
                    }
                    let outputs = self.outputs.as_ref().expect("computed above");
                    match self.tables.output(i).get_real(outputs) {
                        Some(x) => x,
                        None => self.get_real(vr)?,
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
        match self.tables.slots.get(vr as usize) {
            Some(&RobotSlot::Rotator(i)) => {
                self.rotator_in[i] = value;
                self.rotator_set[i] = true;
            }
            Some(&RobotSlot::Target(i)) => self.targets_in[i] = value,
            Some(&RobotSlot::Deck(i)) => self.deck_in[i] = value,
            _ => return self.write_value(vr, Value::Real(value)),
        }
        self.invalidate();
        Ok(())
    }

    fn set_input_derivative(&mut self, vr: u32, order: u32, value: f64) -> Result<(), ModelError> {
        match (self.slot(vr)?, order) {
            (RobotSlot::Rotator(i), 1 | 2) if i < 6 => {
                self.input_der[i + 6 * (order as usize - 1)] = value;
                self.input_der_set[i] = true;
                self.invalidate();
                Ok(())
            }
            (RobotSlot::Rotator(i), _) if i < 6 => Err(ModelError::DerivativeOrder {
                name: self.name(vr),
                order,
            }),
            (
                RobotSlot::Rotator(_)
                | RobotSlot::Target(_)
                | RobotSlot::Deck(_)
                | RobotSlot::Param(_)
                | RobotSlot::Setting(_),
                _,
            )
            | (RobotSlot::Out(_), _) => Err(ModelError::NoInputDerivatives(self.name(vr))),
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
            if self.params.solver.tolerance == cablerobot_core::params::DEFAULT_TOLERANCE {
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
            let xml = super::xml::model_description(&self.tables.info);
            let parameters = self.parameter_texts();
            let params = *self.sim.as_ref().expect("set above").params();
            let ctx = LogContext {
                instance_name: &self.ctx.instance_name,
                guid: &self.tables.info.guid,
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
                    // a taken name is the normal case of a second run in the same folder:
                    // information (fmi2OK), not a warning (fmusim stops on fmi2Warning here)
                    if used == cfg.path {
                        log.message(
                            Category::Events,
                            &format!("step log opened: {}", used.display()),
                        );
                    } else {
                        log.message(
                            Category::Events,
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
        self.start_live(log)?;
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
        // the history in place (a 14 kB buffer: no copy per step); pushing the same t again
        // gives the same history, so a repeated call at t sees what this one saw
        Self::advance(&mut self.history, &self.rotator_in, self.settings.window, t);
        let rot = self.rotator_motion(&self.history);
        let targets = self.targets_at(t);
        let hold = TaylorHold { t0: t, sample: rot };
        let deck = self.deck_at(t);
        let sim = self.sim.as_mut().ok_or(ModelError::NotInitialized)?;
        sim.set_deck(deck);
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
                    cablerobot_core::sim::solver::MIN_STEP,
                    sim.params().solver.tolerance
                ),
            );
        }
        self.warn_clipping(&report, log);
        self.warn_allocation(&report, log);
        self.warn_limits(log);
        self.report = report;
        self.log_outputs(log);
        Ok(())
    }

    fn step_warned(&self) -> bool {
        self.allocation_warned
    }

    fn terminate(&mut self, log: &mut dyn MessageSink) {
        self.flush_warnings(log);
        self.report_live(log);
        if let Some(e) = self.finish_log() {
            log.message(Category::Warning, &e);
        }
        // the last step whatever the throttle said, and the wait for the clients
        if let Some(v) = self.live.as_mut() {
            v.end(self.outputs.as_ref());
        }
    }

    fn reset(&mut self, log: &mut dyn MessageSink) {
        if let Some(e) = self.finish_log() {
            log.message(Category::Warning, &e);
        }
        // the live view runs on: its clients stay connected and see the next run
        let live = self.live.take();
        let warned = self.live_address_warned;
        *self = Self::fresh(&self.ctx, Arc::clone(&self.tables));
        self.live = live;
        self.live_address_warned = warned;
    }

    fn save_state(&self) -> Vec<u8> {
        self.save()
    }

    fn restore_state(&mut self, payload: &[u8]) -> Result<(), ModelError> {
        self.restore(payload)
    }

    fn on_message(&mut self, time: f64, category: Category, text: &str) {
        if let Some(v) = self.live.as_mut() {
            v.publish_log(time, level(category), category.name(), text);
        }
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
        Ok(match self.slot(vr)? {
            RobotSlot::Param(i) => self.tables.param(i).get(&self.params),
            RobotSlot::Setting(row) => row.get(&self.settings),
            RobotSlot::Rotator(i) => Value::Real(self.rotator_in[i]),
            RobotSlot::Target(i) => Value::Real(self.targets_in[i]),
            RobotSlot::Deck(i) => Value::Real(self.deck_in[i]),
            RobotSlot::Out(i) => {
                self.outputs()?;
                let outputs = self.outputs.as_ref().expect("computed above");
                self.tables.output(i).get(outputs)
            }
        })
    }

    /// Writes variable `vr` (already checked by the glue: settable now, in range, finite).
    fn write_value(&mut self, vr: u32, v: Value) -> Result<(), ModelError> {
        let t = &*self.tables;
        let wrong = |v: Value| t.wrong_type(vr, v.var_type());
        match *t.slot(vr)? {
            RobotSlot::Param(i) => t.set_row(vr, t.param(i), &mut self.params, v)?,
            RobotSlot::Setting(row) => t.set_row(vr, row, &mut self.settings, v)?,
            RobotSlot::Rotator(i) => {
                let Value::Real(x) = v else {
                    return Err(wrong(v));
                };
                self.rotator_in[i] = x;
                self.rotator_set[i] = true;
            }
            RobotSlot::Target(i) => {
                let Value::Real(x) = v else {
                    return Err(wrong(v));
                };
                self.targets_in[i] = x;
            }
            RobotSlot::Deck(i) => {
                let Value::Real(x) = v else {
                    return Err(wrong(v));
                };
                self.deck_in[i] = x;
            }
            RobotSlot::Out(_) => return Err(t.not_settable(vr)),
        }
        self.invalidate();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::Causality;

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
        let t = tables();
        let table = &t.info.table;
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
    fn the_automatic_window_is_chosen_again_from_a_restored_state() {
        // rotator.down alone from a 10 ms record interpolated linearly, 1 ms steps, defaults:
        // the window is 0.04 s, and a restored state continues bit for bit
        let t = tables();
        let table = &t.info.table;
        let mut m = CableRobot::instantiate(&ctx()).unwrap();
        assert_eq!(m.get_real(table.vr("rotator.window")).unwrap(), -1.0);
        m.set_boolean(table.vr("log.enabled"), false).unwrap();
        let mut log = Vec::new();
        m.enter_initialization(&Experiment::default(), &mut log)
            .unwrap();
        let heave = |t: f64| (0.5 * std::f64::consts::PI * t).sin();
        let record = |t: f64| {
            let k = (t / 0.01 + 1e-9).floor();
            let w = (t - 0.01 * k) / 0.01;
            (1.0 - w) * heave(0.01 * k) + w * heave(0.01 * (k + 1.0))
        };
        let down = table.vr("rotator.down");
        m.set_real(down, record(0.0)).unwrap();
        m.exit_initialization(&mut log).unwrap();
        let mut run = |m: &mut CableRobot, k0: usize, n: usize| -> Vec<u64> {
            let mut out = Vec::new();
            for k in k0..k0 + n {
                let t = k as f64 * 1e-3;
                m.set_real(down, record(t)).unwrap();
                m.do_step(t, 1e-3, &mut log).unwrap();
                out.push(m.get_real(table.vr("cable[4].tension")).unwrap().to_bits());
            }
            out
        };
        run(&mut m, 0, 500);
        let w = cablerobot_core::rotator::estimator::auto_windows(&m.history);
        assert!((w[2].unwrap() - 0.04).abs() < 1e-12, "{w:?}");
        assert_eq!(w[0], None);
        let blob = m.save_state();
        let first = run(&mut m, 500, 200);
        m.restore_state(&blob).unwrap();
        assert_eq!(run(&mut m, 500, 200), first);
    }
}
