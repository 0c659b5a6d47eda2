"""ArduPilot's JSON physics backend (SITL `--model JSON`), written from the protocol its README describes
(libraries/SITL/examples/JSON/readme.md in ArduPilot's repository): ArduPilot sends a binary servo packet per
frame over UDP, the physics answers each with one JSON line of the vehicle's state, in lockstep.

Servo packet, little-endian: uint16 magic (18458 for 16 channels, 29569 for 32), uint16 frame_rate (Hz, the step
to take), uint32 frame_count (one more each frame; lower after ArduPilot restarted), uint16 pwm[16 or 32] (µs).
State line: timestamp (s), imu.gyro (rad/s, body FRD), imu.accel_body (specific force, m/s², body FRD), position
and velocity (m, m/s, NED), quaternion (body FRD → NED, scalar first). quadsym's own axes are ENU and FLU
(docs/conventions.md); the conversions are below and in docs/sitl.md."""

from __future__ import annotations

import errno
import math
import socket
import struct
import time
from dataclasses import dataclass

import numpy as np

from quadsym.runtime.bridge.motors import MotorOrder
from quadsym.runtime.bridge.plant import Plant
from quadsym.runtime.errors import InputError, SimulationError
from quadsym.runtime.spec import axes
from quadsym.runtime.vehicle.vehicle import Vehicle

MAGIC_16, MAGIC_32 = 18458, 29569
HEADER = struct.Struct("<HHI")
CHANNELS = {MAGIC_16: 16, MAGIC_32: 32}
PWM_LOW, PWM_HIGH = 1000.0, 2000.0  # µs: ESC command 0 and 1


def _json(value: object) -> str:
    """Compact JSON of nested dicts, lists and floats (the state line: faster than json.dumps, same text)."""
    if isinstance(value, dict):
        return "{" + ",".join(f'"{k}":{_json(v)}' for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ",".join(_json(v) for v in value) + "]"
    number = float(value)  # type: ignore[arg-type]
    if not math.isfinite(number):
        raise SimulationError(f"a state value is not finite ({number})")
    return repr(number)


@dataclass(frozen=True)
class ServoPacket:
    magic: int
    frame_rate: int
    frame_count: int
    pwm: tuple[int, ...]


def servo_packet(frame_rate: int, frame_count: int, pwm: list[int] | tuple[int, ...], channels: int = 16) -> bytes:
    """A packet as ArduPilot sends it (for tests and for a controller playing the autopilot)."""
    magic = MAGIC_16 if channels == 16 else MAGIC_32
    values = list(pwm) + [0] * (channels - len(pwm))
    return HEADER.pack(magic, frame_rate, frame_count) + struct.pack(f"<{channels}H", *values)


def parse_servo(data: bytes) -> ServoPacket | None:
    """The packet, or None for anything else: a wrong magic number, or a size that does not fit the magic's."""
    if len(data) < HEADER.size:
        return None
    magic, rate, count = HEADER.unpack_from(data)
    channels = CHANNELS.get(magic)
    if channels is None or len(data) != HEADER.size + 2 * channels:
        return None
    return ServoPacket(magic, rate, count, struct.unpack_from(f"<{channels}H", data, HEADER.size))


class JsonPhysics(Plant):
    """The protocol's state machine without the socket: handle(packet bytes) → the reply line, or None."""

    def __init__(self, vehicle: Vehicle, order: MotorOrder, x0: np.ndarray | None = None, sample: float = 0.01) -> None:
        self.order = order
        self.frames = self.repeated = self.ignored = self.resets = self.lost = 0
        super().__init__(vehicle, x0, sample)

    def reset(self) -> None:
        """A new flight from x0 (ArduPilot restarted: its frame count went down)."""
        super().reset()
        self.last_count: int | None = None
        self.last_reply: bytes | None = None

    def commands(self, pwm: tuple[int, ...]) -> np.ndarray:
        """Each rotor's ESC command from its motor's PWM: 1000–2000 µs → 0–1, clipped (0 µs: no output → 0)."""
        u = np.zeros(len(self.order.rotors))
        for motor, rotor in enumerate(self.order.rotors):
            u[rotor] = min(max((pwm[motor] - PWM_LOW) / (PWM_HIGH - PWM_LOW), 0.0), 1.0)
        return u

    def state(self) -> dict[str, object]:
        x, ix = self.x.tolist(), self.ix
        q = self.x[ix["q"]]
        body = self.specific_force()
        out: dict[str, object] = {
            "timestamp": self.t,
            "imu": {"gyro": axes.body(self.x[ix["w"]]).tolist(), "accel_body": axes.body(body).tolist()},
            "position": axes.world(self.x[ix["p"]]).tolist(),
            "velocity": axes.world(self.x[ix["v"]]).tolist(),
            "quaternion": axes.attitude(q).tolist(),
        }
        if self.omega:
            speeds = [x[i] for i in self.omega]
            out["motor"] = {"rpm": [speeds[r] * 30 / math.pi for r in self.order.rotors[:12]]}
        return out

    def handle(self, data: bytes) -> bytes | None:
        packet = parse_servo(data)
        if packet is None or packet.frame_rate == 0:
            self.ignored += 1
            return None
        if self.last_count is not None:
            if packet.frame_count == self.last_count and self.last_reply is not None:
                self.repeated += 1  # the same frame again (ArduPilot resends when it had no answer): same answer
                return self.last_reply
            if packet.frame_count < self.last_count:
                self.resets += 1
                self.reset()
            elif packet.frame_count > self.last_count + 1:
                self.lost += packet.frame_count - self.last_count - 1
        self.last_count = packet.frame_count
        self.u[:] = self.commands(packet.pwm)
        self.recording.add(self.t, self.x, self.u)  # the state at the frame's start and the command held over it
        self.step(1.0 / packet.frame_rate, self.substeps(packet.frame_rate), f"frame {self.last_count}")
        self.frames += 1
        self.last_reply = ("\n" + _json(self.state()) + "\n").encode()
        return self.last_reply


@dataclass
class Served:
    reason: str  # why serving stopped: "t_final", "silent", "no autopilot", "interrupted"
    wall: float  # s, from the first packet to the last
    frames: int


class Server:
    """The UDP side: bound at construction (a port in use is an InputError), then serve() until told to stop."""

    def __init__(self, physics: JsonPhysics, host: str = "127.0.0.1", port: int = 9002) -> None:
        self.physics = physics
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind((host, port))
        except OSError as exc:
            self.sock.close()
            why = "is in use by another program" if exc.errno == errno.EADDRINUSE else f"cannot be bound ({exc})"
            raise InputError(f"argument --port {port}", "--port", f"UDP {host}:{port} {why}") from None
        self.port = int(self.sock.getsockname()[1])

    def close(self) -> None:
        self.sock.close()

    def serve(self, t_final: float | None = None, wait: float = 60.0, silence: float = 5.0) -> Served:
        """Answer packets until the physics reaches t_final, or ArduPilot has been silent for `silence` seconds
        after its first packet, or sent nothing for `wait` seconds at the start."""
        physics, sock = self.physics, self.sock
        start = last = None
        reason = "interrupted"
        try:
            while t_final is None or physics.t < t_final - 1e-12:
                sock.settimeout(wait if last is None else silence)
                try:
                    data, address = sock.recvfrom(4096)
                except TimeoutError:
                    reason = "no autopilot" if last is None else "silent"
                    break
                reply = physics.handle(data)
                if reply is not None:
                    sock.sendto(reply, address)
                    last = time.perf_counter()
                    start = start or last
            else:
                reason = "t_final"
        except KeyboardInterrupt:
            reason = "interrupted"
        wall = (last - start) if start is not None and last is not None else 0.0
        return Served(reason, wall, physics.frames)
