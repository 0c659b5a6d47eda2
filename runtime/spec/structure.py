"""What of a frame the generated code depends on besides its numbers, and the thrust at full command: the part of
a model's description that the generator and the runtime compute alike."""

from __future__ import annotations

from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any

from quadsym.runtime import __version__
from quadsym.runtime.errors import BuildError
from quadsym.runtime.spec.frame import FRAMES, Frame
from quadsym.runtime.spec.options import ModelOptions

GENERATED = Path(str(resources.files("quadsym.generated")))  # the bundled frames' committed generation


def is_bundled(frame: Frame) -> bool:
    """One of the frames that come with quadsym (frames/), whose generated code is committed."""
    return Path(frame.source).resolve().parent == FRAMES.resolve()


def structure(frame: Frame, options: ModelOptions) -> dict[str, Any]:
    """Everything of a frame and its model options that the generated code depends on, besides numbers."""
    return {
        "n_rotors": len(frame.rotors),
        "spins": list(frame.spins),
        **frame.layout.features(),
        "variant": options.variant.value,
        "gyroscopic": options.gyroscopic,
        "ideal_rotors": options.ideal_rotors,
        "quadsym": __version__,
    }


def full_command_thrust(command: Callable[[float], float], top: float = 1e5) -> float:
    """The thrust F with command(F) = 1, the command rising with F, by bisection to round-off."""
    low, high = 0.0, top
    if command(high) < 1.0:
        raise BuildError(f"no thrust below {top:g} N needs the full command")
    for _ in range(200):
        mid = 0.5 * (low + high)
        if mid in (low, high):
            break
        if command(mid) < 1.0:
            low = mid
        else:
            high = mid
    return low
