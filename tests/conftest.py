"""Session-wide fixtures: the derived models of the paper frame (both variants), a second frame with a
payload, numeric versions of f, the committed generated folders and their compiled C libraries.

Compiled libraries go where QUADSYM_CACHE says; unless the caller set it, to a folder of this test session (set
here, before any test runs, so that every process the tests start sees it too)."""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
import tomllib
from pathlib import Path

if not os.environ.get("QUADSYM_CACHE"):
    # removed when the process that made it exits: with xdist that is the controller, after its workers (which
    # inherit the variable and so make none of their own)
    os.environ["QUADSYM_CACHE"] = tempfile.mkdtemp(prefix="quadsym-test-cache-")
    atexit.register(shutil.rmtree, os.environ["QUADSYM_CACHE"], ignore_errors=True)

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from support import NumericF, lambdify_f, paper_frame_text, paper_numbers, replace_once, write_frame  # noqa: E402

from quadsym.derive.model import SymbolicModel, derive_model  # noqa: E402
from quadsym.runtime.spec.frame import Frame, load_frame  # noqa: E402
from quadsym.runtime.spec.options import Variant  # noqa: E402
from quadsym.runtime.vehicle.library import Library, cache_root  # noqa: E402
from quadsym.runtime.vehicle.vehicle import GENERATED  # noqa: E402

VARIANTS = [v.value for v in Variant]


@pytest.fixture(scope="session", autouse=True)
def c_cache() -> Path:
    return cache_root()


@pytest.fixture(scope="session")
def paper_raw() -> dict:
    return paper_numbers()


@pytest.fixture(scope="session")
def paper_frame() -> Frame:
    return load_frame()


@pytest.fixture(scope="session")
def model_full(paper_frame: Frame) -> SymbolicModel:
    return derive_model(paper_frame, Variant.FULL)


@pytest.fixture(scope="session")
def model_paper(paper_frame: Frame) -> SymbolicModel:
    return derive_model(paper_frame, Variant.PAPER)


@pytest.fixture(scope="session")
def models(model_full: SymbolicModel, model_paper: SymbolicModel) -> dict[str, SymbolicModel]:
    return {"full": model_full, "paper": model_paper}


@pytest.fixture(params=VARIANTS)
def variant(request: pytest.FixtureRequest) -> str:
    return request.param


@pytest.fixture
def model(models: dict[str, SymbolicModel], variant: str) -> SymbolicModel:
    return models[variant]


@pytest.fixture(scope="session")
def numeric_f(models: dict[str, SymbolicModel]) -> dict[str, NumericF]:
    return {name: lambdify_f(m) for name, m in models.items()}


# ---- a second frame: longer arms, raised rotors, an off-centre payload ------------------------------------

PAYLOAD = {"name": "camera", "position": [0.2, -0.1, -0.1], "mass": 0.5}
ARM = 0.45  # m, half the rotor spacing (the paper's d/2 = 0.35)
HEIGHT = 0.25  # m (the paper's h = 0.15)


def payload_frame_text() -> str:
    text = replace_once(paper_frame_text(), r'^name = "paper"$', 'name = "payload_frame"')
    for old_x, old_y in ((-0.35, 0.35), (0.35, 0.35), (0.35, -0.35), (-0.35, -0.35)):
        new = f"position = [{ARM * np.sign(old_x)}, {ARM * np.sign(old_y)}, {HEIGHT}]"
        text = replace_once(text, rf"^position = \[{old_x}, {old_y}, 0\.15\]", new)
    text = replace_once(text, r'^reference = "body_centre"', 'reference = "centre_of_mass"')
    x, y, z = PAYLOAD["position"]
    return text + f'\n[[payload]]\nname = "{PAYLOAD["name"]}"\nposition = [{x}, {y}, {z}]\nmass = {PAYLOAD["mass"]}\n'


@pytest.fixture(scope="session")
def payload_frame_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_frame(tmp_path_factory.mktemp("frames"), "payload_frame", payload_frame_text())


@pytest.fixture(scope="session")
def payload_raw(payload_frame_path: Path) -> dict:
    return tomllib.loads(payload_frame_path.read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def payload_model(payload_frame_path: Path) -> SymbolicModel:
    return derive_model(load_frame(payload_frame_path), Variant.FULL)


# ---- generated code -----------------------------------------------------------------------------------------


@pytest.fixture(scope="session")
def generated_root() -> Path:
    return Path(GENERATED)


@pytest.fixture(scope="session")
def c_models(generated_root: Path, c_cache: Path) -> dict[str, Library]:
    return {v: Library(generated_root / f"paper_{v}") for v in VARIANTS}


def pytest_configure(config: pytest.Config) -> None:
    """Where slow tests run, Betaflight's SITL is built (once, cached) in the background from the start, so that its
    download and build overlap the other tests instead of adding to the session (tests/test_betaflight.py)."""
    if hasattr(config, "workerinput") or "not slow" in (config.getoption("markexpr") or ""):
        return
    here = Path(__file__).parent.resolve()
    chosen = [Path(a.split("::")[0]).resolve() for a in config.args] or [here]
    if not any(p == here / "test_betaflight.py" or (p.is_dir() and here.is_relative_to(p)) for p in chosen):
        return  # the tests chosen do not include the flight
    import subprocess
    import sys

    subprocess.Popen(
        [sys.executable, "-m", "quadsym.runtime.bridge.firmware"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
