"""Stancelab's pure geometry and contact mechanics (numpy/scipy; no robot, no simulator, no I/O).

The door (``from feasibility import ...``; submodules load on first use)::

    contact = RectangleContact("foot", Transform.identity(), extent_x=(-0.1, 0.1),
                               extent_y=(-0.05, 0.05), friction=0.7)
    stance = Stance([contact], mass=30.0)
    polygon = compute_support_polygon(stance)            # x-y [m], world frame (3.52-3.56)
    wrenches = build_stance_wrench_set(stance)           # P(A, b) about the world origin
    check = check_com_wrench(wrenches, stance.required_contact_wrench(com))   # (3.51)
    vertices = h_to_v(HPolyhedron(A, b))                 # our own double description

- Contacts (thesis 3.4): :class:`RectangleContact`, :class:`PointContact`,
  :class:`PolygonContact`, :class:`PyramidSpec` (the named friction pyramid); poses are
  :class:`Transform` (contact frame -> world).
- A stance: :class:`Stance` (contacts, mass, gravity, :class:`ExternalLoad` s).
- Its wrench set: :func:`build_stance_wrench_set` -> :class:`StanceWrenchSet`; the CoM check
  :func:`check_com_wrench`; :func:`force_robustness`.
- Support polygons: :func:`compute_support_polygon` by a :class:`PolygonMethod` ->
  :class:`SupportPolygon`; :func:`com_margin`.
- Polyhedra: :class:`HPolyhedron`, :class:`VPolyhedron`, :func:`h_to_v`, :func:`v_to_h`.
- Results: :class:`Verdict`; numerical thresholds: :class:`Tolerances`; errors derive from
  :class:`StancelabError`.

The subpackages hold the rest: ``feasibility.polyhedra`` (H/V polyhedra and the double
description method), ``feasibility.contacts`` (contact models and the contact map (3.25)),
``feasibility.stance`` (P(A, b), (3.51), the wrench distribution, robustness) and
``feasibility.support_polygon`` (three polygon methods and margins).
"""

from feasibility.exceptions import (
    EmptySetError,
    InvalidInputError,
    NumericalError,
    PolyhedronError,
    SolverError,
    StancelabError,
)
from feasibility.lazy_exports import lazy_exports
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict
from feasibility.version import __version__

_LAZY = {
    "ExternalLoad": "feasibility.stance.stance",
    "HPolyhedron": "feasibility.polyhedra.h_polyhedron",
    "PointContact": "feasibility.contacts.point_contact",
    "PolygonContact": "feasibility.contacts.polygon_contact",
    "PolygonMethod": "feasibility.support_polygon.polygon_method",
    "PyramidSpec": "feasibility.contacts.friction_pyramid",
    "RectangleContact": "feasibility.contacts.rectangle_contact",
    "Stance": "feasibility.stance.stance",
    "StanceWrenchSet": "feasibility.stance.wrench_set",
    "SupportPolygon": "feasibility.support_polygon.support_polygon",
    "Transform": "feasibility.spatial",
    "VPolyhedron": "feasibility.polyhedra.v_polyhedron",
    "build_stance_wrench_set": "feasibility.stance.wrench_set",
    "check_com_wrench": "feasibility.stance.com_wrench_check",
    "com_margin": "feasibility.support_polygon.margins",
    "compute_support_polygon": "feasibility.support_polygon",
    "force_robustness": "feasibility.stance.robustness",
    "h_to_v": "feasibility.polyhedra.double_description",
    "v_to_h": "feasibility.polyhedra.double_description",
}
__getattr__, __dir__ = lazy_exports(__name__, _LAZY, globals())

__all__ = [  # noqa: F822 - the lazy names resolve through __getattr__
    "DEFAULT_TOLERANCES",
    "EmptySetError",
    "ExternalLoad",
    "HPolyhedron",
    "InvalidInputError",
    "NumericalError",
    "PointContact",
    "PolygonContact",
    "PolygonMethod",
    "PolyhedronError",
    "PyramidSpec",
    "RectangleContact",
    "SolverError",
    "Stance",
    "StanceWrenchSet",
    "StancelabError",
    "SupportPolygon",
    "Tolerances",
    "Transform",
    "VPolyhedron",
    "Verdict",
    "__version__",
    "build_stance_wrench_set",
    "check_com_wrench",
    "com_margin",
    "compute_support_polygon",
    "force_robustness",
    "h_to_v",
    "v_to_h",
]
