"""Figures, drawn with matplotlib's Agg backend and written whole or not at all."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from quadsym.runtime.files import atomic_write  # noqa: E402


def save(fig: plt.Figure, path: str | Path) -> Path:
    try:
        return atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format=Path(path).suffix[1:]))
    finally:
        plt.close(fig)


def png_bytes(fig: plt.Figure) -> bytes:
    """The figure as PNG bytes, for outputs written together with others; the figure is closed."""
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png", dpi=110)
        return buffer.getvalue()
    finally:
        plt.close(fig)
