//! The paper's Sec. 4 scenario: 1 m heave at 0.25 Hz, set point z_b = 6, z_c = 10 from
//! z_b = 5, z_c = 8 at rest.

use cablerobot::params::{paper_set_point, Method, Params};
use cablerobot::rotator::{RotatorTrajectory, SinusoidalMotion};
use cablerobot::{Simulation, Targets};

#[test]
fn paper_scenario_tracks_the_set_point_with_tensions_in_the_papers_range() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut params = Params::default();
    params.solver.method = Method::Rk4;
    let mut sim = Simulation::new(params, 0.0, &motion.at(0.0), &targets).unwrap();
    let dt = 1e-3;
    let mut err_at_2 = f64::NAN;
    let (mut tmin, mut tmax) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut eb, mut ec) = (0.0f64, 0.0f64);
    let mut angle_max = 0.0f64;
    for k in 1..=20000 {
        let r = sim.step(dt, &motion, &targets).unwrap();
        assert!(!r.clipped());
        let o = sim.outputs();
        let t = k as f64 * dt;
        if k == 2000 {
            err_at_2 = o.error[8].abs();
        }
        if t >= 5.0 {
            for &x in &o.tension {
                tmin = tmin.min(x);
                tmax = tmax.max(x);
            }
            eb = eb.max(o.error[2].abs());
            ec = ec.max(o.error[8].abs());
            for i in [3, 4, 5, 9, 10, 11] {
                angle_max = angle_max.max(o.x[i].abs());
            }
        }
    }
    println!("e_zc(2 s) = {err_at_2:.4e} m, |e_zb| <= {eb:.4e}, |e_zc| <= {ec:.4e}, T in [{tmin:.1}, {tmax:.1}] N, angles <= {angle_max:.3e}");
    assert!(err_at_2 < 0.05);
    assert!(eb < 0.01 && ec < 0.01);
    assert!(tmin >= 200.0 && tmax <= 1200.0);
    assert!(angle_max < 1e-9);
}

#[test]
fn bad_step_sizes_are_refused_and_change_nothing() {
    let motion = SinusoidalMotion::paper_heave();
    let targets = Targets::set_point(paper_set_point());
    let mut sim = Simulation::new(Params::default(), 0.0, &motion.at(0.0), &targets).unwrap();
    let before = *sim.state();
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = sim.step(h, &motion, &targets).unwrap_err();
        assert_eq!(
            e.to_string(),
            cablerobot::StepError::BadStepSize(h).to_string()
        );
    }
    // a day in one call would take minutes of computing: refused with advice
    let e = sim.step(1e6, &motion, &targets).unwrap_err();
    assert!(
        e.to_string().contains("take shorter communication steps"),
        "{e}"
    );
    assert_eq!(*sim.state(), before);
    assert_eq!(sim.time(), 0.0);
}
