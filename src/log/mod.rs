//! The MCAP step logger (issue 4). This file is the interface the FMU instance calls; the
//! writer behind it is still a stub that writes nothing.

use crate::sim::Outputs;
use std::path::PathBuf;
use thiserror::Error;

/// A logging failure. The simulation goes on without the log.
#[derive(Debug, Error)]
pub enum LogError {
    /// The log file could not be created or written.
    #[error("step log {path}: {source}")]
    Io {
        /// The log path.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
    /// The MCAP writer failed.
    #[error("step log {path}: {message}")]
    Mcap {
        /// The log path.
        path: PathBuf,
        /// What the writer said.
        message: String,
    },
}

/// Log settings (the FMU's `log.*` parameters).
#[derive(Debug, Clone, PartialEq)]
pub struct LogConfig {
    /// `log.enabled`.
    pub enabled: bool,
    /// `log.path`, already resolved (empty parameter -> `<instanceName>.mcap`).
    pub path: PathBuf,
    /// `log.decimation`: log every Nth communication step (>= 1).
    pub decimation: u32,
    /// `log.scene_rate`: Hz of the `/scene` topic.
    pub scene_rate: f64,
    /// `log.epoch`: Unix time (ns) that simulation time 0 maps to.
    pub epoch_ns: u64,
}

/// Severity of a `/log` message (mirrors foxglove.Log levels).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    /// Debug.
    Debug,
    /// Info.
    Info,
    /// Warning.
    Warning,
    /// Error.
    Error,
    /// Fatal.
    Fatal,
}

/// What the log records once, at the start.
#[derive(Debug, Clone, PartialEq)]
pub struct LogContext<'a> {
    /// The FMI instance name.
    pub instance_name: &'a str,
    /// The FMU's GUID.
    pub guid: &'a str,
    /// The modelDescription.xml text, stored as an attachment.
    pub model_description: &'a str,
    /// Every parameter, as (FMI variable name, value as text).
    pub parameters: Vec<(String, String)>,
    /// The parameters as the core sees them (geometry for the 3D scene).
    pub params: &'a crate::Params,
}

/// The step logger of one FMU instance.
#[derive(Debug)]
pub struct StepLogger {
    _private: (),
}

impl StepLogger {
    /// Opens the log file and writes the header, metadata and attachment.
    pub fn open(_config: &LogConfig, _ctx: &LogContext<'_>) -> Result<Self, LogError> {
        Ok(Self { _private: () })
    }

    /// Records one communication point (decimation is applied here).
    pub fn log_step(&mut self, _outputs: &Outputs) -> Result<(), LogError> {
        Ok(())
    }

    /// Records a message sent to the FMI logger, at simulation time `time` (s).
    pub fn log_message(
        &mut self,
        _time: f64,
        _level: LogLevel,
        _category: &str,
        _text: &str,
    ) -> Result<(), LogError> {
        Ok(())
    }

    /// Writes the summary and index and closes the file. Calling it again does nothing.
    pub fn finish(&mut self) -> Result<(), LogError> {
        Ok(())
    }
}
