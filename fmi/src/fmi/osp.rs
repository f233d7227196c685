//! The OSP extended model description (`<modelName>_OspModelDescription.xml`) of a model:
//! its variable groups, which libcosim couples one group connection at a time. Generated from
//! the model's table (`ModelInfo::osp`), so the units and names cannot drift from the FMU.

use super::variables::{base_units, VariableTable};
use std::fmt::Write as _;

/// One OSP variable group: its element (`LinearDisplacement`, `Force`, ...), its name and its
/// three variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OspGroup {
    /// The OSP element name.
    pub element: &'static str,
    /// The group's name.
    pub name: &'static str,
    /// The variables, in x, y, z (north, east, down) order.
    pub refs: [&'static str; 3],
}

/// A model's OSP description: the comment that opens the file and the groups.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Osp {
    /// The XML comment after the declaration (without `<!--` and `-->`).
    pub comment: &'static str,
    /// The variable groups.
    pub groups: &'static [OspGroup],
}

/// The file name next to the FMU: `<modelName>_OspModelDescription.xml`.
pub fn file_name(model_identifier: &str) -> String {
    format!("{model_identifier}_OspModelDescription.xml")
}

/// The OSP model description of the groups `osp` of a model with this table. Panics on a group
/// variable missing from the table (a programming error every test catches).
pub fn osp_model_description(table: &VariableTable, osp: &Osp) -> String {
    let unit = |name: &str| {
        table
            .by_name(name)
            .unwrap_or_else(|| panic!("OSP group variable {name} is not in the table"))
            .unit
            .unwrap_or_else(|| panic!("OSP group variable {name} has no unit"))
    };
    let mut units: Vec<&str> = Vec::new();
    for g in osp.groups {
        for r in g.refs {
            let u = unit(r);
            if !units.contains(&u) {
                units.push(u);
            }
        }
    }
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n");
    let _ = writeln!(s, "<!--{}-->", osp.comment);
    s.push_str("<OspModelDescription xmlns=\"http://opensimulationplatform.com/MSMI/OSPModelDescription\" version=\"0.1\">\n");
    s.push_str("    <UnitDefinitions>\n");
    for u in units {
        let [kg, m, sec, rad] = base_units(u).unwrap_or_else(|| panic!("unknown unit {u}"));
        let _ = writeln!(s, "        <Unit name=\"{u}\">");
        let _ = writeln!(s, "            <BaseUnit kg=\"{kg}\" m=\"{m}\" s=\"{sec}\" rad=\"{rad}\" factor=\"1.0\" offset=\"0.0\"/>");
        s.push_str("        </Unit>\n");
    }
    s.push_str("    </UnitDefinitions>\n    <VariableGroups>\n");
    for g in osp.groups {
        let _ = writeln!(s, "        <{} name=\"{}\">", g.element, g.name);
        for r in g.refs {
            let _ = writeln!(
                s,
                "            <Variable ref=\"{r}\" unit=\"{}\"/>",
                unit(r)
            );
        }
        let _ = writeln!(s, "        </{}>", g.element);
    }
    s.push_str("    </VariableGroups>\n</OspModelDescription>\n");
    s
}

/// The six groups of a rotator (crane point) motion in N: displacement, velocity and
/// acceleration, linear and angular, as ShipMotion and Vessel output them.
pub const ROTATOR_MOTION_GROUPS: [OspGroup; 6] = [
    OspGroup {
        element: "LinearDisplacement",
        name: "linear displacement",
        refs: ["rotator.north", "rotator.east", "rotator.down"],
    },
    OspGroup {
        element: "AngularDisplacement",
        name: "angular displacement",
        refs: ["rotator.roll", "rotator.pitch", "rotator.yaw"],
    },
    OspGroup {
        element: "LinearVelocity",
        name: "linear velocity",
        refs: ["rotator.v_north", "rotator.v_east", "rotator.v_down"],
    },
    OspGroup {
        element: "AngularVelocity",
        name: "angular velocity",
        refs: [
            "rotator.roll_rate",
            "rotator.pitch_rate",
            "rotator.yaw_rate",
        ],
    },
    OspGroup {
        element: "LinearAcceleration",
        name: "linear acceleration",
        refs: ["rotator.a_north", "rotator.a_east", "rotator.a_down"],
    },
    OspGroup {
        element: "AngularAcceleration",
        name: "angular acceleration",
        refs: ["rotator.roll_acc", "rotator.pitch_acc", "rotator.yaw_acc"],
    },
];
