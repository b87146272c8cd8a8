"""sin and cos on the reference's grid (`phase_grid.sin_cos_on_grid`) against extended-precision truth."""

import numpy as np
import pytest

from wmrlab.core.trajectories.phase_grid import ANCHOR, sin_cos_on_grid

CASES = [  # rate, spacing, start, count
    (1.0 / 5.0, 0.0005, 0, 3000),           # the eight's x phase from t = 0
    (1.0 / 10.0, 0.0005, 3_999_937, 5000),  # its y phase near t = 2,000 s
    (3.0, 0.0005, 123_457, 4000),
    (-50.0, 0.005, 1_000_003, 777),         # a fast negative rate: phases of −250,000 rad
]


def _grid(rate, spacing, start, count):
    s, c = np.full(count + 3, np.nan), np.full(count + 3, np.nan)
    sin_cos_on_grid(rate, spacing, start, count, s, c)
    assert np.isnan(s[count:]).all() and np.isnan(c[count:]).all()  # fills only its count
    return s[:count], c[:count]


def _truth(rate, spacing, start, count):
    """sin and cos of (j·spacing)·rate taken in extended precision, from the same double inputs."""
    phase = np.arange(start, start + count, dtype=np.longdouble) * np.longdouble(spacing) * np.longdouble(rate)
    return np.sin(phase), np.cos(phase), phase.astype(float)


@pytest.mark.parametrize("case", CASES, ids=str)
def test_each_sample_is_as_accurate_as_libm_on_the_phase_in_double(case):
    if np.finfo(np.longdouble).eps >= np.finfo(float).eps:
        pytest.skip("no extended precision on this platform")
    s, c = _grid(*case)
    true_s, true_c, phase = _truth(*case)
    # libm on the phase rounded to double errs by up to half a unit in its last place (times |cos|, |sin| ≤ 1);
    # the anchor and the offset are each rounded once, and the two products and their sum add ≈ 2 eps
    bound = 2 * np.spacing(np.abs(phase)) + 4 * np.finfo(float).eps
    assert (np.abs(s - true_s.astype(float)) <= bound).all()
    assert (np.abs(c - true_c.astype(float)) <= bound).all()
    # and as accurate as libm on the phase computed in double at every sample, (j·spacing)·rate
    rate, spacing, start, count = case
    direct = (np.arange(start, start + count) * spacing) * rate
    for grid, libm, true in ((s, np.sin(direct), true_s), (c, np.cos(direct), true_c)):
        true = true.astype(float)
        assert np.abs(grid - true).max() <= 1.5 * np.abs(libm - true).max() + 4 * np.finfo(float).eps


def test_anchor_samples_are_libm_itself():
    rate, spacing, start, count = 0.1, 0.0005, 12_800, 1000
    s, c = _grid(rate, spacing, start, count)
    j = np.arange(start, start + count)
    at = j % ANCHOR == 0
    phase = (j[at] * spacing) * rate
    np.testing.assert_array_equal(s[at], np.sin(phase))
    np.testing.assert_array_equal(c[at], np.cos(phase))


def test_a_sample_does_not_depend_on_where_its_chunk_starts():
    rate, spacing = 0.2, 0.0005
    whole_s, whole_c = _grid(rate, spacing, 1000, 5000)
    pieces = [_grid(rate, spacing, 1000 + first, n) for first, n in ((0, 1), (1, 63), (64, 1000), (1064, 3936))]
    np.testing.assert_array_equal(np.concatenate([p[0] for p in pieces]), whole_s)
    np.testing.assert_array_equal(np.concatenate([p[1] for p in pieces]), whole_c)
