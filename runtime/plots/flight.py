"""A Fig. 5-style flight plot and a 3D path."""

from __future__ import annotations

from itertools import cycle
from pathlib import Path

import numpy as np

from quadsym.runtime.flight.results import Flight
from quadsym.runtime.plots import plt, save

LINE_STYLES = ("-", "--", "-.", ":")
SMALLEST_SPAN = {"m": 0.05, "°": 0.5}  # a panel never zooms into less than this, so round-off noise looks flat


def rotor_lines(ax: plt.Axes, t: np.ndarray, values: np.ndarray, label: str) -> None:
    """One line per rotor, each with its own colour and dash so that overlapping ones stay visible."""
    n = values.shape[1]
    colours = plt.get_cmap("tab10" if n <= 10 else "tab20")
    styles = cycle(LINE_STYLES)
    for k in range(n):
        ax.plot(
            t, values[:, k], next(styles), color=colours(k), lw=1.6 - 0.8 * k / max(n - 1, 1), label=f"{label}{k + 1}"
        )
    ax.legend(ncol=min(n, 6), fontsize=7, loc="best")


def keep_span(ax: plt.Axes, values: np.ndarray, unit: str) -> None:
    """Widen the y-axis around the data to at least SMALLEST_SPAN (a steady signal is not noise's scale)."""
    low, high = float(np.min(values)), float(np.max(values))
    if high - low < SMALLEST_SPAN[unit]:
        middle = 0.5 * (low + high)
        ax.set_ylim(middle - SMALLEST_SPAN[unit] / 2, middle + SMALLEST_SPAN[unit] / 2)


def figure5(flight: Flight, path: str | Path, title: str = "") -> Path:
    """Rotor speeds, altitude, yaw, roll and pitch with their commands (pitch nose-up positive, as the paper), and
    below them the wind and the battery's terminal voltage where the flight has them."""
    wind = flight.winds if flight.winds is not None else np.zeros((len(flight.t), 3))
    extra = [name for name, shown in (("wind", np.any(wind)), ("battery", flight.pack is not None)) if shown]
    fig, axes = plt.subplots(5 + len(extra), 1, figsize=(8, 12 + 2 * len(extra)), sharex=True)
    t = flight.t
    rotor_lines(axes[0], t, flight.family("omega"), "ω")
    axes[0].set_ylabel("rotor speed,\nrad/s")
    euler = np.degrees(flight.angles)
    altitude = "z_cmd" if flight.refs is not None and "z_cmd" in flight.groups["ref"] else "altitude_cmd"
    panels = [
        (axes[1], flight["z"], altitude, 1.0, "altitude, m", "m"),
        (axes[2], euler[:, 2], "psi_cmd", np.degrees(1), "yaw ψ, °", "°"),
        (axes[3], euler[:, 0], "phi_cmd", np.degrees(1), "roll φ, °\n(right side down +)", "°"),
        (axes[4], -euler[:, 1], "theta_cmd", -np.degrees(1), "pitch, °\n(nose up +, = −θ,\nas the paper)", "°"),
    ]
    for ax, values, ref, scale, label, unit in panels:
        ax.plot(t, values, label="model")
        shown = [values]
        if flight.refs is not None and ref in flight.groups["ref"]:  # a position law commands no roll or pitch
            ax.plot(t, flight[ref] * scale, "--", color="gray", label="command")
            shown.append(flight[ref] * scale)
        keep_span(ax, np.concatenate(shown), unit)
        ax.set_ylabel(label, fontsize=9)
        ax.legend(fontsize=8)
    for ax, name in zip(axes[5:], extra, strict=True):
        if name == "wind":
            for k, axis in enumerate("xyz"):
                ax.plot(t, wind[:, k], label=f"wind {axis}")
            ax.set_ylabel("wind, world,\nm/s", fontsize=9)
        else:
            ax.plot(t, flight["V_batt"], label="terminal voltage")
            ax.set_ylabel("battery, V", fontsize=9)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t, s")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title or f"quadsym flight ({flight.model} model)")
    fig.tight_layout()
    return save(fig, path)


def path3d(flight: Flight, path: str | Path, title: str = "") -> Path:
    """The origin's path with equal axes, from its start (green) to its end (red)."""
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    xyz = np.column_stack([flight["x"], flight["y"], flight["z"]])
    ax.plot(*xyz.T, color="C0", label="path")
    ax.scatter(*xyz[0], color="green", s=40, label=f"start, t = {flight.t[0]:g} s")
    ax.scatter(*xyz[-1], color="red", marker="x", s=50, label=f"end, t = {flight.t[-1]:g} s")
    middle = 0.5 * (xyz.min(axis=0) + xyz.max(axis=0))
    half = max(0.5 * float(np.ptp(xyz, axis=0).max()), 0.5)
    ax.set_xlim(middle[0] - half, middle[0] + half)
    ax.set_ylim(middle[1] - half, middle[1] + half)
    ax.set_zlim(middle[2] - half, middle[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x east, m")
    ax.set_ylabel("y north, m")
    ax.set_zlabel("z up, m")
    ax.legend(fontsize=8)
    ax.set_title(f"path: {title}" if title else "path")
    return save(fig, path)
