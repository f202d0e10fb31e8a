"""Optional imports of the benchmark peers (pycddlib, pypoman), with a clear skip message.

The peers are benchmark-only dependencies (the ``bench`` dependency group; ``make bench``
installs them). Nothing outside bench/ imports them.
"""

from __future__ import annotations

import importlib
import warnings
from types import ModuleType

INSTALL_HINT = ("install the peers with `make bench` (apt-get install libcdd-dev libgmp-dev; "
                "uv sync --frozen --group bench)")


def load(name: str) -> tuple[ModuleType | None, str]:
    """Import a peer module; return (module, "") or (None, a one-line skip message)."""
    try:
        with warnings.catch_warnings():  # pypoman warns at import when GLPK is missing
            warnings.simplefilter("ignore")
            module = importlib.import_module(name)
    except ImportError as exc:
        return None, f"SKIP {name}: not importable ({exc}); {INSTALL_HINT}"
    return module, ""


def cdd() -> tuple[ModuleType | None, str]:
    """pycddlib (floating-point cddlib) as ``cdd``."""
    return load("cdd")


def pypoman_projection() -> tuple[ModuleType | None, str]:
    """pypoman's projection module (Bretl-Lall ``project_polytope(..., method="bretl")``)."""
    return load("pypoman.projection")


def pypoman_lp_solver() -> str:
    """The LP solver pypoman's Bretl-Lall uses here: GLPK when cvxopt has it, else conelp."""
    glpk, _ = load("cvxopt.glpk")
    return "GLPK (cvxopt.glpk)" if glpk is not None else "cvxopt conelp"
