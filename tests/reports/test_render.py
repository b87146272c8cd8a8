"""Every table format: golden files for layout, and values that read back equal to the inputs rounded."""

from __future__ import annotations

import csv
import io
import json
import math
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wmrlab.core.gains import gains_dict, thesis_gains
from wmrlab.errors import SpecError
from wmrlab.reports import GainSet, ComparedRun, comparison_table, comparison_tables, gains_tables, render
from wmrlab.reports.render import TABLE_FORMATS

SUFFIX = {"csv": "csv", "markdown": "md", "latex": "tex", "json": "json"}
LINEAR = {"trajectory": {"type": "linear"}, "initial_pose": [0.0, 0.0, 0.0], "duration": 10.0,
          "disturbance": {"amplitude": 0.0, "frequency": 2.0}}
EIGHT = {"trajectory": {"type": "eight"}, "initial_pose": [1.0, 2.0, math.pi / 2], "duration": 62.83,
         "disturbance": {"amplitude": 4.0, "frequency": 2.0}}


def three_runs() -> list[ComparedRun]:
    """Names with every character LaTeX and Markdown treat specially; one diverged run; a missing metric."""
    base = {"rms_ex": 0.0008, "rms_ey": 0.0006, "rms_eth": 0.0613, "rms_epose": 0.0010, "itae": 0.0940967,
            "settling_time": 0.2, "peak_torque": 412.25, "control_energy": 10523.125}
    return [
        ComparedRun(7, "bsc_npid", base, name="NPID & 100% {tuned} #1_a|b", scenario=LINEAR, scenario_key="s-lin"),
        ComparedRun(8, "bsc", {**base, "rms_ex": 0.0009, "rms_ey": 0.0038, "rms_eth": 0.0564, "rms_epose": 0.0039,
                              "itae": 0.1125, "settling_time": 0.7349, "peak_torque": None},
                   name="*GA* <BSC> $x^2$ ~θ\\", scenario=LINEAR, scenario_key="s-lin"),
        ComparedRun(9, "bsc_pid", {**base, "rms_ex": 0.0012, "rms_ey": 0.0016, "rms_eth": 0.0564, "rms_epose": 0.0019,
                                  "itae": 0.1095, "settling_time": 0.6, "peak_torque": 380.0},
                   scenario=LINEAR, scenario_key="s-lin", diverged_at=4.25),
    ]


def grouped_runs() -> list[ComparedRun]:
    lin = three_runs()[:2]
    eight = [ComparedRun(11, "bsc_npid", {"rms_ex": 0.0328, "rms_ey": 0.0264, "rms_eth": 0.1048, "rms_epose": 0.0422},
                        scenario=EIGHT, scenario_key="s-eight"),
             ComparedRun(12, "bsc", {"rms_ex": 0.0552, "rms_ey": 0.0391, "rms_eth": 0.1126, "rms_epose": 0.0677},
                        scenario=EIGHT, scenario_key="s-eight")]
    return [lin[0], eight[0], lin[1], eight[1]]


def thesis_gain_sets() -> list[GainSet]:
    """Tables 5.1, 5.2 and 5.9: the thesis's GA gains (wmrlab's defaults) and printed ITAE values."""
    return [GainSet("GA (Table 5.1)", "bsc_npid", gains_dict(thesis_gains("bsc_npid")), 0.0940967),
            GainSet("GA (Table 5.2)", "bsc_pid", gains_dict(thesis_gains("bsc_pid")), 0.1095),
            GainSet("GA (Table 5.9)", "bsc", gains_dict(thesis_gains("bsc")), 0.1125)]


CASES = {
    "compare-thesis-5-11": lambda pair: [comparison_table(pair("5.11"))],
    "compare-three-runs": lambda pair: [comparison_table(three_runs(), "rms,itae,settling_time,peak_torque,"
                                                                      "control_energy")],
    "compare-grouped": lambda pair: comparison_tables(grouped_runs(), group_by="scenario"),
    "gains-thesis": lambda pair: gains_tables(thesis_gain_sets()),
}


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
@pytest.mark.parametrize("case", sorted(CASES))
def test_golden(case, fmt, golden, thesis_pair):
    text = render(CASES[case](thesis_pair), fmt)
    golden(f"{case}.{SUFFIX[fmt]}", text)
    assert render(CASES[case](thesis_pair), fmt) == text  # stable


# -- reading the formats back -------------------------------------------------------------------------------
def read_back(text: str, fmt: str) -> list[list[str]]:
    """Data and reduction rows as cell strings (markup removed), every table of the output in order."""
    if fmt == "csv":
        rows = list(csv.reader(io.StringIO(text)))
        return [r for r in rows if r and r != rows[0]]
    if fmt == "json":
        doc = json.loads(text)
        return [[_json_cell(v) for v in row["cells"].values()] for t in doc["tables"] for row in t["rows"]]
    if fmt == "markdown":
        lines = [ln for ln in text.splitlines() if ln.startswith("| ")]
        header = lines[0]
        return [[c.strip().strip("*") for c in re.split(r"(?<!\\)\|", ln)[1:-1]] for ln in lines if ln != header]
    body = [ln.strip() for ln in text.splitlines() if ln.strip().endswith(r"\\")]
    body = [ln for ln in body if not ln.startswith("&") and "(m)" not in ln and "Gains &" not in ln
            and not ln.startswith("Run &")]
    return [[re.sub(r"\\textbf\{(.*)\}", r"\1", c.strip()).replace("$-$", "-") for c in ln[:-2].split(" & ")]
            for ln in body]


def _json_cell(value) -> str:
    return "" if value is None else str(value)


def _number(cell: str) -> float | None:
    cell = cell.replace(r"\,\%", "").replace(" %", "").replace(" more", "")
    try:
        return float(cell)
    except ValueError:
        return None


metric = st.floats(min_value=0.0, max_value=1e5, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(metric, metric, metric, metric), min_size=1, max_size=5),
       st.integers(min_value=0, max_value=8), st.sampled_from(TABLE_FORMATS))
def test_printed_values_equal_the_inputs_rounded_and_the_lowest_is_bold(values, precision, fmt):
    keys = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")
    runs = [ComparedRun(i + 1, "bsc", dict(zip(keys, v)), name=f"run {i + 1}") for i, v in enumerate(values)]
    text = render(comparison_table(runs, reduction="none"), fmt, precision=precision)
    rows = read_back(text, fmt)
    assert len(rows) == len(values)
    for i, (row, v) in enumerate(zip(rows, values)):
        assert row[0] == f"run {i + 1}"
        assert [_number(cell) for cell in row[1:]] == [round(x, precision) for x in v]
    if fmt in ("markdown", "latex") and len(values) > 1:
        marker = "**" if fmt == "markdown" else r"\textbf{"
        lines = [ln for ln in text.splitlines() if ln.lstrip().startswith(("| run", "run "))]
        for c in range(4):
            low = min(round(v[c], precision) for v in values)
            for line, v in zip(lines, values):
                cell = (re.split(r"(?<!\\)\|", line)[c + 2] if fmt == "markdown" else line.split(" & ")[c + 1])
                assert (marker in cell) == (round(v[c], precision) == low)


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
def test_reduction_cells_are_the_reduction_rounded_to_two_decimals(fmt, thesis_pair):
    rows = read_back(render(comparison_table(thesis_pair("5.13")), fmt), fmt)
    reduction_row = rows[-1]
    expected = [100 * (0.0012 - 0.0008) / 0.0012, 100 * (0.0016 - 0.0006) / 0.0016,
                -100 * (0.0613 - 0.0564) / 0.0613, 100 * (0.0019 - 0.0010) / 0.0019]
    assert [abs(_number(c)) for c in reduction_row[1:]] == [round(abs(e), 2) for e in expected]


def test_a_pipe_in_a_name_does_not_add_a_markdown_column():
    text = render(comparison_table(three_runs()), "markdown")
    widths = {len(re.split(r"(?<!\\)\|", ln)) for ln in text.splitlines() if ln.startswith("|")}
    assert len(widths) == 1


def test_latex_escapes_every_special_character_of_user_names():
    text = render(comparison_table(three_runs()), "latex")
    assert r"NPID \& 100\% \{tuned\} \#1\_a\textbar{}b" in text
    assert r"*GA* \textless{}BSC\textgreater{} \$x\textasciicircum{}2\$ \textasciitilde{}$\theta$\textbackslash{}" in text


def test_grouping_makes_one_table_per_scenario_in_order_of_appearance():
    tables = comparison_tables(grouped_runs(), group_by="scenario")
    assert [[r.meta.get("run_id") for r in t.rows if r.kind == "data"] for t in tables] == [[7, 8], [11, 12]]
    assert "eight-shape trajectory from [1, 2, π/2], 62.83 s, disturbance 4 sin(2 t) N·m" in tables[1].caption


def test_three_runs_get_one_best_over_each_row_and_duplicate_labels_get_ids():
    runs = [ComparedRun(i, "bsc", {"rms_epose": v}) for i, v in ((1, 0.3), (2, 0.1), (3, 0.2))]
    table = comparison_table(runs, "e_pose")
    labels = [r.cells[0] for r in table.rows]
    assert labels == ["BSC (#1)", "BSC (#2)", "BSC (#3)", "reduced by % (best over BSC (#1))",
                      "reduced by % (best over BSC (#3))"]
    assert [r.cells[1] for r in table.rows[3:]] == [pytest.approx(100 * 0.2 / 0.3), pytest.approx(50.0)]


@pytest.mark.parametrize("bad", ["rms,e_q", "drop table", "itae;"])
def test_unknown_metrics_are_named_with_what_is_allowed(bad):
    with pytest.raises(SpecError, match=r"metrics: got .*allowed: rms, e_x"):
        comparison_table(three_runs(), bad)


def test_bad_formats_precisions_and_empty_selections_are_errors():
    table = comparison_table(three_runs())
    with pytest.raises(SpecError, match="format: got 'html'; allowed: csv, markdown, latex, json"):
        render(table, "html")
    for bad in (-1, 13, 2.5, True):
        with pytest.raises(SpecError, match="precision"):
            render(table, "csv", precision=bad)
    with pytest.raises(SpecError, match="at least one run"):
        comparison_table([])


def test_gain_tables_keep_the_thesis_column_groups():
    npid, pid, bsc = gains_tables(thesis_gain_sets())
    assert [c.group for c in npid.columns[1:-1]] == ["NPID 1"] * 3 + ["NPID 2"] * 3 + ["BSC"] * 3
    assert [c.title for c in npid.columns] == ["Gains", "Kp1", "Ki1", "Kd1", "Kp2", "Ki2", "Kd2", "Kx", "Ky", "Kθ",
                                               "ITAE"]
    assert [c.title for c in bsc.columns] == ["Gains", "Kx", "Ky", "Kθ", "k1", "k2", "ITAE"]
    assert pid.columns[1].group == "PID 1"
    with pytest.raises(SpecError, match="gains.kp1"):
        gains_tables([GainSet("x", "bsc", {"kp1": 1.0})])


# -- CSV injection ------------------------------------------------------------------------------------------
def _is_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def test_csv_text_cells_that_a_spreadsheet_would_evaluate_are_neutralised_and_numbers_stay_numbers():
    hostile = ['=HYPERLINK("http://evil.example","x")', "+1+1", "-2+3", "@SUM(A1:A9)", "\tcmd", "\rcmd", "safe"]
    base = {"rms_ex": 0.001, "rms_ey": 0.002, "rms_eth": 0.003, "rms_epose": 0.004, "itae": 0.5}
    runs = [ComparedRun(i + 1, "bsc", {k: v * (len(hostile) - i) for k, v in base.items()}, name=name,
                       scenario=LINEAR, scenario_key="s") for i, name in enumerate(hostile)]
    text = render(comparison_table(runs, "rms,itae", reduction="first"), "csv")
    rows = list(csv.reader(io.StringIO(text, newline="")))
    cells = [cell for row in rows for cell in row if cell]
    names = [row[0] for row in rows[1:len(hostile) + 1]]
    assert names == [("'" + n if n[0] in "=+-@\t\r" else n).replace("\r", "\n") for n in hostile]
    # every cell is either a number (negative reductions included) or text that starts with no formula sign
    assert all(_is_number(c) or c[0] not in "=+-@\t\r" for c in cells)
    negative = [c for c in cells if _is_number(c) and float(c) < 0]
    assert negative and all(c.startswith("-") for c in negative)  # the first run is the worst: "X % more"
