"""MuJoCo as an independent rigid-body engine for the derived model: the paper's Simscape check (section 3.2).

The vehicle is an MJCF model rendered from the frame (templates/vehicle.xml.j2): a free carrier body and one child
body per rotor on a hinge about body z. Their masses and inertias add up exactly to the derived `full` model's (mass
m, centre of mass at the reference point, inertia I + n·I_rot·e_z·e_zᵀ about it); MuJoCo's own equations of motion,
gyroscopic coupling included, then replace the derived rigid-body equations. Only the actuator model is shared:

- thrusts k_F·Ω², drag torques −s_i·k_m·Ω² and the motor-minus-friction torques are computed inside every stage of
  MuJoCo's RK4 by a passive-force callback (mjcb_passive): thrust by mj_applyFT at each rotor hub, drag by mj_applyFT
  on each rotor body, the internal motor torque on each hinge;
- the motor currents and ESC voltages are the activations of user-dynamics actuators (mjcb_act_dyn) with zero gain,
  so MuJoCo's RK4 integrates them with the rigid bodies and the coupling stays fourth order (conventions.md §8);
- the controller is the generated one, run once per controller period on MuJoCo's state mapped to the analytical
  state vector, its ESC commands held (zero-order hold) in the ESC actuators' ctrl;
- the ground is the analytical side's projection (z < 0 → z = 0, vz = max(vz, 0), vx = vy = 0), applied where
  the analytical side applies it: once a controller period (MuJoCo has no contacts here).

MuJoCo's callbacks are global: one engine runs at a time, and they are reset in a `finally` block.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import jinja2
import mujoco
import numpy as np

from quadsym.derive import __version__
from quadsym.derive.frame import Frame
from quadsym.runtime.c_library import GeneratedModel
from quadsym.runtime.progress import Progress

TEMPLATES = Path(__file__).with_name("templates")
ARM_RADIUS_SHARE = 0.06  # arm radius as a share of the body height (drawing only)
DISC_THICKNESS = 0.01  # m, rotor disc drawn (drawing only)

# A command for period j from the analytical state: ESC commands u (n values).
Command = Callable[[int, np.ndarray], np.ndarray]


def _num(value: float) -> str:
    return repr(float(value) + 0.0)  # no "-0.0"


def _vec(values: object) -> str:
    return " ".join(_num(v) for v in np.ravel(values))


def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        autoescape=False,
    )
    env.filters["num"] = _num
    env.filters["vec"] = _vec
    return env


def _steiner(mass: float, r: np.ndarray) -> np.ndarray:
    r = np.asarray(r, dtype=float)
    return mass * ((r @ r) * np.eye(3) - np.outer(r, r))


@dataclass(frozen=True)
class MassSplit:
    """How the derived composite is shared between the carrier body and the rotor bodies."""

    carrier_mass: float
    carrier_com: np.ndarray  # about the reference point
    carrier_inertia: np.ndarray  # about carrier_com
    rotor_mass: float  # each rotor: a thin disc of the propeller radius with axial inertia I_rot
    rotor_axial: float
    rotor_transverse: float
    rotor_positions: np.ndarray  # n × 3, about the reference point

    def composite(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Mass, centre of mass and inertia about the reference point of carrier and rotors together."""
        n = len(self.rotor_positions)
        mass = self.carrier_mass + n * self.rotor_mass
        com = (self.carrier_mass * self.carrier_com + self.rotor_mass * self.rotor_positions.sum(axis=0)) / mass
        inertia = self.carrier_inertia + _steiner(self.carrier_mass, self.carrier_com)
        disc = np.diag([self.rotor_transverse, self.rotor_transverse, self.rotor_axial])
        for r in self.rotor_positions:
            inertia = inertia + disc + _steiner(self.rotor_mass, r)
        return mass, com, inertia


def mass_split(values: dict[str, float], n: int, radius: float) -> MassSplit:
    """The carrier gets what the rotor discs do not carry: composite = (m, origin, I + n·I_rot·e_z·e_zᵀ).

    A disc's axial inertia I_rot = m_disc·r²/2 fixes its mass (a few grams); its transverse inertia I_rot/2 (MuJoCo
    needs A + B ≥ C) and its mass are taken out of the carrier, whose centre of mass moves the other way so that the
    composite centre of mass stays at the reference point (the derived model treats that point as the centre of mass).
    """
    inertia = np.array(
        [
            [values["I_xx"], values["I_xy"], values["I_xz"]],
            [values["I_xy"], values["I_yy"], values["I_yz"]],
            [values["I_xz"], values["I_yz"], values["I_zz"]],
        ]
    )
    i_rot = values["I_rot"]
    positions = np.array([[values[f"r{a}_{i}"] for a in "xyz"] for i in range(1, n + 1)])
    rotor_mass = 2.0 * i_rot / radius**2
    carrier_mass = values["m"] - n * rotor_mass
    if carrier_mass <= 0:
        raise ValueError("the rotor discs would outweigh the vehicle")
    carrier_com = -rotor_mass * positions.sum(axis=0) / carrier_mass
    about_origin = inertia - n * np.diag([i_rot / 2, i_rot / 2, 0.0])
    for r in positions:
        about_origin = about_origin - _steiner(rotor_mass, r)
    carrier_inertia = about_origin - _steiner(carrier_mass, carrier_com)
    eig = np.linalg.eigvalsh(carrier_inertia)
    if eig.min() <= 0 or eig[0] + eig[1] < eig[2] * (1 - 1e-12):
        raise ValueError(f"the carrier body's inertia is not physical (principal values {eig.tolist()})")
    return MassSplit(carrier_mass, carrier_com, carrier_inertia, rotor_mass, i_rot, i_rot / 2, positions)


def mjcf(frame: Frame, values: dict[str, float], timestep: float) -> str:
    """The MJCF text of the vehicle for the parameter values of the derived model."""
    n = len(frame.rotors)
    radius = frame.propeller["radius"]
    split = mass_split(values, n, radius)
    # the frame's positions are about the body centre; the model's about its reference point
    centre = np.array(frame.rotors[0].position) - split.rotor_positions[0]
    size = np.array(frame.body_size)
    inertia = split.carrier_inertia
    rotors = [
        {
            "index": i + 1,
            "position": split.rotor_positions[i],
            "mass": split.rotor_mass,
            "axial": split.rotor_axial,
            "transverse": split.rotor_transverse,
            "radius": radius,
            "half_thickness": DISC_THICKNESS / 2,
            "rgba": "0.85 0.25 0.2 0.6" if rotor.spin < 0 else "0.2 0.45 0.85 0.6",
        }
        for i, rotor in enumerate(frame.rotors)
    ]
    arms = [
        {
            "start": np.array([centre[0], centre[1], split.rotor_positions[i][2]]),
            "end": split.rotor_positions[i],
            "radius": ARM_RADIUS_SHARE * size[2],
        }
        for i in range(n)
    ]
    context = {
        "title": f"MuJoCo model of frame '{frame.name}' for the physics-engine check",
        "version": __version__,
        "frame_file": Path(frame.source).name,
        "frame_sha256": frame.sha256 or "-" * 16,
        "name": frame.name,
        "timestep": timestep,
        "g": values["g"],
        "carrier": {
            "mass": split.carrier_mass,
            "com": split.carrier_com,
            "inertia": [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]],
        },
        "body": {"centre": centre, "half_size": size / 2},
        "arms": arms,
        "rotors": rotors,
    }
    return _environment().get_template("vehicle.xml.j2").render(context)


class PhysicsEngine:
    """The vehicle in MuJoCo, driven through the analytical state vector
    (x y z vx vy vz qw qx qy qz wx wy wz omega_1..n i_1..n U_1..n)."""

    def __init__(self, frame: Frame, values: dict[str, float], timestep: float, library: GeneratedModel) -> None:
        self.frame = frame
        self.values = dict(values)
        self.n = len(frame.rotors)
        self.xml = mjcf(frame, values, timestep)
        self.model = mujoco.MjModel.from_xml_string(self.xml)
        self.data = mujoco.MjData(self.model)
        self.spins = np.array(frame.spins, dtype=float)
        # the generated model's own rotor loads and motor/ESC rates, called at every RK4 stage
        self.actuators = library.bind("actuators")
        self.p = np.array([values[name] for name in library.names("parameters")])
        m = self.model
        self.body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "vehicle")
        self.rotor_bodies = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"rotor_{i}") for i in range(1, self.n + 1)]
        joints = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"spin_{i}") for i in range(1, self.n + 1)]
        self.hinge_dofs = np.array([m.jnt_dofadr[j] for j in joints])
        self.hinge_qpos = np.array([m.jnt_qposadr[j] for j in joints])
        root = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "root")
        self.root_qpos, self.root_dof = int(m.jnt_qposadr[root]), int(m.jnt_dofadr[root])
        motors = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"motor_{i}") for i in range(1, self.n + 1)]
        escs = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"esc_{i}") for i in range(1, self.n + 1)]
        self.current_act = np.array([m.actuator_actadr[a] for a in motors])
        self.voltage_act = np.array([m.actuator_actadr[a] for a in escs])
        self.esc_ctrl = np.array(escs)
        self.nx = 13 + 3 * self.n
        self.wall_s = 0.0
        if np.abs(m.body_pos[self.body]).max() > 0 or np.abs(m.body_quat[self.body] - [1, 0, 0, 0]).max() > 0:
            raise RuntimeError("MuJoCo moved the vehicle's body frame off the reference point")

    # ---- the state, both ways -------------------------------------------------------------------------------

    def set_state(self, x: np.ndarray) -> None:
        d, n = self.data, self.n
        mujoco.mj_resetData(self.model, d)
        qp, dv = self.root_qpos, self.root_dof
        d.qpos[qp : qp + 3] = x[0:3]
        d.qpos[qp + 3 : qp + 7] = x[6:10] / np.linalg.norm(x[6:10])
        d.qvel[dv : dv + 3] = x[3:6]
        d.qvel[dv + 3 : dv + 6] = x[10:13]
        d.qvel[self.hinge_dofs] = self.spins * x[13 : 13 + n]
        d.act[self.current_act] = x[13 + n : 13 + 2 * n]
        d.act[self.voltage_act] = x[13 + 2 * n : 13 + 3 * n]

    def state(self) -> np.ndarray:
        d, n = self.data, self.n
        qp, dv = self.root_qpos, self.root_dof
        x = np.empty(self.nx)
        x[0:3] = d.qpos[qp : qp + 3]
        x[3:6] = d.qvel[dv : dv + 3]  # world frame
        x[6:10] = d.qpos[qp + 3 : qp + 7]  # w x y z, body → world
        x[10:13] = d.qvel[dv + 3 : dv + 6]  # body frame
        x[13 : 13 + n] = self.spins * d.qvel[self.hinge_dofs]
        x[13 + n : 13 + 2 * n] = d.act[self.current_act]
        x[13 + 2 * n :] = d.act[self.voltage_act]
        return x

    def _ground(self) -> None:
        qpos, qvel = self.data.qpos, self.data.qvel
        qp, dv = self.root_qpos, self.root_dof
        if qpos[qp + 2] < 0.0:
            qpos[qp + 2] = 0.0
            qvel[dv + 2] = max(qvel[dv + 2], 0.0)
            qvel[dv] = qvel[dv + 1] = 0.0

    # ---- the callbacks ------------------------------------------------------------------------------------------

    def _callbacks(self, hold: list[bool] | None = None) -> tuple[Callable, Callable]:
        """mjcb_passive evaluates the generated `actuators` kernel on the stage's rotor speeds, currents,
        voltages and commands, applies thrust and drag at each rotor and the shaft torque on its hinge, and
        keeps the currents' and voltages' rates; mjcb_act_dyn, called after it for each actuator of the same
        stage, only hands those over.

        With `hold` (a one-element flag the caller sets before each mj_step), the loads and act_dot of the step's
        first stage are kept for its other stages, as ctrl or xfrc_applied set once per step would be: the
        first-order coupling of conventions.md §8, for comparison only."""
        m, d, n = self.model, self.data, self.n
        qvel, act, ctrl, qfrc, xmat, xpos = d.qvel, d.act, d.ctrl, d.qfrc_passive, d.xmat, d.xpos
        body, rotors = self.body, list(self.rotor_bodies)
        hinge = [int(i) for i in self.hinge_dofs]
        spins = [float(s) for s in self.spins]
        cur_idx, volt_idx = [int(a) for a in self.current_act], [int(a) for a in self.voltage_act]
        esc = [int(a) for a in self.esc_ctrl]
        kernel = self.actuators
        rates_in, currents_in, voltages_in, commands_in, p_in = kernel.inputs
        p_in[:] = self.p
        thrust_out, drag_out, shaft_out, di_out, du_out = kernel.outputs
        act_dot = [0.0] * m.nu
        apply_ft, multiply = mujoco.mj_applyFT, np.multiply
        force, torque, ez = np.zeros(3), np.zeros(3), np.zeros(3)
        rows = list(zip(range(n), spins, hinge, rotors, cur_idx, volt_idx, strict=True))
        held_force, held_torque, held_hinge = np.zeros((n, 3)), np.zeros((n, 3)), [0.0] * n

        def passive(_m: mujoco.MjModel, _d: mujoco.MjData) -> None:
            if hold is not None and not hold[0]:
                for i, _s, h, b, *_ in rows:
                    apply_ft(m, d, held_force[i], held_torque[i], xpos[b], b, qfrc)
                    qfrc[h] += held_hinge[i]
                return
            rates_in[:] = self.spins * qvel[hinge]
            currents_in[:] = act[cur_idx]
            voltages_in[:] = act[volt_idx]
            commands_in[:] = ctrl[esc]
            kernel.call()
            thrust, drag, shaft, di_dt, du_dt = (a.tolist() for a in (thrust_out, drag_out, shaft_out, di_out, du_out))
            ez[:] = xmat[body, 2::3]  # body z in world: the third column of the row-major rotation
            for i, s, h, b, ic, iu in rows:
                multiply(ez, thrust[i], out=force)  # thrust along body z at the hub
                multiply(ez, -s * drag[i], out=torque)  # air drag on the rotor, against its spin
                apply_ft(m, d, force, torque, xpos[b], b, qfrc)
                qfrc[h] += s * shaft[i]  # motor minus bearing friction, body ↔ rotor
                act_dot[ic] = di_dt[i]
                act_dot[iu] = du_dt[i]
                if hold is not None:
                    held_force[i], held_torque[i], held_hinge[i] = force, torque, s * shaft[i]
            if hold is not None:
                hold[0] = False

        def act_dyn(_m: mujoco.MjModel, _d: mujoco.MjData, i: int) -> float:
            return act_dot[i]

        return passive, act_dyn

    # ---- a run ----------------------------------------------------------------------------------------------------

    def run(
        self,
        x0: np.ndarray,
        n_periods: int,
        period: float,
        substeps: int,
        command: Command,
        ground: bool,
        coupling: str = "stage",
        ground_each_step: bool = False,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Each period: u = command(j, x) held, then `substeps` mj_steps, then (if `ground`) the ground projection,
        once a period as the generated C and the CVODES path do (`ground_each_step`: after every mj_step instead).
        Returns the states at the period boundaries (n_periods + 1 rows) and the commands (n_periods rows).

        coupling: "stage" (loads and act_dot at every RK4 stage: fourth order) or "step" (those of each step's
        start held through the step: first order, the coupling of ctrl/xfrc_applied; for comparison)."""
        if coupling not in ("stage", "step"):
            raise ValueError(f"unknown coupling {coupling!r} (stage, step)")
        hold = [True] if coupling == "step" else None
        self.model.opt.timestep = period / substeps
        self.set_state(np.asarray(x0, dtype=float))
        xs = np.zeros((n_periods + 1, self.nx))
        us = np.zeros((n_periods, self.n))
        xs[0] = self.state()
        passive, act_dyn = self._callbacks(hold)
        m, d, step = self.model, self.data, mujoco.mj_step
        start = time.perf_counter()
        try:
            mujoco.set_mjcb_passive(passive)
            mujoco.set_mjcb_act_dyn(act_dyn)
            progress = Progress(n_periods, "MuJoCo")
            for j in range(n_periods):
                progress.update(j)
                u = np.asarray(command(j, xs[j]), dtype=float)
                us[j] = u
                d.ctrl[self.esc_ctrl] = u
                for _ in range(substeps):
                    if hold is not None:
                        hold[0] = True
                    step(m, d)
                    if ground and ground_each_step:
                        self._ground()
                if ground and not ground_each_step:
                    self._ground()
                xs[j + 1] = self.state()
                if not np.all(np.isfinite(xs[j + 1])):
                    raise RuntimeError(f"MuJoCo state not finite at t = {(j + 1) * period:.4f} s")
            progress.done()
        finally:
            mujoco.set_mjcb_passive(None)
            mujoco.set_mjcb_act_dyn(None)
            self.wall_s = time.perf_counter() - start
        return xs, us
