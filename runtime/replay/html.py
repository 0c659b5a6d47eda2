"""The replay page: a results CSV and its frame rendered through templates/replay.html.j2 into one HTML file."""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from functools import cache
from importlib import resources
from pathlib import Path

import jinja2

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import atomic_write_text
from quadsym.runtime.replay.results import Results, finite_or_none, kept_rows, read_results
from quadsym.runtime.replay.scene import scene
from quadsym.runtime.spec.frame import Frame, load_frame

FPS = 60.0  # at most this many samples per second of flight time go into the page
PACKAGE = "quadsym.runtime.replay"
# the columns the page reads (where the CSV has them), besides each rotor's omega_i and u_i
COLUMNS = tuple("t x y z vx vy vz qw qx qy qz phi theta psi wind_x wind_y wind_z".split())


@cache
def three_js() -> tuple[str, str, str]:
    """The bundled three.js, its licence and its revision (from the bundle's own REVISION constant)."""
    static = resources.files(PACKAGE) / "static"
    code = (static / "three.min.js").read_text(encoding="utf-8")
    licence = (static / "three.LICENSE").read_text(encoding="utf-8")
    match = re.match(r"/\*! three\.js (\S+)", code)  # the header build.sh writes
    return code.replace("</script", "<\\/script"), licence, match.group(1) if match else "(version unknown)"


def _embedded(data: object) -> str:
    """JSON that is safe inside a <script> element: no '<' at all (\\u003c is the same JSON)."""
    return json.dumps(data, ensure_ascii=False, separators=(",", ":"), allow_nan=False).replace("<", "\\u003c")


def frame_for(results: Results, frame: str | Path | Frame | None) -> Frame:
    """The frame given, else the one the sidecar names (simulate writes it), checked against the rotor count."""
    if frame is None:
        name = results.sidecar.get("frame")
        side = str(Path(results.source).with_suffix(".json"))
        if not isinstance(name, str) or not name:
            raise InputError(side, "frame", "no sidecar naming the frame beside the CSV: give --frame")
        try:
            frame = load_frame(name)
        except InputError:
            raise InputError(side, "frame", f"{name!r} is not a bundled frame: give its file with --frame") from None
    elif not isinstance(frame, Frame):
        frame = load_frame(frame)
    n = results.n_rotors
    if n and n != len(frame.rotors):
        raise InputError(
            results.source, f"omega_{n}", f"the CSV has {n} rotors, frame {frame.source} has {len(frame.rotors)}"
        )
    return frame


def flight_data(results: Results, fps: float = FPS) -> dict[str, object]:
    """The rows the page plays (at most `fps` per second of flight time), by column, and where they came from."""
    rows = kept_rows(results["t"], fps)
    n = results.n_rotors
    names = [c for c in COLUMNS if c in results.columns]
    names += [
        f"{family}_{i}" for family in ("omega", "u") for i in range(1, n + 1) if f"{family}_{i}" in results.columns
    ]
    columns = {name: finite_or_none(results[name][rows]) for name in names}
    meta = {k: v for k, v in results.sidecar.items() if k in ("frame", "scenario", "model", "method")}
    return {
        "meta": meta | {"source": Path(results.source).name, "rows": len(results["t"]), "kept": len(rows), "fps": fps},
        "rows": rows.tolist(),
        "columns": columns,
    }


@cache
def _template() -> jinja2.Template:
    folder = Path(str(resources.files(PACKAGE) / "templates"))
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(folder),
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        autoescape=False,
    )
    return env.get_template("replay.html.j2")


GHOST_COLUMNS = ("t", "x", "y", "z", "qw", "qx", "qy", "qz")
MAX_OTHERS = 64  # flights drawn beside the main one (paths; the first MAX_GHOSTS of them as ghost vehicles too)


def others_data(others: Sequence[tuple[str, Results]], fps: float = FPS) -> list[dict[str, object]]:
    """The other flights (a verify's second model, a sweep's fan): each its label and its path and attitude."""
    out = []
    for label, other in others[:MAX_OTHERS]:
        rows = kept_rows(other["t"], fps)
        out.append({"label": label, "columns": {n: finite_or_none(other[n][rows]) for n in GHOST_COLUMNS}})
    return out


def render(
    results: Results, frame: Frame, title: str | None = None, others: Sequence[tuple[str, Results]] = (),
    label: str = "",
) -> str:  # fmt: skip
    """The page: the main flight, and any others beside it (`label` names the main one where others are shown)."""
    data = flight_data(results) | {"others": others_data(others), "label": label}
    code, licence, revision = three_js()
    meta = data["meta"]
    assert isinstance(meta, dict)
    label = ", ".join(str(meta[k]) for k in ("scenario", "model", "method") if k in meta)
    return _template().render(
        title=title or f"quadsym: frame {frame.name}" + (f", {label}" if label else "") + f" ({meta['source']})",
        source=meta["source"],
        flight_json=_embedded(data),
        frame_json=_embedded(scene(frame)),
        three_js=code,
        three_license=licence.replace("*/", "* /"),
        three_revision=revision,
    )


def write_replay(
    results_csv: str | Path | Results, out: str | Path, frame: str | Path | Frame | None = None,
    others: Sequence[tuple[str, Results]] = (), label: str = "", title: str | None = None,
) -> Path:  # fmt: skip
    """Read the CSV (or take the results given), check it against the frame and write the page whole (a temporary
    file renamed); `others` are drawn beside it, each a (label, results) of the same frame."""
    results = results_csv if isinstance(results_csv, Results) else read_results(results_csv)
    chosen = frame_for(results, frame)
    for _, other in others:
        frame_for(other, chosen)
    return atomic_write_text(out, render(results, chosen, title, others, label))
