//! Names of coordinates shared by the FMU variables, the scenario and trajectory CSV columns,
//! and the parameters: one list, so that `rotator.v_down` is spelled the same everywhere; and
//! the units of a pose's coordinates and their derivatives.

/// The rotator's pose coordinates in N, as in `rotator.<name>`: position, then zyx Euler angles.
pub const ROTATOR_AXES: [&str; 6] = ["north", "east", "down", "roll", "pitch", "yaw"];
/// Their rates, as in `rotator.<name>` (Euler angle rates for the angles).
pub const ROTATOR_RATES: [&str; 6] = [
    "v_north",
    "v_east",
    "v_down",
    "roll_rate",
    "pitch_rate",
    "yaw_rate",
];
/// Their accelerations, as in `rotator.<name>`.
pub const ROTATOR_ACCS: [&str; 6] = [
    "a_north",
    "a_east",
    "a_down",
    "roll_acc",
    "pitch_acc",
    "yaw_acc",
];
/// A platform's pose coordinates in A, as in `spreader.<name>`.
pub const POSE: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
/// Their rates, as in `spreader.<name>`.
pub const POSE_RATES: [&str; 6] = ["v_x", "v_y", "v_z", "roll_rate", "pitch_rate", "yaw_rate"];
/// Their accelerations, as in `target.spreader.<name>`.
pub const POSE_ACCS: [&str; 6] = ["a_x", "a_y", "a_z", "roll_acc", "pitch_acc", "yaw_acc"];
/// Vector components in a body frame.
pub const XYZ: [&str; 3] = ["x", "y", "z"];
/// Vector components in N.
pub const NED: [&str; 3] = ["north", "east", "down"];
/// The two platforms, in the order of the coordinates x = [spreader, effector].
pub const BODIES: [&str; 2] = ["spreader", "effector"];

/// The unit of a pose coordinate (`order` 0), of its rate (1) or of its acceleration (2): a
/// position's when `linear`, else an angle's.
pub fn motion_unit(order: usize, linear: bool) -> &'static str {
    const UNITS: [[&str; 2]; 3] = [["m", "rad"], ["m/s", "rad/s"], ["m/s2", "rad/s2"]];
    UNITS[order][usize::from(!linear)]
}
