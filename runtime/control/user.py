"""A user's control law: a Python file, run as code (it is code that quadsym runs, like a plugin), whose builder
makes CasADi expressions from the named groups it is given (docs/control.md shows a whole example).

The file defines the builder named in the scenario (`law = "my_law.py:build"`) and, optionally:
- GAINS: {name: (default, unit, meaning)}: its gains k, scenario keys of [controller] (thrust_max is added: one
  rotor's thrust at full command, from the model);
- STATES: {name: (unit, meaning)}: internal states xc, starting at 0 (the builder then returns (u, xc_next));
- REFERENCES: "attitude" (altitude_cmd, phi_cmd, theta_cmd, psi_cmd; the default) or "position" (x_cmd ... jz_cmd,
  psi_cmd, psi_rate_cmd).
"""

from __future__ import annotations

import hashlib
import importlib.util
import math
import sys
from pathlib import Path
from typing import Any

from quadsym.runtime.control.law import ATTITUDE_COMMANDS, POSITION_COMMANDS, GainContext, Law
from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.quantities import ATTITUDE_REFERENCES, POSITION_REFERENCES, POSITIVE, Entry, Table
from quadsym.runtime.spec.reader import valid_name

REFERENCE_KINDS = {
    "attitude": (ATTITUDE_REFERENCES, ATTITUDE_COMMANDS),
    "position": (POSITION_REFERENCES, POSITION_COMMANDS),
}
THRUST_MAX = Entry("thrust_max", "N", "one rotor's steady thrust at u = 1, from the model", POSITIVE)
MAX_ENTRIES = 4096


def _module(path: Path, source: str, key: str) -> Any:
    if not path.is_file():
        raise InputError(source, key, f"no such law file: {path}")
    name = "quadsym_user_law_" + hashlib.sha256(str(path.resolve()).encode()).hexdigest()[:12]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise InputError(source, key, f"{path} is not a Python file")
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as exc:  # noqa: BLE001 - the user's code: any failure is theirs, reported as one line
        raise InputError(source, key, f"{path} raised {type(exc).__name__} on import: {exc}"[:300]) from None
    finally:
        sys.modules.pop(name, None)
    return module


def _entries(raw: Any, path: Path, source: str, key: str, what: str, with_default: bool) -> tuple[list[Entry], dict]:
    if not isinstance(raw, dict) or len(raw) > MAX_ENTRIES:
        raise InputError(source, key, f"{path}: {what} must be a dict of at most {MAX_ENTRIES} entries")
    entries, defaults = [], {}
    for name, value in raw.items():
        problem = valid_name(name)
        size = 3 if with_default else 2
        if problem is None and (not isinstance(value, tuple | list) or len(value) != size):
            problem = f"must map to ({'default, ' if with_default else ''}unit, meaning)"
        if problem is None and with_default:
            default = value[0]
            if isinstance(default, bool) or not isinstance(default, int | float) or not math.isfinite(default):
                problem = f"its default must be a finite number (got {default!r})"
            else:
                defaults[name] = float(default)
        if problem:
            raise InputError(source, key, f"{path}: {what} {name!r} {problem}"[:300])
        unit, meaning = (str(v) for v in value[-2:])
        entries.append(Entry(name, unit, meaning, source=f"controller.{name}" if with_default else ""))
    return entries, defaults


def load_user_law(spec: str, base: Path, source: str, key: str) -> Law:
    """The law of `file.py:function` (the file relative to `base`, the scenario's folder)."""
    file, _, function = spec.rpartition(":")
    if not file or not function:
        raise InputError(source, key, f'a user law is "file.py:function" (got {spec!r})')
    path = Path(file) if Path(file).is_absolute() else base / file
    module = _module(path, source, key)
    build = getattr(module, function, None)
    if not callable(build):
        raise InputError(source, key, f"{path} defines no function {function!r}")
    gains, defaults = _entries(getattr(module, "GAINS", {}), path, source, key, "GAINS entry", True)
    if any(e.name == THRUST_MAX.name for e in gains):
        raise InputError(source, key, f"{path}: GAINS may not define thrust_max (the model gives it)")
    states, _ = _entries(getattr(module, "STATES", {}), path, source, key, "STATES entry", False)
    kind = getattr(module, "REFERENCES", "attitude")
    if kind not in REFERENCE_KINDS:
        raise InputError(source, key, f"{path}: REFERENCES must be 'attitude' or 'position' (got {kind!r})"[:300])
    references, commands = REFERENCE_KINDS[kind]
    digest = hashlib.sha256(path.read_bytes()).hexdigest()

    def rules(ctx: GainContext) -> dict[str, float]:
        return dict(ctx.settings) | {"thrust_max": ctx.thrust_max}

    return Law(
        name=f"{path.stem}_{function}"[:40],
        title=f"{function} of {path.name}",
        keys=tuple(gains),
        gains=Table("k", "gain", f"Gains of {path.name}", (*gains, THRUST_MAX)),
        references=references,
        states=Table("xc", "controller state", f"States of {path.name}", tuple(states)),
        build=build,
        rules=rules,
        commands=commands,
        defaults=defaults,
        source=f"{path.resolve()}:{function}:{digest}",
        auto=False,
    )
