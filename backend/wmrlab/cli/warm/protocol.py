"""The messages between a command and its daemon: JSON objects over a Unix stream socket, each after its
length (4 bytes, big-endian). The command's first message, its request, carries its standard streams'
descriptors with it (SCM_RIGHTS).

- command → daemon: {"run": {argv, cwd, environ, umask, streams, ignored_signals}}, then {"signal": n} as
  often as the command receives one; or {"status": true}; or {"stop": true};
- daemon → command: {"pid": n}, then {"exit": code} or {"killed": signal}; {"status": {…}}; {"stopping": n}.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import struct

_LENGTH = struct.Struct(">I")
MAX_MESSAGE = 1 << 22  # a request holds an environment and an argument list: 4 MiB is ample
MAX_DESCRIPTORS = 3
# the signals a command forwards to its child (those it does not ignore), and that the child may be told to ignore
FORWARDED_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2)


class ProtocolError(ConnectionError):
    """The other side closed the connection mid-message or sent something that is not a message."""


def send(connection: socket.socket, message: dict, descriptors: list[int] | None = None) -> None:
    data = json.dumps(message, separators=(",", ":")).encode()
    frame = _LENGTH.pack(len(data)) + data
    if descriptors:
        sent = socket.send_fds(connection, [frame], descriptors)
        connection.sendall(frame[sent:])
    else:
        connection.sendall(frame)


def receive(connection: socket.socket, with_descriptors: bool = False) -> tuple[dict | None, list[int]]:
    """The next message and the descriptors that came with it; (None, []) if the other side closed first."""
    descriptors: list[int] = []
    if with_descriptors:
        head, descriptors, _, _ = socket.recv_fds(connection, _LENGTH.size, MAX_DESCRIPTORS)
    else:
        head = connection.recv(_LENGTH.size)
    if not head:
        close_descriptors(descriptors)
        return None, []
    try:
        head += _exactly(connection, _LENGTH.size - len(head))
        (length,) = _LENGTH.unpack(head)
        if length > MAX_MESSAGE:
            raise ProtocolError(f"a message of {length} bytes is longer than {MAX_MESSAGE}")
        message = json.loads(_exactly(connection, length))
        if not isinstance(message, dict):
            raise ProtocolError("a message must be a JSON object")
    except (ProtocolError, ValueError) as exc:
        close_descriptors(descriptors)
        raise ProtocolError(str(exc)) from exc
    return message, descriptors


def _exactly(connection: socket.socket, count: int) -> bytes:
    chunks = []
    while count:
        chunk = connection.recv(count)
        if not chunk:
            raise ProtocolError("connection closed mid-message")
        chunks.append(chunk)
        count -= len(chunk)
    return b"".join(chunks)


def close_descriptors(descriptors: list[int]) -> None:
    """Close descriptors received with a message (those already closed are passed over)."""
    for descriptor in descriptors:
        try:
            os.close(descriptor)
        except OSError:
            pass
