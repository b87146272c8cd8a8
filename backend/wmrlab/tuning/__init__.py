"""GA tuning of controller gains (the thesis's method, section 4.5 and Table 4.1) on pygad.

    from wmrlab.tuning import TuningSpec, run_tuning
    spec = TuningSpec.parse(load_document(path), base_dir=path.parent)
    result = run_tuning(spec, on_generation=print)
"""

from wmrlab.tuning.result import GenerationReport, TuningResult
from wmrlab.tuning.runner import run_tuning
from wmrlab.tuning.spec import TuningSpec

__all__ = ["TuningSpec", "run_tuning", "GenerationReport", "TuningResult"]
