"""Package facades: __all__ resolves, is sorted, star-imports; exceptions share one root."""

from __future__ import annotations

import ast
import importlib
import inspect

import pytest

from feasibility.exceptions import StancelabError
from tests.conftest import REPO


def _documented_packages() -> list[str]:
    """The facades the API reference documents: docs/build_api.py's MODULES."""
    tree = ast.parse((REPO / "docs" / "build_api.py").read_text())
    (modules,) = [node.value for node in tree.body if isinstance(node, ast.AnnAssign | ast.Assign)
                  and "MODULES" in ast.unparse(node)]
    return list(ast.literal_eval(modules))


PACKAGES = _documented_packages()


@pytest.mark.parametrize("name", ["feasibility", "scenes", "balance"])
def test_each_package_has_the_version_and_a_lazy_door(name: str) -> None:
    """``pkg.__version__`` is the installed version; importing a package loads no solver."""
    import subprocess
    import sys

    from feasibility import __version__

    module = importlib.import_module(name)
    assert module.__version__ == __version__ != ""
    code = (f"import sys, {name}; heavy = {{'clarabel', 'cvxpy', 'mujoco', 'pinocchio'}}; "
            "print(sorted(heavy & set(sys.modules)))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True).stdout.strip()
    assert loaded == "[]", f"import {name} loads {loaded}"


@pytest.mark.parametrize("name", PACKAGES)
def test_all_resolves_and_is_sorted(name: str) -> None:
    """Each name in __all__ exists, __all__ is sorted, and `from pkg import *` works."""
    module = importlib.import_module(name)
    exported = module.__all__
    assert exported == sorted(exported)
    for item in exported:
        assert hasattr(module, item), f"{name}.{item} is listed in __all__ but missing"
    namespace: dict[str, object] = {}
    exec(f"from {name} import *", namespace)  # noqa: S102
    assert set(exported) <= set(namespace)


@pytest.mark.parametrize("name", PACKAGES)
def test_exceptions_subclass_the_root(name: str) -> None:
    """Every exception class a package exports derives from StancelabError."""
    module = importlib.import_module(name)
    for item in module.__all__:
        obj = getattr(module, item)
        if inspect.isclass(obj) and issubclass(obj, BaseException):
            assert issubclass(obj, StancelabError), f"{name}.{item}"
