"""Output paths: inputs are never overwritten; existing files need force; atomic writes."""

from __future__ import annotations

import pytest

from cli.exceptions import CliInputError
from cli.output_files import check_output_path, write_text_output


def test_refuses_inputs_existing_files_and_wrong_suffixes(tmp_path):
    """Each refusal names the path and the reason."""
    source = tmp_path / "in.yaml"
    source.write_text("x")
    with pytest.raises(CliInputError, match="is an input file"):
        check_output_path(source, force=True, inputs=[source])
    with pytest.raises(CliInputError, match="already exists; pass --force"):
        check_output_path(source, force=False)
    with pytest.raises(CliInputError, match="must end in .svg or .png"):
        check_output_path(tmp_path / "f.pdf", force=False, suffixes=(".svg", ".png"))
    with pytest.raises(CliInputError, match="does not exist"):
        check_output_path(tmp_path / "no" / "f.svg", force=False)
    check_output_path(source, force=True)  # allowed: not an input, and forced


def test_write_is_atomic_and_leaves_no_temporary(tmp_path):
    """The text lands in the file and no temporary file stays behind."""
    target = tmp_path / "out.txt"
    write_text_output(target, "hello\n")
    assert target.read_text() == "hello\n"
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_atomic_writes_keep_modes_like_open(tmp_path):
    """A new file gets open()'s mode (0666 less the umask), a replaced file keeps its own."""
    import os
    import stat

    from cli.output_files import write_bytes_output

    probe = tmp_path / "probe"
    probe.write_bytes(b"")
    new = tmp_path / "new.svg"
    write_bytes_output(new, b"<svg/>")
    assert stat.S_IMODE(new.stat().st_mode) == stat.S_IMODE(probe.stat().st_mode)
    private = tmp_path / "private.svg"
    private.write_bytes(b"old")
    os.chmod(private, 0o600)
    write_bytes_output(private, b"new")
    assert private.read_bytes() == b"new"
    assert stat.S_IMODE(private.stat().st_mode) == 0o600
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new.svg", "private.svg", "probe"]
