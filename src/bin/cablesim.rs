//! `cablesim`: the native runner of the two-stage cable robot.
//!
//! ```text
//! cablesim run --scenario paper --out DIR
//! cablesim run --scenario FILE.toml --out DIR
//! ```
//!
//! Writes `DIR/trajectory.csv` (a `time` column and the FMU's output names) and prints a
//! summary: tension range, slack events and the steady tracking error.

use cablerobot::runner::scenario::{output_columns, output_values, Scenario};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

const USAGE: &str = "usage: cablesim run --scenario (paper | FILE.toml) --out DIR";

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cablesim: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = pico_args::Arguments::from_env();
    if args.contains(["-h", "--help"]) {
        println!("{USAGE}");
        return Ok(());
    }
    match args.subcommand()?.as_deref() {
        Some("run") => {}
        Some(other) => return Err(format!("unknown command {other:?}\n{USAGE}").into()),
        None => return Err(USAGE.into()),
    }
    let scenario_name: String = args.value_from_str("--scenario")?;
    let out: PathBuf = args.value_from_str("--out")?;
    let rest = args.finish();
    if !rest.is_empty() {
        return Err(format!("unexpected arguments {rest:?}\n{USAGE}").into());
    }
    let scenario = Scenario::load(&scenario_name)?;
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
    let mut shown = false;
    let mut values = Vec::new();
    let mut row = Vec::new();
    let mut write_error = None;
    let summary = scenario.run(|o| {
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
    })?;
    bar.finish_and_clear();
    if let Some(e) = write_error {
        return Err(csv_error(e).into());
    }
    writer.flush().map_err(&csv_error)?;
    let wall = started.elapsed().as_secs_f64();
    println!("scenario {}: {}", scenario.name, scenario.description);
    println!(
        "  simulated {:.1} s in {:.2} s ({:.0}x real time)",
        scenario.stop_time,
        wall,
        scenario.stop_time / wall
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
    println!("  wrote {}", csv_path.display());
    Ok(())
}
