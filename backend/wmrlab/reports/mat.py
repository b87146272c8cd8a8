"""A run's time series as a MATLAB .mat file (level 5, scipy.io.savemat) to plot beside Simulink output.

Variables:
- one n×1 double column vector per channel, named as the channel (`t`, `x`, `y`, `theta`, `x_r`, …,
  `tau_l`), plus `e_pose` = √(e_x² + e_y²) and the disturbance torque `tau_d` — `plot(t, e_pose)` next to a
  Simulink `out.tout`;
- `channels`: a cell array of the channel names in the stored order; `units`: a struct channel → unit;
- `run`: a struct with the run's id, name, controller, gains, metrics and hashes;
- `scenario`: the normalised scenario as a (nested) struct.

Missing values (None) become empty matrices `[]`. The 116-byte descriptive header names wmrlab instead of
the write time, so the same run always gives the same bytes.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Mapping

import numpy as np
from scipy.io import savemat

from wmrlab import __version__
from wmrlab.reports.timeseries import CHANNEL_UNITS, ChannelSeries

_HEADER_BYTES = 116  # MAT-file level 5: descriptive text, then subsystem offset, version, endian indicator
_NAME = re.compile(r"[^A-Za-z0-9_]")


def matlab_name(key: str) -> str:
    """A valid MATLAB identifier: letters, digits and `_`, starting with a letter, at most 63 characters."""
    name = _NAME.sub("_", str(key))
    if not name or not name[0].isalpha():
        name = "v_" + name
    return name[:63]


def _matlab_value(value):
    if value is None:
        return np.zeros((0, 0))
    if isinstance(value, Mapping):
        return {matlab_name(k): _matlab_value(v) for k, v in value.items()}
    if isinstance(value, bool):
        return np.array(value)
    if isinstance(value, (int, float)):
        return float(value) if not (isinstance(value, float) and math.isnan(value)) else np.nan
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        if value and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return np.asarray(value, dtype=float).reshape(1, -1)
        cell = np.empty((1, len(value)), dtype=object)
        for i, v in enumerate(value):
            cell[0, i] = _matlab_value(v)
        return cell
    return str(value)


def mat_variables(series: ChannelSeries) -> dict:
    """The variables of the .mat file, as savemat takes them."""
    variables: dict = {}
    channels = list(series.channels)
    if "e_pose" not in channels and {"e_x", "e_y"} <= set(channels):
        channels.append("e_pose")
    if "tau_d" not in channels and "t" in channels and series.scenario.get("disturbance"):
        channels.append("tau_d")
    for channel in channels:
        variables[matlab_name(channel)] = np.ascontiguousarray(series.column(channel), dtype=float).reshape(-1, 1)
    names = np.empty((len(series.channels), 1), dtype=object)
    names[:, 0] = list(series.channels)
    variables["channels"] = names
    variables["units"] = {matlab_name(c): CHANNEL_UNITS.get(c, "") for c in channels}
    variables["run"] = _matlab_value(dict(series.run))
    variables["scenario"] = _matlab_value(dict(series.scenario))
    return variables


def series_mat(series: ChannelSeries) -> bytes:
    """The .mat file's bytes (compressed variables, long field names allowed)."""
    buffer = io.BytesIO()
    savemat(buffer, mat_variables(series), do_compression=True, long_field_names=True, oned_as="column")
    data = bytearray(buffer.getvalue())
    text = f"MATLAB 5.0 MAT-file, Platform: posix, Created by: wmrlab {__version__}".encode("ascii")
    data[:_HEADER_BYTES] = text.ljust(_HEADER_BYTES, b" ")
    return bytes(data)
