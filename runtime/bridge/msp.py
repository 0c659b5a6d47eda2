"""MSP v1, the MultiWii Serial Protocol that Betaflight configures itself over (the SITL serves UART1 on TCP 5761):
a request is `$M<`, its payload's size, the command, the payload and the XOR of the size, the command and the
payload; the answer comes as `$M>` (or `$M!` for an error) framed the same way."""

from __future__ import annotations

import socket
import struct
import time
from collections.abc import Callable
from dataclasses import dataclass

from quadsym.runtime.errors import SimulationError

SET_MODE_RANGE, STATUS_EX = 35, 150
ARM_BOX, ANGLE_BOX = 0, 1  # Betaflight's permanent box ids (msp_box.c)
# the arming-disable flags in bit order (Betaflight 4.6, runtime_config.h)
ARMING_FLAGS = ("NOGYRO", "FAILSAFE", "RXLOSS", "NOT_DISARMED", "BOXFAILSAFE", "RUNAWAY", "CRASH", "THROTTLE",
                "ANGLE", "BOOTGRACE", "NOPREARM", "LOAD", "CALIB", "CLI", "CMS", "BST", "MSP", "PARALYZE", "GPS",
                "RESCUE_SW", "DSHOT_TELEM", "REBOOT_REQD", "DSHOT_BBANG", "NO_ACC_CAL", "MOTOR_PROTO",
                "FLIP_SWITCH", "ALT_HOLD_SW", "POS_HOLD_SW", "ARM_SWITCH")  # fmt: skip


def checksum(command: int, payload: bytes) -> int:
    """The XOR of the payload's size, the command and the payload."""
    check = len(payload) ^ command
    for byte in payload:
        check ^= byte
    return check


def frame(command: int, payload: bytes = b"") -> bytes:
    """One MSP v1 request."""
    return b"$M<" + bytes([len(payload), command]) + payload + bytes([checksum(command, payload)])


def mode_range(index: int, box: int, aux: int, low_us: int, high_us: int) -> bytes:
    """MSP_SET_MODE_RANGE's payload: box `box` active while AUX`aux + 1` is within [low_us, high_us]
    (steps of 25 µs from 900)."""
    return bytes([index, box, aux, (low_us - 900) // 25, (high_us - 900) // 25])


@dataclass(frozen=True)
class Status:
    armed: bool
    blocking: tuple[str, ...]  # the arming-disable flags set


def status(payload: bytes) -> Status:
    """MSP_STATUS_EX's answer: the mode flags (bit 0: armed) and, after the extra flag bytes, the arming-disable
    flags."""
    modes = struct.unpack_from("<I", payload, 6)[0]
    extra = payload[15]
    count = payload[16 + extra]
    flags = struct.unpack_from("<I", payload, 17 + extra)[0]
    names = tuple(ARMING_FLAGS[i] if i < len(ARMING_FLAGS) else f"bit {i}" for i in range(count) if flags >> i & 1)
    return Status(bool(modes & 1), names)


class Client:
    """Requests over TCP with the answers parsed as they come (non-blocking, so the caller keeps the simulation
    going while it waits)."""

    def __init__(self, port: int = 5761, wait: float = 5.0) -> None:
        deadline = time.monotonic() + wait
        while True:
            try:
                self.sock = socket.create_connection(("127.0.0.1", port), timeout=1.0)
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise SimulationError(f"Betaflight's MSP did not answer on TCP {port} within {wait:g} s") from None
                time.sleep(0.1)
        self.sock.setblocking(False)
        self.buffer = b""
        self.answers: dict[int, bytes] = {}

    def close(self) -> None:
        self.sock.close()

    def send(self, command: int, payload: bytes = b"") -> None:
        self.sock.sendall(frame(command, payload))

    def poll(self) -> None:
        """Read what has come and parse every whole answer in it."""
        try:
            while chunk := self.sock.recv(4096):
                self.buffer += chunk
        except (BlockingIOError, InterruptedError):
            pass
        while (start := self.buffer.find(b"$M")) >= 0 and len(self.buffer) >= start + 6:
            size, command = self.buffer[start + 3], self.buffer[start + 4]
            end = start + 6 + size
            if len(self.buffer) < end:
                return
            kind, payload, check = self.buffer[start + 2], self.buffer[start + 5 : end - 1], self.buffer[end - 1]
            self.buffer = self.buffer[end:]
            if checksum(command, payload) == check:
                self.answers[command] = payload if kind == ord(">") else b"!"

    def request(self, command: int, payload: bytes = b"", timeout: float = 2.0, pump: Callable[[], None] | None = None):  # noqa: ANN201
        """The answer's payload; `pump` runs while waiting (the simulation's packets)."""
        self.answers.pop(command, None)
        self.send(command, payload)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if pump is not None:
                pump()
            self.poll()
            if command in self.answers:
                answer = self.answers.pop(command)
                if answer == b"!":
                    raise SimulationError(f"Betaflight refused MSP command {command}")
                return answer
            time.sleep(0.001)
        raise SimulationError(f"Betaflight did not answer MSP command {command} within {timeout:g} s")
