"""The whitelisting formula parser: what it refuses, and symbolic derivatives against closed forms."""

import math

import numpy as np
import pytest

from wmrlab.core import formula
from wmrlab.core.formula import derivative_chain, parse_formula
from wmrlab.core.trajectories import Formula
from wmrlab.errors import FormulaError

REJECTED = {
    "attribute": "t.real",
    "dunder attribute": "().__class__",
    "dunder chain": "().__class__.__bases__[0].__subclasses__()",
    "other name": "x + 1",
    "builtins name": "__builtins__",
    "import": "__import__('os')",
    "eval": "eval('1')",
    "open": "open('/etc/passwd')",
    "method call": "sin.__call__(t)",
    "lambda": "(lambda: 1)()",
    "subscript": "[t][0]",
    "list comprehension": "[t for t in (1, 2)]",
    "generator": "sum(t for t in (1, 2))",
    "keyword argument": "sin(t, x=1)",
    "two arguments": "atan(t, 1)",
    "starred": "sin(*[t])",
    "string": "'t'",
    "bytes": "b't'",
    "complex": "1j * t",
    "boolean": "True * t",
    "comparison": "t > 1",
    "conditional": "1 if t else 2",
    "boolean operator": "t and 1",
    "bitwise": "t ^ 2",
    "floor division": "t // 2",
    "modulo": "t % 2",
    "walrus": "(y := t)",
    "f-string": "f'{t}'",
    "statement": "import os",
    "huge constant": "1e300 * t",
    "huge integer": "10000000 * t",
    "infinite constant": "1e999",
    "too long": "t + " * 60 + "t",
    "too many nodes": "+".join(["t"] * 60),
    "too deep": "sin(" * 25 + "t" + ")" * 25,
    "empty": "",
    "syntax error": "sin(t",
}


@pytest.mark.parametrize("text", REJECTED.values(), ids=REJECTED.keys())
def test_rejects_with_a_message_naming_the_field(text):
    with pytest.raises(FormulaError) as info:
        derivative_chain(text, field="trajectory.x")
    assert str(info.value).startswith("trajectory.x: ")


def test_rejection_explains_what_is_allowed():
    with pytest.raises(FormulaError, match=r"unknown name 'x'; allowed: numbers, t, pi"):
        parse_formula("x", field="trajectory.y")
    with pytest.raises(FormulaError, match=r"function '__import__' is not allowed; allowed: .*sqrt"):
        parse_formula("__import__('os')", field="trajectory.y")
    with pytest.raises(FormulaError, match=r"at most 200 allowed"):
        parse_formula("t" * 201)


def test_non_string_is_rejected():
    with pytest.raises(FormulaError, match="trajectory.x"):
        parse_formula(3.0, field="trajectory.x")


def test_derivatives_that_grow_past_the_budget_are_rejected(monkeypatch):
    monkeypatch.setattr(formula, "MAX_DERIVATIVE_NODES", 40)
    derivative_chain("sin(t)")  # small enough
    with pytest.raises(FormulaError, match=r"trajectory.x: derivative of order \d has more than 40"):
        derivative_chain("exp(sin(t)) * tan(t**2) / (1 + t)", field="trajectory.x")


def test_worst_case_formulas_stay_cheap():
    """Derivatives share subtrees, so even maximal nestings evaluate in bounded time."""
    for text in ["t**" * 18 + "t", "tan(" * 19 + "t" + ")" * 19, "exp(sin(" * 9 + "t" + "))" * 9]:
        chain = derivative_chain(text)
        assert formula.distinct_nodes(chain[-1], 10**6) <= formula.MAX_DERIVATIVE_NODES
        Formula(text, "t").derivatives(np.linspace(0, 1, 1001))  # completes


# (text, f, f', f'', f''') with the derivatives worked out by hand
CLOSED_FORMS = [
    ("3*sin(t/4)", lambda t: 3 * np.sin(t / 4), lambda t: 0.75 * np.cos(t / 4),
     lambda t: -0.1875 * np.sin(t / 4), lambda t: -0.046875 * np.cos(t / 4)),
    ("t**2/10 + exp(-t)", lambda t: t**2 / 10 + np.exp(-t), lambda t: t / 5 - np.exp(-t),
     lambda t: 0.2 + np.exp(-t), lambda t: -np.exp(-t)),
    ("sqrt(1+t)*cos(t)", lambda t: np.sqrt(1 + t) * np.cos(t),
     lambda t: np.cos(t) / (2 * np.sqrt(1 + t)) - np.sqrt(1 + t) * np.sin(t),
     lambda t: -np.cos(t) / (4 * (1 + t) ** 1.5) - np.sin(t) / np.sqrt(1 + t) - np.sqrt(1 + t) * np.cos(t),
     lambda t: (3 * np.cos(t) / (8 * (1 + t) ** 2.5) + 3 * np.sin(t) / (4 * (1 + t) ** 1.5)
                - 3 * np.cos(t) / (2 * np.sqrt(1 + t)) + np.sqrt(1 + t) * np.sin(t))),
    ("log(1+t**2)", lambda t: np.log(1 + t**2), lambda t: 2 * t / (1 + t**2),
     lambda t: (2 - 2 * t**2) / (1 + t**2) ** 2, lambda t: (4 * t**3 - 12 * t) / (1 + t**2) ** 3),
    ("2**t", lambda t: 2**t, lambda t: math.log(2) * 2**t, lambda t: math.log(2) ** 2 * 2**t,
     lambda t: math.log(2) ** 3 * 2**t),
    ("-pi*t + +t", lambda t: (1 - math.pi) * t, lambda t: (1 - math.pi) + 0 * t, lambda t: 0 * t,
     lambda t: 0 * t),
    ("tanh(t) - atan(t)", lambda t: np.tanh(t) - np.arctan(t), lambda t: 1 / np.cosh(t) ** 2 - 1 / (1 + t**2),
     lambda t: -2 * np.tanh(t) / np.cosh(t) ** 2 + 2 * t / (1 + t**2) ** 2,
     lambda t: ((4 * np.tanh(t) ** 2 - 2 / np.cosh(t) ** 2) / np.cosh(t) ** 2
                + (2 - 6 * t**2) / (1 + t**2) ** 3)),
]


@pytest.mark.parametrize("case", CLOSED_FORMS, ids=[c[0] for c in CLOSED_FORMS])
def test_symbolic_derivatives_equal_the_closed_forms(case):
    text, *expected = case
    t = np.linspace(0.05, 6.0, 60)
    chain = derivative_chain(text)
    for order, (expr, f) in enumerate(zip(chain, expected)):
        np.testing.assert_allclose(expr.evaluate(t), f(t), rtol=1e-11, atol=1e-11, err_msg=f"order {order}")


def test_formula_trajectory_uses_the_parsed_derivatives():
    tr = Formula("3*sin(t/4)", "t**2/10 + exp(-t)")
    t = np.array([0.0, 1.0, 2.5])
    d = tr.derivatives(t)
    np.testing.assert_allclose(d[3, 0], -0.046875 * np.cos(t / 4), rtol=1e-12)
    np.testing.assert_allclose(d[2, 1], 0.2 + np.exp(-t), rtol=1e-12)


def test_constants_and_pi_evaluate_with_the_shape_of_t():
    assert parse_formula("2*pi").evaluate(np.zeros(3)).shape == (3,)
    assert parse_formula("2*pi").evaluate(np.zeros(3))[0] == pytest.approx(2 * math.pi)
