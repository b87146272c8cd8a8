"""A long run takes its reference a span at a time (`simulate._simulate_in_spans`): the same numbers bit for bit
as the loop on the whole table, for every shape, a divergence, a standing start, and a non-finite reference."""

import importlib
from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core import reference_table as compiled
from wmrlab.core.reference_table import ReferenceStream, build_reference_table
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear
from wmrlab.errors import SpecError

entry = importlib.import_module("wmrlab.core.simulate")  # the module, not the function wmrlab.core exports

SHAPES = [Eight(), Linear(), Circle(radius=1.0, omega=3.0), Formula("cos(t)", "sin(t)*cos(t)"),
          Formula("sin(t)**3", "0"), Formula("(t - 3)**2", "0")]


def whole_then_spans(setup, monkeypatch, span_steps=64):
    whole = entry.simulate(setup)  # 3,000 steps: the whole table, cached
    monkeypatch.setattr(entry, "_CACHED_STEPS", 100)
    monkeypatch.setattr(entry, "_SPAN_STEPS", span_steps)
    monkeypatch.setattr(compiled, "_CHUNK", 97)  # chunk borders that are not span borders
    calls = []
    monkeypatch.setattr(entry, "_simulate_in_spans", lambda s, f=entry._simulate_in_spans: calls.append(s) or f(s))
    monkeypatch.setattr(entry, "reference_table", lambda *a: pytest.fail("the whole table was built"))
    return whole, entry.simulate(setup), calls


def assert_same(whole, spans):
    np.testing.assert_array_equal(spans.series, whole.series)
    np.testing.assert_array_equal(np.array(list(spans.metrics.as_dict().values()), dtype=float),
                                  np.array(list(whole.metrics.as_dict().values()), dtype=float))


@pytest.mark.parametrize("controller", ["bsc", "bsc_pid", "bsc_npid"])
@pytest.mark.parametrize("shape", SHAPES, ids=lambda tr: str(tr.as_dict()))
def test_a_run_in_spans_equals_the_loop_on_the_whole_table(shape, controller, monkeypatch):
    setup = SimulationSetup(controller, trajectory=shape, duration=3.0, initial_pose=(0.5, -0.3, 0.4))
    whole, spans, calls = whole_then_spans(setup, monkeypatch)
    assert calls == [setup] and len(spans.series) == setup.steps + 1
    assert_same(whole, spans)


def test_a_run_that_diverges_in_its_third_span_stops_there_as_on_the_whole_table(monkeypatch):
    wild = replace(SimulationSetup("bsc").gains, kx=-2.0, ky=-5.0)  # an unstable loop
    setup = SimulationSetup("bsc", trajectory=Eight(), duration=3.0, gains=wild, divergence_bound=0.2,
                            initial_pose=(0.5, 0.5, 0.0))
    whole, spans, _ = whole_then_spans(setup, monkeypatch, span_steps=16)
    assert whole.metrics.diverged and 2 * 16 < len(whole.series) < setup.steps
    assert_same(whole, spans)


def test_a_reference_standing_through_the_first_block_takes_the_whole_table(monkeypatch):
    setup = SimulationSetup("bsc", trajectory=Formula("(abs(t - 1) + t - 1)**2", "0"), duration=3.0)
    whole = entry.simulate(setup)
    monkeypatch.setattr(entry, "_CACHED_STEPS", 100)
    monkeypatch.setattr(entry, "_SPAN_STEPS", 64)
    spans = entry.simulate(setup)
    assert entry._simulate_in_spans(setup) is None
    assert_same(whole, spans)


def test_a_reference_non_finite_after_the_run_diverged_is_refused_all_the_same(monkeypatch):
    monkeypatch.setattr(entry, "_CACHED_STEPS", 100)
    monkeypatch.setattr(entry, "_SPAN_STEPS", 64)
    wild = replace(SimulationSetup("bsc").gains, kx=-2.0, ky=-5.0)  # an unstable loop
    setup = SimulationSetup("bsc", trajectory=Formula("t", "log(2.5 - t)"), duration=3.0, gains=wild,
                            divergence_bound=0.05, initial_pose=(0.0, 0.9, 0.0))
    finite = entry.simulate(replace(setup, trajectory=Formula("t", "log(4 - t)")))
    assert finite.metrics.diverged and finite.metrics.diverged_at < 1.0  # in a span long before t = 2.5 s
    with pytest.raises(SpecError, match=r"t = 2.5 s") as caught:
        entry.simulate(setup)
    assert caught.value.field == "trajectory"


def test_the_stream_in_blocks_equals_the_table_and_refuses_rows_past_its_end(monkeypatch):
    monkeypatch.setattr(compiled, "_CHUNK", 101)
    table, _ = build_reference_table(Eight(), 0.0005, 5001)
    stream, block, rows = ReferenceStream(Eight(), 0.0005, 5001), np.empty((333, 7)), []
    while stream.next_row < 5001:
        count = min(333, 5001 - stream.next_row)
        stream.fill(block, count)
        rows.append(block[:count].copy())
    np.testing.assert_array_equal(np.concatenate(rows), table)
    with pytest.raises(ValueError, match="rows: 1 from row 5001"):
        stream.fill(block, 1)
