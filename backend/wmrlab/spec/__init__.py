"""User-facing specifications (scenario files, REST bodies), validated and turned into core objects."""

from wmrlab.spec.errors import SpecValidationError, describe_errors
from wmrlab.spec.loading import load_document, load_scenario
from wmrlab.spec.scenario import ScenarioSpec

__all__ = ["ScenarioSpec", "SpecValidationError", "describe_errors", "load_document", "load_scenario"]
