"""A Fig. 5-style flight plot and the path (3D, ground track and altitude against time).

Each figure has a builder that returns the matplotlib Figure (tests read its axes) and a function that saves it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from quadsym.runtime.flight.results import Flight
from quadsym.runtime.plots import plt, save
from quadsym.runtime.spec.frame import Frame
from quadsym.runtime.spec.scenario import Scenario

LINE_STYLES = ("-", "--", "-.", ":")
ROTOR_MARKERS = ("o", "s", "^", "v", "D", "P", "X", "*", "<", ">", "h", "p")  # 12 rotors at most
MARKS = 10  # markers per rotor line over the flight, each rotor's shifted so that identical lines show them all
SMALLEST_SPAN = {"m": 0.05, "°": 0.5}  # a panel never zooms into less than this, so round-off noise looks flat
SMALLEST_PATH_SPAN = 1.0  # m: the path's axes never show less than this, so a hover is not magnified into noise
GUST_COLOUR = "gold"


def outside_legend(ax: plt.Axes, **kwargs: object) -> None:
    """The axes' legend to the right of its data, where it hides no line."""
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kwargs)


def rotor_lines(ax: plt.Axes, t: np.ndarray, values: np.ndarray, label: str) -> None:
    """One line per rotor, each with its own colour, dash and marker (the markers of rotor k start k/N of an
    interval later than rotor 0's), so that rotors whose speeds coincide (ω1 on ω3) stay distinguishable."""
    n = values.shape[1]
    colours = plt.get_cmap("tab10" if n <= 10 else "tab20")
    every = max(len(t) // MARKS, 1)
    for k in range(n):
        ax.plot(
            t,
            values[:, k],
            LINE_STYLES[k % len(LINE_STYLES)],
            color=colours(k),
            lw=1.6 - 0.8 * k / max(n - 1, 1),
            marker=ROTOR_MARKERS[k % len(ROTOR_MARKERS)],
            markevery=(k * every // n, every),
            markersize=4,
            markerfacecolor="none",
            label=f"{label}{k + 1}",
        )
    outside_legend(ax, ncol=1 if n <= 6 else 2)


def keep_span(ax: plt.Axes, values: np.ndarray, unit: str) -> None:
    """Widen the y-axis around the data to at least SMALLEST_SPAN (a steady signal is not noise's scale)."""
    low, high = float(np.min(values)), float(np.max(values))
    if high - low < SMALLEST_SPAN[unit]:
        middle = 0.5 * (low + high)
        ax.set_ylim(middle - SMALLEST_SPAN[unit] / 2, middle + SMALLEST_SPAN[unit] / 2)


def shade_gusts(ax: plt.Axes, scenario: Scenario | None, label: bool) -> None:
    """Each [[gust]]'s window, start to start + duration (labelled once where `label`)."""
    for k, gust in enumerate(scenario.gusts if scenario is not None else ()):
        name = f"gust {k + 1}, {gust.start:g}–{gust.start + gust.duration:g} s" if label else "_nolegend_"
        ax.axvspan(gust.start, gust.start + gust.duration, color=GUST_COLOUR, alpha=0.2, zorder=0, label=name)


def flight_figure(
    flight: Flight, title: str = "", scenario: Scenario | None = None, frame: Frame | None = None
) -> plt.Figure:
    """Rotor speeds, altitude, yaw, roll and pitch with their commands (pitch nose-up positive, as the paper), and
    below them the wind (each of the scenario's gusts shaded, where it is given) and the battery's terminal voltage
    with its cutoff (where the frame is given) and its state of charge, where the flight has them."""
    wind = flight.winds if flight.winds is not None else np.zeros((len(flight.t), 3))
    battery = flight.pack is not None
    extra = [name for name, shown in (("wind", np.any(wind)), ("battery", battery), ("charge", battery)) if shown]
    fig, axes = plt.subplots(
        5 + len(extra), 1, figsize=(9, 12 + 2 * len(extra)), sharex=True, layout="constrained"
    )  # constrained: the suptitle and the legends outside the axes get their own room, neither covers the other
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
    for ax, name in zip(axes[5:], extra, strict=True):
        if name == "wind":
            for k, axis in enumerate("xyz"):
                ax.plot(t, wind[:, k], label=f"wind {axis}")
            ax.set_ylabel("wind, world,\nm/s", fontsize=9)
        elif name == "battery":
            ax.plot(t, flight["V_batt"], label="terminal voltage")
            if frame is not None and frame.battery is not None:
                cutoff = frame.battery.cutoff * frame.battery.cells
                ax.axhline(
                    cutoff,
                    color="C3",
                    ls="--",
                    lw=1.0,
                    label=f"cutoff, {frame.battery.cells} × {frame.battery.cutoff:g} V = {cutoff:g} V",
                )
            ax.set_ylabel("battery, V", fontsize=9)
        else:
            ax.plot(t, 100.0 * flight["soc"], color="C2", label="state of charge")
            ax.set_ylabel("charge, %", fontsize=9)
    for ax in axes:
        shade_gusts(ax, scenario, label=bool(extra) and extra[0] == "wind" and ax is axes[5])  # named once
        if ax is not axes[0]:
            outside_legend(ax)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t, s")
    fig.suptitle(title or f"quadsym flight ({flight.model} model)")
    return fig


def figure5(
    flight: Flight,
    path: str | Path,
    title: str = "",
    scenario: Scenario | None = None,
    frame: Frame | None = None,
) -> Path:
    """flight_figure, saved to `path`."""
    return save(flight_figure(flight, title, scenario, frame), path)


def _limits(values: np.ndarray, smallest: float = SMALLEST_PATH_SPAN) -> tuple[float, float]:
    """The data's range with a 5 % margin, widened about its middle to at least `smallest`."""
    low, high = float(np.min(values)), float(np.max(values))
    half = max(0.5 * (high - low) * 1.05, 0.5 * smallest)
    middle = 0.5 * (low + high)
    return middle - half, middle + half


def path_figure(flight: Flight, title: str = "") -> plt.Figure:
    """The origin's path in 3D, each axis scaled to its own data (a 5 m climb in a 100 m drift stays visible), from
    its start (green) to its end (red); beside it the ground track (x–y, equal scales) and the altitude against
    time."""
    fig = plt.figure(figsize=(13, 6), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=(1.3, 1.0))
    ax = fig.add_subplot(grid[:, 0], projection="3d")
    track = fig.add_subplot(grid[0, 1])
    height = fig.add_subplot(grid[1, 1])
    xyz = np.column_stack([flight["x"], flight["y"], flight["z"]])
    start = f"start, t = {flight.t[0]:g} s"
    end = f"end, t = {flight.t[-1]:g} s"
    ax.plot(*xyz.T, color="C0", label="path")
    ax.scatter(*xyz[0], color="green", s=40, label=start)
    ax.scatter(*xyz[-1], color="red", marker="x", s=50, label=end)
    limits = [_limits(xyz[:, k]) for k in range(3)]
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])
    ax.set_zlim(*limits[2])
    spans = np.array([high - low for low, high in limits])
    ax.set_box_aspect(tuple(np.clip(spans / spans.max(), 0.35, 1.0)))  # true proportions, no axis squashed flat
    ax.set_xlabel("x east, m")
    ax.set_ylabel("y north, m")
    ax.set_zlabel("z up, m")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("path (axes to scale with their own data)", fontsize=10)

    track.plot(xyz[:, 0], xyz[:, 1], color="C0")
    track.scatter(*xyz[0, :2], color="green", s=30)
    track.scatter(*xyz[-1, :2], color="red", marker="x", s=40)
    (x0, x1), (y0, y1) = _limits(xyz[:, 0]), _limits(xyz[:, 1])
    half = 0.5 * max(x1 - x0, y1 - y0)  # one scale for both: a ground track keeps its true shape
    track.set_xlim(0.5 * (x0 + x1) - half, 0.5 * (x0 + x1) + half)
    track.set_ylim(0.5 * (y0 + y1) - half, 0.5 * (y0 + y1) + half)
    track.set_aspect("equal", adjustable="box")
    track.set_xlabel("x east, m")
    track.set_ylabel("y north, m")
    track.set_title("ground track", fontsize=10)

    height.plot(flight.t, xyz[:, 2], color="C0", label="altitude")
    for ref in ("z_cmd", "altitude_cmd"):
        if flight.refs is not None and ref in flight.groups["ref"]:
            height.plot(flight.t, flight[ref], "--", color="gray", label="command")
            break
    height.set_ylim(*_limits(np.concatenate([line.get_ydata() for line in height.get_lines()])))
    height.set_xlabel("t, s")
    height.set_ylabel("z up, m")
    height.set_title("altitude", fontsize=10)
    height.legend(fontsize=8)
    for panel in (track, height):
        panel.grid(alpha=0.3)
    fig.suptitle(f"path: {title}" if title else "path")
    return fig


def path3d(flight: Flight, path: str | Path, title: str = "") -> Path:
    """path_figure, saved to `path`."""
    return save(path_figure(flight, title), path)
