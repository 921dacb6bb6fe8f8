"""Modal analysis: exact condensation of massless DOFs, mode descriptions."""

import numpy as np

from dpflutter.coupling.system import build_system
from dpflutter.model import load_model
from dpflutter.structure.modes import natural_modes

EXAMPLE = "examples/p2006t.yaml"


def test_massless_dof_is_condensed_exactly():
    # ground -k- m -k- (massless) -k- m: the massless node makes the two outer springs act in
    # series (k/2), so the exact frequencies are those of [[3k/2, -k/2], [-k/2, k/2]] / m.
    k, m = 1000.0, 2.0
    stiffness = k * np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])
    mass = np.diag([m, 0.0, m])
    exact = np.sqrt(np.linalg.eigvalsh(np.array([[1.5 * k, -0.5 * k], [-0.5 * k, 0.5 * k]]) / m)) / (2 * np.pi)
    modes = natural_modes(stiffness, mass)
    np.testing.assert_allclose(modes.frequencies_hz, exact, rtol=1e-12)
    # the condensed shape satisfies the static equation of the massless DOF
    assert np.abs(stiffness[1] @ modes.shapes).max() < 1e-9 * k


def test_p2006t_clean_wing_modes_are_described_by_their_motion():
    model = load_model(EXAMPLE)
    system = build_system(model, "wing-only", density=0.0)
    modes = natural_modes(system.matrix("stiffness", 0.0), system.mass, system.labels)
    assert modes.descriptions[0] == "1st bending"
    assert any(d.startswith("1st torsion") for d in modes.descriptions[:4])
    assert np.all(np.diff(modes.frequencies_hz) >= 0)
