"""`wmrlab log inspect LOG`: a robot's log (rosbag1, rosbag2 SQLite or MCAP, CSV) as wmrlab reads it."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from wmrlab.cli.groups import command_group
from wmrlab.cli.log_options import CMD_VEL, JOINT_STATES, LOG, MOTOR_STATES, ODOM, WHEELS, log_topics
from wmrlab.cli.output import emit, format_table

app = command_group("A robot's own logs: what they hold and what wmrlab can use of them.")


def _summary_text(summary) -> str:
    lines = [f"{summary.source}: {summary.duration:.3f} s", ""]
    rows = [[t.topic, t.msgtype, t.count, "-" if t.rate is None else f"{t.rate:.4g}",
             "-" if t.start is None else f"{t.start:.3f}", "-" if t.end is None else f"{t.end:.3f}",
             t.read_as or "not read"] for t in summary.topics]
    lines.append(format_table(["topic", "type", "messages", "rate Hz", "from s", "to s", "read as"], rows,
                              align_left=2))
    if summary.problem:
        lines += ["", f"cannot use it: {summary.problem}"]
        return "\n".join(lines)
    by_topic: dict[str, list[str]] = {}
    for channel, topic in summary.channels.items():
        by_topic.setdefault(topic, []).append(channel)
    lines += ["", f"channels on one time base at {summary.rate:.4g} Hz:"]
    lines += [f"  {topic}: {', '.join(channels)}" for topic, channels in by_topic.items()]
    lines.append(f"gaps: {len(summary.gaps)}" + "".join(
        f"\n  {g.topic} {g.start:.3f}–{g.end:.3f} s ({', '.join(g.channels)})" for g in summary.gaps[:20]))
    lines.append(f"outliers (left out, NaN around them): {len(summary.outliers)}" + "".join(
        f"\n  {o.topic} {o.channel} at {o.time:.3f} s: {o.value:.6g}" for o in summary.outliers[:20]))
    nothing = "nothing wmrlab does (no wheel torques with speeds, no pose with velocities)"
    lines.append("usable for: " + ("; ".join(summary.uses) if summary.uses else nothing))
    return "\n".join(lines)


@app.command("inspect")
def inspect_command(log: Path = LOG, joint_states: str = JOINT_STATES, odom: str = ODOM,
                    cmd_vel: str = CMD_VEL, wheels: str = WHEELS, motor_states: str = MOTOR_STATES,
                    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON."),
                    output: Path | None = typer.Option(None, "--output", "-o",
                                                       help="Write it to this file.")) -> None:
    """Print a log's topics (type, messages, rate, span), its duration, the channels wmrlab reads from it on
    one time base, the gaps and outliers found, and what it can be used for."""
    from wmrlab.logs import inspect_log

    summary = inspect_log(log, log_topics(joint_states, odom, cmd_vel, wheels, motor_states))
    emit(json.dumps(summary.as_dict(), indent=2) if as_json else _summary_text(summary), output)
