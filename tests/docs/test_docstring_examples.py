"""The Examples of the Python API's docstrings, shown in the Python API reference, run as written."""

from __future__ import annotations

import doctest
import importlib

import pytest

MODULES = ("wmrlab", "wmrlab.lab.simulation", "wmrlab.lab.tuning", "wmrlab.lab.campaign", "wmrlab.lab.inputs",
           "wmrlab.lab.client", "wmrlab.lab.store", "wmrlab.lab.deploy", "wmrlab.lab.log")


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_run(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder()
    examples = [test for test in finder.find(module, name) if test.examples]
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in examples:
        runner.run(test)
    failed, attempted = runner.summarize(verbose=False)
    assert attempted and not failed, f"{failed} of {attempted} examples of {name} failed (printed above)"
