"""A study's report: histograms of its headline metrics (by their names and units, docs/studies.md), the first
headline metric against each varied input, and fan charts of attitude, altitude and rotor speed over all runs with
the nominal flight."""

from __future__ import annotations

import re

import numpy as np
import pyarrow as pa

from quadsym.runtime.plots import plt
from quadsym.runtime.spec.quantities import FRAME, PARAMETERS, SCENARIO
from quadsym.runtime.spec.study import Study, Vary

FANS = (("yaw_deg", "yaw ψ, °"), ("roll_deg", "roll φ, °"), ("pitch_deg", "pitch −θ, °"), ("z", "altitude, m"))


def headline(runs: pa.Table) -> list[str]:
    """Up to six metric columns worth a histogram: Table 2's max. errors, altitude RMS, peak rotor speed, the
    battery."""
    names = runs.column_names
    picks = [n for n in names if "_max_error_" in n][:3]
    picks += [n for n in names if n.startswith("altitude_rms_error")][:1]
    picks += [n for n in ("omega_max", "v_batt_min") if n in names]
    return picks[:6]


ANGLE_NAMES = {"yaw": "yaw ψ", "roll": "roll φ", "pitch": "pitch −θ"}
# docs/studies.md's metrics: a column's stem (its window tag taken off) → (what it is, unit)
METRIC_NAMES = {
    **{f"{a}_deviation": (f"{n} deviation at the window's end", "°") for a, n in ANGLE_NAMES.items()},
    **{f"{a}_max_error": (f"{n} max. error", "°") for a, n in ANGLE_NAMES.items()},
    **{f"{a}_settling_time": (f"{n} settling time", "s") for a, n in ANGLE_NAMES.items()},
    "altitude_min": ("lowest altitude", "m"),
    "altitude_max": ("highest altitude", "m"),
    "altitude_rms_error": ("altitude RMS error", "m"),
    "altitude_settling_time": ("altitude settling time", "s"),
    "omega_max": ("largest rotor speed", "rad/s"),
    "saturation_time": ("time airborne with a command saturated", "s"),
    "v_batt_min": ("lowest battery voltage", "V"),
    "soc_final": ("state of charge at the end", "1"),
    "crashed": ("crashed (1) or not (0)", "1"),
    "crash_time": ("time of the crash", "s"),
    "nonfinite_time": ("time the state stopped being finite", "s"),
}
WINDOW_TAG = re.compile(r"_(-?[0-9.e+]+)_(-?[0-9.e+]+)$")  # metrics.py's f"{start:g}_{end:g}"


def metric_label(column: str) -> tuple[str, str]:
    """A metrics column's human name (with its window, "11–15 s") and unit; the column itself and "" where it is
    not a known metric."""
    tag = WINDOW_TAG.search(column)
    stem = column[: tag.start()] if tag else column
    if stem not in METRIC_NAMES:
        return column, ""
    name, unit = METRIC_NAMES[stem]
    return (f"{name}, {tag.group(1)}–{tag.group(2)} s" if tag else name), unit


def key_unit(key: str) -> str:
    """The unit of a varied frame or scenario key (its list indices left out), from the quantity tables."""
    bare = re.sub(r"\[\d+\]", "", key)
    for entry in (*FRAME.entries, *SCENARIO.entries):
        if entry.name == bare:
            return entry.unit
    for entry in PARAMETERS.entries:
        if entry.source and re.sub(r"\[\{i\}\]", "", entry.source) == bare:
            return entry.unit
    return ""


def with_unit(name: str, unit: str) -> str:
    return f"{name}, {unit}" if unit and unit != "1" else name


def varied_inputs(study: Study, runs: pa.Table) -> list[tuple[str, str, float, Vary]]:
    """Per varied number (each component of a vector key): its runs.parquet column, its label with unit, its
    nominal value and its [[vary]]."""
    out = []
    for vary in study.varies:
        unit = key_unit(vary.key)
        for k, nominal in enumerate(vary.nominal):
            column = vary.column if vary.size == 1 else f"{vary.column}_{k}"
            part = "" if vary.size == 1 else (f" {'xyz'[k]}" if vary.size == 3 else f" [{k}]")
            if column in runs.column_names:
                out.append((column, with_unit(vary.key + part, unit), float(nominal), vary))
    return out


MAX_SCATTERS = 6  # panels of the headline metric against the inputs; more inputs are left out (named in a note)


def scatter(ax: plt.Axes, x: np.ndarray, y: np.ndarray, nominal: float) -> None:
    """One point per run with both values finite, and the input's nominal value as a vertical line."""
    finite = np.isfinite(x) & np.isfinite(y)
    ax.scatter(x[finite], y[finite], s=8, alpha=0.6, color="C0", edgecolors="none", label="runs")
    ax.axvline(nominal, color="k", lw=0.8, ls="--", label="nominal")
    if not finite.any():
        ax.text(0.5, 0.5, "no finite values", ha="center", va="center", transform=ax.transAxes)


CONSTANT = 1e-12  # a spread below this fraction of the values' size is round-off: one bar, not a histogram


def histogram(ax: plt.Axes, values: np.ndarray) -> None:
    """A histogram of the finite values; one bar and a note where they are constant to round-off (numpy cannot
    cut a range of a few ulps into bins), a note where there are none."""
    if not len(values):
        ax.text(0.5, 0.5, "no finite values", ha="center", va="center", transform=ax.transAxes)
        return
    lo, hi = float(values.min()), float(values.max())
    scale = max(abs(lo), abs(hi))
    edges = None
    if hi - lo > CONSTANT * scale:
        try:
            edges = np.histogram_bin_edges(values, bins=min(40, max(5, len(values) // 10)))
        except ValueError:  # too many bins for the range: constant after all
            edges = None
    if edges is not None:
        ax.hist(values, bins=edges, color="C0", alpha=0.8)
        return
    middle = 0.5 * (lo + hi)
    width = 0.1 * abs(middle) if middle else 1.0
    ax.bar([middle], [len(values)], width=width, color="C0", alpha=0.8)
    ax.set_xlim(middle - 5 * width, middle + 5 * width)
    note = f"all {len(values)} runs: {middle:.6g}" + (f"\n(spread {hi - lo:.2g})" if hi > lo else "")
    ax.text(0.03, 0.95, note, ha="left", va="top", fontsize=8, transform=ax.transAxes)


def _column(runs: pa.Table, name: str) -> np.ndarray:
    return runs.column(name).to_numpy(zero_copy_only=False).astype(float)


def figure(
    study: Study, runs: pa.Table, times: np.ndarray, bands: np.ndarray, nominal: np.ndarray, channels: list[str]
) -> plt.Figure:
    """bands: the 0, 5, 25, 50, 75, 95 and 100th percentiles over the runs, per sample time and channel."""
    metrics = headline(runs)
    inputs = varied_inputs(study, runs) if metrics else []  # the first question: what moved the headline metric
    shown = inputs[:MAX_SCATTERS]
    fans = [(channels.index(name), label) for name, label in FANS] + [
        (channels.index("omega_1"), "rotor 1 speed, rad/s")
    ]
    hist_rows, scatter_rows = max(1, -(-len(metrics) // 3)), -(-len(shown) // 3)  # no empty rows
    rows = hist_rows + scatter_rows + -(-len(fans) // 3)
    fig, axes = plt.subplots(rows, 3, figsize=(13, 3.2 * rows), squeeze=False, layout="constrained")
    for ax, name in zip(axes[:hist_rows].ravel(), metrics, strict=False):
        values = _column(runs, name)
        histogram(ax, values[np.isfinite(values)])
        label, unit = metric_label(name)
        ax.set_title(label, fontsize=9)
        ax.set_xlabel(unit if unit and unit != "1" else "", fontsize=8)
        ax.set_ylabel("runs")
    for ax in axes[:hist_rows].ravel()[len(metrics) :]:
        ax.axis("off")
    scatter_axes = axes[hist_rows : hist_rows + scatter_rows].ravel()
    if shown:
        y_label = with_unit(*metric_label(metrics[0]))
        y = _column(runs, metrics[0])
        for ax, (column, x_label, value, _) in zip(scatter_axes, shown, strict=False):
            scatter(ax, _column(runs, column), y, value)
            ax.set_xlabel(x_label, fontsize=9)
            ax.set_ylabel(y_label, fontsize=8)
            ax.grid(alpha=0.3)
        scatter_axes[0].legend(fontsize=7)
        if len(inputs) > len(shown):
            left = ", ".join(label for _, label, _, _ in inputs[len(shown) :])
            scatter_axes[-1].annotate(f"not drawn: {left}", (0, -0.35), xycoords="axes fraction", fontsize=7)
    for ax in scatter_axes[len(shown) :]:
        ax.axis("off")
    fan_axes = axes[hist_rows + scatter_rows :].ravel()
    for ax, (k, label) in zip(fan_axes, fans, strict=False):
        if np.isfinite(bands[:, :, k]).any():
            ax.fill_between(times, bands[0, :, k], bands[6, :, k], color="C0", alpha=0.12, label="all runs")
            ax.fill_between(times, bands[1, :, k], bands[5, :, k], color="C0", alpha=0.25, label="5–95 %")
            ax.fill_between(times, bands[2, :, k], bands[4, :, k], color="C0", alpha=0.45, label="25–75 %")
        ax.plot(times, nominal[: len(times), k], color="k", lw=1.0, label="nominal")
        ax.set_ylabel(label, fontsize=9)
        ax.set_xlabel("t, s")
        ax.grid(alpha=0.3)
    fan_axes[0].legend(fontsize=7)
    for ax in fan_axes[len(fans) :]:
        ax.axis("off")
    fig.suptitle(f"study {study.name}: {runs.num_rows} runs of {study.scenario.name} on {study.frame.name}")
    return fig
