"""Frame file → symbolic model → emitted code."""

__version__ = "0.1.0"
