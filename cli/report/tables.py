"""``results.json`` (every number of every scene) and ``results.csv`` (one flat row per scene).

``results.json`` is ``{"stancelab": version, "summary": {...}, "scenes": [record, ...]}``; each
record's ``check`` is exactly the document of ``stancelab check --json`` for that scene and its
``validation`` that of ``stancelab validate --json`` (docs/report.md lists every key). Non-finite
numbers are written as null, as in ``--json``.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cli.output_files import write_text_output

__all__ = ["CSV_COLUMNS", "csv_row", "json_ready", "summarise", "write_results_csv",
           "write_results_json"]


def json_ready(value: Any) -> Any:
    """Return `value` as plain JSON data (lists, Python scalars; non-finite floats as None)."""
    if isinstance(value, dict):
        return {str(k): json_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_ready(v) for v in value]
    if hasattr(value, "tolist"):
        return json_ready(value.tolist())
    if isinstance(value, bool) or value is None or isinstance(value, str | int):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return str(value)


def summarise(records: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Counts over the records.

    Returns:
        ``scenes``, ``ok``, ``failed``, ``cached``, ``feasible``, ``infeasible``,
        ``uncertain``, ``validated`` (scenes with a simulation result), ``validation_errors``
        (validations that could not run), ``compared``, ``agreed`` and
        ``agreement_rate`` (agreed / scenes with both a verdict and a simulation, or None).
    """
    verdicts = [r["check"]["verdict"] for r in records if r.get("check")]
    compared = [r["agreement"] for r in records if r.get("agreement") is not None]
    return {
        "scenes": len(records),
        "ok": sum(r["status"] == "ok" for r in records),
        "failed": sum(r["status"] == "failed" for r in records),
        "cached": sum(bool(r.get("cached")) for r in records),
        "feasible": verdicts.count("feasible"),
        "infeasible": verdicts.count("infeasible"),
        "uncertain": verdicts.count("uncertain"),
        "validated": sum(r.get("validation") is not None for r in records),
        "validation_errors": sum(bool(r.get("validation_error")) for r in records),
        "compared": len(compared),
        "agreed": sum(compared),
        "agreement_rate": (sum(compared) / len(compared)) if compared else None,
    }


def write_results_json(path: Path, records: Sequence[dict[str, Any]], *, version: str) -> None:
    """Write ``results.json`` (atomically)."""
    document = {"stancelab": version, "summary": summarise(records),
                "scenes": list(records)}
    text = json.dumps(json_ready(document), indent=2, allow_nan=False)
    write_text_output(path, text + "\n")


# column -> path into the record (a key sequence)
_CSV_FIELDS: dict[str, tuple[str, ...]] = {
    "id": ("id",), "file": ("file",), "scene": ("scene",), "status": ("status",),
    "error": ("error",), "verdict": ("check", "verdict"), "feasible": ("check", "feasible"),
    "expect": ("check", "expect"), "method": ("check", "method"), "mass": ("check", "mass"),
    "com_margin": ("check", "com_margin"), "com_inside": ("check", "com_inside"),
    "wrench_margin": ("check", "wrench_margin"), "robustness": ("check", "robustness"),
    "robustness_status": ("check", "robustness_status"),
    "polygon_area": ("check", "support_polygon", "area"),
    "polygon_vertices": ("check", "support_polygon", "vertices"),
    "polygon_bounded": ("check", "support_polygon", "bounded"),
    "cwc_facets": ("check", "cwc", "facets"), "cwc_generators": ("check", "cwc", "generators"),
    "validation_outcome": ("validation", "outcome"), "validation_passed": ("validation", "passed"),
    "com_error_max": ("validation", "com_error_max"),
    "com_error_final": ("validation", "com_error_final"),
    "slip_max": ("validation", "slip_max"),
    "torque_ratio_max": ("validation", "torque_ratio_max"),
    "qp_failures": ("validation", "qp_failures"),
    "real_time_factor": ("validation", "real_time_factor"),
    "validation_error": ("validation_error",), "agreement": ("agreement",),
    "seconds": ("seconds",), "cached": ("cached",),
}
CSV_COLUMNS = ("id", "file", "scene", "parameters", *tuple(_CSV_FIELDS)[3:])
"""Columns of ``results.csv`` in order (``parameters`` is a JSON object)."""


def _lookup(record: dict[str, Any], path: tuple[str, ...]) -> Any:
    value: Any = record
    for key in path:
        if not isinstance(value, dict):
            return None
        value = value.get(key)
    return value


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, dict | list):
        return json.dumps(json_ready(value), separators=(",", ":"))
    return str(value)


def csv_row(record: dict[str, Any]) -> dict[str, str]:
    """Return one record as a CSV row: column -> cell text (empty for null)."""
    row = {column: _cell(_lookup(record, path)) for column, path in _CSV_FIELDS.items()}
    row["parameters"] = _cell(record.get("parameters") or {})
    return {column: row[column] for column in CSV_COLUMNS}


def write_results_csv(path: Path, records: Sequence[dict[str, Any]]) -> None:
    """Write ``results.csv``: a header of :data:`CSV_COLUMNS`, one row per record."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for record in records:
        writer.writerow(csv_row(record))
    write_text_output(path, buffer.getvalue())
