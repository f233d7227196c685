//! Elastic cables and winch drives (core/src/plant/winch.rs; docs/model.md, "Winches and cables"),
//! tested as physics:
//! - the rungs: the ideal robot is untouched, the ideal tension source only adds the stretch;
//! - statics: at rest on the set point the drives carry Table I's tensions, and with the winches
//!   locked the platforms sag by what the linearised stiffness predicts;
//! - the bounce mode: its frequency in a time integration of the inertial plant on elastic
//!   cables against the eigenvalue of the linearised model (stiffness by finite differences of
//!   the structure matrix's wrench, mass matrix at rest);
//! - energy: undamped, the elastic plus kinetic plus gravitational energy stays put;
//! - limits: torque and power never exceed theirs, and the line speed only where flagged;
//! - bad figures are refused by name.

#![allow(clippy::needless_range_loop)] // one index names a cable in several arrays

use cablerobot::params::{paper_set_point, ParamError, Params};
use cablerobot::plant::kinematics::{
    cable_lengths, structure_matrix, Configuration, Vector12, CABLES,
};
use cablerobot::plant::winch::{elastic_tension, unstretched_length};
use cablerobot::plant::PlantState;
use cablerobot::rotator::{RotatorFrame, RotatorMotion};
use cablerobot::runner::scenario::Scenario;
use cablerobot::sim::Outputs;
use nalgebra::{DMatrix, SMatrix};
use std::path::Path;

type Matrix12 = SMatrix<f64, 12, 12>;

const LAB: &str = include_str!("../fixtures/winch-lab.toml");
const PAPER: &str = include_str!("../fixtures/paper.toml");
/// The lab preset's wire (N).
const EA: f64 = 2.59e6;

fn scenario(text: &str) -> Scenario {
    Scenario::parse(text, Path::new("winches.toml")).unwrap()
}

fn run(s: &Scenario) -> Vec<Outputs> {
    let mut out = Vec::new();
    s.run(|o| out.push(*o)).unwrap();
    out
}

/// The paper's scenario with parameter lines `extra`, outputs every `interval` s.
fn paper_with(extra: &str, interval: f64) -> Scenario {
    let text = format!(
        "{}\n[params]\n{extra}\n",
        PAPER.replace(
            "output_interval = 0.001",
            &format!("output_interval = {interval:?}")
        )
    );
    scenario(&text)
}

/// The lab preset with the rotator still, started at rest on the set point, for `stop` s.
fn lab_at_rest(stop: f64, extra: &str) -> Scenario {
    let text = LAB
        .replace(
            "down = [{ amplitude = 1.0, omega = 1.5707963267948966 }]",
            "down = [{ amplitude = 0.0, omega = 1.0 }]",
        )
        .replace("stop_time = 20.0", &format!("stop_time = {stop:?}"))
        .replace(
            "[params]\n",
            &format!(
                "[params]\n\"initial.spreader.z\" = 6.0\n\"initial.effector.z\" = 10.0\n{extra}\n"
            ),
        );
    scenario(&text)
}

/// Table I's static tensions at the set point (paper notes; tests/statics.rs).
const STATIC: [f64; 12] = [
    568.5, 568.5, 333.6, 907.2, 907.2, 333.6, 327.3, 327.3, 354.1, 643.5, 354.1, 643.5,
];

#[test]
fn the_tension_source_moves_nothing_and_reports_the_stretch() {
    let ideal = run(&paper_with("", 0.01));
    let source = run(&paper_with(
        &format!("\"cable.model\" = 1\n\"cable.ea\" = {EA:?}"),
        0.01,
    ));
    assert_eq!(ideal.len(), source.len());
    for (a, b) in ideal.iter().zip(&source) {
        assert_eq!(a.x, b.x, "t = {}", a.time);
        assert_eq!(a.tension, b.tension, "t = {}", a.time);
        for i in 0..CABLES {
            assert_eq!(
                (a.drive.stretch[i], a.drive.payout[i], a.drive.power[i]),
                (0.0, 0.0, 0.0)
            );
            // EA (L - l) / l = T at the payout l the source reports
            let (l, big_l, t) = (b.drive.payout[i], b.length[i], b.tension[i]);
            assert!(
                (EA * (big_l - l) / l - t).abs() < 1e-6 * t.max(1.0),
                "t = {} cable {}",
                b.time,
                i + 1
            );
            assert!((b.drive.stretch[i] - (big_l - l)).abs() < 1e-12);
            assert!(b.drive.stretch[i] >= 0.0);
        }
    }
}

#[test]
fn at_rest_on_the_set_point_the_drives_carry_the_static_tensions() {
    let out = run(&lab_at_rest(10.0, ""));
    let last = out.last().unwrap();
    for i in 0..CABLES {
        let t = last.tension[i];
        assert!(
            (t - STATIC[i]).abs() < 1e-3 * STATIC[i],
            "T{} = {t} N, Table I {}",
            i + 1,
            STATIC[i]
        );
        // the stretch of a bar: T l / EA
        let expected = t * last.drive.payout[i] / EA;
        assert!(
            (last.drive.stretch[i] - expected).abs() < 1e-3 * expected,
            "cable {}",
            i + 1
        );
        assert!(last.drive.carries[i]);
        assert_eq!(last.drive.limit[i], 0);
    }
    // held on the set point, with the motors holding r T and no power
    assert!(last.error.amax() < 1e-4, "error {}", last.error.amax());
    for o in &out {
        assert!(
            o.drive.power_total.abs() < 1.0,
            "t = {}: {} W",
            o.time,
            o.drive.power_total
        );
    }
}

/// The twelve cable lengths at coordinates `x`.
fn lengths(p: &Params, x: &Vector12) -> [f64; CABLES] {
    cable_lengths(&p.geometry, &Configuration::from_coordinates(x))
}

/// The generalized force J(x) T(x) + w_g at coordinates `x` on cables of payouts `l` (rows as
/// the structure matrix's: forces and moments of B, then of C, in A).
fn net_wrench(p: &Params, x: &Vector12, l: &[f64; CABLES]) -> Vector12 {
    let config = Configuration::from_coordinates(x);
    let j = structure_matrix(&p.geometry, &config).unwrap();
    let big_l = cable_lengths(&p.geometry, &config);
    let t = Vector12::from_fn(|i, _| elastic_tension(l[i], big_l[i], 0.0, p.wire.ea, 0.0));
    let mut w = j.wrench(&t);
    w[2] += p.spreader.mass * p.gravity;
    w[8] += p.effector.mass * p.gravity;
    w
}

/// The stiffness K = -d(net wrench)/dx by central differences at `x`.
fn stiffness(p: &Params, x: &Vector12, l: &[f64; CABLES]) -> Matrix12 {
    let h = 1e-6;
    let mut k = Matrix12::zeros();
    for c in 0..12 {
        let mut a = *x;
        let mut b = *x;
        a[c] += h;
        b[c] -= h;
        let d = (net_wrench(p, &a, l) - net_wrench(p, &b, l)) / (2.0 * h);
        k.set_column(c, &-d);
    }
    k
}

/// The mass matrix at rest with level platforms (Euler rates are body rates there).
fn mass_matrix(p: &Params) -> Matrix12 {
    let mut m = Matrix12::zeros();
    for (k, body) in [p.spreader, p.effector].iter().enumerate() {
        for i in 0..3 {
            m[(6 * k + i, 6 * k + i)] = body.mass;
            m[(6 * k + 3 + i, 6 * k + 3 + i)] = body.inertia[i];
        }
    }
    m
}

/// The static tensions on the set point `sp`: J T = -G.
fn statics(p: &Params, sp: &Vector12) -> Vector12 {
    let j = structure_matrix(&p.geometry, &Configuration::from_coordinates(sp)).unwrap();
    let mut w = Vector12::zeros();
    w[2] = -p.spreader.mass * p.gravity;
    w[8] = -p.effector.mass * p.gravity;
    j.solve(&w).unwrap()
}

/// Payouts at which the cables carry their static tensions on the set point `sp`.
fn equilibrium_payouts(p: &Params, sp: &Vector12) -> [f64; CABLES] {
    let big_l = lengths(p, sp);
    let t = statics(p, sp);
    std::array::from_fn(|i| unstretched_length(big_l[i], t[i], p.wire.ea))
}

/// The paper's robot on the lab preset's wire.
fn lab() -> Params {
    let mut p = Params::default();
    p.wire.ea = EA;
    p
}

#[test]
fn locked_winches_sag_by_the_linearised_stretch() {
    let p = lab();
    let sp = paper_set_point();
    // payouts of the rigid lengths: the cables carry nothing until the platforms sag
    let l = lengths(&p, &sp);
    // Newton's method on the net wrench
    let mut x = sp;
    for _ in 0..20 {
        let f = net_wrench(&p, &x, &l);
        let k = stiffness(&p, &x, &l);
        x += k.lu().solve(&f).unwrap();
    }
    assert!(net_wrench(&p, &x, &l).amax() < 1e-6);
    let config = Configuration::from_coordinates(&x);
    let big_l = cable_lengths(&p.geometry, &config);
    // the sagged geometry shares the weight a little differently (0.2 % on cable 1)
    for i in 0..CABLES {
        let t = elastic_tension(l[i], big_l[i], 0.0, EA, 0.0);
        assert!((t - STATIC[i]).abs() < 5e-3 * STATIC[i], "T{} = {t}", i + 1);
    }
    // the linearised prediction: the stretch T_i l_i / EA of each cable, through dL/dx
    let h = 1e-6;
    let mut a = Matrix12::zeros();
    for c in 0..12 {
        let (mut xp, mut xm) = (sp, sp);
        xp[c] += h;
        xm[c] -= h;
        let (lp, lm) = (lengths(&p, &xp), lengths(&p, &xm));
        for i in 0..CABLES {
            a[(i, c)] = (lp[i] - lm[i]) / (2.0 * h);
        }
    }
    let stretch = Vector12::from_fn(|i, _| STATIC[i] * l[i] / EA);
    let predicted = a.lu().solve(&stretch).unwrap();
    let sag = x - sp;
    // the effector sits lower (z down) by about a few millimetres
    assert!(sag[8] > 1e-3 && sag[8] < 1e-2, "effector sag {} m", sag[8]);
    assert!(
        (sag - predicted).amax() < 0.02 * predicted.amax(),
        "sag {sag:?} predicted {predicted:?}"
    );
}

/// The vertical mode of robot `p` on locked winches at its set point `sp`: (frequency in Hz,
/// mode shape).
fn bounce_mode(p: &Params, sp: &Vector12) -> (f64, Vector12) {
    let l = equilibrium_payouts(p, sp);
    let k = stiffness(p, sp, &l);
    let k = (k + k.transpose()) * 0.5;
    let m = mass_matrix(p);
    let m_half_inv = Matrix12::from_diagonal(&m.diagonal().map(|v| 1.0 / v.sqrt()));
    let a = m_half_inv * k * m_half_inv;
    let eig = DMatrix::from_iterator(12, 12, a.iter().copied()).symmetric_eigen();
    // the mode that moves the end-effector vertically most
    let best = (0..12)
        .max_by(|&i, &j| {
            let zi = (m_half_inv
                * Vector12::from_iterator(eig.eigenvectors.column(i).iter().copied()))[8]
                .abs();
            let zj = (m_half_inv
                * Vector12::from_iterator(eig.eigenvectors.column(j).iter().copied()))[8]
                .abs();
            zi.total_cmp(&zj)
        })
        .unwrap();
    let shape = m_half_inv * Vector12::from_iterator(eig.eigenvectors.column(best).iter().copied());
    (
        eig.eigenvalues[best].sqrt() / std::f64::consts::TAU,
        shape / shape[8],
    )
}

/// The inertial plant on elastic cables of payouts `l`, rotator still at the origin, from the
/// set point displaced by `dx` at rest: RK4 with step `dt`, calling `each(t, state)`.
fn free_oscillation(
    p: &Params,
    sp: &Vector12,
    dx: &Vector12,
    damping: f64,
    t_end: f64,
    dt: f64,
    mut each: impl FnMut(f64, &PlantState),
) {
    let plant = p.plant();
    let l = equilibrium_payouts(p, sp);
    let t0 = statics(p, sp);
    let frame = RotatorFrame::new(&RotatorMotion::at_rest());
    let c_sqrt: [f64; CABLES] = std::array::from_fn(|i| 2.0 * damping * (t0[i] / p.gravity).sqrt());
    let tensions = |s: &PlantState| {
        let loads = plant.cable_loads(s, &frame, &Vector12::zeros());
        Vector12::from_fn(|i, _| {
            elastic_tension(
                l[i],
                loads.length[i],
                loads.length_rate[i],
                p.wire.ea,
                c_sqrt[i],
            )
        })
    };
    let f = |s: &PlantState| plant.derivative(s, &frame, &tensions(s));
    let mut s = PlantState::at_rest_relative(&(sp + dx), &frame);
    let n = (t_end / dt).round() as usize;
    each(0.0, &s);
    for k in 0..n {
        let k1 = f(&s);
        let k2 = f(&PlantState {
            x: s.x + k1 * (dt / 2.0),
        });
        let k3 = f(&PlantState {
            x: s.x + k2 * (dt / 2.0),
        });
        let k4 = f(&PlantState { x: s.x + k3 * dt });
        s.x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        s.normalize();
        each((k + 1) as f64 * dt, &s);
    }
}

/// The bounce mode's frequency in a time integration started on its shape (the end-effector's
/// height crosses its rest value twice a cycle), and by the linearised model (Hz).
fn bounce_frequencies(p: &Params, sp: &Vector12) -> (f64, f64) {
    let (f_lin, shape) = bounce_mode(p, sp);
    let mut crossings = Vec::new();
    let mut last = 0.0;
    let z0 = sp[8];
    let cycles = 20.0;
    free_oscillation(
        p,
        sp,
        &(shape * 1e-3),
        0.0,
        cycles / f_lin,
        1e-3 / f_lin,
        |t, s| {
            let dz = s.position(1)[2] - z0;
            if t > 0.0 && (dz > 0.0) != (last > 0.0) {
                crossings.push(t);
            }
            last = dz;
        },
    );
    let n = crossings.len();
    assert!(n >= 10, "{n} crossings");
    let f_sim = (n - 1) as f64 / 2.0 / (crossings[n - 1] - crossings[0]);
    (f_sim, f_lin)
}

/// The container preset (fixtures/container.toml) with its rotator at the ship's reference point,
/// where the drives' figures were measured (the preset carries it at a crane top).
fn container_text() -> String {
    include_str!("../fixtures/container.toml")
        .replace("point = [0.0, 22.0, -25.0]", "point = [0.0, 0.0, 0.0]")
}

/// The container preset (fixtures/container.toml): its parameters and set point.
fn container() -> (Params, Vector12) {
    let s = scenario(&container_text());
    let mut sp = Vector12::zeros();
    sp[2] = 9.0;
    sp[8] = 15.0;
    (s.params, sp)
}

/// A drives run (the lab preset: ROS34PW2, whose last stage is not the step's end) reports at
/// each output the command of the law at the output's own state: a simulation restored from a
/// snapshot there, which evaluates the law afresh, reports the same outputs bit for bit.
#[test]
fn a_drives_runs_outputs_are_those_of_its_state() {
    use cablerobot::rotator::RotatorTrajectory;
    use cablerobot::Simulation;
    let s = scenario(LAB);
    let mut sim = Simulation::new(s.params, 0.0, &s.motion.at(0.0), &s.targets).unwrap();
    for k in 1..=1500 {
        sim.step(1e-3, &s.motion, &s.targets).unwrap();
        if k % 500 == 0 {
            let snap = sim.snapshot();
            let mut b = Simulation::new(s.params, 0.0, &s.motion.at(0.0), &s.targets).unwrap();
            b.restore(&snap, &s.motion, &s.targets).unwrap();
            assert_eq!(
                b.outputs().tension_cmd,
                sim.outputs().tension_cmd,
                "t = {}",
                sim.time()
            );
            assert_eq!(b.outputs(), sim.outputs(), "t = {}", sim.time());
        }
    }
}

/// The drive's speed governor holds a running drum at its limit: the container preset in calm
/// water lowered 4 m at once (the set point moved from 9 m and 15 m to 13 m and 19 m), its
/// line speed limit lowered to 0.5 m/s and its power limit raised out of the way, pays out at
/// the limit (within 1 % for 8 s, within 0.3 % from 4 s to 6.5 s) and overshoots it by the torque
/// lag's 1 % only (0.5054 m/s). The governor's torque band is centred on the torque that holds
/// the drum's speed, r T + b w: with the friction's sign wrong the drums paid out 0.6 % short of
/// the limit.
#[test]
fn the_speed_governor_holds_a_running_drum_at_its_limit() {
    let text = container_text()
        .replace("hs = 1.9", "hs = 0.0")
        .replace(
            "spreader = [0.0, 0.0, 9.0, 0.0, 0.0, 0.0]",
            "spreader = [0.0, 0.0, 13.0, 0.0, 0.0, 0.0]",
        )
        .replace(
            "effector = [0.0, 0.0, 15.0, 0.0, 0.0, 0.0]",
            "effector = [0.0, 0.0, 19.0, 0.0, 0.0, 0.0]",
        )
        .replace(
            "\"winch.power_max\" = 100000.0",
            "\"winch.power_max\" = 1e7",
        )
        .replace("\"winch.speed_max\" = 2.0", "\"winch.speed_max\" = 0.5")
        .replace("stop_time = 300.0", "stop_time = 12.0");
    let s = scenario(&text);
    let limit = s.params.winch.speed_max;
    let out = run(&s);
    let mut peak = 0.0f64;
    let mut near = 0.0;
    let mut steady = 0.0f64;
    for w in out.windows(2) {
        let fastest = w[1].drive.speed.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        peak = peak.max(fastest);
        if fastest > 0.99 * limit {
            near += w[1].time - w[0].time;
        }
        // paying out steadily: held at the limit, not short of it
        if (4.0..=6.5).contains(&w[1].time) {
            steady = steady.max((fastest / limit - 1.0).abs());
        }
    }
    println!(
        "peak line speed {peak:.4} m/s against {limit:.4}; {near:.2} s within 1 %; from 4 s to 6.5 s within {:.3} %",
        steady * 100.0
    );
    assert!(steady < 3e-3, "{steady} off the limit while paying out");
    assert!(peak < 1.02 * limit, "{peak} against {limit}");
    assert!(near > 5.0, "{near} s within 1 % of the limit");
}

#[test]
fn the_bounce_mode_rings_at_the_linearised_frequency() {
    // about 13 Hz for the lab robot and about 2 Hz for the container, from the structure alone
    let (f_sim, f_lin) = bounce_frequencies(&lab(), &paper_set_point());
    println!("lab: bounce {f_lin:.2} Hz linearised, {f_sim:.2} Hz simulated");
    assert!(
        f_lin > 8.0 && f_lin < 20.0,
        "lab: linearised bounce {f_lin} Hz"
    );
    assert!(
        (f_sim - f_lin).abs() < 0.02 * f_lin,
        "lab: simulated {f_sim} Hz, linearised {f_lin} Hz"
    );
    let (p, sp) = container();
    let (f_sim, f_lin) = bounce_frequencies(&p, &sp);
    println!("container: bounce {f_lin:.2} Hz linearised, {f_sim:.2} Hz simulated");
    assert!(
        f_lin > 1.0 && f_lin < 4.0,
        "container: linearised bounce {f_lin} Hz"
    );
    assert!(
        (f_sim - f_lin).abs() < 0.02 * f_lin,
        "container: simulated {f_sim} Hz, linearised {f_lin} Hz"
    );
    // the container's static tensions are all positive: it hangs on every cable
    assert!(statics(&p, &sp).min() > 0.0, "{:?}", statics(&p, &sp));
}

#[test]
fn undamped_the_oscillation_keeps_its_energy() {
    let p = lab();
    let l = equilibrium_payouts(&p, &paper_set_point());
    let plant = p.plant();
    let frame = RotatorFrame::new(&RotatorMotion::at_rest());
    let energy = |s: &PlantState| {
        let loads = plant.cable_loads(s, &frame, &Vector12::zeros());
        let mut e = 0.0;
        for i in 0..CABLES {
            let st = (loads.length[i] - l[i]).max(0.0);
            e += 0.5 * EA / l[i] * st * st;
        }
        for (k, body) in [p.spreader, p.effector].iter().enumerate() {
            let b = s.body(k);
            e += 0.5 * body.mass * b.velocity.norm_squared();
            e += 0.5 * body.inertia.component_mul(&b.omega).dot(&b.omega);
            // z down: the potential falls as z grows
            e -= body.mass * p.gravity * b.position[2];
        }
        e
    };
    let rest = energy(&PlantState::at_rest_relative(&paper_set_point(), &frame));
    let mut dx = Vector12::zeros();
    dx[8] = 0.01;
    let mut e0 = None;
    let mut worst = 0.0f64;
    free_oscillation(&p, &paper_set_point(), &dx, 0.0, 60.0, 2e-4, |_, s| {
        let e = energy(s) - rest;
        let e0 = *e0.get_or_insert(e);
        worst = worst.max((e - e0).abs() / e0);
    });
    assert!(e0.unwrap() > 1.0, "initial energy {e0:?} J");
    assert!(worst < 0.01, "energy drifted by {:.3} %", 100.0 * worst);
}

#[test]
fn the_lab_drives_track_the_paper_within_their_limits() {
    let s = scenario(LAB);
    let p = &s.params;
    let out = run(&s);
    let mut peak = (0.0f64, 0.0f64, 0.0f64);
    for o in &out {
        for i in 0..CABLES {
            let d = &o.drive;
            assert!(
                d.torque[i].abs() <= p.winch.torque_max * (1.0 + 1e-12),
                "t = {}",
                o.time
            );
            assert!(
                d.power[i].abs() <= p.winch.power_max * (1.0 + 1e-9),
                "t = {}: {} W",
                o.time,
                d.power[i]
            );
            if d.speed[i].abs() > p.winch.speed_max * (1.0 + 1e-9) {
                assert!(
                    d.limit[i] & 2 != 0,
                    "t = {}: speed {} unflagged",
                    o.time,
                    d.speed[i]
                );
            }
            peak = (
                peak.0.max(d.speed[i].abs()),
                peak.1.max(d.power[i].abs()),
                peak.2.max((o.tension[i] - o.tension_cmd[i]).abs()),
            );
        }
        if o.time >= 5.0 {
            // the spreader's attitude too: a drive loop that is too slow or an integral that
            // fights the law lets it swing
            let angles = o.x.fixed_rows::<3>(3).amax();
            assert!(
                angles < 0.01,
                "t = {}: spreader angles {angles} rad",
                o.time
            );
            assert!(
                o.error.fixed_rows::<3>(6).norm() < 0.02,
                "t = {}: {}",
                o.time,
                o.error.fixed_rows::<3>(6).norm()
            );
        }
    }
    // the start's transient (5 m and 8 m to 6 m and 10 m) drives the winches up to their
    // limit, which the governor holds to within the torque lag's overshoot (in the heave the
    // set point moves with the rotator: a few cm/s)
    assert!(
        peak.0 > 1.2 && peak.0 < 1.01 * p.winch.speed_max,
        "peak line speed {} m/s",
        peak.0
    );
    assert!(peak.1 > 500.0, "peak power {} W", peak.1);
    let last = out.last().unwrap();
    assert!(last.drive.energy > 0.0 && last.drive.energy_regenerated > 0.0);
    // the tallies integrate what is never negative: they never fall
    for w in out.windows(2) {
        let (a, b) = (&w[0].drive, &w[1].drive);
        assert!(
            b.energy >= a.energy
                && b.energy_regenerated >= a.energy_regenerated
                && b.limit_time >= a.limit_time,
            "t = {}: a tally fell",
            w[1].time
        );
    }
}

#[test]
fn a_drive_too_weak_for_the_heave_is_flagged() {
    let text = LAB.replace(
        "\"winch.power_max\" = 5000.0",
        "\"winch.power_max\" = 400.0",
    );
    let mut out = Vec::new();
    let result = scenario(&text).run(|o| out.push(*o));
    let flagged = out
        .iter()
        .filter(|o| o.drive.limit.iter().any(|&b| b & 4 != 0))
        .count();
    assert!(flagged > 10, "{flagged} outputs with the power limit");
    let ideal = run(&paper_with("", 0.01))
        .iter()
        .filter(|o| o.time > 5.0)
        .map(|o| o.error.fixed_rows::<3>(6).norm())
        .fold(0.0, f64::max);
    match result {
        // the loss is reported, not a success
        Err(e) => assert!(e.to_string().contains("t = "), "{e}"),
        // or the error it shows is the drive's
        Ok(_) => {
            let worst = out
                .iter()
                .filter(|o| o.time > 5.0)
                .map(|o| o.error.fixed_rows::<3>(6).norm())
                .fold(0.0, f64::max);
            assert!(
                worst > 10.0 * ideal,
                "weak drive {worst} m, ideal {ideal} m"
            );
        }
    }
}

fn refused(extra: &str) -> String {
    let mut p = Params::default();
    for line in extra.lines() {
        let (k, v) = line.split_once('=').unwrap();
        p.set(k.trim(), v.trim().parse().unwrap()).unwrap();
    }
    match cablerobot::Simulation::new(
        p,
        0.0,
        &RotatorMotion::at_rest(),
        &cablerobot::Targets::set_point(paper_set_point()),
    ) {
        Ok(_) => panic!("accepted: {extra}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_figures_are_refused_by_name() {
    let m = refused("winch.model = 1");
    assert!(m.contains("cable.model = 1"), "{m}");
    let m = refused("cable.model = 1");
    assert!(m.contains("cable.ea"), "{m}");
    let drive = "cable.model = 1\ncable.ea = 2.59e6\nwinch.model = 1\nwinch.drum_radius = 0.1\nwinch.inertia = 0.35\nwinch.bandwidth = 50\nwinch.speed_max = 2.5\nwinch.power_max = 5000";
    let m = refused(drive);
    assert!(m.contains("winch.torque_max"), "{m}");
    // Table I's largest static tension, cable 4's 907.2 N, needs 90.7 N m on a 0.1 m drum
    let m = refused(&format!("{drive}\nwinch.torque_max = 80"));
    assert!(m.contains("winch 4") && m.contains("907.2"), "{m}");
    assert!(matches!(Params::default().validate(), Ok(())));
    let _ = ParamError::DriveNeedsElasticCable;
}

/// Sea state 4 (fixtures/sea-state-4.toml) for 60 s from rest on the set point, with parameter
/// lines `extra`: the end-effector's positions in N.
fn sea_state_4_from_the_set_point(extra: &str) -> Vec<[f64; 3]> {
    let text = include_str!("../fixtures/sea-state-4.toml")
        .replace("stop_time = 300.0", "stop_time = 60.0")
        .replace(
            "[params]\n",
            &format!(
                "[params]\n\"initial.spreader.z\" = 6.0\n\"initial.effector.z\" = 10.0\n{extra}\n"
            ),
        );
    run(&scenario(&text))
        .iter()
        .map(|o| o.effector_ned.into())
        .collect()
}

/// A stiff wire on fast, unlimited drives converges to the ideal robot: within 0.1 mm over
/// 60 s of sea state 4, closer as EA (and with it the bandwidth the drive needs to stay ahead
/// of the drum-cable mode, sqrt(EA r^2 / (l J))) grows.
#[test]
fn stiff_fast_drives_converge_to_the_ideal_robot() {
    let ideal = sea_state_4_from_the_set_point("");
    let mut last = f64::INFINITY;
    // the drum-cable mode: 30 Hz at 1e7 N, 95 Hz at 1e8 N; the lag 10 times faster
    for (ea, bandwidth) in [(1e7, 300.0), (1e8, 1000.0)] {
        let drives = format!(
            "\"cable.model\" = 1\n\"cable.ea\" = {ea:?}\n\"winch.model\" = 1\n\
             \"winch.drum_radius\" = 0.1\n\"winch.inertia\" = 0.35\n\
             \"winch.bandwidth\" = {bandwidth:?}\n\"winch.torque_max\" = 1e6\n\
             \"winch.speed_max\" = 1e3\n\"winch.power_max\" = 1e9"
        );
        let elastic = sea_state_4_from_the_set_point(&drives);
        assert_eq!(elastic.len(), ideal.len());
        let worst = ideal
            .iter()
            .zip(&elastic)
            .map(|(a, b)| (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
            .fold(0.0, f64::max);
        println!(
            "EA {ea:e} N, bandwidth {bandwidth} Hz: {:.2} um from ideal",
            worst * 1e6
        );
        assert!(worst < 1e-4, "EA {ea:e}: {worst} m from ideal");
        assert!(
            worst < last,
            "EA {ea:e}: {worst} m, no closer than {last} m"
        );
        last = worst;
    }
}

/// The container preset at the sea of `hs` (m) and `tp` (s) for `stop` s: every output.
fn container_at_sea(hs: f64, tp: f64, stop: f64) -> (Scenario, Result<(), String>, Vec<Outputs>) {
    let text = container_text()
        .replace("hs = 1.9", &format!("hs = {hs:?}"))
        .replace("tp = 8.8", &format!("tp = {tp:?}"))
        .replace("stop_time = 300.0", &format!("stop_time = {stop:?}"));
    let s = scenario(&text);
    let mut out = Vec::new();
    let r = s
        .run(|o| out.push(*o))
        .map(|_| ())
        .map_err(|e| e.to_string());
    (s, r, out)
}

/// The end-effector's largest position error after the first 10 s (m).
fn worst_after_10_s(out: &[Outputs]) -> f64 {
    out.iter()
        .filter(|o| o.time >= 10.0)
        .map(|o| o.error.fixed_rows::<3>(6).norm())
        .fold(0.0, f64::max)
}

#[test]
fn the_container_holds_sea_state_4_on_its_drives() {
    let (s, r, out) = container_at_sea(1.9, 8.8, 300.0);
    r.unwrap();
    let w = &s.params.winch;
    let worst = worst_after_10_s(&out);
    assert!(worst < 0.01, "worst effector error {worst} m");
    for o in &out {
        if o.time >= 5.0 {
            let angles = o.x.fixed_rows::<3>(3).amax();
            assert!(
                angles < 0.02,
                "t = {}: spreader angles {angles} rad",
                o.time
            );
        }
        assert!(
            o.drive.carries.iter().all(|&c| c),
            "t = {}: a slack cable",
            o.time
        );
        assert!(
            o.drive.limit.iter().all(|&b| b == 0),
            "t = {}: a limit",
            o.time
        );
        for i in 0..CABLES {
            assert!(
                o.drive.power[i].abs() <= w.power_max && o.drive.torque[i].abs() <= w.torque_max
            );
        }
    }
    assert!(out.last().unwrap().drive.energy > 0.0);
    assert_eq!(out.last().unwrap().drive.limit_time, 0.0);
}

/// At sea state 6 the container's drives reach their limits and cables go slack; the outputs
/// say so, and the run keeps the container within 0.5 m, which is no placement a crane
/// operator would accept: the error is reported, not hidden. (In this regime the figure is
/// sensitive: it moved from 0.14 m to 0.34 m when the start's static tensions took the
/// rotator's initial tilt into account.)
#[test]
fn at_sea_state_6_the_container_drives_saturate_and_say_so() {
    let (s, r, out) = container_at_sea(5.0, 11.0, 300.0);
    let w = &s.params.winch;
    let limited = out
        .iter()
        .filter(|o| o.drive.limit.iter().any(|&b| b != 0))
        .count();
    let slack = out
        .iter()
        .filter(|o| o.drive.carries.iter().any(|&c| !c))
        .count();
    assert!(limited > 0, "no limit flagged");
    // the time at a limit is counted, and is at least what the 10 ms outputs saw
    let limit_time = out.last().unwrap().drive.limit_time;
    assert!(limit_time > 0.0, "no time at a limit counted");
    assert!(slack > 100, "{slack} outputs with a slack cable");
    for o in &out {
        for i in 0..CABLES {
            assert!(o.drive.power[i].abs() <= w.power_max * (1.0 + 1e-9));
            assert!(o.drive.torque[i].abs() <= w.torque_max * (1.0 + 1e-12));
        }
    }
    match r {
        Err(e) => assert!(e.contains("t = "), "{e}"),
        Ok(()) => {
            let worst = worst_after_10_s(&out);
            println!("sea state 6: worst effector error {worst:.3} m, {limited} outputs at a limit, {slack} with a slack cable");
            assert!(
                worst > 0.05 && worst < 0.5,
                "worst effector error {worst} m"
            );
        }
    }
}

/// With the drives on, the motors' work is the change of the energy (the platforms' kinetic and
/// gravitational energy, the cables' elastic energy and the drums' kinetic energy) plus what the
/// cables' damping and the drums' friction dissipate: within 1 % of the motors' work. The
/// paper's robot on the lab drives, the rotator still, lifted 0.5 m onto its set point.
#[test]
fn with_the_drives_on_the_motors_work_goes_into_energy_and_dissipation() {
    use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
    use cablerobot::{Simulation, Targets};
    let mut p = scenario(LAB).params;
    p.initial[8] = 10.5;
    p.initial[2] = 6.0;
    let motion = SinusoidalMotion::default();
    let frame = RotatorFrame::new(&RotatorMotion::at_rest());
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(p, 0.0, &motion.at(0.0), &targets).unwrap();
    let plant = p.plant();
    let (r, j, b) = (p.winch.drum_radius, p.winch.inertia, p.winch.friction);
    // the damping's coefficients 2 zeta sqrt(k m_i), m_i = T_i / g at the set point
    let t0 = statics(&p, &paper_set_point());
    let c_sqrt: [f64; CABLES] =
        std::array::from_fn(|i| 2.0 * p.wire.damping_ratio * (t0[i] / p.gravity).sqrt());
    // energy, and the dissipated power, at the simulation's state
    let reading = |sim: &Simulation| {
        let s = sim.state();
        let d = sim.snapshot().state.actuators;
        let loads = plant.cable_loads(s, &frame, &Vector12::zeros());
        let (mut e, mut lost) = (0.0, 0.0);
        for i in 0..CABLES {
            let l = d.payout[i];
            let stretch = loads.length[i] - l;
            let rate = loads.length_rate[i] + r * d.speed[i];
            let k = p.wire.ea / l;
            if stretch > 0.0 {
                e += 0.5 * k * stretch * stretch;
                let t = elastic_tension(l, loads.length[i], rate, p.wire.ea, c_sqrt[i]);
                // the dashpot's share of the tension times the stretch rate
                lost += (t - k * stretch) * rate;
            }
            e += 0.5 * j * d.speed[i] * d.speed[i];
            lost += b * d.speed[i] * d.speed[i];
        }
        for (k, body) in [p.spreader, p.effector].iter().enumerate() {
            let bs = s.body(k);
            e += 0.5 * body.mass * bs.velocity.norm_squared();
            e += 0.5 * body.inertia.component_mul(&bs.omega).dot(&bs.omega);
            e -= body.mass * p.gravity * bs.position[2];
        }
        (e, lost, d.energy - d.regenerated)
    };
    let (e0, mut lost_prev, w0) = reading(&sim);
    let h = 1e-4;
    let mut dissipated = 0.0;
    for k in 0..50_000 {
        sim.step((k + 1) as f64 * h - sim.time(), &motion, &targets)
            .unwrap();
        let (_, lost, _) = reading(&sim);
        dissipated += 0.5 * (lost + lost_prev) * h;
        lost_prev = lost;
    }
    let (e1, _, w1) = reading(&sim);
    let work = w1 - w0;
    let balance = work - (e1 - e0) - dissipated;
    println!(
        "motor work {work:.1} J = energy change {:.1} J + dissipated {dissipated:.1} J {balance:+.2} J",
        e1 - e0
    );
    // the load was lifted 0.5 m: the work is at least its weight times that
    assert!(
        work > 0.5 * p.effector.mass * p.gravity * 0.9,
        "work {work} J"
    );
    assert!(
        balance.abs() < 0.01 * work.abs(),
        "unbalanced by {balance} J of {work} J"
    );
}

/// The largest share by which a commanded tension exceeds what its winch could reach within
/// the band's horizon (a torque lag's time constant, continuous control), bounded from the
/// outputs: the lag's state is at most `winch.torque_max`, the command at most the torque and
/// power cap at the output's drum speed, so the reachable tension is at most
/// (tau_max e^-1 + cap (1 - e^-1) - b w) / r; the allocation's own lower bound (margin) may
/// stand above that.
fn worst_reach_excess(s: &Scenario, out: &[Outputs]) -> f64 {
    let w = &s.params.winch;
    let (r, b) = (w.drum_radius, w.friction);
    let reach = 1.0 - (-1.0f64).exp();
    let floor = s.params.cable.tension_min + s.params.control.allocation.margin;
    let mut worst: f64 = 0.0;
    for o in out.iter().filter(|o| o.time > 0.0) {
        for i in 0..CABLES {
            let omega = o.drive.speed[i] / r;
            let cap = w.torque_max.min(w.power_max / omega.abs().max(1e-300));
            let bound = ((w.torque_max * (1.0 - reach) + cap * reach - b * omega) / r).max(floor);
            worst = worst.max(o.tension_cmd[i] / bound - 1.0);
        }
    }
    worst
}

#[test]
fn the_feasible_allocation_asks_a_power_limited_drive_only_what_it_can_reach() {
    // half the lab's power: the heave's peaks (about 1.8 kW per winch) run into the power cap
    let weak = LAB.replace(
        "\"winch.power_max\" = 5000.0",
        "\"winch.power_max\" = 2500.0",
    );
    let feasible = scenario(&weak);
    let exact = scenario(&format!("{weak}\"control.allocation\" = 0\n"));
    let (mut out, mut out_exact) = (Vec::new(), Vec::new());
    let kept = feasible.run(|o| out.push(*o));
    // the exact allocation ignores the band (and here loses control at t = 5.45 s)
    let _ = exact.run(|o| out_exact.push(*o));
    assert!(kept.is_ok(), "{:?}", kept.err());
    let (f, e) = (
        worst_reach_excess(&feasible, &out),
        worst_reach_excess(&exact, &out_exact),
    );
    // without the band the feasible allocation asked up to 2.4 % above the reach
    assert!(
        f <= 1e-9,
        "the feasible allocation asked {f} above the reachable tension"
    );
    assert!(
        e > 0.05,
        "the exact allocation kept within reach ({e}): the test sees nothing"
    );
}

/// The presets' solver tolerance has converged: against the same run at 1e-8, the effector
/// moves by less than 0.1 mm (the cell guides' clearance is 25 mm, docs/operability.md) and no
/// tension by more than 0.1 % of the largest; at ten times the tolerance the effector's
/// difference is no smaller, so the figure is the solver's and shrinks with it.
#[test]
fn the_presets_tolerance_has_converged() {
    for (name, text, stop) in [
        ("winch-lab", LAB, 6.0),
        (
            "container",
            include_str!("../fixtures/container.toml"),
            20.0,
        ),
    ] {
        let mut s = scenario(text);
        s.stop_time = stop;
        let preset = s.params.solver.tolerance;
        assert!(preset > 1e-6, "{name}: the preset's tolerance {preset}");
        let at = |tol: f64| {
            let mut s = s.clone();
            s.params.solver.tolerance = tol;
            run(&s)
        };
        let reference = at(1e-8);
        let peak = reference
            .iter()
            .flat_map(|o| o.tension)
            .fold(0.0f64, f64::max);
        let gap = |tol: f64| {
            let out = at(tol);
            assert_eq!(out.len(), reference.len());
            let (mut effector, mut tension) = (0.0f64, 0.0f64);
            for (a, b) in out.iter().zip(&reference) {
                effector = effector.max((a.effector_ned - b.effector_ned).norm());
                for i in 0..CABLES {
                    tension = tension.max((a.tension[i] - b.tension[i]).abs());
                }
            }
            (effector, tension)
        };
        let (effector, tension) = gap(preset);
        assert!(effector < 1e-4, "{name}: effector off by {effector} m");
        assert!(
            tension < 1e-3 * peak,
            "{name}: a tension off by {tension} N of {peak} N"
        );
        let (coarse, _) = gap(10.0 * preset);
        assert!(
            coarse >= effector,
            "{name}: {coarse} m at 10x the tolerance, {effector} m at it"
        );
    }
}
