"""Where a benchmark's scenarios come from. Each entry of a spec's `scenarios` is one of

    "eight-p1_2_90+disturbance"          a scenario of the shipped suite (`suite.py`)
    "turtlebot3_burger/eight-origin"     a scenario of the machine suite (`machine_suite.py`)
    "suite:machine"                      every scenario of a suite (default, machine)
    "preset:thesis/eight-origin-bsc"     a shipped scenario preset (`wmrlab presets list`)
    {name = "mine", robot = "turtlebot3_burger", as_built = true, …}   an inline scenario table, named
    "my-robot.toml"                      a scenario file relative to the spec (the command line only:
                                         `inline_scenario_files` reads it into an inline table)

A cell names its scenario by the entry's name (an inline table's `name`); the spec keeps the inline tables by
name in `scenario_tables`, so that its normalised form runs again anywhere, without files.
"""

from __future__ import annotations

from pathlib import Path

from wmrlab.benchmark.machine_suite import is_machine_name, machine_names, machine_scenario
from wmrlab.benchmark.suite import suite_names, suite_scenario
from wmrlab.errors import SpecError, WmrlabError

SUITE_PREFIX = "suite:"
SUITES = {"default": suite_names, "machine": machine_names}
FILE_SUFFIXES = (".toml", ".json")
MAX_NAME = 100


def _preset_names() -> tuple[str, ...]:
    from wmrlab.scenario.presets import presets

    return tuple(p.name for p in presets("scenario"))


def _is_file(entry: str) -> bool:
    return entry.lower().endswith(FILE_SUFFIXES) and not entry.startswith("preset:")


def split_entries(entries: list, tables: dict | None = None) -> tuple[list, dict, list[dict]]:
    """(names, inline tables by name, errors) of a spec's `scenarios`: suites expanded, each inline table
    replaced by its `name`. Errors name `scenarios.i`."""
    names, tables, errors = [], dict(tables or {}), []
    for i, entry in enumerate(entries):
        field = f"scenarios.{i}"
        if isinstance(entry, str) and entry.startswith(SUITE_PREFIX):
            suite = entry.removeprefix(SUITE_PREFIX)
            if suite not in SUITES:
                allowed = ", ".join(SUITE_PREFIX + s for s in SUITES)
                errors.append(_error(field, entry, f"allowed suites: {allowed}"))
            else:
                names += SUITES[suite]()
        elif isinstance(entry, dict):
            name = entry.get("name")
            problem = _name_problem(name)
            if problem:
                errors.append(_error(f"{field}.name", name, problem))
            elif name in tables and tables[name] != entry:
                errors.append(_error(f"{field}.name", name, "each inline scenario's name at most once"))
            else:
                tables[name] = dict(entry)
                names.append(name)
        elif isinstance(entry, str) and _is_file(entry):
            errors.append(_error(field, entry, "scenario files are read by `wmrlab benchmark SPEC` only; "
                                               "give the scenario inline (a table with a name) or a preset:NAME"))
        else:
            names.append(entry)
    return names, tables, errors


def _name_problem(name) -> str | None:
    if not isinstance(name, str) or not name.strip():
        return "an inline scenario needs a name (a string), the name its cells and tables show"
    if len(name) > MAX_NAME or "|" in name:
        return f"at most {MAX_NAME} characters, no '|'"
    if name.startswith(("preset:", SUITE_PREFIX)) or name in suite_names() or is_machine_name(name):
        return "a name of its own, not a suite scenario's or a preset's"
    return None


def _error(field: str, value, message: str) -> dict:
    return {"field": field, "value": value, "message": message}


def name_problem(name, tables: dict) -> str | None:
    """Why `name` is no benchmark scenario, or None."""
    if not isinstance(name, str):
        return "a scenario name, suite:NAME, preset:NAME or an inline table with a name"
    if name in tables or name in suite_names() or is_machine_name(name):
        return None
    if name.startswith("preset:"):
        preset = name.removeprefix("preset:")
        if preset in _preset_names():
            return None
        return "not a shipped scenario preset; `wmrlab presets list --kind scenario` shows them"
    return (f"allowed: a suite scenario ({', '.join(suite_names()[:3])}, …), a machine scenario "
            f"({machine_names()[0]}, …), suite:NAME, preset:NAME or an inline table with a name")


def scenario_document(name: str, tables: dict) -> dict:
    """The scenario document (its controller and gains, if any, are the tuning's to replace) of a name."""
    if name in tables:
        return dict(tables[name])
    if is_machine_name(name):
        return machine_scenario(name)
    if name.startswith("preset:"):
        from wmrlab.scenario.loading import load_document
        from wmrlab.scenario.presets import preset_path

        return load_document(preset_path(name))
    return suite_scenario(name)


def inline_scenario_files(document: dict, base_dir: Path) -> dict:
    """The spec document with each scenario file of `scenarios` (a .toml or .json path relative to
    `base_dir`) read into an inline table named by its `name`, else by its file's stem."""
    from wmrlab.scenario.loading import load_document

    entries = document.get("scenarios")
    if not isinstance(entries, list):
        return document
    inlined = []
    for i, entry in enumerate(entries):
        if isinstance(entry, str) and _is_file(entry):
            path = Path(entry) if Path(entry).is_absolute() else base_dir / entry
            try:
                table = load_document(path)
            except WmrlabError as exc:
                raise SpecError(f"scenarios.{i}", entry, str(exc)) from None
            entry = {**table, "name": table.get("name") or Path(entry).stem}
        inlined.append(entry)
    return {**document, "scenarios": inlined}
