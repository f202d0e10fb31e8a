"""Result cache of a report: one file per scene result, keyed by what determines the result.

The key is the SHA-256 of the scene's canonical YAML (:func:`scenes.scene_to_yaml`, so a
reformatted file with the same content hits), the batch options, the stancelab version and a
fingerprint of the code (every ``.py`` file the result depends on), so a rerun
redoes only the scenes whose content or code changed. Entries live in ``DIR/.cache/<key>.json``
(the record plus the figures, base64). Failed scenes are never cached.
"""

from __future__ import annotations

import base64
import dataclasses
import hashlib
import json
from pathlib import Path

from cli.exceptions import CliInputError
from cli.output_files import write_bytes_atomically
from cli.report.output_folder import ReportFolder
from cli.report.scene_job import JobSettings, SceneOutcome
from feasibility.version import __version__

__all__ = ["CACHE_DIRNAME", "ResultCache", "cache_key", "code_fingerprint", "stancelab_version"]

CACHE_DIRNAME = ".cache"
"""Folder of the cache inside the report's output directory."""

# what a scene's result depends on (not the other commands, the web app or the tests)
_SOURCES = ("feasibility", "scenes", "balance", "cli/report", "cli/figures", "cli/json_output.py")
_ROOT = Path(__file__).resolve().parents[2]


def stancelab_version() -> str:
    """The installed stancelab version (``feasibility.__version__``; "0+unknown" if none)."""
    return __version__


def code_fingerprint(root: Path = _ROOT) -> str:
    """SHA-256 (hex) over the relative paths and bytes of the ``.py`` files results depend on.

    Those are every file of feasibility/, scenes/ and balance/, and the report's own code in
    cli/ (report/, figures/, json_output.py).
    """
    digest = hashlib.sha256()
    for source in _SOURCES:
        base = root / source
        files = [base] if base.suffix == ".py" else sorted(base.rglob("*.py"))
        for path in (p for p in files if p.is_file()):
            digest.update(path.relative_to(root).as_posix().encode())
            digest.update(b"\0")
            digest.update(path.read_bytes())
            digest.update(b"\0")
    return digest.hexdigest()


def cache_key(scene_yaml: str, settings: JobSettings, *, fingerprint: str) -> str:
    """Return the cache key (64 hex digits) of one scene under `settings` and code `fingerprint`."""
    options = json.dumps(dataclasses.asdict(settings), sort_keys=True)
    digest = hashlib.sha256()
    for part in (scene_yaml, options, stancelab_version(), fingerprint):
        digest.update(part.encode("utf-8"))
        digest.update(b"\0")
    return digest.hexdigest()


class ResultCache:
    """Scene outcomes stored under ``<directory>/<key>.json``.

    Args:
        directory: the cache folder (created on the first write).
        folder: the report folder holding it: entries are then written through it (claimed in
            its manifest, never over a file or through a link it does not own).
    """

    def __init__(self, directory: Path, *, folder: ReportFolder | None = None) -> None:
        self.directory = Path(directory)
        self._folder = folder

    def _path(self, key: str) -> Path:
        return self.directory / f"{key}.json"

    def get(self, key: str) -> SceneOutcome | None:
        """Return the stored outcome of `key`, or None (missing or unreadable entry)."""
        if self._path(key).is_symlink():
            return None
        try:
            stored = json.loads(self._path(key).read_text(encoding="utf-8"))
            figures = {name: base64.b64decode(data) for name, data in stored["figures"].items()}
            return SceneOutcome(stored["record"], figures)
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def put(self, key: str, outcome: SceneOutcome) -> None:
        """Store `outcome` under `key` (atomically: temporary file, then rename).

        Raises:
            CliInputError: the entry cannot be written (a full disk), or the report folder
                refuses it.
        """
        document = {"record": outcome.record,
                    "figures": {name: base64.b64encode(data).decode("ascii")
                                for name, data in outcome.figures.items()}}
        data = json.dumps(document).encode("utf-8")
        if self._folder is not None:
            relative = self._path(key).relative_to(self._folder.root).as_posix()
            self._folder.write_bytes(relative, data)
            return
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            write_bytes_atomically(self._path(key), data)
        except OSError as exc:
            raise CliInputError(str(self._path(key)), f"cannot be written: "
                                f"{exc.strerror or exc}") from exc
