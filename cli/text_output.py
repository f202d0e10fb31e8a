"""The readable summary of `stancelab check` (Rich renderables, laid out for 80 columns)."""

from __future__ import annotations

import math

from rich.console import Console
from rich.table import Table
from rich.text import Text

from feasibility.verdict import Verdict
from scenes.evaluation import ContactSummary, SceneEvaluation

__all__ = ["print_evaluation"]

_VERDICT_STYLE = {
    Verdict.FEASIBLE: "bold green",
    Verdict.INFEASIBLE: "bold red",
    Verdict.UNCERTAIN: "bold yellow",
}
_ROBUSTNESS_NOTES = {
    "unbounded": "unbounded (internal stress with no fmax can grow without limit)",
    "infeasible": "none: no contact forces balance the stance",
}
_TIMING_LABELS = {
    "stance": "stance", "wrench_set": "wrench set", "polygon": "polygon", "com": "CoM check",
    "robustness": "robustness", "loads": "loads", "total": "total",
}


def _vec(values: object, fmt: str = ".3f") -> str:
    return "(" + ", ".join(format(float(v), fmt) for v in values) + ")"  # type: ignore[attr-defined]


def _num(value: float, decimals: int) -> str:
    """Fixed-point text without a negative zero (-0.0000 -> 0.0000)."""
    return f"{round(float(value), decimals) + 0.0:.{decimals}f}"


def _pyramid(summary: ContactSummary) -> str:
    contact = summary.scene_contact
    if contact.friction == 0:
        return "none (mu = 0)"
    text = f"{contact.pyramid.kind}/{contact.pyramid.edges}"
    return text + " (default)" if contact.pyramid_is_default else text


def _contacts_table(evaluation: SceneEvaluation) -> Table:
    table = Table(box=None, pad_edge=False, padding=(0, 1))
    for header, justify in (("contact", "left"), ("type", "left"), ("mu", "right"),
                            ("pyramid", "left"), ("model", "left"), ("fmin N", "right"),
                            ("fmax N", "right"), ("faces", "right"), ("gens", "right")):
        table.add_column(header, justify=justify)  # type: ignore[arg-type]
    for summary in evaluation.contacts:
        c = summary.scene_contact
        model = c.model_name() or "-"
        fmax = "-" if c.fmax is None else f"{c.fmax:.0f}"
        table.add_row(c.name, c.kind, f"{c.friction:.3g}", _pyramid(summary), model,
                      f"{c.fmin:.0f}", fmax, str(summary.n_faces), str(summary.n_generators))
    return table


def _scene_rows(evaluation: SceneEvaluation) -> list[tuple[str, str | Text]]:
    scene = evaluation.scene
    rows: list[tuple[str, str | Text]] = [("scene", Text(scene.name, style="bold"))]
    if scene.description:
        rows.append(("", scene.description))
    if scene.source:
        rows.append(("source", scene.source))
    origin = f" (from robot {scene.robot})" if scene.mass_from_robot else ""
    robot = f"robot {scene.robot}, " if scene.robot and not scene.mass_from_robot else ""
    rows.append(("model", f"{robot}mass {scene.mass:.2f} kg{origin}, gravity "
                          f"{-scene.gravity[2]:.2f} m/s^2"))
    return rows


def _load_rows(evaluation: SceneEvaluation) -> list[tuple[str, str | Text]]:
    rows: list[tuple[str, str | Text]] = []
    capacities = {ld.name: ld for ld in evaluation.loads}
    for load in evaluation.scene.loads:
        force = math.sqrt(sum(f * f for f in load.wrench[:3]))
        text = f"{load.name}: {force:.1f} N at {_vec(load.point, '.2f')} m"
        capacity = capacities.get(load.name)
        if capacity is not None:
            text += ": carried" if capacity.carried else ": not carried"
            if capacity.factor is not None:
                text += f" (up to {capacity.factor:.2f}x)"
        rows.append(("load", text))
    return rows


def _result_rows(evaluation: SceneEvaluation) -> list[tuple[str, str | Text]]:
    wrench_set, polygon = evaluation.wrench_set, evaluation.polygon
    equalities = wrench_set.h.A_eq.shape[0]
    eq_text = f", {equalities} equalities" if equalities else ""
    shape = "empty" if polygon.empty else ("bounded" if polygon.bounded else "unbounded, clipped")
    vertices = polygon.vertices
    cells = [f"({_num(x, 4)}, {_num(y, 4)})" for x, y in vertices]
    rows: list[tuple[str, str | Text]] = [
        ("wrench cone", f"{wrench_set.h.A.shape[0]} facets{eq_text}, "
                        f"{wrench_set.n_generators} generators"),
        ("support polygon", f"{vertices.shape[0]} vertices, area {polygon.area:.4f} m^2, "
                            f"{shape} (method {evaluation.method})"),
    ]
    rows += [("", "  ".join(cells[i:i + 3])) for i in range(0, len(cells), 3)]
    if evaluation.optimal_com is not None:
        rows.append(("optimal CoM", f"({_num(evaluation.optimal_com[0], 4)}, "
                                    f"{_num(evaluation.optimal_com[1], 4)}) m (min sum 1/d_k; "
                                    f"min d_k {_num(evaluation.optimal_min_distance, 1)})"))
    else:
        rows.append(("optimal CoM", f"none ({evaluation.optimal_com_status} slice)"))
    rows += [("note", note) for note in evaluation.notes]
    return rows + _com_rows(evaluation)


def _com_rows(evaluation: SceneEvaluation) -> list[tuple[str, str | Text]]:
    if evaluation.com is None:
        return [("CoM", "none given (use --com X,Y,Z)")]
    rows: list[tuple[str, str | Text]] = []
    margin = evaluation.com_margin
    if margin is not None:
        if math.isfinite(margin.distance):
            where = "inside" if margin.distance >= 0 else "outside"
            text = f"{where}, margin {_num(margin.distance, 4)} m"
        else:
            text = "inside (the polygon is the whole plane)" if margin.distance > 0 else \
                "outside (the polygon is empty)"
        rows.append(("CoM", f"{_vec(evaluation.com)} m: {text}"))
    if evaluation.com_check is not None:
        rows.append(("wrench margin", f"{_num(evaluation.com_check.margin, 1)} N (3.51)"))
    if evaluation.com_min_distance is not None:
        rows.append(("min d_k", f"{_num(evaluation.com_min_distance, 1)} at the CoM (6.96; "
                                "MCB-ACT's margin)"))
    status = evaluation.robustness_status
    if evaluation.robustness is not None:
        note = "" if status == "optimal" else f" ({status})"
        rows.append(("force robustness", f"{_num(evaluation.robustness, 1)} N{note}"))
    elif status != "skipped":
        rows.append(("force robustness", _ROBUSTNESS_NOTES.get(status, status)))
    return rows


def _grid(rows: list[tuple[str, str | Text]]) -> Table:
    grid = Table.grid(padding=(0, 2))
    grid.add_column(min_width=16, style="bold")
    grid.add_column()
    for label, value in rows:
        grid.add_row(label, value)
    return grid


def _print_trimmed(console: Console, renderable: Table) -> None:
    """Print a table line by line without the trailing padding Rich adds to each cell."""
    for line in console.render_lines(renderable, console.options, pad=False):
        text = Text()
        for segment in line:
            text.append(segment.text, segment.style)
        text.rstrip()
        console.print(text, soft_wrap=True)


def print_evaluation(console: Console, evaluation: SceneEvaluation) -> None:
    """Print the readable summary of one evaluation (timings on one final, unwrapped line)."""
    verdict = evaluation.verdict
    verdict_rows: list[tuple[str, str | Text]] = [
        ("verdict", Text(verdict.message, style=_VERDICT_STYLE[verdict]))]
    expect = evaluation.scene.expect
    if expect is not None:
        match = "as expected" if expect == verdict.value else "NOT as expected"
        verdict_rows.append(("expected", f"{expect} ({match})"))
    _print_trimmed(console, _grid(_scene_rows(evaluation)))
    console.print()
    _print_trimmed(console, _contacts_table(evaluation))
    console.print()
    _print_trimmed(console, _grid(_load_rows(evaluation) + _result_rows(evaluation)
                                  + verdict_rows))
    timings = ", ".join(f"{_TIMING_LABELS.get(k, k)} {v:.3f}"
                        for k, v in evaluation.timings.items())
    console.print(Text(f"timings [s]: {timings}", style="dim"), soft_wrap=True)
