"""The static HTML report: ``index.html`` (summary and a sortable table) and one page per scene.

Plain HTML written with the standard library (every value through :func:`html.escape`), one
inline style sheet and one small inline script for sorting, no external resources: the folder
opens offline, from disk, in any browser. Figures are files in ``figures/`` next to the pages.
"""

from __future__ import annotations

import html
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from cli.output_files import write_text_output

__all__ = ["index_page", "scene_page", "write_html_report"]

_STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { border-bottom: 1px solid #ddd; padding: 0.25em 0.6em; text-align: right; }
th { cursor: pointer; background: #f2f2f2; user-select: none; }
th.sorted-asc::after { content: " \\25B2"; } th.sorted-desc::after { content: " \\25BC"; }
td.text, th.text { text-align: left; }
td:first-child { white-space: nowrap; }
.feasible, .passed, .yes { color: #1a7f37; } .infeasible, .failed, .fell, .no { color: #c62828; }
.uncertain, .slipped, .qp_infeasible { color: #b26a00; }
.error { color: #c62828; white-space: pre-wrap; }
figure { display: inline-block; margin: 0.5em; }
img { max-width: min(100%, 640px); border: 1px solid #ddd; }
dl { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; }
"""

_SORT_SCRIPT = """
document.querySelectorAll("table.sortable").forEach(function (table) {
  table.querySelectorAll("th").forEach(function (th, column) {
    th.addEventListener("click", function () {
      var ascending = !th.classList.contains("sorted-asc");
      table.querySelectorAll("th").forEach(function (h) {
        h.classList.remove("sorted-asc", "sorted-desc");
      });
      th.classList.add(ascending ? "sorted-asc" : "sorted-desc");
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = a.cells[column].getAttribute("data-sort");
        var y = b.cells[column].getAttribute("data-sort");
        var nx = parseFloat(x), ny = parseFloat(y);
        var result = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : String(x).localeCompare(String(y));
        return ascending ? result : -result;
      });
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
});
"""

_MISSING = "-"


def _e(value: Any) -> str:
    return html.escape(str(value), quote=True)


def _page(title: str, body: str, *, script: bool = False) -> str:
    tail = f"<script>{_SORT_SCRIPT}</script>\n" if script else ""
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<link rel=\"icon\" href=\"data:,\">\n"
            f"<title>{_e(title)}</title>\n<style>{_STYLE}</style>\n</head>\n<body>\n"
            f"{body}\n{tail}</body>\n</html>\n")


def _number(value: Any, fmt: str) -> tuple[str, str]:
    """(shown text, sort key) of a number that may be missing."""
    if value is None or isinstance(value, bool):
        return _MISSING, ""
    return format(float(value), fmt), repr(float(value))


def _cell(text: str, *, sort: str | None = None, css: str = "", link: str | None = None) -> str:
    sort_key = text if sort is None else sort
    content = f'<a href="{_e(link)}">{_e(text)}</a>' if link else _e(text)
    css_attr = f' class="{_e(css)}"' if css else ""
    return f'<td{css_attr} data-sort="{_e(sort_key)}">{content}</td>'


def _num_cell(value_fmt: tuple[Any, str]) -> str:
    text, sort = _number(*value_fmt)
    return _cell(text, sort=sort)


def _yes_no(value: bool | None, /) -> str:  # noqa: FBT001 (a tri-state value, not a flag)
    return _MISSING if value is None else ("yes" if value else "no")


def _validation_text(record: dict[str, Any]) -> str:
    if record.get("validation") is not None:
        return str(record["validation"]["outcome"])
    return "error" if record.get("validation_error") else _MISSING


_INDEX_COLUMNS = ("scene", "parameters", "status", "verdict", "expected", "CoM margin [m]",
                  "wrench margin [N]", "robustness [N]", "area [m^2]", "simulation", "agree",
                  "time [s]")


def _index_row(record: dict[str, Any]) -> str:
    check = record.get("check") or {}
    parameters = ", ".join(f"{k}={v}" for k, v in (record.get("parameters") or {}).items())
    verdict = check.get("verdict", _MISSING)
    polygon = check.get("support_polygon") or {}
    simulation = _validation_text(record)
    cells = [
        _cell(record.get("scene") or record["file"], css="text",
              link=f"scenes/{record['id']}.html"),
        _cell(parameters, css="text"),
        _cell(record["status"] + (" (cached)" if record.get("cached") else ""),
              css=f"text {record['status']}"),
        _cell(verdict, css=f"text {verdict}"),
        _cell(check.get("expect") or _MISSING, css="text"),
        _num_cell((check.get("com_margin"), "+.3f")),
        _num_cell((check.get("wrench_margin"), "+.1f")),
        _num_cell((check.get("robustness"), ".1f")),
        _num_cell((polygon.get("area"), ".4f")),
        _cell(simulation, css=f"text {simulation}"),
        _cell(_yes_no(record.get("agreement")), css=f"text {_yes_no(record.get('agreement'))}"),
        _num_cell((record.get("seconds"), ".2f")),
    ]
    return "<tr>" + "".join(cells) + "</tr>"


def _summary_html(summary: dict[str, Any]) -> str:
    rate = summary.get("agreement_rate")
    agreement = (f"{summary['agreed']} of {summary['compared']} "
                 f"({100 * rate:.0f} %)" if rate is not None else "not validated")
    items = [("scenes", summary["scenes"]), ("done", summary["ok"]),
             ("failed", summary["failed"]), ("from the cache", summary["cached"]),
             ("feasible / infeasible / uncertain",
              f"{summary['feasible']} / {summary['infeasible']} / {summary['uncertain']}"),
             ("prediction agrees with simulation", agreement)]
    rows = "".join(f"<dt>{_e(k)}</dt><dd id=\"summary-{i}\">{_e(v)}</dd>"
                   for i, (k, v) in enumerate(items))
    return f"<dl class=\"summary\">{rows}</dl>"


def index_page(records: Sequence[dict[str, Any]], summary: dict[str, Any], *,
               title: str) -> str:
    """Return the HTML of ``index.html``: the summary and the sortable table of every scene."""
    head = "".join(f'<th class="{"text" if i in (0, 1, 2, 3, 4, 9, 10) else ""}">{_e(c)}</th>'
                   for i, c in enumerate(_INDEX_COLUMNS))
    rows = "\n".join(_index_row(r) for r in records)
    body = (f"<h1>{_e(title)}</h1>\n{_summary_html(summary)}\n"
            "<p>Click a column header to sort. Margins are signed: positive inside. Files: "
            '<a href="results.json">results.json</a>, <a href="results.csv">results.csv</a>.</p>'
            f'\n<table class="sortable" id="scenes">\n<thead><tr>{head}</tr></thead>\n'
            f"<tbody>\n{rows}\n</tbody>\n</table>")
    return _page(title, body, script=True)


def _rounded(vertices: Any) -> Any:
    """Vertices [m] rounded to 0.1 mm for display (results.json keeps every digit)."""
    return [[round(float(x), 4) + 0.0 for x in v] for v in vertices or ()]


def _facts(record: dict[str, Any]) -> list[tuple[str, str]]:
    check = record.get("check") or {}
    polygon = check.get("support_polygon") or {}
    facts = [("file", record["file"]), ("status", record["status"])]
    if record.get("parameters"):
        facts.append(("parameters", json.dumps(record["parameters"])))
    if check:
        facts += [("verdict", check["verdict"]), ("expected", check.get("expect") or _MISSING),
                  ("method", check["method"]), ("mass [kg]", f"{check['mass']:g}"),
                  ("CoM [m]", json.dumps(check.get("com"))),
                  ("CoM margin [m]", _number(check.get("com_margin"), "+.4f")[0]),
                  ("wrench margin [N]", _number(check.get("wrench_margin"), "+.2f")[0]),
                  ("robustness [N]", _number(check.get("robustness"), ".2f")[0]
                   + f" ({check.get('robustness_status')})"),
                  ("polygon area [m^2]", _number(polygon.get("area"), ".5f")[0]),
                  ("polygon vertices [m]", json.dumps(_rounded(polygon.get("vertices")))),
                  ("P(A, b) facets", str((check.get("cwc") or {}).get("facets")))]
    facts += [("simulation", _validation_text(record)),
              ("prediction agrees with simulation", _yes_no(record.get("agreement"))),
              ("time [s]", _number(record.get("seconds"), ".2f")[0])]
    return facts


def _validation_html(record: dict[str, Any]) -> str:
    validation = record.get("validation")
    if record.get("validation_error"):
        return f'<h2>Simulation</h2>\n<p class="error">{_e(record["validation_error"])}</p>'
    if validation is None:
        return ""
    keys = ("robot", "outcome", "passed", "com_error_max", "com_error_final", "slip_max",
            "min_normal_force", "fmin", "torque_ratio_max", "qp_failures", "real_time_factor",
            "duration")
    rows = "".join(f"<dt>{_e(k)}</dt><dd>{_e(json.dumps(validation.get(k)))}</dd>"
                   for k in keys)
    notes = "".join(f"<li>{_e(n)}</li>" for n in validation.get("notes") or ())
    return (f"<h2>Simulation (MuJoCo)</h2>\n<dl>{rows}</dl>\n"
            + (f"<ul>{notes}</ul>" if notes else "")
            + _residuals_html(validation.get("task_residuals")))


def _residuals_html(residuals: dict[str, Any] | None) -> str:
    """The HMCB's task residuals delta_k (7.19): level, size, whether and when sacrificed."""
    if not residuals:
        return ""
    head = "".join(f'<th class="text">{c}</th>' for c in (
        "task", "level", "max |delta| force [N]", "max |delta| torque [N·m]", "at [s]",
        "sacrificed", "from [s]", "for [s]"))
    rows = "".join(
        "<tr>" + "".join(f'<td class="text">{_e(v)}</td>' for v in (
            task, e["level"], f"{e['max_force']:.3g}", f"{e['max_torque']:.3g}",
            f"{e['time_of_max']:.3f}", "yes" if e["sacrificed"] else "no",
            "-" if e["first_sacrificed"] is None else f"{e['first_sacrificed']:.3f}",
            f"{e['sacrificed_time']:.3f}")) + "</tr>"
        for task, e in residuals.items())
    return (f"<h3>Task residuals (HMCB)</h3>\n<table><thead><tr>{head}</tr></thead>"
            f"<tbody>{rows}</tbody></table>")


def _phases_html(record: dict[str, Any]) -> str:
    """A motion's table: a row per phase, the check's verdict and, validated, the run's."""
    checked = ((record.get("check") or {}).get("motion") or {}).get("phases") or []
    simulated = {p["index"]: p for p in (record.get("validation") or {}).get("phases") or []}
    if not checked:
        return ""
    head = "".join(f'<th class="text">{c}</th>' for c in (
        "#", "phase", "start [s]", "end [s]", "contacts", "check", "CoM margin [mm]",
        "simulated", "CoM error max [cm]", "min normal force [N]"))
    rows = []
    for phase in checked:
        run = simulated.get(phase["index"], {})
        margin = "-" if phase.get("margin") is None else f"{phase['margin'] * 1e3:.1f}"
        passed = "-" if not run else ("passed" if run["passed"] else "FAILED")
        error = "-" if not run else f"{run['com_error_max'] * 100:.2f}"
        forces = "-" if not run else ", ".join(f"{k} {v:.0f}" for k, v in
                                                run["min_normal_force"].items())
        cells = (phase["index"] + 1, phase["name"], f"{phase['start']:g}", f"{phase['end']:g}",
                 ", ".join(phase["contacts"]), phase["verdict"], margin, passed, error, forces)
        rows.append("<tr>" + "".join(f'<td class="text">{_e(v)}</td>' for v in cells) + "</tr>")
    warnings = "".join(f"<li>{_e(w)}</li>" for w in record["check"]["motion"]["warnings"])
    return (f"<h2>Motion phases</h2>\n<table><thead><tr>{head}</tr></thead><tbody>"
            f"{''.join(rows)}</tbody></table>" + (f"<ul>{warnings}</ul>" if warnings else ""))


def scene_page(record: dict[str, Any]) -> str:
    """Return the HTML of one scene's page (figures referenced as ``../figures/...``)."""
    title = record.get("scene") or record["file"]
    facts = "".join(f"<dt>{_e(k)}</dt><dd>{_e(v)}</dd>" for k, v in _facts(record))
    parts = ['<p><a href="../index.html">&larr; all scenes</a></p>', f"<h1>{_e(title)}</h1>",
             f"<dl>{facts}</dl>"]
    if record.get("error"):
        parts.append(f'<p class="error">{_e(record["error"])}</p>')
    figures = "".join(f'<figure><img src="../{_e(path)}" alt="{_e(name)}">'
                      f"<figcaption>{_e(name)}</figcaption></figure>"
                      for name, path in (record.get("figures") or {}).items())
    if figures:
        parts.append(f"<h2>Figures</h2>\n<div>{figures}</div>")
    parts.append(_validation_html(record))
    parts.append(_phases_html(record))
    notes = "".join(f"<li>{_e(n)}</li>" for n in record.get("notes") or ())
    if notes:
        parts.append(f"<h2>Notes</h2><ul>{notes}</ul>")
    contacts = (record.get("check") or {}).get("contacts") or ()
    if contacts:
        head = "".join(f'<th class="text">{c}</th>' for c in
                       ("contact", "type", "friction", "fmin [N]", "fmax [N]", "pyramid"))
        rows = "".join(
            "<tr>" + "".join(f'<td class="text">{_e(v)}</td>' for v in (
                c["name"], c["type"], c["friction"], c["fmin"], c["fmax"],
                f"{c['pyramid']['kind']}, {c['pyramid']['edges']} edges")) + "</tr>"
            for c in contacts)
        parts.append(f"<h2>Contacts</h2>\n<table><thead><tr>{head}</tr></thead>"
                     f"<tbody>{rows}</tbody></table>")
    return _page(f"{title}: stancelab report", "\n".join(p for p in parts if p))


def write_html_report(output: Path, records: Sequence[dict[str, Any]],
                      summary: dict[str, Any], *, title: str = "Stancelab report") -> Path:
    """Write ``index.html`` and ``scenes/<id>.html`` under `output`; return the index's path.

    The figures named in each record's ``figures`` must already be in `output`.
    """
    (output / "scenes").mkdir(parents=True, exist_ok=True)
    for record in records:
        write_text_output(output / "scenes" / f"{record['id']}.html", scene_page(record))
    index = output / "index.html"
    write_text_output(index, index_page(records, summary, title=title))
    return index
