"""A campaign's kind as its index lists it, read from its normalised spec's axes."""

from __future__ import annotations

import pytest

from wmrlab.campaigns import CampaignSpec
from wmrlab.campaigns.kind import campaign_kind

AMPLITUDES = {"amplitude": {"linspace": [0, 4, 3]}}
MASS = {"mass": {"within_percent": 10}}


@pytest.mark.parametrize(("vary", "samples", "kind"), [
    ({"disturbance": AMPLITUDES}, 1, "sweep"),
    ({"disturbance": {**AMPLITUDES, "frequency": {"values": [1, 2]}}}, 1, "2-D grid"),
    ({"plant": MASS}, 5, "Monte Carlo"),
    ({"disturbance": AMPLITUDES, "plant": MASS}, 4, "sweep × Monte Carlo"),
])
def test_the_kind_follows_the_grid_and_random_axes(vary, samples, kind):
    spec = CampaignSpec.parse({"base": {"duration": 1.0}, "samples": samples, "seed": 1, "vary": vary})
    assert campaign_kind(spec.normalised()) == kind
