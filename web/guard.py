"""Who may drive the app: a per-launch secret token and the page's own origin, checked per socket.

Viser serves the page and its websocket on one port and accepts any connection. A web page open
in the same browser (another local port, or a rebound DNS name) could otherwise connect, read the
scene and save files. :class:`ConnectionGuard` admits a websocket only when

- its path is ``/<token>``, the secret printed with the URL (as Jupyter does), and
- its ``Origin`` is ``http://<Host>`` where the Host header names this server's port and a name
  the server answers to (the loopback names when bound to loopback): a missing or ``null``
  origin, another port, or another host name is refused.

A refused socket is closed (code 1008) before any message is sent to it. The page URL carries
the websocket address with the token (``?websocket=ws://host:port/<token>``), which Viser's
client uses as given.
"""

from __future__ import annotations

import hmac
import logging
import secrets
from collections.abc import Mapping
from dataclasses import dataclass
from urllib.parse import urlsplit

__all__ = ["ConnectionGuard", "OneLineLogs", "app_url", "new_token"]

_LOOPBACK = frozenset({"127.0.0.1", "localhost", "::1"})
POLICY_VIOLATION = 1008
"""Websocket close code for a refused connection."""


def new_token() -> str:
    """A fresh URL-safe secret (32 bytes of entropy) for one launch."""
    return secrets.token_urlsafe(32)


def app_url(host: str, port: int, token: str, *, dpr: float | None = None) -> str:
    """The address to open: the page, told to connect its websocket with the token.

    Args:
        host: the interface the server listens on (0.0.0.0 is shown as 127.0.0.1).
        port: the bound port.
        token: the per-launch secret.
        dpr: a fixed device pixel ratio for the 3D view (Viser's ``fixedDpr``), or None.
    """
    name = "127.0.0.1" if host in ("0.0.0.0", "") else host  # noqa: S104 - a display name only
    netloc = f"[{name}]:{port}" if ":" in name else f"{name}:{port}"
    extra = "" if dpr is None else f"&fixedDpr={dpr:g}"
    return f"http://{netloc}/?websocket=ws://{netloc}/{token}{extra}"


def _hostname(netloc: str) -> tuple[str, int | None]:
    parts = urlsplit(f"//{netloc}")
    try:
        return (parts.hostname or ""), parts.port
    except ValueError:  # a non-numeric port
        return "", None


@dataclass(frozen=True)
class ConnectionGuard:
    """The admission rule of one running app.

    Attributes:
        token: the per-launch secret (the websocket path is ``/<token>``).
        host: the bound interface (loopback names are accepted for a loopback bind; any name
            for 0.0.0.0, where the token is what protects the app).
        port: the bound port.
    """

    token: str
    host: str
    port: int

    def refusal(self, path: str, headers: Mapping[str, str]) -> str | None:
        """Why a websocket request must be refused, or None to admit it.

        Args:
            path: the request path (with any query string).
            headers: the request headers (case-insensitive mapping).
        """
        presented = path.partition("?")[0].strip("/")
        if not hmac.compare_digest(presented.encode(), self.token.encode()):
            return "missing or wrong token"
        origin = headers.get("Origin")
        if not origin or origin == "null":
            return "no origin"
        host_header = headers.get("Host", "")
        if origin != f"http://{host_header}":
            return f"cross-origin request from {origin}"
        name, port = _hostname(host_header)
        if port != self.port:
            return f"wrong port in Host {host_header}"
        allowed = _LOOPBACK if self.host in _LOOPBACK else {self.host}
        if self.host not in ("0.0.0.0", "") and name not in allowed:  # noqa: S104
            return f"unknown host name {name}"
        return None


class OneLineLogs(logging.Filter):
    """Turn a log record with a traceback into one line (``message: Type: text``).

    Attached to the ``websockets`` and ``asyncio`` loggers while the app runs, so a connection
    that closes without a request or a malformed message is one line on stderr, never a
    traceback.
    """

    def filter(self, record: logging.LogRecord) -> bool:
        """Rewrite `record` in place; always keep it."""
        exc = record.exc_info[1] if record.exc_info else None
        text = record.getMessage().splitlines()[0] if record.getMessage() else ""
        if exc is not None:
            detail = str(exc).splitlines()[0] if str(exc) else ""
            text = f"{text}: {type(exc).__name__}" + (f": {detail}" if detail else "")
        record.msg, record.args = f"stancelab web: {text}", ()
        record.exc_info, record.exc_text, record.stack_info = None, None, None
        return True
