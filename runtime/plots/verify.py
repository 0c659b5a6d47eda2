"""Figures of the physics-engine check: Fig. 8 (both models and their difference, per angle) and Fig. 7 (the
physical model's attitude at key times: the frame's body, arms and rotor discs turned by MuJoCo's attitude)."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from quadsym.runtime.flight.results import Flight
from quadsym.runtime.plots import plt, save
from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.mass import mass_properties, origin
from quadsym.runtime.verify import ANGLES, paper_angles, paper_commands

CLOCKWISE, COUNTER_CLOCKWISE = (0.85, 0.25, 0.2), (0.2, 0.45, 0.85)
ARM, PAYLOAD, PART = "0.2", "darkorange", "purple"
LABELS = {"yaw": "yaw ψ, °", "roll": "roll φ, °\n(right side down +)", "pitch": "pitch, °\n(nose up +, = −θ)"}


def figure8_figure(
    analytical: Flight, engine: Flight, window: tuple[float, float] | None = None, title: str = ""
) -> plt.Figure:
    """Per angle: the analytical model (solid), MuJoCo (dashed), the command, and their difference (dash-dot, on
    the right-hand axis, which has its own scale: the two models agree to round-off). One legend for all the
    panels, below them, where it covers no curve."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 10), sharex=True, layout="constrained")
    a, b = paper_angles(analytical), paper_angles(engine)
    commands = paper_commands(analytical) if analytical.refs is not None else None
    twins = []
    for k, (ax, name) in enumerate(zip(axes, ANGLES, strict=True)):
        ax.plot(analytical.t, a[:, k], "-", color="C0", label=f"analytical ({analytical.model})")
        ax.plot(engine.t, b[:, k], "--", color="C1", label="MuJoCo (physical model)")
        if commands is not None:
            ax.plot(analytical.t, commands[:, k], ":", color="gray", label="command")
        if window is not None:
            ax.axvspan(*window, color="0.92", zorder=0, label=f"Table 2 window [{window[0]:g}, {window[1]:g}] s")
        ax.set_ylabel(LABELS[name])
        ax.grid(alpha=0.3)
        twin = ax.twinx()
        twins.append(twin)
        twin.plot(analytical.t, a[:, k] - b[:, k], "-.", color="C3", lw=0.9, label="difference (right axis)")
        twin.set_ylabel("analytical − MuJoCo, °", color="C3")
        twin.tick_params(axis="y", colors="C3")
        twin.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    lines, labels = axes[0].get_legend_handles_labels()
    more, more_labels = twins[0].get_legend_handles_labels()  # the difference, on the right-hand axis
    fig.legend(lines + more, labels + more_labels, loc="outside lower center", ncol=3, fontsize=8)
    axes[-1].set_xlabel("t, s")
    fig.suptitle(title or "Fig. 8: analytical model against the physical model (MuJoCo)")
    return fig


def figure8(
    analytical: Flight, engine: Flight, path: str | Path, window: tuple[float, float] | None = None, title: str = ""
) -> Path:
    """figure8_figure, saved to `path`."""
    return save(figure8_figure(analytical, engine, window, title), path)


def _rotation(quaternion: np.ndarray) -> np.ndarray:
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, quaternion / np.linalg.norm(quaternion))
    return matrix.reshape(3, 3)


def _draw_vehicle(ax: plt.Axes, frame: Frame, rotation: np.ndarray) -> float:
    """The body as a box, an arm to each rotor hub, the rotor discs (red clockwise, blue counter-clockwise), the
    payloads (orange dots) and parts (purple squares) at their positions, and the nose (body x), about the model
    origin; returns the drawing's reach."""
    shift = -origin(frame, mass_properties(frame))
    half = np.array(frame.body.size) / 2
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    corners = (signs * half + shift) @ rotation.T
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    ax.add_collection3d(
        Poly3DCollection([corners[f] for f in faces], facecolor="0.55", alpha=0.55, edgecolor="k", linewidth=0.4)
    )
    radius = frame.value("propeller.radius")
    angle = np.linspace(0, 2 * np.pi, 40)
    reach = float(np.abs(corners).max())
    for k, rotor in enumerate(frame.rotors):
        hub = np.array(rotor.position) + shift
        root = np.array([shift[0], shift[1], hub[2]])  # from the body's axis, at the hub's height
        ax.plot(*(np.array([root, hub]) @ rotation.T).T, color=ARM, lw=3, label=f"arm {k + 1}")
        ring = hub + radius * np.column_stack([np.cos(angle), np.sin(angle), np.zeros_like(angle)])
        colour = CLOCKWISE if rotor.spin < 0 else COUNTER_CLOCKWISE
        ax.add_collection3d(Poly3DCollection([ring @ rotation.T], facecolor=colour, alpha=0.35, edgecolor=colour))
        reach = max(reach, float(np.linalg.norm(hub)) + radius)
    for points, colour, marker, kind in ((frame.payloads, PAYLOAD, "o", "payload"), (frame.parts, PART, "s", "part")):
        for point in points:
            at = (np.array(point.position) + shift) @ rotation.T
            ax.plot(*at[:, None], marker, color=colour, ms=7, mec="k", mew=0.5, label=f"{kind} {point.name}")
            reach = max(reach, float(np.linalg.norm(at)))
    nose = rotation[:, 0] * reach
    ax.quiver(0, 0, 0, *nose, color="k", arrow_length_ratio=0.15, lw=1.2)
    ax.text(*(nose * 1.1), "x_b", fontsize=7)
    return reach


def snapshots_figure(frame: Frame, flight: Flight, times: tuple[float, ...], title: str = "") -> plt.Figure:
    """Fig. 7: the vehicle's attitude (position left out) at each time, world axes ENU."""
    times = tuple(t for t in times if flight.t[0] - 1e-9 <= t <= flight.t[-1] + 1e-9) or (float(flight.t[-1]),)
    fig = plt.figure(figsize=(4 * len(times), 4.8))
    quaternion = flight.groups["x"].indices(("qw", "qx", "qy", "qz"))
    angles = paper_angles(flight)
    for k, t in enumerate(times):
        row = int(np.argmin(np.abs(flight.t - t)))
        ax = fig.add_subplot(1, len(times), k + 1, projection="3d")
        reach = _draw_vehicle(ax, frame, _rotation(flight.x[row, quaternion]))
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_zlim(-reach, reach)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x east, m", fontsize=7)
        ax.set_ylabel("y north, m", fontsize=7)
        ax.set_zlabel("z up, m", fontsize=7)
        ax.tick_params(labelsize=6)
        yaw, roll, pitch = np.round(angles[row], 1) + 0.0  # no "-0.0"
        ax.set_title(
            f"{chr(ord('a') + k)}: t = {flight.t[row]:g} s\nyaw {yaw:.1f}°, roll {roll:.1f}°, pitch {pitch:.1f}°",
            fontsize=9,
        )
        ax.view_init(elev=22, azim=-60)
    handles = [
        Patch(color=CLOCKWISE, alpha=0.5, label="rotor spinning clockwise (seen from above)"),
        Patch(color=COUNTER_CLOCKWISE, alpha=0.5, label="rotor spinning counter-clockwise"),
        Line2D([0], [0], color="k", lw=1.2, label="nose (body x)"),
        Line2D([0], [0], color=ARM, lw=3, label="arm"),
    ]
    if frame.payloads:
        handles.append(Line2D([0], [0], ls="", marker="o", color=PAYLOAD, mec="k", mew=0.5, label="payload"))
    if frame.parts:
        handles.append(Line2D([0], [0], ls="", marker="s", color=PART, mec="k", mew=0.5, label="part (centre)"))
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 4), fontsize=8)
    fig.suptitle(title or "Fig. 7: attitude of the physical model (MuJoCo) at key times")
    fig.tight_layout(rect=(0, 0.08, 1, 0.93))
    return fig


def snapshots(frame: Frame, flight: Flight, times: tuple[float, ...], path: str | Path, title: str = "") -> Path:
    """snapshots_figure, saved to `path`."""
    return save(snapshots_figure(frame, flight, times, title), path)
