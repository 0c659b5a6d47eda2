"""A flight fit's report figure: each channel measured against the fitted model's prediction, each channel's
residuals as a histogram, and the correlation matrix of the fitted numbers (REPORT.png beside REPORT.json)."""

from __future__ import annotations

from typing import Any

import numpy as np

from quadsym.runtime.plots import plt

LABELS = {
    "f_x": "specific force x, m/s²", "f_y": "specific force y, m/s²", "f_z": "specific force z, m/s²",
    "dw_x": "ω̇ x, rad/s²", "dw_y": "ω̇ y, rad/s²", "dw_z": "ω̇ z, rad/s²",
    "v_x": "velocity x (ENU), m/s", "v_y": "velocity y (ENU), m/s", "v_z": "velocity z (ENU), m/s",
    "att_x": "roll φ, rad", "att_y": "pitch θ, rad", "att_z": "yaw ψ, rad",
    "w_x": "body rate x, rad/s", "w_y": "body rate y, rad/s", "w_z": "body rate z, rad/s",
}  # fmt: skip


def fit_figure(fit: Any) -> Any:
    """Measured and predicted per channel (body FLU), the residual histograms, and the correlation matrix."""
    names = list(fit.channel_names)
    rows = (len(names) + 2) // 3
    fig = plt.figure(figsize=(19, 3.3 * (rows + 1)))
    grid = fig.add_gridspec(rows + 1, 7, left=0.04, right=0.98, bottom=0.05, top=0.92, wspace=0.45, hspace=0.45)
    hists = grid[rows, 0:6].subgridspec(1, len(names), wspace=0.5)
    t = fit.sample_time if fit.sample_time is not None else fit.data.time
    for c, name in enumerate(names):
        ax = fig.add_subplot(grid[c // 3, (c % 3) * 2 : (c % 3) * 2 + 2])
        ax.plot(t, fit.measured[:, c], lw=0.6, color="0.4", label="measured")
        ax.plot(t, fit.predicted[:, c], lw=0.6, color="C1", label="fitted model")
        stats = fit.channels[name]
        ax.set_title(f"{LABELS[name]}: RMSE {stats['rmse']:.3g}, R² {stats['r2']:.3f}", fontsize=9)
        ax.set_xlabel("t, s", fontsize=8)
        if c == 0:
            ax.legend(fontsize=8, loc="upper right")
        hist = fig.add_subplot(hists[0, c])
        hist.hist(fit.measured[:, c] - fit.predicted[:, c], bins=60, color="C0")
        hist.set_title(f"residual {LABELS[name].split(',')[0]}", fontsize=7)
    ax = fig.add_subplot(grid[0:rows, 6])
    corr = np.asarray(fit.correlation)
    ax.imshow(corr, vmin=-1, vmax=1, cmap="RdBu_r")
    labels = list(fit.parameters)
    ax.set_xticks(range(len(labels)), labels, fontsize=8)
    ax.set_yticks(range(len(labels)), labels, fontsize=8)
    for i in range(len(labels)):
        for j in range(len(labels)):
            shade = "white" if abs(corr[i, j]) > 0.5 else "black"
            ax.text(j, i, f"{corr[i, j]:+.2f}", ha="center", va="center", fontsize=8, color=shade)
    ax.set_title("correlation of the fitted numbers", fontsize=9)
    fig.suptitle(f"fit of {', '.join(labels)} from {fit.data.source.rsplit('/', 1)[-1]} ({fit.data.rows} rows)")
    return fig
