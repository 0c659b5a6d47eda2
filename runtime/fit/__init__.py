"""Fitting a vehicle's numbers from measurements (issue 21): `fit_stand` reads a thrust-stand CSV through a column
map and writes a frame with the fitted numbers and a JSON report (docs/fitting.md)."""

from __future__ import annotations

from pathlib import Path

from quadsym.runtime.errors import InputError
from quadsym.runtime.files import atomic_write_all, check_output, check_outputs
from quadsym.runtime.fit.columns import ColumnMap, StandData, detect_format, format_names, format_path, read_map
from quadsym.runtime.fit.columns import read_stand as read_stand_file
from quadsym.runtime.fit.stand import Estimate, StandFit
from quadsym.runtime.fit.stand import fit_stand as fit_stand_data
from quadsym.runtime.spec.frame import FRAMES, PAPER_FRAME, load_frame
from quadsym.runtime.spec.reader import bundled_or_path

__all__ = ["ColumnMap", "Estimate", "StandData", "StandFit", "column_map", "fit_flight", "fit_stand", "read_stand"]


def column_map(data: str | Path, format: str | None = None, columns: str | Path | None = None) -> ColumnMap:
    """The map of --columns, of --format, or of the one bundled format whose columns the file has."""
    if format is not None and columns is not None:
        raise InputError("arguments --format and --columns", "--columns", "give one of them, not both")
    if columns is not None:
        return read_map(columns)
    name = format or detect_format(data)
    if name is None:
        raise InputError(
            str(data),
            "",
            f"no column map: give --columns MAP.toml or --format NAME (known: {', '.join(format_names())})",
        )
    return read_map(format_path(name), f"--format {name}")


def read_stand(data: str | Path, format: str | None = None, columns: str | Path | None = None) -> StandData:
    return read_stand_file(data, column_map(data, format, columns))


def fit_stand(
    data: str | Path,
    out: str | Path,
    report: str | Path,
    *,
    format: str | None = None,
    columns: str | Path | None = None,
    frame: str | Path | None = None,
) -> StandFit:
    """Fit the stand file, write the frame (`frame`, default the paper's, with the fitted numbers) and the report."""
    from quadsym.runtime.fit.output import render

    out = check_output(out, "--out", (".toml",))
    report = check_output(report, "--report", (".json",))
    frame_path = bundled_or_path(frame, FRAMES) if frame is not None else PAPER_FRAME
    inputs = {"the data file": data, "the frame": frame_path, "the column map": columns}
    check_outputs({"--out": out, "--report": report}, inputs)  # before any work
    load_frame(frame_path)  # the input frame itself must be sound
    fit = fit_stand_data(read_stand(data, format, columns))
    rendered = render(fit, Path(frame_path), out, report)
    atomic_write_all(
        {
            out: lambda tmp: tmp.write_text(rendered.frame_text, encoding="utf-8"),
            report: lambda tmp: tmp.write_text(rendered.report_text, encoding="utf-8"),
        }
    )
    return fit


def flight_source(format: str, columns: str | Path | None = None):  # noqa: ANN201
    """What reads a flight log: a column map (--columns, or a bundled one such as the data-driven-dynamics
    CSV's, by --format), or None for a ULog; checked before any work."""
    from quadsym.runtime.fit.flight_map import flight_format, read_flight_map

    if columns is not None:
        return read_flight_map(columns)
    return None if format == "ulog" else flight_format(format)


def read_flight(log: str | Path, format: str, n_rotors: int, columns: str | Path | None = None):  # noqa: ANN201
    """The log in quadsym's conventions: a CSV through a column map, or a ULog through pyulog."""
    return _read(log, flight_source(format, columns), n_rotors)


def _read(log: str | Path, source: object, n_rotors: int):  # noqa: ANN202
    from quadsym.runtime.fit.flight_map import read_mapped

    if source is None:
        from quadsym.runtime.fit.ulog import read_ulog

        return read_ulog(log, n_rotors)
    return read_mapped(log, source)


def fit_flight(
    log: str | Path,
    out: str | Path,
    report: str | Path,
    *,
    frame: str | Path,
    free: list[str],
    format: str | None = None,
    columns: str | Path | None = None,
    study_out: str | Path | None = None,
    time_offset: float | None = None,
    method: str = "equation",
    loss: str = "l2",
):  # noqa: ANN201
    """Fit the free parameters of `frame` from a flight log (`format`: ulog, ddd or another bundled map; default
    ulog for a .ulg file, else ddd; or `columns`, a flight column map); write the fitted frame and the report,
    and (`study_out`) a study that flies the fitted frame with its numbers drawn from their uncertainty.
    `time_offset` (s): how much later the response comes than the logged commands; None estimates it. `method`:
    "equation" (equation error) or "output" (output error over short windows); `loss`: "l2" or "huber"."""
    import json

    from quadsym.runtime.fit import flight
    from quadsym.runtime.vehicle.vehicle import Vehicle

    if format is not None and columns is not None:
        raise InputError("arguments --format and --columns", "--columns", "give one of them, not both")
    if method not in flight.METHODS or loss not in flight.LOSSES:
        key, value = ("--method", method) if method not in flight.METHODS else ("--loss", loss)
        known = flight.METHODS if key == "--method" else flight.LOSSES
        raise InputError(f"argument {key} {value}", key, f"must be one of {', '.join(known)}")
    source = flight_source(format or ("ulog" if Path(log).suffix.lower() == ".ulg" else "ddd"), columns)
    out = check_output(out, "--out", (".toml",))
    report = check_output(report, "--report", (".json",))
    outputs = {"--out": out, "--report": report, "the report's figure": report.with_suffix(".png")}
    if study_out is not None:
        outputs["--study-out"] = check_output(study_out, "--study-out", (".toml",))
    frame_path = bundled_or_path(frame, FRAMES)
    inputs = {"the log": log, "the frame": frame_path, "the column map": columns}
    check_outputs(outputs, inputs)
    vehicle = Vehicle.load(frame_path)
    data = _read(log, source, vehicle.n_rotors)
    fit = flight.fit_flight(data, vehicle, free, offset=flight.offset_rows(data, time_offset), method=method, loss=loss)
    text = flight.fitted_frame_text(fit, Path(frame_path), out)
    body = json.dumps(flight.report(fit), indent=2, ensure_ascii=False) + "\n"
    from quadsym.runtime.plots import png_bytes
    from quadsym.runtime.plots.fit import fit_figure

    figure = png_bytes(fit_figure(fit))
    writes = {
        out: lambda tmp: tmp.write_text(text, encoding="utf-8"),
        report: lambda tmp: tmp.write_text(body, encoding="utf-8"),
        report.with_suffix(".png"): lambda tmp: tmp.write_bytes(figure),
    }
    if study_out is not None:
        from quadsym.runtime.spec.scenario import default_scenario

        scenario = default_scenario(vehicle.frame).stem
        study = flight.dispersion_text(fit, out, outputs["--study-out"], scenario)
        writes[outputs["--study-out"]] = lambda tmp: tmp.write_text(study, encoding="utf-8")
    atomic_write_all(writes)
    return fit
