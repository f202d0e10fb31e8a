"""`stancelab web` as a user runs it: one process tree, one port, one line per problem.

The command runs as a subprocess (the real entry point and its child server): a busy or
out-of-range port is one line and exit 2; SIGTERM to the command stops its child and frees the
port; a connection that closes without a request, a malformed message and a refused origin
are at most one log line each, never a traceback.
"""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import msgspec
import pytest
import viser
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

REPO = Path(__file__).resolve().parents[2]
COMMAND = [sys.executable, "-m", "cli.main", "web", "flat_double_support", "--no-robot",
           "--no-robustness", "--graphics", "light"]


def _port_is_free(port: int) -> bool:
    """True when a server could listen on `port` again (as any server does, SO_REUSEADDR:
    connections of the stopped server may linger in TIME_WAIT)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(("127.0.0.1", port))
            probe.listen()
        except OSError:
            return False
    return True


def _children(pid: int) -> list[int]:
    path = Path(f"/proc/{pid}/task/{pid}/children")
    return [int(p) for p in path.read_text().split()] if path.exists() else []


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    stat = Path(f"/proc/{pid}/stat")
    return stat.exists() and stat.read_text().split()[2] != "Z"


@pytest.fixture()
def launched(tmp_path):
    """The command on a free port: (process, port, websocket url, stderr file)."""
    log = tmp_path / "stderr.txt"
    with log.open("w") as err:
        process = subprocess.Popen([*COMMAND, "--port", "0", "--save-dir", str(tmp_path)],
                                   cwd=REPO, stdout=subprocess.DEVNULL, stderr=err)
    deadline = time.monotonic() + 90
    match = None
    while time.monotonic() < deadline and match is None:
        match = re.search(r"at (http://127\.0\.0\.1:(\d+)/\?websocket=(ws://[^&\s]+)\S*) ",
                          log.read_text())
        time.sleep(0.2)
    assert match is not None, log.read_text()
    yield process, int(match.group(2)), match.group(3), log
    if process.poll() is None:
        process.kill()
        process.wait()


def test_out_of_range_and_busy_ports_are_one_line_exit_2() -> None:
    """70000 and -1 are refused before anything starts; a busy port is not silently replaced."""
    for port in ("70000", "-1"):
        result = subprocess.run([*COMMAND, "--port", port], cwd=REPO, capture_output=True,
                                text=True, timeout=120)
        assert result.returncode == 2
        assert result.stderr == (f"error: --port: must be in [0, 65535] (0: any free port), "
                                 f"got {port}\n")
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        result = subprocess.run([*COMMAND, "--port", str(port)], cwd=REPO, capture_output=True,
                                text=True, timeout=120)
    assert result.returncode == 2
    assert result.stderr == (f"error: port {port} is in use (another stancelab web?); choose "
                             "another with --port, or --port 0 for any free port\n")


def test_sigterm_stops_the_child_and_frees_the_port_without_tracebacks(launched) -> None:
    """Bad connections log one line each; SIGTERM to the command ends both processes."""
    process, port, ws_url, log = launched
    (child,) = _children(process.pid)
    with socket.create_connection(("127.0.0.1", port)):
        pass  # closes without sending a request
    protocol = [f"viser-v{viser.__version__}"]
    with pytest.raises(ConnectionClosed):  # a page on another port is refused
        with connect(ws_url, subprotocols=protocol, origin="http://127.0.0.1:1") as ws:
            ws.recv(timeout=10)
    with connect(ws_url, subprotocols=protocol, origin=f"http://127.0.0.1:{port}") as ws:
        ws.send(b"\x93not msgpack of a message")
        ws.send("a text frame")
        with pytest.raises((ConnectionClosed, TimeoutError)):
            while True:
                ws.recv(timeout=5)
    time.sleep(1.0)
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=30) in (0, -signal.SIGTERM)
    deadline = time.monotonic() + 20
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _alive(child)
    assert _port_is_free(port)
    text = log.read_text()
    assert "Traceback" not in text
    assert len(text.splitlines()) <= 8, text


def test_killing_the_command_outright_stops_the_child(launched) -> None:
    """SIGKILL gives the command no chance to clean up: the child still exits (PDEATHSIG)."""
    process, port, _, _ = launched
    (child,) = _children(process.pid)
    process.kill()
    process.wait()
    deadline = time.monotonic() + 20
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _alive(child)
    assert _port_is_free(port)


def test_the_page_url_has_a_per_launch_token(launched) -> None:
    """The printed websocket address is /<token>: without it the socket is closed (1008)."""
    _, port, ws_url, _ = launched
    assert re.fullmatch(rf"ws://127\.0\.0\.1:{port}/[A-Za-z0-9_-]{{40,}}", ws_url)
    protocol = [f"viser-v{viser.__version__}"]
    with pytest.raises(ConnectionClosed) as closed:
        with connect(f"ws://127.0.0.1:{port}", subprotocols=protocol,
                     origin=f"http://127.0.0.1:{port}") as ws:
            ws.send(msgspec.msgpack.encode({"type": "ViewerCameraMessage"}))
            ws.recv(timeout=10)
    assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008
