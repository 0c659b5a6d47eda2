"""Benchmarks: `python -m benchmarks` prints every figure, measured side by side in one run."""
