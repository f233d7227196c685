//! Static equilibrium at the paper's set point.

use cablerobot::params::{paper_set_point, Params};
use cablerobot::plant::kinematics::{condition_number, structure_matrix, Configuration, Vector12};

#[test]
fn static_tensions_at_the_set_point_match_paper_notes() {
    let p = Params::default();
    let config = Configuration::from_coordinates(&paper_set_point());
    let blocks = structure_matrix(&p.geometry, &config).unwrap();
    let j = blocks.matrix();
    assert_eq!(j.rank(1e-9), 12);
    let cond = condition_number(&j);
    assert!((cond - 31.0).abs() < 1.5, "condition number {cond}");
    let mut w = Vector12::zeros();
    w[2] = -p.spreader.mass * p.gravity;
    w[8] = -p.effector.mass * p.gravity;
    let t = blocks.solve(&w).unwrap();
    assert!((j * t - w).norm() < 1e-9);
    let expected = [
        568.5, 568.5, 333.6, 907.2, 907.2, 333.6, 327.3, 327.3, 354.1, 643.5, 354.1, 643.5,
    ];
    for i in 0..12 {
        assert!(
            (t[i] - expected[i]).abs() < 0.1,
            "T{} = {} expected {}",
            i + 1,
            t[i],
            expected[i]
        );
    }
}
