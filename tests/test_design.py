"""Control design on the derived model: trims of the full model (hover, forward flight, a climb, turns, wind, a
hexarotor, refusals), the linearisation against central differences of the compiled dynamics and the generated
Jacobians, its modes, python-control's StateSpace, the files it writes, and the `trim` and `linearize` commands."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from support import one_line_failure, quat_from_zyx, rotate

from quadsym.runtime.cli import main
from quadsym.runtime.design.linearize import Linearization, linearize
from quadsym.runtime.design.trim import TOLERANCE, Trim, TrimError, trim
from quadsym.runtime.errors import InputError
from quadsym.runtime.vehicle.vehicle import Vehicle

UP = np.array([0.0, 0.0, 1.0])


@pytest.fixture(scope="module")
def paper() -> Vehicle:
    return Vehicle.load()


@pytest.fixture(scope="module")
def hummingbird() -> Vehicle:
    return Vehicle.load("hummingbird")  # rotor and body drag, ground effect, a battery


@pytest.fixture(scope="module")
def hexa() -> Vehicle:
    return Vehicle.load("hexa_x")


def compiled_conditions(vehicle: Vehicle, t: Trim) -> np.ndarray:
    """The trim's conditions from the compiled C (not the CasADi graph the trim solved): v̇ − (0, 0, R) × v,
    ω̇ and every actuator row."""
    f = vehicle.library.call("dynamics", t.x, t.u, t.d, vehicle.p)[0]
    names = vehicle.states.names
    rows = [k for k, n in enumerate(names) if n not in ("x", "y", "z", "qw", "qx", "qy", "qz", "soc")]
    f = f.copy()
    v = t.velocity
    f[vehicle.states.indices(["vx", "vy", "vz"])] -= np.cross([0.0, 0.0, t.turn_rate], v)
    return f[rows]


def attitude_quaternion(vehicle: Vehicle, t: Trim) -> np.ndarray:
    return t.x[vehicle.states.indices(["qw", "qx", "qy", "qz"])]


def check_trim(vehicle: Vehicle, t: Trim) -> None:
    """Converged, by the trim's own count and by the compiled C; the state is the flight asked for."""
    assert t.residual <= TOLERANCE
    assert np.abs(compiled_conditions(vehicle, t)).max() <= 10 * TOLERANCE
    q = attitude_quaternion(vehicle, t)
    np.testing.assert_allclose(q, quat_from_zyx(t.roll, t.pitch, t.yaw), atol=1e-14)
    euler = vehicle.library.call("attitude", t.x)[0]
    np.testing.assert_allclose(euler, [t.roll, t.pitch, math.atan2(math.sin(t.yaw), math.cos(t.yaw))], atol=1e-12)
    expected_v = [t.speed * math.cos(t.yaw), t.speed * math.sin(t.yaw), t.climb]
    np.testing.assert_allclose(t.velocity, expected_v, atol=1e-15)
    # turning with the vehicle: ω = Rᵀ·(0, 0, R)
    conj = q * np.array([1.0, -1.0, -1.0, -1.0])
    np.testing.assert_allclose(t.body_rates, rotate(conj, t.turn_rate * UP), atol=1e-14)
    assert np.all((t.u >= 0) & (t.u <= 1)) and np.all(t.rotor_speeds > 0)


# ---- trims ----------------------------------------------------------------------------------------------------


def test_hover_trim_is_the_vehicles_hover(paper: Vehicle) -> None:
    for altitude in (10.0, 2.5):
        t = trim(paper, altitude=altitude)
        check_trim(paper, t)
        x, u = paper.hover(altitude)
        np.testing.assert_allclose(t.x, x, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(t.u, u, rtol=1e-12)
        assert t.roll == t.pitch == 0.0
    assert [round(w, 2) for w in t.rotor_speeds] == [524.10] * 4  # docs/conventions.md
    assert [round(c, 4) for c in t.commands] == [0.5874] * 4


def test_forward_flight_pitches_into_the_flight(hummingbird: Vehicle) -> None:
    t = trim(hummingbird, speed=5.0)
    check_trim(hummingbird, t)
    assert t.iterations > 0
    assert math.radians(5) < t.pitch < math.radians(30)  # θ > 0: nose down, tilted into the flight along +x
    assert abs(t.roll) < 1e-9
    thrust_axis = rotate(attitude_quaternion(hummingbird, t), UP)
    assert thrust_axis[0] > 0.05  # the thrust leans forward, against the drag
    hover = trim(hummingbird)
    assert np.all(t.u > hover.u)  # drag to overcome: more thrust than hover
    faster = trim(hummingbird, speed=10.0)
    check_trim(hummingbird, faster)
    assert faster.pitch > t.pitch


def test_the_heading_turns_the_flight_and_nothing_else(hummingbird: Vehicle) -> None:
    east = trim(hummingbird, speed=5.0)
    north = trim(hummingbird, speed=5.0, yaw=math.pi / 2)
    check_trim(hummingbird, north)
    np.testing.assert_allclose(north.velocity, [0.0, 5.0, 0.0], atol=1e-14)
    assert north.pitch == pytest.approx(east.pitch, abs=1e-10)
    np.testing.assert_allclose(north.u, east.u, rtol=1e-10)


def test_flying_in_still_air_is_hovering_in_a_headwind(hummingbird: Vehicle) -> None:
    """The air loads see only v − w: 5 m/s east in still air is hovering in a 5 m/s wind blowing west."""
    flying = trim(hummingbird, speed=5.0, climb=1.0)
    held = trim(hummingbird, wind=(-5.0, 0.0, -1.0))
    check_trim(hummingbird, held)
    assert held.pitch == pytest.approx(flying.pitch, abs=1e-10)
    assert held.roll == pytest.approx(flying.roll, abs=1e-10)
    np.testing.assert_allclose(held.u, flying.u, rtol=1e-10)
    np.testing.assert_allclose(held.rotor_speeds, flying.rotor_speeds, rtol=1e-10)


def test_climb_and_descent(hummingbird: Vehicle) -> None:
    hover = trim(hummingbird)
    up, down = trim(hummingbird, climb=2.0), trim(hummingbird, climb=-2.0)
    for t in (up, down):
        check_trim(hummingbird, t)
    assert down.u.mean() < hover.u.mean() < up.u.mean()  # axial inflow (k_z) and body drag


def test_steady_turn_is_coordinated(paper: Vehicle, hummingbird: Vehicle, hexa: Vehicle) -> None:
    """Without air loads the thrust (body z) holds the centre of mass on its circle: it points along a_c + g·z,
    a_c = (0, 0, R) × v_c, v_c the centre of mass's velocity."""
    speed, rate = 5.0, 0.5
    for vehicle in (paper, hexa):
        t = trim(vehicle, speed=speed, turn_rate=rate)
        check_trim(vehicle, t)
        q = attitude_quaternion(vehicle, t)
        centre = rotate(q, np.array([vehicle.parameter(n) for n in ("cx", "cy", "cz")]))
        v_c = t.velocity + np.cross(rate * UP, centre)
        needed = np.cross(rate * UP, v_c) + vehicle.parameter("g") * UP
        axis = rotate(q, UP)
        np.testing.assert_allclose(axis, needed / np.linalg.norm(needed), atol=1e-10)
        assert t.roll < -math.radians(10)  # a left turn (R > 0) banks left: φ < 0, left side down
    t = trim(hummingbird, speed=speed, turn_rate=rate)
    check_trim(hummingbird, t)
    assert t.roll < -math.radians(10) and t.pitch > math.radians(5)
    t = trim(hummingbird, speed=speed, turn_rate=-rate, wind=(1.0, 2.0, 0.0))
    check_trim(hummingbird, t)
    assert t.roll > math.radians(10)


def test_hexarotor_trims_with_minimum_norm_steps(hexa: Vehicle) -> None:
    t = trim(hexa)
    x, u = hexa.hover(10.0)
    np.testing.assert_allclose(t.x, x, rtol=1e-12, atol=1e-12)
    t = trim(hexa, speed=4.0, climb=1.0, turn_rate=-0.3, yaw=0.7)
    check_trim(hexa, t)
    assert len(t.u) == 6 and t.iterations > 0


def test_no_trim_names_the_best_point(hummingbird: Vehicle) -> None:
    with pytest.raises(TrimError) as caught:
        trim(hummingbird, speed=1000.0)
    error = caught.value
    assert error.exit_status == 2 and "residual" in str(error) and "best point reached" in str(error)
    assert error.best.residual > TOLERANCE
    assert f"{error.best.residual:.3g}" in str(error)


def test_a_command_beyond_full_is_refused(paper: Vehicle) -> None:
    heavy = paper.with_parameters(m=3 * paper.parameter("m"))  # hover needs more than full command
    with pytest.raises(TrimError, match=r"outside \[0, 1\]") as caught:
        trim(heavy)
    assert caught.value.best.converged and caught.value.best.u.max() > 1


def test_bad_arguments_are_input_errors(paper: Vehicle) -> None:
    with pytest.raises(InputError, match="wind"):
        trim(paper, wind=(1.0, 2.0))
    with pytest.raises(InputError, match="speed"):
        trim(paper, speed=math.nan)


def test_trim_is_fast(hummingbird: Vehicle, hexa: Vehicle) -> None:
    for vehicle, kwargs in ((hummingbird, {"speed": 5.0, "turn_rate": 0.3}), (hexa, {"speed": 3.0, "turn_rate": 0.3})):
        trim(vehicle, **kwargs)  # the Jacobian function built once per model folder
        times = []
        for _ in range(5):
            start = time.perf_counter()
            trim(vehicle, **kwargs)
            times.append(time.perf_counter() - start)
        assert min(times) < 0.050, times


# ---- the linearisation ----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def turning(hummingbird: Vehicle) -> tuple[Trim, Linearization]:
    """Every term at work: drag, wind, a turn (body rates), the battery."""
    t = trim(hummingbird, speed=5.0, turn_rate=0.4, wind=(1.0, -2.0, 0.5))
    return t, linearize(hummingbird, t)


def central_differences(vehicle: Vehicle, t: Trim, which: int) -> np.ndarray:
    """∂f/∂(x, u or d) of the compiled dynamics by central differences, step 1e-4·max(|value|, 1): large enough
    that round-off in the rows of size 1e5 (the current rows, 1/L) stays below the truncation error."""
    base = [t.x, t.u, t.d]
    columns = []
    for j in range(len(base[which])):
        h = 1e-4 * max(abs(base[which][j]), 1.0)
        plus, minus = [b.copy() for b in base], [b.copy() for b in base]
        plus[which][j] += h
        minus[which][j] -= h
        f_plus = vehicle.library.call("dynamics", *plus, vehicle.p)[0]
        f_minus = vehicle.library.call("dynamics", *minus, vehicle.p)[0]
        columns.append((f_plus - f_minus) / (2 * h))
    return np.array(columns).T


def test_jacobians_match_central_differences(hummingbird: Vehicle, turning: tuple[Trim, Linearization]) -> None:
    t, lin = turning
    for which, matrix in enumerate((lin.A, lin.B, lin.E)):
        numeric = central_differences(hummingbird, t, which)
        size = np.abs(matrix).max(axis=0)
        error = np.abs(numeric - matrix).max(axis=0) / np.where(size > 0, size, 1.0)
        assert error.max() <= 1e-6, (which, error.max())
    assert np.abs(lin.E).max() > 0.1  # the wind acts (rotor and body drag)


def test_jacobians_match_the_generated_ones(hummingbird: Vehicle, turning: tuple[Trim, Linearization]) -> None:
    t, lin = turning
    nx, nu = len(t.x), len(t.u)
    jac_x = hummingbird.library.call("jac_x", t.x, t.u, t.d, hummingbird.p)[0].reshape((nx, nx), order="F")
    jac_u = hummingbird.library.call("jac_u", t.x, t.u, t.d, hummingbird.p)[0].reshape((nx, nu), order="F")
    np.testing.assert_allclose(lin.A, jac_x, rtol=1e-12, atol=1e-12 * np.abs(jac_x).max())
    np.testing.assert_allclose(lin.B, jac_u, rtol=1e-12, atol=1e-12 * np.abs(jac_u).max())
    xdot = hummingbird.library.call("dynamics", t.x, t.u, t.d, hummingbird.p)[0]
    np.testing.assert_allclose(lin.xdot0, xdot, rtol=1e-12, atol=10 * TOLERANCE)  # the trim's rows: round-off


def test_outputs_are_states_and_euler_angles(hummingbird: Vehicle, turning: tuple[Trim, Linearization]) -> None:
    t, lin = turning
    nx = len(t.x)
    assert lin.output_names == (*hummingbird.states.names, "phi", "theta", "psi")
    np.testing.assert_array_equal(lin.C[:nx], np.eye(nx))
    assert not lin.D.any()
    # the Euler rows against central differences of the compiled attitude function
    for row, name in enumerate(("phi", "theta", "psi")):
        numeric = np.zeros(nx)
        for j in range(nx):
            h = 1e-6
            plus, minus = t.x.copy(), t.x.copy()
            plus[j] += h
            minus[j] -= h
            a = hummingbird.library.call("attitude", plus)[0][row]
            b = hummingbird.library.call("attitude", minus)[0][row]
            numeric[j] = (a - b) / (2 * h)
        np.testing.assert_allclose(lin.C[nx + row], numeric, atol=1e-8, err_msg=name)
    chosen = linearize(hummingbird, t, outputs=["theta", "vx"])
    assert chosen.C.shape == (2, nx) and chosen.C[1, hummingbird.states.index("vx")] == 1.0
    with pytest.raises(InputError, match="nosuch"):
        linearize(hummingbird, t, outputs=["nosuch"])


def test_modes_are_the_eigenvalues(turning: tuple[Trim, Linearization]) -> None:
    _, lin = turning
    modes = lin.modes()
    listed = np.array([lam for m in modes for lam in m.eigenvalues])
    exact = np.linalg.eigvals(lin.A)
    assert len(listed) == len(exact)
    floor = 1e-12 * np.abs(lin.A).sum(axis=0).max()
    for lam in exact:  # each one listed (round-off parts shown as 0)
        assert np.min(np.abs(listed - lam)) <= floor + 1e-12 * abs(lam)
    for m in modes:
        assert len(m.states) == 3 and set(m.states) <= set(lin.state_names)
        lam = m.eigenvalue
        if abs(lam) > 0:
            assert m.damping == pytest.approx(-lam.real / abs(lam))
            assert m.frequency == pytest.approx(abs(lam))
    fastest = max(modes, key=lambda m: m.frequency)
    assert fastest.states[0].startswith("i_") and fastest.time_constant < 1e-3  # the windings, L/R
    assert sorted(m.frequency for m in modes) == [m.frequency for m in modes]


def test_printed_eigenvalues_match_numpy(hummingbird: Vehicle, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["linearize", "hummingbird", "--speed", "5", "--turn-rate", "20"]) == 0
    out = capsys.readouterr().out
    lin = linearize(hummingbird, trim(hummingbird, speed=5, turn_rate=math.radians(20)))
    printed = []
    number = r"[-+0-9.e]+"
    for line in out.splitlines():
        m = re.match(rf"^\s+({number})(?: ± ({number})j)?\s+(?:—|{number})\s", line)
        if m and not line.strip().startswith("eigenvalue"):
            re_, im = float(m.group(1)), float(m.group(2) or 0.0)
            printed += [complex(re_, im), complex(re_, -im)] if im else [complex(re_, 0.0)]
    exact = np.linalg.eigvals(lin.A)
    assert len(printed) == len(exact)
    floor = 1e-12 * np.abs(lin.A).sum(axis=0).max()
    for lam in exact:  # printed to 6 significant digits
        assert np.min(np.abs(np.array(printed) - lam)) <= 1e-5 * abs(lam) + floor + 1e-9


def test_statespace_is_the_same_system(turning: tuple[Trim, Linearization]) -> None:
    _, lin = turning
    ss = lin.to_statespace()
    np.testing.assert_array_equal(ss.A, lin.A)
    np.testing.assert_array_equal(ss.B, lin.B)
    np.testing.assert_array_equal(ss.C, lin.C)
    np.testing.assert_array_equal(ss.D, lin.D)
    assert list(ss.state_labels) == list(lin.state_names)
    assert list(ss.input_labels) == list(lin.input_names)
    assert list(ss.output_labels) == list(lin.output_names)
    np.testing.assert_allclose(np.sort_complex(ss.poles()), np.sort_complex(np.linalg.eigvals(lin.A)))
    with_wind = lin.to_statespace(wind=True)
    np.testing.assert_array_equal(with_wind.B, np.hstack([lin.B, lin.E]))
    assert list(with_wind.input_labels)[-3:] == ["wind_x", "wind_y", "wind_z"]


def test_controllability(paper: Vehicle, hummingbird: Vehicle) -> None:
    """At a trim that does not turn, the commands reach every direction but the quaternion's norm."""
    for vehicle, kwargs in ((paper, {}), (hummingbird, {}), (hummingbird, {"speed": 5.0})):
        lin = linearize(vehicle, trim(vehicle, **kwargs))
        n = len(lin.state_names)
        assert lin.controllability_rank() == n - 1
        (direction,) = lin.unreached()
        assert direction[0] == "qw" and set(direction) <= {"qw", "qx", "qy", "qz"}


def test_linearize_is_fast(hummingbird: Vehicle, turning: tuple[Trim, Linearization]) -> None:
    t, _ = turning
    times = []
    for _ in range(5):
        start = time.perf_counter()
        linearize(hummingbird, t)
        times.append(time.perf_counter() - start)
    assert min(times) < 0.020, times


@pytest.mark.parametrize("suffix", [".npz", ".mat", ".json"])
def test_files_read_back(tmp_path: Path, suffix: str, turning: tuple[Trim, Linearization]) -> None:
    _, lin = turning
    path = lin.save(tmp_path / f"lin{suffix}")
    assert path.is_file() and not list(tmp_path.glob(".*.part"))
    back = Linearization.load(path)
    for name, array in lin.arrays().items():
        np.testing.assert_array_equal(getattr(back, name), array, err_msg=name)
    assert back.names() == lin.names() and back.label == lin.label
    # and by each format's own reader
    if suffix == ".npz":
        with np.load(path) as npz:
            np.testing.assert_array_equal(npz["A"], lin.A)
            assert list(npz["state_names"]) == list(lin.state_names)
    elif suffix == ".mat":
        from scipy.io import loadmat

        mat = loadmat(path)
        np.testing.assert_array_equal(mat["E"], lin.E)
        assert [str(s[0]) for s in mat["input_names"].ravel()] == list(lin.input_names)
    else:
        data = json.loads(path.read_text())
        np.testing.assert_array_equal(np.array(data["B"]), lin.B)
        assert data["output_names"] == list(lin.output_names)


def test_unknown_suffix_is_refused(tmp_path: Path, turning: tuple[Trim, Linearization]) -> None:
    with pytest.raises(InputError, match="npz"):
        turning[1].save(tmp_path / "lin.txt")
    assert not list(tmp_path.iterdir())


# ---- the commands -----------------------------------------------------------------------------------------------


def test_cli_trim(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["trim"]) == 0
    out = capsys.readouterr().out
    assert "trim of paper (full model)" in out and "residual:" in out
    assert out.count("0.58740") == 4 and out.count("524.099") == 4
    assert main(["trim", "hummingbird", "--speed", "5", "--turn-rate", "10", "--wind", "1,0,0", "--yaw", "30"]) == 0
    out = capsys.readouterr().out
    assert "pitch" in out and "body rates" in out and "battery" in out
    residual = float(re.search(r"residual: (\S+)", out).group(1))
    assert residual <= TOLERANCE


def test_cli_trim_without_drag_notes_that_speed_does_nothing(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["trim", "--speed", "1000"]) == 0  # the paper frame has no air loads: every speed trims as hover
    assert "no [aerodynamics]" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [
        ["trim", "hummingbird", "--speed", "1000"],  # beyond the thrust: no trim
        ["trim", "--wind", "1,2"],
        ["trim", "--wind", "1,x,3"],
        ["trim", "--altitude", "-1"],
        ["trim", "--speed", "nan"],
        ["trim", "no_such_frame"],
    ],
)
def test_cli_trim_refuses(capsys: pytest.CaptureFixture[str], argv: list[str]) -> None:
    one_line_failure(capsys, argv, [])


def test_cli_linearize_writes_the_file(tmp_path: Path, paper: Vehicle, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sub" / "lin.npz"
    assert main(["linearize", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "controllability rank: 24 of 25" in text and "not reached: qw" in text and str(out) in text
    back = Linearization.load(out)
    np.testing.assert_array_equal(back.A, linearize(paper, trim(paper)).A)


def test_cli_linearize_refuses(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    one_line_failure(capsys, ["linearize", "--out", str(tmp_path / "x.txt")], [tmp_path / "x.txt"])
    blocker = tmp_path / "file"
    blocker.write_text("")
    one_line_failure(capsys, ["linearize", "--out", str(blocker / "lin.npz")], [blocker / "lin.npz"])
    out = tmp_path / "lin.mat"
    one_line_failure(capsys, ["linearize", "hummingbird", "--speed", "1000", "--out", str(out)], [out])
    one_line_failure(capsys, ["linearize", "--wind", "a,b,c", "--out", str(out)], [out])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_cli_linearize_refuses_a_read_only_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        one_line_failure(capsys, ["linearize", "--out", str(folder / "lin.json")], [folder / "lin.json"])
    finally:
        folder.chmod(0o700)


@pytest.mark.parametrize("command", ["trim", "linearize"])
def test_help_imports_no_heavy_library(command: str) -> None:
    code = (
        "import sys\nfrom quadsym.runtime.cli import main\ntry:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
        "heavy = ('sympy', 'scipy', 'casadi', 'control', 'matplotlib')\n"
        "print('HEAVY:' + ' '.join(m for m in heavy if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code, command, "--help"], capture_output=True, text=True, timeout=60)
    assert result.stdout.splitlines()[-1] == "HEAVY:", result.stdout[-300:]
