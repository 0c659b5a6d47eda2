"""The px4 law against PX4's equations worked by hand for one period: the rate PID (P, D on the measured rate's
low-passed derivative, the integral's step, its reduction for large errors, its bound and its freeze towards a
saturated axis), the attitude P with the yaw weighted down and the yaw torque's low-pass, the vertical velocity
PID and the hover thrust; the rotor thrusts from the normalised torque as PX4's allocator scales it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quadsym.runtime import Vehicle, load_scenario
from quadsym.runtime.control.px4 import DEFAULTS
from quadsym.runtime.flight.plan import gains
from quadsym.runtime.spec.scenario import with_law
from quadsym.runtime.vehicle.functions import load_functions

DT = 1e-3
G = 9.80665


class Loop:
    """One period of the px4 law's compiled controller on the paper frame at hover, by named states."""

    def __init__(self) -> None:
        self.vehicle = Vehicle.load()
        self.controller = self.vehicle.controller("px4")
        self.k = gains(self.vehicle, with_law(load_scenario("position_step"), "px4"), self.controller)
        self.kn = dict(zip(self.controller.group("k").names, self.k, strict=True))
        self.model = load_functions(self.vehicle.library.folder, self.vehicle.manifest)
        self.hover, _ = self.vehicle.hover()
        self.xnames = self.vehicle.states.names
        self.cnames = self.controller.group("xc").names
        self.rnames = self.controller.group("ref").names

    def step(self, x: dict[str, float], xc: dict[str, float], ref: dict[str, float] | None = None):
        state = self.hover.copy()
        for n, v in x.items():
            state[self.xnames.index(n)] = v
        c = np.zeros(len(self.cnames))
        for n, v in xc.items():
            c[self.cnames.index(n)] = v
        r = np.zeros(len(self.rnames))
        for n, v in (ref or {}).items():
            r[self.rnames.index(n)] = v
        u, c_next = self.controller.library.call("controller", state, c, r, self.vehicle.p, self.k, DT)
        return u, dict(zip(self.cnames, c_next, strict=True))

    @property
    def thrust_max(self) -> float:
        return self.kn["thrust_max"]

    def per_thrust(self) -> np.ndarray:
        """The wrench [F_z, M_x, M_y, M_z] per rotor thrust: the mixer per Ω² over k_F."""
        p = dict(zip(self.vehicle.group("p").names, self.vehicle.p, strict=True))
        a = np.array(self.model["mixer"](self.vehicle.p)[0])
        return a / p["k_F"]

    def roll_scale(self) -> float:
        """N·m per normalised roll torque: the roll column of the inverse mixer, its RMS share ½ per rotor."""
        column = np.linalg.inv(self.per_thrust())[:, 1]
        return self.thrust_max / math.sqrt(column @ column / (np.count_nonzero(np.abs(column) > 1e-9) / 2))

    def thrusts(self, collective: float, m_x: float = 0.0) -> np.ndarray:
        return np.linalg.inv(self.per_thrust()) @ np.array([collective, m_x, 0.0, 0.0])

    def commands(self, thrusts: np.ndarray) -> np.ndarray:
        return np.array(self.model["thrust_to_command"](thrusts, self.vehicle.p)).ravel()

    @property
    def hover_thrust(self) -> float:
        return self.kn["MPC_THR_HOVER"]


@pytest.fixture(scope="module")
def loop() -> Loop:
    return Loop()


def alpha(cutoff: float) -> float:
    return DT / (DT + 1 / (2 * math.pi * cutoff))


def test_hover_thrust_is_the_trims(loop: Loop) -> None:
    p = dict(zip(loop.vehicle.group("p").names, loop.vehicle.p, strict=True))
    assert loop.hover_thrust == pytest.approx(p["m"] * p["g"] / (4 * loop.thrust_max), rel=1e-12)
    u, _ = loop.step({}, {})
    expected = loop.commands(loop.thrusts(loop.hover_thrust * 4 * loop.thrust_max))
    np.testing.assert_allclose(u, expected, rtol=1e-10)
    np.testing.assert_allclose(u, loop.vehicle.hover()[1], rtol=1e-6)  # the model's own trim


def test_rate_pid_by_hand(loop: Loop) -> None:
    w, change, integral = 0.5, 0.01, 0.05
    u, xc = loop.step({"wx": w}, {"rate_prev_x": w - change, "rate_int_x": integral})
    rate_dot = alpha(DEFAULTS["IMU_DGYRO_CUTOFF"]) * change / DT
    error = 0.0 - w  # level, at the reference: the attitude loop asks for no rate
    torque = DEFAULTS["MC_ROLLRATE_P"] * error - DEFAULTS["MC_ROLLRATE_D"] * rate_dot + integral
    thrusts = loop.thrusts(loop.hover_thrust * 4 * loop.thrust_max, torque * loop.roll_scale())
    assert (thrusts > 0).all() and (thrusts < loop.thrust_max).all()  # not saturated
    np.testing.assert_allclose(u, loop.commands(thrusts), rtol=1e-9)
    factor = 1 - (error / math.radians(400.0)) ** 2
    assert xc["rate_int_x"] == pytest.approx(integral + factor * DEFAULTS["MC_ROLLRATE_I"] * error * DT, rel=1e-12)
    assert xc["rate_dot_x"] == pytest.approx(rate_dot, rel=1e-12)
    assert xc["rate_prev_x"] == w


def test_rate_integral_is_bounded_and_frozen_towards_saturation(loop: Loop) -> None:
    _, xc = loop.step({}, {"rate_int_x": 0.35})
    assert xc["rate_int_x"] == pytest.approx(DEFAULTS["MC_RR_INT_LIM"])
    w = -6.0  # a roll error of 6 rad/s: torque 0.9, beyond the rotors
    wanted = loop.thrusts(loop.hover_thrust * 4 * loop.thrust_max, -DEFAULTS["MC_ROLLRATE_P"] * w * loop.roll_scale())
    assert wanted.max() > loop.thrust_max or wanted.min() < 0
    _, xc = loop.step({"wx": w}, {"rate_prev_x": w, "rate_int_x": 0.1})
    assert xc["rate_int_x"] == 0.1  # frozen: the error points further into the saturation
    _, xc = loop.step({"wx": -w}, {"rate_prev_x": -w, "rate_int_x": 0.1})  # saturated the other way, same sign
    assert xc["rate_int_x"] == 0.1
    _, xc = loop.step({"wx": 0.3}, {"rate_prev_x": 0.3, "rate_int_x": 0.1})  # unsaturated: it integrates
    assert xc["rate_int_x"] < 0.1


def _unallocated_roll(loop: Loop, w: float, integral: float) -> tuple[float, float]:
    """(the normalised roll torque the rotors do not give, the integral's next value) at a roll rate w: the wanted
    torque by hand (MC_ROLLRATE_P times the error, plus the integral), the given one from the commands (each
    rotor's thrust by inverting thrust_to_command, the mixer's roll moment over the roll scale)."""
    from scipy.optimize import brentq

    u, xc = loop.step({"wx": w}, {"rate_prev_x": w, "rate_int_x": integral})
    convert = loop.model["thrust_to_command"]

    def thrust(i: int) -> float:
        if u[i] <= 0.0 or u[i] >= 1.0:
            return 0.0 if u[i] <= 0.0 else loop.thrust_max
        return brentq(lambda f: float(np.array(convert(np.full(4, f), loop.vehicle.p)).ravel()[i]) - u[i], 0.0,
                      loop.thrust_max * (1 + 1e-9), xtol=1e-15)  # fmt: skip

    given = (loop.per_thrust() @ np.array([thrust(i) for i in range(4)]))[1] / loop.roll_scale()
    return DEFAULTS["MC_ROLLRATE_P"] * (0.0 - w) + integral - given, xc["rate_int_x"]


def test_the_integral_freezes_once_the_allocator_misses_the_torque(loop: Loop) -> None:
    """As mc_rate_control reads ControlAllocator's status: an axis freezes only while the torque is not achieved,
    the normalised torque left unallocated having a squared norm of 1e-6 or more. Rolling just faster than the
    rotors can answer, the roll torque left over (0.15 per rad/s beyond the onset: MC_ROLLRATE_P) below 1e-3 still
    lets the integral grow; beyond it the integral stays."""
    onset, beyond = -4.0, -5.0  # unsaturated, saturated
    for _ in range(40):
        middle = (onset + beyond) / 2
        if _unallocated_roll(loop, middle, 0.1)[0] > 1e-9:
            beyond = middle
        else:
            onset = middle
    short, grown = _unallocated_roll(loop, onset - 0.004, 0.1)  # 0.15 × 0.004 = 6e-4 left over
    assert 5e-4 < short < 7e-4 and grown > 0.1
    short, kept = _unallocated_roll(loop, onset - 0.008, 0.1)  # 1.2e-3
    assert 1.1e-3 < short < 1.3e-3 and kept == 0.1


def test_attitude_p_weights_yaw_down(loop: Loop) -> None:
    psi = 0.2
    _, xc = loop.step({}, {}, {"psi_cmd": psi})
    weight = DEFAULTS["MC_YAW_WEIGHT"]
    rate_sp = DEFAULTS["MC_YAW_P"] / weight * 2 * math.sin(weight * psi / 2)  # eq: 2·imag of the weighted error
    torque = DEFAULTS["MC_YAWRATE_P"] * rate_sp
    assert xc["yaw_torque"] == pytest.approx(alpha(DEFAULTS["MC_YAW_TQ_CUTOFF"]) * torque, rel=1e-10)
    factor = 1 - (rate_sp / math.radians(400)) ** 2
    assert xc["rate_int_z"] == pytest.approx(DEFAULTS["MC_YAWRATE_I"] * rate_sp * DT * factor)


def test_attitude_p_on_a_tilt(loop: Loop) -> None:
    phi = 0.1
    _, xc = loop.step({"qw": math.cos(phi / 2), "qx": math.sin(phi / 2)}, {})
    rate_sp = DEFAULTS["MC_ROLL_P"] * -2 * math.sin(phi / 2)  # back to level, the yaw untouched
    factor = 1 - (rate_sp / math.radians(400)) ** 2
    assert xc["rate_int_x"] == pytest.approx(factor * DEFAULTS["MC_ROLLRATE_I"] * rate_sp * DT, rel=1e-10)
    assert abs(xc["rate_int_z"]) < 1e-15


def test_vertical_velocity_pid_by_hand(loop: Loop) -> None:
    vz = -0.5  # sinking at the reference altitude
    u, xc = loop.step({"vz": vz}, {"vel_prev_z": vz, "vel_int_z": 0.2})
    acc = DEFAULTS["MPC_Z_VEL_P_ACC"] * (0 - vz) + 0.2
    collective = loop.hover_thrust * (1 + acc / G)
    np.testing.assert_allclose(u, loop.commands(loop.thrusts(collective * 4 * loop.thrust_max)), rtol=1e-9)
    assert xc["vel_int_z"] == pytest.approx(0.2 + DEFAULTS["MPC_Z_VEL_I_ACC"] * (0 - vz) * DT, rel=1e-12)
    _, xc = loop.step({}, {"vel_int_z": 2 * G})  # the vertical integral is bounded by g before it is used
    assert xc["vel_int_z"] == pytest.approx(G)
