"""Load the generated `.casadi` functions of one model folder."""

from __future__ import annotations

import json
from pathlib import Path

import casadi as ca


def load_functions(folder: str | Path) -> dict[str, ca.Function]:
    folder = Path(folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    return {f["name"]: ca.Function.load(str(folder / f["casadi"])) for f in manifest["functions"]}
