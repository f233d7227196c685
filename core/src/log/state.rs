//! The `/state` topic: one protobuf message `cablerobot.State` per logged step.
//!
//! Protobuf, not JSON: the benchmark (`benches/logging.rs`) measures both encodings of the same
//! step, and protobuf is about a third of the bytes and several times faster to encode, with
//! doubles kept bit for bit. Foxglove decodes it from the schema stored in the file (a
//! `FileDescriptorSet`), and its Plot panel addresses the fields plainly:
//! `/state.tension[3]` (cable 4; arrays are 0-based, cable k is index k-1),
//! `/state.effector.z`, `/state.rotator.down`, `/state.rotator_force.down`, `/state.error_norm`.
//!
//! The message is derived from the output rows ([`crate::sim::table`]), so that a new output is
//! one row for the FMU, the CSV, the XML, the docs and `/state`. Where an output goes follows
//! from its name ([`place`]):
//! - `cable[k].f` is element k-1 of the repeated field `f` (`tension`, `slack`, ...), and
//!   `winch[k].f` element k-1 of `winch_f` (`/state.winch_speed[3]`, `/state.winch_power[3]`);
//! - `a.b[k].f` is element k-1 of the repeated field `a_b_f` (`contact.corner[2].force` is
//!   `/state.contact_corner_force[1]`);
//! - `contact.f` is the field `contact_f` (`/state.contact_state`), `contact.force.down`
//!   `contact_force.down`;
//! - `control.f` is the field `f` (`error_norm`, `allocation_count`, ...);
//! - `a.b.f` is the field `f` of the message `a_b` (`rotator.force.down` is
//!   `rotator_force.down`), and `a.f` the field `f` of the message `a` (`spreader.x`), but for
//!   the effector's position in N, `effector.north|east|down`, which is `effector_ned`;
//! - anything else is a field named after the row with its dots as underscores.
//!
//! Besides the outputs, the message carries the step's time, the rotator's motion inputs, the
//! two targets and the controller's error and signal vectors ([`EXTRAS`]). Fields are numbered
//! in that order: the extras keep the numbers they had in the first release, and the rows'
//! fields take the others in the rows' order. Each file stores its own schema, so a number that
//! moves between releases changes nothing for a reader; names are what layouts and plots use,
//! and they never change.
//!
//! Proto3 leaves zero-valued singular fields out of the bytes (readers fill in 0.0), which keeps
//! resting rates and zero targets free; the first release's arrays are always complete, and
//! arrays added since are left out while all zero (`COMPLETE_ARRAYS`). Unlike prost, a double is
//! left out only when its bits are those of +0.0, so -0.0 is kept bit for bit.

use crate::sim::table::output_rows;
use crate::sim::Outputs;
use crate::table::{Kind, Row, Value};
use prost::Message;
use prost_types::field_descriptor_proto::{Label, Type};
use prost_types::{DescriptorProto, FieldDescriptorProto, FileDescriptorProto, FileDescriptorSet};

/// The fully qualified schema name of `/state`.
pub const STATE_SCHEMA_NAME: &str = "cablerobot.State";

/// Where an output row goes in `/state`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Place {
    /// A singular field of this name.
    Field(String),
    /// Element `index` of this repeated field.
    Element(String, usize),
    /// The field `member` of the message field `field`.
    Member(String, String),
}

/// Where the output named `name` goes in `/state` (see the module's documentation).
pub fn place(name: &str) -> Place {
    if let Some(rest) = name.strip_prefix("cable[") {
        if let Some((k, field)) = rest.split_once("].") {
            if let Ok(k) = k.parse::<usize>() {
                return Place::Element(field.to_string(), k.saturating_sub(1));
            }
        }
    }
    if let Some(rest) = name.strip_prefix("winch[") {
        if let Some((k, field)) = rest.split_once("].") {
            if let Ok(k) = k.parse::<usize>() {
                return Place::Element(format!("winch_{field}"), k.saturating_sub(1));
            }
        }
    }
    // `a.b[k].f` (contact.corner[k].force): element k-1 of the repeated field `a_b_f`
    if let Some((head, rest)) = name.split_once('[') {
        if let (Some((a, b)), Some((k, f))) = (head.split_once('.'), rest.split_once("].")) {
            if let Ok(k) = k.parse::<usize>() {
                return Place::Element(format!("{a}_{b}_{f}"), k.saturating_sub(1));
            }
        }
    }
    if let Some(field) = name.strip_prefix("control.") {
        if !field.contains('.') {
            return Place::Field(field.to_string());
        }
    }
    // the contact's figures (integers among them) are fields of their own: `contact_state`
    if let Some(field) = name.strip_prefix("contact.") {
        if !field.contains('.') {
            return Place::Field(format!("contact_{field}"));
        }
    }
    let parts: Vec<&str> = name.split('.').collect();
    match parts.as_slice() {
        ["effector", d @ ("north" | "east" | "down")] => {
            Place::Member("effector_ned".into(), (*d).into())
        }
        [a, f] => Place::Member((*a).into(), (*f).into()),
        [a, b, f] => Place::Member(format!("{a}_{b}"), (*f).into()),
        _ => Place::Field(name.replace(['.', '[', ']'], "_")),
    }
}

/// A field of `/state` that is no output row: read from the outputs directly.
#[derive(Clone, Copy)]
pub struct Extra {
    /// The field's name.
    pub name: &'static str,
    /// Its number.
    pub number: u32,
    /// How it is read.
    pub read: ExtraRead,
}

/// How an [`Extra`] is read and declared.
#[derive(Clone, Copy)]
pub enum ExtraRead {
    /// A singular double.
    Double(fn(&Outputs) -> f64),
    /// A packed repeated double.
    Doubles(fn(&Outputs) -> &[f64]),
    /// A message of doubles numbered 1, 2, ...: its type name, its field names, and the values
    /// (the first `names.len()` are used).
    Message(
        &'static str,
        &'static [&'static str],
        fn(&Outputs) -> [f64; 18],
    ),
}

/// The fields of `/state` that are not output rows, with their numbers.
pub static EXTRAS: [Extra; 6] = [
    Extra {
        name: "time",
        number: 1,
        read: ExtraRead::Double(|o| o.time),
    },
    Extra {
        name: "rotator",
        number: 2,
        read: ExtraRead::Message("Rotator", &ROTATOR_FIELDS, rotator),
    },
    Extra {
        name: "target_spreader",
        number: 3,
        read: ExtraRead::Message("Target", &TARGET_FIELDS, |o| target_of(o, 0)),
    },
    Extra {
        name: "target_effector",
        number: 4,
        read: ExtraRead::Message("Target", &TARGET_FIELDS, |o| target_of(o, 6)),
    },
    Extra {
        name: "error",
        number: 13,
        read: ExtraRead::Doubles(|o| o.error.as_slice()),
    },
    Extra {
        name: "surface",
        number: 14,
        read: ExtraRead::Doubles(|o| o.signal.as_slice()),
    },
];

/// One field of `/state` made of output rows (indices into [`StateLayout`]'s rows).
#[derive(Debug, Clone)]
enum Part {
    /// A singular field: one row.
    Single(usize),
    /// A repeated field: its rows in element order.
    Repeated(Vec<usize>),
    /// A message field: its type name and its members (name, row), numbered 1, 2, ...
    Message(String, Vec<(String, usize)>),
}

/// A field of `/state`, in number order.
#[derive(Clone)]
enum StateField {
    Extra(Extra),
    Rows {
        name: String,
        number: u32,
        kind: Kind,
        part: Part,
        /// An array left out while all its elements are zero ([`COMPLETE_ARRAYS`]).
        sparse: bool,
    },
}

/// The arrays of the first release, always written whole; every array added since (the
/// cables' stretch, the winches' payout, speed, torque, power and limits) is left out of a
/// message while all its elements are zero, as proto3 leaves out zero singular fields, so that
/// a robot on ideal winches does not log twelve zero torques a step.
const COMPLETE_ARRAYS: [&str; 6] = [
    "tension",
    "tension_cmd",
    "length",
    "length_rate",
    "slack",
    "saturated",
];

/// The fields of `cablerobot.State`, derived once from the output rows: [`StateLayout::encode`]
/// writes them and [`StateLayout::descriptor_set`] declares them.
pub struct StateLayout {
    rows: Vec<Row<Outputs>>,
    slots: Vec<StateField>,
}

impl Default for StateLayout {
    fn default() -> Self {
        Self::new(output_rows())
    }
}

/// The CamelCase type name of a message field (`rotator_force` is `RotatorForce`).
fn type_name(field: &str) -> String {
    field
        .split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

impl StateLayout {
    /// The layout of `rows` (the output rows) and the [`EXTRAS`].
    ///
    /// Panics (a programming error that the tests catch) when two rows take one place, when
    /// the rows of one field are of different kinds, or when an array has a gap.
    pub fn new(rows: Vec<Row<Outputs>>) -> Self {
        // fields in order of their first row
        let mut fields: Vec<(String, Kind, Part)> = Vec::new();
        for (i, row) in rows.iter().enumerate() {
            let place = place(&row.name);
            let (name, kind) = match &place {
                Place::Field(f) | Place::Element(f, _) => (f.clone(), row.kind),
                Place::Member(f, _) => (f.clone(), Kind::Real),
            };
            assert!(
                row.kind != Kind::String && (kind == row.kind),
                "/state: {} is a {:?}; messages hold Reals only",
                row.name,
                row.kind
            );
            let at = fields.iter().position(|(n, ..)| *n == name);
            match (place, at) {
                (Place::Field(_), None) => fields.push((name, kind, Part::Single(i))),
                (Place::Element(_, k), None) => {
                    assert_eq!(k, 0, "/state: {} starts the array {name}", row.name);
                    fields.push((name, kind, Part::Repeated(vec![i])));
                }
                (Place::Member(_, m), None) => {
                    let ty = type_name(&name);
                    fields.push((name, kind, Part::Message(ty, vec![(m, i)])));
                }
                (Place::Element(_, k), Some(at)) => match &mut fields[at] {
                    (_, kd, Part::Repeated(v)) if *kd == row.kind && v.len() == k => v.push(i),
                    _ => panic!("/state: {} does not continue the array {name}", row.name),
                },
                (Place::Member(_, m), Some(at)) => match &mut fields[at] {
                    (_, _, Part::Message(_, v)) if v.iter().all(|(n, _)| *n != m) => v.push((m, i)),
                    _ => panic!("/state: {} takes a place already taken", row.name),
                },
                (Place::Field(_), Some(_)) => panic!("/state: {} is there twice", row.name),
            }
        }
        // Messages with the same members share one type, named after the first: spreader and
        // effector are both `Spreader` messages... unless the first release's names apply.
        let mut slots: Vec<StateField> = EXTRAS.iter().copied().map(StateField::Extra).collect();
        let taken = |n: u32, slots: &[StateField]| {
            slots.iter().any(|s| match s {
                StateField::Extra(e) => e.number == n,
                StateField::Rows { number, .. } => *number == n,
            })
        };
        let mut next = 1;
        for (name, kind, mut part) in fields {
            while taken(next, &slots) {
                next += 1;
            }
            if let Part::Message(ty, members) = &mut part {
                *ty = known_type(members).map_or_else(|| ty.clone(), str::to_string);
                assert!(
                    members.len() <= 18,
                    "/state: message {name} has over 18 fields"
                );
            }
            let sparse =
                matches!(part, Part::Repeated(_)) && !COMPLETE_ARRAYS.contains(&name.as_str());
            slots.push(StateField::Rows {
                name,
                number: next,
                kind,
                part,
                sparse,
            });
        }
        slots.sort_by_key(|s| match s {
            StateField::Extra(e) => e.number,
            StateField::Rows { number, .. } => *number,
        });
        Self { rows, slots }
    }

    /// The field names of `cablerobot.State`, in number order.
    pub fn field_names(&self) -> Vec<&str> {
        self.slots
            .iter()
            .map(|s| match s {
                StateField::Extra(e) => e.name,
                StateField::Rows { name, .. } => name.as_str(),
            })
            .collect()
    }

    /// Appends the `/state` message of step `o` to `buf`: every field, written directly (no
    /// intermediate message, no allocation once `buf` has grown to a message's size).
    pub fn encode(&self, o: &Outputs, buf: &mut Vec<u8>) {
        let mut w = wire::Out { bytes: buf };
        let real = |i: usize| match self.rows[i].get(o) {
            Value::Real(x) => x,
            other => other.as_f64(),
        };
        for slot in &self.slots {
            match slot {
                StateField::Extra(e) => match e.read {
                    ExtraRead::Double(get) => w.double(e.number, get(o)),
                    ExtraRead::Doubles(get) => w.packed_doubles(e.number, get(o).iter().copied()),
                    ExtraRead::Message(_, names, get) => {
                        w.doubles_message(e.number, &get(o)[..names.len()])
                    }
                },
                StateField::Rows {
                    sparse: true,
                    part: Part::Repeated(rows),
                    ..
                } if rows
                    .iter()
                    .all(|&i| self.rows[i].get(o).as_f64().to_bits() == 0) => {}
                StateField::Rows {
                    number, kind, part, ..
                } => match (part, kind) {
                    (Part::Single(i), Kind::Real) => w.double(*number, real(*i)),
                    (Part::Single(i), _) => w.varint_field(*number, varint(&self.rows[*i].get(o))),
                    (Part::Repeated(rows), Kind::Real) => {
                        w.packed_doubles(*number, rows.iter().map(|&i| real(i)))
                    }
                    (Part::Repeated(rows), _) => w.packed_varints(
                        *number,
                        rows.iter().map(|&i| varint(&self.rows[i].get(o))),
                    ),
                    (Part::Message(_, members), _) => {
                        let mut values = [0.0; 18];
                        for (v, (_, i)) in values.iter_mut().zip(members) {
                            *v = real(*i);
                        }
                        w.doubles_message(*number, &values[..members.len()])
                    }
                },
            }
        }
    }

    /// The `FileDescriptorSet` of `cablerobot.State` (the MCAP schema data, encoding
    /// `protobuf`), declared from the same fields [`StateLayout::encode`] writes.
    pub fn descriptor_set(&self) -> Vec<u8> {
        use Label::{Optional, Repeated};
        let mut fields = Vec::new();
        let mut messages: Vec<DescriptorProto> = Vec::new();
        let mut declare = |ty: &str, names: &[&str]| {
            if messages.iter().all(|m| m.name.as_deref() != Some(ty)) {
                messages.push(doubles_message(ty, names));
            }
        };
        for slot in &self.slots {
            fields.push(match slot {
                StateField::Extra(e) => {
                    let n = e.number as i32;
                    match e.read {
                        ExtraRead::Double(_) => field(e.name, n, Type::Double, Optional, None),
                        ExtraRead::Doubles(_) => field(e.name, n, Type::Double, Repeated, None),
                        ExtraRead::Message(ty, names, _) => {
                            declare(ty, names);
                            field(e.name, n, Type::Message, Optional, Some(ty))
                        }
                    }
                }
                StateField::Rows {
                    name,
                    number,
                    kind,
                    part,
                    ..
                } => {
                    let n = *number as i32;
                    let ty = proto_type(*kind);
                    match part {
                        Part::Single(_) => field(name, n, ty, Optional, None),
                        Part::Repeated(_) => field(name, n, ty, Repeated, None),
                        Part::Message(t, members) => {
                            let names: Vec<&str> =
                                members.iter().map(|(m, _)| m.as_str()).collect();
                            declare(t, &names);
                            field(name, n, Type::Message, Optional, Some(t))
                        }
                    }
                }
            });
        }
        let state = DescriptorProto {
            name: Some("State".into()),
            field: fields,
            ..Default::default()
        };
        let file = FileDescriptorProto {
            name: Some("cablerobot/state.proto".into()),
            package: Some("cablerobot".into()),
            syntax: Some("proto3".into()),
            message_type: std::iter::once(state).chain(messages).collect(),
            ..Default::default()
        };
        FileDescriptorSet { file: vec![file] }.encode_to_vec()
    }
}

/// The first release's type names for the messages whose members they had.
fn known_type(members: &[(String, usize)]) -> Option<&'static str> {
    let names: Vec<&str> = members.iter().map(|(m, _)| m.as_str()).collect();
    if names == PLATFORM_FIELDS {
        Some("Platform")
    } else if names == NED_FIELDS {
        Some("Ned")
    } else {
        None
    }
}

/// The protobuf type of a row's kind.
fn proto_type(kind: Kind) -> Type {
    match kind {
        Kind::Real => Type::Double,
        Kind::Integer => Type::Int32,
        Kind::Boolean => Type::Bool,
        Kind::String => Type::String,
    }
}

/// An Integer or Boolean value as a protobuf varint (int32: a negative value is sign-extended
/// to 64 bits, as protobuf writes it).
fn varint(v: &Value) -> u64 {
    match *v {
        Value::Integer(i) => i64::from(i) as u64,
        Value::Boolean(b) => u64::from(b),
        Value::Real(_) | Value::String(_) => 0,
    }
}

/// The `FileDescriptorSet` of `cablerobot.State` for the output rows.
pub fn state_descriptor_set() -> Vec<u8> {
    StateLayout::default().descriptor_set()
}

fn rotator(o: &Outputs) -> [f64; 18] {
    let r = &o.rotator;
    let mut a = [0.0; 18];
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
        a[3 * k..3 * k + 3].copy_from_slice(v.as_slice());
    }
    a
}

fn target_of(o: &Outputs, i: usize) -> [f64; 18] {
    let mut t = [0.0; 18];
    t[0..6].copy_from_slice(&o.target.x.as_slice()[i..i + 6]);
    t[6..12].copy_from_slice(&o.target.v.as_slice()[i..i + 6]);
    t[12..18].copy_from_slice(&o.target.a.as_slice()[i..i + 6]);
    t
}

/// The few protobuf wire-format pieces [`StateLayout::encode`] needs.
mod wire {
    const VARINT: u32 = 0;
    const FIXED64: u32 = 1;
    const LEN: u32 = 2;

    pub struct Out<'a> {
        pub bytes: &'a mut Vec<u8>,
    }

    impl Out<'_> {
        fn varint(&mut self, mut v: u64) {
            while v >= 0x80 {
                self.bytes.push((v as u8) | 0x80);
                v >>= 7;
            }
            self.bytes.push(v as u8);
        }

        fn key(&mut self, field: u32, wire_type: u32) {
            self.varint(u64::from((field << 3) | wire_type));
        }

        /// A singular varint (bool, int32), left out when 0 (as proto3 does).
        pub fn varint_field(&mut self, field: u32, v: u64) {
            if v != 0 {
                self.key(field, VARINT);
                self.varint(v);
            }
        }

        /// A singular double, left out when it is +0.0 (bit for bit).
        pub fn double(&mut self, field: u32, v: f64) {
            if v.to_bits() != 0 {
                self.key(field, FIXED64);
                self.bytes.extend_from_slice(&v.to_le_bytes());
            }
        }

        /// A message of doubles numbered 1, 2, ... in the order of `values` (fields from 16 on
        /// take two-byte keys).
        pub fn doubles_message(&mut self, field: u32, values: &[f64]) {
            let len: u64 = (1..)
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
        pub fn packed_doubles(&mut self, field: u32, values: impl ExactSizeIterator<Item = f64>) {
            self.key(field, LEN);
            self.varint(8 * values.len() as u64);
            for v in values {
                self.bytes.extend_from_slice(&v.to_le_bytes());
            }
        }

        /// A packed repeated varint (bools, int32s).
        pub fn packed_varints(&mut self, field: u32, values: impl Iterator<Item = u64> + Clone) {
            let len: u64 = values
                .clone()
                .map(|v| u64::from((64 - (v | 1).leading_zeros()).div_ceil(7)))
                .sum();
            self.key(field, LEN);
            self.varint(len);
            for v in values {
                self.varint(v);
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

const NED_FIELDS: [&str; 3] = ["north", "east", "down"];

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

/// A target's fields: a platform's, then the accelerations.
const TARGET_FIELDS: [&str; 18] = [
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
    "a_x",
    "a_y",
    "a_z",
    "roll_acc",
    "pitch_acc",
    "yaw_acc",
];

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_go_where_their_names_say() {
        assert_eq!(
            place("cable[4].tension"),
            Place::Element("tension".into(), 3)
        );
        assert_eq!(
            place("winch[12].power"),
            Place::Element("winch_power".into(), 11)
        );
        assert_eq!(
            place("winch.power_total"),
            Place::Member("winch".into(), "power_total".into())
        );
        assert_eq!(
            place("control.error_norm"),
            Place::Field("error_norm".into())
        );
        assert_eq!(
            place("rotator.force.down"),
            Place::Member("rotator_force".into(), "down".into())
        );
        assert_eq!(
            place("effector.north"),
            Place::Member("effector_ned".into(), "north".into())
        );
        assert_eq!(
            place("spreader.yaw_rate"),
            Place::Member("spreader".into(), "yaw_rate".into())
        );
    }

    #[test]
    fn the_first_releases_fields_keep_their_names_and_every_output_is_a_field() {
        let layout = StateLayout::default();
        let names = layout.field_names();
        for f in [
            "time",
            "rotator",
            "target_spreader",
            "target_effector",
            "tension",
            "tension_cmd",
            "length",
            "length_rate",
            "slack",
            "saturated",
            "spreader",
            "effector",
            "error",
            "surface",
            "error_norm",
            "surface_norm",
            "effector_ned",
            "rotator_force",
            "rotator_moment",
            "tension_margin_low",
            "tension_margin_high",
            "allocation_active",
            "allocation_count",
            "residual_effector_force",
            "residual_effector_moment",
            "residual_spreader_position",
            "residual_spreader_attitude",
        ] {
            assert!(names.contains(&f), "/state lost {f}: {names:?}");
        }
        // the two counts were outputs the hand-written message left out
        assert!(names.contains(&"slack_count") && names.contains(&"saturated_count"));
    }

    /// A new output row, added in this test build only, reaches `/state` with no other edit.
    #[test]
    fn a_new_output_row_is_a_state_field() {
        let mut rows = output_rows();
        rows.push(Row::output(
            "control.second_probe",
            "N",
            Kind::Real,
            "A test row",
            0,
            |o, _| Value::Real(o.time * 2.0),
        ));
        let layout = StateLayout::new(rows);
        assert!(layout.field_names().contains(&"second_probe"));
        let pool = prost_types::FileDescriptorSet::decode(layout.descriptor_set().as_slice())
            .expect("a descriptor set");
        let state = &pool.file[0].message_type[0];
        assert!(state.field.iter().any(|f| f.name() == "second_probe"));
    }
}
