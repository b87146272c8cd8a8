"""The compiled, chunked reference table against `reference_profile` (numpy over the whole horizon)."""

from dataclasses import dataclass

import numpy as np
import pytest

from wmrlab.core import reference_table as compiled
from wmrlab.core.simulate import reference_table
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear, reference_profile
from wmrlab.errors import SpecError

TRAJECTORIES = [
    Linear(), Linear(vx=-1.0, vy=0.0), Eight(), Eight(ax=2.0, ay=1.0, tx=1.0, ty=2.0), Circle(radius=1.0, omega=3.0),
    Formula("3*sin(t/4)", "2*sin(t/8)"),
    Formula("cos(t)", "sin(t)*cos(t)"),          # the heading turns through ±π: unwrapping across chunks
    Formula("sin(t)**3", "0"),                   # stands still at t = kπ: the held heading
    Formula("0", "0"),                           # never moves: the first sample's heading throughout
    Formula("(t - 3)**2", "0"),                  # starts moving, stops at t = 3 and turns back
]


@dataclass(frozen=True)
class OnTheGrid:
    """A closed form whose numpy derivatives at t = j·spacing, j = 0, 1, …, are its compiled ones."""

    trajectory: object
    spacing: float

    def derivatives(self, t):
        fill, coefficients = self.trajectory.compiled_derivatives()
        D = np.empty((4, 2, len(t)))
        fill(coefficients, self.spacing, 0, len(t), D)
        return D


@pytest.mark.parametrize("trajectory", TRAJECTORIES, ids=lambda tr: str(tr.as_dict()))
def test_compiled_table_equals_reference_profile_bit_for_bit(trajectory, monkeypatch):
    monkeypatch.setattr(compiled, "_CHUNK", 777)  # many chunk borders, one not a divisor of the length
    monkeypatch.setattr(compiled, "_FORMULA_FLOATS", 777 * 8)
    spacing, count = 0.0005, 30001
    table, bad = compiled.build_reference_table(trajectory, spacing, count)
    # from the same derivatives: a formula's are numpy's, a closed form's those on the grid
    source = OnTheGrid(trajectory, spacing) if hasattr(trajectory, "compiled_derivatives") else trajectory
    expected = reference_profile(source, np.arange(count) * spacing)
    assert bad == -1
    np.testing.assert_array_equal(table, expected)


def test_chunks_of_a_formula_shrink_with_its_derivative_tree():
    small = compiled.chunk_samples(Formula("t", "t"))
    large = compiled.chunk_samples(Formula("*".join(f"tanh(t/{k})" for k in range(1, 11)), "t"))
    assert compiled.chunk_samples(Eight()) == compiled._CHUNK
    assert compiled._MIN_CHUNK <= large < small <= compiled._CHUNK


def test_non_finite_reference_names_its_first_time():
    with pytest.raises(SpecError, match=r"t = 1 s") as caught:
        reference_table(Formula("log(1 - t)", "0"), 0.001, 2000)
    assert caught.value.field == "trajectory"


@pytest.mark.parametrize("trajectory", [t for t in TRAJECTORIES if hasattr(t, "compiled_derivatives")],
                         ids=lambda tr: str(tr.as_dict()))
def test_compiled_derivatives_match_numpy_to_the_phase_rounding_and_fill_only_their_count(trajectory):
    fill, coefficients = trajectory.compiled_derivatives()
    D = np.full((4, 2, 5000), np.nan)
    fill(coefficients, 0.0005, 123_457, 4000, D)
    numpy = trajectory.derivatives(np.arange(123_457, 127_457) * 0.0005)
    # the phases reach ~190 rad here: both sides round them to within a unit in the last place of 2⁸ (≈ 3e-14),
    # scaled by each entry's amplitude (|numpy| at most, so amplitude ≤ max |numpy| of its order and axis)
    amplitude = np.abs(numpy).max(axis=2, keepdims=True)
    assert (np.abs(D[:, :, :4000] - numpy) <= 4 * np.spacing(256.0) * amplitude + 1e-300).all()
    assert np.isnan(D[:, :, 4000:]).all()


def test_every_closed_form_trajectory_has_its_compiled_path():
    from wmrlab.core import trajectories

    closed_forms = [kind for kind in trajectories.all() if kind.cls is not Formula]
    assert closed_forms and all(hasattr(kind.cls, "compiled_derivatives") for kind in closed_forms)
