"""The Betaflight SITL bridge: its packets and axes against hand-made values, MSP framing, the stick scenario's
checks, and (slow) Betaflight 4.6.0's own SITL arming, taking off, hovering, rolling and landing the hummingbird."""

from __future__ import annotations

import math
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from quadsym.runtime.bridge import betaflight as bf
from quadsym.runtime.bridge import msp
from quadsym.runtime.bridge.motors import motor_order
from quadsym.runtime.errors import BuildError, InputError
from quadsym.runtime.spec import axes
from quadsym.runtime.spec.frame import load_frame
from quadsym.runtime.spec.sticks import load_sticks, parse_sticks
from quadsym.runtime.vehicle.vehicle import Vehicle


@pytest.fixture(scope="module")
def humming() -> tuple[Vehicle, object]:
    frame = load_frame("hummingbird")
    return Vehicle.load(frame), motor_order(frame)


def test_the_state_packet_in_betaflights_axes(humming: tuple) -> None:
    """At rest, level and heading north (yaw 90° in ENU): the accelerometer field is (0, 0, −g) (Betaflight
    negates it into its FLU +g), the attitude is NED's identity, body rates FLU (p, q, r) go as FRD (p, −q, −r),
    ENU position (1, 2, 3) as NED (2, 1, −3), and the pressure falls ρ₀·g₀ = 12.0 Pa per metre at sea level."""
    vehicle, order = humming
    plant = bf.BetaflightPhysics(vehicle, order)
    s = vehicle.states
    half = math.radians(45.0)
    plant.x[s.indices(["qw", "qx", "qy", "qz"])] = [math.cos(half), 0.0, 0.0, math.sin(half)]
    plant.x[s.indices(["wx", "wy", "wz"])] = [0.1, 0.2, 0.3]
    plant.x[s.indices(["x", "y", "z"])] = [1.0, 2.0, 3.0]
    fields = bf.STATE.unpack(bf.state_packet(plant))
    g = vehicle.parameter("g")
    assert fields[0] == 0.0
    assert fields[1:4] == pytest.approx((0.1, -0.2, -0.3))
    assert fields[4:7] == pytest.approx((0.0, 0.0, -g), abs=1e-12)
    assert fields[7:11] == pytest.approx((1.0, 0.0, 0.0, 0.0), abs=1e-12)
    assert fields[14:17] == pytest.approx((2.0, 1.0, -3.0))
    assert bf.pressure(0.0) - bf.pressure(1.0) == pytest.approx(1.225 * 9.80665, rel=2e-3)
    assert fields[17] == pytest.approx(bf.pressure(3.0))


def test_a_roll_to_the_right_reads_as_betaflights_positive_roll(humming: tuple) -> None:
    """Heading north, right side down by 20° (positive roll in FLU and in FRD alike): the FRD → NED quaternion is a
    rotation of +20° about x alone, and the accelerometer field is −(specific force in FLU) = −g·(0, sin 20°,
    cos 20°): the specific force leans towards the raised left side."""
    vehicle, order = humming
    plant = bf.BetaflightPhysics(vehicle, order)
    s, a, half = vehicle.states, math.radians(20.0), math.radians(45.0)
    yaw = np.array([math.cos(half), 0.0, 0.0, math.sin(half)])
    roll = np.array([math.cos(a / 2), math.sin(a / 2), 0.0, 0.0])
    plant.x[s.indices(["qw", "qx", "qy", "qz"])] = axes.product(yaw, roll)  # Z-Y-X: yaw, then roll
    fields = bf.STATE.unpack(bf.state_packet(plant))
    assert fields[7:11] == pytest.approx((math.cos(a / 2), math.sin(a / 2), 0.0, 0.0), abs=1e-12)
    g = vehicle.parameter("g")
    assert fields[4:7] == pytest.approx((0.0, -g * math.sin(a), -g * math.cos(a)), abs=1e-9)


def test_the_radio_and_the_motors(humming: tuple) -> None:
    """AETR and AUX1 (arm), AUX2 (angle): roll 0.2 → 1600 µs, throttle 0.5 → 1500, switches 1000/1900; a motor
    packet of the wrong size is ignored, NaN is 0, values are clipped to [0, 1] and reach the matched rotors."""
    channels = struct.unpack("<d16H", bf.rc_packet(0.2, -1.0, 0.5, 0.0, True, False))[1:]
    assert channels[:6] == (1600, 1000, 1500, 1500, 1900, 1000) and set(channels[6:]) == {1000}
    assert bf.parse_motors(b"\0" * 12) is None
    assert bf.parse_motors(struct.pack("<4f", float("nan"), 1.5, -0.5, 0.25)) == (0.0, 1.0, 0.0, 0.25)
    vehicle, order = humming
    plant = bf.BetaflightPhysics(vehicle, order)
    plant.set_motors((0.1, 0.2, 0.3, 0.4))
    for k, rotor in enumerate(order.rotors):  # packet k is ArduPilot's quad X motor k + 1
        assert plant.u[rotor] == pytest.approx(0.1 * (k + 1))


def test_the_hover_stick_gives_the_trim_command(humming: tuple) -> None:
    """Betaflight's output idle + (1 − idle)·(µs − 1050)/950 at the hover stick is the model's hover command at
    that altitude (on the ground its ground effect lowers it by a fifth)."""
    vehicle, _ = humming
    for altitude in (0.0, 1.5):
        stick_us = 1000 + 1000 * bf.hover_stick(vehicle, altitude)
        output = bf.IDLE + (1 - bf.IDLE) * (stick_us - bf.MIN_CHECK) / (2000 - bf.MIN_CHECK)
        assert output == pytest.approx(float(np.mean(vehicle.hover(altitude)[1])), rel=1e-12)


def test_msp_framing() -> None:
    """MSP v1: `$M<`, size, command, payload, XOR of all three; the mode range in 25 µs steps from 900."""
    assert msp.frame(150) == b"$M<\x00\x96\x96"
    payload = msp.mode_range(0, msp.ARM_BOX, 0, 1700, 2100)
    assert payload == bytes([0, 0, 0, 32, 48])
    assert msp.frame(35, payload) == b"$M<\x05\x23" + payload + bytes([5 ^ 35 ^ 32 ^ 48])
    # MSP_STATUS_EX: armed bit, no extra flag bytes, 29 flags with RXLOSS (bit 2) and CALIB (bit 12) set
    answer = struct.pack("<HHHIBHH", 125, 0, 0, 1, 0, 0, 0) + bytes([0, 29]) + struct.pack("<I", 1 << 2 | 1 << 12)
    status = msp.status(answer)
    assert status.armed and status.blocking == ("RXLOSS", "CALIB")


def test_the_pilot_loop_by_hand(humming: tuple) -> None:
    """One radio period of the altitude loop: the reference moves climb_rate·dt from the ground, and the throttle
    is hover + k_z·(ref − z) − k_v·v_z + k_i·∫(ref − z)."""
    vehicle, _ = humming
    scenario = load_sticks("betaflight_hover")
    pilot = bf.PilotLoop(scenario, 0.4)
    p, dt = scenario.pilot, 0.005
    roll, pitch, throttle, yaw = pilot.sticks(0.0, dt, 0.0, 0.1)
    ref = p.climb_rate * dt
    assert (roll, pitch, yaw) == (0.0, 0.0, 0.0)
    assert throttle == pytest.approx(0.4 + p.altitude_gain * ref - p.velocity_gain * 0.1 + p.integral_gain * ref * dt)
    assert pilot.sticks(13.5, dt, 1.5, 0.0)[0] == 0.2  # the roll step


@pytest.mark.parametrize(
    ("edit", "key"),
    [
        (lambda d: d["stick"][1].pop("altitude"), "stick[2]"),
        (lambda d: d["stick"][2].update(t=1.0), "stick[3].t"),
        (lambda d: d["stick"][0].update(t=2.0), "stick[1].t"),
        (lambda d: d["stick"][1].update(roll=1.5), "stick[2].roll"),
        (lambda d: d["pilot"].update(mode="horizon"), "pilot.mode"),
        (lambda d: d.update(speed=2), "speed"),
        (lambda d: d.update(stick=[]), "stick"),
    ],
)
def test_a_bad_stick_scenario_names_the_key(edit, key: str) -> None:  # noqa: ANN001
    import tomllib

    path = Path(load_sticks().source)
    data = tomllib.loads(path.read_text())
    edit(data)
    with pytest.raises(InputError) as info:
        parse_sticks(data, "bad.toml")
    assert info.value.key == key and "bad.toml" in str(info.value)


def test_a_frame_betaflight_cannot_mix_is_one_line_exit_2(tmp_path: Path) -> None:
    args = ["sitl", "betaflight", "--frame", "hexa_x", "--out", str(tmp_path / "r.csv")]
    run = subprocess.run([sys.executable, "-m", "quadsym.runtime.cli", *args], capture_output=True, text=True)
    assert run.returncode == 2 and "quad X" in run.stderr and len(run.stderr.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


@pytest.mark.slow
def test_betaflight_arms_takes_off_hovers_rolls_and_lands(humming: tuple, tmp_path: Path) -> None:
    """Betaflight 4.6.0's SITL (built from PyPI's betaflight package) flies the hummingbird through the bundled
    stick scenario in real time (about 25 s):
    - armed over MSP within 20 s (4.3–4.6 s quiet, 11 s with the CPU loaded);
    - the 10 s hover (3–13 s) within ±0.5 m of 1.5 m (measured ±0.03 m);
    - the hover's motor voltage the model's hover trim there within 1 % (measured 0.05 %), its command within 5 %
      (measured −2.8 %: the trim's battery is in its steady state, its polarization 0.40 V, 13 s into the flight it
      is 0.08 V, so the same motor voltage needs a smaller command);
    - the roll step banks right (measured 4.7°) and levels again; it lands, its motors near idle."""
    from quadsym.runtime.bridge import firmware

    try:
        binary = firmware.binary(say=lambda _: None)
    except BuildError as exc:
        pytest.skip(f"no Betaflight SITL build: {exc}")
    vehicle, order = humming
    flight, session = bf.fly(vehicle, order, load_sticks("betaflight_hover"), binary, say=lambda _: None)
    t, s = flight.t, vehicle.states
    z = flight.x[:, s.index("z")]
    roll = np.degrees(flight.euler[:, 0])
    print(f"armed after {session.armed_after:.1f} s, {session.late} late frames of {session.frames}")
    assert session.armed_after < bf.ARM_WAIT and session.motor_packets > 0.9 * session.frames
    hover = (t >= 3) & (t <= 13)
    assert np.abs(z[hover] - 1.5).max() < 0.5, np.abs(z[hover] - 1.5).max()
    x_trim, u_trim = vehicle.hover(1.5)
    trim = float(np.mean(u_trim))
    print(f"hover output {flight.u[hover].mean():.4f} against the trim's {trim:.4f}")
    voltage = flight.x[hover][:, s.index("U_1")].mean()
    assert abs(voltage / x_trim[s.index("U_1")] - 1) < 0.01, (voltage, x_trim[s.index("U_1")])
    assert abs(flight.u[hover].mean() / trim - 1) < 0.05, (flight.u[hover].mean(), trim)
    step = (t >= 13) & (t <= 14)
    assert roll[step].max() > 2.0 and np.abs(roll[hover]).max() < 0.5
    assert np.abs(roll[(t >= 15.5) & (t <= 16)]).max() < 1.0
    # landed: on the ground at zero throttle, the motors at their idle or a little above it (its PID still trims on
    # the ground: 0.057 quiet, 0.108 with the CPU loaded), far below the hover's 0.44
    assert z[-1] < 0.01 and np.all(flight.u[-1] >= bf.IDLE - 1e-6) and np.all(flight.u[-1] < 0.5 * trim)
