"""The wind a scenario flies through, one value per controller period (held over it, as the commands are): the
mean wind, discrete 1 − cos gusts and Dryden turbulence.

Dryden turbulence follows MIL-HDBK-1797's low-altitude forms, with h the altitude in feet (10 to 1000) and W20
the wind at 20 ft (6 m):

    σ_w = 0.1·W20,  σ_u = σ_v = σ_w / (0.177 + 0.000823·h)^0.4,
    L_w = h/2,  L_u = 2·L_v = h / (0.177 + 0.000823·h)^1.2,
    H_u(s) = σ_u·√(2·L_u/(π·V)) / (1 + (L_u/V)·s),
    H_v(s) = σ_v·√(2·L_v/(π·V))·(1 + 2√3·(L_v/V)·s) / (1 + (2·L_v/V)·s)², H_w the same with L_w, σ_w.

Each filter is driven by white noise of one-sided spectral density 1 (autocorrelation π·δ(τ)), so its output has
the handbook's one-sided spectrum Φ(ω) = |H(jω)|² and variance σ². The filters are discretised exactly at the
controller period (the state transition and the noise covariance by Van Loan's method), start in their
stationary distribution, and draw their noise from NumPy's PCG64 generator seeded by `turbulence.seed`: a seed
gives the same wind, sample for sample. u is along the mean wind (world x in still air), v across it
horizontally, w up: the turbulence is frozen in time at the vehicle (Taylor's hypothesis with the airspeed V).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from quadsym.runtime.spec.scenario import TURBULENCE_ALTITUDE, Gust, Scenario, Turbulence

FOOT = 0.3048  # m
MIN_AIRSPEED = 1.0  # m/s: V of the filters where the scenario's mean wind is weaker


@dataclass(frozen=True)
class DrydenScales:
    """Intensities σ (m/s) and scale lengths L (m) of the u, v, w components, and the airspeed V (m/s)."""

    sigma: tuple[float, float, float]
    length: tuple[float, float, float]
    airspeed: float


def dryden_scales(wind_6m: float, altitude: float, airspeed: float) -> DrydenScales:
    """MIL-HDBK-1797's low-altitude intensities and scale lengths (altitude held within 10 to 1000 ft)."""
    h = min(max(altitude, TURBULENCE_ALTITUDE[0]), TURBULENCE_ALTITUDE[1]) / FOOT
    base = 0.177 + 0.000823 * h
    sigma_w = 0.1 * wind_6m
    sigma_u = sigma_w / base**0.4
    length_u = h / base**1.2 * FOOT
    return DrydenScales((sigma_u, sigma_u, sigma_w), (length_u, length_u / 2, h / 2 * FOOT), airspeed)


def dryden_spectrum(scales: DrydenScales, omega: np.ndarray) -> np.ndarray:
    """The handbook's one-sided spectra Φ_u, Φ_v, Φ_w (m²/s² per rad/s) at temporal frequencies ω (rad/s)."""
    (su, sv, sw), (lu, lv, lw), speed = scales.sigma, scales.length, scales.airspeed
    a = [length / speed for length in (lu, lv, lw)]
    u = su**2 * 2 * a[0] / math.pi / (1 + (a[0] * omega) ** 2)

    def lateral(sigma: float, scale: float) -> np.ndarray:
        return sigma**2 * 2 * scale / math.pi * (1 + 12 * (scale * omega) ** 2) / (1 + 4 * (scale * omega) ** 2) ** 2

    return np.stack([u, lateral(sv, a[1]), lateral(sw, a[2])])


def _filters(scales: DrydenScales) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(A, B, C) of H_u, H_v, H_w in state space."""
    (su, sv, sw), (lu, lv, lw), speed = scales.sigma, scales.length, scales.airspeed
    a = lu / speed
    out = [(np.array([[-1 / a]]), np.array([[1.0]]), np.array([[su * math.sqrt(2 * a / math.pi) / a]]))]
    for sigma, length in ((sv, lv), (sw, lw)):
        c = 2 * length / speed  # the double pole's time constant
        b = 2 * math.sqrt(3) * length / speed  # the zero's
        gain = sigma * math.sqrt(2 * length / (math.pi * speed)) / c**2
        a_matrix = np.array([[0.0, 1.0], [-1 / c**2, -2 / c]])
        out.append((a_matrix, np.array([[0.0], [1.0]]), gain * np.array([[1.0, b]])))
    return out


def _discrete(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact state transition and noise covariance over dt for noise of intensity π (Van Loan)."""
    from scipy.linalg import expm

    n = len(a)
    block = np.zeros((2 * n, 2 * n))
    block[:n, :n], block[:n, n:], block[n:, n:] = -a, math.pi * b @ b.T, a.T
    f = expm(block * dt)
    transition = f[n:, n:].T
    covariance = transition @ f[:n, n:]
    return transition, (covariance + covariance.T) / 2


@lru_cache(maxsize=16)
def _design(
    scales: DrydenScales, dt: float
) -> tuple[tuple[np.ndarray, np.ndarray, list[tuple[np.ndarray, np.ndarray]]], ...]:
    """Per component: the noise's Cholesky factor, the stationary state's, and per noise input the transfer
    function (numerator, denominator) to the output. The same for every seed, so a study designs it once."""
    from scipy.linalg import solve_discrete_lyapunov
    from scipy.signal import ss2tf  # here, not at the top: SciPy's signal module takes 0.7 s to import

    out = []
    for a, b, c in _filters(scales):
        transition, covariance = _discrete(a, b, dt)
        noise = np.linalg.cholesky(covariance)
        stationary = np.linalg.cholesky(solve_discrete_lyapunov(transition, covariance))
        tfs = []
        for m in range(len(a)):
            num, den = ss2tf(transition, noise[:, m : m + 1], c @ transition, c @ noise[:, m : m + 1])
            tfs.append((num[0], den))
        out.append((noise, stationary, tfs))
    return tuple(out)


def dryden(scales: DrydenScales, dt: float, n: int, seed: int) -> np.ndarray:
    """n samples every dt of the u, v, w turbulence (m/s), stationary from the first.

    With x_k = A·x_(k−1) + L·e_k (L·Lᵀ the noise covariance, e_0 = L⁻¹·x_0 drawn from the stationary
    distribution), y_k = C·x_k is a linear filter of e with transfer function (C·A, C·L) over (A, L): run by
    scipy.signal.lfilter, not a Python loop."""
    from scipy.signal import lfilter

    rng = np.random.Generator(np.random.PCG64(seed))
    out = np.empty((3, n))
    for k, (noise, stationary, tfs) in enumerate(_design(scales, dt)):
        inputs = np.empty((n, len(noise)))  # e_k in rows, drawn in that order
        inputs[0] = np.linalg.solve(noise, stationary @ rng.standard_normal(len(noise)))
        rng.standard_normal(out=inputs[1:])
        (num, den), *rest = tfs
        out[k] = lfilter(num, den, inputs[:, 0])
        for m, (num, den) in enumerate(rest, start=1):
            out[k] += lfilter(num, den, inputs[:, m])
    return out.T


def gust(g: Gust, t: np.ndarray) -> np.ndarray:
    """A 1 − cos gust's wind (world, m/s) at times t."""
    phase = (t - g.start) / g.duration
    shape = np.where((phase >= 0) & (phase <= 1), 0.5 * (1 - np.cos(2 * np.pi * phase)), 0.0)
    return shape[:, None] * np.array(g.peak)


def turbulence_axes(mean: np.ndarray) -> np.ndarray:
    """Columns: the world directions of u (along the mean wind), v (across it, horizontal) and w (up)."""
    along = np.array([mean[0], mean[1], 0.0])
    along = along / np.linalg.norm(along) if np.linalg.norm(along) > 1e-9 else np.array([1.0, 0.0, 0.0])
    return np.column_stack([along, np.cross([0.0, 0.0, 1.0], along), [0.0, 0.0, 1.0]])


def turbulence_scales(turbulence: Turbulence, scenario: Scenario) -> DrydenScales:
    altitudes = [c.values["altitude"] for c in scenario.commands if "altitude" in c.values]
    altitude = turbulence.altitude or max([*altitudes, scenario.position[2], TURBULENCE_ALTITUDE[0]])
    airspeed = turbulence.airspeed or max(float(np.linalg.norm(scenario.wind)), MIN_AIRSPEED)
    return dryden_scales(turbulence.wind_6m, altitude, airspeed)


def wind_series(scenario: Scenario, period: float, n_periods: int, out: np.ndarray | None = None) -> np.ndarray:
    """The wind (world, m/s) held over each of n_periods controller periods, from each period's start; written
    into `out` (n_periods × 3) where given, as a study writes each run's into its batch."""
    wind = np.empty((n_periods, 3)) if out is None else out
    wind[:] = np.array(scenario.wind, dtype=float)
    if scenario.gusts:
        t = np.arange(n_periods) * period
        for g in scenario.gusts:
            wind += gust(g, t)
    if scenario.turbulence is not None:
        scales = turbulence_scales(scenario.turbulence, scenario)
        components = dryden(scales, period, n_periods, scenario.turbulence.seed)
        wind += components @ turbulence_axes(np.array(scenario.wind)).T
    return wind
