"""Build the API reference pages (HTML) from the docstrings, offline, with pdoc.

Run: ``make docs`` (or ``.venv/bin/python docs/build_api.py [OUT_DIR]``, default docs/api/).
The pages cover each package's door and its public subpackages; a warning fails the build.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import pdoc
import pdoc.render

MODULES = (
    "feasibility",
    "feasibility.polyhedra",
    "feasibility.contacts",
    "feasibility.stance",
    "feasibility.support_polygon",
    "feasibility.regions",
    "scenes",
    "scenes.contacts",
    "balance",
    "balance.robots",
)
"""The modules whose pages are built (their public names, per ``__all__``)."""


def build(output: Path) -> None:
    """Write the pages under `output` (index.html first); any warning is an error."""
    pdoc.render.configure(docformat="google", footer_text="Stancelab API reference",
                          search=True, show_source=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pdoc.pdoc(*MODULES, output_directory=output)


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent / "api"
    build(out)
    print(f"API reference: {out / 'index.html'}")  # noqa: T201
