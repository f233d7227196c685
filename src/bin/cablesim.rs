//! `cablesim`: the native runner of the two-stage cable robot.
//!
//! ```text
//! cablesim run --scenario paper --out DIR
//! cablesim run --scenario FILE.toml --out DIR
//! ```
//!
//! Writes `DIR/trajectory.csv` (a `time` column and the FMU's output names) and
//! `DIR/summary.json` (see `cablerobot::runner::summary`), and prints a summary: tension range, slack
//! events and the steady tracking error. A run longer than a second shows a progress bar on
//! stderr when stderr is a terminal.
//!
//! Exit codes: 0 the run completed; 3 control was lost (the simulation's step failed: the
//! summary and the trajectory up to that instant are written, and the summary says why);
//! 2 bad input (usage, scenario file, parameters); 1 any other failure (e.g. writing files).

use cablerobot::runner::scenario::{
    output_columns, output_values, Motion, Scenario, ScenarioError,
};
use cablerobot::runner::summary::SummaryBuilder;
use cablerobot::StepError;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

const USAGE: &str = "usage: cablesim run --scenario (paper | FILE.toml) --out DIR";

/// Exit code of a run that lost control.
const CONTROL_LOST: u8 = 3;
/// Exit code of bad input.
const BAD_INPUT: u8 = 2;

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
    matches!(
        e,
        ScenarioError::Step(StepError::Geometry { .. } | StepError::NonFiniteState { .. })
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
        Some(other) => return Err(BadInput(format!("unknown command {other:?}\n{USAGE}")).into()),
        None => return Err(BadInput(USAGE.into()).into()),
    }
    let scenario_name: String = args.value_from_str("--scenario")?;
    let out: PathBuf = args.value_from_str("--out")?;
    let rest = args.finish();
    if !rest.is_empty() {
        return Err(BadInput(format!("unexpected arguments {rest:?}\n{USAGE}")).into());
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
    // hidden unless stderr is a terminal: a campaign's log gets no bar
    let mut shown = !std::io::stderr().is_terminal();
    let seed = match &scenario.motion {
        Motion::Sea(m) => m.sea_state().map(|s| s.seed),
        _ => None,
    };
    let mut summary_builder =
        SummaryBuilder::new(&scenario.name, &scenario.params, scenario.stop_time).seed(seed);
    let mut values = Vec::new();
    let mut row = Vec::new();
    let mut write_error = None;
    let result = scenario.run(|o| {
        summary_builder.record(o);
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
    });
    bar.finish_and_clear();
    if let Some(e) = write_error {
        return Err(csv_error(e).into());
    }
    writer.flush().map_err(&csv_error)?;
    let lost = match &result {
        Err(e) if is_loss_of_control(e) => {
            summary_builder.lost_control(e.to_string());
            true
        }
        _ => false,
    };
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
    println!(
        "  wrote {} and {}",
        csv_path.display(),
        summary_path.display()
    );
    Ok(ExitCode::SUCCESS)
}
