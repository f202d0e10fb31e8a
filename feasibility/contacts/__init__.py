"""Contact models: each contact's wrench set in face (H) and span (V) form (thesis 3.4)."""

from feasibility.contacts.contact import Contact, ContactWrenchCone
from feasibility.contacts.contact_map import contact_map, internal_stress_basis
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.contacts.point_contact import PointContact
from feasibility.contacts.polygon_contact import PolygonContact
from feasibility.contacts.rectangle_contact import RectangleContact

__all__ = [
    "Contact",
    "ContactWrenchCone",
    "PointContact",
    "PolygonContact",
    "PyramidSpec",
    "RectangleContact",
    "contact_map",
    "internal_stress_basis",
]
