"""The shipped scenario suite of a benchmark: the thesis's references with its offset starts, and three more
shapes, each with and without the thesis's disturbance.

Every scenario runs HORIZON = 5 s, the horizon of the thesis's own ITAE tuning (section 5.2, eq. 4.70): the
offset starts' transients, the eight's first bend, a third of the circle's lap, the rounded square's first
corner. RK4 steps DT = 5 ms (the model's default is 1 ms, model-interpretation item 10): 1,001 steps
instead of 5,001, so that the default benchmark's 5.4 million simulations fit in minutes on two cores.
Measured over 200 uniformly drawn gain sets per controller on five suite scenarios, the 5-s ITAE at 5 ms
differs from the one at 1 ms by a median of 0.3 % or less and ranks the gain sets alike (Spearman
ρ ≥ 0.9996) for BSC, BSC+PID, BSC+NPID and feedback linearisation. Linear feedback diverges spuriously at
5 ms for 27 of the 200 on the rounded square. Sliding mode's ITAE depends on the step at 1 ms already (ρ 0.85
between 0.5 and 1 ms from [3, 0, 2π/3]): its figures are those of its discretisation. At 10 ms the thesis
controllers' rankings break (ρ 0.54 for BSC from [3, 0, 2π/3]).
The disturbance is the thesis's τ_d = 4 sin(2t) N·m on both wheels (section 5.4, 20 % of the maximum
torque).
"""

from __future__ import annotations

import math

from wmrlab.errors import SpecError

HALF_PI = math.pi / 2
TWO_THIRDS_PI = 2 * math.pi / 3
THESIS_DISTURBANCE = {"amplitude": 4.0, "frequency": 2.0}
DISTURBED = "+disturbance"
HORIZON = 5.0  # s, section 5.2's tuning horizon
DT = 0.005  # s, RK4 step of the benchmark

_LINEAR = {"type": "linear", "vx": 1.0, "vy": 2.0}  # eq. 5.1
_EIGHT = {"type": "eight", "ax": 5.0, "ay": 10.0, "tx": 5.0, "ty": 10.0}  # eq. 5.2

# name -> (description, scenario document without controller)
SHAPES: dict[str, tuple[str, dict]] = {
    "linear-origin": ("linear, [0, 0, 0]", {"initial_pose": [0.0, 0.0, 0.0], "trajectory": _LINEAR}),
    "linear-p2_1_90": ("linear, [2, 1, π/2]", {"initial_pose": [2.0, 1.0, HALF_PI],
                                              "trajectory": _LINEAR}),
    "linear-p3_0_120": ("linear, [3, 0, 2π/3]", {"initial_pose": [3.0, 0.0, TWO_THIRDS_PI],
                                                 "trajectory": _LINEAR}),
    "eight-origin": ("eight, [0, 0, 0]", {"initial_pose": [0.0, 0.0, 0.0], "trajectory": _EIGHT}),
    "eight-p1_2_90": ("eight, [1, 2, π/2]", {"initial_pose": [1.0, 2.0, HALF_PI],
                                            "trajectory": _EIGHT}),
    "eight-p3_2_90": ("eight, [3, 2, π/2]", {"initial_pose": [3.0, 2.0, HALF_PI],
                                            "trajectory": _EIGHT}),
    "eight-p0_m3_120": ("eight, [0, −3, 2π/3]", {"initial_pose": [0.0, -3.0, TWO_THIRDS_PI],
                                                 "trajectory": _EIGHT}),
    "circle": ("circle, R = 2 m, Ω = 0.5 rad/s", {
        "initial_pose": [0.0, 0.0, 0.0], "trajectory": {"type": "circle", "radius": 2.0, "omega": 0.5}}),
    # a square of half-side 3 m with rounded corners: tanh(4 cos) / tanh(4) is smooth and nearly flat-sided
    "rounded-square": ("rounded square, 6 m", {
        "initial_pose": [3.0, 0.0, HALF_PI],
        "trajectory": {"type": "formula", "x": "3*tanh(4*cos(0.4*t))/tanh(4)",
                       "y": "3*tanh(4*sin(0.4*t))/tanh(4)"}}),
    # speed along x between 0.1 and 0.9 m/s while y weaves
    "varying-speed": ("varying speed", {"initial_pose": [0.0, 0.0, 0.0],
                                        "trajectory": {"type": "formula", "x": "0.5*t + 0.8*sin(0.5*t)",
                                                       "y": "2*sin(0.25*t)"}}),
}


def suite_names() -> tuple[str, ...]:
    """Every suite scenario: each shape, then each shape with the thesis's disturbance."""
    return tuple(SHAPES) + tuple(name + DISTURBED for name in SHAPES)


def suite_scenario(name: str) -> dict:
    """The scenario document of a suite name (without controller), named by its description: HORIZON
    seconds at the step DT."""
    shape, disturbed = (name[: -len(DISTURBED)], True) if name.endswith(DISTURBED) else (name, False)
    if shape not in SHAPES:
        raise SpecError("scenarios", name, f"allowed: {', '.join(suite_names())}")
    description, document = SHAPES[shape]
    name = f"{description}, {HORIZON:g} s" + (", τ_d = 4 sin(2t)" if disturbed else "")
    out = {"name": name, "duration": HORIZON, "dt": DT, **document}
    if disturbed:
        out["disturbance"] = dict(THESIS_DISTURBANCE)
    return out
