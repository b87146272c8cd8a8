"""`wmrlab bound SCENARIO`: the physical bound on RMS e_pose under the scenario's torque limit."""

from __future__ import annotations

from pathlib import Path

import typer

from wmrlab.cli.output import print_json


def bound_command(
    scenario_file: Path = typer.Argument(..., metavar="SCENARIO", help="Scenario file (.toml or .json) or "
                                         "preset:NAME."),
    as_json: bool = typer.Option(False, "--json", help="Print the bound, τ_max, A* and the catch-up time as "
                                 "JSON."),
) -> None:
    """Print the lower bound on RMS e_pose that no controller beats under the scenario's torque limit: the
    tracked point cannot cover more than |v0| t + A* t²/2, so it stays behind a reference that runs away."""
    from wmrlab.core.physical_bound import physical_bound
    from wmrlab.scenario import load_scenario
    from wmrlab.scenario.presets import resolve

    bound = physical_bound(load_scenario(resolve(scenario_file)).to_setup())
    if as_json:
        print_json(bound.as_dict())
        return
    typer.echo(bound.describe())
    if bound.applies:
        typer.echo(f"τ_max {bound.torque_limit:g} N·m per wheel: the tracked point accelerates at most "
                   f"A* = {bound.acceleration_limit:.4g} m/s²; the floor is above 0 until t = "
                   f"{bound.catch_up_time:g} s")
