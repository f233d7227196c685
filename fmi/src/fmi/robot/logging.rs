//! The robot's step log and its warnings: the log's settings, the clipping and allocation
//! warnings through the FMI logger, and the MCAP step log's wiring.

use super::{CableRobot, CLIP_WARNINGS};
use crate::fmi::model::ModelError;
use crate::fmi::model::{Category, MessageSink, Model};
use crate::fmi::variables::{format_real, Causality, Kind};
use cablerobot_core::control::EFFECTOR_RESIDUAL_WARNING;
use cablerobot_core::log::live::{is_loopback, LiveConfig, LiveView, LIVE_TOPICS};
use cablerobot_core::log::{safe_file_stem, LogConfig, LogLevel};
use cablerobot_core::params::AllocationMethod;
use cablerobot_core::plant::winch::{LIMIT_POWER, LIMIT_SPEED, LIMIT_TORQUE};
use cablerobot_core::sim::StepReport;
use std::path::PathBuf;

impl CableRobot {
    /// The log settings; the file: `log.path` as given, or `<instanceName>.mcap` (the name made
    /// one safe file-name component, [`cablerobot_core::log::safe_file_stem`]) in the working
    /// directory, or in `log.path` when that is a directory (an existing one, or a path ending
    /// in `/`).
    pub(super) fn log_config(&self) -> LogConfig {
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
                cablerobot_core::log::LogCompression::Lz4
            } else {
                cablerobot_core::log::LogCompression::None
            },
        }
    }

    pub(super) fn parameter_texts(&mut self) -> Vec<(String, String)> {
        let tables = std::sync::Arc::clone(&self.tables);
        let vars = tables.info.table.variables();
        let mut out = Vec::new();
        for v in vars.iter().filter(|v| v.causality == Causality::Parameter) {
            let text = match v.var_type {
                Kind::Real => self.get_real(v.vr).map(format_real),
                Kind::Integer => self.get_integer(v.vr).map(|i| i.to_string()),
                Kind::Boolean => self.get_boolean(v.vr).map(|b| b.to_string()),
                Kind::String => self.get_string(v.vr),
            };
            out.push((v.name.clone(), text.unwrap_or_default()));
        }
        out
    }

    /// A logStatusWarning when a cable goes slack or saturates (a transition from the previous
    /// step), so that a lost tension is never silent; the first [`CLIP_WARNINGS`] transitions
    /// are reported, then one note says that the rest are only in the outputs.
    pub(super) fn warn_clipping(&mut self, report: &StepReport, log: &mut dyn MessageSink) {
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

    /// A logStatusWarning the first time each limit of each winch drive holds (torque, line
    /// speed, power; `winch[i].limit` says at every step which hold).
    pub(super) fn warn_limits(&mut self, log: &mut dyn MessageSink) {
        let o = self.outputs.as_ref().expect("set by the step");
        let w = &self.params.winch;
        for i in 0..12 {
            let new = o.drive.limit[i] & !self.limits_warned[i];
            if new == 0 {
                continue;
            }
            self.limits_warned[i] |= new;
            let mut parts = Vec::new();
            if new & LIMIT_TORQUE != 0 {
                parts.push(format!(
                    "its torque limit (winch.torque_max = {} N m)",
                    w.torque_max
                ));
            }
            if new & LIMIT_SPEED != 0 {
                parts.push(format!(
                    "its line speed limit (winch.speed_max = {} m/s; line speed {:.3} m/s)",
                    w.speed_max, o.drive.speed[i]
                ));
            }
            if new & LIMIT_POWER != 0 {
                parts.push(format!(
                    "its power limit (winch.power_max = {} W)",
                    w.power_max
                ));
            }
            log.message(
                Category::Warning,
                &format!(
                    "t = {:.6} s: winch[{}] reached {} for the first time (cable[{}].tension {:.1} N, commanded {:.1} N); winch[{}].limit shows when it holds",
                    o.time,
                    i + 1,
                    parts.join(" and "),
                    i + 1,
                    o.tension[i],
                    o.tension_cmd[i],
                    i + 1
                ),
            );
        }
    }

    /// A logStatusWarning at each step where an episode begins in which the end-effector's
    /// rows of the wrench cannot be met (its force residual above
    /// [`EFFECTOR_RESIDUAL_WARNING`] at an evaluation of the step) with the feasible
    /// allocation: the time, the cables held at their bounds and the residual; that step
    /// returns fmi2Warning. One per episode, not per step.
    pub(super) fn warn_allocation(&mut self, report: &StepReport, log: &mut dyn MessageSink) {
        let unmet = |r: &StepReport| r.effector_residual.0 > EFFECTOR_RESIDUAL_WARNING;
        // with the exact allocation the slack and saturation warnings say it
        let feasible = self.params.control.allocation.method == AllocationMethod::Feasible;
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
                p.tension_min + c.allocation.margin,
                cables(report.at_lower),
                p.tension_max - c.allocation.margin,
                cables(report.at_upper),
            ),
        );
    }

    pub(super) fn flush_warnings(&mut self, log: &mut dyn MessageSink) {
        for w in self.pending_warnings.drain(..) {
            log.message(Category::Warning, &w);
        }
    }

    pub(super) fn log_outputs(&mut self, log: &mut dyn MessageSink) {
        if let (Some(v), Some(o)) = (self.live.as_mut(), self.outputs.as_ref()) {
            v.publish_step(o);
        }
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

    /// Starts the live view at the end of initialization when `log.live` asks for it (after a
    /// reset the running one serves the new run, with a fresh scene): the address and port go
    /// to the FMI logger, the port to `log.live_port_bound`. A port that cannot be bound is
    /// refused (fmi2Error) with the port and the advice to use 0.
    pub(super) fn start_live(&mut self, log: &mut dyn MessageSink) -> Result<(), ModelError> {
        if !self.settings.live {
            return Ok(());
        }
        let address = self.settings.live_address.clone();
        if !is_loopback(&address) && !self.live_address_warned {
            self.live_address_warned = true;
            log.message(
                Category::Warning,
                &format!("log.live_address = {address} is not a loopback address: the live view is open to other machines, without authentication"),
            );
        }
        let params = *self
            .sim
            .as_ref()
            .ok_or(ModelError::NotInitialized)?
            .params();
        let view = match self.live.as_mut() {
            Some(v) => {
                v.fresh_scene(&params);
                v
            }
            None => {
                let cfg = LiveConfig {
                    address: address.clone(),
                    port: u16::try_from(self.settings.live_port).unwrap_or(0),
                    rate: self.settings.live_rate,
                    epoch_ns: self.log_config().epoch_ns,
                };
                let v = LiveView::start(&cfg, &params)
                    .map_err(|e| ModelError::refused(e.to_string()))?;
                self.live.insert(v)
            }
        };
        self.settings.live_port_bound = i32::from(view.port());
        log.message(
            Category::Events,
            &format!(
                "live view: ws://{address}:{} (Foxglove WebSocket, foxglove.sdk.v1; topics /state, /tf, /scene, /log)",
                view.port()
            ),
        );
        Ok(())
    }

    /// The live view's throttle figures, to the FMI logger and `/log`.
    pub(super) fn report_live(&mut self, log: &mut dyn MessageSink) {
        let Some(v) = self.live.as_ref() else {
            return;
        };
        let skipped = v.skipped();
        let parts: Vec<String> = LIVE_TOPICS
            .iter()
            .zip(skipped)
            .map(|(t, n)| format!("{t} {n}"))
            .collect();
        log.message(
            Category::Events,
            &format!(
                "live view on port {}: messages the throttle skipped (log.live_rate = {} Hz): {}",
                v.port(),
                self.settings.live_rate,
                parts.join(", ")
            ),
        );
    }

    pub(super) fn finish_log(&mut self) -> Option<String> {
        let mut l = self.logger.take()?;
        l.finish().err().map(|e| format!("{e}"))
    }
}

/// Severity on the step log's `/log` topic of a message sent under `category`.
pub(super) fn level(category: Category) -> LogLevel {
    match category {
        Category::Events => LogLevel::Info,
        Category::Warning | Category::Discard => LogLevel::Warning,
        Category::Error => LogLevel::Error,
        Category::Fatal => LogLevel::Fatal,
        Category::Debug => LogLevel::Debug,
    }
}
