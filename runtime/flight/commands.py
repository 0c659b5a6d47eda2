"""Each period's references for a law's ref group, from the scenario's [[command]]s (each held from its time) and
its [trajectory] (which sets the position laws' path and feed-forward from its start)."""

from __future__ import annotations

import math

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


def first_period(t: float, period: float, n_periods: int) -> int:
    """The first period whose start k·period is at or after t (to 1e-12 s), as a search of those starts finds it."""
    target = t - 1e-12
    k = min(max(math.ceil(target / period), 0), n_periods)
    while k > 0 and (k - 1) * period >= target:
        k -= 1
    while k < n_periods and k * period < target:
        k += 1
    return k


def references(group: Group, scenario: Scenario, n_periods: int) -> np.ndarray:
    """n_periods × NREF: each reference's value over each period, from the period's start. The commands make a few
    stretches of constant references; they are tabled once and repeated over their periods."""
    starts = [first_period(c.t, scenario.period, n_periods) for c in scenario.commands]
    edges = sorted({0, *starts} - {n_periods})
    table = np.array([[_start(name, scenario) for name in group.names]] * len(edges))
    for k, name in enumerate(group.names):
        keys = {COMMAND.get(name, ""), "altitude" if name == "z_cmd" else ""} - {""}
        for command, start in zip(scenario.commands, starts, strict=True):
            for key in keys & command.values.keys():
                table[[i for i, edge in enumerate(edges) if edge >= start], k] = command.values[key]
    refs = np.repeat(table, np.diff([*edges, n_periods]), axis=0)
    tr = scenario.trajectory
    if tr is not None:
        times = np.arange(n_periods) * scenario.period
        first = n_periods - int(np.count_nonzero(active(tr, times)))  # it sets them from its start on
        path = evaluate(tr, times[first:]).reshape(12, -1)  # x, y, z, vx, ..., jz
        for row, name in enumerate(PATH):
            if name in group:
                refs[first:, group.index(name)] = path[row]
        if tr.yaw is not None and "psi_cmd" in group:
            refs[first:, group.index("psi_cmd")] = tr.yaw
    return refs
