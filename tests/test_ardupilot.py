"""ArduPilot's JSON physics backend, tested as ArduPilot would use it (no ArduPilot binary here): servo packets
built by the test, the protocol's frame rules, the conversions to NED/FRD, and a closed loop over the socket with
a PD controller in the test playing the autopilot."""

from __future__ import annotations

import json
import math
import socket
import struct
import threading
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from quadsym.runtime.bridge.ardupilot import (
    MAGIC_16,
    MAGIC_32,
    JsonPhysics,
    Server,
    parse_servo,
    servo_packet,
)
from quadsym.runtime.bridge.motors import motor_order
from quadsym.runtime.cli import main
from quadsym.runtime.spec.axes import attitude
from quadsym.runtime.spec.frame import load_frame
from quadsym.runtime.vehicle.vehicle import Vehicle

RATE = 400  # Hz: ArduCopter's loop rate


@pytest.fixture(scope="module")
def x450() -> Vehicle:
    return Vehicle.load("quad_x450")


def _physics(vehicle: Vehicle, x0: np.ndarray | None = None) -> JsonPhysics:
    return JsonPhysics(vehicle, motor_order(vehicle.frame), x0)


def _reply(raw: bytes | None) -> dict:
    assert raw is not None and raw.startswith(b"\n") and raw.endswith(b"\n")  # a line, preceded by a newline
    return json.loads(raw)


def test_packets_of_16_and_32_channels_and_bad_ones() -> None:
    p16 = servo_packet(RATE, 7, [1100, 1200, 1300, 1400])
    p32 = servo_packet(RATE, 8, list(range(1000, 1032)), channels=32)
    assert len(p16) == 8 + 2 * 16 and len(p32) == 8 + 2 * 32
    a, b = parse_servo(p16), parse_servo(p32)
    assert a is not None and (a.magic, a.frame_rate, a.frame_count, a.pwm[:5]) == (
        MAGIC_16,
        RATE,
        7,
        (1100, 1200, 1300, 1400, 0),
    )
    assert b is not None and b.magic == MAGIC_32 and len(b.pwm) == 32 and b.pwm[31] == 1031
    assert parse_servo(struct.pack("<HHI", 12345, RATE, 1) + bytes(32)) is None  # wrong magic
    assert parse_servo(p16[:-2]) is None and parse_servo(p32[:40]) is None  # a size that is not the magic's
    assert parse_servo(b"") is None


def test_time_advances_by_frame(x450: Vehicle) -> None:
    physics = _physics(x450)
    stamps = [_reply(physics.handle(servo_packet(RATE, k, [1000] * 4)))["timestamp"] for k in range(1, 6)]
    np.testing.assert_allclose(stamps, np.arange(1, 6) / RATE, rtol=1e-12)
    faster = _reply(physics.handle(servo_packet(1000, 6, [1000] * 4)))["timestamp"]  # the frame rate changes
    assert faster == pytest.approx(5 / RATE + 1 / 1000, rel=1e-12)


def test_a_repeated_frame_is_answered_identically(x450: Vehicle) -> None:
    physics = _physics(x450)
    for k in range(1, 4):
        first = physics.handle(servo_packet(RATE, k, [1500] * 4))
    again = physics.handle(servo_packet(RATE, 3, [1900] * 4))  # the same frame count, whatever it carries
    assert again == first and physics.repeated == 1
    after = _reply(physics.handle(servo_packet(RATE, 4, [1500] * 4)))
    assert after["timestamp"] == pytest.approx(4 / RATE)  # the repeat did not step the physics


def test_a_lower_frame_count_resets(x450: Vehicle) -> None:
    physics = _physics(x450)
    for k in range(1, 201):
        state = _reply(physics.handle(servo_packet(RATE, k, [1900] * 4)))  # full throttle: off the ground
    assert state["position"][2] < -0.05 and state["timestamp"] == pytest.approx(200 / RATE)
    restarted = _reply(physics.handle(servo_packet(RATE, 1, [1000] * 4)))
    assert restarted["timestamp"] == pytest.approx(1 / RATE) and physics.resets == 1
    assert restarted["position"] == pytest.approx([0, 0, 0], abs=1e-9)
    assert physics.recording.t == [0.0]  # a new flight, from its first frame


def test_a_bad_magic_is_ignored(x450: Vehicle) -> None:
    physics = _physics(x450)
    bad = struct.pack("<HHI", MAGIC_16 + 1, RATE, 1) + struct.pack("<16H", *([1500] * 16))
    assert physics.handle(bad) is None and physics.ignored == 1
    assert physics.handle(servo_packet(0, 1, [1500] * 4)) is None  # a frame rate of 0 is no step to take
    assert _reply(physics.handle(servo_packet(RATE, 1, [1000] * 4)))["timestamp"] == pytest.approx(1 / RATE)


def test_at_rest_on_the_ground_the_imu_feels_gravity_up(x450: Vehicle) -> None:
    physics = _physics(x450)
    for k in range(1, 11):
        state = _reply(physics.handle(servo_packet(RATE, k, [1000] * 4)))
    g = x450.parameter("g")
    np.testing.assert_allclose(state["imu"]["accel_body"], [0, 0, -g], atol=1e-9)
    assert state["position"] == pytest.approx([0, 0, 0], abs=1e-12)


def test_hover_gives_specific_force_minus_g_frd(x450: Vehicle) -> None:
    """A vehicle whose hover command is exactly 1577 µs, hovering 1 m up: the reply says (0, 0, −g) FRD."""
    pwm = 1577
    mass = brentq(lambda m: x450.with_parameters(m=m).hover(1.0)[1][0] - (pwm - 1000) / 1000, 1.0, 1.8, xtol=1e-14)
    vehicle = x450.with_parameters(m=mass)
    x, u = vehicle.hover(1.0)
    assert np.allclose(u, (pwm - 1000) / 1000, atol=1e-12)
    physics = JsonPhysics(vehicle, motor_order(x450.frame), x)
    for k in range(1, 41):
        state = _reply(physics.handle(servo_packet(RATE, k, [pwm] * 4)))
    g = vehicle.parameter("g")
    np.testing.assert_allclose(state["imu"]["accel_body"], [0, 0, -g], atol=1e-6)
    np.testing.assert_allclose(state["imu"]["gyro"], [0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(state["position"], [0, 0, -1], atol=1e-6)  # 1 m up is down −1
    np.testing.assert_allclose(state["velocity"], [0, 0, 0], atol=1e-6)
    # quadsym's ψ = 0 faces east: in NED a yaw of +90°, level
    np.testing.assert_allclose(state["quaternion"], [math.sqrt(0.5), 0, 0, math.sqrt(0.5)], atol=1e-9)
    assert len(state["motor"]["rpm"]) == 4


def _matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def test_the_attitude_conversion_is_the_change_of_axes() -> None:
    """R_NED←FRD = T · R_ENU←FLU · B with T swapping x, y and negating z and B negating y and z."""
    t = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1.0]])
    b = np.diag([1.0, -1.0, -1.0])
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        np.testing.assert_allclose(_matrix(attitude(q)), t @ _matrix(q) @ b, atol=1e-12)


def test_each_motor_drives_its_rotor() -> None:
    """The paper's frame is ArduPilot's quad H: motor 1 front-right, 2 back-left, 3 front-left, 4 back-right."""
    order = motor_order(load_frame("paper"))
    assert order.layout == "quad H" and order.rotors == (2, 0, 1, 3)
    physics = JsonPhysics(Vehicle.load("paper"), order)
    u = physics.commands((1100, 1200, 1300, 1400, 2000, 2000))
    np.testing.assert_allclose(u, [0.2, 0.3, 0.1, 0.4])  # rotor 1 (back-left) gets motor 2's 1200 µs
    np.testing.assert_allclose(physics.commands((0, 900, 2100, 1500)), [0, 1, 0, 0.5])  # clipped to [0, 1]


class Autopilot:
    """The test's stand-in for ArduCopter: a PD loop on the JSON state (NED, FRD) to ESC PWM in ArduPilot's quad X
    order (1 front-right ccw, 2 back-left ccw, 3 front-left cw, 4 back-right cw)."""

    ROLL = np.array([-1, 1, 1, -1])  # right side down wants the left motors up
    PITCH = np.array([1, -1, 1, -1])  # nose up wants the front motors up
    YAW = np.array([1, 1, -1, -1])  # nose right wants the ccw propellers faster

    def __init__(self, hover: float, altitude: float) -> None:
        self.hover, self.altitude = hover, altitude

    def pwm(self, state: dict) -> list[int]:
        w, x, y, z = state["quaternion"]
        roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
        pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
        p, q, r = state["imu"]["gyro"]
        height, climb = -state["position"][2], -state["velocity"][2]
        collective = self.hover + 0.05 * (self.altitude - height) - 0.06 * climb
        u = (
            collective
            + self.ROLL * (-0.1 * roll - 0.02 * p)
            + self.PITCH * (-0.1 * pitch - 0.02 * q)
            + self.YAW * (-0.05 * r)
        )
        return [round(1000 + 1000 * float(np.clip(v, 0, 1))) for v in u]


def test_a_closed_loop_over_the_socket_holds_hover(x450: Vehicle) -> None:
    """Take off from the ground to 1 m, then hold it within ±0.2 m for 5 s of simulated time, all over UDP."""
    physics = _physics(x450)
    server = Server(physics, "127.0.0.1", 0)
    served: list = []
    thread = threading.Thread(target=lambda: served.append(server.serve(8.0, wait=10, silence=5)), daemon=True)
    thread.start()
    autopilot = Autopilot(float(x450.hover(1.0)[1][0]), 1.0)
    client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    client.settimeout(5)
    heights, times = [], []
    state = {"quaternion": [1, 0, 0, 0], "imu": {"gyro": [0, 0, 0]}, "position": [0, 0, 0], "velocity": [0, 0, 0]}
    try:
        for k in range(1, 8 * RATE + 1):
            client.sendto(servo_packet(RATE, k, autopilot.pwm(state)), ("127.0.0.1", server.port))
            state = json.loads(client.recvfrom(65536)[0])
            heights.append(-state["position"][2])
            times.append(state["timestamp"])
    finally:
        client.close()
        thread.join(10)
        server.close()
    assert served and served[0].reason == "t_final" and served[0].frames == 8 * RATE
    t, h = np.array(times), np.array(heights)
    held = h[t >= 3.0]
    assert len(held) >= 5 * RATE and np.abs(held - 1.0).max() <= 0.2, (held.min(), held.max())
    flight = physics.flight({"frame": "quad_x450", "scenario": "ardupilot", "method": "rk4"})
    assert (
        flight.t[0] == 0 and flight.t[-1] == pytest.approx(7.99) and flight["z"][-1] == pytest.approx(h[-1], abs=0.02)
    )


def test_the_cli_writes_the_flight_so_far_when_ardupilot_falls_silent(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    out = tmp_path / "sitl.csv"
    codes: list[int] = []
    argv = ["sitl", "ardupilot", "--port", str(port), "--silence", "0.5", "--wait", "20", "--out", str(out)]
    thread = threading.Thread(target=lambda: codes.append(main(argv)), daemon=True)
    thread.start()
    client = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    client.settimeout(0.1)
    sent = 0
    for _ in range(300):  # until the command has loaded the vehicle and bound the port
        client.sendto(servo_packet(RATE, 1, [1000] * 4), ("127.0.0.1", port))
        try:
            client.recvfrom(65536)
            sent = 1
            break
        except (TimeoutError, ConnectionRefusedError):
            continue
    assert sent, "the command never answered"
    client.settimeout(5)
    for k in range(sent + 1, 51):
        client.sendto(servo_packet(RATE, k, [1000] * 4), ("127.0.0.1", port))
        client.recvfrom(65536)
    client.close()
    thread.join(30)
    assert codes == [2]
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "stopped answering" in err, err
    rows = out.read_text().splitlines()
    assert len(rows) >= 2 and rows[0].startswith("t,x,y,z") and out.with_suffix(".json").is_file()


def test_the_cli_refuses_a_port_in_use_and_an_unknown_autopilot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    taken = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    taken.bind(("127.0.0.1", 0))
    try:
        out = tmp_path / "r.csv"
        assert main(["sitl", "ardupilot", "--port", str(taken.getsockname()[1]), "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "in use" in err and not out.exists(), err
    finally:
        taken.close()
    assert main(["sitl", "px4"]) == 2
    assert "unknown" in capsys.readouterr().err
