"""One definition of every quantity: name, unit, meaning and bounds, one table per kind.

The tables drive everything that names a number: the frame and scenario schemas, the order of the vectors the
generated functions take (x, u, d, p; a control law's xc, ref, k: runtime/control/), the C header's macros,
manifest.json and the checks the runtime makes before an array reaches C. A per-rotor entry holds `{i}` in its
name and meaning and stands for rotors 1..N; an entry with `{j}` stands for the points 1..K of the battery's
charge table.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Bounds:
    """The values a quantity may take: [low, high], with `low` excluded where low_open."""

    low: float = -math.inf
    high: float = math.inf
    low_open: bool = False

    def problem(self, value: float) -> str | None:
        """Why value is out of bounds, or None."""
        if self.low_open and not value > self.low:
            return f"must be > {self.low:g} (got {value:g})"
        if not self.low_open and value < self.low:
            return f"must be ≥ {self.low:g} (got {value:g})"
        if value > self.high:
            return f"must be ≤ {self.high:g} (got {value:g})"
        return None

    def describe(self) -> str:
        low = "" if self.low == -math.inf else f"{'>' if self.low_open else '≥'} {self.low:g}"
        high = "" if self.high == math.inf else f"≤ {self.high:g}"
        return ", ".join(s for s in (low, high) if s) or "any"

    def to_json(self) -> dict[str, Any]:
        return {
            "low": None if self.low == -math.inf else self.low,
            "high": None if self.high == math.inf else self.high,
            "low_open": self.low_open,
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Bounds:
        low, high = data.get("low"), data.get("high")
        return cls(-math.inf if low is None else low, math.inf if high is None else high, data.get("low_open", False))


ANY = Bounds()
POSITIVE = Bounds(0.0, low_open=True)
NONNEGATIVE = Bounds(0.0)
UNIT_INTERVAL = Bounds(0.0, 1.0)
SIGNED_UNIT = Bounds(-1.0, 1.0)


@dataclass(frozen=True)
class Quantity:
    """One named number of a vector; `family` and `rotor` say which per-rotor entry it expands."""

    name: str
    unit: str
    meaning: str
    bounds: Bounds = ANY
    family: str = ""
    rotor: int = 0
    source: str = ""  # the frame or scenario key its value comes from, "" where it is computed
    file_unit: str = ""  # the unit of that key where it differs from `unit`

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "unit": self.unit, "meaning": self.meaning}
        out.update(self.bounds.to_json())
        if self.family:
            out |= {"family": self.family, "rotor": self.rotor}
        if self.source:
            out["source"] = self.source
        return out

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Quantity:
        return cls(
            data["name"],
            data["unit"],
            data["meaning"],
            Bounds.from_json(data),
            data.get("family", ""),
            data.get("rotor", 0),
            data.get("source", ""),
        )


@dataclass(frozen=True)
class Layout:
    """What of a vehicle's structure decides the vectors' contents: the rotor count, and features an entry
    may depend on (its `when`)."""

    n_rotors: int
    tilted: bool = False  # some rotor's axis is not body z: the axes are parameters, the mixer has 6 rows
    aerodynamics: bool = False  # rotor drag (k_d, k_z) and body drag (c_d): [aerodynamics]
    ground_effect: bool = False  # [ground_effect] enabled
    ocv_points: int = 0  # the battery's charge table; 0: no battery (the ESCs give k_esc·u)
    rotor_model: str = "bldc"  # [rotor_model] kind: "bldc" (motor and ESC states) or "first_order" (speed lag)
    thrust_scaling: bool = False  # a first-order rotor's thrust falls with the axial air speed

    @property
    def battery(self) -> bool:
        return self.ocv_points > 0

    @property
    def bldc(self) -> bool:
        return self.rotor_model == "bldc"

    @property
    def first_order(self) -> bool:
        return self.rotor_model == "first_order"

    def has(self, feature: str) -> bool:
        return not feature or bool(getattr(self, feature))

    def features(self) -> dict[str, object]:
        """What of the structure besides the rotor count the generated code depends on."""
        return {
            "tilted": self.tilted,
            "aerodynamics": self.aerodynamics,
            "ground_effect": self.ground_effect,
            "ocv_points": self.ocv_points,
            # only where not the default, so that a BLDC frame's manifest stays what it was
            **({"rotor_model": self.rotor_model, "thrust_scaling": self.thrust_scaling} if not self.bldc else {}),
        }


@dataclass(frozen=True)
class Entry:
    """A row of a table; `{i}` in name, meaning and source makes it one quantity per rotor."""

    name: str
    unit: str
    meaning: str
    bounds: Bounds = ANY
    source: str = ""
    file_unit: str = ""
    when: str = ""  # a Layout feature this entry needs ("" for always)

    @property
    def per_rotor(self) -> bool:
        return "{i}" in self.name

    @property
    def per_point(self) -> bool:
        return "{j}" in self.name

    @property
    def family(self) -> str:
        if not (self.per_rotor or self.per_point):
            return ""
        return self.name.replace("_{i}", "").replace("_{j}", "")

    def expand(self, layout: Layout) -> list[Quantity]:
        if not layout.has(self.when):
            return []
        if not (self.per_rotor or self.per_point):
            return [Quantity(self.name, self.unit, self.meaning, self.bounds, "", 0, self.source, self.file_unit)]
        key, count = ("i", layout.n_rotors) if self.per_rotor else ("j", layout.ocv_points)
        return [
            Quantity(
                self.name.format(**{key: k}),
                self.unit,
                self.meaning.format(**{key: k}),
                self.bounds,
                self.family,
                k,
                self.source.format(**{key: k}),
                self.file_unit,
            )
            for k in range(1, count + 1)
        ]


@dataclass(frozen=True)
class Group:
    """A named vector of quantities, in order: states x, inputs u, disturbances w, parameters p, gains k, ..."""

    symbol: str
    kind: str
    quantities: tuple[Quantity, ...]
    _index: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {q.name: k for k, q in enumerate(self.quantities)})
        if len(self._index) != len(self.quantities):
            raise ValueError(f"group {self.symbol}: duplicate names")
        if len({name.upper() for name in self._index}) != len(self.quantities):  # the C header's macros
            raise ValueError(f"group {self.symbol}: names that differ only in case")

    def __len__(self) -> int:
        return len(self.quantities)

    def __contains__(self, name: object) -> bool:
        return name in self._index

    @property
    def names(self) -> list[str]:
        return [q.name for q in self.quantities]

    def index(self, name: str) -> int:
        try:
            return self._index[name]
        except KeyError:
            raise KeyError(
                f"{self.kind} vector {self.symbol} has no {name!r} (it has {', '.join(self.names)})"
            ) from None

    def indices(self, names: Iterable[str]) -> list[int]:
        return [self.index(n) for n in names]

    def family(self, family: str) -> list[int]:
        """Indices of a per-rotor family (e.g. "omega" → omega_1..omega_N), in rotor order."""
        found = [k for k, q in enumerate(self.quantities) if q.family == family]
        if not found:
            raise KeyError(f"{self.kind} vector {self.symbol} has no per-rotor family {family!r}")
        return found

    def quantity(self, name: str) -> Quantity:
        return self.quantities[self.index(name)]

    def to_json(self) -> dict[str, Any]:
        return {"kind": self.kind, "size": len(self), "quantities": [q.to_json() for q in self.quantities]}

    @classmethod
    def from_json(cls, symbol: str, data: dict[str, Any]) -> Group:
        group = cls(symbol, data["kind"], tuple(Quantity.from_json(q) for q in data["quantities"]))
        if len(group) != data["size"]:
            raise ValueError(f"group {symbol}: size {data['size']} but {len(group)} quantities")
        return group


@dataclass(frozen=True)
class Table:
    symbol: str
    kind: str
    title: str
    entries: tuple[Entry, ...]

    def group(self, layout: Layout) -> Group:
        return Group(self.symbol, self.kind, tuple(q for e in self.entries for q in e.expand(layout)))


# ---- the tables ----------------------------------------------------------------------------------------------

STATES = Table(
    "x",
    "state",
    "States",
    (
        Entry("x", "m", "position of the model origin, world x (east)"),
        Entry("y", "m", "position of the model origin, world y (north)"),
        Entry("z", "m", "position of the model origin, world z (up)"),
        Entry("vx", "m/s", "velocity of the model origin, world x"),
        Entry("vy", "m/s", "velocity of the model origin, world y"),
        Entry("vz", "m/s", "velocity of the model origin, world z"),
        Entry("qw", "1", "attitude quaternion body→world, scalar part", SIGNED_UNIT),
        Entry("qx", "1", "attitude quaternion body→world, x part", SIGNED_UNIT),
        Entry("qy", "1", "attitude quaternion body→world, y part", SIGNED_UNIT),
        Entry("qz", "1", "attitude quaternion body→world, z part", SIGNED_UNIT),
        Entry("wx", "rad/s", "angular velocity, body x (forward)"),
        Entry("wy", "rad/s", "angular velocity, body y (left)"),
        Entry("wz", "rad/s", "angular velocity, body z (up)"),
        Entry("omega_{i}", "rad/s", "rotor {i} speed relative to the body", NONNEGATIVE),
        Entry("i_{i}", "A", "motor {i} current", when="bldc"),
        Entry("U_{i}", "V", "ESC {i} output voltage", when="bldc"),
        Entry("soc", "1", "battery state of charge", UNIT_INTERVAL, when="battery"),
        Entry("v1", "V", "battery RC voltage (the Thevenin model's polarisation)", when="battery"),
    ),
)

# the rigid body's parts of the state, by name: position, velocity (world), attitude quaternion, body rate
RIGID_BODY_STATES = {"p": ("x", "y", "z"), "v": ("vx", "vy", "vz"), "q": ("qw", "qx", "qy", "qz"),
                     "w": ("wx", "wy", "wz")}  # fmt: skip

INPUTS = Table("u", "input", "Inputs", (Entry("u_{i}", "1", "ESC {i} command", UNIT_INTERVAL),))

DISTURBANCES = Table(
    "d",
    "disturbance",
    "Disturbance inputs",
    (
        Entry("wind_x", "m/s", "wind velocity, world x (east)"),
        Entry("wind_y", "m/s", "wind velocity, world y (north)"),
        Entry("wind_z", "m/s", "wind velocity, world z (up)"),
    ),
)

_ABOUT = "about the model origin"
PARAMETERS = Table(
    "p",
    "parameter",
    "Parameters",
    (
        Entry("m", "kg", "total mass", POSITIVE),
        Entry("I_xx", "kg·m²", f"inertia tensor xx {_ABOUT}", POSITIVE),
        Entry("I_yy", "kg·m²", f"inertia tensor yy {_ABOUT}", POSITIVE),
        Entry("I_zz", "kg·m²", f"inertia tensor zz {_ABOUT}", POSITIVE),
        Entry("I_xy", "kg·m²", f"inertia tensor xy {_ABOUT}"),
        Entry("I_xz", "kg·m²", f"inertia tensor xz {_ABOUT}"),
        Entry("I_yz", "kg·m²", f"inertia tensor yz {_ABOUT}"),
        Entry("rx_{i}", "m", f"rotor {{i}} hub, body x {_ABOUT}", ANY, "rotor[{i}].position"),
        Entry("ry_{i}", "m", f"rotor {{i}} hub, body y {_ABOUT}", ANY, "rotor[{i}].position"),
        Entry("rz_{i}", "m", f"rotor {{i}} hub, body z {_ABOUT}", ANY, "rotor[{i}].position"),
        Entry(
            "ax_{i}",
            "1",
            "rotor {i} thrust axis, body x (a unit vector)",
            SIGNED_UNIT,
            "rotor[{i}].axis",
            when="tilted",
        ),
        Entry("ay_{i}", "1", "rotor {i} thrust axis, body y", SIGNED_UNIT, "rotor[{i}].axis", when="tilted"),
        Entry("az_{i}", "1", "rotor {i} thrust axis, body z", SIGNED_UNIT, "rotor[{i}].axis", when="tilted"),
        Entry("cx", "m", f"centre of mass, body x {_ABOUT} (the `full` model is exact for it)"),
        Entry("cy", "m", f"centre of mass, body y {_ABOUT}"),
        Entry("cz", "m", f"centre of mass, body z {_ABOUT}"),
        Entry("k_F", "N·s²/rad²", "thrust coefficient, F = k_F·Ω² (eq. 15)", POSITIVE, "propeller.k_F"),
        Entry("k_m", "N·m·s²/rad²", "drag torque coefficient, M = k_m·Ω² (eq. 31)", POSITIVE, "propeller.k_m"),
        Entry("I_rot", "kg·m²", "rotor and propeller axial inertia", POSITIVE, "propeller.I_rot"),
        Entry("R", "Ω", "winding resistance", POSITIVE, "motor.R", when="bldc"),
        Entry("L", "H", "winding inductance", POSITIVE, "motor.L", when="bldc"),
        Entry("k_e", "V·s/rad", "back-EMF constant", POSITIVE, "motor.k_e", when="bldc"),
        Entry("k_t", "N·m/A", "torque constant", POSITIVE, "motor.k_t", when="bldc"),
        Entry("eta", "N·m·s/rad", "viscous bearing friction", NONNEGATIVE, "motor.eta", when="bldc"),
        Entry(
            "M_dry",
            "N·m",
            "dry bearing friction, applied as M_dry·sign(Ω) (erratum 4)",
            NONNEGATIVE,
            "motor.M_dry",
            when="bldc",
        ),
        Entry(
            "dry_width",
            "rad/s",
            "width of the smoothed sign Ω/√(Ω² + width²)",
            POSITIVE,
            "motor.dry_width",
            when="bldc",
        ),
        Entry("k_esc", "V", "ESC voltage at command u = 1", POSITIVE, "esc.k_esc", when="bldc"),
        Entry("tau_esc", "s", "ESC time constant (eq. 34)", POSITIVE, "esc.tau_esc", when="bldc"),
        Entry(
            "command_scale",
            "rad/s",
            "first-order rotor: ω_ref = command_scale·u + command_offset",
            POSITIVE,
            "rotor_model.command_scale",
            when="first_order",
        ),
        Entry(
            "command_offset",
            "rad/s",
            "first-order rotor: ω_ref at u = 0",
            NONNEGATIVE,
            "rotor_model.command_offset",
            when="first_order",
        ),
        Entry(
            "tau_up",
            "s",
            "first-order rotor: time constant while speeding up",
            POSITIVE,
            "rotor_model.tau_up",
            when="first_order",
        ),
        Entry(
            "tau_down",
            "s",
            "first-order rotor: time constant while slowing down",
            POSITIVE,
            "rotor_model.tau_down",
            when="first_order",
        ),
        Entry(
            "v_thrust_zero",
            "m/s",
            "first-order rotor: thrust × clamp(1 − |v∥|/v_thrust_zero, 0, 1), v∥ the air speed along the axis",
            POSITIVE,
            "rotor_model.thrust_zero_speed",
            when="thrust_scaling",
        ),
        Entry("g", "m/s²", "gravity", POSITIVE, "environment.g"),
        Entry(
            "k_d",
            "N·s²/m",
            "rotor drag in the disc plane per rad/s of rotor speed: F = −Ω·D·v_hub",
            NONNEGATIVE,
            "aerodynamics.k_d",
            when="aerodynamics",
        ),
        Entry(
            "k_z",
            "N·s²/m",
            "rotor drag along the axis per rad/s (thrust loss in axial inflow)",
            NONNEGATIVE,
            "aerodynamics.k_z",
            when="aerodynamics",
        ),
        Entry(
            "cd_x", "N·s²/m²", "body drag along body x, ½·ρ·C_D·A", NONNEGATIVE, "aerodynamics.c_d", when="aerodynamics"
        ),
        Entry("cd_y", "N·s²/m²", "body drag along body y", NONNEGATIVE, "aerodynamics.c_d", when="aerodynamics"),
        Entry("cd_z", "N·s²/m²", "body drag along body z", NONNEGATIVE, "aerodynamics.c_d", when="aerodynamics"),
        Entry("r_prop", "m", "propeller radius (ground effect)", POSITIVE, "propeller.radius", when="ground_effect"),
        Entry("cells", "1", "battery cells in series", Bounds(1, 100), "battery.cells", when="battery"),
        Entry("capacity_ah", "A·h", "battery capacity", POSITIVE, "battery.capacity_ah", when="battery"),
        Entry("r0", "Ω", "battery series resistance (whole pack)", NONNEGATIVE, "battery.r0", when="battery"),
        Entry("r1", "Ω", "battery RC resistance (whole pack)", POSITIVE, "battery.r1", when="battery"),
        Entry("c1", "F", "battery RC capacitance (whole pack)", POSITIVE, "battery.c1", when="battery"),
        Entry("soc0", "1", "battery state of charge at the start", UNIT_INTERVAL, "battery.soc0", when="battery"),
        Entry(
            "aux_current",
            "A",
            "current drawn besides the ESCs (avionics)",
            NONNEGATIVE,
            "battery.aux_current",
            when="battery",
        ),
        Entry(
            "v_cutoff",
            "V",
            "cell voltage below which a flight is warned about",
            POSITIVE,
            "battery.cutoff",
            when="battery",
        ),
        Entry("soc_{j}", "1", "charge table point {j}: state of charge", UNIT_INTERVAL, "battery.ocv", when="battery"),
        Entry(
            "ocv_{j}",
            "V",
            "charge table point {j}: open-circuit voltage per cell",
            POSITIVE,
            "battery.ocv",
            when="battery",
        ),
    ),
)

ATTITUDE_REFERENCES = Table(
    "ref",
    "reference",
    "References of the attitude laws (paper): altitude and attitude",
    (
        Entry("altitude_cmd", "m", "altitude command", source="command.altitude"),
        Entry("phi_cmd", "rad", "roll command (right side down positive)", source="command.roll"),
        Entry("theta_cmd", "rad", "pitch command (nose down positive)", source="command.pitch"),
        Entry("psi_cmd", "rad", "yaw command (counter-clockwise from above positive)", source="command.yaw"),
    ),
)

POSITION_REFERENCES = Table(
    "ref",
    "reference",
    "References of the position laws (px4, geometric, lqr): a point of the path with its derivatives, and yaw",
    (
        Entry("x_cmd", "m", "position command, world x", source="command.x"),
        Entry("y_cmd", "m", "position command, world y", source="command.y"),
        Entry("z_cmd", "m", "position command, world z (altitude)", source="command.z"),
        Entry("vx_cmd", "m/s", "velocity feed-forward, world x", source="command.vx"),
        Entry("vy_cmd", "m/s", "velocity feed-forward, world y", source="command.vy"),
        Entry("vz_cmd", "m/s", "velocity feed-forward, world z", source="command.vz"),
        Entry("ax_cmd", "m/s²", "acceleration feed-forward, world x (from a trajectory)"),
        Entry("ay_cmd", "m/s²", "acceleration feed-forward, world y"),
        Entry("az_cmd", "m/s²", "acceleration feed-forward, world z"),
        Entry("jx_cmd", "m/s³", "jerk feed-forward, world x (from a trajectory)"),
        Entry("jy_cmd", "m/s³", "jerk feed-forward, world y"),
        Entry("jz_cmd", "m/s³", "jerk feed-forward, world z"),
        Entry("psi_cmd", "rad", "yaw command (counter-clockwise from above positive)", source="command.yaw"),
        Entry("psi_rate_cmd", "rad/s", "yaw rate feed-forward"),
    ),
)

ATTITUDE = Table(
    "euler",
    "output",
    "Euler angles",
    (
        Entry("phi", "rad", "roll: Z-Y-X Euler angle about body x (right side down positive)"),
        Entry("theta", "rad", "pitch: Z-Y-X Euler angle about body y (nose down positive; the paper plots −θ)"),
        Entry("psi", "rad", "yaw: Z-Y-X Euler angle about world z (counter-clockwise from above positive)"),
    ),
)

WRENCH = Table(
    "wrench",
    "output",
    "Body wrench",
    (
        Entry("F_B", "N", "collective thrust along body z"),
        Entry("M_x", "N·m", "moment about body x"),
        Entry("M_y", "N·m", "moment about body y"),
        Entry("M_z", "N·m", "moment about body z"),
    ),
)

PACK = Table(
    "pack",
    "output",
    "Battery outputs",
    (
        Entry("V_batt", "V", "battery terminal voltage, cells·OCV(soc) − r0·I − v1", when="battery"),
        Entry("I_batt", "A", "battery current, Σ u_i·i_i + the auxiliary current", when="battery"),
    ),
)

FRAME = Table(
    "frame",
    "frame key",
    "Frame geometry (not parameters themselves: the mass properties and hub positions come from them)",
    (
        Entry("body.mass", "kg", "mass of the central body, a solid cuboid centred at the body centre", POSITIVE),
        Entry("body.a", "m", "body length along body x", POSITIVE),
        Entry("body.b", "m", "body width along body y", POSITIVE),
        Entry("body.c", "m", "body height along body z", POSITIVE),
        Entry("rotor.position", "m", "hub position in body axes about the body centre (3 numbers)"),
        Entry("rotor.spin", "1", "+1 counter-clockwise, -1 clockwise, seen from the side the thrust points to"),
        Entry("rotor.mass", "kg", "arm and motor as a point mass at the hub", POSITIVE),
        Entry(
            "rotor.axis", "1", "direction of the rotor's thrust in body axes (3 numbers, normalised; default [0, 0, 1])"
        ),
        Entry("payload.position", "m", "point mass position in body axes about the body centre (3 numbers)"),
        Entry("payload.mass", "kg", "point mass", POSITIVE),
        Entry(
            "payload.name", "", "a label, unique among payloads and parts (default payload<k>): what an [[event]] drops"
        ),
        Entry("part.name", "", "a label (default part<k>)"),
        Entry("part.shape", "", "box, cylinder (solid, along its own z), rod (thin, along its own z), sphere or point"),
        Entry("part.mass", "kg", "mass of the part", POSITIVE),
        Entry("part.position", "m", "centre of the part in body axes about the body centre (3 numbers)"),
        Entry("part.orientation", "deg", "roll, pitch, yaw of the part's own axes in body axes (Z-Y-X; default 0)"),
        Entry("part.size", "m", "box: lengths along its own x, y, z (3 numbers)", POSITIVE),
        Entry("part.radius", "m", "cylinder and sphere: radius", POSITIVE),
        Entry("part.length", "m", "cylinder and rod: length along its own z", POSITIVE),
        Entry("propeller.radius", "m", "propeller radius (drawings and the MuJoCo rotor discs)", POSITIVE),
        Entry("inertia.reference", "", "the model origin: body_centre (default, the paper) or centre_of_mass"),
        Entry(
            "aerodynamics.c_d",
            "N·s²/m²",
            "body drag per body axis [x, y, z], F = −c_d ⊙ (|v|·v) at the centre of mass (the parameters cd_x..)",
            when="aerodynamics",
        ),
        Entry(
            "ground_effect.enabled",
            "",
            "true: each rotor's thrust × 1/(1 − (r_p/(4·z))²), z its hub's height, at least r_p/2",
            when="ground_effect",
        ),
        Entry(
            "battery.ocv",
            "V",
            "open-circuit voltage per cell: [[state of charge, volts], ...], 2 to 64 points, both increasing",
            when="battery",
        ),
        Entry("inertia.tensor", "kg·m²", "a measured 3 × 3 tensor about the model origin, instead of the parts' sum"),
    ),
)

SCENARIO = Table(
    "scenario",
    "scenario key",
    "Scenario keys (angles in degrees in the file; [controller] keys are the gains above)",
    (
        Entry("name", "", "names the results files (default: the file's stem)"),
        Entry("duration", "s", "length of the flight; a whole number of samples", POSITIVE),
        Entry(
            "sample",
            "s",
            "interval of the results' rows (default 0.01); a whole number of controller periods",
            POSITIVE,
        ),
        Entry("initial.on_ground", "", "true (default): at rest on the ground, motors stopped; false: in hover"),
        Entry(
            "initial.position",
            "m",
            "start position of the model origin, world (3 numbers; z = 0 on the ground)",
            Bounds(-1e6, 1e6),
        ),
        Entry("initial.yaw", "deg", "start yaw (default 0)"),
        Entry(
            "command.t",
            "s",
            "when this [[command]] starts; each value is held until a later one changes it",
            NONNEGATIVE,
        ),
        Entry("command.altitude", "m", "altitude command, clipped to [0, limits.altitude_max]"),
        Entry("command.roll", "deg", "roll command (right side down positive), clipped to ±limits.roll_max"),
        Entry(
            "command.pitch", "deg", "pitch command (nose down positive: the paper's −θ), clipped to ±limits.pitch_max"
        ),
        Entry("command.yaw", "deg", "yaw command (counter-clockwise from above positive)"),
        Entry("limits.altitude_max", "m", "largest altitude command", POSITIVE),
        Entry("limits.roll_max", "deg", "largest roll command", POSITIVE),
        Entry("limits.pitch_max", "deg", "largest pitch command", POSITIVE),
        Entry("limits.yaw_rate_max", "deg/s", "largest commanded yaw rate (the gain rate_limit_yaw)", POSITIVE),
        Entry(
            "integration.controller_rate",
            "Hz",
            "controller rate: zero-order hold over each period",
            Bounds(0.0, 1e6, low_open=True),
        ),
        Entry("integration.substeps", "1", "integration steps per controller period", Bounds(1, 100_000)),
        Entry(
            "integration.method",
            "",
            "the compiled loop's explicit Runge–Kutta method: rk4 (classical, default), rk3 (Kutta's) or rk2"
            " (midpoint)",
        ),
        Entry("frame", "", "the frame flown when the command line names none: a bundled name or a path"),
        Entry("wind.mean", "m/s", "steady wind, world axes (3 numbers; default none)", Bounds(-100.0, 100.0)),
        Entry("gust.start", "s", "when a 1 − cos gust begins", NONNEGATIVE),
        Entry("gust.duration", "s", "its length: the wind rises to the peak at half of it and falls back", POSITIVE),
        Entry("gust.peak", "m/s", "the gust's largest wind, world axes (3 numbers)", Bounds(-100.0, 100.0)),
        Entry(
            "turbulence.seed",
            "1",
            "seed of the white noise (required: a seed gives the same flight)",
            Bounds(0, 2**63 - 1),
        ),
        Entry(
            "turbulence.intensity",
            "",
            "light, moderate or severe: the wind at 6 m (20 ft) of 15, 30, 45 kt (MIL-HDBK-1797)",
        ),
        Entry(
            "turbulence.wind_6m", "m/s", "the wind at 6 m instead of an intensity: σ_w = 0.1 × it", Bounds(0.0, 100.0)
        ),
        Entry(
            "turbulence.altitude",
            "m",
            "altitude of the scale lengths and intensities (default: the highest altitude command; 3 to 300 m)",
            POSITIVE,
        ),
        Entry(
            "turbulence.airspeed",
            "m/s",
            "the speed the air passes the vehicle at, V of the filters (default: |wind.mean|, at least 1)",
            Bounds(0.1, 300.0),
        ),
        Entry(
            "event.t", "s", "when the event happens (at the start of the controller period it falls in)", NONNEGATIVE
        ),
        Entry(
            "event.drop",
            "",
            "name of a [[payload]] or [[part]] of the frame released at t (the controller is not told)",
        ),
    ),
)

TABLES = (STATES, INPUTS, DISTURBANCES, PARAMETERS)


def groups(layout: Layout) -> dict[str, Group]:
    """Every vector of a vehicle's model with this layout, by symbol (a control law adds its own: k, ref, xc)."""
    return {t.symbol: t.group(layout) for t in (*TABLES, ATTITUDE, WRENCH, PACK)}
