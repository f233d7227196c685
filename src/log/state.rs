//! The `/state` topic: one protobuf message `cablerobot.State` per logged step.
//!
//! Protobuf, not JSON: the benchmark (`benches/logging.rs`) measures both encodings of the same
//! step, and protobuf is about a third of the bytes and several times faster to encode, with
//! doubles kept bit for bit. Foxglove decodes it from the schema stored in the file (a
//! `FileDescriptorSet`), and its Plot panel addresses the fields plainly:
//! `/state.tension[3]` (cable 4; arrays are 0-based, cable k is index k-1),
//! `/state.effector.z`, `/state.rotator.down`, `/state.rotator_force.down`, `/state.error_norm`.
//!
//! Field names follow the FMU's variable names (`spreader.x`, `rotator.v_north`, ...).
//! Proto3 leaves zero-valued singular fields out of the bytes (readers fill in 0.0), which keeps
//! resting rates and zero targets free; arrays are always complete.

#![allow(missing_docs)] // the prost message fields are named after the FMU variables they carry

use crate::sim::Outputs;
use prost::Message;
use prost_types::field_descriptor_proto::{Label, Type};
use prost_types::{DescriptorProto, FieldDescriptorProto, FileDescriptorProto, FileDescriptorSet};

/// The fully qualified schema name of `/state`.
pub const STATE_SCHEMA_NAME: &str = "cablerobot.State";

/// Pose and rates of a platform (B or C) in A: x, y, z (m), zyx Euler roll, pitch, yaw (rad),
/// and their time derivatives (m/s, rad/s; Euler angle rates).
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Platform {
    #[prost(double, tag = "1")]
    pub x: f64,
    #[prost(double, tag = "2")]
    pub y: f64,
    #[prost(double, tag = "3")]
    pub z: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_x: f64,
    #[prost(double, tag = "8")]
    pub v_y: f64,
    #[prost(double, tag = "9")]
    pub v_z: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
}

/// A desired trajectory sample for one platform in A: pose, rates and accelerations.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Target {
    #[prost(double, tag = "1")]
    pub x: f64,
    #[prost(double, tag = "2")]
    pub y: f64,
    #[prost(double, tag = "3")]
    pub z: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_x: f64,
    #[prost(double, tag = "8")]
    pub v_y: f64,
    #[prost(double, tag = "9")]
    pub v_z: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
    #[prost(double, tag = "13")]
    pub a_x: f64,
    #[prost(double, tag = "14")]
    pub a_y: f64,
    #[prost(double, tag = "15")]
    pub a_z: f64,
    #[prost(double, tag = "16")]
    pub roll_acc: f64,
    #[prost(double, tag = "17")]
    pub pitch_acc: f64,
    #[prost(double, tag = "18")]
    pub yaw_acc: f64,
}

/// The rotator's motion in N, named as the FMU's `rotator.*` inputs.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Rotator {
    #[prost(double, tag = "1")]
    pub north: f64,
    #[prost(double, tag = "2")]
    pub east: f64,
    #[prost(double, tag = "3")]
    pub down: f64,
    #[prost(double, tag = "4")]
    pub roll: f64,
    #[prost(double, tag = "5")]
    pub pitch: f64,
    #[prost(double, tag = "6")]
    pub yaw: f64,
    #[prost(double, tag = "7")]
    pub v_north: f64,
    #[prost(double, tag = "8")]
    pub v_east: f64,
    #[prost(double, tag = "9")]
    pub v_down: f64,
    #[prost(double, tag = "10")]
    pub roll_rate: f64,
    #[prost(double, tag = "11")]
    pub pitch_rate: f64,
    #[prost(double, tag = "12")]
    pub yaw_rate: f64,
    #[prost(double, tag = "13")]
    pub a_north: f64,
    #[prost(double, tag = "14")]
    pub a_east: f64,
    #[prost(double, tag = "15")]
    pub a_down: f64,
    #[prost(double, tag = "16")]
    pub roll_acc: f64,
    #[prost(double, tag = "17")]
    pub pitch_acc: f64,
    #[prost(double, tag = "18")]
    pub yaw_acc: f64,
}

/// A vector in N: north, east, down.
#[derive(Clone, Copy, PartialEq, Message, serde::Serialize)]
pub struct Ned {
    #[prost(double, tag = "1")]
    pub north: f64,
    #[prost(double, tag = "2")]
    pub east: f64,
    #[prost(double, tag = "3")]
    pub down: f64,
}

/// One logged step: the FMU's outputs and inputs at one communication point.
#[derive(Clone, PartialEq, Message, serde::Serialize)]
pub struct State {
    /// Simulation time (s).
    #[prost(double, tag = "1")]
    pub time: f64,
    /// Rotator motion inputs, in N.
    #[prost(message, optional, tag = "2")]
    pub rotator: Option<Rotator>,
    /// Desired trajectory of B in A.
    #[prost(message, optional, tag = "3")]
    pub target_spreader: Option<Target>,
    /// Desired trajectory of C in A.
    #[prost(message, optional, tag = "4")]
    pub target_effector: Option<Target>,
    /// Applied tensions (N), cable 1..12 at index 0..11.
    #[prost(double, repeated, tag = "5")]
    pub tension: Vec<f64>,
    /// Commanded tensions (N).
    #[prost(double, repeated, tag = "6")]
    pub tension_cmd: Vec<f64>,
    /// Cable lengths (m).
    #[prost(double, repeated, tag = "7")]
    pub length: Vec<f64>,
    /// Cable length rates (m/s).
    #[prost(double, repeated, tag = "8")]
    pub length_rate: Vec<f64>,
    /// Commanded tension below tension_min.
    #[prost(bool, repeated, tag = "9")]
    pub slack: Vec<bool>,
    /// Commanded tension above tension_max.
    #[prost(bool, repeated, tag = "10")]
    pub saturated: Vec<bool>,
    /// B in A.
    #[prost(message, optional, tag = "11")]
    pub spreader: Option<Platform>,
    /// C in A.
    #[prost(message, optional, tag = "12")]
    pub effector: Option<Platform>,
    /// Tracking error x - x_d, in the order of x = [x_b, Psi_b, x_c, Psi_c].
    #[prost(double, repeated, tag = "13")]
    pub error: Vec<f64>,
    /// Sliding surface s (Eq. 27), same order.
    #[prost(double, repeated, tag = "14")]
    pub surface: Vec<f64>,
    /// |x - x_d|.
    #[prost(double, tag = "15")]
    pub error_norm: f64,
    /// |s|.
    #[prost(double, tag = "16")]
    pub surface_norm: f64,
    /// O_C in N (m).
    #[prost(message, optional, tag = "17")]
    pub effector_ned: Option<Ned>,
    /// The cables' force on the rotator, in N (N).
    #[prost(message, optional, tag = "18")]
    pub rotator_force: Option<Ned>,
    /// The cables' moment on the rotator about O_A, in N (N m).
    #[prost(message, optional, tag = "19")]
    pub rotator_moment: Option<Ned>,
}

fn platform(x: &[f64], v: &[f64]) -> Platform {
    Platform {
        x: x[0],
        y: x[1],
        z: x[2],
        roll: x[3],
        pitch: x[4],
        yaw: x[5],
        v_x: v[0],
        v_y: v[1],
        v_z: v[2],
        roll_rate: v[3],
        pitch_rate: v[4],
        yaw_rate: v[5],
    }
}

fn target(x: &[f64], v: &[f64], a: &[f64]) -> Target {
    Target {
        x: x[0],
        y: x[1],
        z: x[2],
        roll: x[3],
        pitch: x[4],
        yaw: x[5],
        v_x: v[0],
        v_y: v[1],
        v_z: v[2],
        roll_rate: v[3],
        pitch_rate: v[4],
        yaw_rate: v[5],
        a_x: a[0],
        a_y: a[1],
        a_z: a[2],
        roll_acc: a[3],
        pitch_acc: a[4],
        yaw_acc: a[5],
    }
}

fn ned(v: &nalgebra::Vector3<f64>) -> Ned {
    Ned {
        north: v.x,
        east: v.y,
        down: v.z,
    }
}

impl State {
    /// The state message of one step.
    pub fn from_outputs(o: &Outputs) -> Self {
        let mut s = Self::default();
        s.fill(o);
        s
    }

    /// Overwrites this message with the step `o`, reusing the arrays' memory.
    pub fn fill(&mut self, o: &Outputs) {
        fn set<T: Copy>(v: &mut Vec<T>, from: &[T]) {
            v.clear();
            v.extend_from_slice(from);
        }
        let r = &o.rotator;
        let (x, xd) = (o.x.as_slice(), o.x_dot.as_slice());
        let (tx, tv, ta) = (
            o.target.x.as_slice(),
            o.target.v.as_slice(),
            o.target.a.as_slice(),
        );
        self.time = o.time;
        self.rotator = Some(Rotator {
            north: r.position.x,
            east: r.position.y,
            down: r.position.z,
            roll: r.attitude.x,
            pitch: r.attitude.y,
            yaw: r.attitude.z,
            v_north: r.velocity.x,
            v_east: r.velocity.y,
            v_down: r.velocity.z,
            roll_rate: r.attitude_rate.x,
            pitch_rate: r.attitude_rate.y,
            yaw_rate: r.attitude_rate.z,
            a_north: r.acceleration.x,
            a_east: r.acceleration.y,
            a_down: r.acceleration.z,
            roll_acc: r.attitude_acc.x,
            pitch_acc: r.attitude_acc.y,
            yaw_acc: r.attitude_acc.z,
        });
        self.target_spreader = Some(target(&tx[0..6], &tv[0..6], &ta[0..6]));
        self.target_effector = Some(target(&tx[6..12], &tv[6..12], &ta[6..12]));
        set(&mut self.tension, &o.tension);
        set(&mut self.tension_cmd, &o.tension_cmd);
        set(&mut self.length, &o.length);
        set(&mut self.length_rate, &o.length_rate);
        set(&mut self.slack, &o.slack);
        set(&mut self.saturated, &o.saturated);
        self.spreader = Some(platform(&x[0..6], &xd[0..6]));
        self.effector = Some(platform(&x[6..12], &xd[6..12]));
        set(&mut self.error, o.error.as_slice());
        set(&mut self.surface, o.surface.as_slice());
        self.error_norm = o.error_norm();
        self.surface_norm = o.surface_norm();
        self.effector_ned = Some(ned(&o.effector_ned));
        self.rotator_force = Some(ned(&o.rotator_force));
        self.rotator_moment = Some(ned(&o.rotator_moment));
    }
}

/// Appends the `/state` message of step `o` to `buf`: the protobuf bytes of
/// [`State::from_outputs`]`(o)`, written directly (no intermediate message, no allocation once
/// `buf` has grown to a message's size, about 1.4 KiB at most).
///
/// The same wire format as prost's (proto3, fields in tag order, packed arrays), with one
/// difference that keeps every double bit for bit: a singular double is left out only when its
/// bits are those of +0.0, so -0.0 is written (prost leaves it out and readers then see +0.0).
pub fn encode(o: &Outputs, buf: &mut Vec<u8>) {
    let r = &o.rotator;
    let v3 = |v: &nalgebra::Vector3<f64>| [v.x, v.y, v.z];
    let mut rotator = [0.0; 18];
    for (k, v) in [
        &r.position,
        &r.attitude,
        &r.velocity,
        &r.attitude_rate,
        &r.acceleration,
        &r.attitude_acc,
    ]
    .into_iter()
    .enumerate()
    {
        rotator[3 * k..3 * k + 3].copy_from_slice(&v3(v));
    }
    let (x, xd) = (o.x.as_slice(), o.x_dot.as_slice());
    let (tx, tv, ta) = (
        o.target.x.as_slice(),
        o.target.v.as_slice(),
        o.target.a.as_slice(),
    );
    let target = |i: usize| {
        let mut t = [0.0; 18];
        t[0..6].copy_from_slice(&tx[i..i + 6]);
        t[6..12].copy_from_slice(&tv[i..i + 6]);
        t[12..18].copy_from_slice(&ta[i..i + 6]);
        t
    };
    let platform = |i: usize| {
        let mut p = [0.0; 12];
        p[0..6].copy_from_slice(&x[i..i + 6]);
        p[6..12].copy_from_slice(&xd[i..i + 6]);
        p
    };
    let mut w = wire::Out::new();
    w.double(1, o.time);
    w.doubles_message18(2, &rotator);
    w.doubles_message18(3, &target(0));
    w.doubles_message18(4, &target(6));
    w.packed_doubles(5, &o.tension);
    w.packed_doubles(6, &o.tension_cmd);
    w.packed_doubles(7, &o.length);
    w.packed_doubles(8, &o.length_rate);
    w.packed_bools(9, &o.slack);
    w.packed_bools(10, &o.saturated);
    w.doubles_message(11, &platform(0));
    w.doubles_message(12, &platform(6));
    w.packed_doubles(13, o.error.as_slice());
    w.packed_doubles(14, o.surface.as_slice());
    w.double(15, o.error_norm());
    w.double(16, o.surface_norm());
    w.doubles_message(17, &v3(&o.effector_ned));
    w.doubles_message(18, &v3(&o.rotator_force));
    w.doubles_message(19, &v3(&o.rotator_moment));
    buf.extend_from_slice(w.bytes());
}

/// The few protobuf wire-format pieces [`encode`] needs, written into a stack buffer that holds
/// the largest `/state` message.
mod wire {
    const FIXED64: u32 = 1;
    const LEN: u32 = 2;
    /// More than the largest `/state` message (every field present: 1442 bytes).
    const CAPACITY: usize = 1536;

    pub struct Out {
        bytes: [u8; CAPACITY],
        len: usize,
    }

    impl Out {
        pub fn new() -> Self {
            Self {
                bytes: [0; CAPACITY],
                len: 0,
            }
        }

        pub fn bytes(&self) -> &[u8] {
            &self.bytes[..self.len]
        }

        fn put(&mut self, b: &[u8]) {
            self.bytes[self.len..self.len + b.len()].copy_from_slice(b);
            self.len += b.len();
        }

        fn varint(&mut self, mut v: usize) {
            while v >= 0x80 {
                self.put(&[(v as u8) | 0x80]);
                v >>= 7;
            }
            self.put(&[v as u8]);
        }

        fn key(&mut self, field: u32, wire_type: u32) {
            self.varint(((field << 3) | wire_type) as usize);
        }

        /// A singular double, left out when it is +0.0 (bit for bit).
        pub fn double(&mut self, field: u32, v: f64) {
            if v.to_bits() != 0 {
                self.key(field, FIXED64);
                self.put(&v.to_le_bytes());
            }
        }

        /// A message of doubles numbered 1, 2, ... in the order of `values` (at most 15, so
        /// every key takes one byte).
        pub fn doubles_message<const N: usize>(&mut self, field: u32, values: &[f64; N]) {
            const { assert!(N <= 15) };
            let present = values.iter().filter(|v| v.to_bits() != 0).count();
            self.key(field, LEN);
            self.varint(9 * present);
            for (n, &v) in (1..).zip(values) {
                self.double(n, v);
            }
        }

        /// A message of 18 doubles (fields 16..=18 take two-byte keys).
        pub fn doubles_message18(&mut self, field: u32, values: &[f64; 18]) {
            let len: usize = (1..)
                .zip(values)
                .filter(|(_, v)| v.to_bits() != 0)
                .map(|(n, _)| if n < 16 { 9 } else { 10 })
                .sum();
            self.key(field, LEN);
            self.varint(len);
            for (n, &v) in (1..).zip(values) {
                self.double(n, v);
            }
        }

        /// A packed repeated double (always written: the arrays are never empty).
        pub fn packed_doubles(&mut self, field: u32, values: &[f64]) {
            self.key(field, LEN);
            self.varint(8 * values.len());
            for v in values {
                self.put(&v.to_le_bytes());
            }
        }

        /// A packed repeated bool.
        pub fn packed_bools(&mut self, field: u32, values: &[bool]) {
            self.key(field, LEN);
            self.varint(values.len());
            for &b in values {
                self.put(&[u8::from(b)]);
            }
        }
    }
}

fn field(
    name: &str,
    number: i32,
    ty: Type,
    label: Label,
    type_name: Option<&str>,
) -> FieldDescriptorProto {
    FieldDescriptorProto {
        name: Some(name.to_string()),
        number: Some(number),
        label: Some(label as i32),
        r#type: Some(ty as i32),
        type_name: type_name.map(|t| format!(".cablerobot.{t}")),
        json_name: Some(name.to_string()),
        ..Default::default()
    }
}

fn doubles_message(name: &str, fields: &[&str]) -> DescriptorProto {
    DescriptorProto {
        name: Some(name.to_string()),
        field: fields
            .iter()
            .zip(1..)
            .map(|(f, n)| field(f, n, Type::Double, Label::Optional, None))
            .collect(),
        ..Default::default()
    }
}

const PLATFORM_FIELDS: [&str; 12] = [
    "x",
    "y",
    "z",
    "roll",
    "pitch",
    "yaw",
    "v_x",
    "v_y",
    "v_z",
    "roll_rate",
    "pitch_rate",
    "yaw_rate",
];
const TARGET_ACC_FIELDS: [&str; 6] = ["a_x", "a_y", "a_z", "roll_acc", "pitch_acc", "yaw_acc"];
const ROTATOR_FIELDS: [&str; 18] = [
    "north",
    "east",
    "down",
    "roll",
    "pitch",
    "yaw",
    "v_north",
    "v_east",
    "v_down",
    "roll_rate",
    "pitch_rate",
    "yaw_rate",
    "a_north",
    "a_east",
    "a_down",
    "roll_acc",
    "pitch_acc",
    "yaw_acc",
];

/// The `FileDescriptorSet` of `cablerobot.State` (the MCAP schema data, encoding `protobuf`).
/// Written by hand to match the prost structs above; `tests/mcap_roundtrip.rs` decodes the
/// logged messages with it through a reflection decoder to keep the two in step.
pub fn state_descriptor_set() -> Vec<u8> {
    use Label::{Optional, Repeated};
    use Type::{Bool, Double, Message as Msg};
    let target_fields: Vec<&str> = PLATFORM_FIELDS
        .iter()
        .chain(TARGET_ACC_FIELDS.iter())
        .copied()
        .collect();
    let state = DescriptorProto {
        name: Some("State".into()),
        field: vec![
            field("time", 1, Double, Optional, None),
            field("rotator", 2, Msg, Optional, Some("Rotator")),
            field("target_spreader", 3, Msg, Optional, Some("Target")),
            field("target_effector", 4, Msg, Optional, Some("Target")),
            field("tension", 5, Double, Repeated, None),
            field("tension_cmd", 6, Double, Repeated, None),
            field("length", 7, Double, Repeated, None),
            field("length_rate", 8, Double, Repeated, None),
            field("slack", 9, Bool, Repeated, None),
            field("saturated", 10, Bool, Repeated, None),
            field("spreader", 11, Msg, Optional, Some("Platform")),
            field("effector", 12, Msg, Optional, Some("Platform")),
            field("error", 13, Double, Repeated, None),
            field("surface", 14, Double, Repeated, None),
            field("error_norm", 15, Double, Optional, None),
            field("surface_norm", 16, Double, Optional, None),
            field("effector_ned", 17, Msg, Optional, Some("Ned")),
            field("rotator_force", 18, Msg, Optional, Some("Ned")),
            field("rotator_moment", 19, Msg, Optional, Some("Ned")),
        ],
        ..Default::default()
    };
    let file = FileDescriptorProto {
        name: Some("cablerobot/state.proto".into()),
        package: Some("cablerobot".into()),
        syntax: Some("proto3".into()),
        message_type: vec![
            state,
            doubles_message("Platform", &PLATFORM_FIELDS),
            doubles_message("Target", &target_fields),
            doubles_message("Rotator", &ROTATOR_FIELDS),
            doubles_message("Ned", &["north", "east", "down"]),
        ],
        ..Default::default()
    };
    FileDescriptorSet { file: vec![file] }.encode_to_vec()
}
