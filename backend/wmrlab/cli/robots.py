"""`wmrlab robots`: the robot presets with their figures, sources and assumptions."""

from __future__ import annotations

import typer

from wmrlab.cli.output import format_table, print_json


def robots_command(as_json: bool = typer.Option(False, "--json", help="Print the presets as JSON.")) -> None:
    """List the robot presets (`robot = "name"` in a scenario, the body) with their figures and what
    `as_built = true` beside it adds (the motors, controller rate and encoders)."""
    from wmrlab.scenario import robots
    from wmrlab.scenario.as_built import as_built_tables, as_built_words

    presets = robots.all()
    if as_json:
        print_json([{"name": p.name, "label": p.label, "robot": p.robot.as_dict(), "motor": p.motor.as_dict(),
                     "stall_torque": p.motor.stall_torque, "control_rate": p.control_rate,
                     "encoder_ticks": p.encoder_ticks, "max_speed": p.max_speed, "source": p.source,
                     "simulation_model": p.simulation_model, "assumed": list(p.assumed), "note": p.note,
                     "as_built": as_built_tables(p)}
                    for p in presets])
        return
    rows = [[p.name, f"{p.robot.mass:g}", f"{p.robot.inertia:.4g}", f"{p.robot.wheel_radius:g}",
             f"{2 * p.robot.half_track:g}", f"{p.robot.com_offset:g}", f"{p.robot.wheel_inertia:g}",
             f"{p.robot.wheel_friction[0]:g}", f"{p.robot.wheel_friction[1]:g}", f"{p.motor.stall_torque:.4g}",
             f"{p.motor.gear_ratio:.4g}", f"{p.motor.voltage_limit:g}", f"{p.motor.current_limit:g}",
             f"{p.motor.time_constant * 1e3:.3g}", "-" if p.control_rate is None else f"{p.control_rate:g}",
             "-" if p.encoder_ticks is None else str(p.encoder_ticks), "-" if p.max_speed is None else f"{p.max_speed:g}"]
            for p in presets]
    typer.echo(format_table(["robot", "m kg", "I kg·m²", "r m", "track m", "d m", "J_w kg·m²", "c N·m",
                             "b N·m·s/rad", "τ_max N·m", "N_g", "V_max V",
                             "I_max A", "L_a/R_a ms", "rate Hz", "ticks/rev", "v_max m/s"], rows))
    typer.echo("")
    for p in presets:
        typer.echo(f"{p.name}: {p.label}. Source: {p.source}.")
        if p.simulation_model:
            typer.echo(f"  from the manufacturer's simulation model: {p.simulation_model}.")
        if p.assumed:
            typer.echo(f"  assumed: {'; '.join(p.assumed)}.")
        if p.note:
            typer.echo(f"  note: {p.note}")
        typer.echo(f"  as built (as_built = true beside robot = \"{p.name}\") adds: {as_built_words(p)}.")
