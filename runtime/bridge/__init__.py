"""Autopilots flying quadsym's compiled model over their simulator protocols: ArduPilot's JSON physics backend
(ardupilot.py). Conventions and motor orders: docs/sitl.md."""
