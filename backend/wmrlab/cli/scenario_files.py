"""The scenario files a command line names: paths, `preset:NAME`s and glob patterns, each loaded and checked
before any is run, an error naming the file it is in."""

from __future__ import annotations

import glob
from dataclasses import dataclass

from wmrlab.errors import UsageError, WmrlabError

_GLOB_CHARACTERS = frozenset("*?[")


@dataclass(frozen=True)
class ScenarioFile:
    """One scenario of the command line: the file as named (`label`), its validated spec and its setup."""

    label: str
    spec: object  # wmrlab.scenario.schema.ScenarioSpec
    setup: object  # wmrlab.core.setup.SimulationSetup


class _InFile(WmrlabError):
    """An error in one of the files: the file's name first; the field and its entries kept for --json."""

    def __init__(self, label: str, error: WmrlabError):
        self.file = label
        self.field = getattr(error, "field", None)
        self.errors = getattr(error, "errors", None)
        super().__init__(f"{label}: {error}")


class FileUsageError(_InFile, UsageError):
    """Something wrong in a file (exit code 2)."""


class FileFailure(_InFile):
    """A failure while running a file's scenario, e.g. its series not written (exit code 1)."""


def in_file(label: str, error: WmrlabError) -> WmrlabError:
    """`error`, of the same kind (usage or failure), with the file it is about named first."""
    return (FileUsageError if isinstance(error, UsageError) else FileFailure)(label, error)


def expand(arguments: list[str]) -> list[str]:
    """The files the arguments name, in order, each once: a glob pattern (with `*`, `?` or `[`, and not an
    existing file's name) becomes its matches, sorted; one that matches nothing is a usage error."""
    from pathlib import Path

    names: list[str] = []
    for argument in arguments:
        if argument.startswith("preset:") or not _GLOB_CHARACTERS & set(argument) or Path(argument).exists():
            names.append(argument)
            continue
        matches = sorted(glob.glob(argument, recursive=True))
        if not matches:
            raise UsageError(f"{argument}: no file matches this pattern")
        names.extend(matches)
    return list(dict.fromkeys(names))


def load_all(arguments: list[str]) -> list[ScenarioFile]:
    """Every scenario the arguments name, loaded and validated (its setup built) before any runs, so that a
    mistake in the last file is reported before the first one simulates."""
    from wmrlab.scenario.loading import load_document
    from wmrlab.scenario.schema import ScenarioSpec

    loaded = []
    for label in expand(arguments):
        document = load_document(label)  # its errors name the file already
        try:
            spec = ScenarioSpec.parse(document)
            setup = spec.to_setup()
        except WmrlabError as error:
            raise in_file(label, error) from None
        loaded.append(ScenarioFile(label, spec, setup))
    return loaded
