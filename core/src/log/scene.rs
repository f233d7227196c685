//! The `/tf` and `/scene` topics: what Foxglove's 3D panel draws.
//!
//! Frames: `map` (east-north-up, for display: Foxglove's views are z-up, so the robot hangs
//! down) -> `world` (N, NED) -> `rotator` (A) -> `spreader` (B) -> `effector` (C). The
//! effector's transform is relative to the spreader: ^B T_C = (^A T_B)^-1 ^A T_C.
//!
//! The scene, in the rotator frame: each cable as a line strip A_i -> B_i (cables 1-6) or
//! A_i -> C_(i-6) -> B_i (cables 7-12, over the effector's pulleys), coloured from blue
//! (tension_min) to red (twice the largest tension of the first logged step, at most
//! tension_max); a slack cable (commanded tension below tension_min) is drawn thin and grey
//! with a "slack" label. The spreader and the end-effector are boxes spanning their
//! attachment points, locked to their frames; the rotator is the outline and fill of the
//! convex hull of the upper cables' anchors A_1..A_6 (the triangle of Table I; the lower
//! cables' anchors A_7, A_8 lie outside it).

use crate::euler::rotation_zyx;
use crate::plant::kinematics::CABLES;
use crate::plant::Geometry;
use crate::sim::Outputs;
use foxglove::messages::{
    line_primitive, Color, CubePrimitive, FrameTransform, FrameTransforms, LinePrimitive, Point3,
    Pose, Quaternion, SceneEntity, SceneUpdate, TextPrimitive, Timestamp, TriangleListPrimitive,
    Vector3 as FgVector3,
};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// Frame names, root first.
pub const FRAMES: [&str; 5] = ["map", "world", "rotator", "spreader", "effector"];

/// A foxglove timestamp from Unix nanoseconds (saturating at the format's range).
pub fn timestamp(ns: u64) -> Timestamp {
    let sec = (ns / 1_000_000_000).min(u64::from(u32::MAX)) as u32;
    Timestamp::new(sec, (ns % 1_000_000_000) as u32)
}

fn quaternion(r: &Matrix3<f64>) -> Quaternion {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    Quaternion {
        x: q.i,
        y: q.j,
        z: q.k,
        w: q.w,
    }
}

fn fg_vec(v: &Vector3<f64>) -> FgVector3 {
    FgVector3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn point(v: &Vector3<f64>) -> Point3 {
    Point3 {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn transform(
    ts: Timestamp,
    parent: &str,
    child: &str,
    p: &Vector3<f64>,
    r: &Matrix3<f64>,
) -> FrameTransform {
    FrameTransform {
        timestamp: Some(ts),
        parent_frame_id: parent.to_string(),
        child_frame_id: child.to_string(),
        translation: Some(fg_vec(p)),
        rotation: Some(quaternion(r)),
    }
}

/// The poses of A in N, and of B and C in A.
struct Poses {
    a: (Vector3<f64>, Matrix3<f64>),
    b: (Vector3<f64>, Matrix3<f64>),
    c: (Vector3<f64>, Matrix3<f64>),
}

fn poses(o: &Outputs) -> Poses {
    let x = &o.x;
    Poses {
        a: (o.rotator.position, rotation_zyx(&o.rotator.attitude)),
        b: (
            Vector3::new(x[0], x[1], x[2]),
            rotation_zyx(&Vector3::new(x[3], x[4], x[5])),
        ),
        c: (
            Vector3::new(x[6], x[7], x[8]),
            rotation_zyx(&Vector3::new(x[9], x[10], x[11])),
        ),
    }
}

/// The `/tf` message of one step.
pub fn frame_transforms(o: &Outputs, ts: Timestamp) -> FrameTransforms {
    let p = poses(o);
    // ENU <- NED: x_e = y_n, y_e = x_n, z_e = -z_n.
    let enu_from_ned = Matrix3::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0);
    let r_bc = p.b.1.transpose() * p.c.1;
    let p_bc = p.b.1.transpose() * (p.c.0 - p.b.0);
    FrameTransforms {
        transforms: vec![
            transform(ts, "map", "world", &Vector3::zeros(), &enu_from_ned),
            transform(ts, "world", "rotator", &p.a.0, &p.a.1),
            transform(ts, "rotator", "spreader", &p.b.0, &p.b.1),
            transform(ts, "spreader", "effector", &p_bc, &r_bc),
        ],
    }
}

/// Static pieces of the scene, built once from the geometry.
#[derive(Debug, Clone)]
pub struct SceneBuilder {
    geometry: Geometry,
    tension_min: f64,
    tension_max: f64,
    /// Upper end of the colour scale, fixed at the first scene.
    scale_high: Option<f64>,
    spreader_box: (Vector3<f64>, Vector3<f64>),
    effector_box: (Vector3<f64>, Vector3<f64>),
    rotator_hull: Vec<Vector3<f64>>,
}

/// Centre and size of the box spanning `points`, at least `min_size` on each axis.
fn bounding_box(points: &[Vector3<f64>], min_size: f64) -> (Vector3<f64>, Vector3<f64>) {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let size = (hi - lo).map(|s| s.max(min_size));
    ((lo + hi) * 0.5, size)
}

/// Convex hull of the points' x-y projection, counter-clockwise (gift wrapping).
fn hull_xy(points: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let mut pts: Vec<Vector3<f64>> = Vec::new();
    for p in points {
        if !pts.iter().any(|q| (q - p).norm() < 1e-9) {
            pts.push(*p);
        }
    }
    if pts.len() < 3 {
        return pts;
    }
    let start = (0..pts.len())
        .min_by(|&i, &j| {
            pts[i]
                .x
                .total_cmp(&pts[j].x)
                .then(pts[i].y.total_cmp(&pts[j].y))
        })
        .unwrap_or(0);
    let cross = |o: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>| {
        (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
    };
    let mut hull = Vec::new();
    let mut current = start;
    loop {
        hull.push(pts[current]);
        let mut next = (current + 1) % pts.len();
        for k in 0..pts.len() {
            if cross(&pts[current], &pts[next], &pts[k]) < 0.0 {
                next = k;
            }
        }
        current = next;
        if current == start || hull.len() > pts.len() {
            break;
        }
    }
    hull
}

fn color(r: f64, g: f64, b: f64, a: f64) -> Color {
    Color { r, g, b, a }
}

fn identity_pose(position: &Vector3<f64>) -> Pose {
    Pose {
        position: Some(fg_vec(position)),
        orientation: Some(Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }),
    }
}

impl SceneBuilder {
    /// The builder for a geometry and tension limits (N).
    pub fn new(geometry: &Geometry, tension_min: f64, tension_max: f64) -> Self {
        Self {
            geometry: *geometry,
            tension_min,
            tension_max,
            scale_high: None,
            spreader_box: bounding_box(&geometry.spreader, 0.2),
            effector_box: bounding_box(&geometry.effector, 0.5),
            rotator_hull: hull_xy(&geometry.rotator[..6]),
        }
    }

    /// Blue (tension_min) to red (the scale's top) colour of a tension.
    fn tension_color(&self, t: f64) -> Color {
        let hi = self.scale_high.unwrap_or(self.tension_max);
        let span = (hi - self.tension_min).max(1e-9);
        let u = ((t - self.tension_min) / span).clamp(0.0, 1.0);
        color(u, 0.2 * (1.0 - (2.0 * u - 1.0).abs()), 1.0 - u, 1.0)
    }

    /// The `/scene` message of one step.
    pub fn scene_update(&mut self, o: &Outputs, ts: Timestamp) -> SceneUpdate {
        if self.scale_high.is_none() {
            let top = o.tension.iter().cloned().fold(self.tension_min, f64::max);
            let high = (2.0 * top).min(self.tension_max);
            self.scale_high = Some(if high > self.tension_min {
                high
            } else {
                self.tension_max
            });
        }
        let p = poses(o);
        let g = &self.geometry;
        let mut lines = Vec::with_capacity(CABLES);
        let mut texts = Vec::new();
        for i in 0..CABLES {
            let a = g.rotator[i];
            let b = p.b.0 + p.b.1 * g.spreader[i];
            let mut pts = vec![point(&a)];
            if i >= 6 {
                pts.push(point(&(p.c.0 + p.c.1 * g.effector[i - 6])));
            }
            pts.push(point(&b));
            let (thickness, c) = if o.slack[i] {
                (0.02, color(0.6, 0.6, 0.6, 0.8))
            } else {
                (0.05, self.tension_color(o.tension[i]))
            };
            if o.slack[i] {
                texts.push(TextPrimitive {
                    pose: Some(identity_pose(&((a + b) * 0.5))),
                    billboard: true,
                    font_size: 14.0,
                    scale_invariant: true,
                    color: Some(color(1.0, 1.0, 0.0, 1.0)),
                    text: format!("cable {} slack", i + 1),
                });
            }
            lines.push(LinePrimitive {
                r#type: line_primitive::Type::LineStrip as i32,
                pose: Some(identity_pose(&Vector3::zeros())),
                thickness,
                scale_invariant: false,
                points: pts,
                color: Some(c),
                colors: Vec::new(),
                indices: Vec::new(),
            });
        }
        let cables = SceneEntity {
            timestamp: Some(ts),
            frame_id: "rotator".into(),
            id: "cables".into(),
            lines,
            texts,
            ..Default::default()
        };
        let block =
            |frame: &str, (centre, size): (Vector3<f64>, Vector3<f64>), c: Color| SceneEntity {
                timestamp: Some(ts),
                frame_id: frame.into(),
                id: frame.into(),
                frame_locked: true,
                cubes: vec![CubePrimitive {
                    pose: Some(identity_pose(&centre)),
                    size: Some(fg_vec(&size)),
                    color: Some(c),
                }],
                ..Default::default()
            };
        let spreader = block("spreader", self.spreader_box, color(0.9, 0.6, 0.1, 0.6));
        let effector = block("effector", self.effector_box, color(0.2, 0.7, 0.3, 0.6));
        let hull: Vec<Point3> = self.rotator_hull.iter().map(point).collect();
        let mut fill = Vec::new();
        for k in 1..hull.len().saturating_sub(1) {
            fill.extend([hull[0], hull[k], hull[k + 1]]);
        }
        let rotator = SceneEntity {
            timestamp: Some(ts),
            frame_id: "rotator".into(),
            id: "rotator".into(),
            frame_locked: true,
            lines: vec![LinePrimitive {
                r#type: line_primitive::Type::LineLoop as i32,
                pose: Some(identity_pose(&Vector3::zeros())),
                thickness: 0.08,
                points: hull,
                color: Some(color(0.8, 0.8, 0.9, 1.0)),
                ..Default::default()
            }],
            triangles: vec![TriangleListPrimitive {
                pose: Some(identity_pose(&Vector3::zeros())),
                points: fill,
                color: Some(color(0.5, 0.5, 0.6, 0.3)),
                ..Default::default()
            }],
            ..Default::default()
        };
        SceneUpdate {
            deletions: Vec::new(),
            entities: vec![rotator, cables, spreader, effector],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_upper_anchors_of_table_one_make_a_triangle() {
        let hull = hull_xy(&Geometry::table_one().rotator[..6]);
        assert_eq!(hull.len(), 3, "{hull:?}");
        for corner in [(0.0, 3.6), (-3.1, -1.8), (3.1, -1.8)] {
            assert!(hull
                .iter()
                .any(|p| (p.x - corner.0).abs() < 1e-12 && (p.y - corner.1).abs() < 1e-12));
        }
    }

    #[test]
    fn a_zyx_rotation_becomes_the_same_quaternion() {
        let psi = Vector3::new(0.1, -0.2, 0.3);
        let q = quaternion(&rotation_zyx(&psi));
        let expect = UnitQuaternion::from_euler_angles(0.1, -0.2, 0.3);
        let dot = q.x * expect.i + q.y * expect.j + q.z * expect.k + q.w * expect.w;
        assert!((dot.abs() - 1.0).abs() < 1e-12, "dot {dot}");
    }
}
