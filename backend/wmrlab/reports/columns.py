"""The metric columns a comparison table can show, with their titles and units in plain text and LaTeX.

Definitions of the metrics are in `wmrlab.core.metric_definitions` (written under each table as its notes);
the time of the peak and the settling time are not ranked, so no best is marked for them. ITAE, IAE and ISE integrate a sum of
errors in different units (m, rad, m/s, rad/s; eq. 4.70, Appendix B1), so they carry no unit.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from wmrlab.core.metrics import REALISM_METRIC_NAMES
from wmrlab.errors import SpecError
from wmrlab.reports.table_model import Column, is_number

RMS_METRICS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")
# The costs of a run with the realism layers (`wmrlab.core.metrics.MachineMetrics`): shown, not ranked — a
# lower peak current or energy is not by itself a better controller, and a thesis run has none of them.
REALISM_METRICS = REALISM_METRIC_NAMES

_METRICS: dict[str, Column] = {
    column.key: column for column in (
        Column("rms_ex", "e_x", "m", best="min", latex_title="$e_x$"),
        Column("rms_ey", "e_y", "m", best="min", latex_title="$e_y$"),
        Column("rms_eth", "e_θ", "rad", best="min", latex_title=r"$e_\theta$"),
        Column("rms_epose", "e_pose", "m", best="min", latex_title=r"$e_\mathrm{pose}$"),
        Column("itae", "ITAE", best="min"),
        Column("iae", "IAE", best="min"),
        Column("ise", "ISE", best="min"),
        Column("peak_epose", "peak e_pose", "m", best="min", latex_title=r"peak $e_\mathrm{pose}$"),
        Column("peak_epose_time", "peak time", "s"),  # not ranked (wmrlab.core.metric_definitions)
        Column("settling_time", "settling time", "s"),
        Column("peak_torque", "peak torque", "N·m", best="min", latex_unit=r"N\,m"),
        Column("control_energy", "control energy", "N²·m²·s", best="min", latex_unit=r"N$^2$\,m$^2$\,s"),
        Column("final_epose", "final e_pose", "m", best="min", latex_title=r"final $e_\mathrm{pose}$"),
        Column("peak_current", "peak current", "A", latex_title="peak $|i|$"),
        Column("peak_voltage", "peak voltage", "V", latex_title="peak $|u|$"),
        Column("electrical_energy", "electrical energy", "J"),
        Column("torque_limit_time", "τ_max active", "fraction", latex_title=r"$\tau_\mathrm{max}$ active"),
        Column("current_limit_time", "I_max active", "fraction", latex_title=r"$I_\mathrm{max}$ active"),
        Column("voltage_limit_time", "V_max active", "fraction", latex_title=r"$V_\mathrm{max}$ active"),
    )
}

# What the realism columns mean, written under a table that has them (the core's definitions cover the rest).
REALISM_DEFINITIONS = {
    "peak_current": "peak current (A): max |i_R|, |i_L| of the armature currents",
    "peak_voltage": "peak voltage (V): max |u_R|, |u_L| applied to the motors",
    "electrical_energy": "electrical energy (J): ∫ (u_R i_R + u_L i_L) dt",
    "torque_limit_time": "τ_max active: the fraction of the samples at which the torque limit clips the command",
    "current_limit_time": "I_max active: the fraction of the samples at which the drive's current limit clips",
    "voltage_limit_time": "V_max active: the fraction of the samples at which the supply voltage clips",
}

# Names accepted by `--metrics` besides the keys: the thesis's symbols and short forms.
_ALIASES = {
    "e_x": "rms_ex", "ex": "rms_ex", "e_y": "rms_ey", "ey": "rms_ey",
    "e_theta": "rms_eth", "e_θ": "rms_eth", "eth": "rms_eth", "etheta": "rms_eth", "rms_etheta": "rms_eth",
    "e_pose": "rms_epose", "epose": "rms_epose", "peak": "peak_epose", "peak_error": "peak_epose",
    "settling": "settling_time", "torque": "peak_torque", "energy": "control_energy", "final": "final_epose",
    "current": "peak_current", "voltage": "peak_voltage", "electrical": "electrical_energy",
}


def metric_keys(include_realism: bool = True) -> tuple[str, ...]:
    return tuple(k for k in _METRICS if include_realism or k not in REALISM_METRICS)


def metric_column(key: str) -> Column:
    return _METRICS[key]


def resolve_metrics(names: str | list[str] | tuple[str, ...] | None) -> tuple[str, ...]:
    """Metric keys from user input: a comma-separated string or a list; `rms` stands for the four RMS columns;
    None or empty gives the RMS columns. Unknown names raise a SpecError listing what is allowed."""
    if names is None:
        return RMS_METRICS
    if isinstance(names, str):
        names = names.split(",")
    keys: list[str] = []
    for raw in names:
        name = raw.strip().lower()
        if not name:
            continue
        key = _ALIASES.get(name, name)
        expanded = {"rms": RMS_METRICS, "realism": REALISM_METRICS}.get(key, (key,))
        for k in expanded:
            if k not in _METRICS:
                allowed = ", ".join(("rms", "e_x", "e_y", "e_theta", "e_pose", "realism") + tuple(_METRICS))
                raise SpecError("metrics", raw.strip(), f"allowed: {allowed}")
            if k not in keys:
                keys.append(k)
    return tuple(keys) or RMS_METRICS


def has_realism(metrics: Mapping[str, object]) -> bool:
    """A run with the realism layers: its peak current is a number (None or absent for a thesis run)."""
    return is_number(metrics.get("peak_current"))


def with_realism(keys: tuple[str, ...], runs_metrics: Iterable[Mapping[str, object]]) -> tuple[str, ...]:
    """`keys` and, when any run has the realism layers and `keys` names none of their metrics, all of them:
    a comparison of machines shows what each costs, a comparison of thesis runs stays as it was."""
    if any(k in REALISM_METRICS for k in keys) or not any(has_realism(m) for m in runs_metrics):
        return keys
    return keys + REALISM_METRICS
