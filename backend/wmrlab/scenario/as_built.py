"""`as_built = true` beside `robot = "name"`: the robot as built, not only its body.

The preset's motors become the `[actuator]` (a `dc_motor`; no preset has a velocity servo modelled yet),
its controller rate the `[control]` rate and its encoders the `[sensors]` encoder_ticks. Every value the
scenario's own tables set wins, field by field, so `as_built = true` with `[control] rate = 50` runs the
preset's motors and encoders at 50 Hz. A preset without a rate (the thesis's robot) adds its motors only.
"""

from __future__ import annotations

from wmrlab.scenario.robots.base import RobotPreset


def as_built_tables(preset: RobotPreset) -> dict[str, dict]:
    """The `[actuator]`, `[control]` and `[sensors]` tables that `as_built = true` adds for `preset`."""
    tables = {"actuator": preset.motor.as_dict()}
    if preset.control_rate is not None:
        tables["control"] = {"rate": preset.control_rate}
        if preset.encoder_ticks is not None:
            tables["sensors"] = {"encoder_ticks": preset.encoder_ticks}
    return tables


def as_built(data: dict, preset: RobotPreset) -> dict:
    """`data` (a scenario's fields, its robot already the preset's body) with the preset's tables under its
    own."""
    data = dict(data)
    for name, table in as_built_tables(preset).items():
        own = data.get(name)
        if own is None:
            data[name] = table
        elif isinstance(own, dict):
            data[name] = {**table, **own}
        # anything else is left for the table's own validation to refuse
    return data


def as_built_words(preset: RobotPreset) -> str:
    """What `as_built = true` adds to the preset's body, in words (for `wmrlab robots`)."""
    from wmrlab.core.control_rate import step_for

    tables = as_built_tables(preset)
    parts = [f"[actuator] its DC motors (V_max {preset.motor.voltage_limit:g} V, I_max "
             f"{preset.motor.current_limit:g} A, N_g {preset.motor.gear_ratio:.4g})"]
    if "control" in tables:
        rate = tables["control"]["rate"]
        parts.append(f"[control] rate {rate:g} Hz (dt {step_for(rate) * 1e3:.6g} ms unless set)")
    if "sensors" in tables:
        parts.append(f"[sensors] encoder_ticks {tables['sensors']['encoder_ticks']}")
    return "; ".join(parts)
