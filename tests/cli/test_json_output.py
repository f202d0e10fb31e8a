"""JSON output: `feasible` derived from the verdict, non-finite numbers as null, one document."""

from __future__ import annotations

import json

import numpy as np

from cli.json_output import emit_json, is_feasible
from feasibility.verdict import Verdict


def test_feasible_only_for_the_feasible_verdict():
    """`feasible` is true for FEASIBLE only (UNCERTAIN is not shown feasible)."""
    assert [is_feasible(v) for v in Verdict] == [True, False, False]


def test_emit_json_writes_one_strict_document(capsys):
    """Arrays become lists and inf/nan become null, so strict JSON parsers accept it."""
    emit_json({"a": np.array([1.0, np.inf]), "b": (np.nan, 2), "c": {"d": -np.inf}})
    out = capsys.readouterr().out
    assert json.loads(out) == {"a": [1.0, None], "b": [None, 2], "c": {"d": None}}
    assert out.endswith("}\n") and out.count("\n}") == 1
