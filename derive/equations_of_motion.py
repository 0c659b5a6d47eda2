"""Equations of motion from the Lagrangian: the Euler–Lagrange form in q (eq. 1) and the
body-rate form (eq. 23 with 26), and the proof that they are one system."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, dynamicsymbols

from quadsym.derive.generalized_forces import generalized_forces, rotor_loads, virtual_power
from quadsym.derive.identities import trig_reduce
from quadsym.derive.kinematics import EulerKinematics, t
from quadsym.derive.lagrangian import kinetic_energy, potential_energy
from quadsym.derive.model_variant import Variant
from quadsym.derive.parameters import Parameters


def block_diagonal(matrix: sp.Matrix, blocks: list[int]) -> sp.Matrix:
    """Keep only the diagonal blocks of sizes `blocks` (the `paper` variant's mass matrix)."""
    out = sp.zeros(*matrix.shape)
    start = 0
    for size in blocks:
        out[start : start + size, start : start + size] = matrix[start : start + size, start : start + size]
        start += size
    return out


def mass_matrix(energy: sp.Expr, velocities: list[sp.Expr], variant: Variant, n_rotors: int) -> sp.Matrix:
    """∂²T/∂ν²; `paper` drops the body–rotor coupling (each rotor equation stands alone)."""
    full = sp.hessian(energy, velocities)
    if variant is Variant.FULL:
        return full
    body = len(velocities) - n_rotors
    return block_diagonal(full, [3, body - 3, *([1] * n_rotors)])


@dataclass(frozen=True)
class BodyRateForm:
    """M·ν̇ = Q − c(ν) − ∂U/∂p for ν = (v world, ω body, Ω rotors) (Euler–Poincaré)."""

    velocities: list[sp.Symbol]
    mass_matrix: sp.Matrix
    rigid_body: sp.Matrix  # ω × I·ω (I with the rotors' share in `full`), in the body rows
    gyroscopic: sp.Matrix  # ω × (the rotors' axial momentum), in the body rows: eq. 24-25
    gravity: sp.Matrix
    forces: sp.Matrix  # Q

    def residual(self, accelerations: sp.Matrix) -> sp.Matrix:
        return self.mass_matrix * accelerations + self.rigid_body + self.gyroscopic + self.gravity - self.forces


def body_rate_form(
    p: Parameters,
    spins: tuple[int, ...],
    rotation: sp.Matrix,
    v: sp.Matrix,
    omega: sp.Matrix,
    rates: list[sp.Symbol],
    currents: list[sp.Symbol],
    variant: Variant,
) -> BodyRateForm:
    n = len(spins)
    velocities = [*v, *omega, *rates]
    energy = kinetic_energy(p["m"], p.inertia, p["I_rot"], v, omega, spins, rates, variant)
    momentum = sp.Matrix([energy.diff(w) for w in omega])  # ∂T/∂ω
    rigid = momentum.subs({r: 0 for r in rates})  # the body's, and in `full` the rotors' share of Izz
    rotor_momentum = sp.expand(momentum - rigid)  # the rotors' spin relative to the body: Σ I_rot·s_i·Ω_i·e_z
    pad = sp.zeros(n, 1)
    rigid_rows = sp.Matrix.vstack(sp.zeros(3, 1), omega.cross(rigid), pad)
    gyro_rows = sp.Matrix.vstack(sp.zeros(3, 1), sp.expand(omega.cross(rotor_momentum)), pad)
    gravity = sp.Matrix([0, 0, potential_energy(p["m"], p["g"], sp.Symbol("z")).diff("z"), 0, 0, 0, *pad])
    loads = [rotor_loads(p, w, i) for w, i in zip(rates, currents)]
    virtual = list(sp.symbols(f"dv0:3 dw0:3 dO0:{n}", real=True))
    power = virtual_power(p, spins, rotation, loads, sp.Matrix(virtual[:3]), sp.Matrix(virtual[3:6]), virtual[6:])
    forces = generalized_forces(power, virtual)
    return BodyRateForm(velocities, mass_matrix(energy, velocities, variant, n), rigid_rows, gyro_rows, gravity, forces)


def solve_accelerations(form: BodyRateForm) -> sp.Matrix:
    """ν̇ = M⁻¹·(Q − c − ∂U/∂p): M⁻¹ is formed for a generic right-hand side (rotor rows first,
    whose Schur complement leaves the body's own inertia), then the loads are put in unexpanded."""
    rhs = form.forces - form.rigid_body - form.gyroscopic - form.gravity
    n = rhs.shape[0]
    generic = sp.Matrix(sp.symbols(f"b0:{n}"))
    order = [*range(6, n), *range(6)]
    perm = sp.Matrix([[1 if order[r] == c else 0 for c in range(n)] for r in range(n)])
    solved = perm.T * (perm * form.mass_matrix * perm.T).LUsolve(perm * generic)
    solved = solved.applyfunc(lambda e: sp.collect(sp.cancel(e), generic))
    return solved.xreplace(dict(zip(generic, rhs)))


@dataclass(frozen=True)
class LagrangeForm:
    """d/dt ∂L/∂q̇ − ∂L/∂q = Q (eq. 1) as M(q)·q̈ + C(q, q̇)·q̇ + G(q) = Q(q, q̇)."""

    coordinates: list[sp.Expr]  # functions of t
    lagrangian: sp.Expr
    mass_matrix: sp.Matrix
    coriolis: sp.Matrix  # the vector C(q, q̇)·q̇
    gravity: sp.Matrix
    forces: sp.Matrix


def lagrange_form(
    p: Parameters, spins: tuple[int, ...], kin: EulerKinematics, currents: list[sp.Symbol], variant: Variant
) -> LagrangeForm:
    n = len(spins)
    position = list(dynamicsymbols("x y z"))
    angles = list(dynamicsymbols("phi theta psi"))
    rotor_angles = list(dynamicsymbols(f"gamma1:{n + 1}"))
    q = [*position, *angles, *rotor_angles]
    qd = [c.diff(t) for c in q]
    on_angles = dict(zip(kin.angles, angles))
    rotation = kin.rotation.subs(on_angles)
    omega = kin.rate_map.subs(on_angles) * sp.Matrix(qd[3:6])
    energy = kinetic_energy(p["m"], p.inertia, p["I_rot"], sp.Matrix(qd[:3]), omega, spins, qd[6:], variant)
    potential = potential_energy(p["m"], p["g"], position[2])
    lagrangian = energy - potential
    loads = [rotor_loads(p, w, i) for w, i in zip(qd[6:], currents)]
    virtual = list(sp.symbols(f"dq0:{len(q)}", real=True))
    virtual_omega = kin.rate_map.subs(on_angles) * sp.Matrix(virtual[3:6])
    power = virtual_power(p, spins, rotation, loads, sp.Matrix(virtual[:3]), virtual_omega, virtual[6:])
    forces = generalized_forces(power, virtual)
    method = LagrangesMethod(lagrangian, q)  # sympy.physics.mechanics: M·q̈ = forcing
    method.form_lagranges_equations()
    gravity = sp.Matrix([potential.diff(c) for c in q])
    coriolis = sp.expand(-method.forcing - gravity)  # forcing = −(C·q̇ + G) without applied loads
    mm = method.mass_matrix
    if variant is Variant.PAPER:  # body inertia only, and each rotor equation stands alone
        mm = block_diagonal(mm, [3, 3, *([1] * n)])
        coriolis = sp.Matrix.vstack(coriolis[:6, 0], sp.zeros(n, 1))
    return LagrangeForm(q, lagrangian, mm, coriolis, gravity, forces)


def prove_equivalence(p: Parameters, spins: tuple[int, ...], variant: Variant) -> bool:
    """Symbolic proof that the Lagrange form in (q, q̇) and the body-rate form are one system:
    with ω = B·η̇, ω̇ = Ḃ·η̇ + B·η̈, the angle rows equal Bᵀ times the body rows, and the
    translation and rotor rows agree, identically in sin and cos of the angles."""
    from quadsym.derive.kinematics import euler_kinematics

    kin = euler_kinematics()
    n = len(spins)
    currents = list(sp.symbols(f"i1:{n + 1}", real=True))
    lag = lagrange_form(p, spins, kin, currents, variant)
    q = lag.coordinates
    qd = [c.diff(t) for c in q]
    qdd = [c.diff(t) for c in qd]
    plain_q = list(sp.symbols(f"q0:{len(q)}", real=True))
    plain_qd = list(sp.symbols(f"qd0:{len(q)}", real=True))
    plain_qdd = list(sp.symbols(f"qdd0:{len(q)}", real=True))
    to_plain = {**dict(zip(qdd, plain_qdd)), **dict(zip(qd, plain_qd)), **dict(zip(q, plain_q))}
    residual_q = (lag.mass_matrix * sp.Matrix(qdd) + lag.coriolis + lag.gravity - lag.forces).subs(to_plain)

    angles = plain_q[3:6]
    on_angles = dict(zip(kin.angles, angles))
    b = kin.rate_map.subs(on_angles)
    b_dot = sum((b.diff(a) * r for a, r in zip(angles, plain_qd[3:6])), sp.zeros(3, 3))
    omega = b * sp.Matrix(plain_qd[3:6])
    omega_dot = b_dot * sp.Matrix(plain_qd[3:6]) + b * sp.Matrix(plain_qdd[3:6])
    rates = plain_qd[6:]
    body_rates = sp.Matrix(sp.symbols("wx wy wz", real=True))
    form = body_rate_form(
        p, spins, kin.rotation.subs(on_angles), sp.Matrix(plain_qd[:3]), body_rates, rates, currents, variant
    )
    accel = sp.Matrix([*plain_qdd[:3], *omega_dot, *plain_qdd[6:]])
    residual_b = form.residual(accel).subs(dict(zip(body_rates, omega)))
    mapped = sp.Matrix.vstack(residual_b[:3, 0], b.T * residual_b[3:6, 0], residual_b[6:, 0])
    difference = residual_q - mapped
    return all(trig_reduce(sp.expand(e), angles) == 0 for e in difference)
