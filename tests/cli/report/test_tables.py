"""results.json / results.csv: summary counts, agreement rate, flat CSV rows."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from cli.report.scene_job import agreement
from cli.report.tables import (
    CSV_COLUMNS,
    json_ready,
    summarise,
    write_results_csv,
    write_results_json,
)


def _record(job_id, verdict, passed, *, status="ok"):
    check = None if verdict is None else {"verdict": verdict, "com_margin": 0.05,
                                          "support_polygon": {"area": 0.054}}
    validation = None if passed is None else {"outcome": "passed" if passed else "fell",
                                              "passed": passed}
    return {"id": job_id, "file": f"{job_id}.yaml", "scene": job_id, "parameters": {},
            "status": status, "error": None if status == "ok" else "boom", "check": check,
            "validation": validation, "validation_error": None,
            "agreement": agreement(verdict, passed=passed), "seconds": 1.5, "cached": False}


RECORDS = [_record("a", "feasible", True), _record("b", "infeasible", True),
           _record("c", "infeasible", False), _record("d", "uncertain", False),
           _record("e", None, None, status="failed")]


def test_agreement_table():
    """feasible/passed and infeasible/failed agree; uncertain or missing sides give None."""
    assert agreement("feasible", passed=True) is True
    assert agreement("infeasible", passed=False) is True
    assert agreement("feasible", passed=False) is False
    assert agreement("infeasible", passed=True) is False
    assert agreement("uncertain", passed=True) is None
    assert agreement("feasible", passed=None) is None


def test_summary_counts_and_agreement_rate():
    """Five records: 4 ok, 1 failed; 2 of the 3 comparable scenes agree (rate 2/3)."""
    summary = summarise(RECORDS)
    assert (summary["scenes"], summary["ok"], summary["failed"]) == (5, 4, 1)
    assert (summary["feasible"], summary["infeasible"], summary["uncertain"]) == (1, 2, 1)
    assert (summary["validated"], summary["compared"], summary["agreed"]) == (4, 3, 2)
    assert math.isclose(summary["agreement_rate"], 2 / 3)


def test_json_ready_converts_numpy_and_non_finite():
    """Arrays become lists, numpy scalars Python numbers, inf/nan null."""
    assert json_ready({"a": np.array([1.0, np.inf]), "b": (np.float64(2.5), np.nan)}) == {
        "a": [1.0, None], "b": [2.5, None]}


def test_files_hold_every_record(tmp_path: Path):
    """results.json has the summary and the records; results.csv one row each, blanks for null."""
    write_results_json(tmp_path / "results.json", RECORDS, version="9.9")
    document = json.loads((tmp_path / "results.json").read_text())
    assert document["stancelab"] == "9.9" and document["summary"] == summarise(RECORDS)
    assert [r["id"] for r in document["scenes"]] == ["a", "b", "c", "d", "e"]
    write_results_csv(tmp_path / "results.csv", RECORDS)
    with (tmp_path / "results.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert tuple(rows[0]) == CSV_COLUMNS
    assert rows[1]["verdict"] == "infeasible" and rows[1]["agreement"] == "false"
    assert rows[0]["com_margin"] == "0.05" and rows[0]["polygon_area"] == "0.054"
    assert rows[4]["status"] == "failed" and rows[4]["error"] == "boom"
    assert rows[4]["verdict"] == "" and rows[4]["agreement"] == ""
