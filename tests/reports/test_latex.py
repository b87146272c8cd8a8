"""The LaTeX output compiles with pdflatex (booktabs only), user data included, and keeps its structure."""

from __future__ import annotations

import re

from wmrlab.reports import GainSet, ComparedRun, comparison_table, gains_tables, render
from wmrlab.reports.render.latex_escape import escape_latex

NASTY = "A&B 50% $x$ #1 _y_ {z} ~ ^ \\ <a|b> θ·ω² −3 é “q” –"


def test_comparison_and_gain_tables_with_special_characters_compile(compile_latex):
    runs = [ComparedRun(1, "bsc_npid", {"rms_ex": 0.1, "rms_ey": 0.2, "rms_eth": 0.3, "rms_epose": 0.4}, name=NASTY),
            ComparedRun(2, "bsc", {"rms_ex": 0.2, "rms_ey": 0.1, "rms_eth": None, "rms_epose": 0.5},
                       diverged_at=1.0)]
    gains = gains_tables([GainSet(NASTY, "bsc_npid", {"kp1": 1.0}, None), GainSet("b", "bsc", {"kx": 2.0}, 0.5)])
    body = render([comparison_table(runs, "rms,itae,peak_torque,control_energy"), *gains], "latex")
    log = compile_latex(body)
    assert "Missing character" not in log  # every character of the names had a glyph
    assert body.count(r"\begin{table}") == 3 and body.count(r"\toprule") == 3 and body.count(r"\bottomrule") == 3
    assert re.search(r"\\label\{tab:compare-1-2\}", body)


def test_escaping_leaves_no_unescaped_special_character():
    text = escape_latex(NASTY)
    stripped = re.sub(r"\\(textbackslash|textasciitilde|textasciicircum|textless|textgreater|textbar)\{\}", "", text)
    stripped = re.sub(r"\$[^$]*\$", "", re.sub(r"\\[&%$#_{}]", "", stripped))  # escapes and our own math
    assert not set(stripped) & set("&%$#_{}~^\\<>|"), stripped
    assert "$\\theta\\cdot\\omega^2$" in text and "$-$3" in text
