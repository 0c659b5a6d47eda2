"""quadsym export fmu: FMI 2.0 FMUs checked by FMPy, a tool nobody here wrote (validation, its co-simulation
master and its CVode), against quadsym's own flight and replay."""

from __future__ import annotations

import ctypes
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from quadsym.runtime import Vehicle, load_scenario, replay, simulate  # noqa: E402
from quadsym.runtime.cli import main  # noqa: E402
from quadsym.runtime.export.fmu import export_fmu  # noqa: E402
from quadsym.runtime.export.units import parse_unit, per_second  # noqa: E402
from quadsym.runtime.flight.plan import plan  # noqa: E402
from quadsym.runtime.spec.scenario import MAX_SUBSTEPS  # noqa: E402


@pytest.fixture(scope="module")
def vehicle() -> Vehicle:
    return Vehicle.load()


@pytest.fixture(scope="module")
def cs_law(vehicle: Vehicle, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return export_fmu(vehicle, "cs", "paper", tmp_path_factory.mktemp("fmu") / "paper_cs.fmu").path


@pytest.fixture(scope="module")
def me(vehicle: Vehicle, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return export_fmu(vehicle, "me", None, tmp_path_factory.mktemp("fmu") / "paper_me.fmu").path


def _steps(times: np.ndarray, rows: np.ndarray, names: list[str], t_final: float) -> np.ndarray:
    """Values held from each time as FMPy's input signal: a change is two rows at its time (a step, not a ramp)."""
    out = [(times[0], *rows[0])]
    for t, before, after in zip(times[1:], rows[:-1], rows[1:], strict=True):
        if not np.array_equal(before, after):
            out += [(t, *before), (t, *after)]
    out.append((t_final, *rows[-1]))
    return np.array(out, dtype=[("time", float)] + [(n, float) for n in names])


def test_both_kinds_validate(cs_law: Path, me: Path) -> None:
    assert validate_fmu(str(cs_law)) == []
    assert validate_fmu(str(me)) == []


def test_model_description_from_the_tables(vehicle: Vehicle, cs_law: Path, me: Path) -> None:
    md = read_model_description(str(me))
    by = {v.name: v for v in md.modelVariables}
    p = vehicle.group("p")
    assert md.modelExchange.modelIdentifier == "paper_full" and md.coSimulation is None
    assert len(md.derivatives) == len(vehicle.states) and md.numberOfContinuousStates == len(vehicle.states)
    assert (by["m"].causality, by["m"].variability, float(by["m"].start)) == ("parameter", "tunable", 5.6)
    assert [float(by[n].start) for n in p.names] == vehicle.p.tolist()
    assert by["I_xx"].unit == "kg.m2" and by["k_F"].unit == "N.s2/rad2" and by["der(vz)"].unit == "m/s2"
    units = {u.name: u.baseUnit for u in md.unitDefinitions}
    assert (units["kg.m2"].kg, units["kg.m2"].m) == (1, 2)
    assert (units["V"].kg, units["V"].m, units["V"].s, units["V"].A) == (1, 2, -3, -1)
    assert by["u_1"].causality == "input" and (by["u_1"].min, by["u_1"].max) == ("0.0", "1.0")
    assert by["phi"].causality == "output" and by["phi"].initial == "calculated"
    assert by["F_1"].unit == "N" and by["x"].description.startswith("position of the model origin")
    law = {v.name: v for v in read_model_description(str(cs_law)).modelVariables}
    assert law["altitude_cmd"].causality == "input" and law["u_1"].causality == "output"
    assert law["kp_h"].causality == "parameter" and float(law["kp_h"].start) == 35.0
    assert (law["substeps"].type, law["substeps"].min, law["substeps"].max) == ("Integer", "1", str(MAX_SUBSTEPS))


def test_units() -> None:
    assert parse_unit("N/(m·s)").name == "N/(m.s)" and parse_unit("N/(m·s)").exponents == {"kg": 1, "s": -3}
    assert parse_unit("A·h").factor == 3600.0 and parse_unit("Ω").name == "Ohm"
    assert parse_unit("torque per rad/s") is None and parse_unit("1/(unit)") is None
    assert per_second(parse_unit("rad/s")).name == "rad/s2" and per_second(parse_unit("1")).name == "1/s"


def _co_simulated(vehicle: Vehicle, fmu: Path, t_final: float) -> tuple[object, dict, np.ndarray, np.ndarray]:
    """The paper scenario's first t_final seconds (with the gains it gives this frame: the paper's own, or its rules'
    for another frame) through the co-simulation FMU (its references as inputs, the plan's initial state and
    gains as start values) and through quadsym, sampled every period."""
    from quadsym.runtime.spec.scenario import default_scenario

    scenario = load_scenario(default_scenario(vehicle.frame))
    flight = simulate(vehicle, scenario, t_final=t_final, sample=0.001)
    pl = plan(vehicle, scenario, t_final, 0.001)
    law = vehicle.controller("paper")
    refs = _steps(np.arange(pl.n_periods) * pl.period, pl.refs, law.group("ref").names, t_final)
    start = dict(zip(vehicle.states.names, pl.x0.tolist(), strict=True))
    start |= dict(zip(law.group("k").names, pl.k.tolist(), strict=True))
    start |= {"substeps": pl.substeps, "ground": pl.ground, "period": pl.period}
    names = vehicle.states.names
    result = simulate_fmu(str(fmu), stop_time=t_final, output_interval=pl.period, input=refs,
                          start_values=start, output=[*names, "phi", "theta", "psi", "u_1"])  # fmt: skip
    x = np.column_stack([result[n] for n in names])
    euler = np.column_stack([result[n] for n in ("phi", "theta", "psi")])
    assert np.array_equal(result["time"], flight.t)
    return flight, result, x, euler


def test_co_simulation_with_the_paper_law_flies_as_quadsym(vehicle: Vehicle, cs_law: Path) -> None:
    """The paper scenario's first 6 s (the climb, and the yaw command at 5 s) with the references as inputs."""
    flight, result, x, euler = _co_simulated(vehicle, cs_law, 6.0)
    assert np.abs(x - flight.x).max() < 1e-9  # every state, rotor speeds of 700 rad/s included (measured 4e-12)
    assert np.abs(x[:, :3] - flight.x[:, :3]).max() < 1e-9
    assert np.degrees(np.abs(euler - flight.euler)).max() < 1e-9
    assert np.abs(result["u_1"][1:] - flight.u[:-1, 0]).max() < 1e-9  # the command held over the last period
    assert 4.9 < x[-1, 2] < 5.1 and 25 < np.degrees(euler[-1, 2]) < 35  # climbed to 5 m, turning towards 90°


def test_model_exchange_under_cvode_agrees_with_replay(vehicle: Vehicle, me: Path) -> None:
    """Open loop from hover: the hover commands, rotors 1 and 2 stepped for half a second, the hover commands."""
    x0, u0 = vehicle.hover()
    stepped = u0 + np.array([0.02, -0.01, 0.0, 0.0])
    times, rows, t_final = np.array([0.0, 0.5, 1.0]), np.array([u0, stepped, u0]), 2.0
    flight = replay(vehicle, rows, times, t_final, 1e-3, 5, 1e-3)
    names = vehicle.states.names
    inputs = _steps(times, rows, vehicle.group("u").names, t_final)
    result = simulate_fmu(str(me), stop_time=t_final, output_interval=1e-3, input=inputs, relative_tolerance=1e-10,
                          output=[*names, "phi", "theta", "psi"])  # fmt: skip
    rows_at = np.searchsorted(flight.t, result["time"])  # FMPy adds rows at the input steps
    assert np.abs(flight.t[rows_at] - result["time"]).max() < 1e-12
    x = np.column_stack([result[n] for n in names])
    euler = np.column_stack([result[n] for n in ("phi", "theta", "psi")])
    assert np.abs(x[:, :3] - flight.x[rows_at, :3]).max() < 1e-6  # measured 3e-9 m
    assert np.degrees(np.abs(euler - flight.euler[rows_at])).max() < 1e-5  # measured 8e-10°
    assert np.abs(flight.x[:, :3]).max() > 0.5 and np.degrees(np.abs(flight.euler)).max() > 10  # it moved


def _me_instance(me: Path, md: object) -> object:
    from fmpy.fmi2 import FMU2Model

    fmu = FMU2Model(guid=md.guid, unzipDirectory=fmpy.extract(str(me)), modelIdentifier="paper_full", instanceName="j")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    return fmu


def test_model_exchange_directional_derivatives_are_the_jacobian(vehicle: Vehicle, me: Path) -> None:
    """fmi2GetDirectionalDerivative of the derivatives, Euler angles and thrusts, seeded on states and inputs at a
    tilted, spinning, windy point, against central differences of the FMU's own fmi2GetDerivatives/GetReal."""
    from fmpy.fmi1 import FMICallException

    md = read_model_description(str(me))
    assert md.modelExchange.providesDirectionalDerivative
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = _me_instance(me, md)
    rng = np.random.default_rng(3)
    x0, u0 = vehicle.hover()
    x = x0 + rng.normal(0, 0.05, x0.size)
    q = vehicle.states.indices(["qw", "qx", "qy", "qz"])
    x[q] /= np.linalg.norm(x[q])
    states, inputs = vehicle.states.names, vehicle.group("u").names + vehicle.group("d").names
    point = np.concatenate([x, u0 + 0.05, [3.0, -2.0, 1.0]])
    known = [vr[n] for n in states + inputs]
    unknown = [vr[f"der({n})"] for n in states] + [vr[n] for n in ("phi", "theta", "psi", "F_1", "F_3", "z")]
    seed = rng.normal(0, 1, len(known))

    def outputs(values: np.ndarray) -> np.ndarray:
        n = len(states)
        fmu.setContinuousStates((ctypes.c_double * n)(*values[:n]), n)
        fmu.setReal(known[n:], values[n:].tolist())
        return np.array(fmu.getReal(unknown))

    h = 1e-6
    numeric = (outputs(point + h * seed) - outputs(point - h * seed)) / (2 * h)
    outputs(point)
    exact = np.array(fmu.getDirectionalDerivative(unknown, known, seed.tolist()))
    assert (np.abs(exact - numeric) <= 1e-6 * (1 + np.abs(exact))).all()  # measured ≤ 2.4e-7 each
    assert np.abs(exact[: len(states)]).max() > 1  # the seed moved the derivatives
    with pytest.raises(FMICallException):  # a parameter is not a known of FMI 2.0's
        fmu.getDirectionalDerivative(unknown[:1], [vr["m"]], [1.0])
    fmu.terminate()
    fmu.freeInstance()


def test_the_fmu_refuses_what_its_c_cannot_take(cs_law: Path) -> None:
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(cs_law))
    unzipped = fmpy.extract(str(cs_law))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="paper_full_paper", instanceName="a")
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(FMICallException):
        fmu.setInteger([vr["substeps"]], [0])
    with pytest.raises(FMICallException):
        fmu.setInteger([vr["method"]], [3])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    with pytest.raises(FMICallException):  # not a whole number of 1 ms periods
        fmu.doStep(0.0, 0.0015)
    fmu.doStep(0.0, 0.002)
    assert fmu.getReal([vr["z"]])[0] == pytest.approx(0.0, abs=1e-9)  # hover at the origin, by default
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize(
    "args, flag",
    [
        (["--kind", "xx"], "--kind"),
        (["--kind", "me", "--law", "paper"], "--law"),
        (["--law", "nosuch"], "--law"),
        (["--out", "{tmp}/missing/v.fmu"], "--out"),
        (["--out", "{tmp}/v.zip"], "--out"),
    ],
)
def test_bad_arguments_exit_2_in_one_line(
    args: list[str], flag: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["export", "fmu", *(a.format(tmp=tmp_path) for a in args)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and flag in err
    assert list(tmp_path.rglob("*")) == []  # nothing written


@pytest.mark.slow
def test_the_shipped_sources_compile_and_the_plain_co_simulation_is_replay(
    vehicle: Vehicle, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Without a law: one doStep is a replay period; sources/ alone build the library (as FMI 2.0 users do)."""
    out = tmp_path / "plain.fmu"
    assert main(["export", "fmu", "--out", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out
    with zipfile.ZipFile(out) as z:
        z.extractall(tmp_path / "x")
        assert "binaries/linux64/paper_full.so" in z.namelist()
    md = read_model_description(str(out))
    sources = [str(tmp_path / "x" / "sources" / f) for f in md.buildConfigurations[0].sourceFileSets[0].sourceFiles]
    built = subprocess.run(["cc", "-shared", "-fPIC", "-O1", "-o", str(tmp_path / "b.so"), *sources, "-lm"])
    assert built.returncode == 0
    x0, u0 = vehicle.hover()
    stepped = u0 + np.array([0.02, -0.01, 0.0, 0.0])
    times, rows = np.array([0.0, 0.5]), np.array([stepped, u0])
    flight = replay(vehicle, rows, times, 1.0, 1e-3, 5, 1e-3)
    inputs = _steps(times, rows, vehicle.group("u").names, 1.0)
    result = simulate_fmu(str(out), stop_time=1.0, output_interval=1e-3, input=inputs, start_values={"substeps": 5})
    x = np.column_stack([result[n] for n in vehicle.states.names])
    assert np.abs(x - flight.x).max() < 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("model", ["paper", "full"])
def test_hexa_tilted_both_variants(model: str, tmp_path: Path) -> None:
    """Another structure: six tilted rotors with lateral force; both kinds validate, CVode agrees with replay."""
    from quadsym.runtime.spec.options import Variant

    hexa = Vehicle.load("hexa_tilted", Variant(model))
    me_fmu = export_fmu(hexa, "me", None, tmp_path / "me.fmu").path
    cs_fmu = export_fmu(hexa, "cs", "paper", tmp_path / "cs.fmu").path
    assert validate_fmu(str(me_fmu)) == [] and validate_fmu(str(cs_fmu)) == []
    _, u0 = hexa.hover()
    stepped = u0.copy()
    stepped[0] += 0.02
    times, rows = np.array([0.0, 0.3]), np.array([stepped, u0])
    flight = replay(hexa, rows, times, 1.0, 1e-3, 5, 1e-3)
    names = hexa.states.names
    inputs = _steps(times, rows, hexa.group("u").names, 1.0)
    result = simulate_fmu(str(me_fmu), stop_time=1.0, output_interval=1e-3, input=inputs, relative_tolerance=1e-10,
                          output=[*names, "phi", "theta", "psi"])  # fmt: skip
    at = np.searchsorted(flight.t, result["time"])
    x = np.column_stack([result[n] for n in names])
    euler = np.column_stack([result[n] for n in ("phi", "theta", "psi")])
    assert np.abs(x[:, :3] - flight.x[at, :3]).max() < 1e-6
    assert np.degrees(np.abs(euler - flight.euler[at])).max() < 1e-5
    assert np.degrees(np.abs(flight.euler)).max() > 1
    closed, _, x, euler = _co_simulated(hexa, cs_fmu, 2.0)  # the paper law inside, on the climb
    assert np.abs(x - closed.x).max() < 1e-9 and np.degrees(np.abs(euler - closed.euler)).max() < 1e-9
    assert closed.x[-1, 2] > 1.0  # it climbed
