"""A controller for the dynamics tests: constant accelerations u = (G[0], G[1]) whatever the state, so that
the wheel torques are the nominal model's inverse of a constant (a torque step from rest)."""

from __future__ import annotations

from wmrlab.core.controllers import Controller, Gain

NAME = "constant_command"


def law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P):
    return G[0], G[1], vr, wr, 0.0, 0.0, 0.0, 0.0


CONTROLLER = Controller(
    name=NAME, label="constant command", colour="#777777",
    gains=(Gain("u1", "u_1", "m/s²", 0.0, (-100.0, 100.0)),
           Gain("u2", "u_2", "rad/s²", 0.0, (-100.0, 100.0))),
    law=law, equations=("test",), description="commands constant accelerations", source="tests",
)
