"""Limits on what a scene file may hold, checked before any work (docs/scene-format.md, "Limits").

Every size that drives work is bounded (file size, nesting depth, number of values, contacts,
loads, polygon vertices, pyramid edges, and their product: the friction-pyramid generators the
wrench polyhedron is built from), and every number has a physical range, so that a hostile file
is refused in one line, at once, instead of running for minutes or overflowing in numpy. The
checks walk the parsed document (plain dicts, lists and scalars) before the schema validates it.
"""

from __future__ import annotations

import math
import os
import re
import stat
from pathlib import Path
from typing import Any

from feasibility.exceptions import InvalidInputError
from scenes.validation_errors import describe_value

__all__ = ["LIMITS", "MAX_DEPTH", "MAX_FILE_BYTES", "MAX_INT_DIGITS", "MAX_MAGNITUDE",
           "MAX_VALUES", "RANGES", "LimitError", "check_document", "read_text_file"]

MAX_FILE_BYTES = 10 * 1024 * 1024
"""Largest scene file [bytes] (10 MiB; the built-in scenes are about 1 KiB)."""
MAX_DEPTH = 32
"""Deepest nesting of lists and mappings (a scene needs 5)."""
MAX_VALUES = 100_000
"""Most values in a document, each use of a YAML alias counted again (YAML bombs)."""
MAX_INT_DIGITS = 30
"""Longest integer literal read (a float carries 17 significant digits)."""

LIMITS = {
    "contacts": 32,
    "loads": 64,
    "vertices": 32,
    "edges": 32,
    "generators": 256,
}
"""Counts: contacts, loads, vertices of one polygon, edges of one friction pyramid, and the
friction-pyramid generators of the whole stance (sum over contacts of points x edges, with 4
points for a rectangle, 1 for a point, the vertices for a polygon)."""

_LENGTH = (0.0, 1e3, " m")
_FORCE = (0.0, 1e7, " N")
RANGES: dict[str, tuple[float, float, str]] = {
    "mass": (1e-3, 1e6, " kg"), "com[*]": _LENGTH, "gravity[*]": (0.0, 1e3, " m/s^2"),
    "contacts[*].position[*]": _LENGTH, "contacts[*].size[*]": _LENGTH,
    "contacts[*].extent.x[*]": _LENGTH, "contacts[*].extent.y[*]": _LENGTH,
    "contacts[*].vertices[*][*]": _LENGTH, "contacts[*].friction": (0.0, 100.0, ""),
    "contacts[*].fmin": _FORCE, "contacts[*].fmax": _FORCE,
    "contacts[*].orientation[*]": (0.0, 1e3, ""), "contacts[*].rpy[*]": (0.0, 1e3, " rad"),
    "loads[*].point[*]": _LENGTH, "loads[*].wrench[*]": (0.0, 1e7, " N or N m"),
}
"""Field (indices written [*]) -> (least nonzero magnitude, largest magnitude, unit); any other
number of a document: at most :data:`MAX_MAGNITUDE`."""
MAX_MAGNITUDE = 1e7
_INDEX = re.compile(r"\[\d+\]")


class LimitError(InvalidInputError):
    """A document exceeds a limit: `field` ("" for the whole file) and `problem`."""

    def __init__(self, field: str, problem: str) -> None:
        self.field, self.problem = field, problem
        super().__init__(f"{field}: {problem}" if field else problem)


def read_text_file(path: Path, *, max_bytes: int = MAX_FILE_BYTES, what: str = "file") -> str:
    """Read a regular UTF-8 text file of at most `max_bytes` bytes (a UTF-8 BOM is allowed).

    Raises:
        InvalidInputError: the one-line problem (not found, a folder, not a regular file such as
            /dev/zero or a FIFO, too large, not UTF-8, unreadable); the caller adds the file.
    """
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise InvalidInputError("file not found") from None
    except OSError as exc:
        raise InvalidInputError(f"cannot be read: {exc.strerror or exc}") from None
    if stat.S_ISDIR(info.st_mode):
        raise InvalidInputError(f"is a directory, not a {what}")
    if not stat.S_ISREG(info.st_mode):
        raise InvalidInputError(f"is not a regular file (a device, FIFO or socket); give a "
                                f"{what}")
    if info.st_size > max_bytes:
        raise InvalidInputError(f"is {info.st_size / 2**20:.1f} MiB, more than the "
                                f"{max_bytes / 2**20:.0f} MiB a {what} may have")
    try:
        with open(path, "rb") as handle:
            data = handle.read(max_bytes + 1)
    except PermissionError:
        raise InvalidInputError("permission denied") from None
    except OSError as exc:
        raise InvalidInputError(f"cannot be read: {exc.strerror or exc}") from None
    if len(data) > max_bytes:
        raise InvalidInputError(f"is more than the {max_bytes / 2**20:.0f} MiB a {what} may have")
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise InvalidInputError("is UTF-16 text; save it as UTF-8")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InvalidInputError(f"is not UTF-8 text (byte {exc.start})") from None


def _path(parent: str, key: Any) -> str:
    if isinstance(key, int):
        return f"{parent}[{key}]"
    return f"{parent}.{key}" if parent else str(key)


def _check_number(value: int | float, where: str) -> None:
    low, high, unit = RANGES.get(_INDEX.sub("[*]", where), (0.0, MAX_MAGNITUDE, ""))
    if isinstance(value, float) and not math.isfinite(value):
        return  # the schema says "must be a finite number"
    if abs(value) > high:
        shown = (f"{float(value):g}" if isinstance(value, float) or abs(value) < 1e300
                 else  # never str() of a huge int
                 f"an integer of about {int(value.bit_length() * math.log10(2))} digits")
        raise LimitError(where, f"must be at most {high:g}{unit} in magnitude (the documented "
                         f"limit), got {shown}")
    if value != 0 and abs(value) < low:
        raise LimitError(where, f"must be at least {low:g}{unit} (the documented limit), got "
                         f"{value:g}")


def _walk(data: Any) -> None:
    """Depth, value count, keys and numbers of the whole document (iteratively, in order)."""
    stack: list[tuple[Any, str, int]] = [(data, "", 1)]
    seen = 0
    while stack:
        value, where, depth = stack.pop()
        seen += 1
        if seen > MAX_VALUES:
            raise LimitError("", f"holds more than {MAX_VALUES} values (each use of a YAML "
                             "alias counts again)")
        if isinstance(value, dict | list) and depth > MAX_DEPTH:
            raise LimitError(where, f"nested more than {MAX_DEPTH} levels deep")
        if isinstance(value, dict):
            for key, item in reversed(value.items()):
                if not isinstance(key, str | int | float | bool) and key is not None:
                    raise LimitError(where, f"a key must be a name, got {describe_value(key)}")
                stack.append((item, _path(where, key), depth + 1))
        elif isinstance(value, list):
            stack.extend((value[i], _path(where, i), depth + 1)
                         for i in range(len(value) - 1, -1, -1))
        elif isinstance(value, int | float) and not isinstance(value, bool):
            _check_number(value, where)


def _count(value: Any) -> int | None:
    return len(value) if isinstance(value, list) else None


def _edges(contact: dict[str, Any]) -> int:
    pyramid = contact.get("pyramid")
    edges = pyramid.get("edges") if isinstance(pyramid, dict) else 4
    return edges if isinstance(edges, int) and not isinstance(edges, bool) and edges > 0 else 4


def _check_counts(data: dict[str, Any]) -> None:
    for key in ("contacts", "loads"):
        count = _count(data.get(key))
        if count is not None and count > LIMITS[key]:
            raise LimitError(key, f"at most {LIMITS[key]} {key} (the documented limit), got "
                             f"{count}")
    listed = data.get("contacts")
    contacts: list[Any] = listed if isinstance(listed, list) else []
    generators = 0
    for index, contact in enumerate(contacts):
        if not isinstance(contact, dict):
            continue
        edges = _edges(contact)
        if edges > LIMITS["edges"]:
            raise LimitError(f"contacts[{index}].pyramid.edges", f"at most {LIMITS['edges']} "
                             f"edges (the documented limit), got {edges}")
        vertices = _count(contact.get("vertices"))
        if vertices is not None and vertices > LIMITS["vertices"]:
            raise LimitError(f"contacts[{index}].vertices", f"at most {LIMITS['vertices']} "
                             f"vertices (the documented limit), got {vertices}")
        points = vertices if vertices is not None else 1 if contact.get("type") == "point" else 4
        generators += points * edges
    if generators > LIMITS["generators"]:
        raise LimitError("contacts", f"{generators} friction-pyramid generators in all (contact "
                         f"points x pyramid edges), more than the documented limit of "
                         f"{LIMITS['generators']}")


def check_document(data: Any) -> None:
    """Check a parsed scene document against the limits of this module.

    Raises:
        LimitError: the field ("" for the whole file) and the problem.
    """
    if isinstance(data, dict):
        _check_counts(data)  # first: the counts name the size that drives the work
    _walk(data)
