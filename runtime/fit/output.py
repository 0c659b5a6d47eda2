"""The two outputs of a fit: the frame with the fitted numbers in its own text, and the report; both rendered from
templates/ and checked before either is written (together, through temporary files)."""

from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2

from quadsym.runtime.fit.frame_text import check_rewrite, replace_values, significant
from quadsym.runtime.fit.stand import Estimate, StandFit
from quadsym.runtime.spec.frame import parse_frame

TEMPLATES = Path(str(resources.files("quadsym.runtime.fit") / "templates"))
FRAME_KEYS = ("propeller.k_F", "propeller.k_m", "motor.R", "motor.k_e", "motor.k_t")  # every frame has these
ROTOR_MODEL_KEYS = ("command_scale", "command_offset", "tau_up", "tau_down")  # written where a frame's table has them


def _json(value: Any) -> str:
    return json.dumps(_finite(value), ensure_ascii=False)


def _finite(value: Any) -> Any:
    """JSON has no NaN or infinity: null in their place."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    return value


def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        autoescape=False,
    )
    env.filters["json"] = _json
    return env


@dataclass(frozen=True)
class Rendered:
    frame_text: str
    report_text: str
    written: dict[str, str]  # fitted name → the frame key it went to


def frame_key(name: str, data: dict[str, Any]) -> str | None:
    """Where a fitted number goes in this frame: its own key, or a table of the frame holding that key."""
    if name in FRAME_KEYS:
        return name
    if name in ROTOR_MODEL_KEYS:
        tables = [t for t, v in data.items() if isinstance(v, dict) and name in v]
        return f"{tables[0]}.{name}" if len(tables) == 1 else None
    return None


def _lookup(data: dict[str, Any], key: str) -> float | None:
    value: Any = data
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def render(fit: StandFit, frame_path: Path, out: Path, report: Path) -> Rendered:
    env = environment()
    original = frame_path.read_text(encoding="utf-8")
    data = tomllib.loads(original)
    values: dict[str, str] = {}
    notes: dict[str, str] = {}
    written: dict[str, str] = {}
    unwritten: dict[str, str] = {}
    note = env.get_template("note.j2")
    for name, estimate in fit.parameters.items():
        key = frame_key(name, data)
        if key is None:
            unwritten[name] = f"the frame has no {name} key (a first-order rotor model's): reported only"
            continue
        values[key] = significant(estimate.value, estimate.std)
        std = f"±{estimate.std:.2g} {estimate.unit}"
        notes[key] = note.render(assumed="", std=std, points=estimate.points, data=Path(fit.data.source).name).strip()
        written[name] = key
    if "motor.k_e" in written and "motor.k_t" not in fit.parameters:  # SI: an ideal motor's k_t equals its k_e
        values["motor.k_t"] = values["motor.k_e"]
        notes["motor.k_t"] = note.render(assumed="taken as k_e: no torque measured", std="", points=0, data="").strip()
    header = env.get_template("frame_header.toml.j2").render(
        data=Path(fit.data.source).name,
        sha256=fit.data.sha256,
        columns=fit.data.map.source,
        written=sorted(values) or ["nothing"],
        frame=frame_path.name,
        report=report.name,
    )
    text = header + replace_values(original, str(frame_path), values, notes)
    parsed = check_rewrite(original, text, str(frame_path), values)
    parse_frame(parsed, str(out))  # the output must load: a fitted value out of a key's bounds is refused here
    parameters = {
        name: _parameter(e, _lookup(data, frame_key(name, data) or name), written.get(name), unwritten.get(name))
        for name, e in fit.parameters.items()
    }
    report_text = env.get_template("report.json.j2").render(
        data={
            "file": fit.data.source,
            "sha256": fit.data.sha256,
            "rows": fit.data.rows,
            "rotors": fit.data.rotors,
            "steady_points": fit.points,
            "dropped_holds": fit.dropped,
        },
        columns={"source": fit.data.map.source, **{q: list(c[0]) for q, c in fit.data.map.quantities.items()}},
        frame={"input": str(frame_path), "output": str(out), "written": sorted(values)},
        parameters=parameters,
        not_fitted=fit.not_fitted,
        notes=fit.notes,
    )
    json.loads(report_text)  # the template gives valid JSON, or this is a bug to see
    return Rendered(text, report_text, written)


def _parameter(e: Estimate, initial: float | None, written: str | None, unwritten: str | None) -> dict[str, Any]:
    lo, hi = e.ci95
    entry: dict[str, Any] = {
        "value": e.value,
        "unit": e.unit,
        "std": e.std,
        "ci95": [lo, hi],
        "initial": initial,
        "rms_residual": e.rms,
        "rms_unit": e.rms_unit,
        "points": e.points,
        "model": e.model,
        "written": written,
    }
    if unwritten:
        entry["not_written"] = unwritten
    if e.note:
        entry["note"] = e.note
    return entry
