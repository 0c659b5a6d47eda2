"""runtime/memory.py: a process that loads a compiled model keeps the memory its flights free (glibc only)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from quadsym.runtime.memory import on_glibc

pytestmark = pytest.mark.skipif(not on_glibc(), reason="glibc's malloc thresholds only")

PROBE = """
import json, resource
from quadsym.runtime import Vehicle, load_scenario, simulate
from quadsym.runtime.memory import keep_freed_memory
vehicle, scenario = Vehicle.load(), load_scenario()
for _ in range(2):
    simulate(vehicle, scenario)
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(5):
    simulate(vehicle, scenario)
faults = (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / 5
print(json.dumps({"faults": faults, "set": list(keep_freed_memory())}))
"""


def _probe(**environ: str) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("MALLOC_") and k != "QUADSYM_MALLOC"} | environ
    run = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    return json.loads(run.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def glibcs() -> dict:
    """A flight's page faults with glibc's own thresholds (QUADSYM_MALLOC=default)."""
    return _probe(QUADSYM_MALLOC="default")


def test_flights_reuse_the_memory_the_last_one_freed(glibcs: dict) -> None:
    """The paper flight's simulate() a page fault per fresh page with glibc's own thresholds (measured 339 a
    call: its 4 MB of states and the rest), none with the runtime's; QUADSYM_MALLOC=default leaves glibc's."""
    ours = _probe()
    assert ours["set"] == ["MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_"] and glibcs["set"] == []
    if glibcs["faults"] <= 100:  # e.g. transparent huge pages for every mapping: a fault per 2 MB
        pytest.skip(f"glibc's own thresholds take {glibcs['faults']:.0f} faults a flight here: nothing to compare")
    assert ours["faults"] < glibcs["faults"] / 10, (ours, glibcs)


def test_a_threshold_the_environment_sets_stands(glibcs: dict) -> None:
    """Dask's nanny starts its workers with MALLOC_TRIM_THRESHOLD_=65536 (runtime/study/sweep.py): the runtime sets
    the other threshold only, and the flights fault as with glibc's trimming."""
    found = _probe(MALLOC_TRIM_THRESHOLD_="65536")
    assert found["set"] == ["MALLOC_MMAP_THRESHOLD_"]
    if glibcs["faults"] <= 100:
        pytest.skip(f"glibc's own thresholds take {glibcs['faults']:.0f} faults a flight here: nothing to compare")
    assert found["faults"] > glibcs["faults"] / 2, (found, glibcs)
