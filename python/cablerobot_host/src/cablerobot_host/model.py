"""The variables of an FMU, read from its modelDescription.xml, and the robot's name groups.

Nothing here types a list of variable names: every group (the cable tensions, the rotator's
pose, rate and acceleration inputs, the tracked coordinates and their targets, ...) is found in
the model description by the structure of the names (``cable[i].tension``, ``target.<output>``)
and by the units' SI base exponents (a pose has s^0, a rate s^-1, an acceleration s^-2). An
output the FMU adds is picked up without an edit here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

INPUT, OUTPUT, PARAMETER = "input", "output", "parameter"


class Model:
    """The model description of one FMU (`.fmu` archive, `modelDescription.xml` file, or an
    extracted FMU folder), read with fmpy; variables in the order of the XML."""

    def __init__(self, source: str | Path):
        from fmpy import read_model_description

        self.source = Path(source)
        self.description = read_model_description(str(self.source), validate=False)
        #: name -> fmpy ScalarVariable, in the order of the XML
        self.variables = {v.name: v for v in self.description.modelVariables}
        self._units = {u.name: u for u in self.description.unitDefinitions}

    @property
    def name(self) -> str:
        """The modelName attribute, e.g. "TwoStageCableRobot"."""
        return self.description.modelName

    def __contains__(self, name: str) -> bool:
        return name in self.variables

    def variable(self, name: str):
        """The fmpy ScalarVariable `name`; KeyError naming the model if there is none."""
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.name} has no variable named {name!r}") from None

    def names(self, causality: str | None = None, prefix: str = "", type: str | None = None) -> list[str]:
        """Variable names in XML order, filtered by causality, name prefix and type
        ("Real", "Integer", "Boolean", "String", "Enumeration")."""
        return [
            n
            for n, v in self.variables.items()
            if (causality is None or v.causality == causality)
            and n.startswith(prefix)
            and (type is None or v.type == type)
        ]

    @property
    def inputs(self) -> list[str]:
        return self.names(INPUT)

    @property
    def outputs(self) -> list[str]:
        return self.names(OUTPUT)

    @property
    def parameters(self) -> list[str]:
        return self.names(PARAMETER)

    def start(self, name: str):
        """The start value of `name` as a Python value of its type (float, int, bool, str)."""
        v = self.variable(name)
        if v.start is None:
            raise ValueError(f"{self.name}: {name} has no start value")
        if v.type == "Real":
            return float(v.start)
        if v.type in ("Integer", "Enumeration"):
            return int(v.start)
        if v.type == "Boolean":
            return v.start in (True, "true", "1", 1)
        return str(v.start)

    def time_exponent(self, name: str) -> int | None:
        """The exponent of s in the SI base unit of `name`'s unit (0 for m or rad, -1 for m/s,
        -2 for m/s2), None if the variable has no unit."""
        v = self.variable(name)
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
        if unit is None or unit not in self._units or self._units[unit].baseUnit is None:
            return None
        return self._units[unit].baseUnit.s

    def base_unit(self, name: str):
        """The fmpy BaseUnit of `name`'s unit, or None."""
        v = self.variable(name)
        unit = self._units.get(v.unit) if v.unit else None
        return unit.baseUnit if unit is not None else None

    def indexed(self, template: str, causality: str | None = None) -> list[str]:
        """The names matching `template`, in which ``#`` stands for an index, sorted by index:
        ``indexed("cable[#].tension")`` -> ``["cable[1].tension", ..., "cable[12].tension"]``."""
        pattern = re.compile("^" + re.escape(template).replace("\\#", r"(\d+)") + "$")
        found = []
        for n in self.names(causality):
            m = pattern.match(n)
            if m:
                found.append((tuple(int(g) for g in m.groups()), n))
        return [n for _, n in sorted(found)]

    def enumeration(self, name: str) -> dict[str, int]:
        """Item name -> value of the Enumeration type of `name` (FMI 2.0 TypeDefinitions).

        LookupError if the variable is not declared with an enumeration type: its values are
        then only told in prose, which this package does not parse."""
        v = self.variable(name)
        items = getattr(v.declaredType, "items", None) if v.declaredType is not None else None
        if not items:
            raise LookupError(
                f"{self.name}: {name} is a {v.type} without an Enumeration type in modelDescription.xml; "
                "its values are documented only in its description"
            )
        return {item.name: int(item.value) for item in items}


def _tokens(name: str) -> list[str]:
    return re.split(r"[._]", name)


@dataclass(frozen=True)
class RobotNames:
    """The name groups the host helpers use, found in a robot model description.

    Attributes (tuples of names in XML order unless said otherwise):
      inputs, outputs: every input and output;
      tensions, slack: ``cable[i].tension``, ``cable[i].slack`` by cable index;
      rotator_pose, rotator_rates, rotator_accs: the rotator inputs with units of s^0, s^-1,
        s^-2, the rates and accelerations in the order of the pose they derive;
      ned, angles: the words of the rotator's position axes (unit m) and angles (unit rad);
      tracked: (output, its target input) pairs, for every ``target.<output>`` pose input;
      effector_ned, rotator_force, rotator_moment: ``effector.<axis>``, ``rotator.force.<axis>``,
        ``rotator.moment.<axis>`` for the ned axes.
    """

    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    tensions: tuple[str, ...]
    slack: tuple[str, ...]
    rotator_pose: tuple[str, ...]
    rotator_rates: tuple[str, ...]
    rotator_accs: tuple[str, ...]
    ned: tuple[str, ...]
    angles: tuple[str, ...]
    tracked: tuple[tuple[str, str], ...]
    effector_ned: tuple[str, ...]
    rotator_force: tuple[str, ...]
    rotator_moment: tuple[str, ...]

    @classmethod
    def of(cls, model: Model) -> RobotNames:
        """The groups of `model`; ValueError naming what is missing if it is not a robot."""
        outputs = model.outputs
        rot = model.names(INPUT, prefix="rotator.")
        by_order = {k: [n for n in rot if model.time_exponent(n) == k] for k in (0, -1, -2)}
        pose = by_order[0]
        if not pose:
            raise ValueError(f"{model.name}: no rotator.* pose inputs")
        rates = _matching(pose, by_order[-1], "rate", model)
        accs = _matching(pose, by_order[-2], "acceleration", model)
        ned = [n.removeprefix("rotator.") for n in pose if model.base_unit(n).m == 1]
        angles = [n.removeprefix("rotator.") for n in pose if model.base_unit(n).rad == 1]
        targets = model.names(INPUT, prefix="target.")
        tracked = [
            (t.removeprefix("target."), t)
            for t in targets
            if t.removeprefix("target.") in outputs and model.time_exponent(t) == 0
        ]

        def group(template):
            names = [template.format(a) for a in ned]
            missing = [n for n in names if n not in outputs]
            if missing:
                raise ValueError(f"{model.name}: no outputs {missing}")
            return tuple(names)

        return cls(
            inputs=tuple(model.inputs),
            outputs=tuple(outputs),
            tensions=tuple(model.indexed("cable[#].tension", OUTPUT)),
            slack=tuple(model.indexed("cable[#].slack", OUTPUT)),
            rotator_pose=tuple(pose),
            rotator_rates=tuple(rates),
            rotator_accs=tuple(accs),
            ned=tuple(ned),
            angles=tuple(angles),
            tracked=tuple(tracked),
            effector_ned=group("effector.{}"),
            rotator_force=group("rotator.force.{}"),
            rotator_moment=group("rotator.moment.{}"),
        )

    @property
    def rotator_inputs(self) -> tuple[str, ...]:
        """Pose, rates and accelerations of the rotator (18 names)."""
        return self.rotator_pose + self.rotator_rates + self.rotator_accs

    @property
    def recorded(self) -> tuple[str, ...]:
        """What a run records: every output, then every input."""
        return self.outputs + self.inputs

    @property
    def states(self) -> tuple[str, ...]:
        """The tracked outputs (``spreader.x``, ..., ``effector.yaw``)."""
        return tuple(s for s, _ in self.tracked)

    @property
    def targets(self) -> tuple[str, ...]:
        """Their target inputs (``target.spreader.x``, ...)."""
        return tuple(t for _, t in self.tracked)

    def body(self, body: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """The position (3) and angle (3) outputs of a tracked body ("spreader", "effector")."""
        own = [s for s in self.states if s.startswith(body + ".")]
        angles = tuple(f"{body}.{a}" for a in self.angles)
        position = tuple(s for s in own if s not in angles)
        if len(position) != 3 or not set(angles) <= set(own):
            raise ValueError(f"no pose outputs for {body!r} among {own}")
        return position, angles

    def derivatives_of(self, pose: str) -> tuple[str, str]:
        """The rate and acceleration inputs of a rotator pose input, e.g. "rotator.down" ->
        ("rotator.v_down", "rotator.a_down")."""
        k = self.rotator_pose.index(pose)
        return self.rotator_rates[k], self.rotator_accs[k]


def _matching(pose: list[str], derived: list[str], what: str, model: Model) -> list[str]:
    """`derived` reordered so that its k-th name belongs to pose[k]: the one whose name holds
    the pose's axis word (``rotator.v_down``, ``rotator.roll_rate`` for roll)."""
    out = []
    for p in pose:
        axis = p.removeprefix("rotator.")
        found = [d for d in derived if axis in _tokens(d.removeprefix("rotator."))]
        if len(found) != 1:
            raise ValueError(f"{model.name}: {len(found)} {what} inputs for {p}: {found}")
        out.append(found[0])
    if sorted(out) != sorted(derived):
        raise ValueError(f"{model.name}: {what} inputs {sorted(set(derived) - set(out))} belong to no pose input")
    return out
