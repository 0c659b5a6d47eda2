"""A study's results folder (docs/studies.md, "Results"): `study.json` first, then one chunk of runs at a time, each
written whole (a temporary file, then a rename) and stamped with the study's digest; at the end `runs.parquet`,
`envelopes.parquet`, `summary.json` and `report.png`.

A rerun of the same study skips the chunks already written; a folder of another study is refused, and a chunk
whose stamp or shape is not this study's is flown again rather than trusted."""

from __future__ import annotations

import contextlib
import hashlib
import json
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import atomic_write, atomic_write_text
from quadsym.runtime.study.runs import Batch

CHUNK = 64  # runs per chunk: the unit of writing and of what Ctrl-C can lose; two of sweep's tasks, no lane idle
DIGEST_KEY = b"quadsym.study.digest"


class Store:
    def __init__(self, folder: str | Path, digest: str, source: str, total: int, n_samples: int, channels: int) -> None:
        self.folder, self.digest, self.source = Path(folder), digest, source
        self.total, self.n_samples, self.channels = total, n_samples, channels
        self.created = False  # whether claim() made the folder

    # ---- the folder ----------------------------------------------------------------------------------------------

    @property
    def record(self) -> Path:
        return self.folder / "study.json"

    def claim(self, meta: dict[str, object]) -> None:
        """Make the folder this study's, or refuse one that belongs to another study (or to nothing we wrote)."""
        for sub in ("chunks", "trajectories"):
            if (self.folder / sub).exists() and not (self.folder / sub).is_dir():
                problem = f"{self.folder / sub} is a file, not a folder: remove it or choose another --out"
                raise InputError(self.source, "--out", problem)
        if self.record.exists():
            try:
                found = json.loads(self.record.read_text()).get("digest")
            except (OSError, ValueError):
                found = None
            if found != self.digest:
                raise InputError(
                    self.source,
                    "--out",
                    f"{self.folder} holds the results of a different study (or a changed one): choose another"
                    " --out or remove it",
                )
            return
        if self.folder.exists() and any(self.folder.iterdir()):
            raise InputError(
                self.source, "--out", f"{self.folder} is not empty and holds no study: choose another --out"
            )
        self.created = not self.folder.exists()
        atomic_write_text(self.record, json.dumps({"digest": self.digest, **meta}, indent=2))

    def discard(self) -> None:
        """Remove what this study wrote here, for a study refused while flying (a bad draw): its results can never
        be finished, and the corrected study must find the folder free. Only the files of a study's layout go."""
        for sub, pattern in (
            ("chunks", "runs_*"),
            ("chunks", ".runs_*.part"),
            ("trajectories", "run_*.parquet"),
            ("trajectories", ".run_*.part"),
        ):
            for path in (self.folder / sub).glob(pattern):
                path.unlink(missing_ok=True)
        for sub in ("chunks", "trajectories"):
            with contextlib.suppress(OSError):  # only where empty
                (self.folder / sub).rmdir()
        self.record.unlink(missing_ok=True)
        if self.created:
            with contextlib.suppress(OSError):
                self.folder.rmdir()

    def chunks(self) -> list[list[int]]:
        return [list(range(s, min(s + CHUNK, self.total))) for s in range(0, self.total, CHUNK)]

    def _paths(self, first: int) -> tuple[Path, Path]:
        base = self.folder / "chunks" / f"runs_{first:07d}"
        return base.with_suffix(".parquet"), base.with_suffix(".npy")

    def _sums(self, first: int) -> Path:
        """The chunk's record of its files' sha256, written last: it marks the chunk done."""
        return self.folder / "chunks" / f"runs_{first:07d}.sha256.json"

    def _trajectory(self, run: int) -> Path:
        return self.folder / "trajectories" / f"run_{run:07d}.parquet"

    def done(self, runs: list[int]) -> bool:
        """Whether a chunk is on disk whole, stamped with this study's digest, and every file of it (table,
        envelopes, kept trajectories) has the sha256 recorded when it was written: a chunk whose data were
        changed or damaged since is flown again, not trusted."""
        table_path, env_path = self._paths(runs[0])
        try:
            record = json.loads(self._sums(runs[0]).read_text())
            files = record["files"]
            ours = {table_path.name, env_path.name} | {self._trajectory(r).name for r in runs}
            if record.get("digest") != self.digest or not {table_path.name, env_path.name} <= set(files) <= ours:
                return False
            for name, digest in files.items():
                path = self.folder / ("trajectories" if name.startswith("run_") else "chunks") / name
                if sha256(path) != digest:
                    return False
            meta = pq.read_metadata(table_path)
            stamp = (meta.metadata or {}).get(DIGEST_KEY, b"").decode()
            envelopes = np.load(env_path, mmap_mode="r")
        except (OSError, ValueError, KeyError, TypeError, AttributeError, pa.ArrowInvalid):
            return False
        return (
            stamp == self.digest and meta.num_rows == len(runs) and envelopes.shape[:2] == (len(runs), self.n_samples)
        )

    # ---- writing ------------------------------------------------------------------------------------------------

    def write(self, batch: Batch, columns: list[str]) -> None:
        """The kept trajectories, then the envelopes, then the table, then the record of their sha256 last: the
        record marks the chunk done."""
        written = []
        for run, trajectory in batch.kept.items():
            table = pa.table({name: trajectory[:, k] for k, name in enumerate(columns)})
            written.append(self._parquet(table, self._trajectory(run)))
        table_path, env_path = self._paths(batch.runs[0])
        written.append(atomic_write(env_path, lambda tmp: np.save(tmp.open("wb"), batch.envelopes)))
        written.append(self._parquet(rows_table(batch.rows), table_path))
        sums = {"digest": self.digest, "files": {path.name: sha256(path) for path in written}}
        atomic_write_text(self._sums(batch.runs[0]), json.dumps(sums, indent=2))

    def _parquet(self, table: pa.Table, path: Path) -> Path:
        stamped = table.replace_schema_metadata({DIGEST_KEY: self.digest.encode()})
        return atomic_write(path, lambda tmp: pq.write_table(stamped, tmp))

    # ---- reading back ---------------------------------------------------------------------------------------------

    def runs_table(self) -> pa.Table:
        tables = [pq.read_table(self._paths(c[0])[0]) for c in self.chunks()]
        return pa.concat_tables(tables, promote_options="default").sort_by("run")

    def envelopes(self) -> np.ndarray:
        return np.concatenate([np.load(self._paths(c[0])[1]) for c in self.chunks()])

    def write_tables(self, runs: pa.Table, envelopes: pa.Table) -> None:
        """runs.parquet and envelopes.parquet: written before the report is drawn, so that no report loses them."""
        self._parquet(runs, self.folder / "runs.parquet")
        self._parquet(envelopes, self.folder / "envelopes.parquet")

    def finish(self, summary: dict[str, object], report: bytes | None) -> None:
        """report.png (or, where it could not be drawn, no stale one), then summary.json last."""
        if report is None:
            (self.folder / "report.png").unlink(missing_ok=True)
        else:
            atomic_write(self.folder / "report.png", lambda tmp: tmp.write_bytes(report))
        atomic_write_text(self.folder / "summary.json", json.dumps(summary, indent=2, default=float))


def rows_table(rows: Iterable[dict[str, float]]) -> pa.Table:
    """Rows with possibly different keys (a failed run has no metrics) as one table, NaN where a row has none."""
    rows = list(rows)
    names = list(dict.fromkeys(k for row in rows for k in row))
    integers = {"run", "turbulence_seed"}
    data = {
        name: pa.array([int(row[name]) for row in rows], type=pa.int64())
        if name in integers
        else pa.array([row.get(name, np.nan) for row in rows], type=pa.float64())
        for name in names
    }
    return pa.table(data)


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()
