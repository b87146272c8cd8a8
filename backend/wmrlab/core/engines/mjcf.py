"""MJCF of a robot: generated from its parameters, or a user's model checked to be self-contained.

The generated model reproduces wmrlab's `appendix` dynamics as rigid bodies: a chassis on a free joint whose
mass, centre of mass and yaw inertia give the whole robot the mass m, its centre of mass `com_offset` ahead of
the axle and the inertia I − m d² about the axle midpoint; two wheels of radius r at ±L on hinge joints (axis
+y, so that a positive turn of either drives forward) with `wheel_inertia` as armature and `wheel_friction` as
friction loss and damping; a frictionless sphere caster on the side of the centre of mass; a ground plane;
torque motors on the wheel joints. A wheel touches the ground as a sphere of its radius (one contact point, as
a thin wheel) with the sliding friction given; the plane and the caster have none, so that each contact's
friction is the wheel's. The wheels weigh 1 % of the robot each and have a small rotational inertia of their
own (1e-3 m_w r²) beside the armature.

The wheels' contacts and friction loss are as stiff as MuJoCo allows (time constant two steps, solimpfriction
0.999). With its default 0.02 s the wheels crept sideways at 9 ms × v ω (a tenth of the rigid body's d ω² in
the forward equation) and the friction loss reversed a wheel's friction some 14 ms before its speed crossed
zero: the Coulomb friction identified from a noise-free log of the plant came out 71 % low (1.4 % high now).
What remains is MuJoCo's own sideways creep, about half a step × v ω.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError

MAX_MODEL_BYTES = 512 * 1024  # an inline MJCF model
WHEEL_MASS_FRACTION = 0.01
WHEEL_OWN_INERTIA = 1e-3  # × m_w r², about every axis of a wheel body
STIFF_STEPS = 2.0  # the time constant of the wheels' contacts and friction loss in steps: MuJoCo's stiffest
# elements and attributes of MJCF that read files from the disk where the model is compiled
_FILE_ELEMENTS = {"include", "plugin", "extension"}
_FILE_ATTRIBUTES = ("file", "dir")


def wheel_terms(p: RobotParams) -> tuple[float, float, float]:
    """J_w [kg·m²], Coulomb c [N·m] and viscous b [N·m·s/rad] of a wheel."""
    coulomb, viscous = p.wheel_friction
    return float(p.wheel_inertia), float(coulomb), float(viscous)


def generated_model(p: RobotParams, friction: float = 1.0, timestep: float = 0.001,
                    name: str = "robot") -> str:
    """The MJCF text of robot `p` (the module's docstring): joints `wheel_right`, `wheel_left`, chassis
    `base`."""
    m, r, L, d = p.mass, p.wheel_radius, p.half_track, p.com_offset
    inertia, coulomb, viscous = wheel_terms(p)
    m_w = WHEEL_MASS_FRACTION * m
    own = WHEEL_OWN_INERTIA * m_w * r * r
    m_c = m - 2.0 * m_w
    d_c = m * d / m_c  # the chassis's centre of mass: the wheels' sit on the axle, the whole robot's at d
    yaw = (p.inertia - m * d * d) - m_c * d_c * d_c - 2.0 * (own + m_w * L * L)  # the chassis's own
    if yaw <= 0:
        raise SpecError("robot.inertia", p.inertia, "too small for a rigid chassis with these wheels: "
                                                    f"I − m d² must exceed {p.inertia - yaw:.4g} kg·m²")
    caster_r = 0.5 * r
    caster_x = (1.0 if d > 0 else -1.0) * max(2.0 * abs(d), 2.0 * r)
    root = ET.Element("mujoco", model=name)
    ET.SubElement(root, "option", timestep=_n(timestep), integrator="implicitfast", cone="elliptic",
                  impratio="10")
    world = ET.SubElement(root, "worldbody")
    stiff = _n(STIFF_STEPS * timestep, 1)  # a contact pair's is the mean of its geoms': the ground's as well
    ET.SubElement(world, "geom", name="ground", type="plane", size="0 0 1", friction="0 0 0", condim="3",
                  solref=stiff)
    base = ET.SubElement(world, "body", name="base", pos=_n(0, 0, r))
    ET.SubElement(base, "freejoint", name="base_free")
    ET.SubElement(base, "inertial", pos=_n(d_c, 0, 0), mass=_n(m_c), diaginertia=_n(yaw, yaw, yaw))
    ET.SubElement(base, "geom", name="caster", type="sphere", size=_n(caster_r),
                  pos=_n(caster_x, 0, caster_r - r), friction="0 0 0", condim="1", mass="0")
    actuators = ET.Element("actuator")
    for side, y in (("right", -L), ("left", L)):
        wheel = ET.SubElement(base, "body", name=f"wheel_{side}_link", pos=_n(0, y, 0))
        ET.SubElement(wheel, "joint", name=f"wheel_{side}", type="hinge", axis="0 1 0", armature=_n(inertia),
                      frictionloss=_n(coulomb), solimpfriction="0.999 0.9999 0.001", solreffriction=stiff,
                      damping=_n(viscous))
        ET.SubElement(wheel, "inertial", pos="0 0 0", mass=_n(m_w), diaginertia=_n(own, own, own))
        ET.SubElement(wheel, "geom", name=f"wheel_{side}_contact", type="sphere", size=_n(r),
                      friction=_n(friction, 0, 0), condim="3", solref=stiff)
        ET.SubElement(wheel, "geom", type="cylinder", size=_n(r, 0.2 * r), zaxis="0 1 0", contype="0",
                      conaffinity="0", mass="0")  # what it looks like
        motor = ET.SubElement(actuators, "motor", name=f"motor_{side}", joint=f"wheel_{side}", gear="1")
        if p.torque_limit is not None:
            motor.set("ctrllimited", "true")
            motor.set("ctrlrange", _n(-p.torque_limit, p.torque_limit))
    root.append(actuators)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


def _n(*values: float) -> str:
    """Numbers as MJCF writes them, space-separated."""
    return " ".join(f"{float(v):.9g}" for v in values)


def check_self_contained(text: str, field: str = "plant.model") -> ET.Element:
    """The parsed root of MJCF `text`, or SpecError (`field`) when it is too large, not MJCF, or reads
    anything from the disk: an `<include>`, a plug-in, or any `file…`/`…dir` attribute (meshes, textures,
    height fields)."""
    if not isinstance(text, str):
        raise SpecError(field, type(text).__name__, "allowed: MJCF text")
    size = len(text.encode("utf-8"))
    if size > MAX_MODEL_BYTES:
        raise SpecError(field, f"{size} bytes", f"allowed: MJCF text of at most {MAX_MODEL_BYTES} bytes")
    if "<!DOCTYPE" in text or "<!ENTITY" in text:
        raise SpecError(field, "<!DOCTYPE …>", "allowed: MJCF without a document type or entities")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise SpecError(field, f"line {exc.position[0]}", f"not well-formed XML: {exc}") from None
    if root.tag != "mujoco":
        raise SpecError(field, f"<{root.tag}>", "allowed: an MJCF document, <mujoco> at the top")
    for element in root.iter():
        if element.tag in _FILE_ELEMENTS:
            raise SpecError(field, f"<{element.tag}>",
                            "allowed: a self-contained model; no <include>, plug-ins or files read from the disk")
        for attribute in element.attrib:
            if attribute.startswith(_FILE_ATTRIBUTES[0]) or attribute.endswith(_FILE_ATTRIBUTES[1]):
                raise SpecError(field, f'<{element.tag} {attribute}="…">',
                                "allowed: a self-contained model; no asset files read from the disk")
    return root
