"""The `wmrlab daemon`: one warm process that forks a child for each command handed to it.

Warming imports the command modules and the numerics and loads the compiled loops of the controllers it is
given (every registered one by default) by running their serial entry points once. The parallel loops are
left for the children to load (about 30 ms): running one would start the threading layer's pool, and GNU
OpenMP's cannot be used again in a forked child. Only then does the daemon bind its socket, so a command
either finds it warm or runs in its own process.

The daemon is single-threaded: one selector waits for new commands, for messages of the commands it runs
(a signal to forward; the command gone, whose child then gets SIGHUP) and for its children's ends (pidfds),
whose status it sends back. It refuses connections from other users (SO_PEERCRED) and stops when asked
(`{"stop": true}`, SIGTERM or SIGINT) once its running children have ended, after `idle_timeout` seconds
without a command, or when its socket file is gone or replaced.
"""

from __future__ import annotations

import os
import selectors
import signal
import socket
import struct
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from wmrlab.cli.warm import HANDED_OFF, address, protocol
from wmrlab.cli.warm.child import run_command
from wmrlab.cli.warm.request import Request

_CREDENTIALS = struct.Struct("3i")  # struct ucred: pid, uid, gid
_CHECK_SOCKET_EVERY = 5.0  # seconds
_ORPHAN_GRACE = 5.0  # seconds a child whose command is gone has to end after SIGHUP before SIGKILL


@dataclass
class _Running:
    connection: socket.socket
    pid: int
    pidfd: int
    orphaned: float | None = None  # when its command went away (monotonic time)


def warm(controllers: tuple[str, ...] | None = None) -> tuple[str, ...]:
    """Import what the handed-off commands use and load the serial compiled loops; the controllers warmed."""
    import wmrlab.cli.main
    import wmrlab.tuning  # pygad and the tuning stack
    from wmrlab.core import controllers as registry
    from wmrlab.core.simulate import simulate
    from wmrlab.core.specialise import warm_setups

    for name in HANDED_OFF:
        wmrlab.cli.main.build_app(only=name)
    names = tuple(controllers or registry.names())
    for name in names:
        for setup in warm_setups(name):
            simulate(setup)
    return names


class Daemon:
    """The accept-and-fork loop on `path`; `serve` returns a Request in a forked child, None in the daemon."""

    def __init__(self, path: Path, idle_timeout: float, key: str = "", controllers: tuple[str, ...] = ()):
        self.path = path
        self.idle_timeout = idle_timeout
        self.key = key
        self.controllers = controllers
        self.owner = os.getpid()
        self.started = time.time()
        self.served = 0
        self.stopping = False
        self.running: dict[int, _Running] = {}  # by pidfd
        self.selector = selectors.DefaultSelector()
        self.listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._wakeup, self._wakeup_write = socket.socketpair()  # a signal ends the select at once
        self._wakeup_write.setblocking(False)
        self.selector.register(self._wakeup, selectors.EVENT_READ, "wakeup")
        self._bind()

    def _bind(self) -> None:
        """Bind under a private name, then rename onto the path: a command never meets a half-made socket."""
        staging = self.path.with_name(f".{self.path.name}.{os.getpid()}")
        staging.unlink(missing_ok=True)
        self.listener.bind(os.fspath(staging))
        os.chmod(staging, 0o600)
        self.listener.listen(16)
        os.replace(staging, self.path)
        self.inode = self.path.stat().st_ino
        self.selector.register(self.listener, selectors.EVENT_READ, "accept")

    def stop(self, *_ignored) -> None:
        self.stopping = True

    def serve(self) -> Request | None:
        signal.set_wakeup_fd(self._wakeup_write.fileno(), warn_on_full_buffer=False)
        for signum in (signal.SIGTERM, signal.SIGINT):
            signal.signal(signum, self.stop)
        idle_since, checked = time.monotonic(), time.monotonic()
        try:
            while not (self.stopping and not self.running):
                timeout = _CHECK_SOCKET_EVERY if self.running or self.idle_timeout <= 0 else min(
                    _CHECK_SOCKET_EVERY, max(0.0, idle_since + self.idle_timeout - time.monotonic()))
                if any(r.orphaned is not None for r in self.running.values()):
                    timeout = min(timeout, 0.5)
                for key, _ in self.selector.select(timeout):
                    request = self._handle(key)
                    if request is not None:
                        return request  # in the child
                now = time.monotonic()
                self._end_orphans(now)
                if self.running:
                    idle_since = now
                elif self.idle_timeout > 0 and now - idle_since >= self.idle_timeout:
                    self.log(f"idle for {self.idle_timeout:g} s: stopping")
                    self.stopping = True
                if now - checked >= _CHECK_SOCKET_EVERY:
                    checked = now
                    if not self._still_ours():
                        self.log(f"{self.path} is gone or replaced: stopping")
                        self.stopping = True
                if self.stopping and self.listener.fileno() >= 0:
                    self._close_listener()
        finally:
            if os.getpid() == self.owner:
                signal.set_wakeup_fd(-1)
                self._close_listener()
                self.selector.close()
                self._wakeup.close()
                self._wakeup_write.close()
        return None

    def _handle(self, key: selectors.SelectorKey) -> Request | None:
        if key.data == "accept":
            return self._accept()
        if key.data == "wakeup":
            self._wakeup.recv(4096)
            return None
        if key.data == "pidfd":
            self._reap(self.running.pop(key.fd))
        else:
            self._from_command(key.data)
        return None

    def _accept(self) -> Request | None:
        try:
            connection, _ = self.listener.accept()
        except (BlockingIOError, InterruptedError):
            return None
        _, uid, _ = _CREDENTIALS.unpack(connection.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED,
                                                              _CREDENTIALS.size))
        if uid != os.getuid():
            self.log(f"refused a connection from uid {uid}")
            connection.close()
            return None
        connection.settimeout(10.0)
        try:
            message, descriptors = protocol.receive(connection, with_descriptors=True)
            if message is None:
                connection.close()
                return None
            if "run" not in message:
                protocol.close_descriptors(descriptors)
                self._answer(connection, message)
                return None
            request = Request.parse(message["run"], descriptors)
        except (OSError, protocol.ProtocolError) as exc:
            self.log(f"dropped a connection: {exc}")
            connection.close()
            return None
        connection.settimeout(None)
        if self.stopping:
            protocol.close_descriptors(request.descriptors)
            connection.close()  # the command runs in its own process instead
            return None
        return self._fork(connection, request)

    def _fork(self, connection: socket.socket, request: Request) -> Request | None:
        pid = os.fork()
        if pid == 0:
            self._leave_in_child(connection)
            return request
        protocol.close_descriptors(request.descriptors)
        self.served += 1
        pidfd = os.pidfd_open(pid)
        self.running[pidfd] = _Running(connection, pid, pidfd)
        self.selector.register(pidfd, selectors.EVENT_READ, "pidfd")
        self.selector.register(connection, selectors.EVENT_READ, self.running[pidfd])
        try:
            protocol.send(connection, {"pid": pid})
        except OSError:
            signal.pidfd_send_signal(pidfd, signal.SIGHUP)
        return None

    def _leave_in_child(self, connection: socket.socket) -> None:
        """What the child must not keep of the daemon: its sockets, selector, pidfds and signal handlers."""
        signal.set_wakeup_fd(-1)
        for signum in (signal.SIGTERM, signal.SIGINT):
            signal.signal(signum, signal.SIG_DFL)
        self._wakeup.close()
        self._wakeup_write.close()
        for running in self.running.values():
            running.connection.close()
            os.close(running.pidfd)
        self.selector.close()
        self.listener.close()
        connection.close()

    def _from_command(self, running: _Running) -> None:
        try:
            message, _ = protocol.receive(running.connection)
        except (OSError, protocol.ProtocolError):
            message = None
        if message is None:  # the command is gone (killed, its terminal closed): so goes its child
            self.selector.unregister(running.connection)
            running.orphaned = time.monotonic()
            _signal(running, signal.SIGHUP)
            return
        if "signal" in message:
            try:
                signum = signal.Signals(int(message["signal"]))
            except (TypeError, ValueError):
                return
            _signal(running, signum)

    def _end_orphans(self, now: float) -> None:
        """SIGKILL for a child that outlived its command by the grace period (it ignores SIGHUP, as a nohup'ed
        command does): nobody is left to read what it writes."""
        for running in self.running.values():
            if running.orphaned is not None and now - running.orphaned > _ORPHAN_GRACE:
                _signal(running, signal.SIGKILL)
                running.orphaned = float("inf")  # once

    def _reap(self, running: _Running) -> None:
        self.selector.unregister(running.pidfd)
        _, status = os.waitpid(running.pid, 0)
        os.close(running.pidfd)
        outcome = ({"killed": os.WTERMSIG(status)} if os.WIFSIGNALED(status)
                   else {"exit": os.waitstatus_to_exitcode(status)})
        try:
            self.selector.unregister(running.connection)
        except (KeyError, ValueError):
            pass
        try:
            protocol.send(running.connection, outcome)
        except OSError:
            pass
        running.connection.close()

    def _answer(self, connection: socket.socket, message: dict) -> None:
        if message.get("stop"):
            self.stopping = True
            answer = {"stopping": len(self.running)}
        else:
            answer = {"status": self.status()}
        try:
            protocol.send(connection, answer)
        except OSError:
            pass
        connection.close()

    def status(self) -> dict:
        return {"pid": self.owner, "socket": os.fspath(self.path), "started": self.started,
                "idle_timeout": self.idle_timeout, "served": self.served, "running": len(self.running),
                "stopping": self.stopping, "key": self.key, "controllers": list(self.controllers)}

    def _still_ours(self) -> bool:
        try:
            return self.path.stat().st_ino == self.inode
        except OSError:
            return False

    def _close_listener(self) -> None:
        if self.listener.fileno() < 0:
            return
        self.selector.unregister(self.listener)
        self.listener.close()
        if self._still_ours():
            self.path.unlink(missing_ok=True)

    def log(self, line: str) -> None:
        print(f"{time.strftime('%Y-%m-%d %H:%M:%S')} wmrlab daemon {self.owner}: {line}", file=sys.stderr,
              flush=True)


def _signal(running: _Running, signum: int) -> None:
    try:
        signal.pidfd_send_signal(running.pidfd, signum)
    except ProcessLookupError:
        pass


def main(idle_timeout: float, controllers: tuple[str, ...] | None = None) -> None:
    """The daemon's program: warm, listen, serve; in a forked child, run the command handed over."""
    _, key, path = address.this_environment(create=True)
    os.chdir("/")  # a daemon holds no directory of the user's, nor reads modules from one
    warmed = warm(controllers)
    daemon = Daemon(path, idle_timeout, key, warmed)
    daemon.log(f"serving on {path} ({', '.join(warmed)} warm)")
    request = daemon.serve()
    if request is None:
        daemon.log("stopped")
        return
    run_command(request)

