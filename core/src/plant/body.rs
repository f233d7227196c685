//! The two platforms' mass properties and the cable attachment points (Table I).

use nalgebra::Vector3;

/// Mass properties of one platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass (kg).
    pub mass: f64,
    /// Principal moments of inertia about the body axes through O (kg m^2).
    pub inertia: Vector3<f64>,
}

/// Cable attachment points, each in its own body's frame (m): Table I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Rotator points A_1..A_12 in A.
    pub rotator: [Vector3<f64>; 12],
    /// Spreader points B_1..B_12 in B.
    pub spreader: [Vector3<f64>; 12],
    /// End-effector pulley points C_1..C_6 in C (cable 6 + k runs over C_k).
    pub effector: [Vector3<f64>; 6],
}

impl Geometry {
    /// Table I of the paper, as printed.
    pub fn table_one() -> Self {
        let v = |x, y| Vector3::new(x, y, 0.0);
        Self {
            rotator: [
                v(0.0, 3.6),
                v(0.0, 3.6),
                v(-3.1, -1.8),
                v(-3.1, -1.8),
                v(3.1, -1.8),
                v(3.1, -1.8),
                v(1.0, 3.0),
                v(-1.0, 3.0),
                v(-1.0, -1.0),
                v(-1.0, -1.0),
                v(1.0, -1.0),
                v(1.0, -1.0),
            ],
            spreader: [
                v(1.0, 2.0),
                v(-1.0, 2.0),
                v(-1.0, 2.0),
                v(0.0, -2.0),
                v(0.0, -2.0),
                v(1.0, 2.0),
                v(-1.0, 2.0),
                v(1.0, 2.0),
                v(-1.0, 2.0),
                v(1.0, -2.0),
                v(1.0, 2.0),
                v(-1.0, -2.0),
            ],
            effector: [
                v(1.03, 3.04),
                v(-1.03, 3.04),
                v(-1.03, -1.01),
                v(-1.03, -1.01),
                v(1.03, -1.01),
                v(1.03, -1.01),
            ],
        }
    }
}
