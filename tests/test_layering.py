"""Imports flow one way: feasibility <- scenes <- balance <- cli, web (an AST scan)."""

from __future__ import annotations

import ast

import pytest

from tests.conftest import REPO

ALLOWED = {
    "feasibility": {"feasibility"},
    "scenes": {"feasibility", "scenes"},
    "balance": {"feasibility", "scenes", "balance"},
    "cli": {"feasibility", "scenes", "balance", "cli"},
    "web": {"feasibility", "scenes", "balance", "web"},
}
OURS = set(ALLOWED)
FORBIDDEN_EVERYWHERE = {"cdd", "pycddlib", "pypoman"}
FEASIBILITY_THIRD_PARTY = {"numpy", "scipy", "cvxpy", "clarabel", "highspy"}


def _imports(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0]


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_imports_flow_one_way(package: str) -> None:
    """No module imports a package above its layer, and none imports cddlib or pypoman."""
    for path in (REPO / package).rglob("*.py"):
        for top in _imports(path):
            assert top not in FORBIDDEN_EVERYWHERE, f"{path} imports {top}"
            if top in OURS:
                assert top in ALLOWED[package], f"{path} imports {top}"


def test_feasibility_depends_on_numeric_packages_only() -> None:
    """feasibility/ imports only the standard library, numpy, scipy and cvxpy/clarabel."""
    import sys

    stdlib = set(sys.stdlib_module_names)
    for path in (REPO / "feasibility").rglob("*.py"):
        for top in _imports(path):
            assert top in stdlib or top in FEASIBILITY_THIRD_PARTY or top == "feasibility", (
                f"{path} imports {top}"
            )
