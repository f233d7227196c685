//! The live view: a Foxglove WebSocket server that streams the step log's topics while the
//! simulation runs, so that the Foxglove app (`ws://127.0.0.1:8765`, "Foxglove WebSocket")
//! shows the scene move and plots the tensions as they come.
//!
//! - **The server** is the `foxglove` crate's own (feature `live_visualization`), speaking the
//!   `foxglove.sdk.v1` subprotocol the app uses. It advertises the topics and schemas of the
//!   MCAP log ([`super`]): `/state` (`cablerobot.State`), `/tf`, `/scene` and `/log`, so the
//!   shipped Foxglove layout works for both. It offers the `time` capability: with each step it
//!   sends it first broadcasts that step's log time (the simulation's clock, as the message
//!   stamps), so that a viewer's clock follows the simulation and not its own wall clock.
//!   Clients cannot publish, set parameters, call services or fetch assets.
//! - **Never blocking the step.** [`LiveView::publish_step`] hands each message to the crate,
//!   which queues it per client in a bounded queue (dropping the oldest when a client does not
//!   keep up) and sends it from its own threads: the caller never waits on a socket. Messages
//!   are encoded only while a client subscribes to their topic.
//! - **Throttled.** At most `rate` messages per topic per second of wall-clock time; a step
//!   inside the interval is skipped (the next one sent is the newest state) and counted
//!   ([`LiveView::skipped`]). `/log` messages are never throttled. The crate does not report
//!   how many messages its queues dropped, so those are not counted.
//! - **Lifecycle.** Each view owns a tokio runtime with one worker thread, on which its server
//!   runs; [`LiveView::stop`] (or dropping the view) stops the server and shuts the runtime
//!   down, joining its threads, so that nothing outlives the view. A client that stopped
//!   reading does not hold the stop up: past [`STOP_WAIT`] its connection is dropped.
//! - **Playback control** (play, pause, speed: [`Playback`]) only for a run that paces itself
//!   (`cablesim run --live`); the FMU's view is read only.
//! - **The end** ([`LiveView::end`]): the run's last step is sent whatever the throttle says,
//!   a paced run's clients are told that playback ended, and with a client connected the view
//!   waits [`END_WAIT`] so that the crate's threads send what is queued (the crate has no flush:
//!   stopping drops what its queues hold).

use super::scene::{self, SceneBuilder};
use super::state::{StateLayout, STATE_SCHEMA_NAME};
use super::{log_record, log_time, LogLevel};
use crate::sim::Outputs;
use foxglove::websocket::{
    Capability, PlaybackCommand, PlaybackControlRequest, PlaybackState, PlaybackStatus,
    ServerListener,
};
use foxglove::{Context, Encode, RawChannel, Schema, WebSocketServer, WebSocketServerHandle};
use std::net::IpAddr;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use thiserror::Error;

/// The live view's settings (the FMU's `log.live_*`).
#[derive(Debug, Clone, PartialEq)]
pub struct LiveConfig {
    /// The address to bind (`log.live_address`).
    pub address: String,
    /// The port (`log.live_port`); 0 picks a free one.
    pub port: u16,
    /// The most messages per topic per second of wall-clock time (`log.live_rate`).
    pub rate: f64,
    /// Unix ns of simulation time 0 (as the MCAP log's).
    pub epoch_ns: u64,
}

/// Why the live view did not start.
#[derive(Debug, Error)]
pub enum LiveError {
    /// The server could not bind (a port in use, an address not on this machine).
    #[error("log.live: the live view could not listen on {address}:{port} ({message}); choose another log.live_port, or 0 to pick a free one")]
    Bind {
        /// The address.
        address: String,
        /// The port asked for.
        port: u16,
        /// What the OS or the crate said.
        message: String,
    },
    /// A setting is out of range.
    #[error("log.live_rate = {0} Hz: the live view needs a rate above 0")]
    Rate(f64),
    /// The runtime could not start (no threads available).
    #[error("log.live: the live view's runtime did not start: {0}")]
    Runtime(std::io::Error),
}

/// Called once before the first live view of the process starts its runtime: the FMU's
/// library pins itself there (`src/ffi/`; docs/platforms.md), since the runtime's I/O driver
/// opens process-wide sockets (tokio's signal pipe) that an unloaded library could not close.
static PIN_HOOK: std::sync::OnceLock<fn()> = std::sync::OnceLock::new();

/// Sets the hook [`LiveView::start`] calls before it starts a runtime (the first call wins).
pub fn set_pin_hook(hook: fn()) {
    let _ = PIN_HOOK.set(hook);
}

/// The playback speeds a client may ask for, factors of real time: a request outside the range
/// is clamped to it (0 and negative speeds to the least, infinite ones to the greatest), one
/// that is not a number keeps the speed as it was. The playback state sent back says what was
/// applied.
pub const SPEED_RANGE: (f32, f32) = (0.01, 1000.0);

/// How long [`LiveView::end`] waits, while a client is connected, after the run's last messages
/// and before the server may stop: the crate's own threads send what its queues hold (its
/// server has no flush, and stopping drops what is queued).
pub const END_WAIT: Duration = Duration::from_millis(500);

/// How long [`LiveView::stop`] waits for the server's graceful shutdown (the close frames go
/// out) before it drops the connections that are left: those of clients that stopped reading.
pub const STOP_WAIT: Duration = Duration::from_secs(1);

/// The speed that [`SPEED_RANGE`] makes of a requested `speed` (`None`: not a number, refused).
pub fn clamp_speed(speed: f32) -> Option<f32> {
    (!speed.is_nan()).then(|| speed.clamp(SPEED_RANGE.0, SPEED_RANGE.1))
}

/// Play, pause and speed from the Foxglove app's playback bar, for a run that paces itself to
/// the wall clock (`cablesim run --live`; the FMU's view offers no playback control: its host
/// sets the pace). The run reads [`Playback::control`] between steps; a seek is not possible
/// (the simulation only goes forward) and is answered with the present state. Requests from
/// several clients apply in the order they arrive (the last one wins), and the crate sends the
/// resulting state to every client.
#[derive(Debug)]
pub struct Playback {
    control: Mutex<Control>,
}

/// What the clients asked for ([`Playback::control`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// Whether the run is paused.
    pub paused: bool,
    /// The speed, a factor of real time, within [`SPEED_RANGE`].
    pub speed: f32,
    /// Whether a client has sent a request: its speed then paces the run, also one that started
    /// unpaced.
    pub requested: bool,
    /// The run has ended (reported to clients as "ended").
    pub ended: bool,
    /// The log time of the last step sent (Unix ns).
    pub time_ns: u64,
}

impl Playback {
    /// Playing at `speed` (a factor of real time, clamped to [`SPEED_RANGE`]; reported to
    /// clients).
    pub fn new(speed: f32) -> Arc<Self> {
        Arc::new(Self {
            control: Mutex::new(Control {
                paused: false,
                speed: clamp_speed(speed).unwrap_or(1.0),
                requested: false,
                ended: false,
                time_ns: 0,
            }),
        })
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Control> {
        // the guarded values are plain numbers: a panic elsewhere leaves them consistent
        self.control.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Pause, speed and whether a client asked, as the clients set them.
    pub fn control(&self) -> Control {
        *self.lock()
    }

    /// Whether a client has sent a playback request (play or pause, with its speed).
    pub fn requested(&self) -> bool {
        self.lock().requested
    }

    /// Whether a client paused the run.
    pub fn paused(&self) -> bool {
        self.lock().paused
    }

    /// The speed applied, a factor of real time.
    pub fn speed(&self) -> f64 {
        f64::from(self.lock().speed)
    }

    fn set_time(&self, time_ns: u64) {
        self.lock().time_ns = time_ns;
    }

    fn end(&self) {
        self.lock().ended = true;
    }

    fn state(c: &Control, request_id: Option<String>) -> PlaybackState {
        PlaybackState {
            status: if c.ended {
                PlaybackStatus::Ended
            } else if c.paused {
                PlaybackStatus::Paused
            } else {
                PlaybackStatus::Playing
            },
            current_time: c.time_ns,
            playback_speed: c.speed,
            did_seek: false,
            request_id,
        }
    }
}

impl ServerListener for Playback {
    fn on_playback_control_request(&self, r: PlaybackControlRequest) -> Option<PlaybackState> {
        let mut c = self.lock();
        if !c.ended {
            c.paused = r.playback_command == PlaybackCommand::Pause;
            if let Some(speed) = clamp_speed(r.playback_speed) {
                c.speed = speed;
            }
            c.requested = true;
        }
        // the crate broadcasts it to every client
        Some(Self::state(&c, Some(r.request_id)))
    }
}

/// Topics in the order of [`LiveView::skipped`].
pub const LIVE_TOPICS: [&str; 3] = ["/state", "/tf", "/scene"];

/// A running live view.
pub struct LiveView {
    runtime: Option<tokio::runtime::Runtime>,
    server: Option<WebSocketServerHandle>,
    /// Play, pause and speed, for a run that paces itself ([`LiveView::start_with_playback`]).
    playback: Option<Arc<Playback>>,
    /// The view's own context (the server holds it weakly: it lives as long as the view).
    _context: Arc<Context>,
    port: u16,
    state: Arc<RawChannel>,
    tf: Arc<RawChannel>,
    scene_channel: Arc<RawChannel>,
    log: Arc<RawChannel>,
    interval: Duration,
    /// When each throttled topic ([`LIVE_TOPICS`]) was last sent.
    last: [Option<Instant>; 3],
    /// Whether the throttle skipped the last step offered, per topic (sent by [`LiveView::end`]).
    stale: [bool; 3],
    skipped: [u64; 3],
    epoch_ns: u64,
    layout: StateLayout,
    scene: SceneBuilder,
    buf: Vec<u8>,
}

impl std::fmt::Debug for LiveView {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveView")
            .field("port", &self.port)
            .field("skipped", &self.skipped)
            .finish_non_exhaustive()
    }
}

/// Whether `address` is a loopback address (`localhost` counts).
pub fn is_loopback(address: &str) -> bool {
    address == "localhost" || address.parse::<IpAddr>().is_ok_and(|a| a.is_loopback())
}

fn raw_channel(
    ctx: &Arc<Context>,
    topic: &str,
    schema: Schema,
) -> Result<Arc<RawChannel>, foxglove::FoxgloveError> {
    ctx.channel_builder(topic)
        .message_encoding("protobuf")
        .schema(schema)
        .build_raw()
}

fn foxglove_schema<T: Encode>() -> Schema {
    T::get_schema().expect("foxglove's message types carry their schemas")
}

impl LiveView {
    /// Starts the server on `config.address`:`config.port` for a robot of parameters `params`
    /// (the scene's geometry).
    pub fn start(config: &LiveConfig, params: &crate::Params) -> Result<Self, LiveError> {
        Self::start_inner(config, params, None)
    }

    /// [`LiveView::start`] with the playback control capability (play, pause, speed) over the
    /// log times `range` (Unix ns), for a run that paces itself by `playback`.
    pub fn start_with_playback(
        config: &LiveConfig,
        params: &crate::Params,
        playback: Arc<Playback>,
        range: (u64, u64),
    ) -> Result<Self, LiveError> {
        Self::start_inner(config, params, Some((playback, range)))
    }

    fn start_inner(
        config: &LiveConfig,
        params: &crate::Params,
        playback: Option<(Arc<Playback>, (u64, u64))>,
    ) -> Result<Self, LiveError> {
        if !(config.rate.is_finite() && config.rate > 0.0) {
            return Err(LiveError::Rate(config.rate));
        }
        let bind = |message: String| LiveError::Bind {
            address: config.address.clone(),
            port: config.port,
            message,
        };
        if let Some(pin) = PIN_HOOK.get() {
            pin();
        }
        let runtime = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(1)
            .thread_name("cablerobot-live")
            .enable_all()
            .build()
            .map_err(LiveError::Runtime)?;
        // a context of its own: two instances in one process serve their own topics
        let ctx = Context::new();
        let layout = StateLayout::default();
        let channel = |topic: &str, schema: Schema| {
            raw_channel(&ctx, topic, schema).map_err(|e| bind(e.to_string()))
        };
        let state = channel(
            "/state",
            Schema::new(STATE_SCHEMA_NAME, "protobuf", layout.descriptor_set()),
        )?;
        let tf = channel(
            "/tf",
            foxglove_schema::<foxglove::messages::FrameTransforms>(),
        )?;
        let scene_channel = channel(
            "/scene",
            foxglove_schema::<foxglove::messages::SceneUpdate>(),
        )?;
        let log = channel("/log", foxglove_schema::<foxglove::messages::Log>())?;
        let mut server = WebSocketServer::new()
            .name("two-stage-cable-robot")
            .bind(config.address.clone(), config.port)
            .context(&ctx);
        if let Some((p, (start, end))) = &playback {
            server = server
                .capabilities([Capability::Time, Capability::PlaybackControl])
                .playback_time_range(*start, *end)
                .listener(p.clone());
        } else {
            server = server.capabilities([Capability::Time]);
        }
        let server = runtime
            .block_on(server.start())
            .map_err(|e| bind(e.to_string()))?;
        let port = server.port();
        Ok(Self {
            runtime: Some(runtime),
            server: Some(server),
            playback: playback.map(|(p, _)| p),
            _context: ctx,
            port,
            state,
            tf,
            scene_channel,
            log,
            interval: Duration::from_secs_f64(1.0 / config.rate),
            last: [None; 3],
            stale: [false; 3],
            skipped: [0; 3],
            epoch_ns: config.epoch_ns.max(1),
            layout,
            scene: SceneBuilder::new(
                &params.geometry,
                params.cable.tension_min,
                params.cable.tension_max,
            ),
            buf: Vec::with_capacity(4096),
        })
    }

    /// The port the server listens on.
    pub fn port(&self) -> u16 {
        self.port
    }

    /// Messages the throttle skipped, per topic of [`LIVE_TOPICS`].
    pub fn skipped(&self) -> [u64; 3] {
        self.skipped
    }

    /// Whether topic `k` of [`LIVE_TOPICS`] may be sent now (counting a skip if not).
    fn due(&mut self, k: usize, now: Instant) -> bool {
        let due = match self.last[k] {
            Some(t) if now.duration_since(t) < self.interval => {
                self.skipped[k] += 1;
                false
            }
            _ => {
                self.last[k] = Some(now);
                true
            }
        };
        self.stale[k] = !due;
        due
    }

    /// Sends the step's `/state`, and `/tf` with `/scene`, where the throttle lets them through
    /// and a client subscribes; the step's log time goes first, as a time message.
    pub fn publish_step(&mut self, o: &Outputs) {
        let now = Instant::now();
        let due = [self.due(0, now), self.due(1, now), self.due(2, now)];
        if due.iter().any(|d| *d) {
            self.send(o, due);
        }
    }

    /// Broadcasts the log time of `o`, then sends its topics of [`LIVE_TOPICS`] that `which`
    /// selects to the clients that subscribe.
    fn send(&mut self, o: &Outputs, which: [bool; 3]) {
        let t = log_time(self.epoch_ns, o.time);
        if let Some(p) = &self.playback {
            p.set_time(t);
        }
        if let Some(server) = &self.server {
            server.broadcast_time(t);
        }
        let meta = foxglove::PartialMetadata { log_time: Some(t) };
        let [state_due, tf_due, scene_due] = which;
        if state_due && self.state.has_sinks() {
            self.buf.clear();
            self.layout.encode(o, &mut self.buf);
            self.state.log_with_meta(&self.buf, meta);
        }
        let ts = scene::timestamp(t);
        if tf_due && self.tf.has_sinks() {
            self.buf.clear();
            if Encode::encode(&scene::frame_transforms(o, ts), &mut self.buf).is_ok() {
                self.tf.log_with_meta(&self.buf, meta);
            }
        }
        if scene_due && self.scene_channel.has_sinks() {
            self.buf.clear();
            if Encode::encode(&self.scene.scene_update(o, ts), &mut self.buf).is_ok() {
                self.scene_channel.log_with_meta(&self.buf, meta);
            }
        }
    }

    /// Sends the next scene in full (after a reset: a new run starts).
    pub fn fresh_scene(&mut self, params: &crate::Params) {
        self.scene = SceneBuilder::new(
            &params.geometry,
            params.cable.tension_min,
            params.cable.tension_max,
        );
        self.last = [None; 3];
        self.stale = [false; 3];
    }

    /// The end of a run whose last step is `last`: sends that step's topics that the throttle
    /// skipped (so that a viewer's last `/state` is the run's last step), tells the clients of
    /// a paced run that playback ended, and, while a client is connected, waits [`END_WAIT`]
    /// for the crate's threads to send what is queued. The view serves on (a reset may start
    /// another run); [`LiveView::stop`] stops it.
    pub fn end(&mut self, last: Option<&Outputs>) {
        if let Some(o) = last {
            if self.stale.iter().any(|s| *s) {
                self.send(o, self.stale);
                self.stale = [false; 3];
            }
        }
        let Some(server) = &self.server else {
            return;
        };
        if let Some(p) = &self.playback {
            p.end();
            server.broadcast_playback_state(Playback::state(&p.control(), None));
        }
        if server.client_count() > 0 {
            std::thread::sleep(END_WAIT);
        }
    }

    /// Sends a `/log` message (never throttled).
    pub fn publish_log(&mut self, time: f64, level: LogLevel, category: &str, text: &str) {
        if !self.log.has_sinks() {
            return;
        }
        let t = log_time(self.epoch_ns, time);
        let msg = log_record(t, level, category, text);
        self.buf.clear();
        if Encode::encode(&msg, &mut self.buf).is_ok() {
            self.log
                .log_with_meta(&self.buf, foxglove::PartialMetadata { log_time: Some(t) });
        }
    }

    /// Stops the server, closing its connections, and shuts its runtime down, joining its
    /// threads. Calling it again does nothing.
    pub fn stop(&mut self) {
        if let (Some(server), Some(runtime)) = (self.server.take(), self.runtime.as_ref()) {
            let shutdown = server.stop();
            // a client that does not read never takes its close frame: past STOP_WAIT the
            // handle is dropped, which aborts the server's tasks and drops their connections
            let _ =
                runtime.block_on(async { tokio::time::timeout(STOP_WAIT, shutdown.wait()).await });
        }
        if let Some(runtime) = self.runtime.take() {
            runtime.shutdown_timeout(Duration::from_secs(5));
        }
    }
}

impl Drop for LiveView {
    fn drop(&mut self) {
        self.stop();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(command: PlaybackCommand, speed: f32, id: &str) -> PlaybackControlRequest {
        PlaybackControlRequest {
            playback_command: command,
            playback_speed: speed,
            seek_time: None,
            request_id: id.into(),
        }
    }

    #[test]
    fn speeds_outside_the_range_are_clamped_and_not_a_number_keeps_the_speed() {
        let p = Playback::new(5.0);
        assert!(!p.requested());
        for (asked, applied) in [
            (20.0, 20.0),
            (0.0, 0.01),
            (-3.0, 0.01),
            (1e-21, 0.01),
            (f32::NEG_INFINITY, 0.01),
            (1e9, 1000.0),
            (f32::INFINITY, 1000.0),
            (f32::NAN, 1000.0),
        ] {
            let s = p
                .on_playback_control_request(request(PlaybackCommand::Play, asked, "x"))
                .unwrap();
            assert_eq!(s.playback_speed, applied, "asked {asked}");
            assert_eq!(p.speed(), f64::from(applied), "asked {asked}");
        }
        assert!(p.requested());
        // an out-of-range start is clamped too
        assert_eq!(Playback::new(0.0).speed(), f64::from(SPEED_RANGE.0));
    }

    #[test]
    fn the_last_request_wins_and_an_ended_run_says_so() {
        let p = Playback::new(1.0);
        let a = p
            .on_playback_control_request(request(PlaybackCommand::Pause, 2.0, "a"))
            .unwrap();
        assert_eq!((a.status, a.playback_speed), (PlaybackStatus::Paused, 2.0));
        let b = p
            .on_playback_control_request(request(PlaybackCommand::Play, 4.0, "b"))
            .unwrap();
        assert_eq!((b.status, b.playback_speed), (PlaybackStatus::Playing, 4.0));
        let c = p.control();
        assert!(!c.paused && c.speed == 4.0 && c.requested);
        p.set_time(42);
        p.end();
        let e = p
            .on_playback_control_request(request(PlaybackCommand::Pause, 8.0, "late"))
            .unwrap();
        assert_eq!(
            (e.status, e.current_time, e.playback_speed),
            (PlaybackStatus::Ended, 42, 4.0)
        );
    }
}
