//! Ship-to-ship transfer (`fixtures/ship-to-ship.toml`, core/src/runner/transfer.rs): a second ship
//! in the same sea, the set point on its deck expressed in A, held above the deck and lowered.

use cablerobot::euler::rotation_zyx;
use cablerobot::runner::scenario::{Motion, Scenario};
use cablerobot::sea::{Placement, SeaState, ShipMotion, ShipResponse};
use nalgebra::Vector3;
use std::path::Path;

const SHIPPED: &str = include_str!("../fixtures/ship-to-ship.toml");

/// The fixture with the task as it was before the governor, the hover choices and the contact:
/// the load following the deck in A (`hover` 0), the governor off, no contact (the set point
/// aims C's origin, and the load hovers at deck level once lowered). The tests of the set
/// point's geometry and of the task's sections pin that task; the shipped fixture holds the
/// load still in N with the governor on and sets the box down on the deck
/// (`the_fixture_follows_the_deck_and_lands`).
static FIXTURE: std::sync::LazyLock<String> = std::sync::LazyLock::new(|| {
    SHIPPED
        .replace("\nhover = 1\n", "\n")
        .replace("\"control.governor\" = 1\n", "")
        .lines()
        .filter(|l| !l.starts_with("\"contact."))
        .map(|l| format!("{l}\n"))
        .collect()
});

fn fixture() -> Scenario {
    Scenario::parse(&FIXTURE, Path::new("ship-to-ship.toml")).unwrap()
}

fn shipped() -> Scenario {
    Scenario::load("ship-to-ship").unwrap()
}

fn refused(text: &str) -> String {
    Scenario::parse(text, Path::new("s2s.toml"))
        .err()
        .unwrap_or_else(|| panic!("accepted:\n{text}"))
        .to_string()
}

/// A ship placed at the origin with heading 0 is the crane ship itself, bit for bit; placed
/// elsewhere, its heave is the wave surface at its own position, computed here from the
/// components' amplitudes and phases at the origin.
#[test]
fn a_placed_ship_sees_the_same_waves_at_its_own_position() {
    let sea = SeaState::sea_state_4();
    let follower = ShipResponse::wave_follower();
    let here = ShipMotion::new(&sea, &follower).unwrap();
    let origin = ShipMotion::placed(&sea, &follower, Placement::default()).unwrap();
    let at = Placement {
        north: 40.0,
        east: 30.0,
        heading: 0.3,
    };
    let there = ShipMotion::placed(&sea, &follower, at).unwrap();
    let beta = sea.heading;
    for t in [0.0, 3.7, 91.25, 600.5] {
        assert_eq!(here.at(t), origin.at(t));
        let eta: f64 = here
            .components()
            .iter()
            .map(|c| {
                let k = c.omega * c.omega / 9.81;
                c.amplitude
                    * (c.omega * t + k * (at.north * beta.cos() + at.east * beta.sin()) + c.phase)
                        .cos()
            })
            .sum();
        let m = there.at(t);
        // the wave follower's heave is the surface (heave up = -down), to its depth factor 1
        assert!(
            (-m.position.z - eta).abs() < 1e-9,
            "t = {t}: {} vs {eta}",
            -m.position.z
        );
        assert_eq!(
            (m.position.x, m.position.y, m.attitude.z),
            (40.0, 30.0, 0.3)
        );
    }
}

/// The set point in A is the deck point raised by the height, seen from the rotator: checked
/// against the receiver's own lever-arm kinematics (ShipMotion::with_point), and its rate
/// against the exact relative velocity R_A^T (v_q - v_A) - omega_A x x_c.
#[test]
fn the_set_point_is_the_deck_point_in_a_with_its_exact_rate() {
    let s = fixture();
    let transfer = s.transfer.as_ref().expect("a transfer");
    let Motion::Sea(crane) = &s.motion else {
        panic!("a sea rotator")
    };
    let deck_above = |h: f64| {
        transfer
            .receiver()
            .clone()
            .with_point(Vector3::new(0.0, -8.0, -3.0 - h))
            .unwrap()
    };
    for t in [0.0, 12.3, 45.0, 70.0, 100.0] {
        let h = transfer.height(t);
        let deck = deck_above(h).at(t);
        let a = cablerobot::rotator::RotatorFrame::new(&crane.at(t));
        let x_c = a.rotation.transpose() * (deck.position - a.motion.position);
        let sample = transfer.sample(t);
        let got = Vector3::new(sample.x[6], sample.x[7], sample.x[8]);
        assert!((got - x_c).norm() < 1e-9, "t = {t}: {got} vs {x_c}");
        // at rest the crane top is straight above the deck point, 25 - 3 - h below it in A
        assert!((x_c.z - (22.0 - h)).abs() < 3.0, "t = {t}: {x_c}");
        if !(60.0..=80.0).contains(&t) {
            // the height is constant here, so the deck point's own velocity is the target's
            let v =
                a.rotation.transpose() * (deck.velocity - a.motion.velocity) - a.omega.cross(&x_c);
            let got = Vector3::new(sample.v[6], sample.v[7], sample.v[8]);
            assert!((got - v).norm() < 1e-5, "t = {t}: {got} vs {v}");
        }
        // the spreader 4 m above the end-effector in A, level
        assert!((sample.x[8] - sample.x[2] - 4.0).abs() < 1e-12);
        assert_eq!((sample.x[3], sample.x[4]), (0.0, 0.0));
        // the end-effector turns with the deck relative to A
        let r_rel =
            a.rotation.transpose() * rotation_zyx(&transfer.receiver().reference_at(t).attitude);
        let psi = cablerobot::euler::euler_zyx(&r_rel);
        assert!((Vector3::new(sample.x[9], sample.x[10], sample.x[11]) - psi).norm() < 1e-12);
    }
}

/// The height profile: 2 m while holding, a smooth lowering over 20 s, the deck after it.
#[test]
fn the_load_holds_2_m_above_the_deck_then_lands() {
    let s = fixture();
    let t = s.transfer.as_ref().unwrap();
    assert_eq!(t.height(0.0), 2.0);
    assert_eq!(t.height(60.0), 2.0);
    assert!((t.height(70.0) - 1.0).abs() < 1e-12);
    assert_eq!(t.height(80.0), 0.0);
    assert_eq!(t.height(120.0), 0.0);
    let mut last = 2.0;
    for k in 0..=200 {
        let h = t.height(60.0 + 0.1 * k as f64);
        assert!(h <= last, "the lowering never rises");
        last = h;
    }
}

/// The fixture as shipped (the governor on, the load held still in N over the deck, the
/// contact on): control kept, the box's bottom (which the set point aims, 1 m below C's origin)
/// within 5 cm of the set point given after the first 10 s, and set down on the deck point:
/// touched at the lowering's end at the tracking error's rate (the quintic ends at zero rate),
/// seated with no re-hit and little slip, the run ended 30 s after seating, the box's bottom
/// within 5 cm of the deck point at the end.
///
/// Before the deck contact was on the load hovered at the deck point to the fixed
/// stop_time (120 s) and C's origin was compared: with the box, C's origin stays 1 m above it,
/// and the run ends at seating + 30 s (110.89 s).
#[test]
fn the_fixture_follows_the_deck_and_lands() {
    use cablerobot::plant::contact::ContactState;
    let s = shipped();
    let transfer = s.transfer.clone().unwrap();
    let aim = s.params.contact.bottom_centre();
    assert_eq!(aim, Vector3::new(0.0, 1.015, 1.0));
    let bottom = |o: &cablerobot::Outputs| {
        rotation_zyx(&Vector3::new(o.x[9], o.x[10], o.x[11])) * Vector3::new(0.0, 0.0, aim.z)
    };
    let mut worst = 0.0f64;
    let mut last = None;
    let mut seated_at = None;
    s.run(|o| {
        if o.time >= 10.0 {
            let e = o.given_error().fixed_rows::<3>(6).into_owned() + bottom(o);
            worst = worst.max(e.norm());
        }
        if seated_at.is_none() && o.contact.monitor.state == ContactState::Seated {
            seated_at = Some(o.time);
        }
        last = Some(*o);
    })
    .unwrap();
    assert!(worst < 0.05, "worst error of the box's bottom {worst} m");
    let o = last.unwrap();
    let seated_at = seated_at.expect("seated");
    let m = &o.contact.monitor;
    println!(
        "seated at {seated_at} s, impact {} m/s, {} re-hits, slip {} m, the run ended at {} s",
        m.impact_speed, m.rehits, m.slip, o.time
    );
    assert!((80.0..82.0).contains(&seated_at), "{seated_at}");
    assert!((o.time - (seated_at + 30.0)).abs() < 0.011, "{}", o.time);
    assert_eq!(m.state, ContactState::Seated);
    assert!(m.impact_speed < 0.01, "{}", m.impact_speed);
    assert_eq!(m.rehits, 0);
    assert!(m.slip < 0.02, "{}", m.slip);
    // the box's bottom in N against the deck point
    let Motion::Sea(crane) = &s.motion else {
        panic!()
    };
    let a = cablerobot::rotator::RotatorFrame::new(&crane.at(o.time));
    let c = a.motion.position + a.rotation * (Vector3::new(o.x[6], o.x[7], o.x[8]) + bottom(&o));
    let deck = transfer.target_in_n(o.time);
    assert!(
        (c - deck).norm() < 0.05,
        "landed {} m off",
        (c - deck).norm()
    );
}

/// Refused with the file's line and the key: unknown and missing keys, values that are not
/// finite, sections that need each other.
#[test]
fn bad_receiver_and_landing_sections_are_refused_by_line_and_key() {
    let e = refused(&FIXTURE.replace("east = 30.0", "east = 30.0\nbeam = 19.0"));
    assert!(e.contains("beam") && e.contains("line"), "{e}");
    let e = refused(&FIXTURE.replace("east = 30.0\n", ""));
    assert!(e.contains("east") && e.contains("receiver"), "{e}");
    let e = refused(&FIXTURE.replace("east = 30.0", "east = nan"));
    assert!(
        e.contains("east") && e.contains("line") && e.contains("finite"),
        "{e}"
    );
    let e = refused(&FIXTURE.replace("hold = 60.0", "hold = inf"));
    assert!(
        e.contains("hold") && e.contains("line") && e.contains("finite"),
        "{e}"
    );
    let e = refused(&FIXTURE.replace("deck = [0.0, -8.0, -3.0]", "deck = [0.0, -8.0, nan]"));
    assert!(e.contains("deck") && e.contains("finite"), "{e}");
    let e = refused(&FIXTURE.replace("lowering = 20.0", "lowering = 0.0"));
    assert!(e.contains("lowering = 0"), "{e}");
    let text = FIXTURE.replace(
        "heading = 0.0\n",
        "heading = 0.0\nresponse = { heave_period = 7.0, heave_damping = -0.5, roll_period = 11.0, roll_damping = 0.08, roll_slope_factor = 0.75, pitch_period = 6.5, pitch_damping = 0.5, draft = 6.0 }\n",
    );
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("response"))
        .unwrap();
    let e = refused(&text);
    assert!(
        e.contains("heave_damping") && e.contains(&format!("line {line}:")),
        "{e}"
    );
    let at = FIXTURE.find("[landing]").unwrap();
    let e = refused(&FIXTURE[..at]);
    assert!(e.contains("[receiver] needs a [landing]"), "{e}");
    let e = refused(
        &(FIXTURE.to_owned()
            + "\n[targets]\nspreader = [0, 0, 6, 0, 0, 0]\neffector = [0, 0, 10, 0, 0, 0]\n"),
    );
    assert!(e.contains("[targets] and [receiver]"), "{e}");
}

/// `design_sea = "motion"`: the controller's design sea is the crane top's own motion, and a
/// scenario that also gives it, or has no sea, is refused by name.
#[test]
fn the_design_sea_follows_the_crane_tops_motion() {
    let mut text = String::from("design_sea = \"motion\"\n");
    for line in FIXTURE.lines().filter(|l| !l.starts_with("\"sea.")) {
        text.push_str(line);
        text.push('\n');
    }
    let s = Scenario::parse(&text, Path::new("t.toml")).unwrap();
    let Motion::Sea(ship) = &s.motion else {
        panic!("a sea rotator")
    };
    let d = ship.design_sea();
    let sea = &s.params.control.laws.sliding_mode.sea;
    assert_eq!(sea.amplitude, d.amplitude);
    assert_eq!(sea.frequency, d.frequency);
    // lateral motion included: 25 m up, roll and pitch move the crane top sideways
    assert!(
        sea.amplitude[0] > 0.05 && sea.amplitude[1] > 0.05,
        "{sea:?}"
    );
    let e = refused(&format!("design_sea = \"motion\"\n{}", *FIXTURE));
    assert!(e.contains("sea.") && e.contains("design_sea"), "{e}");
    let e = refused(&text.replace("\"motion\"", "\"fixed\""));
    assert!(e.contains("design_sea") && e.contains("line 1"), "{e}");
}

/// The fixture's ships (the crane top [0, 22, -25], the receiver 30 m abeam, the deck point
/// [0, -8, -3] on it) in sea state 4, with the task `landing`.
fn sea_state_4_transfer(landing: cablerobot::transfer::Landing) -> cablerobot::transfer::Transfer {
    let sea = SeaState::sea_state_4();
    let r = ShipResponse::supply_vessel();
    let crane = ShipMotion::new(&sea, &r)
        .unwrap()
        .with_point(Vector3::new(0.0, 22.0, -25.0))
        .unwrap();
    let at = Placement {
        north: 0.0,
        east: 30.0,
        heading: 0.0,
    };
    let receiver = ShipMotion::placed(&sea, &r, at).unwrap();
    cablerobot::transfer::Transfer::with_parts(
        crane,
        receiver,
        Vector3::new(0.0, -8.0, -3.0),
        landing,
    )
    .unwrap()
}

/// The landing predictor (core/src/transfer/predictor.rs: AR(16) by least squares over the last
/// 60 s at 4 Hz) on sea state 4's relative deck motion, the deck point in A (`landing.hover` 0)
/// and in N (1) of [`sea_state_4_transfer`], over 20 minutes, a forecast every 2 s: its RMS
/// error 2, 5 and 8 s ahead against persistence's (the present value held), and that of the
/// vertical rate at the final descent's arrival (6.5 s), which strategy 1 judges by. At 2 s it
/// beats persistence on every axis, by far. The figures are docs/studies/landing/'s:
/// `cargo test --test suite ship_to_ship::the_landing_predictor -- --nocapture`.
#[test]
fn the_landing_predictor_beats_persistence_at_sea_state_4() {
    use cablerobot::transfer::predictor::{at_steps, ArModel, ORDER, STEP, WINDOW};
    use cablerobot::transfer::{Hover, Landing};
    let n = 4800;
    let arrival = Landing::default().final_arrival() / STEP;
    for hover in [Hover::Follow, Hover::Still] {
        let t = sea_state_4_transfer(Landing {
            hover,
            ..Landing::default()
        });
        let xs: Vec<Vector3<f64>> = (0..n).map(|k| t.relative_deck(k as f64 * STEP)).collect();
        let frame = if hover == Hover::Follow { "A" } else { "N" };
        for (axis, name) in ["x", "y", "z"].iter().enumerate() {
            let x: Vec<f64> = xs.iter().map(|v| v[axis]).collect();
            let mean = x.iter().sum::<f64>() / n as f64;
            let std = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
            let (mut ar, mut hold, mut rate, mut count) = ([0.0f64; 3], [0.0f64; 3], 0.0, 0.0);
            let mut k = WINDOW - 1;
            while k + 34 < n {
                let h = &x[k + 1 - WINDOW..=k];
                let f = ArModel::fit(h, ORDER).unwrap().forecast(h, 34);
                for (i, s) in [8usize, 20, 32].iter().enumerate() {
                    ar[i] += (f[s - 1] - x[k + s]).powi(2);
                    hold[i] += (x[k] - x[k + s]).powi(2);
                }
                let at = |s: f64| at_steps(x[k], &f, s);
                let forecast_rate = (at(arrival + 1.0) - at(arrival - 1.0)) / (2.0 * STEP);
                let j = arrival.round() as usize;
                let true_rate = (x[k + j + 1] - x[k + j - 1]) / (2.0 * STEP);
                rate += (forecast_rate - true_rate).powi(2);
                count += 1.0;
                k += 8;
            }
            let rms = |a: [f64; 3]| a.map(|v| (v / count).sqrt());
            let (ar, hold, rate) = (rms(ar), rms(hold), (rate / count).sqrt());
            println!(
                "deck.{name} in {frame} (std {std:.3} m): RMS error at 2, 5, 8 s: predictor {:.3} {:.3} {:.3} m, persistence {:.3} {:.3} {:.3} m; rate at arrival {rate:.3} m/s",
                ar[0], ar[1], ar[2], hold[0], hold[1], hold[2]
            );
            assert!(
                ar[0] < 0.2 * hold[0],
                "{name} in {frame}: {ar:?} vs {hold:?}"
            );
        }
    }
}

/// A receiver in pure heave, down = a sin(omega t + phase), under a crane ship at rest: strategy
/// 1 starts the final descent when the forecast says the deck will be at a crest or a trough
/// at arrival, so the set point reaches the deck within 10 % of a period of such a quiet
/// instant (where the relative vertical speed is zero); the same whether the planner is
/// advanced at every communication point or over the whole run at once, for either hover.
#[test]
fn strategy_1_reaches_the_deck_at_a_quiet_instant_of_a_sinusoidal_heave() {
    use cablerobot::rotator::{Sinusoid, SinusoidalMotion};
    use cablerobot::transfer::{Decision, Hover, Landing, Phase, Strategy, Transfer};
    let (a, period) = (0.5, 10.0);
    let omega = std::f64::consts::TAU / period;
    for hover in [Hover::Follow, Hover::Still] {
        for phase in [0.0, 1.0, 2.5, 4.0, 5.5] {
            let mut heave = SinusoidalMotion::default();
            heave.axes[2].push(Sinusoid {
                amplitude: a,
                omega,
                phase,
            });
            let crane = ShipMotion::sinusoidal(SinusoidalMotion::default()).unwrap();
            let receiver = ShipMotion::sinusoidal(heave).unwrap();
            let landing = Landing {
                hold: 50.0,
                hover,
                strategy: Strategy::Quiet,
                ..Landing::default()
            };
            let deck = Vector3::new(0.0, 10.0, -3.0);
            let mut t = Transfer::with_parts(crane, receiver, deck, landing).unwrap();
            let whole = t.planned(300.0);
            for k in 0..=30_000 {
                t.advance(k as f64 * 0.01);
            }
            let Decision::Descend(start) = t.landing().decision else {
                panic!("no descent: {:?}", t.landing().decision)
            };
            assert_eq!(whole.landing().decision, t.landing().decision);
            assert!(start >= t.landing().standby_from());
            let arrival = t.landing().landed_at();
            // the quiet instants: omega t + phase = pi/2 + n pi
            let n = ((omega * arrival + phase) / std::f64::consts::PI - 0.5).round();
            let quiet = ((n + 0.5) * std::f64::consts::PI - phase) / omega;
            println!(
                "{hover:?}, phase {phase}: descent from {start} s, on the deck at {arrival:.2} s, {:.3} s from the quiet instant {quiet:.2} s",
                arrival - quiet
            );
            assert!(
                (arrival - quiet).abs() <= 0.1 * period,
                "{arrival} vs {quiet}"
            );
            // the set point is on the deck point from then on, its phases those of the schedule
            let down = a * (omega * arrival + phase).sin();
            let on = t.target_in_n(arrival) - (deck + Vector3::new(0.0, 0.0, down));
            assert!(on.norm() < 1e-12, "{on}");
            // (a decision made as the wait begins leaves no hover: lowering to the standby, then
            // the final descent)
            let waited = start - 0.1 >= t.landing().standby_from();
            let before = [Phase::Lowering, Phase::Hover][usize::from(waited)];
            assert_eq!(t.phase(start - 0.1), before);
            assert_eq!(t.phase(start + 0.1), Phase::Lowering);
            assert_eq!(t.phase(arrival), Phase::Touchdown);
            assert_eq!(t.phase(arrival + 1.0), Phase::Seated);
            assert_eq!(t.gave_up(), None);
        }
    }
}

/// With no quiet moment possible (a closing speed the heave never gives), strategy 1 waits at
/// the standby height and gives up `wait_max` after the wait began: a failed operation,
/// reported by the task and by the runner's summary; the set point stays at the standby height.
#[test]
fn strategy_1_gives_up_after_its_wait() {
    use cablerobot::rotator::{Sinusoid, SinusoidalMotion};
    use cablerobot::transfer::{Landing, Phase, Strategy, Transfer};
    let mut heave = SinusoidalMotion::default();
    heave.axes[2].push(Sinusoid {
        amplitude: 0.5,
        omega: 0.6,
        phase: 0.0,
    });
    let crane = ShipMotion::sinusoidal(SinusoidalMotion::default()).unwrap();
    let receiver = ShipMotion::sinusoidal(heave).unwrap();
    let landing = Landing {
        strategy: Strategy::Quiet,
        impact_speed_min: 0.5,
        impact_speed_max: 0.6,
        wait_max: 30.0,
        ..Landing::default()
    };
    let t = Transfer::with_parts(crane, receiver, Vector3::new(0.0, 10.0, -3.0), landing)
        .unwrap()
        .planned(200.0);
    assert_eq!(t.gave_up(), Some(110.0));
    assert_eq!(t.landing().landed_at(), f64::INFINITY);
    assert_eq!((t.height(150.0), t.phase(150.0)), (0.5, Phase::Hover));

    // the fixture's task in the runner: the same wait, reported in the run's summary
    let text = FIXTURE.replace(
        "lowering = 20.0\n",
        "lowering = 10.0\nstrategy = 1\nimpact_speed_min = 5.0\nimpact_speed_max = 6.0\nwait_max = 20.0\n",
    )
    .replace("hold = 60.0", "hold = 10.0")
    .replace("stop_time = 120.0", "stop_time = 45.0");
    let s = Scenario::parse(&text, Path::new("wait.toml")).unwrap();
    let summary = s.run(|_| ()).unwrap();
    assert_eq!(summary.gave_up, Some(40.0));
}

/// Strategy 1 in the runner on the fixture's sea: the run's planner, advanced at every output
/// interval, decides as the whole run's schedule does (`Transfer::planned`); the run's set point
/// is that schedule's (its positions bit for bit; its rates but for the two difference steps
/// before the decision, which the run could not know yet), and the load comes down onto the
/// deck, the set point ending its closing blend (descent_speed BLEND / 2) below it.
#[test]
fn strategy_1_in_the_runner_follows_its_planned_schedule_and_lands() {
    let text = FIXTURE
        .replace("lowering = 20.0\n", "lowering = 10.0\nstrategy = 1\n")
        .replace("hold = 60.0", "hold = 30.0")
        .replace("stop_time = 120.0", "stop_time = 200.0");
    let s = Scenario::parse(&text, Path::new("quiet.toml")).unwrap();
    let planned = s.transfer.as_ref().unwrap().planned(s.stop_time);
    let start = planned.landing().descent_start().expect("a quiet moment");
    let landed = planned.landing().landed_at();
    println!("descent from {start} s, on the deck at {landed} s");
    let mut last: Option<cablerobot::Outputs> = None;
    s.run(|o| {
        // the set point the run handed the robot at the last output instant, extrapolated
        let prev = last.map_or(0.0, |l| l.time);
        if !(start - 0.07..start).contains(&prev) {
            let expected = cablerobot::sim::Targets {
                t0: prev,
                sample: planned.sample(prev),
            }
            .at(o.time);
            assert_eq!(o.target.x, expected.x, "t = {}", o.time);
            assert_eq!(o.target.v, expected.v, "t = {}", o.time);
        }
        last = Some(*o);
    })
    .unwrap();
    assert!(landed < 190.0);
    let o = last.unwrap();
    assert!(o.error.fixed_rows::<3>(6).norm() < 0.05);
    // the final descent meets the deck at its speed and comes to rest its closing blend below it
    let blend = 0.5 * planned.landing().descent_speed * cablerobot::transfer::BLEND;
    assert!((planned.height(o.time) + blend).abs() < 1e-12);
}

/// `landing.hover` 1 in sea state 4: while the deck stays below the clearance the set point is
/// still in N (to the bit; within a millimetre through A), above the deck point's mean position
/// at landing.height over its mean level; it never comes closer to the deck plane than the
/// clearance, and rises with the deck without a kink in its rate (second differences bounded);
/// the lowering then brings it onto the deck point, never below the deck.
#[test]
fn hover_1_holds_still_in_n_and_keeps_its_clearance() {
    use cablerobot::transfer::{Hover, Landing, GUARD_BLEND};
    let clearance = 1.6;
    let t = sea_state_4_transfer(Landing {
        hover: Hover::Still,
        hover_clearance: clearance,
        ..Landing::default()
    });
    let mean = t.mean_deck_point();
    assert_eq!(mean, Vector3::new(0.0, 22.0, -3.0));
    let still = mean - Vector3::new(0.0, 0.0, 2.0);
    let deck_height = |t_: f64, q: &Vector3<f64>| {
        let m = t.receiver().reference_at(t_);
        let r = rotation_zyx(&m.attitude);
        let p = m.position + r * Vector3::new(0.0, -8.0, -3.0);
        -r.column(2).dot(&(q - p))
    };
    let Motion::Sea(_) = &fixture().motion else {
        panic!()
    };
    let crane = ShipMotion::new(&SeaState::sea_state_4(), &ShipResponse::supply_vessel())
        .unwrap()
        .with_point(Vector3::new(0.0, 22.0, -25.0))
        .unwrap();
    let (mut held, mut lifted, mut worst_acc) = (0, 0, 0.0f64);
    let h = 1e-3;
    for k in 0..6000 {
        let time = 0.01 * k as f64;
        let q = t.target_in_n(time);
        let above = deck_height(time, &q);
        assert!(
            above >= clearance - 1e-9,
            "t = {time}: {above} m above the deck"
        );
        if deck_height(time, &still) - clearance >= GUARD_BLEND {
            held += 1;
            assert_eq!(q, still, "t = {time}");
            // through A, as the robot gets it
            let a = cablerobot::rotator::RotatorFrame::new(&crane.at(time));
            let x = t.pose(time);
            let n = a.motion.position + a.rotation * Vector3::new(x[6], x[7], x[8]);
            assert!(
                (n - still).norm() < 1e-3,
                "t = {time}: {}",
                (n - still).norm()
            );
        } else {
            lifted += 1;
        }
        let z = |s: f64| t.target_in_n(s).z;
        let acc = (z(time + h) - 2.0 * z(time) + z(time - h)) / (h * h);
        worst_acc = worst_acc.max(acc.abs());
    }
    println!("held still {held}, lifted {lifted} of 6000 instants; largest vertical acceleration {worst_acc:.3} m/s2");
    assert!(held > 1000 && lifted > 100, "{held} {lifted}");
    assert!(worst_acc < 2.0, "{worst_acc}");
    // the lowering: from the still hover onto the deck point, never below the deck
    for k in 0..=2000 {
        let time = 60.0 + 0.01 * k as f64;
        assert!(
            deck_height(time, &t.target_in_n(time)) >= -1e-9,
            "t = {time}"
        );
    }
    let m = t.receiver().reference_at(85.0);
    let p = m.position + rotation_zyx(&m.attitude) * Vector3::new(0.0, -8.0, -3.0);
    assert!((t.target_in_n(85.0) - p).norm() < 1e-9);
}

/// The scenario's `[landing]` takes the hover choice, the strategy, the profile and their
/// figures by the rows' names; a choice outside its list, a wait that is not finite or not
/// positive, a negative standby height and a speed that is not positive are refused by line,
/// key and range.
#[test]
fn the_scenario_takes_the_landing_choices_and_refuses_bad_ones() {
    use cablerobot::transfer::{Hover, Profile, Strategy};
    let text = FIXTURE.replace(
        "lowering = 20.0\n",
        "lowering = 20.0\nhover = 1\nhover_clearance = 0.8\nstrategy = 1\nprofile = 1\nstandby = 0.4\ndescent_speed = 0.06\nimpact_speed_min = 0.01\nimpact_speed_max = 0.1\nlateral_max = 0.2\nwait_max = 90.0\n",
    );
    let s = Scenario::parse(&text, Path::new("s2s.toml")).unwrap();
    let l = *s.transfer.as_ref().unwrap().landing();
    assert_eq!(
        (l.hover, l.strategy, l.profile),
        (Hover::Still, Strategy::Quiet, Profile::ConstantSpeed)
    );
    assert_eq!(
        [
            l.hover_clearance,
            l.standby,
            l.descent_speed,
            l.impact_speed_min,
            l.impact_speed_max,
            l.lateral_max,
            l.wait_max
        ],
        [0.8, 0.4, 0.06, 0.01, 0.1, 0.2, 90.0]
    );
    let line = |key: &str| 1 + text.lines().position(|l| l.starts_with(key)).unwrap();
    for (from, to, expected) in [
        (
            "hover = 1",
            "hover = 2",
            "[landing] hover = 2: must be an integer from 0 to 1",
        ),
        (
            "strategy = 1",
            "strategy = -1",
            "[landing] strategy = -1: must be an integer from 0 to 1",
        ),
        (
            "wait_max = 90.0",
            "wait_max = inf",
            "[landing] wait_max = inf: must be finite and positive",
        ),
        (
            "wait_max = 90.0",
            "wait_max = 0.0",
            "[landing] wait_max = 0.0: must be finite and positive",
        ),
        (
            "standby = 0.4",
            "standby = -0.5",
            "[landing] standby = -0.5: must be finite and at least 0",
        ),
        (
            "descent_speed = 0.06",
            "descent_speed = 0.0",
            "[landing] descent_speed = 0.0: must be finite and positive",
        ),
    ] {
        let key = from.split(' ').next().unwrap();
        let e = refused(&text.replace(from, to));
        assert!(
            e.contains(&format!("line {}: {expected}", line(key))),
            "{e}"
        );
    }
    let e = refused(&text.replace("standby = 0.4", "standby = 2.5"));
    assert!(
        e.contains("landing.standby = 2.5: must be at most landing.height = 2"),
        "{e}"
    );
}

/// ShipMotion through the C ABI: `landing.hover` outside {0, 1} is refused with fmi2Error, its
/// name, the value and the range; a wait of 0 s, which the XML's inclusive minimum lets
/// through, is refused at fmi2ExitInitializationMode by name, value and range; a wait that is
/// not finite at the set.
#[test]
fn shipmotion_refuses_a_hover_outside_its_list_and_a_wait_that_is_not_positive() {
    use crate::common::{api, Fmu, Kind, ERROR, OK};
    // each refusal leaves its instance in the Error state: one instance each
    let refusal = |set: &dyn Fn(&Fmu) -> i32| {
        let f = Fmu::new(Kind::Ship, "ship");
        assert_eq!(set(&f), ERROR);
        f.last_message()
    };
    let m = refusal(&|f| f.set_int("landing.hover", 2));
    assert!(
        m.contains("landing.hover = 2 is above its maximum 1"),
        "{m}"
    );
    let m = refusal(&|f| f.set_int("landing.strategy", -1));
    assert!(
        m.contains("landing.strategy = -1 is below its minimum 0"),
        "{m}"
    );
    let m = refusal(&|f| f.set_real(&["landing.wait_max"], &[f64::INFINITY]));
    assert!(m.contains("landing.wait_max = inf is not finite"), "{m}");
    let f = Fmu::new(Kind::Ship, "ship");
    assert_eq!(f.set_int("landing.hover", 1), OK);
    assert_eq!(f.set_bool("receiver.enabled", true), OK);
    assert_eq!(f.set_int("landing.strategy", 1), OK);
    assert_eq!(f.set_real(&["landing.wait_max"], &[0.0]), OK);
    unsafe {
        let api = api();
        assert_eq!((api.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!((api.fmi2EnterInitializationMode)(f.c), OK);
        assert_eq!((api.fmi2ExitInitializationMode)(f.c), ERROR);
    }
    let m = f.last_message();
    assert!(
        m.contains("landing.wait_max = 0: must be finite and positive"),
        "{m}"
    );
}

/// Strategy 1 on sea state 4, seeds 1-10, the fixture's ships: every seed finds a quiet moment
/// within the wait, and the deck's relative vertical speed at arrival (in the hold frame: what
/// a load held still there would meet) is on average smaller than at strategy 0's arrival;
/// with the load still in N (`hover` 1) by about half. The figures are docs/studies/landing/'s
/// (`-- --nocapture` prints them): the forecast 6.75 s ahead is far from exact at sea, so the
/// speed at arrival is not always within the limits the forecast was held to.
#[test]
fn strategy_1_arrives_at_quieter_moments_than_strategy_0_in_sea_state_4() {
    use cablerobot::transfer::{Hover, Landing, Strategy, Transfer};
    for hover in [Hover::Follow, Hover::Still] {
        let (mut quiet, mut at_once, mut waited, mut within) = (0.0, 0.0, 0.0f64, 0);
        for seed in 1..=10u64 {
            let sea = SeaState::sea_state_4().with_seed(seed);
            let r = ShipResponse::supply_vessel();
            let crane = ShipMotion::new(&sea, &r)
                .unwrap()
                .with_point(Vector3::new(0.0, 22.0, -25.0))
                .unwrap();
            let at = Placement {
                north: 0.0,
                east: 30.0,
                heading: 0.0,
            };
            let receiver = ShipMotion::placed(&sea, &r, at).unwrap();
            let landing = Landing {
                hover,
                strategy: Strategy::Quiet,
                ..Landing::default()
            };
            let t = Transfer::with_parts(crane, receiver, Vector3::new(0.0, -8.0, -3.0), landing)
                .unwrap()
                .planned(400.0);
            let rate = |x: f64| (t.relative_deck(x + 0.01).z - t.relative_deck(x - 0.01).z) / 0.02;
            let l = t.landing();
            let start = l.descent_start().expect("a quiet moment within the wait");
            waited = waited.max(start - l.standby_from());
            let closing = l.descent_speed - rate(l.landed_at());
            if (l.impact_speed_min..=l.impact_speed_max).contains(&closing) {
                within += 1;
            }
            quiet += rate(l.landed_at()).abs() / 10.0;
            at_once += rate(Landing::default().landed_at()).abs() / 10.0;
        }
        println!(
            "{hover:?}: mean |relative vertical speed| at arrival: strategy 1 {quiet:.3} m/s, strategy 0 {at_once:.3} m/s; closing speed within the limits {within} of 10; longest wait {waited:.2} s"
        );
        if hover == Hover::Still {
            assert!(quiet < 0.75 * at_once, "{quiet} vs {at_once}");
        }
    }
}

/// The task's constant-speed profile (`landing.profile` 1) on the shipped fixture (contact on,
/// the governor, the load held still in N) in calm water: the load meets the deck at the
/// descent's speed, `contact.impact_speed` within 1 % of it, and is seated without a re-hit;
/// lowered at once and with strategy 1 (which, with a still deck, descends as its wait begins).
#[test]
fn the_tasks_constant_speed_descent_touches_down_at_its_speed_in_calm_water() {
    for strategy in [0, 1] {
        let text = SHIPPED
            .replace("\nhs = 1.0\n", "\nhs = 0.0\n")
            .replace("stop_time = 120.0", "stop_time = 200.0")
            .replace(
                "\nhover = 1\n",
                &format!("\nhover = 1\nstrategy = {strategy}\nprofile = 1\n"),
            );
        let s = Scenario::parse(&text, Path::new("s2s-calm.toml")).unwrap();
        let v = s.transfer.as_ref().unwrap().landing().descent_speed;
        let mut last = None;
        s.run(|o| last = Some(o.contact.monitor)).unwrap();
        let m = last.unwrap();
        println!(
            "strategy {strategy}: impact {:.5} m/s at {v} m/s",
            m.impact_speed
        );
        assert!(
            (m.impact_speed / v - 1.0).abs() < 0.01,
            "strategy {strategy}: {} at {v}",
            m.impact_speed
        );
        assert!(m.was_seated && m.rehits == 0, "strategy {strategy}: {m:?}");
    }
}

/// Both landing strategies at the constant-speed profile on seeds 1-8 of sea state 4 (Hs 1.9 m,
/// Tp 8.8 s), with the deck's contact (the shipped fixture): the final descent has merged onto
/// the deck point by half its height ([`cablerobot::transfer::Landing::merge_at`]), so the load
/// follows the deck's heave at the touch and meets it at the descent's speed whatever the
/// deck does: within 4 % of it in every seed, either strategy, and seated without a re-hit.
///
/// What is left of the impact is the drives' lag: where the deck moves down in A at the touch
/// (away from the crane top), the load that follows it lags above and closes a little slower,
/// and where it rises, faster. The excess over the descent's speed falls with the deck's heave
/// rate in A at the touch, by 2.65 mm/s per m/s (least squares over the 16 touchdowns: the
/// test asks for 1-5 mm/s per m/s and at least 70 % of the variance). So waiting for a quiet moment changes the impact by the lag
/// at the instant it picks: it is never harder than lowering at once by more than 1 mm/s
/// (1.25 % of the speed) on these seeds, though not softer in every seed (docs/studies/landing/,
/// "The impact at the touch", for 40 seeds).
///
/// Before the merge, the set point still moved from the hold to the deck point at the touch
/// and the closing speed was about twice the descent's with the deck at its mean (0.13-0.16 m/s
/// lowered at once; waiting, 0.21 m/s on seed 3, its forecast 6.5 s ahead missing that wave).
#[test]
fn in_sea_state_4_both_strategies_touch_down_at_the_descent_speed() {
    // (the impact, the deck's heave rate in A at the touch)
    let impact = |seed: u64, strategy: u8| {
        let text = SHIPPED
            .replace("\nhs = 1.0\n", "\nhs = 1.9\n")
            .replace("\ntp = 7.5\n", "\ntp = 8.8\n")
            .replace("\nseed = 4\n", &format!("\nseed = {seed}\n"))
            .replace("stop_time = 120.0", "stop_time = 300.0")
            .replace(
                "\nhover = 1\n",
                &format!("\nhover = 1\nstrategy = {strategy}\nprofile = 1\n"),
            );
        let s = Scenario::parse(&text, Path::new("s2s-ss4.toml")).unwrap();
        let task = s.transfer.as_ref().unwrap();
        let v = task.landing().descent_speed;
        let mut last = None;
        let mut touch = None;
        s.run(|o| {
            if touch.is_none() && o.contact.monitor.impact_speed > 0.0 {
                touch = Some(o.time);
            }
            last = Some(o.contact.monitor)
        })
        .unwrap();
        let m = last.unwrap();
        assert!(
            (m.impact_speed / v - 1.0).abs() < 0.04,
            "seed {seed}, strategy {strategy}: {} at {v}",
            m.impact_speed
        );
        assert!(
            m.was_seated && m.rehits == 0,
            "seed {seed}, strategy {strategy}: {m:?}"
        );
        // the deck's heave rate in A (down positive) at the first output with a touch
        let heave = task.deck(touch.unwrap()).rate[2];
        (m.impact_speed, heave, v)
    };
    let mut points = Vec::new();
    for seed in 1..=8 {
        let (a, w) = (impact(seed, 0), impact(seed, 1));
        println!(
            "seed {seed}: impact {:.5} m/s at once (deck {:+.3} m/s in A), {:.5} m/s waiting ({:+.3} m/s)",
            a.0, a.1, w.0, w.1
        );
        assert!(
            w.0 < a.0 + 1e-3,
            "seed {seed}: {} waiting against {} at once",
            w.0,
            a.0
        );
        points.extend([a, w]);
    }
    // least squares of the excess over the descent's speed on the deck's heave rate in A
    let n = points.len() as f64;
    let mean = |f: &dyn Fn(&(f64, f64, f64)) -> f64| points.iter().map(f).sum::<f64>() / n;
    let (mx, my) = (mean(&|p| p.1), mean(&|p| p.0 - p.2));
    let sxy = mean(&|p| (p.1 - mx) * (p.0 - p.2 - my));
    let (sxx, syy) = (
        mean(&|p| (p.1 - mx).powi(2)),
        mean(&|p| (p.0 - p.2 - my).powi(2)),
    );
    let slope = sxy / sxx;
    let r2 = sxy * sxy / (sxx * syy);
    println!(
        "excess over the descent's speed: {:.2} mm/s per m/s of the deck's heave rate in A, R^2 {r2:.2}",
        slope * 1e3
    );
    assert!((-5e-3..-1e-3).contains(&slope), "slope {slope}");
    assert!(r2 > 0.7, "R^2 {r2}");
}
