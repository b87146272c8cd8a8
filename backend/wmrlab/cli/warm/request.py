"""A command handed to the daemon: its arguments, working directory, environment, umask, standard streams (their
descriptors and text settings) and the signals it ignores, as the daemon's child takes them over."""

from __future__ import annotations

from dataclasses import dataclass, field

from wmrlab.cli.warm.protocol import FORWARDED_SIGNALS, ProtocolError


@dataclass
class Request:
    """A command to run: what the command sent, and the descriptors of its standard streams."""

    argv: list[str]
    cwd: str
    environ: dict[str, str]
    umask: int
    streams: list[dict]
    descriptors: list[int] = field(default_factory=list)
    ignored_signals: list[int] = field(default_factory=list)

    @classmethod
    def parse(cls, body: object, descriptors: list[int]) -> Request:
        if not isinstance(body, dict) or len(descriptors) != 3:
            raise ProtocolError("a request needs argv, cwd, environ, umask, streams and 3 descriptors")
        try:
            request = cls(argv=[str(a) for a in body["argv"]], cwd=str(body["cwd"]),
                          environ={str(k): str(v) for k, v in body["environ"].items()}, umask=int(body["umask"]),
                          streams=[dict(s) for s in body["streams"]], descriptors=descriptors,
                          ignored_signals=[int(n) for n in body.get("ignored_signals", [])
                                           if int(n) in FORWARDED_SIGNALS])
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise ProtocolError(f"malformed request: {exc}") from exc
        if len(request.streams) != 3:
            raise ProtocolError("a request describes 3 streams")
        return request
