"""ArduPilot's motor numbering for the frames it ships, and which of a quadsym frame's rotors each motor is.

A layout lists, for motor 1, 2, …, the bearing of its arm (degrees from the nose, clockwise seen from above, as
ArduPilot's frame diagrams draw them) and its propeller's turn seen from above (+1 counter-clockwise, quadsym's
`spin` for a rotor thrusting up). A quadsym frame is matched to the layout whose bearings and turns its rotors
have; `--motor-order` names the rotors by hand for any other frame."""

from __future__ import annotations

import math
from dataclasses import dataclass

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.frame import Frame

CCW, CW = 1, -1
BEARING_TOLERANCE = 10.0  # degrees


@dataclass(frozen=True)
class Layout:
    name: str
    frame_class: int  # ArduPilot's FRAME_CLASS
    frame_type: int  # and FRAME_TYPE
    motors: tuple[tuple[float, int], ...]  # motor 1, 2, …: (bearing in degrees, turn seen from above)


LAYOUTS = (
    Layout("quad X", 1, 1, ((45, CCW), (-135, CCW), (-45, CW), (135, CW))),
    Layout("quad +", 1, 0, ((90, CCW), (-90, CCW), (0, CW), (180, CW))),
    Layout("quad H", 1, 3, ((45, CW), (-135, CW), (-45, CCW), (135, CCW))),
    Layout("hexa X", 2, 1, ((90, CW), (-90, CCW), (-30, CW), (150, CCW), (30, CCW), (-150, CW))),
    Layout("hexa +", 2, 0, ((0, CW), (180, CCW), (-120, CW), (60, CCW), (-60, CCW), (120, CW))),
)


@dataclass(frozen=True)
class MotorOrder:
    layout: str  # the ArduPilot layout matched, or "by hand"
    rotors: tuple[int, ...]  # rotors[k]: the quadsym rotor (0-based) that ArduPilot's motor k + 1 drives
    frame_class: int | None = None
    frame_type: int | None = None

    def describe(self) -> str:
        pairs = ", ".join(f"motor {k + 1} → rotor {r + 1}" for k, r in enumerate(self.rotors))
        params = f" (FRAME_CLASS {self.frame_class}, FRAME_TYPE {self.frame_type})" if self.frame_class else ""
        return f"{self.layout}{params}: {pairs}"


def bearing(position: tuple[float, float, float]) -> float:
    """Degrees from the nose, clockwise seen from above, of a hub at body FLU position (x, y, z)."""
    return math.degrees(math.atan2(-position[1], position[0]))


def _difference(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _match(frame: Frame, layout: Layout) -> tuple[int, ...] | None:
    if len(layout.motors) != len(frame.rotors):
        return None
    rotors: list[int] = []
    for angle, turn in layout.motors:
        near = [
            i
            for i, r in enumerate(frame.rotors)
            if _difference(bearing(r.position), angle) < BEARING_TOLERANCE and r.spin == turn and i not in rotors
        ]
        if len(near) != 1:
            return None
        rotors.append(near[0])
    return tuple(rotors)


def motor_order(frame: Frame, by_hand: str | None = None) -> MotorOrder:
    """ArduPilot's motor k + 1 → the frame's rotor: by hand ("1,3,4,2": the rotors of motors 1, 2, 3, 4) or from the
    layout whose arms and turns the frame has; an InputError names what matches nothing."""
    n = len(frame.rotors)
    if by_hand is not None:
        source = f"argument --motor-order {by_hand}"
        try:
            rotors = tuple(int(v) - 1 for v in by_hand.split(","))
        except ValueError:
            raise InputError(source, "--motor-order", "must be rotor numbers separated by commas") from None
        if sorted(rotors) != list(range(n)):
            raise InputError(source, "--motor-order", f"must name each of the frame's rotors 1 to {n} once")
        return MotorOrder("by hand", rotors)
    for layout in LAYOUTS:
        rotors = _match(frame, layout)
        if rotors is not None:
            return MotorOrder(layout.name, rotors, layout.frame_class, layout.frame_type)
    names = ", ".join(layout.name for layout in LAYOUTS)
    raise InputError(
        frame.source,
        "rotor",
        f"its {n} rotors' arms and turns match none of ArduPilot's layouts known here ({names}): give"
        " --motor-order with the rotor that ArduPilot's motor 1, 2, … drives",
    )
