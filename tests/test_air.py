"""Air, ground and battery, checked against independent computations: the drag equilibrium in a steady wind, the
terminal velocity of a free fall, the ground-effect factor at the hover, a battery at constant current, the
Dryden spectra, a released payload against the altitude loop's own prediction; MuJoCo computing the same loads
from its own velocities; and with every effect off, the flights of before."""

from __future__ import annotations

import dataclasses
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
from scipy import signal
from scipy.optimize import brentq
from support import one_line_failure, write_frame

from quadsym.runtime.cli import main
from quadsym.runtime.flight.mujoco import MujocoPlant
from quadsym.runtime.flight.plan import gains as plan_gains
from quadsym.runtime.flight.simulate import replay, simulate
from quadsym.runtime.flight.wind import dryden, dryden_scales, dryden_spectrum, gust, wind_series
from quadsym.runtime.spec.frame import FRAMES
from quadsym.runtime.spec.scenario import Gust, load_scenario
from quadsym.runtime.vehicle.vehicle import Vehicle
from quadsym.runtime.verify import max_difference

HUMMINGBIRD = FRAMES / "hummingbird.toml"
RAW = tomllib.loads(HUMMINGBIRD.read_text(encoding="utf-8"))
G = RAW["environment"]["g"]


def _without(*sections: str) -> str:
    """The hummingbird frame's text without some of its optional sections."""
    text = HUMMINGBIRD.read_text(encoding="utf-8")
    for section in sections:
        text = re.sub(rf"^\[{section}\].*?(?=^\[|\Z)", "", text, flags=re.M | re.S)
    return text


@pytest.fixture(scope="module")
def hummingbird() -> Vehicle:
    return Vehicle.load(HUMMINGBIRD)


@pytest.fixture(scope="module")
def plain(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The hummingbird in still, groundless air on an ideal supply."""
    text = _without("aerodynamics", "ground_effect", "battery").replace('name = "hummingbird"', 'name = "plain"')
    return write_frame(tmp_path_factory.mktemp("frames"), "plain", text)


def _hover_scenario(folder: Path, name: str, extra: str = "", commands: str = "") -> Path:
    """Hover at 5 m from the start, yaw 0, gains placed from the vehicle; more [[command]]s and tables."""
    text = f"""name = "{name}"
duration = 60.0
sample = 0.01
[initial]
on_ground = false
position = [0.0, 0.0, 5.0]
[[command]]
t = 0.0
altitude = 5.0
{commands}
[limits]
altitude_max = 50.0
roll_max = 45.0
pitch_max = 45.0
yaw_rate_max = 90.0
[integration]
controller_rate = 1000.0
substeps = 5
[controller]
gains = "auto"
{extra}
"""
    return write_frame(folder, name, text)


# ---- with every effect off, nothing changes ---------------------------------------------------------------------


@pytest.mark.slow
def test_effects_off_fly_the_flight_of_before(plain: Path, tmp_path: Path) -> None:
    """The air model with zero drag and a vanishing ground effect, in a wind, flies as the frame without them."""
    text = _without("battery").replace('name = "hummingbird"', 'name = "air"')
    air = Vehicle.load(write_frame(tmp_path, "air", text))
    zeroed = air.with_parameters(k_d=0.0, k_z=0.0, cd_x=0.0, cd_y=0.0, cd_z=0.0, r_prop=1e-12)
    windy = _hover_scenario(tmp_path, "windy", "[wind]\nmean = [4.0, -2.0, 1.0]", "[[command]]\nt = 2.0\nroll = 10.0")
    scenario = load_scenario(windy)
    before = simulate(Vehicle.load(plain), scenario, t_final=5.0)
    after = simulate(zeroed, scenario, t_final=5.0)
    assert np.abs(after.x - before.x).max() <= 1e-12 * np.abs(before.x).max()
    assert np.abs(np.degrees(after.angles[-1, 0])) > 5.0  # it did roll


# ---- independent checks -----------------------------------------------------------------------------------------


def _hand_force(
    v: Vehicle, theta: float, omega: np.ndarray, velocity: np.ndarray, wind: np.ndarray, z: float
) -> np.ndarray:
    """World force on the hummingbird pitched by θ (no roll, no yaw, not turning) at height z, by hand: thrust
    k_F·Ω²·G(z) along body z less Ω·D·v at each hub, the body's drag −c_d⊙|v|v, the weight."""
    rotation = np.array([[np.cos(theta), 0, np.sin(theta)], [0, 1, 0], [-np.sin(theta), 0, np.cos(theta)]])
    air = rotation.T @ (velocity - wind)  # the same at every hub and the centre when not turning
    drag = np.diag([RAW["aerodynamics"]["k_d"]] * 2 + [RAW["aerodynamics"]["k_z"]])
    r_p = RAW["propeller"]["radius"]
    ground = 1 / (1 - (r_p / (4 * z)) ** 2)
    body = np.zeros(3)
    for w in omega:
        body += RAW["propeller"]["k_F"] * w**2 * ground * np.array([0, 0, 1.0]) - w * drag @ air
    body += -np.array(RAW["aerodynamics"]["c_d"]) * np.linalg.norm(air) * air
    return rotation @ body - np.array([0, 0, v.parameter("m") * G])


def test_a_pitched_vehicle_in_a_headwind_settles_where_drag_balances(hummingbird: Vehicle, tmp_path: Path) -> None:
    """Pitched 8° nose down into a 4 m/s headwind: the ground speed it settles at is the one where thrust, drag
    and weight balance by the formulas written out by hand (solved here for the speed alone)."""
    path = _hover_scenario(tmp_path, "headwind", "[wind]\nmean = [-4.0, 0.0, 0.0]", "[[command]]\nt = 0.0\npitch = 8.0")
    flight = simulate(hummingbird, load_scenario(path), t_final=40.0)
    vx, vy, vz, z = (flight[name][-1] for name in ("vx", "vy", "vz", "z"))
    assert abs(vx - flight["vx"][-101]) < 1e-7  # settled (the battery's sag lets it sink at 0.1 mm/s)
    theta, omega, wind = flight["theta"][-1], flight.family("omega")[-1], np.array([-4.0, 0.0, 0.0])

    def force(speed: float) -> np.ndarray:
        return _hand_force(hummingbird, theta, omega, np.array([speed, vy, vz]), wind, z)

    speed = brentq(lambda s: force(s)[0], -10.0, 10.0, xtol=1e-14)
    assert vx == pytest.approx(speed, rel=1e-7)
    assert abs(force(vx)[2]) < 1e-5 * hummingbird.parameter("m") * G  # and holding its altitude
    assert np.degrees(theta) > 5.0 and abs(speed) > 0.5 and speed > wind[0]  # tilted, blown back less than the wind


def test_free_fall_with_body_drag_reaches_its_terminal_velocity(hummingbird: Vehicle) -> None:
    """Rotors stopped, level, from rest at 2 km: v_z → −√(m·g/c_z)."""
    x0 = hummingbird.at_rest()
    x0[hummingbird.states.index("z")] = 2000.0
    n = hummingbird.n_rotors
    flight = replay(hummingbird, np.zeros((1, n)), np.array([0.0]), 40.0, 1e-3, 5, 0.1, x0=x0)
    terminal = np.sqrt(hummingbird.parameter("m") * G / RAW["aerodynamics"]["c_d"][2])
    assert flight["vz"][-1] == pytest.approx(-terminal, rel=1e-9)
    t = flight.t
    assert np.allclose(flight["vz"], -terminal * np.tanh(G * t / terminal), rtol=1e-6, atol=1e-9)  # v(t) too


def test_the_hover_in_ground_effect_needs_the_cheeseman_bennett_share(hummingbird: Vehicle) -> None:
    """At hub height z, level and at rest, the rotor speed that holds the weight has Ω² = m·g/(4·k_F) times
    1 − (r_p/(4·z))², z no lower than r_p/2; the hover trim, on the ground, is its floor 3/4."""
    m, k_f, r_p = hummingbird.parameter("m"), RAW["propeller"]["k_F"], RAW["propeller"]["radius"]
    free = m * G / (4 * k_f)

    def vertical(z: float, omega: float) -> float:
        x, u = hummingbird.hover()
        x[hummingbird.states.index("z")] = z
        x[hummingbird.states.family("omega")] = omega
        (xdot,) = hummingbird.library.call("dynamics", x, u, np.zeros(3), hummingbird.p)
        return float(xdot[hummingbird.states.index("vz")])

    for z in (0.02, 0.05, 0.08, 0.2, 1.0):
        omega = brentq(lambda w, z=z: vertical(z, w), 100.0, 1000.0, xtol=1e-12)
        share = 1 - (r_p / (4 * max(z, r_p / 2))) ** 2
        assert omega**2 == pytest.approx(free * share, rel=1e-10), z
    x, _ = hummingbird.hover()
    assert x[hummingbird.states.family("omega")] ** 2 == pytest.approx(np.full(4, free * 0.75), rel=1e-12)


def test_a_battery_at_constant_current(hummingbird: Vehicle) -> None:
    """Motors off, 20 A of auxiliary load: the charge falls linearly, the voltage drops r0·I at once and r1·I
    more over the RC time r1·c1, on the open-circuit voltage of the falling charge."""
    current = 20.0
    vehicle = hummingbird.with_parameters(aux_current=current)
    flight = replay(vehicle, np.zeros((1, 4)), np.array([0.0]), 60.0, 1e-3, 5, 0.1, ground=True, x0=vehicle.at_rest())
    b = RAW["battery"]
    t = flight.t
    soc = b["soc0"] - current * t / (3600 * b["capacity_ah"])
    steps = 60.0 / 1e-3 * 5
    assert np.allclose(flight["soc"], soc, rtol=0, atol=steps * 2.0**-52)  # exact but for each step's round-off
    charge, volts = np.array(b["ocv"]).T
    v1 = b["r1"] * current * (1 - np.exp(-t / (b["r1"] * b["c1"])))
    terminal = b["cells"] * np.interp(soc, charge, volts) - b["r0"] * current - v1
    assert np.allclose(flight["V_batt"], terminal, rtol=0, atol=1e-9)
    assert np.allclose(flight["I_batt"], current, rtol=1e-14)
    assert flight["V_batt"][0] == pytest.approx(b["cells"] * volts[-1] - b["r0"] * current, rel=1e-14)


def test_dryden_turbulence_has_the_handbooks_spectra() -> None:
    """Welch's estimate of each component's spectrum against MIL-HDBK-1797's Φ(ω), within its statistical
    spread (the relative standard deviation of a Welch average of K segments over M bins is 1/√(K·M)); the
    variance against σ² within the spread of a correlated record."""
    scales = dryden_scales(wind_6m=15.0, altitude=30.0, airspeed=8.0)
    dt, n, segment = 0.02, 2**20, 2**12
    wind = dryden(scales, dt, n, seed=3)
    segments = 2 * n // segment - 1  # 50 % overlap
    for k in range(3):
        f, estimate = signal.welch(wind[:, k], fs=1 / dt, nperseg=segment)
        expected = dryden_spectrum(scales, 2 * np.pi * f)[k] * 2 * np.pi  # per rad/s → per Hz
        for band in ((1, 5), (5, 40), (40, 400)):
            ratio = float(np.mean(estimate[band[0] : band[1]] / expected[band[0] : band[1]]))
            spread = 1 / np.sqrt(segments * (band[1] - band[0]) / 2)  # overlapping segments count half
            assert abs(ratio - 1) < 5 * spread, (k, band, ratio)
        record = scales.length[k] / scales.airspeed  # the integral time scale
        assert wind[:, k].std() == pytest.approx(scales.sigma[k], rel=5 * np.sqrt(record / (n * dt)))
    assert np.array_equal(dryden(scales, dt, 5000, 3), dryden(scales, dt, 5000, 3))
    assert not np.array_equal(dryden(scales, dt, 5000, 3), dryden(scales, dt, 5000, 4))


@pytest.mark.parametrize("dt", [1e-3, 0.02])
def test_dryden_one_normal_a_sample_is_the_exactly_sampled_filter(dt: float) -> None:
    """Each component is drawn as an ARMA process of one innovation: its spectrum |B(z)|²/|A(z)|² against that
    of the filter's exact sampling, C·(zI − A)⁻¹·Q·(zI − A)⁻ᴴ·Cᵀ (Van Loan's A and Q), over the whole band, to the
    round-off of a double pole 1e-4 from z = 1 in A's coefficients (measured 7.8e-8 at 1 ms)."""
    from quadsym.runtime.flight import wind

    scales = dryden_scales(wind_6m=15.0, altitude=30.0, airspeed=8.0)
    for k, arma in enumerate(wind._design(scales, dt)):
        a, b, c = wind._filters(scales)[k]
        transition, covariance = wind._discrete(a, b, dt)
        assert arma.order == len(a)
        for omega in np.logspace(-3, np.log10(0.99 * np.pi / dt), 40):
            z = np.exp(1j * omega * dt)
            h = c @ np.linalg.inv(z * np.eye(len(a)) - transition)
            exact = (h @ covariance @ h.conj().T).real.item()
            drawn = abs(np.polyval(arma.b[::-1], 1 / z)) ** 2 / abs(np.polyval(arma.a[::-1], 1 / z)) ** 2
            assert drawn == pytest.approx(exact, rel=1e-6), (k, omega)


def test_dryden_starts_stationary() -> None:
    """Over 20,000 seeds the first two samples of each component have the stationary variance and lag-1
    covariance of the exactly sampled filter (within 5 % : five standard errors of a variance from 20,000)."""
    from quadsym.runtime.flight import wind

    scales, dt = dryden_scales(wind_6m=15.0, altitude=30.0, airspeed=8.0), 1e-3
    first = np.array([dryden(scales, dt, 2, seed) for seed in range(20000)])  # seeds × samples × components
    for k, (a, b, c) in enumerate(wind._filters(scales)):
        gamma = wind.autocovariance(*wind._discrete(a, b, dt), c, 2)
        assert first[:, 0, k].var() == pytest.approx(gamma[0], rel=0.05)
        assert first[:, 1, k].var() == pytest.approx(gamma[0], rel=0.05)
        assert np.mean(first[:, 0, k] * first[:, 1, k]) == pytest.approx(gamma[1], rel=0.05)


def test_a_gust_is_one_minus_cosine() -> None:
    g = Gust(start=1.0, duration=2.0, peak=(0.0, 3.0, -1.0))
    t = np.array([0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5])
    assert np.allclose(gust(g, t)[:, 1], [0, 0, 1.5, 3.0, 1.5, 0, 0], atol=1e-15)
    assert np.allclose(gust(g, t)[:, 2], -gust(g, t)[:, 1] / 3)


def test_the_gust_scenario_wind_is_the_mean_the_gust_and_the_seeded_turbulence() -> None:
    scenario = load_scenario("gust")
    calm = dataclasses.replace(scenario, turbulence=None)
    wind, still = wind_series(scenario, 1e-3, 20000), wind_series(calm, 1e-3, 20000)
    t = np.arange(20000) * 1e-3
    assert np.allclose(still, np.array(scenario.wind) + gust(scenario.gusts[0], t), atol=1e-15)
    assert np.array_equal(wind, wind_series(scenario, 1e-3, 20000))  # the same seed, the same wind
    assert 1.0 < (wind - still).std(axis=0).max() < 5.0  # moderate turbulence, a few m/s


def test_a_released_payload_climbs_as_the_altitude_loop_predicts(plain: Path, tmp_path: Path) -> None:
    """Hovering at 5 m, 0.1 kg let go at 2 s. The controller, not told, keeps commanding m₀·g + PID, its thrust
    reaching the rotors after the ESC's lag and the rotor's own (τ = τ_esc + I_rot/(k_t·k_e/R + 2·k_m·Ω + η)):
    with e = z_cmd − z and E = ∫e, (m₁·s³·(τ·s + 1) + k_d·s² + k_p·s + k_i)·e = −Δm·g·(τ·s + 1), an impulse."""
    text = plain.read_text().replace('name = "plain"', 'name = "parcel"')
    text += '\n[[payload]]\nname = "parcel"\nposition = [0.0, 0.0, 0.0]\nmass = 0.1\n'
    vehicle = Vehicle.load(write_frame(tmp_path, "parcel", text))
    path = _hover_scenario(tmp_path, "drop", '[[event]]\nt = 2.0\ndrop = "parcel"')
    flight = simulate(vehicle, load_scenario(path), t_final=8.0, sample=0.001)
    p = vehicle.parameter
    m1, dm = p("m") - 0.1, 0.1
    scenario = load_scenario(path)
    controller = vehicle.controller(scenario.control)
    gains = dict(zip(controller.group("k").names, plan_gains(vehicle, scenario, controller), strict=True))
    omega = vehicle.hover(5.0)[0][vehicle.states.family("omega")][0]
    tau = p("tau_esc") + p("I_rot") / (p("k_t") * p("k_e") / p("R") + 2 * p("k_m") * omega + p("eta"))
    den = np.polyadd(np.polymul([m1, 0, 0, 0], [tau, 1]), [gains["kd_h"], gains["kp_h"], gains["ki_h"]])
    after = flight.t >= 2.0
    t = flight.t[after] - 2.0
    _, e = signal.impulse(signal.lti(np.polymul([-dm * G], [tau, 1]), den), T=t)
    climb, predicted = flight["z"][after] - 5.0, -e
    assert flight["z"][flight.t < 2.0] == pytest.approx(5.0, abs=1e-9)  # hovering before
    assert climb.max() == pytest.approx(predicted.max(), rel=0.01)
    assert t[climb.argmax()] == pytest.approx(t[predicted.argmax()], rel=0.03)
    assert np.abs(climb - predicted).max() < 0.015 * predicted.max()
    assert 0.1 < climb.max() < 0.5  # a climb of some 25 cm, inside the integral's band


# ---- MuJoCo computes the same loads from its own velocities ------------------------------------------------------


@pytest.mark.slow
def test_mujoco_agrees_in_wind_with_every_effect_on(hummingbird: Vehicle) -> None:
    """2 s open loop from the hover trim (in ground effect at the origin) into gusting wind: drag on rotors and
    body, the ground effect as it climbs, the battery sagging: ≤ 1e-9° and ≤ 1e-9 m."""
    _, hover = hummingbird.hover()
    inputs = hover + np.array([[0.1, 0.11, 0.1, 0.09], [0.12, 0.1, 0.08, 0.1], [0.1, 0.1, 0.1, 0.1]])
    times, winds = np.array([0.0, 0.5, 1.0]), np.array([[3.0, -1.0, 0.5], [4.0, 2.0, -0.5], [5.0, 0.0, 0.0]])
    analytical = replay(hummingbird, inputs, times, 2.0, 1e-3, 2, 1e-3, winds=winds)  # 2 substeps: stable, both
    plant = MujocoPlant(hummingbird, 1e-3, 2)
    engine = replay(hummingbird, inputs, times, 2.0, 1e-3, 2, 1e-3, plant=plant, winds=winds)
    assert max(max_difference(analytical, engine).values()) <= 1e-9
    assert np.abs(analytical.x[:, :3] - engine.x[:, :3]).max() <= 1e-9
    assert np.abs(analytical.x - engine.x).max() <= 1e-9 * np.abs(analytical.x).max()  # battery states too
    assert np.linalg.norm(analytical.x[-1, :3]) > 0.5 and np.degrees(np.abs(analytical.angles[-1])).max() > 5.0


@pytest.mark.slow
def test_mujoco_agrees_over_the_gust_scenario(hummingbird: Vehicle) -> None:
    # to 12 s: the take-off, the gust (7-9 s), the roll and pitch steps; 2 substeps (stable; both engines take them)
    scenario = dataclasses.replace(load_scenario("gust"), substeps=2)
    analytical = simulate(hummingbird, scenario, t_final=12.0, sample=scenario.period)
    engine = simulate(
        hummingbird, scenario, t_final=12.0, sample=scenario.period, plant=MujocoPlant(hummingbird, 1e-3, 2)
    )
    assert max(max_difference(analytical, engine).values()) <= 1e-6


# ---- files ------------------------------------------------------------------------------------------------------


def test_the_gust_scenario_flies_its_own_frame_and_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "gust.csv"
    assert main(["simulate", "--scenario", "gust", "--t-final", "2", "--out", str(out)]) == 0
    said = capsys.readouterr().out
    assert "frame hummingbird" in said and "below its cutoff" in said  # the take-off current sags it
    header = out.read_text().splitlines()[0].split(",")
    for column in ("soc", "v1", "V_batt", "I_batt", "wind_x", "wind_y", "wind_z"):
        assert column in header


def test_an_inputs_file_with_wind_columns_blows_the_vehicle(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    inputs = tmp_path / "u.csv"
    vehicle = Vehicle.load(HUMMINGBIRD)
    u = vehicle.hover()[1]
    climb = ",".join(map(str, u + 0.05))
    inputs.write_text(f"t,u_1,u_2,u_3,u_4,wind_x,wind_y,wind_z\n0,{climb},3,0,0\n")
    out = tmp_path / "r.csv"
    argv = ["simulate", "--frame", "hummingbird", "--inputs", str(inputs), "--t-final", "1", "--out", str(out)]
    assert main(argv) == 0
    rows = np.genfromtxt(out, delimiter=",", names=True)
    assert rows["wind_x"][-1] == 3.0 and rows["vx"][-1] > 0.1  # pushed downwind


def test_an_event_for_a_payload_the_frame_lacks_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _hover_scenario(tmp_path, "drop", '[[event]]\nt = 2.0\ndrop = "parcel"')
    out = tmp_path / "r.csv"
    err = one_line_failure(
        capsys, ["simulate", "--frame", "hummingbird", "--scenario", str(path), "--out", str(out)], [out]
    )
    assert "key 'event[1].drop'" in err and "has no payload or part 'parcel'" in err
