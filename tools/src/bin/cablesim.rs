//! `cablesim`: the native runner of the two-stage cable robot.
//!
//! ```text
//! cablesim run --scenario paper --out DIR
//! cablesim run --scenario FILE.toml --out DIR [--live [--live-port N] [--realtime X]]
//! cablesim reach --scenario (paper | FILE.toml) [--from S] [--json] [--out DIR]
//! ```
//!
//! Writes `DIR/trajectory.csv` (a `time` column and the FMU's output names) and
//! `DIR/summary.json` (see `cablerobot_core::runner::summary`), and prints a summary: tension
//! range, slack events and the steady tracking error. A run longer than a second shows a progress
//! bar on stderr when stderr is a terminal.
//!
//! With `--live` (or a scenario's `[live]` section) the run also serves the live view
//! (docs/live.md) on `ws://127.0.0.1:N` (`--live-port`, default 8765, 0 = a free one; the
//! address goes to stderr). It runs as fast as it can, or with `--realtime X` paced to X times
//! the wall clock so that a person can watch (X within 0.01-1000); the Foxglove app's playback
//! bar pauses it, plays it on and sets the pace (from a client's first request on, its speed,
//! clamped to 0.01-1000x, paces the run, also one started unpaced). At the end the view sends
//! the last step and "ended", and waits half a second for its clients before it stops. Files
//! are written as without it.
//!
//! `reach` runs the scenario without writing files and prints what the control law asks of the
//! cables from `--from` seconds on (default 10): the demanded wrench split into gravity, the
//! velocity terms and the feedback, what holding the set point in A and holding it at rest in N
//! would need, and whether the cables can give each (`cablerobot_core::runner::reach`); `--json`
//! prints the same figures as one JSON object.
//!
//! On a task whose set point moves (`[receiver]` and `[landing]`) `reach` runs no closed loop:
//! per output instant it checks the wrench the set point's own motion needs against the
//! cables' reach and, drives on, the quasi-static drive band, per phase of the task
//! (`cablerobot_core::runner::reach_task`). `--json` prints the figures as one JSON object;
//! `--out DIR` writes them to `DIR/reach.json`, the samples to `DIR/reach.csv` and a plot to
//! `DIR/reach.svg`. `--from` applies to a set point fixed in A only.
//!
//! Exit codes: 0 the run completed; 3 control was lost (the simulation's step failed: the
//! summary and the trajectory up to that instant are written, and the summary says why);
//! 2 bad input (usage, scenario file, parameters); 1 any other failure (e.g. writing files).

#![forbid(unsafe_code)]

use cablerobot_core::log::live::{is_loopback, LiveConfig, LiveView, Playback, SPEED_RANGE};
use cablerobot_core::plant::RelativeState;
use cablerobot_core::rotator::RotatorTrajectory;
use cablerobot_core::runner::reach::{PartStats, ReachBuilder, ReachSummary};
use cablerobot_core::runner::reach_task::{samples_csv, samples_svg, task_reach};
use cablerobot_core::runner::scenario::{
    output_columns, output_values, LiveSpec, Motion, Scenario, ScenarioError,
};
use cablerobot_core::runner::summary::{CoreInfo, SummaryBuilder};
use cablerobot_core::StepError;
use cablerobot_fmi::fmi::{registry, robot};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::time::{Duration, Instant};

const USAGE: &str = "usage: cablesim run --scenario (paper | FILE.toml) --out DIR [--live [--live-port N] [--realtime X]]\n       cablesim reach --scenario (paper | FILE.toml) [--from S] [--json] [--out DIR]";

/// Exit code of a run that lost control.
const CONTROL_LOST: u8 = 3;
/// Exit code of bad input.
const BAD_INPUT: u8 = 2;

/// This build's version and the robot FMU's GUID, for the summary.
fn core_info() -> CoreInfo {
    let guid = registry::find_by_identifier(robot::MODEL_IDENTIFIER)
        .map(|e| (e.info)().guid.clone())
        .unwrap_or_default();
    CoreInfo {
        version: env!("CARGO_PKG_VERSION").to_string(),
        guid,
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("cablesim: {e}");
            // usage and scenario errors are bad input; the rest (files) tool failures
            let bad_input =
                e.is::<pico_args::Error>() || e.is::<ScenarioError>() || e.is::<BadInput>();
            ExitCode::from(if bad_input { BAD_INPUT } else { 1 })
        }
    }
}

/// A usage error.
#[derive(Debug)]
struct BadInput(String);

impl std::fmt::Display for BadInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for BadInput {}

/// A step error that means the robot is out of control, not that the input was bad.
fn is_loss_of_control(e: &ScenarioError) -> bool {
    matches!(e, ScenarioError::Step(s) if is_loss_of_control_step(s))
}

/// [`is_loss_of_control`] of the simulation's error.
fn is_loss_of_control_step(e: &StepError) -> bool {
    matches!(
        e,
        StepError::Geometry { .. } | StepError::NonFiniteState { .. }
    )
}

fn run() -> Result<ExitCode, Box<dyn std::error::Error>> {
    let mut args = pico_args::Arguments::from_env();
    if args.contains(["-h", "--help"]) {
        println!("{USAGE}");
        return Ok(ExitCode::SUCCESS);
    }
    match args.subcommand()?.as_deref() {
        Some("run") => {}
        Some("reach") => return reach(args),
        Some(other) => return Err(BadInput(format!("unknown command {other:?}\n{USAGE}")).into()),
        None => return Err(BadInput(USAGE.into()).into()),
    }
    let scenario_name: String = args.value_from_str("--scenario")?;
    let out: PathBuf = args.value_from_str("--out")?;
    let live = args.contains("--live");
    let live_port: Option<u16> = args.opt_value_from_str("--live-port")?;
    let realtime: Option<f64> = args.opt_value_from_str("--realtime")?;
    let rest = args.finish();
    if !rest.is_empty() {
        return Err(BadInput(format!("unexpected arguments {rest:?}\n{USAGE}")).into());
    }
    let scenario = Scenario::load(&scenario_name)?;
    // the scenario's [live] section, the flags over it
    let mut spec = scenario.live.clone();
    spec.enabled |= live;
    spec.port = live_port.unwrap_or(spec.port);
    spec.realtime = realtime.or(spec.realtime);
    let (least, most) = (f64::from(SPEED_RANGE.0), f64::from(SPEED_RANGE.1));
    if let Some(x) = spec.realtime.filter(|x| !(*x >= least && *x <= most)) {
        return Err(BadInput(format!(
            "--realtime {x} (or the scenario's live.realtime): a factor of real time from {} to {}",
            SPEED_RANGE.0, SPEED_RANGE.1
        ))
        .into());
    }
    let mut pacer = if spec.enabled {
        Some(Pacer::start(&scenario, &spec)?)
    } else {
        None
    };
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv_path = out.join("trajectory.csv");
    let csv_error = |e: std::io::Error| format!("{}: {e}", csv_path.display());
    // plain comma-separated numbers: no field needs quoting, and formatting the rows is most of
    // a 1 ms-output run's time
    let mut writer =
        BufWriter::with_capacity(1 << 16, File::create(&csv_path).map_err(&csv_error)?);
    writeln!(writer, "time,{}", output_columns().join(",")).map_err(&csv_error)?;

    // the bar appears only when the run takes longer than a second
    let bar = ProgressBar::with_draw_target(
        Some((scenario.stop_time * 1000.0) as u64),
        ProgressDrawTarget::hidden(),
    );
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ms simulated, eta {eta}")?
            .progress_chars("=> "),
    );
    bar.set_message(scenario.name.clone());
    let started = Instant::now();
    // hidden unless stderr is a terminal: a campaign's log gets no bar
    let mut shown = !std::io::stderr().is_terminal();
    let seed = match &scenario.motion {
        Motion::Sea(m) => m.sea_state().map(|s| s.seed),
        _ => None,
    };
    let mut summary_builder =
        SummaryBuilder::new(&scenario.name, &scenario.params, scenario.stop_time)
            .seed(seed)
            .task(
                scenario
                    .transfer
                    .as_ref()
                    .map(|t| *t.planned(scenario.stop_time).landing()),
            )
            .core(core_info());
    let mut values = Vec::new();
    let mut row = Vec::new();
    let mut write_error = None;
    let result = scenario.run(|o| {
        summary_builder.record(o);
        if let Some(deck) = scenario.deck_at(o.time) {
            summary_builder.record_deck(o, &deck.frame_at(o.time));
        }
        if write_error.is_some() {
            return;
        }
        output_values(o, &mut values);
        // shortest representation that reads back to the same bits
        let mut buf = ryu::Buffer::new();
        row.clear();
        row.extend_from_slice(buf.format(o.time).as_bytes());
        for &v in &values {
            row.push(b',');
            row.extend_from_slice(buf.format(v).as_bytes());
        }
        row.push(b'\n');
        if let Err(e) = writer.write_all(&row) {
            write_error = Some(e);
        }
        if !shown && started.elapsed() > Duration::from_secs(1) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            shown = true;
        }
        bar.set_position((o.time * 1000.0) as u64);
        if let Some(p) = pacer.as_mut() {
            p.step(o);
        }
    });
    if let Some(p) = pacer.as_mut() {
        p.finish();
    }
    drop(pacer);
    bar.finish_and_clear();
    if let Some(e) = write_error {
        return Err(csv_error(e).into());
    }
    writer.flush().map_err(&csv_error)?;
    let lost = match &result {
        Err(ScenarioError::Step(e)) if is_loss_of_control_step(e) => {
            summary_builder.lost_control_by(e);
            true
        }
        _ => false,
    };
    if let Ok(s) = &result {
        summary_builder.gave_up(s.gave_up);
    }
    let summary_path = out.join("summary.json");
    std::fs::write(&summary_path, summary_builder.finish().to_json())
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    if lost {
        eprintln!("cablesim: control lost: {}", result.unwrap_err());
        println!(
            "  wrote {} and {}",
            csv_path.display(),
            summary_path.display()
        );
        return Ok(ExitCode::from(CONTROL_LOST));
    }
    let summary = result?;
    let wall = started.elapsed().as_secs_f64();
    println!("scenario {}: {}", scenario.name, scenario.description);
    println!(
        "  simulated {:.1} s in {:.2} s ({:.0}x real time)",
        scenario.stop_time,
        wall,
        scenario.stop_time / wall
    );
    println!(
        "  solver: {} steps, {} rejected",
        summary.steps, summary.rejected
    );
    println!(
        "  tension: min {:.1} N, max {:.1} N; slack events: {}{}",
        summary.tension_min,
        summary.tension_max,
        summary.slack_events,
        summary
            .last_slack
            .map(|t| format!(" (the last at t = {t:.3} s)"))
            .unwrap_or_default()
    );
    println!(
        "  steady tracking error (t >= {:.1} s): max {:.2} mm, RMS of the end-effector {:.2} mm",
        summary.settle_time,
        summary.steady_error_max * 1e3,
        summary.steady_error_rms * 1e3
    );
    if let Some(t) = summary.gave_up {
        println!(
            "  landing: gave up at t = {t:.2} s, no quiet moment within landing.wait_max: a failed operation"
        );
    }
    println!(
        "  wrote {} and {}",
        csv_path.display(),
        summary_path.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The live view of a run and its pace: simulation time follows the wall clock at the speed
/// the playback bar sets, and stands while it is paused.
struct Pacer {
    view: LiveView,
    playback: Arc<Playback>,
    /// `--realtime` (`None`: as fast as possible), until a client asks for a speed.
    realtime: Option<f64>,
    /// Wall-clock instant and simulation time of the last change of pace, and the speed since
    /// (`None`: as fast as possible).
    anchor: (Instant, f64, Option<f64>),
    /// The last step, sent at the end whatever the throttle said.
    last: Option<cablerobot_core::Outputs>,
}

impl Pacer {
    fn start(scenario: &Scenario, spec: &LiveSpec) -> Result<Self, Box<dyn std::error::Error>> {
        let epoch_ns = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(1, |d| d.as_nanos() as u64);
        let config = LiveConfig {
            address: spec.address.clone(),
            port: spec.port,
            rate: spec.rate,
            epoch_ns,
        };
        if !is_loopback(&spec.address) {
            eprintln!(
                "cablesim: warning: the live view's address {} is not a loopback address: it is open to other machines, without authentication",
                spec.address
            );
        }
        let playback = Playback::new(spec.realtime.unwrap_or(1.0) as f32);
        let end = epoch_ns + (scenario.stop_time * 1e9) as u64;
        let view = LiveView::start_with_playback(
            &config,
            &scenario.params,
            playback.clone(),
            (epoch_ns, end),
        )
        .map_err(|e| BadInput(e.to_string()))?;
        eprintln!(
            "cablesim: live view: ws://{}:{} (Foxglove WebSocket; the playback bar plays, pauses and sets the speed)",
            spec.address,
            view.port()
        );
        Ok(Self {
            view,
            anchor: (Instant::now(), 0.0, spec.realtime),
            realtime: spec.realtime,
            playback,
            last: None,
        })
    }

    /// Sends the outputs `o` and waits until the wall clock reaches their time, at the pace
    /// asked for.
    fn step(&mut self, o: &cablerobot_core::Outputs) {
        self.view.publish_step(o);
        self.last = Some(*o);
        loop {
            let (wall0, sim0, speed) = self.anchor;
            let control = self.playback.control();
            if control.paused {
                std::thread::sleep(Duration::from_millis(10));
                // resume from here
                self.anchor = (Instant::now(), o.time, speed);
                continue;
            }
            // from a client's first request on, its speed sets the pace
            let asked = if control.requested {
                Some(f64::from(control.speed))
            } else {
                self.realtime
            };
            if asked != speed {
                // where the old pace has got to, on at the new one
                let now = Instant::now();
                let at = speed.map_or(o.time, |v| {
                    sim0 + now.duration_since(wall0).as_secs_f64() * v
                });
                self.anchor = (now, at.min(o.time), asked);
                continue;
            }
            let Some(speed) = speed else {
                return;
            };
            // the wall-clock seconds until the step's time (the speed is at least SPEED_RANGE.0),
            // slept in slices of at most 10 ms that look at the playback bar again
            let wait = (o.time - sim0) / speed - wall0.elapsed().as_secs_f64();
            if wait.is_nan() || wait <= 0.0 {
                return;
            }
            std::thread::sleep(Duration::from_secs_f64(wait.min(0.01)));
        }
    }

    /// The end of the run: the last step whatever the throttle said, "ended" to the clients,
    /// and the wait for them ([`LiveView::end`]).
    fn finish(&mut self) {
        self.view.end(self.last.as_ref());
    }
}

/// `cablesim reach`: the figures of [`ReachBuilder`] for a scenario.
fn reach(mut args: pico_args::Arguments) -> Result<ExitCode, Box<dyn std::error::Error>> {
    let scenario_name: String = args.value_from_str("--scenario")?;
    let from_arg: Option<f64> = args.opt_value_from_str("--from")?;
    let from = from_arg.unwrap_or(10.0);
    let json = args.contains("--json");
    let out: Option<PathBuf> = args.opt_value_from_str("--out")?;
    let rest = args.finish();
    if !rest.is_empty() {
        return Err(BadInput(format!("unexpected arguments {rest:?}\n{USAGE}")).into());
    }
    let scenario = Scenario::load(&scenario_name)?;
    if scenario.transfer.is_some() {
        if from_arg.is_some() {
            return Err(BadInput(format!(
                "{scenario_name}: --from applies to a set point fixed in A; a task is checked from t = 0, per phase"
            ))
            .into());
        }
        return reach_along_task(&scenario, json, out);
    }
    if out.is_some() {
        return Err(BadInput(format!(
            "{scenario_name}: --out writes the figures along a task ([receiver] and [landing]); this set point is fixed in A"
        ))
        .into());
    }
    // A's mean position over the counted samples: where the N-fixed target is anchored
    let n = (scenario.stop_time / scenario.output_interval).floor() as u64;
    let (mut sum, mut count) = (nalgebra::Vector3::zeros(), 0.0);
    for k in 0..=n {
        let t = k as f64 * scenario.output_interval;
        if t >= from {
            sum += scenario.motion.at(t).position;
            count += 1.0;
        }
    }
    let mean = if count > 0.0 { sum / count } else { sum };
    let mut builder = ReachBuilder::new(&scenario.params, from, mean)
        .ok_or_else(|| BadInput("the controller cannot be built from these parameters".into()))?;
    let result = scenario.run(|o| {
        let rel = RelativeState {
            x: o.x,
            x_dot: o.x_dot,
        };
        builder.record(o.time, &rel, &o.rotator, &o.target);
    });
    let lost = match &result {
        Err(e) if is_loss_of_control(e) => Some(e.to_string()),
        Err(_) => return Err(result.unwrap_err().into()),
        Ok(_) => None,
    };
    let s = builder.finish();
    if json {
        let mut v = serde_json::to_value(s)?;
        v["scenario"] = serde_json::Value::from(scenario.name.clone());
        v["control_lost"] = serde_json::to_value(&lost)?;
        println!("{v}");
        return Ok(ExitCode::SUCCESS);
    }
    print_reach(&scenario, from, &s, lost.as_deref());
    Ok(ExitCode::SUCCESS)
}

/// `cablesim reach` on a task: [`task_reach`], printed, as JSON, or written to `out`.
fn reach_along_task(
    scenario: &Scenario,
    json: bool,
    out: Option<PathBuf>,
) -> Result<ExitCode, Box<dyn std::error::Error>> {
    let started = Instant::now();
    let (report, samples) =
        task_reach(scenario).map_err(|e| BadInput(format!("{}: {e}", scenario.name)))?;
    let mut v = serde_json::to_value(&report)?;
    v["compute_seconds"] = serde_json::Value::from(started.elapsed().as_secs_f64());
    if let Some(dir) = &out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for (name, text) in [
            ("reach.json", serde_json::to_string_pretty(&v)? + "\n"),
            (
                "reach.csv",
                samples_csv(&samples, report.drive_limits.as_ref()),
            ),
            ("reach.svg", samples_svg(&report, &samples)),
        ] {
            let path = dir.join(name);
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    if json {
        println!("{v}");
        return Ok(ExitCode::SUCCESS);
    }
    println!("scenario {}: {}", scenario.name, scenario.description);
    println!(
        "  reach along the task: {} samples every {} s; tensions within [{:.0}, {:.0}] N (margin {:.0} N){}",
        report.samples,
        report.interval,
        report.bounds[0],
        report.bounds[1],
        report.margin,
        if report.drive_limits.is_some() { "; drives on: the quasi-static drive band" } else { "" }
    );
    for p in report.phases.iter().chain(std::iter::once(&report.judged)) {
        if p.samples == 0 {
            continue;
        }
        let bind = |b: &[cablerobot_core::runner::reach_task::Binding]| {
            b.iter()
                .take(4)
                .map(|b| format!("{} {}", b.cable, b.limit))
                .collect::<Vec<_>>()
                .join(", ")
        };
        println!(
            "  {:<10}{} {:>6.1}-{:>6.1} s: out of reach {:>5.1} % (least margin {:.0} N, residual max {:.0} N{}{})",
            p.name,
            if p.judged { "*" } else { " " },
            p.from.unwrap_or(0.0),
            p.to.unwrap_or(0.0),
            100.0 * p.wrench.infeasible_share,
            p.wrench.least_margin,
            p.wrench.residual_max,
            p.wrench
                .first_infeasible
                .map(|t| format!(", first at {t:.2} s"))
                .unwrap_or_default(),
            if p.wrench.binding.is_empty() { String::new() } else { format!("; binding: {}", bind(&p.wrench.binding)) }
        );
        if let Some(d) = &p.drives {
            println!(
                "  {:<10}  drive band: out {:>5.1} % (speed {:.2}, torque {:.2}, power {:.2} of the limits{})",
                "",
                100.0 * d.infeasible_share,
                d.speed_ratio_max,
                d.torque_ratio_max,
                d.power_ratio_max,
                if d.binding.is_empty() { String::new() } else { format!("; binding: {}", bind(&d.binding)) }
            );
        }
    }
    println!("  (* judged phases)");
    if let Some(dir) = &out {
        println!(
            "  wrote reach.json, reach.csv and reach.svg in {}",
            dir.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// The human-readable figures of `cablesim reach`.
fn print_reach(scenario: &Scenario, from: f64, s: &ReachSummary, lost: Option<&str>) {
    println!("scenario {}: {}", scenario.name, scenario.description);
    if let Some(e) = lost {
        println!("  control lost: {e} (figures up to there)");
    }
    println!(
        "  {} samples from t = {from} s; end-effector error max {:.1} mm",
        s.samples,
        s.effector_error_max * 1e3
    );
    let rows = [
        "B x (N)",
        "B y (N)",
        "B z (N)",
        "B mx (N m)",
        "B my (N m)",
        "B mz (N m)",
        "C x (N)",
        "C y (N)",
        "C z (N)",
        "C mx (N m)",
        "C my (N m)",
        "C mz (N m)",
    ];
    println!(
        "  the demanded wrench by part, max |w| (RMS), and what holding in A needs beyond gravity:"
    );
    println!(
        "  {:<11} {:>17} {:>17} {:>17} {:>17} | {:>17} | gain k",
        "row", "gravity", "velocity", "feedback", "demand", "follow A"
    );
    let cell = |p: &PartStats, i: usize| format!("{:.0} ({:.0})", p.max_abs[i], p.rms[i]);
    for (i, row) in rows.iter().enumerate() {
        println!(
            "  {:<11} {:>17} {:>17} {:>17} {:>17} | {:>17} | {:.2}",
            row,
            cell(&s.gravity, i),
            cell(&s.velocity, i),
            cell(&s.feedback, i),
            cell(&s.demand, i),
            cell(&s.follow, i),
            s.gains[i]
        );
    }
    println!(
        "  end-effector force norm, max: gravity {:.0} N, feedback {:.0} N, demand {:.0} N, follow A {:.0} N",
        s.gravity.effector_force_max,
        s.feedback.effector_force_max,
        s.demand.effector_force_max,
        s.follow.effector_force_max
    );
    println!("  within the end-effector's reach (its six cables within the bounds):");
    for (what, r) in [
        ("the demand", &s.demand_reach),
        ("holding the set point in A", &s.hold_a_reach),
        ("holding it at rest in N", &s.hold_n_reach),
    ] {
        println!(
            "    {what:<28} {:>6.1} % of samples; least cable tension {:>8.1} N; least violation (effector force residual) max {:.1} N",
            100.0 * r.reachable_share,
            r.least_tension,
            r.residual_max
        );
    }
    println!(
        "  holding in A within reach of all twelve cables: {:.1} % of samples; with the spreader moved sideways by up to {:.2} m: {:.1} % (least margin {:.1} N)",
        100.0 * s.hold_a_all_share,
        s.hold_a_offset_max,
        100.0 * s.hold_a_offset_share,
        s.hold_a_offset_margin_min
    );
    println!(
        "  holding in A with the spreader leaned (control.spreader_lean_x, _y) within reach of all twelve cables: {:.1} % of samples",
        100.0 * s.hold_a_leaned_share
    );
    println!(
        "  holding in N within reach of all twelve cables: {:.1} % of samples",
        100.0 * s.hold_n_all_share
    );
    println!(
        "  reach ratio of holding in A: least {:.2}, below 1 in {:.1} % of samples; holding in N moves the end-effector up to {:.2} m relative to A",
        s.hold_a_ratio_min,
        100.0 * s.hold_a_ratio_below_one,
        s.hold_n_excursion_max
    );
}
