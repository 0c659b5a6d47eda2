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

from quadsym.runtime.control.law import reciprocal

BIG = 1e30


def _clip(value: ca.SX, low: ca.SX, high: ca.SX) -> ca.SX:
    return ca.fmin(ca.fmax(value, low), high)


def _shift_interval(t: ca.SX, direction: ca.SX, top: ca.SX, n: int) -> tuple[ca.SX, ca.SX]:
    """[low, high] of k with 0 ≤ t + k·direction ≤ top for every rotor (rotors that direction does not move
    set no bound). Rotor i bounds k by (a − t_i)/d_i, with a = 0 and a = top in the order d_i's sign gives: as
    c − t_i·r_i with r_i = 1/d_i and c = a·r_i, which depend on the parameters alone (the loops compute them once
    a flight); a rotor that does not move has r_i = 0 and c = ∓BIG."""
    low, high = ca.SX(-BIG), ca.SX(BIG)
    for i in range(n):
        moves = ca.fabs(direction[i]) > 1e-12
        r = ca.if_else(moves, 1 / direction[i], 0)
        up = direction[i] > 0
        c_low = ca.if_else(moves, ca.if_else(up, 0, top * r), -BIG)
        c_high = ca.if_else(moves, ca.if_else(up, top * r, 0), BIG)
        tr = t[i] * r
        low, high = ca.fmax(low, c_low - tr), ca.fmin(high, c_high - tr)
    return low, high


def _roll_pitch_scale(moments: ca.SX, collective: ca.SX, top: ca.SX, n: int) -> ca.SX:
    """The largest λ ≤ 1 for which λ·moments fits inside [0, top] with some collective thrust: with ρ_i the
    moments' thrust of rotor i per unit of its collective share, λ·(ρ_j − min ρ) ≤ top / c_j for every rotor j,
    so 1/λ = max(1, max_j (ρ_j − min ρ)·c_j / top): one division."""
    shares = [ca.fmax(collective[i], 1e-12) for i in range(n)]
    rho = [moments[i] / shares[i] for i in range(n)]
    lowest = rho[0]
    for r in rho[1:]:
        lowest = ca.fmin(lowest, r)
    need = ca.SX(1)
    for j in range(n):
        need = ca.fmax(need, (rho[j] - lowest) * (shares[j] / top))
    return reciprocal(need)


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
