"""No source file over 500 lines; each contact model lives in a module named after its class."""

from __future__ import annotations

import importlib
import inspect
import re

from tests.conftest import REPO

MAX_LINES = 500


def test_no_file_over_budget() -> None:
    """Every Python file of the five packages, bench/ and tests/ has at most 500 lines."""
    offenders = []
    for folder in ("feasibility", "scenes", "balance", "cli", "web", "bench", "tests"):
        for path in (REPO / folder).rglob("*.py"):
            n = len(path.read_text().splitlines())
            if n > MAX_LINES:
                offenders.append(f"{path.relative_to(REPO)}: {n}")
    assert not offenders


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def test_contact_family_one_class_per_module() -> None:
    """Each contact model module defines exactly one Contact subclass named after the file."""
    from feasibility.contacts.contact import Contact

    models = [p for p in (REPO / "feasibility" / "contacts").glob("*_contact.py")]
    assert len(models) >= 3
    for path in models:
        module = importlib.import_module(f"feasibility.contacts.{path.stem}")
        classes = [obj for _, obj in inspect.getmembers(module, inspect.isclass)
                   if issubclass(obj, Contact) and obj is not Contact
                   and obj.__module__ == module.__name__]
        assert len(classes) == 1, path
        assert _snake(classes[0].__name__) == path.stem


def test_scene_contact_family_one_class_per_module() -> None:
    """Each scene-contact kind has its module, named after its class, and its file ``type``."""
    from scenes.contacts import CONTACT_KINDS, SceneContact

    models = sorted((REPO / "scenes" / "contacts").glob("*_scene_contact.py"))
    assert len(models) == len(CONTACT_KINDS) == 3
    for path in models:
        module = importlib.import_module(f"scenes.contacts.{path.stem}")
        classes = [obj for _, obj in inspect.getmembers(module, inspect.isclass)
                   if issubclass(obj, SceneContact) and obj is not SceneContact
                   and obj.__module__ == module.__name__]
        assert len(classes) == 1, path
        assert _snake(classes[0].__name__) == path.stem
        assert CONTACT_KINDS[classes[0].kind] is classes[0]
        assert path.stem == f"{classes[0].kind}_scene_contact"
