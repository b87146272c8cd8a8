"""User-facing specifications (scenario files, REST bodies), validated and turned into core objects."""

from wmrlab.scenario.errors import SpecValidationError, describe_errors
from wmrlab.scenario.loading import load_document, load_scenario
from wmrlab.scenario.schema import ScenarioSpec

__all__ = ["ScenarioSpec", "SpecValidationError", "describe_errors", "load_document", "load_scenario"]
