"""A whitelisting parser for trajectory formulas in t, with symbolic differentiation.

Accepted: numbers, the variable `t`, the constant `pi`, + − * / ** and unary ±, and the functions in
FUNCTIONS with one argument. Everything else (other names, attributes, subscripts, keyword arguments,
comparisons, oversized input) is rejected. Python's `ast` only parses the text; nothing is ever evaluated
by Python: the tree is translated into the small expression classes below, which evaluate with numpy.
"""

from __future__ import annotations

import ast
import math
from dataclasses import dataclass

import numpy as np

from wmrlab.errors import FormulaError

MAX_LENGTH = 200  # characters
MAX_NODES = 100  # syntax-tree nodes
MAX_DEPTH = 20
MAX_CONSTANT = 1e6  # |number| allowed in a formula
MAX_DERIVATIVE_NODES = 5000  # distinct nodes of the third derivative (what evaluating the reference costs)

FUNCTIONS = ("sin", "cos", "tan", "exp", "log", "sqrt", "sinh", "cosh", "tanh", "atan", "abs")


class Expression:
    """A node of a parsed formula. Derivatives share subtrees, so both operations below walk the tree as a
    graph: `memo` (keyed by node identity) makes each shared node evaluate or differentiate once."""

    def evaluate(self, t: np.ndarray, memo: dict | None = None) -> np.ndarray:
        memo = {} if memo is None else memo
        hit = memo.get(id(self))
        if hit is None:
            hit = memo[id(self)] = (self, self._evaluate(t, memo))  # the node is kept so its id stays unique
        return hit[1]

    def derivative(self, memo: dict | None = None) -> Expression:
        memo = {} if memo is None else memo
        hit = memo.get(id(self))
        if hit is None:
            hit = memo[id(self)] = (self, self._derivative(memo))
        return hit[1]

    def _evaluate(self, t: np.ndarray, memo: dict) -> np.ndarray:
        raise NotImplementedError

    def _derivative(self, memo: dict) -> Expression:
        raise NotImplementedError

    def children(self) -> tuple[Expression, ...]:
        return tuple(v for v in vars(self).values() if isinstance(v, Expression))


def distinct_nodes(expr: Expression, limit: int) -> int:
    """Number of distinct nodes of `expr` (shared subtrees once), counting stops past `limit`."""
    seen, stack = set(), [expr]
    while stack and len(seen) <= limit:
        node = stack.pop()
        if id(node) not in seen:
            seen.add(id(node))
            stack.extend(node.children())
    return len(seen)


@dataclass(frozen=True)
class Const(Expression):
    value: float

    def _evaluate(self, t, memo):
        return np.full(np.shape(t), self.value)

    def _derivative(self, memo):
        return ZERO


@dataclass(frozen=True)
class Time(Expression):
    def _evaluate(self, t, memo):
        return np.asarray(t, dtype=float)

    def _derivative(self, memo):
        return ONE


ZERO, ONE = Const(0.0), Const(1.0)


@dataclass(frozen=True)
class Add(Expression):
    a: Expression
    b: Expression

    def _evaluate(self, t, memo):
        return self.a.evaluate(t, memo) + self.b.evaluate(t, memo)

    def _derivative(self, memo):
        return add(self.a.derivative(memo), self.b.derivative(memo))


@dataclass(frozen=True)
class Mul(Expression):
    a: Expression
    b: Expression

    def _evaluate(self, t, memo):
        return self.a.evaluate(t, memo) * self.b.evaluate(t, memo)

    def _derivative(self, memo):
        return add(mul(self.a.derivative(memo), self.b), mul(self.a, self.b.derivative(memo)))


@dataclass(frozen=True)
class Div(Expression):
    a: Expression
    b: Expression

    def _evaluate(self, t, memo):
        return self.a.evaluate(t, memo) / self.b.evaluate(t, memo)

    def _derivative(self, memo):
        num = add(mul(self.a.derivative(memo), self.b), neg(mul(self.a, self.b.derivative(memo))))
        return div(num, power(self.b, Const(2.0)))


@dataclass(frozen=True)
class Pow(Expression):
    a: Expression
    b: Expression

    def _evaluate(self, t, memo):
        return np.power(self.a.evaluate(t, memo), self.b.evaluate(t, memo))

    def _derivative(self, memo):
        if isinstance(self.b, Const):  # (aⁿ)' = n aⁿ⁻¹ a'
            n = self.b.value
            return mul(mul(Const(n), power(self.a, Const(n - 1.0))), self.a.derivative(memo))
        # (aᵇ)' = aᵇ (b' ln a + b a'/a)
        inner = add(mul(self.b.derivative(memo), Func("log", self.a)),
                    div(mul(self.b, self.a.derivative(memo)), self.a))
        return mul(self, inner)


@dataclass(frozen=True)
class Func(Expression):
    name: str
    a: Expression

    def _evaluate(self, t, memo):
        x = self.a.evaluate(t, memo)
        if self.name == "sign":
            return np.sign(x)
        return getattr(np, {"atan": "arctan"}.get(self.name, self.name))(x)

    def _derivative(self, memo):
        a, da = self.a, self.a.derivative(memo)
        outer = {
            "sin": lambda: Func("cos", a),
            "cos": lambda: neg(Func("sin", a)),
            "tan": lambda: add(ONE, power(Func("tan", a), Const(2.0))),
            "exp": lambda: self,
            "log": lambda: div(ONE, a),
            "sqrt": lambda: div(Const(0.5), self),
            "sinh": lambda: Func("cosh", a),
            "cosh": lambda: Func("sinh", a),
            "tanh": lambda: add(ONE, neg(power(Func("tanh", a), Const(2.0)))),
            "atan": lambda: div(ONE, add(ONE, power(a, Const(2.0)))),
            "abs": lambda: Func("sign", a),
            "sign": lambda: ZERO,
        }[self.name]()
        return mul(outer, da)


# Constructors that fold constants and drop neutral elements, so derivatives stay small.
def add(a: Expression, b: Expression) -> Expression:
    if isinstance(a, Const) and isinstance(b, Const):
        return Const(a.value + b.value)
    if a == ZERO:
        return b
    if b == ZERO:
        return a
    return Add(a, b)


def neg(a: Expression) -> Expression:
    return Const(-a.value) if isinstance(a, Const) else mul(Const(-1.0), a)


def mul(a: Expression, b: Expression) -> Expression:
    if isinstance(a, Const) and isinstance(b, Const):
        return Const(a.value * b.value)
    if a == ZERO or b == ZERO:
        return ZERO
    if a == ONE:
        return b
    if b == ONE:
        return a
    return Mul(a, b)


def div(a: Expression, b: Expression) -> Expression:
    if a == ZERO:
        return ZERO
    if b == ONE:
        return a
    if isinstance(a, Const) and isinstance(b, Const) and b.value != 0.0:
        return Const(a.value / b.value)
    return Div(a, b)


def power(a: Expression, b: Expression) -> Expression:
    if b == ZERO:
        return ONE
    if b == ONE:
        return a
    return Pow(a, b)


_BINARY = {ast.Add: add, ast.Sub: lambda a, b: add(a, neg(b)), ast.Mult: mul, ast.Div: div, ast.Pow: power}


def parse_formula(text: str, field: str = "formula") -> Expression:
    """Parse `text` into an Expression, or raise FormulaError naming `field` and what is allowed."""
    if not isinstance(text, str):
        raise FormulaError(f"{field}: got {text!r}; expected a string expression in t")
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"{field}: expression of {len(text)} characters; at most {MAX_LENGTH} allowed")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise FormulaError(f"{field}: {text!r} is not a valid expression ({exc.msg})") from None
    nodes = sum(1 for _ in ast.walk(tree))
    if nodes > MAX_NODES:
        raise FormulaError(f"{field}: expression has {nodes} syntax nodes; at most {MAX_NODES} allowed")
    return _translate(tree.body, field, depth=0)


def derivative_chain(text: str, field: str = "formula", orders: int = 3) -> tuple[Expression, ...]:
    """The parsed formula and its derivatives up to `orders`, or FormulaError if they grow too large."""
    chain = [parse_formula(text, field)]
    for order in range(1, orders + 1):
        chain.append(chain[-1].derivative())
        nodes = distinct_nodes(chain[-1], MAX_DERIVATIVE_NODES)
        if nodes > MAX_DERIVATIVE_NODES:
            raise FormulaError(f"{field}: derivative of order {order} has more than {MAX_DERIVATIVE_NODES} "
                               f"distinct terms; simplify the expression")
    return tuple(chain)


def _translate(node: ast.AST, field: str, depth: int) -> Expression:
    if depth > MAX_DEPTH:
        raise FormulaError(f"{field}: expression nested deeper than {MAX_DEPTH} levels")
    allowed = f"allowed: numbers, t, pi, + - * / **, and {', '.join(FUNCTIONS)}"
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
            raise FormulaError(f"{field}: constant {node.value!r} is not a number; {allowed}")
        if not math.isfinite(node.value) or abs(node.value) > MAX_CONSTANT:
            raise FormulaError(f"{field}: number {node.value!r} out of range; |number| <= {MAX_CONSTANT:g}")
        return Const(float(node.value))
    if isinstance(node, ast.Name):
        if node.id == "t":
            return Time()
        if node.id == "pi":
            return Const(math.pi)
        raise FormulaError(f"{field}: unknown name {node.id!r}; {allowed}")
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
        a = _translate(node.left, field, depth + 1)
        b = _translate(node.right, field, depth + 1)
        return _BINARY[type(node.op)](a, b)
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        a = _translate(node.operand, field, depth + 1)
        return neg(a) if isinstance(node.op, ast.USub) else a
    if isinstance(node, ast.Call):
        if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
            shown = ast.unparse(node.func)
            raise FormulaError(f"{field}: function {shown!r} is not allowed; {allowed}")
        if len(node.args) != 1 or node.keywords:
            raise FormulaError(f"{field}: {node.func.id}() takes exactly one argument")
        return Func(node.func.id, _translate(node.args[0], field, depth + 1))
    raise FormulaError(f"{field}: {type(node).__name__} ({ast.unparse(node)!r}) is not allowed; {allowed}")
