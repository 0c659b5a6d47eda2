"""Each period's references for a law's ref group, from the scenario's [[command]]s (each held from its time) and
its [trajectory] (which sets the position laws' path and feed-forward from its start)."""

from __future__ import annotations

import numpy as np

from quadsym.runtime.flight.trajectory import active, evaluate
from quadsym.runtime.spec.quantities import Group
from quadsym.runtime.spec.scenario import Scenario

# the command key each reference follows, where its name differs from the key ("altitude" sets z_cmd too)
COMMAND = {
    "altitude_cmd": "altitude",
    "phi_cmd": "roll",
    "theta_cmd": "pitch",
    "psi_cmd": "yaw",
    "x_cmd": "x",
    "y_cmd": "y",
    "z_cmd": "z",
    "vx_cmd": "vx",
    "vy_cmd": "vy",
    "vz_cmd": "vz",
}
PATH = ("x_cmd", "y_cmd", "z_cmd", "vx_cmd", "vy_cmd", "vz_cmd", "ax_cmd", "ay_cmd", "az_cmd", "jx_cmd", "jy_cmd",
        "jz_cmd")  # fmt: skip


def _start(name: str, scenario: Scenario) -> float:
    x, y, z = scenario.position
    return {"altitude_cmd": z, "x_cmd": x, "y_cmd": y, "z_cmd": z, "psi_cmd": scenario.yaw}.get(name, 0.0)


def references(group: Group, scenario: Scenario, n_periods: int) -> np.ndarray:
    """n_periods × NREF: each reference's value over each period, from the period's start."""
    times = np.arange(n_periods) * scenario.period
    refs = np.zeros((n_periods, len(group)))
    for k, name in enumerate(group.names):
        refs[:, k] = _start(name, scenario)
        keys = {COMMAND.get(name, ""), "altitude" if name == "z_cmd" else ""} - {""}
        for command in scenario.commands:
            for key in keys & command.values.keys():
                start = int(np.searchsorted(times, command.t - 1e-12))  # the first period with times >= t (sorted)
                refs[start:, k] = command.values[key]
    tr = scenario.trajectory
    if tr is not None:
        on = active(tr, times)
        path = evaluate(tr, times).reshape(12, -1)  # x, y, z, vx, ..., jz
        for row, name in enumerate(PATH):
            if name in group:
                refs[on, group.index(name)] = path[row, on]
        if tr.yaw is not None and "psi_cmd" in group:
            refs[on, group.index("psi_cmd")] = tr.yaw
    return refs
