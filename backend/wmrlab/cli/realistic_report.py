"""The text of `wmrlab reproduce --realistic`: Tables 5.10–5.15 on the machine, thesis and tuned gains; Markdown
and LaTeX are the tables of `wmrlab.thesis.realistic_tables` (the dashboard's downloads)."""

from __future__ import annotations

import json

from wmrlab.cli.output import format_table


def _status(row) -> str:
    if row.diverged:
        return f"diverged at {row.diverged_at:g} s"
    return f"{row.rms_epose:.4f}" + (" (lost tracking)" if row.lost_tracking else "")


def realistic_report(rate: float, fmt: str = "text", mujoco: bool = False) -> str:
    """The report in `fmt`: text, json, markdown or latex; with `mujoco`, each run in MuJoCo too."""
    from wmrlab.thesis.realistic import COMPARISON_TABLES, reproduce_realistic

    result = reproduce_realistic(rate)
    cells, robots = None, {}
    if mujoco:
        from wmrlab.core.engines import engine_module
        from wmrlab.thesis.realistic_engine import ENGINE_ROBOTS as robots
        from wmrlab.thesis.realistic_engine import mujoco_columns

        engine_module("mujoco")  # one line naming the extra before minutes of work
        cells = mujoco_columns(rate, result.tuned_gains)
    if fmt == "json":
        return json.dumps({**result.as_dict(), **({} if cells is None else {"mujoco": [c.as_dict() for c in cells]})},
                          indent=2)
    if fmt in ("markdown", "latex"):
        from wmrlab.reports import render
        from wmrlab.thesis.realistic_tables import realistic_tables

        return render(realistic_tables(result, cells), fmt)
    in_mujoco = {(c.table, c.controller, c.gains, c.robot): c.status for c in cells or []}
    rows = [[r.table, r.label, r.trajectory, str([round(v, 4) for v in r.initial_pose]), r.gains, _status(r),
             "—" if r.physical_bound is None else f"{r.physical_bound:.4f}", f"{r.peak_current:.2f}",
             f"{r.electrical_energy:.1f}", f"{100 * r.torque_limit_time:.0f} %",
             f"{100 * r.current_limit_time:.0f} %",
             *([in_mujoco.get((r.table, r.controller, r.gains, robot), "—") for robot in robots] if cells else [])]
            for r in result.rows]
    lines = [f"Tables 5.10–5.15 on the thesis robot with Table 3.1's DC motors (I_max 4 A, V_max 24 V, "
             f"N_g ≈ 22.75) and the controller at {rate:g} Hz",
             format_table(["table", "controller", "trajectory", "initial pose", "gains", "e_pose RMS [m]",
                           "bound [m]", "peak i [A]", "energy [J]", "τ_max clips", "I_max clips",
                           *(f"MuJoCo: {label}" for label in robots.values())], rows, align_left=5), "",
             "Ranking by RMS e_pose of the controllers that track (neither diverged nor lost tracking):"]
    ranking = [[t, " < ".join(result.printed_rankings.get(t, [])), " < ".join(result.ranking(t, "thesis")) or "none",
                " < ".join(result.ranking(t, "tuned")) or "none"] for t in COMPARISON_TABLES]
    lines.append(format_table(["table", "thesis (printed)", "thesis gains", "tuned gains"], ranking, align_left=4))
    lines.append("")
    lines.append("Gains tuned for the machine (population 30 × 30 generations, the thesis's GA budget):")
    for controller, gains in result.tuned_gains.items():
        lines.append(f"  {controller}: " + ", ".join(f"{k} = {v:.4g}" for k, v in gains.items()))
    return "\n".join(lines)
