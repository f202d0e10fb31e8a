"""Output files: never write over an input, and never over an existing file without --force."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from cli.exceptions import CliInputError

__all__ = ["check_output_path", "write_text_output"]


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def check_output_path(
    output: Path, *, force: bool, inputs: Iterable[Path] = (), suffixes: tuple[str, ...] = ()
) -> None:
    """Refuse an output path that is an input, exists (without `force`), or has a wrong suffix.

    Raises:
        CliInputError: naming the path and the problem.
    """
    if suffixes and output.suffix.lower() not in suffixes:
        raise CliInputError(str(output), f"the output must end in {' or '.join(suffixes)}")
    for source in inputs:
        if _same_file(output, source) or output.resolve() == source.resolve():
            raise CliInputError(str(output), "is an input file; refusing to write over it")
    if output.exists() and not force:
        raise CliInputError(str(output), "already exists; pass --force to overwrite it")
    if output.exists() and output.is_dir():
        raise CliInputError(str(output), "is a directory")
    if not output.parent.exists():
        raise CliInputError(str(output), f"directory {str(output.parent)!r} does not exist")


def write_text_output(output: Path, text: str) -> None:
    """Write `text` to `output` atomically (temporary file, then rename).

    Raises:
        CliInputError: the file cannot be written.
    """
    tmp: str | None = None
    try:
        fd, tmp = tempfile.mkstemp(dir=output.parent, prefix=f".{output.name}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(tmp, output)
    except OSError as exc:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise CliInputError(str(output), f"cannot be written: {exc.strerror or exc}") from exc
