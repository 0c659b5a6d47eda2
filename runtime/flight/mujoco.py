"""MuJoCo as an independent rigid-body engine for the derived model: the paper's Simscape check (section 3.2).

The vehicle is the MJCF the model folder holds (derive's MJCF backend): a free carrier body and one child body
per rotor on a hinge. The runtime sets their masses, inertias and hub positions from the vehicle's parameter
vector, so that carrier and discs add up exactly to the derived model's composite; MuJoCo's own equations of
motion, gyroscopic coupling included, then replace the derived rigid-body equations. Only the actuator model
is shared:

- the generated `actuators` kernel gives each rotor's hub force, drag torque and motor-minus-friction torque, and
  the body's drag, inside every stage of MuJoCo's RK4 (mjcb_passive), from MuJoCo's own quantities: the hubs'
  velocities (mj_objectVelocity) less the wind and the hubs' heights, the velocity at MuJoCo's centre of mass of
  the whole vehicle; forces and torques by mj_applyFT, the shaft torque on the hinge;
- the motor currents, ESC voltages and the battery's charge and RC voltage are the activations of user-dynamics
  actuators (mjcb_act_dyn) with zero gain, so MuJoCo's RK4 integrates them with the rigid bodies and the coupling
  stays fourth order;
- the controller and the ground are the closed loop's (flight/loop.py), on MuJoCo's state mapped to the
  analytical state vector once a period.

MuJoCo's callbacks are global: they are set for each period's steps and reset in a `finally` block.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import mujoco
import numpy as np

from quadsym.runtime.errors import SimulationError
from quadsym.runtime.spec.mass import MassSplit, axis_quaternion, mass_split
from quadsym.runtime.spec.quantities import RIGID_BODY_STATES
from quadsym.runtime.vehicle.vehicle import Vehicle


def _principal(inertia: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Principal moments and the quaternion of the principal axes (MuJoCo's body_inertia, body_iquat)."""
    moments, axes = np.linalg.eigh(inertia)
    if np.linalg.det(axes) < 0:
        axes[:, 0] = -axes[:, 0]
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, axes.ravel())
    return moments, quat


class MujocoPlant:
    """The vehicle in MuJoCo, advanced through the analytical state vector one controller period at a time."""

    name = "mujoco"

    def __init__(self, vehicle: Vehicle, period: float, substeps: int, coupling: str = "stage") -> None:
        if coupling not in ("stage", "step"):
            raise ValueError(f"unknown coupling {coupling!r} (stage, step)")
        self.vehicle, self.period, self.substeps, self.coupling = vehicle, period, substeps, coupling
        m = vehicle.manifest
        self.first_order = m.structure.get("rotor_model", "bldc") == "first_order"
        self.model = mujoco.MjModel.from_xml_path(str(vehicle.library.folder / m.mjcf))
        self.model.opt.timestep = period / substeps
        self.data = mujoco.MjData(self.model)
        self.n = vehicle.n_rotors
        self.spins = np.array(m.structure["spins"], dtype=float)
        self.states = m.groups["x"]
        name = lambda kind, label: mujoco.mj_name2id(self.model, kind, label)  # noqa: E731
        self.body = name(mujoco.mjtObj.mjOBJ_BODY, "vehicle")
        self.rotor_bodies = [name(mujoco.mjtObj.mjOBJ_BODY, f"rotor_{i}") for i in range(1, self.n + 1)]
        root = name(mujoco.mjtObj.mjOBJ_JOINT, "root")
        self.root_qpos, self.root_dof = int(self.model.jnt_qposadr[root]), int(self.model.jnt_dofadr[root])
        act = self.model.actuator_actadr
        actuators = lambda stem: np.array([name(mujoco.mjtObj.mjOBJ_ACTUATOR, f"{stem}_{i}")  # noqa: E731
                                           for i in range(1, self.n + 1)])  # fmt: skip
        if self.first_order:  # welded rotors: each speed an activation, each command that actuator's ctrl
            self.hinge_dofs, self.current_act, self.voltage_act = (np.zeros(0, dtype=int),) * 3
            self.esc_ctrl = actuators("rotor")
            self.rotor_act = act[self.esc_ctrl]
        else:
            joints = [name(mujoco.mjtObj.mjOBJ_JOINT, f"spin_{i}") for i in range(1, self.n + 1)]
            self.hinge_dofs = np.array([self.model.jnt_dofadr[j] for j in joints])
            self.current_act, self.voltage_act = act[actuators("motor")], act[actuators("esc")]
            self.esc_ctrl = actuators("esc")
        self.battery_names = [n for n in ("soc", "v1") if n in self.states]
        self.battery_act = np.array(
            [act[name(mujoco.mjtObj.mjOBJ_ACTUATOR, f"battery_{n}")] for n in self.battery_names], dtype=int
        )
        features = m.structure
        self.in_air = bool(features.get("aerodynamics") or features.get("ground_effect"))
        self.wind = np.zeros(3)
        disc = name(mujoco.mjtObj.mjOBJ_GEOM, "disc_1")
        self.radius = float(self.model.geom_size[disc][0])
        self.split = mass_split(vehicle.p, m.groups["p"], self.radius)
        self._apply(self.split)
        self.actuators = vehicle.library.hot("actuators")
        self._ix = self._state_indices()
        self._passive, self._act_dyn, self._fresh = self.callbacks()
        self.wall_s = 0.0

    def set_parameters(self, p: np.ndarray) -> None:
        """New masses and inertias (a payload released), and the kernel's parameters; MuJoCo's state stays."""
        self.split = mass_split(np.asarray(p, dtype=float), self.vehicle.group("p"), self.radius)
        self._apply(self.split)
        self.actuators.inputs[-1][:] = p

    def _apply(self, split: MassSplit) -> None:
        """The bodies' masses, inertias and hub positions from the vehicle's parameters."""
        m = self.model
        m.body_mass[self.body] = split.carrier_mass
        m.body_ipos[self.body] = split.carrier_com
        m.body_inertia[self.body], m.body_iquat[self.body] = _principal(split.carrier_inertia)
        for b, r, a in zip(self.rotor_bodies, split.rotor_positions, split.rotor_axes, strict=True):
            m.body_pos[b] = r
            m.body_quat[b] = axis_quaternion(a)
            m.body_mass[b] = split.rotor_mass
            m.body_inertia[b] = [split.rotor_transverse, split.rotor_transverse, split.rotor_axial]
        mujoco.mj_setConst(m, self.data)
        # mj_setConst takes a centre of mass within its tolerance of the body's origin (7e-9 m for iris_gazebo's
        # welded discs) as the origin itself; the composite must stay exact
        m.body_sameframe[self.body] = mujoco.mjtSameFrame.mjSAMEFRAME_NONE

    # ---- the state, both ways -------------------------------------------------------------------------------

    def _state_indices(self) -> dict[str, np.ndarray]:
        """Where each part of MuJoCo's state sits in the model's state vector (looked up once)."""
        s = self.states
        out = {k: np.array(s.indices(v), dtype=int) for k, v in RIGID_BODY_STATES.items()}
        families = ("omega",) if self.first_order else ("omega", "i", "U")
        out |= {k: np.array(s.family(k), dtype=int) for k in families}
        out |= {k: np.zeros(0, dtype=int) for k in ("i", "U") if k not in out}
        return out | {"battery": np.array(s.indices(self.battery_names), dtype=int)}

    def set_state(self, x: np.ndarray) -> None:
        d, ix = self.data, self._ix
        qp, dv = self.root_qpos, self.root_dof
        q = x[ix["q"]]
        d.qpos[qp : qp + 3] = x[ix["p"]]
        d.qpos[qp + 3 : qp + 7] = q / np.linalg.norm(q)
        d.qvel[dv : dv + 3] = x[ix["v"]]
        d.qvel[dv + 3 : dv + 6] = x[ix["w"]]
        if self.first_order:
            d.act[self.rotor_act] = x[ix["omega"]]
        else:
            d.qvel[self.hinge_dofs] = self.spins * x[ix["omega"]]
        d.act[self.current_act] = x[ix["i"]]
        d.act[self.voltage_act] = x[ix["U"]]
        d.act[self.battery_act] = x[ix["battery"]]

    def state(self) -> np.ndarray:
        d, ix = self.data, self._ix
        qp, dv = self.root_qpos, self.root_dof
        x = np.empty(len(self.states))
        x[ix["p"]] = d.qpos[qp : qp + 3]
        x[ix["v"]] = d.qvel[dv : dv + 3]  # world frame
        x[ix["q"]] = d.qpos[qp + 3 : qp + 7]  # w x y z, body → world
        x[ix["w"]] = d.qvel[dv + 3 : dv + 6]  # body frame
        x[ix["omega"]] = d.act[self.rotor_act] if self.first_order else self.spins * d.qvel[self.hinge_dofs]
        x[ix["i"]] = d.act[self.current_act]
        x[ix["U"]] = d.act[self.voltage_act]
        x[ix["battery"]] = d.act[self.battery_act]
        return x

    # ---- the callbacks -------------------------------------------------------------------------------------------

    def _air(self, hub_air: np.ndarray, height_in: np.ndarray, air_c_in: np.ndarray) -> Callable[[], None]:
        """What fills the kernel's air inputs from MuJoCo's data: the air velocities (carrier axes) at the hubs and
        the centre of mass, and the hubs' heights."""
        m, d, body, wind, xmat, xpos = self.model, self.data, self.body, self.wind, self.data.xmat, self.data.xpos
        velocity, body_kind = np.zeros(6), mujoco.mjtObj.mjOBJ_BODY

        def air() -> None:
            rotation = xmat[body].reshape(3, 3)
            for i, b in enumerate(self.rotor_bodies):
                mujoco.mj_objectVelocity(m, d, body_kind, b, velocity, 0)  # world axes, at the hub
                hub_air[i] = rotation.T @ (velocity[3:] - wind)
                height_in[i] = xpos[b][2]
            mujoco.mj_objectVelocity(m, d, body_kind, body, velocity, 0)
            centre = d.subtree_com[body] - xpos[body]
            air_c_in[:] = rotation.T @ (velocity[3:] + np.cross(velocity[:3], centre) - wind)

        return air

    def _first_order_callbacks(self) -> tuple[Callable, Callable, list[bool]]:
        """mjcb_passive for welded first-order rotors: the kernel on the speeds (activations), commands and air;
        each hub's force and drag torque, the spin's gyroscopic moment −ω × Σ I_axial·s_i·Ω_i·a_i on the carrier
        (no reaction to the speeds' changes: they are prescribed, as in the derived model), the body's drag; the
        speeds' rates (their lag) handed to mjcb_act_dyn."""
        m, d, n = self.model, self.data, self.n
        qvel, act, ctrl, qfrc, xmat, xpos = d.qvel, d.act, d.ctrl, d.qfrc_passive, d.xmat, d.xpos
        kernel = self.actuators
        omega_in, commands_in, air_in, height_in, air_c_in, p_in = kernel.inputs
        p_in[:] = self.vehicle.p
        force_out, drag_out, rate_out, body_out = kernel.outputs
        rotor_idx, ctrl_idx = [int(a) for a in self.rotor_act], [int(a) for a in self.esc_ctrl]
        air = self._air(air_in.reshape(n, 3), height_in, air_c_in)
        act_dot = [0.0] * m.nu
        apply_ft, body, in_air, dv = mujoco.mj_applyFT, self.body, self.in_air, self.root_dof
        rows = list(zip(range(n), self.spins.tolist(), self.rotor_bodies, strict=True))
        force, torque, world_force, spin = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3)

        def passive(_m: mujoco.MjModel, _d: mujoco.MjData) -> None:
            omega_in[:] = act[rotor_idx]
            commands_in[:] = ctrl[ctrl_idx]
            if in_air:
                air()
            kernel.call()
            rotation = xmat[body].reshape(3, 3)
            forces, drag, speeds = force_out.reshape(n, 3), drag_out.tolist(), omega_in.tolist()
            axial = self.split.rotor_axial
            spin[:] = 0.0
            for i, s, b in rows:
                axis = xmat[b, 2::3]  # the rotor's axis in world
                np.matmul(rotation, forces[i], out=force)
                np.multiply(axis, -s * drag[i], out=torque)  # the air's drag on the rotor, against its spin
                apply_ft(m, d, force, torque, xpos[b], b, qfrc)
                np.add(spin, (axial * s * speeds[i]) * axis, out=spin)  # the spin's angular momentum, world
                act_dot[rotor_idx[i]] = float(rate_out[i])
            w = rotation @ qvel[dv + 3 : dv + 6]  # the carrier's angular velocity, world
            apply_ft(m, d, np.zeros(3), -np.cross(w, spin), xpos[body], body, qfrc)
            if in_air:
                np.matmul(rotation, body_out, out=world_force)
                apply_ft(m, d, world_force, np.zeros(3), d.subtree_com[body], body, qfrc)

        def act_dyn(_m: mujoco.MjModel, _d: mujoco.MjData, i: int) -> float:
            return act_dot[i]

        return passive, act_dyn, [True]

    def callbacks(self) -> tuple[Callable, Callable, list[bool]]:
        """mjcb_passive evaluates the generated `actuators` kernel on the stage's rotor speeds, currents,
        voltages, commands, battery states, and (for a frame in the air) the air velocities at the hubs and the
        centre of mass and the hubs' heights, all from MuJoCo's own data; it applies each hub's force, each
        rotor's drag torque, the body's drag at the centre of mass and the shaft torques on the hinges, and keeps
        the activations' rates; mjcb_act_dyn, called after it for each actuator of the same stage, only hands
        those over.

        With coupling "step", the loads and act_dot of each step's first stage are kept for its other stages (set
        the returned flag before each mj_step), as ctrl or xfrc_applied set once per step would be: first order,
        for comparison only."""
        if self.first_order:
            return self._first_order_callbacks()
        m, d, n = self.model, self.data, self.n
        qvel, act, ctrl, qfrc, xmat, xpos = d.qvel, d.act, d.ctrl, d.qfrc_passive, d.xmat, d.xpos
        hinge = [int(i) for i in self.hinge_dofs]
        cur_idx, volt_idx = [int(a) for a in self.current_act], [int(a) for a in self.voltage_act]
        battery_idx = [int(a) for a in self.battery_act]
        esc = [int(a) for a in self.esc_ctrl]
        kernel = self.actuators
        rates_in, currents_in, voltages_in, commands_in, air_in, height_in, air_c_in, battery_in, p_in = kernel.inputs
        p_in[:] = self.vehicle.p
        force_out, drag_out, shaft_out, di_out, du_out, body_out, battery_out = kernel.outputs
        act_dot = [0.0] * m.nu
        apply_ft, multiply = mujoco.mj_applyFT, np.multiply
        hub_air = air_in.reshape(n, 3)
        force, torque, axis, world_force = np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3)
        rows = list(zip(range(n), self.spins.tolist(), hinge, self.rotor_bodies, cur_idx, volt_idx, strict=True))
        held_force, held_torque, held_hinge = np.zeros((n, 3)), np.zeros((n, 3)), [0.0] * n
        fresh = [True]
        hold = self.coupling == "step"
        spins, body, in_air = self.spins, self.body, self.in_air

        air = self._air(hub_air, height_in, air_c_in)

        def passive(_m: mujoco.MjModel, _d: mujoco.MjData) -> None:
            if hold and not fresh[0]:
                for i, _s, h, b, *_ in rows:
                    apply_ft(m, d, held_force[i], held_torque[i], xpos[b], b, qfrc)
                    qfrc[h] += held_hinge[i]
                return
            rates_in[:] = spins * qvel[hinge]
            currents_in[:] = act[cur_idx]
            voltages_in[:] = act[volt_idx]
            commands_in[:] = ctrl[esc]
            battery_in[:] = act[battery_idx]
            if in_air:
                air()
            kernel.call()
            rotation = xmat[body].reshape(3, 3)
            forces = force_out.reshape(n, 3)
            drag, shaft, di_dt, du_dt = (a.tolist() for a in (drag_out, shaft_out, di_out, du_out))
            for i, s, h, b, ic, iu in rows:
                axis[:] = xmat[b, 2::3]  # the rotor body's z in world: its axis (the hinge turns about it)
                np.matmul(rotation, forces[i], out=force)  # thrust (and the rotor's drag) at the hub
                multiply(axis, -s * drag[i], out=torque)  # air drag on the rotor, against its spin
                apply_ft(m, d, force, torque, xpos[b], b, qfrc)
                qfrc[h] += s * shaft[i]  # motor minus bearing friction, body ↔ rotor
                act_dot[ic] = di_dt[i]
                act_dot[iu] = du_dt[i]
                if hold:
                    held_force[i], held_torque[i], held_hinge[i] = force, torque, s * shaft[i]
            if in_air:
                np.matmul(rotation, body_out, out=world_force)
                apply_ft(m, d, world_force, np.zeros(3), d.subtree_com[body], body, qfrc)
            for k, a in enumerate(battery_idx):
                act_dot[a] = float(battery_out[k])
            fresh[0] = False

        def act_dyn(_m: mujoco.MjModel, _d: mujoco.MjData, i: int) -> float:
            return act_dot[i]

        return passive, act_dyn, fresh

    # ---- one period ----------------------------------------------------------------------------------------------

    def advance(self, x: np.ndarray, u: np.ndarray, d: np.ndarray) -> np.ndarray:
        start = time.perf_counter()
        self.set_state(np.asarray(x, dtype=float))
        self.data.ctrl[self.esc_ctrl] = u
        self.wind[:] = d
        m, d, step, fresh = self.model, self.data, mujoco.mj_step, self._fresh
        try:
            mujoco.set_mjcb_passive(self._passive)
            mujoco.set_mjcb_act_dyn(self._act_dyn)
            for _ in range(self.substeps):
                fresh[0] = True
                step(m, d)
        finally:
            mujoco.set_mjcb_passive(None)
            mujoco.set_mjcb_act_dyn(None)
            self.wall_s += time.perf_counter() - start
        out = self.state()
        if not np.all(np.isfinite(out)):
            raise SimulationError("MuJoCo's state is not finite")
        return out
