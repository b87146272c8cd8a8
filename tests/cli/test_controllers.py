"""`wmrlab controllers`: the registry's controllers with where each comes from, and the refused plug-ins."""

import json

from tests.cli_runner import cli_runner

from tests.core.plugin_fixtures import GOOD
from wmrlab.cli.main import app
from wmrlab.core import controllers


def test_lists_the_built_in_controllers_and_the_baselines_as_wmrlab_s():
    result = cli_runner().invoke(app, ["controllers", "--json"])
    assert result.exit_code == 0, result.output
    listing = json.loads(result.output)
    by_name = {c["name"]: c for c in listing["controllers"]}
    assert list(by_name) == list(controllers.names())
    for built_in in controllers.built_in():
        assert by_name[built_in.name]["source"] == "wmrlab"
        assert by_name[built_in.name]["gains"] == list(built_in.gain_names)
    assert by_name["sliding_mode"]["gains"] == ["k0", "k1", "k2", "q1", "q2", "p1", "p2", "kw", "phi"]


def test_the_table_names_a_registered_controller_s_origin():
    controllers.register(GOOD)
    try:
        result = cli_runner().invoke(app, ["controllers"])
    finally:
        controllers.unregister(GOOD.name)
    assert result.exit_code == 0, result.output
    row = next(line for line in result.output.splitlines() if line.startswith(GOOD.name))
    assert row.split()[1:3] == [GOOD.label, GOOD.source] and row.split()[-2:] == ["kv", "kw"]
