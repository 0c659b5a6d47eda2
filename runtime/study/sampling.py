"""Each run's numbers, from the study's seed and the run's index alone (docs/studies.md, "Reproducible").

Run i draws from numpy's Generator on SeedSequence(seed, spawn_key=(i,)), the i-th child of
SeedSequence(seed).spawn: what run i gets does not depend on which worker runs it, nor on which other runs
that worker runs. Its draws come in the order of the [[vary]] tables, then its turbulence seed."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from scipy.stats import truncnorm

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.frame import Frame, parse_frame
from quadsym.runtime.spec.scenario import Scenario, parse_scenario
from quadsym.runtime.spec.study import Study, Vary, get_key, set_key, split_key


@dataclass(frozen=True)
class Draw:
    """Run i's values of every varied key (vectors as tuples) and its turbulence seed."""

    run: int
    values: dict[str, tuple[float, ...]]
    turbulence_seed: int | None


def generator(study: Study, run: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(study.seed, spawn_key=(run,)))


def _draw(v: Vary, rng: np.random.Generator) -> tuple[float, ...]:
    n, k = v.size, v.numbers
    if v.dist == "normal":
        return tuple(rng.normal(k.get("mean", v.nominal), k["std"], n))
    if v.dist == "truncnormal":  # its uniform numbers; truncnormal() maps them, for many runs at once
        return tuple(rng.random(n))
    if v.dist == "uniform":
        return tuple(rng.uniform(k["low"], k["high"], n))
    if v.dist == "lognormal":
        return tuple(np.array(k.get("median", v.nominal)) * np.exp(rng.normal(0.0, k["sigma"], n)))
    if v.dist == "choice":
        return tuple(k["values"][int(rng.integers(len(k["values"])))])
    raise ValueError(v.dist)


def truncnormal(v: Vary, u: np.ndarray) -> np.ndarray:
    """Uniform numbers (runs × size) through the inverse CDF of the normal over [low, high]: scipy's, exact in the
    tails; one call for every run of a chunk (scipy's per-call cost is most of a run's draw)."""
    k = v.numbers
    mean, std = np.array(k.get("mean", v.nominal)), np.array(k["std"])
    low, high = np.array(k["low"]), np.array(k["high"])
    safe = np.where(std > 0, std, 1.0)
    drawn = np.clip(truncnorm.ppf(u, (low - mean) / safe, (high - mean) / safe, loc=mean, scale=safe), low, high)
    return np.where(std > 0, drawn, np.clip(mean, low, high))


def grid_values(study: Study, run: int) -> dict[str, tuple[float, ...]]:
    """The grid point of run i: runs come grid point by grid point, `runs` of each."""
    grid = study.grid
    if not grid:
        return {}
    point = np.unravel_index(run // study.runs, [len(v.numbers["values"]) for v in grid])  # the product's order
    return {v.key: tuple(v.numbers["values"][j]) for v, j in zip(grid, point, strict=True)}


def draws(study: Study, runs: list[int]) -> list[Draw]:
    """The draws of the runs: each run's numbers from its own generator, in the order of the [[vary]] tables;
    the truncated normals mapped from their uniform numbers for all the runs together."""
    out = []
    for run in runs:
        rng = generator(study, run)
        values = grid_values(study, run)
        for v in study.varies:
            if v.dist != "grid":
                values[v.key] = _draw(v, rng)
        seed = int(rng.integers(0, 2**63 - 1)) if study.scenario.turbulence is not None else None
        out.append(Draw(run, values, seed))
    if study.correlation is not None and out:
        correlate(study, out)
    for v in study.varies:
        if v.dist == "truncnormal" and out:
            mapped = truncnormal(v, np.array([d.values[v.key] for d in out]))
            for d, row in zip(out, mapped, strict=True):
                d.values[v.key] = tuple(row)
    return out


def correlate(study: Study, out: list[Draw]) -> None:
    """[correlation] as a Gaussian copula: each listed key's draw as its normal score z (a normal's standardised
    value, a truncated normal's uniform number through Φ⁻¹), the scores of each run multiplied by the matrix's
    Cholesky factor, and mapped back; each key keeps its own distribution, the normals their correlation."""
    from scipy.stats import norm

    c = study.correlation
    assert c is not None
    varies = {v.key: v for v in study.varies}
    factor = np.linalg.cholesky(np.array(c.matrix))
    scores = np.empty((len(out), len(c.keys)))
    for j, key in enumerate(c.keys):
        values = np.array([d.values[key][0] for d in out])
        if varies[key].dist == "normal":
            mean, std = _normal(varies[key])
            scores[:, j] = (values - mean) / std if std > 0 else 0.0  # a constant key: its mean
        else:
            scores[:, j] = norm.ppf(values)
    joint = scores @ factor.T
    for j, key in enumerate(c.keys):
        if varies[key].dist == "normal":
            mean, std = _normal(varies[key])
            mapped = mean + std * joint[:, j]
        else:
            mapped = norm.cdf(joint[:, j])
        for d, value in zip(out, mapped, strict=True):
            d.values[key] = (float(value),)


def _normal(v: Vary) -> tuple[float, float]:
    """A one-number normal key's mean and σ."""
    return float(np.ravel(v.numbers.get("mean", v.nominal))[0]), float(np.ravel(v.numbers["std"])[0])


def draw(study: Study, run: int) -> Draw:
    return draws(study, [run])[0]


def _apply(data: dict[str, Any], varies: list[Vary], values: dict[str, tuple[float, ...]]) -> dict[str, Any]:
    """The file's data with each varied key set to the run's value (a number where the file has one)."""
    for v in varies:
        parts, value = split_key(v.key), values[v.key]
        data = set_key(data, parts, list(value) if isinstance(get_key(data, parts), list) else value[0])
    return data


def run_frame(study: Study, d: Draw) -> Frame:
    """The frame of run i: the study's frame file with its values; a drawn value out of the frame's bounds is an
    error of the study, naming the run."""
    varies = [v for v in study.varies if v.target == "frame"]
    if not varies:
        return study.frame
    data = _apply(study.frame_data, varies, d.values)
    try:
        return parse_frame(data, study.frame_source, study.frame.sha256)
    except InputError as exc:
        raise InputError(
            study.source, "vary", f"run {d.run} drew a frame that does not hold: {exc.key}: {exc.problem}"
        ) from None


def run_scenario(study: Study, d: Draw) -> Scenario:
    """The scenario of run i: its air with the run's values, its turbulence with the run's seed."""
    varies = [v for v in study.varies if v.target == "scenario"]
    base = study.scenario
    if not varies and d.turbulence_seed is not None and base.turbulence is not None:  # the seed alone: no parse
        return replace(base, turbulence=replace(base.turbulence, seed=d.turbulence_seed))
    data = _apply(study.scenario_data, varies, d.values) if varies else study.scenario_data
    if d.turbulence_seed is not None:
        data = set_key(data, ["turbulence", "seed"], d.turbulence_seed)
    if data is study.scenario_data:
        return study.scenario
    try:
        return parse_scenario(data, study.scenario_source)
    except InputError as exc:
        raise InputError(
            study.source, "vary", f"run {d.run} drew a scenario that does not hold: {exc.key}: {exc.problem}"
        ) from None
