"""A study file: one frame, scenario and model flown many times with numbers drawn or swept (docs/studies.md).

Everything is checked here, before any run: the frame and scenario parse, every varied key names a number of
the frame or of the scenario's disturbances, and every distribution's numbers make sense."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.frame import FRAMES, Frame, parse_frame
from quadsym.runtime.spec.manifest import PRECISIONS
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.reader import Reader, bundled_or_path, read_toml
from quadsym.runtime.spec.scenario import (
    MAX_SUBSTEPS,
    RK_METHODS,
    SCENARIOS,
    Scenario,
    default_scenario,
    parse_scenario,
)

STUDIES = Path(__file__).resolve().parent.parent / "studies"
MAX_RUNS = 1_000_000
DISTRIBUTIONS = {  # name: (required numbers, optional numbers)
    "normal": (("std",), ("mean",)),
    "truncnormal": (("std", "low", "high"), ("mean",)),
    "uniform": (("low", "high"), ()),
    "lognormal": (("sigma",), ("median",)),
    "choice": (("values",), ()),
    "grid": (("values",), ()),
}
SCENARIO_SECTIONS = ("wind", "gust", "turbulence")  # what a study may vary of a scenario: its air
STRUCTURAL = ("spin", "axis")  # rotor keys that change the generated code, not its parameters
METRICS = ("table2", "altitude", "settling", "rotors", "battery", "crash")
TOP_KEYS = ("name", "frame", "scenario", "model", "runs", "seed", "method", "substeps", "precision", "vary",
            "metrics", "keep", "correlation")  # fmt: skip
CORRELATED = ("normal", "truncnormal")  # the distributions a [correlation] may join


@dataclass(frozen=True)
class Vary:
    """One [[vary]] table: a key of the frame or scenario file, its distribution and numbers (vectors where the
    key holds a vector: one draw per component)."""

    key: str
    target: str  # "frame" or "scenario"
    dist: str
    numbers: dict[str, Any]
    nominal: tuple[float, ...]  # the key's value in the file
    column: str  # its name in runs.parquet (dots and brackets as underscores)

    @property
    def size(self) -> int:
        return len(self.nominal)


@dataclass(frozen=True)
class Keep:
    percentiles: tuple[float, ...] = (5.0, 50.0, 95.0)
    sample: float = 0.1  # s between envelope samples
    runs: tuple[int, ...] = ()  # whose whole trajectories are written


@dataclass(frozen=True)
class Correlation:
    """[correlation]: the listed [[vary]] keys drawn jointly, their normal scores correlated as the matrix says (a
    Gaussian copula: each key keeps its own distribution)."""

    keys: tuple[str, ...]
    matrix: tuple[tuple[float, ...], ...]


@dataclass(frozen=True)
class Study:
    name: str
    source: str
    frame_data: dict[str, Any]
    frame_source: str
    frame: Frame
    scenario_data: dict[str, Any]
    scenario_source: str
    scenario: Scenario
    variant: Variant
    runs: int  # per grid point
    seed: int
    varies: tuple[Vary, ...]
    windows: tuple[tuple[float, float], ...]
    metrics: tuple[str, ...]
    keep: Keep
    method: str | None = None  # the compiled loop's Runge–Kutta method (default: the scenario's)
    substeps: int | None = None
    correlation: Correlation | None = None
    precision: str = "double"  # the batch kernel's real type (PRECISIONS)

    @property
    def grid(self) -> list[Vary]:
        return [v for v in self.varies if v.dist == "grid"]

    @property
    def grid_points(self) -> int:
        return math.prod(len(v.numbers["values"]) for v in self.grid)

    @property
    def total_runs(self) -> int:
        return self.runs * self.grid_points

    @cached_property
    def digest(self) -> str:
        """What the results depend on: the study as parsed (not its name or comments), the frame and scenario files'
        contents, and the code that flies and measures the runs (the generator's sources, the runtime's flight and
        study packages, the version)."""
        from quadsym.runtime import __version__
        from quadsym.runtime.vehicle.vehicle import generator_digest

        code = hashlib.sha256(generator_digest().encode())
        for package in ("flight", "study"):
            for path in sorted((Path(__file__).resolve().parent.parent / package).glob("*.py")):
                code.update(path.name.encode() + b"\0" + path.read_bytes())
        payload = {
            "study": [self.variant.value, self.runs, self.seed, self.varies, self.windows, self.metrics, self.keep,
                      self.method, self.substeps] + ([self.correlation] if self.correlation else [])
                     + ([self.precision] if self.precision != "double" else []),
            "frame": self.frame_data,
            "scenario": self.scenario_data,
            "version": __version__,
            "code": code.hexdigest(),
        }  # fmt: skip
        text = json.dumps(
            payload, sort_keys=True, default=lambda o: dataclasses.asdict(o) if dataclasses.is_dataclass(o) else str(o)
        )
        return hashlib.sha256(text.encode()).hexdigest()


def load_study(path: str | Path) -> Study:
    path = bundled_or_path(path, STUDIES)
    data, _ = read_toml(path)
    return parse_study(data, str(path))


def _resolve(value: str, folder: Path, bundled: Path) -> Path:
    candidate = folder / value
    return candidate if candidate.suffix == ".toml" and candidate.exists() else bundled_or_path(value, bundled)


def parse_study(data: dict[str, Any], source: str) -> Study:
    r = Reader(source)
    r.no_unknown(data, TOP_KEYS)
    name = r.name(data, "name", Path(source).stem)
    folder = Path(source).parent
    if "scenario" in data:
        scenario_path = _resolve(_text(r, data, "scenario", ""), folder, SCENARIOS)
        scenario_data, scenario = _scenario(r, scenario_path)
        frame_path = _resolve(_text(r, data, "frame", scenario.frame or "paper"), folder, FRAMES)
        frame_data, frame = _frame(r, frame_path)
    else:
        frame_path = _resolve(_text(r, data, "frame", "paper"), folder, FRAMES)
        frame_data, frame = _frame(r, frame_path)
        scenario_path = default_scenario(frame)
        scenario_data, scenario = _scenario(r, scenario_path)
    if scenario.events:
        raise r.fail("scenario", f"{scenario_path} has [[event]]s, which studies do not fly yet")
    model = r.choice(data, "model", "", [v.value for v in Variant], "full")
    runs = r.integer(data, "runs", "", 1, MAX_RUNS)
    seed = r.integer(data, "seed", "", 0, 2**63 - 1)
    method = r.choice(data, "method", "", RK_METHODS, scenario.method)
    substeps = r.integer(data, "substeps", "", 1, MAX_SUBSTEPS, default=scenario.substeps)
    precision = r.choice(data, "precision", "", PRECISIONS, "double")
    varies = tuple(
        _vary(r, table, n, frame_data, scenario_data)
        for n, table in enumerate(r.tables(data, "vary", ("key", "dist", *_all_numbers())))
    )
    columns = [v.column for v in varies]
    if len(set(columns)) != len(columns):
        raise r.fail("vary", "a key is varied twice")
    windows, metrics = _metrics(r, data, scenario)
    keep = _keep(r, data, scenario, runs * math.prod(len(v.numbers["values"]) for v in varies if v.dist == "grid"))
    correlation = _correlation(r, data, varies)
    study = Study(
        name, source, frame_data, str(frame_path), frame, scenario_data, str(scenario_path), scenario,
        Variant(model), runs, seed, varies, windows, metrics, keep, method, substeps, correlation, precision,
    )  # fmt: skip
    if study.total_runs > MAX_RUNS:
        raise r.fail("runs", f"runs × grid points = {study.total_runs} is more than {MAX_RUNS}")
    check_precision(study)
    return study


FLOAT_PERIODS = 2**24  # a float holds every whole number up to here: the batch's status, the period a run failed


def check_precision(study: Study) -> None:
    """A single-precision study's flights short enough that the period a run failed in comes back exact."""
    periods = study.scenario.duration / study.scenario.period
    if study.precision == "float" and periods > FLOAT_PERIODS:
        raise InputError(
            study.source,
            "precision",
            f"float flies at most {FLOAT_PERIODS:,} controller periods a run (the scenario has {periods:,.0f}); use"
            ' "double"',
        )


def _correlation(r: Reader, data: dict[str, Any], varies: tuple[Vary, ...]) -> Correlation | None:
    """[correlation] keys = [...], matrix = [[...], ...]: symmetric, unit diagonal, positive definite; each key a
    one-number [[vary]] of a normal or truncated normal."""
    if "correlation" not in data:
        return None
    table = r.table(data, "correlation", ("keys", "matrix"))
    keys = table.get("keys")
    if not isinstance(keys, list) or len(keys) < 2 or not all(isinstance(k, str) for k in keys):
        raise r.fail("correlation.keys", "must list two or more [[vary]] keys")
    by_key = {v.key: v for v in varies}
    for k in keys:
        v = by_key.get(k)
        if v is None or v.dist not in CORRELATED or v.size != 1:
            why = "is not varied" if v is None else f"is a {v.dist} of {v.size} numbers"
            raise r.fail("correlation.keys", f"{k!r} {why}: each must be one number drawn normal or truncnormal")
    if len(set(keys)) != len(keys):
        raise r.fail("correlation.keys", "a key is listed twice")
    matrix = table.get("matrix")
    n = len(keys)
    rows_ok = isinstance(matrix, list) and all(isinstance(row, list) and len(row) == n for row in matrix)
    if not rows_ok or len(matrix) != n:
        raise r.fail("correlation.matrix", f"must be {n} rows of {n} numbers, one per key")
    m = np.array([[r.real(x, "correlation.matrix") for x in row] for row in matrix])
    if not np.allclose(m, m.T, rtol=0, atol=1e-12) or not np.allclose(np.diag(m), 1.0, rtol=0, atol=1e-12):
        raise r.fail("correlation.matrix", "must be symmetric with ones on its diagonal")
    if np.abs(m).max() > 1 or np.linalg.eigvalsh(m).min() <= 1e-12:
        raise r.fail("correlation.matrix", "is not a correlation matrix (not positive definite)")
    return Correlation(tuple(keys), tuple(tuple(float(x) for x in row) for row in m))


def _scenario(r: Reader, path: Path) -> tuple[dict[str, Any], Scenario]:
    return _nested(r, "scenario", path, lambda data, raw: parse_scenario(data, str(path)))


def _frame(r: Reader, path: Path) -> tuple[dict[str, Any], Frame]:
    return _nested(r, "frame", path, lambda data, raw: parse_frame(data, str(path), hashlib.sha256(raw).hexdigest()))


def _nested(
    r: Reader, key: str, path: Path, parse: Callable[[dict[str, Any], bytes], Any]
) -> tuple[dict[str, Any], Any]:
    """The study's frame or scenario file, read and parsed; its own error becomes one of the study's key."""
    try:
        data, raw = read_toml(path)
        return data, parse(data, raw)
    except InputError as exc:
        raise r.fail(key, f"{path} is broken: {exc.key or 'file'}: {exc.problem}") from None


def _text(r: Reader, data: dict[str, Any], key: str, default: str) -> str:
    value = data.get(key, default)
    if not isinstance(value, str) or not value:
        raise r.fail(key, f"must be a bundled name or a path (got {value!r})")
    return value


def _all_numbers() -> tuple[str, ...]:
    return tuple(dict.fromkeys(k for req, opt in DISTRIBUTIONS.values() for k in (*req, *opt)))


# ---- varied keys ---------------------------------------------------------------------------------------------


def split_key(key: str) -> list[str | int]:
    """`payload[0].position` → ["payload", 0, "position"]."""
    parts: list[str | int] = []
    for piece in key.split("."):
        name, _, rest = piece.partition("[")
        if not name:
            raise ValueError(f"empty name in {key!r}")
        parts.append(name)
        while rest:
            index, close, rest = rest.partition("]")
            if not close or not index.isdigit():
                raise ValueError(f"bad index in {key!r}")
            parts.append(int(index))
            rest = rest.removeprefix("[")
    return parts


def get_key(data: dict[str, Any], parts: list[str | int]) -> Any:
    node: Any = data
    for part in parts:
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyError(part)
        elif not isinstance(node, dict) or part not in node:
            raise KeyError(part)
        node = node[part]
    return node


def set_key(data: dict[str, Any], parts: list[str | int], value: Any) -> dict[str, Any]:
    """data with the key set: the tables and lists on its path copied, the rest shared (the parsers only read)."""
    out = dict(data)
    node: Any = out
    for part in parts[:-1]:
        child = node[part]
        node[part] = child = dict(child) if isinstance(child, dict) else list(child)
        node = child
    node[parts[-1]] = value
    return out


def _numeric(value: Any) -> tuple[float, ...] | None:
    def real(v: Any) -> bool:
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    if real(value):
        return (float(value),)
    if isinstance(value, list) and value and all(real(v) for v in value):
        return tuple(float(v) for v in value)
    return None


def _vary(r: Reader, table: dict[str, Any], n: int, frame: dict[str, Any], scenario: dict[str, Any]) -> Vary:
    where = f"vary[{n + 1}]"
    key = table.get("key")
    if not isinstance(key, str):
        raise r.fail(f"{where}.key", f"must be a dotted key such as body.mass (got {key!r})")
    try:
        parts = split_key(key)
    except ValueError as exc:
        raise r.fail(f"{where}.key", str(exc)) from None
    target = "scenario" if parts[0] in SCENARIO_SECTIONS else "frame"
    if parts[-1] in STRUCTURAL:
        raise r.fail(f"{where}.key", f"{key} changes the generated code's structure; vary numbers, not the layout")
    if parts == ["turbulence", "seed"]:
        raise r.fail(
            f"{where}.key",
            "each run flies its own turbulence seed, drawn from the study's seed (column turbulence_seed), which"
            " would replace the varied one: vary the study's seed instead",
        )
    try:
        value = get_key(frame if target == "frame" else scenario, parts)
    except KeyError:
        raise r.fail(f"{where}.key", f"{key} names nothing in the {target} file") from None
    nominal = _numeric(value)
    if nominal is None:
        raise r.fail(f"{where}.key", f"{key} is not a number or a list of numbers in the {target} file")
    dist = table.get("dist")
    if dist not in DISTRIBUTIONS:
        raise r.fail(f"{where}.dist", f"must be one of {', '.join(DISTRIBUTIONS)} (got {dist!r})")
    required, optional = DISTRIBUTIONS[dist]
    r.no_unknown(table, ("key", "dist", *required, *optional), where)
    numbers = {k: table[k] for k in (*required, *optional) if k in table}
    for k in required:
        if k not in numbers:
            raise r.fail(f"{where}.{k}", f"is required for dist = {dist!r}")
    numbers = _check_numbers(r, where, dist, numbers, len(nominal))
    if dist == "lognormal" and "median" not in numbers and min(nominal) <= 0:
        raise r.fail(
            f"{where}.median",
            f"defaults to {key}'s value in the {target} file, {min(nominal):g}, and must be positive: give a median",
        )
    column = key.replace("[", "_").replace("]", "").replace(".", "_")
    return Vary(key, target, dist, numbers, nominal, column)


def _check_numbers(r: Reader, where: str, dist: str, numbers: dict[str, Any], size: int) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, value in numbers.items():
        if k == "values":
            if not isinstance(value, list) or not value:
                raise r.fail(f"{where}.values", "must be a non-empty list")
            rows = [_numeric(v) if size > 1 else _numeric(v) for v in value]
            if any(row is None or len(row) != size for row in rows):
                raise r.fail(f"{where}.values", f"each value must be {'a number' if size == 1 else f'{size} numbers'}")
            out[k] = [list(row) for row in rows]  # type: ignore[arg-type]
            continue
        row = _numeric(value)
        if row is None or len(row) not in (1, size):
            raise r.fail(f"{where}.{k}", f"must be a finite number{'' if size == 1 else f' or {size} numbers'}")
        out[k] = list(row) * (size if len(row) == 1 else 1)
    for k in ("std", "sigma"):
        if k in out and min(out[k]) < 0:
            raise r.fail(f"{where}.{k}", f"must not be negative (got {min(out[k])})")
    if "low" in out and any(lo >= hi for lo, hi in zip(out["low"], out["high"], strict=True)):
        raise r.fail(f"{where}.low", "must be below high")
    if "median" in out and min(out["median"]) <= 0:
        raise r.fail(f"{where}.median", "must be positive")
    return out


# ---- what to compute and keep -----------------------------------------------------------------------------------


def _metrics(
    r: Reader, data: dict[str, Any], scenario: Scenario
) -> tuple[tuple[tuple[float, float], ...], tuple[str, ...]]:
    table = r.table(data, "metrics", ("windows", "compute"), required=False)
    default = ((11.0, 15.0),) if scenario.duration >= 15.0 else ((0.0, scenario.duration),)
    windows = table.get("windows", [list(w) for w in default])
    if not isinstance(windows, list) or not windows:
        raise r.fail("metrics.windows", "must be a list of [start, end] pairs in seconds")
    out = []
    for w in windows:
        pair = _numeric(w)
        if pair is None or len(pair) != 2 or not 0 <= pair[0] < pair[1] <= scenario.duration:
            raise r.fail("metrics.windows", f"each window must be [start, end] within [0, {scenario.duration:g}] s")
        out.append((pair[0], pair[1]))
    compute = table.get("compute", list(METRICS))
    if not isinstance(compute, list) or any(m not in METRICS for m in compute):
        raise r.fail("metrics.compute", f"must be a list of {', '.join(METRICS)}")
    return tuple(out), tuple(compute)


def _keep(r: Reader, data: dict[str, Any], scenario: Scenario, total: int) -> Keep:
    table = r.table(data, "keep", ("percentiles", "sample", "runs"), required=False)
    percentiles = _numeric(table.get("percentiles", [5.0, 50.0, 95.0]))
    if percentiles is None or any(not 0 <= q <= 100 for q in percentiles):
        raise r.fail("keep.percentiles", "must be numbers in [0, 100]")
    sample = r.number(table, "sample", "keep", default=0.1)
    stride = sample / scenario.sample
    if sample <= 0 or abs(stride - round(stride)) > 1e-9 or round(stride) < 1:
        raise r.fail("keep.sample", f"must be a whole multiple of the scenario's sample {scenario.sample:g} s")
    runs = table.get("runs", [])
    if not isinstance(runs, list) or any(
        not isinstance(k, int) or isinstance(k, bool) or not 0 <= k < total for k in runs
    ):
        raise r.fail("keep.runs", f"must be a list of run numbers in [0, {total - 1}]")
    return Keep(tuple(percentiles), sample, tuple(sorted(set(runs))))
