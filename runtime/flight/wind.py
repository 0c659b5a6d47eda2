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
controller period (the state transition and the noise covariance by Van Loan's method); each sampled component
is then drawn as the process of one innovation with the same autocovariance (an ARMA form: one normal a sample,
not one per filter state), started in its stationary distribution, from NumPy's PCG64 generator seeded by
`turbulence.seed`: a seed gives the same wind, sample for sample. u is along the mean wind (world x in still
air), v across it horizontally, w up: the turbulence is frozen in time at the vehicle (Taylor's hypothesis with
the airspeed V).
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


@dataclass(frozen=True)
class Arma:
    """One component sampled every dt as the stationary ARMA(n, n − 1) process of a single white innovation e:
    y_k = −a_1·y_(k−1) − … − a_n·y_(k−n) + b_0·e_k + … + b_(n−1)·e_(k−n+1), with the filter's starting state
    zi = start·ε (ε standard normal), drawn from the stationary distribution of the samples before the first."""

    b: np.ndarray
    a: np.ndarray
    start: np.ndarray  # n × (2n − 1): zi of scipy's lfilter from the standard normals ε

    @property
    def order(self) -> int:
        return len(self.a) - 1


def autocovariance(transition: np.ndarray, covariance: np.ndarray, c: np.ndarray, lags: int) -> np.ndarray:
    """γ(0), …, γ(lags − 1) of y_k = C·x_k, x_k = A·x_(k−1) + w_k, cov w_k = Q, in its stationary state."""
    from scipy.linalg import solve_discrete_lyapunov

    state = solve_discrete_lyapunov(transition, covariance)
    return np.array([(c @ np.linalg.matrix_power(transition, j) @ state @ c.T).item() for j in range(lags)])


def _arma(transition: np.ndarray, covariance: np.ndarray, c: np.ndarray) -> Arma:
    """The ARMA form of the exactly sampled filter: its poles' polynomial det(I − A·z⁻¹), and the moving average
    of the single innovation with the same autocovariance (the minimum-phase spectral factor of the MA part): a
    Gaussian process of the same autocovariance is the same process, with one normal a sample instead of n."""
    n = len(transition)
    if n > 2:
        raise ValueError(f"no spectral factor for order {n}")
    # 1, a_1, …, a_n from the trace and determinant: np.poly's eigenvalues of v's and w's double pole are √ε off
    a = (
        np.array([1.0, -transition[0, 0]])
        if n == 1
        else np.array([1.0, -np.trace(transition), np.linalg.det(transition)])
    )
    # Σ a_i·y_(k−i) = Σ_m M_m·w_(k−m), M_m = C·Σ_(i≤m) a_i·A^(m−i) (Cayley–Hamilton): its autocovariance from Q
    # directly, not from γ, whose near-unit poles would cancel to round-off
    powers = [np.linalg.matrix_power(transition, j) for j in range(n)]
    m = [c @ sum(a[i] * powers[j - i] for i in range(j + 1)) for j in range(n)]
    gamma = autocovariance(transition, covariance, c, n)
    if n == 1:
        b = np.array([math.sqrt((m[0] @ covariance @ m[0].T).item())])
    else:  # b_0² + b_1² = c_0, b_0·b_1 = c_1: (b_0 ± b_1)² the MA's spectrum at z = ±1, each from Q
        plus, minus = (math.sqrt(((m[0] + s * m[1]) @ covariance @ (m[0] + s * m[1]).T).item()) for s in (1, -1))
        b = np.array([(plus + minus) / 2, (plus - minus) / 2])
    return Arma(b, a, _start(b, a, gamma))


def _start(b: np.ndarray, a: np.ndarray, gamma: np.ndarray) -> np.ndarray:
    """zi = start·ε: lfilter's transposed direct form II state before sample 0, z_i = Σ_(j>i) (b_j·e_(i−j) −
    a_j·y_(i−j)), from the past (y_−1 … y_−n, e_−1 … e_−(n−1)) drawn jointly as the stationary process has them
    (cov(y_−i, y_−j) = γ(|i − j|); cov(e_−i, y_−j) = ψ(i − j), the impulse response, where i ≥ j, else 0)."""
    from scipy.signal import lfilter

    n = len(a) - 1
    impulse = np.zeros(n + 1)
    impulse[0] = 1.0
    psi = lfilter(b, a, impulse)
    past = np.zeros((2 * n - 1, 2 * n - 1))  # y_−1 … y_−n, then e_−1 … e_−(n−1)
    for i in range(n):
        for j in range(n):
            past[i, j] = gamma[abs(i - j)]
    for i in range(n - 1):
        past[n + i, n + i] = 1.0
        for j in range(n):
            if i >= j:  # y_−(j+1) holds e_−(i+1) with weight ψ(i − j)
                past[n + i, j] = past[j, n + i] = psi[i - j]
    z = np.zeros((n, 2 * n - 1))
    bb = np.r_[b, np.zeros(n + 1 - len(b))]
    for i in range(n):
        for j in range(i + 1, n + 1):
            z[i, j - i - 1] -= a[j]  # y_(i−j) = y_−(j−i)
            if j - i - 1 < n - 1:
                z[i, n + j - i - 1] += bb[j]
    return z @ np.linalg.cholesky(past)


@lru_cache(maxsize=16)
def _design(scales: DrydenScales, dt: float) -> tuple[Arma, ...]:
    """Per component its ARMA form, the same for every seed, so a study designs it once."""
    out = []
    for a, b, c in _filters(scales):
        transition, covariance = _discrete(a, b, dt)
        out.append(_arma(transition, covariance, c))
    return tuple(out)


def dryden(scales: DrydenScales, dt: float, n: int, seed: int) -> np.ndarray:
    """n samples every dt of the u, v, w turbulence (m/s), stationary from the first: each component's ARMA form
    (_arma) run by scipy.signal.lfilter from its drawn stationary start over one normal a sample."""
    from scipy.signal import lfilter

    rng = np.random.Generator(np.random.PCG64(seed))
    out = np.empty((3, n))
    for k, arma in enumerate(_design(scales, dt)):
        zi = arma.start @ rng.standard_normal(arma.start.shape[1])
        rng.standard_normal(out=out[k])
        out[k], _ = lfilter(arma.b, arma.a, out[k], zi=zi)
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
    for axis, value in enumerate(scenario.wind):  # a column at a time: NumPy broadcasts a 3-vector over rows 4× slower
        wind[:, axis] = value
    if scenario.gusts:
        t = np.arange(n_periods) * period
        for g in scenario.gusts:
            wind += gust(g, t)
    if scenario.turbulence is not None:
        scales = turbulence_scales(scenario.turbulence, scenario)
        components = dryden(scales, period, n_periods, scenario.turbulence.seed)
        wind += components @ turbulence_axes(np.array(scenario.wind)).T
    return wind
