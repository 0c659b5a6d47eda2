"""docs/reference.md: every key of the files users write and every vector of the generated code, with units,
meanings and bounds, rendered from the quantity tables (runtime/spec/quantities.py) so that it cannot drift."""

from __future__ import annotations

from pathlib import Path

from quadsym.derive.codegen.templates import environment
from quadsym.runtime.control.laws import BUNDLED, bundled
from quadsym.runtime.spec import quantities as q
from quadsym.runtime.spec.columns import csv_columns
from quadsym.runtime.spec.frame import OPTIONAL_SECTIONS, SECTIONS

TEMPLATES = Path(__file__).parent / "templates"
REPOSITORY_DOCS = Path(__file__).resolve().parents[4] / "docs"  # the checkout's docs/, where there is one
FILE = "reference.md"


def _frame_sections() -> list[tuple[str, list[q.Entry]]]:
    """Every table a frame reader reads, with the keys it reads: the scalar sections, the repeated tables, and the
    optional sections from the parameters they set and the frame keys of their own."""
    keyed = {e.name: e for e in q.FRAME.entries}
    out = [(f"[{name}]", entries) for name, entries in SECTIONS.items()]
    for table in ("rotor", "payload", "part", "inertia"):
        entries = [
            q.Entry(k.split(".", 1)[1], e.unit, e.meaning, e.bounds)
            for k, e in keyed.items()
            if k.startswith(f"{table}.")
        ]
        out.append((f"[[{table}]]" if table != "inertia" else "[inertia]", entries))
    for section in OPTIONAL_SECTIONS:
        found: dict[str, q.Entry] = {}
        for e in (*q.FRAME.entries, *q.PARAMETERS.entries):
            name = e.source if e in q.PARAMETERS.entries else e.name
            if name.startswith(f"{section}.") and name.split(".", 1)[1] not in found:
                found[name.split(".", 1)[1]] = q.Entry(
                    name.split(".", 1)[1], e.file_unit or e.unit, e.meaning, e.bounds
                )
        out.append((f"[{section}] (optional)", list(found.values())))
    return out


LAYOUT = q.Layout(4)  # where a law's vector depends on the rotor count (lqr), shown for four rotors


def _laws() -> list[dict[str, object]]:
    """Each bundled law: its scenario keys and its vectors."""
    out = []
    for name in BUNDLED:
        law = bundled(name)
        keys = [q.Entry(e.source.split(".", 1)[1], e.file_unit or e.unit, e.meaning, e.bounds) for e in law.keys]
        default = {e.source.split(".", 1)[1]: law.defaults.get(e.name) for e in law.keys}
        out.append({"name": name, "title": law.title, "entries": keys, "defaults": default,
                    "vectors": [law.gain_table(LAYOUT), law.references, law.states],
                    "sized": callable(law.gains)})  # fmt: skip
    return out


def render() -> str:
    scenario = [e for e in q.SCENARIO.entries]
    return (
        environment(TEMPLATES)
        .get_template("reference.md.j2")
        .render(
            frame_sections=_frame_sections(),
            scenario=scenario,
            laws=_laws(),
            vectors=[q.STATES, q.INPUTS, q.DISTURBANCES, q.PARAMETERS, q.ATTITUDE, q.WRENCH],
            csv=csv_columns(
                q.STATES.entries,
                q.ATTITUDE.entries,
                q.INPUTS.entries,
                q.ATTITUDE_REFERENCES.entries,
                q.DISTURBANCES.entries,
                q.PACK.entries,
            ),
        )
    )
