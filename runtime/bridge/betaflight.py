"""Betaflight's SITL flies quadsym's compiled model, written from the SITL target's sources in Betaflight 4.6.0
(src/platform/SIMULATOR/target/SITL/target.h for the packets, sitl.c for what it does with them):

- the vehicle's state, one packet per 1 ms frame, to UDP 9003: `<d3d3d4d3d3dd`, timestamp, gyro (rad/s, body
  FRD), accelerometer (the specific force's negative in body FLU: Betaflight negates every axis), the attitude
  quaternion (body FRD → world NED, scalar first), velocity and position (NED; unused without GPS) and pressure (Pa);
- the radio to UDP 9004: `<d16H`, a timestamp and 16 channels in µs, Betaflight's default order AETR then AUX1…;
- the motors back from Betaflight on UDP 9002: `<4f`, each in [0, 1], in the order front-right, rear-left,
  front-left, rear-right (ArduPilot's quad X numbering, props-in: the first two turn counter-clockwise seen from
  above);
- MSP on TCP 5761 for its configuration: the arming switch on AUX1 and angle mode on AUX2.

Betaflight's clock runs on its own wall time; the timestamp is sent constant so that it never rescales it
(sitl.c rescales from each pair of packets, which jitters), and quadsym steps in real time (docs/sitl.md)."""

from __future__ import annotations

import contextlib
import errno
import math
import signal
import socket
import struct
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from quadsym.runtime.bridge import msp
from quadsym.runtime.bridge.motors import MotorOrder
from quadsym.runtime.bridge.plant import Plant
from quadsym.runtime.errors import InputError, SimulationError
from quadsym.runtime.flight.results import Flight
from quadsym.runtime.spec import axes
from quadsym.runtime.spec.sticks import StickScenario
from quadsym.runtime.vehicle.vehicle import Vehicle

STATE = struct.Struct("<d3d3d4d3d3dd")
RC = struct.Struct("<d16H")
MOTORS = struct.Struct("<4f")
STATE_PORT, RC_PORT, MOTOR_PORT, MSP_PORT = 9003, 9004, 9002, 5761
FRAME = 1e-3  # s of physics per state packet
RC_EVERY = 5  # frames between radio packets (200 Hz)
LOW, HIGH, CENTRE = 1000, 1900, 1500  # µs: a switch low and high, a stick centred
IDLE = 0.055  # Betaflight's motor output when armed at zero throttle (motor_idle 5.5 %)
MIN_CHECK = 1050  # µs: the throttle stick below this is zero throttle
ARM_WAIT = 20.0  # s of wall time for Betaflight's arming checks to pass (4.3–4.6 s here)
ARM_ATTEMPTS = 3  # starts of the SITL before giving up: a start that stalls is started again
MSP_WAIT = 5.0  # s for each MSP answer while configuring
SEA_LEVEL = 101325.0  # Pa


def pressure(altitude: float) -> float:
    """The standard atmosphere's static pressure (Pa) at an altitude (m) above sea level."""
    return SEA_LEVEL * (1.0 - 2.25577e-5 * altitude) ** 5.25588


def state_packet(plant: Plant) -> bytes:
    """The fdm packet of the plant's state (ENU/FLU converted to Betaflight's NED/FRD by axes' matrices; the hot
    path of a real-time loop, so plain floats where numpy's small-array calls cost more than the arithmetic)."""
    x, ix = plant.x, plant.ix
    return STATE.pack(
        0.0,  # constant: Betaflight's clock stays on its wall time
        *(axes.BODY @ x[ix["w"]]).tolist(),
        *(-plant.specific_force()).tolist(),
        *axes.attitude(x[ix["q"]]).tolist(),
        *(axes.WORLD @ x[ix["v"]]).tolist(),
        *(axes.WORLD @ x[ix["p"]]).tolist(),
        pressure(float(x[ix["p"][2]])),
    )  # fmt: skip


def rc_packet(roll: float, pitch: float, throttle: float, yaw: float, arm: bool, angle: bool) -> bytes:
    """The radio: sticks in [−1, 1] (throttle in [0, 1]) as 1000–2000 µs, AUX1 the arming switch, AUX2 angle mode."""

    def us(v: float) -> int:
        return int(round(min(max(CENTRE + 500 * v, 1000), 2000)))

    throttle_us = int(round(1000 + 1000 * min(max(throttle, 0.0), 1.0)))
    channels = [us(roll), us(pitch), throttle_us, us(yaw), HIGH if arm else LOW, HIGH if angle else LOW]
    return RC.pack(0.0, *channels, *[LOW] * (16 - len(channels)))


def parse_motors(data: bytes) -> tuple[float, ...] | None:
    """The four motor outputs in [0, 1], or None for a packet of another size."""
    if len(data) != MOTORS.size:
        return None
    return tuple(min(max(v, 0.0), 1.0) if math.isfinite(v) else 0.0 for v in MOTORS.unpack(data))


def hover_stick(vehicle: Vehicle, altitude: float) -> float:
    """The throttle stick (0–1) at which Betaflight's motors give the vehicle's hover command at an altitude (its
    ground effect included): Betaflight's output is IDLE + (1 − IDLE)·(stick µs − MIN_CHECK)/(2000 − MIN_CHECK)."""
    u = float(np.mean(vehicle.hover(altitude)[1]))
    return (MIN_CHECK + (2000 - MIN_CHECK) * (u - IDLE) / (1 - IDLE) - 1000) / 1000


class PilotLoop:
    """The pilot's throttle for the stick rows that give an altitude: PID on the altitude towards a reference that
    moves to the row's altitude at the climb rate; on the ground with a reference of 0, throttle zero."""

    def __init__(self, scenario: StickScenario, hover: float) -> None:
        self.scenario, self.hover = scenario, hover
        self.reference: float | None = None
        self.integral = 0.0

    def sticks(self, t: float, dt: float, z: float, vz: float) -> tuple[float, float, float, float]:
        """(roll, pitch, throttle, yaw) sticks at t."""
        stick, pilot = self.scenario.at(t), self.scenario.pilot
        if stick.altitude is None:
            self.reference = None
            return stick.roll, stick.pitch, float(stick.throttle or 0.0), stick.yaw
        if self.reference is None:
            self.reference = z
        step = pilot.climb_rate * dt
        self.reference += min(max(stick.altitude - self.reference, -step), step)
        if stick.altitude == 0 and self.reference <= 0 and z < 0.05:
            self.integral = 0.0
            return stick.roll, stick.pitch, 0.0, stick.yaw  # landed
        error = self.reference - z
        self.integral = min(max(self.integral + error * dt, -2.0), 2.0)
        thr = self.hover + pilot.altitude_gain * error - pilot.velocity_gain * vz + pilot.integral_gain * self.integral
        return stick.roll, stick.pitch, min(max(thr, 0.0), 1.0), stick.yaw


class NotArmed(Exception):
    """Betaflight's arming checks did not pass in time."""


@dataclass
class Session:
    """What one flight did, for the command's summary."""

    armed_after: float = math.nan  # s of wall time from the start until Betaflight armed
    frames: int = 0
    motor_packets: int = 0
    late: int = 0  # frames that could not keep real time
    wall: float = 0.0


class BetaflightPhysics(Plant):
    """The plant, its motors set from Betaflight's packets through the motor order."""

    def __init__(self, vehicle: Vehicle, order: MotorOrder, sample: float = 0.01) -> None:
        self.order = order
        super().__init__(vehicle, sample=sample)

    def set_motors(self, outputs: tuple[float, ...]) -> None:
        for k, rotor in enumerate(self.order.rotors):
            self.u[rotor] = outputs[k]


@contextlib.contextmanager
def running(binary: Path) -> Iterator[Path]:
    """Betaflight's SITL started in a folder of its own (it writes eeprom.bin there), stopped on the way out."""
    with tempfile.TemporaryDirectory(prefix="quadsym-betaflight-") as tmp:
        log = open(Path(tmp) / "sitl.log", "w")  # noqa: SIM115 - closed below
        proc = subprocess.Popen([str(binary)], cwd=tmp, stdout=log, stderr=subprocess.STDOUT)
        try:
            time.sleep(0.3)
            if proc.poll() is not None:
                tail = (Path(tmp) / "sitl.log").read_text(errors="replace")[-200:]
                raise SimulationError(f"Betaflight's SITL exited at once ({proc.returncode}): {' '.join(tail.split())}")
            yield Path(tmp)
        finally:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(3)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            log.close()


def _motor_socket() -> socket.socket:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind(("127.0.0.1", MOTOR_PORT))
    except OSError as exc:
        sock.close()
        why = "is in use by another program (another SITL?)" if exc.errno == errno.EADDRINUSE else f"({exc})"
        raise InputError(f"UDP 127.0.0.1:{MOTOR_PORT}", "", f"Betaflight's motor port {why}") from None
    sock.settimeout(0.005)
    return sock


class Link:
    """The UDP and MSP side of one flight."""

    def __init__(self) -> None:
        self.motors = _motor_socket()
        self.out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.msp: msp.Client | None = None
        self.last: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)
        self.received = 0

    def close(self) -> None:
        for s in (self.motors, self.out):
            s.close()
        if self.msp is not None:
            self.msp.close()

    def exchange(self, state: bytes, radio: bytes | None) -> tuple[float, ...]:
        """Send the state (and the radio), then take Betaflight's answer (at most 5 ms): the newest motors."""
        self.out.sendto(state, ("127.0.0.1", STATE_PORT))
        if radio is not None:
            self.out.sendto(radio, ("127.0.0.1", RC_PORT))
        with contextlib.suppress(TimeoutError):
            self._take(self.motors.recv(64))
            self.motors.setblocking(False)
            try:
                while True:
                    self._take(self.motors.recv(64))
            except BlockingIOError:
                pass
            finally:
                self.motors.settimeout(0.005)
        return self.last

    def _take(self, data: bytes) -> None:
        motors = parse_motors(data)
        if motors is not None:
            self.last, self.received = motors, self.received + 1


def fly(
    vehicle: Vehicle,
    order: MotorOrder,
    scenario: StickScenario,
    binary: Path,
    sample: float = 0.01,
    say: Callable[[str], None] = print,
) -> tuple[Flight, Session]:
    """Start Betaflight's SITL, configure it over MSP, arm it and fly the stick scenario in real time."""
    physics = BetaflightPhysics(vehicle, order, sample)
    highest = max((s.altitude or 0.0 for s in scenario.sticks), default=0.0)
    pilot = PilotLoop(scenario, hover_stick(vehicle, highest))  # the throttle's feed-forward where it hovers
    angle = scenario.pilot.mode == "angle"
    session = Session()
    for attempt in range(1, ARM_ATTEMPTS + 1):
        link = Link()
        try:
            with running(binary):
                start = time.perf_counter()
                try:
                    _configure(physics, link, angle)
                    _arm(physics, link, angle, session, start, say)
                except (NotArmed, SimulationError) as exc:  # a start that stalls (seen under a loaded CPU)
                    if attempt == ARM_ATTEMPTS:
                        raise SimulationError(str(exc)) from None
                    say(f"{exc}; starting Betaflight again")
                    continue
                _flight(physics, link, pilot, scenario, angle, session)
                session.wall = time.perf_counter() - start
                break
        finally:
            link.close()
    session.motor_packets = link.received
    meta = {"frame": vehicle.frame.name, "scenario": scenario.name, "method": "rk4", "autopilot": "betaflight"}
    return physics.flight(meta), session


def _configure(physics: Plant, link: Link, angle: bool) -> None:
    """Over MSP: the arming switch on AUX1 and angle mode on AUX2, the vehicle's state sent while it answers."""
    link.msp = msp.Client(MSP_PORT)

    def pump() -> None:
        link.exchange(state_packet(physics), None)

    link.msp.request(msp.SET_MODE_RANGE, msp.mode_range(0, msp.ARM_BOX, 0, 1700, 2100), MSP_WAIT, pump)
    if angle:
        link.msp.request(msp.SET_MODE_RANGE, msp.mode_range(1, msp.ANGLE_BOX, 1, 1700, 2100), MSP_WAIT, pump)


def _paced(start: float, frames: int) -> bool:
    """Wait until `frames` frames of real time have passed since start; False when already late by a frame."""
    lag = start + frames * FRAME - time.perf_counter()
    if lag > 0:
        time.sleep(lag)
    return lag > -FRAME


def _arm(physics: Plant, link: Link, angle: bool, session: Session, start: float, say: Callable[[str], None]) -> None:
    """The vehicle on the ground, the radio at zero throttle and the switch low until Betaflight's arming checks
    pass (its boot grace, gyro calibration, radio), then the switch high until it reports armed."""
    frames, switch, status = 0, False, msp.Status(False, ("unknown",))
    assert link.msp is not None
    while not status.armed:
        frames += 1
        radio = rc_packet(0, 0, 0, 0, switch, angle) if frames % RC_EVERY == 0 else None
        link.exchange(state_packet(physics), radio)
        if frames % 50 == 0:
            link.msp.send(msp.STATUS_EX)
        link.msp.poll()
        if msp.STATUS_EX in link.msp.answers:
            status = msp.status(link.msp.answers.pop(msp.STATUS_EX))
            switch = switch or not status.blocking
        if time.perf_counter() - start > ARM_WAIT:
            why = ", ".join(status.blocking) or "no arming flag set"
            raise NotArmed(f"Betaflight did not arm within {ARM_WAIT:g} s ({why}; {link.received} motor packets)")
        _paced(start, frames)
    session.armed_after = frames * FRAME
    say(f"Betaflight armed after {session.armed_after:.1f} s (boot grace and gyro calibration)")


def _flight(
    physics: Plant, link: Link, pilot: PilotLoop, scenario: StickScenario, angle: bool, session: Session
) -> None:
    """The scenario, frame by frame in real time; at its end the switch goes low (disarmed)."""
    ix = physics.ix
    start, frames = time.perf_counter(), 0
    n = int(round(scenario.duration / FRAME))
    sticks = (0.0, 0.0, 0.0, 0.0)
    while frames < n:
        t = frames * FRAME
        if frames % RC_EVERY == 0:
            sticks = pilot.sticks(t, RC_EVERY * FRAME, float(physics.x[ix["p"][2]]), float(physics.x[ix["v"][2]]))
        radio = rc_packet(*sticks, True, angle) if frames % RC_EVERY == 0 else None
        physics.set_motors(link.exchange(state_packet(physics), radio))
        physics.recording.add(t, physics.x, physics.u)
        physics.step(FRAME, physics.substeps(1 / FRAME), f"frame {frames}")
        frames += 1
        session.late += not _paced(start, frames)
    session.frames = frames
    for _ in range(20):  # the switch low: Betaflight disarms
        link.exchange(state_packet(physics), rc_packet(0, 0, 0, 0, False, angle))
