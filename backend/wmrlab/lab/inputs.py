"""What the Python API accepts wherever it takes a scenario, a tuning spec or a campaign: a path, a dict in the
file's schema, a spec object, or the name of a shipped preset (`thesis/eight-origin-bsc_npid`, with or without
`preset:`)."""

from __future__ import annotations

import os
from pathlib import Path
from collections.abc import Mapping
from typing import TYPE_CHECKING, Union

from wmrlab.errors import SpecError
from wmrlab.scenario.presets import PRESET_PREFIX, Preset, is_preset, preset_path
from wmrlab.scenario.presets import presets as shipped_presets

if TYPE_CHECKING:
    from wmrlab.campaigns import CampaignSpec
    from wmrlab.scenario import ScenarioSpec
    from wmrlab.tuning import TuningSpec

# A scenario, tuning spec or campaign as the Python API takes it: a preset name (`"tuning/bsc_npid"`, with or
# without `preset:`), a path to a TOML or JSON file, a dict in the file's schema, or the validated spec itself.
Source = Union[str, "os.PathLike[str]", Mapping[str, object], "ScenarioSpec", "TuningSpec", "CampaignSpec"]


def _document(source: Source, what: str) -> tuple[dict, Path | None]:
    """The document and the directory its relative paths are read from (None for a dict)."""
    from wmrlab.scenario import load_document

    if isinstance(source, Mapping):
        return dict(source), None
    if isinstance(source, (str, os.PathLike)):
        text = os.fspath(source)
        path = Path(text)
        if is_preset(text) or (not path.exists() and not path.suffix):
            path = preset_path(text)
        return load_document(path), path.parent
    raise SpecError(what, type(source).__name__, "a path, a dict, a spec object or a preset name")


def scenario_spec(source: Source) -> ScenarioSpec:
    from wmrlab.scenario import ScenarioSpec

    if isinstance(source, ScenarioSpec):
        return source
    document, _ = _document(source, "scenario")
    return ScenarioSpec.parse(document)


def tuning_spec(source: Source) -> TuningSpec:
    from wmrlab.tuning import TuningSpec

    if isinstance(source, TuningSpec):
        return source
    document, base_dir = _document(source, "spec")
    return TuningSpec.parse(document, base_dir=base_dir)


def campaign_spec(source: Source) -> CampaignSpec:
    from wmrlab.campaigns import CampaignSpec

    if isinstance(source, CampaignSpec):
        return source
    document, base_dir = _document(source, "spec")
    return CampaignSpec.parse(document, base_dir=base_dir)


def presets(kind: str | None = None) -> list[Preset]:
    """The presets shipped with wmrlab.

    Parameters
    ----------
    kind : str, optional
        Only the presets of this kind: ``"scenario"``, ``"tuning"``, ``"campaign"`` or ``"benchmark"``.

    Returns
    -------
    list of Preset
        Each with its ``name`` (what `preset`, `simulate`, `tune` and `campaign` take), ``kind``, ``title`` and
        ``path``.

    Examples
    --------
    >>> import wmrlab
    >>> "tuning/bsc_npid" in [p.name for p in wmrlab.presets("tuning")]
    True
    """
    return shipped_presets(kind)


def preset(name: str) -> ScenarioSpec | TuningSpec | CampaignSpec:
    """A shipped preset loaded as the validated spec of its kind.

    Parameters
    ----------
    name : str
        The preset's name, its path under `experiments/` without the suffix (``"thesis/eight-origin-bsc"``),
        with or without the ``preset:`` prefix.

    Returns
    -------
    ScenarioSpec or TuningSpec or CampaignSpec
        Ready for `simulate`, `tune` or `campaign`, or to be changed first (``spec.model_copy(update=…)``).

    Raises
    ------
    SpecError
        For an unknown name (with the closest names) or a preset of another kind (a benchmark).

    Examples
    --------
    >>> import wmrlab
    >>> wmrlab.preset("thesis/eight-origin-bsc_npid").controller
    'bsc_npid'
    """
    name = name.removeprefix(PRESET_PREFIX)
    kind = next((p.kind for p in shipped_presets() if p.name == name), None)
    if kind is None:
        preset_path(name)  # raises with the closest names
        raise SpecError("preset", name, "not a scenario, tuning or campaign file")
    loader = {"scenario": scenario_spec, "tuning": tuning_spec, "campaign": campaign_spec}.get(kind)
    if kind == "result":
        raise SpecError("preset", name, "a tuning's result; a campaign names it as a controller's "
                                        f"`tuning = \"preset:{name}\"`")
    if loader is None:
        raise SpecError("preset", name, f"a {kind} preset; run it with `wmrlab {kind} preset:{name}`")
    return loader(PRESET_PREFIX + name)
