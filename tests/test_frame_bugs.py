"""Frames the checks let through before (a tester's findings): measured tensors that are no rigid body's about the
centre of mass or ignore moved masses, payload names that drop other masses, releases that leave no rigid body,
axes whose norm overflows or that give no lift, a yaw row of 1e-8 taken for full rank, and one tilted rotor of a
hexa ending in a SymPy traceback."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from support import paper_frame_text, point_tensor, replace_once, write_frame

from quadsym.derive.model import derive_model
from quadsym.runtime.errors import InputError
from quadsym.runtime.spec.authority import check_authority
from quadsym.runtime.spec.frame import FRAMES, Frame, bundled_frames, load_frame
from quadsym.runtime.spec.mass import FrameWarning, parameter_values
from quadsym.runtime.spec.options import Variant

PAPER_MASS = 5.6  # kg: body 2.4 and four rotors of 0.8 (Table 1)
PAPER_COM_Z = 4 * 0.8 * 0.15 / PAPER_MASS  # m above the body centre
STOCK_TENSOR = "tensor = [[0.5, 0, 0], [0, 0.57, 0], [0, 0, 0.9]]"  # the paper frame's commented measured override


def _measured(tensor: str) -> str:
    return replace_once(paper_frame_text(), r"^# tensor = .*$", tensor)


def _with_payloads(text: str, *payloads: tuple[str, tuple[float, float, float], float]) -> str:
    tables = "".join(
        f'[[payload]]\nname = "{name}"\nposition = {list(position)}\nmass = {mass}\n\n'
        for name, position, mass in payloads
    )
    return replace_once(text, r"^\[propeller\]", tables + "[propeller]")


def _refused(tmp_path: Path, name: str, text: str) -> InputError:
    path = write_frame(tmp_path, name, text)
    with pytest.raises(InputError) as caught:
        load_frame(path)
    assert caught.value.source == str(path)
    return caught.value


def _quiet_load(path: Path) -> Frame:
    """Load a frame, failing on any warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return load_frame(path)


# ---- 1. measured tensors ---------------------------------------------------------------------------------------


def test_measured_tensor_not_positive_definite_about_the_centre_of_mass_is_refused(tmp_path: Path) -> None:
    """Positive definite about the body centre, but m·zc² = 0.0411 kg·m² more than I_xx = 0.03 about the centre of
    mass 0.0857 m above it: I_xx there is 0.03 − 5.6·0.0857² = −0.0111."""
    error = _refused(tmp_path, "com_not_pd", _measured("tensor = [[0.03, 0, 0], [0, 0.6, 0], [0, 0, 0.62]]"))
    assert error.key == "inertia.tensor"
    assert "not positive definite" in error.problem and "centre of mass" in error.problem
    assert f"{0.03 - PAPER_MASS * PAPER_COM_Z**2:.6g}" in error.problem  # −0.0111429


def test_measured_tensor_breaking_the_triangle_inequality_about_the_centre_of_mass_is_refused(tmp_path: Path) -> None:
    """0.1 + 0.85 ≥ 0.9 about the body centre; about the centre of mass 0.0589 + 0.809 < 0.9."""
    error = _refused(tmp_path, "com_triangle", _measured("tensor = [[0.1, 0, 0], [0, 0.85, 0], [0, 0, 0.9]]"))
    assert error.key == "inertia.tensor" and "triangle inequality" in error.problem
    assert f"{0.1 - PAPER_MASS * PAPER_COM_Z**2:.6g}" in error.problem


def test_measured_tensor_beside_moved_arms_and_a_payload_is_warned_about(tmp_path: Path) -> None:
    """The stock tensor kept after the arms grew from 0.35 to 0.5 m and a camera was added: the rotors alone give
    I_zz ≥ 4·0.8·2·0.5² = 1.6 kg·m² about the centre of mass, the tensor says 0.9."""
    stock = _measured(STOCK_TENSOR)
    assert _quiet_load(write_frame(tmp_path, "stock", stock)).inertia_override is not None  # consistent: no warning
    longer = stock.replace("0.35", "0.5")
    longer = _with_payloads(longer, ("camera", (0.3, 0.0, -0.1), 0.5))
    with pytest.warns(FrameWarning) as caught:
        frame = load_frame(write_frame(tmp_path, "longer", longer))
    assert {abs(c) for r in frame.rotors for c in r.position[:2]} == {0.5}
    (message,) = [str(w.message) for w in caught]
    assert "inertia.tensor" in message and "'camera'" in message and "rotor hubs" in message
    assert "longer.toml" in message


def test_the_bundled_measured_tensors_load_without_a_warning() -> None:
    for path in bundled_frames():
        _quiet_load(path)


# ---- 2. payload names and releases -------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["rotor2", "body"])
def test_payload_named_like_a_rotor_or_the_body_is_refused(tmp_path: Path, name: str) -> None:
    """Releasing it would have taken that rotor's or the body's inertia out of a measured tensor too."""
    text = _with_payloads(_measured(STOCK_TENSOR), (name, (0.1, 0.0, -0.1), 0.3))
    error = _refused(tmp_path, f"payload_{name}", text)
    assert error.key == "payload[1].name" and repr(name) in error.problem


def test_two_payloads_of_one_name_are_refused(tmp_path: Path) -> None:
    text = _with_payloads(paper_frame_text(), ("camera", (0.1, 0.0, -0.1), 0.3), ("camera", (-0.1, 0.0, -0.1), 0.2))
    error = _refused(tmp_path, "twins", text)
    assert error.key == "payload[2].name" and "payload[1]" in error.problem


def test_part_named_like_a_payload_is_refused(tmp_path: Path) -> None:
    part = '[[part]]\nname = "camera"\nshape = "sphere"\nmass = 0.2\nradius = 0.05\nposition = [0, 0, -0.1]\n\n'
    text = _with_payloads(paper_frame_text(), ("camera", (0.1, 0.0, -0.1), 0.3))
    text = replace_once(text, r"^\[propeller\]", part + "[propeller]")
    error = _refused(tmp_path, "part_twin", text)
    assert error.key == "part[1].name"


def test_release_leaving_a_negative_inertia_is_refused(tmp_path: Path) -> None:
    """3 kg at x = 0.45 m adds 3·0.45² = 0.6075 kg·m² to I_yy; the measured 0.57 cannot have held it."""
    text = _with_payloads(_measured(STOCK_TENSOR), ("camera", (0.45, 0.0, 0.0), 3.0))
    with pytest.warns(FrameWarning):
        frame = load_frame(write_frame(tmp_path, "heavy_camera", text))
    with pytest.raises(InputError) as caught:
        parameter_values(frame, released_names=["camera"])
    assert caught.value.key == "payload[1]" and "not positive definite" in caught.value.problem


def test_release_leaving_a_rigid_body_gives_the_tensor_less_the_payload(tmp_path: Path) -> None:
    text = _with_payloads(_measured(STOCK_TENSOR), ("camera", (0.1, 0.0, 0.0), 0.3))
    frame = _quiet_load(write_frame(tmp_path, "light_camera", text))
    after = parameter_values(frame, released_names=["camera"])
    less = np.diag([0.5, 0.57, 0.9]) - point_tensor(0.3, np.array([0.1, 0.0, 0.0]))
    assert (after["m"], after["I_xx"], after["I_yy"], after["I_zz"]) == pytest.approx(
        (PAPER_MASS, less[0, 0], less[1, 1], less[2, 2]), rel=1e-12
    )


# ---- 3. rotor axes -------------------------------------------------------------------------------------------------


def _first_axis(axis: str) -> str:
    return replace_once(paper_frame_text(), r"^spin = -1$", f"spin = -1\naxis = {axis}")


def test_huge_axis_components_are_normalised_not_overflowed(tmp_path: Path) -> None:
    """|(1e300, 0, 1e300)| overflows to inf: the axis became (0, 0, 0) and the error blamed positions and spins."""
    frame = load_frame(write_frame(tmp_path, "huge_axis", _first_axis("[1e300, 0, 1e300]")))
    half = math.sqrt(0.5)
    assert frame.rotors[0].axis == pytest.approx((half, 0.0, half), rel=1e-15)
    tiny = load_frame(write_frame(tmp_path, "tiny_axis", _first_axis("[0, 1e-300, 0]")))
    assert tiny.rotors[0].axis == (0.0, 1.0, 0.0)


def test_all_horizontal_axes_are_refused_naming_the_axis(tmp_path: Path) -> None:
    text = paper_frame_text().replace("spin = -1\n", "spin = -1\naxis = [1, 0, 0]\n")
    text = text.replace("spin = 1\n", "spin = 1\naxis = [0, 1, 0]\n")
    error = _refused(tmp_path, "sideways", text)
    assert error.key == "rotor[1].axis" and "axis" in error.problem and "hubs" not in error.problem


# ---- 4. authority in physical units --------------------------------------------------------------------------------

_PAPER_B = np.array(  # the paper frame's thrust mixer about its centre of mass, per N of each rotor's thrust
    [[1, 1, 1, 1], [0.35, 0.35, -0.35, -0.35], [0.35, -0.35, -0.35, 0.35], [0.03, -0.03, 0.03, -0.03]], dtype=float
)


def test_the_paper_mixer_has_authority() -> None:
    check_authority(_PAPER_B, (-1, 1, -1, 1), "paper")


@pytest.mark.parametrize("yaw", [1e-8, 1e-17])
def test_a_yaw_row_of_nothing_is_refused_naming_yaw(yaw: float) -> None:
    """Each row scaled by its own largest entry made 1e-8 look like 1: full rank, and the vehicle spun away."""
    b = _PAPER_B.copy()
    b[3] *= yaw / 0.03
    with pytest.raises(InputError) as caught:
        check_authority(b, (-1, 1, -1, 1), "weak_yaw")
    assert caught.value.key == "rotor" and "M_z" in caught.value.problem


def _cancelled_yaw_frame(tmp_path: Path) -> Path:
    """The paper frame with each axis tilted tangentially, along its spin, by tan t = (k_m/k_F)/|r| = 0.03/0.495:
    the tilt's yaw moment cancels the drag torque; at equal thrusts the lateral forces cancel too."""
    text = paper_frame_text()
    lean = math.atan(0.03 / (0.35 * math.sqrt(2)))
    for x, y, spin in [(-1, 1, -1), (1, 1, 1), (1, -1, -1), (-1, -1, 1)]:  # rotors 1-4 (docs/conventions.md)
        phi = math.atan2(y, x)
        axis = [-spin * math.sin(lean) * math.sin(phi), spin * math.sin(lean) * math.cos(phi), math.cos(lean)]
        text = replace_once(text, rf"^spin = {spin}$(?!\naxis)", f"spin = {spin}\naxis = {axis!r}")
    return write_frame(tmp_path, "cancelled_yaw", text)


def test_tilts_cancelling_the_yaw_moment_are_refused_at_derivation(tmp_path: Path) -> None:
    path = _cancelled_yaw_frame(tmp_path)
    frame = load_frame(path)
    assert frame.tilted
    with pytest.raises(InputError) as caught:
        derive_model(frame, Variant.PAPER)
    assert caught.value.source == str(path) and caught.value.key == "rotor"
    assert "M_z" in caught.value.problem and "axes" in caught.value.problem


# ---- 5. one tilted rotor of a hexa -------------------------------------------------------------------------------


@pytest.mark.parametrize("degrees", [4.0, 20.0])
def test_one_tilted_rotor_of_a_hexa_is_refused_with_the_reason(tmp_path: Path, degrees: float) -> None:
    """Rotor 1 at 30° turned about its arm: its lateral force is cancelled by nothing, so the 6-row mixer is singular
    (SymPy's NonInvertibleMatrixError before) and level hover would need it stopped."""
    t = math.radians(degrees)
    axis = [-math.sin(t) * -math.sin(math.radians(30)), -math.sin(t) * math.cos(math.radians(30)), math.cos(t)]
    text = replace_once(
        (FRAMES / "hexa_x.toml").read_text(encoding="utf-8"),
        r"^position = \[0\.1862, 0\.1075, 0\.037\]$",
        f"position = [0.1862, 0.1075, 0.037]\naxis = {axis!r}",
    )
    path = write_frame(tmp_path, "hexa_one_tilted", text)
    with pytest.raises(InputError) as caught:
        derive_model(load_frame(path), Variant.PAPER)
    assert caught.value.source == str(path) and caught.value.key == "rotor"
    assert "no level hover" in caught.value.problem
    assert "tilted axis of rotor(s) [1] gives a lateral force" in caught.value.problem
