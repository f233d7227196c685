//! Physical invariants of the plant and the closed loop.
//!
//! - Free fall: with every cable slack (tension_max = 0), B and C fall freely. Relative to a
//!   rotator that translates with constant acceleration a, they accelerate at g - a.
//! - Galilean invariance: a rotator in uniform translation gives the same relative motion as a
//!   fixed one, because no term of the dynamics depends on the rotator's velocity alone.
//! - Equivalence principle: a rotator heaving at constant acceleration a gives the same relative
//!   motion as a fixed rotator under gravity g - a (same tensions).
//! - A torque-free spinning body keeps its angular momentum in N (and its kinetic energy), even
//!   when it tumbles about its unstable intermediate axis.
//! - The time grid does not matter: 20 s in one call equals 20000 calls of 1 ms.

use cablerobot::control::lean;
use cablerobot::params::{paper_set_point, AllocationMethod, Params};
use cablerobot::plant::kinematics::Vector12;
use cablerobot::plant::PlantState;
use cablerobot::rotator::{
    RotatorFrame, RotatorMotion, RotatorTrajectory, Sinusoid, SinusoidalMotion,
};
use cablerobot::{Simulation, Targets};
use nalgebra::{Matrix3, Vector3};

/// A rotator moving with constant acceleration `a` from velocity `v0` at the origin.
fn uniformly_accelerated(v0: Vector3<f64>, a: Vector3<f64>) -> impl Fn(f64) -> RotatorMotion {
    move |t| RotatorMotion {
        position: v0 * t + a * (0.5 * t * t),
        velocity: v0 + a * t,
        acceleration: a,
        ..RotatorMotion::default()
    }
}

/// Integrates the plant alone with fixed tensions (RK4, step dt) and returns the relative state.
///
/// This RK4 is written here on purpose, not taken from the library: `Simulation::step` has its
/// classical RK4 fused with the closed loop (each stage re-evaluates the controller and the
/// held inputs), so it cannot integrate the open-loop plant with fixed tensions; and an
/// independent formulation over `Plant::derivative` checks the dynamics without trusting the
/// library's integrator (`chopping_time_into_many_calls_gives_the_same_state` checks that one).
fn open_loop<R: RotatorTrajectory>(
    params: &Params,
    rotator: &R,
    tension: &Vector12,
    t_end: f64,
    dt: f64,
) -> Vector12 {
    let plant = params.plant();
    let mut s = PlantState::at_rest_relative(&params.initial, &RotatorFrame::new(&rotator.at(0.0)));
    let n = (t_end / dt).round() as usize;
    for k in 0..n {
        let t = k as f64 * dt;
        let f = |x: &PlantState, tau: f64| {
            plant.derivative(x, &RotatorFrame::new(&rotator.at(t + tau)), tension)
        };
        let k1 = f(&s, 0.0);
        let k2 = f(
            &PlantState {
                x: s.x + k1 * (dt / 2.0),
            },
            dt / 2.0,
        );
        let k3 = f(
            &PlantState {
                x: s.x + k2 * (dt / 2.0),
            },
            dt / 2.0,
        );
        let k4 = f(&PlantState { x: s.x + k3 * dt }, dt);
        s.x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        s.normalize();
    }
    s.relative(&RotatorFrame::new(&rotator.at(t_end))).x
}

#[test]
fn slack_cables_give_free_fall_relative_to_an_accelerating_rotator() {
    let mut params = Params::default();
    // the paper's exact law, clipped by the plant (the feasible allocation has no room here)
    params.control.allocation.method = AllocationMethod::Exact;
    params.cable.tension_min = 0.0;
    params.cable.tension_max = 0.0;
    let a = Vector3::new(0.5, -0.3, 2.0);
    let rotator = uniformly_accelerated(Vector3::new(1.0, 0.0, 0.0), a);
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &rotator.at(0.0), &targets).unwrap();
    let t = 1.5;
    let report = sim.step(t, &rotator, &targets).unwrap();
    let clipped = (0..12).all(|i| report.slack[i] || report.saturated[i]);
    assert!(clipped, "every cable must be reported clipped: {report:?}");
    let rel = g_minus(params.gravity, a);
    let o = sim.outputs();
    for k in 0..2 {
        let x0: Vector3<f64> = params.initial.fixed_rows::<3>(6 * k).into_owned();
        let expected = x0 + rel * (0.5 * t * t);
        let got: Vector3<f64> = o.x.fixed_rows::<3>(6 * k).into_owned();
        assert!(
            (got - expected).norm() < 1e-9,
            "body {k}: {got} vs {expected}"
        );
        let v_expected = rel * t;
        let v_got: Vector3<f64> = o.x_dot.fixed_rows::<3>(6 * k).into_owned();
        assert!((v_got - v_expected).norm() < 1e-9);
    }
    assert!(o.tension.iter().all(|&x| x == 0.0));
}

fn g_minus(g: f64, a: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(0.0, 0.0, g) - a
}

#[test]
fn uniform_translation_of_the_rotator_does_not_change_the_relative_motion() {
    let params = Params::default();
    let targets = Targets::set_point(paper_set_point());
    let fixed = RotatorMotion::at_rest();
    let moving = uniformly_accelerated(Vector3::new(3.0, -2.0, 0.7), Vector3::zeros());
    let mut a = Simulation::new(params, 0.0, &fixed, &targets).unwrap();
    let mut b = Simulation::new(params, 0.0, &moving.at(0.0), &targets).unwrap();
    for _ in 0..3000 {
        a.step(1e-3, &fixed, &targets).unwrap();
        b.step(1e-3, &moving, &targets).unwrap();
    }
    let (oa, ob) = (a.outputs(), b.outputs());
    assert!((oa.x - ob.x).norm() < 1e-9, "{} vs {}", oa.x, ob.x);
    assert!((oa.x_dot - ob.x_dot).norm() < 1e-9);
    for i in 0..12 {
        assert!((oa.tension[i] - ob.tension[i]).abs() < 1e-6);
    }
    // and the moving rotator really moved the load in N
    assert!((ob.effector_ned - oa.effector_ned - Vector3::new(9.0, -6.0, 2.1)).norm() < 1e-6);
}

#[test]
fn heaving_rotator_is_equivalent_to_reduced_gravity() {
    let params = Params::default();
    let mut reduced = params;
    let a = 2.0;
    reduced.gravity = params.gravity - a;
    let heaving = uniformly_accelerated(Vector3::zeros(), Vector3::new(0.0, 0.0, a));
    let fixed = RotatorMotion::at_rest();
    // the static tensions of the set point, applied open loop
    let tension = Vector12::from_column_slice(&[
        568.5, 568.5, 333.6, 907.2, 907.2, 333.6, 327.3, 327.3, 354.1, 643.5, 354.1, 643.5,
    ]);
    let xa = open_loop(&params, &heaving, &tension, 2.0, 1e-3);
    let xb = open_loop(&reduced, &fixed, &tension, 2.0, 1e-3);
    assert!((xa - xb).norm() < 1e-9, "{xa} vs {xb}");
    // the tensions do not balance reduced gravity: the load moved, so the test is not vacuous
    assert!((xb - params.initial).norm() > 0.1);
}

#[test]
fn torque_free_tumbling_body_keeps_its_angular_momentum() {
    let params = Params {
        gravity: 0.0,
        ..Params::default()
    };
    let plant = params.plant();
    let rot = RotatorFrame::new(&RotatorMotion::at_rest());
    let mut s = PlantState::at_rest_relative(&params.initial, &rot);
    // spin the end-effector mostly about its intermediate axis (y, I = 180 is the smallest here,
    // x = 1550 is intermediate): it tumbles
    s.x[13 + 10] = 1.5;
    s.x[13 + 11] = 0.01;
    s.x[13 + 12] = 0.02;
    let zero = Vector12::zeros();
    let momentum = |s: &PlantState| {
        let b = s.body(1);
        let r = b.attitude.to_rotation_matrix().into_inner();
        r * Matrix3::from_diagonal(&params.effector.inertia) * b.omega
    };
    let energy = |s: &PlantState| {
        let b = s.body(1);
        0.5 * b
            .omega
            .dot(&params.effector.inertia.component_mul(&b.omega))
    };
    let (h0, e0) = (momentum(&s), energy(&s));
    let dt = 1e-3;
    let mut max_spin_change = 0.0f64;
    let w0 = s.body(1).omega;
    for _ in 0..20_000 {
        let f = |x: &PlantState| plant.derivative(x, &rot, &zero);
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
        max_spin_change = max_spin_change.max((s.body(1).omega - w0).norm());
    }
    let (h1, e1) = (momentum(&s), energy(&s));
    assert!((h1 - h0).norm() / h0.norm() < 1e-9, "H {h0} -> {h1}");
    assert!((e1 - e0).abs() / e0 < 1e-9);
    assert!(
        max_spin_change > 0.1,
        "the body-frame spin must change (tumbling), got {max_spin_change}"
    );
}

#[test]
fn chopping_time_into_many_calls_gives_the_same_state() {
    // the fixed-step RK4 (tests/solver.rs: the error-controlled methods, within the tolerance)
    let mut params = Params::default();
    params.solver.method = cablerobot::params::Method::Rk4;
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut one = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    let mut many = one.clone();
    let report = one.step(20.0, &motion, &targets).unwrap();
    assert_eq!(report.substeps, 20_000);
    let mut t = 0.0;
    for _ in 0..20_000 {
        many.step(1e-3, &motion, &targets).unwrap();
        t += 1e-3;
    }
    assert!((t - 20.0f64).abs() < 1e-9);
    let (a, b) = (one.state().x, many.state().x);
    let diff = (a - b).amax();
    assert!(diff < 1e-12, "max state difference {diff:e}");
}

#[test]
#[ignore = "long study: run by make test"]
fn rolling_and_pitching_ship_for_one_hour_stays_finite_and_bounded() {
    // sea-state-4 like amplitudes: heave 0.95 m at 8.8 s, roll 3 deg at 10 s, pitch 2 deg at 7 s
    let mut motion = SinusoidalMotion::default();
    let w = |period: f64| 2.0 * std::f64::consts::PI / period;
    motion.axes[2].push(Sinusoid {
        amplitude: 0.95,
        omega: w(8.8),
        phase: 0.0,
    });
    motion.axes[3].push(Sinusoid {
        amplitude: 3f64.to_radians(),
        omega: w(10.0),
        phase: 0.3,
    });
    motion.axes[4].push(Sinusoid {
        amplitude: 2f64.to_radians(),
        omega: w(7.0),
        phase: 1.1,
    });
    let mut params = Params::default();
    params.control.laws.sliding_mode.sea.amplitude =
        [0.0, 0.0, 0.95, 3f64.to_radians(), 2f64.to_radians(), 0.0];
    params.control.laws.sliding_mode.sea.frequency = [0.0, 0.0, w(8.8), w(10.0), w(7.0), 0.0];
    params.solver.step = 2e-3;
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    let mut worst_late = 0.0f64;
    let mut slack = 0;
    for k in 0..3600 {
        let r = sim.step(1.0, &motion, &targets).unwrap();
        // the reaching phase from x_0 to the set point may slacken a cable for a moment
        if k >= 60 {
            slack += r.slack_count;
        }
        let o = sim.outputs();
        assert!(o.x.iter().all(|v| v.is_finite()));
        if k > 60 {
            // from the set point the law tracks: the spreader's leans sideways with the
            // rotator's tilt (control::lean)
            let leaned = lean::leaned(&params, &o.target, &RotatorFrame::new(&o.rotator));
            worst_late = worst_late.max((o.x - leaned.x).amax());
        }
    }
    println!("1 h at sea state 4 amplitudes: worst |error| after 1 min = {worst_late:.3e}, slack events after 1 min {slack}");
    assert!(worst_late < 0.05, "tracking error {worst_late}");
    assert_eq!(slack, 0);
}
