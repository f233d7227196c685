//! The MCAP step logger: every run of the FMU leaves a log that opens in Foxglove.
//!
//! # Topics
//! | topic | schema (encoding) | when |
//! | --- | --- | --- |
//! | `/state` | `cablerobot.State` (protobuf, see [`state`]) | every logged step |
//! | `/tf` | `foxglove.FrameTransforms` (protobuf) | logged steps at `log.scene_rate` Hz |
//! | `/scene` | `foxglove.SceneUpdate` (protobuf, see [`scene`]) | with `/tf` |
//! | `/log` | `foxglove.Log` (protobuf) | every [`StepLogger::log_message`] |
//!
//! A logged step is every `log.decimation`-th call of [`StepLogger::log_step`], the first call
//! included (calls 0, N, 2N, ...). `/tf` and `/scene` go with the first logged step and then
//! with the first logged step at or after each multiple of 1/`log.scene_rate` seconds of
//! simulation time after it; `log.scene_rate` = 0 leaves both topics out.
//!
//! Every message's log time and publish time, and every foxglove timestamp inside it, is
//! `log.epoch` + simulation time, in Unix nanoseconds (rounded to the nanosecond).
//!
//! The file also holds a metadata record named [`METADATA_NAME`] with every parameter under its
//! FMI name plus `guid`, `crate_version` and `instance_name`, and the modelDescription.xml as
//! the attachment `modelDescription.xml` (`application/xml`).
//!
//! # Parameters (the FMU's `log.*` variables)
//! - `log.enabled` (Boolean, default true): write the step log. Off: no file is touched.
//! - `log.path` (String, default empty): the log file. Empty means `<instanceName>.mcap` in
//!   the host process's working directory. A relative path is relative to that directory too.
//! - `log.decimation` (Integer >= 1, default 20): log every Nth communication point (see
//!   above); 1 logs every one.
//! - `log.compression` (Integer, default 0): the chunk compression, 0 = none, 1 = LZ4 (see
//!   "Writing" below).
//! - `log.scene_rate` (Real, Hz, default 30): rate of `/tf` and `/scene`; 0 leaves them out.
//! - `log.epoch` (Real, Unix seconds, default 0): the time simulation time 0 maps to; 0 means
//!   the wall-clock time at `fmi2Instantiate`, so Foxglove shows real dates. Log times are
//!   never 0.
//!
//! The file opens at `fmi2ExitInitializationMode` (parameters are fixed by then).
//!
//! # Writing
//! - Chunks are written uncompressed by default ([`LogCompression::None`]); the FMU's
//!   `log.compression` parameter (1) and library users ([`LogCompression::Lz4`]) select LZ4
//!   chunks. Either way nothing runs off the calling
//!   thread: the logger never starts a thread and zstd (whose encoder starts worker threads)
//!   is not compiled in. LZ4 at liblz4's default level saves about a third of the bytes for
//!   several times the uncompressed logger's cost a step (`cargo bench --bench logging` measures
//!   both; docs/logging.md, "Size and cost", has the figures), and its fast levels cost about as
//!   much for much less saving. An MCAP file can be compressed afterwards (`mcap compress`) when
//!   disk space matters more than step cost.
//! - `/state` is encoded by [`state::StateLayout::encode`] straight into a reused buffer: no allocation per
//!   step and every double bit for bit (-0.0 included).
//! - Memory stays nearly constant: messages go straight to the file through a 64 KiB buffer;
//!   what grows is only the summary's chunk index (under 1 KiB per chunk, one chunk per
//!   [`FLUSH_INTERVAL`] = 10 s of simulation time: about 0.35 MiB per simulated hour).
//! - Crash safety: the open chunk is closed and handed to the OS (`write`) every
//!   [`FLUSH_INTERVAL`] seconds of simulation time (and whenever it reaches [`CHUNK_SIZE`]). A
//!   process killed at any moment (SIGKILL) leaves a file that a linear reader reads up to the
//!   last flush: at most the last [`FLUSH_INTERVAL`] = 10 s of simulation time is lost.
//!   [`recover()`] turns such a file into a valid indexed one (tests/mcap_child.rs and
//!   tests/fmu_log.rs kill a writer and check both).
//! - Errors: an unwritable path makes [`StepLogger::open`] fail (the FMU sends a
//!   `logStatusWarning` naming the path and goes on without a log; fmi2ExitInitializationMode
//!   returns fmi2Warning); a write error later makes the call that met it return [`LogError`],
//!   and the logger then stops writing (later calls do nothing and return `Ok`,
//!   [`StepLogger::is_active`] turns false). It never panics.
//! - [`StepLogger::finish`] writes the summary and index once; later calls, and dropping the
//!   logger, do nothing more. Dropping an unfinished logger finishes it. The FMU finishes the
//!   file at `fmi2Terminate`; `fmi2FreeInstance` after that leaves the file alone (and
//!   finishes it if Terminate was skipped).
//! - `fmi2Reset` finishes the file and returns every `log.*` setting to its default (an empty
//!   `log.path` included). The next initialization opens a new file: the file is never
//!   overwritten, since [`StepLogger::open_new`] takes `<stem>-1.mcap`, `<stem>-2.mcap`, ...
//!   beside a path that exists, and the FMU reports the name it used (`log.path` reads it back).

pub mod live;
pub mod recover;
pub mod scene;
pub mod state;

use crate::sim::Outputs;
use foxglove::Encode;
use mcap::records::{MessageHeader, Metadata};
use mcap::{Attachment, WriteOptions, Writer};
use std::borrow::Cow;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use thiserror::Error;

pub use recover::{recover, RecoverReport};
pub use state::{StateLayout, STATE_SCHEMA_NAME};

/// Close and write out the open chunk every this many seconds of simulation time: the most a
/// killed process can lose.
pub const FLUSH_INTERVAL: f64 = 10.0;
/// Target uncompressed chunk size (bytes): large enough that [`FLUSH_INTERVAL`], not the size,
/// closes the chunks of a 1 ms run (10 s of the paper scenario is about 11 MiB).
pub const CHUNK_SIZE: u64 = 32 << 20;
/// Name of the metadata record that holds the parameters.
pub const METADATA_NAME: &str = "two-stage-cable-robot";
/// Name of the modelDescription.xml attachment.
pub const MODEL_DESCRIPTION_ATTACHMENT: &str = "modelDescription.xml";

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
    /// A log setting is out of range.
    #[error("step log {path}: {name} = {value} {expected}")]
    Setting {
        /// The log path.
        path: PathBuf,
        /// The parameter name (`log.decimation`, ...).
        name: &'static str,
        /// Its value, as text.
        value: String,
        /// What it must be.
        expected: &'static str,
    },
}

impl LogError {
    fn from_mcap(path: &Path, e: mcap::McapError) -> Self {
        match e {
            mcap::McapError::Io(source) => LogError::Io {
                path: path.to_path_buf(),
                source,
            },
            other => LogError::Mcap {
                path: path.to_path_buf(),
                message: other.to_string(),
            },
        }
    }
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
    /// Chunk compression (the FMU's `log.compression`; none by default, see the module docs).
    pub compression: LogCompression,
}

/// How the log's chunks are compressed (always on the calling thread).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LogCompression {
    /// Uncompressed chunks: the cheapest to write (the FMU's default).
    #[default]
    None,
    /// LZ4 frames (liblz4's default level): about a third fewer bytes for about three times
    /// the logger's cost per step.
    Lz4,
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

impl LogLevel {
    fn foxglove(self) -> foxglove::messages::log::Level {
        use foxglove::messages::log::Level;
        match self {
            LogLevel::Debug => Level::Debug,
            LogLevel::Info => Level::Info,
            LogLevel::Warning => Level::Warning,
            LogLevel::Error => Level::Error,
            LogLevel::Fatal => Level::Fatal,
        }
    }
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

#[derive(Debug, Clone, Copy)]
struct Channels {
    state: u16,
    tf: u16,
    scene: u16,
    log: u16,
}

/// Per-channel sequence numbers.
#[derive(Debug, Clone, Copy, Default)]
struct Sequences {
    state: u32,
    tf: u32,
    scene: u32,
    log: u32,
}

enum Phase {
    Open(Box<Writer<BufWriter<File>>>),
    Finished,
    Failed,
}

/// The step logger of one FMU instance.
pub struct StepLogger {
    path: PathBuf,
    decimation: u64,
    scene_period: Option<f64>,
    epoch_ns: u64,
    phase: Phase,
    channels: Channels,
    seq: Sequences,
    calls: u64,
    /// Simulation time of the first scene and the index of the next one.
    scene_clock: Option<(f64, u64)>,
    last_flush: Option<f64>,
    scene: scene::SceneBuilder,
    /// The fields of `/state`, derived from the output rows when the log opens.
    layout: state::StateLayout,
    buf: Vec<u8>,
}

impl std::fmt::Debug for StepLogger {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let phase = match self.phase {
            Phase::Open(_) => "open",
            Phase::Finished => "finished",
            Phase::Failed => "failed",
        };
        f.debug_struct("StepLogger")
            .field("path", &self.path)
            .field("phase", &phase)
            .field("calls", &self.calls)
            .finish()
    }
}

/// The MCAP writer options the logger uses: chunks of up to [`CHUNK_SIZE`] bytes, compressed
/// (if at all) on the calling thread.
pub fn write_options(compression: LogCompression) -> WriteOptions {
    WriteOptions::new()
        .compression(match compression {
            LogCompression::None => None,
            LogCompression::Lz4 => Some(mcap::Compression::Lz4),
        })
        .chunk_size(Some(CHUNK_SIZE))
        .library(concat!("two-stage-cable-robot ", env!("CARGO_PKG_VERSION")))
}

fn foxglove_schema<T: Encode>(w: &mut Writer<BufWriter<File>>) -> Result<u16, mcap::McapError> {
    match T::get_schema() {
        Some(s) => w.add_schema(&s.name, &s.encoding, &s.data),
        None => Ok(0),
    }
}

/// Refuses a decimation of 0 and a bad scene rate before any file is made.
fn check_settings(config: &LogConfig) -> Result<(), LogError> {
    let setting = |name, value: String, expected| LogError::Setting {
        path: config.path.clone(),
        name,
        value,
        expected,
    };
    if config.decimation == 0 {
        return Err(setting("log.decimation", "0".into(), "must be at least 1"));
    }
    if !(config.scene_rate.is_finite() && config.scene_rate >= 0.0) {
        return Err(setting(
            "log.scene_rate",
            config.scene_rate.to_string(),
            "must be a finite number of Hz >= 0 (0 = no /tf and /scene)",
        ));
    }
    Ok(())
}

/// How many numbered alternatives [`StepLogger::open_new`] tries after the path itself.
const UNIQUE_TRIES: u32 = 10_000;

/// Creates `path` new, or the first free `<stem>-<n>.<ext>` beside it.
fn create_unique(path: &Path) -> Result<(File, PathBuf), LogError> {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path.extension().map(|e| e.to_string_lossy().into_owned());
    let mut candidate = path.to_path_buf();
    for n in 1..=UNIQUE_TRIES + 1 {
        match File::options()
            .write(true)
            .create_new(true)
            .open(&candidate)
        {
            Ok(f) => return Ok((f, candidate)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && n <= UNIQUE_TRIES => {
                let name = match &ext {
                    Some(ext) => format!("{stem}-{n}.{ext}"),
                    None => format!("{stem}-{n}"),
                };
                candidate = path.with_file_name(name);
            }
            Err(source) => {
                return Err(LogError::Io {
                    path: candidate,
                    source,
                })
            }
        }
    }
    unreachable!("the loop returns on its last try")
}

/// One safe file-name component from an FMI instance name, for `<name>.mcap`: the last path
/// component (a host may pass a path, even the `.fmu`'s own, whose `.fmu` is dropped), with
/// every character that is not portable in a file name (`<>:"/\|?*`, control characters)
/// replaced by `_`, no leading dot or trailing dot or space, not a reserved Windows device
/// name, at most 100 bytes; "instance" when nothing is left.
pub fn safe_file_stem(instance_name: &str) -> String {
    let last = instance_name
        .split(['/', '\\'])
        .rfind(|c| !c.is_empty())
        .unwrap_or("");
    let last = match last.len().checked_sub(4) {
        Some(i) if last.is_char_boundary(i) && last[i..].eq_ignore_ascii_case(".fmu") => &last[..i],
        _ => last,
    };
    let mut out: String = last
        .chars()
        .map(|c| {
            if c.is_control() || matches!(c, '<' | '>' | ':' | '"' | '/' | '\\' | '|' | '?' | '*') {
                '_'
            } else {
                c
            }
        })
        .collect();
    while out.len() > 100 {
        out.pop();
    }
    let out = out.trim_end_matches(['.', ' ']).trim_start_matches('.');
    let mut out = out.to_owned();
    let device = out.split('.').next().unwrap_or("").to_ascii_uppercase();
    let reserved = matches!(device.as_str(), "CON" | "PRN" | "AUX" | "NUL")
        || (device.len() == 4
            && (device.starts_with("COM") || device.starts_with("LPT"))
            && device.as_bytes()[3].is_ascii_digit());
    if reserved {
        out.insert(0, '_');
    }
    if out.is_empty() {
        out = "instance".into();
    }
    out
}

impl StepLogger {
    /// Opens the log file and writes the header, metadata and attachment.
    pub fn open(config: &LogConfig, ctx: &LogContext<'_>) -> Result<Self, LogError> {
        let path = config.path.clone();
        check_settings(config)?;
        let file = File::create(&path).map_err(|source| LogError::Io {
            path: path.clone(),
            source,
        })?;
        Self::start(file, path, config, ctx)
    }

    /// As [`StepLogger::open`], but never over an existing file: the file is created new
    /// (`create_new`, O_EXCL); when `config.path` exists, the first free name of
    /// `<stem>-1.<ext>`, `<stem>-2.<ext>`, ... is taken. Two processes opening the same path at
    /// once get two files. [`StepLogger::path`] is the file used.
    pub fn open_new(config: &LogConfig, ctx: &LogContext<'_>) -> Result<Self, LogError> {
        let (file, path) = create_unique(&config.path)?;
        let mut config = config.clone();
        config.path = path.clone();
        match Self::start(file, path.clone(), &config, ctx) {
            Ok(l) => Ok(l),
            Err(e) => {
                // not a log: do not leave an empty file behind
                let _ = std::fs::remove_file(&path);
                Err(e)
            }
        }
    }

    fn start(
        file: File,
        path: PathBuf,
        config: &LogConfig,
        ctx: &LogContext<'_>,
    ) -> Result<Self, LogError> {
        let mcap_err = |e| LogError::from_mcap(&path, e);
        let mut w = write_options(config.compression)
            .create(BufWriter::with_capacity(64 * 1024, file))
            .map_err(mcap_err)?;
        let no_meta = BTreeMap::new();
        let layout = state::StateLayout::default();
        let state_schema = w
            .add_schema(STATE_SCHEMA_NAME, "protobuf", &layout.descriptor_set())
            .map_err(mcap_err)?;
        let tf_schema =
            foxglove_schema::<foxglove::messages::FrameTransforms>(&mut w).map_err(mcap_err)?;
        let scene_schema =
            foxglove_schema::<foxglove::messages::SceneUpdate>(&mut w).map_err(mcap_err)?;
        let log_schema = foxglove_schema::<foxglove::messages::Log>(&mut w).map_err(mcap_err)?;
        let channels = Channels {
            state: w
                .add_channel(state_schema, "/state", "protobuf", &no_meta)
                .map_err(mcap_err)?,
            tf: w
                .add_channel(tf_schema, "/tf", "protobuf", &no_meta)
                .map_err(mcap_err)?,
            scene: w
                .add_channel(scene_schema, "/scene", "protobuf", &no_meta)
                .map_err(mcap_err)?,
            log: w
                .add_channel(log_schema, "/log", "protobuf", &no_meta)
                .map_err(mcap_err)?,
        };
        let mut metadata: BTreeMap<String, String> = ctx.parameters.iter().cloned().collect();
        metadata.insert("guid".into(), ctx.guid.into());
        metadata.insert("crate_version".into(), env!("CARGO_PKG_VERSION").into());
        metadata.insert("instance_name".into(), ctx.instance_name.into());
        w.write_metadata(&Metadata {
            name: METADATA_NAME.into(),
            metadata,
        })
        .map_err(mcap_err)?;
        let epoch_ns = config.epoch_ns.max(1);
        w.attach(&Attachment {
            log_time: epoch_ns,
            create_time: epoch_ns,
            name: MODEL_DESCRIPTION_ATTACHMENT.into(),
            media_type: "application/xml".into(),
            data: Cow::Borrowed(ctx.model_description.as_bytes()),
        })
        .map_err(mcap_err)?;
        w.flush().map_err(mcap_err)?;
        let p = ctx.params;
        Ok(Self {
            path,
            decimation: u64::from(config.decimation),
            scene_period: (config.scene_rate > 0.0).then(|| 1.0 / config.scene_rate),
            epoch_ns,
            phase: Phase::Open(Box::new(w)),
            channels,
            seq: Sequences::default(),
            calls: 0,
            scene_clock: None,
            last_flush: None,
            scene: scene::SceneBuilder::new(&p.geometry, p.cable.tension_min, p.cable.tension_max),
            layout,
            buf: Vec::with_capacity(4096),
        })
    }

    /// The log file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// False once the log is finished or has failed: later calls write nothing.
    pub fn is_active(&self) -> bool {
        matches!(self.phase, Phase::Open(_))
    }

    /// The log time (Unix ns) of simulation time `time` (s): epoch + time, at least 1.
    pub fn log_time(&self, time: f64) -> u64 {
        log_time(self.epoch_ns, time)
    }

    /// Stops writing after an error: the file is left as written so far (readable linearly
    /// up to the last flush) and nothing is written any more.
    fn fail(&mut self, e: mcap::McapError) -> LogError {
        if let Phase::Open(w) = std::mem::replace(&mut self.phase, Phase::Failed) {
            // into_inner() gives up the writer without finishing it (finishing a failed
            // writer could panic); dropping the BufWriter flushes what it can.
            drop(w.into_inner());
        }
        LogError::from_mcap(&self.path, e)
    }

    /// Records one communication point (decimation is applied here).
    pub fn log_step(&mut self, outputs: &Outputs) -> Result<(), LogError> {
        let call = self.calls;
        self.calls += 1;
        if !call.is_multiple_of(self.decimation) || !self.is_active() {
            return Ok(());
        }
        self.write_step(outputs).map_err(|e| self.fail(e))
    }

    fn write_step(&mut self, o: &Outputs) -> Result<(), mcap::McapError> {
        let Phase::Open(w) = &mut self.phase else {
            return Ok(());
        };
        let t = log_time(self.epoch_ns, o.time);
        let header = |channel_id, sequence| MessageHeader {
            channel_id,
            sequence,
            log_time: t,
            publish_time: t,
        };
        self.buf.clear();
        self.layout.encode(o, &mut self.buf);
        w.write_to_known_channel(&header(self.channels.state, self.seq.state), &self.buf)?;
        self.seq.state = self.seq.state.wrapping_add(1);

        if let Some(period) = self.scene_period {
            let due = match self.scene_clock {
                None => {
                    self.scene_clock = Some((o.time, 1));
                    true
                }
                Some((t0, next)) => {
                    // A scene is due at t0 + k period; tolerate rounding of the step times.
                    let k = ((o.time - t0) / period + 1e-6).floor();
                    if k >= next as f64 {
                        self.scene_clock = Some((t0, (k as u64).saturating_add(1)));
                        true
                    } else {
                        false
                    }
                }
            };
            if due {
                let ts = scene::timestamp(t);
                self.buf.clear();
                Encode::encode(&scene::frame_transforms(o, ts), &mut self.buf)
                    .map_err(|e| mcap::McapError::Io(std::io::Error::other(e)))?;
                w.write_to_known_channel(&header(self.channels.tf, self.seq.tf), &self.buf)?;
                self.seq.tf = self.seq.tf.wrapping_add(1);
                self.buf.clear();
                Encode::encode(&self.scene.scene_update(o, ts), &mut self.buf)
                    .map_err(|e| mcap::McapError::Io(std::io::Error::other(e)))?;
                w.write_to_known_channel(&header(self.channels.scene, self.seq.scene), &self.buf)?;
                self.seq.scene = self.seq.scene.wrapping_add(1);
            }
        }

        match self.last_flush {
            None => self.last_flush = Some(o.time),
            Some(last) if o.time - last >= FLUSH_INTERVAL || o.time < last => {
                w.flush()?;
                self.last_flush = Some(o.time);
            }
            Some(_) => {}
        }
        Ok(())
    }

    /// Records a message sent to the FMI logger, at simulation time `time` (s).
    pub fn log_message(
        &mut self,
        time: f64,
        level: LogLevel,
        category: &str,
        text: &str,
    ) -> Result<(), LogError> {
        let Phase::Open(w) = &mut self.phase else {
            return Ok(());
        };
        let t = log_time(self.epoch_ns, time);
        let msg = log_record(t, level, category, text);
        self.buf.clear();
        let result = Encode::encode(&msg, &mut self.buf)
            .map_err(|e| mcap::McapError::Io(std::io::Error::other(e)))
            .and_then(|_| {
                w.write_to_known_channel(
                    &MessageHeader {
                        channel_id: self.channels.log,
                        sequence: self.seq.log,
                        log_time: t,
                        publish_time: t,
                    },
                    &self.buf,
                )
            });
        self.seq.log = self.seq.log.wrapping_add(1);
        result.map_err(|e| self.fail(e))
    }

    /// Closes the open chunk and hands everything written so far to the OS.
    pub fn flush(&mut self) -> Result<(), LogError> {
        let Phase::Open(w) = &mut self.phase else {
            return Ok(());
        };
        w.flush().map_err(|e| self.fail(e))
    }

    /// Writes the summary and index and closes the file. Calling it again does nothing.
    pub fn finish(&mut self) -> Result<(), LogError> {
        let Phase::Open(w) = &mut self.phase else {
            return Ok(());
        };
        match w.finish() {
            Ok(_) => {
                let Phase::Open(w) = std::mem::replace(&mut self.phase, Phase::Finished) else {
                    return Ok(());
                };
                let mut out = w.into_inner();
                std::io::Write::flush(&mut out).map_err(|source| LogError::Io {
                    path: self.path.clone(),
                    source,
                })
            }
            Err(e) => Err(self.fail(e)),
        }
    }
}

impl Drop for StepLogger {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

/// A `/log` message at log time `t` (Unix ns): the FMI logger's `category` as its name.
fn log_record(t: u64, level: LogLevel, category: &str, text: &str) -> foxglove::messages::Log {
    foxglove::messages::Log {
        timestamp: Some(scene::timestamp(t)),
        level: level.foxglove() as i32,
        message: text.to_string(),
        name: category.to_string(),
        file: String::new(),
        line: 0,
    }
}

/// The log time (Unix ns) of simulation time `time` (s) for an epoch (Unix ns): the epoch plus
/// the time rounded to the nanosecond, kept in 1..=u64::MAX.
pub fn log_time(epoch_ns: u64, time: f64) -> u64 {
    let t = i128::from(epoch_ns) + (time * 1e9).round() as i128;
    t.clamp(1, i128::from(u64::MAX)) as u64
}
