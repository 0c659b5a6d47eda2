"""Mass properties (eq. 9): Table 1's numbers, the symbolic sum against the printed formula, and a
frame with an off-centre payload against a hand computation."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from support import hand_mass_properties

from quadsym.derive.model import SymbolicModel
from quadsym.derive.paper.equations import eq9 as paper_eq9


def _tensor(defaults: dict[str, float]) -> np.ndarray:
    d = defaults
    return np.array(
        [[d["I_xx"], d["I_xy"], d["I_xz"]], [d["I_xy"], d["I_yy"], d["I_yz"]], [d["I_xz"], d["I_yz"], d["I_zz"]]]
    )


def _symbol(model: SymbolicModel, name: str) -> sp.Symbol:
    return model.mass.symbol(name)


def test_eq9_paper_numbers(model_full: SymbolicModel) -> None:
    expected = np.diag([0.493, 0.5665, 0.9065])  # docs/conventions.md
    assert np.allclose(_tensor(model_full.defaults), expected, rtol=0, atol=1e-12)
    numeric = np.array(model_full.mass.numeric(model_full.mass.inertia_body_centre), dtype=float)
    assert np.allclose(numeric, expected, rtol=0, atol=1e-12)


def test_total_mass_is_5_6_kg(model_full: SymbolicModel) -> None:
    assert abs(model_full.defaults["m"] - 5.6) < 1e-12
    assert abs(float(model_full.mass.numeric(model_full.mass.mass)) - 5.6) < 1e-12


def test_centre_of_mass_sits_4_mi_h_over_m_above_body_centre(model_full: SymbolicModel, paper_raw: dict) -> None:
    m_i, h = paper_raw["rotor"][0]["mass"], paper_raw["rotor"][0]["position"][2]
    com = np.array(model_full.mass.numeric(model_full.mass.centre_of_mass), dtype=float).ravel()
    assert np.allclose(com, [0.0, 0.0, 4 * m_i * h / 5.6], rtol=0, atol=1e-14)
    assert round(com[2], 4) == 0.0857


def test_symbolic_inertia_at_paper_positions_is_eq9(model_full: SymbolicModel) -> None:
    m_i, d, h = sp.symbols("m_i d h", positive=True)
    at = {}
    for k, (sx, sy) in enumerate([(-1, 1), (1, 1), (1, -1), (-1, -1)], 1):
        at |= {
            _symbol(model_full, f"m_{k}"): m_i,
            _symbol(model_full, f"x_{k}"): sx * d / 2,
            _symbol(model_full, f"y_{k}"): sy * d / 2,
            _symbol(model_full, f"z_{k}"): h,
        }
    m_b, a, b, c = (_symbol(model_full, n) for n in ("m_b", "a", "b", "c"))
    derived = model_full.mass.inertia_body_centre.subs(at)
    printed = sp.diag(  # eq. 9 as printed in the paper
        m_b / 12 * (b**2 + c**2) + m_i * (d**2 + 4 * h**2),
        m_b / 12 * (a**2 + c**2) + m_i * (d**2 + 4 * h**2),
        m_b / 12 * (a**2 + b**2) + 2 * m_i * d**2,
    )
    assert (derived - printed).applyfunc(sp.expand) == sp.zeros(3, 3)
    assert (derived - paper_eq9(m_b, m_i, a, b, c, d, h)).applyfunc(sp.expand) == sp.zeros(3, 3)


def test_paper_frame_inertia_about_centre_of_mass_drops_by_m_zc_squared(model_full: SymbolicModel) -> None:
    props = model_full.mass
    about_com = np.array(props.numeric(props.inertia_centre_of_mass), dtype=float)
    zc = 4 * 0.8 * 0.15 / 5.6
    assert np.allclose(about_com, np.diag([0.493 - 5.6 * zc**2, 0.5665 - 5.6 * zc**2, 0.9065]), rtol=0, atol=1e-12)


def test_payload_frame_tensor_about_body_centre_matches_hand_sum(
    payload_model: SymbolicModel, payload_raw: dict
) -> None:
    hand = hand_mass_properties(payload_raw)
    props = payload_model.mass
    assert abs(float(props.numeric(props.mass)) - hand.mass) < 1e-12
    assert np.allclose(
        np.array(props.numeric(props.centre_of_mass), dtype=float).ravel(), hand.centre, rtol=0, atol=1e-14
    )
    tensor = np.array(props.numeric(props.inertia_body_centre), dtype=float)
    assert np.allclose(tensor, hand.tensor_body_centre, rtol=0, atol=1e-12)
    assert abs(tensor[0, 1]) > 1e-3 and abs(tensor[0, 2]) > 1e-3 and abs(tensor[1, 2]) > 1e-4  # products


def test_payload_frame_parameters_are_about_centre_of_mass(payload_model: SymbolicModel, payload_raw: dict) -> None:
    hand = hand_mass_properties(payload_raw)
    assert np.allclose(_tensor(payload_model.defaults), hand.tensor_centre_of_mass, rtol=0, atol=1e-12)
    assert abs(payload_model.defaults["m"] - hand.mass) < 1e-12
    for i, rotor in enumerate(payload_raw["rotor"], 1):
        position = [payload_model.defaults[f"r{axis}_{i}"] for axis in "xyz"]
        assert np.allclose(position, np.array(rotor["position"]) - hand.centre, rtol=0, atol=1e-14)


def test_payload_frame_tensor_is_positive_definite(payload_model: SymbolicModel) -> None:
    assert np.linalg.eigvalsh(_tensor(payload_model.defaults)).min() > 0


def test_the_numpy_parameter_vector_is_the_symbolic_value(
    model_full: SymbolicModel, payload_model: SymbolicModel
) -> None:
    """The runtime computes p in NumPy; the derivation's symbolic mass properties give the same numbers."""
    from quadsym.runtime.spec.mass import parameter_values

    for model in (model_full, payload_model):
        props, frame = model.mass, model.frame
        at_com = frame.reference == "centre_of_mass"
        tensor = np.array(props.numeric(props.inertia_centre_of_mass if at_com else props.inertia_body_centre), float)
        centre = np.array(props.numeric(props.centre_of_mass), dtype=float).ravel() if at_com else np.zeros(3)
        values = parameter_values(frame)
        assert values["m"] == pytest.approx(float(props.numeric(props.mass)), rel=1e-15)
        assert np.allclose(_tensor(values), tensor, rtol=0, atol=1e-14)
        for i, rotor in enumerate(frame.rotors, 1):
            hub = [values[f"r{axis}_{i}"] for axis in "xyz"]
            assert np.allclose(hub, np.array(rotor.position) - centre, rtol=0, atol=1e-15)
        assert values["k_F"] == frame.value("propeller.k_F") and values["g"] == frame.value("environment.g")
