"""The controllers and trajectory types as Markdown tables, read from the registries (never typed by hand)."""

from __future__ import annotations


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def controllers_table() -> str:
    """The controllers shipped with wmrlab, in registry order, with their gains and defaults."""
    from wmrlab.core import controllers

    lines = ["| name | label | equations | gains (default) | what |", "|---|---|---|---|---|"]
    for c in controllers.built_in():
        gains = ", ".join(f"`{g.name}` {g.default:g}" for g in c.gains)
        lines.append(f"| `{c.name}` | {_cell(c.label)} | {_cell(', '.join(c.equations))} | {gains} | "
                     f"{_cell(c.description)} |")
    return "\n".join(lines)


def trajectories_table() -> str:
    """The trajectory types in registry order with their parameters, units and defaults."""
    from wmrlab.core import trajectories

    lines = ["| type | reference | parameters (unit, default) |", "|---|---|---|"]
    for t in trajectories.all():
        parameters = ", ".join(f"`{p.name}` ({p.unit or '—'}, {'required' if p.default is None else p.default})"
                               for p in t.parameters)
        lines.append(f"| `{t.name}` | {_cell(t.description)} | {_cell(parameters)} |")
    return "\n".join(lines)


def controller_names() -> str:
    """The built-in controllers' names as inline code, comma-separated."""
    from wmrlab.core import controllers

    return ", ".join(f"`{c.name}`" for c in controllers.built_in())


def trajectory_names() -> str:
    """The trajectory types' names as inline code, comma-separated."""
    from wmrlab.core import trajectories

    return ", ".join(f"`{name}`" for name in trajectories.names())


def controller_sections() -> str:
    """One section per built-in controller: its label, its module's docstring (the law, its source and the
    choices made) and its gains with symbol, unit, default and GA bounds."""
    import importlib

    from wmrlab.core import controllers

    sections = []
    for c in controllers.built_in():
        doc = importlib.import_module(c.law.__module__).__doc__ or ""
        gains = ["| gain | symbol | unit | default | bounds | what |", "|---|---|---|---|---|---|"]
        gains += [f"| `{g.name}` | {_cell(g.title)} | {_cell(g.unit)} | {g.default:g} | "
                  f"[{g.bounds[0]:g}, {g.bounds[1]:g}] | {_cell(g.description)} |" for g in c.gains]
        read = ", ".join(f"`{o}`" for o in c.options)
        options = f"Scenario options it reads: {read}.\n\n" if c.options else ""
        sections.append(f"## `{c.name}`: {c.label}\n\n{doc.strip()}\n\n{options}" + "\n".join(gains))
    return "\n\n".join(sections)


def packages_table() -> str:
    """wmrlab's top-level packages with the first paragraph of each one's docstring."""
    import importlib
    import pkgutil

    import wmrlab

    lines = ["| package | what it holds |", "|---|---|"]
    for module in pkgutil.iter_modules(wmrlab.__path__):
        if module.ispkg:
            doc = (importlib.import_module(f"wmrlab.{module.name}").__doc__ or "").strip().split("\n\n")[0]
            lines.append(f"| `backend/wmrlab/{module.name}/` | {_cell(' '.join(doc.split()))} |")
    return "\n".join(lines)
