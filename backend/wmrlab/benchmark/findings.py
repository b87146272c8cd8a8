"""A benchmark's statistical results in plain words, one sentence each:

    CMA-ES finds better gains than the GA on 14 of 20 problems; the difference is significant after
    correction (p = 0.003).
    On circle, BSC+NPID tracks better than BSC (lower ITAE) in 9 of 10 tunings of equal effort; the
    difference is not significant after correction (p = 0.21).

A problem is a controller × scenario (each optimizer's median over seeds there); a tuning of equal effort is
an (optimizer, seed) block. The p-values are Holm-corrected, significant below the spec's alpha
(`statistics.compare`); Friedman's test says whether the optimizers' ranks differ at all.
"""

from __future__ import annotations

from wmrlab.benchmark.tables import controller_label

# an optimizer as a sentence names it
OPTIMIZER_WORDS = {"ga": "the GA", "de": "DE", "cmaes": "CMA-ES", "tpe": "TPE", "random": "random search"}


def optimizer_words(name: str) -> str:
    return OPTIMIZER_WORDS.get(name, name)


def p_words(p: float | None) -> str:
    """p = 0.003, p < 0.001 or p = 1."""
    if p is None:
        return "p not defined"
    return "p < 0.001" if p < 0.001 else f"p = {p:.2g}"


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _verdict(pair: dict) -> str:
    held = "significant" if pair["significant"] else "not significant"
    return f"the difference is {held} after correction ({p_words(pair.get('p_holm'))})"


def _leader(pair: dict) -> str | None:
    """The side a sentence puts first: the one lower on more blocks; on equal counts (or in a report without
    them) the one of lower median, the test's `better`."""
    wins_a, wins_b = pair.get("wins_a"), pair.get("wins_b")
    if wins_a is None or wins_a == wins_b:
        return pair["better"]
    return pair["a"] if wins_a > wins_b else pair["b"]


def _counted(pair: dict, leader: str, blocks: int, preposition: str, unit: str) -> str:
    """`on 14 of 20 problems` from the pair's win counts; `over 20 problems` in a report without them."""
    wins = pair.get("wins_a" if pair["a"] == leader else "wins_b")
    return f"{preposition} {wins} of {blocks} {unit}" if wins is not None else f"over {blocks} {unit}"


def optimizer_findings(report: dict) -> list[dict]:
    """A sentence per pair of optimizers and one for Friedman's test over them."""
    tests, alpha = report.get("optimizer_tests"), report["spec"]["alpha"]
    if not tests or not tests["blocks"]:
        return []
    out = []
    blocks = tests["blocks"]
    friedman = tests.get("friedman")
    if friedman is not None:
        differ = "differ significantly" if friedman["p"] is not None and friedman["p"] < alpha else \
            "do not differ significantly"
        out.append({"kind": "optimizers", "test": "friedman", "significant": differ.startswith("differ"),
                    "text": f"Over {blocks} problems the {friedman['groups']} optimizers' ranks {differ} "
                            f"(Friedman, {p_words(friedman['p'])})."})
    for pair in tests["pairs"]:
        a, b, leader = optimizer_words(pair["a"]), optimizer_words(pair["b"]), _leader(pair)
        if leader is None:
            text = f"{_capital(a)} and {b} tie: equal medians over {blocks} problems."
        else:
            other = pair["b"] if leader == pair["a"] else pair["a"]
            where = _counted(pair, leader, blocks, "on", "problems" if blocks != 1 else "problem")
            text = (f"{_capital(optimizer_words(leader))} finds better gains than "
                    f"{optimizer_words(other)} {where}; {_verdict(pair)}.")
        out.append({"kind": "optimizers", "test": "wilcoxon", "a": pair["a"], "b": pair["b"],
                    "better": leader, "significant": pair["significant"], "text": text})
    return out


def controller_findings(report: dict) -> list[dict]:
    """A sentence per scenario and pair of controllers, at equal tuning effort."""
    objective = report["spec"]["objective"]
    measure = objective.upper() if objective.isalpha() else objective
    out = []
    for tests in report.get("controller_tests") or []:
        blocks, scenario = tests["blocks"], tests["scenario"]
        if not blocks:
            continue
        for pair in tests["pairs"]:
            a, b, leader = controller_label(pair["a"]), controller_label(pair["b"]), _leader(pair)
            if leader is None:
                text = f"On {scenario}, {a} and {b} tie: equal medians over {blocks} tunings."
            else:
                other = pair["b"] if leader == pair["a"] else pair["a"]
                where = _counted(pair, leader, blocks, "in", "tunings of equal effort")
                text = (f"On {scenario}, {controller_label(leader)} tracks better than "
                        f"{controller_label(other)} (lower {measure}) {where}; {_verdict(pair)}.")
            out.append({"kind": "controllers", "test": "wilcoxon", "scenario": scenario, "a": pair["a"],
                        "b": pair["b"], "better": leader, "significant": pair["significant"],
                        "text": text})
    return out


def benchmark_findings(report: dict) -> list[dict]:
    """Every statistical result of a report as {kind, test, …, better, significant, text}, the optimizers first;
    `better` is the side the sentence names first (lower on more blocks)."""
    return optimizer_findings(report) + controller_findings(report)
