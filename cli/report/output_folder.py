"""The report's output folder: it writes only files it owns and never follows a link inside it.

A folder is a stancelab report when it holds the marker ``.stancelab-report`` (JSON with the
format and the stancelab version that last wrote it); any other non-empty folder is refused, a
``results.json`` alone proves nothing. The manifest ``.stancelab-manifest`` lists, one relative
path a line, every file the report has written. A path is appended to the manifest *before* the
file is written, so after a crash (even ``kill -9``) every file of ours is listed; a file that is
not listed is the user's and is never rewritten or deleted. The folders ``figures/``,
``scenes/`` and ``.cache/`` and every file written must not be symbolic links.
"""

from __future__ import annotations

import json
import stat
from collections.abc import Iterable
from pathlib import Path

from cli.exceptions import CliInputError
from cli.output_files import write_bytes_atomically

__all__ = ["MANIFEST_NAME", "MARKER_NAME", "OWN_FOLDERS", "PAGES", "ReportFolder",
           "check_report_folder", "owned_files"]

MARKER_NAME = ".stancelab-report"
"""Marker file: ``{"format": 1, "stancelab": "<version>"}``."""
MANIFEST_NAME = ".stancelab-manifest"
"""Manifest: one relative path per line of each file the report wrote."""
OWN_FOLDERS = ("figures", "scenes", ".cache")
"""Sub-folders a report writes into (each must be a real folder, never a link)."""
PAGES = ("results.csv", "results.json", "index.html")
"""The report's top-level files, written last and in this order."""

_FORMAT = 1
_MANIFEST_HEADER = "# files written by stancelab report (relative paths, one a line)\n"


def _is_link(path: Path) -> bool:
    return path.is_symlink()


def _read_manifest(root: Path) -> set[str]:
    path = root / MANIFEST_NAME
    if not path.exists() and not _is_link(path):
        return set()
    if _is_link(path) or not path.is_file():
        raise CliInputError(str(path), "is not a regular file; a report never follows links "
                            "in its folder")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise CliInputError(str(path), f"cannot be read: {exc}") from exc
    # a line cut short by a crash has no newline: that file was never written
    return {line for line in text.split("\n")[:-1] if line and not line.startswith("#")}


def _check_marker(root: Path) -> None:
    marker = root / MARKER_NAME
    if not marker.exists() and not _is_link(marker):
        raise CliInputError(str(root), f"is not empty and holds no stancelab report (no "
                            f"{MARKER_NAME}); choose a new or empty folder")
    if _is_link(marker) or not marker.is_file():
        raise CliInputError(str(marker), "is not a regular file; a report never follows links "
                            "in its folder")
    try:
        document = json.loads(marker.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise CliInputError(str(marker), f"is not a stancelab report marker: {exc}") from exc
    if not isinstance(document, dict) or document.get("format") != _FORMAT:
        raise CliInputError(str(marker), f"is not a stancelab report marker of format {_FORMAT}")


def check_report_folder(root: Path) -> set[str]:
    """Check that `root` can hold a report: missing, empty, or an earlier report of ours.

    Returns:
        The relative paths the earlier report wrote (empty for a new folder).

    Raises:
        CliInputError: `root` is not a folder, is a non-empty folder without the marker, or a
            folder or file of the report inside it is a symbolic link or not what it should be.
    """
    root = Path(root)
    if not root.exists():
        if _is_link(root):
            raise CliInputError(str(root), "is a broken symbolic link")
        return set()
    if not root.is_dir():
        raise CliInputError(str(root), "exists and is not a directory")
    try:
        empty = not any(root.iterdir())
    except OSError as exc:
        raise CliInputError(str(root), f"cannot be read: {exc.strerror or exc}") from exc
    if empty:
        return set()
    _check_marker(root)
    for name in OWN_FOLDERS:
        sub = root / name
        if _is_link(sub):
            raise CliInputError(str(sub), "is a symbolic link; a report never writes through "
                                "links in its folder")
        if sub.exists() and not sub.is_dir():
            raise CliInputError(str(sub), "exists and is not a directory")
    owned = _read_manifest(root)
    for relative in sorted(owned | set(PAGES)):
        if _is_link(root / relative):
            raise CliInputError(str(root / relative), "is a symbolic link; a report never "
                                "writes through links in its folder")
    return owned


def owned_files(root: Path) -> set[Path]:
    """Absolute paths of the files an earlier report wrote in `root` (marker and manifest too).

    Empty when `root` is not a report folder.
    """
    root = Path(root).resolve()
    try:
        _check_marker(root)
        names = _read_manifest(root)
    except CliInputError:
        return set()
    return {root / name for name in (*names, MARKER_NAME, MANIFEST_NAME)}


class ReportFolder:
    """A checked report folder that writes only files it owns (see the module docstring).

    Use :meth:`open`; it writes the marker before anything else.

    Attributes:
        root: the folder.
    """

    def __init__(self, root: Path, owned: set[str]) -> None:
        self.root = Path(root)
        self._owned = set(owned)

    @classmethod
    def open(cls, root: Path, *, version: str) -> ReportFolder:
        """Check `root` (:func:`check_report_folder`), create it, and write the marker.

        Raises:
            CliInputError: the folder is unusable or cannot be written.
        """
        owned = check_report_folder(root)
        folder = cls(root, owned)
        marker = json.dumps({"format": _FORMAT, "stancelab": version}) + "\n"
        try:
            folder.root.mkdir(parents=True, exist_ok=True)
            write_bytes_atomically(folder.root / MARKER_NAME, marker.encode("utf-8"))
            if not (folder.root / MANIFEST_NAME).exists():
                write_bytes_atomically(folder.root / MANIFEST_NAME,
                                       _MANIFEST_HEADER.encode("utf-8"))
        except OSError as exc:
            raise CliInputError(str(root), f"cannot be written: {exc.strerror or exc}") from exc
        return folder

    def owns(self, relative: str) -> bool:
        """Whether the report wrote (or claimed) ``root/relative``."""
        return relative in self._owned

    def claim(self, relatives: Iterable[str]) -> None:
        """Make the report the owner of these paths before it writes them.

        A path that exists and is not the report's, or that is a symbolic link, is refused; new
        paths are appended to the manifest, and their folders (inside :data:`OWN_FOLDERS`)
        created.

        Raises:
            CliInputError: naming the path and the problem; nothing is claimed then.
        """
        new = []
        for relative in dict.fromkeys(relatives):
            path = self.root / relative
            top = relative.split("/", 1)[0]
            if "\n" in relative or ".." in relative.split("/") or relative.startswith("/") or (
                    "/" in relative and top not in OWN_FOLDERS):
                raise CliInputError(str(path), "is not a path a report writes")  # a bug guard
            if _is_link(path):
                raise CliInputError(str(path), "is a symbolic link; a report never writes "
                                    "through links in its folder")
            if relative in self._owned:
                if path.exists() and not stat.S_ISREG(path.stat().st_mode):
                    raise CliInputError(str(path), "is not a regular file")
                continue
            if path.exists():
                raise CliInputError(str(path), "was not written by stancelab report; refusing "
                                    "to overwrite it")
            new.append(relative)
        if not new:
            return
        try:
            for top in {r.split("/", 1)[0] for r in new if "/" in r}:
                (self.root / top).mkdir(exist_ok=True)
                if _is_link(self.root / top):
                    raise CliInputError(str(self.root / top), "is a symbolic link")
            with open(self.root / MANIFEST_NAME, "a", encoding="utf-8") as manifest:
                manifest.write("".join(f"{r}\n" for r in new))
        except OSError as exc:
            raise CliInputError(str(self.root), f"cannot be written: {exc.strerror or exc}"
                                ) from exc
        self._owned.update(new)

    def write_bytes(self, relative: str, data: bytes) -> None:
        """Claim ``root/relative`` and write `data` to it atomically (temporary file, rename).

        Raises:
            CliInputError: see :meth:`claim`; or the file cannot be written (a full disk).
        """
        self.claim([relative])
        try:
            write_bytes_atomically(self.root / relative, data)
        except OSError as exc:
            raise CliInputError(str(self.root / relative), f"cannot be written: "
                                f"{exc.strerror or exc}") from exc

    def remove_stale(self, keep: Iterable[str], *, under: tuple[str, ...]) -> None:
        """Delete the report's own files inside the folders `under` that are not in `keep`.

        Only files in the manifest are deleted (never a link or a file the user put there); the
        manifest is then rewritten without them.
        """
        keep = set(keep)
        gone = set()
        for relative in sorted(self._owned - keep):
            if relative.split("/", 1)[0] not in under:
                continue
            path = self.root / relative
            if path.exists() and not _is_link(path) and path.is_file():
                try:
                    path.unlink()
                except OSError:  # a file we cannot remove stays ours and listed
                    continue
            if not path.exists() and not _is_link(path):
                gone.add(relative)
        if not gone:
            return
        self._owned -= gone
        text = _MANIFEST_HEADER + "".join(f"{r}\n" for r in sorted(self._owned))
        try:
            write_bytes_atomically(self.root / MANIFEST_NAME, text.encode("utf-8"))
        except OSError as exc:
            raise CliInputError(str(self.root / MANIFEST_NAME), f"cannot be written: "
                                f"{exc.strerror or exc}") from exc

