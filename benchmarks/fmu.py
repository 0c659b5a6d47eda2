"""The co-simulation FMU with the paper law inside (`quadsym export fmu --law paper`) against quadsym's own loop,
side by side in one run: the paper scenario's 20 s at its 1 ms period, one `fmi2DoStep` of 1 ms per period through
FMPy's FMU2Slave (the references set and the states read each step, as a co-simulation master does), FMPy's
`simulate_fmu` end to end, and quadsym's `simulate()`. The ratio is what the FMI route costs a user per step.
python -m benchmarks.fmu"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from quadsym.runtime import Vehicle, load_scenario, simulate
from quadsym.runtime.export.fmu import export_fmu
from quadsym.runtime.flight.plan import plan


def _best(fn, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def do_steps(fmu_path: Path, vehicle: Vehicle) -> tuple[float, float]:
    """Seconds for the 20 s flight through one doStep per period, and the largest position difference from
    quadsym's flight (m)."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    scenario = load_scenario()
    pl = plan(vehicle, scenario, None, 0.001)
    law = vehicle.controller("paper")
    md = fmpy.read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(str(fmu_path))
    refs = [vr[n] for n in law.group("ref").names]
    states = [vr[n] for n in vehicle.states.names]
    starts = dict(zip(vehicle.states.names, pl.x0.tolist(), strict=True))
    starts |= dict(zip(law.group("k").names, pl.k.tolist(), strict=True)) | {"period": pl.period}
    xs = np.zeros((pl.n_periods + 1, len(states)))

    def fly() -> None:
        fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                        instanceName="bench")  # fmt: skip
        fmu.instantiate()
        fmu.setReal([vr[n] for n in starts], list(starts.values()))
        fmu.setInteger([vr["substeps"]], [pl.substeps])
        fmu.setBoolean([vr["ground"]], [bool(pl.ground)])
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        xs[0] = fmu.getReal(states)
        for j in range(pl.n_periods):
            fmu.setReal(refs, pl.refs[j].tolist())
            fmu.doStep(j * pl.period, pl.period)
            xs[j + 1] = fmu.getReal(states)
        fmu.terminate()
        fmu.freeInstance()

    seconds = _best(fly)
    flight = simulate(vehicle, scenario, sample=0.001)
    return seconds, float(np.abs(xs[:, :3] - flight.x[:, :3]).max())


def report() -> list[str]:
    try:
        import fmpy  # noqa: F401
    except ImportError:
        return ["FMU: fmpy not installed (pip install -e '.[test]')"]
    vehicle = Vehicle.load()
    scenario = load_scenario()
    with tempfile.TemporaryDirectory() as tmp:
        path = export_fmu(vehicle, "cs", "paper", Path(tmp) / "paper_cs.fmu").path
        fmi, difference = do_steps(path, vehicle)
    simulate(vehicle, scenario)
    own = _best(lambda: simulate(vehicle, scenario))
    n = plan(vehicle, scenario).n_periods
    return [
        f"co-simulation FMU with the paper law, the paper scenario's {n:,} periods of 1 ms:",
        f"  FMPy, one fmi2DoStep a period (refs set, states read): {fmi:.3f} s, {fmi / n * 1e6:.1f} µs a step",
        f"  quadsym simulate():                                     {own:.3f} s, {own / n * 1e6:.2f} µs a period",
        f"  the FMI route costs {fmi / own:.0f}× quadsym's own loop; largest position difference {difference:.1e} m",
    ]


if __name__ == "__main__":
    for line in report():
        print(line, flush=True)
