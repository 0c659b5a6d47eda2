"""Frame file → symbolic model → emitted code."""
