//! The ship-to-ship task as a scenario file's text, built on a preset's robot: the reach tests'
//! (tests/reach_task.rs) and `cablesim reach`'s (tools/tests/cablesim.rs, which includes this
//! file by its path).

/// The container preset with the study's task in a sea of `hs` (m), `tp` (s), waves from
/// `heading` (degrees), `seed`, for `stop_time` s at 0.1 s; `winch.model` = `drives`, the
/// landing's `hold` and `lowering` (s) and `extra` parameter lines (in place of the preset's).
pub fn task(
    sea: (f64, f64, f64, u64),
    stop_time: f64,
    drives: u8,
    landing: (f64, f64),
    extra: &str,
) -> String {
    task_on(
        include_str!("../fixtures/container.toml"),
        sea,
        stop_time,
        drives,
        landing,
        extra,
    )
}

/// [`task`] on the robot of another scenario file's text.
pub fn task_on(
    fixture: &str,
    sea: (f64, f64, f64, u64),
    stop_time: f64,
    drives: u8,
    landing: (f64, f64),
    extra: &str,
) -> String {
    let (hs, tp, heading, seed) = sea;
    let mut text = String::from("design_sea = \"motion\"\n");
    let mut skip = false;
    for line in fixture.lines() {
        if line.starts_with('[') {
            skip = line == "[targets]";
        }
        let key = line.split(" = ").next().unwrap_or("");
        let dropped = line.starts_with("\"sea.")
            || line.starts_with("\"initial.")
            || line.starts_with("\"winch.model\"")
            || (key.starts_with('"') && extra.lines().any(|e| e.starts_with(key)));
        if skip || dropped {
            continue;
        }
        let line = match line.split(" = ").next() {
            Some("stop_time") => format!("stop_time = {stop_time:?}"),
            Some("output_interval") => "output_interval = 0.1".into(),
            Some("hs") => format!("hs = {hs:?}"),
            Some("tp") => format!("tp = {tp:?}"),
            Some("heading") => format!("heading = {:?}", heading.to_radians()),
            Some("seed") => format!("seed = {seed}"),
            _ => line.to_string(),
        };
        text.push_str(&line);
        text.push('\n');
        if line == "[params]" {
            text.push_str(&format!("\"winch.model\" = {drives}\n{extra}"));
        }
    }
    text.push_str(&format!(
        "\n[receiver]\nnorth = 0.0\neast = 30.0\nheading = 0.0\ndeck = [0.0, -8.0, -8.0]\n\n\
         [landing]\nheight = 2.0\nhold = {:?}\nlowering = {:?}\n",
        landing.0, landing.1
    ));
    text
}
