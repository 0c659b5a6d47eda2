"""What the cache loads is what was built: libraries and generated folders are checked against the hashes
recorded when they were made, a damaged entry is rebuilt, and a cache others could write is refused."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from support import paper_frame_text, replace_once, write_frame

from quadsym.runtime.cli import main
from quadsym.runtime.errors import BuildError, CompileError, InputError
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.spec.frame import FRAMES, load_frame
from quadsym.runtime.spec.manifest import Manifest
from quadsym.runtime.spec.options import ModelOptions
from quadsym.runtime.spec.scenario import load_scenario
from quadsym.runtime.vehicle import library as library_module
from quadsym.runtime.vehicle import vehicle as vehicle_module
from quadsym.runtime.vehicle.library import Library, cache_root
from quadsym.runtime.vehicle.vehicle import GENERATED, Vehicle, structure_key


@pytest.fixture
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    folder = tmp_path / "cache"
    monkeypatch.setenv("QUADSYM_CACHE", str(folder))
    return folder


@pytest.fixture(scope="module")
def mine(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The paper frame under another name: flown from the structure cache, not from generated/."""
    text = replace_once(paper_frame_text(), r'^name = "paper"$', 'name = "mine"')
    return write_frame(tmp_path_factory.mktemp("frames"), "mine", text)


def _entry(mine: Path) -> Path:
    frame = load_frame(mine)
    return cache_root() / "structures" / structure_key(frame, ModelOptions()) / "mine_full"


def _replace(path: Path, data: bytes) -> None:
    """New bytes under the name (a loaded library keeps its old pages: rewriting it in place would crash us)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def _altitude(vehicle: Vehicle) -> float:
    return float(simulate(vehicle, load_scenario(), t_final=2.0)["z"][-1])


def test_a_damaged_library_is_rebuilt_not_loaded(cache: Path) -> None:
    folder = GENERATED / "paper_paper"
    first = Library(folder).path
    _replace(first, first.read_bytes()[:1000])  # truncated
    again = Library(folder)
    assert again.path == first and len(first.read_bytes()) > 1000
    x, u = again.call("hover_trim", np.zeros(1), np.array(again.manifest.defaults["p"]))
    assert np.isfinite(x).all()


def test_a_library_planted_under_the_expected_name_is_not_loaded(cache: Path) -> None:
    folder = GENERATED / "paper_paper"
    target = Library(folder).path
    record = json.loads(target.with_suffix(".json").read_text())
    _replace(target, (GENERATED / "paper_full" / "manifest.json").read_bytes())  # anything else under that name
    assert Library(folder).path == target
    assert json.loads(target.with_suffix(".json").read_text())["sha256"] == record["sha256"]  # rebuilt the same


@pytest.mark.slow
def test_a_build_for_another_instruction_set_is_another_library(cache: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A cache shared by machines: a library built for one machine's -march=native is not loaded on another."""
    folder = GENERATED / "paper_paper"
    here = Library(folder).path
    real = library_module.target_macros
    monkeypatch.setattr(library_module, "target_macros", lambda cc, flags: real(cc, flags) + b"#define __OTHER__ 1")
    there = Library(folder).path
    assert there != here and there.exists() and here.exists()
    assert Library(folder, host=False).path not in (here, there)  # the portable build is a third


def test_host_flags_the_compiler_refuses_fall_back_to_the_portable_build(cache: Path) -> None:
    folder = GENERATED / "paper_paper"
    manifest = Manifest.read(folder)
    manifest.c["host_flags"] = ["-mno-such-option-anywhere"]
    assert Library(folder, manifest).path == Library(folder, host=False).path
    with pytest.raises(CompileError, match="failed"):
        Library(folder, manifest, ["-mno-such-option-either"])


@pytest.mark.skipif(os.geteuid() != 0, reason="giving a file to another user needs root")
def test_a_library_owned_by_another_user_is_refused(cache: Path) -> None:
    folder = GENERATED / "paper_paper"
    target = Library(folder).path
    os.chown(target, 12345, 12345)
    with pytest.raises(BuildError, match="another user"):
        Library(folder)


def test_a_cache_others_can_write_is_refused(cache: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cache.mkdir()
    cache.chmod(0o777)
    with pytest.raises(InputError, match="writable by others"):
        cache_root()
    assert main(["simulate", "--t-final", "0.1", "--out", str(tmp_path / "r.csv")]) == 2
    assert "QUADSYM_CACHE" in capsys.readouterr().err and not (tmp_path / "r.csv").exists()


def test_an_edited_generated_file_is_refused(tmp_path: Path) -> None:
    copy = tmp_path / "paper_full"
    shutil.copytree(GENERATED / "paper_full", copy)
    source = copy / "paper_full_kernels.c"
    source.write_text(source.read_text() + "\n/* edited by hand */\n")
    with pytest.raises(BuildError, match="paper_full_kernels.c not what manifest.json records"):
        Library(copy)


def _edit_manifest(folder: Path, edit) -> None:  # noqa: ANN001
    data = json.loads((folder / "manifest.json").read_text())
    edit(data, folder)
    (folder / "manifest.json").write_text(json.dumps(data))


def _grow_x(data: dict, folder: Path) -> None:
    data["sizes"]["x"] = 3  # valid JSON, the sizes the runtime allocates by smaller than the C writes
    data["groups"]["x"]["size"] = 3
    data["groups"]["x"]["quantities"] = data["groups"]["x"]["quantities"][:3]


def _other_source(data: dict, folder: Path) -> None:
    planted = folder / "planted.c"
    planted.write_text("int planted(void) { return 1; }\n")
    data["c"]["source"] = "planted.c"
    data["files"]["planted.c"] = hashlib.sha256(planted.read_bytes()).hexdigest()


@pytest.mark.slow
@pytest.mark.parametrize(
    "damage",
    [
        pytest.param(
            lambda f: f.joinpath("mine_full.c").write_text(
                f.joinpath("mine_full.c").read_text().replace("k[0][i] + 2.0", "k[0][i] + 2.5")
            ),
            id="edited_c_source",
        ),
        pytest.param(
            lambda f: f.joinpath("manifest.json").write_text(f.joinpath("manifest.json").read_text()[:500]),
            id="truncated_manifest",
        ),
        pytest.param(lambda f: f.joinpath("dynamics.casadi").unlink(), id="missing_casadi_file"),
        pytest.param(lambda f: _edit_manifest(f, _grow_x), id="edited_sizes"),  # the C would write past buffers
        pytest.param(lambda f: _edit_manifest(f, _other_source), id="another_c_source"),
    ],
)
def test_a_damaged_structure_is_generated_again(cache: Path, mine: Path, damage) -> None:  # noqa: ANN001
    altitude = _altitude(Vehicle.load(mine))
    folder = _entry(mine)
    damage(folder)
    repaired = Vehicle.load(mine)
    assert _altitude(repaired) == altitude
    assert repaired.manifest.verify_files(folder) == [] and (folder / "dynamics.casadi").is_file()


# ---- what a cached structure is keyed by -------------------------------------------------------------------------


def test_a_tilted_frame_does_not_share_a_generation_with_an_untilted_one(tmp_path: Path) -> None:
    hexa = (FRAMES / "hexa_x.toml").read_text(encoding="utf-8")
    tilted = (FRAMES / "hexa_tilted.toml").read_text(encoding="utf-8")
    flat, leaning = load_frame(write_frame(tmp_path, "a", hexa)), load_frame(write_frame(tmp_path, "b", tilted))
    assert flat.spins == leaning.spins and not flat.tilted and leaning.tilted
    assert structure_key(flat, ModelOptions()) != structure_key(leaning, ModelOptions())


def test_editing_the_generator_changes_the_key(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    package = tmp_path / "fake_generator"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "templates.j2").write_text("{{ x }}")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(vehicle_module, "GENERATOR_SOURCES", (("fake_generator", ""),))
    frame = load_frame()
    keys = []
    for text in ("{{ x }}", "{{ x }};", "{{ x }};"):
        (package / "templates.j2").write_text(text)
        vehicle_module.generator_digest.cache_clear()
        keys.append(structure_key(frame, ModelOptions()))
    vehicle_module.generator_digest.cache_clear()
    assert keys[0] != keys[1] == keys[2]
