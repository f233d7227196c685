//! The load's contact with the receiving deck (core/src/plant/contact.rs; docs/model.md, "Contact
//! with the deck"), tested as physics: a free drop and its bounce against the Hunt-Crossley
//! law's own restitution, stick and slide on a tilted deck, the monitor and the FMU state in the
//! closed loop, contact off bit for bit, and the refusals.
//!
//! Every contact figure here is an assumption of the test (no source for a steel deck with
//! timber dunnage could be cited): the law's stiffness, exponent and damping are chosen so that
//! the paper's 500 kg end-effector sinks a few millimetres, and the friction coefficient is
//! 0.4, within the 0.2-0.6 commonly given for steel on dry wood.

use cablerobot::deck::DeckMotion;
use cablerobot::euler::rotation_zyx;
use cablerobot::params::{paper_set_point, ContactConfig, ContactModel, Method, Params};
use cablerobot::plant::contact::{
    hunt_crossley_rebound_speed, ContactMonitor, ContactState, DeckPlane, StickPoints, CORNERS,
};
use cablerobot::plant::kinematics::Vector12;
use cablerobot::plant::{Plant, PlantState, StateVector};
use cablerobot::rotator::{RotatorFrame, RotatorMotion, RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};
use nalgebra::{Matrix3, Vector3};

/// A box that fits the paper's end-effector (its pulleys span x +-1.03 m, y -1.01..3.04 m):
/// 2 x 4 x 1 m, its top at C's origin, centred on the pulleys along y; the normal law's figures
/// are the test's assumptions (module doc).
fn paper_box(stiffness: f64, damping: f64, friction: f64) -> ContactConfig {
    ContactConfig {
        model: ContactModel::Deck,
        half: [1.0, 2.0, 0.5],
        offset: [0.0, 1.0, 0.5],
        stiffness,
        exponent: 1.5,
        damping,
        friction,
        stick_speed: 0.01,
    }
}

/// The plant with slack cables (zero tensions) and the contact alone, integrated with a small
/// fixed RK4 step: the end-effector falls freely onto the still deck `deck` (in N = A, the
/// rotator at rest at the origin).
struct FreeBox {
    plant: Plant,
    contact: ContactConfig,
    deck: DeckPlane,
    frame: RotatorFrame,
}

impl FreeBox {
    fn new(contact: ContactConfig, deck: DeckPlane) -> Self {
        Self {
            plant: Params::default().plant(),
            contact,
            deck,
            frame: RotatorFrame::new(&RotatorMotion::at_rest()),
        }
    }

    fn rates(&self, s: &PlantState, stick: &StickPoints) -> StateVector {
        let mut dx = self.plant.derivative(s, &self.frame, &Vector12::zeros());
        let c = s.effector_motion();
        let e = self.contact.evaluate(&c, &self.deck, stick);
        self.plant
            .add_effector_wrench(&c, &mut dx, &e.force, &e.moment);
        dx
    }

    /// An RK4 step of `dt`, the friction tied to the monitor `m`'s stick points, which then
    /// moves over it (as the closed loop moves its own at the end of each accepted step).
    fn step(&self, s: &mut PlantState, m: &mut ContactMonitor, dt: f64) {
        let at = |x: StateVector| PlantState { x };
        let stick = m.stick;
        let k1 = self.rates(s, &stick);
        let k2 = self.rates(&at(s.x + k1 * (0.5 * dt)), &stick);
        let k3 = self.rates(&at(s.x + k2 * (0.5 * dt)), &stick);
        let k4 = self.rates(&at(s.x + k3 * dt), &stick);
        s.x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        s.normalize();
        let e = self
            .contact
            .evaluate(&s.effector_motion(), &self.deck, &stick);
        m.update(&e, &self.contact, dt);
    }

    /// The state with C at `position` turned by the Euler angles `attitude` (in N), at rest;
    /// the spreader, which nothing touches, hangs 5 m above it.
    fn state(position: Vector3<f64>, attitude: Vector3<f64>) -> PlantState {
        let mut x = Vector12::zeros();
        x[2] = position.z - 5.0;
        x.fixed_rows_mut::<3>(6).copy_from(&position);
        x.fixed_rows_mut::<3>(9).copy_from(&attitude);
        PlantState::at_rest_relative(&x, &RotatorFrame::new(&RotatorMotion::at_rest()))
    }
}

/// Dropped from h = 0.5 m onto a still, level deck, the box hits at sqrt(2 g h) within 1 %,
/// and bounces back to the height that the law's own restitution gives: its first integral
/// c v_in - ln(1 + c v_in) = -c v_out - ln(1 - c v_out) (no gravity during the contact; the
/// stiffness is high enough that gravity's share of the contact's work is below 1 %). The
/// energy after the bounce, m g h_apex, is within 5 % of m v_out^2 / 2.
#[test]
fn a_dropped_box_hits_at_the_free_fall_speed_and_bounces_back_with_the_laws_restitution() {
    let (k, c, h) = (1e9, 0.2, 0.5);
    let g = Params::default().gravity;
    let deck = DeckPlane::still(Vector3::new(0.0, 0.0, 10.0), Matrix3::identity());
    // centred on C (its centre of mass), so that the corners share the load
    let mut cfg = paper_box(k, c, 0.4);
    cfg.offset[1] = 0.0;
    let b = FreeBox::new(cfg, deck);
    // the bottom (1 m below C) h above the deck
    let mut s = FreeBox::state(Vector3::new(0.0, -1.0, 10.0 - 1.0 - h), Vector3::zeros());
    let height = |s: &PlantState| 10.0 - (s.effector_motion().position.z + 1.0);
    let mut m = ContactMonitor::default();
    let dt = 1e-5;
    let mut apex = f64::NAN;
    let mut left = false;
    for _ in 0..200_000 {
        b.step(&mut s, &mut m, dt);
        let vz = s.effector_motion().velocity.z;
        if m.impacted && height(&s) > 0.0 && vz < 0.0 {
            left = true;
        }
        if left && vz >= 0.0 {
            apex = height(&s);
            break;
        }
    }
    let v_in = (2.0 * g * h).sqrt();
    let v_out = hunt_crossley_rebound_speed(v_in, c);
    let (e_before, e_after, e_law) = (g * h, g * apex, 0.5 * v_out * v_out);
    println!(
        "drop from {h} m: impact {:.5} m/s (sqrt(2 g h) = {v_in:.5}), rebound apex {apex:.5} m, \
         energy kept {:.4} (the law: e = {:.4}, e^2 = {:.4})",
        m.impact_speed,
        e_after / e_before,
        v_out / v_in,
        e_law / e_before
    );
    assert!(
        (m.impact_speed / v_in - 1.0).abs() < 0.01,
        "{}",
        m.impact_speed
    );
    assert!(apex.is_finite() && apex > 0.0, "no rebound: {apex}");
    assert!((e_after / e_law - 1.0).abs() < 0.05, "{e_after} vs {e_law}");
    // the damping did lose energy: a rebound to the drop height would mean it did not act
    assert!(e_after < 0.8 * e_before);
    // level: no corner leads, the box does not turn
    assert!(s.effector_motion().omega.norm() < 1e-9);
}

/// Resting on a deck tilted by theta (a roll of the deck frame), the box sticks at
/// tan(theta) = 0.8 mu by both stated definitions (no stick point moves after the first 0.5 s,
/// and every touching corner slips slower than contact.stick_speed) and stands still: no creep,
/// its speed at 2 s below 1e-3 of the stick speed (a regularised law without stick points creeps
/// at 0.8 of it). At 1.2 mu it slides, accelerating down the slope at
/// g (sin(theta) - mu cos(theta)) within 3 %.
#[test]
fn a_box_on_a_tilted_deck_sticks_below_the_friction_angle_and_slides_above_it() {
    let (k, c, mu): (f64, f64, f64) = (3e6, 2.0, 0.4);
    let g = Params::default().gravity;
    let m = Params::default().effector.mass;
    for (ratio, sticks) in [(0.8f64, true), (1.2, false)] {
        let theta = (ratio * mu).atan();
        let r = rotation_zyx(&Vector3::new(theta, 0.0, 0.0));
        let deck = DeckPlane::still(Vector3::new(0.0, 0.0, 10.0), r);
        let cfg = paper_box(k, c, mu);
        let b = FreeBox::new(cfg, deck);
        let mut monitor = ContactMonitor::default();
        let mut stick_at_half = StickPoints::NONE;
        // C turned with the deck, its bottom centre on the landing point at the static depth
        let depth = (m * g * theta.cos() / (CORNERS as f64 * k)).powf(1.0 / cfg.exponent);
        let n = deck.normal();
        let p = deck.origin - r * cfg.bottom_centre() + n * depth;
        let mut s = FreeBox::state(p, Vector3::new(theta, 0.0, 0.0));
        let downhill = r.column(1).into_owned();
        let dt = 1e-4;
        let (mut all_stick, mut fastest) = (true, 0.0f64);
        let mut v1 = f64::NAN;
        for step in 1..=20_000 {
            b.step(&mut s, &mut monitor, dt);
            let t = step as f64 * dt;
            if step == 5_000 {
                stick_at_half = monitor.stick;
            }
            let e = cfg.evaluate(&s.effector_motion(), &deck, &monitor.stick);
            assert_eq!(e.corners_touching(), CORNERS, "t = {t}: a corner lifted");
            if t > 0.5 {
                all_stick &= e.sticks(cfg.stick_speed);
                for corner in &e.corners {
                    fastest = fastest.max(corner.slip.norm());
                }
            }
            if step == 10_000 {
                v1 = s.effector_motion().velocity.dot(&downhill);
            }
        }
        let v2 = s.effector_motion().velocity.dot(&downhill);
        let expected = g * (theta.sin() - mu * theta.cos());
        println!(
            "tan(theta) = {ratio} mu: fastest corner slip after 0.5 s {fastest:.5} m/s \
             (stick speed {}), speed down the slope at 2 s {v2:.5} m/s, acceleration {:.4} m/s2 \
             (g (sin - mu cos) = {expected:.4})",
            cfg.stick_speed,
            v2 - v1
        );
        let held = monitor.stick == stick_at_half;
        assert!(monitor.stick.0.iter().all(Option::is_some));
        if sticks {
            assert!(held, "{:?} -> {:?}", stick_at_half, monitor.stick);
            assert!(all_stick, "slipped at {fastest} m/s");
            assert!(v2.abs() < 1e-3 * cfg.stick_speed, "creeps at {v2} m/s");
        } else {
            assert!(!held && !all_stick && v2 > 10.0 * cfg.stick_speed, "{v2}");
            assert!(
                ((v2 - v1) / 1.0 / expected - 1.0).abs() < 0.03,
                "{}",
                v2 - v1
            );
        }
    }
}

/// The paper's robot with the figures of a contact given, a deck connected 5 cm into the box,
/// and `contact.model` = 0: every output at every step is the robot's without them, bit for
/// bit (RK4 and the default pair). With the model on, the same run differs (the deck pushes).
#[test]
fn contact_off_is_bit_for_bit_the_robot_without_it() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    for method in [Method::Rk4, Method::Bs32] {
        let mut plain = Params::default();
        plain.solver.method = method;
        let mut off = plain;
        off.contact = paper_box(3e6, 0.5, 0.4);
        off.contact.model = ContactModel::None;
        off.deck.connected = true;
        let mut on = off;
        on.contact.model = ContactModel::Deck;
        // C at z = 10 in A: the box's bottom at 11, the deck 5 cm above it. With the contact on
        // the set point aims the box's bottom (core/src/sim/contact.rs): the run with it on aims
        // the bottom at 11, C's origin at 10, as the others aim C's origin
        let deck = DeckMotion::at_rest([0.0, 0.0, 10.95, 0.0, 0.0, 0.0]);
        let mut bottom = paper_set_point();
        bottom[8] += 1.0;
        let aimed = Targets::set_point(bottom);
        let targets_of = |p: &Params| if p.contact.enabled() { aimed } else { targets };
        let new = |p: Params| {
            let mut s = Simulation::new(p, 0.0, &motion.at(0.0), &targets_of(&p)).unwrap();
            if p.deck.connected {
                s.set_deck(Some(deck));
            }
            s
        };
        let (mut a, mut b, mut c) = (new(plain), new(off), new(on));
        assert_eq!(a.outputs(), b.outputs());
        let mut differs = false;
        for _ in 0..3000 {
            a.step(1e-3, &motion, &targets).unwrap();
            b.step(1e-3, &motion, &targets).unwrap();
            c.step(1e-3, &motion, &aimed).unwrap();
            assert_eq!(a.outputs(), b.outputs(), "{method:?}");
            assert_eq!(a.snapshot().state, b.snapshot().state);
            differs |= a.outputs().x != c.outputs().x;
        }
        assert_eq!(b.outputs().contact, Default::default());
        assert!(differs, "{method:?}: the contact changed nothing");
        assert!(c.outputs().contact.force.z > 0.0);
    }
}

/// The paper's robot holding C at its set point with the deck (fixed in A, as on the same
/// ship) 0.1 mm into the box's bottom: every corner touches from the first step, the set-down
/// hands the weight to the deck (core/src/control/setdown.rs), the box counts
/// as seated after the seat time, the deck carries the corners' normal forces (no friction:
/// nothing slides), and a snapshot taken while seated repeats the rest of the run bit for bit,
/// the monitor included.
#[test]
fn a_box_held_on_the_deck_seats_and_its_state_round_trips() {
    let still = RotatorMotion::at_rest();
    // the set point aims the box's bottom (1 m below C's origin): at z = 11, C's origin at 10
    let mut bottom = paper_set_point();
    bottom[8] += 1.0;
    let targets = Targets::set_point(bottom);
    let mut p = Params {
        initial: paper_set_point(),
        contact: paper_box(3e6, 0.5, 0.4),
        ..Params::default()
    };
    p.deck.connected = true;
    let mut sim = Simulation::new(p, 0.0, &still, &targets).unwrap();
    // just touching (before the set-down, the law pressed the box 2 mm into the deck; set
    // down, a box pressed in that deep springs off it first)
    sim.set_deck(Some(DeckMotion::at_rest([
        0.0, 0.0, 10.9999, 0.0, 0.0, 0.0,
    ])));
    let mut seen = Vec::new();
    for _ in 0..100 {
        sim.step(0.01, &still, &targets).unwrap();
        seen.push(sim.contact().state);
    }
    assert_eq!(seen[0], ContactState::Touching);
    let seated_at = seen
        .iter()
        .position(|s| *s == ContactState::Seated)
        .unwrap();
    // the monitor seats 0.5 s after the first contact, within a step
    assert!((49..=51).contains(&seated_at), "{seated_at}");
    let o = sim.outputs().contact;
    let sum: f64 = o.corner_force.iter().sum();
    assert!(o.corner_force.iter().all(|&f| f > 0.0), "{o:?}");
    assert!((o.force.z - sum).abs() < 1e-6 * sum, "{o:?}");
    // the box's centre is 1 m off C's along y: the law's small pitch motion pulls it sideways
    // from where it first touched, and the friction's springs hold it there (3 % of the normal
    // force seen, far below mu = 0.4): it sticks, no stick point moved while seated
    assert!(o.force.xy().norm() < 0.1 * sum, "{o:?}");
    assert_eq!(sim.contact().slip, 0.0);
    assert_eq!(sim.contact().rehits, 0);
    // in contact from the start, moving apart: no closing speed at the first contact
    assert_eq!(sim.contact().impact_speed, 0.0);
    // the round trip, mid-way
    let snap = sim.snapshot();
    let mut twin = sim.clone();
    for _ in 0..20 {
        sim.step(0.01, &still, &targets).unwrap();
    }
    twin.step(0.05, &still, &targets).unwrap();
    twin.restore(&snap, &still, &targets).unwrap();
    for _ in 0..20 {
        twin.step(0.01, &still, &targets).unwrap();
    }
    assert_eq!(twin.outputs(), sim.outputs());
    assert_eq!(twin.contact(), sim.contact());
    assert_eq!(twin.snapshot(), sim.snapshot());
}

/// The deck contact's figures are refused with their name, their value and the range they
/// need: a missing (0) or negative box size, a negative stiffness, a negative friction
/// coefficient, an exponent below 1, a damping not given; with `contact.model` = 0 the
/// missing figures are not asked for.
#[test]
fn bad_contact_figures_are_refused_with_name_value_and_range() {
    let mut p = Params::default();
    p.contact.model = ContactModel::Deck;
    let e = p.validate().unwrap_err().to_string();
    assert!(
        e.contains("contact.box.half_x = 0")
            && e.contains("(0, inf)")
            && e.contains("contact.model = 1"),
        "{e}"
    );
    let good = Params {
        contact: paper_box(3e6, 0.5, 0.4),
        ..Params::default()
    };
    assert!(good.validate().is_ok());
    type Set = fn(&mut Params, f64);
    let cases: [(&str, f64, &str, Set); 7] = [
        ("contact.box.half_y", -1.0, "at least 0", |p, v| {
            p.contact.half[1] = v
        }),
        ("contact.box.half_z", 0.0, "(0, inf)", |p, v| {
            p.contact.half[2] = v
        }),
        ("contact.stiffness", -5.0, "at least 0", |p, v| {
            p.contact.stiffness = v
        }),
        ("contact.friction", -0.1, "at least 0", |p, v| {
            p.contact.friction = v
        }),
        ("contact.exponent", 0.5, "[1, 3]", |p, v| {
            p.contact.exponent = v
        }),
        ("contact.damping", 0.0, "(0, inf)", |p, v| {
            p.contact.damping = v
        }),
        ("contact.stick_speed", 0.0, "positive", |p, v| {
            p.contact.stick_speed = v
        }),
    ];
    for (name, value, range, set) in cases {
        let mut p = good;
        set(&mut p, value);
        let e = p.validate().unwrap_err().to_string();
        let shown = format!("{name} = {value}");
        assert!(e.contains(&shown) && e.contains(range), "{shown}: {e}");
        // a value outside the row's range is refused when set, too (the FMU's and the
        // scenario files' path), by name, value and range
        if value < 0.0 {
            let e = good.clone().set(name, value).unwrap_err().to_string();
            assert!(
                e.contains(name) && e.contains("-") && e.contains(range),
                "{e}"
            );
        }
    }
    // off, nothing is asked for; a negative figure is still refused
    let mut p = Params::default();
    assert!(p.validate().is_ok());
    p.contact.friction = -0.1;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("contact.friction = -0.1"));
    let mut p = Params::default();
    p.cable.breaking_force = -1.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(
        e.contains("cable.breaking_force = -1") && e.contains("at least 0"),
        "{e}"
    );
}

/// Through the built library: a robot with `contact.model` = 1 and a connected deck 0.1 mm into
/// its box seats it (`contact.state` = 2 after the seat time), reports the load on the deck,
/// and its FMU state, serialized and restored, continues bit for bit, the contact's outputs
/// included.
#[test]
fn through_the_fmu_the_deck_seats_the_box_and_the_state_round_trips() {
    use crate::common::{Fmu, OK};
    let f = Fmu::robot("contact");
    f.init_with(Some(10.0), |f| {
        assert_eq!(f.set_int("contact.model", 1), OK, "{}", f.last_message());
        assert_eq!(f.set_bool("deck.connected", true), OK);
        let figures = [
            ("contact.box.half_x", 1.0),
            ("contact.box.half_y", 2.0),
            ("contact.box.half_z", 0.5),
            ("contact.box.offset_y", 1.0),
            ("contact.box.offset_z", 0.5),
            ("contact.stiffness", 3e6),
            ("contact.exponent", 1.5),
            ("contact.damping", 0.5),
            ("contact.friction", 0.4),
            ("initial.spreader.z", 6.0),
            ("initial.effector.z", 10.0),
            // the set point aims the box's bottom, 1 m below C's origin
            ("target.effector.z", 11.0),
            ("deck.z", 10.9999),
        ];
        for (name, v) in figures {
            assert_eq!(
                f.set_real(&[name], &[v]),
                OK,
                "{name}: {}",
                f.last_message()
            );
        }
    });
    let h = 0.01;
    for k in 0..100 {
        assert_eq!(f.do_step(k as f64 * h, h), OK, "{}", f.last_message());
    }
    assert_eq!(f.get_int("contact.state"), 2);
    let corners: f64 = (1..=4)
        .map(|i| f.get_real(&format!("contact.corner[{i}].force")))
        .sum();
    let down = f.get_real("contact.force.down");
    assert!(
        down > 0.0 && (down - corners).abs() < 1e-3 * corners,
        "{down} vs {corners}"
    );
    let blob = f.serialized_state();
    let run = |f: &Fmu| {
        for k in 100..120 {
            assert_eq!(f.do_step(k as f64 * h, h), OK, "{}", f.last_message());
        }
        f.snapshot_bits()
    };
    let ahead = run(&f);
    assert_eq!(f.restore_serialized(&blob), OK, "{}", f.last_message());
    assert_eq!(run(&f), ahead, "restored from bytes continues bit for bit");
}

/// The cost of contact: solver steps and closed-loop evaluations per simulated second of the
/// paper's robot with its box set down on a still deck (touching at the start; rotator at rest, 3 s after the
/// first 1 s), with contact off and on at four stiffnesses, with and without friction, on
/// ideal winches (the explicit
/// Bogacki-Shampine pair, `solver.method` = 1) and on the drives of fixtures/winch-lab.toml
/// (the same setting runs ROS34PW2, whose W holds only the cables' dashpots: the contact is
/// explicit in it). A printed figure for docs/model.md ("Contact with the deck"), not a timed
/// assertion: run with `--nocapture`. What it checks: every run up to a stiffness of 3e8
/// completes, seated.
#[test]
fn steps_per_simulated_second_of_a_resting_box() {
    use cablerobot::runner::scenario::Scenario;
    let still = RotatorMotion::at_rest();
    let lab = Scenario::load("winch-lab").unwrap().params;
    for (label, base) in [
        ("ideal winches, BS 3(2)", Params::default()),
        ("winch-lab drives, ROS34PW2", lab),
    ] {
        let cases = [(0.0, 0.0)].into_iter().chain(
            [0.4, 0.0]
                .into_iter()
                .flat_map(|mu| [3e6, 3e7, 3e8, 3e9].map(|k| (k, mu))),
        );
        for (stiffness, mu) in cases {
            let mut p = base;
            p.initial = paper_set_point();
            p.deck.connected = true;
            if stiffness > 0.0 {
                p.contact = paper_box(stiffness, 0.5, mu);
            }
            // with the contact on the set point aims the box's bottom, 1 m below C's origin
            let mut x = paper_set_point();
            if stiffness > 0.0 {
                x[8] += 1.0;
            }
            let targets = Targets::set_point(x);
            let mut sim = Simulation::new(p, 0.0, &still, &targets).unwrap();
            // the deck 0.1 mm into the box at the set point: set down, the box rests on it
            // (before the set-down the law pressed it 2 cm in)
            sim.set_deck(Some(DeckMotion::at_rest([
                0.0, 0.0, 10.9999, 0.0, 0.0, 0.0,
            ])));
            let (mut steps, mut evals, mut rejected) = (0u32, 0u32, 0u32);
            let run = (0..=300).try_for_each(|k| {
                let r = sim.step(if k == 0 { 1.0 } else { 0.01 }, &still, &targets)?;
                if k > 0 {
                    steps += r.substeps;
                    evals += r.evaluations;
                    rejected += r.rejected;
                }
                Ok::<_, cablerobot::StepError>(())
            });
            if let Err(e) = run {
                // the W of ROS34PW2 holds the cables' dashpots only: a contact this stiff is
                // explicit in its stages, and its error estimate does not hold it (docs)
                assert!(
                    stiffness >= 3e9 && label.contains("ROS34PW2"),
                    "{label}: {e}"
                );
                println!("{label}, contact.stiffness = {stiffness:.0e}, mu = {mu}: fails: {e}");
                continue;
            }
            let t = 3.0;
            let load = sim.outputs().contact.force.z;
            let depth = 10.9999 - (sim.outputs().x[8] + 1.0);
            println!(
                "{label}, contact.stiffness = {stiffness:.0e}, mu = {mu}: {:.0} steps/s, {:.0} evaluations/s, {:.0} rejected/s; deck carries {load:.0} N at {:.2} mm",
                f64::from(steps) / t,
                f64::from(evals) / t,
                f64::from(rejected) / t,
                -depth * 1e3
            );
            let state = sim.contact().state;
            println!(
                "    contact.state {state:?}, re-hits {}",
                sim.contact().rehits
            );
            if stiffness > 0.0 && stiffness <= 3e8 {
                assert_eq!(state, ContactState::Seated, "{label} {stiffness}");
            }
        }
    }
}
