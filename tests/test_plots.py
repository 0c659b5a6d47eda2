"""The figures a user reads (issue 19, "What the new user missed", plots): each test reads the matplotlib Figure a
plotting function builds (its axes, lines, labels, limits, legends and patches), not an image."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from matplotlib.colors import to_hex
from matplotlib.patches import Rectangle
from matplotlib.transforms import Bbox
from test_study import SHORT_SCENARIO

from quadsym.runtime.flight.results import Flight
from quadsym.runtime.flight.simulate import simulate
from quadsym.runtime.plots import flight as plots
from quadsym.runtime.plots import plt
from quadsym.runtime.plots import study as study_plots
from quadsym.runtime.plots import verify as verify_plots
from quadsym.runtime.spec.frame import Frame, load_frame
from quadsym.runtime.spec.mass import mass_properties, origin
from quadsym.runtime.spec.options import Variant
from quadsym.runtime.spec.scenario import Scenario, load_scenario
from quadsym.runtime.spec.study import load_study
from quadsym.runtime.vehicle.vehicle import Vehicle


@pytest.fixture(scope="module")
def gust() -> tuple[Frame, Scenario, Flight]:
    """The gust scenario's first 9.5 s on the Hummingbird (wind, its gust at 7–9 s, a battery; it drifts some 35 m
    east while it climbs to 5 m)."""
    frame, scenario = load_frame("hummingbird"), load_scenario("gust")
    return frame, scenario, simulate(Vehicle.load(frame, Variant("full")), scenario, 9.5)


@pytest.fixture
def figures() -> Iterator[list[plt.Figure]]:
    """Figures a test built, closed after it."""
    made: list[plt.Figure] = []
    yield made
    for fig in made:
        plt.close(fig)


def _drawn(fig: plt.Figure) -> object:
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _by_ylabel(fig: plt.Figure, start: str) -> plt.Axes:
    return next(ax for ax in fig.axes if ax.get_ylabel().startswith(start))


def _overlap(a: Bbox, b: Bbox) -> bool:
    return a.x0 < b.x1 - 0.5 and b.x0 < a.x1 - 0.5 and a.y0 < b.y1 - 0.5 and b.y0 < a.y1 - 0.5


# ---- the flight plot ---------------------------------------------------------------------------------------------


def test_every_rotor_line_is_distinguishable_where_the_speeds_coincide(figures: list[plt.Figure]) -> None:
    """Twelve rotors at one speed (as ω1 and ω3 of a symmetric quad): each line its own colour and dash pair and its
    own marker, the markers placed at different samples, and a legend naming every rotor outside the data."""
    fig, ax = plt.subplots()
    figures.append(fig)
    t = np.linspace(0.0, 10.0, 1001)
    plots.rotor_lines(ax, t, np.tile(np.sin(t)[:, None], (1, 12)), "ω")
    lines = ax.get_lines()
    assert len(lines) == 12
    assert len({(to_hex(line.get_color()), line.get_linestyle()) for line in lines}) == 12
    assert all(line.get_marker() not in ("None", "", " ", None) for line in lines)
    starts = {line.get_markevery()[0] for line in lines}
    assert len(starts) == 12  # identical lines show every rotor's markers, at different times
    assert [text.get_text() for text in ax.get_legend().get_texts()] == [f"ω{k}" for k in range(1, 13)]
    renderer = _drawn(fig)
    assert not _overlap(ax.get_legend().get_window_extent(renderer), ax.get_window_extent(renderer))


def test_the_gust_figure_keeps_its_title_and_legends_apart_and_off_the_data(
    gust: tuple[Frame, Scenario, Flight], figures: list[plt.Figure]
) -> None:
    frame, scenario, flight = gust
    fig = plots.flight_figure(flight, "frame hummingbird: gust", scenario, frame)
    figures.append(fig)
    renderer = _drawn(fig)
    title = fig.get_suptitle() and fig._suptitle.get_window_extent(renderer)
    assert title
    legends = [ax for ax in fig.axes if ax.get_legend() is not None]
    assert len(legends) == len(fig.axes)
    for ax in fig.axes:
        box = ax.get_legend().get_window_extent(renderer)
        assert not _overlap(box, title), ax.get_ylabel()
        assert not any(_overlap(box, other.get_window_extent(renderer)) for other in fig.axes), ax.get_ylabel()
        assert not _overlap(title, ax.get_window_extent(renderer))


def test_each_gust_window_is_shaded(gust: tuple[Frame, Scenario, Flight], figures: list[plt.Figure]) -> None:
    frame, scenario, flight = gust
    fig = plots.flight_figure(flight, "", scenario, frame)
    figures.append(fig)
    (window,) = [(g.start, g.start + g.duration) for g in scenario.gusts]
    for ax in fig.axes:
        spans = [(p.get_x(), p.get_x() + p.get_width()) for p in ax.patches if isinstance(p, Rectangle)]
        assert any(np.allclose(span, window) for span in spans), ax.get_ylabel()
    wind = _by_ylabel(fig, "wind")
    assert "gust 1, 7–9 s" in [text.get_text() for text in wind.get_legend().get_texts()]
    plain = plots.flight_figure(flight)  # no scenario given: nothing shaded, as before
    figures.append(plain)
    assert not any(isinstance(p, Rectangle) for ax in plain.axes for p in ax.patches)


def test_the_battery_panel_draws_the_cutoff_and_a_charge_trace(
    gust: tuple[Frame, Scenario, Flight], figures: list[plt.Figure]
) -> None:
    frame, scenario, flight = gust
    fig = plots.flight_figure(flight, "", scenario, frame)
    figures.append(fig)
    battery = _by_ylabel(fig, "battery, V")
    cutoff = [line for line in battery.get_lines() if "cutoff" in str(line.get_label())]
    assert len(cutoff) == 1
    assert np.allclose(cutoff[0].get_ydata(), frame.battery.cells * frame.battery.cutoff)  # 3 × 3.3 V
    assert "9.9 V" in cutoff[0].get_label()
    charge = _by_ylabel(fig, "charge, %")
    (soc,) = charge.get_lines()
    assert np.allclose(soc.get_ydata(), 100.0 * flight["soc"])
    assert charge.get_xaxis() is not None and charge.get_xlabel() == "t, s"  # the last panel


def test_figure5_still_saves_the_figure(gust: tuple[Frame, Scenario, Flight], tmp_path: Path) -> None:
    frame, scenario, flight = gust
    assert plots.figure5(flight, tmp_path / "f.png", "t", scenario, frame).stat().st_size > 10_000
    assert plots.figure5(flight, tmp_path / "g.png").stat().st_size > 10_000  # the callers' old signature
    assert plots.path3d(flight, tmp_path / "p.png").stat().st_size > 10_000


# ---- the path ------------------------------------------------------------------------------------------------------


def test_the_path_scales_each_axis_to_its_data_with_ground_track_and_altitude(
    gust: tuple[Frame, Scenario, Flight], figures: list[plt.Figure]
) -> None:
    """A 5 m climb in a 35 m drift: the 3D z axis spans the climb (before: the drift's span, equal axes), and the
    figure has the ground track (x–y, one scale) and the altitude against time."""
    _, _, flight = gust
    fig = plots.path_figure(flight, "gust")
    figures.append(fig)
    (space,) = [ax for ax in fig.axes if ax.name == "3d"]
    for limits, values in zip(
        (space.get_xlim(), space.get_ylim(), space.get_zlim()), (flight["x"], flight["y"], flight["z"]), strict=True
    ):
        span = float(np.ptp(values))
        assert limits[0] <= values.min() and limits[1] >= values.max()
        assert limits[1] - limits[0] <= 1.2 * span + 1e-9
    assert np.ptp(flight["x"]) > 30 and space.get_zlim()[1] - space.get_zlim()[0] < 7
    track = next(ax for ax in fig.axes if ax.get_title() == "ground track")
    assert (track.get_xlabel(), track.get_ylabel()) == ("x east, m", "y north, m")
    line = track.get_lines()[0]
    assert np.array_equal(line.get_xdata(), flight["x"]) and np.array_equal(line.get_ydata(), flight["y"])
    assert track.get_aspect() == 1.0
    height = next(ax for ax in fig.axes if ax.get_title() == "altitude")
    assert height.get_xlabel() == "t, s"
    assert np.array_equal(height.get_lines()[0].get_ydata(), flight["z"])


def test_a_hover_path_is_not_magnified_into_noise(figures: list[plt.Figure]) -> None:
    """A vehicle that stays within a millimetre: each axis still spans at least 1 m."""
    vehicle = Vehicle.load()
    n = 50
    x = np.zeros((n, len(vehicle.group("x").names)))
    x[:, vehicle.group("x").index("qw")] = 1.0
    x[:, vehicle.group("x").index("z")] = 1.0 + 1e-4 * np.sin(np.arange(n))
    groups = {s: vehicle.group(s) for s in ("x", "u", "euler")}
    flight = Flight(np.linspace(0.0, 1.0, n), x, np.zeros((n, 4)), groups, np.zeros((n, 3)))
    fig = plots.path_figure(flight)
    figures.append(fig)
    (space,) = [ax for ax in fig.axes if ax.name == "3d"]
    for low, high in (space.get_xlim(), space.get_ylim(), space.get_zlim()):
        assert high - low >= 1.0 - 1e-9


# ---- the study report ----------------------------------------------------------------------------------------------

STUDY_WITH_WIND = """
frame = "paper"
scenario = "short.toml"
runs = 40
seed = 3
[[vary]]
key = "body.mass"
dist = "normal"
std = 0.1
[[vary]]
key = "wind.mean"
dist = "uniform"
low = [-1.0, -1.0, 0.0]
high = [1.0, 1.0, 0.5]
[metrics]
windows = [[7.0, 12.0]]
"""


def _report(tmp_path: Path, figures: list[plt.Figure]) -> tuple[plt.Figure, pa.Table]:
    """The report of a study of body.mass and the mean wind (a vector), from made-up runs: the yaw max. error grows
    with the mass."""
    (tmp_path / "short.toml").write_text(SHORT_SCENARIO + "[wind]\nmean = [0.5, 0.0, 0.0]\n")
    (tmp_path / "study.toml").write_text(STUDY_WITH_WIND)
    study = load_study(tmp_path / "study.toml")
    rng = np.random.default_rng(0)
    mass = study.frame.body.mass + 0.1 * rng.standard_normal(40)
    runs = pa.table(
        {
            "run": np.arange(40),
            "body_mass": mass,
            "wind_mean_0": rng.uniform(-1, 1, 40),
            "wind_mean_1": rng.uniform(-1, 1, 40),
            "wind_mean_2": rng.uniform(0, 0.5, 40),
            "yaw_max_error_7_12": 2.0 * mass,
            "altitude_rms_error_7_12": rng.uniform(0.01, 0.02, 40),
            "omega_max": rng.uniform(700, 720, 40),
        }
    )
    times = np.linspace(0.0, 12.0, 121)
    channels = ["yaw_deg", "roll_deg", "pitch_deg", "z", "omega_1", "omega_2", "omega_3", "omega_4"]
    bands = np.zeros((7, len(times), len(channels)))
    fig = study_plots.figure(study, runs, times, bands, np.zeros((len(times), len(channels))), channels)
    figures.append(fig)
    return fig, runs


def test_study_histograms_are_titled_by_what_they_measure_with_units(tmp_path: Path, figures: list[plt.Figure]) -> None:
    fig, _ = _report(tmp_path, figures)
    fig.savefig(tmp_path / "report.png")
    histograms = {ax.get_title(): ax for ax in fig.axes if ax.get_ylabel() == "runs"}
    assert set(histograms) == {"yaw ψ max. error, 7–12 s", "altitude RMS error, 7–12 s", "largest rotor speed"}
    assert [histograms[name].get_xlabel() for name in sorted(histograms)] == ["m", "rad/s", "°"]
    assert not any("_" in title for title in histograms)  # no raw column names


def test_the_report_plots_the_headline_metric_against_each_varied_input(
    tmp_path: Path, figures: list[plt.Figure]
) -> None:
    """body.mass and the three components of wind.mean: four scatters of the yaw max. error, each with the input's
    name and unit, one point per run and the nominal value marked."""
    fig, runs = _report(tmp_path, figures)
    headline = "yaw ψ max. error, 7–12 s, °"
    scatters = {ax.get_xlabel(): ax for ax in fig.axes if ax.get_ylabel() == headline}
    assert set(scatters) == {"body.mass, kg", "wind.mean x, m/s", "wind.mean y, m/s", "wind.mean z, m/s"}
    mass = scatters["body.mass, kg"]
    points = mass.collections[0].get_offsets()
    assert np.array_equal(points[:, 0], runs["body_mass"].to_numpy())
    assert np.array_equal(points[:, 1], runs["yaw_max_error_7_12"].to_numpy())
    nominal = [line.get_xdata()[0] for line in mass.get_lines() if line.get_label() == "nominal"]
    assert nominal == [pytest.approx(load_frame("paper").body.mass)]


def test_metric_and_key_names_follow_docs_studies() -> None:
    assert study_plots.metric_label("pitch_deviation_11_15") == ("pitch −θ deviation at the window's end, 11–15 s", "°")
    assert study_plots.metric_label("altitude_min_2.5_4") == ("lowest altitude, 2.5–4 s", "m")
    assert study_plots.metric_label("v_batt_min") == ("lowest battery voltage", "V")
    assert study_plots.metric_label("something_new") == ("something_new", "")
    assert [study_plots.key_unit(k) for k in ("rotor[2].mass", "propeller.k_F", "gust[0].peak", "motor.R")] == [
        "kg",
        "N·s²/rad²",
        "m/s",
        "Ω",
    ]


# ---- verify's figures ----------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def paper_flight() -> Flight:
    """The paper scenario's first 12 s (its yaw, roll and pitch steps at 5, 10 and 11 s)."""
    return simulate(Vehicle.load(), load_scenario(), 12.0)


def test_figure8_has_one_legend_outside_the_data(paper_flight: Flight, figures: list[plt.Figure]) -> None:
    """Before: a legend in each of the three panels, over the difference curves."""
    fig = verify_plots.figure8_figure(paper_flight, paper_flight, (11.0, 12.0), "t")
    figures.append(fig)
    assert not [ax for ax in fig.axes if ax.get_legend() is not None]
    (legend,) = fig.legends
    assert [text.get_text() for text in legend.get_texts()] == [
        "analytical (full)",
        "MuJoCo (physical model)",
        "command",
        "Table 2 window [11, 12] s",
        "difference (right axis)",
    ]
    renderer = _drawn(fig)
    box = legend.get_window_extent(renderer)
    assert not any(_overlap(box, ax.get_window_extent(renderer)) for ax in fig.axes)
    assert not _overlap(box, fig._suptitle.get_window_extent(renderer))


def test_snapshots_draw_an_arm_to_each_hub_and_the_payloads(paper_flight: Flight, figures: list[plt.Figure]) -> None:
    """quad_x450_camera (a payload and a camera box part off the centre), turned by the flight's attitude: each
    arm ends at its rotor's hub and each payload is a point where it is, in world axes."""
    frame = load_frame("quad_x450_camera")
    times = (5.0, 11.0, 12.0)
    fig = verify_plots.snapshots_figure(frame, paper_flight, times)
    figures.append(fig)
    shift = -origin(frame, mass_properties(frame))
    quaternion = paper_flight.groups["x"].indices(("qw", "qx", "qy", "qz"))
    spaces = [ax for ax in fig.axes if ax.name == "3d"]
    assert len(spaces) == len(times) and frame.payloads
    for ax, t in zip(spaces, times, strict=True):
        rotation = verify_plots._rotation(paper_flight.x[int(np.argmin(np.abs(paper_flight.t - t))), quaternion])
        lines = {line.get_label(): np.array(line.get_data_3d()) for line in ax.get_lines()}
        for k, rotor in enumerate(frame.rotors):
            arm = lines[f"arm {k + 1}"]  # 3 × 2: from the body's axis to the hub
            assert np.allclose(arm[:, 1], (np.array(rotor.position) + shift) @ rotation.T)
            assert np.linalg.norm(arm[:, 1] - arm[:, 0]) > 0.1
        for payload in frame.payloads:
            assert np.allclose(
                lines[f"payload {payload.name}"][:, 0], (np.array(payload.position) + shift) @ rotation.T
            )
        for part in frame.parts:
            assert f"part {part.name}" in lines
    labels = [text.get_text() for text in fig.legends[0].get_texts()]
    assert "arm" in labels and "payload" in labels
