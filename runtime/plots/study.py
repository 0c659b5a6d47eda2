"""A study's report: histograms of its headline metrics, and fan charts of attitude, altitude and rotor speed
over all runs with the nominal flight."""

from __future__ import annotations

import numpy as np
import pyarrow as pa

from quadsym.runtime.plots import plt
from quadsym.runtime.spec.study import Study

FANS = (("yaw_deg", "yaw ψ, °"), ("roll_deg", "roll φ, °"), ("pitch_deg", "pitch −θ, °"), ("z", "altitude, m"))


def headline(runs: pa.Table) -> list[str]:
    """Up to six metric columns worth a histogram: Table 2's max. errors, altitude RMS, peak rotor speed, the
    battery."""
    names = runs.column_names
    picks = [n for n in names if "_max_error_" in n][:3]
    picks += [n for n in names if n.startswith("altitude_rms_error")][:1]
    picks += [n for n in ("omega_max", "v_batt_min") if n in names]
    return picks[:6]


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


def figure(
    study: Study, runs: pa.Table, times: np.ndarray, bands: np.ndarray, nominal: np.ndarray, channels: list[str]
) -> plt.Figure:
    """bands: the 0, 5, 25, 50, 75, 95 and 100th percentiles over the runs, per sample time and channel."""
    metrics = headline(runs)
    fans = [(channels.index(name), label) for name, label in FANS] + [
        (channels.index("omega_1"), "rotor 1 speed, rad/s")
    ]
    rows = 2 + -(-len(fans) // 3)
    fig, axes = plt.subplots(rows, 3, figsize=(13, 3.2 * rows), squeeze=False)
    for ax, name in zip(axes[:2].ravel(), metrics, strict=False):
        values = runs.column(name).to_numpy(zero_copy_only=False).astype(float)
        histogram(ax, values[np.isfinite(values)])
        ax.set_title(name, fontsize=9)
        ax.set_ylabel("runs")
    for ax in axes[:2].ravel()[len(metrics) :]:
        ax.axis("off")
    fan_axes = axes[2:].ravel()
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
    fig.tight_layout()
    return fig
