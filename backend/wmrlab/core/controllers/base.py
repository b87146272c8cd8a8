"""What a controller is to wmrlab: its gains, its compiled control law and the equations it cites.

A `Controller` is the one record every layer derives from: the spec's and API's allowed names, the GA's gene
order and bounds, the gains tables, `/api/controllers` and the compiled kernel (`wmrlab.core.specialise`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, make_dataclass

from wmrlab.errors import SpecError


@dataclass(frozen=True)
class Gain:
    """One gain: `symbol` is LaTeX (`K_x`, `K_{p1}`), `default` its default value, `bounds` the GA interval.

    `default` is the thesis's GA value for BSC, BSC+PID and BSC+NPID; any other controller names its own (a baseline's
    come from the tuning preset that found them, a plug-in's from its author).
    """

    name: str
    symbol: str
    unit: str
    default: float
    bounds: tuple[float, float]
    description: str = ""

    @property
    def title(self) -> str:
        """The symbol as plain text: `K_{p1}` → `Kp1`, `K_\\theta` → `Kθ`."""
        text = self.symbol
        for latex, plain in _GREEK.items():
            text = text.replace(latex, plain)
        return text.replace("_", "").replace("{", "").replace("}", "").replace(" ", "")


_GREEK = {"\\theta": "θ", "\\omega": "ω", "\\alpha": "α", "\\beta": "β", "\\gamma": "γ", "\\delta": "δ",
          "\\lambda": "λ", "\\mu": "μ", "\\sigma": "σ", "\\tau": "τ", "\\phi": "φ", "\\psi": "ψ", "\\eta": "η"}


class GainValues:
    """Base of every controller's gains type: a frozen dataclass with one float per gain, in gain order.

    Pickled by controller name and values, so that a gains type made at run time (a registered or plug-in
    controller) travels to worker processes like the built-in ones.
    """

    controller_name: str = ""

    def __reduce__(self):
        return _rebuild_gains, (self.controller_name, tuple(getattr(self, f) for f in self.__dataclass_fields__))


def _rebuild_gains(controller_name: str, values: tuple[float, ...]) -> GainValues:
    from wmrlab.core import controllers

    return controllers.get(controller_name).gains_type(*values)


@dataclass(frozen=True)
class Controller:
    """A trajectory-tracking controller.

    `law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P)
    -> (u_v, u_w, v_c, w_c, dc0, dc1, dc2, dc3)` is plain numerical Python on floats, compiled with numba and
    inlined into the RK4 loop: (x … w) the measured state, c0..c3 the controller's own states, (xr … wrd) the
    reference row, G the gain vector in `gains` order, P the kernel's parameter vector (`wmrlab.core.kernel`).
    It returns the commanded accelerations (mapped to torques by eq. 4.42), the kinematic command (v_c, ω_c)
    and the rates of c0..c3. `options` names the SimulationSetup fields the law reads; `validate(setup)` may
    refuse a setup with a SpecError. `gains_class` names the generated gains type (default: from `name`).
    `gains_table` groups the gains into the column groups of a gains table, in column order (default: one
    group, `label`, in gain order), under the caption `gains_caption` (default: "<label> gains").
    `python_law(setup)`, when given, makes the law that runs instead of `law`, in Python at the control rate
    (`wmrlab.core.controllers.python_law`); `law` is then a placeholder the compiled loop never calls.
    """

    name: str
    label: str
    colour: str
    gains: tuple[Gain, ...]
    law: Callable
    equations: tuple[str, ...]
    description: str = ""
    options: tuple[str, ...] = ()
    source: str = "wmrlab"
    sampled_law: Callable | None = None
    validate: Callable | None = None
    gains_class: str = ""
    gains_table: tuple[tuple[str, tuple[str, ...]], ...] = ()
    gains_caption: str = ""
    python_law: Callable | None = None
    gains_type: type = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        if not self.name.isidentifier() or self.name != self.name.lower() or len(self.name) > MAX_NAME_LENGTH:
            raise SpecError("controller", self.name, f"a controller's name is a lower-case Python identifier of at "
                                                     f"most {MAX_NAME_LENGTH} characters")
        names = [g.name for g in self.gains]
        if not names or len(set(names)) != len(names) or not all(n.isidentifier() for n in names):
            raise SpecError(f"{self.name}.gains", names, "at least one gain, names unique Python identifiers")
        for g in self.gains:
            lo, hi = g.bounds
            if not lo <= hi:
                raise SpecError(f"{self.name}.gains.{g.name}.bounds", g.bounds, "lo <= hi")
        law = getattr(self.law, "py_func", self.law)
        if not callable(law) or "<locals>" in getattr(law, "__qualname__", "<locals>") \
                or getattr(law, "__module__", "__main__") in (None, "__main__"):
            raise SpecError(f"{self.name}.law", getattr(law, "__qualname__", law),
                            "a module-level function of an importable module (the compiled loop imports it)")
        grouped = [n for _, members in self.gains_table for n in members]
        if self.gains_table and sorted(grouped) != sorted(names):
            raise SpecError(f"{self.name}.gains_table", grouped, f"each of the gains {', '.join(names)} once")
        object.__setattr__(self, "gains_type", _gains_type(self))

    @property
    def compiled(self) -> bool:
        """Whether the law runs inside the compiled loop; False for a Python-level law (`python_law`), whose
        runs call its `step` from Python at the control rate and are slower."""
        return self.python_law is None

    @property
    def gain_names(self) -> tuple[str, ...]:
        return tuple(g.name for g in self.gains)

    @property
    def gain_width(self) -> int:
        """Length of the kernel's gain vector G: the gains, zero-padded to at least `MIN_GAIN_WIDTH`."""
        return max(MIN_GAIN_WIDTH, len(self.gains))

    @property
    def table_groups(self) -> tuple[tuple[str, tuple[str, ...]], ...]:
        return self.gains_table or ((self.label, self.gain_names),)

    @property
    def table_caption(self) -> str:
        return self.gains_caption or f"{self.label} gains"

    def gain(self, name: str) -> Gain:
        for g in self.gains:
            if g.name == name:
                return g
        raise SpecError(f"gains.{name}", name, f"unknown gain for {self.name}; allowed: {', '.join(self.gain_names)}")

    def default_gains(self) -> GainValues:
        """Every gain at its `default` (what a scenario without `[gains]` runs)."""
        return self.gains_type()

    def default_bounds(self) -> dict[str, tuple[float, float]]:
        return {g.name: tuple(g.bounds) for g in self.gains}


# Runs store the controller's name in a column of this width.
MAX_NAME_LENGTH = 32
# The built-in controllers' widest gain vector (two PID loops and the kinematic law: 9 gains).
MIN_GAIN_WIDTH = 9


def _gains_type(controller: Controller) -> type:
    """A frozen dataclass with one float field per gain, defaulting to the gain's `default`."""
    class_name = controller.gains_class or "".join(p.title() for p in controller.name.split("_")) + "Gains"
    fields = [(g.name, float, field(default=float(g.default))) for g in controller.gains]
    doc = f"{controller.label} gains ({', '.join(controller.equations)}); defaults: each gain's default."
    cls = make_dataclass(class_name, fields, bases=(GainValues,), frozen=True,
                         namespace={"__doc__": doc, "controller_name": controller.name})
    cls.__module__ = getattr(controller.law, "__module__", __name__)
    return cls
