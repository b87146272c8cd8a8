"""A controller that exists only in the tests: BSC with the heading gain K_θ fixed at 0, its own law.

Registered at test time (`registered()`) to show that a controller is one module: nothing else in wmrlab
names it, yet it is simulated, tuned, submitted through the API, compared and exported like the built-ins.
"""

from __future__ import annotations

import contextlib
import math

from wmrlab.core import controllers
from wmrlab.core.controllers import Controller, Gain
from wmrlab.core.kernel import P_NOMINAL, wrap_angle

NAME = "bsc_no_heading"


def law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P):
    """eqs. 4.36, 4.46, 4.49 with K_θ = 0: the heading error enters only through e_x's and e_y's dynamics."""
    kx, ky = G[0], G[1]
    c, s = math.cos(th), math.sin(th)
    ex = c * (xr - x) + s * (yr - y)
    ey = -s * (xr - x) + c * (yr - y)
    eth = wrap_angle(thr - th)
    vc = vr * math.cos(eth) + kx * ex
    wc = wr + ky * vr * ey
    d = P[P_NOMINAL + 4]
    dex = w * ey - v + vr * math.cos(eth)
    dey = -w * (d + ex) + vr * math.sin(eth)
    deth = wr - w
    vcd = vrd * math.cos(eth) - vr * deth * math.sin(eth) + kx * dex
    wcd = wrd + ky * vrd * ey + ky * vr * dey
    return vcd + G[2] * (vc - v), wcd + G[3] * (wc - w), vc, wc, 0.0, 0.0, 0.0, 0.0


CONTROLLER = Controller(
    name=NAME,
    label="BSC (K_θ = 0)",
    colour="#117733",
    gains=(
        Gain("kx", "K_x", "1/s", 9.7540, (0.0, 100.0)),
        Gain("ky", "K_y", "rad/m²", 79.0517, (0.0, 100.0)),
        Gain("k1", "k_1", "1/s", 35.1660, (0.0, 100.0)),
        Gain("k2", "k_2", "1/s", 87.0829, (0.0, 100.0)),
    ),
    law=law,
    equations=("eq. 4.36", "eq. 4.46", "eq. 4.49"),
    description="BSC with the heading gain fixed at 0",
    source="tests",
)


@contextlib.contextmanager
def registered(controller: Controller = CONTROLLER):
    """`controller` (default: this one) in the registry for the block."""
    controllers.register(controller)
    try:
        yield controller
    finally:
        controllers.unregister(controller.name)
