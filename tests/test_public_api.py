"""Package facades: __all__ resolves, is sorted, star-imports; exceptions share one root."""

from __future__ import annotations

import importlib
import inspect

import pytest

from feasibility.exceptions import StancelabError

PACKAGES = [
    "feasibility",
    "feasibility.polyhedra",
    "feasibility.contacts",
    "feasibility.stance",
    "feasibility.support_polygon",
    "feasibility.regions",
    "scenes",
]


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
