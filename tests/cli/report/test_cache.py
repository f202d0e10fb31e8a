"""The result cache: keys change with what determines a result, entries round-trip."""

from __future__ import annotations

from pathlib import Path

from cli.report.cache import ResultCache, cache_key, code_fingerprint
from cli.report.scene_job import JobSettings, SceneOutcome


def test_key_depends_on_scene_settings_and_code():
    """Same inputs give the same 64-hex key; a changed scene, option or fingerprint changes it."""
    base = cache_key("name: a\n", JobSettings(), fingerprint="f1")
    assert base == cache_key("name: a\n", JobSettings(), fingerprint="f1")
    assert len(base) == 64 and int(base, 16) >= 0
    others = {cache_key("name: b\n", JobSettings(), fingerprint="f1"),
              cache_key("name: a\n", JobSettings(validate=True), fingerprint="f1"),
              cache_key("name: a\n", JobSettings(), fingerprint="f2")}
    assert len(others) == 3 and base not in others


def test_fingerprint_follows_the_code(tmp_path: Path):
    """Editing a .py file results depend on changes the fingerprint; other files do not."""
    for package in ("feasibility", "scenes", "balance", "cli/report", "cli/commands"):
        (tmp_path / package).mkdir(parents=True)
        (tmp_path / package / "m.py").write_text("x = 1\n")
    before = code_fingerprint(tmp_path)
    (tmp_path / "cli" / "report" / "notes.txt").write_text("not code")
    (tmp_path / "cli" / "commands" / "m.py").write_text("x = 2\n")  # another command
    assert code_fingerprint(tmp_path) == before
    (tmp_path / "cli" / "report" / "m.py").write_text("x = 2\n")
    assert code_fingerprint(tmp_path) != before
    (tmp_path / "scenes" / "m.py").write_text("x = 3\n")
    assert code_fingerprint(tmp_path) != before


def test_entries_round_trip_and_missing_is_none(tmp_path: Path):
    """put then get returns the record and the figure bytes; an unknown or corrupt key is None."""
    cache = ResultCache(tmp_path / ".cache")
    outcome = SceneOutcome({"id": "a", "check": {"verdict": "feasible"}},
                           {"polygon.svg": b"<svg/>", "posture.png": bytes(range(256))})
    cache.put("k" * 64, outcome)
    assert cache.get("k" * 64) == outcome
    assert cache.get("0" * 64) is None
    (tmp_path / ".cache" / f"{'1' * 64}.json").write_text("{not json")
    assert cache.get("1" * 64) is None
