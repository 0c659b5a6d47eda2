"""Exports of a vehicle's generated C for other tools: FMI 2.0 FMUs (fmu.py). No SymPy: generated code only."""
