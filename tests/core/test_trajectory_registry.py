"""The trajectory registry: each type's parameters agree with its dataclass, and the spec follows them."""

from __future__ import annotations

import dataclasses

import pytest

from wmrlab.core import trajectories
from wmrlab.errors import SpecError
from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.schema import ScenarioSpec
from wmrlab.scenario.trajectory import SPECS


def test_the_built_in_types_are_registered_and_an_unknown_one_is_named():
    assert {"linear", "eight", "circle", "formula"} <= set(trajectories.names())
    assert [trajectories.get(n).name for n in trajectories.names()] == list(trajectories.names())
    with pytest.raises(SpecError) as caught:
        trajectories.get("spiral")
    assert str(caught.value) == f"trajectory.type: got 'spiral'; allowed: {', '.join(trajectories.names())}"


@pytest.mark.parametrize("kind", trajectories.all(), ids=lambda k: k.name)
def test_the_parameters_are_the_dataclass_fields_with_the_same_defaults(kind):
    fields = [f for f in dataclasses.fields(kind.cls) if f.init]
    assert [f.name for f in fields] == [p.name for p in kind.parameters]
    for f, p in zip(fields, kind.parameters):
        expected = None if f.default is dataclasses.MISSING else f.default
        assert p.default == expected and p.unit and p.description


@pytest.mark.parametrize("kind", trajectories.all(), ids=lambda k: k.name)
def test_the_spec_takes_each_parameter_default_and_bounds_from_the_registry(kind):
    model = SPECS[kind.name]
    values = {p.name: p.example for p in kind.parameters if p.kind == "expression"}
    built = ScenarioSpec.parse({"controller": "bsc", "trajectory": {"type": kind.name, **values}})
    assert built.to_setup().trajectory == kind.build({p.name: getattr(built.trajectory, p.name)
                                                      for p in kind.parameters})
    assert type(built.trajectory) is model
    for p in kind.parameters:
        if p.maximum is None:
            continue
        with pytest.raises(SpecValidationError) as caught:
            ScenarioSpec.parse({"controller": "bsc", "trajectory": {"type": kind.name, **values,
                                                                   p.name: p.maximum * 2 + 1}})
        assert caught.value.errors[0]["field"] == f"trajectory.{p.name}"


def test_a_refused_zero_and_a_formula_that_does_not_parse_are_named():
    with pytest.raises(SpecValidationError, match=r"trajectory.omega: got 0; must not be 0 \(the reference"):
        ScenarioSpec.parse({"controller": "bsc", "trajectory": {"type": "circle", "omega": 0}})
    with pytest.raises(SpecValidationError, match="trajectory.x: got 'sin\\('"):
        ScenarioSpec.parse({"controller": "bsc", "trajectory": {"type": "formula", "x": "sin(", "y": "t"}})
