"""The parts of `wmrlab daemon`: which daemon an environment may use (its key), the messages between a command
and its daemon, and the forked child taking over a command's streams, directory, environment, umask and
signal dispositions."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys

import pytest

from wmrlab.cli.warm import address, protocol
from wmrlab.cli.warm.protocol import ProtocolError
from wmrlab.cli.warm.request import Request


def test_the_source_fingerprint_follows_every_source_file_and_ignores_bytecode(tmp_path):
    (tmp_path / "pkg" / "__pycache__").mkdir(parents=True)
    source = tmp_path / "pkg" / "module.py"
    source.write_text("x = 1\n")
    first = address.source_fingerprint(tmp_path)
    (tmp_path / "pkg" / "__pycache__" / "module.cpython-311.pyc").write_bytes(b"\0")
    (tmp_path / "pkg" / "notes.txt").write_text("not a source")
    assert address.source_fingerprint(tmp_path) == first
    source.write_text("x = 22\n")
    assert address.source_fingerprint(tmp_path) != first
    changed = address.source_fingerprint(tmp_path)
    os.utime(source, ns=(0, 0))
    assert address.source_fingerprint(tmp_path) != changed


def test_the_key_follows_what_the_warm_state_depends_on_and_nothing_else():
    base = {"PATH": "/usr/bin", "HOME": "/root"}
    key = address.environment_key(base)
    assert address.environment_key(base | {"WMRLAB_DATABASE_URL": "sqlite:///x.sqlite", "TERM": "dumb"}) == key
    for name, value in [("NUMBA_OPT", "2"), ("PYTHONHASHSEED", "0"), ("WMRLAB_KERNEL_DIR", "/k"),
                        ("HOME", "/elsewhere")]:
        assert address.environment_key(base | {name: value}) != key, name


def test_the_runtime_directory_must_be_private(tmp_path, monkeypatch):
    directory = tmp_path / "run"
    monkeypatch.setenv(address.RUNTIME_VARIABLE, str(directory))
    with pytest.raises(address.RuntimeDirectoryError, match="does not exist"):
        address.runtime_directory()
    assert address.runtime_directory(create=True) == directory
    assert directory.stat().st_mode & 0o777 == 0o700
    directory.chmod(0o750)
    with pytest.raises(address.RuntimeDirectoryError, match="mode 0700"):
        address.runtime_directory()


def test_a_socket_path_too_long_for_a_unix_socket_is_refused(tmp_path):
    with pytest.raises(ValueError, match="longer than 107 bytes"):
        address.socket_path(tmp_path / ("d" * 120), "0" * 64)


def test_a_message_carries_descriptors_across():
    left, right = socket.socketpair()
    read_end, write_end = os.pipe()
    with left, right:
        protocol.send(left, {"run": {"argv": ["x"] * 1000}}, [write_end])
        message, descriptors = protocol.receive(right, with_descriptors=True)
        assert message == {"run": {"argv": ["x"] * 1000}}
        os.write(descriptors[0], b"through")
        os.close(descriptors[0])
        os.close(write_end)
        assert os.read(read_end, 16) == b"through"
        left.close()
        assert protocol.receive(right) == (None, [])
    os.close(read_end)


@pytest.mark.parametrize("frame", [b"\0\0\0\x05[1,2]", b"\0\0\0\x09{\"a\":", b"\xff\xff\xff\xff",
                                   b"\0\0\0\x03abc"], ids=["not an object", "cut short", "too long", "not JSON"])
def test_what_is_not_a_message_is_refused(frame):
    left, right = socket.socketpair()
    with left, right:
        left.sendall(frame)
        left.shutdown(socket.SHUT_WR)
        with pytest.raises(ProtocolError):
            protocol.receive(right)


@pytest.mark.parametrize("body, descriptors", [({"argv": ["x"]}, [0, 1, 2]),
                                               ({"argv": "x", "cwd": "/", "environ": [], "umask": 0,
                                                 "streams": [{}, {}, {}]}, [0, 1, 2]),
                                               ({"argv": [], "cwd": "/", "environ": {}, "umask": 0,
                                                 "streams": [{}, {}, {}]}, [0])],
                         ids=["fields missing", "wrong types", "descriptors missing"])
def test_a_malformed_request_is_refused(body, descriptors):
    with pytest.raises(ProtocolError):
        Request.parse(body, descriptors)


CHILD = """
import json, os, signal, sys
import wmrlab.cli.main
from wmrlab.cli.warm.child import run_command
from wmrlab.cli.warm.request import Request

def probe():
    mask = os.umask(0)
    print(json.dumps({"argv": sys.argv, "cwd": os.getcwd(), "environ": dict(os.environ), "umask": mask,
                      "stdin": sys.stdin.read(), "encodings": [s.encoding for s in (sys.stdin, sys.stdout)],
                      "line_buffering": sys.stderr.line_buffering, "session_leader": os.getsid(0) == os.getpid(),
                      "sighup_ignored": signal.getsignal(signal.SIGHUP) == signal.SIG_IGN,
                      "sigint_raises": signal.getsignal(signal.SIGINT) is signal.default_int_handler,
                      "sigterm_default": signal.getsignal(signal.SIGTERM) == signal.SIG_DFL}))
    print("to stderr", file=sys.stderr)

wmrlab.cli.main.run = probe
signal.signal(signal.SIGTERM, signal.SIG_IGN)  # as the daemon's handler would be
stdin_read, stdin_write = os.pipe()
os.write(stdin_write, "d\\xe9j\\xe0".encode("latin-1"))
os.close(stdin_write)
out = os.open(sys.argv[1], os.O_WRONLY | os.O_CREAT, 0o600)
err = os.open(sys.argv[2], os.O_WRONLY | os.O_CREAT, 0o600)
run_command(Request(argv=["simulate", "s.toml"], cwd=sys.argv[3], environ={"PROBE": "yes", "PATH": "/bin"},
                    umask=0o027, descriptors=[stdin_read, out, err], ignored_signals=[int(signal.SIGHUP)],
                    streams=[{"encoding": "latin-1", "errors": "strict"},
                             {"encoding": "utf-8", "errors": "strict", "line_buffering": False},
                             {"encoding": "utf-8", "errors": "backslashreplace", "line_buffering": True}]))
"""


def test_the_child_takes_the_commands_context(tmp_path):
    out, err, where = tmp_path / "out", tmp_path / "err", tmp_path / "cwd"
    where.mkdir()
    done = subprocess.run([sys.executable, "-c", CHILD, str(out), str(err), str(where)], capture_output=True,
                          check=False, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    seen = json.loads(out.read_text())
    assert seen["argv"] == ["wmrlab", "simulate", "s.toml"]
    assert seen["cwd"] == str(where)
    assert seen["environ"] == {"PROBE": "yes", "PATH": "/bin"}
    assert seen["umask"] == 0o027
    assert seen["stdin"] == "déjà"  # read as latin-1, the command's encoding
    assert seen["encodings"] == ["latin-1", "utf-8"]
    assert seen["line_buffering"] is True
    assert seen["session_leader"] and seen["sighup_ignored"] and seen["sigint_raises"] and seen["sigterm_default"]
    assert err.read_text() == "to stderr\n"
    assert signal.SIGHUP in protocol.FORWARDED_SIGNALS
