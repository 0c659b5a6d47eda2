"""Control allocation with saturation: rotor thrusts for a wanted collective thrust and moments, each thrust within
[0, thrust_max], the demands giving way in a fixed priority when they cannot all be met:

1. roll and pitch come first: the collective thrust moves (up or down, as little as it must) so that the roll and
   pitch moments fit; only if no collective fits are the roll and pitch moments scaled down, just enough;
2. the collective thrust comes second: it is met when the roll and pitch moments leave room for it;
3. yaw comes last: it gets only the headroom the others leave (and at most yaw_moment_limit).

The thrusts come from B's inverse (`allocation`, the derived mixer inverted: erratum 3; minimum-norm for more than
four rotors). Without saturation this is that inverse itself. PX4's sequential desaturation works the same way
in the same order (docs/conventions.md compares them)."""

from __future__ import annotations

import casadi as ca

BIG = 1e30


def _clip(value: ca.SX, low: ca.SX, high: ca.SX) -> ca.SX:
    return ca.fmin(ca.fmax(value, low), high)


def _shift_interval(t: ca.SX, direction: ca.SX, top: ca.SX, n: int) -> tuple[ca.SX, ca.SX]:
    """[low, high] of k with 0 ≤ t + k·direction ≤ top for every rotor (rotors that direction does not move
    set no bound)."""
    low, high = ca.SX(-BIG), ca.SX(BIG)
    for i in range(n):
        moves = ca.fabs(direction[i]) > 1e-12
        to_zero = ca.if_else(moves, -t[i] / direction[i], 0)
        to_top = ca.if_else(moves, (top - t[i]) / direction[i], 0)
        lower, upper = ca.fmin(to_zero, to_top), ca.fmax(to_zero, to_top)
        low = ca.if_else(moves, ca.fmax(low, lower), low)
        high = ca.if_else(moves, ca.fmin(high, upper), high)
    return low, high


def _roll_pitch_scale(moments: ca.SX, collective: ca.SX, top: ca.SX, n: int) -> ca.SX:
    """The largest λ ≤ 1 for which λ·moments fits inside [0, top] with some collective thrust: with ρ_i the
    moments' thrust of rotor i per unit of its collective share, λ·(ρ_j − min ρ) ≤ top / c_j for every rotor j."""
    shares = [ca.fmax(collective[i], 1e-12) for i in range(n)]
    rho = [moments[i] / shares[i] for i in range(n)]
    lowest = rho[0]
    for r in rho[1:]:
        lowest = ca.fmin(lowest, r)
    scale = ca.SX(1)
    for j in range(n):
        spread = rho[j] - lowest
        scale = ca.fmin(scale, ca.if_else(spread > 1e-12, top / shares[j] / spread, 1))
    return scale


def allocate(
    allocation: ca.Function,
    p: ca.SX,
    collective: ca.SX,
    m_x: ca.SX,
    m_y: ca.SX,
    m_z: ca.SX,
    top: ca.SX,
    yaw_limit: ca.SX,
    n: int,
) -> ca.SX:
    """Rotor thrusts (N) for the wanted collective thrust and moments, by the priorities of this module."""
    per_collective = allocation(ca.vertcat(1, 0, 0, 0), p)
    per_yaw = allocation(ca.vertcat(0, 0, 0, 1), p)
    moments = allocation(ca.vertcat(0, m_x, m_y, 0), p)
    scale = _roll_pitch_scale(moments, per_collective, top, n)  # 1 unless even the collective cannot help
    thrusts = collective * per_collective + scale * moments
    low, high = _shift_interval(thrusts, per_collective, top, n)
    thrusts = thrusts + _clip(0, low, high) * per_collective  # the collective gives way as little as it must
    low, high = _shift_interval(thrusts, per_yaw, top, n)
    m_z = _clip(_clip(m_z, -yaw_limit, yaw_limit), ca.fmin(low, 0), ca.fmax(high, 0))  # yaw: what is left
    return _clip(thrusts + m_z * per_yaw, 0, top)
