"""Output files: never write over an input, and never over an existing file without --force."""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from cli.exceptions import CliInputError
from scenes.save import write_bytes_atomically

__all__ = ["check_output_path", "write_bytes_atomically", "write_bytes_output",
           "write_text_output"]


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def _is_device_or_fifo(path: Path) -> bool:
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)


def check_output_path(
    output: Path, *, force: bool, inputs: Iterable[Path] = (), suffixes: tuple[str, ...] = ()
) -> None:
    """Refuse an output path that is an input, exists (without `force`), or has a wrong suffix.

    A character device or a FIFO is accepted as it is (it is written directly, never replaced).

    Raises:
        CliInputError: naming the path and the problem.
    """
    if _is_device_or_fifo(output):
        return  # written directly: nothing there to lose (/dev/null, /dev/stdout, a pipe)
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


def write_bytes_output(output: Path, data: bytes) -> None:
    """Write `data` to `output` atomically (:func:`scenes.save.write_bytes_atomically`).

    Raises:
        CliInputError: the file cannot be written.
    """
    try:
        write_bytes_atomically(output, data)
    except OSError as exc:
        raise CliInputError(str(output), f"cannot be written: {exc.strerror or exc}") from exc


def write_text_output(output: Path, text: str) -> None:
    """Write `text` (UTF-8) to `output` like :func:`write_bytes_output`."""
    write_bytes_output(output, text.encode("utf-8"))
