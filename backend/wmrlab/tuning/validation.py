"""A tuning validated in another physics engine: its best distinct gain sets re-simulated there and in
wmrlab's own model, each set's objective in both and their ratio, and how well the two rankings agree.

The candidates are the gain sets the tuning recorded — each generation's best, the best distinct sets it
scored (`leaders.Leaders`, kept by the service's tune jobs) and, for NSGA-II, its front — distinct, ordered by
the objective they were found with, the best `top` kept. Each is simulated on every
scenario of the spec in wmrlab's own model and with the scenario's plant in the engine (a generated model
unless the scenario gives its own), and scored by the spec's objective as the tuning scores it: the weighted
sum over the scenarios, a diverged run penalised (`wmrlab.tuning.objective`), without the constraints'
penalties. The agreement is Spearman's rank correlation between the two columns (`scipy.stats.spearmanr`;
None when either column is constant).
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Mapping

import numpy as np
from scipy.stats import spearmanr

from wmrlab.core.gains import gain_names
from wmrlab.scenario.engine import ENGINE_FIELDS
from wmrlab.scenario.schema import ScenarioSpec
from wmrlab.tuning.objective import PopulationObjective
from wmrlab.tuning.spec import TuningSpec
from wmrlab.tuning.validate_spec import ValidateSpec


def candidates(history: Iterable[Mapping], front: Iterable[Mapping] | None, objective: str,
               top: int) -> list[tuple[dict[str, float], float]]:
    """The best `top` distinct (gains, objective) pairs of a tuning's history (`best_gains`, `best`) and
    front (`gains`, `<objective>`), best first."""
    found: dict[tuple, tuple[dict[str, float], float]] = {}
    pairs = [(entry["best_gains"], entry["best"]) for entry in history]
    pairs += [(entry["gains"], entry[objective]) for entry in front or ()]
    for gains, value in pairs:
        key = tuple(sorted((name, float(v)) for name, v in gains.items()))
        if key not in found or value < found[key][1]:
            found[key] = ({name: float(v) for name, v in gains.items()}, float(value))
    return sorted(found.values(), key=lambda pair: pair[1])[:top]


def in_engine(scenario: ScenarioSpec, engine: str | None) -> ScenarioSpec:
    """`scenario` with its plant in `engine` (None: wmrlab's own model), its other fields as they are."""
    data = scenario.normalised()
    plant = dict(data.get("plant") or data["robot"])
    if engine is None:
        plant = {k: v for k, v in plant.items() if k not in ENGINE_FIELDS}
    else:
        plant["engine"] = engine
    return ScenarioSpec.parse({**data, "plant": plant})


def validate_gains(spec: TuningSpec, gain_sets: list[dict[str, float]],
                   validate: ValidateSpec | None = None) -> dict:
    """Every gain set's objective in wmrlab's model and in the engine of `validate` (default: the spec's
    `[validate]`, else MuJoCo): {engine, objective, sets: [{gains, wmrlab, <engine>, ratio}], spearman,
    p_value, elapsed}. The ratio is the engine's objective over wmrlab's."""
    validate = validate or spec.validate_in or ValidateSpec()
    start = time.monotonic()
    names = gain_names(spec.controller)
    rows = np.array([[gains[name] for name in names] for gains in gain_sets], dtype=float)
    columns = {}
    for engine in (None, validate.engine):
        scenarios = [(in_engine(scenario, engine), weight) for scenario, weight in spec.scenarios]
        columns[engine or "wmrlab"] = PopulationObjective(spec.controller, scenarios, spec.objective)(rows).objective
    own, other = columns["wmrlab"], columns[validate.engine]
    sets = [{"gains": dict(gains), "wmrlab": float(a), validate.engine: float(b),
             "ratio": float(b / a) if a > 0 else None} for gains, a, b in zip(gain_sets, own, other)]
    rho, p_value = _spearman(own, other)
    return {"engine": validate.engine, "objective": spec.objective, "sets": sets, "spearman": rho,
            "p_value": p_value, "elapsed": time.monotonic() - start}


def validate_tuning(spec: TuningSpec, history: Iterable[Mapping], front: Iterable[Mapping] | None = None,
                    validate: ValidateSpec | None = None) -> dict:
    """`validate_gains` of the tuning's best distinct gain sets (`candidates`), each with the objective it
    was found with (`found`)."""
    validate = validate or spec.validate_in or ValidateSpec()
    best = candidates(history, front, spec.objective, validate.top)
    out = validate_gains(spec, [gains for gains, _ in best], validate)
    for entry, (_, found) in zip(out["sets"], best):
        entry["found"] = found
    return out


def _spearman(a: np.ndarray, b: np.ndarray) -> tuple[float | None, float | None]:
    if len(a) < 2 or np.ptp(a) == 0 or np.ptp(b) == 0:
        return None, None
    rho, p_value = spearmanr(a, b)
    rho, p_value = float(rho), float(p_value)
    return (rho if math.isfinite(rho) else None), (p_value if math.isfinite(p_value) else None)
