"""The CasADi functions of a generated model folder (the `.casadi` files its manifest lists)."""

from __future__ import annotations

from pathlib import Path

import casadi as ca

from quadsym.runtime.spec.manifest import Manifest


def load_functions(folder: str | Path, manifest: Manifest | None = None) -> dict[str, ca.Function]:
    """Every function of the folder that has a .casadi file, by name (dynamics, jac_x, controller, ...), each
    taking and returning the vectors in the manifest's order, as `casadi.Function.load` reads them."""
    folder = Path(folder)
    manifest = manifest or Manifest.read(folder)
    return {
        name: ca.Function.load(str(folder / spec.casadi)) for name, spec in manifest.functions.items() if spec.casadi
    }
