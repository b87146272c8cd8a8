"""pandas, which comes with the `notebook` extra; without it `.to_pandas()` says what to install."""

from __future__ import annotations

from types import ModuleType
from typing import TYPE_CHECKING

from wmrlab.errors import WmrlabError

if TYPE_CHECKING:
    import pandas as pd


class MissingExtraError(WmrlabError, ImportError):
    """An optional dependency of the Python API is not installed; the message names the extra that brings it
    (``pip install 'wmrlab[notebook]'`` for pandas)."""


def pandas() -> ModuleType:
    """The pandas module, or MissingExtraError naming the extra that brings it."""
    try:
        import pandas as pd
    except ImportError:
        raise MissingExtraError("DataFrames need pandas: pip install 'wmrlab[notebook]'") from None
    return pd


def records_frame(records: list[dict], index: str | None = None) -> pd.DataFrame:
    """A DataFrame of `records` (one row each), indexed by the column `index` when given."""
    frame = pandas().DataFrame.from_records(records)
    return frame.set_index(index) if index is not None and not frame.empty else frame
