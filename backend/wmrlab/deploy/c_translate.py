"""A controller's discrete law as C99: its Python source translated statement by statement, helpers inlined.

The laws are straight-line float arithmetic on scalars (`wmrlab.core.controllers`): assignments (tuple
unpacking included), `if`/`else`, conditional expressions, calls of `math` functions, `abs`, `min`, `max` and
of other such functions (compiled helpers such as `wrap_angle`, `sampled_pid`), and `G[i]`, `P[i]` reads. The
translator inlines every helper call, reads G and P as the export's named constants, and folds what they decide
at export time (an `if` on a parameter, an index `P[P_NOMINAL + 4]`); the C it writes performs the same
floating-point operations in the same order, so its outputs match the compiled law's to the last bits (libm's
cos, sin, exp, sqrt being the ones numba calls). Anything outside this subset is refused with the construct
and the line.
"""

from __future__ import annotations

import ast
import inspect
import math
import re
import textwrap
from dataclasses import dataclass

from wmrlab.errors import SpecError

# Python → C for the calls the laws make.
_MATH = {"cos": "cos", "sin": "sin", "tan": "tan", "sqrt": "sqrt", "exp": "exp", "log": "log", "tanh": "tanh",
         "atan2": "atan2", "floor": "floor", "fabs": "fabs", "copysign": "copysign", "hypot": "hypot",
         "atan": "atan", "acos": "acos", "asin": "asin", "cosh": "cosh", "sinh": "sinh", "ceil": "ceil"}
_BINARY = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}
_COMPARE = {ast.Gt: ">", ast.Lt: "<", ast.GtE: ">=", ast.LtE: "<=", ast.Eq: "==", ast.NotEq: "!="}


@dataclass(frozen=True)
class Value:
    """A C expression and, when known at export time, its number (folding conditions and indices)."""

    text: str
    number: float | None = None


def literal(x: float) -> str:
    """A C double literal that reads back as exactly `x`."""
    x = float(x)
    if math.isinf(x):
        return "INFINITY" if x > 0 else "(-INFINITY)"
    if math.isnan(x):
        raise SpecError("export", x, "a NaN constant cannot be exported")
    text = repr(x)
    return text if any(c in text for c in ".en") else text + ".0"


class Translation:
    """The C statements of one law; `call` translates a Python function applied to argument values."""

    def __init__(self, arrays: dict[str, list[Value]]):
        self.arrays = arrays  # G, P: the export's named constants, by index
        self.lines: list[str] = []
        self._count = 0

    def fresh(self, name: str) -> str:
        self._count += 1
        return f"{name.lower()}_{self._count}"

    def emit(self, line: str, depth: int) -> None:
        self.lines.append("    " * depth + line)

    def call(self, function, args: list, depth: int = 1):
        """Inline `function` (a Python function or numba dispatcher) on `args`; its returned Value or tuple."""
        function = getattr(function, "py_func", function)
        tree = ast.parse(textwrap.dedent(inspect.getsource(function)))
        node = tree.body[0]
        if not isinstance(node, ast.FunctionDef) or node.args.vararg or node.args.kwarg:
            raise SpecError("export", function.__qualname__, "a law must be a plain function of positional arguments")
        names = [a.arg for a in node.args.args]
        if len(names) != len(args):
            raise SpecError("export", function.__qualname__, f"called with {len(args)} arguments, takes {len(names)}")
        scope = _Scope(self, function, dict(zip(names, args)))
        result = scope.block(node.body, depth)
        if result is None:
            raise SpecError("export", function.__qualname__, "every path must end in a return")
        return result


class _Scope:
    """One inlined function: its local names (Python name → Value) and its module's globals."""

    def __init__(self, out: Translation, function, names: dict):
        self.out, self.function, self.names = out, function, names
        self.globals = function.__globals__

    def refuse(self, node, what: str):
        line = getattr(node, "lineno", 0) + self.function.__code__.co_firstlineno - 1
        raise SpecError("export", f"{self.function.__module__}.{self.function.__qualname__}, line {line}",
                        f"{what} cannot be translated to C")

    # statements ------------------------------------------------------------------------------------------
    def block(self, statements, depth: int):
        """Translate statements; the value of the `return` that ends them, else None."""
        for stmt in statements:
            if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
                continue  # docstring
            if isinstance(stmt, ast.Return):
                return self.expr(stmt.value, depth)
            if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1:
                self.assign(stmt.targets[0], self.expr(stmt.value, depth), depth)
            elif isinstance(stmt, ast.AugAssign) and isinstance(stmt.target, ast.Name) and type(stmt.op) in _BINARY:
                current = self.name(stmt.target)
                self.assign(stmt.target, self.binary(current, stmt.op, self.expr(stmt.value, depth)), depth)
            elif isinstance(stmt, ast.If):
                result = self.branch(stmt, depth)
                if result is not None:
                    return result
            else:
                self.refuse(stmt, type(stmt).__name__)
        return None

    def assign(self, target, value, depth: int) -> None:
        if isinstance(target, ast.Name):
            if not isinstance(value, Value):
                self.names[target.id] = value  # a tuple kept whole for a later unpacking
                return
            declared = self.names.get(target.id)
            if isinstance(declared, _Mutable):  # assigned in a run-time branch: one C variable
                self.out.emit(f"{declared.text} = {value.text};", depth)
                return
            if simple(value.text):  # another name for a variable, constant or input: no copy
                self.names[target.id] = Value(value.text, value.number)
                return
            c_name = self.out.fresh(target.id)
            self.out.emit(f"const double {c_name} = {value.text};", depth)
            self.names[target.id] = Value(c_name, value.number)
        elif isinstance(target, ast.Tuple) and isinstance(value, tuple) and len(target.elts) == len(value):
            for element, part in zip(target.elts, value):
                self.assign(element, part, depth)
        else:
            self.refuse(target, "this assignment")

    def branch(self, stmt: ast.If, depth: int):
        condition = self.expr(stmt.test, depth)
        if condition.number is not None:  # decided by the export's constants
            return self.block(stmt.body if condition.number else stmt.orelse, depth)
        assigned = sorted({t.id for s in ast.walk(stmt) if isinstance(s, (ast.Assign, ast.AugAssign))
                           for t in (s.targets if isinstance(s, ast.Assign) else [s.target])
                           for t in ast.walk(t) if isinstance(t, ast.Name)})
        if any(isinstance(s, ast.Return) for s in ast.walk(stmt)):
            self.refuse(stmt, "a return inside an `if` on a run-time value")
        for name in assigned:
            c_name = self.out.fresh(name)
            current = self.names.get(name)
            initial = current.text if isinstance(current, Value) else "0.0"
            self.out.emit(f"double {c_name} = {initial};", depth)
            self.names[name] = _Mutable(c_name)
        self.out.emit(f"if ({condition.text}) {{", depth)
        self.block(stmt.body, depth + 1)
        if stmt.orelse:
            self.out.emit("} else {", depth)
            self.block(stmt.orelse, depth + 1)
        self.out.emit("}", depth)
        for name in assigned:
            self.names[name] = Value(self.names[name].text)
        return None

    # expressions -----------------------------------------------------------------------------------------
    def expr(self, node, depth: int):
        if isinstance(node, ast.Tuple):
            return tuple(self.expr(e, depth) for e in node.elts)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) \
                and not isinstance(node.value, bool):
            return Value(literal(node.value), float(node.value))
        if isinstance(node, ast.Name):
            return self.name(node)
        if isinstance(node, ast.Attribute):
            return self.constant(node, self.attribute(node))
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            return self.binary(self.expr(node.left, depth), node.op, self.expr(node.right, depth))
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            base, power = self.expr(node.left, depth), self.expr(node.right, depth)
            if power.number == 2.0:
                return Value(f"({base.text} * {base.text})",
                             None if base.number is None else base.number * base.number)
            return Value(f"pow({base.text}, {power.text})")
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            operand = self.expr(node.operand, depth)
            if isinstance(node.op, ast.UAdd):
                return operand
            return Value(f"(-{operand.text})", None if operand.number is None else -operand.number)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            operand = self.expr(node.operand, depth)
            return Value(f"(!{operand.text})", None if operand.number is None else float(not operand.number))
        if isinstance(node, ast.Compare) and len(node.ops) == 1 and type(node.ops[0]) in _COMPARE:
            left, right = self.expr(node.left, depth), self.expr(node.comparators[0], depth)
            op = _COMPARE[type(node.ops[0])]
            known = left.number is not None and right.number is not None
            return Value(f"({left.text} {op} {right.text})",
                         float(eval_compare(op, left.number, right.number)) if known else None)
        if isinstance(node, ast.BoolOp):
            parts = [self.expr(v, depth) for v in node.values]
            op = "&&" if isinstance(node.op, ast.And) else "||"
            numbers = [p.number for p in parts]
            known = None if None in numbers else float(all(numbers) if op == "&&" else any(numbers))
            return Value("(" + f" {op} ".join(p.text for p in parts) + ")", known)
        if isinstance(node, ast.IfExp):
            test = self.expr(node.test, depth)
            if test.number is not None:
                return self.expr(node.body if test.number else node.orelse, depth)
            body, orelse = self.expr(node.body, depth), self.expr(node.orelse, depth)
            return Value(f"({test.text} ? {body.text} : {orelse.text})")
        if isinstance(node, ast.Subscript):
            return self.subscript(node, depth)
        if isinstance(node, ast.Call) and not node.keywords:
            return self.call(node, depth)
        self.refuse(node, type(node).__name__)

    def binary(self, left: Value, op, right: Value) -> Value:
        symbol = _BINARY[type(op)]
        number = None
        if left.number is not None and right.number is not None:
            number = eval_binary(symbol, left.number, right.number)
        return Value(f"({left.text} {symbol} {right.text})", number)

    def name(self, node: ast.Name):
        if node.id in self.names:
            return self.names[node.id]
        if node.id in self.globals:
            return self.constant(node, self.globals[node.id])
        self.refuse(node, f"the name {node.id!r}")

    def attribute(self, node: ast.Attribute):
        base = node.value
        if isinstance(base, ast.Name) and self.globals.get(base.id) is math:
            return getattr(math, node.attr)
        self.refuse(node, "this attribute")

    def constant(self, node, value) -> Value:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.refuse(node, f"the global {value!r}")
        return Value(literal(value), float(value))

    def subscript(self, node: ast.Subscript, depth: int) -> Value:
        array = node.value.id if isinstance(node.value, ast.Name) else None
        values = self.names.get(array)
        index = self.expr(node.slice, depth)
        if not isinstance(values, list) or index.number is None or not float(index.number).is_integer():
            self.refuse(node, "an index not known at export time, or into an array other than G or P,")
        return values[int(index.number)]

    def call(self, node: ast.Call, depth: int):
        function = node.func
        args = [self.expr(a, depth) for a in node.args]
        if isinstance(function, ast.Attribute) and isinstance(function.value, ast.Name) \
                and self.globals.get(function.value.id) is math and function.attr in _MATH:
            return Value(f"{_MATH[function.attr]}(" + ", ".join(a.text for a in args) + ")")
        if isinstance(function, ast.Name) and function.id not in self.names:
            target = self.globals.get(function.id, __builtins__.get(function.id) if isinstance(__builtins__, dict)
                                      else getattr(__builtins__, function.id, None))
            if function.id in ("min", "max") and len(args) == 2 and target in (min, max):
                return Value(f"wmr_{function.id}({args[0].text}, {args[1].text})")
            if function.id == "abs" and len(args) == 1 and target is abs:
                return Value(f"fabs({args[0].text})", None if args[0].number is None else abs(args[0].number))
            if function.id == "float" and len(args) == 1 and target is float:
                return args[0]
            if callable(target) and hasattr(getattr(target, "py_func", target), "__code__"):
                return self.out.call(target, [_pass(a, self.out, depth) for a in args], depth)
        self.refuse(node, "this call")


class _Mutable(Value):
    """A C variable assigned inside a run-time branch."""


def _pass(argument, out: Translation, depth: int):
    """An argument as the inlined function sees it: arrays and constants as they are, an expression once."""
    if isinstance(argument, (list, tuple)) or argument.number is not None or simple(argument.text):
        return argument
    name = out.fresh("arg")
    out.emit(f"const double {name} = {argument.text};", depth)
    return Value(name)


def simple(text: str) -> bool:
    """Whether a C expression is a name, a literal or an element of an input array (`pose[0]`, `s->c[1]`)."""
    return _SIMPLE.fullmatch(text) is not None


_SIMPLE = re.compile(r"[A-Za-z_][A-Za-z_0-9]*(->c)?(\[[0-9]+\])?|[0-9.e+-]+|INFINITY")


def eval_binary(symbol: str, a: float, b: float) -> float | None:
    if symbol == "/" and b == 0.0:
        return None
    return {"+": a + b, "-": a - b, "*": a * b, "/": a / b if b else 0.0}[symbol]


def eval_compare(op: str, a: float, b: float) -> bool:
    return {">": a > b, "<": a < b, ">=": a >= b, "<=": a <= b, "==": a == b, "!=": a != b}[op]
